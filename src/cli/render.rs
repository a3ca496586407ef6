//! `povrs render`, `povrs lecture` and POV-Ray style command lines (`povrs +Iscene.pov ...`).

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;

use super::pov_switches;
use super::progress::{Progress, Timings, statistics};
use crate::{AntialiasOptions, Error, RenderOptions, Shading};

/// Arguments of `povrs render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// Scene file (.pov).
    pub scene: PathBuf,
    /// Output PNG (default: beside the scene, with .png).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Image width in pixels.
    #[arg(short = 'W', long, default_value_t = 800)]
    pub width: u32,
    /// Image height in pixels.
    #[arg(short = 'H', long, default_value_t = 600)]
    pub height: u32,
    /// Anti-aliasing threshold (POV-Ray +A); off when not given.
    #[arg(long, value_name = "THRESHOLD")]
    pub antialias: Option<f64>,
    /// Anti-aliasing depth (POV-Ray +R).
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=9))]
    pub depth: u32,
    /// Anti-aliasing jitter amount (POV-Ray +J); 0 turns jitter off.
    #[arg(long, default_value_t = 1.0)]
    pub jitter: f64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Extra folder for included and image files (POV-Ray +L); repeatable.
    #[arg(short = 'L', long = "library-path")]
    pub library_paths: Vec<PathBuf>,
    /// Mesh shading: `pov` (as POV-Ray) or `gouraud` (vertex colours interpolated, a
    /// povrs extension).
    #[arg(long, value_enum, default_value_t = ShadingArg::Pov)]
    pub shading: ShadingArg,
    /// Refuse images with more pixels than this.
    #[arg(long, value_name = "PIXELS", default_value_t = crate::options::MAX_PIXELS)]
    pub max_pixels: u64,
    /// Refuse scene files larger than this many bytes.
    #[arg(long, value_name = "BYTES", default_value_t = crate::options::MAX_FILE_BYTES)]
    pub max_file_size: u64,
    /// Look for include files only in the scene's folder and the `-L` folders, not in
    /// the folders POV-Ray's own `povray.ini` and installation name.
    #[arg(long)]
    pub no_system_includes: bool,
    /// File I/O security, as `povray.conf`'s `[File I/O Security]`: `none`, `read-only`
    /// or `restricted` (default: what the installed `povray.conf` says, else Debian's
    /// shipped rules, `restricted`).
    #[arg(long, value_name = "LEVEL", value_parser = ["none", "read-only", "restricted"])]
    pub io_restrictions: Option<String>,
    /// Take the file rules from this `povray.conf` instead of the installed ones.
    #[arg(long, value_name = "FILE")]
    pub povray_conf: Option<PathBuf>,
    /// Let the scene read files in this folder and below (repeatable).
    #[arg(long, value_name = "DIR")]
    pub allow_read: Vec<PathBuf>,
    /// Let the scene read and write files in this folder and below (repeatable).
    #[arg(long, value_name = "DIR")]
    pub allow_write: Vec<PathBuf>,
    /// Let shell commands run (`[Shellout Security] allowed`): the shell-outs of INI
    /// files on a POV-Ray style command line (`povrs --allow-shellout scene.ini`).
    #[arg(long)]
    pub allow_shellout: bool,
    /// Stop with an error when one `#while` or `#for` loop has run this many times.
    #[arg(long, value_name = "N", default_value_t = crate::sdl::parser::DEFAULT_MAX_LOOP_ITERATIONS)]
    pub max_loop_iterations: u64,
    /// Output file format: `png` (8 bits), `png16`, `ppm`, `ppm16`, `tga` (uncompressed
    /// Targa), `tga-rle`, `exr` (OpenEXR) or `hdr` (Radiance), as POV-Ray's +FN, +FN16,
    /// +FP, +FP16, +FT, +FC, +FE and +FH; the default output name takes its extension.
    #[arg(long, value_name = "FORMAT", value_parser = parse_format, default_value = "png")]
    pub format: crate::image_out::OutputFormat,
    /// Write an alpha channel, as POV-Ray's +UA: the background is transparent where
    /// the scene leaves it so (PNG, Targa and OpenEXR; PPM and HDR have none).
    #[arg(long)]
    pub alpha: bool,
    /// Declare a float before the scene is read, as POV-Ray's `Declare=NAME=VALUE`
    /// (repeatable).
    #[arg(long, value_name = "NAME=VALUE", value_parser = crate::options::parse_declare)]
    pub declare: Vec<(String, f64)>,
    /// Render only the K-th of N bands of whole block rows and write it as a part for
    /// `povrs merge` (`auto/N`: K from SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX or
    /// PARALLEL_SEQ).
    #[arg(long, value_name = "K/N", value_parser = crate::render::shard::Shard::parse)]
    pub shard: Option<crate::render::shard::Shard>,
    /// The `clock` of a single frame (POV-Ray +K); sets `clock_on`.
    #[arg(long, value_name = "VALUE", allow_negative_numbers = true)]
    pub clock: Option<f64>,
    /// Render an animation of these frames (POV-Ray +KFI and +KFF); the output name is
    /// numbered as POV-Ray numbers it (`-o f.png` writes f01.png, f02.png, …).
    #[arg(long, value_name = "FIRST:LAST", value_parser = parse_frames)]
    pub frames: Option<(i64, i64)>,
    /// The clock at the first and the last frame (POV-Ray +KI and +KF; default 0:1).
    #[arg(long, value_name = "START:END", value_parser = parse_clock_range, allow_hyphen_values = true)]
    pub clock_range: Option<(f64, f64)>,
    /// A cyclic animation (POV-Ray +KC): the last frame stops one step short of the
    /// final clock.
    #[arg(long)]
    pub cyclic: bool,
    /// Render only these frames of the animation (POV-Ray +SF and +EF): frame numbers,
    /// or fractions of the frames between 0 and 1; either side may be empty.
    #[arg(long, value_name = "START:END", value_parser = parse_subset)]
    pub subset: Option<(Option<f64>, Option<f64>)>,
    /// Render every N-th frame (POV-Ray +STP).
    #[arg(long, value_name = "N")]
    pub frame_step: Option<i64>,
    /// Leave output files that already exist as they are (POV-Ray +C): a re-run of an
    /// animation renders only the frames still missing.
    #[arg(long = "continue")]
    pub continue_trace: bool,
    /// Render only these rows, as POV-Ray's +SR/+ER: `START:END`, each a fraction of the
    /// height from 0 to 1 or a row number from 1 (either may be left out: `0.5:`); an
    /// end of 1 is the last row. The image keeps its full size, black outside.
    #[arg(long, value_name = "START:END", value_parser = crate::render::region::parse_range)]
    pub rows: Option<(Option<f64>, Option<f64>)>,
    /// Render only these columns, as POV-Ray's +SC/+EC: `START:END`, each a fraction of
    /// the width from 0 to 1 or a column number from 1, as for --rows.
    #[arg(long, value_name = "START:END", value_parser = crate::render::region::parse_range)]
    pub columns: Option<(Option<f64>, Option<f64>)>,
    /// Print nothing but errors (POV-Ray -V).
    #[arg(short, long, conflicts_with = "verbose")]
    pub quiet: bool,
    /// Print render statistics: times, rays, samples per pixel (POV-Ray +V).
    #[arg(short, long)]
    pub verbose: bool,
}

/// Two values `A:B` of `--frames`, `--clock-range` and `--subset`, each read by `one`.
fn pair<T>(s: &str, one: impl Fn(&str) -> Result<T, String>) -> Result<(T, T), String> {
    let (a, b) = s
        .split_once(':')
        .ok_or_else(|| format!("`{s}`: expected START:END"))?;
    Ok((one(a.trim())?, one(b.trim())?))
}

/// A value of `--frames`.
fn parse_frames(s: &str) -> Result<(i64, i64), String> {
    pair(s, |v| {
        v.parse()
            .map_err(|_| format!("`{v}` is not a frame number"))
    })
}

/// A value of `--clock-range`.
fn parse_clock_range(s: &str) -> Result<(f64, f64), String> {
    pair(s, |v| {
        v.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("`{v}` is not a number"))
    })
}

/// A value of `--subset`.
fn parse_subset(s: &str) -> Result<(Option<f64>, Option<f64>), String> {
    pair(s, |v| {
        if v.is_empty() {
            return Ok(None);
        }
        v.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .map(Some)
            .ok_or_else(|| format!("`{v}` is not a frame number or fraction"))
    })
}

/// A value of `--format`.
fn parse_format(s: &str) -> Result<crate::image_out::OutputFormat, String> {
    use crate::image_out::{FileKind, OutputFormat};
    let (kind, bits) = match s {
        "png" => (FileKind::Png, 8),
        "png16" => (FileKind::Png, 16),
        "ppm" => (FileKind::Ppm, 8),
        "ppm16" => (FileKind::Ppm, 16),
        "tga" => (FileKind::Targa, 8),
        "tga-rle" => (FileKind::TargaRle, 8),
        "exr" => (FileKind::Exr, 8),
        "hdr" => (FileKind::Hdr, 8),
        _ => {
            return Err(format!(
                "`{s}`: expected png, png16, ppm, ppm16, tga, tga-rle, exr or hdr"
            ));
        }
    };
    Ok(OutputFormat {
        kind,
        bits,
        alpha: false,
    })
}

/// Values of `--shading`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShadingArg {
    /// As POV-Ray.
    Pov,
    /// Gouraud: vertices lit once, colours interpolated.
    Gouraud,
}

impl From<ShadingArg> for Shading {
    fn from(s: ShadingArg) -> Shading {
        match s {
            ShadingArg::Pov => Shading::Pov,
            ShadingArg::Gouraud => Shading::Gouraud,
        }
    }
}

/// Arguments of `povrs generate`.
#[derive(Args, Debug)]
pub struct GenerateArgs {
    /// About how many triangles (a displaced sphere as a mesh2).
    #[arg(long, default_value_t = 1_000_000, conflicts_with = "spheres")]
    pub triangles: usize,
    /// Instead: this many spheres on a floor under three lights.
    #[arg(long)]
    pub spheres: Option<usize>,
    /// Output scene file.
    #[arg(short, long)]
    pub output: PathBuf,
}

/// Runs `povrs generate`: writes a procedural test scene (a displaced-sphere `mesh2`, or a
/// field of spheres).
pub fn run_generate(a: GenerateArgs) -> Result<(), Error> {
    let text = match a.spheres {
        Some(n) => crate::procedural::sphere_field_scene(n),
        None => crate::procedural::displaced_sphere_scene(a.triangles),
    };
    crate::image_out::write_atomic(&a.output, text.as_bytes())
        .map_err(|e| Error::io(&a.output, e))?;
    println!("{}: {} bytes", a.output.display(), text.len());
    Ok(())
}

/// Arguments of `povrs lecture`.
#[derive(Args, Debug)]
pub struct LectureArgs {
    /// Output folder.
    #[arg(long, default_value = "lecture-out")]
    pub out: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
}

/// How much a render prints on standard error.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verbosity {
    /// Errors only.
    Quiet,
    /// A line naming the file written (and a progress bar for long renders).
    Normal,
    /// Also the render statistics.
    Verbose,
}

/// The file-rule flags of `povrs render`, which POV-Ray style command lines accept too.
#[derive(Debug, Clone, Default)]
pub struct AccessFlags {
    /// `--povray-conf FILE`.
    pub povray_conf: Option<PathBuf>,
    /// `--io-restrictions LEVEL`.
    pub io_restrictions: Option<String>,
    /// `--allow-read DIR`, repeatable.
    pub allow_read: Vec<PathBuf>,
    /// `--allow-write DIR`, repeatable.
    pub allow_write: Vec<PathBuf>,
    /// `--allow-shellout`.
    pub allow_shellout: bool,
}

impl AccessFlags {
    /// Takes the flags out of a POV-Ray style command line, leaving the rest.
    pub fn take_from(args: &[String]) -> Result<(AccessFlags, Vec<String>), Error> {
        let mut flags = AccessFlags::default();
        let mut rest = Vec::new();
        let mut it = args.iter();
        while let Some(a) = it.next() {
            let (name, inline) = match a.split_once('=') {
                Some((n, v)) if a.starts_with("--") => (n, Some(v.to_string())),
                _ => (a.as_str(), None),
            };
            let mut value = |what: &str| -> Result<String, Error> {
                inline
                    .clone()
                    .or_else(|| it.next().cloned())
                    .ok_or_else(|| Error::Options(format!("`{name}` needs {what}")))
            };
            match name {
                "--povray-conf" => flags.povray_conf = Some(value("a file")?.into()),
                "--io-restrictions" => {
                    let v = value("a level")?;
                    if crate::file_access::IoRestriction::from_name(&v).is_none() {
                        return Err(Error::Options(format!(
                            "`--io-restrictions {v}`: expected none, read-only or restricted"
                        )));
                    }
                    flags.io_restrictions = Some(v);
                }
                "--allow-read" => flags.allow_read.push(value("a folder")?.into()),
                "--allow-write" => flags.allow_write.push(value("a folder")?.into()),
                "--allow-shellout" => flags.allow_shellout = true,
                _ => rest.push(a.clone()),
            }
        }
        Ok((flags, rest))
    }

    /// The file rules: the installed `povray.conf` files (Debian's shipped rules when
    /// there are none), or the one named, with the flags' changes.
    pub fn file_access(&self) -> Result<crate::file_access::FileAccess, Error> {
        use crate::file_access::{FileAccess, IoRestriction};
        let mut access = match &self.povray_conf {
            Some(f) => {
                let text = std::fs::read_to_string(f).map_err(|e| Error::io(f, e))?;
                let cwd = std::env::current_dir().map_err(|e| Error::io(Path::new("."), e))?;
                FileAccess::parse(&text, &f.display().to_string(), &cwd)
            }
            None => FileAccess::load(),
        };
        if let Some(level) = self
            .io_restrictions
            .as_deref()
            .and_then(IoRestriction::from_name)
        {
            access.restriction = level;
            access.origin = format!("--io-restrictions {}", level.name());
        }
        for d in &self.allow_read {
            access.permit(d, false);
        }
        for d in &self.allow_write {
            access.permit(d, true);
        }
        if self.allow_shellout {
            access.shellout = true;
        }
        Ok(access)
    }
}

/// The file rules of `povrs render`.
fn file_access_of(a: &RenderArgs) -> Result<crate::file_access::FileAccess, Error> {
    AccessFlags {
        povray_conf: a.povray_conf.clone(),
        io_restrictions: a.io_restrictions.clone(),
        allow_read: a.allow_read.clone(),
        allow_write: a.allow_write.clone(),
        allow_shellout: a.allow_shellout,
    }
    .file_access()
}

/// Runs `povrs render`.
pub fn run(a: RenderArgs) -> Result<(), Error> {
    let file_access = file_access_of(&a)?;
    let options = RenderOptions {
        width: a.width,
        height: a.height,
        antialias: a.antialias.map(|threshold| AntialiasOptions {
            threshold,
            depth: a.depth,
            jitter: (a.jitter > 0.0).then_some(a.jitter.min(1.0)),
            ..Default::default()
        }),
        threads: a.threads,
        library_paths: a.library_paths.clone(),
        shading: a.shading.into(),
        max_pixels: a.max_pixels,
        max_file_bytes: a.max_file_size,
        max_loop_iterations: a.max_loop_iterations,
        echo_debug: !a.quiet,
        system_includes: !a.no_system_includes,
        file_access,
        shard: None,
        region: (a.rows.is_some() || a.columns.is_some()).then(|| {
            let ((start_row, end_row), (start_column, end_column)) =
                (a.rows.unwrap_or_default(), a.columns.unwrap_or_default());
            crate::render::region::Region {
                start_row,
                end_row,
                start_column,
                end_column,
            }
        }),
        output_format: crate::image_out::OutputFormat {
            alpha: a.alpha,
            ..a.format
        },
        declares: a.declare.clone(),
        frame: Default::default(),
    };
    if let Some(w) = options.output_format.ignored_alpha()
        && !a.quiet
    {
        eprintln!("povrs: warning: {w}");
    }
    let animation = crate::animation::AnimationOptions {
        clock: a.clock,
        initial_frame: a.frames.map(|f| f.0),
        final_frame: a.frames.map(|f| f.1),
        initial_clock: a.clock_range.map(|c| c.0),
        final_clock: a.clock_range.map(|c| c.1),
        cyclic: a.cyclic,
        subset_start: a.subset.and_then(|s| s.0),
        subset_end: a.subset.and_then(|s| s.1),
        frame_step: a.frame_step,
    };
    let verbosity = if a.quiet {
        Verbosity::Quiet
    } else if a.verbose {
        Verbosity::Verbose
    } else {
        Verbosity::Normal
    };
    let run = FrameRun {
        scene: &a.scene,
        output: a.output.as_deref(),
        // `-o` names the file of a still exactly; POV-Ray's naming applies otherwise.
        literal_output: true,
        write_file: true,
        // The output named on povrs's own command line is the user's choice.
        check_output: false,
        continue_trace: a.continue_trace,
        shard: a.shard,
        shellouts: None,
        verbosity,
    };
    run.render(&options, &animation)
}

/// One render of a scene, a still or an animation's frames, as a command line asks.
struct FrameRun<'a> {
    /// The scene file.
    scene: &'a Path,
    /// The output name given, if any.
    output: Option<&'a Path>,
    /// Whether a still's output is written under the name given as it is (`povrs render
    /// -o`), rather than named by POV-Ray's rules.
    literal_output: bool,
    /// Whether to write files at all (`-F` off).
    write_file: bool,
    /// Whether the output files pass the write rules of `options.file_access`, as
    /// POV-Ray checks them before each frame.
    check_output: bool,
    /// `+C`: leave existing output files as they are.
    continue_trace: bool,
    /// The shard of each frame to render.
    shard: Option<crate::render::shard::Shard>,
    /// The shell-out commands of the INI files, if any.
    shellouts: Option<&'a super::shellout::Shellouts>,
    /// How much to print.
    verbosity: Verbosity,
}

impl FrameRun<'_> {
    /// Renders the still or every frame of the animation that `animation` makes, with
    /// the shell-outs around them.
    fn render(
        &self,
        options: &RenderOptions,
        animation: &crate::animation::AnimationOptions,
    ) -> Result<(), Error> {
        use super::shellout::{Event, Outcome, Values};
        let frames: Vec<(Option<(i64, usize)>, crate::animation::FrameClock)> = match animation
            .animation()
            .map_err(Error::Options)?
        {
            None => vec![(None, animation.still_clock())],
            Some(anim) => {
                if anim.frames.first().is_some_and(|f| f.clock.clock.is_nan()) {
                    eprintln!(
                        "povrs: warning: the initial and final frames are equal ({}), so `clock` is not a number, as in POV-Ray; give Final_Frame a larger value",
                        anim.start
                    );
                }
                anim.frames
                    .iter()
                    .map(|f| (Some((f.number, anim.digits)), f.clock))
                    .collect()
            }
        };
        let shellouts = self.shellouts.filter(|s| s.any());
        let allowed = options.file_access.shellout;
        let mut warned = std::collections::HashSet::new();
        let mut warn = |w: String| {
            if warned.insert(w.clone()) {
                eprintln!("povrs: warning: {w}");
            }
        };
        let scene_name = self
            .scene
            .file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_default();
        let total = frames.len();
        let mut post_scene = true;
        let mut last: Option<Values> = None;
        for (i, (number, clock)) in frames.iter().enumerate() {
            let options = RenderOptions {
                frame: *clock,
                ..options.clone()
            };
            let output = self.output_for(&options, *number);
            let values = Values {
                scene: scene_name.clone(),
                output: output
                    .as_ref()
                    .map(|o| o.display().to_string())
                    .unwrap_or_default(),
                width: options.width,
                height: options.height,
                clock: clock.clock,
                frame: number.map_or(0, |n| n.0),
            };
            last = Some(values.clone());
            if let Some(sh) = shellouts {
                if i == 0 {
                    match sh.run(Event::PreScene, &values, allowed, &mut warn) {
                        Outcome::SkipRest { post_scene: p } => {
                            post_scene = p;
                            break;
                        }
                        o if o.ends_run() => return o.result().map_err(Error::Options),
                        _ => {}
                    }
                }
                match sh.run(Event::PreFrame, &values, allowed, &mut warn) {
                    Outcome::SkipFrame => continue,
                    Outcome::SkipRest { .. } => break,
                    o if o.ends_run() => return o.result().map_err(Error::Options),
                    _ => {}
                }
            }
            if self.verbosity != Verbosity::Quiet
                && let Some((n, _)) = number
            {
                eprintln!(
                    "povrs: frame {} of {total} (frame {n}, clock {})",
                    i + 1,
                    clock.clock
                );
            }
            if let Err(e) = self.frame(&options, output.as_deref()) {
                if let Some(sh) = shellouts {
                    sh.run(Event::FatalError, &values, allowed, &mut warn);
                }
                return Err(e);
            }
            if let Some(sh) = shellouts {
                match sh.run(Event::PostFrame, &values, allowed, &mut warn) {
                    Outcome::SkipRest { .. } => break,
                    o if o.ends_run() => return o.result().map_err(Error::Options),
                    _ => {}
                }
            }
        }
        match (shellouts, &last, post_scene) {
            // After the last frame, only a quit or a failure matters.
            (Some(sh), Some(values), true) => sh
                .run(Event::PostScene, values, allowed, &mut warn)
                .result()
                .map_err(Error::Options),
            _ => Ok(()),
        }
    }

    /// The output file of a frame (`number` and digit count in an animation, `None` for
    /// a still), or `None` when no file is written.
    fn output_for(&self, options: &RenderOptions, number: Option<(i64, usize)>) -> Option<PathBuf> {
        self.write_file.then(|| match (self.output, number) {
            (Some(o), _) if is_stdout(o) => o.to_path_buf(),
            (Some(o), None) if self.literal_output => o.to_path_buf(),
            _ => crate::animation::output_path(
                self.output,
                self.scene,
                &format!(".{}", options.output_format.extension()),
                number,
            ),
        })
    }

    /// Renders one frame into `output`.
    fn frame(&self, options: &RenderOptions, output: Option<&Path>) -> Result<(), Error> {
        if let Some(out) = output.filter(|o| !is_stdout(o)) {
            if self.check_output {
                options
                    .file_access
                    .check(out, crate::file_access::Access::Write)
                    .map_err(|r| Error::Options(format!("the output file: {r}")))?;
            }
            if self.continue_trace && std::fs::metadata(out).is_ok_and(|m| m.len() > 0) {
                if self.verbosity != Verbosity::Quiet {
                    eprintln!(
                        "povrs: {} already exists and continue (+C) is on; skipping",
                        out.display()
                    );
                }
                return Ok(());
            }
        }
        // The folder the image goes to is readable (a frame may read what an earlier one
        // wrote beside it).
        let mut file_access = options.file_access.clone();
        if let Some(dir) = output.filter(|o| !is_stdout(o)).and_then(Path::parent) {
            file_access.permit_files_in(dir);
        }
        let options = RenderOptions {
            file_access,
            shard: self
                .shard
                .map(|s| shard_band(s, self.scene, options))
                .transpose()?,
            ..options.clone()
        };
        render_to_file(self.scene, output, &options, self.verbosity)
    }
}

/// Whether an output name means standard output (`-`, as `+O-` gives it).
fn is_stdout(p: &Path) -> bool {
    p.as_os_str() == "-"
}

/// The band of shard `s` of the render of `scene` with `options`, keyed by the scene's
/// text and the settings that shape the image.
fn shard_band(
    s: crate::render::shard::Shard,
    scene: &Path,
    options: &RenderOptions,
) -> Result<crate::render::shard::Band, Error> {
    let (top, bottom) = s.rows(options.height).map_err(Error::Options)?;
    let text = std::fs::read(scene).map_err(|e| Error::io(scene, e))?;
    let settings = format!(
        "{}x{} {:?} {:?} {:?} {:?}",
        options.width,
        options.height,
        options.antialias,
        options.shading,
        options.declares,
        options.frame
    );
    Ok(crate::render::shard::Band {
        shard: s,
        top,
        bottom,
        key: crate::render::shard::key(&text, &settings),
    })
}

/// Runs a POV-Ray style command line (`+Iscene.pov +W640 ...`, INI files, `Key=Value`
/// options; without the program name). INI files named inside INI files pass the
/// installed `povray.conf` rules, as the scene's include files do, and so do the output
/// files, as POV-Ray checks them.
///
/// povrs's own file-rule flags (`--allow-write DIR`, `--allow-read DIR`,
/// `--allow-shellout`, `--io-restrictions LEVEL`, `--povray-conf FILE`) may stand
/// anywhere among the arguments.
pub fn run_pov_style(args: &[String]) -> Result<(), Error> {
    let (flags, args) = AccessFlags::take_from(args)?;
    let file_access = flags.file_access()?;
    let inv = pov_switches::parse(&args, &file_access).map_err(Error::Options)?;
    for w in &inv.warnings {
        match w.strip_prefix(pov_switches::NOTE) {
            Some(note) => eprintln!("povrs: note: {note}"),
            None => eprintln!("povrs: warning: {w}"),
        }
    }
    if inv.verbose == Some(true) {
        if let Some(ini) = &inv.default_ini {
            eprintln!("povrs: read {} first, as POV-Ray does", ini.display());
        }
        for n in &inv.notes {
            let n = n.strip_prefix(pov_switches::NOTE).unwrap_or(n);
            eprintln!("povrs: note: {n}");
        }
    }
    let Some(input) = inv.input.clone() else {
        return Err(Error::Options(
            "no scene file given (use +Iscene.pov or name the file)".into(),
        ));
    };
    let verbosity = match inv.verbose {
        Some(false) => Verbosity::Quiet,
        Some(true) => Verbosity::Verbose,
        None => Verbosity::Normal,
    };
    let options = RenderOptions {
        file_access,
        echo_debug: verbosity != Verbosity::Quiet,
        ..inv.options.clone()
    };
    let run = FrameRun {
        scene: &input,
        output: inv.output.as_deref(),
        literal_output: false,
        write_file: inv.write_file,
        check_output: true,
        continue_trace: inv.continue_trace,
        shard: None,
        shellouts: Some(&inv.shellouts),
        verbosity,
    };
    run.render(&options, &inv.animation)
}

/// Renders `scene` and writes the PNG to `output` (nothing when `None`), with a progress
/// bar on a terminal for renders longer than a second and statistics when verbose.
pub fn render_to_file(
    scene: &Path,
    output: Option<&Path>,
    options: &RenderOptions,
    verbosity: Verbosity,
) -> Result<(), Error> {
    options.validate()?;
    let start = Instant::now();
    // Parsing and the scene build use the requested thread count too.
    let loaded = crate::render::in_pool(options, || crate::load_file(scene, options))?;
    for w in &loaded.warnings {
        eprintln!("povrs: {w}");
        eprintln!("{}", w.snippet());
    }
    let parse = start.elapsed();
    let area = options.area()?;
    if area.is_empty() {
        eprintln!(
            "povrs: warning: the partial render's start is after its end: nothing is \
             rendered and the image is all black, as in POV-Ray"
        );
    }
    let pixels = u64::from(area.width()) * u64::from(area.height());
    let progress = Progress::new(pixels, verbosity != Verbosity::Quiet);
    let rendered = crate::render_scene_file_with(&loaded.scene, options, &|n| progress.advance(n));
    progress.finish();
    let (bytes, stats) = rendered?;
    let total = start.elapsed();
    if let Some(out) = output {
        if is_stdout(out) {
            use std::io::Write;
            let mut stdout = std::io::stdout().lock();
            stdout
                .write_all(&bytes)
                .and_then(|()| stdout.flush())
                .map_err(|e| {
                    Error::Options(format!("cannot write the image to standard output: {e}"))
                })?;
        } else {
            crate::image_out::write_atomic(out, &bytes).map_err(|e| {
                Error::Options(format!("cannot write the image to {}: {e}", out.display()))
            })?;
        }
        if verbosity != Verbosity::Quiet {
            eprintln!(
                "povrs: wrote {} ({}x{}, parse {:.3}s, render {:.3}s)",
                out.display(),
                options.width,
                options.height,
                parse.as_secs_f64(),
                (total - parse).as_secs_f64()
            );
        }
    }
    if verbosity == Verbosity::Verbose {
        eprintln!("povrs: {}", options.file_access.summary());
        let timings = Timings {
            parse,
            render: stats,
            threads: options.threads.unwrap_or_else(rayon::current_num_threads),
        };
        eprintln!("{}", statistics(options.width, options.height, &timings));
    }
    Ok(())
}

/// Runs `povrs lecture`: the lecture's series into a folder, one line per image.
pub fn run_lecture(a: LectureArgs) -> Result<(), Error> {
    let out = &a.out;
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let options = RenderOptions {
        threads: a.threads,
        ..crate::lecture::options()
    };
    for s in crate::lecture::SCENES {
        let start = Instant::now();
        let options = RenderOptions {
            shading: s.shading,
            ..options.clone()
        };
        let image = crate::render_source(s.path, s.source, &options)?;
        let path = out.join(format!("{}.png", s.name));
        let bytes =
            crate::image_out::png_bytes(&image).map_err(|e| Error::Encode(e.to_string()))?;
        crate::image_out::write_atomic(&path, &bytes).map_err(|e| Error::io(&path, e))?;
        println!(
            "{}  {:<38} {}x{} +A{} in {:.2}s",
            path.display(),
            s.caption,
            options.width,
            options.height,
            options.antialias.map_or(0.0, |a| a.threshold),
            start.elapsed().as_secs_f64()
        );
    }
    Ok(())
}

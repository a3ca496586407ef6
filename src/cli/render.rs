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
    /// Let ini files run shell commands (`[Shellout Security] allowed`).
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
    /// Print nothing but errors (POV-Ray -V).
    #[arg(short, long, conflicts_with = "verbose")]
    pub quiet: bool,
    /// Print render statistics: times, rays, samples per pixel (POV-Ray +V).
    #[arg(short, long)]
    pub verbose: bool,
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

/// The file rules of `povrs render`: the installed `povray.conf` files (Debian's shipped
/// rules when there are none) with the command line's changes.
fn file_access_of(a: &RenderArgs) -> Result<crate::file_access::FileAccess, Error> {
    use crate::file_access::{FileAccess, IoRestriction};
    let mut access = match &a.povray_conf {
        Some(f) => {
            let text = std::fs::read_to_string(f).map_err(|e| Error::io(f, e))?;
            let cwd = std::env::current_dir().map_err(|e| Error::io(Path::new("."), e))?;
            FileAccess::parse(&text, &f.display().to_string(), &cwd)
        }
        None => FileAccess::load(),
    };
    if let Some(level) = a
        .io_restrictions
        .as_deref()
        .and_then(IoRestriction::from_name)
    {
        access.restriction = level;
        access.origin = format!("--io-restrictions {}", level.name());
    }
    for d in &a.allow_read {
        access.permit(d, false);
    }
    for d in &a.allow_write {
        access.permit(d, true);
    }
    if a.allow_shellout {
        access.shellout = true;
    }
    Ok(access)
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
        library_paths: a.library_paths,
        shading: a.shading.into(),
        max_pixels: a.max_pixels,
        max_file_bytes: a.max_file_size,
        max_loop_iterations: a.max_loop_iterations,
        echo_debug: !a.quiet,
        system_includes: !a.no_system_includes,
        file_access,
        shard: None,
        output_format: crate::image_out::OutputFormat {
            alpha: a.alpha,
            ..a.format
        },
        declares: a.declare,
    };
    if let Some(w) = options.output_format.ignored_alpha()
        && !a.quiet
    {
        eprintln!("povrs: warning: {w}");
    }
    let options = RenderOptions {
        shard: a
            .shard
            .map(|s| shard_band(s, &a.scene, &options))
            .transpose()?,
        ..options
    };
    let output = a
        .output
        .unwrap_or_else(|| a.scene.with_extension(a.format.extension()));
    let verbosity = if a.quiet {
        Verbosity::Quiet
    } else if a.verbose {
        Verbosity::Verbose
    } else {
        Verbosity::Normal
    };
    render_to_file(&a.scene, Some(&output), &options, verbosity)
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
        "{}x{} {:?} {:?}",
        options.width, options.height, options.antialias, options.shading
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
/// installed `povray.conf` rules, as the scene's include files do.
pub fn run_pov_style(args: &[String]) -> Result<(), Error> {
    let file_access = crate::file_access::FileAccess::load();
    let inv = pov_switches::parse(args, &file_access).map_err(Error::Options)?;
    for w in &inv.warnings {
        eprintln!("povrs: warning: {w}");
    }
    let Some(input) = inv.input.clone() else {
        return Err(Error::Options(
            "no scene file given (use +Iscene.pov or name the file)".into(),
        ));
    };
    let output = inv.write_file.then(|| {
        inv.output
            .clone()
            .unwrap_or_else(|| input.with_extension(inv.options.output_format.extension()))
    });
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
    render_to_file(&input, output.as_deref(), &options, verbosity)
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
    let pixels = u64::from(options.width) * u64::from(options.height);
    let progress = Progress::new(pixels, verbosity != Verbosity::Quiet);
    let rendered = crate::render_scene_file_with(&loaded.scene, options, &|n| progress.advance(n));
    progress.finish();
    let (bytes, stats) = rendered?;
    let total = start.elapsed();
    if let Some(out) = output {
        crate::image_out::write_atomic(out, &bytes).map_err(|e| {
            Error::Options(format!("cannot write the image to {}: {e}", out.display()))
        })?;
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

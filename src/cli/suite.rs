//! `povrs suite`: POV-Ray's own example scenes as a scoreboard. Every still of the
//! examples folder, and the first, middle and last frame of every animation (see
//! [`scenes`] for the rule), is rendered by POV-Ray (cached, or taken from the committed
//! renders in `reference/suite/`) and by povrs, each in its own process with a time limit,
//! at 160×120 without anti-aliasing; the two images are compared with the metrics of
//! `povrs check`, and every scene gets a status and, when povrs stops, the reason. The run
//! writes a results table, a one-glance summary with the histogram of what stops povrs, and
//! the HTML report of `povrs check`.
//!
//! A frame is rendered as POV-Ray runs the animation's ini, by both renderers with the same
//! POV-Ray command line: `ANIMATION.ini <the suite's switches> +I<scene> +O<png> +SFN
//! +EFN`. The suite's switches come after the ini, so that its size, anti-aliasing (off),
//! threads, format and output win over the ini's `Width`, `Antialias=On`,
//! `Output_File_Type` and `Output_File_Name`, as for a still; the ini's other keys
//! (`Declare`, clocks, `Cyclic_Animation`) hold for both. `+SFN +EFN` leave only frame N,
//! with the clock the whole animation gives it. An animation whose scene reads its earlier
//! frames' images (`desk.pov`) renders its frames from the first up to N, into the working
//! folder under the scene's name, as POV-Ray's run of the whole animation leaves them.
//!
//! Each renderer runs with the scene's folder as its working folder and as a `+L` library
//! folder, beside the standard include folder. The folder is a fresh copy under `/tmp`
//! for every render: some examples write files beside themselves (the mesh-camera demos
//! write the mesh they then include, `language/fileio` writes a text file), which would
//! change the installed examples, the cache keys and the next scene's input; and Debian's
//! `povray.conf` lets POV-Ray write only under `/tmp` and in its working folder.

pub mod cache;
pub mod classify;
pub mod process;
pub mod scenes;
pub mod summary;
pub mod table;

use std::collections::HashMap;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use clap::Args;

use super::scratch::Scratch;
use image::RgbImage;

use self::cache::{Cache, PovrayStatus, Record};
use self::classify::{Status, Verdict};
use self::scenes::Scene;
use self::table::{Counts, Reference, Row};
use super::compare::read_rgb;
use crate::Error;
use crate::compare::{Metrics, compare, format_psnr};

/// Where Debian's `povray-examples` installs POV-Ray's example scenes.
pub const DEFAULT_EXAMPLES: &str = "/usr/share/doc/povray/examples";
/// Where Debian's `povray-includes` installs the standard include files.
pub const DEFAULT_INCLUDE: &str = "/usr/share/povray-3.7/include";
/// The committed POV-Ray renders, relative to the project folder.
pub const REFERENCE_DIR: &str = "reference/suite";
/// The committed results table, relative to the project folder.
pub const RESULTS_FILE: &str = "reference/suite/results.tsv";
/// The committed floor, relative to the project folder.
pub const FLOOR_FILE: &str = "reference/suite/floor.txt";
/// Image width of the suite.
pub const WIDTH: u32 = 160;
/// Image height of the suite.
pub const HEIGHT: u32 = 120;
/// The size and anti-aliasing as the tables describe them.
pub const SIZE_TEXT: &str = "160x120, no anti-aliasing";
/// POV-Ray's switches that shape the image (part of the cache key); the folders follow.
pub const POVRAY_SWITCHES: [&str; 6] = ["-D", "-A", "+W160", "+H120", "+WT1", "+FN8"];

/// Arguments of `povrs suite`.
#[derive(Args, Debug, Clone)]
pub struct SuiteArgs {
    /// The examples folder.
    #[arg(default_value = DEFAULT_EXAMPLES)]
    pub dir: PathBuf,
    /// The `povray` to render with.
    #[arg(long, value_name = "PATH", default_value = "povray")]
    pub povray: PathBuf,
    /// The standard include folder, passed to both renderers as `+L`.
    #[arg(long, value_name = "DIR", default_value = DEFAULT_INCLUDE)]
    pub include: PathBuf,
    /// Cache of POV-Ray's renders (default: `$XDG_CACHE_HOME/povrs/suite`, else
    /// `target/suite-cache`).
    #[arg(long, value_name = "DIR")]
    pub cache: Option<PathBuf>,
    /// Take POV-Ray's images from this folder of committed renders (`reference/suite`)
    /// instead of running POV-Ray.
    #[arg(long, value_name = "DIR", conflicts_with = "refresh_reference")]
    pub reference: Option<PathBuf>,
    /// Render POV-Ray only (cached) and rewrite the committed renders in
    /// `ROOT/reference/suite/` (PNGs and povray.tsv).
    #[arg(long)]
    pub refresh_reference: bool,
    /// With POV-Ray rendering now: fail (exit status 1) when its images or outcomes differ
    /// from the committed ones in `ROOT/reference/suite/`.
    #[arg(long, conflicts_with = "reference")]
    pub check_reference: bool,
    /// Rewrite the suite block of `ROOT/README.md` from the committed results
    /// (`ROOT/reference/suite/results.tsv`) and render nothing.
    #[arg(long)]
    pub readme: bool,
    /// Fail (exit status 1) when a count is below this floor file's
    /// (`reference/suite/floor.txt`).
    #[arg(long, value_name = "FILE")]
    pub floor: Option<PathBuf>,
    /// Output folder: results.tsv, summary.txt, the report in report/.
    #[arg(long, value_name = "DIR", default_value = "target/suite")]
    pub out: PathBuf,
    /// Also write the results table here (`reference/suite/results.tsv` to commit it).
    #[arg(long, value_name = "FILE")]
    pub results: Option<PathBuf>,
    /// Project folder holding README.md and reference/.
    #[arg(long, value_name = "DIR", default_value = ".")]
    pub root: PathBuf,
    /// Time limit per scene and renderer, in seconds.
    #[arg(long, value_name = "SECONDS", default_value_t = 120.0)]
    pub timeout: f64,
    /// Scenes rendered at once (each renderer on one thread); default: the number of cores.
    #[arg(long, short = 'j')]
    pub jobs: Option<usize>,
    /// Only scenes whose name contains one of these (repeatable).
    #[arg(long, value_name = "TEXT")]
    pub only: Vec<String>,
    /// Write no HTML report.
    #[arg(long)]
    pub no_report: bool,
    /// Print only the summary, not a line per scene.
    #[arg(long, short = 'q')]
    pub quiet: bool,
}

/// What the suite found for one scene.
#[derive(Debug, Clone)]
pub struct SceneRun {
    /// The scene.
    pub scene: Scene,
    /// Its cache key.
    pub key: u64,
    /// POV-Ray's outcome.
    pub povray: PovrayRun,
    /// povrs's, when POV-Ray rendered the scene and povrs was asked to render it.
    pub povrs: Option<PovrsRun>,
    /// povrs's image against POV-Ray's.
    pub metrics: Option<Metrics>,
}

/// POV-Ray's outcome for a scene.
#[derive(Debug, Clone)]
pub struct PovrayRun {
    /// How it ended.
    pub status: PovrayStatus,
    /// Its wall-clock seconds (as measured when the image was made).
    pub seconds: f64,
    /// Its reason, for a failure.
    pub message: String,
    /// The image, byte for byte as POV-Ray wrote it.
    pub png: Option<PathBuf>,
    /// Whether it came from the cache or the committed renders rather than a render now.
    pub stored: bool,
    /// Notes: a stale or missing committed render.
    pub notes: Vec<String>,
}

/// povrs's outcome for a scene.
#[derive(Debug, Clone)]
pub struct PovrsRun {
    /// The status and reason.
    pub verdict: Verdict,
    /// Wall-clock seconds of the `povrs render` process.
    pub seconds: f64,
    /// The image when it rendered.
    pub image: Option<RgbImage>,
}

impl SceneRun {
    /// The scene's line of the results table.
    pub fn row(&self) -> Row {
        let p = &self.povray;
        let mut row = match p.status {
            PovrayStatus::Failed => Row {
                message: p.message.clone(),
                ..Row::new(&self.scene.name, Status::PovrayFailed, &p.message)
            },
            PovrayStatus::Timeout => Row::new(
                &self.scene.name,
                Status::PovrayTimeout,
                &format!("ran longer than {:.0} s", p.seconds),
            ),
            PovrayStatus::Rendered => match &self.povrs {
                Some(r) => Row {
                    message: r.verdict.message.clone(),
                    povrs_seconds: Some(r.seconds),
                    ..Row::new(&self.scene.name, r.verdict.status, &r.verdict.reason)
                },
                None => Row::new(
                    &self.scene.name,
                    Status::RenderError,
                    "not rendered by povrs",
                ),
            },
        };
        row.povray_seconds = Some(p.seconds);
        if let Some(m) = &self.metrics {
            row.psnr = Some(m.psnr);
            row.within2 = Some(m.within2);
            row.max_diff = Some(m.max_diff);
        }
        row
    }
}

/// Copies the regular files directly in `from` into a new folder `to`.
fn copy_folder(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for e in std::fs::read_dir(from)? {
        let e = e?;
        if e.file_type()?.is_file() {
            std::fs::copy(e.path(), to.join(e.file_name()))?;
        }
    }
    Ok(())
}

/// The first line of `povray --version` that names POV-Ray.
pub fn povray_banner(povray: &Path) -> Result<String, Error> {
    super::povray::banner(povray).map_err(|e| {
        Error::Options(format!(
            "cannot run {} (install POV-Ray, or use --reference {REFERENCE_DIR}): {e}",
            povray.display()
        ))
    })
}

/// Where POV-Ray's images come from.
enum Source {
    /// Rendered now (or found in the cache).
    Live { povray: PathBuf, cache: Cache },
    /// The committed renders.
    Committed {
        dir: PathBuf,
        refs: HashMap<String, Reference>,
    },
}

/// Everything the workers share.
struct Plan {
    source: Source,
    banner: String,
    include: PathBuf,
    timeout: f64,
    povrs_too: bool,
    scratch: PathBuf,
    povrs_exe: PathBuf,
}

/// The committed render of `scene` in `dir`: the scene's path with `.png` for a still
/// (`a/b.pov` → `a/b.png`), with `@frameN.png` for a frame (`a/b.pov@frame10` →
/// `a/b@frame10.png`).
pub fn reference_png(dir: &Path, scene: &str) -> PathBuf {
    match scenes::split_frame_name(scene) {
        (path, Some(n)) => {
            let stem = Path::new(path).with_extension("");
            dir.join(format!(
                "{}{}{n}.png",
                stem.to_string_lossy(),
                scenes::FRAME_MARK
            ))
        }
        (path, None) => dir.join(Path::new(path).with_extension("png")),
    }
}

/// The switches of a frame's command line that come before the suite's (the ini that
/// drives the animation) and after them (`+SFN +EFN`; `+SF` the animation's first frame
/// when the frame shows earlier ones), for POV-Ray and povrs alike; none for a still.
pub fn frame_switches(scene: &Scene) -> (Vec<String>, Vec<String>) {
    match &scene.frame {
        Some(f) => (
            vec![f.ini.clone()],
            vec![format!("+SF{}", f.first), format!("+EF{}", f.number)],
        ),
        None => (vec![], vec![]),
    }
}

/// Where a render's image is found.
enum Written {
    /// At this path.
    At(PathBuf),
    /// The one PNG in this folder.
    OnlyPngIn(PathBuf),
}

impl Written {
    /// The image's path, if there is one.
    fn path(&self) -> Option<PathBuf> {
        match self {
            Written::At(p) => Some(p.clone()),
            Written::OnlyPngIn(dir) => {
                let pngs: Vec<PathBuf> = std::fs::read_dir(dir)
                    .ok()?
                    .flatten()
                    .map(|e| e.path())
                    .filter(|p| p.extension().is_some_and(|x| x == "png"))
                    .collect();
                match pngs.as_slice() {
                    [one] => Some(one.clone()),
                    _ => None,
                }
            }
        }
    }
}

/// The `+O` of a render of `scene` in `work` meant for `out`, and where its image will
/// be: `out` itself for a still. A frame goes to a fresh folder beside `out` (`out`
/// without its extension), where the renderer numbers it; a frame rendered after the
/// earlier ones goes into `work` under the scene's own name, where the scene reads the
/// earlier frames' images, and is found under the name POV-Ray numbers it with.
fn output_target(scene: &Scene, out: &Path, work: &Path) -> std::io::Result<(PathBuf, Written)> {
    match &scene.frame {
        None => Ok((out.to_path_buf(), Written::At(out.to_path_buf()))),
        Some(f) if f.chained() => {
            let target = work.join(Path::new(&scene.file_name()).with_extension("png"));
            let image = crate::animation::output_path(
                Some(&target),
                &scene.path,
                ".png",
                Some((f.number, f.digits)),
            );
            Ok((target, Written::At(image)))
        }
        Some(_) => {
            let dir = out.with_extension("");
            std::fs::create_dir_all(&dir)?;
            Ok((
                dir.join(out.file_name().unwrap_or_default()),
                Written::OnlyPngIn(dir),
            ))
        }
    }
}

/// POV-Ray's command line for `scene` in `work`, written to `target`, which POV-Ray and
/// povrs (for a frame) are both given: a frame's ini first, the suite's switches, the
/// folders, the scene and output, then the frame's subset.
fn pov_command_line(cmd: &mut Command, plan: &Plan, scene: &Scene, work: &Path, target: &Path) {
    let (before, after) = frame_switches(scene);
    cmd.args(before)
        .args(POVRAY_SWITCHES)
        .arg("-V")
        .arg(format!("+L{}", work.display()))
        .arg(format!("+L{}", plan.include.display()))
        .arg(format!("+I{}", scene.file_name()))
        .arg(format!("+O{}", target.display()))
        .args(after);
}

/// Renders `scene` with POV-Ray in `work` (a copy of its folder) into `out`.
fn render_povray(
    plan: &Plan,
    povray: &Path,
    scene: &Scene,
    work: &Path,
    out: &Path,
) -> (Record, Option<Vec<u8>>) {
    let (target, written) = match output_target(scene, out, work) {
        Ok(t) => t,
        Err(e) => {
            let message = format!("cannot make the output folder: {e}");
            return (
                Record {
                    status: PovrayStatus::Failed,
                    seconds: 0.0,
                    limit: plan.timeout,
                    message,
                },
                None,
            );
        }
    };
    let mut cmd = Command::new(povray);
    cmd.current_dir(work);
    pov_command_line(&mut cmd, plan, scene, work, &target);
    let limit = Duration::from_secs_f64(plan.timeout);
    let o = process::run(&mut cmd, limit, work.parent().unwrap_or(work));
    let seconds = o.wall.as_secs_f64();
    let record = |status, message: String| Record {
        status,
        seconds,
        limit: plan.timeout,
        message,
    };
    let written = written.path().unwrap_or(target);
    match o.exit {
        process::Exit::TimedOut => (record(PovrayStatus::Timeout, String::new()), None),
        process::Exit::Code(0) => {
            match std::fs::read(&written).map(|b| cache::strip_png_metadata(&b)) {
                Ok(Ok(bytes)) => (record(PovrayStatus::Rendered, String::new()), Some(bytes)),
                Ok(Err(e)) => (
                    record(PovrayStatus::Failed, format!("unreadable image: {e}")),
                    None,
                ),
                Err(_) => (
                    record(
                        PovrayStatus::Failed,
                        format!("no image: {}", classify::povray_failure(&o.output)),
                    ),
                    None,
                ),
            }
        }
        process::Exit::NotStarted(e) => (
            record(PovrayStatus::Failed, format!("cannot run POV-Ray: {e}")),
            None,
        ),
        _ => (
            record(PovrayStatus::Failed, classify::povray_failure(&o.output)),
            None,
        ),
    }
}

/// POV-Ray's outcome for `scene`: from the cache, the committed renders, or a render now.
fn povray_for(plan: &Plan, scene: &Scene, key: u64, work: &Path) -> PovrayRun {
    match &plan.source {
        Source::Committed { dir, refs } => {
            let Some(r) = refs.get(&scene.name) else {
                return PovrayRun {
                    status: PovrayStatus::Failed,
                    seconds: 0.0,
                    message: format!(
                        "no committed POV-Ray render in {}/povray.tsv",
                        dir.display()
                    ),
                    png: None,
                    stored: true,
                    notes: vec![],
                };
            };
            let mut notes = Vec::new();
            if r.key != cache::key_text(key) {
                notes.push(
                    "the committed render is stale: the scene, its folder or the include files \
                     differ from those it was made from (refresh it with `povrs suite \
                     --refresh-reference`)"
                        .to_string(),
                );
            }
            let png = reference_png(dir, &scene.name);
            let status = if r.status == PovrayStatus::Rendered && !png.is_file() {
                notes.push(format!("{} is missing", png.display()));
                PovrayStatus::Failed
            } else {
                r.status
            };
            PovrayRun {
                status,
                seconds: r.seconds,
                message: r.message.clone(),
                png: (status == PovrayStatus::Rendered).then_some(png),
                stored: true,
                notes,
            }
        }
        Source::Live { povray, cache } => {
            let (record, stored) = match cache.get(key, plan.timeout) {
                Some(r) => (r, true),
                None => {
                    let out = work.parent().unwrap_or(work).join("pov-ray.png");
                    let (record, bytes) = render_povray(plan, povray, scene, work, &out);
                    let mut record = record;
                    if let Err(e) = cache.put(key, &record, bytes.as_deref()) {
                        record.message = format!("{} (not cached: {e})", record.message);
                    }
                    (record, false)
                }
            };
            PovrayRun {
                status: record.status,
                seconds: record.seconds,
                message: record.message,
                png: (record.status == PovrayStatus::Rendered).then(|| cache.image_path(key)),
                stored,
                notes: vec![],
            }
        }
    }
}

/// Renders `scene` with povrs (this very binary) in `work`: a still with `povrs render`,
/// a frame with POV-Ray's own command line (the ini, POV-Ray's switches, `+SFN +EFN`).
fn povrs_for(plan: &Plan, scene: &Scene, work: &Path, reference: Option<&RgbImage>) -> PovrsRun {
    let out = work.parent().unwrap_or(work).join("povrs.png");
    let mut cmd = Command::new(&plan.povrs_exe);
    cmd.current_dir(work);
    let mut written = Written::At(out.clone());
    if scene.frame.is_some() {
        let target = match output_target(scene, &out, work) {
            Ok((target, w)) => {
                written = w;
                target
            }
            Err(e) => {
                return PovrsRun {
                    verdict: Verdict {
                        status: Status::RenderError,
                        reason: "cannot make the output folder".into(),
                        message: e.to_string(),
                    },
                    seconds: 0.0,
                    image: None,
                };
            }
        };
        pov_command_line(&mut cmd, plan, scene, work, &target);
    } else {
        cmd.arg("render")
            .arg(scene.file_name())
            .arg("-o")
            .arg(&out)
            .args(["-W", &WIDTH.to_string(), "-H", &HEIGHT.to_string()])
            .args(["--threads", "1", "-q"])
            .arg("-L")
            .arg(work)
            .arg("-L")
            .arg(&plan.include);
    }
    let limit = Duration::from_secs_f64(plan.timeout);
    let mut o = process::run(&mut cmd, limit, work.parent().unwrap_or(work));
    let out = written.path().unwrap_or(out);
    // Messages name the scene's folder as the examples do, not this run's copy of it.
    let copy = work.display().to_string();
    o.output = o
        .output
        .replace(&format!("{copy}/"), "")
        .replace(&copy, ".");
    let mut image = None;
    let check = if o.exit.success() {
        match read_rgb(&out) {
            Ok(img) if img.dimensions() != (WIDTH, HEIGHT) => Err(format!(
                "image size {}x{}, expected {WIDTH}x{HEIGHT}",
                img.width(),
                img.height()
            )),
            Ok(img) => {
                if let Some(r) = reference
                    && r.dimensions() != img.dimensions()
                {
                    Err(format!(
                        "POV-Ray's image is {}x{}, povrs's {}x{}",
                        r.width(),
                        r.height(),
                        img.width(),
                        img.height()
                    ))
                } else {
                    image = Some(img);
                    Ok(())
                }
            }
            Err(e) => Err(format!("no readable image: {e}")),
        }
    } else {
        Err("failed".into())
    };
    let verdict = classify::classify(&o.exit, &o.output, check, plan.timeout);
    PovrsRun {
        verdict,
        seconds: o.wall.as_secs_f64(),
        image: image.filter(|_| o.exit.success()),
    }
}

/// Runs POV-Ray and povrs on one scene.
fn run_scene(plan: &Plan, index: usize, scene: &Scene, key: u64) -> SceneRun {
    let base = plan.scratch.join(index.to_string());
    let work = base.join("scene");
    let copied = copy_folder(scene.dir(), &work);
    let mut run = SceneRun {
        scene: scene.clone(),
        key,
        povray: PovrayRun {
            status: PovrayStatus::Failed,
            seconds: 0.0,
            message: String::new(),
            png: None,
            stored: false,
            notes: vec![],
        },
        povrs: None,
        metrics: None,
    };
    if let Err(e) = copied {
        run.povray.message = format!("cannot copy {}: {e}", scene.dir().display());
        let _ = std::fs::remove_dir_all(&base);
        return run;
    }
    run.povray = povray_for(plan, scene, key, &work);
    if run.povray.status == PovrayStatus::Rendered && plan.povrs_too {
        // Fresh folder for povrs: POV-Ray may have written files into this one.
        let _ = std::fs::remove_dir_all(&work);
        let reference = run.povray.png.as_deref().map(read_rgb);
        match reference {
            Some(Ok(reference)) => {
                let povrs = match copy_folder(scene.dir(), &work) {
                    Ok(()) => povrs_for(plan, scene, &work, Some(&reference)),
                    Err(e) => PovrsRun {
                        verdict: Verdict {
                            status: Status::RenderError,
                            reason: "cannot copy the scene's folder".into(),
                            message: e.to_string(),
                        },
                        seconds: 0.0,
                        image: None,
                    },
                };
                if let Some(img) = &povrs.image {
                    run.metrics = compare(&reference, img).ok();
                }
                run.povrs = Some(povrs);
            }
            Some(Err(e)) => {
                run.povray.status = PovrayStatus::Failed;
                run.povray.message = format!("POV-Ray's image is unreadable: {e}");
            }
            None => {}
        }
    }
    let _ = std::fs::remove_dir_all(&base);
    run
}

/// One progress line.
fn progress_line(done: usize, total: usize, r: &SceneRun) -> String {
    let p = &r.povray;
    let pov = format!(
        "POV-Ray {} {:.2}s{}",
        p.status.as_str(),
        p.seconds,
        if p.stored { " (stored)" } else { "" }
    );
    let povrs = match (&r.povrs, &r.metrics) {
        (Some(v), Some(m)) => format!(
            "povrs rendered {:.2}s, PSNR {} dB, within2 {:.1} %, max diff {}",
            v.seconds,
            format_psnr(m.psnr),
            m.within2,
            m.max_diff
        ),
        (Some(v), None) => format!(
            "povrs {} {:.2}s: {}",
            v.verdict.status.as_str(),
            v.seconds,
            v.verdict.reason
        ),
        (None, _) => String::new(),
    };
    let width = total.to_string().len();
    format!(
        "[{done:>width$}/{total}] {:<48} {pov:<32} {povrs}",
        r.scene.name
    )
}

/// The rows of every scene found, animations included, in name order.
pub fn rows_of(runs: &[SceneRun], animations: &[scenes::Animation]) -> Vec<Row> {
    let mut rows: Vec<Row> = runs.iter().map(SceneRun::row).collect();
    rows.extend(
        animations
            .iter()
            .map(|a| Row::new(&a.scene.name, Status::Animation, &a.why)),
    );
    rows.sort_by(|a, b| a.scene.cmp(&b.scene));
    rows
}

/// Today's date (UTC), `YYYY-MM-DD`.
fn today() -> String {
    super::report::now_utc().chars().take(10).collect()
}

/// Writes `text` to `path`, creating its folder.
fn write_text(path: &Path, text: &str) -> Result<(), Error> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    crate::image_out::write_atomic(path, text.as_bytes()).map_err(|e| Error::io(path, e))
}

/// Runs `povrs suite --readme`: rewrites README.md's suite block from the committed
/// results.
pub fn run_readme(root: &Path) -> Result<(), Error> {
    let results_path = root.join(RESULTS_FILE);
    let results =
        std::fs::read_to_string(&results_path).map_err(|e| Error::io(&results_path, e))?;
    let rows = table::read_results(&results)
        .map_err(|e| Error::Options(format!("{}: {e}", results_path.display())))?;
    let block = summary::readme_block(&results, RESULTS_FILE, &rows);
    let readme_path = root.join("README.md");
    let readme = std::fs::read_to_string(&readme_path).map_err(|e| Error::io(&readme_path, e))?;
    let new = summary::replace_block(&readme, &block).map_err(Error::Options)?;
    if new == readme {
        println!("{}: the suite block is up to date", readme_path.display());
    } else {
        write_text(&readme_path, &new)?;
        println!("{}: rewrote the suite block", readme_path.display());
    }
    Ok(())
}

/// Reads `DIR/povray.tsv`: the committed renders and the banner of the POV-Ray that made
/// them.
fn read_committed(dir: &Path) -> Result<(String, HashMap<String, Reference>), Error> {
    let path = dir.join("povray.tsv");
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
    let refs = table::read_references(&text)
        .map_err(|e| Error::Options(format!("{}: {e}", path.display())))?;
    let banner = table::comment(&text, "povray").unwrap_or_default();
    Ok((
        banner,
        refs.into_iter().map(|r| (r.scene.clone(), r)).collect(),
    ))
}

/// Rewrites the committed renders in `dir` from `runs`: each rendered scene's PNG (byte for
/// byte as POV-Ray wrote it), `povray.tsv`, and no PNG of a scene no longer rendered.
fn write_committed(
    dir: &Path,
    banner: &str,
    examples: &Path,
    runs: &[SceneRun],
) -> Result<(), Error> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let mut keep = std::collections::HashSet::new();
    let mut refs = Vec::new();
    for r in runs {
        if let Some(png) = &r.povray.png {
            let to = reference_png(dir, &r.scene.name);
            if let Some(parent) = to.parent() {
                std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
            }
            let bytes = std::fs::read(png).map_err(|e| Error::io(png, e))?;
            let bytes = cache::strip_png_metadata(&bytes)
                .map_err(|e| Error::Options(format!("{}: {e}", png.display())))?;
            if std::fs::read(&to).ok().as_deref() != Some(bytes.as_slice()) {
                crate::image_out::write_atomic(&to, &bytes).map_err(|e| Error::io(&to, e))?;
            }
            keep.insert(to);
        }
        refs.push(Reference {
            scene: r.scene.name.clone(),
            status: r.povray.status,
            seconds: r.povray.seconds,
            key: cache::key_text(r.key),
            message: r.povray.message.clone(),
        });
    }
    // Old PNGs of scenes that POV-Ray no longer renders (or that are gone).
    fn old_pngs(d: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                old_pngs(&p, out);
            } else if p.extension().is_some_and(|x| x == "png") {
                out.push(p);
            }
        }
    }
    let mut pngs = Vec::new();
    old_pngs(dir, &mut pngs);
    for p in pngs.iter().filter(|p| !keep.contains(*p)) {
        std::fs::remove_file(p).map_err(|e| Error::io(p, e))?;
    }
    let text = table::write_references(
        &[
            "POV-Ray's renders of its example scenes, made by `povrs suite --refresh-reference`; never povrs's output".into(),
            format!("povray: {banner}"),
            format!("size: {SIZE_TEXT}"),
            format!("switches: {} +L<scene folder> +L<include folder>", POVRAY_SWITCHES.join(" ")),
            "frames: SCENE@frameN is frame N of an animation, rendered as <ini> <switches> +SFN +EFN".into(),
            format!("examples: {}", examples.display()),
            format!("date: {}", today()),
        ],
        &refs,
    );
    write_text(&dir.join("povray.tsv"), &text)
}

/// How fresh POV-Ray renders compare with the committed ones: the scenes that differ, with
/// why.
/// A difference is `(text, timing)`: `timing` when it is only a scene finishing on one
/// machine and running out of time on another, which the time limit makes machine-bound
/// (reported, but no failure of `--check-reference`).
fn differences_from_committed(dir: &Path, runs: &[SceneRun]) -> Result<Vec<(String, bool)>, Error> {
    let (_, refs) = read_committed(dir)?;
    let mut out = Vec::new();
    for r in runs {
        let Some(c) = refs.get(&r.scene.name) else {
            out.push((
                format!("{}: not in the committed renders", r.scene.name),
                false,
            ));
            continue;
        };
        if c.status != r.povray.status {
            let timing =
                c.status == PovrayStatus::Timeout || r.povray.status == PovrayStatus::Timeout;
            out.push((
                format!(
                    "{}: POV-Ray {} now, {} in the committed renders{}",
                    r.scene.name,
                    r.povray.status.as_str(),
                    c.status.as_str(),
                    if timing {
                        " (a matter of the time limit: not counted as a difference)"
                    } else {
                        ""
                    }
                ),
                timing,
            ));
        } else if let Some(png) = &r.povray.png {
            let bytes = |p: &Path| {
                std::fs::read(p)
                    .ok()
                    .and_then(|b| cache::strip_png_metadata(&b).ok())
            };
            let committed = bytes(&reference_png(dir, &r.scene.name));
            if committed.is_none() || committed != bytes(png) {
                out.push((
                    format!(
                        "{}: POV-Ray's image differs from the committed one",
                        r.scene.name
                    ),
                    false,
                ));
            }
        }
    }
    Ok(out)
}

/// A notice naming the scenes whose status or reason differs from the committed results
/// table at `path` (empty when none does, or there is no such table).
fn differences_from_results(path: &Path, rows: &[Row]) -> String {
    let Ok(committed) = std::fs::read_to_string(path) else {
        return String::new();
    };
    let Ok(committed) = table::read_results(&committed) else {
        return format!("\n{} cannot be read as a results table.\n", path.display());
    };
    let before: HashMap<&str, &Row> = committed.iter().map(|r| (r.scene.as_str(), r)).collect();
    let mut changed = Vec::new();
    for r in rows {
        match before.get(r.scene.as_str()) {
            Some(b) if b.status == r.status && b.reason == r.reason => {}
            Some(b) => changed.push(format!(
                "{}: {} ({}) in the committed results, now {} ({})",
                r.scene,
                b.status.as_str(),
                b.reason,
                r.status.as_str(),
                r.reason
            )),
            None => changed.push(format!("{}: not in the committed results", r.scene)),
        }
    }
    let now: std::collections::HashSet<&str> = rows.iter().map(|r| r.scene.as_str()).collect();
    for b in &committed {
        if !now.contains(b.scene.as_str()) {
            changed.push(format!(
                "{}: in the committed results, not found now",
                b.scene
            ));
        }
    }
    if changed.is_empty() {
        return format!(
            "\nEvery scene's status and reason are those of {}.\n",
            path.display()
        );
    }
    let mut s = format!(
        "\n{} scenes differ from {} (commit the new figures with `povrs suite --reference \
         {REFERENCE_DIR} --results {RESULTS_FILE}` then `povrs suite --readme`):\n",
        changed.len(),
        path.display()
    );
    for c in &changed {
        s.push_str(&format!("  {c}\n"));
    }
    s
}

/// `args` with every path made absolute: the renderers run in other folders. A `povray`
/// without a `/` stays a name to look up on the `PATH`.
fn absolute_paths(mut args: SuiteArgs) -> Result<SuiteArgs, Error> {
    let abs = |p: &Path| std::path::absolute(p).map_err(|e| Error::io(p, e));
    args.dir = abs(&args.dir)?;
    args.include = abs(&args.include)?;
    args.out = abs(&args.out)?;
    args.root = abs(&args.root)?;
    if args.povray.components().count() > 1 {
        args.povray = abs(&args.povray)?;
    }
    for p in [
        &mut args.cache,
        &mut args.reference,
        &mut args.floor,
        &mut args.results,
    ]
    .into_iter()
    .flatten()
    {
        *p = abs(p)?;
    }
    Ok(args)
}

/// Runs `povrs suite`; `Ok(true)` unless a count fell below the floor or (with
/// `--check-reference`) POV-Ray's renders differ from the committed ones.
pub fn run(args: SuiteArgs) -> Result<bool, Error> {
    let args = absolute_paths(args)?;
    if !(args.timeout.is_finite() && args.timeout > 0.0 && args.timeout <= 1e6) {
        return Err(Error::Options(format!(
            "--timeout {}: give a number of seconds above 0 (at most 1000000)",
            args.timeout
        )));
    }
    if args.readme {
        run_readme(&args.root)?;
        return Ok(true);
    }
    if args.refresh_reference && !args.only.is_empty() {
        // The committed renders cover the whole suite; a part of it would replace them.
        return Err(Error::Options(
            "--refresh-reference rewrites the whole suite's committed renders: it cannot be \
             used with --only"
                .into(),
        ));
    }
    if args.results.is_some() && !args.only.is_empty() {
        // The committed results table covers the whole suite; a part of it would replace it.
        return Err(Error::Options(
            "--results writes the whole suite's table: it cannot be used with --only".into(),
        ));
    }
    let start = Instant::now();
    let found = scenes::find(&args.dir).map_err(Error::Options)?;
    let chosen =
        |name: &str| args.only.is_empty() || args.only.iter().any(|o| name.contains(o.as_str()));
    // The stills and the frames sampled of the animations; the animations left out.
    let stills: Vec<Scene> = found
        .renders()
        .into_iter()
        .filter(|s| chosen(&s.name))
        .collect();
    let animations: Vec<scenes::Animation> = found
        .left_out()
        .into_iter()
        .filter(|a| chosen(&a.scene.name))
        .cloned()
        .collect();
    let frames = stills.iter().filter(|s| s.frame.is_some()).count();
    let animated = found
        .animations
        .iter()
        .filter(|a| !a.frames.is_empty() && chosen(&a.scene.name))
        .count();
    for o in &args.only {
        let all = found
            .renders()
            .into_iter()
            .chain(found.animations.iter().map(|a| a.scene.clone()));
        if !all.clone().any(|s| s.name.contains(o.as_str())) {
            return Err(Error::Options(format!(
                "--only {o}: no scene of {} has that in its name",
                args.dir.display()
            )));
        }
    }
    if stills.is_empty() {
        return Err(Error::Options(format!(
            "no scenes found in {}{}",
            args.dir.display(),
            if args.only.is_empty() {
                ""
            } else {
                " matching --only"
            }
        )));
    }
    let (source, banner) = match &args.reference {
        Some(dir) => {
            let (banner, refs) = read_committed(dir)?;
            (
                Source::Committed {
                    dir: dir.clone(),
                    refs,
                },
                banner,
            )
        }
        None => {
            let banner = povray_banner(&args.povray)?;
            let cache = Cache {
                dir: args.cache.clone().unwrap_or_else(Cache::default_dir),
            };
            (
                Source::Live {
                    povray: args.povray.clone(),
                    cache,
                },
                banner,
            )
        }
    };
    let include_digest = cache::folder_digest(&args.include);
    let switches = POVRAY_SWITCHES.join(" ");
    let mut folder_digests: HashMap<PathBuf, u64> = HashMap::new();
    let mut keys = Vec::with_capacity(stills.len());
    for s in &stills {
        let folder = *folder_digests
            .entry(s.dir().to_path_buf())
            .or_insert_with(|| cache::folder_digest(s.dir()));
        let bytes = std::fs::read(&s.path).map_err(|e| Error::io(&s.path, e))?;
        // A frame's key adds the ini before the switches and the frame after them.
        let switches = match &s.frame {
            Some(f) => format!("{} | {switches} | +SF{} +EF{}", f.ini, f.first, f.number),
            None => switches.clone(),
        };
        keys.push(cache::key(
            &banner,
            &switches,
            &s.file_name(),
            &bytes,
            folder,
            include_digest,
        ));
    }
    // Longest first (as far as the committed times tell), so that the last scenes running
    // alone are short ones.
    let committed_times: HashMap<String, f64> = read_committed(&args.root.join(REFERENCE_DIR))
        .map(|(_, r)| r.into_iter().map(|(k, v)| (k, v.seconds)).collect())
        .unwrap_or_default();
    let mut order: Vec<usize> = (0..stills.len()).collect();
    order.sort_by(|&a, &b| {
        let t = |i: usize| committed_times.get(&stills[i].name).copied().unwrap_or(0.0);
        t(b).total_cmp(&t(a)).then(a.cmp(&b))
    });
    let scratch = Scratch::new("suite")?;
    let povrs_exe = std::env::current_exe()
        .map_err(|e| Error::Options(format!("cannot find the povrs binary: {e}")))?;
    let plan = Plan {
        source,
        banner: banner.clone(),
        include: args.include.clone(),
        timeout: args.timeout,
        povrs_too: !args.refresh_reference,
        scratch: scratch.0.clone(),
        povrs_exe,
    };
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get()))
        .clamp(1, stills.len());
    match &plan.source {
        Source::Live { povray, cache } => println!(
            "povrs suite: {} scenes of {} ({frames} frames of {animated} animations among them, {} animations left out), {jobs} at a time; POV-Ray: {} ({}), cache {}",
            stills.len(),
            args.dir.display(),
            animations.len(),
            povray.display(),
            plan.banner,
            cache.dir.display()
        ),
        Source::Committed { dir, .. } => println!(
            "povrs suite: {} scenes of {} ({frames} frames of {animated} animations among them, {} animations left out), {jobs} at a time; POV-Ray: the committed renders in {} ({})",
            stills.len(),
            args.dir.display(),
            animations.len(),
            dir.display(),
            plan.banner
        ),
    }
    let next = AtomicUsize::new(0);
    let (tx, rx) = mpsc::channel::<(usize, SceneRun)>();
    let mut slots: Vec<Option<SceneRun>> = vec![None; stills.len()];
    let show = !args.quiet;
    std::thread::scope(|s| {
        for _ in 0..jobs {
            let tx = tx.clone();
            let (plan, next, order, stills, keys) = (&plan, &next, &order, &stills, &keys);
            s.spawn(move || {
                loop {
                    let n = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&i) = order.get(n) else { break };
                    let run = run_scene(plan, i, &stills[i], keys[i]);
                    if tx.send((i, run)).is_err() {
                        break;
                    }
                }
            });
        }
        drop(tx);
        let mut done = 0;
        let terminal = std::io::stdout().is_terminal();
        for (i, run) in rx {
            done += 1;
            if show {
                println!("{}", progress_line(done, stills.len(), &run));
                for n in &run.povray.notes {
                    println!("    {n}");
                }
            } else if terminal {
                eprint!("\r{done}/{}", stills.len());
            }
            slots[i] = Some(run);
        }
        if !show && terminal {
            eprintln!();
        }
    });
    let runs: Vec<SceneRun> = slots.into_iter().flatten().collect();
    let elapsed = start.elapsed();
    let mut ok = true;

    if args.refresh_reference {
        let dir = args.root.join(REFERENCE_DIR);
        write_committed(&dir, &banner, &args.dir, &runs)?;
        let rendered = runs
            .iter()
            .filter(|r| r.povray.status == PovrayStatus::Rendered)
            .count();
        println!(
            "{}: {rendered} POV-Ray renders of {} scenes written, with povray.tsv, in {:.0} s",
            dir.display(),
            runs.len(),
            elapsed.as_secs_f64()
        );
        return Ok(true);
    }

    let rows = rows_of(&runs, &animations);
    let mut comments = vec![
        "POV-Ray's example scenes rendered by POV-Ray and by povrs and compared, made by `povrs suite`".to_string(),
        format!("examples: {}", args.dir.display()),
        format!("povray: {banner}"),
        format!("size: {SIZE_TEXT}"),
        format!("date: {}", today()),
    ];
    if !args.only.is_empty() {
        comments.push(format!("only: {}", args.only.join(", ")));
    }
    // Against the committed results before --results may overwrite them.
    let changes = if args.only.is_empty() {
        differences_from_results(&args.root.join(RESULTS_FILE), &rows)
    } else {
        String::new()
    };
    let results = table::write_results(&comments, &rows);
    write_text(&args.out.join("results.tsv"), &results)?;
    if let Some(path) = &args.results {
        write_text(path, &results)?;
    }
    let mut text = summary::text(&rows);
    let stale: Vec<&str> = runs
        .iter()
        .filter(|r| !r.povray.notes.is_empty())
        .map(|r| r.scene.name.as_str())
        .collect();
    if !stale.is_empty() {
        text.push_str(&format!(
            "\nCommitted POV-Ray renders stale or missing for {} scenes: {}\n",
            stale.len(),
            stale.join(", ")
        ));
    }
    if let Source::Live { .. } = plan.source {
        let dir = args.root.join(REFERENCE_DIR);
        if dir.join("povray.tsv").is_file() {
            let diffs = differences_from_committed(&dir, &runs)?;
            if diffs.is_empty() {
                text.push_str(&format!(
                    "\nPOV-Ray's renders now equal the committed ones in {} byte for byte.\n",
                    dir.display()
                ));
            } else {
                text.push_str(&format!(
                    "\nPOV-Ray's renders now differ from the committed ones in {} for {} scenes \
                     (refresh them with `povrs suite --refresh-reference`):\n",
                    dir.display(),
                    diffs.len()
                ));
                for (d, _) in &diffs {
                    text.push_str(&format!("  {d}\n"));
                }
                if args.check_reference && diffs.iter().any(|(_, timing)| !timing) {
                    ok = false;
                }
            }
        } else if args.check_reference {
            return Err(Error::Options(format!(
                "{} has no povray.tsv",
                dir.display()
            )));
        }
    }
    text.push_str(&changes);
    let counts = Counts::of(&rows);
    if let Some(floor_path) = &args.floor {
        let floor_text =
            std::fs::read_to_string(floor_path).map_err(|e| Error::io(floor_path, e))?;
        let floor = table::read_floor(&floor_text)
            .map_err(|e| Error::Options(format!("{}: {e}", floor_path.display())))?;
        let below = table::below_floor(&counts, &floor);
        if below.is_empty() {
            let above: Vec<String> = counts
                .named()
                .into_iter()
                .zip(floor.named())
                .filter(|((_, a), (_, b))| a > b)
                .map(|((n, a), (_, b))| format!("{n} {a} > {b}"))
                .collect();
            text.push_str(&format!(
                "\nEvery count meets the floor of {}{}\n",
                floor_path.display(),
                if above.is_empty() {
                    ".".to_string()
                } else {
                    format!("; raise it: {}", above.join(", "))
                }
            ));
        } else {
            ok = false;
            text.push_str(&format!("\nBelow the floor of {}:\n", floor_path.display()));
            for b in &below {
                text.push_str(&format!("  {b}\n"));
            }
        }
    }
    text.push_str(&format!(
        "\n{} scenes in {:.0} s, {jobs} at a time.\n",
        runs.len(),
        elapsed.as_secs_f64()
    ));
    write_text(&args.out.join("summary.txt"), &text)?;
    println!("\n{text}");
    println!("results: {}", args.out.join("results.tsv").display());
    if !args.no_report {
        let source = match &plan.source {
            Source::Live { povray, .. } => format!(
                "rendered by <code>{}</code> ({}), one thread, cached",
                super::report::escape(&povray.display().to_string()),
                super::report::escape(&banner)
            ),
            Source::Committed { dir, .. } => format!(
                "the committed renders in <code>{}</code> ({})",
                super::report::escape(&dir.display().to_string()),
                super::report::escape(&banner)
            ),
        };
        let index = super::report::write_suite(&args.out.join("report"), &source, &runs, &rows)?;
        println!("report: {}", index.display());
    }
    Ok(ok)
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenes::FrameOf;

    fn frame(name: &str, number: i64, first: i64) -> Scene {
        Scene {
            name: scenes::frame_name(name, number),
            path: PathBuf::from("/ex").join(name),
            frame: Some(FrameOf {
                ini: "a.ini".into(),
                number,
                first,
                digits: 2,
            }),
        }
    }

    #[test]
    fn committed_renders_of_frames_are_named_by_frame() {
        let dir = Path::new("/r");
        assert_eq!(reference_png(dir, "a/b.pov"), Path::new("/r/a/b.png"));
        assert_eq!(
            reference_png(dir, "a/b.pov@frame10"),
            Path::new("/r/a/b@frame10.png")
        );
    }

    #[test]
    fn frames_run_with_the_ini_first_and_the_frame_last() {
        let still = Scene {
            name: "a/b.pov".into(),
            path: PathBuf::from("/ex/a/b.pov"),
            frame: None,
        };
        assert_eq!(frame_switches(&still), (vec![], vec![]));
        assert_eq!(
            frame_switches(&frame("a/b.pov", 10, 10)),
            (vec!["a.ini".into()], vec!["+SF10".into(), "+EF10".into()])
        );
        // A frame that shows earlier ones is rendered after them.
        assert_eq!(
            frame_switches(&frame("a/b.pov", 4, 1)).1,
            vec!["+SF1", "+EF4"]
        );
    }

    #[test]
    fn frame_outputs_are_found_where_the_renderers_write_them() {
        let base = std::env::temp_dir().join(format!("povrs-suite-out-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&base);
        let work = base.join("scene");
        std::fs::create_dir_all(&work).unwrap();
        let out = base.join("pov-ray.png");
        let still = Scene {
            name: "a/b.pov".into(),
            path: PathBuf::from("/ex/a/b.pov"),
            frame: None,
        };
        let (target, w) = output_target(&still, &out, &work).unwrap();
        assert_eq!((target.clone(), w.path()), (out.clone(), Some(out.clone())));
        // A frame: its own folder, and the one PNG written there.
        let (target, w) = output_target(&frame("a/b.pov", 10, 10), &out, &work).unwrap();
        assert_eq!(target, base.join("pov-ray/pov-ray.png"));
        assert_eq!(w.path(), None, "nothing written yet");
        std::fs::write(base.join("pov-ray/pov-ray10.png"), b"").unwrap();
        assert_eq!(w.path(), Some(base.join("pov-ray/pov-ray10.png")));
        std::fs::write(base.join("pov-ray/pov-ray11.png"), b"").unwrap();
        assert_eq!(w.path(), None, "two images: neither");
        // A chained frame: in the working folder, under the scene's numbered name.
        let (target, w) = output_target(&frame("a/b.pov", 4, 1), &out, &work).unwrap();
        assert_eq!(target, work.join("b.png"));
        assert_eq!(w.path(), Some(work.join("b04.png")));
        let _ = std::fs::remove_dir_all(&base);
    }
}

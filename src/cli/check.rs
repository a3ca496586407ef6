//! `povrs check`: every scene of the reference manifest rendered by povrs and compared with
//! POV-Ray's image, either the stored one in `reference/` or one that a given POV-Ray
//! renders now with the options of `reference/render.sh`; both renderers timed; optionally
//! an HTML report.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use clap::Args;

use super::scratch::Scratch;
use image::RgbImage;

use super::compare::read_rgb;
use crate::compare::{Metrics, compare, format_psnr};
use crate::manifest::{self, Entry};
use crate::{Error, RenderOptions};

/// Arguments of `povrs check`.
#[derive(Args, Debug)]
pub struct CheckArgs {
    /// Manifest ids or scene files to check (default: every manifest entry).
    pub scenes: Vec<String>,
    /// Render POV-Ray's images now with this `povray` (single-threaded, the options of
    /// `reference/render.sh`) instead of using the stored references.
    #[arg(long, value_name = "PATH")]
    pub povray: Option<PathBuf>,
    /// Write an HTML report (index.html and its images) into this folder.
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
    /// Project folder holding `reference/` and `scenes/`.
    #[arg(long, value_name = "DIR", default_value = ".")]
    pub root: PathBuf,
    /// Worker threads for povrs; 1 by default, as POV-Ray's references (+WT1), so that the
    /// times compare like with like.
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
}

/// What checking one manifest entry found.
#[derive(Debug, Clone)]
pub struct EntryResult {
    /// The manifest entry.
    pub entry: Entry,
    /// POV-Ray's image (fresh or stored), if it could be had.
    pub povray_image: Option<RgbImage>,
    /// povrs's image, if it rendered.
    pub povrs_image: Option<RgbImage>,
    /// The figures of povrs against POV-Ray.
    pub metrics: Option<Metrics>,
    /// povrs's time from scene file to image (read, parse, BVH, trace), in this process.
    pub povrs_time: Option<Duration>,
    /// POV-Ray's wall-clock time for the whole `povray` process, when run live.
    pub povray_time: Option<Duration>,
    /// The processor time (user + system) of that process, where the system tells it
    /// (Linux, in 10 ms ticks): POV-Ray's start-up waits count in the wall-clock time only.
    pub povray_cpu: Option<Duration>,
    /// With a live POV-Ray: whether its image equals `reference/<id>.png` pixel for pixel.
    pub matches_reference: Option<bool>,
    /// Whether the entry meets its thresholds.
    pub passed: bool,
    /// Errors and threshold failures.
    pub notes: Vec<String>,
}

impl EntryResult {
    /// povrs's time divided by POV-Ray's (below 1: povrs is faster).
    pub fn time_ratio(&self) -> Option<f64> {
        match (self.povrs_time, self.povray_time) {
            (Some(a), Some(b)) if b > Duration::ZERO => Some(a.as_secs_f64() / b.as_secs_f64()),
            _ => None,
        }
    }

    /// povrs's time divided by POV-Ray's processor time.
    pub fn cpu_ratio(&self) -> Option<f64> {
        match (self.povrs_time, self.povray_cpu) {
            (Some(a), Some(b)) if b > Duration::ZERO => Some(a.as_secs_f64() / b.as_secs_f64()),
            _ => None,
        }
    }
}

/// Processor time (user + system) of this process's waited-for children so far, from
/// `/proc/self/stat` (Linux; `None` elsewhere). Linux counts it in ticks of 1/100 s.
pub fn children_cpu_time() -> Option<Duration> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the command name in parentheses start with field 3 (state);
    // cutime and cstime are fields 16 and 17.
    let rest = &stat[stat.rfind(')')? + 1..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| fields.get(i)?.parse::<u64>().ok();
    let total = ticks(16 - 3)? + ticks(17 - 3)?;
    Some(Duration::from_millis(total * 10))
}

/// Everything `povrs check` found.
#[derive(Debug, Clone)]
pub struct CheckRun {
    /// One result per checked entry, in the manifest's order.
    pub results: Vec<EntryResult>,
    /// Where POV-Ray's images came from: the `povray` binary and its version line, or
    /// `None` for the stored references.
    pub povray: Option<(PathBuf, String)>,
    /// Worker threads povrs used.
    pub threads: usize,
}

/// Renders `entry` with POV-Ray into `dir`, timing the whole process.
fn render_povray(
    povray: &Path,
    root: &Path,
    entry: &Entry,
    dir: &Path,
) -> Result<(RgbImage, Duration, Option<Duration>), String> {
    let out = dir.join(format!("{}.png", entry.id));
    let cpu_before = children_cpu_time();
    let start = Instant::now();
    let run = Command::new(povray)
        .current_dir(root)
        .arg(format!("+Iscenes/{}", entry.scene))
        .arg(format!("+O{}", out.display()))
        .args(entry.povray_switches())
        .output()
        .map_err(|e| format!("cannot run {}: {e}", povray.display()))?;
    let time = start.elapsed();
    let cpu = match (cpu_before, children_cpu_time()) {
        (Some(a), Some(b)) => Some(b.saturating_sub(a)),
        _ => None,
    };
    if !run.status.success() || !out.is_file() {
        let stderr = String::from_utf8_lossy(&run.stderr);
        let last = stderr.lines().rev().find(|l| !l.trim().is_empty());
        return Err(format!(
            "POV-Ray failed ({}){}",
            run.status,
            last.map(|l| format!(": {l}")).unwrap_or_default()
        ));
    }
    let image = read_rgb(&out).map_err(|e| e.to_string())?;
    Ok((image, time, cpu))
}

/// Renders `entry` with povrs, timing read, parse and render.
fn render_povrs(
    root: &Path,
    entry: &Entry,
    threads: usize,
) -> Result<(RgbImage, Duration), String> {
    let options = RenderOptions {
        threads: Some(threads),
        ..entry.render_options()
    };
    let start = Instant::now();
    let image = crate::render_file(&entry.scene_path(root), &options).map_err(|e| e.to_string())?;
    Ok((image, start.elapsed()))
}

/// Checks one entry.
fn check_entry(
    root: &Path,
    entry: &Entry,
    povray: Option<(&Path, &Path)>,
    threads: usize,
) -> EntryResult {
    let mut r = EntryResult {
        entry: entry.clone(),
        povray_image: None,
        povrs_image: None,
        metrics: None,
        povrs_time: None,
        povray_time: None,
        povray_cpu: None,
        matches_reference: None,
        passed: false,
        notes: Vec::new(),
    };
    let stored = read_rgb(&entry.reference_path(root));
    match povray {
        Some((binary, dir)) => match render_povray(binary, root, entry, dir) {
            Ok((image, time, cpu)) => {
                r.povray_cpu = cpu;
                r.matches_reference = Some(stored.as_ref().is_ok_and(|s| *s == image));
                r.povray_image = Some(image);
                r.povray_time = Some(time);
            }
            Err(e) => r.notes.push(e),
        },
        None => match stored {
            Ok(image) => r.povray_image = Some(image),
            Err(e) => r.notes.push(format!("no reference image: {e}")),
        },
    }
    match render_povrs(root, entry, threads) {
        Ok((image, time)) => {
            r.povrs_image = Some(image);
            r.povrs_time = Some(time);
        }
        Err(e) => r.notes.push(format!("povrs failed: {e}")),
    }
    if let (Some(a), Some(b)) = (&r.povray_image, &r.povrs_image) {
        match compare(a, b) {
            Ok(m) => {
                r.passed = entry.accepts(&m);
                if m.psnr < entry.min_psnr {
                    r.notes.push(format!(
                        "PSNR {} dB below the minimum {} dB",
                        format_psnr(m.psnr),
                        entry.min_psnr
                    ));
                }
                if !entry.within2_ok(&m) {
                    r.notes.push(format!(
                        "within2 {:.3} % below the minimum {} %",
                        m.within2,
                        entry.min_within2.unwrap_or(0.0)
                    ));
                }
                r.metrics = Some(m);
            }
            Err(e) => r.notes.push(e),
        }
    }
    r
}

fn seconds(d: Option<Duration>) -> String {
    d.map_or_else(|| "-".into(), |d| format!("{:.3}s", d.as_secs_f64()))
}

/// The header of the table `povrs check` prints.
pub fn table_header() -> String {
    format!(
        "{:<18} {:>7} {:>3} {:>7} {:>8} {:>16} {:>7} {:>7} {:>5} {:>7} {:>5}  result",
        "id",
        "size",
        "aa",
        "PSNR",
        "within2",
        "max diff @ (x,y)",
        "povrs",
        "POV-Ray",
        "ratio",
        "POV cpu",
        "ratio"
    )
}

/// One line of the table for `r`.
pub fn table_line(r: &EntryResult) -> String {
    let e = &r.entry;
    let size = format!("{}x{}", e.width, e.height);
    let figures = match &r.metrics {
        Some(m) => format!(
            "{:>7} {:>7.3}% {:>16}",
            format_psnr(m.psnr),
            m.within2,
            format!("{:>3} @ ({},{})", m.max_diff, m.max_at.0, m.max_at.1)
        ),
        None => format!("{:>7} {:>8} {:>16}", "-", "-", "-"),
    };
    let ratio = |x: Option<f64>| x.map_or_else(|| "-".into(), |x| format!("{x:.2}"));
    format!(
        "{:<18} {:>7} {:>3} {figures} {:>7} {:>7} {:>5} {:>7} {:>5}  {}",
        e.id,
        size,
        e.aa_text,
        seconds(r.povrs_time),
        seconds(r.povray_time),
        ratio(r.time_ratio()),
        seconds(r.povray_cpu),
        ratio(r.cpu_ratio()),
        if r.passed { "pass" } else { "FAIL" }
    )
}

/// Checks the entries `args` selects; prints a table line per entry as it goes.
pub fn check(args: &CheckArgs) -> Result<CheckRun, Error> {
    let root = &args.root;
    let entries = manifest::load(root).map_err(Error::Options)?;
    let chosen = manifest::select(&entries, &args.scenes).map_err(Error::Options)?;
    let threads = args.threads.max(1);
    let scratch = match &args.povray {
        Some(_) => Some(Scratch::new("check")?),
        None => None,
    };
    let povray = match &args.povray {
        Some(p) => Some((
            p.clone(),
            super::povray::banner(p).map_err(|e| Error::io(p, e))?,
        )),
        None => None,
    };
    match &povray {
        Some((p, v)) => println!("POV-Ray: {} ({v}), rendering live", p.display()),
        None => println!(
            "POV-Ray: stored references in {}",
            root.join("reference").display()
        ),
    }
    println!("{}", table_header());
    let mut results = Vec::new();
    for entry in &chosen {
        let live = match (&povray, &scratch) {
            (Some((p, _)), Some(s)) => Some((p.as_path(), s.0.as_path())),
            _ => None,
        };
        let r = check_entry(root, entry, live, threads);
        println!("{}", table_line(&r));
        for n in &r.notes {
            println!("    {}: {n}", entry.id);
        }
        results.push(r);
    }
    Ok(CheckRun {
        results,
        povray,
        threads,
    })
}

/// Runs `povrs check`; `Ok(true)` when every entry meets its thresholds.
pub fn run(args: CheckArgs) -> Result<bool, Error> {
    let run = check(&args)?;
    let passed = run.results.iter().filter(|r| r.passed).count();
    let total = run.results.len();
    let sum = |f: fn(&EntryResult) -> Option<Duration>| -> Option<Duration> {
        run.results.iter().map(f).sum::<Option<Duration>>()
    };
    let povrs = sum(|r| r.povrs_time);
    let povray = sum(|r| r.povray_time);
    let povray_cpu = sum(|r| r.povray_cpu);
    print!("{passed} of {total} entries pass; povrs {}", seconds(povrs));
    if let (Some(a), Some(b)) = (povrs, povray) {
        print!(
            ", POV-Ray {} (ratio {:.2})",
            seconds(Some(b)),
            a.as_secs_f64() / b.as_secs_f64().max(1e-9)
        );
    }
    if let (Some(a), Some(b)) = (povrs, povray_cpu) {
        print!(
            ", POV-Ray processor time {} (ratio {:.2})",
            seconds(Some(b)),
            a.as_secs_f64() / b.as_secs_f64().max(1e-9)
        );
    }
    println!();
    if run.povray.is_some() {
        let differing: Vec<&str> = run
            .results
            .iter()
            .filter(|r| r.matches_reference == Some(false))
            .map(|r| r.entry.id.as_str())
            .collect();
        if differing.is_empty() {
            println!("POV-Ray's fresh renders equal reference/ pixel for pixel");
        } else {
            println!(
                "POV-Ray's fresh renders differ from reference/ for: {}",
                differing.join(", ")
            );
        }
    }
    if let Some(dir) = &args.report {
        let index = super::report::write(dir, &run)?;
        println!("report: {}", index.display());
    }
    Ok(passed == total)
}

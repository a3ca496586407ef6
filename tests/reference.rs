//! Fidelity tests: povrs renders of the scenes in `scenes/` compared with the
//! POV-Ray 3.7 reference images in `reference/` (made by
//! `reference/render.sh`, listed in `reference/manifest.txt`).
//!
//! The table of results is printed to stderr while the entries render, and is
//! repeated in the failure message, so it shows even when the test output is
//! captured. For each failing entry the povrs image and a difference heat map
//! are written to `target/fidelity/<id>.povrs.png` and
//! `target/fidelity/<id>.diff.png`. Setting `POVRS_REFERENCE_IDS=id1,id2`
//! restricts the fidelity test to those entries.

use std::collections::HashSet;
use std::fmt::Write as _;
use std::fs;
use std::path::PathBuf;
use std::time::Instant;

use povrs::compare::{Metrics, compare, heatmap};
use povrs::{AntialiasOptions, RenderOptions};

/// One line of `reference/manifest.txt`.
#[derive(Debug, Clone)]
struct Entry {
    id: String,
    /// Relative to `scenes/`.
    scene: String,
    width: u32,
    height: u32,
    /// `None` for `off`, otherwise the anti-aliasing threshold.
    aa: Option<f64>,
    aa_text: String,
    min_psnr: f64,
    /// `None` for `-`.
    min_within2: Option<f64>,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scene_path(entry: &Entry) -> PathBuf {
    root().join("scenes").join(&entry.scene)
}

fn reference_path(entry: &Entry) -> PathBuf {
    root().join("reference").join(format!("{}.png", entry.id))
}

fn fidelity_dir() -> PathBuf {
    root().join("target").join("fidelity")
}

/// Parses the manifest text; `Err` names the offending line.
fn parse_manifest(text: &str) -> Result<Vec<Entry>, String> {
    let mut entries = Vec::new();
    let mut seen = HashSet::new();
    for (index, raw) in text.lines().enumerate() {
        let line_no = index + 1;
        let line = raw.split('#').next().unwrap_or("");
        let cols: Vec<&str> = line.split_whitespace().collect();
        if cols.is_empty() {
            continue;
        }
        if cols.len() != 7 {
            return Err(format!(
                "manifest line {line_no}: expected 7 columns \
                 (id scene width height aa min_psnr min_within2), found {}",
                cols.len()
            ));
        }
        let number = |what: &str, s: &str| -> Result<f64, String> {
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("manifest line {line_no}: bad {what} '{s}'"))
        };
        let size = |what: &str, s: &str| -> Result<u32, String> {
            s.parse::<u32>()
                .ok()
                .filter(|&v| v > 0)
                .ok_or_else(|| format!("manifest line {line_no}: bad {what} '{s}'"))
        };
        let id = cols[0].to_string();
        if !seen.insert(id.clone()) {
            return Err(format!("manifest line {line_no}: duplicate id '{id}'"));
        }
        let aa = match cols[4] {
            "off" => None,
            s => {
                let t = number("aa threshold", s)?;
                if !(0.0..=1.0).contains(&t) {
                    return Err(format!(
                        "manifest line {line_no}: aa threshold {t} outside 0..1"
                    ));
                }
                Some(t)
            }
        };
        let min_within2 = match cols[6] {
            "-" => None,
            s => Some(number("min_within2", s)?),
        };
        entries.push(Entry {
            id,
            scene: cols[1].to_string(),
            width: size("width", cols[2])?,
            height: size("height", cols[3])?,
            aa,
            aa_text: cols[4].to_string(),
            min_psnr: number("min_psnr", cols[5])?,
            min_within2,
        });
    }
    Ok(entries)
}

fn load_manifest() -> Vec<Entry> {
    let path = root().join("reference").join("manifest.txt");
    let text =
        fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    parse_manifest(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn load_reference(entry: &Entry) -> Result<image::RgbImage, String> {
    let path = reference_path(entry);
    image::open(&path)
        .map(|img| img.to_rgb8())
        .map_err(|e| format!("cannot read {}: {e}", path.display()))
}

#[test]
fn manifest_scenes_and_references_exist() {
    let entries = load_manifest();
    assert!(!entries.is_empty(), "the manifest lists no renders");
    let mut problems = Vec::new();
    for entry in &entries {
        let scene = scene_path(entry);
        if !scene.is_file() {
            problems.push(format!(
                "{}: scene {} does not exist",
                entry.id,
                scene.display()
            ));
        }
        let reference = reference_path(entry);
        match image::image_dimensions(&reference) {
            Ok(size) if size == (entry.width, entry.height) => {}
            Ok((w, h)) => problems.push(format!(
                "{}: {} is {w}x{h}, the manifest says {}x{}",
                entry.id,
                reference.display(),
                entry.width,
                entry.height
            )),
            Err(e) => problems.push(format!(
                "{}: cannot read {}: {e}",
                entry.id,
                reference.display()
            )),
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn manifest_parser_rejects_bad_lines() {
    let good = "# comment\n\nid a.pov 4 3 off 45 99.9 # trailing\nid2 b.pov 4 3 0.3 40 -\n";
    let entries = parse_manifest(good).unwrap();
    assert_eq!(entries.len(), 2);
    assert_eq!(entries[0].aa, None);
    assert_eq!(entries[0].min_within2, Some(99.9));
    assert_eq!(entries[1].aa, Some(0.3));
    assert_eq!(entries[1].min_within2, None);
    assert!(parse_manifest("id a.pov 4 3 off 45\n").is_err());
    assert!(parse_manifest("id a.pov 4 x off 45 -\n").is_err());
    assert!(parse_manifest("id a.pov 4 3 on 45 -\n").is_err());
    assert!(parse_manifest("id a.pov 4 3 off 45 -\nid b.pov 4 3 off 45 -\n").is_err());
}

/// Outcome of one manifest entry.
struct Outcome {
    line: String,
    passed: bool,
    notes: Vec<String>,
}

fn header() -> String {
    format!(
        "{:<20} {:>9} {:>4} {:>8} {:>9} {:>18} {:>7}  result",
        "id", "size", "aa", "PSNR dB", "within2", "max diff @ (x,y)", "time"
    )
}

fn run_entry(entry: &Entry) -> Outcome {
    let options = RenderOptions {
        width: entry.width,
        height: entry.height,
        antialias: entry.aa.map(|threshold| AntialiasOptions {
            threshold,
            ..Default::default()
        }),
        ..Default::default()
    };
    let size = format!("{}x{}", entry.width, entry.height);
    let prefix = format!("{:<20} {:>9} {:>4}", entry.id, size, entry.aa_text);

    let start = Instant::now();
    let rendered = povrs::render_file(&scene_path(entry), &options);
    let seconds = start.elapsed().as_secs_f64();

    let image = match rendered {
        Ok(image) => image,
        Err(e) => {
            return Outcome {
                line: format!("{prefix} render error after {seconds:.2}s  FAIL"),
                passed: false,
                notes: vec![format!("{}: render error: {e}", entry.id)],
            };
        }
    };
    let reference = match load_reference(entry) {
        Ok(r) => r,
        Err(e) => {
            return Outcome {
                line: format!("{prefix} no reference image  FAIL"),
                passed: false,
                notes: vec![format!("{}: {e}", entry.id)],
            };
        }
    };

    let mut notes = Vec::new();
    let (line, passed) = match compare(&reference, &image) {
        Ok(m) => {
            let passed = meets_thresholds(entry, &m);
            let within2_ok = entry.min_within2.is_none_or(|min| m.within2 >= min);
            if !passed {
                notes.push(format!(
                    "{}: PSNR {:.2} dB (min {}), within2 {:.3}% (min {}), \
                     mean abs {:.3}, within1 {:.3}%{}",
                    entry.id,
                    m.psnr,
                    entry.min_psnr,
                    m.within2,
                    entry
                        .min_within2
                        .map_or_else(|| "-".to_string(), |v| v.to_string()),
                    m.mean_abs,
                    m.within1,
                    if within2_ok { "" } else { " [within2 too low]" },
                ));
            }
            let max = format!("{:>3} @ ({},{})", m.max_diff, m.max_at.0, m.max_at.1);
            let line = format!(
                "{prefix} {:>8} {:>8.3}% {:>18} {:>6.2}s  {}",
                format_psnr(m.psnr),
                m.within2,
                max,
                seconds,
                if passed { "pass" } else { "FAIL" }
            );
            (line, passed)
        }
        Err(e) => {
            notes.push(format!("{}: {e}", entry.id));
            (
                format!("{prefix} size mismatch {seconds:>6.2}s  FAIL"),
                false,
            )
        }
    };

    if !passed {
        notes.extend(save_failure(entry, &image, &reference));
    }
    Outcome {
        line,
        passed,
        notes,
    }
}

fn meets_thresholds(entry: &Entry, m: &Metrics) -> bool {
    m.psnr >= entry.min_psnr && entry.min_within2.is_none_or(|min| m.within2 >= min)
}

fn format_psnr(psnr: f64) -> String {
    if psnr.is_infinite() {
        "inf".to_string()
    } else {
        format!("{psnr:.2}")
    }
}

/// Writes the povrs image and the heat map of a failing entry; returns notes
/// naming the files (or the error writing them).
fn save_failure(
    entry: &Entry,
    image: &image::RgbImage,
    reference: &image::RgbImage,
) -> Vec<String> {
    let dir = fidelity_dir();
    if let Err(e) = fs::create_dir_all(&dir) {
        return vec![format!(
            "{}: cannot create {}: {e}",
            entry.id,
            dir.display()
        )];
    }
    let povrs_path = dir.join(format!("{}.povrs.png", entry.id));
    let diff_path = dir.join(format!("{}.diff.png", entry.id));
    let mut notes = Vec::new();
    for (path, img) in [
        (&povrs_path, image.clone()),
        (&diff_path, heatmap(reference, image)),
    ] {
        match img.save(path) {
            Ok(()) => notes.push(format!("{}: wrote {}", entry.id, path.display())),
            Err(e) => notes.push(format!(
                "{}: cannot write {}: {e}",
                entry.id,
                path.display()
            )),
        }
    }
    notes
}

fn selected(entries: Vec<Entry>) -> Vec<Entry> {
    let Ok(filter) = std::env::var("POVRS_REFERENCE_IDS") else {
        return entries;
    };
    let wanted: HashSet<&str> = filter.split([',', ' ']).filter(|s| !s.is_empty()).collect();
    let chosen: Vec<Entry> = entries
        .into_iter()
        .filter(|e| wanted.contains(e.id.as_str()))
        .collect();
    assert!(
        !chosen.is_empty(),
        "POVRS_REFERENCE_IDS={filter} selects no manifest entry"
    );
    chosen
}

#[test]
fn renders_match_references() {
    let entries = selected(load_manifest());
    let mut table = String::new();
    let mut notes = Vec::new();
    let mut failed = Vec::new();

    let head = header();
    eprintln!("\n{head}");
    writeln!(table, "{head}").unwrap();

    for entry in &entries {
        let outcome = run_entry(entry);
        eprintln!("{}", outcome.line);
        writeln!(table, "{}", outcome.line).unwrap();
        if !outcome.passed {
            failed.push(entry.id.clone());
        }
        notes.extend(outcome.notes);
    }

    let summary = format!(
        "{} of {} entries pass",
        entries.len() - failed.len(),
        entries.len()
    );
    eprintln!("{summary}");
    for note in &notes {
        eprintln!("  {note}");
    }

    // Keep a copy of the table next to the failure images.
    let report = format!("{table}{summary}\n{}\n", notes.join("\n"));
    if fs::create_dir_all(fidelity_dir()).is_ok() {
        let _ = fs::write(fidelity_dir().join("report.txt"), &report);
    }

    assert!(
        failed.is_empty(),
        "{} entries below their thresholds: {}\n\n{report}",
        failed.len(),
        failed.join(", ")
    );
}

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

use povrs::compare::{compare, format_psnr, heatmap};
use povrs::manifest::{self, Entry};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scene_path(entry: &Entry) -> PathBuf {
    entry.scene_path(&root())
}

fn reference_path(entry: &Entry) -> PathBuf {
    entry.reference_path(&root())
}

fn fidelity_dir() -> PathBuf {
    root().join("target").join("fidelity")
}

fn load_manifest() -> Vec<Entry> {
    manifest::load(&root()).unwrap_or_else(|e| panic!("{e}"))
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

/// The fonts (`ttf "name"`) the entry's scene names that are neither beside the scene nor
/// in POV-Ray's include folders: they ship with POV-Ray, not with povrs.
fn missing_fonts(entry: &Entry) -> Vec<String> {
    let scene = scene_path(entry);
    let text = fs::read_to_string(&scene).unwrap_or_default();
    let mut dirs: Vec<PathBuf> = scene.parent().map(PathBuf::from).into_iter().collect();
    dirs.extend(povrs::sdl::include::system_library_paths());
    let mut missing = Vec::new();
    for (at, _) in text.match_indices("ttf") {
        // The keyword only: not the end of a file name such as `timrom.ttf`.
        let before = text[..at].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '.' || c == '_') {
            continue;
        }
        let Some(rest) = text[at + 3..].trim_start().strip_prefix('"') else {
            continue;
        };
        let Some(name) = rest.split('"').next() else {
            continue;
        };
        if !dirs.iter().any(|d| d.join(name).is_file()) && !missing.iter().any(|m| m == name) {
            missing.push(name.to_string());
        }
    }
    missing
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
    let options = entry.render_options();
    let size = format!("{}x{}", entry.width, entry.height);
    let prefix = format!("{:<20} {:>9} {:>4}", entry.id, size, entry.aa_text);

    let missing = missing_fonts(entry);
    if !missing.is_empty() {
        let what = format!(
            "{}: needs POV-Ray's fonts {}, not installed",
            entry.id,
            missing.join(", ")
        );
        if std::env::var_os("CI").is_some() {
            return Outcome {
                line: format!("{prefix} fonts missing  FAIL"),
                passed: false,
                notes: vec![format!("{what} (CI is set: install povray-includes)")],
            };
        }
        eprintln!("NOTICE: {what}; skipped");
        return Outcome {
            line: format!("{prefix} fonts missing  skipped"),
            passed: true,
            notes: Vec::new(),
        };
    }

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
            let passed = entry.accepts(&m);
            let within2_ok = entry.within2_ok(&m);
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

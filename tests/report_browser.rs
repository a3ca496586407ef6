//! The HTML report of `povrs check --report` opened in a real headless browser (Debian's
//! `chromium`): every image must load from the file system and the summary table must be
//! there. Without chromium the test fails when `CI` is set and is skipped with a notice
//! otherwise.

use std::path::{Path, PathBuf};
use std::process::Command;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The chromium binary: `$CHROMIUM`, or `chromium` / `chromium-browser` on the PATH.
fn find_chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    for dir in std::env::split_paths(&path) {
        for name in ["chromium", "chromium-browser"] {
            let p = dir.join(name);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

/// Loads `page` in headless chromium and returns the DOM after its scripts ran.
fn dump_dom(chromium: &Path, page: &Path, profile: &Path) -> String {
    let url = format!("file://{}", page.display());
    let out = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--virtual-time-budget=5000",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(&url)
        .output()
        .expect("chromium runs");
    assert!(
        out.status.success(),
        "chromium failed ({}): {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The value of `name="..."` in `text`.
fn attribute<'a>(text: &'a str, name: &str) -> Option<&'a str> {
    let start = text.find(&format!("{name}=\""))? + name.len() + 2;
    let len = text[start..].find('"')?;
    Some(&text[start..start + len])
}

#[test]
fn report_images_load_in_a_browser() {
    let Some(chromium) = find_chromium() else {
        if std::env::var_os("CI").is_some() {
            panic!(
                "chromium is not installed, and CI is set: install it (apt-get install -y chromium)"
            );
        }
        eprintln!("NOTICE: report_images_load_in_a_browser skipped: chromium is not installed");
        return;
    };
    let work = repo().join("target").join("report-browser");
    let _ = std::fs::remove_dir_all(&work);
    let report = work.join("report");
    let profile = work.join("profile");
    std::fs::create_dir_all(&profile).unwrap();

    let out = Command::new(env!("CARGO_BIN_EXE_povrs"))
        .current_dir(repo())
        .args(["check", "phong-5", "transparency-aa", "--report"])
        .arg(&report)
        .output()
        .expect("povrs runs");
    assert!(
        out.status.success(),
        "povrs check failed: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let index = report.join("index.html");
    assert!(index.is_file());

    let dom = dump_dom(&chromium, &index, &profile);
    let total: usize = attribute(&dom, "data-images-total")
        .unwrap_or_else(|| panic!("the page's image count did not run:\n{dom}"))
        .parse()
        .unwrap();
    let loaded: usize = attribute(&dom, "data-images-loaded")
        .unwrap()
        .parse()
        .unwrap();
    // Two entries, three images each: POV-Ray, povrs, heat map.
    assert_eq!(total, 6, "{dom}");
    assert_eq!(loaded, total, "only {loaded} of {total} images loaded");
    assert!(
        dom.contains("<table id=\"summary\">"),
        "no summary table:\n{dom}"
    );
    let rows = dom.matches("<tr class=").count();
    assert_eq!(rows, 2, "one summary row per entry:\n{dom}");
    for id in ["phong-5", "transparency-aa"] {
        assert!(dom.contains(&format!("href=\"#{id}\"")), "{id} missing");
        assert!(
            dom.contains(&format!("<section id=\"{id}\">")),
            "{id} missing"
        );
    }
}

#[test]
fn suite_report_images_load_in_a_browser() {
    let examples = Path::new(povrs::cli::suite::DEFAULT_EXAMPLES);
    let chromium = find_chromium();
    let (Some(chromium), true) = (chromium, examples.is_dir()) else {
        if std::env::var_os("CI").is_some() {
            panic!(
                "chromium or POV-Ray's examples are not installed, and CI is set: install them \
                 (apt-get install -y chromium povray-examples)"
            );
        }
        eprintln!(
            "NOTICE: suite_report_images_load_in_a_browser skipped: chromium or {} is not \
             installed",
            examples.display()
        );
        return;
    };
    let work = repo().join("target").join("report-browser-suite");
    let _ = std::fs::remove_dir_all(&work);
    let profile = work.join("profile");
    std::fs::create_dir_all(&profile).unwrap();
    // POV-Ray's committed renders, so POV-Ray need not be installed; two scenes it renders
    // and one it fails on.
    let out = Command::new(env!("CARGO_BIN_EXE_povrs"))
        .current_dir(repo())
        .arg("suite")
        .arg(examples)
        .args(["--reference", "reference/suite", "--out"])
        .arg(work.join("out"))
        .args([
            "--only",
            "objects/sor1.pov",
            "--only",
            "textures/patterns/agate.pov",
        ])
        .args(["--only", "advanced/cliche/cliche.pov", "-q"])
        .output()
        .expect("povrs runs");
    assert!(
        out.status.success(),
        "povrs suite failed: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let index = work.join("out").join("report").join("index.html");
    let dom = dump_dom(&chromium, &index, &profile);
    let total: usize = attribute(&dom, "data-images-total")
        .unwrap_or_else(|| panic!("the page's image count did not run:\n{dom}"))
        .parse()
        .unwrap();
    let loaded: usize = attribute(&dom, "data-images-loaded")
        .unwrap()
        .parse()
        .unwrap();
    // POV-Ray's image of the two scenes it renders, and povrs's and the heat map of those
    // povrs renders.
    assert!(total >= 2, "{dom}");
    assert_eq!(loaded, total, "only {loaded} of {total} images loaded");
    for table in ["summary", "left-out"] {
        assert!(
            dom.contains(&format!("<table id=\"{table}\">")),
            "no {table} table:\n{dom}"
        );
    }
    for id in ["objects_sor1.pov", "textures_patterns_agate.pov"] {
        assert!(
            dom.contains(&format!("<section id=\"{id}\">")),
            "{id} missing"
        );
    }
}

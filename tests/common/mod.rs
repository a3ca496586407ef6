//! What the end-to-end tests share: running the povrs binary and scratch folders.
// Each test crate uses only some of these.
#![allow(dead_code)]

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the povrs binary with `args` in `dir`.
pub fn povrs(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_povrs"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the povrs binary runs")
}

/// The repository's root.
pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A fresh scratch folder `target/<group>/<name>`.
pub fn scratch_in(group: &str, name: &str) -> PathBuf {
    let d = repo().join("target").join(group).join(name);
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
}

/// Whether `povray` is on PATH; when it is not, a test that needs it fails in CI (`CI`
/// set) and is skipped with a notice otherwise (then this returns false).
pub fn povray_or_skip(test: &str) -> bool {
    let found = std::env::var_os("PATH")
        .is_some_and(|p| std::env::split_paths(&p).any(|d| d.join("povray").is_file()));
    if !found {
        if std::env::var_os("CI").is_some() {
            panic!(
                "povray is not installed, and CI is set: install it (apt-get install -y povray)"
            );
        }
        eprintln!("NOTICE: {test} skipped: povray is not installed");
    }
    found
}

/// `out`, after checking the run succeeded (its standard error shown if not).
pub fn ok(out: Output) -> Output {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

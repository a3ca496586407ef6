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

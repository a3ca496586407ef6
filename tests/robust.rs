//! Interrupted and failed renders leave no output and exit non-zero; limits give clear
//! errors.

mod common;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::povrs;

/// A fresh scratch folder under `target/`.
fn scratch(name: &str) -> PathBuf {
    common::scratch_in("robust-tests", name)
}

/// A scene that takes many seconds at 2000×2000 with full anti-aliasing: a grid of
/// transparent spheres.
fn slow_scene() -> String {
    let mut s = String::from(
        "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n\
         camera { location <0, 0, -30> look_at 0 }\n\
         light_source { <20, 30, -40> rgb 1 }\n",
    );
    for i in 0..20 {
        for j in 0..20 {
            s += &format!(
                "sphere {{ <{}, {}, {}>, 0.9 pigment {{ rgbt <0.8, 0.5, 0.3, 0.6> }} finish {{ phong 1 }} }}\n",
                i as f64 - 9.5,
                j as f64 - 9.5,
                (i + j) % 5
            );
        }
    }
    s
}

fn names_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn interrupted_render_leaves_nothing(signal: &str, expected_status: i32) {
    let dir = scratch(&format!("signal-{signal}"));
    fs::write(dir.join("slow.pov"), slow_scene()).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_povrs"))
        .args([
            "render",
            "slow.pov",
            "-o",
            "slow.png",
            "-W",
            "2000",
            "-H",
            "2000",
            "--antialias",
            "0",
            "-q",
        ])
        .current_dir(&dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(500));
    assert!(
        child.try_wait().unwrap().is_none(),
        "the render must still be running when it is interrupted"
    );
    let start = Instant::now();
    let kill = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    assert!(start.elapsed() < Duration::from_secs(10), "stops promptly");
    assert_eq!(
        out.status.code(),
        Some(expected_status),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        names_in(&dir),
        vec!["slow.pov".to_string()],
        "no output, no temp file"
    );
}

#[cfg(unix)]
#[test]
fn sigterm_during_a_render_exits_143_and_leaves_no_file() {
    interrupted_render_leaves_nothing("TERM", 143);
}

#[cfg(unix)]
#[test]
fn sigint_during_a_render_exits_130_and_leaves_no_file() {
    interrupted_render_leaves_nothing("INT", 130);
}

#[test]
fn failed_renders_leave_nothing() {
    let dir = scratch("failed");
    fs::write(
        dir.join("ok.pov"),
        "#version 3.7; global_settings { assumed_gamma 1 } sphere { 0, 1 pigment { rgb 1 } }",
    )
    .unwrap();
    // The output's folder is a file: nothing can be created there.
    fs::write(dir.join("plain-file"), "x").unwrap();
    for target in ["plain-file/out.png", "missing-dir/out.png", "."] {
        let out = povrs(
            &["render", "ok.pov", "-W", "8", "-H", "8", "-o", target],
            &dir,
        );
        assert_eq!(out.status.code(), Some(1), "{target}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.starts_with("povrs: error: "), "{stderr}");
    }
    assert_eq!(names_in(&dir), vec!["ok.pov", "plain-file"]);
}

#[test]
fn image_and_file_size_limits_are_configurable() {
    let dir = scratch("limits");
    fs::write(dir.join("s.pov"), "sphere { 0, 1 }").unwrap();
    let out = povrs(
        &[
            "render",
            "s.pov",
            "-W",
            "100",
            "-H",
            "100",
            "--max-pixels",
            "9999",
        ],
        &dir,
    );
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("10000 pixels, more than the limit of 9999 (--max-pixels)"),
        "{stderr}"
    );
    let out = povrs(&["render", "s.pov", "--max-file-size", "10"], &dir);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("more than the limit of 10"), "{stderr}");
    let out = povrs(&["render", "s.pov", "-W", "100000", "-H", "100000"], &dir);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(names_in(&dir), vec!["s.pov"]);
}

//! End-to-end tests of the `povrs` binary: the lecture command, POV-Ray style switches,
//! errors and exit codes, atomic output, and thread-count determinism.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn povrs(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_povrs"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the povrs binary runs")
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A fresh scratch folder under `target/`.
fn scratch(name: &str) -> PathBuf {
    let d = repo().join("target").join("cli-tests").join(name);
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
}

fn pixels(path: &Path) -> Vec<u8> {
    image::open(path).unwrap().to_rgb8().into_raw()
}

#[test]
fn lecture_renders_the_series_matching_pov_ray() {
    let dir = scratch("lecture");
    let out = povrs(&["lecture", "--out", "series"], &dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    for name in [
        "phong-5",
        "phong-10",
        "phong-50",
        "specular-0.1",
        "specular-0.5",
        "specular-1.0",
        "bumps-0.3",
        "bumps-0.5",
        "bumps-1",
        "planisphere",
    ] {
        let png = dir.join("series").join(format!("{name}.png"));
        assert!(stdout.contains(&format!("{name}.png")), "{stdout}");
        let reference = repo().join("reference").join(format!("{name}-aa.png"));
        assert_eq!(
            pixels(&png),
            pixels(&reference),
            "{name} differs from POV-Ray"
        );
    }
}

#[test]
fn pov_ray_switches_work_as_a_drop_in() {
    let dir = scratch("switches");
    let scene = repo().join("scenes/lecture/phong-10.pov");
    let input = format!("+I{}", scene.display());
    let out = povrs(
        &[
            &input,
            "+Oout.png",
            "+W320",
            "+H240",
            "-A",
            "-D",
            "-V",
            "+FN",
            "+WT2",
            "+Zbogus",
        ],
        &dir,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("unknown switch `+Zbogus`"), "{stderr}");
    assert_eq!(
        pixels(&dir.join("out.png")),
        pixels(&repo().join("reference/phong-10.png"))
    );
}

#[test]
fn default_output_is_beside_the_scene() {
    let dir = scratch("beside");
    fs::copy(repo().join("scenes/lecture/phong-5.pov"), dir.join("s.pov")).unwrap();
    let out = povrs(&["render", "s.pov", "-W", "32", "-H", "24", "-q"], &dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(dir.join("s.png").is_file());
    let img = image::open(dir.join("s.png")).unwrap();
    assert_eq!((img.width(), img.height()), (32, 24));
}

#[test]
fn syntax_error_exits_non_zero_with_location_and_writes_nothing() {
    let dir = scratch("syntax");
    fs::write(
        dir.join("bad.pov"),
        "sphere { 0, 1\n  pigment { rgb 1 }\n  shiny\n}\n",
    )
    .unwrap();
    let out = povrs(&["render", "bad.pov", "-o", "bad.png"], &dir);
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    let first = stderr.lines().next().unwrap_or("");
    assert!(first.contains("bad.pov:3:3:"), "{stderr}");
    assert!(first.contains("`shiny`"), "{stderr}");
    assert!(stderr.contains("shiny"), "snippet shown: {stderr}");
    assert!(!dir.join("bad.png").exists());
    let leftovers: Vec<_> = fs::read_dir(&dir).unwrap().collect();
    assert_eq!(leftovers.len(), 1, "only the scene remains");
}

#[test]
fn bad_options_and_paths_fail_cleanly() {
    let dir = scratch("bad-options");
    let scene = repo().join("scenes/lecture/phong-5.pov");
    let scene = scene.to_str().unwrap();
    let out = povrs(&["render", scene, "-W", "0", "-o", "x.png"], &dir);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("width and height"));
    let out = povrs(
        &[
            "render",
            scene,
            "-W",
            "8",
            "-H",
            "8",
            "-o",
            "no/such/dir/x.png",
        ],
        &dir,
    );
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("no/such/dir/x.png"));
    let out = povrs(&["render", "missing.pov"], &dir);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing.pov"));
    let out = povrs(&["+W10", "+H10"], &dir);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("no scene file"));
    assert_eq!(fs::read_dir(&dir).unwrap().count(), 0, "nothing written");
}

#[test]
fn output_is_byte_identical_for_any_thread_count() {
    let dir = scratch("threads");
    let scene = repo().join("scenes/shadows.pov");
    let scene = scene.to_str().unwrap();
    let mut files = Vec::new();
    for threads in ["1", "2", "3"] {
        let name = format!("t{threads}.png");
        let out = povrs(
            &[
                "render",
                scene,
                "-W",
                "160",
                "-H",
                "120",
                "--antialias",
                "0.3",
                "--threads",
                threads,
                "-o",
                &name,
                "-q",
            ],
            &dir,
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        files.push(fs::read(dir.join(&name)).unwrap());
    }
    assert_eq!(files[0], files[1]);
    assert_eq!(files[0], files[2]);
}

//! `povrs render --shard K/N` and `povrs merge`: the merged image is byte for byte the
//! whole render, for every N the image allows, with and without anti-aliasing, whatever
//! the thread counts; and merge refuses a wrong or incomplete set of parts.

mod common;

use std::fs;
use std::path::PathBuf;
use std::process::Command;

use common::{ok, povrs};

/// A fresh scratch folder under `target/`.
fn scratch(name: &str) -> PathBuf {
    common::scratch_in("shard-tests", name)
}

/// A sphere on a checkered floor (edges everywhere for anti-aliasing), and optionally a
/// jittered area light, whose draws from POV-Ray's random sequence run through the image.
fn scene(jitter: bool) -> String {
    let light = if jitter {
        "light_source { <3, 5, -3> rgb 1 area_light <2, 0, 0>, <0, 0, 2>, 3, 3 jitter adaptive 0 }"
    } else {
        "light_source { <3, 5, -3> rgb 1 }"
    };
    format!(
        "#version 3.7;
         global_settings {{ assumed_gamma 1 }}
         camera {{ location <0, 1.5, -4> look_at <0, 0.3, 0> angle 40 }}
         {light}
         plane {{ y, -1 pigment {{ checker rgb 1 rgb 0.2 scale 0.5 }} }}
         sphere {{ 0, 1 pigment {{ rgb <1, 0.4, 0.2> }} finish {{ phong 0.8 }} }}"
    )
}

/// Renders the whole image and every shard set up to `max_n` bands, merges each set (in
/// reverse order) and compares the bytes.
fn shards_merge_to_the_whole(name: &str, jitter: bool, aa: bool, size: (u32, u32), max_n: u32) {
    let dir = scratch(name);
    fs::write(dir.join("s.pov"), scene(jitter)).unwrap();
    let (w, h) = (size.0.to_string(), size.1.to_string());
    let mut common = vec!["render", "s.pov", "-W", &w, "-H", &h, "-q"];
    if aa {
        common.extend(["--antialias", "0.1"]);
    }
    let mut whole = common.clone();
    whole.extend(["-o", "whole.png", "--threads", "2"]);
    ok(povrs(&whole, &dir));
    let expected = fs::read(dir.join("whole.png")).unwrap();
    for n in 1..=max_n {
        let mut parts = Vec::new();
        for k in 1..=n {
            let part = format!("part-{k}-of-{n}.png");
            let shard = format!("{k}/{n}");
            let threads = if k % 2 == 0 { "1" } else { "2" };
            let mut args = common.clone();
            args.extend(["-o", &part, "--shard", &shard, "--threads", threads]);
            ok(povrs(&args, &dir));
            parts.push(part);
        }
        parts.reverse();
        let mut merge = vec!["merge", "-o", "merged.png"];
        merge.extend(parts.iter().map(String::as_str));
        ok(povrs(&merge, &dir));
        let merged = fs::read(dir.join("merged.png")).unwrap();
        assert!(
            merged == expected,
            "{name}: {n} shards differ from the whole"
        );
    }
}

#[test]
fn shards_merge_to_the_whole_render_without_anti_aliasing() {
    shards_merge_to_the_whole("plain", false, false, (40, 250), 8);
}

#[test]
fn shards_merge_to_the_whole_render_with_anti_aliasing() {
    shards_merge_to_the_whole("aa", false, true, (40, 250), 8);
}

#[test]
fn shards_merge_to_the_whole_render_with_a_random_sequence() {
    shards_merge_to_the_whole("jitter", true, true, (40, 130), 5);
}

#[test]
fn merge_refuses_wrong_or_incomplete_sets() {
    let dir = scratch("refusals");
    fs::write(dir.join("a.pov"), scene(false)).unwrap();
    fs::write(dir.join("b.pov"), scene(true)).unwrap();
    let render = |scene: &str, size: &str, aa: bool, shard: &str, out: &str| {
        let mut args = vec!["render", scene, "-W", "40", "-H", size, "-q"];
        if aa {
            args.extend(["--antialias", "0.3"]);
        }
        args.extend(["--shard", shard, "-o", out]);
        povrs(&args, &dir)
    };
    ok(render("a.pov", "128", false, "1/4", "a1.png"));
    ok(render("a.pov", "128", false, "2/4", "a2.png"));
    ok(render("a.pov", "128", false, "3/4", "a3.png"));
    ok(render("a.pov", "128", false, "4/4", "a4.png"));
    ok(render("b.pov", "128", false, "4/4", "b4.png"));
    ok(render("a.pov", "160", false, "4/4", "tall4.png"));
    ok(render("a.pov", "128", true, "4/4", "aa4.png"));
    ok(render("a.pov", "128", false, "2/2", "half2.png"));
    ok(povrs(
        &[
            "render",
            "a.pov",
            "-W",
            "40",
            "-H",
            "128",
            "-q",
            "-o",
            "whole.png",
        ],
        &dir,
    ));
    let refused = |parts: &[&str], says: &str| {
        let _ = fs::remove_file(dir.join("out.png"));
        let mut args = vec!["merge", "-o", "out.png"];
        args.extend(parts);
        let out = povrs(&args, &dir);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{parts:?} merged");
        assert!(err.contains(says), "{parts:?}: {err}");
        assert!(!dir.join("out.png").exists(), "{parts:?} left an image");
    };
    refused(&["a1.png", "a2.png", "a3.png"], "band 4/4 missing");
    refused(
        &["a1.png", "a2.png", "a3.png", "a3.png"],
        "both hold band 3/4",
    );
    refused(&["a1.png", "a2.png", "a3.png", "b4.png"], "another scene");
    refused(&["a1.png", "a2.png", "a3.png", "aa4.png"], "other settings");
    refused(
        &["a1.png", "a2.png", "a3.png", "tall4.png"],
        "40x160 against 40x128",
    );
    refused(&["a1.png", "half2.png"], "2 bands against 4");
    refused(
        &["a1.png", "whole.png"],
        "not a part written by `povrs render --shard`",
    );
    refused(&["a1.png", "missing.png"], "missing.png");
    for bad in ["0/4", "5/4", "x/4", "1/5"] {
        let out = render("a.pov", "128", false, bad, "bad.png");
        assert!(!out.status.success(), "--shard {bad} rendered");
        assert!(!dir.join("bad.png").exists());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("--shard"), "{bad}: {err}");
    }
}

/// The GNU parallel recipe of `docs/shards.md`, end to end: four shards rendered by
/// `docs/shards/parallel.sh` and merged, against a whole render, byte for byte.
#[test]
fn gnu_parallel_recipe_merges_to_the_whole_render() {
    let has_parallel = Command::new("parallel")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_parallel {
        if std::env::var_os("CI").is_some() {
            panic!(
                "GNU parallel is not installed, and CI is set: install it (apt-get install -y parallel)"
            );
        }
        eprintln!(
            "NOTICE: gnu_parallel_recipe_merges_to_the_whole_render skipped: GNU parallel is not installed"
        );
        return;
    }
    let dir = scratch("parallel");
    fs::write(dir.join("s.pov"), scene(false)).unwrap();
    let size = ["-W", "48", "-H", "200", "--antialias", "0.1"];
    let mut whole = vec!["render", "s.pov", "-o", "whole.png", "-q"];
    whole.extend(size);
    ok(povrs(&whole, &dir));
    let script = common::repo().join("docs/shards/parallel.sh");
    let out = Command::new("bash")
        .arg(&script)
        .args(["s.pov", "merged.png", "4"])
        .args(size)
        .env("POVRS", env!("CARGO_BIN_EXE_povrs"))
        .env("JOBS", "2")
        .current_dir(&dir)
        .output()
        .expect("bash runs");
    ok(out);
    let merged = fs::read(dir.join("merged.png")).unwrap();
    assert!(merged == fs::read(dir.join("whole.png")).unwrap());
}

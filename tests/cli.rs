//! End-to-end tests of the `povrs` binary: the lecture command, POV-Ray style switches,
//! errors and exit codes, atomic output, and thread-count determinism.

mod common;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::{ok, povrs, repo};

/// A fresh scratch folder under `target/`.
fn scratch(name: &str) -> PathBuf {
    common::scratch_in("cli-tests", name)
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
    // The bunny series: flat and Phong shading against POV-Ray, Gouraud (no POV-Ray
    // equivalent) between the two.
    let load = |name: &str| {
        image::open(dir.join("series").join(name))
            .unwrap()
            .to_rgb8()
    };
    let reference = |id: &str| {
        image::open(repo().join("reference").join(id))
            .unwrap()
            .to_rgb8()
    };
    for (ours, theirs) in [
        ("bunny-flat.png", "bunny-flat-aa.png"),
        ("bunny-phong.png", "bunny-smooth-aa.png"),
    ] {
        assert!(stdout.contains(ours), "{stdout}");
        let m = povrs::compare::compare(&load(ours), &reference(theirs)).unwrap();
        assert!(m.psnr >= 40.0 && m.within2 >= 99.9, "{ours}: {m:?}");
    }
    let gouraud = load("bunny-gouraud.png");
    let phong = povrs::compare::compare(&gouraud, &load("bunny-phong.png")).unwrap();
    let flat = povrs::compare::compare(&gouraud, &load("bunny-flat.png")).unwrap();
    // Same silhouette and lighting, different interpolation: close but not equal.
    assert!(
        phong.psnr > 25.0 && phong.psnr < 45.0,
        "gouraud vs phong {phong:?}"
    );
    assert!(
        flat.psnr > 20.0 && flat.psnr < 45.0,
        "gouraud vs flat {flat:?}"
    );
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

#[test]
fn compare_reports_figures_and_gates_on_thresholds() {
    let dir = scratch("compare");
    let a = repo().join("reference/transparency.png");
    let b = repo().join("reference/transparency-aa.png");
    let (a, b) = (a.to_str().unwrap(), b.to_str().unwrap());

    // Identical images: exit 0, infinite PSNR.
    let out = povrs(&["compare", a, a, "--min-psnr", "60"], &dir);
    assert_eq!(out.status.code(), Some(0));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("inf (identical)"), "{stdout}");
    assert!(stdout.contains("thresholds    pass"), "{stdout}");

    // Without and with anti-aliasing differ: thresholds decide the exit status.
    let out = povrs(&["compare", a, b, "--diff", "heat.png"], &dir);
    assert_eq!(out.status.code(), Some(0), "no thresholds, no failure");
    assert!(dir.join("heat.png").is_file());
    let out = povrs(&["compare", a, b, "--min-psnr", "60"], &dir);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("FAIL"));
    let out = povrs(&["compare", a, b, "--min-within2", "99.99"], &dir);
    assert_eq!(out.status.code(), Some(1));

    // JSON: one object with every figure.
    let out = povrs(&["compare", a, b, "--json", "--min-psnr", "30"], &dir);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["pass"], true);
    assert_eq!(v["width"], 320);
    assert_eq!(v["identical"], false);
    assert!(v["psnr"].as_f64().unwrap() > 30.0);
    for key in ["mean_abs", "within1", "within2", "max_diff"] {
        assert!(v[key].is_number(), "{key}: {v}");
    }
    assert_eq!(v["max_at"].as_array().unwrap().len(), 2);
    let out = povrs(&["compare", a, a, "--json"], &dir);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["psnr"].is_null() && v["identical"] == true, "{v}");

    // Errors: exit 2.
    let out = povrs(&["compare", a, "missing.png"], &dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing.png"));
    let small = repo().join("reference/default-camera.png");
    let out = povrs(&["compare", a, small.to_str().unwrap()], &dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("sizes differ"));
}

#[test]
fn check_passes_on_the_manifest_and_fails_below_thresholds() {
    let dir = scratch("check");
    let root = repo();
    let out = povrs(
        &[
            "check",
            "--root",
            root.to_str().unwrap(),
            "phong-5",
            "shadows.pov",
        ],
        &dir,
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    for id in ["phong-5 ", "shadows ", "shadows-aa "] {
        assert!(stdout.contains(id), "{id} missing: {stdout}");
    }
    assert!(stdout.contains("3 of 3 entries pass"), "{stdout}");

    // A project whose only entry asks for more than povrs gives: exit 1.
    fs::create_dir_all(dir.join("p/scenes")).unwrap();
    fs::create_dir_all(dir.join("p/reference")).unwrap();
    // map-jpeg differs from POV-Ray (another JPEG decoder), so 200 dB is out of reach.
    for file in ["scenes/maps/jpeg.pov", "scenes/maps/agate.jpg"] {
        let name = Path::new(file).file_name().unwrap();
        fs::copy(root.join(file), dir.join("p/scenes").join(name)).unwrap();
    }
    fs::copy(
        root.join("reference/map-jpeg.png"),
        dir.join("p/reference/map-jpeg.png"),
    )
    .unwrap();
    fs::write(
        dir.join("p/reference/manifest.txt"),
        "map-jpeg jpeg.pov 200 150 off 200 -\n",
    )
    .unwrap();
    let out = povrs(&["check", "--root", "p"], &dir);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    assert!(
        stdout.contains("FAIL") && stdout.contains("below the minimum"),
        "{stdout}"
    );

    // An unknown entry is an error: exit 2.
    let out = povrs(&["check", "--root", "p", "nonesuch"], &dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("nonesuch"));
}

#[test]
fn verbose_prints_statistics_and_quiet_prints_nothing() {
    let dir = scratch("verbose");
    let scene = repo().join("scenes/transparency.pov");
    let scene = scene.to_str().unwrap();
    let out = povrs(
        &[
            "render",
            scene,
            "-W",
            "64",
            "-H",
            "48",
            "--antialias",
            "0.3",
            "-o",
            "v.png",
            "-v",
        ],
        &dir,
    );
    assert!(out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    for want in [
        "Render Statistics",
        "Image Resolution 64 x 48",
        "Smpls/Pxl:",
        "Shadow Ray Tests:",
        "Transmitted Rays:",
        "Parse Time:",
        "BVH Build Time:",
        "Trace Time:",
        "rays/s",
        "Primitives:",
    ] {
        assert!(stderr.contains(want), "{want:?} missing:\n{stderr}");
    }
    // POV-Ray's +V does the same; -V prints nothing; the image is the same either way.
    let input = format!("+I{scene}");
    let out = povrs(&[&input, "+Opv.png", "+W64", "+H48", "+A0.3", "+V"], &dir);
    assert!(String::from_utf8_lossy(&out.stderr).contains("Render Statistics"));
    let out = povrs(&[&input, "+Oq.png", "+W64", "+H48", "+A0.3", "-V"], &dir);
    assert!(out.status.success());
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(pixels(&dir.join("v.png")), pixels(&dir.join("q.png")));
    assert_eq!(pixels(&dir.join("pv.png")), pixels(&dir.join("q.png")));
}

#[test]
fn contact_sheet_in_docs_is_what_the_command_makes() {
    let dir = scratch("contact-sheet");
    let root = repo();
    let out = povrs(
        &[
            "contact-sheet",
            "--root",
            root.to_str().unwrap(),
            "--out",
            "sheet.png",
        ],
        &dir,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Compared without printing the pixels (a stale sheet would flood the log).
    assert!(
        pixels(&dir.join("sheet.png")) == pixels(&root.join("docs/lecture-contact-sheet.png")),
        "docs/lecture-contact-sheet.png is stale: regenerate it with `povrs contact-sheet`"
    );
}

#[test]
fn large_mesh_output_is_byte_identical_for_any_thread_count() {
    // Above the size where the BVH is built with the quicker preset, in parallel.
    let dir = scratch("threads-mesh");
    let out = povrs(&["generate", "--triangles", "250000", "-o", "m.pov"], &dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut files = Vec::new();
    for threads in ["1", "2"] {
        let name = format!("t{threads}.png");
        let out = Command::new(env!("CARGO_BIN_EXE_povrs"))
            .args([
                "render",
                "m.pov",
                "-W",
                "120",
                "-H",
                "90",
                "--antialias",
                "0.3",
                "--threads",
                threads,
                "-o",
                &name,
                "-q",
            ])
            .env("RAYON_NUM_THREADS", threads)
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        files.push(fs::read(dir.join(&name)).unwrap());
    }
    assert_eq!(files[0], files[1]);
}

/// A fresh folder under /tmp (POV-Ray, with Debian's `povray.conf`, may write there).
fn tmp_scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("povrs-cli-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
}

/// The settings of `+W48 +H36 +A0.1 +R2 -J -D -V +FN` as an INI file, with a `[Big]`
/// section, next to a copy of the lecture's phong-10 scene.
const TEST_INI: &str = "; povrs test\n\
    Input_File_Name = scene.pov   ; the scene\n\
    Output_File_Name=ini.png\n\
    Width=48\n\
    HEIGHT = 36\n\
    Antialias=on\n\
    Antialias_Threshold=0.1\n\
    Antialias_Depth=2\n\
    Jitter=off\n\
    Display=off\n\
    Verbose=false\n\
    Output_File_Type=N\n\
    \n\
    [Big]\n\
    Width=96\n";

fn write_ini_scene(dir: &Path) {
    fs::copy(
        repo().join("scenes/lecture/phong-10.pov"),
        dir.join("scene.pov"),
    )
    .unwrap();
    fs::write(dir.join("test.ini"), TEST_INI).unwrap();
}

#[test]
fn ini_files_do_what_the_same_switches_do() {
    let dir = tmp_scratch("ini");
    write_ini_scene(&dir);
    let ok = |out: &Output| {
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    let out = povrs(&["test.ini"], &dir);
    ok(&out);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !stderr.contains("povrs: wrote"),
        "Verbose=false is -V: {stderr}"
    );
    let out = povrs(
        &[
            "+Iscene.pov",
            "+Osw.png",
            "+W48",
            "+H36",
            "+A0.1",
            "+R2",
            "-J",
            "-D",
            "-V",
            "+FN",
        ],
        &dir,
    );
    ok(&out);
    assert_eq!(
        fs::metadata(dir.join("ini.png")).unwrap().len(),
        fs::metadata(dir.join("sw.png")).unwrap().len()
    );
    assert_eq!(pixels(&dir.join("ini.png")), pixels(&dir.join("sw.png")));

    // A section; switches and `Key=Value` after the file win; several files in order.
    fs::write(
        dir.join("small.ini"),
        "Width=16\nOutput_File_Name=small.png\n",
    )
    .unwrap();
    ok(&povrs(&["test.ini[big]", "+Obig.png"], &dir));
    let big = image::open(dir.join("big.png")).unwrap();
    assert_eq!((big.width(), big.height()), (96, 36));
    ok(&povrs(&["test.ini", "small", "Height=12"], &dir));
    let small = image::open(dir.join("small.png")).unwrap();
    assert_eq!((small.width(), small.height()), (16, 12));

    // Unknown and unsupported keys warn by name; the render goes on.
    fs::write(
        dir.join("warn.ini"),
        "test.ini\nVerbose=on\nFrobnicate=1\nPost_Scene_Command=touch ran\nOutput_File_Name=w.png\n",
    )
    .unwrap();
    let out = povrs(&["warn.ini"], &dir);
    ok(&out);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("warn.ini:3: unknown INI option `Frobnicate`"),
        "{stderr}"
    );
    assert!(
        stderr.contains("warn.ini:4:") && stderr.contains("not run"),
        "{stderr}"
    );
    assert!(!dir.join("ran").exists());
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn bad_ini_files_fail_with_their_place_and_write_nothing() {
    let dir = tmp_scratch("bad-ini");
    fs::copy(
        repo().join("scenes/lecture/phong-10.pov"),
        dir.join("scene.pov"),
    )
    .unwrap();
    let out = povrs(&["missing.ini", "+Iscene.pov"], &dir);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing.ini"));
    // (file, its text, the arguments, what the message must hold)
    let cases: [(&str, &str, &[&str], &[&str]); 3] = [
        (
            "bad.ini",
            "Input_File_Name=scene.pov\n\nWidth=abc\n",
            &["bad.ini"],
            &["bad.ini:3:", "abc"],
        ),
        (
            "nokey.ini",
            "Input_File_Name=scene.pov\n= 3\n",
            &["+W8", "+H8", "nokey.ini"],
            &["nokey.ini:2:"],
        ),
        (
            "nested.ini",
            "Input_File_Name=scene.pov\nnone_such\n",
            &["nested.ini"],
            &["nested.ini:2:", "none_such"],
        ),
    ];
    for (file, text, args, says) in cases {
        fs::write(dir.join(file), text).unwrap();
        let out = povrs(args, &dir);
        assert!(!out.status.success());
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(says.iter().all(|s| stderr.contains(s)), "{stderr}");
    }
    let pngs = fs::read_dir(&dir)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "png")
        })
        .count();
    assert_eq!(pngs, 0, "nothing written");
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn an_ini_file_renders_as_pov_ray_renders_it() {
    if !common::povray_or_skip("an_ini_file_renders_as_pov_ray_renders_it") {
        return;
    }
    let dir = tmp_scratch("ini-povray");
    write_ini_scene(&dir);
    common::ok(povrs(&["test.ini[Big]", "Output_File_Name=ours.png"], &dir));
    let theirs = Command::new("povray")
        .args(["test.ini[Big]", "Output_File_Name=theirs.png"])
        .current_dir(&dir)
        .output()
        .expect("povray runs");
    assert!(
        theirs.status.success() && dir.join("theirs.png").is_file(),
        "{}",
        String::from_utf8_lossy(&theirs.stderr)
    );
    let load = |n: &str| image::open(dir.join(n)).unwrap().to_rgb8();
    let m = povrs::compare::compare(&load("ours.png"), &load("theirs.png")).unwrap();
    assert!(m.psnr >= 45.0 && m.within2 >= 99.0, "{m:?}");
    let _ = fs::remove_dir_all(&dir);
}

/// `+FN16`, `+FP`, `+FP16`, `+FT` and `+FC`: each file has POV-Ray's name and POV-Ray's
/// pixels (16-bit samples compared exactly), with the scene's gradients and an area outside
/// 0–1 to clip.
#[test]
fn output_formats_have_pov_ray_names_and_pixels() {
    if !common::povray_or_skip("output_formats_have_pov_ray_names_and_pixels") {
        return;
    }
    let dir = tmp_scratch("formats");
    fs::write(
        dir.join("f.pov"),
        "#version 3.7;
         global_settings { assumed_gamma 1 }
         camera { location <0, 0, -4> look_at 0 }
         light_source { <4, 6, -6> rgb 1.6 }
         plane { z, 2 pigment { gradient x color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.2>] } } }
         sphere { 0, 1.2 pigment { rgb <0.9, 0.7, 0.3> } finish { phong 1 } }",
    )
    .unwrap();
    for (switch, ext) in [
        ("+FN16", "png"),
        ("+FP", "ppm"),
        ("+FP16", "ppm"),
        ("+FT", "tga"),
        ("+FC", "tga"),
    ] {
        for d in ["ours", "theirs"] {
            let sub = dir.join(d);
            let _ = fs::remove_dir_all(&sub);
            fs::create_dir_all(&sub).unwrap();
            fs::copy(dir.join("f.pov"), sub.join("f.pov")).unwrap();
        }
        let args = ["+If.pov", "+W64", "+H48", "-A", "-D", "-V", switch];
        let ours = povrs(&args, &dir.join("ours"));
        assert!(
            ours.status.success(),
            "{switch}: {}",
            String::from_utf8_lossy(&ours.stderr)
        );
        let theirs = Command::new("povray")
            .args(args)
            .current_dir(dir.join("theirs"))
            .output()
            .expect("povray runs");
        assert!(theirs.status.success(), "{switch}: POV-Ray failed");
        let name = format!("f.{ext}");
        let load = |d: &str| {
            let path = dir.join(d).join(&name);
            assert!(path.is_file(), "{switch}: {d} wrote no {name}");
            image::open(&path).unwrap()
        };
        let (a, b) = (load("ours"), load("theirs"));
        assert_eq!(a.color(), b.color(), "{switch}");
        assert!(
            a.to_rgb16().into_raw() == b.to_rgb16().into_raw(),
            "{switch}: the pixels differ"
        );
    }
    let _ = fs::remove_dir_all(&dir);
}

/// The samples of an OpenEXR file: per channel (sorted by name) its name and the bits of
/// its half-float samples, and the file's compression.
fn exr_samples(path: &Path) -> (Vec<(String, Vec<u16>)>, String) {
    use exr::prelude::*;
    let image = read_all_flat_layers_from_file(path).expect("a readable OpenEXR file");
    let layer = &image.layer_data[0];
    let channels = layer
        .channel_data
        .list
        .iter()
        .map(|c| {
            let bits = match &c.sample_data {
                FlatSamples::F16(v) => v.iter().map(|h| h.to_bits()).collect(),
                other => panic!("{}: not half floats: {other:?}", path.display()),
            };
            (c.name.to_string(), bits)
        })
        .collect();
    (channels, format!("{:?}", layer.encoding.compression))
}

/// The pixel data of a Radiance HDR file: what follows its `-Y h +X w` line.
fn hdr_data(path: &Path) -> Vec<u8> {
    let bytes = fs::read(path).unwrap();
    let at = bytes
        .windows(3)
        .position(|w| w == b"-Y ")
        .expect("a resolution line");
    let end = at + bytes[at..].iter().position(|&b| b == b'\n').unwrap() + 1;
    bytes[end..].to_vec()
}

/// `povrs render --alpha` writes an RGBA PNG whose background is transparent, `--format
/// exr` and `--format hdr` name their files `.exr` and `.hdr`, and a shard refuses an
/// alpha channel (its part is an RGB PNG).
#[test]
fn render_alpha_and_float_formats() {
    let dir = tmp_scratch("render-alpha");
    fs::write(
        dir.join("s.pov"),
        "#version 3.7;
         global_settings { assumed_gamma 1 }
         camera { location <0, 0, -4> look_at 0 }
         light_source { <4, 6, -6> rgb 1 }
         sphere { 0, 1 pigment { rgbt <1, 0.5, 0.2, 0.5> } }",
    )
    .unwrap();
    let size = ["-W", "32", "-H", "24", "-q"];
    common::ok(povrs(
        &[&["render", "s.pov", "--alpha"], &size[..]].concat(),
        &dir,
    ));
    let img = image::open(dir.join("s.png")).unwrap().to_rgba8();
    assert_eq!(
        img.get_pixel(0, 0).0,
        [0, 0, 0, 0],
        "transparent background"
    );
    let centre = img.get_pixel(16, 12).0;
    assert!(
        centre[3] > 0 && centre[3] < 255,
        "half transparent: {centre:?}"
    );
    for format in ["exr", "hdr"] {
        let args = [
            &["render", "s.pov", "--alpha", "--format", format],
            &size[..],
        ]
        .concat();
        let out = povrs(&args, &dir);
        let out = common::ok(out);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(dir.join(format!("s.{format}")).is_file(), "{format}");
        // `-q` prints nothing, not even that HDR drops the alpha channel.
        assert!(stderr.is_empty(), "{stderr}");
    }
    let (channels, _) = exr_samples(&dir.join("s.exr"));
    let names: Vec<&str> = channels.iter().map(|c| c.0.as_str()).collect();
    assert_eq!(names, ["A", "B", "G", "R"]);
    let out = povrs(
        &[
            "render", "s.pov", "--alpha", "--shard", "1/2", "-W", "32", "-H", "64", "-q",
        ],
        &dir,
    );
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--alpha"));
    let _ = fs::remove_dir_all(&dir);
}

/// `+UA` (alpha channel) in PNG (8 and 16 bits) and Targa, with and without
/// anti-aliasing, `+FE` (OpenEXR, with and without alpha), `+FH` (Radiance HDR) and
/// `+FP +UA`: every sample as POV-Ray writes it, on a scene without a background
/// (transparent), with transmitting, filtering and refracting surfaces, a reflection
/// and a colour brighter than 1, and on ones with a partly transparent background, a
/// sky sphere and a fog; working gamma 2.2, texture patterns and a trace level limit; no
/// `#version` (the pre-3.7 rules); a rainbow and dispersion.
#[test]
fn alpha_exr_and_hdr_output_match_pov_ray() {
    if !common::povray_or_skip("alpha_exr_and_hdr_output_match_pov_ray") {
        return;
    }
    let dir = tmp_scratch("alpha");
    let scenes = [
        "#version 3.7;
         global_settings { assumed_gamma 1.0 }
         camera { location <0, 1, -4> look_at <0, 0.5, 0> }
         light_source { <3, 5, -4> rgb 1 }
         plane { y, -0.5 pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> } finish { reflection 0.3 } }
         sphere { <-1, 0.5, 0>, 0.7 pigment { rgbt <1, 0.3, 0.2, 0.6> } }
         sphere { <0.8, 0.5, 0.5>, 0.7 pigment { rgbf <0.2, 1, 0.3, 0.7> }
                  interior { ior 1.3 } finish { phong 1 } }
         sphere { <0.2, 1.6, 0.5>, 0.4 pigment { rgb <2, 2, 0.5> } }",
        "#version 3.7;
         global_settings { assumed_gamma 1.0 }
         camera { location <0, 1, -4> look_at <0, 0.5, 0> }
         light_source { <3, 5, -4> rgb 1 }
         background { rgbt <0.3, 0.5, 0.9, 0.4> }
         sky_sphere { pigment { gradient y color_map { [0 rgbt <1, 0.5, 0.2, 0.5>] [1 rgbt <0.2, 0.3, 1, 0.3>] } } }
         sphere { <-1, 0.5, 0>, 0.7 pigment { rgbt <1, 0.3, 0.2, 0.6> } }
         sphere { <0.8, 0.5, 0.5>, 0.7 pigment { rgbf <0.2, 1, 0.3, 0.7> }
                  interior { ior 1.3 } finish { phong 1 reflection 0.2 } }
         fog { distance 8 rgbt <0.5, 0.5, 0.5, 0.2> }",
        // Working gamma 2.2 (OpenEXR and HDR decode it), texture patterns of
        // transparent entries, a trace level limit.
        "#version 3.7;
         global_settings { assumed_gamma 2.2 max_trace_level 3 }
         camera { location <0, 1, -4> look_at <0, 0.5, 0> }
         light_source { <3, 5, -4> rgb 1 }
         box { -1, 1 texture { checker texture { pigment { rgbt <1, 0, 0, 0.8> } }
                 texture { pigment { rgbf <0, 1, 0, 0.5> } finish { reflection 0.5 } } scale 0.5 }
               rotate <20, 30, 0> }
         sphere { <1.5, 0.5, 1>, 0.7 texture { gradient x
                  texture_map { [0 pigment { rgbt <1, 1, 0, 1> }] [1 pigment { rgb 1 }] } } }
         sphere { <-1.5, 0.5, 1>, 0.5 pigment { rgbt 0.9 } interior { ior 1.5 } }",
        // No #version: the pre-3.7 rules, where the background with an alpha channel is
        // transparent black whatever its colour and the sky sphere.
        "camera { location <0, 1, -4> look_at <0, 0.5, 0> }
         light_source { <3, 5, -4> rgb 1 }
         background { rgbt <0.3, 0.5, 0.9, 0.5> }
         sky_sphere { pigment { rgbt <1, 0.5, 0.2, 0.3> } }
         sphere { <-1, 0.5, 0>, 0.7 pigment { rgbt <1, 0.3, 0.2, 0.6> } }
         sphere { <0.8, 0.5, 0.5>, 0.7 pigment { rgbf <0.2, 1, 0.3, 0.7> } finish { reflection 0.4 } }
         plane { y, -1 pigment { rgb 1 } finish { reflection 0.5 } }",
        // A rainbow of transmitting colours over a transparent background, a dispersing
        // sphere (its bands' mean is opaque).
        "#version 3.7;
         global_settings { assumed_gamma 1.0 }
         camera { location <0, 1, -4> look_at <0, 1, 0> }
         light_source { <3, 5, -4> rgb 1 }
         background { rgbt <0.3, 0.4, 0.5, 0.5> }
         rainbow { angle 42.5 width 5 distance 1.0e7 direction <-0.2, -0.2, 1>
                   color_map { [0 rgbt <1, 0, 0, 0.5>] [0.5 rgbt <0, 1, 0, 0.5>]
                               [1 rgbt <0, 0, 1, 0.5>] } }
         sphere { <0.8, 0.5, -0.5>, 0.8 pigment { rgbf <1, 1, 1, 0.9> }
                  interior { ior 1.5 dispersion 1.1 dispersion_samples 7 } }",
    ];
    let runs: [(&[&str], &str); 10] = [
        (&["+UA"], "png"),
        (&["+UA", "+A0.3"], "png"),
        (&["+UA", "+FN16"], "png"),
        (&["+UA", "+FT"], "tga"),
        (&["+UA", "+FC", "+A0.3"], "tga"),
        (&["+FE"], "exr"),
        (&["+FE", "+UA", "+A0.3"], "exr"),
        (&["+FH"], "hdr"),
        (&["+FH", "+UA"], "hdr"),
        (&["+FP", "+UA"], "ppm"),
    ];
    for (n, scene) in scenes.iter().enumerate() {
        for (switches, ext) in runs {
            let what = format!("scene {n} {switches:?}");
            for d in ["ours", "theirs"] {
                let sub = dir.join(d);
                let _ = fs::remove_dir_all(&sub);
                fs::create_dir_all(&sub).unwrap();
                fs::write(sub.join("a.pov"), scene).unwrap();
            }
            let args = [&["+Ia.pov", "+W80", "+H60", "-D", "-V"], switches].concat();
            let ours = povrs(&args, &dir.join("ours"));
            assert!(
                ours.status.success(),
                "{what}: {}",
                String::from_utf8_lossy(&ours.stderr)
            );
            let theirs = Command::new("povray")
                .args(&args)
                .current_dir(dir.join("theirs"))
                .output()
                .expect("povray runs");
            assert!(theirs.status.success(), "{what}: POV-Ray failed");
            let name = format!("a.{ext}");
            let path = |d: &str| {
                let p = dir.join(d).join(&name);
                assert!(p.is_file(), "{what}: {d} wrote no {name}");
                p
            };
            match ext {
                "exr" => {
                    let (a, b) = (exr_samples(&path("ours")), exr_samples(&path("theirs")));
                    assert_eq!(a.1, b.1, "{what}: compression");
                    let names = |x: &[(String, Vec<u16>)]| -> Vec<String> {
                        x.iter().map(|c| c.0.clone()).collect()
                    };
                    assert_eq!(names(&a.0), names(&b.0), "{what}: channels");
                    for ((name, x), (_, y)) in a.0.iter().zip(&b.0) {
                        let first = x.iter().zip(y).position(|(p, q)| p != q);
                        assert!(
                            first.is_none(),
                            "{what}: channel {name} differs first at sample {first:?}: \
                             {:?} against {:?}",
                            first.map(|i| exr::prelude::f16::from_bits(x[i])),
                            first.map(|i| exr::prelude::f16::from_bits(y[i]))
                        );
                    }
                }
                "hdr" => assert!(
                    hdr_data(&path("ours")) == hdr_data(&path("theirs")),
                    "{what}: the pixel data differ"
                ),
                _ => {
                    let (a, b) = (
                        image::open(path("ours")).unwrap(),
                        image::open(path("theirs")).unwrap(),
                    );
                    assert_eq!(a.color(), b.color(), "{what}");
                    assert!(
                        a.to_rgba16().into_raw() == b.to_rgba16().into_raw(),
                        "{what}: the pixels differ"
                    );
                }
            }
        }
    }
    let _ = fs::remove_dir_all(&dir);
}

/// `Declare=NAME=VALUE` on the command line and in an INI file gives the scene a float
/// before it is read, as POV-Ray does (the same image), and `render --declare` too.
#[test]
fn declared_floats_reach_the_scene_as_in_pov_ray() {
    let dir = tmp_scratch("declare");
    fs::write(
        dir.join("d.pov"),
        "#version 3.7;
         global_settings { assumed_gamma 1 }
         #ifndef (Size) #declare Size = 1; #end
         camera { location <0, 0, -4> look_at 0 }
         light_source { <4, 6, -6> rgb 1 }
         sphere { 0, Size pigment { rgb <1, 0.5, 0.2> * Shade } }",
    )
    .unwrap();
    fs::write(dir.join("d.ini"), "Declare=Shade=0.5\n").unwrap();
    let run = |args: &[&str]| {
        let out = povrs(args, &dir);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    let pov = ["+Id.pov", "+W40", "+H30", "-A", "-D", "-V", "d.ini"];
    run(&[&pov[..], &["Declare=Size=0.5", "+Oini.png"]].concat());
    run(&[
        "render",
        "d.pov",
        "-W",
        "40",
        "-H",
        "30",
        "-q",
        "--declare",
        "Size=0.5",
        "--declare",
        "Shade=0.5",
        "-o",
        "flag.png",
    ]);
    run(&[
        "render",
        "d.pov",
        "-W",
        "40",
        "-H",
        "30",
        "-q",
        "--declare",
        "Shade=0.5",
        "-o",
        "big.png",
    ]);
    assert_eq!(pixels(&dir.join("ini.png")), pixels(&dir.join("flag.png")));
    assert_ne!(pixels(&dir.join("ini.png")), pixels(&dir.join("big.png")));
    let bad = povrs(
        &["+Id.pov", "+W40", "+H30", "Declare=Size=big", "+Obad.png"],
        &dir,
    );
    assert!(!bad.status.success() && !dir.join("bad.png").exists());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("`big` is not a float"));
    if common::povray_or_skip("declared_floats_reach_the_scene_as_in_pov_ray") {
        let theirs = Command::new("povray")
            .args([&pov[..], &["Declare=Size=0.5", "+Otheirs.png"]].concat())
            .current_dir(&dir)
            .output()
            .expect("povray runs");
        assert!(theirs.status.success(), "POV-Ray failed");
        assert_eq!(
            pixels(&dir.join("ini.png")),
            pixels(&dir.join("theirs.png"))
        );
    }
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn output_dash_writes_the_image_to_standard_output() {
    let dir = tmp_scratch("stdout");
    fs::copy(
        repo().join("scenes/lecture/phong-10.pov"),
        dir.join("scene.pov"),
    )
    .unwrap();
    ok(povrs(
        &["+Iscene.pov", "+Ofile.png", "+W32", "+H24", "-V"],
        &dir,
    ));
    // `+O-` and `-O-` both mean standard output, as in POV-Ray; no file is written.
    for switch in ["+O-", "-O-"] {
        let out = povrs(&["+Iscene.pov", switch, "+W32", "+H24", "-V"], &dir);
        let out = ok(out);
        let png = image::load_from_memory(&out.stdout).unwrap().to_rgb8();
        assert_eq!(png.as_raw(), &pixels(&dir.join("file.png")), "{switch}");
        assert!(!dir.join("-.png").exists() && !dir.join("-").exists());
    }
    let _ = fs::remove_dir_all(&dir);
}

//! Animations as POV-Ray runs them: `scenes/animation/orbit.ini` renders four frames
//! whose pixels are POV-Ray's references for the same clocks; subsets, steps, `+C`
//! (continue) and the numbered names follow POV-Ray's rules; `povrs render --frames`
//! gives the same files; an output file outside the permitted folders is refused. With
//! POV-Ray installed, both renderers render the same animations to the same file names
//! and pixels.

mod common;

use std::fs;
use std::path::{Path, PathBuf};

use common::{ok, povray_or_skip, povrs, repo, scratch_in};
use povrs::compare::compare;

/// A scratch folder holding the orbit scene and its INI file.
fn orbit_folder(name: &str) -> PathBuf {
    let d = scratch_in("animation", name);
    for f in ["orbit.pov", "orbit.ini"] {
        fs::copy(repo().join("scenes/animation").join(f), d.join(f)).unwrap();
    }
    d
}

fn rgb(path: &Path) -> image::RgbImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8()
}

/// The PNG files in `dir`, sorted.
fn pngs(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".png"))
        .collect();
    v.sort();
    v
}

#[test]
fn ini_frames_are_pov_rays_frames_for_each_clock() {
    let d = orbit_folder("ini");
    ok(povrs(&["orbit.ini", "-V"], &d));
    assert_eq!(
        pngs(&d),
        ["orbit1.png", "orbit2.png", "orbit3.png", "orbit4.png"]
    );
    // Cyclic, four frames: clocks 0, 0.25, 0.5 and 0.75, whose references POV-Ray made.
    for (frame, clock) in [(1, "0"), (2, "0.25"), (3, "0.5"), (4, "0.75")] {
        let ours = rgb(&d.join(format!("orbit{frame}.png")));
        let reference = rgb(&repo().join(format!("reference/animation-orbit-{clock}.png")));
        let m = compare(&ours, &reference).unwrap();
        assert!(
            m.psnr >= 45.0 && m.within2 >= 99.9,
            "frame {frame} (clock {clock}): {m:?}"
        );
        // And each frame is the still rendered at its clock, byte for byte.
        let still = format!("still{frame}.png");
        ok(povrs(
            &[
                "+Iorbit.pov",
                &format!("+O{still}"),
                &format!("+K{clock}"),
                "+W240",
                "+H180",
                "-V",
            ],
            &d,
        ));
        assert_eq!(
            fs::read(d.join(&still)).unwrap(),
            fs::read(d.join(format!("orbit{frame}.png"))).unwrap(),
            "frame {frame}"
        );
    }
}

#[test]
fn subsets_steps_and_continue_as_pov_ray() {
    let d = orbit_folder("subset");
    // +SF2 +EF3: frames 2 and 3 only.
    ok(povrs(
        &["orbit.ini", "+SF2", "+EF3", "+W48", "+H36", "-V"],
        &d,
    ));
    assert_eq!(pngs(&d), ["orbit2.png", "orbit3.png"]);
    // +C leaves a file that exists as it is and renders the missing ones.
    fs::write(d.join("orbit2.png"), b"kept").unwrap();
    fs::remove_file(d.join("orbit3.png")).unwrap();
    ok(povrs(
        &["orbit.ini", "+SF2", "+EF3", "+W48", "+H36", "+C", "-V"],
        &d,
    ));
    assert_eq!(fs::read(d.join("orbit2.png")).unwrap(), b"kept");
    assert!(rgb(&d.join("orbit3.png")).width() == 48);
    // A fraction of the frames, and a step; the digits come from the final frame.
    let e = orbit_folder("fraction");
    ok(povrs(
        &[
            "orbit.ini",
            "+KFF11",
            "+EF0.5",
            "+STP4",
            "+Of.png",
            "+W16",
            "+H12",
            "-V",
        ],
        &e,
    ));
    // 12 frames (11, plus 1 for a cyclic animation), end 12 × 0.5 = 6: frames 1 and 5.
    assert_eq!(pngs(&e), ["f01.png", "f05.png"]);
}

/// Renders orbit.pov's four cyclic frames with `povrs render` as `r1.png` … in `d`,
/// with `extra` arguments.
fn render_frames(d: &Path, extra: &[&str]) {
    let mut args = vec![
        "render",
        "orbit.pov",
        "-o",
        "r.png",
        "-W",
        "64",
        "-H",
        "48",
        "--frames",
        "1:4",
        "--cyclic",
        "-q",
    ];
    args.extend_from_slice(extra);
    ok(povrs(&args, d));
}

#[test]
fn render_subcommand_frames_equal_the_ini_frames() {
    let d = orbit_folder("subcommand");
    ok(povrs(&["orbit.ini", "+W64", "+H48", "-V"], &d));
    render_frames(&d, &["--clock-range", "0:1"]);
    for f in 1..=4 {
        assert_eq!(
            fs::read(d.join(format!("orbit{f}.png"))).unwrap(),
            fs::read(d.join(format!("r{f}.png"))).unwrap(),
            "frame {f}"
        );
    }
    // A subset and a continue on the subcommand too.
    fs::remove_file(d.join("r3.png")).unwrap();
    fs::write(d.join("r2.png"), b"kept").unwrap();
    render_frames(&d, &["--subset", "2:3", "--continue"]);
    assert_eq!(fs::read(d.join("r2.png")).unwrap(), b"kept");
    assert_eq!(
        fs::read(d.join("orbit3.png")).unwrap(),
        fs::read(d.join("r3.png")).unwrap()
    );
    assert!(!d.join("r1.png").exists() || fs::read(d.join("r1.png")).unwrap() != b"kept");
}

#[test]
fn an_output_outside_the_permitted_folders_is_refused() {
    // Debian's rules (and povrs's built-in copy) let a render write in the current
    // folder and under /tmp only.
    let outside = PathBuf::from(format!("/var/tmp/povrs-refused-{}", std::process::id()));
    if fs::create_dir_all(&outside).is_err() {
        eprintln!("NOTICE: /var/tmp is not writable here; test skipped");
        return;
    }
    let d = orbit_folder("refused");
    let target = outside.join("frame.png");
    let out = povrs(
        &[
            "orbit.ini",
            &format!("+O{}", target.display()),
            "+W16",
            "+H12",
            "-V",
        ],
        &d,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    let _ = fs::remove_dir_all(&outside);
    assert!(!out.status.success());
    assert!(
        err.contains("not permitted") && err.contains("frame1.png"),
        "{err}"
    );
    assert!(pngs(&d).is_empty());
}

/// Runs `povray` with `args` in `dir`.
fn povray(args: &[&str], dir: &Path) {
    let out = std::process::Command::new("povray")
        .args(args)
        .args(["-D", "-GA", "+WT1"])
        .current_dir(dir)
        .output()
        .expect("povray runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn pov_ray_renders_the_same_frames_and_names() {
    if !povray_or_skip("pov_ray_renders_the_same_frames_and_names") {
        return;
    }
    // The frame identifiers move the spheres: frame_number, final_frame, clock_delta,
    // initial_clock, final_clock and clock_on each change a position.
    let scene = "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n\
        camera { location <0, 0, -6> look_at 0 }\nlight_source { <2, 4, -5> rgb 1 }\n\
        sphere { <frame_number / (final_frame + 1) - 0.5, clock_delta, 0>, 0.5 pigment { rgb <1, 0.3, 0.2> } }\n\
        sphere { <clock - 1, initial_clock - 1, final_clock>, 0.4 + 0.2 * clock_on pigment { rgb <0.2, 0.5, 1> } }\n\
        sphere { <initial_frame / 5 - 1, -1, 0>, 0.3 pigment { rgb 1 } }\n";
    let cases: &[&[&str]] = &[
        &[
            "+KFI2", "+KFF13", "+KI-1", "+KF2", "+SF3", "+EF0.5", "+STP2",
        ],
        &["+KFF5", "+KC", "+Oframes/"],
        &["+KFI0", "+KFF3", "+Oshot.jpg"],
        &["+K0.7"],
    ];
    for (i, case) in cases.iter().enumerate() {
        let theirs = scratch_in("animation-povray", &format!("pov{i}"));
        let ours = scratch_in("animation-povray", &format!("povrs{i}"));
        for d in [&theirs, &ours] {
            fs::write(d.join("frames.pov"), scene).unwrap();
            fs::create_dir_all(d.join("frames")).unwrap();
        }
        let mut args = vec!["+Iframes.pov", "+W40", "+H30", "-V"];
        args.extend_from_slice(case);
        povray(&args, &theirs);
        // POV-Ray's rules let a render write in the current folder, not in `frames/`:
        // a user's povray.conf permits the scratch folder.
        let home = ours.join("home");
        fs::create_dir_all(home.join(".povray/3.7")).unwrap();
        fs::write(
            home.join(".povray/3.7/povray.conf"),
            format!("[Permitted Paths]\nread+write* = {}\n", ours.display()),
        )
        .unwrap();
        let run = std::process::Command::new(env!("CARGO_BIN_EXE_povrs"))
            .args(&args)
            .env("HOME", &home)
            .current_dir(&ours)
            .output()
            .unwrap();
        ok(run);
        let names = |d: &Path| {
            let mut v = pngs(d);
            v.extend(
                pngs(&d.join("frames"))
                    .into_iter()
                    .map(|n| format!("frames/{n}")),
            );
            v
        };
        assert_eq!(names(&ours), names(&theirs), "{case:?}");
        assert!(!names(&ours).is_empty(), "{case:?}");
        for n in names(&ours) {
            let m = compare(&rgb(&ours.join(&n)), &rgb(&theirs.join(&n))).unwrap();
            assert!(m.identical(), "{case:?} {n}: {m:?}");
        }
    }
}

#[test]
fn shell_outs_run_only_where_allowed_in_pov_rays_order() {
    let d = orbit_folder("shellout");
    let outside = d.join("outside-target");
    fs::write(
        d.join("povray.conf"),
        "[File I/O Security]\nrestricted\n[Shellout Security]\nforbidden\n[Permitted Paths]\nread+write = .\n",
    )
    .unwrap();
    fs::write(
        d.join("shell.ini"),
        format!(
            "orbit.ini\nWidth=16\nHeight=12\n\
             Pre_Scene_Command=touch {}\n\
             Pre_Frame_Command=echo pre-frame %n %k %o %w %h %s >> log.txt\n\
             Post_Frame_Command=sh -c 'echo post-frame %n; test %n -ne 2' >> log.txt\n\
             Post_Frame_Return=s\n\
             Post_Scene_Command=echo post-scene %n 100%% >> log.txt\n",
            outside.display()
        ),
    )
    .unwrap();
    // Forbidden: nothing runs, each key is named once, the frames still render.
    let out = ok(povrs(
        &["--povray-conf", "povray.conf", "shell.ini", "-V"],
        &d,
    ));
    let err = String::from_utf8_lossy(&out.stderr);
    for key in [
        "Pre_Scene_Command",
        "Pre_Frame_Command",
        "Post_Frame_Command",
    ] {
        assert_eq!(
            err.matches(&format!("`{key}`: shell-outs are forbidden"))
                .count(),
            1,
            "{err}"
        );
    }
    assert!(!outside.exists() && !d.join("log.txt").exists());
    // A command that was not allowed counts as failed (exit 1), as in POV-Ray, so
    // Post_Frame_Return=s stops after the first frame.
    assert_eq!(pngs(&d), ["orbit1.png"]);
    // Allowed: run in POV-Ray's order, with its substitutions; the post-frame command
    // fails at frame 2, which skips the remaining frames; post-scene still runs.
    for f in pngs(&d) {
        fs::remove_file(d.join(f)).unwrap();
    }
    ok(povrs(
        &[
            "--povray-conf",
            "povray.conf",
            "--allow-shellout",
            "shell.ini",
            "-V",
        ],
        &d,
    ));
    assert!(outside.exists());
    assert_eq!(
        fs::read_to_string(d.join("log.txt")).unwrap(),
        "pre-frame 1 0.000000 orbit1.png 16 12 orbit.pov\npost-frame 1\n\
         pre-frame 2 0.250000 orbit2.png 16 12 orbit.pov\npost-frame 2\npost-scene 2 100%\n"
    );
    assert_eq!(pngs(&d), ["orbit1.png", "orbit2.png"]);
}

//! `povrs suite`, the example-suite scoreboard: its committed files agree with each other
//! and with the README, the whole pipeline works on a small examples folder with a
//! stand-in `povray`, and (where POV-Ray and its examples are installed) the committed
//! POV-Ray renders are what POV-Ray renders now. Without POV-Ray or its examples that last
//! test fails when `CI` is set and is skipped with a notice otherwise.

mod common;

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Output;

use povrs::cli::suite::cache::PovrayStatus;
use povrs::cli::suite::classify::Status;
use povrs::cli::suite::table::{self, Counts, Row};
use povrs::cli::suite::{self as suite, summary};

use common::{povrs, repo};

fn read(path: &Path) -> String {
    fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn committed_results() -> (String, Vec<Row>) {
    let text = read(&repo().join(suite::RESULTS_FILE));
    let rows = table::read_results(&text).unwrap();
    (text, rows)
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

#[test]
fn readme_suite_block_matches_the_committed_results() {
    let (results, rows) = committed_results();
    let block = summary::readme_block(&results, suite::RESULTS_FILE, &rows);
    let readme = read(&repo().join("README.md"));
    let current = summary::current_block(&readme).expect("README.md has the suite block markers");
    assert!(
        current == block,
        "README.md's suite block is stale against {}: run `povrs suite --readme`\n\
         --- README ---\n{current}\n--- from the results ---\n{block}",
        suite::RESULTS_FILE
    );
}

#[test]
fn committed_results_meet_the_floor() {
    let (_, rows) = committed_results();
    let floor = table::read_floor(&read(&repo().join(suite::FLOOR_FILE))).unwrap();
    let below = table::below_floor(&Counts::of(&rows), &floor);
    assert!(
        below.is_empty(),
        "the committed results are below the committed floor: {below:?}"
    );
}

#[test]
fn committed_references_cover_the_results() {
    let dir = repo().join(suite::REFERENCE_DIR);
    let refs = table::read_references(&read(&dir.join("povray.tsv"))).unwrap();
    let (_, rows) = committed_results();
    let by_scene: BTreeMap<&str, &Row> = rows.iter().map(|r| (r.scene.as_str(), r)).collect();
    let mut listed = BTreeSet::new();
    for r in &refs {
        let png = suite::reference_png(&dir, &r.scene);
        listed.insert(png.clone());
        if r.status == PovrayStatus::Rendered {
            let img = image::open(&png)
                .unwrap_or_else(|e| panic!("{}: {e}", png.display()))
                .to_rgb8();
            assert_eq!(
                img.dimensions(),
                (suite::WIDTH, suite::HEIGHT),
                "{}",
                r.scene
            );
        } else {
            assert!(
                !png.exists(),
                "{}: POV-Ray did not render it",
                png.display()
            );
        }
        let row = by_scene
            .get(r.scene.as_str())
            .unwrap_or_else(|| panic!("{} is not in the results", r.scene));
        let expected = match r.status {
            PovrayStatus::Rendered => row.status.counts(),
            PovrayStatus::Failed => row.status == Status::PovrayFailed,
            PovrayStatus::Timeout => row.status == Status::PovrayTimeout,
        };
        assert!(
            expected,
            "{}: POV-Ray {:?}, results {:?}",
            r.scene, r.status, row.status
        );
    }
    // Every still of the results has a committed POV-Ray outcome, and no PNG is stray.
    let stills = rows
        .iter()
        .filter(|r| r.status != Status::Animation)
        .count();
    assert_eq!(
        stills,
        refs.len(),
        "results and povray.tsv list other scenes"
    );
    fn pngs(d: &Path, out: &mut BTreeSet<PathBuf>) {
        for e in fs::read_dir(d).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                pngs(&p, out);
            } else if p.extension().is_some_and(|x| x == "png") {
                out.insert(p);
            }
        }
    }
    let mut found = BTreeSet::new();
    pngs(&dir, &mut found);
    let stray: Vec<_> = found.difference(&listed).collect();
    assert!(stray.is_empty(), "PNGs not in povray.tsv: {stray:?}");
}

/// A small examples folder and a stand-in `povray` (a shell script that copies a black
/// 160×120 PNG, fails on `broken.pov`, hangs on `slow.pov` and counts its runs).
#[cfg(unix)]
struct Fixture {
    root: PathBuf,
    examples: PathBuf,
    calls: PathBuf,
}

#[cfg(unix)]
impl Fixture {
    fn new(name: &str) -> Fixture {
        use std::os::unix::fs::PermissionsExt;
        let root = repo().join("target").join("suite-tests").join(name);
        let _ = fs::remove_dir_all(&root);
        let examples = root.join("examples");
        let write = |p: &str, text: &str| {
            let p = examples.join(p);
            fs::create_dir_all(p.parent().unwrap()).unwrap();
            fs::write(p, text).unwrap();
        };
        let head = "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n";
        write("a/black.pov", &format!("{head}background {{ rgb 0 }}\n"));
        write(
            "a/red.pov",
            &format!("{head}background {{ rgb <1, 0, 0> }}\n"),
        );
        write(
            "b/exotic.pov",
            &format!("{head}media {{ absorption rgb 0.1 }}\n"),
        );
        write(
            "b/syntax.pov",
            &format!("{head}sphere {{ <0, 0, 0>, 1 }} }}\n"),
        );
        write("c/slow.pov", head);
        write("c/broken.pov", head);
        write("anim/anim.pov", head);
        write(
            "anim/anim.ini",
            "Input_File_Name=anim.pov\nInitial_Frame=1\nFinal_Frame=10\nAntialias=On\n",
        );
        write("anim/none.pov", head);
        write("anim/none.ini", "Final_Frame=5\nSubset_Start_Frame=9\n");
        let black = root.join("black.png");
        image::RgbImage::new(suite::WIDTH, suite::HEIGHT)
            .save(&black)
            .unwrap();
        let calls = root.join("calls.txt");
        let script = root.join("povray");
        fs::write(
            &script,
            format!(
                "#!/bin/sh\n\
                 if [ \"$1\" = --version ]; then echo 'POV-Ray 9.9 stand-in'; exit 0; fi\n\
                 echo \"$*\" >> '{calls}'\n\
                 echo 'written by the scene' > FILEIO.TXT\n\
                 for a in \"$@\"; do case \"$a\" in +I*) in=\"${{a#+I}}\";; +O*) out=\"${{a#+O}}\";; esac; done\n\
                 case \"$in\" in\n\
                   slow.pov) exec sleep 30;;\n\
                   broken.pov) echo \"File 'broken.pov' line 3: Parse Error: Expected 'object'\" >&2\n\
                     echo 'Fatal error in parser: Cannot parse input.' >&2; exit 1;;\n\
                 esac\n\
                 cp '{black}' \"$out\"\n",
                calls = calls.display(),
                black = black.display()
            ),
        )
        .unwrap();
        fs::set_permissions(&script, fs::Permissions::from_mode(0o755)).unwrap();
        Fixture {
            root,
            examples,
            calls,
        }
    }

    fn calls(&self) -> usize {
        fs::read_to_string(&self.calls).map_or(0, |s| s.lines().count())
    }

    fn suite(&self, extra: &[&str]) -> Output {
        self.suite_into("out", extra)
    }

    fn suite_into(&self, out: &str, extra: &[&str]) -> Output {
        let mut args = vec![
            "suite",
            self.examples.to_str().unwrap(),
            "--povray",
            "./povray",
            "--include",
            "include",
            "--cache",
            "cache",
            "--out",
            out,
            "--root",
            "project",
            "--timeout",
            "3",
            "--jobs",
            "2",
        ];
        args.extend(extra);
        povrs(&args, &self.root)
    }
}

#[cfg(unix)]
#[test]
fn suite_runs_classifies_caches_and_gates() {
    let f = Fixture::new("pipeline");
    fs::create_dir_all(f.root.join("include")).unwrap();
    fs::create_dir_all(f.root.join("project")).unwrap();
    let o = f.suite(&[]);
    assert!(o.status.success(), "{}", text(&o));
    // Six stills and three frames of the animation, one POV-Ray render each; the
    // animation whose subset leaves no frame is left out.
    assert_eq!(f.calls(), 9, "{}", text(&o));
    // Each frame: the ini first, the suite's switches after it, the frame last.
    let calls = read(&f.calls);
    for n in [1, 5, 10] {
        assert!(
            calls
                .lines()
                .any(|l| l.starts_with("anim.ini -D -A +W160 +H120 ")
                    && l.ends_with(&format!(" +SF{n} +EF{n}"))),
            "{calls}"
        );
    }
    let results = read(&f.root.join("out/results.tsv"));
    let rows: BTreeMap<String, Row> = table::read_results(&results)
        .unwrap()
        .into_iter()
        .map(|r| (r.scene.clone(), r))
        .collect();
    let get = |s: &str| {
        rows.get(s)
            .unwrap_or_else(|| panic!("{s} missing:\n{results}"))
    };
    let black = get("a/black.pov");
    assert_eq!(black.status, Status::Rendered, "{results}");
    assert_eq!((black.psnr, black.max_diff), (Some(f64::INFINITY), Some(0)));
    let red = get("a/red.pov");
    assert_eq!(red.status, Status::Rendered);
    assert!(
        red.psnr.unwrap() < 10.0 && red.max_diff == Some(255),
        "{results}"
    );
    let exotic = get("b/exotic.pov");
    assert_eq!(exotic.status, Status::Unsupported, "{results}");
    assert_eq!(exotic.reason, "`media` keyword");
    assert!(
        exotic.message.starts_with("exotic.pov:3:1: "),
        "{}",
        exotic.message
    );
    let syntax = get("b/syntax.pov");
    assert_eq!(syntax.status, Status::ParseError, "{results}");
    assert!(
        syntax.message.starts_with("syntax.pov:3:"),
        "{}",
        syntax.message
    );
    assert!(!syntax.reason.contains("syntax.pov"), "{}", syntax.reason);
    assert_eq!(get("c/slow.pov").status, Status::PovrayTimeout);
    let broken = get("c/broken.pov");
    assert_eq!(broken.status, Status::PovrayFailed);
    assert!(
        broken.reason.contains("Expected 'object'"),
        "{}",
        broken.reason
    );
    for n in [1, 5, 10] {
        let frame = get(&format!("anim/anim.pov@frame{n}"));
        assert_eq!(frame.status, Status::Rendered, "{results}");
        assert_eq!(frame.psnr, Some(f64::INFINITY), "{results}");
    }
    assert!(!rows.contains_key("anim/anim.pov"), "{results}");
    assert_eq!(get("anim/none.pov").status, Status::Animation);
    assert_eq!(
        get("anim/none.pov").reason,
        "frames 1 to 5 in none.ini: the subset leaves no frame to render"
    );
    assert_eq!(
        Counts::of(&rows.values().cloned().collect::<Vec<_>>()),
        Counts {
            scenes: 7,
            rendered: 5,
            psnr30: 4,
            psnr40: 4,
            identical: 4
        }
    );
    // The renderers ran in copies: the examples are as they were.
    for d in ["a", "b", "c"] {
        assert!(!f.examples.join(d).join("FILEIO.TXT").exists());
    }
    let summary = read(&f.root.join("out/summary.txt"));
    assert!(
        summary.starts_with(
            "Of the 7 example scenes POV-Ray renders (4 stills and 3 frames of 1 animation), \
             povrs renders 5"
        ),
        "{summary}"
    );
    assert!(summary.contains("`media` keyword"), "{summary}");
    let page = read(&f.root.join("out/report/index.html"));
    assert!(page.contains("<table id=\"summary\">") && page.contains("<table id=\"causes\">"));
    assert_eq!(
        page.matches("<img ").count(),
        5 * 3 + 2,
        "five compared, two POV-Ray only"
    );
    for img in [
        "a_black.pov.pov-ray.png",
        "a_black.pov.povrs.png",
        "a_black.pov.diff.png",
    ] {
        assert!(f.root.join("out/report/img").join(img).is_file(), "{img}");
    }

    // Second run: everything from the cache, the timeout too (same limit).
    let o = f.suite(&["-q"]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(f.calls(), 9, "the cache answers: {}", text(&o));
    // A new file beside two scenes makes them stale, and only them.
    fs::write(f.examples.join("a/extra.inc"), "// new").unwrap();
    let o = f.suite(&["-q"]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(f.calls(), 11, "{}", text(&o));
    // So does another POV-Ray include folder.
    fs::write(f.root.join("include/new.inc"), "// new").unwrap();
    let o = f.suite(&["-q", "--only", "a/black"]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(f.calls(), 12, "{}", text(&o));
    let o = f.suite(&["-q", "--only", "a/black", "--only", "no/such"]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "an --only that matches nothing is an error"
    );
    assert!(text(&o).contains("--only no/such"), "{}", text(&o));

    // The floor gates the exit status.
    let floor = f.root.join("floor.txt");
    fs::write(&floor, "rendered 5\npsnr30 4\npsnr40 4\nidentical 4\n").unwrap();
    let o = f.suite(&["-q", "--floor", floor.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    fs::write(&floor, "rendered 6\npsnr30 4\npsnr40 4\nidentical 4\n").unwrap();
    let o = f.suite(&["-q", "--floor", floor.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(
        text(&o).contains("rendered: 5, below the floor of 6"),
        "{}",
        text(&o)
    );

    // The committed renders: written by --refresh-reference, then used without POV-Ray.
    let o = f.suite(&["-q", "--refresh-reference"]);
    assert!(o.status.success(), "{}", text(&o));
    let committed = f.root.join("project/reference/suite");
    assert!(committed.join("a/black.png").is_file() && !committed.join("c/slow.png").exists());
    assert!(committed.join("anim/anim@frame5.png").is_file());
    let o = f.suite(&[
        "-q",
        "--check-reference",
        "--results",
        "project/reference/suite/results.tsv",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(
        text(&o).contains("equal the committed ones"),
        "{}",
        text(&o)
    );
    let before = f.calls();
    let args = vec!["-q", "--reference", "project/reference/suite"];
    let o = f.suite_into("out-committed", &args);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(f.calls(), before, "no POV-Ray run with --reference");
    let again = table::read_results(&read(&f.root.join("out-committed/results.tsv"))).unwrap();
    assert_eq!(again.len(), rows.len());
    for r in &again {
        assert_eq!(r.status, rows[&r.scene].status, "{}", r.scene);
    }
    // A scene that finished where the committed renders ran out of time is a matter of
    // the machine: reported, not a failure.
    let tsv = committed.join("povray.tsv");
    let committed_list = read(&tsv);
    assert!(
        committed_list.contains("c/slow.pov\ttimeout\t"),
        "{committed_list}"
    );
    fs::write(
        &tsv,
        committed_list.replace("c/slow.pov\ttimeout\t", "c/slow.pov\trendered\t"),
    )
    .unwrap();
    let o = f.suite(&["-q", "--check-reference"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("c/slow.pov: POV-Ray timeout now, rendered in the committed renders (a matter of the time limit"), "{}", text(&o));
    // A committed image that differs from POV-Ray's now fails --check-reference.
    let red = image::RgbImage::from_pixel(suite::WIDTH, suite::HEIGHT, image::Rgb([9, 9, 9]));
    red.save(committed.join("a/black.png")).unwrap();
    let o = f.suite(&["-q", "--check-reference"]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(
        text(&o).contains("a/black.pov: POV-Ray's image differs"),
        "{}",
        text(&o)
    );

    // The README block from the committed results.
    let readme = f.root.join("project/README.md");
    fs::write(
        &readme,
        format!(
            "# x\n{}\nold\n{}\n",
            summary::README_BEGIN,
            summary::README_END
        ),
    )
    .unwrap();
    let o = f.suite(&["--readme"]);
    assert!(o.status.success(), "{}", text(&o));
    let new = read(&readme);
    assert!(new.contains("| 7 | 5 (71.4 %) | 4 | 4 | 4 |"), "{new}");
    assert!(
        new.contains("The 7 scenes are 4 stills and 3 frames of 1 animation"),
        "{new}"
    );
    assert!(new.contains("`media` keyword"), "{new}");
    assert!(!new.contains("\nold\n"));
}

/// `povray` on the PATH and the examples folder, if both are there.
fn pov_ray_and_examples() -> Option<PathBuf> {
    let examples = PathBuf::from(suite::DEFAULT_EXAMPLES);
    let found = std::env::var_os("PATH")
        .is_some_and(|p| std::env::split_paths(&p).any(|d| d.join("povray").is_file()));
    (found && examples.is_dir()).then_some(examples)
}

#[test]
fn installed_examples_match_the_committed_references() {
    let Some(examples) = pov_ray_and_examples() else {
        if std::env::var_os("CI").is_some() {
            panic!(
                "POV-Ray or its examples are not installed, and CI is set: install them \
                 (apt-get install -y povray povray-includes povray-examples)"
            );
        }
        eprintln!(
            "NOTICE: installed_examples_match_the_committed_references skipped: povray or {} \
             is not installed",
            suite::DEFAULT_EXAMPLES
        );
        return;
    };
    // The committed renders cover exactly the stills and frames of the installed examples.
    let found = suite::scenes::find(&examples).unwrap();
    let renders = found.renders();
    let stills: Vec<&str> = renders.iter().map(|s| s.name.as_str()).collect();
    let refs = table::read_references(&read(&repo().join(suite::REFERENCE_DIR).join("povray.tsv")))
        .unwrap();
    let listed: Vec<&str> = refs.iter().map(|r| r.scene.as_str()).collect();
    assert_eq!(
        stills, listed,
        "the installed examples are not those of reference/suite/povray.tsv"
    );

    // POV-Ray renders a few of them now as committed (a fresh cache, so it really runs).
    let work = repo().join("target").join("suite-tests").join("installed");
    let _ = fs::remove_dir_all(&work);
    fs::create_dir_all(&work).unwrap();
    let o = povrs(
        &[
            "suite",
            examples.to_str().unwrap(),
            "--root",
            repo().to_str().unwrap(),
            "--cache",
            work.join("cache").to_str().unwrap(),
            "--out",
            work.join("out").to_str().unwrap(),
            "--only",
            "objects/sor1.pov",
            "--only",
            "advanced/cliche/",
            "--only",
            "textures/patterns/agate.pov",
            "--only",
            "animations/clockd/",
            "--check-reference",
            "--no-report",
        ],
        &work,
    );
    assert!(o.status.success(), "{}", text(&o));
    assert!(
        text(&o).contains("equal the committed ones"),
        "{}",
        text(&o)
    );
    assert!(text(&o).contains("povrs suite: 7 scenes"), "{}", text(&o));
}

//! Inputs that once crashed povrs or could exhaust it (found by the fuzz targets in
//! `fuzz/`, or written to probe the limits): each file under `tests/fuzz-regressions/`
//! goes through what the fuzz targets do (parse → scene build → a tiny render) and must
//! end in a scene or a located error, without panicking or overflowing the stack.

use std::fs;
use std::path::PathBuf;

use povrs::{AntialiasOptions, RenderOptions};

/// Runs one input as the `render` fuzz target does.
fn run(name: &str, bytes: Vec<u8>) -> Result<(), String> {
    let file = povrs::sdl::SourceFile::from_bytes(name, bytes);
    let options = RenderOptions {
        width: 8,
        height: 6,
        antialias: Some(AntialiasOptions::default()),
        threads: Some(1),
        ..Default::default()
    };
    match povrs::load_source_file(&file, &options) {
        Ok(loaded) => {
            povrs::render_scene(&loaded.scene, &options).map_err(|e| e.to_string())?;
            Ok(())
        }
        Err(e) => {
            let message = e.to_string();
            assert!(
                message.starts_with(name),
                "{name}: error is located: {message}"
            );
            Err(message)
        }
    }
}

#[test]
fn every_regression_input_ends_cleanly() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz-regressions");
    let mut names: Vec<_> = fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    names.sort();
    assert!(!names.is_empty());
    for path in names {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let bytes = fs::read(&path).unwrap();
        // A 2 MiB stack, the default of spawned threads: nesting is bounded by the
        // parser, not by the stack.
        let outcome = std::thread::Builder::new()
            .stack_size(2 << 20)
            .spawn({
                let name = name.clone();
                move || run(&name, bytes)
            })
            .unwrap()
            .join();
        match outcome {
            Ok(Ok(())) => println!("{name}: rendered"),
            Ok(Err(message)) => println!("{name}: {message}"),
            Err(_) => panic!("{name}: panicked"),
        }
    }
}

#[test]
fn many_errors_are_capped_at_twenty() {
    let text = "sphere { 0, 1 shiny }\n".repeat(100);
    let file = povrs::sdl::SourceFile::new("m.pov", text);
    let e = povrs::sdl::parse_scene(&file, Default::default()).unwrap_err();
    assert_eq!(e.others.len(), 19);
    assert!(e.others.iter().all(|o| o.message.contains("`shiny`")));
}

#[test]
fn a_chain_of_transparent_surfaces_is_cut_at_the_ray_depth_limit() {
    // 300 nested fully transparent spheres: 600 surfaces along the central ray, more
    // than MAX_RAY_DEPTH; the render finishes and the centre is black, POV-Ray's colour
    // for a ray cut off.
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz-regressions");
    let text = fs::read_to_string(dir.join("transparent-chain.pov")).unwrap();
    let options = RenderOptions {
        width: 9,
        height: 9,
        threads: Some(1),
        ..Default::default()
    };
    let img = povrs::render_source("chain.pov", &text, &options).unwrap();
    assert_eq!(img.get_pixel(4, 4).0, [0, 0, 0]);
    // A corner ray misses every sphere: the background.
    assert_ne!(img.get_pixel(0, 0).0, [0, 0, 0]);
}

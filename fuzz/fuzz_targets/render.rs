//! Whole-pipeline fuzz target: parse → scene build → a tiny render (8×6 with
//! anti-aliasing), which must finish without panicking.
#![no_main]

use libfuzzer_sys::fuzz_target;
use povrs::{AntialiasOptions, RenderOptions};

fuzz_target!(|data: &[u8]| {
    let file = povrs::sdl::SourceFile::from_bytes("fuzz.pov", data.to_vec());
    let options = RenderOptions {
        width: 8,
        height: 6,
        antialias: Some(AntialiasOptions::default()),
        threads: Some(1),
        // Keep loops and macro recursion cheap, and read no include files of the system.
        max_loop_iterations: 100_000,
        system_includes: false,
        // No file may be read or written: the fuzzer writes `#fopen … write` too.
        file_access: povrs::file_access::FileAccess::nothing("the fuzz target"),
        ..Default::default()
    };
    let Ok(loaded) = povrs::load_source_file(&file, &options) else {
        return;
    };
    // Keep each input cheap: huge meshes are the performance fuzzers' business.
    if loaded.scene.objects.len() > 10_000 {
        return;
    }
    let _ = povrs::render_scene(&loaded.scene, &options);
});

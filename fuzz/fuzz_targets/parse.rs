//! Parser fuzz target: any bytes, decoded as `load_file` does (UTF-8, else Latin-1),
//! must parse to a scene or to a located error, never panic or overflow the stack.
#![no_main]

use libfuzzer_sys::fuzz_target;
use povrs::sdl::{ParseContext, SourceFile, parse_scene};

fuzz_target!(|data: &[u8]| {
    let file = SourceFile::from_bytes("fuzz.pov", data.to_vec());
    if let Err(e) = parse_scene(
        &file,
        ParseContext {
            max_loop_iterations: 100_000,
            system_includes: false,
            // No file may be read or written: the fuzzer writes `#fopen … write` too.
            file_access: povrs::file_access::FileAccess::nothing("the fuzz target"),
            ..Default::default()
        },
    ) {
        // Formatting the message and its location must not panic either.
        let _ = e.headline();
    }
});

//! The scene reader on arbitrary bytes, with both missing-key policies.
//!
//! Bytes that are not UTF-8 are refused by the file reader before parsing
//! (`lightlab::io::read_scene_text`), so they are read here as text with
//! the bad bytes replaced: every input reaches the parser.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    lightlab_fuzz::check_scene_text(&text);
});

//! MJCF loader on arbitrary text (includes and meshes resolve against a directory that has none,
//! so they fail cleanly; the rest of the reader runs fully).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = copzmp::io::mjcf::load_str(text, "/nonexistent-fuzz-dir/fuzz.xml");
    }
});

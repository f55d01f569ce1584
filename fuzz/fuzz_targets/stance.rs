//! Stance-file reader (`copzmp support`) on arbitrary text.
#![no_main]
use copzmp::io::stance::parse_stance;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = parse_stance(std::path::Path::new("fuzz.toml"), text);
    }
});

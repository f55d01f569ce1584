//! Segment-model TOML reader on arbitrary text.
#![no_main]
use copzmp::io::segments::parse_segment_model;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = parse_segment_model("fuzz.toml", text);
    }
});

//! C3D reader, force-plate pipeline and lab events on arbitrary bytes: must return Ok or a typed error.
#![no_main]
use copzmp::io::c3d::{C3d, PlateOptions};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(c3d) = C3d::from_bytes(data) {
        let _ = c3d.force_plates();
        let _ = c3d.force_plate_series(&PlateOptions::default());
        let _ = c3d.lab_events(data);
    }
});

//! C3D reader, force-plate pipeline and lab events on arbitrary bytes: must return Ok or a typed error, on
//! the strict and the tolerant paths (repaired parameter offsets, cut sections, frame-count and
//! analog-layout conflicts, per-plate statuses) and with every sign and unit option. The first
//! input byte picks the options; the rest is the file (seed with tests/bad_inputs/c3d).
#![no_main]
use copzmp::io::c3d::{write_plate_csv, C3d, LengthUnit, PlateOptions, PlateSign};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let (opt, file) = match data.split_first() {
        Some((o, rest)) => (*o, rest),
        None => (0, data),
    };
    let options = PlateOptions {
        sign: [PlateSign::Auto, PlateSign::Reaction, PlateSign::Action][(opt % 3) as usize],
        length_unit: if opt & 4 != 0 {
            LengthUnit::Fixed(1e-3)
        } else {
            LengthUnit::Auto
        },
        cop_polynomial: opt & 8 == 0,
        zero_baseline: opt & 16 != 0,
        ..PlateOptions::default()
    };
    for bytes in [file, data] {
        if let Ok(c3d) = C3d::from_bytes(bytes) {
            for w in &c3d.warnings {
                let _ = (w.code(), w.to_string());
            }
            let _ = c3d.force_plates(&options);
            let _ = c3d.lab_events(bytes);
            if let Ok(series) = c3d.force_plate_series(&options) {
                // Every plate either computes or has a status; the CSV writer handles both.
                let mut out = Vec::new();
                if series.len() <= 4096 {
                    let _ = write_plate_csv(&series, &mut out);
                }
                if !series.is_empty() {
                    for (i, p) in series.plates.iter().enumerate() {
                        assert_eq!(p.plate.is_ok(), series.sample(0, i).is_some());
                    }
                }
            }
        }
    }
});

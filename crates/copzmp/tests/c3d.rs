//! The C3D reader against ezc3d on the c3d.org force-plate samples (reference extracts made by
//! `tools/ezc3d_reference.py`, in `tests/data/c3d_reference/`), and on malformed input.

use copzmp::io::c3d::{C3d, C3dError, PlateOptions, Processor};
use copzmp::spatial::Point3;
use std::path::PathBuf;

/// ezc3d computes in f64 from the same f32 values; differences are rounding of a few ulps of
/// quantities up to ~1e5 (N·mm), i.e. ~1e-10. The issue asks for ≤ 1e-6 mm on the CoP; the same
/// bound is used for N and N·mm.
const TOL: f64 = 1e-6;

fn shared_data() -> Option<PathBuf> {
    let rel = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data"));
    if rel.join("c3d").is_dir() {
        return Some(rel);
    }
    // A git worktree sits one level deeper than the main checkout.
    std::env::var_os("COPZMP_SHARED_DATA")
        .map(PathBuf::from)
        .filter(|p| p.join("c3d").is_dir())
}

fn skip() {
    eprintln!("skipped: ../shared/data/c3d not found (set COPZMP_SHARED_DATA in a worktree)");
}

struct RefRow {
    sample: usize,
    plate: usize,
    v: [f64; 12],
}

fn reference(stem: &str, kind: &str) -> Vec<Vec<f64>> {
    let path = format!(
        "{}/tests/data/c3d_reference/{stem}.{kind}.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| {
            l.split(',')
                .map(|c| {
                    c.parse::<f64>()
                        .unwrap_or_else(|e| panic!("{path}: {c}: {e}"))
                })
                .collect()
        })
        .collect()
}

fn plate_rows(stem: &str) -> Vec<RefRow> {
    reference(stem, "plates")
        .into_iter()
        .map(|r| RefRow {
            sample: r[0] as usize,
            plate: r[1] as usize,
            v: core::array::from_fn(|i| r[2 + i]),
        })
        .collect()
}

fn close(what: &str, ours: f64, theirs: f64, ctx: &str) {
    assert!(
        (ours - theirs).abs() <= TOL,
        "{ctx}: {what} = {ours}, ezc3d {theirs} (diff {:e})",
        ours - theirs
    );
}

/// Compares every reference row of `stem`; returns (rows compared, loaded rows compared).
fn compare(rel: &str, stem: &str, expected_types: &[u8]) -> Option<(usize, usize)> {
    let Some(dir) = shared_data() else {
        skip();
        return None;
    };
    let file = C3d::read(dir.join("c3d").join(rel)).expect("sample file reads");
    let series = file
        .force_plate_series(&PlateOptions::default())
        .expect("plates compute");
    let types: Vec<u8> = series
        .plates
        .iter()
        .map(|p| p.usable().unwrap().kind.c3d_type())
        .collect();
    assert_eq!(types, expected_types, "{rel}: plate types");
    // Analog channels: scaled values agree with ezc3d's.
    for r in reference(stem, "analogs") {
        let k = r[0] as usize;
        for (c, &v) in r[1..].iter().enumerate() {
            close(
                "analog",
                file.analog.sample(k)[c],
                v,
                &format!("{rel} sample {k} ch {}", c + 1),
            );
        }
    }
    let mm = 1e3; // ours in m and N·m, ezc3d in mm and N·mm
    let (mut rows, mut loaded) = (0, 0);
    for row in plate_rows(stem) {
        let s = series.sample(row.sample, row.plate).unwrap();
        let ctx = format!("{rel} sample {} plate {}", row.sample, row.plate + 1);
        let f = s.wrench.force;
        let m = s.wrench.moment * mm; // about the surface centre, as ezc3d's
        for i in 0..3 {
            close("force", f[i], row.v[i], &ctx);
            close("moment", m[i], row.v[3 + i], &ctx);
        }
        rows += 1;
        if let Ok(cop) = &s.cop {
            loaded += 1;
            let tz = cop.plane.normal.into_inner() * cop.free_moment * mm;
            for i in 0..3 {
                close("CoP", cop.point[i] * mm, row.v[6 + i], &ctx);
                close("free moment", tz[i], row.v[9 + i], &ctx);
            }
        }
    }
    eprintln!("{rel}: {rows} plate samples compared, {loaded} loaded");
    Some((rows, loaded))
}

#[test]
fn type2_intel_matches_ezc3d() {
    if let Some((_, loaded)) = compare("sample01/Eb015pi.c3d", "Eb015pi", &[2, 2]) {
        assert!(loaded > 50);
    }
}

#[test]
fn type2_dec_matches_ezc3d() {
    if let Some((_, loaded)) = compare("sample10/TYPE-2.C3D", "TYPE-2", &[2]) {
        assert!(loaded > 50);
    }
}

#[test]
fn type4_dec_matches_ezc3d() {
    if let Some((_, loaded)) = compare("sample10/TYPE-4.C3D", "TYPE-4", &[4]) {
        assert!(loaded > 50);
    }
}

#[test]
fn type4_two_plates_matches_ezc3d() {
    if let Some((_, loaded)) = compare("sample10/TYPE-4a.c3d", "TYPE-4a", &[4, 4]) {
        assert!(loaded > 20);
    }
}

/// Type 3 (Kistler): TYPE-3.c3d has no `FORCE_PLATFORM:FPCOPPOLY`, so ezc3d applies no Kistler
/// CoP correction and the two agree to rounding. On files that carry FPCOPPOLY ezc3d subtracts a
/// polynomial CoP correction that copzmp does not apply (docs/formats.md, "C3D force plates").
#[test]
fn type3_kistler_matches_ezc3d() {
    if let Some(dir) = shared_data() {
        let f = C3d::read(dir.join("c3d/sample10/TYPE-3.c3d")).unwrap();
        assert!(f.parameters.get("FORCE_PLATFORM", "FPCOPPOLY").is_none());
    }
    if let Some((_, loaded)) = compare("sample10/TYPE-3.c3d", "TYPE-3", &[3, 3, 2, 2]) {
        assert!(loaded > 50);
    }
}

#[test]
fn header_and_processors_of_samples() {
    let Some(dir) = shared_data() else {
        return skip();
    };
    let f = C3d::read(dir.join("c3d/sample01/Eb015pi.c3d")).unwrap();
    assert_eq!(f.processor, Processor::Intel);
    assert_eq!(f.frame_count, 450);
    assert_eq!(f.analog.sample_count(), 1800);
    assert_eq!(f.analog.rate, 200.0);
    let g = C3d::read(dir.join("c3d/sample10/TYPE-2.C3D")).unwrap();
    assert_eq!(g.processor, Processor::Dec);
    assert_eq!(g.frame_rate, 60.0);
    assert_eq!(g.analog.rate, 1200.0);
    assert_eq!(g.points.units, "mm");
    assert_eq!(g.points.count, 13);
}

/// Plates of one floor: the combined CoP is the two plates' CoPs weighted by their normal forces
/// when both are loaded.
#[test]
fn combined_cop_of_two_floor_plates() {
    let Some(dir) = shared_data() else {
        return skip();
    };
    let f = C3d::read(dir.join("c3d/sample10/TYPE-4a.c3d")).unwrap();
    let s = f.force_plate_series(&PlateOptions::default()).unwrap();
    let mut both = 0;
    for k in 0..s.len() {
        let (a, b) = (s.sample(k, 0).unwrap(), s.sample(k, 1).unwrap());
        if let (Ok(ca), Ok(cb)) = (&a.cop, &b.cop) {
            both += 1;
            let c = s.combined[k]
                .as_ref()
                .expect("both loaded: combined defined");
            assert_eq!(c.case_code(), "coplanar");
            let w = cb.normal_force / (ca.normal_force + cb.normal_force);
            let expect = Point3::from(ca.point.coords * (1.0 - w) + cb.point.coords * w);
            // Friction shifts the combined CoP only through a height difference between the
            // plates (none here: both surfaces at z = 0), so the weighted mean is exact.
            assert!((c.point() - expect).norm() < 1e-9, "sample {k}");
        }
    }
    assert!(both > 10, "{both} samples with both plates loaded");
}

// ---- malformed input -------------------------------------------------------------------------

#[test]
fn empty_and_tiny_files_are_truncated() {
    assert!(matches!(
        C3d::from_bytes(&[]),
        Err(C3dError::Truncated { .. })
    ));
    assert!(matches!(
        C3d::from_bytes(&[2, 0x50]),
        Err(C3dError::Truncated { .. })
    ));
}

#[test]
fn wrong_key_is_rejected() {
    let mut b = vec![0u8; 1024];
    b[0] = 2;
    b[1] = 0x51;
    let e = C3d::from_bytes(&b).unwrap_err();
    assert!(e.to_string().contains("0x51"), "{e}");
}

#[test]
fn every_truncation_of_a_sample_is_an_error_not_a_panic() {
    let Some(dir) = shared_data() else {
        return skip();
    };
    for rel in ["sample10/TYPE-2.C3D", "sample10/TYPE-3.c3d"] {
        let full = std::fs::read(dir.join("c3d").join(rel)).unwrap();
        let f = C3d::from_bytes(&full).unwrap();
        let word = if f.header.scale < 0.0 { 4 } else { 2 };
        let frame =
            (4 * f.header.point_count as usize + f.header.analog_values_per_frame as usize) * word;
        let data_end = (f.header.data_block as usize - 1) * 512 + f.frame_count * frame;
        for len in (0..full.len()).step_by(97) {
            let r = C3d::from_bytes(&full[..len]);
            // Only the padding of the last block may go.
            assert_eq!(
                r.is_ok(),
                len >= data_end,
                "{rel} truncated to {len} bytes (data end {data_end})"
            );
        }
    }
}

// ---- synthetic files: every processor and storage, and hostile edits ------------------------

/// A small C3D writer for tests: one plate, a few channels, raw integer analog values.
#[derive(Clone)]
struct Spec {
    processor: Processor,
    float: bool,
    points: usize,
    frames: usize,
    channels: usize,
    samples_per_frame: usize,
    plate_type: i16,
    /// Raw analog values, sample-major.
    raw: Vec<i16>,
}

enum Val {
    Int(Vec<i16>),
    Float(Vec<f32>),
    Char(Vec<u8>),
}

struct Entry {
    group: i8,
    name: &'static str,
    dims: Vec<u8>,
    val: Val,
}

fn enc_i16(p: Processor, v: i16) -> [u8; 2] {
    match p {
        Processor::Mips => v.to_be_bytes(),
        _ => v.to_le_bytes(),
    }
}

fn enc_f32(p: Processor, v: f32) -> [u8; 4] {
    match p {
        Processor::Intel => v.to_le_bytes(),
        Processor::Mips => v.to_be_bytes(),
        Processor::Dec => {
            if v == 0.0 {
                return [0; 4];
            }
            let b = (v * 4.0).to_le_bytes(); // VAX F = IEEE / 4, words swapped
            [b[2], b[3], b[0], b[1]]
        }
    }
}

const CAL: [f32; 36] = [
    1.0, 0.01, 0.0, 0.0, 0.0, 0.02, // column 1
    0.0, 1.0, 0.0, 0.0, 0.0, 0.0, // column 2
    0.0, 0.0, 1.0, 0.0, 0.03, 0.0, // column 3
    0.0, 0.0, 0.0, 1.0, 0.0, 0.0, // column 4
    0.0, 0.0, 0.0, 0.0, 1.0, 0.0, // column 5
    0.0, 0.0, 0.0, 0.0, 0.0, 1.0, // column 6
];

impl Spec {
    fn new(processor: Processor, float: bool, plate_type: i16) -> Self {
        let (frames, channels, spf) = (12, 8, 2);
        let raw = (0..frames * spf * channels)
            .map(|i| {
                let (k, c) = (i / channels, i % channels);
                // Fz (channel 3) loaded after a few samples; the others vary.
                if c == 2 {
                    if k < 4 {
                        2048
                    } else {
                        2048 + 600 + 7 * k as i16
                    }
                } else {
                    2048 + ((k * 31 + c * 17) % 200) as i16 - 100
                }
            })
            .collect();
        Self {
            processor,
            float,
            points: 2,
            frames,
            channels,
            samples_per_frame: spf,
            plate_type,
            raw,
        }
    }

    fn entries(&self) -> Vec<Entry> {
        let ch = self.channels as i16;
        let n_plate_ch = if self.plate_type == 3 { 8 } else { 6 };
        let mut e = vec![
            Entry {
                group: -1,
                name: "POINT",
                dims: vec![],
                val: Val::Int(vec![]),
            },
            Entry {
                group: 1,
                name: "USED",
                dims: vec![],
                val: Val::Int(vec![self.points as i16]),
            },
            Entry {
                group: 1,
                name: "SCALE",
                dims: vec![],
                val: Val::Float(vec![if self.float { -0.1 } else { 0.1 }]),
            },
            Entry {
                group: 1,
                name: "RATE",
                dims: vec![],
                val: Val::Float(vec![50.0]),
            },
            Entry {
                group: 1,
                name: "UNITS",
                dims: vec![2],
                val: Val::Char(b"mm".to_vec()),
            },
            Entry {
                group: -2,
                name: "ANALOG",
                dims: vec![],
                val: Val::Int(vec![]),
            },
            Entry {
                group: 2,
                name: "USED",
                dims: vec![],
                val: Val::Int(vec![ch]),
            },
            Entry {
                group: 2,
                name: "SCALE",
                dims: vec![self.channels as u8],
                val: Val::Float((0..self.channels).map(|c| -0.5 - 0.25 * c as f32).collect()),
            },
            Entry {
                group: 2,
                name: "OFFSET",
                dims: vec![self.channels as u8],
                val: Val::Int(vec![2048; self.channels]),
            },
            Entry {
                group: 2,
                name: "GEN_SCALE",
                dims: vec![],
                val: Val::Float(vec![2.0]),
            },
            Entry {
                group: 2,
                name: "RATE",
                dims: vec![],
                val: Val::Float(vec![100.0]),
            },
            Entry {
                group: -3,
                name: "FORCE_PLATFORM",
                dims: vec![],
                val: Val::Int(vec![]),
            },
            Entry {
                group: 3,
                name: "USED",
                dims: vec![],
                val: Val::Int(vec![1]),
            },
            Entry {
                group: 3,
                name: "TYPE",
                dims: vec![1],
                val: Val::Int(vec![self.plate_type]),
            },
            Entry {
                group: 3,
                name: "CORNERS",
                dims: vec![3, 4, 1],
                val: Val::Float(vec![
                    400.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 600.0, 0.0, 400.0, 600.0, 0.0,
                ]),
            },
            Entry {
                group: 3,
                name: "ORIGIN",
                dims: vec![3, 1],
                val: Val::Float(if self.plate_type == 3 {
                    vec![120.0, 200.0, -45.0]
                } else {
                    vec![1.5, -2.0, 40.0]
                }),
            },
            Entry {
                group: 3,
                name: "CHANNEL",
                dims: vec![n_plate_ch, 1],
                val: Val::Int((1..=n_plate_ch as i16).collect()),
            },
            Entry {
                group: 3,
                name: "ZERO",
                dims: vec![2],
                val: Val::Int(vec![1, 2]),
            },
        ];
        if self.plate_type == 4 {
            e.push(Entry {
                group: 3,
                name: "CAL_MATRIX",
                dims: vec![6, 6, 1],
                val: Val::Float(CAL.to_vec()),
            });
        }
        e
    }

    fn build(&self) -> Vec<u8> {
        self.build_with(&self.entries())
    }

    fn build_with(&self, entries: &[Entry]) -> Vec<u8> {
        let p = self.processor;
        let mut params = vec![
            1u8,
            0x50,
            0,
            83 + match p {
                Processor::Intel => 1,
                Processor::Dec => 2,
                Processor::Mips => 3,
            },
        ];
        for e in entries {
            let mut body = Vec::new();
            if e.group > 0 {
                let (kind, data): (i8, Vec<u8>) = match &e.val {
                    Val::Int(v) => (2, v.iter().flat_map(|&x| enc_i16(p, x)).collect()),
                    Val::Float(v) => (4, v.iter().flat_map(|&x| enc_f32(p, x)).collect()),
                    Val::Char(v) => (-1, v.clone()),
                };
                body.push(kind as u8);
                body.push(e.dims.len() as u8);
                body.extend(&e.dims);
                body.extend(data);
            }
            body.push(0); // description length
            params.push(e.name.len() as u8);
            params.push(e.group as u8);
            params.extend(e.name.as_bytes());
            params.extend(enc_i16(p, 2 + body.len() as i16));
            params.extend(body);
        }
        params.extend([0, 0]); // terminator
        let nblocks = params.len().div_ceil(512);
        params[2] = nblocks as u8;
        params.resize(nblocks * 512, 0);
        let data_block = 2 + nblocks;
        let mut header = vec![0u8; 512];
        header[0] = 2;
        header[1] = 0x50;
        let mut put = |word: usize, b: &[u8]| {
            header[2 * (word - 1)..2 * (word - 1) + b.len()].copy_from_slice(b)
        };
        put(2, &enc_i16(p, self.points as i16));
        put(
            3,
            &enc_i16(p, (self.channels * self.samples_per_frame) as i16),
        );
        put(4, &enc_i16(p, 1));
        put(5, &enc_i16(p, self.frames as i16));
        put(6, &enc_i16(p, 10));
        put(7, &enc_f32(p, if self.float { -0.1 } else { 0.1 }));
        put(9, &enc_i16(p, data_block as i16));
        put(10, &enc_i16(p, self.samples_per_frame as i16));
        put(11, &enc_f32(p, 50.0));
        let mut out = header;
        out.extend(params);
        let per_frame = self.channels * self.samples_per_frame;
        for f in 0..self.frames {
            for i in 0..self.points {
                let xyz = [10.0 * f as f32 + i as f32, -5.0, 100.0 + i as f32];
                for v in xyz {
                    if self.float {
                        out.extend(enc_f32(p, v));
                    } else {
                        out.extend(enc_i16(p, (v / 0.1).round() as i16));
                    }
                }
                if self.float {
                    out.extend(enc_f32(p, 3.0));
                } else {
                    out.extend(enc_i16(p, 3));
                }
            }
            for &r in &self.raw[f * per_frame..(f + 1) * per_frame] {
                if self.float {
                    out.extend(enc_f32(p, r as f32));
                } else {
                    out.extend(enc_i16(p, r));
                }
            }
        }
        out.resize(out.len().div_ceil(512) * 512, 0);
        out
    }
}

#[test]
fn all_processors_and_storages_read_the_same_values() {
    for plate_type in [2, 3, 4] {
        let reference =
            C3d::from_bytes(&Spec::new(Processor::Intel, false, plate_type).build()).unwrap();
        // (raw − offset) · scale · gen_scale, by hand for sample 5, channel 3.
        let raw = Spec::new(Processor::Intel, false, plate_type).raw[5 * 8 + 2] as f64;
        let expect = (raw - 2048.0) * (-0.5 - 0.25 * 2.0) * 2.0;
        assert_eq!(reference.analog.sample(5)[2], expect);
        assert_eq!(reference.analog.sample_count(), 24);
        // Integer points are scaled by |POINT:SCALE| = 0.1 held as an f32.
        let scale = 0.1f32 as f64;
        let expect_point = [110.0 * scale, -50.0 * scale, 1010.0 * scale, 3.0 * scale];
        assert_eq!(reference.points.data[3], expect_point);
        let ref_series = reference
            .force_plate_series(&PlateOptions::default())
            .unwrap();
        for processor in [Processor::Intel, Processor::Dec, Processor::Mips] {
            for float in [false, true] {
                let f = C3d::from_bytes(&Spec::new(processor, float, plate_type).build())
                    .unwrap_or_else(|e| panic!("{processor:?} float={float}: {e}"));
                assert_eq!(f.processor, processor);
                assert_eq!(
                    f.analog.values, reference.analog.values,
                    "{processor:?} float={float}"
                );
                for (a, b) in f.points.data.iter().zip(&reference.points.data) {
                    for i in 0..3 {
                        assert!(
                            (a[i] - b[i]).abs() < 1e-4,
                            "{processor:?} float={float} point {a:?} vs {b:?}"
                        );
                    }
                }
                let s = f.force_plate_series(&PlateOptions::default()).unwrap();
                assert_eq!(s.len(), ref_series.len());
                for k in 0..s.len() {
                    for p in 0..s.plates.len() {
                        assert_eq!(
                            s.sample(k, p),
                            ref_series.sample(k, p),
                            "{processor:?} float={float}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn synthetic_type4_applies_the_calibration_by_columns() {
    let spec = Spec::new(Processor::Intel, false, 4);
    let f = C3d::from_bytes(&spec.build()).unwrap();
    let s = f.force_plate_series(&PlateOptions::default()).unwrap();
    let plate = s.plates[0].usable().unwrap();
    // CAL(6,1) = 0.02 (column-major: element 6 of column 1) adds 0.02·ch1 to Mz; CAL(5,3) = 0.03.
    let ch = f.analog.sample(7);
    let mz = ch[5] + 0.02 * ch[0];
    let my = ch[4] + 0.03 * ch[2];
    let fx = ch[0];
    let fz = ch[2];
    let fy = ch[1] + 0.01 * ch[0];
    // ORIGIN (1.5, -2, 40) has z > 0: negated to (−1.5, 2, −40); moment at the centre
    // M_o + F × origin, in plate axes (x = lab x, y = lab −y, z = lab −z here), then to the lab.
    let o = nalgebra::Vector3::new(-1.5, 2.0, -40.0);
    let f_p = nalgebra::Vector3::new(fx, fy, fz);
    let m_p = nalgebra::Vector3::new(ch[3], my, mz) + f_p.cross(&o);
    let w = s.sample(7, 0).unwrap().wrench;
    let to_lab = |v: nalgebra::Vector3<f64>| nalgebra::Vector3::new(v.x, -v.y, -v.z);
    // The calibration is stored as f32 (0.01 → 0.0099999998): 1e-6 covers that rounding.
    assert!(
        (w.force - to_lab(f_p)).norm() < 1e-6,
        "{:?} vs {:?}",
        w.force,
        to_lab(f_p)
    );
    assert!((w.moment - to_lab(m_p) * 1e-3).norm() < 1e-6);
    assert!(
        s.sample(7, 0).unwrap().cop.is_ok(),
        "loaded: Fz up in the lab"
    );
    assert_eq!(plate.surface.point, Point3::new(0.2, 0.3, 0.0));
}

#[test]
fn zero_baseline_subtracts_the_zero_frames_mean() {
    let spec = Spec::new(Processor::Intel, false, 2);
    let f = C3d::from_bytes(&spec.build()).unwrap();
    let opts = PlateOptions {
        zero_baseline: true,
        ..PlateOptions::default()
    };
    let zeroed = f.force_plate_series(&opts).unwrap();
    let plain = f.force_plate_series(&PlateOptions::default()).unwrap();
    // ZERO = [1, 2]: frames 1-2 are samples 0-3, where Fz is unloaded (raw 2048 → 0): the Fz
    // baseline is 0, the Fx baseline the mean of the first four Fx values.
    let fx0: f64 = (0..4).map(|k| f.analog.sample(k)[0]).sum::<f64>() / 4.0;
    let d = plain.sample(9, 0).unwrap().wrench.force - zeroed.sample(9, 0).unwrap().wrench.force;
    assert!((d.x - fx0).abs() < 1e-12, "{d:?} {fx0}");
    assert!(d.z.abs() < 1e-12);
}

fn expect_err(bytes: &[u8], needle: &str) -> C3dError {
    let e = match C3d::from_bytes(bytes)
        .and_then(|f| f.force_plate_series(&PlateOptions::default()).map(|_| f))
    {
        Ok(_) => panic!("expected an error containing {needle:?}"),
        Err(e) => e,
    };
    assert!(e.to_string().contains(needle), "{e} (expected {needle:?})");
    e
}

#[test]
fn hostile_pointers_and_counts_are_named_errors() {
    let spec = Spec::new(Processor::Intel, false, 2);
    let good = spec.build();
    // Parameter pointer 0, and past the end.
    let mut b = good.clone();
    b[0] = 0;
    assert!(matches!(
        expect_err(&b, "parameter section"),
        C3dError::BadPointer { .. }
    ));
    b[0] = 250;
    assert!(matches!(
        expect_err(&b, "block 250"),
        C3dError::BadPointer { .. }
    ));
    // Unknown processor byte.
    let mut b = good.clone();
    b[512 + 3] = 99;
    assert!(matches!(
        expect_err(&b, "processor type 99"),
        C3dError::UnknownProcessor { offset: 515, .. }
    ));
    // Parameter blocks past the end.
    let mut b = good.clone();
    b[512 + 2] = 200;
    assert!(matches!(
        expect_err(&b, "parameter blocks = 200"),
        C3dError::AbsurdCount { .. }
    ));
    // Data pointer past the end.
    let mut b = good.clone();
    b[16..18].copy_from_slice(&30000i16.to_le_bytes());
    assert!(matches!(
        expect_err(&b, "data section"),
        C3dError::BadPointer { block: 30000, .. }
    ));
    // Absurd frame count: last frame 32000 → the data would be far past the end of the file.
    let mut b = good.clone();
    b[8..10].copy_from_slice(&32000i16.to_le_bytes());
    assert!(matches!(
        expect_err(&b, "data section"),
        C3dError::Truncated { .. }
    ));
    // Last frame before the first.
    let mut b = good.clone();
    b[6..8].copy_from_slice(&20i16.to_le_bytes());
    expect_err(&b, "before the first frame");
    // Analog values per frame not a multiple of ANALOG:USED: ANALOG:RATE / POINT:RATE gives the
    // samples per frame that fill the data section, read with a warning ...
    let mut b = good.clone();
    b[4..6].copy_from_slice(&15i16.to_le_bytes());
    let f = expect_warning(&b, "analog_samples_conflict");
    assert_eq!(f.analog.samples_per_frame, spec.samples_per_frame);
    assert_eq!(
        f.analog.values,
        C3d::from_bytes(&good).unwrap().analog.values
    );
    // ... and refused when nothing else gives it.
    let mut entries = spec.entries();
    entries.retain(|e| !(e.group == 2 && e.name == "RATE"));
    let mut b = spec.build_with(&entries);
    b[4..6].copy_from_slice(&15i16.to_le_bytes());
    b[18..20].copy_from_slice(&0i16.to_le_bytes());
    expect_err(&b, "not a multiple of ANALOG:USED");
}

/// Reads `bytes` (series included), which must succeed with a warning of code `code`.
fn expect_warning(bytes: &[u8], code: &str) -> C3d {
    let f = C3d::from_bytes(bytes).unwrap_or_else(|e| panic!("expected a warning {code}, got {e}"));
    let s = f
        .force_plate_series(&PlateOptions::default())
        .unwrap_or_else(|e| panic!("expected a warning {code}, got {e}"));
    assert!(
        s.warnings.iter().any(|w| w.code() == code),
        "expected a warning {code}, got {:?}",
        s.warnings
    );
    f
}

/// Damaged parameter entries are read on, with a warning, when what follows can still be found;
/// the values read are those of the intact file.
#[test]
fn hostile_parameter_entries_are_read_on_with_warnings() {
    let spec = Spec::new(Processor::Intel, false, 2);
    let good = spec.build();
    let intact = C3d::from_bytes(&good).unwrap();
    let first_param = 512 + 4 + 2 + 5 + 3; // after the POINT group entry
                                           // Negative offset to the next entry: continued after the entry's own bytes.
    let mut b = good.clone();
    let off = first_param + 2 + 4; // "USED" entry: nchars, id, name (4), offset
    b[off..off + 2].copy_from_slice(&(-8i16).to_le_bytes());
    let f = expect_warning(&b, "parameter_offset_repaired");
    assert_eq!(f.parameters, intact.parameters);
    assert_eq!(f.analog, intact.analog);
    // Offset past the end of the section: the same.
    let mut b = good.clone();
    b[off..off + 2].copy_from_slice(&30000i16.to_le_bytes());
    let f = expect_warning(&b, "parameter_offset_repaired");
    assert_eq!(f.parameters, intact.parameters);
    // A dimension that makes the data run past the next entry (ANALOG:SCALE: 8 floats → 200):
    // the entry is skipped, the file reads with unit scales (a second warning says so).
    let mut b = good.clone();
    // ANALOG:SCALE: name length 5, group 2, "SCALE"; j points at the name.
    let j = 2
        + (0..b.len())
            .find(|&i| b[i..].starts_with(b"\x05\x02SCALE"))
            .unwrap();
    b[j + 5 + 2 + 2] = 200; // type, ndims, dims[0]
    let f = expect_warning(&b, "parameter_entry_skipped");
    assert!(f.parameters.get("ANALOG", "SCALE").is_none());
    assert_eq!(
        f.parameters.parameters.len(),
        intact.parameters.parameters.len() - 1
    );
    // Unknown data type: skipped too.
    let mut b = good.clone();
    b[j + 5 + 2] = 3;
    let f = expect_warning(&b, "parameter_entry_skipped");
    assert!(f
        .warnings
        .iter()
        .any(|w| w.to_string().contains("unknown data type 3")));
    // Seven dimensions of 255: ~7e16 values, rejected by the section bound, not allocated.
    let mut b = good.clone();
    b[j + 5 + 2 + 1] = 7;
    for d in 0..7 {
        b[j + 5 + 2 + 2 + d] = 255;
    }
    expect_warning(&b, "parameter_entry_skipped");
    // A name of control bytes is not an entry: the section ends there (here before ANALOG:USED,
    // so the file is then refused for want of it; tests/bad_inputs has the read-on case).
    let mut b = good.clone();
    b[first_param + 2] = 0x01;
    expect_err(&b, "ANALOG:USED is missing");
}

#[test]
fn bad_force_platform_parameters_cost_their_plate_only() {
    use copzmp::io::c3d::PlateStatus;
    // A file whose only plate is bad is refused, naming the plate and the reason.
    for t in [5i16, 6, 11, -1] {
        let e = expect_err(
            &Spec::new(Processor::Intel, false, t).build(),
            &format!("force plate 1: unsupported plate type {t}"),
        );
        assert!(matches!(e, C3dError::NoUsablePlate { .. }));
        // ... while --info still describes it: the plate with its typed status.
        let f = C3d::from_bytes(&Spec::new(Processor::Intel, false, t).build()).unwrap();
        let set = f.force_plates(&PlateOptions::default()).unwrap();
        assert_eq!(
            set.plates[0].plate,
            Err(PlateStatus::UnsupportedType {
                plate_type: t as i64
            })
        );
    }
    let spec = Spec::new(Processor::Intel, false, 2);
    let mut entries = spec.entries();
    for e in entries.iter_mut() {
        if e.name == "CHANNEL" {
            e.val = Val::Int(vec![1, 2, 3, 4, 5, 99]);
        }
    }
    expect_err(
        &spec.build_with(&entries),
        "analog channel 99, which does not exist",
    );
    let spec4 = Spec::new(Processor::Intel, false, 4);
    let entries: Vec<Entry> = spec4
        .entries()
        .into_iter()
        .filter(|e| e.name != "CAL_MATRIX")
        .collect();
    let e = expect_err(
        &spec4.build_with(&entries),
        "FORCE_PLATFORM:CAL_MATRIX is missing",
    );
    assert!(matches!(e, C3dError::NoUsablePlate { .. }));
    let mut entries = spec.entries();
    for e in entries.iter_mut() {
        if e.name == "CORNERS" {
            e.val = Val::Float(vec![0.0; 12]);
        }
    }
    expect_err(&spec.build_with(&entries), "corners do not define a plane");
    // Two plates, the second with corrupt corners (1e10): the first is computed exactly as
    // alone, the second has no samples and its status; one warning names it, once.
    let mut entries = spec.entries();
    for e in entries.iter_mut() {
        match e.name {
            "USED" if e.group == 3 => e.val = Val::Int(vec![2]),
            "TYPE" => {
                e.dims = vec![2];
                e.val = Val::Int(vec![2, 2]);
            }
            "CORNERS" => {
                e.dims = vec![3, 4, 2];
                let mut v = vec![
                    400.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 600.0, 0.0, 400.0, 600.0, 0.0,
                ];
                v.extend([1e10f32; 12]);
                e.val = Val::Float(v);
            }
            "ORIGIN" => {
                e.dims = vec![3, 2];
                e.val = Val::Float(vec![1.5, -2.0, 40.0, 1.5, -2.0, 40.0]);
            }
            "CHANNEL" => {
                e.dims = vec![6, 2];
                e.val = Val::Int((1..=6).chain(1..=6).collect());
            }
            _ => {}
        }
    }
    let two = C3d::from_bytes(&spec.build_with(&entries)).unwrap();
    let s2 = two.force_plate_series(&PlateOptions::default()).unwrap();
    let s1 = C3d::from_bytes(&spec.build())
        .unwrap()
        .force_plate_series(&PlateOptions::default())
        .unwrap();
    assert_eq!(s2.len(), s1.len());
    assert!(matches!(
        s2.plates[1].plate,
        Err(PlateStatus::InvalidGeometry { .. })
    ));
    for k in 0..s1.len() {
        assert_eq!(s2.sample(k, 0), s1.sample(k, 0));
        assert!(s2.sample(k, 1).is_none());
        assert_eq!(s2.combined[k], s1.combined[k]);
    }
    let unusable: Vec<String> = s2
        .warnings
        .iter()
        .filter(|w| w.code() == "plate_unusable")
        .map(|w| w.to_string())
        .collect();
    assert_eq!(unusable.len(), 1, "{unusable:?}");
    assert!(
        unusable[0].starts_with("force plate 2: invalid geometry"),
        "{unusable:?}"
    );
    let mut csv = Vec::new();
    copzmp::io::c3d::write_plate_csv(&s2, &mut csv).unwrap();
    let text = String::from_utf8(csv).unwrap();
    let row = text.lines().nth(1).unwrap();
    assert!(row.contains(",,,,,,,,,,,invalid_geometry,"), "{row}");
}

/// Random corruption of the header and parameter section (a deterministic xorshift): whatever the
/// bytes, reading and computing the plates return, never panic.
#[test]
fn random_corruption_never_panics() {
    let good = Spec::new(Processor::Intel, false, 4).build();
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let (mut ok, mut err) = (0, 0);
    for _ in 0..3000 {
        let mut b = good.clone();
        for _ in 0..1 + next() % 6 {
            let pos = (next() % 1536) as usize;
            b[pos] = next() as u8;
        }
        let cut = if next() % 4 == 0 {
            (next() % b.len() as u64) as usize
        } else {
            b.len()
        };
        match C3d::from_bytes(&b[..cut])
            .and_then(|f| f.force_plate_series(&PlateOptions::default()))
        {
            Ok(_) => ok += 1,
            Err(_) => err += 1,
        }
    }
    assert!(ok > 0 && err > 0, "ok {ok}, err {err}");
}

#[test]
fn csv_columns_round_trip() {
    let f = C3d::from_bytes(&Spec::new(Processor::Mips, true, 2).build()).unwrap();
    let s = f.force_plate_series(&PlateOptions::default()).unwrap();
    let mut out = Vec::new();
    copzmp::io::c3d::write_plate_csv(&s, &mut out).unwrap();
    let text = String::from_utf8(out).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "time");
    assert_eq!(header.len(), 1 + 11 + 6);
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), s.len());
    let mut statuses = std::collections::BTreeSet::new();
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), header.len(), "row {k}");
        assert_eq!(r[0].parse::<f64>().unwrap(), s.time(k));
        let sample = s.sample(k, 0).unwrap();
        let m = sample.wrench.moment_at(&Point3::origin());
        assert_eq!(
            r[col("fp1.fz")].parse::<f64>().unwrap(),
            sample.wrench.force.z
        );
        assert_eq!(r[col("fp1.mx")].parse::<f64>().unwrap(), m.x);
        statuses.insert(r[col("fp1.status")].to_string());
        match &sample.cop {
            Ok(c) => {
                assert_eq!(r[col("fp1.copx")].parse::<f64>().unwrap(), c.point.x);
                assert_eq!(r[col("fp1.tz")].parse::<f64>().unwrap(), c.free_moment);
                assert_eq!(r[col("combined.case")], "coplanar");
                assert_eq!(r[col("combined.copy")].parse::<f64>().unwrap(), c.point.y);
            }
            Err(_) => {
                assert_eq!(r[col("fp1.copx")], "");
                assert_eq!(r[col("fp1.status")], "no_contact");
                assert_eq!(r[col("combined.status")], "no_contact");
            }
        }
    }
    assert_eq!(
        statuses.into_iter().collect::<Vec<_>>(),
        ["no_contact", "ok"],
        "the synthetic file has unloaded then loaded samples"
    );
}

/// A type-2 file (integer storage) whose lab normal force is `rest` N for the first 8 of its 24
/// samples and `load` N after (plate z down: plate Fz = −lab Fz; channel 3 is −2 N per count).
fn sign_file(rest: f64, load: f64) -> Vec<u8> {
    let mut spec = Spec::new(Processor::Intel, false, 2);
    let count = |lab: f64| 2048 + (lab / 2.0).round() as i16; // plate Fz = (raw − 2048) · (−2)
    for k in 0..spec.frames * spec.samples_per_frame {
        spec.raw[k * spec.channels + 2] = count(if k < 8 { rest } else { load });
    }
    spec.build()
}

fn series(bytes: &[u8], sign: copzmp::io::c3d::PlateSign) -> copzmp::io::c3d::ForcePlateSeries {
    let opts = PlateOptions {
        sign,
        ..PlateOptions::default()
    };
    C3d::from_bytes(bytes)
        .unwrap()
        .force_plate_series(&opts)
        .unwrap()
}

fn lab_fz(s: &copzmp::io::c3d::ForcePlateSeries, k: usize) -> f64 {
    s.sample(k, 0).unwrap().wrench.force.z
}

/// `--plate-sign auto` (docs/formats.md, "Plate sign"): an unzeroed offset of −200 N at rest on a
/// plate that stores the reaction does not make it look like a force on the plate; a plate that
/// stores the force on the plate is flipped, with or without an offset; a plate that is never
/// loaded, or loaded the whole trial, is read as stored.
#[test]
fn plate_sign_auto_is_not_fooled_by_an_unzeroed_offset() {
    use copzmp::io::c3d::PlateSign;
    // Reaction, −200 N at rest, 600 N loaded: kept.
    let file = sign_file(-200.0, 600.0);
    let s = series(&file, PlateSign::Auto);
    assert!(!s.plates[0].flipped, "{:?}", s.warnings);
    assert!(s.warnings.iter().all(|w| w.code() != "plate_sign_flipped"));
    assert!((lab_fz(&s, 0) + 200.0).abs() < 1e-9 && (lab_fz(&s, 20) - 600.0).abs() < 1e-9);
    assert!(s.sample(20, 0).unwrap().cop.is_ok() && s.sample(0, 0).unwrap().cop.is_err());
    // The same file forced: reaction is identical, action is the exact negation.
    let r = series(&file, PlateSign::Reaction);
    let a = series(&file, PlateSign::Action);
    for k in 0..s.len() {
        assert_eq!(s.sample(k, 0), r.sample(k, 0));
        assert_eq!(
            a.sample(k, 0).unwrap().wrench.force,
            -r.sample(k, 0).unwrap().wrench.force
        );
    }
    // Force on the plate (−600 N loaded), zeroed or with +200 N at rest: flipped, with a warning.
    for rest in [0.0, 200.0] {
        let s = series(&sign_file(rest, -600.0), PlateSign::Auto);
        assert!(s.plates[0].flipped, "rest {rest}");
        assert!(s.warnings.iter().any(|w| w.code() == "plate_sign_flipped"));
        assert!((lab_fz(&s, 20) - 600.0).abs() < 1e-9);
        assert!(s.sample(20, 0).unwrap().cop.is_ok());
    }
    // Never loaded, −200 N offset: not flipped (flipping would invent a 200 N contact).
    let s = series(&sign_file(-200.0, -200.0), PlateSign::Auto);
    assert!(!s.plates[0].flipped);
    assert!((0..s.len()).all(|k| s.sample(k, 0).unwrap().cop.is_err()));
    assert!(s
        .warnings
        .iter()
        .any(|w| w.code() == "plate_sign_undecided"));
    // Loaded the whole trial at −800 N: cannot be told from an offset; read as stored, warned.
    let s = series(&sign_file(-800.0, -800.0), PlateSign::Auto);
    assert!(!s.plates[0].flipped);
    assert!(s
        .warnings
        .iter()
        .any(|w| w.code() == "plate_sign_undecided"));
}

/// Without `POINT:UNITS` a plate 400 × 600 units across is in mm (warned); `LengthUnit::Fixed`
/// forces the unit; with `POINT:UNITS` nothing is inferred.
#[test]
fn length_unit_is_inferred_from_the_plate_size_when_absent() {
    use copzmp::io::c3d::LengthUnit;
    let spec = Spec::new(Processor::Intel, true, 2);
    let mut entries = spec.entries();
    entries.retain(|e| !(e.group == 1 && e.name == "UNITS"));
    let f = C3d::from_bytes(&spec.build_with(&entries)).unwrap();
    let set = f.force_plates(&PlateOptions::default()).unwrap();
    assert_eq!(set.length_unit, 1e-3);
    assert!(set
        .warnings
        .iter()
        .any(|w| w.code() == "length_unit_inferred"));
    let centre = set.plates[0].usable().unwrap().surface.point;
    assert!(
        (centre - Point3::new(0.2, 0.3, 0.0)).norm() < 1e-12,
        "{centre:?}"
    );
    let forced = PlateOptions {
        length_unit: LengthUnit::Fixed(1.0),
        ..PlateOptions::default()
    };
    let set = f.force_plates(&forced).unwrap();
    assert_eq!(set.length_unit, 1.0);
    assert!(set
        .warnings
        .iter()
        .all(|w| w.code() != "length_unit_inferred"));
    let with_units = C3d::from_bytes(&spec.build()).unwrap();
    let set = with_units.force_plates(&PlateOptions::default()).unwrap();
    assert!(set
        .warnings
        .iter()
        .all(|w| w.code() != "length_unit_inferred"));
    assert_eq!(set.length_unit, 1e-3);
}

/// `FORCE_PLATFORM:FPCOPPOLY` moves the type-3 CoP by the Kistler polynomial (checked against
/// the formula on the uncorrected CoP); `cop_polynomial: false` skips it; force unchanged.
#[test]
fn type3_fpcoppoly_is_applied_and_can_be_skipped() {
    let spec = Spec::new(Processor::Intel, true, 3);
    let mut entries = spec.entries();
    let poly: Vec<f32> = vec![
        0.0, 0.0, 2e-6, 0.0, 0.0, 0.01, 0.0, 0.0, -1e-6, 0.0, 0.0, 0.02,
    ];
    entries.push(Entry {
        group: 3,
        name: "FPCOPPOLY",
        dims: vec![12, 1],
        val: Val::Float(poly.clone()),
    });
    let f = C3d::from_bytes(&spec.build_with(&entries)).unwrap();
    let with = f.force_plate_series(&PlateOptions::default()).unwrap();
    let without = f
        .force_plate_series(&PlateOptions {
            cop_polynomial: false,
            ..PlateOptions::default()
        })
        .unwrap();
    assert!(with.plates[0].usable().unwrap().cop_polynomial.is_some());
    let plate = without.plates[0].usable().unwrap();
    let p: Vec<f64> = poly.iter().map(|&v| v as f64).collect();
    let (mut checked, mut outside) = (0, 0);
    for k in 0..with.len() {
        let (a, b) = (without.sample(k, 0).unwrap(), with.sample(k, 0).unwrap());
        assert_eq!(a.wrench.force, b.wrench.force);
        let (Ok(ca), Ok(cb)) = (&a.cop, &b.cop) else {
            continue;
        };
        // Uncorrected CoP in plate axes, mm, relative to the surface centre.
        let r = plate.lab_from_plate.inverse_transform_point(&ca.point);
        let (x, y) = (r.x * 1e3, r.y * 1e3);
        let dx = (p[0] * y.powi(4) + p[1] * y * y + p[2]) * x.powi(3)
            + (p[3] * y.powi(4) + p[4] * y * y + p[5]) * x;
        let dy = (p[6] * x.powi(4) + p[7] * x * x + p[8]) * y.powi(3)
            + (p[9] * x.powi(4) + p[10] * x * x + p[11]) * y;
        let rb = plate.lab_from_plate.inverse_transform_point(&cb.point);
        // The polynomial applies on the plate (400 × 600 mm) only.
        let (ex, ey) = if x.abs() <= 200.0 && y.abs() <= 300.0 {
            checked += 1;
            (x - dx, y - dy)
        } else {
            outside += 1;
            (x, y)
        };
        assert!(
            (rb.x * 1e3 - ex).abs() < 1e-9,
            "k {k}: {} vs {ex}",
            rb.x * 1e3
        );
        assert!((rb.y * 1e3 - ey).abs() < 1e-9);
        assert!((ca.free_moment - cb.free_moment).abs() < 1e-9 * (1.0 + ca.free_moment.abs()));
    }
    assert!(
        checked >= 3,
        "{checked} loaded samples on the plate, {outside} outside"
    );
}

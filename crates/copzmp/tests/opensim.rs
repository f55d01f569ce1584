//! OpenSim files (`copzmp::io::opensim`): what the OpenSim 4.6 Python package read from the
//! files copzmp wrote (reference files made by tools/opensim_check.py) equals the library's
//! values; `.mot` write → read round trips exactly, in lab and y-up axes.

use std::path::PathBuf;

use copzmp::io::c3d::{C3d, PlateOptions};
use copzmp::io::opensim::{
    ExternalLoads, GroundReaction, OpenSimAxes, StorageTable, GROUND_REACTION_COLUMNS,
};
use copzmp::spatial::{Point3, Vec3};

fn shared_data() -> Option<PathBuf> {
    let dir = std::env::var_os("COPZMP_SHARED_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"))
        .join("c3d");
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!("skipped: ../shared/data/c3d not found (set COPZMP_SHARED_DATA in a worktree)");
        None
    }
}

/// What OpenSim read: key → value lines, and the sampled rows of each table.
struct OpenSimRead {
    keys: std::collections::HashMap<String, String>,
    mot: Vec<(usize, Vec<f64>)>,
    trc: Vec<(usize, Vec<f64>)>,
}

fn opensim_read(stem: &str) -> OpenSimRead {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join(format!("tests/data/opensim/{stem}.opensim.csv"));
    let text = std::fs::read_to_string(&path).unwrap();
    let mut r = OpenSimRead {
        keys: Default::default(),
        mot: Vec::new(),
        trc: Vec::new(),
    };
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let (key, rest) = line.split_once(',').unwrap();
        match key {
            "mot" | "trc" => {
                let mut cells = rest.split(',');
                let k: usize = cells.next().unwrap().parse().unwrap();
                let v: Vec<f64> = cells.map(|c| c.parse().unwrap()).collect();
                if key == "mot" {
                    r.mot.push((k, v))
                } else {
                    r.trc.push((k, v))
                }
            }
            _ => {
                r.keys.insert(key.to_string(), rest.to_string());
            }
        }
    }
    r
}

/// OpenSim parses the shortest round-trip decimal copzmp writes back to the same double.
const EXACT: f64 = 0.0;

#[test]
fn opensim_reads_what_the_library_computes() {
    let Some(dir) = shared_data() else { return };
    for rel in ["sample10/TYPE-4a.c3d", "sample01/Eb015pi.c3d"] {
        let path = dir.join(rel);
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let read = opensim_read(&stem);
        let file = C3d::read(&path).unwrap();
        let series = file.force_plate_series(&PlateOptions::default()).unwrap();
        let loads = ExternalLoads::from_plates(&series, OpenSimAxes::YUp);
        let nb = loads.bodies();
        assert_eq!(read.keys["mot_rows"], series.len().to_string(), "{rel}");
        assert_eq!(read.keys["storage_rows"], series.len().to_string());
        assert_eq!(read.keys["mot_columns"], (9 * nb).to_string());
        let labels: Vec<String> = loads
            .prefixes
            .iter()
            .flat_map(|p| {
                GROUND_REACTION_COLUMNS
                    .iter()
                    .map(move |c| format!("{p}{c}"))
            })
            .collect();
        assert_eq!(read.keys["mot_labels"], labels.join(";"));
        assert!(!read.mot.is_empty());
        for (k, row) in &read.mot {
            assert!(
                (row[0] - loads.time[*k]).abs() <= EXACT,
                "{rel} row {k} time"
            );
            for b in 0..nb {
                let r = loads.samples[k * nb + b];
                let mine = [
                    r.force.x, r.force.y, r.force.z, r.point.x, r.point.y, r.point.z, r.torque.x,
                    r.torque.y, r.torque.z,
                ];
                for (c, v) in mine.iter().enumerate() {
                    let theirs = row[1 + 9 * b + c];
                    assert!(
                        (theirs - v).abs() <= EXACT,
                        "{rel} row {k} {}: OpenSim {theirs}, copzmp {v}",
                        labels[9 * b + c]
                    );
                }
            }
        }
        // Markers: metres, y-up, missing ones NaN for OpenSim.
        let unit = file.length_unit().unwrap();
        assert_eq!(read.keys["trc_units"], "m");
        assert_eq!(read.keys["trc_rows"], file.frame_count.to_string());
        assert_eq!(read.keys["trc_markers"], file.points.count.to_string());
        let n = file.points.count;
        let mut missing = 0;
        for (f, row) in &read.trc {
            for i in 0..n {
                let [x, y, z, res] = file.points.data[f * n + i];
                let got = &row[1 + 3 * i..4 + 3 * i];
                if res < 0.0 {
                    missing += 1;
                    assert!(got.iter().all(|v| v.is_nan()), "{rel} frame {f} marker {i}");
                } else {
                    let v = OpenSimAxes::YUp.from_lab(Vec3::new(x, y, z) * unit);
                    for (a, b) in got.iter().zip([v.x, v.y, v.z]) {
                        assert!((a - b).abs() <= EXACT, "{rel} frame {f} marker {i}");
                    }
                }
            }
        }
        eprintln!("{rel}: {} load rows and {} marker rows as OpenSim read them; {missing} missing markers", read.mot.len(), read.trc.len());
    }
}

#[test]
fn mot_round_trips_exactly_in_both_axes() {
    let mut s = 12345u64;
    let mut rnd = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let n = 50;
    let lab: Vec<GroundReaction> = (0..2 * n)
        .map(|_| GroundReaction {
            force: Vec3::new(100.0 * rnd(), 100.0 * rnd(), 800.0 * rnd()),
            point: Point3::new(rnd(), rnd(), 0.01 * rnd()),
            torque: Vec3::new(0.0, 0.0, 5.0 * rnd()),
        })
        .collect();
    for axes in [OpenSimAxes::Lab, OpenSimAxes::YUp] {
        let loads = ExternalLoads {
            time: (0..n).map(|k| k as f64 / 1000.0).collect(),
            prefixes: vec!["1_".into(), "2_".into()],
            samples: lab
                .iter()
                .map(|r| GroundReaction {
                    force: axes.from_lab(r.force),
                    point: Point3::from(axes.from_lab(r.point.coords)),
                    torque: axes.from_lab(r.torque),
                })
                .collect(),
            axes,
        };
        let mut out = Vec::new();
        loads.write_mot("walk_grf", &mut out).unwrap();
        let table =
            StorageTable::parse("walk_grf.mot", std::str::from_utf8(&out).unwrap()).unwrap();
        assert_eq!(table.time(), loads.time.as_slice());
        assert!(!table.in_degrees);
        for (b, prefix) in ["1_", "2_"].iter().enumerate() {
            let back = table.ground_reaction(prefix, axes).unwrap();
            for k in 0..n {
                assert_eq!(back[k], lab[2 * k + b], "{axes:?} {prefix} sample {k}");
            }
        }
    }
}

#[test]
fn storage_reader_names_the_line_and_column() {
    let bad = "g\nnRows=2\nendheader\ntime\tx\n0\t1\n0.1\tfoo\n";
    let e = StorageTable::parse("g.mot", bad).unwrap_err().to_string();
    assert!(
        e.contains("g.mot:6") && e.contains("column 2 (x)") && e.contains("foo"),
        "{e}"
    );
    let e = StorageTable::parse("g.mot", "g\nnRows=3\nendheader\ntime x\n0 1\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("g.mot:2") && e.contains("nRows"), "{e}");
    let e = StorageTable::parse("g.mot", "time x\n0 1\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("endheader"), "{e}");
}

//! `analyze` of the bundled flat trial read from its ROS 2 bag (`examples/flat_mcap.toml`:
//! motion from `/joint_states` + `/odom` at 500 Hz, F/T from `/left_ankle_ft` and
//! `/right_ankle_ft` at 1 kHz, resampled onto the joint-state stamps) against `analyze` of CSV
//! trials:
//!
//! 1. the same samples written as CSV (the bag's motion table and resampled F/T columns, written
//!    with shortest round-trip digits): every cell of `timeseries.csv` equal to 1e-9 — the bag
//!    path (topics, sorting, resampling, frames from `header.frame_id`, epoch stamps) adds
//!    nothing of its own;
//! 2. the bundled CSV trial `examples/flat.toml` (200 Hz, MuJoCo's own accelerations) at the
//!    common instants (every 10 ms): the inputs are the same numbers (`tests/mcap.rs`), so the
//!    per-foot normal forces agree to the mass-below compensation with differentiated
//!    accelerations, and the CoP and ZMP to the bounds below.

use std::path::{Path, PathBuf};

use copzmp::analysis::{analyze_trial, AnalysisOptions};
use copzmp::io::mcap::{
    motion_table, read_topics, wrench_table, GapLimit, MotionTopics, Series, TimeSource,
    TopicRequest, Want,
};
use copzmp::model::Model;

const BAG_START_NS: i64 = 1_765_000_000_000_000_000;

/// Equal "to 1e-9": absolute for values below 1, relative above (forces of hundreds of N).
const SAME: f64 = 1e-9;

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("copzmp-mcap-trial-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// No plots, no ZMP support areas (an LP per sample: minutes in a debug build, and not what is
/// compared here).
fn options() -> AnalysisOptions {
    AnalysisOptions {
        plots: false,
        zmp_area: false,
        ..AnalysisOptions::default()
    }
}

type Rows = (Vec<String>, Vec<Vec<String>>);

fn read_rows(path: &Path) -> Rows {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect();
    (header, rows)
}

fn write_csv(path: &Path, names: &[String], columns: &[&[f64]]) {
    use std::fmt::Write;
    let mut s = names.join(",");
    s.push('\n');
    for i in 0..columns[0].len() {
        for (k, c) in columns.iter().enumerate() {
            if k > 0 {
                s.push(',');
            }
            let _ = write!(s, "{}", c[i]);
        }
        s.push('\n');
    }
    std::fs::write(path, s).unwrap();
}

/// The bag's samples as a CSV trial (motion.csv, ft.csv, trial.toml) in `dir`.
fn csv_trial_from_the_bag(dir: &Path) -> PathBuf {
    let urdf = examples().join("biped/biped.urdf");
    let model = Model::from_urdf_file(&urdf).unwrap();
    let bag_path = examples().join("flat/run.mcap");
    let topics = MotionTopics::new("/joint_states", Some("/odom".into()));
    let extra = [
        TopicRequest::new("/left_ankle_ft", Want::Wrench),
        TopicRequest::new("/right_ankle_ft", Want::Wrench),
    ];
    let bag = read_topics(
        &bag_path,
        &topics.requests(&model, &extra),
        TimeSource::HeaderStamp,
    )
    .unwrap();
    let timeline = topics.timeline(&bag).unwrap();
    let (Some(Series::Joints(joints)), Some(Series::Poses(poses))) =
        (bag.get("/joint_states"), bag.get("/odom"))
    else {
        panic!("joint and pose series")
    };
    let (table, _) = motion_table(
        "run.mcap",
        &model,
        "/joint_states",
        joints,
        Some(("/odom", poses)),
        &timeline,
        GapLimit::default(),
    )
    .unwrap();
    let cols: Vec<&[f64]> = (0..table.names().len())
        .map(|k| table.column_at(k).unwrap())
        .collect();
    write_csv(&dir.join("motion.csv"), table.names(), &cols);
    let mut names = vec!["time".to_owned()];
    let mut ft_cols: Vec<Vec<f64>> = vec![timeline.times.clone()];
    for (topic, prefix) in [("/left_ankle_ft", "left"), ("/right_ankle_ft", "right")] {
        let Some(Series::Wrenches(s)) = bag.get(topic) else {
            panic!("{topic}")
        };
        let t = wrench_table("run.mcap", topic, s, prefix, &timeline, GapLimit::default()).unwrap();
        assert!(t.missing().is_empty(), "every instant covered");
        for name in &t.names()[1..] {
            names.push(name.clone());
            ft_cols.push(t.column(name).unwrap().to_vec());
        }
    }
    let refs: Vec<&[f64]> = ft_cols.iter().map(Vec::as_slice).collect();
    write_csv(&dir.join("ft.csv"), &names, &refs);
    let toml = std::fs::read_to_string(examples().join("flat_mcap.toml"))
        .unwrap()
        .replace("name = \"flat_mcap\"", "name = \"flat_from_bag_csv\"")
        .replace(
            "urdf = \"biped/biped.urdf\"",
            &format!("urdf = {:?}", urdf.display().to_string()),
        )
        .replace(
            "file = \"flat/run.mcap\"\njoint_states = \"/joint_states\"\nbase_pose = \"/odom\"",
            "file = \"motion.csv\"",
        )
        .replace(
            "file = \"flat/run.mcap\"\ntopic = \"/left_ankle_ft\"",
            "file = \"ft.csv\"\nlink = \"l_ankle_ft\"",
        )
        .replace(
            "file = \"flat/run.mcap\"\ntopic = \"/right_ankle_ft\"",
            "file = \"ft.csv\"\nlink = \"r_ankle_ft\"",
        );
    assert!(!toml.contains("mcap\""), "{toml}");
    let path = dir.join("trial.toml");
    std::fs::write(&path, toml).unwrap();
    path
}

fn assert_cells_close(what: &str, (ha, ra): &Rows, (hb, rb): &Rows, tol: impl Fn(&str) -> f64) {
    assert_eq!(ha, hb, "{what}: same columns");
    for (a, b) in ra.iter().zip(rb) {
        for ((name, x), y) in ha.iter().zip(a).zip(b) {
            match (x.parse::<f64>(), y.parse::<f64>()) {
                (Ok(u), Ok(v)) => {
                    let bound = tol(name) * 1f64.max(v.abs());
                    assert!(
                        (u - v).abs() <= bound,
                        "{what}: t = {}, {name}: {u} vs {v} (bound {bound:e})",
                        a[0]
                    );
                }
                _ => assert_eq!(x, y, "{what}: t = {}, {name}", a[0]),
            }
        }
    }
}

#[test]
fn bag_trial_equals_the_csv_trial_of_the_same_samples() {
    let out = scratch("out");
    let bag = analyze_trial(
        &examples().join("flat_mcap.toml"),
        &out.join("bag"),
        options(),
        &|_, _| {},
    )
    .unwrap();
    assert_eq!(bag.summary.samples, 3751);
    assert_eq!(bag.summary.start_stamp_ns, Some(BAG_START_NS));
    assert!(
        bag.summary.warnings.is_empty(),
        "{:?}",
        bag.summary.warnings
    );
    let json = std::fs::read_to_string(out.join("bag/summary.json")).unwrap();
    assert!(
        json.contains("\"start_stamp_ns\": 1765000000000000000"),
        "{json}"
    );

    let dir = scratch("csv");
    let csv = analyze_trial(
        &csv_trial_from_the_bag(&dir),
        &out.join("csv"),
        options(),
        &|_, _| {},
    )
    .unwrap();
    assert_eq!(csv.summary.samples, 3751);
    assert_eq!(csv.summary.start_stamp_ns, None);
    let (a, b) = (
        read_rows(&out.join("bag/timeseries.csv")),
        read_rows(&out.join("csv/timeseries.csv")),
    );
    assert_eq!(a.1.len(), 3751);
    assert_cells_close("bag vs its CSV", &a, &b, |_| SAME);
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bag_trial_agrees_with_the_bundled_csv_trial_at_common_instants() {
    let out = scratch("bundled");
    for (trial, sub) in [("flat_mcap.toml", "bag"), ("flat.toml", "csv")] {
        analyze_trial(
            &examples().join(trial),
            &out.join(sub),
            options(),
            &|_, _| {},
        )
        .unwrap();
    }
    let (a, b) = (
        read_rows(&out.join("bag/timeseries.csv")),
        read_rows(&out.join("csv/timeseries.csv")),
    );
    assert_eq!((a.1.len(), b.1.len()), (3751, 1501));
    let common: Vec<Vec<String>> =
        b.1.iter()
            .filter(|row| a.1.iter().any(|r| r[0] == row[0]))
            .cloned()
            .collect();
    assert_eq!(common.len(), 751);
    let at_common: Vec<Vec<String>> = common
        .iter()
        .map(|row| a.1.iter().find(|r| r[0] == row[0]).unwrap().clone())
        .collect();
    let mut worst = std::collections::BTreeMap::<String, f64>::new();
    for (x, y) in at_common.iter().zip(&common) {
        for ((name, u), v) in a.0.iter().zip(x).zip(y) {
            if let (Ok(u), Ok(v)) = (u.parse::<f64>(), v.parse::<f64>()) {
                let w = worst.entry(name.clone()).or_default();
                *w = w.max((u - v).abs());
            }
        }
    }
    println!("largest differences at the 751 common instants: {worst:?}");
    // Statuses, phases and loaded sets: identical (every 10 ms).
    for (x, y) in at_common.iter().zip(&common) {
        for ((name, u), v) in a.0.iter().zip(x).zip(y) {
            if name.ends_with("status") || name == "phase" || name == "loaded" || name == "terrain"
            {
                assert_eq!(u, v, "t = {}, {name}", x[0]);
            }
        }
    }
    for (name, bound) in BOUNDS {
        let w = worst[*name];
        assert!(w <= *bound, "{name}: {w} > {bound}");
    }
    let _ = std::fs::remove_dir_all(&out);
}

/// Largest differences allowed at the common instants (units of the column). They come only
/// from the accelerations: the bag trial differentiates its 500 Hz velocities, the CSV trial
/// has MuJoCo's accelerations, which spike at the right foot's lift-off and touch-down (the mass
/// below the sensor is compensated with them, and the model ZMP uses them). Measured on the
/// committed files (`--nocapture`): normal forces 0.11 N (left) and 2.97 N (right, at
/// touch-down), left CoP 2.0e-5 m, right CoP 7.4e-3 m (at touch-down, under a few newtons), ZMP
/// 9.1e-3 m; rounded up.
const BOUNDS: &[(&str, f64)] = &[
    ("left.normal_force", 0.5),
    ("right.normal_force", 4.0),
    ("left.cop.x", 1e-4),
    ("left.cop.y", 1e-4),
    ("right.cop.x", 1e-2),
    ("right.cop.y", 1e-2),
    ("zmp.x", 1.5e-2),
    ("zmp.y", 1.5e-2),
];

//! End-to-end tests of `copzmp mcap --info` and `copzmp zmp --motion FILE.mcap` on the bundled
//! flat trial's bag (`examples/flat/run.mcap`, see `crates/copzmp/tests/mcap.rs`).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn copzmp(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_copzmp"))
        .args(args)
        .output()
        .expect("the copzmp binary runs")
}

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn info_prints_topics_types_counts_rates_and_span() {
    let out = copzmp(&["mcap", "--info", path(&examples().join("flat/run.mcap"))]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("4 topics, 22504 messages, 7.500 s"), "{text}");
    let line = text.lines().find(|l| l.contains("/joint_states")).unwrap();
    assert!(
        line.contains("sensor_msgs/msg/JointState")
            && line.contains("3751")
            && line.contains("500.00"),
        "{line}"
    );
    let out = copzmp(&["mcap", "--info", "no/such.mcap"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no/such.mcap"));
}

#[test]
fn zmp_from_the_bag_matches_zmp_from_the_csv_at_common_instants() {
    let dir = std::env::temp_dir().join(format!("copzmp-cli-mcap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let urdf = examples().join("biped/biped.urdf");
    let (bag_out, csv_out) = (dir.join("bag.csv"), dir.join("csv.csv"));
    let out = copzmp(&[
        "zmp",
        "--model",
        path(&urdf),
        "--motion",
        path(&examples().join("flat/run.mcap")),
        "--joint-states",
        "/joint_states",
        "--base-pose",
        "/odom",
        "-o",
        path(&bag_out),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("3751 samples from `/joint_states`, time 0 = stamp 1765000000000000000 ns"),
        "{err}"
    );
    let out = copzmp(&[
        "zmp",
        "--model",
        path(&urdf),
        "--motion",
        path(&examples().join("flat/motion.csv")),
        "-o",
        path(&csv_out),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let read = |p: &Path| -> Vec<Vec<String>> {
        std::fs::read_to_string(p)
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(str::to_owned).collect())
            .collect()
    };
    let (bag, csv) = (read(&bag_out), read(&csv_out));
    assert_eq!((bag.len(), csv.len()), (3751, 1501));
    // Every 10 ms instant is in both. Positions and velocities are the same numbers; the bag's
    // accelerations are differentiated on its 500 Hz grid, the CSV's are MuJoCo's: the ZMPs
    // agree to the effect of that difference (the CoM exactly).
    let mut compared = 0;
    let mut worst: f64 = 0.0;
    for c in &csv {
        let Some(b) = bag.iter().find(|b| b[0] == c[0]) else {
            continue;
        };
        compared += 1;
        for k in 2..5 {
            let (x, y): (f64, f64) = (b[k].parse().unwrap(), c[k].parse().unwrap());
            assert!((x - y).abs() < 1e-12, "com at t = {}: {x} vs {y}", c[0]);
        }
        assert_eq!(b[14], c[14], "status at t = {}", c[0]);
        for k in 11..13 {
            let (x, y): (f64, f64) = (b[k].parse().unwrap(), c[k].parse().unwrap());
            worst = worst.max((x - y).abs());
            assert!(
                (x - y).abs() < ZMP_TOLERANCE,
                "zmp at t = {}: {x} vs {y}",
                c[0]
            );
        }
    }
    println!("largest ZMP difference at the 751 common instants: {worst:.2e} m");
    assert_eq!(compared, 751);
    let _ = std::fs::remove_dir_all(&dir);
}

/// m: the ZMP from accelerations differentiated at 500 Hz against MuJoCo's own. Measured on the
/// committed files: at most 9.1 mm, at the right foot's lift-off and touch-down, where MuJoCo's
/// accelerations have impact spikes that a central difference over ±2 ms smooths (run with
/// `--nocapture`); elsewhere well below a millimetre.
const ZMP_TOLERANCE: f64 = 1.5e-2;

#[test]
fn zmp_bag_errors_name_the_topic() {
    let urdf = examples().join("biped/biped.urdf");
    let bag = examples().join("flat/run.mcap");
    let out = copzmp(&[
        "zmp",
        "--model",
        path(&urdf),
        "--motion",
        path(&bag),
        "-o",
        "/dev/null",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--joint-states"));
    let out = copzmp(&[
        "zmp",
        "--model",
        path(&urdf),
        "--motion",
        path(&bag),
        "--joint-states",
        "/odom",
        "--base-pose",
        "/odom",
        "-o",
        "/dev/null",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("topic `/odom`, message 0: type `nav_msgs/msg/Odometry`, expected sensor_msgs/msg/JointState"), "{err}");
}

//! End-to-end tests of `copzmp zmp`: the built binary on files written here.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use copzmp::algorithms::differentiate::Scheme;
use copzmp::algorithms::zmp_series::{zmp_series, ZmpOptions};
use copzmp::io::motion::Motion;
use copzmp::io::zmp_csv::ZMP_CSV_HEADER;
use copzmp::model::{Model, UrdfOptions};
use copzmp::spatial::{Plane, Point3, Vec3};

fn copzmp(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_copzmp"))
        .args(args)
        .output()
        .expect("the copzmp binary runs")
}

/// A fresh directory per test (removed at the end of a passing test).
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("copzmp-cli-zmp-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

/// Rows of the output as `(cells by header name)`.
fn rows(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(
        !text.to_lowercase().contains("nan"),
        "no NaN in the output:\n{text}"
    );
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let body = lines
        .map(|l| l.split(',').map(str::to_owned).collect::<Vec<_>>())
        .collect();
    (header, body)
}

fn cell(header: &[String], row: &[String], name: &str) -> String {
    let i = header.iter().position(|h| h == name).unwrap();
    row[i].clone()
}

fn num(header: &[String], row: &[String], name: &str) -> f64 {
    cell(header, row, name).parse().unwrap()
}

const SEGMENTS: &str =
    "[[segment]]\nname = \"trunk\"\nmass = 40\ninertia = [1.2, 1.0, 0.4, 0, 0, 0]\n\
[[segment]]\nname = \"leg\"\nmass = 20\ninertia = [0.3, 0.3, 0.05, 0, 0, 0]\n";

/// Standing still for 10 samples, then falling freely (ballistic) for 10.
fn segment_motion() -> String {
    let mut s = String::from(
        "time,trunk.x,trunk.y,trunk.z,trunk.qw,trunk.qx,trunk.qy,trunk.qz,leg.x,leg.y,leg.z,leg.qw,leg.qx,leg.qy,leg.qz,leg.ax,leg.ay,leg.az,trunk.ax,trunk.ay,trunk.az\n",
    );
    for i in 0..20 {
        let t = 0.01 * i as f64;
        let az = if i < 10 { 0.0 } else { -9.81 };
        s += &format!("{t},0.1,0,1.2,1,0,0,0,0.4,0.1,0.5,1,0,0,0,0,0,{az},0,0,{az}\n");
    }
    s
}

#[test]
fn segments_give_the_zmp_below_the_com_at_rest_and_no_zmp_in_free_fall() {
    let dir = scratch("segments");
    let toml = write(&dir, "segments.toml", SEGMENTS);
    let csv = write(&dir, "motion.csv", &segment_motion());
    let out = dir.join("zmp.csv");
    let o = copzmp(&[
        "zmp",
        "--segments",
        &toml,
        "--motion",
        &csv,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, body) = rows(&out);
    assert_eq!(header.join(","), ZMP_CSV_HEADER);
    assert_eq!(body.len(), 20, "every sample is written, none dropped");
    // CoM by hand: (40·(0.1, 0, 1.2) + 20·(0.4, 0.1, 0.5)) / 60 = (0.2, 1/30, 29/30).
    for row in &body[..10] {
        assert_eq!(cell(&header, row, "status"), "ok");
        assert_eq!(num(&header, row, "mass"), 60.0);
        assert!((num(&header, row, "com.x") - 0.2).abs() < 1e-12);
        assert!((num(&header, row, "zmp.x") - 0.2).abs() < 1e-12);
        assert!((num(&header, row, "zmp.y") - 1.0 / 30.0).abs() < 1e-12);
        assert_eq!(num(&header, row, "zmp.z"), 0.0);
    }
    for row in &body[10..] {
        assert_eq!(cell(&header, row, "status"), "no_contact");
        assert!(cell(&header, row, "zmp.x").is_empty() && cell(&header, row, "zmp.z").is_empty());
        assert_eq!(num(&header, row, "com_acc.z"), -9.81);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

const BIPED: &str = r#"<robot name="biped">
  <link name="pelvis"><inertial><mass value="10"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="thigh"><inertial><origin xyz="0 0 -0.2"/><mass value="4"/><inertia ixx="0.05" iyy="0.05" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="shin"><inertial><origin xyz="0 0 -0.2"/><mass value="3"/><inertia ixx="0.04" iyy="0.04" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hip" type="revolute"><parent link="pelvis"/><child link="thigh"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="knee" type="revolute"><parent link="thigh"/><child link="shin"/><origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>"#;

fn biped_motion() -> String {
    let mut s =
        String::from("knee,time,base.x,base.y,base.z,base.qw,base.qx,base.qy,base.qz,hip\n");
    for i in 0..50 {
        let t = 0.01 * i as f64;
        let hip = 0.4 * (3.0 * t).sin();
        let knee = 0.2 + 0.3 * (2.0 * t).cos();
        let z = 0.9 + 0.01 * (4.0 * t).sin();
        s += &format!("{knee},{t},0.05,0.0,{z},1,0,0,0,{hip}\n");
    }
    s
}

#[test]
fn a_urdf_robot_gives_what_the_library_gives_on_a_tilted_plane() {
    let dir = scratch("urdf");
    let urdf = write(&dir, "biped.urdf", BIPED);
    let csv = write(&dir, "motion.csv", &biped_motion());
    let out = dir.join("zmp.csv");
    let plane = "0.1,0,0.02,0.1,0,1";
    let o = copzmp(&[
        "zmp",
        "--model",
        &urdf,
        "--motion",
        &csv,
        "--plane",
        plane,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, body) = rows(&out);
    // The library, called directly (the CLI must be a thin front).
    let model = Model::from_urdf_file_with(&urdf, &UrdfOptions::default()).unwrap();
    let motion = Motion::read_csv(&model, Path::new(&csv), Scheme::CentralDifference).unwrap();
    let options = ZmpOptions {
        plane: Plane::new(Point3::new(0.1, 0.0, 0.02), Vec3::new(0.1, 0.0, 1.0)).unwrap(),
        ..ZmpOptions::default()
    };
    let series = zmp_series(&model, &motion, &options).unwrap();
    assert_eq!(body.len(), series.len());
    for (row, s) in body.iter().zip(&series) {
        let z = s.zmp.unwrap();
        assert_eq!(cell(&header, row, "status"), "ok");
        // Shortest round-trip formatting: the numbers read back bit for bit.
        assert_eq!(num(&header, row, "zmp.x"), z.point.x);
        assert_eq!(num(&header, row, "zmp.z"), z.point.z);
        assert_eq!(
            num(&header, row, "dhg.y"),
            s.centroidal.angular_momentum_rate.y
        );
        // On the plane, and the motion is dynamic enough that the ZMP leaves the CoM's vertical.
        assert!(options.plane.signed_distance(&z.point).abs() < 1e-12);
    }
    let spread = series
        .iter()
        .map(|s| s.zmp.unwrap().point.x - s.centroidal.com.x)
        .fold(0.0f64, |m, d| m.max(d.abs()));
    assert!(spread > 1e-3, "{spread}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_input_exits_with_code_2_and_a_message_naming_what_is_wrong() {
    let dir = scratch("errors");
    let urdf = write(&dir, "biped.urdf", BIPED);
    let out = dir.join("zmp.csv");
    let out_s = out.to_str().unwrap().to_owned();
    let stderr = |o: &Output| String::from_utf8_lossy(&o.stderr).into_owned();
    // Unknown joint column, by name and file.
    let csv = write(
        &dir,
        "typo.csv",
        &biped_motion().replacen("knee", "kneee", 1),
    );
    let o = copzmp(&["zmp", "--model", &urdf, "--motion", &csv, "-o", &out_s]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("`kneee`") && stderr(&o).contains("typo.csv"),
        "{}",
        stderr(&o)
    );
    assert!(
        stderr(&o).contains("`knee`"),
        "the missing joint is named too: {}",
        stderr(&o)
    );
    // A bad cell: file and line.
    let text = biped_motion();
    let mut lines: Vec<&str> = text.lines().collect();
    lines[5] = "0.3,0.05,0.05,0,0.9,1,0,0,0,oops";
    let csv = write(&dir, "cell.csv", &(lines.join("\n") + "\n"));
    let o = copzmp(&["zmp", "--model", &urdf, "--motion", &csv, "-o", &out_s]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("cell.csv:6") && stderr(&o).contains("`oops`"),
        "{}",
        stderr(&o)
    );
    // A bad plane, a bad scheme, a missing file.
    let good = write(&dir, "good.csv", &biped_motion());
    for (extra, needle) in [
        (vec!["--plane", "0,0,0,0,0"], "six numbers"),
        (vec!["--plane", "0,0,0,0,0,0"], "plane normal"),
        (vec!["--differentiate", "savgol:4:2"], "odd"),
        (vec!["--min-normal-force=-1"], "min-normal-force"),
    ] {
        let mut args = vec!["zmp", "--model", &urdf, "--motion", &good, "-o", &out_s];
        args.extend(extra);
        let o = copzmp(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
    }
    let o = copzmp(&[
        "zmp",
        "--model",
        "/nonexistent/robot.urdf",
        "--motion",
        &good,
        "-o",
        &out_s,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("/nonexistent/robot.urdf"),
        "{}",
        stderr(&o)
    );
    // A bad segment file: file, line and column.
    let toml = write(&dir, "s.toml", &SEGMENTS.replace("mass = 20", "mass = -20"));
    let seg_csv = write(&dir, "seg.csv", &segment_motion());
    let o = copzmp(&[
        "zmp",
        "--segments",
        &toml,
        "--motion",
        &seg_csv,
        "-o",
        &out_s,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("s.toml:7:8"), "{}", stderr(&o));
    // Usage errors: no body model; --fixed-base with segments.
    assert_eq!(
        copzmp(&["zmp", "--motion", &good, "-o", &out_s])
            .status
            .code(),
        Some(2)
    );
    let o = copzmp(&[
        "zmp",
        "--segments",
        &toml,
        "--fixed-base",
        "--motion",
        &seg_csv,
        "-o",
        &out_s,
    ]);
    assert_eq!(o.status.code(), Some(2));
    // Nothing was written by any failing run.
    assert!(!out.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn help_shows_an_example_and_the_output_columns() {
    let o = copzmp(&["zmp", "--help"]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("copzmp zmp --model robot.urdf --motion motion.csv"),
        "{text}"
    );
    assert!(
        text.contains("copzmp zmp --segments segments.toml"),
        "{text}"
    );
    assert!(text.contains("status"), "{text}");
}

#[test]
fn a_fixed_base_robot_ignores_base_columns() {
    let dir = scratch("fixed");
    let urdf = write(&dir, "biped.urdf", BIPED);
    // The base columns say the robot flies away; with --fixed-base they are ignored.
    let csv = write(
        &dir,
        "m.csv",
        &biped_motion().replace(",0.05,0.0,", ",50.0,0.0,"),
    );
    let out = dir.join("zmp.csv");
    let o = copzmp(&[
        "zmp",
        "--model",
        &urdf,
        "--fixed-base",
        "--motion",
        &csv,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, body) = rows(&out);
    // Root frame = world: the pelvis CoM at the origin, legs below: CoM x within the leg reach.
    for row in &body {
        assert!(num(&header, row, "com.x").abs() < 0.8);
        assert!(num(&header, row, "com.z") < 0.0);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

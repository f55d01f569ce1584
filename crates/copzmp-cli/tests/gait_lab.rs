//! End-to-end tests of the gait-lab options: `copzmp c3d --events/--lowpass/--mot/--trc/--info`
//! on the c3d.org samples (../shared/data/c3d: skipped with a message when absent) and
//! `copzmp zmp --lowpass` on the bundled example.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use copzmp::io::opensim::{OpenSimAxes, StorageTable};

fn copzmp(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_copzmp"))
        .args(args)
        .output()
        .expect("the copzmp binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("copzmp-cli-gait-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn shared_c3d(rel: &str) -> Option<String> {
    let dir = std::env::var_os("COPZMP_SHARED_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"));
    let p = dir.join("c3d").join(rel);
    if p.is_file() {
        Some(p.display().to_string())
    } else {
        eprintln!(
            "skipped: {} not found (set COPZMP_SHARED_DATA in a worktree)",
            p.display()
        );
        None
    }
}

fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "copzmp failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn events_csv_lists_detected_events_beside_the_lab_ones() {
    let Some(file) = shared_c3d("sample01/Eb015pi.c3d") else {
        return;
    };
    let dir = scratch("events");
    let csv = dir.join("events.csv");
    let out = copzmp(&["c3d", &file, "--events", csv.to_str().unwrap()]);
    ok(&out);
    assert!(
        out.stdout.is_empty(),
        "no plate CSV on stdout when --events is given"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("time,plate,event,normal_force,lab_label,lab_time,dt")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 4, "{text}");
    let with_lab: Vec<&Vec<&str>> = rows.iter().filter(|r| !r[4].is_empty()).collect();
    assert_eq!(with_lab.len(), 3, "{text}");
    for r in with_lab {
        let dt: f64 = r[6].parse().unwrap();
        assert!(dt.abs() <= 0.025, "{r:?}");
        let t: f64 = r[0].parse().unwrap();
        let lab: f64 = r[5].parse().unwrap();
        assert!((t - lab - dt).abs() < 1e-9);
    }
    // Higher thresholds move strikes later and offs earlier.
    let late = dir.join("late.csv");
    ok(&copzmp(&[
        "c3d",
        &file,
        "--events",
        late.to_str().unwrap(),
        "--event-on",
        "100",
        "--event-off",
        "80",
    ]));
    let t0: f64 = rows[0][0].parse().unwrap();
    let t1: f64 = std::fs::read_to_string(&late)
        .unwrap()
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(t1 > t0, "{t1} vs {t0}");
    // --info lists them too.
    let info = copzmp(&["c3d", "--info", &file]);
    ok(&info);
    let info = String::from_utf8_lossy(&info.stdout);
    assert!(
        info.contains("3 lab events") && info.contains("RTO") && info.contains("foot_off"),
        "{info}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn mot_and_trc_files_in_both_axes() {
    let Some(file) = shared_c3d("sample10/TYPE-4a.c3d") else {
        return;
    };
    let dir = scratch("mot");
    let lab = dir.join("lab.mot");
    let yup = dir.join("yup.mot");
    let trc = dir.join("walk.trc");
    ok(&copzmp(&["c3d", &file, "--mot", lab.to_str().unwrap()]));
    ok(&copzmp(&[
        "c3d",
        &file,
        "--mot",
        yup.to_str().unwrap(),
        "--opensim-axes",
        "--trc",
        trc.to_str().unwrap(),
    ]));
    let a = StorageTable::read(&lab).unwrap();
    let b = StorageTable::read(&yup).unwrap();
    assert_eq!(a.time(), b.time());
    let ra = a.ground_reaction("2_", OpenSimAxes::Lab).unwrap();
    let rb = b.ground_reaction("2_", OpenSimAxes::YUp).unwrap();
    assert_eq!(ra, rb, "the y-up file rotated back equals the lab file");
    assert!(ra.iter().any(|r| r.force.z > 500.0), "plate 2 is stood on");
    // OpenSim's y is up: the vertical force is in the vy column.
    let vz_lab = a.column("2_ground_force_vz").unwrap();
    let vy_yup = b.column("2_ground_force_vy").unwrap();
    assert_eq!(vz_lab, vy_yup);
    let trc_text = std::fs::read_to_string(&trc).unwrap();
    assert!(trc_text.starts_with("PathFileType\t4\t(X/Y/Z)\twalk.trc\n"));
    assert_eq!(trc_text.lines().count(), 6 + 360);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn lowpass_smooths_the_plates_and_bad_cutoffs_are_clear_errors() {
    let Some(file) = shared_c3d("sample10/TYPE-2.C3D") else {
        return;
    };
    let raw = copzmp(&["c3d", &file]);
    let filt = copzmp(&["c3d", &file, "--lowpass", "10"]);
    ok(&raw);
    ok(&filt);
    let fz = |o: &Output| -> Vec<f64> {
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .skip(1)
            .map(|l| l.split(',').nth(3).unwrap().parse().unwrap())
            .collect()
    };
    let (r, f) = (fz(&raw), fz(&filt));
    let roughness = |v: &[f64]| {
        v.windows(3)
            .map(|w| (w[0] - 2.0 * w[1] + w[2]).abs())
            .sum::<f64>()
    };
    assert!(
        roughness(&f) < 0.2 * roughness(&r),
        "{} vs {}",
        roughness(&f),
        roughness(&r)
    );
    let bad = copzmp(&["c3d", &file, "--lowpass", "700"]);
    assert_eq!(bad.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&bad.stderr);
    assert!(
        msg.contains("--lowpass 700") && msg.contains("Nyquist"),
        "{msg}"
    );
}

#[test]
fn zmp_lowpass_filters_the_motion_and_needs_a_uniform_time_base() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("examples/biped/biped.urdf");
    let motion = root.join("examples/flat/motion.csv");
    let dir = scratch("zmp");
    let plain = dir.join("plain.csv");
    let filtered = dir.join("filtered.csv");
    let args = |out: &Path| {
        vec![
            "zmp".to_string(),
            "--model".into(),
            urdf.display().to_string(),
            "--motion".into(),
            motion.display().to_string(),
            "-o".into(),
            out.display().to_string(),
        ]
    };
    let run = |a: Vec<String>| copzmp(&a.iter().map(String::as_str).collect::<Vec<_>>());
    ok(&run(args(&plain)));
    let mut a = args(&filtered);
    a.extend(["--lowpass".into(), "6".into()]);
    ok(&run(a));
    let col = |p: &Path| -> Vec<f64> {
        let t = std::fs::read_to_string(p).unwrap();
        let mut lines = t.lines();
        let i = lines
            .next()
            .unwrap()
            .split(',')
            .position(|c| c == "zmp.x")
            .unwrap();
        lines
            .map(|l| l.split(',').nth(i).unwrap().parse().unwrap())
            .collect()
    };
    let (p, f) = (col(&plain), col(&filtered));
    let max = p
        .iter()
        .zip(&f)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    // The simulated motion is smooth: 6 Hz changes the ZMP by centimetres at most, but changes it.
    assert!(max > 1e-5 && max < 0.05, "{max}");
    // A non-uniform time base is refused, naming it.
    let text = std::fs::read_to_string(&motion).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let cells: Vec<String> = lines[10].split(',').map(String::from).collect();
    let t: f64 = cells[0].parse().unwrap();
    lines[10] = std::iter::once(format!("{}", t + 0.002))
        .chain(cells[1..].iter().cloned())
        .collect::<Vec<_>>()
        .join(",");
    let odd = dir.join("odd.csv");
    std::fs::write(&odd, lines.join("\n") + "\n").unwrap();
    let mut a = args(&filtered);
    a[4] = odd.display().to_string();
    a.extend(["--lowpass".into(), "6".into()]);
    let out = run(a);
    assert_eq!(out.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(msg.contains("uniform") && msg.contains("odd.csv"), "{msg}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn analyze_lists_the_contact_events_in_summary_and_report() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = scratch("analyze");
    let out = copzmp(&[
        "analyze",
        root.join("examples/flat.toml").to_str().unwrap(),
        "-o",
        dir.to_str().unwrap(),
    ]);
    ok(&out);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let events = summary["events"].as_array().expect("an events list");
    // The biped lifts its right foot and puts it down (it bounces once at touch-down); the left
    // foot stays loaded: no left event.
    let right: Vec<(&str, f64)> = events
        .iter()
        .filter(|e| e["contact"] == "right")
        .map(|e| (e["event"].as_str().unwrap(), e["time"].as_f64().unwrap()))
        .collect();
    assert!(events.iter().all(|e| e["contact"] == "right"), "{events:?}");
    assert_eq!(right.first().map(|e| e.0), Some("foot_off"));
    assert_eq!(right.get(1).map(|e| e.0), Some("foot_strike"));
    // Between the lift-off and the touch-down the timeseries marks the right foot unloaded.
    let (off, strike) = (right[0].1, right[1].1);
    assert!(off > 2.5 && strike > off + 1.0 && strike < 5.0, "{right:?}");
    let report = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(report.contains("<h2>Gait events</h2>") && report.contains("foot strike"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A trial whose right contact is an OpenSim ground-reaction file (`kind = "opensim_grf"`, y-up)
/// made from the flat example's contact truth gives the same CoP as the same truth read as a
/// world wrench.
#[test]
fn opensim_grf_contacts_equal_the_world_wrenches_they_came_from() {
    use copzmp::io::opensim::{ExternalLoads, GroundReaction};
    use copzmp::io::table::Table;
    use copzmp::spatial::{Point3, Vec3};
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap();
    let dir = scratch("opensim-grf");
    let truth = Table::read_csv(&root.join("examples/flat/contacts_truth.csv")).unwrap();
    let time = truth.column("time").unwrap().to_vec();
    let mut samples = Vec::new();
    for k in 0..time.len() {
        for c in ["left", "right"] {
            let v = |s: &str| truth.column(&format!("{c}.{s}")).unwrap()[k];
            let f = Vec3::new(v("fx"), v("fy"), v("fz"));
            let (mx, my, mz) = (v("mx"), v("my"), v("mz"));
            // CoP on z = 0 and free moment from the moment about the origin.
            let r = if f.z > 5.0 {
                let (px, py) = (-my / f.z, mx / f.z);
                GroundReaction {
                    force: f,
                    point: Point3::new(px, py, 0.0),
                    torque: Vec3::new(0.0, 0.0, mz - px * f.y + py * f.x),
                }
            } else {
                GroundReaction {
                    force: Vec3::zeros(),
                    point: Point3::origin(),
                    torque: Vec3::zeros(),
                }
            };
            samples.push(GroundReaction {
                force: OpenSimAxes::YUp.from_lab(r.force),
                point: Point3::from(OpenSimAxes::YUp.from_lab(r.point.coords)),
                torque: OpenSimAxes::YUp.from_lab(r.torque),
            });
        }
    }
    let loads = ExternalLoads {
        time,
        prefixes: vec!["1_".into(), "2_".into()],
        samples,
        axes: OpenSimAxes::YUp,
    };
    let mot = dir.join("grf.mot");
    let mut text = Vec::new();
    loads.write_mot("grf", &mut text).unwrap();
    std::fs::write(&mot, text).unwrap();
    let flat = std::fs::read_to_string(root.join("examples/flat.toml")).unwrap();
    let head: String = flat
        .split("[[contact]]")
        .next()
        .unwrap()
        .replace(
            "urdf = \"biped/biped.urdf\"",
            &format!(
                "urdf = \"{}\"",
                root.join("examples/biped/biped.urdf").display()
            ),
        )
        .replace(
            "file = \"flat/motion.csv\"",
            &format!(
                "file = \"{}\"",
                root.join("examples/flat/motion.csv").display()
            ),
        );
    let contact = |name: &str, sensor: String| {
        format!(
            "[[contact]]\nname = \"{name}\"\nsurface = \"floor\"\n\n[contact.sensor]\n{sensor}\n"
        )
    };
    let truth_path = root.join("examples/flat/contacts_truth.csv");
    let a = format!(
        "{head}{}{}",
        contact(
            "left",
            format!(
                "kind = \"world_wrench\"\nfile = \"{}\"",
                truth_path.display()
            )
        ),
        contact(
            "right",
            format!(
                "kind = \"world_wrench\"\nfile = \"{}\"",
                truth_path.display()
            )
        )
    );
    let b = format!(
        "{head}{}{}",
        // The CSV contact gives the time base (a URDF motion does not, in this build).
        contact(
            "left",
            format!(
                "kind = \"world_wrench\"\nfile = \"{}\"",
                truth_path.display()
            )
        ),
        contact(
            "right",
            format!(
                "kind = \"opensim_grf\"\nfile = \"{}\"\ncolumns = \"2_\"\nframe = \"opensim\"",
                mot.display()
            )
        )
    );
    std::fs::write(dir.join("a.toml"), a).unwrap();
    std::fs::write(dir.join("b.toml"), b).unwrap();
    for t in ["a", "b"] {
        let out = copzmp(&[
            "analyze",
            dir.join(format!("{t}.toml")).to_str().unwrap(),
            "-o",
            dir.join(t).to_str().unwrap(),
            "--no-plots",
        ]);
        ok(&out);
    }
    let col = |t: &str, name: &str| -> Vec<String> {
        let text = std::fs::read_to_string(dir.join(t).join("timeseries.csv")).unwrap();
        let mut lines = text.lines();
        let i = lines
            .next()
            .unwrap()
            .split(',')
            .position(|c| c == name)
            .unwrap();
        lines
            .map(|l| l.split(',').nth(i).unwrap().to_string())
            .collect()
    };
    for name in ["cop.x", "cop.y", "phase"] {
        let (x, y) = (col("a", name), col("b", name));
        assert_eq!(x.len(), y.len());
        for (k, (p, q)) in x.iter().zip(&y).enumerate() {
            match (p.parse::<f64>(), q.parse::<f64>()) {
                (Ok(p), Ok(q)) => assert!((p - q).abs() < 1e-9, "{name} row {k}: {p} vs {q}"),
                _ => assert_eq!(p, q, "{name} row {k}"),
            }
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

//! Trial keys `[contact.sensor] lowpass_hz` and `[motion]` / `[body] lowpass_hz` in `analyze`
//! (issue #17): a trial with `lowpass_hz` gives the same wrenches as the unfiltered trial run on
//! files filtered first with the library's filter (`Table::lowpass_columns`,
//! `C3d::lowpass_plate_channels`, `ZeroLagLowPass`), for every source kind; a noisy sensor's CoP
//! is smoothed; bad cut-offs, non-uniform time bases and a column read with two cut-offs are
//! errors naming the key; a ROS 2 bag motion is refused and a bag F/T topic is filtered after
//! its resampling.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use copzmp::algorithms::lowpass::{ZeroLagLowPass, DEFAULT_ORDER};
use copzmp::analysis::{Recording, Status};
use copzmp::io::c3d::{C3d, PlateOptions};
use copzmp::io::lowpass::{is_quaternion_column, uniform_rate};
use copzmp::io::table::Table;
use copzmp::io::trial::Trial;
use copzmp::spatial::{Point3, Wrench};

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "copzmp-lowpass-trial-{name}-{}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes `table` as CSV with shortest round-trip digits (the numbers read back are the same).
fn write_table(path: &Path, table: &Table) {
    let mut s = table.names().join(",");
    s.push('\n');
    for r in 0..table.rows() {
        for c in 0..table.names().len() {
            if c > 0 {
                s.push(',');
            }
            let _ = write!(s, "{}", table.column_at(c).unwrap()[r]);
        }
        s.push('\n');
    }
    std::fs::write(path, s).unwrap();
}

fn write_trial(dir: &Path, name: &str, text: &str) -> Trial {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    Trial::read(&path).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Per sample: every contact wrench and the gravito-inertial wrench.
type Samples = Vec<(Vec<Result<Wrench, Status>>, Result<Wrench, Status>)>;

fn samples(trial: &Trial) -> Samples {
    let rec = Recording::load(trial).unwrap_or_else(|e| panic!("{e}"));
    let mut ws = rec.workspace();
    (0..rec.samples())
        .map(|s| {
            rec.load_sample(s, &mut ws);
            (ws.wrenches.clone(), ws.gravito_inertial)
        })
        .collect()
}

/// Force and moment about the origin, the six numbers of a wrench.
fn six(w: &Wrench) -> [f64; 6] {
    let m = w.moment_at(&Point3::origin());
    [w.force.x, w.force.y, w.force.z, m.x, m.y, m.z]
}

/// Equal to 1e-9, relative above 1 (forces of hundreds of newtons).
fn same_wrench(a: &Result<Wrench, Status>, b: &Result<Wrench, Status>, what: &str) {
    match (a, b) {
        (Ok(a), Ok(b)) => {
            for (x, y) in six(a).iter().zip(six(b)) {
                assert!(
                    (x - y).abs() <= 1e-9 * x.abs().max(1.0),
                    "{what}: {:?} != {:?}",
                    six(a),
                    six(b)
                );
            }
        }
        (a, b) => assert_eq!(a.as_ref().err(), b.as_ref().err(), "{what}"),
    }
}

fn same_samples(a: &Samples, b: &Samples) {
    assert_eq!(a.len(), b.len());
    for (s, (x, y)) in a.iter().zip(b).enumerate() {
        for (c, (wa, wb)) in x.0.iter().zip(&y.0).enumerate() {
            same_wrench(wa, wb, &format!("sample {s}, contact {c}"));
        }
        same_wrench(&x.1, &y.1, &format!("sample {s}, gravito-inertial"));
    }
}

/// Largest difference of a wrench component between two runs (to show filtering did something).
fn largest_change(a: &Samples, b: &Samples) -> f64 {
    let mut d: f64 = 0.0;
    for (x, y) in a.iter().zip(b) {
        for (wa, wb) in x.0.iter().zip(&y.0).chain([(&x.1, &y.1)]) {
            if let (Ok(wa), Ok(wb)) = (wa, wb) {
                for (p, q) in six(wa).iter().zip(six(wb)) {
                    d = d.max((p - q).abs());
                }
            }
        }
    }
    d
}

/// The bundled flat trial (URDF body, two F/T sensors in one file): the left sensor at 20 Hz,
/// the right at 15 Hz (different columns of one file may have different cut-offs), the motion
/// at 8 Hz; against the same trial on `ft.csv` and `motion.csv` filtered first.
#[test]
fn ft_sensors_and_urdf_motion_equal_the_trial_on_prefiltered_files() {
    let dir = scratch("flat");
    let ex = examples();
    let trial_text = std::fs::read_to_string(ex.join("flat.toml"))
        .unwrap()
        .replace("\"biped/", &format!("\"{}/biped/", ex.display()));
    let flat = ex.join("flat");
    let filtered = trial_text
        .replace(
            "file = \"flat/motion.csv\"",
            &format!("file = \"{}/motion.csv\"\nlowpass_hz = 8.0", flat.display()),
        )
        .replacen("kind = \"ft\"", "kind = \"ft\"\nlowpass_hz = 20.0", 1)
        .replace(
            "file = \"flat/ft.csv\"",
            &format!("file = \"{}/ft.csv\"", flat.display()),
        );
    // The right sensor's cut-off: the second `kind = "ft"`.
    let k = filtered.rfind("kind = \"ft\"").unwrap();
    let filtered = format!(
        "{}kind = \"ft\"\nlowpass_hz = 15.0{}",
        &filtered[..k],
        &filtered[k + "kind = \"ft\"".len()..]
    );
    let with_keys = write_trial(&dir, "filtered.toml", &filtered);
    assert_eq!(with_keys.contacts[0].lowpass_hz, Some(20.0));
    assert_eq!(with_keys.contacts[1].lowpass_hz, Some(15.0));
    assert_eq!(with_keys.motion_lowpass_hz, Some(8.0));

    let mut ft = Table::read_csv(&flat.join("ft.csv")).unwrap();
    ft.lowpass_columns("time", DEFAULT_ORDER, 20.0, |n| !n.starts_with("left."))
        .unwrap();
    ft.lowpass_columns("time", DEFAULT_ORDER, 15.0, |n| !n.starts_with("right."))
        .unwrap();
    write_table(&dir.join("ft.csv"), &ft);
    let mut motion = Table::read_csv(&flat.join("motion.csv")).unwrap();
    motion
        .lowpass_columns("time", DEFAULT_ORDER, 8.0, is_quaternion_column)
        .unwrap();
    write_table(&dir.join("motion.csv"), &motion);
    let prefiltered = trial_text
        .replace("file = \"flat/motion.csv\"", "file = \"motion.csv\"")
        .replace("file = \"flat/ft.csv\"", "file = \"ft.csv\"");
    let a = samples(&with_keys);
    let b = samples(&write_trial(&dir, "prefiltered.toml", &prefiltered));
    same_samples(&a, &b);
    // Not vacuous: the unfiltered trial differs.
    let raw = samples(&Trial::read(&ex.join("flat.toml")).unwrap());
    let change = largest_change(&a, &raw);
    assert!(change > 1e-3, "filtering changed nothing ({change})");
}

/// 500 Hz, 2 s: a CoP moving slowly along x under 600 N, with deterministic white noise on
/// every channel of a world wrench (`time,foot.fx … foot.mz`). Returns the CSV and the true CoP x.
fn noisy_wrench_csv(rows: usize, jitter: bool) -> (String, Vec<f64>) {
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut noise = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut csv = String::from("time,foot.fx,foot.fy,foot.fz,foot.mx,foot.my,foot.mz\n");
    let mut truth = Vec::with_capacity(rows);
    for k in 0..rows {
        let mut t = k as f64 / 500.0;
        if jitter && k == rows / 2 {
            t += 0.5 / 500.0; // one step of 3 ms and one of 1 ms in a 2 ms time base
        }
        let x = 0.05 * (2.0 * std::f64::consts::PI * 0.5 * t).sin();
        let fz = 600.0 + 40.0 * noise();
        // The CoP (x, 0, 0) of a vertical force: M_O = p × F, so my = −x fz; ±4 cm of noise.
        let my = -x * fz + 24.0 * noise();
        let _ = writeln!(
            csv,
            "{t},{},{},{fz},{},{my},{}",
            5.0 * noise(),
            5.0 * noise(),
            24.0 * noise(),
            noise()
        );
        truth.push(x);
    }
    (csv, truth)
}

fn wrench_trial(file: &str, sensor_keys: &str) -> String {
    format!(
        "[[contact]]\nname = \"foot\"\nsurface = \"floor\"\n[contact.sensor]\nkind = \"world_wrench\"\nfile = \"{file}\"\n{sensor_keys}"
    )
}

/// A noisy wrench's CoP is smoothed: with `lowpass_hz = 5` its RMS error to the true CoP drops
/// by more than 5× (white noise up to 250 Hz, kept below 5 Hz: about √(5/250) of it remains);
/// and it equals the unfiltered trial on the file filtered first.
#[test]
fn a_noisy_sensor_cop_is_smoothed() {
    let dir = scratch("noisy");
    let (csv, truth) = noisy_wrench_csv(1000, false);
    std::fs::write(dir.join("w.csv"), &csv).unwrap();
    let cop_rms = |s: &Samples| {
        let e: f64 = s
            .iter()
            .zip(&truth)
            .skip(50)
            .take(900) // the edges: the padding's reflection is not the signal
            .map(|((w, _), x)| {
                let w = w[0].as_ref().unwrap();
                let m = w.moment_at(&Point3::origin());
                let cop_x = -m.y / w.force.z;
                (cop_x - x).powi(2)
            })
            .sum();
        (e / 900.0).sqrt()
    };
    let raw = samples(&write_trial(&dir, "raw.toml", &wrench_trial("w.csv", "")));
    let smooth = samples(&write_trial(
        &dir,
        "smooth.toml",
        &wrench_trial("w.csv", "lowpass_hz = 5.0"),
    ));
    let (before, after) = (cop_rms(&raw), cop_rms(&smooth));
    eprintln!("CoP RMS error to the true CoP: {before:.5} m unfiltered, {after:.5} m at 5 Hz");
    assert!(before > 0.01, "the noise is there: {before} m");
    assert!(after < before / 5.0, "CoP RMS error {before} m → {after} m");
    let mut t = Table::read_csv(&dir.join("w.csv")).unwrap();
    t.lowpass_columns("time", DEFAULT_ORDER, 5.0, |_| false)
        .unwrap();
    write_table(&dir.join("w_filtered.csv"), &t);
    let pre = samples(&write_trial(
        &dir,
        "pre.toml",
        &wrench_trial("w_filtered.csv", ""),
    ));
    same_samples(&smooth, &pre);
}

fn load_error(trial: &Trial) -> String {
    Recording::load(trial)
        .map(|_| ())
        .expect_err("should not load")
        .to_string()
}

fn assert_mentions(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "`{p}` not in: {msg}");
    }
}

/// Cut-offs at or above the Nyquist frequency, a non-uniform step and a file too short for the
/// edge padding are errors naming the trial key and the data file.
#[test]
fn bad_cutoffs_and_time_bases_are_errors_naming_the_key() {
    let dir = scratch("bad");
    let (csv, _) = noisy_wrench_csv(1000, false);
    std::fs::write(dir.join("w.csv"), &csv).unwrap();
    for hz in ["250.0", "400.0"] {
        let t = write_trial(
            &dir,
            "nyquist.toml",
            &wrench_trial("w.csv", &format!("lowpass_hz = {hz}")),
        );
        assert_mentions(
            &load_error(&t),
            &[
                "contact[0].sensor.lowpass_hz",
                "Nyquist",
                "w.csv",
                &format!("{} Hz", hz.trim_end_matches(".0")),
            ],
        );
    }
    let (jittery, _) = noisy_wrench_csv(1000, true);
    std::fs::write(dir.join("jitter.csv"), jittery).unwrap();
    let t = write_trial(
        &dir,
        "jitter.toml",
        &wrench_trial("jitter.csv", "lowpass_hz = 6.0"),
    );
    assert_mentions(
        &load_error(&t),
        &["contact[0].sensor.lowpass_hz", "jitter.csv", "uniform"],
    );
    // Without `lowpass_hz` the jittery file is fine.
    let t = write_trial(&dir, "jitter_ok.toml", &wrench_trial("jitter.csv", ""));
    assert!(Recording::load(&t).is_ok());
    let short: String = csv.lines().take(6).map(|l| format!("{l}\n")).collect();
    std::fs::write(dir.join("short.csv"), short).unwrap();
    let t = write_trial(
        &dir,
        "short.toml",
        &wrench_trial("short.csv", "lowpass_hz = 6.0"),
    );
    assert_mentions(
        &load_error(&t),
        &["contact[0].sensor.lowpass_hz", "short.csv", "too short"],
    );
    // The body's key: a CoM file at 500 Hz, cut-off 300 Hz.
    std::fs::write(dir.join("com.csv"), com_csv(1000)).unwrap();
    let t = write_trial(
        &dir,
        "com.toml",
        &format!(
            "[body]\nfile = \"com.csv\"\nmass = 60\nlowpass_hz = 300\n{}",
            wrench_trial("w.csv", "")
        ),
    );
    assert_mentions(&load_error(&t), &["body.lowpass_hz", "com.csv", "Nyquist"]);
}

/// A column read by two contacts with different cut-offs (or one with and one without) is an
/// error naming both keys; with the same cut-off it is filtered once (equal to one contact).
#[test]
fn a_column_shared_with_two_cutoffs_is_an_error_naming_both() {
    let dir = scratch("shared");
    let (csv, _) = noisy_wrench_csv(1000, false);
    std::fs::write(dir.join("w.csv"), &csv).unwrap();
    let two = |a: &str, b: &str| {
        format!(
            "{}\n[[contact]]\nname = \"other\"\nsurface = \"floor\"\n[contact.sensor]\nkind = \"world_wrench\"\nfile = \"w.csv\"\ncolumns = \"foot\"\n{b}",
            wrench_trial("w.csv", a)
        )
    };
    for (a, b, first, second) in [
        ("lowpass_hz = 10.0", "lowpass_hz = 6.0", "10 Hz", "6 Hz"),
        ("lowpass_hz = 10.0", "", "10 Hz", "none"),
        ("", "lowpass_hz = 6.0", "none", "6 Hz"),
    ] {
        let t = write_trial(&dir, "conflict.toml", &two(a, b));
        assert_mentions(
            &load_error(&t),
            &[
                "contact[0].sensor.lowpass_hz",
                "contact[1].sensor.lowpass_hz",
                "foot.fx",
                "w.csv",
                first,
                second,
            ],
        );
    }
    let both = samples(&write_trial(
        &dir,
        "same.toml",
        &two("lowpass_hz = 10.0", "lowpass_hz = 10.0"),
    ));
    let one = samples(&write_trial(
        &dir,
        "one.toml",
        &wrench_trial("w.csv", "lowpass_hz = 10.0"),
    ));
    for (s, (b, o)) in both.iter().zip(&one).enumerate() {
        same_wrench(&b.0[0], &o.0[0], &format!("sample {s}"));
        same_wrench(&b.0[1], &o.0[0], &format!("sample {s}"));
    }
}

/// `time, com.x y z, com.ax ay az, hdot.x y z` at 500 Hz with noise on the accelerations.
fn com_csv(rows: usize) -> String {
    let mut s = String::from("time,com.x,com.y,com.z,com.ax,com.ay,com.az,hdot.x,hdot.y,hdot.z\n");
    for k in 0..rows {
        let t = k as f64 / 500.0;
        let wobble = if k % 2 == 0 { 0.3 } else { -0.3 };
        let _ = writeln!(
            s,
            "{t},{},0,0.9,{},{wobble},0,{},0,0",
            0.02 * t,
            wobble,
            0.5 * wobble
        );
    }
    s
}

/// `[body] lowpass_hz` filters every CoM column read, `[motion] lowpass_hz` of a segment motion
/// its positions but not its quaternions (a rotating segment: the quaternions stay unit), both
/// equal to the unfiltered trials on prefiltered files.
#[test]
fn com_body_and_segment_motion_equal_the_trials_on_prefiltered_files() {
    let dir = scratch("body");
    let (csv, _) = noisy_wrench_csv(1000, false);
    std::fs::write(dir.join("w.csv"), &csv).unwrap();
    std::fs::write(dir.join("com.csv"), com_csv(1000)).unwrap();
    let com_trial = |file: &str, key: &str| {
        format!(
            "[body]\nfile = \"{file}\"\nmass = 60\n{key}\n{}",
            wrench_trial("w.csv", "")
        )
    };
    let a = samples(&write_trial(
        &dir,
        "com.toml",
        &com_trial("com.csv", "lowpass_hz = 12.0"),
    ));
    let mut t = Table::read_csv(&dir.join("com.csv")).unwrap();
    t.lowpass_columns("time", DEFAULT_ORDER, 12.0, |_| false)
        .unwrap();
    write_table(&dir.join("com_f.csv"), &t);
    let b = samples(&write_trial(
        &dir,
        "com_f.toml",
        &com_trial("com_f.csv", ""),
    ));
    same_samples(&a, &b);
    let raw = samples(&write_trial(
        &dir,
        "com_raw.toml",
        &com_trial("com.csv", ""),
    ));
    assert!(largest_change(&a, &raw) > 1.0);

    std::fs::write(
        dir.join("body.toml"),
        "[[segment]]\nname = \"trunk\"\nmass = 40\ninertia = [2, 2, 1, 0, 0, 0]\n\
         [[segment]]\nname = \"leg\"\nmass = 20\ninertia = [1, 1, 0.2, 0, 0, 0]\n",
    )
    .unwrap();
    let mut m = String::from("time");
    for s in ["trunk", "leg"] {
        for c in ["x", "y", "z", "qw", "qx", "qy", "qz"] {
            let _ = write!(m, ",{s}.{c}");
        }
    }
    m.push('\n');
    for k in 0..1000 {
        let t = k as f64 / 500.0;
        let jitter = if k % 2 == 0 { 1e-3 } else { -1e-3 };
        let (h, l) = (0.4 * t, 1.3 * t); // yaw angles, rad
        let _ = writeln!(
            m,
            "{t},{},0,1.0,{},0,0,{},{},0.05,0.5,0,{},0,{}",
            0.01 * t + jitter,
            (h / 2.0).cos(),
            (h / 2.0).sin(),
            0.1 * (3.0 * t).sin() + jitter,
            (l / 2.0).cos(),
            (l / 2.0).sin()
        );
    }
    std::fs::write(dir.join("seg.csv"), &m).unwrap();
    let seg_trial = |file: &str, key: &str| {
        format!(
            "[model]\nsegments = \"body.toml\"\n[motion]\nfile = \"{file}\"\n{key}\n{}",
            wrench_trial("w.csv", "")
        )
    };
    let a = samples(&write_trial(
        &dir,
        "seg.toml",
        &seg_trial("seg.csv", "lowpass_hz = 10.0"),
    ));
    let mut t = Table::read_csv(&dir.join("seg.csv")).unwrap();
    t.lowpass_columns("time", DEFAULT_ORDER, 10.0, is_quaternion_column)
        .unwrap();
    write_table(&dir.join("seg_f.csv"), &t);
    let b = samples(&write_trial(
        &dir,
        "seg_f.toml",
        &seg_trial("seg_f.csv", ""),
    ));
    same_samples(&a, &b);
    let raw = samples(&write_trial(
        &dir,
        "seg_raw.toml",
        &seg_trial("seg.csv", ""),
    ));
    assert!(largest_change(&a, &raw) > 1.0);
    let t = write_trial(
        &dir,
        "seg_bad.toml",
        &seg_trial("seg.csv", "lowpass_hz = 260.0"),
    );
    assert_mentions(
        &load_error(&t),
        &["motion.lowpass_hz", "seg.csv", "Nyquist"],
    );
}

/// `opensim_grf`: the force and its moment about the origin (`p × F + T`) are filtered, as a
/// plate's channels would be; checked against filtering those six series of the file here.
#[test]
fn opensim_grf_filters_force_and_moment() {
    let dir = scratch("opensim");
    let rows = 600;
    let mut mot = format!("grf\nversion=1\nnRows={rows}\nnColumns=10\ninDegrees=no\nendheader\ntime\tground_force_vx\tground_force_vy\tground_force_vz\tground_force_px\tground_force_py\tground_force_pz\tground_torque_x\tground_torque_y\tground_torque_z\n");
    let mut lab = Vec::with_capacity(rows); // (F, p, T) in lab axes (frame = "lab")
    for k in 0..rows {
        let t = k as f64 / 300.0;
        let alt = if k % 2 == 0 { 1.0 } else { -1.0 };
        let f = [3.0 * alt, 1.0, 650.0 + 30.0 * alt];
        let p = [0.1 + 0.2 * t + 0.01 * alt, 0.05, 0.0];
        let tq = [0.0, 0.0, 0.4 * alt];
        let _ = writeln!(
            mot,
            "{t}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}",
            f[0], f[1], f[2], p[0], p[1], p[2], tq[0], tq[1], tq[2]
        );
        lab.push((f, p, tq));
    }
    std::fs::write(dir.join("grf.mot"), mot).unwrap();
    // The time base: a body at rest on the file's times (the `.mot` rows are resampled at them).
    let mut com = String::from("time,com.x,com.y,com.z,com.ax,com.ay,com.az\n");
    for k in 0..rows {
        let _ = writeln!(com, "{},0.2,0.05,0.9,0,0,0", k as f64 / 300.0);
    }
    std::fs::write(dir.join("com.csv"), com).unwrap();
    let trial = |key: &str| {
        format!("[body]\nfile = \"com.csv\"\nmass = 66.3\n[[contact]]\nname = \"foot\"\nsurface = \"floor\"\n[contact.sensor]\nkind = \"opensim_grf\"\nfile = \"grf.mot\"\nframe = \"lab\"\n{key}")
    };
    let a = samples(&write_trial(&dir, "f.toml", &trial("lowpass_hz = 20.0")));
    let times: Vec<f64> = (0..rows).map(|k| k as f64 / 300.0).collect();
    let filter = ZeroLagLowPass::new(DEFAULT_ORDER, 20.0, uniform_rate(&times).unwrap()).unwrap();
    let mut channels: Vec<Vec<f64>> = (0..6)
        .map(|c| {
            lab.iter()
                .map(|(f, p, tq)| {
                    // M_O = p × F + T
                    let m = [
                        p[1] * f[2] - p[2] * f[1] + tq[0],
                        p[2] * f[0] - p[0] * f[2] + tq[1],
                        p[0] * f[1] - p[1] * f[0] + tq[2],
                    ];
                    if c < 3 {
                        f[c]
                    } else {
                        m[c - 3]
                    }
                })
                .collect()
        })
        .collect();
    for c in &mut channels {
        filter.filter_in_place(c).unwrap();
    }
    for (k, (w, _)) in a.iter().enumerate() {
        let got = six(w[0].as_ref().unwrap());
        for c in 0..6 {
            let want = channels[c][k];
            assert!(
                (got[c] - want).abs() <= 1e-9 * want.abs().max(1.0),
                "row {k}, component {c}: {} != {want}",
                got[c]
            );
        }
    }
    let raw = samples(&write_trial(&dir, "raw.toml", &trial("")));
    assert!(largest_change(&a, &raw) > 10.0);
    let t = write_trial(&dir, "bad.toml", &trial("lowpass_hz = 150.0"));
    assert_mentions(
        &load_error(&t),
        &["contact[0].sensor.lowpass_hz", "grf.mot", "Nyquist"],
    );
}

fn shared_c3d() -> Option<PathBuf> {
    let dir = std::env::var_os("COPZMP_SHARED_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"));
    let file = dir.join("c3d/sample01/Eb015pi.c3d");
    if file.is_file() {
        Some(file)
    } else {
        eprintln!(
            "skipped: {} not found (set COPZMP_SHARED_DATA)",
            file.display()
        );
        None
    }
}

/// `force_plate`: with `lowpass_hz` the plate's analog channels are filtered before the series
/// is computed: the wrenches at the motion times equal `C3d::lowpass_plate_channels` then
/// `force_plate_series`, taken at the nearest plate sample; two contacts on two plates of one
/// file with different cut-offs each get theirs.
#[test]
fn force_plate_channels_are_filtered_before_the_series() {
    let Some(c3d) = shared_c3d() else { return };
    let dir = scratch("plate");
    let file = C3d::read(&c3d).unwrap();
    let series = |hz: Option<f64>| {
        let mut f = file.clone();
        if let Some(hz) = hz {
            f.lowpass_plate_channels(DEFAULT_ORDER, hz).unwrap();
        }
        f.force_plate_series(&PlateOptions::default()).unwrap()
    };
    let raw = series(None);
    let plates = raw.plates.len();
    assert!(plates >= 1);
    // A segment body at rest sampled every 10th plate sample.
    std::fs::write(
        dir.join("body.toml"),
        "[[segment]]\nname = \"body\"\nmass = 60\ninertia = [5, 5, 1, 0, 0, 0]\n",
    )
    .unwrap();
    let step = 10;
    let mut m = String::from("time,body.x,body.y,body.z,body.qw,body.qx,body.qy,body.qz\n");
    let n = raw.len() / step;
    for i in 0..n {
        let _ = writeln!(
            m,
            "{},0,0,1,1,0,0,0",
            raw.start_time + (i * step) as f64 / raw.rate
        );
    }
    std::fs::write(dir.join("motion.csv"), m).unwrap();
    let mut text =
        String::from("[model]\nsegments = \"body.toml\"\n[motion]\nfile = \"motion.csv\"\n");
    let cutoffs = [20.0, 8.0];
    for (p, hz) in cutoffs.iter().enumerate().take(plates.min(2)) {
        let _ = write!(
            text,
            "[[contact]]\nname = \"plate{p}\"\n[contact.sensor]\nkind = \"force_plate\"\nfile = \"{}\"\nplate = {}\nlowpass_hz = {}\n",
            c3d.display(),
            p + 1,
            hz
        );
    }
    let got = samples(&write_trial(&dir, "plate.toml", &text));
    assert_eq!(got.len(), n);
    let mut changed = 0.0_f64;
    for (p, hz) in cutoffs.iter().enumerate().take(plates.min(2)) {
        let want = series(Some(*hz));
        for (i, (w, _)) in got.iter().enumerate() {
            let expect = want
                .sample(i * step, p)
                .map(|s| s.wrench)
                .filter(Wrench::is_finite)
                .ok_or(Status::MissingData);
            same_wrench(&w[p], &expect, &format!("plate {}, sample {i}", p + 1));
            if let (Ok(a), Some(b)) = (&w[p], raw.sample(i * step, p)) {
                for (x, y) in six(a).iter().zip(six(&b.wrench)) {
                    changed = changed.max((x - y).abs());
                }
            }
        }
    }
    assert!(changed > 1e-3, "filtering changed nothing ({changed})");
    let bad = text.replace("lowpass_hz = 20", "lowpass_hz = 5000");
    let t = write_trial(&dir, "bad.toml", &bad);
    assert_mentions(
        &load_error(&t),
        &["contact[0].sensor.lowpass_hz", "Eb015pi.c3d", "Nyquist"],
    );
}

/// A ROS 2 bag: `[motion] lowpass_hz` is refused (naming the key); an F/T topic's
/// `lowpass_hz` filters its table after the resampling onto the bag timeline.
#[test]
fn bag_motion_is_refused_and_bag_ft_topics_are_filtered_after_resampling() {
    let dir = scratch("bag");
    let ex = examples();
    let text = std::fs::read_to_string(ex.join("flat_mcap.toml"))
        .unwrap()
        .replace("\"biped/", &format!("\"{}/biped/", ex.display()))
        .replace("\"flat/", &format!("\"{}/flat/", ex.display()));
    let refused = text.replace(
        "base_pose = \"/odom\"",
        "base_pose = \"/odom\"\nlowpass_hz = 6.0",
    );
    let t = write_trial(&dir, "motion.toml", &refused);
    assert_mentions(&load_error(&t), &["motion.lowpass_hz", "ROS 2 bag"]);

    let k = text.find("kind = \"ft\"").unwrap();
    let filtered = format!(
        "{}kind = \"ft\"\nlowpass_hz = 30.0{}",
        &text[..k],
        &text[k + "kind = \"ft\"".len()..]
    );
    let raw = Recording::load(&write_trial(&dir, "raw.toml", &text)).unwrap();
    let rec = Recording::load(&write_trial(&dir, "ft.toml", &filtered)).unwrap();
    let mut compared = 0;
    for (a, b) in raw.tables.iter().zip(&rec.tables) {
        assert_eq!(a.names(), b.names());
        let rate = uniform_rate(a.column("time").unwrap()).unwrap();
        let filter = ZeroLagLowPass::new(DEFAULT_ORDER, 30.0, rate).unwrap();
        for (c, name) in a.names().iter().enumerate() {
            let (x, y) = (a.column_at(c).unwrap(), b.column_at(c).unwrap());
            if name.starts_with("left.") {
                let mut want = x.to_vec();
                filter.filter_in_place(&mut want).unwrap();
                for (r, (p, q)) in want.iter().zip(y).enumerate() {
                    assert!((p - q).abs() <= 1e-9 * p.abs().max(1.0), "{name} row {r}");
                }
                assert!(x.iter().zip(y).any(|(p, q)| (p - q).abs() > 1e-6));
                compared += 1;
            } else {
                assert_eq!(x, y, "{name} is not the filtered sensor's");
            }
        }
    }
    assert_eq!(compared, 6, "the six left F/T columns");
}

/// An MJCF model with a motion in MuJoCo's vectors (`qpos*`, `qvel*`, `qacc*`): the vectors are
/// named first, so the free joint's quaternion (`qpos3…6`) is not filtered (the base orientation
/// is the unfiltered one) while its position (`qpos0…2`, copied unchanged into `base.x y z`) is
/// the filtered column.
#[test]
fn mjcf_vectors_keep_their_quaternions() {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/mjcf");
    let motion = data.join("features_flat.csv");
    let dir = scratch("mjcf");
    let table = Table::read_csv(&motion).unwrap();
    let mut csv = String::from("time,feet.fx,feet.fy,feet.fz,feet.mx,feet.my,feet.mz\n");
    for t in table.column("time").unwrap() {
        let _ = writeln!(csv, "{t},0,0,100,0,0,0");
    }
    std::fs::write(dir.join("contacts.csv"), csv).unwrap();
    let trial = |key: &str| {
        format!(
            "[model]\nmjcf = {:?}\n[motion]\nfile = {:?}\n{key}\n[[contact]]\nname = \"feet\"\nlink = \"l_sole\"\nsurface = \"floor\"\n[contact.sensor]\nkind = \"world_wrench\"\nfile = \"contacts.csv\"\n",
            data.join("features/features.xml").display().to_string(),
            motion.display().to_string(),
        )
    };
    let hz = 10.0;
    let raw = Recording::load(&write_trial(&dir, "raw.toml", &trial(""))).unwrap();
    let rec = Recording::load(&write_trial(
        &dir,
        "f.toml",
        &trial(&format!("lowpass_hz = {hz:?}")),
    ))
    .unwrap();
    let (_, m_raw) = raw.body.as_ref().unwrap().model().unwrap();
    let (_, m) = rec.body.as_ref().unwrap().model().unwrap();
    let rate = uniform_rate(table.column("time").unwrap()).unwrap();
    let filter = ZeroLagLowPass::new(DEFAULT_ORDER, hz, rate).unwrap();
    let mut x = table.column("qpos0").unwrap().to_vec();
    filter.filter_in_place(&mut x).unwrap();
    let mut moved = 0.0_f64;
    for (i, want_x) in x.iter().enumerate() {
        let (b, b_raw) = (m.base(i).unwrap(), m_raw.base(i).unwrap());
        assert_eq!(b.pose.rotation, b_raw.pose.rotation, "sample {i}");
        assert!(
            (b.pose.translation.vector.x - want_x).abs() < 1e-12,
            "sample {i}"
        );
        moved = moved.max((b.pose.translation.vector.x - b_raw.pose.translation.vector.x).abs());
    }
    assert!(moved > 0.0, "the base position was not filtered");
}

/// `load_cells` (3-axis cells in a sole on a one-link URDF): the cells' columns are filtered,
/// equal to the trial on the cells' file filtered first; another column of the file is not.
#[test]
fn load_cells_equal_the_trial_on_a_prefiltered_file() {
    let dir = scratch("cells");
    std::fs::write(
        dir.join("foot.urdf"),
        "<robot name=\"foot\"><link name=\"sole\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link></robot>\n",
    )
    .unwrap();
    let mut motion = String::from("time,base.x,base.y,base.z,base.qw,base.qx,base.qy,base.qz\n");
    let mut cells = String::from("time,c.f1.x,c.f1.y,c.f1.z,c.f2.x,c.f2.y,c.f2.z,other\n");
    for k in 0..400 {
        let t = k as f64 / 200.0;
        let alt = if k % 2 == 0 { 1.0 } else { -1.0 };
        let _ = writeln!(motion, "{t},0.3,0.1,0,1,0,0,0");
        let _ = writeln!(
            cells,
            "{t},{},0,{},0,{},{},{alt}",
            alt,
            300.0 + 20.0 * alt + 50.0 * t,
            0.5 * alt,
            200.0 - 10.0 * alt
        );
    }
    std::fs::write(dir.join("motion.csv"), motion).unwrap();
    std::fs::write(dir.join("cells.csv"), &cells).unwrap();
    let trial = |file: &str, key: &str| {
        format!(
            "[model]\nurdf = \"foot.urdf\"\n[motion]\nfile = \"motion.csv\"\n[[contact]]\nname = \"c\"\nlink = \"sole\"\nsurface = \"floor\"\n[contact.sensor]\nkind = \"load_cells\"\nfile = \"{file}\"\naxes = 3\ncells = [[0.1, 0.0], [-0.05, 0.02]]\n{key}"
        )
    };
    let a = samples(&write_trial(
        &dir,
        "f.toml",
        &trial("cells.csv", "lowpass_hz = 15.0"),
    ));
    let rec = Recording::load(&write_trial(
        &dir,
        "f.toml",
        &trial("cells.csv", "lowpass_hz = 15.0"),
    ))
    .unwrap();
    let other = rec.tables[0].column("other").unwrap();
    assert!(other
        .iter()
        .enumerate()
        .all(|(k, v)| v.abs() == 1.0 && (k % 2 == 0) == (*v > 0.0)));
    let mut t = Table::read_csv(&dir.join("cells.csv")).unwrap();
    t.lowpass_columns("time", DEFAULT_ORDER, 15.0, |n| n == "other")
        .unwrap();
    write_table(&dir.join("cells_f.csv"), &t);
    let b = samples(&write_trial(&dir, "p.toml", &trial("cells_f.csv", "")));
    same_samples(&a, &b);
    let raw = samples(&write_trial(&dir, "r.toml", &trial("cells.csv", "")));
    assert!(largest_change(&a, &raw) > 1.0);
}

//! Regression test on the bundled example trials (`examples/{flat,stair,slope}`), simulated in
//! MuJoCo by `tools/generate_examples.py` (see `docs/examples.md`). MuJoCo's contact forces
//! (`contacts_truth.csv`) are independent of copzmp; this test checks that copzmp, from what a
//! robot logs (the URDF, `motion.csv`, `ft.csv`), finds:
//! - per foot, the CoP of the F/T sensor (mass below the sensor compensated, eq. (13) on the
//!   foot's surface plane) = the CoP of MuJoCo's contact forces;
//! - the model ZMP (URDF + logged motion, eqs. (8), (9), (20)) = the CoP of the total true
//!   contact wrench on the floor plane (eqs. (18)-(19): contact = − gravito-inertial);
//! - the model's mass = the static load MuJoCo puts on the ground;
//! - Section IV in double support on the stair and slope trials: the pseudo-CoP-ZMP (eqs. 25-29)
//!   of the true wrenches meets the CoP-ZMP condition, is the model ZMP on its virtual plane and
//!   is found again from the F/T sensors; Honda's virtual ZMP (eqs. 23-24) violates the condition;
//!   on the stair, eq. (34) differs from the pseudo point by exactly the friction term derived in
//!   `check_uneven_terrain`.
//!
//! The trial files are read with `copzmp::io::trial::Trial::read`. The F/T sensors go through
//! `copzmp::contact::ft_sensor::FtSensor` (its pose in the sole frame
//! and the sensors' world poses from the model's forward kinematics, the mass below from the trial
//! file), with the quasi-static compensation (`motion = None`) and with the dynamic one
//! (`FootMotion` of the sole link from the model's kinematics, inertia of the sole link from the
//! URDF).
//!
//! The bounds are the residuals measured on the committed files (run with `--nocapture` to see
//! them), rounded up; where they come from is explained in `docs/examples.md`.

use copzmp::algorithms::centroidal::whole_body_gravito_inertial_wrench;
use copzmp::algorithms::kinematics::forward_kinematics;
use copzmp::algorithms::kinematics::Kinematics;
use copzmp::balance::{
    center_of_pressure, moment_normal_angle, pseudo_cop_zmp, stairs_cop_zmp, virtual_zmp_honda,
    zero_moment_point, PlaneContact, TerrainCase, VirtualZmpHonda, DEFAULT_MIN_NORMAL_FORCE,
};
use copzmp::contact::ft_sensor::{FootMotion, FtReading, FtSensor, MassBelow};
use copzmp::io::table::Table;
use copzmp::io::trial::{SensorSpec, Trial};
use copzmp::model::{Data, FrameId, Model, State};
use copzmp::spatial::{Plane, Point3, Pose, Rotation, Vec3, Wrench};
use nalgebra::{Matrix3, Quaternion, Translation3};
use std::path::{Path, PathBuf};

const GRAVITY: Vec3 = Vec3::new(0.0, 0.0, -9.81);

/// A foot carrying at least this true normal force is "loaded" (N); as in the generator.
const LOADED_N: f64 = 50.0;
/// A sample at least this far from every lift-off and touch-down of either foot is "quiet"
/// (s); as in the generator.
const QUIET_S: f64 = 0.25;

/// F/T CoP vs true CoP, loaded foot, quiet samples: measured ≤ 0.18 mm (stair, right foot). What
/// is left is the inertia of the part below the sensor, which the quasi-static compensation
/// ignores, and the 7 significant digits of the files.
const COP_QUIET_M: f64 = 0.3e-3;
/// The same over every sample with ≥ 5 N on the foot: measured ≤ 13.2 mm, at lift-off and
/// touch-down where the foot accelerates and carries little (the generator shows that adding the
/// foot's inertial wrench brings it to ~1e-13 m).
const COP_ANY_M: f64 = 20e-3;
/// RMS of the same over every sample with ≥ 5 N: measured ≤ 0.84 mm.
const COP_RMS_M: f64 = 1.5e-3;
/// The same, every sample with ≥ 5 N, with the library's dynamic compensation (`FootMotion` of the
/// sole link from the model's kinematics of the logged motion): measured ≤ 0.23 µm, the 7-digit
/// rounding of the files; 13 mm of quasi-static residual is the inertia of the foot, all of it.
const COP_DYNAMIC_M: f64 = 1e-6;
/// Model ZMP from the URDF and the logged motion vs the CoP of MuJoCo's total contact wrench,
/// floor plane, every sample: measured ≤ 0.09 µm (7-digit rounding of the logged motion).
const ZMP_M: f64 = 1e-6;
/// |m g − ΣF_z| / (m g) in the first half second (at rest): measured ≤ 2.7e-7.
const STATIC_LOAD_REL: f64 = 1e-5;

/// Pseudo-CoP-ZMP (eqs. 25-29) from MuJoCo's contact wrenches vs the model ZMP (URDF + motion)
/// on the same virtual plane, double support: measured ≤ 0.2 µm (as [`ZMP_M`]).
const PSEUDO_VS_MODEL_M: f64 = 1e-6;
/// Pseudo-CoP-ZMP from the F/T sensors vs from the true wrenches, double support, quiet samples
/// with both feet loaded: measured ≤ 0.2 mm (the F/T residuals above, combined).
const PSEUDO_FT_QUIET_M: f64 = 0.5e-3;
/// Angle of the contact moment at the pseudo-CoP-ZMP from the virtual normal: zero up to
/// roundoff (measured ≤ 1e-9 rad).
const PSEUDO_ANGLE_RAD: f64 = 1e-6;
/// Honda's virtual ZMP (`h` linear in time over each double-support run) on the slope trial:
/// the median angle of the contact moment there from its normal must exceed this (measured:
/// median 82.5°, the point being a median 58 mm from the pseudo-CoP-ZMP; at the true point the
/// moment is the small free moment, so any offset of centimetres makes it almost tangential).
const HONDA_MIN_VIOLATION_RAD: f64 = 0.1;

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// What the test needs from a trial TOML, read with the library's reader (`copzmp::io::trial`).
#[derive(Debug, Default)]
struct TrialFile {
    surfaces: Vec<(String, Plane)>,
    contacts: Vec<ContactSpec>,
}

#[derive(Debug, Default, Clone)]
struct ContactSpec {
    name: String,
    surface: String,
    sensor_link: String,
    mass_below: f64,
    com_below: Vec3,
}

fn read_trial(path: &Path) -> TrialFile {
    let trial = Trial::read(path).unwrap_or_else(|e| panic!("{e}"));
    let surfaces: Vec<(String, Plane)> = trial
        .surfaces
        .iter()
        .map(|s| (s.name.clone(), s.plane))
        .collect();
    let contacts = trial
        .contacts
        .iter()
        .map(|c| {
            let SensorSpec::ForceTorque {
                prefix,
                link,
                mass_below,
                com_below,
                bias,
                ..
            } = &c.sensor
            else {
                panic!("{}: contact {} has no F/T sensor", path.display(), c.name)
            };
            assert_eq!(prefix, &c.name);
            assert_eq!(bias, &[0.0; 6]);
            let surface = c.surface.expect("the trial names the surface of each foot");
            ContactSpec {
                name: c.name.clone(),
                surface: surfaces[surface].0.clone(),
                sensor_link: link.clone(),
                mass_below: *mass_below,
                com_below: *com_below,
            }
        })
        .collect::<Vec<_>>();
    assert_eq!(contacts.len(), 2, "{}: two contacts", path.display());
    TrialFile { surfaces, contacts }
}

fn plane_of(trial: &TrialFile, name: &str) -> Plane {
    trial
        .surfaces
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no surface `{name}`"))
        .1
}

/// Residual statistics, m.
#[derive(Debug, Default)]
struct Stats {
    max: f64,
    sum_sq: f64,
    n: usize,
}

impl Stats {
    fn add(&mut self, e: f64) {
        assert!(e.is_finite());
        self.max = self.max.max(e);
        self.sum_sq += e * e;
        self.n += 1;
    }
    fn rms(&self) -> f64 {
        (self.sum_sq / self.n.max(1) as f64).sqrt()
    }
}

/// The true contact wrench on contact `name` (world frame, about the origin).
fn truth_wrench(truth: &Table, name: &str, row: usize) -> Wrench {
    let c = |s: &str| truth.column(&format!("{name}.{s}")).unwrap()[row];
    Wrench::new(
        Vec3::new(c("fx"), c("fy"), c("fz")),
        Vec3::new(c("mx"), c("my"), c("mz")),
        Point3::origin(),
    )
}

/// Samples at least `QUIET_S` from every change of contact (true normal force crossing 5 N).
fn quiet_samples(trial: &TrialFile, truth: &Table) -> Vec<bool> {
    let time = truth.column("time").unwrap();
    let in_contact: Vec<[bool; 2]> = (0..truth.rows())
        .map(|r| {
            let mut f = [false; 2];
            for (k, c) in trial.contacts.iter().enumerate() {
                let n = plane_of(trial, &c.surface).normal.into_inner();
                f[k] = truth_wrench(truth, &c.name, r).force.dot(&n) >= DEFAULT_MIN_NORMAL_FORCE;
            }
            f
        })
        .collect();
    let events: Vec<f64> = (1..time.len())
        .filter(|&r| in_contact[r] != in_contact[r - 1])
        .map(|r| 0.5 * (time[r] + time[r - 1]))
        .collect();
    time.iter()
        .map(|t| events.iter().all(|e| (t - e).abs() >= QUIET_S))
        .collect()
}

/// Reads one row of the motion table into the state (base pose, velocities, accelerations, joints).
fn set_state(model: &Model, motion: &Table, row: usize, state: &mut State) {
    let c = |s: &str| motion.column(s).unwrap_or_else(|e| panic!("motion: {e}"))[row];
    let v3 = |a: &str, b: &str, d: &str| Vec3::new(c(a), c(b), c(d));
    let q = Quaternion::new(c("base.qw"), c("base.qx"), c("base.qy"), c("base.qz"));
    state.base.pose = Pose::from_parts(
        Translation3::new(c("base.x"), c("base.y"), c("base.z")),
        Rotation::from_quaternion(q),
    );
    state.base.linear_velocity = v3("base.vx", "base.vy", "base.vz");
    state.base.angular_velocity = v3("base.wx", "base.wy", "base.wz");
    state.base.linear_acceleration = v3("base.ax", "base.ay", "base.az");
    state.base.angular_acceleration = v3("base.dwx", "base.dwy", "base.dwz");
    let names: Vec<String> = model.joint_names().map(str::to_owned).collect();
    let (qs, vs, as_) = state.joints_mut();
    for (i, name) in names.iter().enumerate() {
        qs[i] = c(name);
        vs[i] = c(&format!("{name}.v"));
        as_[i] = c(&format!("{name}.a"));
    }
}

/// The inertia tensor (about its CoM, link axes) of URDF link `link`, parsed from the
/// generated file (`<inertia ixx=.. iyy=.. izz=.. ixy=.. ixz=.. iyz=..>`).
fn urdf_link_inertia(urdf: &str, link: &str) -> Matrix3<f64> {
    let start = urdf
        .find(&format!("<link name=\"{link}\">"))
        .unwrap_or_else(|| panic!("no link {link}"));
    let el = &urdf[start..];
    let el = &el[el.find("<inertia ").expect("inertia")..];
    let get = |key: &str| -> f64 {
        let i = el.find(&format!(" {key}=\"")).expect(key) + key.len() + 3;
        el[i..i + el[i..].find('"').unwrap()].parse().unwrap()
    };
    let (xx, yy, zz) = (get("ixx"), get("iyy"), get("izz"));
    let (xy, xz, yz) = (get("ixy"), get("ixz"), get("iyz"));
    Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
}

/// One foot's F/T sensor as the library models it, and the frames it needs.
struct Foot {
    sensor: FtSensor,
    sensor_frame: FrameId,
    sole_frame: FrameId,
    com_in_sole: Point3,
}

impl Foot {
    /// The sensor of contact `c`: pose in the sole frame from the kinematics `kin` of any sample,
    /// mass below from the trial file, its inertia (used only with a `FootMotion`) from the URDF.
    fn new(
        model: &Model,
        urdf: &str,
        c: &ContactSpec,
        sole_link: &str,
        kin: &Kinematics<'_>,
    ) -> Self {
        let sensor_frame = model.frame_id(&c.sensor_link).expect("sensor frame");
        let sole_frame = model.frame_id(sole_link).expect("sole frame");
        // Fixed in the foot: read it from the kinematics of any sample.
        let sole_from_sensor = kin.frame_pose(sole_frame).inverse() * kin.frame_pose(sensor_frame);
        let mut below = MassBelow::point_mass(c.mass_below, Point3::from(c.com_below));
        // The sole link's axes are the sensor's (l_sole_fixed has no rotation).
        below.inertia_in_sensor = urdf_link_inertia(urdf, sole_link);
        let sensor = FtSensor::new(sole_from_sensor)
            .with_mass_below(below)
            .expect("valid mass below");
        let com_in_sole = sole_from_sensor * Point3::from(c.com_below);
        Self {
            sensor,
            sensor_frame,
            sole_frame,
            com_in_sole,
        }
    }

    /// The motion of the part below the sensor (the sole link), from the model's kinematics.
    fn motion(&self, kin: &Kinematics<'_>) -> FootMotion {
        let pose = kin.frame_pose(self.sole_frame);
        let w = kin.frame_velocity(self.sole_frame).angular;
        let acc = kin.frame_acceleration(self.sole_frame);
        FootMotion {
            com_acceleration: acc.linear_at(&(pose * self.com_in_sole), &w),
            angular_velocity: w,
            angular_acceleration: acc.angular,
        }
    }
}

fn reading(ft: &Table, name: &str, row: usize) -> FtReading {
    let col = |s: &str| ft.column(&format!("{name}.{s}")).unwrap()[row];
    FtReading::from_array([
        col("fx"),
        col("fy"),
        col("fz"),
        col("tx"),
        col("ty"),
        col("tz"),
    ])
}

/// The two feet of a trial, built from the model at the first sample.
fn feet(model: &Model, trial: &TrialFile, motion: &Table, dir: &Path) -> Vec<Foot> {
    let urdf = std::fs::read_to_string(dir.join("biped/biped.urdf")).unwrap();
    let mut data = Data::new(model);
    let mut state = State::new(model);
    set_state(model, motion, 0, &mut state);
    let kin = forward_kinematics(model, &mut data, &state).expect("state fits the model");
    trial
        .contacts
        .iter()
        .map(|c| {
            let side = c.sensor_link.split('_').next().unwrap();
            Foot::new(model, &urdf, c, &format!("{side}_sole"), &kin)
        })
        .collect()
}

fn check_trial(name: &str) {
    let dir = examples();
    let trial = read_trial(&dir.join(format!("{name}.toml")));
    let model = Model::from_urdf_file(dir.join("biped/biped.urdf")).expect("biped.urdf loads");
    let motion = Table::read_csv(&dir.join(name).join("motion.csv")).expect("motion.csv");
    let ft = Table::read_csv(&dir.join(name).join("ft.csv")).expect("ft.csv");
    let truth = Table::read_csv(&dir.join(name).join("contacts_truth.csv")).expect("truth");
    assert!(motion.rows() > 1000 && motion.rows() == ft.rows() && ft.rows() == truth.rows());
    for t in [&motion, &ft, &truth] {
        assert!(t.missing().is_empty());
    }
    let (mt, ftt, trt) = (
        motion.column("time").unwrap(),
        ft.column("time").unwrap(),
        truth.column("time").unwrap(),
    );
    assert!(mt
        .iter()
        .zip(ftt)
        .zip(trt)
        .all(|((a, b), c)| a == b && b == c));

    let feet = feet(&model, &trial, &motion, &dir);
    let floor = plane_of(&trial, "floor");
    let quiet = quiet_samples(&trial, &truth);
    let mut data = Data::new(&model);
    let mut state = State::new(&model);
    let mut cop_quiet = [Stats::default(), Stats::default()];
    let mut cop_any = [Stats::default(), Stats::default()];
    let mut cop_dyn = [Stats::default(), Stats::default()];
    let mut zmp = Stats::default();
    let mut static_load = 0.0_f64;
    for row in 0..motion.rows() {
        set_state(&model, &motion, row, &mut state);
        let kin = forward_kinematics(&model, &mut data, &state).expect("state fits the model");
        let mut total_truth = Wrench::zero_at(Point3::origin());
        for (k, c) in trial.contacts.iter().enumerate() {
            let plane = plane_of(&trial, &c.surface);
            let foot = &feet[k];
            let world_from_sensor = kin.frame_pose(foot.sensor_frame);
            let r = reading(&ft, &c.name, row);
            // Quasi-static compensation (weight of the part below only), as a robot without
            // joint accelerations would do it.
            let ground = foot
                .sensor
                .contact_wrench(&r, &world_from_sensor, GRAVITY, None);
            // Dynamic compensation: the sole link's motion from the model and the logged motion.
            let ground_dyn = foot.sensor.contact_wrench(
                &r,
                &world_from_sensor,
                GRAVITY,
                Some(&foot.motion(&kin)),
            );
            let t = truth_wrench(&truth, &c.name, row);
            total_truth = total_truth.plus(&t);
            let n_truth = t.force.dot(&plane.normal.into_inner());
            let (Ok(cop_t), Ok(cop_f)) = (
                center_of_pressure(&t, &plane, DEFAULT_MIN_NORMAL_FORCE),
                center_of_pressure(&ground, &plane, DEFAULT_MIN_NORMAL_FORCE),
            ) else {
                continue;
            };
            let e = (cop_t.point - cop_f.point).norm();
            cop_any[k].add(e);
            if let Ok(cop_d) = center_of_pressure(&ground_dyn, &plane, DEFAULT_MIN_NORMAL_FORCE) {
                cop_dyn[k].add((cop_t.point - cop_d.point).norm());
            }
            if n_truth >= LOADED_N && quiet[row] {
                cop_quiet[k].add(e);
            }
        }
        let gi = whole_body_gravito_inertial_wrench(&kin, GRAVITY);
        if let (Ok(z), Ok(c)) = (
            zero_moment_point(&gi, &floor, DEFAULT_MIN_NORMAL_FORCE),
            center_of_pressure(&total_truth, &floor, DEFAULT_MIN_NORMAL_FORCE),
        ) {
            zmp.add((z.point - c.point).norm());
        }
        if mt[row] <= 0.5 {
            let weight = model.total_mass() * 9.81;
            static_load = static_load.max((total_truth.force.z - weight).abs() / weight);
        }
    }
    for (k, c) in trial.contacts.iter().enumerate() {
        println!(
            "{name} {}: CoP F/T vs truth: quiet loaded max {:.4} mm [{}], any max {:.3} mm rms {:.4} mm [{}]; \
             dynamic compensation: max {:.5} mm [{}]",
            c.name,
            cop_quiet[k].max * 1e3,
            cop_quiet[k].n,
            cop_any[k].max * 1e3,
            cop_any[k].rms() * 1e3,
            cop_any[k].n,
            cop_dyn[k].max * 1e3,
            cop_dyn[k].n
        );
        assert_eq!(cop_dyn[k].n, cop_any[k].n, "{name} {}", c.name);
        assert!(
            cop_dyn[k].max <= COP_DYNAMIC_M,
            "{name} {}: {:?}",
            c.name,
            cop_dyn[k]
        );
        assert!(
            cop_quiet[k].n > 500,
            "{name} {}: too few quiet samples",
            c.name
        );
        assert!(
            cop_quiet[k].max <= COP_QUIET_M,
            "{name} {}: {:?}",
            c.name,
            cop_quiet[k]
        );
        assert!(
            cop_any[k].max <= COP_ANY_M,
            "{name} {}: {:?}",
            c.name,
            cop_any[k]
        );
        assert!(
            cop_any[k].rms() <= COP_RMS_M,
            "{name} {}: {:?}",
            c.name,
            cop_any[k]
        );
    }
    println!(
        "{name}: model ZMP vs true CoP on the floor: max {:.5} mm rms {:.5} mm [{}]; static load error {:.2e}",
        zmp.max * 1e3,
        zmp.rms() * 1e3,
        zmp.n,
        static_load
    );
    assert_eq!(zmp.n, motion.rows(), "{name}: a ZMP for every sample");
    assert!(zmp.max <= ZMP_M, "{name}: {zmp:?}");
    assert!(static_load <= STATIC_LOAD_REL, "{name}: {static_load}");
}

/// The `q`-quantile (0..=1) of `v` (nearest rank); NaN-free input.
fn percentile(v: &[f64], q: f64) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    s[((s.len() - 1) as f64 * q).round() as usize]
}

/// Runs of consecutive rows where both feet carry ≥ 5 N (true forces): `(first, last)` rows.
fn double_support_runs(trial: &TrialFile, truth: &Table) -> Vec<(usize, usize)> {
    let both: Vec<bool> = (0..truth.rows())
        .map(|r| {
            trial.contacts.iter().all(|c| {
                let n = plane_of(trial, &c.surface).normal.into_inner();
                truth_wrench(truth, &c.name, r).force.dot(&n) >= DEFAULT_MIN_NORMAL_FORCE
            })
        })
        .collect();
    let mut runs = Vec::new();
    let mut start = None;
    for (r, &b) in both.iter().chain(std::iter::once(&false)).enumerate() {
        match (b, start) {
            (true, None) => start = Some(r),
            (false, Some(s)) => {
                runs.push((s, r - 1));
                start = None;
            }
            _ => {}
        }
    }
    runs
}

/// Section IV on the two uneven trials, double support: the pseudo-CoP-ZMP of the true contact
/// wrenches satisfies the CoP-ZMP condition (eq. 27) and is the model ZMP on its virtual plane;
/// computed from the F/T sensors it is the same point; Honda's virtual ZMP (eqs. 23-24, `h` from
/// time over each double-support run) violates the condition (slope); on the stair, eq. (34)
/// differs from the pseudo point by the friction term of `stairs_cop_zmp`'s caveat.
fn check_uneven_terrain(name: &str, expected: TerrainCase) {
    let dir = examples();
    let trial = read_trial(&dir.join(format!("{name}.toml")));
    let model = Model::from_urdf_file(dir.join("biped/biped.urdf")).expect("biped.urdf loads");
    let motion = Table::read_csv(&dir.join(name).join("motion.csv")).expect("motion.csv");
    let ft = Table::read_csv(&dir.join(name).join("ft.csv")).expect("ft.csv");
    let truth = Table::read_csv(&dir.join(name).join("contacts_truth.csv")).expect("truth");
    let time = truth.column("time").unwrap();
    let quiet = quiet_samples(&trial, &truth);
    let feet = feet(&model, &trial, &motion, &dir);
    let planes: Vec<Plane> = trial
        .contacts
        .iter()
        .map(|c| plane_of(&trial, &c.surface))
        .collect();
    let mut data = Data::new(&model);
    let mut state = State::new(&model);
    let (mut vs_model, mut ft_quiet) = (Stats::default(), Stats::default());
    let (mut angle, mut stairs_excess) = (0.0_f64, 0.0_f64);
    let (mut honda, mut honda_gap): (Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new());
    let mut stairs_gap = Stats::default();
    for (first, last) in double_support_runs(&trial, &truth) {
        for row in first..=last {
            set_state(&model, &motion, row, &mut state);
            let kin = forward_kinematics(&model, &mut data, &state).expect("state fits the model");
            let mut from_truth = [None; 2];
            let mut from_ft = [None; 2];
            for (k, c) in trial.contacts.iter().enumerate() {
                let ground = feet[k].sensor.contact_wrench(
                    &reading(&ft, &c.name, row),
                    &kin.frame_pose(feet[k].sensor_frame),
                    GRAVITY,
                    None,
                );
                from_truth[k] = Some(PlaneContact {
                    wrench: truth_wrench(&truth, &c.name, row),
                    plane: planes[k],
                });
                from_ft[k] = Some(PlaneContact {
                    wrench: ground,
                    plane: planes[k],
                });
            }
            let (Some(l), Some(r)) = (from_truth[0], from_truth[1]) else {
                unreachable!()
            };
            let p = pseudo_cop_zmp(&l, &r, DEFAULT_MIN_NORMAL_FORCE).expect("pseudo-CoP-ZMP");
            assert_eq!(p.case, expected, "{name} t = {}", time[row]);
            let total = l.wrench.plus(&r.wrench);
            angle = angle.max(moment_normal_angle(
                &total,
                &p.cop.point,
                &p.cop.plane.normal.into_inner(),
            ));
            let gi = whole_body_gravito_inertial_wrench(&kin, GRAVITY);
            let z = zero_moment_point(&gi, &p.cop.plane, DEFAULT_MIN_NORMAL_FORCE)
                .expect("model ZMP on the virtual plane");
            vs_model.add((z.point - p.cop.point).norm());
            let loaded = [&l, &r]
                .iter()
                .zip(&planes)
                .all(|(c, pl)| c.wrench.force.dot(&pl.normal.into_inner()) >= LOADED_N);
            if quiet[row] && loaded {
                let (Some(lf), Some(rf)) = (from_ft[0], from_ft[1]) else {
                    unreachable!()
                };
                let pf = pseudo_cop_zmp(&lf, &rf, DEFAULT_MIN_NORMAL_FORCE).expect("F/T pseudo");
                ft_quiet.add((pf.cop.point - p.cop.point).norm());
            }
            let h = VirtualZmpHonda::weight_from_time(time[row], time[first], time[last]);
            if let Ok(v) = virtual_zmp_honda(&l, &r, h, DEFAULT_MIN_NORMAL_FORCE) {
                honda.push(v.violation_angle);
                honda_gap.push((v.point - p.cop.point).norm());
            }
            if expected == TerrainCase::Parallel {
                // stairs_cop_zmp's friction caveat, exactly: at S = α1 C1 + α2 C2 (eq. 34), on the
                // plane at the weighted height, the total contact moment has the tangential part
                // Δh n × (α1 T2 − α2 T1) (T_i the friction forces, Δh = h2 − h1), so the pseudo
                // point, where it vanishes, is |Δh (α1 T2 − α2 T1)| / (R1^p + R2^p) away.
                let st = stairs_cop_zmp(&l, &r, DEFAULT_MIN_NORMAL_FORCE).expect("eq. (34)");
                let n = planes[0].normal.into_inner();
                let dh = (planes[1].point - planes[0].point).dot(&n);
                let tangential = |w: &Wrench| w.force - n * w.force.dot(&n);
                let [a1, a2] = st.weights;
                let predicted = dh
                    * (tangential(&r.wrench) * a1 - tangential(&l.wrench) * a2).norm()
                    / (l.wrench.force.dot(&n) + r.wrench.force.dot(&n));
                let gap = (st.cop.point - p.cop.point).norm();
                stairs_gap.add(gap);
                stairs_excess = stairs_excess.max((gap - predicted).abs());
            }
        }
    }
    println!(
        "{name}, double support: pseudo-CoP-ZMP vs model ZMP on the virtual plane max {:.5} mm [{}]; \
         F/T vs truth (quiet, loaded) max {:.4} mm [{}]; moment angle at the pseudo point {:.1e} rad; \
         Honda's virtual ZMP violation: median {:.1} deg, 10th percentile {:.1} deg, max {:.1} deg [{}], its distance to the pseudo point median {:.1} mm, max {:.1} mm",
        vs_model.max * 1e3,
        vs_model.n,
        ft_quiet.max * 1e3,
        ft_quiet.n,
        angle,
        percentile(&honda, 0.5).to_degrees(),
        percentile(&honda, 0.1).to_degrees(),
        percentile(&honda, 1.0).to_degrees(),
        honda.len(),
        percentile(&honda_gap, 0.5) * 1e3,
        percentile(&honda_gap, 1.0) * 1e3,
    );
    assert!(
        vs_model.n > 1000 && ft_quiet.n > 500,
        "{name}: too few samples"
    );
    assert!(vs_model.max <= PSEUDO_VS_MODEL_M, "{name}: {vs_model:?}");
    assert!(ft_quiet.max <= PSEUDO_FT_QUIET_M, "{name}: {ft_quiet:?}");
    assert!(angle <= PSEUDO_ANGLE_RAD, "{name}: {angle}");
    if expected == TerrainCase::Intersecting {
        let median = percentile(&honda, 0.5);
        assert!(median >= HONDA_MIN_VIOLATION_RAD, "{name}: {median}");
    } else {
        println!(
            "{name}: |eq. (34) point − pseudo point| max {:.3} mm rms {:.3} mm; vs Δh|α1 T2 − α2 T1|/R^p {:.1e} m",
            stairs_gap.max * 1e3,
            stairs_gap.rms() * 1e3,
            stairs_excess
        );
        assert!(
            stairs_gap.max > 1e-3,
            "{name}: friction should separate the two points"
        );
        assert!(stairs_excess <= 1e-9, "{name}: {stairs_excess}");
    }
}

#[test]
fn slope_trial_pseudo_cop_zmp_and_honda() {
    check_uneven_terrain("slope", TerrainCase::Intersecting);
}

#[test]
fn stair_trial_pseudo_cop_zmp_and_eq34() {
    check_uneven_terrain("stair", TerrainCase::Parallel);
}

#[test]
fn flat_trial_matches_mujoco() {
    check_trial("flat");
}

#[test]
fn stair_trial_matches_mujoco() {
    check_trial("stair");
}

#[test]
fn slope_trial_matches_mujoco() {
    check_trial("slope");
}

#[test]
fn biped_mass_and_sensor_numbers_agree_with_the_urdf() {
    // The trial files' mass_below/com_below must describe the URDF's link below the sensor.
    let dir = examples();
    let model = Model::from_urdf_file(dir.join("biped/biped.urdf")).expect("biped.urdf loads");
    assert!(
        (model.total_mass() - 37.5).abs() < 1e-9,
        "{}",
        model.total_mass()
    );
    let trial = read_trial(&dir.join("flat.toml"));
    let text = std::fs::read_to_string(dir.join("biped/biped.urdf")).unwrap();
    // <link name="l_sole"> <inertial> <origin xyz=.../> <mass value=.../>
    let start = text.find("<link name=\"l_sole\">").expect("l_sole link");
    let link = &text[start..];
    let attr = |key: &str| {
        let i = link.find(key).unwrap() + key.len();
        let j = link[i..].find('"').unwrap();
        link[i..i + j].to_owned()
    };
    let mass: f64 = attr("<mass value=\"").parse().unwrap();
    let xyz: Vec<f64> = attr("<origin xyz=\"")
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    let c = &trial.contacts[0];
    assert_eq!(c.mass_below, mass);
    // sole frame = sensor frame shifted by l_sole_fixed's origin
    let s = text
        .find("<joint name=\"l_sole_fixed\"")
        .expect("l_sole_fixed");
    let j = &text[s..];
    let i = j.find("xyz=\"").unwrap() + 5;
    let off: Vec<f64> = j[i..i + j[i..].find('"').unwrap()]
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    let com_in_sensor = Vec3::new(xyz[0] + off[0], xyz[1] + off[1], xyz[2] + off[2]);
    assert!(
        (com_in_sensor - c.com_below).norm() < 1e-12,
        "{com_in_sensor} vs {}",
        c.com_below
    );
}

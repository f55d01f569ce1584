//! The model ZMP over a whole motion: per sample the whole-body quantities of eqs. (8)–(9)
//! (mass, CoM, `a_G`, `dH_G/dt`), the gravito-inertial wrench and the ZMP on a plane (eq. 20),
//! and the CSV writer of `copzmp zmp` (columns in `docs/formats.md`, "ZMP output").
//!
//! The per-sample path allocates nothing; a sample whose ZMP is undefined (flight, a plane
//! parallel to `R^gi`) is kept with its [`Undefined`] reason, never dropped and never NaN.

use std::io::{self, Write};

use crate::algorithms::centroidal::{centroidal_dynamics, CentroidalDynamics};
use crate::algorithms::kinematics::forward_kinematics;
use crate::balance::{
    gravito_inertial_wrench, zero_moment_point, Undefined, ZeroMomentPoint,
    DEFAULT_MIN_NORMAL_FORCE, STANDARD_GRAVITY,
};
use crate::io::motion::Motion;
use crate::model::segments::{SegmentError, SegmentModel, SegmentMotion};
use crate::model::{Data, Model, StateError};
use crate::spatial::{Plane, Vec3};

/// The whole-body quantities of a body of mass `mass` (kg) at rest with its CoM at `com` (m,
/// world): a starting value for tests and examples.
///
/// ```
/// use copzmp::algorithms::zmp_series::at_rest;
/// use copzmp::spatial::Point3;
/// assert_eq!(at_rest(2.0, Point3::origin()).angular_momentum_rate.norm(), 0.0);
/// ```
pub fn at_rest(mass: f64, com: crate::spatial::Point3) -> CentroidalDynamics {
    CentroidalDynamics {
        mass,
        com,
        com_velocity: Vec3::zeros(),
        com_acceleration: Vec3::zeros(),
        linear_momentum: Vec3::zeros(),
        angular_momentum: Vec3::zeros(),
        angular_momentum_rate: Vec3::zeros(),
    }
}

/// Where and how the ZMP is computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZmpOptions {
    /// The ground plane, normal pointing up out of the ground (default `z = 0`).
    pub plane: Plane,
    /// N: below this normal force `−R^gi·n` the ZMP is undefined (default
    /// [`DEFAULT_MIN_NORMAL_FORCE`]).
    pub min_normal_force: f64,
    /// m/s², world frame (default [`STANDARD_GRAVITY`]).
    pub gravity: Vec3,
}

impl Default for ZmpOptions {
    fn default() -> Self {
        Self {
            plane: Plane::horizontal(0.0),
            min_normal_force: DEFAULT_MIN_NORMAL_FORCE,
            gravity: STANDARD_GRAVITY,
        }
    }
}

/// One sample of a ZMP series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZmpSample {
    /// Time, s.
    pub time: f64,
    /// Whole-body quantities.
    pub centroidal: CentroidalDynamics,
    /// The ZMP on [`ZmpOptions::plane`], or why it is undefined.
    pub zmp: Result<ZeroMomentPoint, Undefined>,
}

impl ZmpSample {
    /// Eqs. (8)–(9) then eq. (20) for one sample.
    ///
    /// ```
    /// use copzmp::algorithms::zmp_series::{at_rest, ZmpOptions, ZmpSample};
    /// use copzmp::spatial::Point3;
    /// let c = at_rest(60.0, Point3::new(0.1, 0.0, 0.9));
    /// let s = ZmpSample::new(0.0, c, &ZmpOptions::default());
    /// assert!((s.zmp.unwrap().point - Point3::new(0.1, 0.0, 0.0)).norm() < 1e-12);
    /// ```
    pub fn new(time: f64, centroidal: CentroidalDynamics, options: &ZmpOptions) -> Self {
        let gi = gravito_inertial_wrench(
            centroidal.mass,
            centroidal.com,
            centroidal.com_acceleration,
            centroidal.angular_momentum_rate,
            options.gravity,
        );
        Self {
            time,
            centroidal,
            zmp: zero_moment_point(&gi, &options.plane, options.min_normal_force),
        }
    }
}

/// The ZMP series of a URDF model over a motion file, in parallel over the cores (rayon: one
/// [`Data`] and one [`crate::model::State`] per worker, none per sample). Per sample: forward
/// kinematics, [`centroidal_dynamics`], eqs. (8)–(9) and (20).
///
/// Errors only if `motion` was read for another model.
///
/// ```
/// use copzmp::algorithms::differentiate::Scheme;
/// use copzmp::algorithms::zmp_series::{zmp_series, ZmpOptions};
/// use copzmp::io::{motion::Motion, table::Table};
/// use copzmp::model::{sample, BaseJoint};
/// let model = sample::random_model(1, 2, BaseJoint::Fixed);
/// let t = Table::from_reader("m.csv", "time,joint_1\n0,0\n1,0\n2,0\n3,0\n".as_bytes()).unwrap();
/// let motion = Motion::from_table(&model, &t, Scheme::CentralDifference).unwrap();
/// let series = zmp_series(&model, &motion, &ZmpOptions::default()).unwrap();
/// let s = &series[1];
/// assert!((s.zmp.unwrap().point.x - s.centroidal.com.x).abs() < 1e-12); // static: below the CoM
/// ```
pub fn zmp_series(
    model: &Model,
    motion: &Motion,
    options: &ZmpOptions,
) -> Result<Vec<ZmpSample>, StateError> {
    use rayon::prelude::*;
    (0..motion.len())
        .into_par_iter()
        .map_init(
            || (Data::new(model), motion.new_state(model)),
            |(data, state), i| {
                motion.fill_state(i, state);
                let kin = forward_kinematics(model, data, state)?;
                let centroidal = centroidal_dynamics(&kin);
                Ok(ZmpSample::new(motion.times()[i], centroidal, options))
            },
        )
        .collect()
}

/// The ZMP series of a segment model over a segment motion.
///
/// ```
/// use copzmp::algorithms::differentiate::Scheme;
/// use copzmp::algorithms::zmp_series::{zmp_series_of_segments, ZmpOptions};
/// use copzmp::io::table::Table;
/// use copzmp::model::segments::{SegmentModel, SegmentMotion};
/// let model = SegmentModel::from_toml_str("s.toml", "[[segment]]\nname = \"b\"\nmass = 10.0\ninertia = [0.1, 0.1, 0.1, 0, 0, 0]\n").unwrap();
/// let csv = "time,b.x,b.y,b.z,b.qw,b.qx,b.qy,b.qz\n0,0.2,0,1,1,0,0,0\n0.1,0.2,0,1,1,0,0,0\n0.2,0.2,0,1,1,0,0,0\n0.3,0.2,0,1,1,0,0,0\n";
/// let motion = SegmentMotion::from_table(&model, &Table::from_reader("m.csv", csv.as_bytes()).unwrap(), Scheme::CentralDifference).unwrap();
/// let series = zmp_series_of_segments(&model, &motion, &ZmpOptions::default()).unwrap();
/// assert!((series[3].zmp.unwrap().point.x - 0.2).abs() < 1e-12);
/// ```
pub fn zmp_series_of_segments(
    model: &SegmentModel,
    motion: &SegmentMotion,
    options: &ZmpOptions,
) -> Result<Vec<ZmpSample>, SegmentError> {
    let mut out = Vec::with_capacity(motion.len());
    for (i, &time) in motion.times().iter().enumerate() {
        let centroidal = model.centroidal(motion.sample(i))?;
        out.push(ZmpSample::new(time, centroidal, options));
    }
    Ok(out)
}

/// Header of the ZMP CSV written by [`write_zmp_csv`].
pub const ZMP_CSV_HEADER: &str = "time,mass,com.x,com.y,com.z,com_acc.x,com_acc.y,com_acc.z,\
dhg.x,dhg.y,dhg.z,zmp.x,zmp.y,zmp.z,status";

/// Writes a ZMP series as CSV: [`ZMP_CSV_HEADER`], then one row per sample. Numbers are written
/// in Rust's shortest round-trip form (reading them back gives the same `f64`). `status` is `ok`
/// or the [`Undefined::code`] of the sample, whose ZMP cells are then empty (never NaN).
///
/// ```
/// use copzmp::algorithms::zmp_series::{at_rest, write_zmp_csv, ZmpOptions, ZmpSample};
/// use copzmp::spatial::{Point3, Vec3};
/// let mut c = at_rest(1.0, Point3::new(0.0, 0.0, 1.0));
/// c.com_acceleration = Vec3::new(0.0, 0.0, -9.81); // free fall
/// let mut out = Vec::new();
/// write_zmp_csv(&mut out, &[ZmpSample::new(0.5, c, &ZmpOptions::default())]).unwrap();
/// let text = String::from_utf8(out).unwrap();
/// assert_eq!(text.lines().nth(1).unwrap(), "0.5,1,0,0,1,0,0,-9.81,0,0,0,,,,no_contact");
/// ```
pub fn write_zmp_csv<W: Write>(w: &mut W, samples: &[ZmpSample]) -> io::Result<()> {
    writeln!(w, "{ZMP_CSV_HEADER}")?;
    for s in samples {
        let c = &s.centroidal;
        write!(
            w,
            "{},{},{},{},{},{},{},{},{},{},{},",
            s.time,
            c.mass,
            c.com.x,
            c.com.y,
            c.com.z,
            c.com_acceleration.x,
            c.com_acceleration.y,
            c.com_acceleration.z,
            c.angular_momentum_rate.x,
            c.angular_momentum_rate.y,
            c.angular_momentum_rate.z
        )?;
        match &s.zmp {
            Ok(z) => writeln!(w, "{},{},{},ok", z.point.x, z.point.y, z.point.z)?,
            Err(u) => writeln!(w, ",,,{}", u.code())?,
        }
    }
    Ok(())
}

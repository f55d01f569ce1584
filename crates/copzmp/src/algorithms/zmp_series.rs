//! The model ZMP over a whole motion: per sample the whole-body quantities of eqs. (8)–(9)
//! (mass, CoM, `a_G`, `dH_G/dt`), the gravito-inertial wrench and the ZMP on a plane (eq. 20).
//! The CSV writer of `copzmp zmp` is `io::zmp_csv`.
//!
//! The per-sample path allocates nothing; a sample whose ZMP is undefined (flight, a plane
//! parallel to `R^gi`) is kept with its [`Undefined`] reason, never dropped and never NaN.

use crate::algorithms::centroidal::{centroidal_dynamics, CentroidalDynamics};
use crate::algorithms::kinematics::forward_kinematics;
use crate::balance::{
    gravito_inertial_wrench, zero_moment_point, Undefined, ZeroMomentPoint,
    DEFAULT_MIN_NORMAL_FORCE, STANDARD_GRAVITY,
};
use crate::model::segments::{SegmentModel, SegmentModelError, SegmentMotion};
use crate::model::{Data, JointMotion, Model, StateError};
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
    motion: &(impl JointMotion + Sync),
    options: &ZmpOptions,
) -> Result<Vec<ZmpSample>, StateError> {
    use rayon::prelude::*;
    (0..motion.times().len())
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
/// use copzmp::io::segments::{parse_segment_model, segment_motion_from_table};
/// let model = parse_segment_model("s.toml", "[[segment]]\nname = \"b\"\nmass = 10.0\ninertia = [0.1, 0.1, 0.1, 0, 0, 0]\n").unwrap();
/// let csv = "time,b.x,b.y,b.z,b.qw,b.qx,b.qy,b.qz\n0,0.2,0,1,1,0,0,0\n0.1,0.2,0,1,1,0,0,0\n0.2,0.2,0,1,1,0,0,0\n0.3,0.2,0,1,1,0,0,0\n";
/// let motion = segment_motion_from_table(&model, &Table::from_reader("m.csv", csv.as_bytes()).unwrap(), Scheme::CentralDifference).unwrap();
/// let series = zmp_series_of_segments(&model, &motion, &ZmpOptions::default()).unwrap();
/// assert!((series[3].zmp.unwrap().point.x - 0.2).abs() < 1e-12);
/// ```
pub fn zmp_series_of_segments(
    model: &SegmentModel,
    motion: &SegmentMotion,
    options: &ZmpOptions,
) -> Result<Vec<ZmpSample>, SegmentModelError> {
    let mut out = Vec::with_capacity(motion.len());
    for (i, &time) in motion.times().iter().enumerate() {
        let centroidal = model.centroidal(motion.sample(i))?;
        out.push(ZmpSample::new(time, centroidal, options));
    }
    Ok(out)
}

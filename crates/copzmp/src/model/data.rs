//! The per-thread workspace of the algorithms.

use super::Model;
use crate::spatial::Vec3;
use nalgebra::Matrix3;

/// Motion of one body after forward kinematics, all in world axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BodyMotion {
    /// `world_from_body` rotation.
    pub rot: Matrix3<f64>,
    /// Body-frame origin, world, m.
    pub pos: Vec3,
    /// Angular velocity, rad/s.
    pub w: Vec3,
    /// Linear velocity of the body-frame origin, m/s.
    pub v: Vec3,
    /// Angular acceleration, rad/s².
    pub dw: Vec3,
    /// Classical linear acceleration of the body-frame origin, m/s².
    pub a: Vec3,
}

impl BodyMotion {
    pub(crate) const ZERO: Self = Self {
        rot: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        pos: Vec3::new(0.0, 0.0, 0.0),
        w: Vec3::new(0.0, 0.0, 0.0),
        v: Vec3::new(0.0, 0.0, 0.0),
        dw: Vec3::new(0.0, 0.0, 0.0),
        a: Vec3::new(0.0, 0.0, 0.0),
    };
}

/// Workspace sized from a [`Model`]: contiguous per-body arrays written by the algorithms. Create
/// one per thread with [`Data::new`] and reuse it for every sample: the per-sample path
/// allocates nothing. Its contents are read through the values the algorithms return
/// ([`crate::algorithms::kinematics::Kinematics`], …), never directly.
///
/// ```
/// use copzmp::model::{sample, BaseJoint, Data};
/// let model = sample::random_model(0, 8, BaseJoint::Floating);
/// let data = Data::new(&model);
/// assert_eq!(data.body_count(), model.bodies().len());
/// ```
#[derive(Debug, Clone)]
pub struct Data {
    pub(crate) motion: Vec<BodyMotion>,
    /// RNEA: force of each subtree, world axes, N.
    pub(crate) force: Vec<Vec3>,
    /// RNEA: moment of each subtree about the root-frame origin, world axes, N·m.
    pub(crate) moment: Vec<Vec3>,
    /// RNEA: joint torques/forces, one per coordinate.
    pub(crate) torques: Vec<f64>,
    /// RNEA: ball-joint torques, body axes, one per ball joint.
    pub(crate) ball_torques: Vec<Vec3>,
}

impl Data {
    /// A workspace for `model`.
    /// ```
    /// use copzmp::model::{sample, BaseJoint, Data};
    /// let m = sample::random_model(0, 3, BaseJoint::Fixed);
    /// let _data = Data::new(&m);
    /// ```
    pub fn new(model: &Model) -> Self {
        let n = model.bodies.len();
        Self {
            motion: vec![BodyMotion::ZERO; n],
            force: vec![Vec3::zeros(); n],
            moment: vec![Vec3::zeros(); n],
            torques: vec![0.0; model.joint_count()],
            ball_torques: vec![Vec3::zeros(); model.balls.len()],
        }
    }

    /// Number of bodies it was sized for.
    /// ```
    /// use copzmp::model::{sample, BaseJoint, Data};
    /// let m = sample::random_model(0, 3, BaseJoint::Fixed);
    /// assert_eq!(Data::new(&m).body_count(), 3);
    /// ```
    pub fn body_count(&self) -> usize {
        self.motion.len()
    }
}

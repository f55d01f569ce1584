//! The per-sample input: base motion and joint positions, velocities, accelerations.

use super::{JointId, Model};
use crate::spatial::{Pose, Rotation, Vec3};

/// Motion of the root link frame in the world (floating base; ignored with a fixed base).
/// The motion-file convention of `docs/formats.md`: velocities in **world axes**.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseMotion {
    /// `world_from_base`: pose of the root link frame (position of its origin, m, and unit
    /// quaternion).
    pub pose: Pose,
    /// Linear velocity of the root-frame origin, m/s, world axes (`base.vx .vy .vz`).
    pub linear_velocity: Vec3,
    /// Angular velocity of the root body, rad/s, world axes (`base.wx .wy .wz`).
    pub angular_velocity: Vec3,
    /// Time derivative of [`BaseMotion::linear_velocity`] (the classical acceleration of the
    /// origin), m/s², world axes (`base.ax .ay .az`).
    pub linear_acceleration: Vec3,
    /// Time derivative of [`BaseMotion::angular_velocity`], rad/s², world axes
    /// (`base.dwx .dwy .dwz`).
    pub angular_acceleration: Vec3,
}

impl BaseMotion {
    /// At rest at `pose`.
    /// ```
    /// use copzmp::model::BaseMotion;
    /// use copzmp::spatial::Pose;
    /// assert_eq!(BaseMotion::at_rest(Pose::identity()).angular_velocity.norm(), 0.0);
    /// ```
    pub fn at_rest(pose: Pose) -> Self {
        Self {
            pose,
            linear_velocity: Vec3::zeros(),
            angular_velocity: Vec3::zeros(),
            linear_acceleration: Vec3::zeros(),
            angular_acceleration: Vec3::zeros(),
        }
    }
}

/// Whether a mimic joint follows its leader or takes its own coordinate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MimicMode {
    /// `q = multiplier · q_leader + offset` (its own coordinate is ignored). The default.
    #[default]
    FollowLeader,
    /// The joint's own coordinate is used (e.g. the motion file has a column for it).
    OwnValue,
}

/// Errors in a [`State`] given to an algorithm.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StateError {
    /// The state was made for another model.
    #[error("the state has {found} joint coordinates but the model has {expected}")]
    WrongSize {
        /// Coordinates of the model.
        expected: usize,
        /// Coordinates of the state.
        found: usize,
    },
    /// The state has another number of ball joints than the model.
    #[error("the state has {found} ball joints but the model has {expected}")]
    WrongBallCount {
        /// Ball joints of the model.
        expected: usize,
        /// Ball joints of the state.
        found: usize,
    },
    /// The [`super::Data`] workspace was made for another model.
    #[error("the workspace has {found} bodies but the model has {expected}: make it with Data::new(&model)")]
    DataMismatch {
        /// Bodies of the model.
        expected: usize,
        /// Bodies of the workspace.
        found: usize,
    },
    /// A batch call with as many outputs as inputs expected.
    #[error("{states} states but {outputs} output slots")]
    BatchLength {
        /// Number of states.
        states: usize,
        /// Number of outputs.
        outputs: usize,
    },
    /// [`State::set_mimic_mode`] on a joint that is not a mimic joint, or out of range.
    #[error("joint {index} (`{name}`) is not a mimic joint")]
    NotMimic {
        /// Joint index.
        index: usize,
        /// Joint name (empty when out of range).
        name: String,
    },
}

/// One sample of motion: base motion plus one position, velocity and acceleration per joint
/// coordinate (order of [`Model::joint_names`]) and, per spherical joint (order of
/// [`Model::ball_joints`]), a unit quaternion, an angular velocity and an angular acceleration
/// (body axes). Sized once from the model; refilling it allocates nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Floating-base motion (ignored by a fixed-base model).
    pub base: BaseMotion,
    q: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    /// Per joint: true when the coordinate is computed from its leader (mimic, FollowLeader).
    follow: Vec<bool>,
    /// Per joint: is it a mimic joint at all.
    is_mimic: Vec<bool>,
    ball_q: Vec<Rotation>,
    ball_v: Vec<Vec3>,
    ball_a: Vec<Vec3>,
}

impl State {
    /// Identity base pose, at rest, every joint at 0, mimic joints following their leaders.
    ///
    /// ```
    /// use copzmp::model::{sample, BaseJoint, State};
    /// let m = sample::random_model(2, 6, BaseJoint::Floating);
    /// let s = State::new(&m);
    /// assert_eq!(s.positions().len(), m.joint_count());
    /// ```
    pub fn new(model: &Model) -> Self {
        let n = model.joint_count();
        let is_mimic: Vec<bool> = model.joints.iter().map(|j| j.mimic.is_some()).collect();
        Self {
            base: BaseMotion::at_rest(Pose::identity()),
            q: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            follow: is_mimic.clone(),
            is_mimic,
            ball_q: vec![Rotation::identity(); model.balls.len()],
            ball_v: vec![Vec3::zeros(); model.balls.len()],
            ball_a: vec![Vec3::zeros(); model.balls.len()],
        }
    }

    /// Ball-joint orientations: `joint_from_body` as a unit quaternion, one per
    /// [`Model::ball_joints`] (identity in a new state).
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder, State};
    /// use copzmp::spatial::{Point3, Pose, Rotation};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Fixed, "base", i);
    /// let root = b.root();
    /// b.add_spherical(root, "head", "neck", Pose::identity(), i).unwrap();
    /// let m = b.build().unwrap();
    /// let mut s = State::new(&m);
    /// assert_eq!(s.ball_rotations(), &[Rotation::identity()]);
    /// s.ball_rotations_mut()[0] = Rotation::from_euler_angles(0.1, 0.0, 0.0);
    /// s.ball_velocities_mut()[0].x = 1.0;  // rad/s about the body x axis
    /// s.ball_accelerations_mut()[0].y = 2.0;
    /// assert_eq!((s.ball_velocities()[0].x, s.ball_accelerations()[0].y), (1.0, 2.0));
    /// ```
    pub fn ball_rotations(&self) -> &[Rotation] {
        &self.ball_q
    }
    /// Ball-joint orientations, mutable (keep them unit quaternions).
    pub fn ball_rotations_mut(&mut self) -> &mut [Rotation] {
        &mut self.ball_q
    }
    /// Ball-joint angular velocities of the body relative to its parent, rad/s, **body axes**
    /// (MuJoCo's `qvel` of a ball joint).
    pub fn ball_velocities(&self) -> &[Vec3] {
        &self.ball_v
    }
    /// Ball-joint angular velocities, mutable.
    pub fn ball_velocities_mut(&mut self) -> &mut [Vec3] {
        &mut self.ball_v
    }
    /// Time derivatives of the components of [`State::ball_velocities`], rad/s², body axes
    /// (MuJoCo's `qacc` of a ball joint).
    pub fn ball_accelerations(&self) -> &[Vec3] {
        &self.ball_a
    }
    /// Ball-joint angular accelerations, mutable.
    pub fn ball_accelerations_mut(&mut self) -> &mut [Vec3] {
        &mut self.ball_a
    }

    /// The three ball-joint arrays at once (orientations, velocities, accelerations), mutable.
    pub fn balls_mut(&mut self) -> (&mut [Rotation], &mut [Vec3], &mut [Vec3]) {
        (&mut self.ball_q, &mut self.ball_v, &mut self.ball_a)
    }

    /// Ball joint `b`: orientation, velocity, acceleration (for the per-sample loops).
    #[inline]
    pub(crate) fn ball(&self, b: usize) -> (&Rotation, &Vec3, &Vec3) {
        (&self.ball_q[b], &self.ball_v[b], &self.ball_a[b])
    }

    /// Joint positions, rad or m.
    /// ```
    /// use copzmp::model::{sample, BaseJoint, State};
    /// let m = sample::random_model(2, 6, BaseJoint::Floating);
    /// let mut s = State::new(&m);
    /// assert!(s.positions().iter().all(|q| *q == 0.0));
    /// ```
    pub fn positions(&self) -> &[f64] {
        &self.q
    }
    /// Joint positions, mutable.
    ///
    /// ```
    /// use copzmp::model::{sample, BaseJoint, State};
    /// let m = sample::random_model(2, 6, BaseJoint::Floating);
    /// let mut s = State::new(&m);
    /// s.positions_mut()[m.joint_id("joint_1").unwrap().0] = 0.5;
    /// assert_eq!(s.positions()[0], 0.5);
    /// ```
    pub fn positions_mut(&mut self) -> &mut [f64] {
        &mut self.q
    }
    /// Joint velocities, rad/s or m/s.
    /// ```
    /// use copzmp::model::{sample, BaseJoint, State};
    /// let m = sample::random_model(2, 6, BaseJoint::Floating);
    /// let mut s = State::new(&m);
    /// assert_eq!(s.velocities().len(), 5);
    /// ```
    pub fn velocities(&self) -> &[f64] {
        &self.v
    }
    /// Joint velocities, mutable.
    /// ```
    /// use copzmp::model::{sample, BaseJoint, State};
    /// let m = sample::random_model(2, 6, BaseJoint::Floating);
    /// let mut s = State::new(&m);
    /// s.velocities_mut()[1] = 2.0;
    /// assert_eq!(s.velocities()[1], 2.0);
    /// ```
    pub fn velocities_mut(&mut self) -> &mut [f64] {
        &mut self.v
    }
    /// Joint accelerations, rad/s² or m/s².
    /// ```
    /// use copzmp::model::{sample, BaseJoint, State};
    /// let m = sample::random_model(2, 6, BaseJoint::Floating);
    /// let mut s = State::new(&m);
    /// assert_eq!(s.accelerations().len(), 5);
    /// ```
    pub fn accelerations(&self) -> &[f64] {
        &self.a
    }
    /// Joint accelerations, mutable.
    /// ```
    /// use copzmp::model::{sample, BaseJoint, State};
    /// let m = sample::random_model(2, 6, BaseJoint::Floating);
    /// let mut s = State::new(&m);
    /// s.accelerations_mut()[4] = -1.0;
    /// assert_eq!(s.accelerations()[4], -1.0);
    /// ```
    pub fn accelerations_mut(&mut self) -> &mut [f64] {
        &mut self.a
    }

    /// All three joint arrays at once (positions, velocities, accelerations), mutable.
    /// ```
    /// use copzmp::model::{sample, BaseJoint, State};
    /// let m = sample::random_model(2, 6, BaseJoint::Floating);
    /// let mut s = State::new(&m);
    /// let (q, v, a) = s.joints_mut();
    /// q[0] = 1.0; v[0] = 2.0; a[0] = 3.0;
    /// assert_eq!((s.positions()[0], s.velocities()[0], s.accelerations()[0]), (1.0, 2.0, 3.0));
    /// ```
    pub fn joints_mut(&mut self) -> (&mut [f64], &mut [f64], &mut [f64]) {
        (&mut self.q, &mut self.v, &mut self.a)
    }

    /// Chooses whether mimic joint `joint` follows its leader (default) or uses its own
    /// coordinate. Errors if `joint` is not a mimic joint.
    ///
    /// ```
    /// use copzmp::model::{sample, BaseJoint, MimicMode, State};
    /// let m = sample::random_model(2, 6, BaseJoint::Floating);
    /// let mut s = State::new(&m);
    /// assert!(s.set_mimic_mode(copzmp::model::JointId(0), MimicMode::OwnValue).is_err());
    /// ```
    pub fn set_mimic_mode(&mut self, joint: JointId, mode: MimicMode) -> Result<(), StateError> {
        match self.is_mimic.get(joint.0) {
            Some(true) => {
                self.follow[joint.0] = mode == MimicMode::FollowLeader;
                Ok(())
            }
            _ => Err(StateError::NotMimic {
                index: joint.0,
                name: String::new(),
            }),
        }
    }

    /// The mode of joint `joint` (`None` when it is not a mimic joint).
    /// ```
    /// use copzmp::model::{sample, BaseJoint, State};
    /// let m = sample::random_model(2, 6, BaseJoint::Floating);
    /// let mut s = State::new(&m);
    /// assert_eq!(s.mimic_mode(copzmp::model::JointId(0)), None); // random models have no mimic joint
    /// ```
    pub fn mimic_mode(&self, joint: JointId) -> Option<MimicMode> {
        match self.is_mimic.get(joint.0) {
            Some(true) => Some(if self.follow[joint.0] {
                MimicMode::FollowLeader
            } else {
                MimicMode::OwnValue
            }),
            _ => None,
        }
    }

    /// The position, velocity and acceleration actually used for joint `j` (mimic resolved).
    #[inline]
    pub(crate) fn effective(&self, j: usize, mimic: Option<(usize, f64, f64)>) -> (f64, f64, f64) {
        match mimic {
            Some((l, m, o)) if self.follow[j] => (m * self.q[l] + o, m * self.v[l], m * self.a[l]),
            _ => (self.q[j], self.v[j], self.a[j]),
        }
    }

    /// Checks that this state fits `model`.
    pub(crate) fn check(&self, model: &Model) -> Result<(), StateError> {
        let n = model.joint_count();
        if self.q.len() != n || self.follow.len() != n {
            return Err(StateError::WrongSize {
                expected: n,
                found: self.q.len(),
            });
        }
        let nb = model.balls.len();
        if self.ball_q.len() != nb || self.ball_v.len() != nb || self.ball_a.len() != nb {
            return Err(StateError::WrongBallCount {
                expected: nb,
                found: self.ball_q.len(),
            });
        }
        Ok(())
    }
}

/// A joint-space motion sampled in time, as the algorithms see it: the sample times and a way to
/// fill a reused [`State`] with sample `i`, allocation free. Implemented by the motion-file
/// reader's `io::motion::Motion`; the algorithms take `&impl JointMotion`, so they need
/// no reader (floors: model < algorithms < io).
pub trait JointMotion {
    /// Sample times, s.
    fn times(&self) -> &[f64];
    /// A state for `model` to be filled by [`JointMotion::fill_state`].
    fn new_state(&self, model: &Model) -> State;
    /// Writes sample `i` into `state`; false (state unchanged) when `i` is out of range or
    /// `state` has another size.
    fn fill_state(&self, i: usize, state: &mut State) -> bool;
}

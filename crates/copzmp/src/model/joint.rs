//! Joints: how a body moves relative to its parent.

use super::{BallId, JointId};
use crate::spatial::UnitVec3;

/// How the root body moves relative to the world.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BaseJoint {
    /// Free-flyer: the root pose, velocity and acceleration are inputs ([`super::BaseMotion`]).
    /// The default for legged robots.
    #[default]
    Floating,
    /// The root link frame is the world frame (manipulators, robots on a stand).
    Fixed,
}

/// The joint that moves a body relative to its parent. The body frame is the joint frame
/// (`parent_from_joint` in [`super::Body`]) moved by the joint.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum JointKind {
    /// The root body (moved by the [`BaseJoint`]).
    Root,
    /// Rotation by `q` (rad) about `axis` (joint frame, right hand); URDF `revolute` and
    /// `continuous`.
    Revolute {
        /// Unit axis in the joint frame.
        axis: UnitVec3,
        /// The joint's coordinate.
        joint: JointId,
    },
    /// Translation by `q` (m) along `axis` (joint frame); URDF `prismatic`.
    Prismatic {
        /// Unit axis in the joint frame.
        axis: UnitVec3,
        /// The joint's coordinate.
        joint: JointId,
    },
    /// Rotation of any orientation about the joint-frame origin (MJCF `ball`, URDF has none):
    /// the body frame is the joint frame rotated by the unit quaternion
    /// [`super::State::ball_rotations`]`[ball]`; its velocity and acceleration are the angular
    /// velocity of the body relative to its parent and that vector's time derivative, both in
    /// **body axes** (MuJoCo's `qvel`/`qacc` of a ball joint).
    Spherical {
        /// The ball joint's index in the state's ball arrays.
        ball: BallId,
    },
}

/// URDF `<mimic>`: `q = multiplier · q_leader + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mimic {
    /// The joint followed (never itself a mimic joint).
    pub leader: JointId,
    /// Multiplier (URDF default 1).
    pub multiplier: f64,
    /// Offset, rad or m (URDF default 0).
    pub offset: f64,
}

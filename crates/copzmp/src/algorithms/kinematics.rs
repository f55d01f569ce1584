//! Forward kinematics with velocities and accelerations: one pass over the bodies in
//! topological order, everything in world axes.
//!
//! For body `c` moved by joint of unit world axis `s` from parent `p`, with `r = o_c − o_p`
//! (origins, world):
//! - revolute: `ω_c = ω_p + s q̇`, `v_c = v_p + ω_p × r`, `α_c = α_p + s q̈ + ω_p × s q̇`,
//!   `a_c = a_p + α_p × r + ω_p × (ω_p × r)`;
//! - prismatic: `ω_c = ω_p`, `v_c = v_p + ω_p × r + s q̇`, `α_c = α_p`,
//!   `a_c = a_p + α_p × r + ω_p × (ω_p × r) + 2 ω_p × s q̇ + s q̈`,
//!
//! - spherical, with `R_c` the body rotation (world), `q̇`, `q̈` the relative angular velocity and
//!   its derivative in body axes: `ω_c = ω_p + R_c q̇`, `v_c = v_p + ω_p × r`,
//!   `α_c = α_p + R_c q̈ + ω_p × R_c q̇`, `a_c` as for revolute (from `d/dt (R_c q̇) = R_c q̈ +
//!   ω_c × R_c q̇` and `ω_c × R_c q̇ = ω_p × R_c q̇`),
//!
//! where `v` and `a` are the velocity and the classical acceleration of the body-frame origin.

use crate::model::data::BodyMotion;
use crate::model::{BaseJoint, BodyId, Data, FrameId, Model, State, StateError};
use crate::spatial::{Point3, Pose, Rotation, Twist, Vec3};
use nalgebra::{Matrix3, Rotation3, Translation3};

/// The acceleration field of a rigid body: classical acceleration `a_Q` (m/s²) of the body point
/// at [`Acceleration::point`] and angular acceleration `α` (rad/s²), world axes.
/// `a_P = a_Q + α × QP + ω × (ω × QP)` needs the angular velocity too
/// ([`Acceleration::linear_at`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Acceleration {
    /// Classical (not spatial-algebra) acceleration of the body point at `point`, m/s², world.
    pub linear: Vec3,
    /// Angular acceleration, rad/s², world.
    pub angular: Vec3,
    /// Reference point, m, world.
    pub point: Point3,
}

impl Acceleration {
    /// Classical acceleration of the body point at `p`, given the body's angular velocity `w`
    /// (rad/s, world): `a_P = a_Q + α × QP + ω × (ω × QP)`.
    ///
    /// ```
    /// use copzmp::algorithms::kinematics::Acceleration;
    /// use copzmp::spatial::{Point3, Vec3};
    /// let spin = Acceleration { linear: Vec3::zeros(), angular: Vec3::zeros(), point: Point3::origin() };
    /// // Centripetal: 2 rad/s about z at 0.5 m gives 2 m/s² toward the axis.
    /// let a = spin.linear_at(&Point3::new(0.5, 0.0, 0.0), &Vec3::new(0.0, 0.0, 2.0));
    /// assert!((a - Vec3::new(-2.0, 0.0, 0.0)).norm() < 1e-12);
    /// ```
    pub fn linear_at(&self, p: &Point3, w: &Vec3) -> Vec3 {
        let r = p - self.point;
        self.linear + self.angular.cross(&r) + w.cross(&w.cross(&r))
    }
}

/// The result of [`forward_kinematics`]: world pose, velocity and acceleration of every body,
/// read through the frame and body queries. Pass it to [`crate::algorithms::centroidal`],
/// [`crate::algorithms::com`] and [`crate::algorithms::rnea`].
#[derive(Debug)]
pub struct Kinematics<'a> {
    pub(crate) model: &'a Model,
    pub(crate) data: &'a mut Data,
}

/// Rotation by `q` about unit axis `u`: `cos q I + sin q [u]× + (1 − cos q) u uᵀ` (Rodrigues).
#[inline(always)]
fn axis_rotation(u: &Vec3, q: f64) -> Matrix3<f64> {
    let (s, c) = q.sin_cos();
    let t = 1.0 - c;
    let (x, y, z) = (u.x, u.y, u.z);
    Matrix3::new(
        c + t * x * x,
        t * x * y - s * z,
        t * x * z + s * y,
        t * x * y + s * z,
        c + t * y * y,
        t * y * z - s * x,
        t * x * z - s * y,
        t * y * z + s * x,
        c + t * z * z,
    )
}

/// `rot · R(axis, q)` for a coordinate axis `±e_i` (two columns mixed, 12 products) or a
/// generic one (Rodrigues, full product).
#[inline(always)]
fn rotate_about_axis(
    rot: &Matrix3<f64>,
    index: u8,
    sign: f64,
    axis: &Vec3,
    q: f64,
) -> Matrix3<f64> {
    let (s, c) = (sign * q).sin_cos();
    let mut out = *rot;
    let (i, j) = match index {
        0 => (1, 2),
        1 => (2, 0),
        2 => (0, 1),
        _ => return rot * axis_rotation(axis, q),
    };
    // Rotation about e_k mixes columns (i, j) with (k, i, j) cyclic: col_i' = c col_i + s col_j,
    // col_j' = −s col_i + c col_j.
    let ci = rot.column(i).into_owned();
    let cj = rot.column(j).into_owned();
    out.set_column(i, &(ci * c + cj * s));
    out.set_column(j, &(cj * c - ci * s));
    out
}

/// Forward kinematics of one sample: positions, velocities and accelerations of every body in
/// world axes (equations in the module doc), written into `data` and returned as a
/// [`Kinematics`] borrowing it. Allocates nothing.
///
/// Errors when `state` or `data` were made for another model.
///
/// ```
/// use copzmp::algorithms::kinematics::forward_kinematics;
/// use copzmp::model::{sample, BaseJoint, Data, State};
/// let model = sample::random_model(3, 6, BaseJoint::Fixed);
/// let mut data = Data::new(&model);
/// let state = State::new(&model);
/// let kin = forward_kinematics(&model, &mut data, &state).unwrap();
/// let root = model.frame_id("body_0").unwrap();
/// assert_eq!(kin.frame_pose(root), copzmp::spatial::Pose::identity()); // fixed base = world
/// ```
pub fn forward_kinematics<'a>(
    model: &'a Model,
    data: &'a mut Data,
    state: &State,
) -> Result<Kinematics<'a>, StateError> {
    state.check(model)?;
    let n = model.consts.len();
    if data.motion.len() != n
        || data.torques.len() != model.joint_count()
        || data.ball_torques.len() != model.balls.len()
    {
        return Err(StateError::DataMismatch {
            expected: n,
            found: data.motion.len(),
        });
    }
    let m = &mut data.motion[..];
    m[0] = match model.base {
        BaseJoint::Fixed => BodyMotion::ZERO,
        BaseJoint::Floating => {
            let b = &state.base;
            BodyMotion {
                rot: b.pose.rotation.to_rotation_matrix().into_inner(),
                pos: b.pose.translation.vector,
                w: b.angular_velocity,
                v: b.linear_velocity,
                dw: b.angular_acceleration,
                a: b.linear_acceleration,
            }
        }
    };
    for i in 1..n {
        let c = &model.consts[i];
        let p = m[c.parent];
        if c.kind == 3 {
            let rot_joint = if c.parent_rot_is_identity {
                p.rot
            } else {
                p.rot * c.parent_rot
            };
            let (quat, wd, wdd) = state.ball(c.coord);
            let rot = rot_joint * quat.to_rotation_matrix().into_inner();
            let r = p.rot * c.parent_trans;
            let w_rel = rot * wd;
            let w_r = p.w.cross(&r);
            m[i] = BodyMotion {
                rot,
                pos: p.pos + r,
                w: p.w + w_rel,
                v: p.v + w_r,
                dw: p.dw + rot * wdd + p.w.cross(&w_rel),
                a: p.a + p.dw.cross(&r) + p.w.cross(&w_r),
            };
            continue;
        }
        let (q, qd, qdd) = state.effective(c.coord, c.mimic);
        let rot_joint = if c.parent_rot_is_identity {
            p.rot
        } else {
            p.rot * c.parent_rot
        };
        let s = if c.axis_index < 3 {
            rot_joint.column(c.axis_index as usize) * c.axis_sign
        } else {
            rot_joint * c.axis
        };
        let r_joint = p.rot * c.parent_trans;
        let body = if c.kind == 1 {
            let r = r_joint;
            let sqd = s * qd;
            let w_r = p.w.cross(&r);
            BodyMotion {
                rot: rotate_about_axis(&rot_joint, c.axis_index, c.axis_sign, &c.axis, q),
                pos: p.pos + r,
                w: p.w + sqd,
                v: p.v + w_r,
                dw: p.dw + s * qdd + p.w.cross(&sqd),
                a: p.a + p.dw.cross(&r) + p.w.cross(&w_r),
            }
        } else {
            let r = r_joint + s * q;
            let sqd = s * qd;
            let w_r = p.w.cross(&r);
            BodyMotion {
                rot: rot_joint,
                pos: p.pos + r,
                w: p.w,
                v: p.v + w_r + sqd,
                dw: p.dw,
                a: p.a + p.dw.cross(&r) + p.w.cross(&w_r) + p.w.cross(&sqd) * 2.0 + s * qdd,
            }
        };
        m[i] = body;
    }
    Ok(Kinematics { model, data })
}

impl Kinematics<'_> {
    /// The model.
    /// ```
    /// use copzmp::algorithms::kinematics::forward_kinematics;
    /// use copzmp::model::{sample, BaseJoint, BodyId, Data};
    /// let model = sample::random_model(3, 6, BaseJoint::Floating);
    /// let state = sample::random_state(&model, 1);
    /// let mut data = Data::new(&model);
    /// let kin = forward_kinematics(&model, &mut data, &state).unwrap();
    /// assert_eq!(kin.model().joint_count(), 5);
    /// ```
    pub fn model(&self) -> &Model {
        self.model
    }

    /// Pose `world_from_body` of a body frame.
    ///
    /// Panics if `body` is not a body of this model (ids come from the model's lookups).
    /// ```
    /// use copzmp::algorithms::kinematics::forward_kinematics;
    /// use copzmp::model::{sample, BaseJoint, BodyId, Data};
    /// let model = sample::random_model(3, 6, BaseJoint::Floating);
    /// let state = sample::random_state(&model, 1);
    /// let mut data = Data::new(&model);
    /// let kin = forward_kinematics(&model, &mut data, &state).unwrap();
    /// assert_eq!(kin.body_pose(BodyId(0)).translation, state.base.pose.translation);
    /// ```
    pub fn body_pose(&self, body: BodyId) -> Pose {
        let b = &self.data.motion[body.0];
        to_pose(&b.rot, &b.pos)
    }

    /// Velocity of a body: linear velocity of its frame origin and angular velocity, world axes,
    /// referred to the frame origin.
    ///
    /// Panics if `body` is not a body of this model.
    /// ```
    /// use copzmp::algorithms::kinematics::forward_kinematics;
    /// use copzmp::model::{sample, BaseJoint, BodyId, Data};
    /// let model = sample::random_model(3, 6, BaseJoint::Floating);
    /// let state = sample::random_state(&model, 1);
    /// let mut data = Data::new(&model);
    /// let kin = forward_kinematics(&model, &mut data, &state).unwrap();
    /// assert_eq!(kin.body_velocity(BodyId(0)).linear, state.base.linear_velocity);
    /// ```
    pub fn body_velocity(&self, body: BodyId) -> Twist {
        let b = &self.data.motion[body.0];
        Twist::new(b.v, b.w, Point3::from(b.pos))
    }

    /// Acceleration of a body, referred to its frame origin, world axes.
    ///
    /// Panics if `body` is not a body of this model.
    /// ```
    /// use copzmp::algorithms::kinematics::forward_kinematics;
    /// use copzmp::model::{sample, BaseJoint, BodyId, Data};
    /// let model = sample::random_model(3, 6, BaseJoint::Floating);
    /// let state = sample::random_state(&model, 1);
    /// let mut data = Data::new(&model);
    /// let kin = forward_kinematics(&model, &mut data, &state).unwrap();
    /// assert_eq!(kin.body_acceleration(BodyId(0)).angular, state.base.angular_acceleration);
    /// ```
    pub fn body_acceleration(&self, body: BodyId) -> Acceleration {
        let b = &self.data.motion[body.0];
        Acceleration {
            linear: b.a,
            angular: b.dw,
            point: Point3::from(b.pos),
        }
    }

    /// Pose `world_from_frame` of a named frame (e.g. a sole or an F/T sensor link).
    ///
    /// Panics if `frame` is not a frame of this model (ids come from [`Model::frame_id`]).
    ///
    /// ```
    /// use copzmp::algorithms::kinematics::forward_kinematics;
    /// use copzmp::model::{sample, BaseJoint, Data};
    /// let model = sample::random_model(3, 6, BaseJoint::Floating);
    /// let state = sample::random_state(&model, 1);
    /// let mut data = Data::new(&model);
    /// let kin = forward_kinematics(&model, &mut data, &state).unwrap();
    /// let base = kin.frame_pose(model.frame_id("body_0").unwrap());
    /// assert!((base.translation.vector - state.base.pose.translation.vector).norm() < 1e-12);
    /// ```
    pub fn frame_pose(&self, frame: FrameId) -> Pose {
        let f = &self.model.frames[frame.0];
        self.body_pose(f.body) * f.body_from_frame
    }

    /// Velocity of a named frame: linear velocity of its origin and angular velocity, world axes
    /// (referred to the frame origin).
    ///
    /// Panics if `frame` is not a frame of this model.
    ///
    /// ```
    /// use copzmp::algorithms::kinematics::forward_kinematics;
    /// use copzmp::model::{sample, BaseJoint, Data};
    /// let model = sample::random_model(3, 6, BaseJoint::Floating);
    /// let state = sample::random_state(&model, 1);
    /// let mut data = Data::new(&model);
    /// let kin = forward_kinematics(&model, &mut data, &state).unwrap();
    /// let t = kin.frame_velocity(model.frame_id("body_0").unwrap());
    /// assert_eq!(t.angular, state.base.angular_velocity);
    /// ```
    pub fn frame_velocity(&self, frame: FrameId) -> Twist {
        let f = &self.model.frames[frame.0];
        let origin = self.frame_origin(frame);
        self.body_velocity(f.body).at(origin)
    }

    /// Acceleration of a named frame: classical acceleration of its origin and angular
    /// acceleration, world axes (referred to the frame origin).
    ///
    /// Panics if `frame` is not a frame of this model.
    ///
    /// ```
    /// use copzmp::algorithms::kinematics::forward_kinematics;
    /// use copzmp::model::{sample, BaseJoint, Data};
    /// let model = sample::random_model(3, 6, BaseJoint::Floating);
    /// let state = sample::random_state(&model, 1);
    /// let mut data = Data::new(&model);
    /// let kin = forward_kinematics(&model, &mut data, &state).unwrap();
    /// let a = kin.frame_acceleration(model.frame_id("body_0").unwrap());
    /// assert_eq!(a.linear, state.base.linear_acceleration);
    /// ```
    pub fn frame_acceleration(&self, frame: FrameId) -> Acceleration {
        let f = &self.model.frames[frame.0];
        let b = &self.data.motion[f.body.0];
        let origin = self.frame_origin(frame);
        let acc = self.body_acceleration(f.body);
        Acceleration {
            linear: acc.linear_at(&origin, &b.w),
            angular: b.dw,
            point: origin,
        }
    }

    fn frame_origin(&self, frame: FrameId) -> Point3 {
        let f = &self.model.frames[frame.0];
        let b = &self.data.motion[f.body.0];
        Point3::from(b.pos + b.rot * f.body_from_frame.translation.vector)
    }
}

pub(crate) fn to_pose(rot: &Matrix3<f64>, pos: &Vec3) -> Pose {
    Pose::from_parts(
        Translation3::from(*pos),
        Rotation::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*rot)),
    )
}

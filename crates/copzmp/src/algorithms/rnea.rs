//! Recursive Newton–Euler inverse dynamics (Luh, Walker & Paul 1980) on the kinematics of one
//! sample: the wrench each joint transmits, the joint torques, and the wrench the floating base
//! must receive from the environment.
//!
//! Backward pass, leaves to root, world axes, moments about the root origin `O_0`:
//! `f_i = m_i (a_Gi − g) + Σ_children f_c`,
//! `n_i = I_i α_i + ω_i × I_i ω_i + O_0G_i × m_i (a_Gi − g) + Σ_children n_c`.
//! `(f_0, n_0)` is the base wrench. Section III-B of Sardain & Bessonnet (2004): it is exactly
//! minus the gravito-inertial wrench of eqs. (8)–(9).

use super::kinematics::Kinematics;
use crate::spatial::{Point3, Vec3, Wrench};

/// The result of [`inverse_dynamics`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InverseDynamics<'a> {
    /// The wrench the world must apply to the root body for the motion to happen (N, N·m), about
    /// the root-frame origin, world axes. With a fixed base: the reaction of the fixation.
    pub base_wrench: Wrench,
    /// Joint torques (N·m, revolute) or forces (N, prismatic) the actuators must supply, one per
    /// coordinate ([`crate::model::Model::joint_names`] order). A mimic joint that follows its
    /// leader still gets its own torque here (what its constraint must transmit).
    pub joint_torques: &'a [f64],
}

/// RNEA: base wrench and joint torques for the sample of `kin` under `gravity` (m/s², world).
/// Allocates nothing (writes the workspace).
///
/// ```
/// use copzmp::algorithms::{centroidal, kinematics::forward_kinematics, rnea::inverse_dynamics};
/// use copzmp::balance::STANDARD_GRAVITY;
/// use copzmp::model::{sample, BaseJoint, Data};
/// let model = sample::random_model(4, 7, BaseJoint::Floating);
/// let state = sample::random_state(&model, 4);
/// let mut data = Data::new(&model);
/// let mut kin = forward_kinematics(&model, &mut data, &state).unwrap();
/// let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, STANDARD_GRAVITY);
/// let id = inverse_dynamics(&mut kin, STANDARD_GRAVITY);
/// let sum = id.base_wrench.plus(&gi); // Section III-B: base wrench = −gravito-inertial wrench
/// assert!(sum.force.norm() < 1e-9 && sum.moment.norm() < 1e-9);
/// ```
pub fn inverse_dynamics<'k>(kin: &'k mut Kinematics<'_>, gravity: Vec3) -> InverseDynamics<'k> {
    let model = kin.model;
    let data = &mut *kin.data;
    let consts = &model.consts;
    let motion = &data.motion;
    let p0 = motion[0].pos;
    for (i, (c, b)) in consts.iter().zip(motion.iter()).enumerate() {
        let w_l = b.rot.tr_mul(&b.w);
        let dw_l = b.rot.tr_mul(&b.dw);
        let tau_l = c.inertia * dw_l + w_l.cross(&(c.inertia * w_l));
        let r = b.rot * c.com;
        let a = b.a + b.dw.cross(&r) + b.w.cross(&b.w.cross(&r));
        let f = (a - gravity) * c.mass;
        data.force[i] = f;
        data.moment[i] = b.rot * tau_l + (b.pos - p0 + r).cross(&f);
    }
    for i in (1..consts.len()).rev() {
        let c = &consts[i];
        let (f, n) = (data.force[i], data.moment[i]);
        let b = &motion[i];
        let rot_joint = if c.parent_rot_is_identity {
            motion[c.parent].rot
        } else {
            motion[c.parent].rot * c.parent_rot
        };
        let s = if c.axis_index < 3 {
            rot_joint.column(c.axis_index as usize) * c.axis_sign
        } else {
            rot_joint * c.axis
        };
        data.torques[c.coord] = if c.kind == 1 {
            // Moment about the joint point (the body origin), M_P = M_Q + R × QP.
            (n + f.cross(&(b.pos - p0))).dot(&s)
        } else {
            f.dot(&s)
        };
        data.force[c.parent] += f;
        data.moment[c.parent] += n;
    }
    InverseDynamics {
        base_wrench: Wrench::new(data.force[0], data.moment[0], Point3::from(p0)),
        joint_torques: &data.torques,
    }
}

//! Centroidal momentum, its rate, and the gravito-inertial wrench of the whole body
//! (Sardain & Bessonnet 2004, eqs. 8–9), from one forward pass and a sum over the bodies.
//!
//! For body `i` of mass `m_i`, CoM `G_i`, rotational inertia `I_i` (about `G_i`, world axes),
//! angular velocity `ω_i` and acceleration `α_i`:
//! - `m a_G = Σ m_i a_Gi`;
//! - `H_G = Σ m_i GG_i × v_Gi + I_i ω_i`;
//! - `dH_G/dt = Σ m_i GG_i × a_Gi + I_i α_i + ω_i × I_i ω_i` (the terms
//!   `Σ (v_Gi − v_G) × m_i v_Gi` cancel).
//!
//! The sums are taken about the root origin `O_0` and moved to `G` at the end
//! (`dH_G = dH_O0 − O_0G × m a_G`), so one pass suffices.

use super::kinematics::{forward_kinematics, Kinematics};
use crate::balance::gravito_inertial_wrench;
use crate::model::{Data, Model, State, StateError};
use crate::spatial::{Point3, Vec3, Wrench};

/// Mass, CoM and the centroidal momentum with its rate (world axes, about the CoM). The fields
/// match Pinocchio's `data.com[0]`, `data.hg`, `data.dhg` with a world-aligned CoM frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CentroidalDynamics {
    /// Total mass `m`, kg.
    pub mass: f64,
    /// CoM `G`, m, world.
    pub com: Point3,
    /// `v_G`, m/s.
    pub com_velocity: Vec3,
    /// `a_G`, m/s².
    pub com_acceleration: Vec3,
    /// Linear momentum `m v_G`, kg·m/s.
    pub linear_momentum: Vec3,
    /// Angular momentum `H_G` about the CoM, kg·m²/s, world axes.
    pub angular_momentum: Vec3,
    /// `dH_G/dt`, N·m, world axes.
    pub angular_momentum_rate: Vec3,
}

impl CentroidalDynamics {
    /// `m a_G`, N (the linear part of Pinocchio's `dhg`).
    /// ```
    /// use copzmp::algorithms::{centroidal::centroidal_dynamics, kinematics::forward_kinematics};
    /// use copzmp::model::{sample, BaseJoint, Data};
    /// let model = sample::random_model(5, 8, BaseJoint::Floating);
    /// let state = sample::random_state(&model, 2);
    /// let mut data = Data::new(&model);
    /// let c = centroidal_dynamics(&forward_kinematics(&model, &mut data, &state).unwrap());
    /// assert_eq!(c.mass_times_com_acceleration(), c.com_acceleration * c.mass);
    /// ```
    pub fn mass_times_com_acceleration(&self) -> Vec3 {
        self.com_acceleration * self.mass
    }
}

/// CoM, its velocity and acceleration, the centroidal momentum and its rate (module-doc sums),
/// from one sample's kinematics.
///
/// ```
/// use copzmp::algorithms::{centroidal::centroidal_dynamics, kinematics::forward_kinematics};
/// use copzmp::model::{sample, BaseJoint, Data};
/// let model = sample::random_model(5, 8, BaseJoint::Floating);
/// let state = sample::random_state(&model, 2);
/// let mut data = Data::new(&model);
/// let c = centroidal_dynamics(&forward_kinematics(&model, &mut data, &state).unwrap());
/// assert!((c.mass - model.total_mass()).abs() < 1e-12);
/// ```
pub fn centroidal_dynamics(kin: &Kinematics<'_>) -> CentroidalDynamics {
    let consts = &kin.model.consts;
    let motion = &kin.data.motion;
    let p0 = motion[0].pos;
    let (mut sx, mut sv, mut sa) = (Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
    let (mut h0, mut dh0) = (Vec3::zeros(), Vec3::zeros());
    for (c, b) in consts.iter().zip(motion.iter()) {
        let w_l = b.rot.tr_mul(&b.w);
        let dw_l = b.rot.tr_mul(&b.dw);
        let iw_l = c.inertia * w_l;
        let tau_l = c.inertia * dw_l + w_l.cross(&iw_l);
        let r = b.rot * c.com;
        let w_r = b.w.cross(&r);
        let x = b.pos - p0 + r;
        let v = b.v + w_r;
        let a = b.a + b.dw.cross(&r) + b.w.cross(&w_r);
        sx += x * c.mass;
        sv += v * c.mass;
        sa += a * c.mass;
        h0 += x.cross(&v) * c.mass + b.rot * iw_l;
        dh0 += x.cross(&a) * c.mass + b.rot * tau_l;
    }
    let m = kin.model.total_mass;
    let og = sx / m;
    CentroidalDynamics {
        mass: m,
        com: Point3::from(p0 + og),
        com_velocity: sv / m,
        com_acceleration: sa / m,
        linear_momentum: sv,
        angular_momentum: h0 - og.cross(&sv),
        angular_momentum_rate: dh0 - og.cross(&sa),
    }
}

/// Eqs. (8)–(9) directly: the gravito-inertial wrench `(m g − m a_G, −dH_G/dt)` about the CoM,
/// world axes, from one sample's kinematics (the momentum itself is not formed). Feed it to
/// [`crate::balance::zero_moment_point`].
///
/// * `gravity` — m/s², world (e.g. [`crate::balance::STANDARD_GRAVITY`]).
///
/// ```
/// use copzmp::algorithms::{centroidal, kinematics::forward_kinematics};
/// use copzmp::balance::{zero_moment_point, STANDARD_GRAVITY};
/// use copzmp::model::{sample, BaseJoint, Data, State};
/// use copzmp::spatial::Plane;
/// let model = sample::random_model(5, 8, BaseJoint::Floating);
/// let mut data = Data::new(&model);
/// let state = State::new(&model); // at rest: the ZMP is below the CoM
/// let kin = forward_kinematics(&model, &mut data, &state).unwrap();
/// let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, STANDARD_GRAVITY);
/// let zmp = zero_moment_point(&gi, &Plane::horizontal(-2.0), 5.0).unwrap();
/// assert!((zmp.point.x - gi.point.x).abs() < 1e-12);
/// ```
#[doc(alias = "ZMP")]
pub fn whole_body_gravito_inertial_wrench(kin: &Kinematics<'_>, gravity: Vec3) -> Wrench {
    let consts = &kin.model.consts;
    let motion = &kin.data.motion;
    let p0 = motion[0].pos;
    let (mut sx, mut sa, mut dh0) = (Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
    for (c, b) in consts.iter().zip(motion.iter()) {
        let w_l = b.rot.tr_mul(&b.w);
        let dw_l = b.rot.tr_mul(&b.dw);
        let tau_l = c.inertia * dw_l + w_l.cross(&(c.inertia * w_l));
        let r = b.rot * c.com;
        let x = b.pos - p0 + r;
        let a = b.a + b.dw.cross(&r) + b.w.cross(&b.w.cross(&r));
        let ma = a * c.mass;
        sx += x * c.mass;
        sa += ma;
        dh0 += x.cross(&ma) + b.rot * tau_l;
    }
    let m = kin.model.total_mass;
    let og = sx / m;
    let dh_g = dh0 - og.cross(&sa);
    gravito_inertial_wrench(m, Point3::from(p0 + og), sa / m, dh_g, gravity) // eqs. (8), (9)
}

/// [`whole_body_gravito_inertial_wrench`] of many samples, in parallel over the cores (rayon; one [`Data`]
/// per worker, none per sample). `out[k]` receives the wrench of `states[k]`.
///
/// ```
/// use copzmp::algorithms::centroidal::whole_body_gravito_inertial_wrenches;
/// use copzmp::balance::STANDARD_GRAVITY;
/// use copzmp::model::{sample, BaseJoint};
/// use copzmp::spatial::Wrench;
/// let model = sample::random_model(5, 8, BaseJoint::Floating);
/// let states: Vec<_> = (0..64).map(|k| sample::random_state(&model, k)).collect();
/// let mut out = vec![Wrench::zero_at(copzmp::spatial::Point3::origin()); states.len()];
/// whole_body_gravito_inertial_wrenches(&model, &states, STANDARD_GRAVITY, &mut out).unwrap();
/// assert!(out.iter().all(|w| w.is_finite()));
/// ```
pub fn whole_body_gravito_inertial_wrenches(
    model: &Model,
    states: &[State],
    gravity: Vec3,
    out: &mut [Wrench],
) -> Result<(), StateError> {
    use rayon::prelude::*;
    if states.len() != out.len() {
        return Err(StateError::BatchLength {
            states: states.len(),
            outputs: out.len(),
        });
    }
    states.par_iter().zip(out.par_iter_mut()).try_for_each_init(
        || Data::new(model),
        |data, (state, o)| {
            let kin = forward_kinematics(model, data, state)?;
            *o = whole_body_gravito_inertial_wrench(&kin, gravity);
            Ok(())
        },
    )
}

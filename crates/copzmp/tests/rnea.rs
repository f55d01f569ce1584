//! Recursive Newton–Euler: base wrench and joint torques against Pinocchio's `rnea`, and the
//! identity of Section III-B (base wrench + gravito-inertial wrench = 0) on random trees.

mod multibody;

use copzmp::algorithms::{centroidal, kinematics::forward_kinematics, rnea::inverse_dynamics};
use copzmp::balance::STANDARD_GRAVITY;
use copzmp::model::{sample, BaseJoint, Data, State};
use copzmp::spatial::Vec3;
use multibody::{rel_err, Case, CASES, REL_TOL};
use proptest::prelude::*;

#[test]
fn matches_pinocchio_rnea() {
    // Pinocchio's rnea treats mimic joints (mimic=False) as independent: compare on the cases
    // where every joint has its own value, or where following the leader gives the same motion.
    for (case_name, urdf, own_mimic) in CASES {
        let case = Case::load(case_name);
        let model = multibody::robot(urdf);
        let mut data = Data::new(&model);
        let mut state = State::new(&model);
        let (mut worst_base, mut worst_tau) = (0.0f64, 0.0f64);
        for row in 0..case.rows.len() {
            case.fill_state(row, &model, &mut state, own_mimic);
            let mut kin = forward_kinematics(&model, &mut data, &state).unwrap();
            let id = inverse_dynamics(&mut kin, STANDARD_GRAVITY);
            worst_base = worst_base
                .max(rel_err(&id.base_wrench.force, &case.xyz(row, "base_f")))
                .max(rel_err(&id.base_wrench.moment, &case.xyz(row, "base_m")));
            // Torques: relative to the largest torque of the sample (small torques of light
            // finger joints are compared at that scale).
            let scale = model
                .joint_names()
                .map(|j| case.get(row, &format!("tau.{j}")).abs())
                .fold(0.0, f64::max);
            for (k, j) in model.joint_names().enumerate() {
                let e = (id.joint_torques[k] - case.get(row, &format!("tau.{j}"))).abs() / scale;
                worst_tau = worst_tau.max(e);
            }
        }
        println!("{case_name}: worst base wrench {worst_base:.1e}, joint torques {worst_tau:.1e} (relative)");
        assert!(
            worst_base <= REL_TOL && worst_tau <= REL_TOL,
            "{case_name}: {worst_base:e} {worst_tau:e}"
        );
    }
}

/// Section III-B: the wrench the floating base must receive is exactly minus the
/// gravito-inertial wrench, for any tree and any motion.
fn base_plus_gravito_inertial_is_zero(
    seed: u64,
    bodies: usize,
    state_seed: u64,
    gravity: Vec3,
) -> (f64, f64) {
    let model = sample::random_model(seed, bodies, BaseJoint::Floating);
    let state = sample::random_state(&model, state_seed);
    let mut data = Data::new(&model);
    let mut kin = forward_kinematics(&model, &mut data, &state).unwrap();
    let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, gravity);
    let base = inverse_dynamics(&mut kin, gravity).base_wrench;
    let sum = base.plus(&gi);
    let scale = base
        .force
        .norm()
        .max(base.moment_at(&gi.point).norm())
        .max(1.0);
    (sum.force.norm() / scale, sum.moment.norm() / scale)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn base_wrench_is_minus_gravito_inertial(seed in 0u64..100_000, bodies in 1usize..40, state_seed in 0u64..1000,
                                             gz in -20.0f64..0.0) {
        let (f, m) = base_plus_gravito_inertial_is_zero(seed, bodies, state_seed, Vec3::new(0.1, -0.2, gz));
        // Two summation orders of the same O(1e2) terms: rounding ~1e-14 relative.
        prop_assert!(f < 1e-12 && m < 1e-12, "force {f:e} moment {m:e}");
    }
}

#[test]
fn talos_base_wrench_is_minus_gravito_inertial() {
    let case = Case::load("talos");
    let model = multibody::robot("talos_full_v2.urdf");
    let mut data = Data::new(&model);
    let mut state = State::new(&model);
    for row in 0..case.rows.len() {
        case.fill_state(row, &model, &mut state, false);
        let mut kin = forward_kinematics(&model, &mut data, &state).unwrap();
        let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, STANDARD_GRAVITY);
        let base = inverse_dynamics(&mut kin, STANDARD_GRAVITY).base_wrench;
        let sum = base.plus(&gi);
        assert!(sum.force.norm() < 1e-12 * gi.force.norm());
        assert!(sum.moment.norm() < 1e-12 * base.moment.norm().max(gi.force.norm()));
    }
}

/// A single pendulum: torque = m g l sin q + (I + m l²) q̈ about the hinge, by hand.
#[test]
fn pendulum_torque_by_hand() {
    use copzmp::model::{BodyInertia, ModelBuilder};
    use copzmp::spatial::{Point3, Pose};
    let (m, l, i_c) = (2.0, 0.5, 0.03);
    let mut b = ModelBuilder::new(
        "pendulum",
        BaseJoint::Fixed,
        "base",
        BodyInertia::from_components(1.0, Point3::origin(), [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]),
    );
    let root = b.root();
    b.add_revolute(
        root,
        "arm",
        "hinge",
        Vec3::y(),
        Pose::identity(),
        BodyInertia::from_components(m, Point3::new(0.0, 0.0, -l), [i_c, i_c, i_c, 0.0, 0.0, 0.0]),
    )
    .unwrap();
    let model = b.build().unwrap();
    let mut data = Data::new(&model);
    let mut s = State::new(&model);
    let (q, qdd) = (0.4, 1.3);
    s.positions_mut()[0] = q;
    s.accelerations_mut()[0] = qdd;
    let g = 9.81;
    let mut kin = forward_kinematics(&model, &mut data, &s).unwrap();
    let tau = inverse_dynamics(&mut kin, Vec3::new(0.0, 0.0, -g)).joint_torques[0];
    // Rotation +q about y moves the CoM (0,0,-l) to (-l sin q, 0, -l cos q): gravity pulls it
    // back with torque −m g l sin q about +y; the actuator supplies its opposite plus inertia.
    let expected = m * g * l * q.sin() + (i_c + m * l * l) * qdd;
    assert!((tau - expected).abs() < 1e-12, "{tau} vs {expected}");
}

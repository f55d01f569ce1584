//! Centroidal dynamics: agreement with Pinocchio's `computeCentroidalMomentumTimeVariation` on
//! Talos and Bolt, finite differences of the momentum against its rate, and random trees.

mod multibody;

use copzmp::algorithms::{centroidal, com, kinematics::forward_kinematics};
use copzmp::balance::{gravito_inertial_wrench, zero_moment_point, STANDARD_GRAVITY};
use copzmp::model::{sample, BaseJoint, Data, State};
use copzmp::spatial::{Plane, Vec3};
use multibody::{rel_err, Case, CASES, REL_TOL, ZMP_TOL_M};
use proptest::prelude::*;

#[test]
fn matches_pinocchio_centroidal_and_zmp() {
    for (case_name, urdf, own_mimic) in CASES {
        let case = Case::load(case_name);
        let model = multibody::robot(urdf);
        let mut data = Data::new(&model);
        let mut state = State::new(&model);
        let mut worst = [0.0f64; 6];
        let mut worst_zmp = 0.0f64;
        for row in 0..case.rows.len() {
            case.fill_state(row, &model, &mut state, own_mimic);
            let kin = forward_kinematics(&model, &mut data, &state).unwrap();
            let c = centroidal::centroidal_dynamics(&kin);
            let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, STANDARD_GRAVITY);
            let g = com::center_of_mass(&kin);
            let mass = case.get(row, "mass");
            assert!(
                (c.mass - mass).abs() <= REL_TOL * mass,
                "{case_name}: mass {} vs {mass}",
                c.mass
            );
            let errs = [
                rel_err(&c.com.coords, &case.xyz(row, "com")),
                rel_err(&c.mass_times_com_acceleration(), &case.xyz(row, "ma")),
                rel_err(&c.angular_momentum_rate, &case.xyz(row, "dhg")),
                rel_err(&c.linear_momentum, &case.xyz(row, "hg")),
                rel_err(&c.angular_momentum, &case.xyz(row, "hgw")),
                rel_err(&g.position.coords, &case.xyz(row, "com")),
            ];
            for (w, e) in worst.iter_mut().zip(errs) {
                *w = w.max(e);
            }
            // The direct wrench and the one from the momentum are the same numbers.
            let gi2 = gravito_inertial_wrench(
                c.mass,
                c.com,
                c.com_acceleration,
                c.angular_momentum_rate,
                STANDARD_GRAVITY,
            );
            assert!(rel_err(&gi.force, &gi2.force) <= REL_TOL);
            assert!(rel_err(&gi.moment, &gi2.moment) <= REL_TOL);
            let zmp = zero_moment_point(&gi, &Plane::horizontal(0.0), 5.0).unwrap();
            let dx = zmp.point.x - case.get(row, "zmp.x");
            let dy = zmp.point.y - case.get(row, "zmp.y");
            worst_zmp = worst_zmp.max(dx.hypot(dy));
        }
        println!("{case_name}: worst ZMP distance: {worst_zmp:.2e} m");
        let names = ["com", "m a_G", "dH_G", "m v_G", "H_G", "com (com module)"];
        for (n, w) in names.iter().zip(worst) {
            println!("{case_name}: worst relative error of {n}: {w:.2e}");
            assert!(
                w <= REL_TOL,
                "{case_name}: {n} differs from Pinocchio by {w:e} (relative)"
            );
        }
        assert!(
            worst_zmp <= ZMP_TOL_M,
            "{case_name}: ZMP differs from Pinocchio's by {worst_zmp:e} m"
        );
    }
}

/// The reference trajectories are not trivial: the motion changes dH_G a lot (a test of dH_G on
/// a near-static motion would pass with a wrong inertia term).
#[test]
fn reference_motion_is_dynamic() {
    let case = Case::load("talos");
    let dhg: f64 = (0..case.rows.len())
        .map(|r| case.xyz(r, "dhg").norm())
        .fold(0.0, f64::max);
    assert!(dhg > 1.0, "max |dH_G| = {dhg} N·m");
}

/// Central differences of the centroidal momentum along a smooth trajectory of a random tree
/// against the analytic rate.
fn momentum_rate_matches_finite_differences(model_seed: u64, bodies: usize, base: BaseJoint) {
    let model = sample::random_model(model_seed, bodies, base);
    let mut data = Data::new(&model);
    let mut rng = sample::SampleRng::new(model_seed);
    let n = model.joint_count();
    let (c0, amp, freq): (Vec<f64>, Vec<f64>, Vec<f64>) = (
        (0..n).map(|_| rng.uniform(-1.0, 1.0)).collect(),
        (0..n).map(|_| rng.uniform(0.1, 0.8)).collect(),
        (0..n).map(|_| rng.uniform(0.5, 3.0)).collect(),
    );
    let w_axis = rng.vec3(1.0);
    let state_at = |t: f64| {
        let mut s = State::new(&model);
        // Base: constant angular velocity about a fixed axis plus an accelerating translation.
        let rot = nalgebra::UnitQuaternion::from_scaled_axis(w_axis * t);
        let p = Vec3::new(0.3 * t * t, -0.2 * t, 0.9 + 0.1 * t * t * t);
        s.base.pose = copzmp::spatial::Pose::from_parts(nalgebra::Translation3::from(p), rot);
        s.base.linear_velocity = Vec3::new(0.6 * t, -0.2, 0.3 * t * t);
        s.base.angular_velocity = w_axis;
        s.base.linear_acceleration = Vec3::new(0.6, 0.0, 0.6 * t);
        s.base.angular_acceleration = Vec3::zeros();
        for k in 0..n {
            let ph = freq[k] * t;
            s.positions_mut()[k] = c0[k] + amp[k] * ph.sin();
            s.velocities_mut()[k] = amp[k] * freq[k] * ph.cos();
            s.accelerations_mut()[k] = -amp[k] * freq[k] * freq[k] * ph.sin();
        }
        s
    };
    let h = 1e-5;
    for &t in &[0.0, 0.37, 1.1] {
        let mut at = |t: f64| {
            let s = state_at(t);
            centroidal::centroidal_dynamics(&forward_kinematics(&model, &mut data, &s).unwrap())
        };
        let (cm, c, cp) = (at(t - h), at(t), at(t + h));
        // Central difference error ~ h² |x'''| ≈ 1e-10 × O(10): 1e-6 relative is ample and far
        // below any missing term (those are O(1) relative).
        let fd_h = (cp.angular_momentum - cm.angular_momentum) / (2.0 * h);
        let fd_l = (cp.linear_momentum - cm.linear_momentum) / (2.0 * h);
        let fd_g = (cp.com - cm.com) / (2.0 * h);
        let scale = c.angular_momentum_rate.norm().max(1e-3);
        assert!(
            (fd_h - c.angular_momentum_rate).norm() <= 1e-6 * scale.max(1.0),
            "dH_G: fd {fd_h:?} vs {:?}",
            c.angular_momentum_rate
        );
        assert!(
            (fd_l - c.mass_times_com_acceleration()).norm()
                <= 1e-6 * c.mass_times_com_acceleration().norm().max(1.0)
        );
        assert!((fd_g - c.com_velocity).norm() <= 1e-6 * c.com_velocity.norm().max(1.0));
    }
}

#[test]
fn momentum_rate_is_the_derivative_of_momentum() {
    for seed in 0..8 {
        momentum_rate_matches_finite_differences(seed, 3 + seed as usize * 3, BaseJoint::Floating);
    }
    momentum_rate_matches_finite_differences(99, 10, BaseJoint::Fixed);
}

#[test]
fn talos_momentum_rate_matches_finite_differences() {
    // Along the Pinocchio trajectory (rows 0.02 s apart are too coarse: use the rate's own
    // definition with tiny steps of the analytic motion instead, via base + joint velocities).
    let model = multibody::robot("talos_full_v2.urdf");
    let case = Case::load("talos_own_mimic");
    let mut data = Data::new(&model);
    let mut s = State::new(&model);
    case.fill_state(10, &model, &mut s, true);
    let h = 1e-6;
    // Advance the state along its own velocity/acceleration to first order (x ± h ẋ, ẋ ± h ẍ).
    let shifted = |sign: f64| {
        let mut t = s.clone();
        let b = &s.base;
        t.base.pose = copzmp::spatial::Pose::from_parts(
            nalgebra::Translation3::from(
                b.pose.translation.vector + b.linear_velocity * (sign * h),
            ),
            nalgebra::UnitQuaternion::from_scaled_axis(b.angular_velocity * (sign * h))
                * b.pose.rotation,
        );
        t.base.linear_velocity += b.linear_acceleration * (sign * h);
        t.base.angular_velocity += b.angular_acceleration * (sign * h);
        for k in 0..model.joint_count() {
            t.positions_mut()[k] += s.velocities()[k] * sign * h;
            t.velocities_mut()[k] += s.accelerations()[k] * sign * h;
        }
        t
    };
    let c = centroidal::centroidal_dynamics(&forward_kinematics(&model, &mut data, &s).unwrap());
    let cp = centroidal::centroidal_dynamics(
        &forward_kinematics(&model, &mut data, &shifted(1.0)).unwrap(),
    );
    let cm = centroidal::centroidal_dynamics(
        &forward_kinematics(&model, &mut data, &shifted(-1.0)).unwrap(),
    );
    let fd = (cp.angular_momentum - cm.angular_momentum) / (2.0 * h);
    // First-order state steps make the central difference exact to O(h²·|state''|): 1e-5.
    assert!(
        rel_err(&fd, &c.angular_momentum_rate) < 1e-5,
        "{fd:?} vs {:?}",
        c.angular_momentum_rate
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    /// On random trees and random states: the CoM of `com` and of `centroidal` agree, and
    /// the ZMP of the gravito-inertial wrench has no tipping moment (eq. 10).
    #[test]
    fn random_trees_are_consistent(seed in 0u64..10_000, bodies in 1usize..25, state_seed in 0u64..1000) {
        let model = sample::random_model(seed, bodies, BaseJoint::Floating);
        let state = sample::random_state(&model, state_seed);
        let mut data = Data::new(&model);
        let kin = forward_kinematics(&model, &mut data, &state).unwrap();
        let c = centroidal::centroidal_dynamics(&kin);
        let g = com::center_of_mass(&kin);
        prop_assert!((c.com - g.position).norm() < 1e-12);
        prop_assert!((c.com_acceleration - g.acceleration).norm() < 1e-9 * g.acceleration.norm().max(1.0));
        let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, STANDARD_GRAVITY);
        if let Ok(zmp) = zero_moment_point(&gi, &Plane::horizontal(0.0), 1e-3) {
            let t = copzmp::balance::tipping_moment(&gi, &zmp.point, &zmp.plane);
            prop_assert!(t.norm() < 1e-9 * gi.moment.norm().max(gi.force.norm()).max(1.0));
        }
    }
}

#[test]
fn batch_matches_single_sample() {
    let model = sample::random_model(11, 30, BaseJoint::Floating);
    let states: Vec<State> = (0..200).map(|k| sample::random_state(&model, k)).collect();
    let mut out =
        vec![copzmp::spatial::Wrench::zero_at(copzmp::spatial::Point3::origin()); states.len()];
    centroidal::whole_body_gravito_inertial_wrenches(&model, &states, STANDARD_GRAVITY, &mut out)
        .unwrap();
    let mut data = Data::new(&model);
    for (s, w) in states.iter().zip(&out) {
        let one = centroidal::whole_body_gravito_inertial_wrench(
            &forward_kinematics(&model, &mut data, s).unwrap(),
            STANDARD_GRAVITY,
        );
        assert_eq!(&one, w);
    }
    let mut short = vec![copzmp::spatial::Wrench::zero_at(copzmp::spatial::Point3::origin()); 3];
    assert!(centroidal::whole_body_gravito_inertial_wrenches(
        &model,
        &states,
        STANDARD_GRAVITY,
        &mut short
    )
    .is_err());
}

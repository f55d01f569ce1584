//! CoP–ZMP coincidence (Section III, eqs. 14–19, 22): for random rigid bodies whose contact
//! wrench satisfies Newton–Euler, the CoP of the contact wrench is the ZMP of the
//! gravito-inertial wrench on any plane; the audit measures injected sensor errors.

mod common;

use common::{body, newton_euler_contact, plane, point, vec3, whole_body, RESIDUAL};
use copzmp::balance::{
    center_of_pressure, coincidence, gravito_inertial_wrench, zero_moment_point, STANDARD_GRAVITY,
};
use copzmp::spatial::Wrench;
use proptest::collection::vec;
use proptest::prelude::*;

/// The bound for CoP = ZMP, m. Both points are ratios `n × M / (R·n)` with |M| up to
/// ~2 kN·m and R·n ≥ 50 N: roundoff is ~1e-13 m, so 1e-9 m is a strict test of the algebra.
const COINCIDENCE_M: f64 = 1e-9;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Eqs. (18)–(22): CoP = ZMP to 1e-9 m for random multibody systems (1–6 bodies, random
    /// inertias, velocities and accelerations) on random planes, the contact wrench computed
    /// body by body from Newton–Euler about a random point.
    #[test]
    fn cop_equals_zmp_under_newton_euler(bodies in vec(body(), 1..7), pl in plane(0.7), q in point()) {
        let (m, g, a, hd) = whole_body(&bodies);
        let gi = gravito_inertial_wrench(m, g, a, hd, STANDARD_GRAVITY);
        let contact = newton_euler_contact(&bodies, &STANDARD_GRAVITY, q);
        prop_assume!(contact.force.dot(&pl.normal) > 50.0);
        let cop = center_of_pressure(&contact, &pl, 5.0).unwrap();
        let zmp = zero_moment_point(&gi, &pl, 5.0).unwrap();
        prop_assert!((cop.point - zmp.point).norm() < COINCIDENCE_M, "{} vs {}", cop.point, zmp.point);
        // Eq. (22): and the moments at C are opposite, so the normal parts too.
        prop_assert!((cop.free_moment + zmp.normal_moment).abs() < RESIDUAL * (1.0 + cop.free_moment.abs()));
        let audit = coincidence(&contact, &gi, &pl, 5.0).unwrap();
        prop_assert!(audit.distance < COINCIDENCE_M);
        prop_assert!(audit.force_residual.norm() < RESIDUAL);
        prop_assert!(audit.moment_residual.norm() < RESIDUAL);
    }

    /// The audit measures sensor errors: a force offset shows as the force residual; a moment
    /// offset ΔM shows as the moment residual and moves the CoP by `n × ΔM / R^p` (eq. 13).
    #[test]
    fn audit_measures_injected_errors(bodies in vec(body(), 1..4), pl in plane(0.5), dm in vec3(5.0), df in vec3(5.0)) {
        let (m, g, a, hd) = whole_body(&bodies);
        let gi = gravito_inertial_wrench(m, g, a, hd, STANDARD_GRAVITY);
        let exact = -gi;
        prop_assume!(exact.force.dot(&pl.normal) > 100.0);
        let with_moment_error = Wrench::new(exact.force, exact.moment + dm, exact.point);
        let audit = coincidence(&with_moment_error, &gi, &pl, 5.0).unwrap();
        let n = pl.normal.into_inner();
        let expected_shift = n.cross(&dm) / exact.force.dot(&n);
        prop_assert!((audit.distance - expected_shift.norm()).abs() < RESIDUAL);
        prop_assert!((audit.moment_residual - dm).norm() < RESIDUAL);
        prop_assert!(audit.force_residual.norm() < RESIDUAL);
        let with_force_error = Wrench::new(exact.force + df, exact.moment, exact.point);
        let audit = coincidence(&with_force_error, &gi, &pl, 5.0).unwrap();
        prop_assert!((audit.force_residual - df).norm() < RESIDUAL);
    }
}

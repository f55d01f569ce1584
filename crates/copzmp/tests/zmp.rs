//! Properties of the zero moment point (eqs. 8–10, 20–21).

mod common;

use common::{
    body, plane, point, tilted_normal, whole_body, Body, SampleRng, POINT_M, REL_TOL, RESIDUAL,
};
use copzmp::balance::{
    gravito_inertial_wrench, tipping_moment, zero_moment_point, zero_moment_point_horizontal,
    Undefined, STANDARD_GRAVITY,
};
use copzmp::spatial::{Plane, Point3, Vec3};
use proptest::collection::vec;
use proptest::prelude::*;

/// Agreement of eqs. (20) and (21) on horizontal ground, m: both are a few dozen operations on
/// O(1 m) and O(1 kN) numbers divided by a normal force ≥ 50 N, roundoff ~1e-14 m.
const FORMULA_AGREEMENT_M: f64 = 1e-10;

/// Two points closer than this (m) count as "the same" when testing that eq. (21) *differs* on a
/// tilted plane: 1 µm, far above the roundoff of either formula and far below any real effect.
const DIFFERENT_M: f64 = 1e-6;

/// A tipping moment (N·m) counts as non-zero above this: 1e6 × the roundoff of a moment of
/// ~1 kN·m, and ~1e-3 of the moments at stake (a 0.1 m ZMP error under 600 N is 60 N·m).
const TIPPING_NONZERO_NM: f64 = 1e-3;

fn single_body() -> impl Strategy<Value = Body> {
    body()
}

proptest! {
    /// Eq. (20) with `n = z` equals eq. (21) (horizontal ground at any height).
    #[test]
    fn eq20_equals_eq21_on_horizontal_ground(bodies in vec(single_body(), 1..4), h in -0.2..0.2f64, o in point()) {
        let (m, g, a, hd) = whole_body(&bodies);
        prop_assume!(m * (9.81 + a.z) > 50.0);
        let gi = gravito_inertial_wrench(m, g, a, hd, STANDARD_GRAVITY);
        let floor = Plane::horizontal(h).with_origin_near(&o);
        let d20 = zero_moment_point(&gi, &floor, 5.0).unwrap();
        let d21 = zero_moment_point_horizontal(m, g, a, hd, 9.81, h, 5.0).unwrap();
        prop_assert!((d20.point - d21).norm() < FORMULA_AGREEMENT_M, "{} vs {}", d20.point, d21);
    }

    /// Eq. (10): the gravito-inertial moment at the ZMP has no tipping (tangential) part; the
    /// reported normal moment is its normal part.
    #[test]
    fn no_tipping_moment_at_the_zmp(bodies in vec(single_body(), 1..4), pl in plane(0.6)) {
        let (m, g, a, hd) = whole_body(&bodies);
        let gi = gravito_inertial_wrench(m, g, a, hd, STANDARD_GRAVITY);
        prop_assume!(-gi.force.dot(&pl.normal) > 50.0);
        let d = zero_moment_point(&gi, &pl, 5.0).unwrap();
        prop_assert!(pl.signed_distance(&d.point).abs() < POINT_M);
        let scale = gi.force.norm() * ((d.point - g).norm() + 1.0) + gi.moment.norm();
        prop_assert!(tipping_moment(&gi, &d.point, &pl).norm() < REL_TOL * scale);
        let mn = gi.moment_at(&d.point).dot(&pl.normal);
        prop_assert!((d.normal_moment - mn).abs() < REL_TOL * scale);
        prop_assert!((d.normal_force + gi.force.dot(&pl.normal)).abs() < REL_TOL * gi.force.norm());
    }

    /// A static body: the ZMP is the vertical projection of the CoM on any plane (eq. 20 with
    /// `a_G = 0`, `Ḣ_G = 0`); the ZMP is not that projection once the body accelerates
    /// (Appendix I-B), which `no_tipping_moment_at_the_zmp` covers.
    #[test]
    fn static_zmp_is_below_the_com(mass in 1.0..150.0f64, com in point(), pl in plane(0.6)) {
        let gi = gravito_inertial_wrench(mass, com, Vec3::zeros(), Vec3::zeros(), STANDARD_GRAVITY);
        let d = zero_moment_point(&gi, &pl, 5.0).unwrap();
        let t = -pl.signed_distance(&com) / pl.normal.z;
        let below = com + Vec3::z() * t;
        prop_assert!((d.point - below).norm() < RESIDUAL);
    }

    /// In free fall (`a_G = g`) or when `R^gi` lies in the plane, the ZMP is undefined, and an
    /// upward `R^gi·n` (a body pulled off the ground) too.
    #[test]
    fn zmp_undefined_without_normal_force(mass in 1.0..150.0f64, com in point(), hd in common::vec3(30.0), t in 0.0..1e-3f64) {
        let gi = gravito_inertial_wrench(mass, com, STANDARD_GRAVITY * (1.0 - t), hd, STANDARD_GRAVITY);
        // −R^gi·z = m · 9.81 · t ≤ 1.5 N, below the 5 N threshold.
        let e = zero_moment_point(&gi, &Plane::horizontal(0.0), 5.0).unwrap_err();
        let no_contact = matches!(e, Undefined::NoNormalForce { .. });
        prop_assert!(no_contact);
        let e21 = zero_moment_point_horizontal(mass, com, STANDARD_GRAVITY * (1.0 - t), hd, 9.81, 0.0, 5.0).unwrap_err();
        let no_contact = matches!(e21, Undefined::NoNormalForce { .. });
        prop_assert!(no_contact);
        let wall = Plane::new(Point3::origin(), Vec3::x()).unwrap();
        let still = gravito_inertial_wrench(mass, com, Vec3::zeros(), hd, STANDARD_GRAVITY);
        let no_contact = matches!(zero_moment_point(&still, &wall, 5.0), Err(Undefined::NoNormalForce { .. }));
        prop_assert!(no_contact);
    }
}

/// Eq. (21) is wrong on a tilted plane: over 2000 seeded random bodies on planes tilted by
/// 0.05–0.5 rad through the ground point below the CoM's neighbourhood, eq. (21)'s point (taken
/// on the horizontal plane through the tilted plane's reference point) differs from eq. (20)'s
/// by more than 1 µm in at least 99 % of the cases, and has a tipping moment about the tilted
/// plane at least 1e-3 N·m in as many. (Coincidence needs eq. 20's point to fall on the line
/// where the two planes meet: a measure-zero event, so the expected fraction is 100 %.)
#[test]
fn eq21_differs_from_eq20_on_tilted_planes() {
    let mut rng = SampleRng::new(20);
    let cases = 2000;
    let (mut differ, mut tipping) = (0, 0);
    for _ in 0..cases {
        let m = rng.uniform(5.0, 100.0);
        let g = Point3::new(
            rng.uniform(-0.5, 0.5),
            rng.uniform(-0.5, 0.5),
            rng.uniform(0.5, 1.2),
        );
        let a = rng.vec3(3.0);
        let hd = rng.vec3(20.0);
        let h = rng.uniform(-0.1, 0.1);
        let normal = tilted_normal(rng.uniform(0.05, 0.5), rng.uniform(0.0, 6.3));
        let point = Point3::new(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), h);
        let slope = Plane { point, normal };
        let gi = gravito_inertial_wrench(m, g, a, hd, STANDARD_GRAVITY);
        let d20 = zero_moment_point(&gi, &slope, 5.0).unwrap().point;
        let d21 = zero_moment_point_horizontal(m, g, a, hd, 9.81, h, 5.0).unwrap();
        if (d20 - d21).norm() > DIFFERENT_M {
            differ += 1;
        }
        if tipping_moment(&gi, &slope.project(&d21), &slope).norm() > TIPPING_NONZERO_NM {
            tipping += 1;
        }
    }
    eprintln!(
        "eq. (21) differed from eq. (20) in {differ}/{cases}, tipping moment in {tipping}/{cases}"
    );
    assert!(
        differ * 100 >= cases * 99,
        "eq. (21) differed in {differ}/{cases}"
    );
    assert!(
        tipping * 100 >= cases * 99,
        "tipping moment in {tipping}/{cases}"
    );
}

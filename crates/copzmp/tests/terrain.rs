//! Uneven terrain (Section IV): pseudo-CoP-ZMP (eqs. 25–30), Honda's virtual ZMP (23–24), the
//! decomposition of eq. (31) and the Appendix III claims (32)–(33), stairs (34)–(35), and the
//! continuity of the automatic switch between them.

mod common;

use common::{
    contact_at, from_plane_2d, tilted_normal, vec3, SampleRng, DIFFERENT, DIRECTION, POINT_M,
    RESIDUAL,
};
use copzmp::balance::{
    center_of_pressure, center_of_pressure_of_contacts, decompose_on_virtual_plane,
    moment_normal_angle, pseudo_cop_zmp, pseudo_cop_zmp_weighted, stairs_cop_zmp, tipping_moment,
    virtual_plane, virtual_zmp_honda, PlaneContact, TerrainCase, VirtualZmpHonda,
    PARALLEL_PLANES_TOLERANCE_RAD,
};
use copzmp::spatial::{Line, Plane, Point3, UnitVec3, Vec3};
use proptest::prelude::*;

/// The bound on the angle between the contact moment at the pseudo-CoP-ZMP and the
/// virtual normal, rad. The tangential residual is roundoff (~1e-13 N·m) over a moment of at
/// least 0.1 N·m (cases with a smaller moment are skipped: their angle is meaningless).
const PARALLEL_MOMENT_RAD: f64 = 1e-9;

/// Honda's point "violates" the CoP-ZMP condition when its angle exceeds this, rad (0.06°):
/// six orders of magnitude above roundoff, far below the tens of degrees seen in practice.
const HONDA_VIOLATION_RAD: f64 = 1e-3;

/// Fraction of random non-coplanar cases in which Honda's point must violate the condition.
/// It coincides with the pseudo-CoP-ZMP only on a measure-zero set, so nearly all cases do; 95 %
/// leaves room for cases where the two feet's moments happen to be nearly aligned.
const HONDA_MIN_FRACTION: f64 = 0.95;

/// Agreement of two formulas for the same point, m: both are O(10) operations on O(1 m) lever
/// arms, so 1e-10 m is ~1e6 × roundoff and far below any physical effect.
const SAME_POINT_M: f64 = 1e-10;

/// Largest move of the pseudo-CoP-ZMP allowed when the stance crosses the parallel-planes
/// tolerance, m. The virtual plane is one formula on both sides of the switch, so only the
/// 2e-9 relative change of the angle and roundoff (~1e-15 m at 1 m) move the point; the first
/// version, with two formulas, jumped by up to 7.5e-9 m here.
const SWITCH_JUMP_M: f64 = 1e-12;

/// A loaded foot on `plane`: normal force 50–800 N, friction up to `mu` × normal, a free
/// moment up to ±10 N·m, at plane coordinates `xy`, measured about a point 8 cm above.
fn foot(plane: &Plane, xy: [f64; 2], fz: f64, friction: Vec3, mz: f64) -> PlaneContact {
    let c = from_plane_2d(plane, xy);
    let sensor = c + plane.normal.into_inner() * 0.08;
    PlaneContact {
        wrench: contact_at(plane, &c, fz, &friction, mz, sensor),
        plane: *plane,
    }
}

/// A random two-plane stance: Π1 and Π2 with normals within 0.5 rad of `+z` and at least
/// `min_angle` apart, the feet 10–30 cm either side of the sagittal plane.
fn random_stance(rng: &mut SampleRng, mu: f64, min_angle: f64) -> (PlaneContact, PlaneContact) {
    loop {
        let n1 = tilted_normal(rng.uniform(0.0, 0.5), rng.uniform(0.0, 6.3));
        let n2 = tilted_normal(rng.uniform(0.0, 0.5), rng.uniform(0.0, 6.3));
        if n1.cross(&n2).norm() < min_angle.sin() {
            continue;
        }
        let p1 = Plane {
            point: Point3::new(
                rng.uniform(-0.3, 0.3),
                rng.uniform(0.1, 0.3),
                rng.uniform(-0.1, 0.1),
            ),
            normal: n1,
        };
        let p2 = Plane {
            point: Point3::new(
                rng.uniform(-0.3, 0.3),
                rng.uniform(-0.3, -0.1),
                rng.uniform(-0.1, 0.2),
            ),
            normal: n2,
        };
        let mut make = |pl: &Plane| {
            let fz = rng.uniform(50.0, 800.0);
            foot(
                pl,
                [rng.uniform(-0.1, 0.1), rng.uniform(-0.05, 0.05)],
                fz,
                rng.vec3(mu * fz / 3f64.sqrt()),
                rng.uniform(-10.0, 10.0),
            )
        };
        return (make(&p1), make(&p2));
    }
}

/// The pressure force `R_i^p = R_i·n_i` of a foot, N.
fn pressure(c: &PlaneContact) -> f64 {
    c.wrench.force.dot(&c.plane.normal)
}

#[test]
fn pseudo_cop_zmp_moment_is_along_the_virtual_normal() {
    let mut rng = SampleRng::new(25);
    let mut checked = 0;
    for _ in 0..2000 {
        let (c1, c2) = random_stance(&mut rng, 0.5, 0.02);
        let c = pseudo_cop_zmp(&c1, &c2, 5.0).unwrap();
        assert_eq!(c.case, TerrainCase::Intersecting);
        let total = c1.wrench.plus(&c2.wrench);
        // Eq. (25)–(26): the virtual plane contains the line and has the pressure-weighted normal.
        let line = c.intersection.unwrap();
        assert!(c.cop.plane.signed_distance(&line.point).abs() < RESIDUAL);
        let weighted = (c1.plane.normal.into_inner() * pressure(&c1)
            + c2.plane.normal.into_inner() * pressure(&c2))
        .normalize();
        assert!((c.cop.plane.normal.into_inner() - weighted).norm() < DIRECTION);
        assert!(c.cop.plane.signed_distance(&c.cop.point).abs() < POINT_M);
        if total.moment_at(&c.cop.point).norm() < 0.1 {
            continue;
        }
        checked += 1;
        let angle = moment_normal_angle(&total, &c.cop.point, &c.cop.plane.normal);
        assert!(angle < PARALLEL_MOMENT_RAD, "angle {angle} rad");
    }
    assert!(
        checked > 1900,
        "only {checked} cases with a measurable moment"
    );
}

#[test]
fn honda_virtual_zmp_generally_violates_the_condition() {
    let mut rng = SampleRng::new(23);
    let cases = 2000;
    let mut violations = 0;
    for _ in 0..cases {
        let (c1, c2) = random_stance(&mut rng, 0.5, 0.05);
        let h = VirtualZmpHonda::weight_from_time(rng.uniform(0.0, 1.0), 0.0, 1.0);
        let v = virtual_zmp_honda(&c1, &c2, h, 5.0).unwrap();
        let total = c1.wrench.plus(&c2.wrench);
        let angle = moment_normal_angle(&total, &v.point, &v.normal);
        assert!((angle - v.violation_angle).abs() < DIRECTION);
        if v.violation_angle > HONDA_VIOLATION_RAD {
            violations += 1;
        }
    }
    let fraction = violations as f64 / cases as f64;
    eprintln!("Honda's point violated the CoP-ZMP condition in {violations}/{cases} cases");
    assert!(
        fraction >= HONDA_MIN_FRACTION,
        "Honda violated the condition in only {fraction}"
    );
}

proptest! {
    /// Π1 = Π2: the pseudo-CoP-ZMP is the single-plane CoP of the summed wrenches, whatever the
    /// weight.
    #[test]
    fn coincident_planes_give_the_single_plane_cop(
        tilt in 0.0..0.5f64, az in 0.0..6.3f64, xy in (-0.2..0.2f64, -0.3..0.3f64, -0.2..0.2f64, -0.3..0.3f64),
        f in (50.0..800.0f64, 50.0..800.0f64), t1 in vec3(100.0), t2 in vec3(100.0), m in (-10.0..10.0f64, -10.0..10.0f64),
        alpha2 in 0.0..=1.0f64,
    ) {
        let pl = Plane { point: Point3::new(0.1, 0.0, 0.05), normal: tilted_normal(tilt, az) };
        let a = foot(&pl, [xy.0, xy.1], f.0, t1, m.0);
        let b = foot(&pl, [xy.2, xy.3], f.1, t2, m.1);
        let single = center_of_pressure_of_contacts([a.wrench, b.wrench].iter(), &pl, 5.0).unwrap();
        let c = pseudo_cop_zmp_weighted(&a, &b, alpha2, 5.0).unwrap();
        prop_assert_eq!(c.case, TerrainCase::Coplanar);
        prop_assert!((c.cop.point - single.point).norm() < SAME_POINT_M);
        prop_assert!((c.cop.free_moment - single.free_moment).abs() < RESIDUAL);
    }

    /// Parallel planes (stairs) and no friction: the pseudo-CoP-ZMP is eq. (34) with the
    /// pressure weights (35), free moments included.
    #[test]
    fn parallel_planes_without_friction_give_eq34(
        tilt in 0.0..0.3f64, az in 0.0..6.3f64, rise in 0.05..0.25f64, run in 0.2..0.4f64,
        f in (50.0..800.0f64, 50.0..800.0f64), m in (-10.0..10.0f64, -10.0..10.0f64), xy in (-0.1..0.1f64, -0.1..0.1f64),
    ) {
        let n = tilted_normal(tilt, az);
        let low = Plane { point: Point3::origin(), normal: n };
        let high = Plane { point: Point3::new(run, 0.0, 0.0) + n.into_inner() * rise, normal: n };
        let a = foot(&low, [xy.0, xy.1], f.0, Vec3::zeros(), m.0);
        let b = foot(&high, [xy.1 + run, xy.0], f.1, Vec3::zeros(), m.1);
        let c = pseudo_cop_zmp(&a, &b, 5.0).unwrap();
        prop_assert_eq!(c.case, TerrainCase::Parallel);
        let s = stairs_cop_zmp(&a, &b, 5.0).unwrap();
        prop_assert!((c.cop.point - s.cop.point).norm() < SAME_POINT_M, "{} vs {}", c.cop.point, s.cop.point);
        let c1 = center_of_pressure(&a.wrench, &a.plane, 5.0).unwrap().point;
        let c2 = center_of_pressure(&b.wrench, &b.plane, 5.0).unwrap().point;
        let alpha2 = f.1 / (f.0 + f.1); // eq. (35)
        // Eq. (34): α1 CC1 + α2 CC2 = 0.
        prop_assert!(((c1 - c.cop.point) * (1.0 - alpha2) + (c2 - c.cop.point) * alpha2).norm() < SAME_POINT_M);
    }

    /// Stairs with friction (the caveat of `stairs_cop_zmp`): eq. (34)'s point keeps the
    /// tangential moment `Σ h_i n × R_i^f` of the friction forces over the heights `h_i` of the
    /// feet above it, and the pseudo-CoP-ZMP (eq. 27) has none.
    #[test]
    fn stairs_with_friction_caveat(
        rise in 0.05..0.25f64, f in (50.0..800.0f64, 50.0..800.0f64), t1 in vec3(100.0), t2 in vec3(100.0),
    ) {
        let low = Plane::horizontal(0.0);
        let high = Plane::horizontal(rise);
        let a = foot(&low, [0.0, 0.1], f.0, t1, 1.0);
        let b = foot(&high, [0.3, -0.1], f.1, t2, -2.0);
        let total = a.wrench.plus(&b.wrench);
        let s = stairs_cop_zmp(&a, &b, 5.0).unwrap();
        let n = Vec3::z();
        let h1 = -s.cop.point.z;
        let h2 = rise - s.cop.point.z;
        let fr = |c: &PlaneContact| c.wrench.force - n * c.wrench.force.dot(&n);
        let predicted = n.cross(&fr(&a)) * h1 + n.cross(&fr(&b)) * h2;
        prop_assert!((tipping_moment(&total, &s.cop.point, &s.cop.plane) - predicted).norm() < RESIDUAL);
        let c = pseudo_cop_zmp(&a, &b, 5.0).unwrap();
        prop_assert!(tipping_moment(&total, &c.cop.point, &c.cop.plane).norm() < RESIDUAL);
        prop_assert!((c.cop.point.z - s.cop.point.z).abs() < POINT_M); // same virtual plane
    }
}

/// The coordinates `(OA_i, A_iC_i)` of a local CoP in its own plane (eq. 31 applied to Π_i).
fn local_coordinates(c: &PlaneContact, line: &Line) -> (f64, f64, Point3) {
    let cop = center_of_pressure(&c.wrench, &c.plane, 5.0).unwrap();
    let d = decompose_on_virtual_plane(&cop.point, line, &c.plane.normal);
    (d.along, d.across, cop.point)
}

/// Appendix III (derivation in `docs/theory.md`): for any weight α2 and any friction,
/// `A3C = Σ R_i^p A_iC_i / (R·n)` and
/// `OA3 = Σ [R_i^p (n·n_i) OA_i + s_i (m_i + OA_i f_i^v − A_iC_i f_i^u)] / (R·n)`,
/// with `s_i = (n × n_i)·u`, `m_i` the free moment of foot i at C_i, and
/// `f_i^u = R_i^f·u`, `f_i^v = R_i^f·v_i` its friction components.
#[test]
fn appendix_iii_decomposition_matches_the_derivation() {
    let mut rng = SampleRng::new(31);
    for case in 0..2000 {
        let mu = if case % 2 == 0 { 0.0 } else { 0.5 };
        let (c1, c2) = random_stance(&mut rng, mu, 0.05);
        let alpha2 = rng.uniform(0.0, 1.0);
        let c = pseudo_cop_zmp_weighted(&c1, &c2, alpha2, 5.0).unwrap();
        let line = c.intersection.unwrap();
        let n = c.cop.plane.normal;
        let u = line.direction.into_inner();
        let d = decompose_on_virtual_plane(&c.cop.point, &line, &n);
        let total = c1.wrench.plus(&c2.wrench);
        let r_n = total.force.dot(&n);
        let (mut across, mut along) = (0.0, 0.0);
        for foot in [&c1, &c2] {
            let ni = foot.plane.normal.into_inner();
            let vi = ni.cross(&u);
            let (oa, ac, ci) = local_coordinates(foot, &line);
            let rp = pressure(foot);
            let fr = foot.wrench.force - ni * rp;
            let m_i = foot.wrench.moment_at(&ci).dot(&ni);
            let s_i = n.cross(&ni).dot(&u);
            across += rp * ac;
            along += rp * n.dot(&ni) * oa + s_i * (m_i + oa * fr.dot(&vi) - ac * fr.dot(&u));
        }
        assert!(
            (d.across - across / r_n).abs() < RESIDUAL,
            "A3C {} vs {}",
            d.across,
            across / r_n
        );
        assert!(
            (d.along - along / r_n).abs() < RESIDUAL,
            "OA3 {} vs {}",
            d.along,
            along / r_n
        );
        // Eq. (31): the two coordinates rebuild the point.
        let rebuilt = line.point + u * d.along + d.v.into_inner() * d.across;
        assert!((rebuilt - c.cop.point).norm() < RESIDUAL);
    }
}

/// Eq. (33) holds — only — for the pressure weights written as the coefficients of the *unit*
/// normal, `β_i = R_i^p / ‖R_1^p n_1 + R_2^p n_2‖` (Appendix III), and zero friction; eq. (32)
/// does not hold, and (33) fails for other weights and for the normalised `α_i` of eq. (26).
#[test]
fn appendix_iii_claims_32_33() {
    let mut rng = SampleRng::new(33);
    let cases = 1000;
    let (mut fails_32, mut fails_33_other, mut fails_33_normalised) = (0, 0, 0);
    for _ in 0..cases {
        let (c1, c2) = random_stance(&mut rng, 0.0, 0.05);
        let (r1, r2) = (pressure(&c1), pressure(&c2));
        let (n1, n2) = (c1.plane.normal.into_inner(), c2.plane.normal.into_inner());
        let norm = (n1 * r1 + n2 * r2).norm();
        let (b1, b2) = (r1 / norm, r2 / norm);
        let c = pseudo_cop_zmp(&c1, &c2, 5.0).unwrap();
        let line = c.intersection.unwrap();
        let d = decompose_on_virtual_plane(&c.cop.point, &line, &c.cop.plane.normal);
        let (oa1, ac1, _) = local_coordinates(&c1, &line);
        let (oa2, ac2, _) = local_coordinates(&c2, &line);
        // (33) with β: exact.
        assert!((d.across - (b1 * ac1 + b2 * ac2)).abs() < RESIDUAL);
        // (33) with the normalised weights α_i = R_i^p / (R_1^p + R_2^p): off by (R1+R2)/‖…‖.
        let (a1, a2) = (r1 / (r1 + r2), r2 / (r1 + r2));
        if (d.across - (a1 * ac1 + a2 * ac2)).abs() > DIFFERENT {
            fails_33_normalised += 1;
        }
        // (32) with either normalisation.
        if (d.along - (a1 * oa1 + a2 * oa2)).abs() > DIFFERENT
            && (d.along - (b1 * oa1 + b2 * oa2)).abs() > DIFFERENT
        {
            fails_32 += 1;
        }
        // Another weight: (33) fails with its own β-style coefficients.
        let alpha2 = rng.uniform(0.0, 1.0);
        let other = pseudo_cop_zmp_weighted(&c1, &c2, alpha2, 5.0).unwrap();
        let nv = (n1 * (1.0 - alpha2) + n2 * alpha2).norm();
        let dv = decompose_on_virtual_plane(&other.cop.point, &line, &other.cop.plane.normal);
        let predicted = ((1.0 - alpha2) * ac1 + alpha2 * ac2) / nv;
        if (dv.across - predicted).abs() > DIFFERENT
            && (dv.across - ((1.0 - alpha2) * ac1 + alpha2 * ac2)).abs() > DIFFERENT
        {
            fails_33_other += 1;
        }
    }
    eprintln!("failures: (32) {fails_32}, (33) other weights {fails_33_other}, (33) normalised {fails_33_normalised} of {cases}");
    for (name, count) in [
        ("(32)", fails_32),
        ("(33) other weights", fails_33_other),
        ("(33) normalised", fails_33_normalised),
    ] {
        assert!(
            count * 100 >= cases * 95,
            "{name} failed in only {count}/{cases}"
        );
    }
}

/// The 2-D claims of Appendix III: feet in one sagittal plane (`OA1 = OA2`, forces in that
/// plane, no free moment). With the pressure weights the pseudo-CoP-ZMP stays in the sagittal
/// plane (`OA3 = OA1 = OA2`). Our derivation shows more: `OA3` is a weighted mean of `OA1` and
/// `OA2` for *every* weight (and with in-plane friction), so the point stays in the plane for
/// other weights too — the paper's "for any other choice, the virtual CoP-ZMP is outside the
/// plane" does not hold for the eq. (27) point (see `docs/theory.md`). What does single out the
/// pressure weights is (33), checked above, and out-of-plane friction moves the point out.
#[test]
fn appendix_iii_two_dimensional_case() {
    let mut rng = SampleRng::new(2);
    for _ in 0..1000 {
        // Sagittal plane y = y0; both planes are tilted about the y axis, so their intersection
        // line is along y (u = ±y) and the sagittal plane is perpendicular to it.
        let y0 = rng.uniform(-0.2, 0.2);
        let t1 = rng.uniform(-0.4, 0.4);
        let t2 = t1
            + rng.uniform(0.05, 0.5)
                * if rng.uniform(0.0, 1.0) < 0.5 {
                    -1.0
                } else {
                    1.0
                };
        let n_of = |t: f64| UnitVec3::new_normalize(Vec3::new(t.sin(), 0.0, t.cos()));
        let p1 = Plane {
            point: Point3::new(-0.2, 0.0, 0.0),
            normal: n_of(t1),
        };
        let p2 = Plane {
            point: Point3::new(0.3, 0.0, 0.05),
            normal: n_of(t2),
        };
        let place = |pl: &Plane, x: f64| {
            // The point of the plane at abscissa x in the sagittal plane y = y0.
            let n = pl.normal.into_inner();
            let z = pl.point.z - (x - pl.point.x) * n.x / n.z;
            Point3::new(x, y0, z)
        };
        let in_plane_friction = |rng: &mut SampleRng, pl: &Plane, fz: f64| {
            let along = pl.normal.cross(&Vec3::y());
            along * rng.uniform(-0.4, 0.4) * fz
        };
        let fz1 = rng.uniform(50.0, 800.0);
        let fz2 = rng.uniform(50.0, 800.0);
        let f1 = if rng.uniform(0.0, 1.0) < 0.5 {
            Vec3::zeros()
        } else {
            in_plane_friction(&mut rng, &p1, fz1)
        };
        let f2 = if rng.uniform(0.0, 1.0) < 0.5 {
            Vec3::zeros()
        } else {
            in_plane_friction(&mut rng, &p2, fz2)
        };
        let x1 = rng.uniform(-0.35, -0.05);
        let x2 = rng.uniform(0.15, 0.45);
        let c1 = PlaneContact {
            wrench: contact_at(
                &p1,
                &place(&p1, x1),
                fz1,
                &f1,
                0.0,
                Point3::new(x1, y0, 0.1),
            ),
            plane: p1,
        };
        let c2 = PlaneContact {
            wrench: contact_at(
                &p2,
                &place(&p2, x2),
                fz2,
                &f2,
                0.0,
                Point3::new(x2, y0, 0.1),
            ),
            plane: p2,
        };
        let pressure_weighted = pseudo_cop_zmp(&c1, &c2, 5.0).unwrap();
        assert!(
            (pressure_weighted.cop.point.y - y0).abs() < POINT_M,
            "pressure weights left the plane"
        );
        let alpha2 = rng.uniform(0.0, 1.0);
        let other = pseudo_cop_zmp_weighted(&c1, &c2, alpha2, 5.0).unwrap();
        assert!(
            (other.cop.point.y - y0).abs() < POINT_M,
            "weight {alpha2} left the plane"
        );
        // Friction across the sagittal plane (along u) moves the point out of it.
        let side = Vec3::y() * 0.3 * fz2;
        let c2_side = PlaneContact {
            wrench: contact_at(
                &p2,
                &place(&p2, x2),
                fz2,
                &(f2 + side),
                0.0,
                Point3::new(x2, y0, 0.1),
            ),
            plane: p2,
        };
        let out = pseudo_cop_zmp(&c1, &c2_side, 5.0).unwrap();
        assert!(
            (out.cop.point.y - y0).abs() > DIFFERENT,
            "out-of-plane friction should move the point"
        );
    }
}

/// The automatic switch between intersecting planes (eqs. 25–29) and stairs (34–35) at
/// `PARALLEL_PLANES_TOLERANCE_RAD` is continuous: a step of 0.2 m whose upper tread tilts by an
/// angle just below and just above the tolerance gives the same point to `SWITCH_JUMP_M`, with
/// and without friction; the jump is also no larger than the change between two angles on the
/// same side of the switch.
#[test]
fn switch_at_parallel_planes_tolerance_is_continuous() {
    let mut rng = SampleRng::new(34);
    let tol = PARALLEL_PLANES_TOLERANCE_RAD;
    let mut max_jump: f64 = 0.0;
    for case in 0..200 {
        let mu = if case % 2 == 0 { 0.0 } else { 0.5 };
        let az = rng.uniform(0.0, 6.3);
        let low = Plane::horizontal(0.0);
        let fz1 = rng.uniform(50.0, 800.0);
        let fz2 = rng.uniform(50.0, 800.0);
        let fr1 = rng.vec3(mu * fz1 / 3f64.sqrt());
        let fr2 = rng.vec3(mu * fz2 / 3f64.sqrt());
        let (m1, m2) = (rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0));
        let xy1 = [rng.uniform(-0.1, 0.1), rng.uniform(0.05, 0.2)];
        let xy2 = [rng.uniform(0.2, 0.4), rng.uniform(-0.2, -0.05)];
        let at = |angle: f64| {
            let high = Plane {
                point: Point3::new(0.3, 0.0, 0.2),
                normal: tilted_normal(angle, az),
            };
            let a = foot(&low, xy1, fz1, fr1, m1);
            let b = foot(&high, xy2, fz2, fr2, m2);
            pseudo_cop_zmp(&a, &b, 5.0).unwrap()
        };
        let below = at(tol * (1.0 - 1e-9));
        let above = at(tol * (1.0 + 1e-9));
        assert_eq!(below.case, TerrainCase::Parallel);
        assert_eq!(above.case, TerrainCase::Intersecting);
        let jump = (below.cop.point - above.cop.point).norm();
        assert!(jump < SWITCH_JUMP_M, "jump {jump} m at the switch");
        max_jump = max_jump.max(jump);
        // The same angle step away from the switch, on the intersecting side.
        let far1 = at(tol * 1.5);
        let far2 = at(tol * 1.5 * (1.0 + 2e-9));
        let smooth = (far1.cop.point - far2.cop.point).norm();
        assert!(jump < smooth + SWITCH_JUMP_M);
    }
    eprintln!("largest move across the parallel-planes switch: {max_jump:e} m");
}

/// Crossing the coplanar tolerance (1 µm between parallel planes) moves nothing either.
#[test]
fn switch_at_coplanar_tolerance_is_continuous() {
    let low = Plane::horizontal(0.0);
    let a = foot(&low, [0.0, 0.1], 400.0, Vec3::new(30.0, -10.0, 0.0), 2.0);
    let at = |gap: f64| {
        let high = Plane::horizontal(gap);
        let b = foot(&high, [0.3, -0.1], 200.0, Vec3::new(-20.0, 5.0, 0.0), -1.0);
        pseudo_cop_zmp(&a, &b, 5.0).unwrap()
    };
    let below = at(1e-6 * (1.0 - 1e-6));
    let above = at(1e-6 * (1.0 + 1e-6));
    assert_eq!(below.case, TerrainCase::Coplanar);
    assert_eq!(above.case, TerrainCase::Parallel);
    assert!((below.cop.point - above.cop.point).norm() < SWITCH_JUMP_M);
}

/// `virtual_plane` on its own: eq. (25) line in both planes, the plane through it, weights
/// outside `[0, 1]` rejected.
#[test]
fn virtual_plane_contains_the_intersection_line() {
    let mut rng = SampleRng::new(26);
    for _ in 0..500 {
        let (c1, c2) = random_stance(&mut rng, 0.0, 0.05);
        let alpha2 = rng.uniform(0.0, 1.0);
        let near = Point3::new(0.0, 0.0, 0.0);
        let (pi, case, line) = virtual_plane(&c1.plane, &c2.plane, alpha2, &near).unwrap();
        assert_eq!(case, TerrainCase::Intersecting);
        let line = line.unwrap();
        for t in [-1.0, 0.0, 2.0] {
            let p = line.point_at(t);
            assert!(c1.plane.signed_distance(&p).abs() < RESIDUAL);
            assert!(c2.plane.signed_distance(&p).abs() < RESIDUAL);
            assert!(pi.signed_distance(&p).abs() < RESIDUAL);
        }
        let expected = (c1.plane.normal.into_inner() * (1.0 - alpha2)
            + c2.plane.normal.into_inner() * alpha2)
            .normalize();
        assert!((pi.normal.into_inner() - expected).norm() < DIRECTION);
    }
    let floor = Plane::horizontal(0.0);
    assert!(virtual_plane(&floor, &floor, 1.5, &Point3::origin()).is_err());
    assert!(virtual_plane(&floor, &floor, f64::NAN, &Point3::origin()).is_err());
}

/// The pseudo-CoP-ZMP is continuous in the forces as a foot unloads and lifts (its pressure
/// weight goes to 0 and stays there while it pulls): unlike `stairs_cop_zmp`, whose weight jumps
/// at the threshold. Sweep foot 2's normal force from 20 N to −5 N in 1 mN steps: no step moves
/// the point more than `STEP_BOUND_M`.
#[test]
fn pseudo_cop_zmp_is_continuous_as_a_foot_unloads() {
    // 1 mN on a 500 N stance moves a CoP by ~|C1C2| · 1e-3/500 ≈ 1e-6 m; 1e-5 m bounds it with
    // a 10× margin and would catch any jump of the weights (a 5 N jump moves it by ~5 mm).
    const STEP_BOUND_M: f64 = 1e-5;
    let floor = Plane::horizontal(0.0);
    let slope = Plane {
        point: Point3::new(0.3, 0.0, 0.0),
        normal: tilted_normal(0.2, 1.0),
    };
    let a = foot(&floor, [0.0, 0.1], 480.0, Vec3::new(20.0, 5.0, 0.0), 1.0);
    let mut previous: Option<Point3> = None;
    let mut largest: f64 = 0.0;
    for i in 0..=25_000 {
        let fz = 20.0 - i as f64 * 1e-3;
        let b = foot(
            &slope,
            [0.35, -0.1],
            fz,
            Vec3::new(-0.1 * fz.abs(), 0.0, 0.0),
            0.02 * fz,
        );
        let c = pseudo_cop_zmp(&a, &b, 5.0).unwrap().cop.point;
        if let Some(p) = previous {
            largest = largest.max((c - p).norm());
        }
        previous = Some(c);
    }
    assert!(largest < STEP_BOUND_M, "largest step {largest} m");
}

//! A hand-worked example in the geometry of Section IV (Figs. 3–4): two feet on two planes that
//! meet along a line, and a stairs stance (Section IV-C). Every expected number below is worked
//! out by hand in the comments (exact fractions), not copied from the code's output.

use copzmp::balance::{
    center_of_pressure, decompose_on_virtual_plane, pseudo_cop_zmp, stairs_cop_zmp,
    virtual_zmp_honda, zero_moment_point, PlaneContact, TerrainCase,
};
use copzmp::spatial::{Line, Plane, Point3, Vec3, Wrench};

/// Hand-worked values are exact fractions; the code's roundoff is ~1e-16 relative.
const EXACT: f64 = 1e-12;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < EXACT
}

/// Geometry (world z-up, m):
/// - Π1, the floor: through O = (0, 0, 0), n1 = (0, 0, 1).
/// - Π2, a slope rising toward +y: through O, n2 = (0, −0.6, 0.8) (a 3-4-5 triangle: the slope
///   is atan(0.75) = 36.87°).
/// - Eq. (25): u = n1 × n2 / |n1 × n2| = (0.6, 0, 0)/0.6 = x. The line (O, u) is the x axis.
/// - In-plane directions perpendicular to u: v1 = n1 × u = y, v2 = n2 × u = (0, 0.8, 0.6).
///
/// Feet (no friction, no free moment: pure pressure):
/// - foot 1 on the floor at C1 = O + 0.1 u − 0.1 v1 = (0.1, −0.1, 0), R1^p = 160 N;
/// - foot 2 on the slope at C2 = O + 0.3 u + 0.25 v2 = (0.3, 0.2, 0.15), R2^p = 250 N
///   (check: n2·C2 = −0.12 + 0.12 = 0, on Π2).
///
/// So OA1 = 0.1, A1C1 = −0.1, OA2 = 0.3, A2C2 = 0.25.
fn two_plane_stance() -> (PlaneContact, PlaneContact) {
    let floor = Plane::new(Point3::origin(), Vec3::z()).unwrap();
    let slope = Plane::new(Point3::origin(), Vec3::new(0.0, -0.6, 0.8)).unwrap();
    // Measured about a sensor 0.1 m above each CoP along the normal, as an ankle F/T would.
    let c1 = Point3::new(0.1, -0.1, 0.0);
    let c2 = Point3::new(0.3, 0.2, 0.15);
    let f1 = Vec3::new(0.0, 0.0, 160.0);
    let f2 = Vec3::new(0.0, -150.0, 200.0); // 250 × n2
    let foot1 = Wrench::force_at(f1, c1).at(c1 + Vec3::z() * 0.1);
    let foot2 = Wrench::force_at(f2, c2).at(c2 + Vec3::new(0.0, -0.06, 0.08));
    (
        PlaneContact {
            wrench: foot1,
            plane: floor,
        },
        PlaneContact {
            wrench: foot2,
            plane: slope,
        },
    )
}

#[test]
fn local_cops_are_recovered() {
    // Eq. (13) on each plane gives back where the forces were applied.
    let (a, b) = two_plane_stance();
    let c1 = center_of_pressure(&a.wrench, &a.plane, 5.0).unwrap();
    let c2 = center_of_pressure(&b.wrench, &b.plane, 5.0).unwrap();
    assert!((c1.point - Point3::new(0.1, -0.1, 0.0)).norm() < EXACT);
    assert!((c2.point - Point3::new(0.3, 0.2, 0.15)).norm() < EXACT);
    assert!(close(c1.normal_force, 160.0) && close(c2.normal_force, 250.0));
}

#[test]
fn pseudo_cop_zmp_of_the_two_plane_stance() {
    // Eq. (26): R1^p n1 + R2^p n2 = (0, −150, 160 + 200) = (0, −150, 360), of norm 390
    // (150² + 360² = 390²), so n = (0, −5/13, 12/13); the weights are α2 = 250/410 = 25/41.
    // Eq. (28): R = (0, −150, 360) N.
    // Eq. (29), about O: OC1 × R1 = (0.1, −0.1, 0) × (0, 0, 160) = (−16, −16, 0);
    //   OC2 × R2 = (0.3, 0.2, 0.15) × (0, −150, 200) = (40 + 22.5, −60, −45) = (62.5, −60, −45);
    //   M_O = (46.5, −76, −45) N·m.
    // Eq. (27): R·n = 390 N; n × M_O = ((225 + 912)/13, 558/13, 232.5/13), so
    //   OC = (1137, 558, 232.5) / 5070 = (0.224260…, 0.110059…, 0.045857…) m.
    // On Π: n·OC = (−5·558 + 12·232.5)/(13·5070) = 0.
    // The moment there is n (R·M_O)/(R·n) with R·M_O = 11400 − 16200 = −4800: a free moment of
    // −4800/390 = −160/13 N·m along n, no tipping part.
    let (a, b) = two_plane_stance();
    let c = pseudo_cop_zmp(&a, &b, 5.0).unwrap();
    assert_eq!(c.case, TerrainCase::Intersecting);
    assert!(close(c.weights[1], 25.0 / 41.0));
    let n = c.cop.plane.normal.into_inner();
    assert!((n - Vec3::new(0.0, -5.0 / 13.0, 12.0 / 13.0)).norm() < EXACT);
    let expected = Point3::new(1137.0 / 5070.0, 558.0 / 5070.0, 232.5 / 5070.0);
    assert!((c.cop.point - expected).norm() < EXACT, "{}", c.cop.point);
    assert!(close(c.cop.normal_force, 390.0));
    assert!(close(c.cop.free_moment, -160.0 / 13.0));
    assert!(c.cop.friction_force.norm() < EXACT); // R is along n: no tangential part
    let line = c.intersection.unwrap();
    assert!(line.direction.into_inner().cross(&Vec3::x()).norm() < EXACT);
    assert!(line.distance(&Point3::origin()) < EXACT);
}

#[test]
fn appendix_iii_numbers_of_the_two_plane_stance() {
    // Eq. (31): OC = OA3 u + A3C v with v = n × u = (0, 12/13, 5/13):
    //   OA3 = 1137/5070 = 0.22426…, A3C = v·OC = (12·558 + 5·232.5)/(13·5070) = 46.5/390.
    // The derivation (docs/theory.md) predicts A3C = Σ R_i^p A_iC_i / (R·n)
    //   = (160·(−0.1) + 250·0.25)/390 = 46.5/390 ✓, and
    //   OA3 = Σ R_i^p (n·n_i) OA_i / (R·n) with n·n1 = 12/13, n·n2 = 12.6/13:
    //   (160·12/13·0.1 + 250·12.6/13·0.3)/390 = (192 + 945)/(13·390) = 1137/5070 ✓.
    // Eq. (33) with β_i = R_i^p/390 = 16/39, 25/39: (16·(−0.1) + 25·0.25)/39 = 4.65/39
    //   = 46.5/390 ✓ (holds). With the normalised α = 16/41, 25/41: 4.65/41 ≠ 46.5/390 ✗.
    // Eq. (32) with β: (16·0.1 + 25·0.3)/39 = 9.1/39 = 0.2333 ≠ 0.22426 ✗;
    //   with α: 9.1/41 = 0.22195 ≠ 0.22426 ✗.
    let (a, b) = two_plane_stance();
    let c = pseudo_cop_zmp(&a, &b, 5.0).unwrap();
    // The returned line's point is the one closest to the data; the paper's O is any point of
    // the line, here the origin.
    let found = c.intersection.unwrap();
    assert!(found.distance(&Point3::origin()) < EXACT);
    // Eq. (25) gives n1 × n2 = (0.6, 0, 0): u = +x.
    assert!(close(found.direction.x, 1.0));
    let line = Line {
        point: Point3::origin(),
        direction: found.direction,
    };
    let d = decompose_on_virtual_plane(&c.cop.point, &line, &c.cop.plane.normal);
    assert!(close(d.along, 1137.0 / 5070.0));
    assert!(close(d.across, 46.5 / 390.0));
    assert!(close(d.across, (16.0 * -0.1 + 25.0 * 0.25) / 39.0)); // (33) with β
    assert!((d.across - (16.0 * -0.1 + 25.0 * 0.25) / 41.0).abs() > 1e-3); // (33) with α fails
    assert!((d.along - 9.1 / 39.0).abs() > 1e-3 && (d.along - 9.1 / 41.0).abs() > 1e-3); // (32) fails
                                                                                         // The local coordinates, from the same decomposition on Π1 and Π2.
    let d1 = decompose_on_virtual_plane(&Point3::new(0.1, -0.1, 0.0), &line, &a.plane.normal);
    let d2 = decompose_on_virtual_plane(&Point3::new(0.3, 0.2, 0.15), &line, &b.plane.normal);
    assert!(close(d1.along, 0.1) && close(d1.across, -0.1));
    assert!(close(d2.along, 0.3) && close(d2.across, 0.25));
}

#[test]
fn honda_virtual_zmp_of_the_two_plane_stance() {
    // Eqs. (23)–(24) at mid double support, h = 0.5:
    //   C_H = (C1 + C2)/2 = (0.2, 0.05, 0.075); n_H ∝ (n1 + n2)/2 = (0, −0.3, 0.9) ∝ (0, −1, 3)/√10.
    // Moment there: M_O + R × OC_H, R × OC_H = (0, −150, 360) × (0.2, 0.05, 0.075)
    //   = (−11.25 − 18, 72, 30) = (−29.25, 72, 30), so M_CH = (17.25, −4, −15) N·m.
    // M·n_H = (4 − 45)/√10 = −41/√10; |M|² = 538.5625, so |M × n_H|² = 538.5625 − 168.1 = 370.4625.
    // The angle is atan(√370.4625 / (41/√10)) = atan2(√3704.625, 41) ≈ 0.978 rad (56°): Honda's
    // point is far from satisfying the CoP-ZMP condition (Section IV-A).
    let (a, b) = two_plane_stance();
    let v = virtual_zmp_honda(&a, &b, 0.5, 5.0).unwrap();
    assert!((v.point - Point3::new(0.2, 0.05, 0.075)).norm() < EXACT);
    assert!((v.normal.into_inner() - Vec3::new(0.0, -1.0, 3.0) / 10f64.sqrt()).norm() < EXACT);
    assert!(close(v.violation_angle, 3704.625f64.sqrt().atan2(41.0)));
    assert!(v.violation_angle > 0.97);
}

#[test]
fn pseudo_zmp_coincides_with_the_pseudo_cop() {
    // Section III-A, last paragraph: with the virtual plane, the pseudo-ZMP of the
    // gravito-inertial wrench, which balances the contacts (eqs. 18–19: R^gi = −R^c,
    // M^gi = −M^c), is the pseudo-CoP.
    let (a, b) = two_plane_stance();
    let c = pseudo_cop_zmp(&a, &b, 5.0).unwrap();
    let gi = -a.wrench.plus(&b.wrench);
    let d = zero_moment_point(&gi, &c.cop.plane, 5.0).unwrap();
    assert!((d.point - c.cop.point).norm() < EXACT);
}

#[test]
fn stairs_with_and_without_friction() {
    // Section IV-C. Low tread z = 0, foot 1 at C1 = (0, 0, 0), R1^p = 300 N; high tread
    // z = 0.15, foot 2 at C2 = (0.3, 0, 0.15), R2^p = 100 N.
    // Eq. (35): α2 = 100/400 = 0.25. Eq. (34): C = 0.75 C1 + 0.25 C2 = (0.075, 0, 0.0375).
    let low = Plane::horizontal(0.0);
    let high = Plane::horizontal(0.15);
    let f1 = PlaneContact {
        wrench: Wrench::force_at(Vec3::new(0.0, 0.0, 300.0), Point3::origin()),
        plane: low,
    };
    let f2 = PlaneContact {
        wrench: Wrench::force_at(Vec3::new(0.0, 0.0, 100.0), Point3::new(0.3, 0.0, 0.15)),
        plane: high,
    };
    let s = stairs_cop_zmp(&f1, &f2, 5.0).unwrap();
    let p = pseudo_cop_zmp(&f1, &f2, 5.0).unwrap();
    assert_eq!(p.case, TerrainCase::Parallel);
    assert!((s.cop.point - Point3::new(0.075, 0.0, 0.0375)).norm() < EXACT);
    assert!((p.cop.point - s.cop.point).norm() < EXACT);

    // Add 20 N of friction along +x under foot 2. At C = (0.075, 0, 0.0375):
    //   CC1 × F1 = (−0.075, 0, −0.0375) × (0, 0, 300) = (0, 22.5, 0);
    //   CC2 × F2 = (0.225, 0, 0.1125) × (20, 0, 100) = (0, 2.25 − 22.5, 0) = (0, −20.25, 0).
    // A tangential moment (0, 2.25, 0) = Δh₂ · 20 N remains (the caveat). The pseudo-CoP-ZMP on
    // the same plane z = 0.0375 moves by δ along x so that R × (δ, 0, 0) = (0, 400 δ, 0)
    // cancels it: δ = −2.25/400 = −0.005625, C = (0.069375, 0, 0.0375).
    let f2 = PlaneContact {
        wrench: Wrench::force_at(Vec3::new(20.0, 0.0, 100.0), Point3::new(0.3, 0.0, 0.15)),
        plane: high,
    };
    let s = stairs_cop_zmp(&f1, &f2, 5.0).unwrap();
    let p = pseudo_cop_zmp(&f1, &f2, 5.0).unwrap();
    assert!((s.cop.point - Point3::new(0.075, 0.0, 0.0375)).norm() < EXACT);
    assert!(
        (p.cop.point - Point3::new(0.069375, 0.0, 0.0375)).norm() < EXACT,
        "{}",
        p.cop.point
    );
    let total = f1.wrench.plus(&f2.wrench);
    assert!((total.moment_at(&s.cop.point) - Vec3::new(0.0, 2.25, 0.0)).norm() < EXACT);
}

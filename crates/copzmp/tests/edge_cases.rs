//! Numerical edge cases of the theory engine (`spatial`, `balance`): thresholds, vanishing
//! normal force, nearly parallel and anti-parallel planes, lab frames far from the origin,
//! subnormal, huge and non-finite inputs. Never a panic; never NaN or infinity in an `Ok`.
//! Summarised in `docs/reliability.md`, section "Numerical edge cases".

mod common;

use common::{contact_at, from_plane_2d, tilted_normal, RESIDUAL};
use copzmp::balance::{
    center_of_pressure, center_of_pressure_from_load_cells, center_of_pressure_from_pressure_field,
    center_of_pressure_of_contacts, coincidence, gravito_inertial_wrench, pseudo_cop_zmp,
    pseudo_cop_zmp_weighted, stairs_cop_zmp, virtual_plane, virtual_zmp_honda, zero_moment_point,
    zero_moment_point_horizontal, CenterOfPressure, LoadCell, PlaneContact, PressureSample,
    PseudoCopZmp, TerrainCase, Undefined, ZeroMomentPoint, PARALLEL_PLANES_TOLERANCE_RAD,
    STANDARD_GRAVITY,
};
use copzmp::spatial::{
    central_axis, is_finite3, noncentral_axis, Line, Plane, Point3, UnitVec3, Vec3, Wrench,
};
use proptest::prelude::*;

/// Translation of the "far" lab frame, m: 1e5 m (100 km) east, south and 50 m up.
const FAR: Vec3 = Vec3::new(1e5, -1e5, 50.0);

/// Agreement of a result computed in the far frame with the same one computed near the origin,
/// m. Coordinates of 1e5 m carry an absolute rounding of 1e5 × 1.1e-16 ≈ 1.5e-11 m, and the
/// formulas only ever subtract two such coordinates once (local origin), so 1e-9 m holds with
/// a large margin; a formula that worked from the world origin would lose ~1e-6 m here.
const FAR_AGREEMENT_M: f64 = 1e-9;

fn cop_is_finite(c: &CenterOfPressure) -> bool {
    is_finite3(&c.point.coords)
        && c.normal_force.is_finite()
        && is_finite3(&c.friction_force)
        && c.free_moment.is_finite()
        && c.plane.is_finite()
}

fn zmp_is_finite(z: &ZeroMomentPoint) -> bool {
    is_finite3(&z.point.coords)
        && z.normal_force.is_finite()
        && z.normal_moment.is_finite()
        && z.plane.is_finite()
}

fn pseudo_is_finite(p: &PseudoCopZmp) -> bool {
    cop_is_finite(&p.cop)
        && p.weights.iter().all(|w| w.is_finite())
        && p.intersection
            .is_none_or(|l| is_finite3(&l.point.coords) && is_finite3(&l.direction))
}

// ---------------------------------------------------------------- thresholds

#[test]
fn zero_negative_and_threshold_normal_forces() {
    let floor = Plane::horizontal(0.0);
    let at = |fz: f64| {
        Wrench::new(
            Vec3::new(3.0, -2.0, fz),
            Vec3::new(1.0, 2.0, 0.5),
            Point3::new(0.0, 0.0, 0.1),
        )
    };
    for fz in [0.0, -0.0, -1.0, -1e6, 4.999_999, f64::MIN_POSITIVE, 5e-324] {
        let e = center_of_pressure(&at(fz), &floor, 5.0).unwrap_err();
        assert_eq!(e.code(), "no_contact", "fz = {fz}");
    }
    // Exactly at and one ulp above the threshold: defined and finite.
    for fz in [5.0, f64::from_bits(5f64.to_bits() + 1)] {
        let c = center_of_pressure(&at(fz), &floor, 5.0).unwrap();
        assert!(cop_is_finite(&c) && c.normal_force >= 5.0);
    }
    // A threshold of 0 still rejects a zero force (division by zero), accepts a subnormal one,
    // whose CoP is far away but finite, or else reported as overflow.
    assert!(center_of_pressure(&at(0.0), &floor, 0.0).is_err());
    match center_of_pressure(&at(5e-324), &floor, 0.0) {
        Ok(c) => assert!(cop_is_finite(&c)),
        Err(e) => assert_eq!(e.code(), "non_finite"),
    }
    // A NaN or negative threshold never lets a non-positive force through.
    assert!(center_of_pressure(&at(0.0), &floor, -1.0).is_err());
    assert!(center_of_pressure(&at(100.0), &floor, f64::NAN).is_err());
    // No samples, no cells, no contacts: no contact.
    assert!(center_of_pressure_from_pressure_field(&[], &floor, 5.0).is_err());
    assert!(center_of_pressure_from_load_cells(&[], &floor, 5.0).is_err());
    assert!(center_of_pressure_of_contacts([].iter(), &floor, 5.0).is_err());
}

#[test]
fn zmp_as_the_normal_force_vanishes() {
    // −R^gi·z = m (9.81 + a_z): sweep a_z down to free fall and beyond.
    let floor = Plane::horizontal(0.0);
    let com = Point3::new(0.1, 0.0, 0.9);
    let hd = Vec3::new(3.0, -4.0, 1.0);
    let mut last_ok = None;
    for i in 0..=2000 {
        let a_z = -9.81 + 1.0 - i as f64 * 1e-3; // required force from 60 N down to −60 N
        let gi = gravito_inertial_wrench(60.0, com, Vec3::new(0.5, 0.0, a_z), hd, STANDARD_GRAVITY);
        let r = zero_moment_point(&gi, &floor, 5.0);
        let r21 =
            zero_moment_point_horizontal(60.0, com, Vec3::new(0.5, 0.0, a_z), hd, 9.81, 0.0, 5.0);
        let required = -gi.force.z;
        match (r, r21) {
            (Ok(d), Ok(d21)) => {
                assert!(required >= 5.0 && zmp_is_finite(&d) && is_finite3(&d21.coords));
                last_ok = Some(required);
            }
            (Err(Undefined::NoNormalForce { normal_force, .. }), Err(_)) => {
                assert!(normal_force < 5.0 && (normal_force - required).abs() < RESIDUAL);
            }
            other => panic!("inconsistent outcomes at a_z = {a_z}: {other:?}"),
        }
    }
    assert!(last_ok.unwrap() < 5.06);
    // R^gi parallel to a vertical wall: R·n = 0 exactly.
    let wall = Plane::new(Point3::new(1.0, 0.0, 0.0), Vec3::x()).unwrap();
    let gi = gravito_inertial_wrench(60.0, com, Vec3::zeros(), hd, STANDARD_GRAVITY);
    assert_eq!(
        zero_moment_point(&gi, &wall, 5.0).unwrap_err().code(),
        "no_contact"
    );
    // A nearly parallel plane (tilted 89.99°): R·n = 60 × 9.81 × cos(89.99°) ≈ 0.1 N < 5 N.
    let steep = Plane {
        point: Point3::origin(),
        normal: tilted_normal(89.99f64.to_radians(), 0.0),
    };
    assert_eq!(
        zero_moment_point(&gi, &steep, 5.0).unwrap_err().code(),
        "no_contact"
    );
    // With a threshold of 0 the (static) ZMP is where the vertical through G meets the plane:
    // z = −0.1 m × tan(89.99°) = −573 m, far but finite.
    let still = gravito_inertial_wrench(60.0, com, Vec3::zeros(), Vec3::zeros(), STANDARD_GRAVITY);
    let d = zero_moment_point(&still, &steep, 0.0).unwrap();
    assert!(zmp_is_finite(&d));
    assert!(
        // 573 m from the data: RESIDUAL scaled by that distance.
        (d.point.z + 0.1 * 89.99f64.to_radians().tan()).abs() < RESIDUAL * 1e3,
        "{}",
        d.point
    );
}

// ---------------------------------------------------------------- plane pairs

fn foot(plane: &Plane, xy: [f64; 2], fz: f64) -> PlaneContact {
    let c = from_plane_2d(plane, xy);
    PlaneContact {
        wrench: contact_at(
            plane,
            &c,
            fz,
            &Vec3::new(10.0, -5.0, 0.0),
            1.5,
            c + plane.normal.into_inner() * 0.08,
        ),
        plane: *plane,
    }
}

#[test]
fn nearly_parallel_and_anti_parallel_planes() {
    let low = Plane::horizontal(0.0);
    let a = foot(&low, [0.0, 0.1], 400.0);
    for angle in [
        0.0,
        1e-300,
        1e-12,
        1e-8,
        9.999e-5,
        1.0001e-4,
        1e-3,
        0.5,
        1.5,
        3.0,
        core::f64::consts::PI - 1e-3,
    ] {
        let high = Plane {
            point: Point3::new(0.3, 0.0, 0.17),
            normal: tilted_normal(angle, 0.3),
        };
        let b = foot(&high, [0.3, -0.1], 300.0);
        match pseudo_cop_zmp(&a, &b, 5.0) {
            Ok(p) => {
                assert!(pseudo_is_finite(&p), "angle {angle}");
                let expected = if angle < PARALLEL_PLANES_TOLERANCE_RAD {
                    TerrainCase::Parallel
                } else {
                    TerrainCase::Intersecting
                };
                assert_eq!(p.case, expected, "angle {angle}");
            }
            Err(e) => assert!(
                angle > 1.5 && matches!(e.code(), "no_contact" | "opposed_planes"),
                "angle {angle}: {e}"
            ),
        }
        let h = virtual_zmp_honda(&a, &b, 0.5, 5.0);
        if let Ok(v) = h {
            assert!(is_finite3(&v.point.coords) && v.violation_angle.is_finite());
        }
        if let Ok(s) = stairs_cop_zmp(&a, &b, 5.0) {
            assert!(pseudo_is_finite(&s));
        }
    }
    // Anti-parallel within the tolerance: opposed planes, whatever the weight.
    let ceiling = Plane::new(Point3::new(0.0, 0.0, 2.0), Vec3::new(1e-6, 0.0, -1.0)).unwrap();
    for alpha2 in [0.0, 0.3, 0.5, 1.0] {
        let e = virtual_plane(&low, &ceiling, alpha2, &Point3::origin()).unwrap_err();
        assert_eq!(e.code(), "opposed_planes");
    }
    // Just outside it, an equal weighting of nearly opposite normals: |α1 n1 + α2 n2| ≈ 1e-4.
    let almost = Plane {
        point: Point3::new(0.0, 0.0, 2.0),
        normal: tilted_normal(core::f64::consts::PI - 2e-4, 0.0),
    };
    match virtual_plane(&low, &almost, 0.5, &Point3::origin()) {
        Ok((pi, case, line)) => {
            assert!(pi.is_finite() && case == TerrainCase::Intersecting && line.is_some());
        }
        Err(e) => assert_eq!(e.code(), "opposed_planes"),
    }
    // A foot that pulls gets weight 0: the pseudo-CoP-ZMP is the other foot's CoP, on its plane.
    let slope = Plane {
        point: Point3::new(0.3, 0.0, 0.0),
        normal: tilted_normal(0.3, 1.0),
    };
    let pulling = foot(&slope, [0.3, -0.1], -20.0);
    let p = pseudo_cop_zmp(&a, &pulling, 5.0).unwrap();
    assert_eq!(p.weights, [1.0, 0.0]);
    assert!(p.cop.plane.normal.dot(&low.normal) > 1.0 - 1e-15);
    // Stairs with the other foot pulling harder than the loaded one pushes: undefined.
    let up = Plane::horizontal(0.17);
    let lifting = PlaneContact {
        wrench: Wrench::force_at(Vec3::new(0.0, 0.0, -600.0), Point3::new(0.3, 0.0, 0.17)),
        plane: up,
    };
    assert_eq!(
        stairs_cop_zmp(&a, &lifting, 5.0).unwrap_err().code(),
        "no_contact"
    );
}

// ---------------------------------------------------------------- far from the origin

/// The same physical stance, built near the origin and translated by `offset`.
fn stance(offset: Vec3) -> (PlaneContact, PlaneContact, Plane) {
    let floor = Plane {
        point: Point3::new(0.0, 0.0, 0.0) + offset,
        normal: UnitVec3::new_normalize(Vec3::z()),
    };
    let slope = Plane {
        point: Point3::new(0.3, -0.1, 0.02) + offset,
        normal: tilted_normal(0.25, 2.0),
    };
    let a = foot(&floor, [0.05, 0.1], 420.0);
    let b = foot(&slope, [0.1, -0.05], 230.0);
    (a, b, floor)
}

#[test]
fn lab_frame_far_from_the_origin_keeps_precision() {
    let (a0, b0, floor0) = stance(Vec3::zeros());
    let (a1, b1, floor1) = stance(FAR);
    let moved = |p: Point3| p + FAR;
    // CoP, eq. (13).
    let c0 = center_of_pressure(&a0.wrench, &floor0, 5.0).unwrap();
    let c1 = center_of_pressure(&a1.wrench, &floor1, 5.0).unwrap();
    assert!((c1.point - moved(c0.point)).norm() < FAR_AGREEMENT_M);
    assert!((c1.free_moment - c0.free_moment).abs() < RESIDUAL);
    // Pseudo-CoP-ZMP (eqs. 25–29), Honda (23–24), stairs (34).
    let p0 = pseudo_cop_zmp(&a0, &b0, 5.0).unwrap();
    let p1 = pseudo_cop_zmp(&a1, &b1, 5.0).unwrap();
    assert!(
        (p1.cop.point - moved(p0.cop.point)).norm() < FAR_AGREEMENT_M,
        "{:e}",
        (p1.cop.point - moved(p0.cop.point)).norm()
    );
    let h0 = virtual_zmp_honda(&a0, &b0, 0.3, 5.0).unwrap();
    let h1 = virtual_zmp_honda(&a1, &b1, 0.3, 5.0).unwrap();
    assert!((h1.point - moved(h0.point)).norm() < FAR_AGREEMENT_M);
    assert!((h1.violation_angle - h0.violation_angle).abs() < FAR_AGREEMENT_M);
    let step0 = PlaneContact {
        wrench: b0.wrench,
        plane: Plane {
            point: Point3::new(0.3, 0.0, 0.17),
            normal: floor0.normal,
        },
    };
    let step1 = PlaneContact {
        wrench: b1.wrench,
        plane: Plane {
            point: moved(Point3::new(0.3, 0.0, 0.17)),
            normal: floor1.normal,
        },
    };
    let s0 = pseudo_cop_zmp(&a0, &step0, 5.0).unwrap();
    let s1 = pseudo_cop_zmp(&a1, &step1, 5.0).unwrap();
    assert!((s1.cop.point - moved(s0.cop.point)).norm() < FAR_AGREEMENT_M);
    // ZMP, eq. (20), and the coincidence audit.
    let gi0 = gravito_inertial_wrench(
        65.0,
        Point3::new(0.1, 0.0, 0.9),
        Vec3::new(0.4, 0.1, 0.3),
        Vec3::new(2.0, -1.0, 0.5),
        STANDARD_GRAVITY,
    );
    let gi1 = gravito_inertial_wrench(
        65.0,
        moved(Point3::new(0.1, 0.0, 0.9)),
        Vec3::new(0.4, 0.1, 0.3),
        Vec3::new(2.0, -1.0, 0.5),
        STANDARD_GRAVITY,
    );
    let d0 = zero_moment_point(&gi0, &floor0, 5.0).unwrap();
    let d1 = zero_moment_point(&gi1, &floor1, 5.0).unwrap();
    assert!((d1.point - moved(d0.point)).norm() < FAR_AGREEMENT_M);
    let audit = coincidence(&-gi1, &gi1, &floor1, 5.0).unwrap();
    assert!(audit.distance < FAR_AGREEMENT_M);
    let e0 = zero_moment_point_horizontal(
        65.0,
        Point3::new(0.1, 0.0, 0.9),
        Vec3::new(0.4, 0.1, 0.3),
        Vec3::new(2.0, -1.0, 0.5),
        9.81,
        0.0,
        5.0,
    )
    .unwrap();
    let e1 = zero_moment_point_horizontal(
        65.0,
        moved(Point3::new(0.1, 0.0, 0.9)),
        Vec3::new(0.4, 0.1, 0.3),
        Vec3::new(2.0, -1.0, 0.5),
        9.81,
        50.0,
        5.0,
    )
    .unwrap();
    assert!((e1 - moved(e0)).norm() < FAR_AGREEMENT_M);
    // Pressure field and load cells (the local origin is the first cell / the centroid).
    let cells = |o: Vec3| -> Vec<PressureSample> {
        (0..30)
            .map(|i| PressureSample {
                point: Point3::new(0.01 * i as f64, 0.003 * (i % 7) as f64, 0.0) + o,
                pressure: 1e4 * (1 + i % 5) as f64,
                area: 1e-4,
            })
            .collect()
    };
    let f0 = center_of_pressure_from_pressure_field(&cells(Vec3::zeros()), &floor0, 1.0).unwrap();
    let f1 = center_of_pressure_from_pressure_field(&cells(FAR), &floor1, 1.0).unwrap();
    assert!((f1.point - moved(f0.point)).norm() < FAR_AGREEMENT_M);
    let lc = |o: Vec3| -> Vec<LoadCell> {
        [
            (0.0, 0.0, 100.0),
            (0.2, 0.0, 250.0),
            (0.2, 0.08, 60.0),
            (0.0, 0.08, 10.0),
        ]
        .iter()
        .map(|&(x, y, f)| LoadCell::normal(Point3::new(x, y, 0.0) + o, f, &Vec3::z()))
        .collect()
    };
    let l0 = center_of_pressure_from_load_cells(&lc(Vec3::zeros()), &floor0, 5.0).unwrap();
    let l1 = center_of_pressure_from_load_cells(&lc(FAR), &floor1, 5.0).unwrap();
    assert!((l1.point - moved(l0.point)).norm() < FAR_AGREEMENT_M);
}

// ---------------------------------------------------------------- wild inputs

/// Any f64: mostly lab-scale values, often the special ones (NaN, ±∞, ±0, subnormals, extremes).
fn wild() -> BoxedStrategy<f64> {
    prop_oneof![
        6 => -2.0..2.0f64,
        2 => -2000.0..2000.0f64,
        2 => proptest::num::f64::ANY,
        1 => prop_oneof![
            Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(0.0), Just(-0.0),
            Just(5e-324), Just(-5e-324), Just(f64::MIN_POSITIVE), Just(1e300), Just(-1e300),
            Just(f64::MAX), Just(f64::MIN), Just(1e-160), Just(1e160)
        ],
    ]
    .boxed()
}

fn wild_vec() -> BoxedStrategy<Vec3> {
    (wild(), wild(), wild())
        .prop_map(|(x, y, z)| Vec3::new(x, y, z))
        .boxed()
}

fn wild_point() -> BoxedStrategy<Point3> {
    wild_vec().prop_map(Point3::from).boxed()
}

fn wild_wrench() -> BoxedStrategy<Wrench> {
    (wild_vec(), wild_vec(), wild_point())
        .prop_map(|(f, m, p)| Wrench::new(f, m, p))
        .boxed()
}

/// A plane built by hand (public fields): the normal may be anything, even non-unit or NaN.
fn wild_plane() -> BoxedStrategy<Plane> {
    prop_oneof![
        (wild_point(), wild_vec()).prop_map(|(point, n)| Plane {
            point,
            normal: UnitVec3::new_unchecked(n)
        }),
        (wild_point(), wild_vec()).prop_filter_map("normalisable", |(p, n)| Plane::new(p, n).ok()),
        wild().prop_map(Plane::horizontal),
    ]
    .boxed()
}

fn wild_contact() -> BoxedStrategy<PlaneContact> {
    (wild_wrench(), wild_plane())
        .prop_map(|(wrench, plane)| PlaneContact { wrench, plane })
        .boxed()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2048))]

    /// CoP functions on arbitrary inputs: no panic (proptest reports one as a failure), and
    /// every `Ok` is finite.
    #[test]
    fn wild_cop_inputs(
        w in wild_wrench(), pl in wild_plane(), other in wild_wrench(), threshold in wild(),
        samples in proptest::collection::vec((wild_point(), wild(), wild()), 0..5),
    ) {
        if let Ok(c) = center_of_pressure(&w, &pl, threshold) { prop_assert!(cop_is_finite(&c)); }
        if let Ok(c) = center_of_pressure_of_contacts([w, other].iter(), &pl, threshold) { prop_assert!(cop_is_finite(&c)); }
        let field: Vec<PressureSample> = samples.iter().map(|&(point, pressure, area)| PressureSample { point, pressure, area }).collect();
        if let Ok(c) = center_of_pressure_from_pressure_field(&field, &pl, threshold) { prop_assert!(cop_is_finite(&c)); }
        let cells: Vec<LoadCell> = samples.iter().map(|&(position, f, g)| LoadCell { position, force: Vec3::new(g, f, f) }).collect();
        if let Ok(c) = center_of_pressure_from_load_cells(&cells, &pl, threshold) { prop_assert!(cop_is_finite(&c)); }
    }

    /// ZMP functions and the coincidence audit on arbitrary inputs.
    #[test]
    fn wild_zmp_inputs(
        w in wild_wrench(), pl in wild_plane(), threshold in wild(), h in wild(),
        body in (wild(), wild_point(), wild_vec(), wild_vec(), wild()),
    ) {
        let (m, com, a, hd, g) = body;
        let gi = gravito_inertial_wrench(m, com, a, hd, Vec3::new(0.0, 0.0, -g));
        if let Ok(d) = zero_moment_point(&gi, &pl, threshold) { prop_assert!(zmp_is_finite(&d)); }
        if let Ok(d) = zero_moment_point(&w, &pl, threshold) { prop_assert!(zmp_is_finite(&d)); }
        if let Ok(d) = zero_moment_point_horizontal(m, com, a, hd, g, h, threshold) { prop_assert!(is_finite3(&d.coords)); }
        if let Ok(x) = coincidence(&w, &gi, &pl, threshold) {
            prop_assert!(cop_is_finite(&x.cop) && zmp_is_finite(&x.zmp) && x.distance.is_finite());
            prop_assert!(is_finite3(&x.force_residual) && is_finite3(&x.moment_residual));
        }
    }

    /// Terrain functions on arbitrary inputs.
    #[test]
    fn wild_terrain_inputs(c1 in wild_contact(), c2 in wild_contact(), threshold in wild(), alpha in wild(), near in wild_point()) {
        if let Ok(p) = pseudo_cop_zmp(&c1, &c2, threshold) { prop_assert!(pseudo_is_finite(&p)); }
        if let Ok(p) = pseudo_cop_zmp_weighted(&c1, &c2, alpha, threshold) { prop_assert!(pseudo_is_finite(&p)); }
        if let Ok(p) = stairs_cop_zmp(&c1, &c2, threshold) { prop_assert!(pseudo_is_finite(&p)); }
        if let Ok(v) = virtual_zmp_honda(&c1, &c2, alpha, threshold) {
            prop_assert!(is_finite3(&v.point.coords) && v.violation_angle.is_finite() && is_finite3(&v.normal));
        }
        if let Ok((pi, _, l)) = virtual_plane(&c1.plane, &c2.plane, alpha, &near) {
            prop_assert!(pi.is_finite());
            if let Some(l) = l { prop_assert!(is_finite3(&l.point.coords) && is_finite3(&l.direction)); }
        }
    }

    /// Spatial constructors, axes and intersections on arbitrary inputs.
    #[test]
    fn wild_spatial_inputs(w in wild_wrench(), pl in wild_plane(), other in wild_plane(), threshold in wild(), line in (wild_point(), wild_vec())) {
        if let Some(ax) = central_axis(&w, threshold) { prop_assert!(is_finite3(&ax.point.coords) && is_finite3(&ax.direction)); }
        if let Some(ax) = noncentral_axis(&w, &line.1, threshold) { prop_assert!(is_finite3(&ax.point.coords) && is_finite3(&ax.direction)); }
        if let Ok(l) = Line::new(line.0, line.1) {
            if let Some(x) = pl.intersect_line(&l) { prop_assert!(is_finite3(&x.coords)); }
        }
        if let Some(l) = pl.intersection_line(&other, &line.0, 1e-9) {
            prop_assert!(is_finite3(&l.point.coords) && is_finite3(&l.direction));
        }
        if let Ok(p) = Plane::new(line.0, line.1) { prop_assert!(p.is_finite()); }
    }
}

#[test]
fn subnormal_inputs() {
    let floor = Plane::horizontal(0.0);
    // A subnormal normal is rejected by the constructor, not normalised into noise.
    assert!(Plane::new(Point3::origin(), Vec3::new(0.0, 0.0, 5e-324)).is_err());
    // Subnormal moments and offsets are just small numbers.
    let w = Wrench::new(
        Vec3::new(0.0, 0.0, 100.0),
        Vec3::new(5e-324, -5e-324, 0.0),
        Point3::new(5e-324, 0.0, 0.0),
    );
    let c = center_of_pressure(&w, &floor, 5.0).unwrap();
    assert!(cop_is_finite(&c) && c.point.coords.norm() < 1e-300);
    // A subnormal weight is a valid weight.
    let low = foot(&floor, [0.0, 0.1], 300.0);
    let slope = Plane {
        point: Point3::new(0.3, 0.0, 0.0),
        normal: tilted_normal(0.2, 1.0),
    };
    let high = foot(&slope, [0.3, -0.1], 200.0);
    let p = pseudo_cop_zmp_weighted(&low, &high, 5e-324, 5.0).unwrap();
    assert!(pseudo_is_finite(&p));
}

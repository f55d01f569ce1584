//! The capture point (DCM) and the friction usage of contacts: textbook cases, invariance under
//! a rigid motion of the scene, a small pendulum simulation (a CoM whose DCM leaves the foot
//! falls; one whose DCM stays in it is caught), and the contact wrench cone's faces against the
//! closed form of Caron, Pham & Nakamura (ICRA 2015) for rectangles.
use copzmp::balance::capture_point;
use copzmp::spatial::{Plane, Point3, Pose, Rotation, Vec3, Wrench};
use copzmp::support::{
    contact_usage, ContactSurface, ContactWrenchCone, FrictionPyramid, PlaneFrame, Point2,
    SupportPolygon,
};
use proptest::prelude::*;

const GRAVITY: Vec3 = Vec3::new(0.0, 0.0, -9.81);

#[test]
fn flat_ground_is_the_textbook_formula() {
    for (c, v) in [
        (Point3::new(0.1, -0.2, 0.85), Vec3::new(0.4, -0.1, 0.0)),
        (Point3::new(0.0, 0.0, 1.2), Vec3::new(-1.0, 0.5, 0.2)),
    ] {
        let cp = capture_point(&c, &v, &Plane::horizontal(0.05), &GRAVITY).unwrap();
        let h = c.z - 0.05;
        let t = (h / 9.81).sqrt();
        assert!((cp.point.x - (c.x + v.x * t)).abs() < 1e-14);
        assert!((cp.point.y - (c.y + v.y * t)).abs() < 1e-14);
        assert!((cp.point.z - 0.05).abs() < 1e-15);
        assert!((cp.omega - (9.81 / h).sqrt()).abs() < 1e-14);
        assert!((cp.dcm.z - (c.z + v.z * t)).abs() < 1e-14);
    }
    let below = capture_point(
        &Point3::new(0.0, 0.0, -0.1),
        &Vec3::zeros(),
        &Plane::horizontal(0.0),
        &GRAVITY,
    );
    assert_eq!(below.unwrap_err().code(), "com_not_above_plane");
    let nan = capture_point(
        &Point3::new(f64::NAN, 0.0, 1.0),
        &Vec3::zeros(),
        &Plane::horizontal(0.0),
        &GRAVITY,
    );
    assert_eq!(nan.unwrap_err().code(), "non_finite");
    let weightless = capture_point(
        &Point3::new(0.0, 0.0, 1.0),
        &Vec3::zeros(),
        &Plane::horizontal(0.0),
        &Vec3::zeros(),
    );
    assert_eq!(weightless.unwrap_err().code(), "non_finite");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// On a tilted plane, rotating and translating the whole scene (CoM, velocity, plane,
    /// gravity) moves the capture point with it, and its margin to a footprint is unchanged.
    #[test]
    fn rigid_motion_moves_the_capture_point(
        tilt_x in -0.4f64..0.4, tilt_y in -0.4f64..0.4,
        cx in -0.2f64..0.2, cy in -0.2f64..0.2, cz in 0.5f64..1.2,
        vx in -1.0f64..1.0, vy in -1.0f64..1.0, vz in -0.3f64..0.3,
        ax in -1.0f64..1.0, ay in -1.0f64..1.0, angle in -3.0f64..3.0,
    ) {
        let plane = Plane::new(Point3::new(0.0, 0.0, 0.02), Vec3::new(tilt_x, tilt_y, 1.0)).unwrap();
        let c = Point3::new(cx, cy, cz);
        let v = Vec3::new(vx, vy, vz);
        let motion = Pose::from_parts(
            Vec3::new(0.5, -0.3, 0.2).into(),
            Rotation::from_axis_angle(&nalgebra::Unit::new_normalize(Vec3::new(ax, ay, 0.3)), angle),
        );
        let moved_plane = Plane {
            point: motion * plane.point,
            normal: nalgebra::Unit::new_normalize(motion.rotation * plane.normal.into_inner()),
        };
        let a = capture_point(&c, &v, &plane, &GRAVITY).unwrap();
        let b = capture_point(&(motion * c), &(motion.rotation * v), &moved_plane, &(motion.rotation * GRAVITY)).unwrap();
        prop_assert!((motion * a.point - b.point).norm() < 1e-12);
        prop_assert!((motion * a.dcm - b.dcm).norm() < 1e-12);
        prop_assert!((a.omega - b.omega).abs() < 1e-12);
        prop_assert!(plane.signed_distance(&a.point).abs() < 1e-12);
        // The margin to a footprint on the plane is unchanged.
        let frame = PlaneFrame::from_plane(&plane);
        let foot: Vec<Point3> = [(-0.1, -0.05), (0.1, -0.05), (0.1, 0.05), (-0.1, 0.05)]
            .iter().map(|(x, y)| frame.to_world(&Point2::new(*x, *y))).collect();
        let pa = SupportPolygon::from_points(&frame, foot.iter().copied()).unwrap();
        let mframe = PlaneFrame::from_plane(&moved_plane);
        let pb = SupportPolygon::from_points(&mframe, foot.iter().map(|p| motion * p)).unwrap();
        let (ma, mb) = (pa.margin_of_world_point(&a.point).signed_distance, pb.margin_of_world_point(&b.point).signed_distance);
        prop_assert!((ma - mb).abs() < 1e-12, "{} {}", ma, mb);
    }
}

/// Linear inverted pendulum over one fixed foot (a 0.2 m × 0.1 m sole on a flat floor), CoM at
/// 0.8 m moving at a constant velocity when the simulation starts. The best any controller can
/// do is to put the ZMP at the point of the sole closest to the DCM; integrated for 3 s,
/// `c̈ = ω² (c − p)`. The CoM falls (leaves the foot by more than 0.5 m) exactly when its
/// initial DCM is outside the support polygon; otherwise it comes to rest over the foot.
#[test]
fn a_com_falls_exactly_when_its_capture_point_leaves_the_polygon() {
    let plane = Plane::horizontal(0.0);
    let frame = PlaneFrame::from_plane(&plane);
    let foot = SupportPolygon::from_points(
        &frame,
        [(-0.1, -0.05), (0.1, -0.05), (0.1, 0.05), (-0.1, 0.05)]
            .iter()
            .map(|(x, y)| Point3::new(*x, *y, 0.0)),
    )
    .unwrap();
    let h = 0.8;
    let omega = (9.81f64 / h).sqrt();
    let (mut falls, mut caught) = (0, 0);
    for i in 0..21 {
        for j in 0..11 {
            let v = Vec3::new(-0.6 + 0.06 * i as f64, -0.3 + 0.06 * j as f64, 0.0);
            let c0 = Point3::new(0.02, -0.01, h);
            let cp = capture_point(&c0, &v, &plane, &GRAVITY).unwrap();
            let margin = foot.margin_of_world_point(&cp.point).signed_distance;
            if margin.abs() < 2e-3 {
                continue; // on the edge: neither outcome is robust to the integration error
            }
            let (mut c, mut cd) = (c0, v);
            let dt = 1e-3;
            for _ in 0..3_000 {
                // ZMP: the point of the sole closest to the current DCM.
                let xi = c + cd / omega;
                let m = foot.margin_of_world_point(&Point3::new(xi.x, xi.y, 0.0));
                let p = if m.signed_distance >= 0.0 {
                    Point2::new(xi.x, xi.y)
                } else {
                    m.closest_point
                };
                let acc = Vec3::new(
                    omega * omega * (c.x - p.x),
                    omega * omega * (c.y - p.y),
                    0.0,
                );
                cd += acc * dt; // semi-implicit Euler
                c += cd * dt;
                if (c.x.powi(2) + c.y.powi(2)).sqrt() > 0.5 {
                    break;
                }
            }
            let fell = (c.x.powi(2) + c.y.powi(2)).sqrt() > 0.5;
            assert_eq!(
                fell,
                margin < 0.0,
                "v = {v:?}: DCM margin {margin}, fell {fell}"
            );
            if fell {
                falls += 1;
            } else {
                assert!(
                    cd.norm() < 1e-3,
                    "v = {v:?}: caught but still moving at {}",
                    cd.norm()
                );
                caught += 1;
            }
        }
    }
    assert!(falls > 20 && caught > 20, "falls {falls}, caught {caught}");
}

/// The closed-form CWC of a rectangle (Caron, Pham & Nakamura, ICRA 2015), pyramid `|f_x|,
/// |f_y| ≤ μ f_z`, half-sizes `X, Y`, wrench at the centre: the smallest slack of its 16
/// inequalities (≥ 0 inside), written here from the paper, not from the library.
fn closed_form_slack(f: &Vec3, t: &Vec3, mu: f64, x: f64, y: f64) -> f64 {
    let tmin = -mu * (x + y) * f.z + (y * f.x - mu * t.x).abs() + (x * f.y - mu * t.y).abs();
    let tmax = mu * (x + y) * f.z - (y * f.x + mu * t.x).abs() - (x * f.y + mu * t.y).abs();
    [
        mu * f.z - f.x.abs(),
        mu * f.z - f.y.abs(),
        y * f.z - t.x.abs(),
        x * f.z - t.y.abs(),
        t.z - tmin,
        tmax - t.z,
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min)
}

#[test]
fn rectangle_cwc_faces_are_the_closed_form() {
    let (x, y, mu) = (0.11, 0.05, 0.6);
    let sole = ContactSurface::rectangle(Pose::identity(), x, y, mu).unwrap();
    let cwc = ContactWrenchCone::of_contact(&sole, FrictionPyramid::Outer).unwrap();
    assert_eq!(cwc.faces().len(), 16);
    let mut state = 9u64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let (mut inside, mut outside) = (0, 0);
    for _ in 0..20_000 {
        let fz = 100.0;
        let f = Vec3::new(0.8 * fz * next(), 0.8 * fz * next(), fz);
        let t = Vec3::new(0.07 * fz * next(), 0.14 * fz * next(), 0.1 * fz * next());
        let reference = closed_form_slack(&f, &t, mu, x, y);
        if reference.abs() < 1e-6 * fz {
            continue;
        }
        let slack = cwc.slack(&f, &t);
        assert_eq!(
            slack > 0.0,
            reference > 0.0,
            "f {f:?}, τ {t:?}: {slack} vs {reference}"
        );
        if reference > 0.0 {
            inside += 1;
        } else {
            outside += 1;
        }
    }
    assert!(
        inside > 500 && outside > 500,
        "{inside} inside, {outside} outside"
    );
}

#[test]
fn usage_and_cwc_margin_of_measured_wrenches() {
    let pose = Pose::from_parts(
        Vec3::new(0.2, 0.1, 0.05).into(),
        Rotation::from_euler_angles(0.2, -0.1, 0.7),
    );
    let sole = ContactSurface::rectangle(pose, 0.1, 0.05, 0.5).unwrap();
    let cwc = ContactWrenchCone::of_contact(&sole, FrictionPyramid::Inner).unwrap();
    let r = pose.rotation;
    let at = |x: f64, y: f64| pose * Point3::new(x, y, 0.0);
    // 400 N normal, 120 N tangential, at a point of the sole: usage 120/(0.5·400) = 0.6.
    let f = r * Vec3::new(120.0 * 0.6, 120.0 * 0.8, 400.0);
    let w = Wrench::force_at(f, at(0.03, -0.01)).at(Point3::origin());
    let u = contact_usage(&sole, Some(&cwc), &w, 5.0).unwrap();
    assert!((u.friction_usage - 0.6).abs() < 1e-12);
    assert!((u.normal_force - 400.0).abs() < 1e-9);
    assert!(u.torsional_usage.is_none());
    // Inner pyramid μ' = 0.354: |f_y| = 96 N ≤ 141 N, inside.
    assert!(u.cwc_margin.unwrap() > 0.0);
    // Slipping: 250 N tangential → usage 1.25, outside the cone.
    let w = Wrench::force_at(r * Vec3::new(0.0, 250.0, 400.0), at(0.0, 0.0));
    let u = contact_usage(&sole, Some(&cwc), &w, 5.0).unwrap();
    assert!((u.friction_usage - 1.25).abs() < 1e-12 && u.cwc_margin.unwrap() < 0.0);
    // The CoP outside the sole: outside the cone whatever the friction; the margin scales with
    // nothing (same for 10× the load).
    let w1 = Wrench::force_at(r * Vec3::new(0.0, 0.0, 400.0), at(0.13, 0.0));
    let w10 = Wrench::force_at(r * Vec3::new(0.0, 0.0, 4000.0), at(0.13, 0.0));
    let m1 = contact_usage(&sole, Some(&cwc), &w1, 5.0)
        .unwrap()
        .cwc_margin
        .unwrap();
    let m10 = contact_usage(&sole, Some(&cwc), &w10, 5.0)
        .unwrap()
        .cwc_margin
        .unwrap();
    assert!(m1 < 0.0 && (m1 - m10).abs() < 1e-12);
    // CoP on a long edge's mid-point, no tangential force: margin 0 (on the boundary).
    let edge = Wrench::force_at(r * Vec3::new(0.0, 0.0, 400.0), at(0.0, 0.05));
    assert!(
        contact_usage(&sole, Some(&cwc), &edge, 5.0)
            .unwrap()
            .cwc_margin
            .unwrap()
            .abs()
            < 1e-12
    );
    // Unloaded and pulling contacts, non-finite wrenches: typed errors.
    let light = Wrench::force_at(r * Vec3::new(0.0, 0.0, 2.0), at(0.0, 0.0));
    assert_eq!(
        contact_usage(&sole, None, &light, 5.0).unwrap_err().code(),
        "no_contact"
    );
    let nan = Wrench::force_at(Vec3::new(f64::NAN, 0.0, 1.0), at(0.0, 0.0));
    assert_eq!(
        contact_usage(&sole, None, &nan, 5.0).unwrap_err().code(),
        "non_finite"
    );
    // Torsional friction: a yaw couple of 3 N·m at the CoP over μ_τ f_n = 0.02 · 400.
    let soft = sole.with_torsional_friction(0.02).unwrap();
    let w = Wrench::new(
        r * Vec3::new(0.0, 0.0, 400.0),
        r * Vec3::new(0.0, 0.0, 3.0),
        at(0.02, 0.01),
    );
    let u = contact_usage(&soft, None, &w, 5.0).unwrap();
    assert!((u.torsional_usage.unwrap() - 3.0 / 8.0).abs() < 1e-12);
    // A point contact without torsion has no 6-D cone.
    let tip = ContactSurface::polygon(Pose::identity(), &[Point2::origin()], 0.5).unwrap();
    assert_eq!(
        ContactWrenchCone::of_contact(&tip, FrictionPyramid::Inner)
            .unwrap_err()
            .code(),
        "degenerate_cwc"
    );
}

/// Every nonnegative combination of the generators is inside the cone (slack ≥ −rounding), and
/// a generator pushed outward along a face normal leaves it: the faces are the cone's.
#[test]
fn generator_combinations_are_inside_the_enumerated_cone() {
    let outline = [
        Point2::new(0.12, 0.0),
        Point2::new(0.04, 0.06),
        Point2::new(-0.08, 0.05),
        Point2::new(-0.1, -0.04),
        Point2::new(0.05, -0.06),
    ];
    let c = ContactSurface::polygon(Pose::identity(), &outline, 0.7).unwrap();
    let cwc = ContactWrenchCone::of_contact(&c, FrictionPyramid::Inner).unwrap();
    let gens: Vec<(Vec3, Vec3)> = c
        .wrench_generators(FrictionPyramid::Inner)
        .map(|g| (g.force, g.moment_about(&Point3::origin())))
        .collect();
    let mut s = 1u64;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..2000 {
        let (mut f, mut t) = (Vec3::zeros(), Vec3::zeros());
        for (gf, gt) in &gens {
            let l = next().powi(4);
            f += gf * l;
            t += gt * l;
        }
        assert!(cwc.slack(&f, &t) >= -1e-9 * f.norm());
    }
    for a in cwc.faces() {
        let out_f = Vec3::new(a[0], a[1], a[2]);
        let out_t = Vec3::new(a[3], a[4], a[5]);
        let (f, t) = gens
            .iter()
            .fold((Vec3::zeros(), Vec3::zeros()), |(f, t), (gf, gt)| {
                (f + gf, t + gt)
            });
        let scale = 10.0 * (f.norm() + t.norm());
        assert!(cwc.slack(&(f + out_f * scale), &(t + out_t * scale)) < 0.0);
    }
}

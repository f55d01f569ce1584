//! The exact pendular ZMP support area (warm-started simplex, `PendularAreaSolver`) against the
//! reference: Bretl–Lall with Clarabel's LPs (`zmp_support_area`) run to a tight tolerance, on
//! random stances of any orientation, and the degenerate cases (one contact, point contact,
//! tiny friction, CoM near the plane, torsional friction, infeasible and unbounded stances).
use copzmp::spatial::{Plane, Point3, Pose, Rotation, Vec3};
use copzmp::support::{
    default_plane, zmp_support_area, zmp_support_margin, ContactSurface, FrictionPyramid,
    PendularAreaSolver, Point2, ZmpArea, ZmpAreaError, ZmpAreaSettings,
};
use proptest::prelude::*;

/// The agreement asked of the fast path, m.
const EXACT: f64 = 1e-6;

/// The LP reference, refined to [`EXACT`] (Clarabel's optima are accurate to ~1e-8 relative,
/// so a finer tolerance only accumulates near-duplicate vertices).
fn reference(
    contacts: &[ContactSurface],
    plane: &Plane,
    com: &Point3,
    pyramid: FrictionPyramid,
) -> Result<ZmpArea, ZmpAreaError> {
    zmp_support_area(
        contacts,
        plane,
        com,
        &ZmpAreaSettings {
            tolerance: 1e-6,
            pyramid,
            max_lps: 2000,
        },
    )
}

/// Asserts that the exact area and the LP reference are the same polygon: every vertex of each
/// is on the boundary of the other (margins within `EXACT`, after the LP's achieved tolerance),
/// and the margins of `probes` agree to `EXACT`.
fn assert_same(exact: &ZmpArea, lp: &ZmpArea, probes: &[Point3], what: &str) {
    let slack = lp.tolerance + EXACT;
    for i in 0..lp.polygon.len() {
        let v = lp.polygon.vertex_in_world(i).unwrap();
        let m = exact.margin_of(&v).signed_distance;
        assert!(
            m.abs() <= slack,
            "{what}: LP vertex {i} is {m} m from the exact boundary"
        );
    }
    for i in 0..exact.polygon.len() {
        let v = exact.polygon.vertex_in_world(i).unwrap();
        let m = lp.margin_of(&v).signed_distance;
        assert!(
            m.abs() <= slack,
            "{what}: exact vertex {i} is {m} m from the LP boundary"
        );
    }
    for p in probes {
        let a = exact.margin_of(p).signed_distance;
        let b = lp.margin_of(p).signed_distance;
        assert!(
            (a - b).abs() <= slack,
            "{what}: margins {a} (exact) and {b} (LP) at {p:?}"
        );
    }
    // The LP polygon is inside the exact one, within `slack` of each edge.
    let da = exact.polygon.area() - lp.polygon.area();
    assert!(
        da >= -slack * exact.polygon.perimeter() - 1e-12
            && da <= slack * exact.polygon.perimeter() + 1e-12,
        "{what}: areas {} and {} (LP tolerance {}, {} and {} vertices)",
        exact.polygon.area(),
        lp.polygon.area(),
        lp.tolerance,
        exact.polygon.len(),
        lp.polygon.len()
    );
    assert!(
        lp.tolerance <= 1e-6,
        "{what}: the LP reference reached only {} m",
        lp.tolerance
    );
}

fn probes_around(area: &ZmpArea, rng: &mut Rng) -> Vec<Point3> {
    let f = area.polygon.frame();
    let c = area
        .polygon
        .vertices()
        .iter()
        .fold(Vec3::zeros(), |s, v| s + f.to_world(v).coords)
        / area.polygon.len() as f64;
    (0..40)
        .map(|_| {
            Point3::from(c)
                + f.x_axis.into_inner() * rng.uniform(-0.4, 0.4)
                + f.y_axis.into_inner() * rng.uniform(-0.4, 0.4)
        })
        .collect()
}

/// SplitMix64, for reproducible random stances.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

fn sole(x: f64, y: f64, z: f64, roll: f64, pitch: f64, yaw: f64, mu: f64) -> ContactSurface {
    let pose = Pose::from_parts(
        Vec3::new(x, y, z).into(),
        Rotation::from_euler_angles(roll, pitch, yaw),
    );
    ContactSurface::rectangle(pose, 0.11, 0.05, mu).unwrap()
}

#[test]
fn flat_two_soles_high_friction_is_the_hull_exactly() {
    let cs = [
        sole(0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 5.0),
        sole(0.05, -0.1, 0.0, 0.0, 0.0, 0.3, 5.0),
    ];
    let plane = Plane::horizontal(0.0);
    let com = Point3::new(0.02, 0.0, 0.85);
    let hull = copzmp::support::support_polygon_of_contacts(&cs, &plane).unwrap();
    let mut solver = PendularAreaSolver::new();
    let area = solver
        .area(&cs, &plane, &com, FrictionPyramid::Inner)
        .unwrap();
    assert_eq!(area.polygon.len(), hull.len());
    assert!((area.polygon.area() - hull.area()).abs() < 1e-12);
    for i in 0..hull.len() {
        let m = area
            .margin_of(&hull.vertex_in_world(i).unwrap())
            .signed_distance;
        assert!(m.abs() < 1e-12, "hull vertex {i}: {m}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Random two-sole stances (each sole rolled, pitched and yawed, at its own height), random
    /// friction and CoM, on the default (virtual) plane and on a random tilted plane.
    #[test]
    fn random_stances_equal_the_lp_reference(
        seed in 0u64..1_000_000,
        mu in 0.15f64..1.5,
        tilted in any::<bool>(),
        outer in any::<bool>(),
    ) {
        let mut rng = Rng(seed);
        let mut r = |a: f64| rng.uniform(-a, a);
        let cs = [
            sole(r(0.1), 0.1 + r(0.05), r(0.05), r(0.3), r(0.3), r(0.5), mu),
            sole(r(0.1), -0.1 + r(0.05), r(0.05), r(0.3), r(0.3), r(0.5), mu),
        ];
        let com = Point3::new(r(0.05), r(0.05), 0.8 + r(0.1));
        let plane = if tilted {
            Plane::new(Point3::new(0.0, 0.0, r(0.05)), Vec3::new(r(0.3), r(0.3), 1.0)).unwrap()
        } else {
            default_plane(&cs).unwrap()
        };
        let pyramid = if outer { FrictionPyramid::Outer } else { FrictionPyramid::Inner };
        let mut solver = PendularAreaSolver::new();
        let exact = solver.area(&cs, &plane, &com, pyramid);
        let lp = reference(&cs, &plane, &com, pyramid);
        match (exact, lp) {
            (Ok(e), Ok(l)) => {
                let probes = probes_around(&e, &mut Rng(seed ^ 7));
                assert_same(&e, &l, &probes, &format!("seed {seed}"));
            }
            (Err(a), Err(b)) => prop_assert_eq!(a.code(), b.code()),
            (a, b) => panic!("seed {seed}: exact {a:?}, LP {b:?}"),
        }
    }
}

/// Consecutive samples reuse the basis: a walk of the CoM over a stance gives the LP's margins
/// at every step (warm starts never change the answer).
#[test]
fn warm_started_sequence_equals_cold_solves() {
    let cs = [
        sole(0.0, 0.1, 0.0, 0.1, 0.0, 0.0, 0.5),
        sole(0.1, -0.1, 0.03, 0.0, -0.15, 0.2, 0.5),
    ];
    let plane = default_plane(&cs).unwrap();
    let mut warm = PendularAreaSolver::new();
    for k in 0..60 {
        let t = k as f64 / 60.0;
        let com = Point3::new(
            0.15 * (6.0 * t).sin(),
            0.1 * (4.0 * t).cos(),
            0.8 + 0.05 * t,
        );
        let zmp = plane.project(&Point3::new(0.05 * (9.0 * t).cos(), 0.12 * t - 0.06, 0.0));
        let a = warm.margin(&cs, &plane, &com, &zmp, FrictionPyramid::Inner);
        let b = PendularAreaSolver::new().margin(&cs, &plane, &com, &zmp, FrictionPyramid::Inner);
        let lp = zmp_support_margin(
            &cs,
            &plane,
            &com,
            &zmp,
            &ZmpAreaSettings {
                tolerance: 1e-6,
                max_lps: 2000,
                ..ZmpAreaSettings::default()
            },
        );
        match (a, b, lp) {
            (Ok(a), Ok(b), Ok(l)) => {
                let (a, b, l) = (
                    a.margin.signed_distance,
                    b.margin.signed_distance,
                    l.margin.signed_distance,
                );
                assert!((a - b).abs() <= 1e-12, "step {k}: warm {a}, cold {b}");
                assert!((a - l).abs() <= EXACT, "step {k}: exact {a}, LP {l}");
            }
            (Err(a), Err(b), Err(l)) => {
                assert_eq!(a.code(), l.code());
                assert_eq!(b.code(), l.code());
            }
            other => panic!("step {k}: {other:?}"),
        }
    }
}

#[test]
fn one_contact_tiny_friction_and_low_com() {
    let mut solver = PendularAreaSolver::new();
    let foot = sole(0.0, 0.0, 0.0, 0.2, -0.1, 0.4, 0.6);
    let plane = foot.plane();
    let mut rng = Rng(3);
    // One contact, ordinary CoM.
    for (mu, com) in [
        (0.6, Point3::new(0.02, 0.01, 0.8)),
        // Tiny friction: the area shrinks to the neighbourhood of the CoM's projection along
        // the normal (a force along the normal only).
        (1e-3, Point3::new(0.02, 0.01, 0.8)),
        // CoM 1 mm above the plane: the ratio friction/height is large, the area is the sole.
        (
            0.6,
            plane.project(&Point3::new(0.03, 0.0, 0.0)) + plane.normal.into_inner() * 1e-3,
        ),
    ] {
        let foot = foot.with_friction(mu).unwrap();
        let e = solver.area(&[foot], &plane, &com, FrictionPyramid::Inner);
        let l = reference(&[foot], &plane, &com, FrictionPyramid::Inner);
        match (e, l) {
            (Ok(e), Ok(l)) => {
                let probes = probes_around(&e, &mut rng);
                assert_same(&e, &l, &probes, &format!("mu {mu}, com {com:?}"));
            }
            (Err(a), Err(b)) => assert_eq!(a.code(), b.code()),
            other => panic!("mu {mu}: {other:?}"),
        }
    }
    // Tiny friction, CoM over the sole: the area is a small quadrilateral around the projection.
    let foot = foot.with_friction(1e-4).unwrap();
    let com = plane.project(&Point3::new(0.01, 0.0, 0.0)) + plane.normal.into_inner() * 0.8;
    let e = solver
        .area(&[foot], &plane, &com, FrictionPyramid::Inner)
        .unwrap();
    assert!(e.polygon.area() < 1e-6, "area {}", e.polygon.area());
    assert!(e.margin_of(&plane.project(&com)).signed_distance >= 0.0);
    // CoM on or below the plane: a typed error, as the LP path.
    let below = plane.project(&com);
    assert_eq!(
        solver
            .area(&[foot], &plane, &below, FrictionPyramid::Inner)
            .unwrap_err()
            .code(),
        "com_not_above_plane"
    );
}

#[test]
fn point_contacts_and_torsional_friction() {
    let mut solver = PendularAreaSolver::new();
    let plane = Plane::horizontal(0.0);
    let tip = ContactSurface::polygon(Pose::translation(0.1, 0.0, 0.0), &[Point2::origin()], 0.5)
        .unwrap();
    // One point contact under the CoM: the area is that point.
    let com = Point3::new(0.1, 0.0, 0.7);
    let a = solver
        .area(&[tip], &plane, &com, FrictionPyramid::Inner)
        .unwrap();
    assert_eq!(a.polygon.len(), 1);
    assert!((a.polygon.vertex_in_world(0).unwrap() - Point3::new(0.1, 0.0, 0.0)).norm() < 1e-12);
    // Three point contacts with torsional friction, and a sole with it: equal to the LP.
    let tips: Vec<ContactSurface> = [(0.1, 0.0), (-0.05, 0.09), (-0.05, -0.09)]
        .iter()
        .map(|(x, y)| {
            ContactSurface::polygon(Pose::translation(*x, *y, 0.0), &[Point2::origin()], 0.4)
                .unwrap()
                .with_torsional_friction(0.01)
                .unwrap()
        })
        .collect();
    let com = Point3::new(0.01, 0.02, 0.6);
    let e = solver
        .area(&tips, &plane, &com, FrictionPyramid::Inner)
        .unwrap();
    let l = reference(&tips, &plane, &com, FrictionPyramid::Inner).unwrap();
    assert_same(&e, &l, &probes_around(&e, &mut Rng(5)), "three tips");
    let soft = sole(0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.3)
        .with_torsional_friction(0.02)
        .unwrap();
    let e = solver
        .area(&[soft], &soft.plane(), &com, FrictionPyramid::Outer)
        .unwrap();
    let l = reference(&[soft], &soft.plane(), &com, FrictionPyramid::Outer).unwrap();
    assert_same(&e, &l, &probes_around(&e, &mut Rng(6)), "soft sole");
}

#[test]
fn infeasible_and_unbounded_stances_are_the_lp_errors() {
    let mut solver = PendularAreaSolver::new();
    let plane = Plane::horizontal(0.0);
    // One point contact far from under the CoM with little friction: no force line through G.
    let tip = ContactSurface::polygon(Pose::translation(0.5, 0.0, 0.0), &[Point2::origin()], 0.1)
        .unwrap();
    let com = Point3::new(0.0, 0.0, 0.8);
    let e = solver
        .area(&[tip], &plane, &com, FrictionPyramid::Inner)
        .unwrap_err();
    let l = reference(&[tip], &plane, &com, FrictionPyramid::Inner).unwrap_err();
    assert_eq!((e.code(), l.code()), ("infeasible", "infeasible"));
    // The solver recovers after an error.
    let foot = sole(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8);
    assert!(solver
        .area(&[foot], &plane, &com, FrictionPyramid::Inner)
        .is_ok());
    // Hands on two facing walls, high friction, and the floor plane: forces parallel to it.
    let wall = |x: f64, ny: f64| {
        let frame = copzmp::support::PlaneFrame::from_plane(
            &Plane::new(Point3::new(x, 0.0, 1.0), Vec3::new(ny, 0.0, 0.0)).unwrap(),
        );
        ContactSurface::rectangle(
            Pose::from_parts(frame.origin.coords.into(), frame.rotation()),
            0.05,
            0.05,
            2.0,
        )
        .unwrap()
    };
    let walls = [wall(-0.5, 1.0), wall(0.5, -1.0)];
    let e = solver.area(
        &walls,
        &plane,
        &Point3::new(0.0, 0.0, 1.0),
        FrictionPyramid::Inner,
    );
    let l = reference(
        &walls,
        &plane,
        &Point3::new(0.0, 0.0, 1.0),
        FrictionPyramid::Inner,
    );
    assert_eq!(e.unwrap_err().code(), l.unwrap_err().code());
    // Bad inputs.
    assert_eq!(
        solver
            .area(&[], &plane, &com, FrictionPyramid::Inner)
            .unwrap_err()
            .code(),
        "no_contact"
    );
    assert_eq!(
        solver
            .area(
                &[foot],
                &plane,
                &Point3::new(f64::NAN, 0.0, 1.0),
                FrictionPyramid::Inner
            )
            .unwrap_err()
            .code(),
        "non_finite"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// Rotating and translating the whole scene (stance, plane, CoM) moves the exact area
    /// rigidly: the margin of a rigidly moved point is unchanged.
    #[test]
    fn rigid_motion_leaves_margins_unchanged(
        seed in 0u64..1_000_000,
        ax in -1.0f64..1.0, ay in -1.0f64..1.0, az in -1.0f64..1.0, angle in -1.0f64..1.0,
    ) {
        let mut rng = Rng(seed);
        let mut r = |a: f64| rng.uniform(-a, a);
        let cs = [
            sole(r(0.1), 0.1, r(0.03), r(0.2), r(0.2), r(0.4), 0.7),
            sole(r(0.1), -0.1, r(0.03), r(0.2), r(0.2), r(0.4), 0.7),
        ];
        let com = Point3::new(r(0.05), r(0.05), 0.85);
        let probe = Point3::new(r(0.2), r(0.2), 0.0);
        let plane = default_plane(&cs).unwrap();
        let axis = nalgebra::Unit::new_normalize(Vec3::new(ax, ay, az + 1e-3));
        let motion = Pose::from_parts(Vec3::new(0.3, -0.2, 0.1).into(), Rotation::from_axis_angle(&axis, angle));
        let moved: Vec<ContactSurface> = cs
            .iter()
            .map(|c| {
                let mut m = *c;
                m.world_from_contact = motion * c.world_from_contact;
                m
            })
            .collect();
        let moved_plane = Plane {
            point: motion * plane.point,
            normal: nalgebra::Unit::new_normalize(motion.rotation * plane.normal.into_inner()),
        };
        let mut solver = PendularAreaSolver::new();
        let a = solver.margin(&cs, &plane, &com, &probe, FrictionPyramid::Inner);
        let b = solver.margin(&moved, &moved_plane, &(motion * com), &(motion * probe), FrictionPyramid::Inner);
        match (a, b) {
            (Ok(a), Ok(b)) => {
                prop_assert!((a.margin.signed_distance - b.margin.signed_distance).abs() < 1e-9);
                prop_assert!((a.area.polygon.area() - b.area.polygon.area()).abs() < 1e-9);
            }
            (Err(a), Err(b)) => prop_assert_eq!(a.code(), b.code()),
            other => panic!("{other:?}"),
        }
    }
}

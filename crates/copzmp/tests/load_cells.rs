//! Load cells and pressure arrays: hand-computed cases and the convex-hull property.

use copzmp::contact::load_cells::{LoadCellSet, LoadCells};
use copzmp::contact::pressure_array::PressureArray;
use copzmp::contact::ContactError;
use copzmp::spatial::{Point3, Pose, Rotation, Vec3};
use proptest::prelude::*;

/// Weighted means of O(0.1) m positions: 1e-12 m is ~1e4 ulps.
const TOL: f64 = 1e-12;

fn rect() -> LoadCells<4> {
    LoadCells::new([
        Point3::new(0.1, 0.05, 0.0),
        Point3::new(-0.1, 0.05, 0.0),
        Point3::new(-0.1, -0.05, 0.0),
        Point3::new(0.1, -0.05, 0.0),
    ])
}

#[test]
fn four_cells_by_hand() {
    // x = (0.1·100 − 0.1·200 − 0.1·300 + 0.1·400) / 1000 = 0.0;
    // y = (0.05·100 + 0.05·200 − 0.05·300 − 0.05·400) / 1000 = −0.02.
    let cop = rect()
        .center_of_pressure(&[100.0, 200.0, 300.0, 400.0], &Pose::identity(), 5.0)
        .unwrap();
    assert!((cop.point - Point3::new(0.0, -0.02, 0.0)).norm() < TOL);
    assert!((cop.normal_force - 1000.0).abs() < TOL);
    assert_eq!(cop.free_moment, 0.0);
}

#[test]
fn gains_offsets_and_pose() {
    let mut cells = rect();
    cells.gains = [2.0; 4];
    cells.offsets = [10.0; 4];
    // raw 60 → 2·(60 − 10) = 100 N each: CoP at the centre of the cells, in the world.
    let world_from_sole = Pose::from_parts(
        nalgebra::Translation3::new(1.0, 2.0, 0.0),
        Rotation::from_axis_angle(&Vec3::z_axis(), 0.3),
    );
    let cop = cells
        .center_of_pressure(&[60.0; 4], &world_from_sole, 5.0)
        .unwrap();
    assert!((cop.point - Point3::new(1.0, 2.0, 0.0)).norm() < TOL);
    assert!((cop.normal_force - 400.0).abs() < 1e-9);
}

#[test]
fn three_axis_cells_friction_and_free_moment_by_hand() {
    let cells = LoadCells::new([Point3::new(0.0, 0.05, 0.0), Point3::new(0.0, -0.05, 0.0)]);
    let f = [Vec3::new(10.0, 2.0, 100.0), Vec3::new(-10.0, 4.0, 300.0)];
    let cop = cells
        .center_of_pressure_3axis(&f, &Pose::identity(), 5.0)
        .unwrap();
    // y = (0.05·100 − 0.05·300)/400 = −0.025; friction (0, 6, 0); free moment about z at C:
    // Σ (p − C) × f · z = (0, 0.075)×(10, 2) + (0, −0.025)×(−10, 4) = −0.75 − 0.25 = −1.0.
    assert!((cop.point - Point3::new(0.0, -0.025, 0.0)).norm() < TOL);
    assert!((cop.friction_force - Vec3::new(0.0, 6.0, 0.0)).norm() < TOL);
    assert!((cop.free_moment + 1.0).abs() < 1e-12);
}

#[test]
fn unloaded_cells_are_undefined() {
    let e = rect()
        .center_of_pressure(&[1.0, 0.0, 0.0, 1.0], &Pose::identity(), 5.0)
        .unwrap_err();
    assert_eq!(e.code(), "no_contact");
}

#[test]
fn pressure_grid_by_hand() {
    // 2 × 2 cells 0.01 m apart, 1 cm² each, 1e5 Pa except (1, 1) at 3e5 Pa.
    let grid = PressureArray::new(2, 2, Point3::new(0.0, 0.0, 0.0), [0.01, 0.01], 1e-4).unwrap();
    let p = [1e5, 1e5, 1e5, 3e5];
    let cop = grid.center_of_pressure(&p, &Pose::identity(), 1.0).unwrap();
    // Loads 10, 10, 10, 30 N: x = (10 + 30)·0.01 / 60, y = (10 + 30)·0.01 / 60.
    assert!((cop.normal_force - 60.0).abs() < 1e-9);
    assert!((cop.point - Point3::new(0.4 / 60.0, 0.4 / 60.0, 0.0)).norm() < TOL);
    // Negative noise counts as zero pressure.
    let q = [1e5, -5e4, 1e5, 3e5];
    let c2 = grid.center_of_pressure(&q, &Pose::identity(), 1.0).unwrap();
    assert!((c2.normal_force - 50.0).abs() < 1e-9);
    // Wrong length and NaN are errors.
    assert!(matches!(
        grid.center_of_pressure(&p[..3], &Pose::identity(), 1.0),
        Err(ContactError::ReadingLength {
            expected: 4,
            got: 3,
            ..
        })
    ));
    let nan = [f64::NAN, 0.0, 0.0, 0.0];
    assert_eq!(
        grid.center_of_pressure(&nan, &Pose::identity(), 1.0)
            .unwrap_err()
            .code(),
        "non_finite"
    );
}

/// Convex hull (Andrew's monotone chain), counter-clockwise.
fn hull(mut p: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    p.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut h: Vec<(f64, f64)> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

fn inside(h: &[(f64, f64)], q: (f64, f64), tol: f64) -> bool {
    (0..h.len()).all(|i| {
        let (a, b) = (h[i], h[(i + 1) % h.len()]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        ((b.0 - a.0) * (q.1 - a.1) - (b.1 - a.1) * (q.0 - a.0)) / len >= -tol
    })
}

proptest! {
    /// With non-negative forces, the CoP of 1-axis cells lies in the convex hull of the cells
    /// (checked in the sole frame, the sole anywhere in the world).
    #[test]
    fn cop_in_convex_hull(
        pos in prop::array::uniform6(prop::array::uniform2(-0.15..0.15f64)),
        f in prop::array::uniform6(0.0..500.0f64),
        t in prop::array::uniform3(-1.0..1.0f64),
        r in prop::array::uniform3(-1.0..1.0f64),
    ) {
        prop_assume!(f.iter().sum::<f64>() > 10.0);
        let cells = LoadCells::new(pos.map(|p| Point3::new(p[0], p[1], 0.0)));
        let world_from_sole = Pose::from_parts(
            nalgebra::Translation3::new(t[0], t[1], t[2]),
            Rotation::from_scaled_axis(Vec3::from(r)),
        );
        let cop = cells.center_of_pressure(&f, &world_from_sole, 5.0).unwrap();
        let c = world_from_sole.inverse() * cop.point;
        prop_assert!(c.z.abs() < 1e-12);
        let h = hull(pos.iter().map(|p| (p[0], p[1])).collect());
        prop_assert!(h.len() < 3 || inside(&h, (c.x, c.y), 1e-9), "{c:?} outside {h:?}");
    }

    /// 3-axis cells: tangential forces at points of the sole move nothing; the CoP is that of
    /// the normal components.
    #[test]
    fn tangential_forces_do_not_move_the_cop(
        pos in prop::array::uniform4(prop::array::uniform2(-0.15..0.15f64)),
        fz in prop::array::uniform4(1.0..500.0f64),
        ft in prop::array::uniform4(prop::array::uniform2(-100.0..100.0f64)),
    ) {
        let cells = LoadCells::new(pos.map(|p| Point3::new(p[0], p[1], 0.0)));
        let f3: [Vec3; 4] = core::array::from_fn(|i| Vec3::new(ft[i][0], ft[i][1], fz[i]));
        let a = cells.center_of_pressure_3axis(&f3, &Pose::identity(), 5.0).unwrap();
        let b = cells.center_of_pressure(&fz, &Pose::identity(), 5.0).unwrap();
        prop_assert!((a.point - b.point).norm() < 1e-12);
    }

    /// The run-time-sized cell set gives the wrench of the fixed-size cells (same equations,
    /// any sole pose), for 1-axis and 3-axis cells, and a wrench whose CoP is the fixed-size
    /// cells' CoP.
    #[test]
    fn cell_set_matches_fixed_size_cells(
        pos in prop::array::uniform5(prop::array::uniform2(-0.15..0.15f64)),
        f in prop::array::uniform5(prop::array::uniform3(-200.0..500.0f64)),
        t in prop::array::uniform3(-1.0..1.0f64),
        r in prop::array::uniform3(-1.0..1.0f64),
    ) {
        let points = pos.map(|p| Point3::new(p[0], p[1], 0.0));
        let fixed = LoadCells::new(points);
        let set = LoadCellSet::new(&points);
        prop_assert_eq!(set.len(), 5);
        let world_from_sole = Pose::from_parts(
            nalgebra::Translation3::new(t[0], t[1], t[2]),
            Rotation::from_scaled_axis(Vec3::from(r)),
        );
        let fz = f.map(|v| v[2]);
        let a = fixed.contact_wrench(&fz, &world_from_sole);
        let b = set.contact_wrench(fz, &world_from_sole).at(a.point);
        prop_assert!((a.force - b.force).norm() < 1e-9 && (a.moment - b.moment).norm() < 1e-9);
        let f3 = f.map(Vec3::from);
        let a = fixed.contact_wrench_3axis(&f3, &world_from_sole);
        let b = set.contact_wrench_3axis(f3, &world_from_sole).at(a.point);
        prop_assert!((a.force - b.force).norm() < 1e-9 && (a.moment - b.moment).norm() < 1e-9);
        if let Ok(cop) = fixed.center_of_pressure(&fz, &world_from_sole, 5.0) {
            let w = set.contact_wrench(fz, &world_from_sole);
            let n = world_from_sole.rotation * Vec3::z();
            // Eq. (7): at the CoP the moment is along the normal (1-axis cells: zero).
            prop_assert!(w.moment_at(&cop.point).cross(&n).norm() < 1e-9 * (1.0 + w.force.norm()));
        }
    }

    /// Pressure array: with non-negative pressures the CoP lies within the grid's cell centres.
    #[test]
    fn pressure_cop_in_grid(p in prop::collection::vec(0.0..3e5f64, 12)) {
        prop_assume!(p.iter().sum::<f64>() > 1e5);
        let grid = PressureArray::new(3, 4, Point3::new(-0.015, -0.01, 0.0), [0.01, 0.01], 1e-4).unwrap();
        let c = grid.center_of_pressure(&p, &Pose::identity(), 1.0).unwrap().point;
        prop_assert!(c.x >= -0.015 - 1e-12 && c.x <= 0.015 + 1e-12);
        prop_assert!(c.y >= -0.01 - 1e-12 && c.y <= 0.01 + 1e-12);
    }
}

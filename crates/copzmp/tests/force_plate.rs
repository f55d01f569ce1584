//! Force plates: hand-computed types 1–4 and 7, the unloaded flag, combined CoP and the
//! pseudo-CoP-ZMP across non-coplanar plates.

use copzmp::balance::{center_of_pressure, pseudo_cop_zmp, PlaneContact};
use copzmp::contact::force_plate::{
    combined_center_of_pressure, CombineError, CombinedCop, CoplanarTolerance, ForcePlate,
    ForcePlateError, PlateKind, DEFAULT_PLATE_THRESHOLD,
};
use copzmp::spatial::{Plane, Point3, Vec3, Wrench};
use nalgebra::SMatrix;
use proptest::prelude::*;

/// Products of O(1e3) N and O(0.5) m: 1e-9 is ~1e4 ulps.
const TOL: f64 = 1e-9;

/// A 464 × 508 mm plate at `(x0, y0, z)` (mm) in the C3D corner order of a z-down plate whose x
/// is the lab x: plate axes (x, −y, −z) of the lab, centre (x0 + 232, y0 + 254, z).
fn corners_mm(x0: f64, y0: f64, z: f64) -> [Point3; 4] {
    [
        Point3::new(x0 + 464.0, y0, z),
        Point3::new(x0, y0, z),
        Point3::new(x0, y0 + 508.0, z),
        Point3::new(x0 + 464.0, y0 + 508.0, z),
    ]
}

fn plate(kind: PlateKind, origin: Vec3) -> ForcePlate {
    ForcePlate::new(kind, corners_mm(0.0, 0.0, 0.0), origin, 1e-3).unwrap()
}

#[test]
fn type2_by_hand() {
    // Plate axes: F = (50, 0, −500) N, M_o = (1000, −5000, 300) N·mm, origin (0, 0, −40) mm.
    // M_c = M_o + F × origin = (1000, −5000 + 2000, 300) = (1000, −3000, 300).
    // CoP = (−My/Fz, Mx/Fz) = (−6, −2) mm; Tz = Mz + Fx·cy − Fy·cx = 300 − 100 = 200 N·mm.
    let p = plate(PlateKind::Type2, Vec3::new(0.0, 0.0, -40.0));
    let s = p
        .sample(&[50.0, 0.0, -500.0, 1000.0, -5000.0, 300.0], 10.0)
        .unwrap();
    assert!((s.wrench.force - Vec3::new(50.0, 0.0, 500.0)).norm() < TOL);
    assert!((s.wrench.moment - Vec3::new(1.0, 3.0, -0.3)).norm() < TOL);
    let cop = s.cop.unwrap();
    // Lab: centre (232, 254, 0) mm + (−6, +2, 0) mm.
    assert!(
        (cop.point - Point3::new(0.226, 0.256, 0.0)).norm() < TOL,
        "{:?}",
        cop.point
    );
    assert!((cop.free_moment + 0.2).abs() < TOL); // about the lab +z = −z_plate
    assert!((cop.normal_force - 500.0).abs() < TOL);
    assert!((cop.friction_force - Vec3::new(50.0, 0.0, 0.0)).norm() < TOL);
}

#[test]
fn type3_kistler_by_hand() {
    // a = 120, b = 200, az0 = −45 mm; Fx12 = 10, Fx34 = 20, Fy14 = −5, Fy23 = 5,
    // Fz1..4 = −100, −200, −300, −400 N.
    // F = (30, 0, −1000); Mx = b(Fz1 + Fz2 − Fz3 − Fz4) = 80000; My = a(−Fz1 + Fz2 + Fz3 − Fz4) = 0;
    // Mz = b(Fx34 − Fx12) + a(Fy14 − Fy23) = 2000 − 1200 = 800;
    // at the surface: + F × (0, 0, az0) = (0·(−45), −30·(−45), 0) → (80000, 1350, 800).
    // CoP = (−1350/−1000, 80000/−1000) = (1.35, −80) mm.
    let p = plate(PlateKind::Type3, Vec3::new(120.0, 200.0, -45.0));
    let ch = [10.0, 20.0, -5.0, 5.0, -100.0, -200.0, -300.0, -400.0];
    let cop = p.sample(&ch, 10.0).unwrap().cop.unwrap();
    assert!(
        (cop.point - Point3::new(0.23335, 0.334, 0.0)).norm() < TOL,
        "{:?}",
        cop.point
    );
    assert!((cop.normal_force - 1000.0).abs() < TOL);
}

#[test]
fn type1_and_type2_agree() {
    // A force at a known CoP with a free moment, described once as type 1 and once as type 2.
    let (f, c, tz) = (
        Vec3::new(-20.0, 35.0, -700.0),
        Vec3::new(40.0, -60.0, 0.0),
        150.0,
    );
    let m_c = Vec3::new(0.0, 0.0, tz) + c.cross(&f); // at the surface centre, plate axes
    let t1 = plate(PlateKind::Type1, Vec3::zeros());
    let t2 = plate(PlateKind::Type2, Vec3::zeros());
    let a = t1.sample(&[f.x, f.y, f.z, c.x, c.y, tz], 10.0).unwrap();
    let b = t2
        .sample(&[f.x, f.y, f.z, m_c.x, m_c.y, m_c.z], 10.0)
        .unwrap();
    assert!((a.wrench.moment - b.wrench.moment).norm() < TOL);
    let (ca, cb) = (a.cop.unwrap(), b.cop.unwrap());
    assert!((ca.point - cb.point).norm() < TOL);
    assert!((ca.point - Point3::new(0.272, 0.314, 0.0)).norm() < TOL);
    assert!((ca.free_moment + 0.15).abs() < TOL);
}

#[test]
fn identity_calibration_types_equal_their_base_types() {
    let origin = Vec3::new(1.0, -2.0, -40.0);
    let ch6 = [12.0, -7.0, -650.0, 3000.0, -12000.0, 500.0];
    let t2 = plate(PlateKind::Type2, origin).sample(&ch6, 10.0).unwrap();
    let t4 = plate(
        PlateKind::Type4 {
            calibration: SMatrix::identity(),
        },
        origin,
    )
    .sample(&ch6, 10.0)
    .unwrap();
    assert_eq!(t2, t4);
    let k = Vec3::new(120.0, 200.0, -45.0);
    let ch8 = [10.0, 20.0, -5.0, 5.0, -100.0, -200.0, -300.0, -400.0];
    let t3 = plate(PlateKind::Type3, k).sample(&ch8, 10.0).unwrap();
    let t7 = plate(
        PlateKind::Type7 {
            calibration: SMatrix::identity(),
        },
        k,
    )
    .sample(&ch8, 10.0)
    .unwrap();
    assert_eq!(t3, t7);
    // A non-identity type 4: doubling the Fz column doubles Fz.
    let mut cal = SMatrix::<f64, 6, 6>::identity();
    cal[(2, 2)] = 2.0;
    let t4b = plate(PlateKind::Type4 { calibration: cal }, origin)
        .sample(&ch6, 10.0)
        .unwrap();
    assert!((t4b.wrench.force.z - 2.0 * t2.wrench.force.z).abs() < TOL);
}

#[test]
fn unloaded_flag_follows_the_threshold() {
    let p = plate(PlateKind::Type2, Vec3::zeros());
    let ch = [0.0, 0.0, -9.0, 0.0, 0.0, 0.0];
    assert!(p.sample(&ch, DEFAULT_PLATE_THRESHOLD).unwrap().unloaded());
    assert!(!p.sample(&ch, 5.0).unwrap().unloaded());
    // Pulling on the plate is never loaded.
    assert!(p
        .sample(&[0.0, 0.0, 50.0, 0.0, 0.0, 0.0], 0.0)
        .unwrap()
        .unloaded());
}

#[test]
fn bad_plates_are_errors() {
    let same = [Point3::origin(); 4];
    assert!(matches!(
        ForcePlate::new(PlateKind::Type2, same, Vec3::zeros(), 1.0),
        Err(ForcePlateError::DegenerateCorners { .. })
    ));
    let p = plate(PlateKind::Type3, Vec3::zeros());
    assert!(matches!(
        p.sample(&[0.0; 6], 10.0),
        Err(ForcePlateError::ChannelCount {
            expected: 8,
            got: 6
        })
    ));
    assert!(ForcePlate::new(
        PlateKind::Type2,
        corners_mm(0.0, 0.0, 0.0),
        Vec3::zeros(),
        f64::NAN
    )
    .is_err());
}

/// A plate of 0.4 × 0.6 m centred at `centre` (m) whose surface normal is `normal`.
fn tilted_plate(centre: Point3, normal: Vec3) -> ForcePlate {
    let n = normal.normalize();
    let z = -n; // plate z into the plate
    let x = Vec3::x().cross(&z).cross(&z).normalize() * -1.0; // lab x projected on the plate
    let x = if x.norm() > 0.5 { x } else { Vec3::x() };
    let y = z.cross(&x);
    let c = |sx: f64, sy: f64| centre + x * (0.2 * sx) + y * (0.3 * sy);
    ForcePlate::new(
        PlateKind::Type2,
        [c(1.0, 1.0), c(-1.0, 1.0), c(-1.0, -1.0), c(1.0, -1.0)],
        Vec3::zeros(),
        1.0,
    )
    .unwrap()
}

/// Channels (plate axes) of a pure force `f_lab` (N) applied at `at` (m, on the surface).
fn channels_for(p: &ForcePlate, f_lab: Vec3, at: Point3) -> [f64; 6] {
    let r = p.lab_from_plate.rotation.inverse();
    let w = Wrench::force_at(f_lab, at).at(p.surface.point);
    let (f, m) = (r * w.force, r * w.moment);
    [f.x, f.y, f.z, m.x, m.y, m.z]
}

#[test]
fn two_plates_on_stairs_give_the_pseudo_cop_zmp() {
    let low = tilted_plate(Point3::new(0.0, 0.0, 0.0), Vec3::z());
    let high = tilted_plate(Point3::new(0.6, 0.0, 0.17), Vec3::z());
    let a = low
        .sample(
            &channels_for(
                &low,
                Vec3::new(5.0, 0.0, 300.0),
                Point3::new(0.05, 0.02, 0.0),
            ),
            10.0,
        )
        .unwrap();
    let b = high
        .sample(
            &channels_for(
                &high,
                Vec3::new(-8.0, 1.0, 250.0),
                Point3::new(0.55, -0.03, 0.17),
            ),
            10.0,
        )
        .unwrap();
    let c = combined_center_of_pressure(&[a, b], &CoplanarTolerance::default(), 10.0).unwrap();
    assert_eq!(c.case_code(), "parallel");
    let expect = pseudo_cop_zmp(
        &PlaneContact {
            wrench: a.wrench,
            plane: a.surface,
        },
        &PlaneContact {
            wrench: b.wrench,
            plane: b.surface,
        },
        10.0,
    )
    .unwrap();
    assert!((c.point() - expect.cop.point).norm() < 1e-12);
}

#[test]
fn inclined_plate_gives_the_intersecting_case() {
    let floor = tilted_plate(Point3::new(0.0, 0.0, 0.0), Vec3::z());
    let slope = tilted_plate(Point3::new(0.7, 0.0, 0.05), Vec3::new(-0.17, 0.0, 1.0)); // ~10°
    let a = floor
        .sample(
            &channels_for(
                &floor,
                Vec3::new(0.0, 0.0, 400.0),
                Point3::new(0.0, 0.1, 0.0),
            ),
            10.0,
        )
        .unwrap();
    let nb = slope.surface.normal.into_inner();
    let b = slope
        .sample(&channels_for(&slope, nb * 300.0, slope.surface.point), 10.0)
        .unwrap();
    let c = combined_center_of_pressure(&[a, b], &CoplanarTolerance::default(), 10.0).unwrap();
    let CombinedCop::TwoPlanes(p) = c else {
        panic!("expected two planes")
    };
    assert_eq!(p.case.code(), "intersecting");
    // The moment of the total wrench at C is along the virtual normal (eq. 27).
    let total = a.wrench.plus(&b.wrench);
    let m = total.moment_at(&p.cop.point);
    assert!(m.cross(&p.cop.plane.normal).norm() < 1e-9, "{m:?}");
}

#[test]
fn three_planes_and_no_load() {
    let plates = [
        tilted_plate(Point3::new(0.0, 0.0, 0.0), Vec3::z()),
        tilted_plate(Point3::new(0.6, 0.0, 0.17), Vec3::z()),
        tilted_plate(Point3::new(1.2, 0.0, 0.34), Vec3::z()),
    ];
    let loaded: Vec<_> = plates
        .iter()
        .map(|p| {
            p.sample(&channels_for(p, Vec3::z() * 200.0, p.surface.point), 10.0)
                .unwrap()
        })
        .collect();
    assert_eq!(
        combined_center_of_pressure(&loaded, &CoplanarTolerance::default(), 10.0),
        Err(CombineError::MoreThanTwoPlanes)
    );
    let empty: Vec<_> = plates
        .iter()
        .map(|p| p.sample(&[0.0; 6], 10.0).unwrap())
        .collect();
    let e = combined_center_of_pressure(&empty, &CoplanarTolerance::default(), 10.0).unwrap_err();
    assert_eq!(e.code(), "no_contact");
}

proptest! {
    /// Coplanar plates: the combined CoP is the CoP of the summed wrench, and without friction it
    /// is the normal-force-weighted mean of the plates' CoPs.
    #[test]
    fn combined_cop_of_floor_plates(
        fz in prop::array::uniform3(20.0..800.0f64),
        at in prop::array::uniform3(prop::array::uniform2(-0.15..0.15f64)),
    ) {
        let plates = [
            tilted_plate(Point3::new(0.0, 0.0, 0.0), Vec3::z()),
            tilted_plate(Point3::new(0.5, 0.0, 0.0), Vec3::z()),
            tilted_plate(Point3::new(0.0, 0.7, 0.0), Vec3::z()),
        ];
        let samples: Vec<_> = (0..3).map(|i| {
            let p = &plates[i];
            let point = p.surface.point + Vec3::new(at[i][0], at[i][1], 0.0);
            p.sample(&channels_for(p, Vec3::z() * fz[i], point), 10.0).unwrap()
        }).collect();
        let c = combined_center_of_pressure(&samples, &CoplanarTolerance::default(), 10.0).unwrap();
        let total = Wrench::sum_at(Point3::origin(), samples.iter().map(|s| &s.wrench));
        let direct = center_of_pressure(&total, &Plane::horizontal(0.0), 10.0).unwrap();
        prop_assert!((c.point() - direct.point).norm() < 1e-9);
        let sum: f64 = fz.iter().sum();
        let mean = samples.iter().zip(fz).fold(Vec3::zeros(), |acc, (s, f)| acc + s.cop.unwrap().point.coords * f) / sum;
        prop_assert!((c.point().coords - mean).norm() < 1e-9);
    }
}

proptest! {
    /// The plate surface as a sole frame (`ForcePlate::surface_outline`, the footprint of a
    /// plates-only trial): its z axis is the surface normal, its origin the surface centre, and
    /// the outline maps back onto the corners, for plates of any tilt.
    #[test]
    fn surface_outline_maps_onto_the_corners(
        centre in prop::array::uniform3(-2.0..2.0f64),
        tilt in prop::array::uniform2(-0.5..0.5f64),
    ) {
        let normal = Vec3::new(tilt[0], tilt[1], 1.0);
        let p = tilted_plate(Point3::from(Vec3::from(centre)), normal);
        let (world_from_surface, outline) = p.surface_outline();
        prop_assert!((world_from_surface * Vec3::z() - p.surface.normal.into_inner()).norm() < 1e-12);
        prop_assert!((world_from_surface * Point3::origin() - p.surface.point).norm() < 1e-12);
        for (c, v) in p.corners.iter().zip(outline) {
            let back = world_from_surface * Point3::new(v[0], v[1], 0.0);
            prop_assert!((back - c).norm() < 1e-12, "{back:?} vs {c:?}");
        }
    }

    /// The free moment of a contact (`analysis::Pipeline::contact`, column `<c>.free_moment`) is
    /// the plate's `Tz` (`PlateSample::cop.free_moment`), does not depend on the reference point
    /// of the wrench, and is the whole moment about the CoP (eq. 7: no tangential part).
    #[test]
    fn free_moment_is_the_moment_about_the_cop_along_the_normal(
        f in prop::array::uniform3(-150.0..150.0f64),
        fz in 30.0..900.0f64,
        at in prop::array::uniform2(-0.15..0.15f64),
        tz in -5.0..5.0f64,
        q in prop::array::uniform3(-3.0..3.0f64),
        tilt in prop::array::uniform2(-0.3..0.3f64),
    ) {
        let p = tilted_plate(Point3::new(0.3, 0.2, 0.01), Vec3::new(tilt[0], tilt[1], 1.0));
        let n = p.surface.normal.into_inner();
        let (world_from_surface, _) = p.surface_outline();
        let point = world_from_surface * Point3::new(at[0], at[1], 0.0);
        let v = Vec3::new(f[0], f[1], f[2]);
        let force = (v - n * v.dot(&n)) + n * fz; // friction in the surface, normal force fz
        let w = Wrench::new(force, n * tz, point); // the moment about its CoP: τ along n
        let r = p.lab_from_plate.rotation.inverse();
        let wc = w.at(p.surface.point);
        let (fp, mp) = (r * wc.force, r * wc.moment);
        let sample = p.sample(&[fp.x, fp.y, fp.z, mp.x, mp.y, mp.z], 10.0).unwrap();
        let plate_tz = sample.cop.unwrap().free_moment;
        prop_assert!((plate_tz - tz).abs() < 1e-9, "plate Tz {plate_tz} vs {tz}");
        let pipeline = copzmp::analysis::Pipeline::new(vec![p.surface], 10.0).unwrap();
        let c = pipeline.contact(0, &Ok(w.at(Point3::from(Vec3::from(q)))));
        let m = c.free_moment.unwrap();
        prop_assert!((m - tz).abs() < 1e-9, "free moment {m} vs {tz}");
        prop_assert!((c.cop.unwrap() - point).norm() < 1e-9);
    }
}

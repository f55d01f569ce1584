//! Segment model: validation of `segments.toml`, segment motion files, and the whole-body
//! quantities (free fall, spinning bodies, a two-body hand computation, rigid assemblies).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use copzmp::algorithms::differentiate::Scheme;
use copzmp::algorithms::zmp_series::{zmp_series_of_segments, ZmpOptions};
use copzmp::balance::{Undefined, STANDARD_GRAVITY};
use copzmp::io::segments::{
    parse_segment_model, read_segment_model, segment_motion_from_table, SegmentError,
};
use copzmp::io::table::Table;
use copzmp::model::segments::{InertiaProblem, Segment, SegmentModel, SegmentMotion, SegmentState};
use copzmp::spatial::{Point3, Rotation, Vec3};
use nalgebra::Matrix3;
use proptest::prelude::*;

/// Counts allocations per thread (tests run in parallel threads), to show the per-sample path
/// allocates nothing. A `const`-initialised `Cell<usize>` has no destructor and no lazy
/// initialisation, so touching it inside the allocator cannot recurse.
struct Counting;
thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}
fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}
#[global_allocator]
static GLOBAL: Counting = Counting;

fn model(text: &str) -> Result<SegmentModel, SegmentError> {
    parse_segment_model("segments.toml", text)
}

fn motion(model: &SegmentModel, csv: &str, scheme: Scheme) -> Result<SegmentMotion, SegmentError> {
    let table = Table::from_reader("motion.csv", csv.as_bytes())?;
    segment_motion_from_table(model, &table, scheme)
}

const ONE: &str =
    "[[segment]]\nname = \"body\"\nmass = 12.5\ninertia = [0.3, 0.3, 0.3, 0.0, 0.0, 0.0]\n";

/// CSV of one segment `body` following `pose(t) -> (com, world_from_body)` on `times`.
fn csv_of(times: &[f64], pose: impl Fn(f64) -> (Point3, Rotation)) -> String {
    let mut s = String::from("time,body.x,body.y,body.z,body.qw,body.qx,body.qy,body.qz\n");
    for &t in times {
        let (c, q) = pose(t);
        s += &format!(
            "{t},{},{},{},{},{},{},{}\n",
            c.x, c.y, c.z, q.w, q.i, q.j, q.k
        );
    }
    s
}

#[test]
fn a_body_in_free_fall_has_zero_gravito_inertial_wrench_and_no_zmp() {
    // Ballistic flight, spinning at a constant rate: R^gi = m (g − a) = 0, and for a body of
    // spherical inertia dH_G = 0 as well. Positions are quadratic in t, so central differences
    // give a = g exactly (up to round-off); ω is differentiated from the quaternions (O(h²)).
    let m = model(ONE).unwrap();
    let times: Vec<f64> = (0..200)
        .map(|i| 0.004 * i as f64 + 0.01 * (i % 3) as f64 * 0.01)
        .collect();
    let w = Vec3::new(0.5, -1.0, 2.0);
    let csv = csv_of(&times, |t| {
        let c =
            Point3::new(0.3 + 1.2 * t, -0.1 * t, 1.5 + 2.0 * t) + STANDARD_GRAVITY * (0.5 * t * t);
        (c, Rotation::from_scaled_axis(w * t))
    });
    let mo = motion(&m, &csv, Scheme::CentralDifference).unwrap();
    for i in 0..mo.len() {
        let c = m.centroidal(mo.sample(i)).unwrap();
        let gi = c.gravito_inertial_wrench(STANDARD_GRAVITY);
        // 12.5 kg · (a error ~1e-10 m/s² from round-off of positions printed to 17 digits / h²).
        assert!(gi.force.norm() < 1e-6, "sample {i}: R^gi = {}", gi.force);
        // M^gi = −I ω̇ (spherical inertia): ω̇ from quaternion differences, error ≤ ~h²|ω|⁴ ≈ 4e-4
        // rad/s² by the truncation bound; the components' errors largely cancel (observed ~1e-8).
        assert!(gi.moment.norm() < 1e-6, "sample {i}: M^gi = {}", gi.moment);
        assert!((mo.sample(i)[0].angular_velocity - w).norm() < 1e-3);
    }
    let series = zmp_series_of_segments(&m, &mo, &ZmpOptions::default()).unwrap();
    assert!(series
        .iter()
        .all(|s| matches!(s.zmp, Err(Undefined::NoNormalForce { .. }))));
}

#[test]
fn a_tilted_symmetric_body_spinning_about_a_fixed_axis_needs_the_gyroscopic_moment() {
    // Axisymmetric body (A, A, C) whose symmetry axis is tilted by θ from world z, turning about
    // world z at Ω: dH_G = ω × (I_w ω), of magnitude (C − A) Ω² sin θ cos θ, perpendicular to z and
    // to the symmetry axis. Aligned with the axis (θ = 0) it vanishes.
    let (a, c) = (0.2, 0.05);
    let toml =
        format!("[[segment]]\nname = \"body\"\nmass = 3\ninertia = [{a}, {a}, {c}, 0, 0, 0]\n");
    let m = model(&toml).unwrap();
    let omega = 4.0;
    let times: Vec<f64> = (0..500).map(|i| 0.002 * i as f64).collect();
    for theta in [0.0f64, 0.4, 1.1] {
        let tilt = Rotation::from_scaled_axis(Vec3::x() * theta);
        let csv = csv_of(&times, |t| {
            (
                Point3::new(0.0, 0.0, 1.0),
                Rotation::from_scaled_axis(Vec3::z() * omega * t) * tilt,
            )
        });
        let mo = motion(&m, &csv, Scheme::CentralDifference).unwrap();
        for i in [0, 1, 250, 499] {
            let s = mo.sample(i)[0];
            let axis = s.world_from_segment * Vec3::z();
            let expected_norm = (c - a) * omega * omega * theta.sin() * theta.cos();
            // dH = ω × I_w ω, ω = Ω z: I_w ω = A Ω z + (C − A) Ω (axis·z) axis.
            let expected = (Vec3::z() * omega).cross(&(axis * ((c - a) * omega * axis.z)));
            assert!((expected.norm() - expected_norm.abs()).abs() < 1e-12);
            let got = m.centroidal(&[s]).unwrap().angular_momentum_rate;
            // ω from quaternion differences at h = 2 ms, |ω|³ h² ≈ 3e-4 relative.
            assert!(
                (got - expected).norm() < 2e-3 * (1.0 + expected.norm()),
                "θ {theta}, sample {i}: {got} vs {expected}"
            );
            if theta > 0.0 {
                assert!(expected.norm() > 0.05);
            }
        }
    }
}

#[test]
fn two_bodies_agree_with_a_hand_computation() {
    // Body 1: 2 kg at (0, 0, 1), a = (1, 0, 0), inertia diag(0.1, 0.2, 0.3), identity, ω = (0, 0, 1),
    //         ω̇ = (1, 0, 0).
    // Body 2: 6 kg at (0.4, 0, 1), a = (0, 0, 2), inertia diag(0.5, 0.5, 0.5), ω = 0, ω̇ = 0.
    // m = 8; G = (0.3, 0, 1); a_G = (2·1 + 0, 0, 6·2)/8 = (0.25, 0, 1.5).
    // Body 1: I ω̇ = (0.1, 0, 0); ω × Iω = (0,0,1) × (0,0,0.3) = 0;
    //         (c₁ − G) × m₁a₁ = (−0.3, 0, 0) × (2, 0, 0) = 0.
    // Body 2: (c₂ − G) × m₂a₂ = (0.1, 0, 0) × (0, 0, 12) = (0, −1.2, 0).
    // dH_G = (0.1, −1.2, 0).
    let text = "[[segment]]\nname = \"one\"\nmass = 2\ninertia = [0.1, 0.2, 0.3, 0, 0, 0]\n\
                [[segment]]\nname = \"two\"\nmass = 6\ninertia = [0.5, 0.5, 0.5, 0, 0, 0]\n";
    let m = model(text).unwrap();
    let header = "time,one.x,one.y,one.z,one.qw,one.qx,one.qy,one.qz,one.ax,one.ay,one.az,one.wx,one.wy,one.wz,one.dwx,one.dwy,one.dwz,\
                  two.x,two.y,two.z,two.qw,two.qx,two.qy,two.qz,two.vx,two.vy,two.vz,two.ax,two.ay,two.az,two.wx,two.wy,two.wz,two.dwx,two.dwy,two.dwz";
    let row = ",0,0,1,1,0,0,0,1,0,0,0,0,1,1,0,0,0.4,0,1,1,0,0,0,0,0,0,0,0,2,0,0,0,0,0,0";
    // One-sample file: nothing needs differentiating except one.v (not used by the wrench):
    // with one sample it cannot be differentiated, so give four samples.
    let csv = format!("{header}\n0{row}\n0.1{row}\n0.2{row}\n0.3{row}\n");
    let mo = motion(&m, &csv, Scheme::CentralDifference).unwrap();
    let c = m.centroidal(mo.sample(2)).unwrap();
    assert_eq!(c.mass, 8.0);
    assert!((c.com - Point3::new(0.3, 0.0, 1.0)).norm() < 1e-15);
    assert!((c.com_acceleration - Vec3::new(0.25, 0.0, 1.5)).norm() < 1e-15);
    assert!(
        (c.angular_momentum_rate - Vec3::new(0.1, -1.2, 0.0)).norm() < 1e-14,
        "{}",
        c.angular_momentum_rate
    );
    // The gravito-inertial wrench about G: R = m g − m a_G, M = −dH_G (eqs. 8–9).
    let gi = c.gravito_inertial_wrench(STANDARD_GRAVITY);
    assert!((gi.force - Vec3::new(-2.0, 0.0, -8.0 * 9.81 - 12.0)).norm() < 1e-12);
    assert!((gi.moment - Vec3::new(-0.1, 1.2, 0.0)).norm() < 1e-14);
    // ZMP on z = 0, eq. (20) by hand: M_O = M_G + R × GO, O = (0.3, 0, 0); D = O + n × M_O / R·n.
    let zmp = zmp_series_of_segments(&m, &mo, &ZmpOptions::default()).unwrap()[2]
        .zmp
        .unwrap();
    let r = gi.force;
    let m_o = gi.moment + r.cross(&(Point3::new(0.3, 0.0, 0.0) - gi.point));
    let d = Point3::new(0.3, 0.0, 0.0) + Vec3::z().cross(&m_o) / r.z;
    assert!((zmp.point - d).norm() < 1e-14);
    assert!((d.x - (0.3 - (1.0 * 2.0 - 1.2) / (8.0 * 9.81 + 12.0))).abs() < 1e-14);
}

#[test]
fn a_given_velocity_is_differentiated_for_the_acceleration_instead_of_the_position() {
    // Positions constant but a velocity column v = t² saying otherwise: a must be 2t (from v),
    // proving the given column is used; without v, a = 0 from the positions.
    let m = model(ONE).unwrap();
    let mut csv = String::from(
        "time,body.x,body.y,body.z,body.qw,body.qx,body.qy,body.qz,body.vx,body.vy,body.vz\n",
    );
    for i in 0..6 {
        let t = 0.1 * i as f64;
        csv += &format!("{t},0,0,1,1,0,0,0,{},0,0\n", t * t);
    }
    let mo = motion(&m, &csv, Scheme::CentralDifference).unwrap();
    for i in 0..6 {
        let s = mo.sample(i)[0];
        assert!((s.com_acceleration.x - 0.2 * i as f64).abs() < 1e-12);
        assert_eq!(s.com_velocity.x, (0.1 * i as f64).powi(2));
    }
}

#[test]
fn segment_file_errors_name_file_line_column_and_key() {
    let err = |text: &str| model(text).unwrap_err();
    // Mass.
    let e = err("[[segment]]\nname = \"a\"\nmass = 0.0\ninertia = [1, 1, 1, 0, 0, 0]\n");
    assert!(
        matches!(
            &e,
            SegmentError::BadSegment {
                line: 3,
                problem: InertiaProblem::BadMass { .. },
                ..
            }
        ),
        "{e}"
    );
    assert!(
        e.to_string().starts_with("segments.toml:3:8: segment `a`"),
        "{e}"
    );
    // Triangle inequality: 0.1 + 0.1 < 0.3.
    let e = err("[[segment]]\nname = \"a\"\nmass = 1\ninertia = [0.1, 0.1, 0.3, 0, 0, 0]\n");
    assert!(matches!(
        e,
        SegmentError::BadSegment {
            line: 4,
            problem: InertiaProblem::TriangleInequality { .. },
            ..
        }
    ));
    // Not positive definite (large product of inertia).
    let e = err("[[segment]]\nname = \"a\"\nmass = 1\ninertia = [0.1, 0.1, 0.1, 0.2, 0, 0]\n");
    assert!(matches!(
        e,
        SegmentError::BadSegment {
            problem: InertiaProblem::NotPositiveDefinite { .. },
            ..
        }
    ));
    // A thin plate (I₁ + I₂ = I₃) is physical and accepted.
    assert!(
        model("[[segment]]\nname = \"p\"\nmass = 1\ninertia = [0.1, 0.2, 0.3, 0, 0, 0]\n").is_ok()
    );
    // Wrong length.
    let e = err("[[segment]]\nname = \"a\"\nmass = 1\ninertia = [0.1, 0.1]\n");
    assert!(
        matches!(
            e,
            SegmentError::InertiaLength {
                line: 4,
                column: 11,
                found: 2,
                ..
            }
        ),
        "{e}"
    );
    // Duplicate names.
    let e = err(&format!("{ONE}{ONE}"));
    assert!(
        matches!(
            e,
            SegmentError::DuplicateName {
                line: 6,
                first_line: 2,
                ..
            }
        ),
        "{e}"
    );
    // Unknown key (a typo), missing key, wrong type, syntax: all with a line.
    for (text, line) in [
        (
            "[[segment]]\nname = \"a\"\nmass = 1\ninertial = [1, 1, 1, 0, 0, 0]\n",
            4,
        ),
        (
            "[[segment]]\nname = \"a\"\n\ninertia = [1, 1, 1, 0, 0, 0]\n",
            1,
        ),
        (
            "[[segment]]\nname = \"a\"\nmass = \"heavy\"\ninertia = [1, 1, 1, 0, 0, 0]\n",
            3,
        ),
        ("[[segment]]\nname = \"a\nmass = 1\n", 2),
    ] {
        let e = err(text);
        assert!(
            matches!(&e, SegmentError::Toml { line: l, .. } if *l == line),
            "{text:?}: {e}"
        );
    }
    assert!(matches!(
        err("# nothing\n"),
        SegmentError::NoSegments { .. }
    ));
    assert!(matches!(
        err("[[segment]]\nname = \"\"\nmass = 1\ninertia = [1, 1, 1, 0, 0, 0]\n"),
        SegmentError::BadName { .. }
    ));
    // And from a file that does not exist: the path is named.
    let e = read_segment_model(std::path::Path::new("/nonexistent/segments.toml")).unwrap_err();
    assert!(e.to_string().contains("/nonexistent/segments.toml"));
}

#[test]
fn segment_motion_errors_name_file_line_column_or_segment() {
    let m = model(ONE).unwrap();
    let good = csv_of(&[0.0, 0.1, 0.2, 0.3], |_| {
        (Point3::new(0.0, 0.0, 1.0), Rotation::identity())
    });
    assert!(motion(&m, &good, Scheme::CentralDifference).is_ok());
    // Missing pose column, by name.
    let e = motion(
        &m,
        &good.replace("body.qy", "other"),
        Scheme::CentralDifference,
    )
    .unwrap_err();
    assert!(
        matches!(&e, SegmentError::MissingColumns { columns, .. } if columns == &["body.qy"]),
        "{e}"
    );
    // A segment the model does not have.
    let extra = good
        .replace("time,", "time,head.x,")
        .replace("\n0", "\n1,0");
    let e = motion(&m, &extra, Scheme::CentralDifference).unwrap_err();
    assert!(
        matches!(&e, SegmentError::UnknownSegment { segment, .. } if segment == "head"),
        "{e}"
    );
    // Half a derivative group.
    let part: String = good
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i == 0 {
                format!("{l},body.wx,body.wy\n")
            } else {
                format!("{l},0,0\n")
            }
        })
        .collect();
    let e = motion(&m, &part, Scheme::CentralDifference).unwrap_err();
    assert!(
        matches!(&e, SegmentError::IncompleteGroup { missing, .. } if missing == "body.wz"),
        "{e}"
    );
    // A NaN cell: line and column.
    let nan = good.replacen(",1,1,0,0,0\n", ",nan,1,0,0,0\n", 2);
    let e = motion(&m, &nan, Scheme::CentralDifference)
        .unwrap_err()
        .to_string();
    assert!(e.contains("motion.csv:2") && e.contains("body.z"), "{e}");
    // A zero quaternion.
    let zero = good.replacen(",1,0,0,0\n", ",0,0,0,0\n", 3);
    let e = motion(&m, &zero, Scheme::CentralDifference).unwrap_err();
    assert!(
        matches!(e, SegmentError::ZeroQuaternion { line: 2, .. }),
        "{e}"
    );
    // Too few samples to differentiate: named, not a panic.
    let short = csv_of(&[0.0, 0.1], |_| (Point3::origin(), Rotation::identity()));
    assert!(matches!(
        motion(&m, &short, Scheme::CentralDifference),
        Err(SegmentError::Differentiate { .. })
    ));
    // Time not increasing.
    let back = good.replace("\n0.2,", "\n0.05,");
    let e = motion(&m, &back, Scheme::CentralDifference)
        .unwrap_err()
        .to_string();
    assert!(e.contains("motion.csv:4"), "{e}");
}

#[test]
fn the_per_sample_sum_allocates_nothing() {
    let text = "[[segment]]\nname = \"a\"\nmass = 2\ninertia = [0.1, 0.2, 0.25, 0.01, 0, 0]\n\
                [[segment]]\nname = \"b\"\nmass = 3\ninertia = [0.3, 0.3, 0.1, 0, 0, 0]\n";
    let m = model(text).unwrap();
    let states = [
        SegmentState {
            angular_velocity: Vec3::new(1.0, 2.0, 3.0),
            angular_acceleration: Vec3::new(0.1, 0.0, -1.0),
            com_acceleration: Vec3::new(0.0, 1.0, 0.0),
            ..SegmentState::at_rest(
                Point3::new(0.0, 0.1, 1.0),
                Rotation::from_scaled_axis(Vec3::new(0.2, 0.1, 0.0)),
            )
        },
        SegmentState::at_rest(Point3::new(0.3, 0.0, 0.8), Rotation::identity()),
    ];
    let options = ZmpOptions::default();
    let before = allocations();
    let mut acc = 0.0;
    for _ in 0..100 {
        let c = m.centroidal(&states).unwrap();
        let s = copzmp::algorithms::zmp_series::ZmpSample::new(0.0, c, &options);
        acc += s.zmp.map_or(0.0, |z| z.point.x);
    }
    let after = allocations();
    assert!(acc.is_finite());
    assert_eq!(after - before, 0, "the per-sample path allocated");
    // The counter works: a Vec allocates.
    let v: Vec<f64> = std::iter::repeat_n(acc, 3).collect();
    assert!(allocations() > after && v.len() == 3);
}

fn skew_free_inertia(seed: [f64; 6]) -> [f64; 6] {
    // A physical inertia from principal moments built from point masses: I = Σ mₖ(|r|²1 − r rᵀ)
    // rotated arbitrarily, which always satisfies positivity and the triangle inequalities.
    let r = Rotation::from_scaled_axis(Vec3::new(seed[3], seed[4], seed[5]));
    let p = [seed[0] + 0.01, seed[1] + 0.01, seed[2] + 0.01];
    // Principal moments of three orthogonal point-mass pairs: (b+c, a+c, a+b).
    let d = Matrix3::from_diagonal(&Vec3::new(p[1] + p[2], p[0] + p[2], p[0] + p[1]));
    let i = r.to_rotation_matrix().matrix() * d * r.to_rotation_matrix().matrix().transpose();
    [
        i[(0, 0)],
        i[(1, 1)],
        i[(2, 2)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 2)],
    ]
}

proptest! {
    /// Segments rigidly attached to one body moving with (a_O, ω, ω̇) give the dH_G of the single
    /// combined body: I_G ω̇ + ω × I_G ω, with I_G from the parallel-axis theorem.
    #[test]
    fn a_rigid_assembly_of_segments_is_one_rigid_body(
        seeds in proptest::collection::vec((0.1f64..5.0, proptest::array::uniform6(0.0f64..1.0), proptest::array::uniform3(-0.5f64..0.5)), 1..6),
        w in proptest::array::uniform3(-3.0f64..3.0),
        dw in proptest::array::uniform3(-10.0f64..10.0),
        a0 in proptest::array::uniform3(-10.0f64..10.0),
        rot in proptest::array::uniform3(-2.0f64..2.0),
    ) {
        let w = Vec3::from(w);
        let dw = Vec3::from(dw);
        let a0 = Vec3::from(a0);
        let body = Rotation::from_scaled_axis(Vec3::from(rot));
        let origin = Point3::new(1.0, -2.0, 0.9);
        let mut segments = Vec::new();
        let mut states = Vec::new();
        for (k, (mass, inertia_seed, offset)) in seeds.iter().enumerate() {
            let inertia = skew_free_inertia(*inertia_seed);
            segments.push(Segment::new(&format!("s{k}"), *mass, inertia).unwrap());
            let r = body * Vec3::from(*offset);
            let local = Rotation::from_scaled_axis(Vec3::new(inertia_seed[0], inertia_seed[1], 0.0));
            states.push(SegmentState {
                com: origin + r,
                world_from_segment: body * local,
                com_velocity: w.cross(&r),
                com_acceleration: a0 + dw.cross(&r) + w.cross(&w.cross(&r)),
                angular_velocity: w,
                angular_acceleration: dw,
            });
        }
        let model = SegmentModel::new(segments).unwrap();
        let c = model.centroidal(&states).unwrap();
        // Combined inertia about G, world axes.
        let mut i_g = Matrix3::zeros();
        for (seg, s) in model.segments().iter().zip(&states) {
            let rm = s.world_from_segment.to_rotation_matrix();
            let d = s.com - c.com;
            i_g += rm.matrix() * seg.inertia() * rm.matrix().transpose()
                + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * seg.mass();
        }
        let expected = i_g * dw + w.cross(&(i_g * w));
        let scale = 1.0 + expected.norm() + i_g.norm() * (dw.norm() + w.norm_squared());
        prop_assert!((c.angular_momentum_rate - expected).norm() < 1e-12 * scale,
            "{} vs {}", c.angular_momentum_rate, expected);
        // The momentum of a rigid body: H_G = I_G ω.
        let h = i_g * w;
        prop_assert!((c.angular_momentum - h).norm() < 1e-12 * (1.0 + i_g.norm() * w.norm()));
        // And a_G is the acceleration of the body point at G.
        let rg = c.com - origin;
        let a_g = a0 + dw.cross(&rg) + w.cross(&w.cross(&rg));
        prop_assert!((c.com_acceleration - a_g).norm() < 1e-12 * (1.0 + a_g.norm()));
    }
}

/// Feeds the bodies of a multibody chain, posed by the model's forward kinematics, to the segment
/// path: both must give the same whole-body quantities and gravito-inertial wrench.
#[test]
fn segments_posed_by_the_model_kinematics_agree_with_the_urdf_path() {
    use copzmp::algorithms::{centroidal::centroidal_dynamics, kinematics::forward_kinematics};
    use copzmp::model::{sample, BaseJoint, BodyId, Data};
    for (seed, base) in [
        (1u64, BaseJoint::Floating),
        (2, BaseJoint::Fixed),
        (3, BaseJoint::Floating),
    ] {
        let model = sample::random_model(seed, 9, base);
        let mut data = Data::new(&model);
        for k in 0..5u64 {
            let state = sample::random_state(&model, seed * 100 + k);
            let kin = forward_kinematics(&model, &mut data, &state).unwrap();
            let reference = centroidal_dynamics(&kin);
            let mut segments = Vec::new();
            let mut states = Vec::new();
            for (b, body) in model.bodies().iter().enumerate() {
                let id = BodyId(b);
                let pose = kin.body_pose(id);
                let inertia = &body.inertia;
                let i = inertia.inertia_at_com;
                segments.push(
                    Segment::new(
                        &body.name,
                        inertia.mass,
                        [
                            i[(0, 0)],
                            i[(1, 1)],
                            i[(2, 2)],
                            i[(0, 1)],
                            i[(0, 2)],
                            i[(1, 2)],
                        ],
                    )
                    .unwrap(),
                );
                let com = pose * inertia.com;
                let twist = kin.body_velocity(id);
                let acc = kin.body_acceleration(id);
                states.push(SegmentState {
                    com,
                    world_from_segment: pose.rotation,
                    com_velocity: twist.linear_at(&com),
                    com_acceleration: acc.linear_at(&com, &twist.angular),
                    angular_velocity: twist.angular,
                    angular_acceleration: acc.angular,
                });
            }
            let seg_model = SegmentModel::new(segments).unwrap();
            let c = seg_model.centroidal(&states).unwrap();
            // Sums of ~10 terms of magnitude ≤ ~100 (SI): agreement to round-off, 1e-11.
            let close = |a: Vec3, b: Vec3| (a - b).norm() < 1e-11 * (1.0 + b.norm());
            assert!((c.mass - reference.mass).abs() < 1e-12);
            assert!(
                close(c.com.coords, reference.com.coords),
                "seed {seed}/{k}: CoM"
            );
            assert!(
                close(c.com_velocity, reference.com_velocity),
                "seed {seed}/{k}: v_G"
            );
            assert!(
                close(c.com_acceleration, reference.com_acceleration),
                "seed {seed}/{k}: a_G"
            );
            assert!(
                close(c.angular_momentum, reference.angular_momentum),
                "seed {seed}/{k}: H_G"
            );
            assert!(
                close(c.angular_momentum_rate, reference.angular_momentum_rate),
                "seed {seed}/{k}: dH_G {} vs {}",
                c.angular_momentum_rate,
                reference.angular_momentum_rate
            );
            let a = c.gravito_inertial_wrench(STANDARD_GRAVITY);
            let b = reference.gravito_inertial_wrench(STANDARD_GRAVITY);
            assert!(close(a.force, b.force) && close(a.moment_at(&b.point), b.moment));
            // The test is not vacuous: the motion is dynamic.
            assert!(reference.angular_momentum_rate.norm() > 1e-3);
        }
    }
}

//! Zero heap allocation on the per-sample paths of the theory engine, proven with a counting
//! global allocator: every CoP, ZMP, coincidence and terrain function, on success and on the
//! error paths, allocates nothing.
#![allow(unsafe_code)] // a counting `GlobalAlloc` for this test binary only

use copzmp::balance::{
    center_of_pressure, center_of_pressure_from_load_cells, center_of_pressure_from_pressure_field,
    center_of_pressure_of_contacts, coincidence, decompose_on_virtual_plane,
    gravito_inertial_wrench, moment_normal_angle, pseudo_cop_zmp, pseudo_cop_zmp_weighted,
    stairs_cop_zmp, tipping_moment, virtual_plane, virtual_zmp_honda, zero_moment_point,
    zero_moment_point_horizontal, LoadCell, PlaneContact, PressureSample, STANDARD_GRAVITY,
};
use copzmp::spatial::{
    axis_meets_plane, central_axis, noncentral_axis, Plane, Point3, Twist, Vec3, Wrench,
};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::hint::black_box;

/// Forwards to the system allocator and counts the allocations made by the current thread.
struct CountingAllocator;

thread_local! {
    // `const` initialisation: reading it never allocates (no lazy init inside `alloc`).
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: `GlobalAlloc` is an `unsafe trait`, so a counting allocator needs `unsafe impl`; this is
// the only unsafe code of the project and it lives in this test binary, not in the library (which
// keeps `#![forbid(unsafe_code)]`). Every method forwards its arguments unchanged to `System`,
// which upholds the trait's contract; the only addition is a thread-local counter increment, which
// neither allocates nor unwinds (`try_with` ignores a thread being torn down).
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same layout contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` was allocated by `System` with `layout` (we forward every allocation).
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same layout contract as the caller's.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: forwarded unchanged; `ptr` and `layout` come from `System`.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// Allocations made by the current thread while running `f`.
fn allocations_in<R>(f: impl FnOnce() -> R) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    black_box(f());
    ALLOCATIONS.with(Cell::get) - before
}

#[test]
fn the_counter_sees_allocations() {
    // The allocator is live: a Vec allocates (otherwise the test below proves nothing).
    assert!(allocations_in(|| vec![1.0f64; 16]) >= 1);
}

#[test]
fn per_sample_functions_do_not_allocate() {
    let floor = Plane::horizontal(0.0);
    let slope = Plane::new(Point3::new(0.3, 0.0, 0.0), Vec3::new(-0.25, 0.0, 1.0)).unwrap();
    let tread = Plane::horizontal(0.17);
    let w = Wrench::new(
        Vec3::new(12.0, -3.0, 640.0),
        Vec3::new(4.0, -9.0, 0.7),
        Point3::new(0.02, 0.1, 0.08),
    );
    let w2 = Wrench::new(
        Vec3::new(-40.0, 1.0, 300.0),
        Vec3::new(1.0, 2.0, 0.3),
        Point3::new(0.45, -0.1, 0.12),
    );
    let flight = Wrench::zero_at(Point3::origin());
    let c1 = PlaneContact {
        wrench: w,
        plane: floor,
    };
    let c2 = PlaneContact {
        wrench: w2,
        plane: slope,
    };
    let c3 = PlaneContact {
        wrench: w2,
        plane: tread,
    };
    let unloaded = PlaneContact {
        wrench: flight,
        plane: slope,
    };
    let cells = [
        PressureSample {
            point: Point3::new(0.0, 0.0, 0.0),
            pressure: 1e4,
            area: 1e-4,
        },
        PressureSample {
            point: Point3::new(0.1, 0.0, 0.0),
            pressure: 3e4,
            area: 1e-4,
        },
    ];
    let load_cells = [
        LoadCell::normal(Point3::new(0.0, 0.0, 0.0), 100.0, &Vec3::z()),
        LoadCell::normal(Point3::new(0.2, 0.0, 0.0), 300.0, &Vec3::z()),
    ];
    let gi = gravito_inertial_wrench(
        65.0,
        Point3::new(0.05, 0.0, 0.9),
        Vec3::new(0.8, 0.0, 0.5),
        Vec3::new(1.0, -2.0, 0.3),
        STANDARD_GRAVITY,
    );
    let twist = Twist::new(Vec3::x(), Vec3::z(), Point3::origin());

    let checks: [(&str, usize); 24] = [
        (
            "center_of_pressure",
            allocations_in(|| center_of_pressure(black_box(&w), &floor, 5.0)),
        ),
        (
            "center_of_pressure (no contact)",
            allocations_in(|| center_of_pressure(black_box(&flight), &floor, 5.0)),
        ),
        (
            "center_of_pressure (NaN)",
            allocations_in(|| {
                center_of_pressure(
                    &Wrench::force_at(Vec3::new(f64::NAN, 0.0, 1.0), Point3::origin()),
                    &floor,
                    5.0,
                )
            }),
        ),
        (
            "center_of_pressure_of_contacts",
            allocations_in(|| center_of_pressure_of_contacts([w, w2].iter(), &floor, 5.0)),
        ),
        (
            "center_of_pressure_from_pressure_field",
            allocations_in(|| {
                center_of_pressure_from_pressure_field(black_box(&cells), &floor, 1.0)
            }),
        ),
        (
            "center_of_pressure_from_load_cells",
            allocations_in(|| {
                center_of_pressure_from_load_cells(black_box(&load_cells), &floor, 5.0)
            }),
        ),
        (
            "gravito_inertial_wrench",
            allocations_in(|| {
                gravito_inertial_wrench(
                    65.0,
                    Point3::new(0.0, 0.0, 0.9),
                    Vec3::zeros(),
                    Vec3::zeros(),
                    STANDARD_GRAVITY,
                )
            }),
        ),
        (
            "zero_moment_point",
            allocations_in(|| zero_moment_point(black_box(&gi), &slope, 5.0)),
        ),
        (
            "zero_moment_point (undefined)",
            allocations_in(|| zero_moment_point(black_box(&flight), &floor, 5.0)),
        ),
        (
            "zero_moment_point_horizontal",
            allocations_in(|| {
                zero_moment_point_horizontal(
                    65.0,
                    Point3::new(0.0, 0.0, 0.9),
                    Vec3::x(),
                    Vec3::zeros(),
                    9.81,
                    0.0,
                    5.0,
                )
            }),
        ),
        (
            "tipping_moment",
            allocations_in(|| tipping_moment(&gi, &Point3::origin(), &floor)),
        ),
        (
            "coincidence",
            allocations_in(|| coincidence(&-gi, &gi, &floor, 5.0)),
        ),
        (
            "pseudo_cop_zmp",
            allocations_in(|| pseudo_cop_zmp(black_box(&c1), black_box(&c2), 5.0)),
        ),
        (
            "pseudo_cop_zmp (stairs)",
            allocations_in(|| pseudo_cop_zmp(black_box(&c1), black_box(&c3), 5.0)),
        ),
        (
            "pseudo_cop_zmp (one foot unloaded)",
            allocations_in(|| pseudo_cop_zmp(&c1, &unloaded, 5.0)),
        ),
        (
            "pseudo_cop_zmp_weighted",
            allocations_in(|| pseudo_cop_zmp_weighted(&c1, &c2, 0.3, 5.0)),
        ),
        (
            "stairs_cop_zmp",
            allocations_in(|| stairs_cop_zmp(&c1, &c3, 5.0)),
        ),
        (
            "virtual_zmp_honda",
            allocations_in(|| virtual_zmp_honda(&c1, &c2, 0.4, 5.0)),
        ),
        (
            "virtual_zmp_honda (undefined)",
            allocations_in(|| virtual_zmp_honda(&c1, &unloaded, 0.4, 5.0)),
        ),
        (
            "virtual_plane",
            allocations_in(|| virtual_plane(&floor, &slope, 0.4, &Point3::origin())),
        ),
        (
            "moment_normal_angle",
            allocations_in(|| moment_normal_angle(&w, &Point3::origin(), &Vec3::z())),
        ),
        (
            "decompose_on_virtual_plane",
            allocations_in(|| {
                let line = floor
                    .intersection_line(&slope, &Point3::origin(), 1e-9)
                    .unwrap();
                decompose_on_virtual_plane(&Point3::new(0.1, 0.2, 0.0), &line, &slope.normal)
            }),
        ),
        (
            "axes",
            allocations_in(|| {
                let a = noncentral_axis(&w, &Vec3::z(), 1e-9).unwrap();
                (central_axis(&w, 1e-9), axis_meets_plane(&a, &floor))
            }),
        ),
        (
            "wrench algebra",
            allocations_in(|| {
                (
                    w.at(Point3::origin()).plus(&w2),
                    w.power(&twist),
                    Wrench::sum_at(Point3::origin(), [w, w2].iter()),
                )
            }),
        ),
    ];
    let allocating: Vec<_> = checks.iter().filter(|(_, n)| *n > 0).collect();
    assert!(
        allocating.is_empty(),
        "allocating per-sample functions: {allocating:?}"
    );
}

#[test]
fn zero_lag_lowpass_does_not_allocate_after_setup() {
    use copzmp::algorithms::lowpass::ZeroLagLowPass;
    let filter = ZeroLagLowPass::new(4, 10.0, 1000.0).unwrap();
    let mut x: Vec<f64> = (0..500).map(|k| (k as f64 * 0.01).sin()).collect();
    let mut y = vec![0.0; x.len()];
    assert_eq!(allocations_in(|| filter.filter_in_place(&mut x)), 0);
    assert_eq!(allocations_in(|| filter.filter(&x, &mut y)), 0);
    // Error paths too.
    assert_eq!(allocations_in(|| filter.filter_in_place(&mut x[..5])), 0);
}

/// The exact pendular ZMP support area and margin (`PendularAreaSolver`, the per-sample path
/// of the trial runner) allocates nothing once its workspace exists: cold and warm starts, two
/// soles on two planes, and an error path.
#[test]
fn exact_zmp_area_margin_does_not_allocate() {
    use copzmp::spatial::{Pose, Rotation};
    use copzmp::support::{ContactSurface, FrictionPyramid, PendularAreaSolver};
    let left = ContactSurface::rectangle(
        Pose::from_parts(
            Vec3::new(0.0, 0.1, 0.0).into(),
            Rotation::from_axis_angle(&Vec3::x_axis(), 0.2),
        ),
        0.11,
        0.05,
        0.6,
    )
    .unwrap();
    let right =
        ContactSurface::rectangle(Pose::translation(0.05, -0.1, 0.02), 0.11, 0.05, 0.6).unwrap();
    let stance = [left, right];
    let plane = Plane::horizontal(0.0);
    let mut solver = PendularAreaSolver::new();
    let zmp = Point3::new(0.01, 0.02, 0.0);
    let n = allocations_in(|| {
        let mut sum = 0.0;
        for k in 0..20 {
            let com = Point3::new(0.002 * k as f64, 0.0, 0.85);
            if let Ok(m) = solver.margin(&stance, &plane, &com, &zmp, FrictionPyramid::Inner) {
                sum += m.margin.signed_distance;
            }
        }
        sum
    });
    assert_eq!(n, 0, "exact area margin allocated {n} times");
    let n = allocations_in(|| {
        solver
            .margin(
                &stance,
                &plane,
                &Point3::new(0.0, 0.0, -1.0),
                &zmp,
                FrictionPyramid::Inner,
            )
            .is_err()
    });
    assert_eq!(n, 0, "exact area error path allocated {n} times");
}

/// The trial runner's per-sample steps with everything on — `Pipeline::sample` (contacts,
/// friction usage and CWC margins, net point, ZMP, agreement, support polygon, capture point)
/// and `Pipeline::zmp_area_step` (the exact, warm-started ZMP support area and the ZMP and DCM
/// margins to it) — allocate nothing once the pipeline and its area workspace exist: one plane,
/// two planes (the virtual plane), a slipping foot, flight, and missing inputs.
#[test]
fn pipeline_steps_with_margins_do_not_allocate() {
    use copzmp::analysis::pipeline::{ContactResult, SampleInput};
    use copzmp::analysis::{Pipeline, Status};
    use copzmp::spatial::Pose;
    let floor = Plane::horizontal(0.0);
    let slope = Plane::new(Point3::new(0.0, -0.1, 0.02), Vec3::new(0.0, 0.2, 1.0)).unwrap();
    let foot = vec![[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]];
    let p = Pipeline::with_footprints(vec![floor, slope], vec![foot.clone(), foot], 5.0)
        .unwrap()
        .with_zmp_area(vec![Some(0.7), Some(0.7)]);
    let soles = [
        Some(Pose::translation(0.0, 0.1, 0.0)),
        Some(Pose::from_parts(
            Vec3::new(0.0, -0.1, 0.02).into(),
            copzmp::spatial::Rotation::rotation_between(&Vec3::z(), &slope.normal).unwrap(),
        )),
    ];
    let gi = Ok(gravito_inertial_wrench(
        40.0,
        Point3::new(0.01, 0.0, 0.8),
        Vec3::new(0.1, 0.0, 0.0),
        Vec3::zeros(),
        STANDARD_GRAVITY,
    ));
    let left = Wrench::force_at(Vec3::new(5.0, 2.0, 200.0), Point3::new(0.01, 0.1, 0.0));
    let right = Wrench::force_at(Vec3::new(4.0, -3.0, 192.0), Point3::new(0.0, -0.1, 0.02));
    let slipping = Wrench::force_at(Vec3::new(150.0, 0.0, 200.0), Point3::new(0.0, 0.1, 0.0));
    let cases: [[Result<Wrench, Status>; 2]; 5] = [
        [Ok(left), Ok(right)],
        [
            Ok(left.plus(&right).at(Point3::new(0.0, 0.1, 0.0))),
            Ok(Wrench::zero_at(Point3::origin())),
        ],
        [Ok(slipping), Ok(right)],
        [
            Ok(Wrench::zero_at(Point3::origin())),
            Ok(Wrench::zero_at(Point3::origin())),
        ],
        [Err(Status::MissingData), Ok(right)],
    ];
    let velocity = Ok(Vec3::new(0.2, 0.05, 0.0));
    let mut area = p.area_workspace();
    let mut contacts = [ContactResult::EMPTY; 2];
    let mut reference = floor;
    let mut run = |k: usize, wrenches: &[Result<Wrench, Status>; 2]| {
        let input = SampleInput {
            index: k,
            time: k as f64 * 1e-3,
            wrenches,
            gravito_inertial: &gi,
            com_velocity: &velocity,
            soles: &soles,
            double_support: None,
        };
        let mut s = p.sample(&input, &mut contacts, &mut reference);
        let m = p.zmp_area_step(&s, &input, &mut area);
        s.zmp_area_margin = m.zmp;
        s.dcm_area_margin = m.dcm;
        black_box((s, contacts))
    };
    // Warm up once (nothing is lazily allocated, but be fair to the solver's first call).
    let first = run(0, &cases[0]);
    assert!(
        first.0.dcm.is_ok() && first.0.dcm_area_margin.is_ok() && first.0.zmp_area_margin.is_ok()
    );
    assert!(first
        .1
        .iter()
        .all(|c| c.friction_usage.is_ok() && c.cwc_margin.is_ok()));
    let n = allocations_in(|| {
        let mut results = 0;
        for k in 0..40 {
            let (s, c) = run(k, &cases[k % cases.len()]);
            results +=
                usize::from(s.dcm_area_margin.is_ok()) + usize::from(c[0].friction_usage.is_ok());
        }
        results
    });
    assert_eq!(n, 0, "the pipeline's margin steps allocated {n} times");
    let slip = run(2, &cases[2]);
    assert!(slip.1[0].friction_usage.unwrap() > 1.0);
}

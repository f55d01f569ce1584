//! The per-sample step of `copzmp analyze` (`analysis::Pipeline::sample`): two feet on one plane
//! (net CoP, ZMP, residuals, support polygon margin) and on two intersecting planes (pseudo-CoP-ZMP,
//! Honda's virtual ZMP, ZMP on the virtual plane). Seeded, fixed inputs.

use copzmp::analysis::phase::DoubleSupport;
use copzmp::analysis::pipeline::{ContactResult, SampleInput};
use copzmp::analysis::{Pipeline, Status};
use copzmp::balance::{gravito_inertial_wrench, STANDARD_GRAVITY};
use copzmp::spatial::{Plane, Point3, Pose, Vec3, Wrench};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn foot() -> Vec<[f64; 2]> {
    vec![[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]]
}

fn bench(c: &mut Criterion) {
    let floor = Plane::horizontal(0.0);
    let plate = Plane::new(Point3::new(0.4, 0.0, 0.0), Vec3::new(-0.2, 0.0, 1.0)).unwrap();
    let left = Wrench::force_at(Vec3::new(3.0, 1.0, 350.0), Point3::new(0.01, 0.1, 0.0))
        .at(Point3::origin());
    let right = Wrench::force_at(Vec3::new(-2.0, 0.5, 250.0), Point3::new(0.5, -0.1, 0.02))
        .at(Point3::origin());
    let gi = Ok(gravito_inertial_wrench(
        61.2,
        Point3::new(0.2, 0.0, 0.9),
        Vec3::new(0.1, 0.0, 0.0),
        Vec3::zeros(),
        STANDARD_GRAVITY,
    ));
    let soles = [
        Some(Pose::translation(0.01, 0.1, 0.0)),
        Some(Pose::translation(0.5, -0.1, 0.02)),
    ];
    let ds = DoubleSupport {
        first: 0,
        last: 100,
        t_start: 0.0,
        t_end: 0.3,
        leading: 1,
    };
    for (name, planes) in [
        ("sample_one_plane", [floor, floor]),
        ("sample_two_planes", [floor, plate]),
    ] {
        let p = Pipeline::with_footprints(planes.to_vec(), vec![foot(), foot()], 5.0).unwrap();
        let mut contacts = [ContactResult::EMPTY; 2];
        let mut reference = floor;
        let wrenches: [Result<Wrench, Status>; 2] = [Ok(left), Ok(right)];
        c.bench_function(name, |b| {
            b.iter(|| {
                black_box(p.sample(
                    &SampleInput {
                        index: 0,
                        time: 0.1,
                        wrenches: black_box(&wrenches),
                        gravito_inertial: &gi,
                        com_velocity: &Ok(Vec3::new(0.1, 0.0, 0.0)),
                        soles: &soles,
                        double_support: Some(&ds),
                    },
                    &mut contacts,
                    &mut reference,
                ))
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);

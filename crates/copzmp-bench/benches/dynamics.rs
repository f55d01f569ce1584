//! Per-sample multibody dynamics on Talos (talos_full_v2.urdf, 44 joints, floating base):
//! `cargo bench -p copzmp-bench --bench dynamics`. Compared with Pinocchio's
//! `computeCentroidalMomentumTimeVariation` by `tools/bench_pinocchio.sh`.
use copzmp::algorithms::{centroidal, kinematics::forward_kinematics, rnea::inverse_dynamics};
use copzmp::balance::STANDARD_GRAVITY;
use copzmp::model::{sample, Data, Model, State};
use copzmp::spatial::{Point3, Wrench};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::hint::black_box;

/// Seeded samples cycled through by every bench (64: enough to defeat branch prediction of one
/// fixed input, few enough to stay in L1/L2 like a streaming trial).
const SAMPLES: u64 = 64;

fn talos() -> Model {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../copzmp/tests/data/robots/talos_full_v2.urdf"
    );
    match Model::from_urdf_file(path) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    }
}

fn states(model: &Model) -> Vec<State> {
    (0..SAMPLES)
        .map(|k| sample::random_state(model, k))
        .collect()
}

fn bench(c: &mut Criterion) {
    let model = talos();
    let states = states(&model);
    let mut data = Data::new(&model);
    let mut k = 0usize;
    let mut next = move || {
        k = (k + 1) % states.len();
        k
    };
    let st = self::states(&model);
    c.bench_function("talos/gravito_inertial_wrench", |b| {
        b.iter(|| {
            let s = &st[next()];
            let kin = forward_kinematics(&model, &mut data, black_box(s)).unwrap();
            black_box(centroidal::whole_body_gravito_inertial_wrench(
                &kin,
                STANDARD_GRAVITY,
            ))
        })
    });
    c.bench_function("talos/centroidal_dynamics", |b| {
        b.iter(|| {
            let s = &st[next()];
            let kin = forward_kinematics(&model, &mut data, black_box(s)).unwrap();
            black_box(centroidal::centroidal_dynamics(&kin))
        })
    });
    c.bench_function("talos/forward_kinematics", |b| {
        b.iter(|| {
            let s = &st[next()];
            let kin = forward_kinematics(&model, &mut data, black_box(s)).unwrap();
            black_box(kin.body_pose(copzmp::model::BodyId(10)))
        })
    });
    c.bench_function("talos/rnea", |b| {
        b.iter(|| {
            let s = &st[next()];
            let mut kin = forward_kinematics(&model, &mut data, black_box(s)).unwrap();
            black_box(inverse_dynamics(&mut kin, STANDARD_GRAVITY).base_wrench)
        })
    });
    // Batch over the cores (rayon): throughput in samples.
    let batch: Vec<State> = (0..4096).map(|k| sample::random_state(&model, k)).collect();
    let mut out = vec![Wrench::zero_at(Point3::origin()); batch.len()];
    let mut g = c.benchmark_group("talos/batch");
    g.throughput(Throughput::Elements(batch.len() as u64));
    g.bench_function("gravito_inertial_wrenches_4096", |b| {
        b.iter(|| {
            centroidal::whole_body_gravito_inertial_wrenches(
                &model,
                black_box(&batch),
                STANDARD_GRAVITY,
                &mut out,
            )
            .unwrap();
            black_box(&out);
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

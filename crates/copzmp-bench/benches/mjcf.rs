//! Per-sample cost of an MJCF model against the URDF path for the same tree: dm_control's CMU
//! humanoid (`humanoid_CMU.xml`, 56 hinges in 31 bodies, free base) read by `io::mjcf`, and the
//! same tree written here as URDF text and read by the URDF loader (the massless joint frames of
//! multi-joint MuJoCo bodies get 1e-9 kg: the URDF loader refuses massless moving links).
//! `COPZMP_DM_CONTROL_SUITE=<dm_control>/suite cargo bench -p copzmp-bench --bench mjcf`
//! (skips, saying so, without it).
use copzmp::algorithms::{centroidal, kinematics::forward_kinematics};
use copzmp::balance::STANDARD_GRAVITY;
use copzmp::model::{sample, Data, JointKind, Model, State, UrdfOptions};
use criterion::{criterion_group, criterion_main, Criterion};
use std::fmt::Write;
use std::hint::black_box;

const SAMPLES: u64 = 64;

/// The tree of `model` as URDF text: one link per body, one joint per moving joint.
fn as_urdf(model: &Model) -> String {
    let mut s = format!("<robot name=\"{}\">\n", model.name());
    for (i, b) in model.bodies().iter().enumerate() {
        let inertia = &b.inertia;
        let mut i3 = inertia.inertia_at_com;
        let m = if inertia.mass > 0.0 {
            inertia.mass
        } else {
            i3.fill_with_identity();
            i3 *= 1e-12;
            1e-9
        };
        let c = inertia.com;
        let _ = writeln!(
            s,
            "<link name=\"l{i}\"><inertial><origin xyz=\"{} {} {}\"/><mass value=\"{m}\"/><inertia ixx=\"{}\" iyy=\"{}\" izz=\"{}\" ixy=\"{}\" ixz=\"{}\" iyz=\"{}\"/></inertial></link>",
            c.x, c.y, c.z, i3[(0, 0)], i3[(1, 1)], i3[(2, 2)], i3[(0, 1)], i3[(0, 2)], i3[(1, 2)]
        );
        let Some(p) = b.parent else { continue };
        let (kind, axis) = match b.joint {
            JointKind::Revolute { axis, .. } => ("continuous", axis),
            JointKind::Prismatic { axis, .. } => ("prismatic", axis),
            _ => panic!("the URDF path has no spherical joint"),
        };
        let t = b.parent_from_joint.translation.vector;
        let (r, pi, y) = b.parent_from_joint.rotation.euler_angles();
        let limit = if kind == "prismatic" {
            "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "<joint name=\"j{i}\" type=\"{kind}\"><parent link=\"l{}\"/><child link=\"l{i}\"/><origin xyz=\"{} {} {}\" rpy=\"{r} {pi} {y}\"/><axis xyz=\"{} {} {}\"/>{limit}</joint>",
            p.0, t.x, t.y, t.z, axis.x, axis.y, axis.z
        );
    }
    s + "</robot>\n"
}

fn bench(c: &mut Criterion) {
    let Some(dir) = std::env::var_os("COPZMP_DM_CONTROL_SUITE") else {
        eprintln!("mjcf bench skipped: set COPZMP_DM_CONTROL_SUITE to dm_control's suite/ folder");
        return;
    };
    let mjcf = match Model::from_mjcf_file(std::path::Path::new(&dir).join("humanoid_CMU.xml")) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    let urdf = match Model::from_urdf_str(&as_urdf(&mjcf), "cmu.urdf", &UrdfOptions::default()) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(
        (mjcf.bodies().len(), mjcf.joint_count()),
        (urdf.bodies().len(), urdf.joint_count())
    );
    let states: Vec<State> = (0..SAMPLES)
        .map(|k| sample::random_state(&mjcf, k))
        .collect();
    let mut group = c.benchmark_group("cmu_humanoid/gravito_inertial_wrench");
    for (name, model) in [("mjcf", &mjcf), ("urdf", &urdf)] {
        let mut data = Data::new(model);
        let mut state = State::new(model);
        let mut k = 0usize;
        group.bench_function(name, |b| {
            b.iter(|| {
                k = (k + 1) % states.len();
                let s = &states[k];
                state.base = s.base;
                state.positions_mut().copy_from_slice(s.positions());
                state.velocities_mut().copy_from_slice(s.velocities());
                state.accelerations_mut().copy_from_slice(s.accelerations());
                let kin = forward_kinematics(model, &mut data, black_box(&state)).unwrap();
                black_box(centroidal::whole_body_gravito_inertial_wrench(
                    &kin,
                    STANDARD_GRAVITY,
                ))
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

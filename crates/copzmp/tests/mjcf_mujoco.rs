//! MJCF models against MuJoCo itself (reference numbers made by
//! `tools/mujoco_mjcf_reference.py` with mujoco 4.0.1, in `tests/data/mjcf/`): the joint layout of
//! `qpos`/`qvel`, total mass, per-body mass, world CoM and world inertia, subtree mass and CoM,
//! the gravito-inertial wrench of every sample (from MuJoCo's contact forces through Newton's
//! law), and the model ZMP = the CoP of MuJoCo's contact forces, on a flat and a tilted floor.
//!
//! Our biped (`examples/biped/scene_flat.xml`) always runs. dm_control's humanoid and CMU
//! humanoid run when `COPZMP_DM_CONTROL_SUITE` names dm_control's `suite/` folder (`.ci/run`
//! sets it); otherwise the test prints that it skipped them and why.

use copzmp::algorithms::{centroidal, differentiate::Scheme, kinematics::forward_kinematics};
use copzmp::balance::zero_moment_point;
use copzmp::io::{mjcf, motion::Motion, motion::MujocoCoordinate};
use copzmp::model::{BodyId, Data, Model};
use copzmp::spatial::{Plane, Point3, Vec3};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// The bound: MuJoCo solves Newton's law with the forces it reports, so the model ZMP and
/// the CoP of those forces agree to rounding (the reference file has 17 significant digits).
const ZMP_TOLERANCE: f64 = 1e-9;
/// Relative tolerance of masses, CoMs and inertias (MuJoCo stores principal inertias computed in
/// double precision; 1e-9 leaves room for its eigen-decomposition).
const MODEL_TOLERANCE: f64 = 1e-9;

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/mjcf")
}

fn v3(v: &Value) -> Vec3 {
    Vec3::new(
        v[0].as_f64().unwrap(),
        v[1].as_f64().unwrap(),
        v[2].as_f64().unwrap(),
    )
}

fn check_model(name: &str, xml: &Path, tolerance: f64) {
    let reference: Value = serde_json::from_str(
        &std::fs::read_to_string(data_dir().join(format!("{name}.json"))).unwrap(),
    )
    .unwrap();
    let loaded = mjcf::load_file(xml).unwrap_or_else(|e| panic!("{name}: {e}"));
    let model = loaded.model;

    // qpos / qvel layout: the joints in MuJoCo's order with MuJoCo's addresses.
    let layout = copzmp::io::motion::mujoco_layout(&model);
    let joints = reference["joints"].as_array().unwrap();
    assert_eq!(layout.len(), joints.len(), "{name}: joint count");
    let (mut qa, mut da) = (0, 0);
    for (c, j) in layout.iter().zip(joints) {
        assert_eq!(qa, j["qposadr"].as_u64().unwrap() as usize);
        assert_eq!(da, j["dofadr"].as_u64().unwrap() as usize);
        let (our_name, kind) = match *c {
            MujocoCoordinate::FreeBase => (j["name"].as_str().unwrap().to_owned(), 0),
            MujocoCoordinate::Ball(b) => (model.ball_joints()[b.0].name.clone(), 1),
            MujocoCoordinate::Scalar(s) => (model.joints()[s.0].name.clone(), 2),
        };
        assert_eq!(our_name, j["name"].as_str().unwrap());
        let mj_type = j["type"].as_u64().unwrap(); // mjJNT_FREE 0, BALL 1, SLIDE 2, HINGE 3
        assert_eq!(kind, mj_type.min(2), "{name}: type of joint {our_name}");
        let (sq, sv) = c.sizes();
        qa += sq;
        da += sv;
    }
    assert_eq!(
        (qa, da),
        (
            reference["nq"].as_u64().unwrap() as usize,
            reference["nv"].as_u64().unwrap() as usize
        )
    );

    let total = reference["total_mass"].as_f64().unwrap();
    assert!(
        (model.total_mass() - total).abs() < MODEL_TOLERANCE * total,
        "{name}: mass {} vs {total}",
        model.total_mass()
    );

    for floor in ["flat", "tilted"] {
        let csv = data_dir().join(format!("{name}_{floor}.csv"));
        let motion = Motion::read_csv(&model, &csv, Scheme::CentralDifference).unwrap();
        let r = &reference[floor];
        let gravity = v3(&r["gravity"]);
        let p = r["plane"].as_array().unwrap();
        let plane = Plane::new(
            Point3::new(
                p[0].as_f64().unwrap(),
                p[1].as_f64().unwrap(),
                p[2].as_f64().unwrap(),
            ),
            Vec3::new(
                p[3].as_f64().unwrap(),
                p[4].as_f64().unwrap(),
                p[5].as_f64().unwrap(),
            ),
        )
        .unwrap();
        let samples = r["samples"].as_array().unwrap();
        assert_eq!(motion.len(), samples.len());
        let mut data = Data::new(&model);
        let mut state = motion.new_state(&model);
        let mut worst_zmp = 0.0f64;
        for (i, s) in samples.iter().enumerate() {
            assert!(motion.fill_state(i, &mut state));
            let kin = forward_kinematics(&model, &mut data, &state).unwrap();
            let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, gravity);
            let (f_ref, m_ref) = (v3(&s["gi_force"]), v3(&s["gi_moment_origin"]));
            let scale = f_ref.norm().max(1.0);
            assert!(
                (gi.force - f_ref).norm() < tolerance * scale,
                "{name} {floor} #{i}: force {} vs {f_ref}",
                gi.force
            );
            let m0 = gi.moment_at(&Point3::origin());
            assert!(
                (m0 - m_ref).norm() < tolerance * scale,
                "{name} {floor} #{i}: moment {m0} vs {m_ref}"
            );
            let zmp = zero_moment_point(&gi, &plane, 1.0).unwrap();
            let cop = v3(&s["cop"]);
            let d = (zmp.point.coords - cop).norm();
            worst_zmp = worst_zmp.max(d);
            assert!(
                d < ZMP_TOLERANCE,
                "{name} {floor} #{i}: ZMP {} vs MuJoCo CoP {cop}: {d:e} m",
                zmp.point
            );

            if floor == "flat" && i == 0 {
                check_bodies(name, &model, &kin, &reference, tolerance);
            }
        }
        println!(
            "{name} {floor}: {} samples, ZMP - MuJoCo CoP at most {worst_zmp:.2e} m",
            samples.len()
        );
    }
}

fn check_bodies(
    name: &str,
    model: &Model,
    kin: &copzmp::algorithms::kinematics::Kinematics,
    reference: &Value,
    tolerance: f64,
) {
    let close = |a: Vec3, b: Vec3, scale: f64, what: &str, frame: &str| {
        assert!(
            (a - b).norm() <= tolerance * scale.max(1.0),
            "{name}: {what} of {frame}: {a} vs {b}"
        );
    };
    for g in reference["groups"].as_array().unwrap() {
        let frame = g["frame"].as_str().unwrap();
        let fid = model.frame_id(frame).unwrap();
        let pose = kin.frame_pose(fid);
        close(
            pose.translation.vector,
            v3(&g["xpos"]),
            1.0,
            "position",
            frame,
        );
        let q = g["xquat"].as_array().unwrap();
        let mq = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
            q[0].as_f64().unwrap(),
            q[1].as_f64().unwrap(),
            q[2].as_f64().unwrap(),
            q[3].as_f64().unwrap(),
        ));
        assert!(
            pose.rotation.angle_to(&mq) < 1e-9,
            "{name}: orientation of {frame}"
        );
        let body = model.frames()[fid.0].body;
        let b = &model.bodies()[body.0];
        let mass = g["mass"].as_f64().unwrap();
        assert!(
            (b.inertia.mass - mass).abs() <= tolerance * mass.max(1.0),
            "{name}: mass of {frame}: {} vs {mass}",
            b.inertia.mass
        );
        if mass > 0.0 {
            let bp = kin.body_pose(body);
            close(
                (bp * b.inertia.com).coords,
                v3(&g["com"]),
                1.0,
                "CoM",
                frame,
            );
            let r = bp.rotation.to_rotation_matrix().into_inner();
            let iw = r * b.inertia.inertia_at_com * r.transpose();
            let reference: Vec<f64> = g["inertia"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            let iref = nalgebra::Matrix3::from_row_slice(&reference);
            let scale = iref.norm().max(1e-6);
            assert!(
                (iw - iref).norm() <= tolerance * 10.0 * scale,
                "{name}: world inertia of {frame}: {iw} vs {iref}"
            );
        }
    }
    for s in reference["subtrees"].as_array().unwrap() {
        let frame = s["frame"].as_str().unwrap();
        let top = model.frames()[model.frame_id(frame).unwrap().0].body;
        let in_subtree = |mut b: BodyId| loop {
            if b == top {
                return true;
            }
            match model.bodies()[b.0].parent {
                Some(p) => b = p,
                None => return false,
            }
        };
        let (mut m, mut mc) = (0.0, Vec3::zeros());
        for (i, b) in model.bodies().iter().enumerate() {
            if in_subtree(BodyId(i)) {
                m += b.inertia.mass;
                mc += (kin.body_pose(BodyId(i)) * b.inertia.com).coords * b.inertia.mass;
            }
        }
        let mass = s["mass"].as_f64().unwrap();
        assert!(
            (m - mass).abs() <= tolerance * mass.max(1.0),
            "{name}: subtree mass of {frame}"
        );
        if m > 0.0 {
            close(mc / m, v3(&s["com"]), 1.0, "subtree CoM", frame);
        }
    }
}

/// Our own model with every construct the reader supports (ball, slide and multi-joint bodies,
/// `ref`, `frame`, `childclass`, `include`, `eulerseq`, `xyaxes`, `zaxis`, `axisangle`, `fromto`,
/// an OBJ mesh, geom groups). The mesh's vertices are exact in single precision, as MuJoCo
/// stores them in `float` (others would differ by ~1e-8 relative in mass).
#[test]
fn feature_model_matches_mujoco() {
    check_model(
        "features",
        &data_dir().join("features/features.xml"),
        MODEL_TOLERANCE,
    );
}

#[test]
fn biped_matches_mujoco() {
    let xml = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/biped/scene_flat.xml");
    check_model("biped", &xml, MODEL_TOLERANCE);
}

fn dm_control(name: &str) {
    let Some(dir) = std::env::var_os("COPZMP_DM_CONTROL_SUITE") else {
        println!("skipped {name}: set COPZMP_DM_CONTROL_SUITE to dm_control's suite/ folder (pip install dm-control)");
        return;
    };
    let xml = Path::new(&dir).join(format!("{name}.xml"));
    if !xml.exists() {
        println!("skipped {name}: {} does not exist", xml.display());
        return;
    }
    check_model(name, &xml, MODEL_TOLERANCE);
}

#[test]
fn dm_control_humanoid_matches_mujoco() {
    dm_control("humanoid");
}

#[test]
fn dm_control_cmu_humanoid_matches_mujoco() {
    dm_control("humanoid_CMU");
}

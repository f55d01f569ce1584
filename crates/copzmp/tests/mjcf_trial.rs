//! A trial with `[model] mjcf` and a motion in MuJoCo's vectors: the analysis pipeline's model ZMP
//! and the CoP of MuJoCo's contact forces (given as a `world_wrench` contact) coincide, on the
//! tilted floor of the feature model (tests/data/mjcf, tools/mujoco_mjcf_reference.py).

use copzmp::analysis::{Pipeline, Recording};
use copzmp::io::trial::{BodySpec, Trial};
use std::path::Path;

#[test]
fn mjcf_trial_model_zmp_is_mujocos_cop() {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/mjcf");
    let reference: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("features.json")).unwrap())
            .unwrap();
    let tilted = &reference["tilted"];
    let dir = std::env::temp_dir().join(format!("copzmp-mjcf-trial-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The contact wrench of the floor on the robot = minus the gravito-inertial wrench.
    let mut csv = String::from("time,feet.fx,feet.fy,feet.fz,feet.mx,feet.my,feet.mz\n");
    for s in tilted["samples"].as_array().unwrap() {
        let f: Vec<f64> = s["gi_force"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| -x.as_f64().unwrap())
            .collect();
        let m: Vec<f64> = s["gi_moment_origin"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| -x.as_f64().unwrap())
            .collect();
        csv += &format!(
            "{:?},{:?},{:?},{:?},{:?},{:?},{:?}\n",
            s["time"].as_f64().unwrap(),
            f[0],
            f[1],
            f[2],
            m[0],
            m[1],
            m[2]
        );
    }
    std::fs::write(dir.join("contacts.csv"), csv).unwrap();
    let p: Vec<f64> = tilted["plane"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let text = format!(
        "[model]\nmjcf = {:?}\n\n[motion]\nfile = {:?}\n\n[[surface]]\nname = \"floor\"\npoint = [{}, {}, {}]\nnormal = [{}, {}, {}]\n\n[[contact]]\nname = \"feet\"\nlink = \"l_sole\"\nsurface = \"floor\"\n\n[contact.sensor]\nkind = \"world_wrench\"\nfile = \"contacts.csv\"\n",
        data.join("features/features.xml").display().to_string(),
        data.join("features_tilted.csv").display().to_string(),
        p[0], p[1], p[2], p[3], p[4], p[5]
    );
    let trial = Trial::from_str(&dir.join("t.toml"), &text).unwrap();
    assert!(matches!(trial.body, Some(BodySpec::Mjcf { .. })));
    let rec = Recording::load(&trial).unwrap();
    let pipeline = Pipeline::new(rec.contact_planes.clone(), trial.min_normal_force).unwrap();
    let mut n = 0;
    pipeline
        .run::<()>(&rec, |s, _, _| {
            let zmp = s.zmp.unwrap();
            let cop = s.cop.as_ref().unwrap().point;
            let mj = &tilted["samples"][n]["cop"];
            let mj = copzmp::spatial::Point3::new(
                mj[0].as_f64().unwrap(),
                mj[1].as_f64().unwrap(),
                mj[2].as_f64().unwrap(),
            );
            assert!(
                (zmp - mj).norm() < 1e-9,
                "sample {n}: model ZMP {zmp} vs MuJoCo CoP {mj}"
            );
            assert!(
                (cop - mj).norm() < 1e-9,
                "sample {n}: measured CoP {cop} vs MuJoCo CoP {mj}"
            );
            n += 1;
            Ok(())
        })
        .unwrap();
    assert_eq!(n, 20);
    // `floating_base` is for URDF only; two model kinds at once are refused.
    for bad in [
        "mjcf = \"a.xml\"\nfloating_base = false",
        "mjcf = \"a.xml\"\nurdf = \"a.urdf\"",
    ] {
        let t = text.replacen(
            &format!(
                "mjcf = {:?}",
                data.join("features/features.xml").display().to_string()
            ),
            bad,
            1,
        );
        let e = Trial::from_str(&dir.join("t.toml"), &t)
            .unwrap_err()
            .to_string();
        assert!(e.contains("model"), "{e}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

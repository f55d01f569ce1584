//! The URDFs of the `example-robot-data` wheel (issue 19), read from the installed wheel:
//! - every URDF that Pinocchio loads (`tests/data/pinocchio/field_provenance.json`, written by
//!   `tools/field_urdfs.py`) loads in copzmp too;
//! - the robots copzmp refused before (human, Romeo, ANYmal, Go1, iCub) give Pinocchio's ZMP,
//!   mass, CoM and momentum rate to rounding along the reference trajectory.
//!
//! Needs `pip install example-robot-data` (the URDFs are not copied into the repository); without
//! it each test prints that it skipped and why. `COPZMP_EXAMPLE_ROBOT_DATA` may name the
//! wheel's `robots/` folder directly.

mod multibody;

use copzmp::algorithms::{centroidal, kinematics::forward_kinematics};
use copzmp::balance::{zero_moment_point, STANDARD_GRAVITY};
use copzmp::model::{Data, Model, State};
use copzmp::spatial::Plane;
use multibody::{rel_err, Case, REL_TOL, ZMP_TOL_M};
use std::path::{Path, PathBuf};

/// The wheel's `robots/` folder: `$COPZMP_EXAMPLE_ROBOT_DATA`, else under the site-packages
/// folders that `python3` reports.
fn robots_dir() -> Result<PathBuf, String> {
    if let Some(dir) = std::env::var_os("COPZMP_EXAMPLE_ROBOT_DATA") {
        let dir = PathBuf::from(dir);
        return if dir.is_dir() {
            Ok(dir)
        } else {
            Err(format!(
                "COPZMP_EXAMPLE_ROBOT_DATA={} is not a folder",
                dir.display()
            ))
        };
    }
    let out = std::process::Command::new("python3")
        .args([
            "-c",
            "import site; print('\\n'.join(site.getsitepackages() + [site.getusersitepackages()]))",
        ])
        .output()
        .map_err(|e| format!("python3 not runnable ({e})"))?;
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|d| Path::new(d).join("cmeel.prefix/share/example-robot-data/robots"))
        .find(|p| p.is_dir())
        .ok_or_else(|| {
            "the example-robot-data wheel is not installed (pip install example-robot-data)".into()
        })
}

fn provenance() -> serde_json::Value {
    let path = multibody::data_dir().join("pinocchio/field_provenance.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).expect("field_provenance.json")
}

fn urdfs_under(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            urdfs_under(&p, out);
        } else if p.extension().is_some_and(|e| e == "urdf") {
            out.push(p);
        }
    }
}

#[test]
fn every_urdf_pinocchio_loads_loads() {
    let dir = match robots_dir() {
        Ok(d) => d,
        Err(why) => {
            println!("SKIPPED: {why}");
            return;
        }
    };
    let prov = provenance();
    let pinocchio = prov["pinocchio_loads"].as_object().unwrap();
    let mut files = Vec::new();
    urdfs_under(&dir, &mut files);
    let (mut loaded, mut warned, mut failures) = (0, 0, Vec::new());
    for path in &files {
        let rel = path
            .strip_prefix(&dir)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        match Model::from_urdf_file(path) {
            Ok(m) => {
                loaded += 1;
                warned += usize::from(!m.warnings().is_empty());
            }
            Err(e) => {
                let pin_ok = pinocchio.get(&rel).and_then(|v| v.as_str()) == Some("ok");
                println!(
                    "copzmp refuses {rel}: {e} (Pinocchio: {})",
                    pinocchio
                        .get(&rel)
                        .map_or("not recorded".into(), |v| v.to_string())
                );
                if pin_ok {
                    failures.push(format!("{rel}: {e}"));
                }
            }
        }
    }
    let pin_loaded = pinocchio
        .values()
        .filter(|v| v.as_str() == Some("ok"))
        .count();
    println!(
        "example-robot-data {}: copzmp loads {loaded} of {} URDFs ({warned} with inertia warnings); Pinocchio {} loads {pin_loaded} of {}",
        prov["example-robot-data"], files.len(), prov["pin"], pinocchio.len()
    );
    assert!(
        files.len() >= 60,
        "only {} URDFs found under {}",
        files.len(),
        dir.display()
    );
    assert!(
        failures.is_empty(),
        "URDFs Pinocchio loads but copzmp refuses:\n{}",
        failures.join("\n")
    );
}

#[test]
fn field_robots_give_pinocchios_zmp() {
    let dir = match robots_dir() {
        Ok(d) => d,
        Err(why) => {
            println!("SKIPPED: {why}");
            return;
        }
    };
    let prov = provenance();
    for case in prov["cases"].as_array().unwrap() {
        let name = case["file"].as_str().unwrap().trim_end_matches(".csv");
        let robot = name.trim_start_matches("field_");
        let rel = prov["sources"][robot]["example-robot-data path"]
            .as_str()
            .unwrap();
        let path = dir.join(rel.trim_start_matches("robots/"));
        let model = Model::from_urdf_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let reference = Case::load(name);
        assert_eq!(
            model.joint_count(),
            case["joints"].as_u64().unwrap() as usize,
            "{robot}: joints"
        );
        let mut data = Data::new(&model);
        let mut state = State::new(&model);
        let (mut worst_zmp, mut worst_rel) = (0.0f64, 0.0f64);
        for row in 0..reference.rows.len() {
            // Pinocchio's default parser moves mimic joints on their own: so do we here.
            reference.fill_state(row, &model, &mut state, true);
            let kin = forward_kinematics(&model, &mut data, &state).unwrap();
            let c = centroidal::centroidal_dynamics(&kin);
            let mass = reference.get(row, "mass");
            assert!(
                (c.mass - mass).abs() <= REL_TOL * mass,
                "{robot}: mass {} vs {mass}",
                c.mass
            );
            worst_rel = worst_rel
                .max(rel_err(&c.com.coords, &reference.xyz(row, "com")))
                .max(rel_err(
                    &c.mass_times_com_acceleration(),
                    &reference.xyz(row, "ma"),
                ))
                .max(rel_err(
                    &c.angular_momentum_rate,
                    &reference.xyz(row, "dhg"),
                ));
            let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, STANDARD_GRAVITY);
            let zmp = zero_moment_point(&gi, &Plane::horizontal(0.0), 5.0).unwrap();
            let d = (zmp.point.x - reference.get(row, "zmp.x"))
                .hypot(zmp.point.y - reference.get(row, "zmp.y"));
            worst_zmp = worst_zmp.max(d);
        }
        println!("{robot}: worst ZMP distance to Pinocchio {worst_zmp:.2e} m, worst relative error {worst_rel:.2e}");
        assert!(
            worst_zmp <= ZMP_TOL_M,
            "{robot}: ZMP differs from Pinocchio's by {worst_zmp:e} m"
        );
        assert!(
            worst_rel <= REL_TOL,
            "{robot}: centroidal quantities differ by {worst_rel:e}"
        );
    }
}

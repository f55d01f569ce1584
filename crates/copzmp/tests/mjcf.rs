//! The MJCF reader on its own: the biped's MJCF and URDF give the same model, a ball joint is
//! three hinges (property test), named ball columns equal MuJoCo's vectors, notes and errors.

use copzmp::algorithms::{centroidal, differentiate::Scheme, kinematics::forward_kinematics};
use copzmp::balance::STANDARD_GRAVITY;
use copzmp::io::{mjcf, motion::Motion, table::Table};
use copzmp::model::{sample, Data, Model, State, UrdfOptions};
use copzmp::spatial::{Pose, Rotation, Vec3};
use proptest::prelude::*;
use std::path::Path;

fn biped_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/biped")
}

/// The same robot written by tools/generate_examples.py as URDF and as MJCF: same joints, mass,
/// frames and gravito-inertial wrench on random states.
#[test]
fn biped_mjcf_and_urdf_are_the_same_model() {
    let urdf = Model::from_urdf_file_with(biped_dir().join("biped.urdf"), &UrdfOptions::default())
        .unwrap();
    let mj = Model::from_mjcf_file(biped_dir().join("biped.xml")).unwrap();
    assert_eq!(
        urdf.joint_names().collect::<Vec<_>>(),
        mj.joint_names().collect::<Vec<_>>()
    );
    assert_eq!(urdf.bodies().len(), mj.bodies().len());
    assert!((urdf.total_mass() - mj.total_mass()).abs() < 1e-12);
    let (mut du, mut dm) = (Data::new(&urdf), Data::new(&mj));
    for seed in 0..20 {
        let su = sample::random_state(&urdf, seed);
        let mut sm = State::new(&mj);
        sm.base = su.base;
        sm.positions_mut().copy_from_slice(su.positions());
        sm.velocities_mut().copy_from_slice(su.velocities());
        sm.accelerations_mut().copy_from_slice(su.accelerations());
        let ku = forward_kinematics(&urdf, &mut du, &su).unwrap();
        let km = forward_kinematics(&mj, &mut dm, &sm).unwrap();
        for name in [
            "l_sole",
            "r_sole",
            "l_ankle_ft",
            "r_ankle_ft",
            "torso",
            "l_shank",
        ] {
            let (Ok(fu), Ok(fm)) = (urdf.frame_id(name), mj.frame_id(name)) else {
                panic!("frame {name} missing in one of the models");
            };
            let (pu, pm) = (ku.frame_pose(fu), km.frame_pose(fm));
            assert!(
                (pu.translation.vector - pm.translation.vector).norm() < 1e-12,
                "{name}"
            );
            assert!(pu.rotation.angle_to(&pm.rotation) < 1e-12, "{name}");
        }
        let (gu, gm) = (
            centroidal::whole_body_gravito_inertial_wrench(&ku, STANDARD_GRAVITY),
            centroidal::whole_body_gravito_inertial_wrench(&km, STANDARD_GRAVITY),
        );
        assert!(
            (gu.force - gm.force).norm() < 1e-9
                && (gu.moment_at(&gm.point) - gm.moment).norm() < 1e-9
        );
    }
}

const BALL_AND_HINGES: &str = r#"<mujoco model="m">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base" pos="0 0 1"><freejoint/><geom size="0.1"/>
      <body name="arm" pos="0.1 0.2 -0.1" quat="0.9 0.1 0.3 -0.2">
        JOINTS
        <geom type="box" size="0.05 0.1 0.2" pos="0.1 0.05 -0.2" euler="0.3 0.2 0.1"/>
        <body name="hand" pos="0 0 -0.4"><joint axis="1 0 0"/><geom type="ellipsoid" size="0.05 0.03 0.02" pos="0.02 0 0"/></body>
      </body>
    </body>
  </worldbody>
</mujoco>"#;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    /// A ball joint at `p` equals hinges z, y, x at `p` (intrinsic ZYX angles): same frames and
    /// gravito-inertial wrench, with the ball's angular velocity and acceleration (body axes)
    /// from the hinges' rates.
    #[test]
    fn a_ball_joint_is_three_hinges(a in -1.5f64..1.5, b in -1.2f64..1.2, c in -1.5f64..1.5,
                                   da in -2.0f64..2.0, db in -2.0f64..2.0, dc in -2.0f64..2.0,
                                   dda in -5.0f64..5.0, ddb in -5.0f64..5.0, ddc in -5.0f64..5.0,
                                   seed in 0u64..1000) {
        let p = r#"pos="0.01 -0.02 0.03""#;
        let ball = Model::from_mjcf_str(&BALL_AND_HINGES.replace("JOINTS", &format!(r#"<joint name="s" type="ball" {p}/>"#)), "ball.xml").unwrap();
        let hinges = Model::from_mjcf_str(&BALL_AND_HINGES.replace("JOINTS", &format!(
            r#"<joint name="z" axis="0 0 1" {p}/><joint name="y" axis="0 1 0" {p}/><joint name="x" axis="1 0 0" {p}/>"#)), "hinges.xml").unwrap();
        let mut sh = sample::random_state(&hinges, seed);
        let (q, v, ac) = sh.joints_mut();
        q[..3].copy_from_slice(&[a, b, c]);
        v[..3].copy_from_slice(&[da, db, dc]);
        ac[..3].copy_from_slice(&[dda, ddb, ddc]);
        // Body-axes angular velocity of R = Rz(a) Ry(b) Rx(c): w = Rxᵀ Ryᵀ ez a' + Rxᵀ ey b' + ex c'.
        let (rx, ry) = (Rotation::from_axis_angle(&Vec3::x_axis(), c), Rotation::from_axis_angle(&Vec3::y_axis(), b));
        let rz = Rotation::from_axis_angle(&Vec3::z_axis(), a);
        let (ez, ey, ex) = (Vec3::z(), Vec3::y(), Vec3::x());
        let u1 = (rx.inverse() * ry.inverse()) * ez;
        let u2 = rx.inverse() * ey;
        let w = u1 * da + u2 * db + ex * dc;
        // dw/dt: d(u1)/dt = −[w_rel of (Ry Rx)]×… computed by differentiating u1(b, c) and u2(c).
        let du1 = {
            let h = 1e-6;
            let f = |bb: f64, cc: f64| (Rotation::from_axis_angle(&Vec3::x_axis(), cc).inverse() * Rotation::from_axis_angle(&Vec3::y_axis(), bb).inverse()) * ez;
            (f(b + h * db, c + h * dc) - f(b - h * db, c - h * dc)) / (2.0 * h)
        };
        let du2 = {
            let h = 1e-6;
            let f = |cc: f64| Rotation::from_axis_angle(&Vec3::x_axis(), cc).inverse() * ey;
            (f(c + h * dc) - f(c - h * dc)) / (2.0 * h)
        };
        let dw = u1 * dda + u2 * ddb + ex * ddc + du1 * da + du2 * db;
        let mut sb = State::new(&ball);
        sb.base = sh.base;
        sb.positions_mut()[0] = sh.positions()[3];
        sb.velocities_mut()[0] = sh.velocities()[3];
        sb.accelerations_mut()[0] = sh.accelerations()[3];
        sb.ball_rotations_mut()[0] = rz * ry * rx;
        sb.ball_velocities_mut()[0] = w;
        sb.ball_accelerations_mut()[0] = dw;
        let (mut dh, mut db_) = (Data::new(&hinges), Data::new(&ball));
        let kh = forward_kinematics(&hinges, &mut dh, &sh).unwrap();
        let kb = forward_kinematics(&ball, &mut db_, &sb).unwrap();
        for f in ["arm", "hand"] {
            let (ph, pb) = (kh.frame_pose(hinges.frame_id(f).unwrap()), kb.frame_pose(ball.frame_id(f).unwrap()));
            prop_assert!((ph.translation.vector - pb.translation.vector).norm() < 1e-12);
            prop_assert!(ph.rotation.angle_to(&pb.rotation) < 1e-12);
        }
        let gh = centroidal::whole_body_gravito_inertial_wrench(&kh, STANDARD_GRAVITY);
        let gb = centroidal::whole_body_gravito_inertial_wrench(&kb, STANDARD_GRAVITY);
        // Finite differences of du1, du2: 1e-6 relative.
        prop_assert!((gh.force - gb.force).norm() < 1e-6 * gh.force.norm().max(1.0), "{} vs {}", gh.force, gb.force);
        prop_assert!((gh.moment_at(&gb.point) - gb.moment).norm() < 1e-6 * gh.moment.norm().max(1.0));
    }
}

/// Named columns of a ball joint (`<joint>.qw…`, `.wx…`, `.dwx…`) and MuJoCo's vectors read the
/// same motion; without velocities both are differentiated the same way.
#[test]
fn named_ball_columns_equal_mujoco_vectors() {
    let model = Model::from_mjcf_str(
        &BALL_AND_HINGES.replace("JOINTS", r#"<joint name="s" type="ball"/>"#),
        "ball.xml",
    )
    .unwrap();
    // qpos: base 7, ball 4, hand hinge 1; qvel: 6 + 3 + 1.
    let mut vec_csv = String::from("time");
    for k in 0..12 {
        vec_csv += &format!(",qpos{k}");
    }
    for k in 0..10 {
        vec_csv += &format!(",qvel{k}");
    }
    vec_csv += "\n";
    let mut named = String::from("time,base.x,base.y,base.z,base.qw,base.qx,base.qy,base.qz,s.qw,s.qx,s.qy,s.qz,joint2,s.wx,s.wy,s.wz\n");
    for i in 0..6 {
        let t = i as f64 * 0.01;
        let q = Rotation::from_euler_angles(0.3 * t, -t, 2.0 * t);
        let qp = [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, q.w, q.i, q.j, q.k, t];
        let w = [0.1, 0.2, 0.3];
        let qv = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, w[0], w[1], w[2], 1.0];
        let row: Vec<String> = std::iter::once(t)
            .chain(qp)
            .chain(qv)
            .map(|x| x.to_string())
            .collect();
        vec_csv += &(row.join(",") + "\n");
        let nrow: Vec<String> = std::iter::once(t)
            .chain(qp)
            .chain(w)
            .map(|x| x.to_string())
            .collect();
        named += &(nrow.join(",") + "\n");
    }
    let a = Motion::from_table(
        &model,
        &Table::from_reader("v.csv", vec_csv.as_bytes()).unwrap(),
        Scheme::CentralDifference,
    )
    .unwrap();
    let b = Motion::from_table(
        &model,
        &Table::from_reader("n.csv", named.as_bytes()).unwrap(),
        Scheme::CentralDifference,
    )
    .unwrap();
    let (mut sa, mut sb) = (a.new_state(&model), b.new_state(&model));
    for i in 0..6 {
        a.fill_state(i, &mut sa);
        b.fill_state(i, &mut sb);
        assert_eq!(sa.ball_rotations(), sb.ball_rotations());
        assert_eq!(sa.ball_velocities(), sb.ball_velocities());
        assert!((sa.ball_accelerations()[0] - sb.ball_accelerations()[0]).norm() < 1e-12);
        assert_eq!(sa.ball_velocities()[0], Vec3::new(0.1, 0.2, 0.3));
        assert!(
            sa.ball_accelerations()[0].norm() < 1e-9,
            "constant w: zero acceleration"
        );
        assert!((sa.positions()[0] - i as f64 * 0.01).abs() < 1e-15);
    }
    // A wrong number of qpos columns names nq.
    let bad = "time,qpos0,qpos1\n0,0,0\n";
    let e = Motion::from_table(
        &model,
        &Table::from_reader("b.csv", bad.as_bytes()).unwrap(),
        Scheme::CentralDifference,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("b.csv") && e.contains("qpos2") && e.contains("12"),
        "{e}"
    );
    let e = Motion::from_table(
        &model,
        &Table::from_reader("b.csv", named.replace("s.qz", "s.qq").as_bytes()).unwrap(),
        Scheme::CentralDifference,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("`s.qq`") && e.contains("`s.qz`"), "{e}");
}

#[test]
fn notes_static_bodies_sites_and_unnamed_things() {
    let xml = r#"<mujoco>
      <worldbody>
        <geom type="plane" size="1 1 1"/>
        <body pos="3 0 0"><geom size="1"/></body>
        <body name="robot" pos="0 0 1"><freejoint/><geom size="0.1"/><site name="robot"/><site name="imu" pos="0 0 0.1"/>
          <body><joint/><geom size="0.05" pos="0 0 -0.1"/></body>
        </body>
      </worldbody>
      <actuator><motor joint="joint1"/></actuator>
      <tendon/>
    </mujoco>"#;
    let m = mjcf::load_str(xml, "n.xml").unwrap();
    assert_eq!(m.model.joint_names().collect::<Vec<_>>(), ["joint1"]); // MuJoCo's id (free joint is 0)
    assert!(
        m.model.frame_id("body3").is_ok(),
        "unnamed body: MuJoCo id 3"
    );
    assert!(m.model.frame_id("site:robot").is_ok() && m.model.frame_id("imu").is_ok());
    let notes = m.notes.join("\n");
    assert!(
        notes.contains("ignored: tendon, actuator") && notes.contains("1 static bodies"),
        "{notes}"
    );
    assert_eq!(m.model.base(), copzmp::model::BaseJoint::Floating);
    let imu = &m.model.frames()[m.model.frame_id("imu").unwrap().0];
    assert_eq!(imu.body_from_frame, Pose::translation(0.0, 0.0, 0.1));
}

#[test]
fn errors_name_the_element_and_line() {
    let cases = [
        ("<mujoco><worldbody><body name=\"a\">\n<joint type=\"planar\"/><geom size=\"1\"/></body></worldbody></mujoco>", "e.xml:2: <joint>: joint `joint0` has unknown type `planar`"),
        ("<mujoco><worldbody>\n<body name=\"a\"><joint/></body></worldbody></mujoco>", "e.xml:2: <body name=\"a\">: body `a` is moved by joint `(unnamed)` but has no mass"),
        ("<mujoco><worldbody><body name=\"a\">\n<joint/><geom type=\"mesh\" mesh=\"m\"/></body></worldbody></mujoco>", "e.xml:2: <geom>: unknown mesh `m`"),
        ("<mujoco><worldbody><body name=\"a\">\n<joint/><geom size=\"1\" pos=\"1 2\"/></body></worldbody></mujoco>", "attribute `pos` needs 3 numbers, found 2"),
        ("<mujoco><worldbody><body><freejoint/><geom size=\"1\"/></body>\n<body><freejoint/><geom size=\"1\"/></body></worldbody></mujoco>", "e.xml:2: <body>: a second body with a free joint"),
        ("<mujoco>\n<include/></mujoco>", "e.xml:2: <include>: needs a `file`"),
        ("<mujoco><worldbody><body>\n<replicate count=\"2\"/><joint/><geom size=\"1\"/></body></worldbody></mujoco>", "e.xml:2: <replicate>: is not supported"),
        ("<robot/>", "not <mujoco>"),
    ];
    for (xml, want) in cases {
        let e = mjcf::load_str(xml, "e.xml").unwrap_err().to_string();
        assert!(e.contains(want), "`{e}` should contain `{want}`");
    }
}

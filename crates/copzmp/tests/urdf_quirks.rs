//! URDFs as they come from the field (issue 19): a generator writes one small legged robot, then
//! variants of it with one quirk each, of the kinds found in `example-robot-data` and Unitree's
//! `unitree_ros`. Each variant must load; quirks dynamics does not read (visual, collision,
//! materials, transmissions, tools' extensions, layout) must give exactly the clean model, and
//! the tolerated physics quirks must give the documented result (one warning per doubtful link,
//! composed mimic chains, massless links carrying nothing) — and the same ZMP as the clean model
//! where the physics is unchanged.

use copzmp::algorithms::{centroidal, kinematics};
use copzmp::balance::{zero_moment_point, STANDARD_GRAVITY};
use copzmp::model::{Data, Model, State, UrdfOptions};
use copzmp::spatial::{Plane, Vec3};

/// ZMP agreement between two loads of the same robot, m: both are the same f64 computation on
/// the same numbers, so any difference is a modelling difference.
const SAME_ZMP_M: f64 = 1e-12;

const GOOD_INERTIA: &str = r#"ixx="0.02" iyy="0.03" izz="0.04" ixy="0.001" ixz="0" iyz="0""#;

/// The parts of the generated robot; each quirk edits one of them.
struct Parts {
    prolog: String,
    links: Vec<String>,
    joints: Vec<String>,
    extras: Vec<String>,
}

fn inertial(mass: f64, inertia: &str) -> String {
    format!(
        r#"<inertial><origin xyz="0.01 0.02 -0.1" rpy="0.1 0 0"/><mass value="{mass}"/><inertia {inertia}/></inertial>"#
    )
}

fn link(name: &str, body: &str) -> String {
    format!("  <link name=\"{name}\">\n    {body}\n  </link>")
}

fn joint(name: &str, kind: &str, parent: &str, child: &str, axis: &str, extra: &str) -> String {
    format!(
        "  <joint name=\"{name}\" type=\"{kind}\">\n    <parent link=\"{parent}\"/><child link=\"{child}\"/>\n    <origin xyz=\"0 0.1 -0.3\" rpy=\"0 0.2 0\"/><axis xyz=\"{axis}\"/>\n    <limit lower=\"-2\" upper=\"2\" effort=\"30\" velocity=\"5\"/>{extra}\n  </joint>"
    )
}

fn clean() -> Parts {
    let mut links = vec![link("base", &inertial(8.0, GOOD_INERTIA))];
    let mut joints = Vec::new();
    for side in ["l", "r"] {
        links.push(link(&format!("{side}_thigh"), &inertial(2.0, GOOD_INERTIA)));
        links.push(link(&format!("{side}_shin"), &inertial(1.5, GOOD_INERTIA)));
        links.push(link(&format!("{side}_foot"), &inertial(0.5, GOOD_INERTIA)));
        links.push(format!("  <link name=\"{side}_sole\"/>"));
        joints.push(joint(
            &format!("{side}_hip"),
            "revolute",
            "base",
            &format!("{side}_thigh"),
            "0 1 0",
            "",
        ));
        joints.push(joint(
            &format!("{side}_knee"),
            "revolute",
            &format!("{side}_thigh"),
            &format!("{side}_shin"),
            "0 1 0",
            "",
        ));
        joints.push(joint(
            &format!("{side}_ankle"),
            "revolute",
            &format!("{side}_shin"),
            &format!("{side}_foot"),
            "1 0 0",
            "",
        ));
        joints.push(joint(
            &format!("{side}_sole_joint"),
            "fixed",
            &format!("{side}_foot"),
            &format!("{side}_sole"),
            "1 0 0",
            "",
        ));
    }
    Parts {
        prolog: "<?xml version=\"1.0\"?>\n".into(),
        links,
        joints,
        extras: Vec::new(),
    }
}

impl Parts {
    fn text(&self) -> String {
        let mut t = self.prolog.clone();
        t.push_str("<robot name=\"quirky\">\n");
        for part in self.links.iter().chain(&self.joints).chain(&self.extras) {
            t.push_str(part);
            t.push('\n');
        }
        t.push_str("</robot>\n");
        t
    }
    fn link_mut(&mut self, name: &str) -> &mut String {
        let tag = format!("<link name=\"{name}\"");
        self.links
            .iter_mut()
            .find(|l| l.contains(&tag))
            .expect("generated link")
    }
    fn joint_mut(&mut self, name: &str) -> &mut String {
        let tag = format!("<joint name=\"{name}\"");
        self.joints
            .iter_mut()
            .find(|j| j.contains(&tag))
            .expect("generated joint")
    }
    /// Adds `xml` inside link `name`, before its closing tag.
    fn add_to_link(&mut self, name: &str, xml: &str) {
        let l = self.link_mut(name);
        *l = l.replace("\n  </link>", &format!("\n    {xml}\n  </link>"));
    }
}

fn load(text: &str, name: &str) -> Model {
    Model::from_urdf_str(text, name, &UrdfOptions::default())
        .unwrap_or_else(|e| panic!("quirk `{name}` does not load: {e}\n{text}"))
}

/// The ZMP on the ground of a fixed, non-trivial motion sample (every joint moving).
fn zmp(m: &Model) -> Vec3 {
    let mut data = Data::new(m);
    let mut s = State::new(m);
    s.base.pose.translation.vector.z = 0.9;
    s.base.linear_velocity = Vec3::new(0.3, -0.1, 0.05);
    s.base.angular_velocity = Vec3::new(0.2, 0.4, -0.3);
    s.base.linear_acceleration = Vec3::new(1.0, 0.5, -0.2);
    for (i, q) in s.positions_mut().iter_mut().enumerate() {
        *q = 0.1 * (i as f64 + 1.0);
    }
    for (i, v) in s.velocities_mut().iter_mut().enumerate() {
        *v = 0.3 - 0.07 * i as f64;
    }
    for (i, a) in s.accelerations_mut().iter_mut().enumerate() {
        *a = 1.0 - 0.2 * i as f64;
    }
    let kin = kinematics::forward_kinematics(m, &mut data, &s).unwrap();
    let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, STANDARD_GRAVITY);
    zero_moment_point(&gi, &Plane::horizontal(0.0), 1.0)
        .unwrap()
        .point
        .coords
}

/// Quirks of presentation: they must not change the model at all.
fn presentation_quirks() -> Vec<(&'static str, Parts)> {
    let mut out = Vec::new();
    let mut q = |name: &'static str, edit: &dyn Fn(&mut Parts)| {
        let mut p = clean();
        edit(&mut p);
        out.push((name, p));
    };
    // H1-2: a <material> without a name.
    q("nameless_material", &|p| {
        p.add_to_link("base", r#"<visual><geometry><box size="0.1 0.1 0.1"/></geometry><material><color rgba="1 0 0 1"/></material></visual>"#)
    });
    // Go2, B2, H2: a <material> given twice at the top level.
    q("material_twice", &|p| {
        let m = r#"  <material name="black"><color rgba="0 0 0 1"/></material>"#;
        p.extras.push(m.into());
        p.extras.push(m.into());
    });
    // iCub, Romeo: a <mesh> without `filename`.
    q("mesh_without_filename", &|p| {
        p.add_to_link("l_thigh", r#"<visual><geometry><mesh scale="1 1 1"/></geometry></visual><collision><geometry><mesh/></geometry></collision>"#)
    });
    q("visual_without_geometry", &|p| {
        p.add_to_link("r_shin", "<visual><origin xyz=\"0 0 0\"/></visual>")
    });
    q("collision_unknown_shape", &|p| {
        p.add_to_link(
            "r_foot",
            r#"<collision><geometry><capsule radius="0.1" length="0.2"/></geometry></collision>"#,
        )
    });
    // A <transmission> with <joint> children that have no type.
    q("transmission", &|p| {
        p.extras.push(r#"  <transmission name="t"><type>transmission_interface/SimpleTransmission</type><joint name="l_hip"><hardwareInterface>EffortJointInterface</hardwareInterface></joint><actuator name="m"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>"#.into())
    });
    q("gazebo_and_ros2_control", &|p| {
        p.extras
            .push(r#"  <gazebo reference="l_foot"><mu1>0.9</mu1><kp>1e6</kp></gazebo>"#.into());
        p.extras.push(r#"  <ros2_control name="s" type="system"><hardware><plugin>x</plugin></hardware></ros2_control>"#.into());
    });
    q("doctype_comments_namespaces", &|p| {
        p.prolog =
            "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<!-- exported -->\n<!DOCTYPE robot>\n"
                .into();
        p.links[0] = p.links[0].replace(
            "<link name=\"base\">",
            "<link name=\"base\" xmlns:xacro=\"http://ros.org/wiki/xacro\"><!-- base -->",
        );
    });
    q("no_limits_and_dynamics", &|p| {
        let j = p.joint_mut("r_knee");
        *j = j.replace(r#"<limit lower="-2" upper="2" effort="30" velocity="5"/>"#, r#"<dynamics damping="0.1" friction="0.2"/><safety_controller k_velocity="1"/><calibration rising="0"/>"#);
    });
    q("spacing_in_numbers", &|p| {
        let j = p.joint_mut("l_knee");
        *j = j.replace(r#"<axis xyz="0 1 0"/>"#, "<axis xyz=\"  0\t1\n 0 \"/>");
    });
    q("two_visuals_and_extra_inertial_children", &|p| {
        p.add_to_link("l_foot", "<visual><geometry><sphere radius=\"0.05\"/></geometry></visual><visual name=\"v2\"><geometry><cylinder radius=\"0.01\" length=\"0.1\"/></geometry></visual>");
    });
    out
}

#[test]
fn presentation_quirks_give_exactly_the_clean_model() {
    let reference = load(&clean().text(), "quirky.urdf");
    assert!(
        reference.warnings().is_empty(),
        "{:?}",
        reference.warnings()
    );
    let quirks = presentation_quirks();
    assert!(quirks.len() >= 10);
    for (name, parts) in quirks {
        let m = load(&parts.text(), "quirky.urdf");
        assert_eq!(m, reference, "quirk `{name}` changed the model");
    }
}

#[test]
fn doubtful_inertias_load_with_one_warning_per_link() {
    let mut p = clean();
    // ANYmal, Go1, HyQ: principal moments that break the triangle inequality by rounding.
    *p.link_mut("l_foot") = link(
        "l_foot",
        &inertial(
            0.5,
            r#"ixx="3e-6" iyy="-2.2e-22" izz="0" ixy="0" ixz="0" iyz="0""#,
        ),
    );
    // TIAGo: a principal moment of −3.5e-8.
    *p.link_mut("r_foot") = link(
        "r_foot",
        &inertial(
            0.5,
            r#"ixx="-3.5e-8" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0""#,
        ),
    );
    let text = p.text();
    let m = load(&text, "quirky.urdf");
    let w = m.warnings();
    assert_eq!(w.len(), 2, "{w:?}");
    assert!(
        w[0].contains("link `l_foot`") && w[0].contains("triangle inequality by 3e-6"),
        "{}",
        w[0]
    );
    assert!(
        w[1].contains("link `r_foot`") && w[1].contains("negative by 3.5e-8"),
        "{}",
        w[1]
    );
    // Each names the line of its <inertial>.
    let line_of = |link: &str| {
        1 + text
            .lines()
            .position(|l| l.contains(&format!("<link name=\"{link}\"")))
            .unwrap()
            + 1
    };
    assert!(
        w[0].starts_with(&format!("quirky.urdf:{}:", line_of("l_foot"))),
        "{}",
        w[0]
    );
    assert!(
        w[1].starts_with(&format!("quirky.urdf:{}:", line_of("r_foot"))),
        "{}",
        w[1]
    );
    // The mass is kept; strict checking refuses instead, naming the first link.
    assert_eq!(m.total_mass(), load(&clean().text(), "c").total_mass());
    let e = Model::from_urdf_str(
        &text,
        "quirky.urdf",
        &UrdfOptions::default().strict_inertia(true),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("link `l_foot`") && e.contains("triangle"), "{e}");
}

#[test]
fn massless_moving_links_change_nothing() {
    // The human model's virtual foot links, Romeo's fingers: moving links without <inertial>.
    let mut p = clean();
    for side in ["l", "r"] {
        p.links.push(format!("  <link name=\"{side}_toe\"/>"));
        p.links.push(format!("  <link name=\"{side}_toe_tip\"><inertial><mass value=\"0\"/><inertia ixx=\"0\" iyy=\"0\" izz=\"0\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"));
        p.joints.push(joint(
            &format!("{side}_toe_joint"),
            "revolute",
            &format!("{side}_foot"),
            &format!("{side}_toe"),
            "0 1 0",
            "",
        ));
        p.joints.push(joint(
            &format!("{side}_toe_tip_joint"),
            "prismatic",
            &format!("{side}_toe"),
            &format!("{side}_toe_tip"),
            "1 0 0",
            "",
        ));
    }
    let m = load(&p.text(), "quirky.urdf");
    let reference = load(&clean().text(), "quirky.urdf");
    assert_eq!(m.joint_count(), reference.joint_count() + 4);
    assert_eq!(m.total_mass(), reference.total_mass());
    assert!(m.warnings().is_empty());
    // The new joints come after the clean ones (depth-first, file order, they hang off the feet…
    // so compare the ZMP with the massless joints at rest and the others as in the clean model).
    let z_ref = zmp(&reference);
    let mut data = Data::new(&m);
    let mut s = State::new(&m);
    let mut sr = State::new(&reference);
    s.base = {
        let mut b = sr.base;
        b.pose.translation.vector.z = 0.9;
        b.linear_velocity = Vec3::new(0.3, -0.1, 0.05);
        b.angular_velocity = Vec3::new(0.2, 0.4, -0.3);
        b.linear_acceleration = Vec3::new(1.0, 0.5, -0.2);
        b
    };
    sr.base = s.base;
    for (i, name) in reference.joint_names().enumerate() {
        let j = m.joint_id(name).unwrap().0;
        s.positions_mut()[j] = 0.1 * (i as f64 + 1.0);
        s.velocities_mut()[j] = 0.3 - 0.07 * i as f64;
        s.accelerations_mut()[j] = 1.0 - 0.2 * i as f64;
    }
    // The massless joints move too: they must not matter.
    for name in ["l_toe_joint", "r_toe_tip_joint"] {
        let j = m.joint_id(name).unwrap().0;
        s.positions_mut()[j] = 0.7;
        s.velocities_mut()[j] = -2.0;
        s.accelerations_mut()[j] = 9.0;
    }
    let kin = kinematics::forward_kinematics(&m, &mut data, &s).unwrap();
    let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, STANDARD_GRAVITY);
    let z = zero_moment_point(&gi, &Plane::horizontal(0.0), 1.0)
        .unwrap()
        .point
        .coords;
    assert!((z - z_ref).norm() < SAME_ZMP_M, "{z} vs {z_ref}");
    let _ = sr;
}

#[test]
fn mimic_chains_compose_and_give_the_leaders_motion() {
    // Inspire hands on G1: a mimic joint following a mimic joint.
    let mut p = clean();
    let mimic = |leader: &str, a: f64, b: f64| {
        format!(r#"<mimic joint="{leader}" multiplier="{a}" offset="{b}"/>"#)
    };
    *p.joint_mut("l_knee") = joint(
        "l_knee",
        "revolute",
        "l_thigh",
        "l_shin",
        "0 1 0",
        &mimic("l_hip", 2.0, 0.1),
    );
    *p.joint_mut("l_ankle") = joint(
        "l_ankle",
        "revolute",
        "l_shin",
        "l_foot",
        "1 0 0",
        &mimic("l_knee", -0.5, 0.3),
    );
    let m = load(&p.text(), "quirky.urdf");
    let ankle = m.joints()[m.joint_id("l_ankle").unwrap().0].mimic.unwrap();
    assert_eq!(ankle.leader, m.joint_id("l_hip").unwrap());
    // q_ankle = -0.5 (2 q_hip + 0.1) + 0.3 = -q_hip + 0.25
    assert!((ankle.multiplier + 1.0).abs() < 1e-15 && (ankle.offset - 0.25).abs() < 1e-15);
    // The ZMP equals the clean robot's with the mimic coordinates written out.
    let reference = load(&clean().text(), "quirky.urdf");
    let z = zmp(&m);
    let mut data = Data::new(&reference);
    let mut s = State::new(&reference);
    s.base.pose.translation.vector.z = 0.9;
    s.base.linear_velocity = Vec3::new(0.3, -0.1, 0.05);
    s.base.angular_velocity = Vec3::new(0.2, 0.4, -0.3);
    s.base.linear_acceleration = Vec3::new(1.0, 0.5, -0.2);
    let n = reference.joint_count();
    let (mut q, mut v, mut a) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for i in 0..n {
        q[i] = 0.1 * (i as f64 + 1.0);
        v[i] = 0.3 - 0.07 * i as f64;
        a[i] = 1.0 - 0.2 * i as f64;
    }
    let (hip, knee, ank) = (
        reference.joint_id("l_hip").unwrap().0,
        reference.joint_id("l_knee").unwrap().0,
        reference.joint_id("l_ankle").unwrap().0,
    );
    q[knee] = 2.0 * q[hip] + 0.1;
    v[knee] = 2.0 * v[hip];
    a[knee] = 2.0 * a[hip];
    q[ank] = -q[hip] + 0.25;
    v[ank] = -v[hip];
    a[ank] = -a[hip];
    s.positions_mut().copy_from_slice(&q);
    s.velocities_mut().copy_from_slice(&v);
    s.accelerations_mut().copy_from_slice(&a);
    let kin = kinematics::forward_kinematics(&reference, &mut data, &s).unwrap();
    let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, STANDARD_GRAVITY);
    let z_ref = zero_moment_point(&gi, &Plane::horizontal(0.0), 1.0)
        .unwrap()
        .point
        .coords;
    assert!((z - z_ref).norm() < SAME_ZMP_M, "{z} vs {z_ref}");
}

#[test]
fn refused_quirks_name_the_element_and_its_line() {
    // (edit, element named, what the message says): the element is on a known line.
    type Edit = fn(&mut Parts);
    let cases: [(&str, Edit, &str, &str); 5] = [
        (
            "nan",
            |p| *p.link_mut("l_shin") = link("l_shin", &inertial(f64::NAN, GOOD_INERTIA)),
            "<link name=\"l_shin\"",
            "link `l_shin`",
        ),
        (
            "negative_mass",
            |p| *p.link_mut("l_shin") = link("l_shin", &inertial(-1.0, GOOD_INERTIA)),
            "<link name=\"l_shin\"",
            "negative mass",
        ),
        (
            "unknown_type",
            |p| {
                let j = p.joint_mut("r_knee");
                *j = j.replace("type=\"revolute\"", "type=\"wormhole\"");
            },
            "<joint name=\"r_knee\"",
            "joint `r_knee` has unsupported type `wormhole`",
        ),
        (
            "loop",
            |p| {
                p.joints
                    .push(joint("back", "revolute", "l_foot", "base", "0 1 0", ""))
            },
            "<link name=\"base\"",
            "loop",
        ),
        (
            "missing_child",
            |p| {
                let j = p.joint_mut("r_hip");
                *j = j.replace("<child link=\"r_thigh\"/>", "");
            },
            "<joint name=\"r_hip\"",
            "joint `r_hip` has no <child>",
        ),
    ];
    for (name, edit, element, says) in cases {
        let mut p = clean();
        edit(&mut p);
        let text = p.text();
        let line = 1 + text.lines().position(|l| l.contains(element)).unwrap();
        let e = Model::from_urdf_str(&text, "quirky.urdf", &UrdfOptions::default())
            .expect_err(name)
            .to_string();
        // The <inertial> of a link is on the line after the <link> tag.
        let lines = [line, line + 1].map(|l| format!("quirky.urdf:{l}:"));
        assert!(
            lines.iter().any(|l| e.starts_with(l)),
            "{name}: {e} (expected line {line})"
        );
        assert!(e.contains(says), "{name}: {e}");
    }
}

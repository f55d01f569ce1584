//! URDF loading: joint types, fixed-joint merging, frames, mimic joints, base options, and a
//! clear error (file, link or joint named) for each kind of bad input.

mod multibody;

use copzmp::model::{BaseJoint, JointKind, MimicMode, Model, ModelError, State, UrdfOptions};

const INERTIAL: &str = r#"<inertial><origin xyz="0.01 0 -0.1"/><mass value="1.5"/><inertia ixx="0.02" iyy="0.02" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>"#;

fn link(name: &str) -> String {
    format!(r#"<link name="{name}">{INERTIAL}</link>"#)
}

fn joint(name: &str, kind: &str, parent: &str, child: &str, extra: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><origin xyz="0 0.1 -0.2" rpy="0.1 0 0.2"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/>{extra}</joint>"#
    )
}

fn robot(parts: &[String]) -> String {
    format!("<robot name=\"test\">{}</robot>", parts.concat())
}

fn load(text: &str) -> Result<Model, ModelError> {
    Model::from_urdf_str(text, "test.urdf", &UrdfOptions::default())
}

fn good() -> String {
    robot(&[
        link("pelvis"),
        link("thigh"),
        link("shin"),
        r#"<link name="sole"/>"#.into(),
        link("slider"),
        link("finger_a"),
        link("finger_b"),
        joint("hip", "revolute", "pelvis", "thigh", ""),
        joint("knee", "continuous", "thigh", "shin", ""),
        joint("ankle_fixed", "fixed", "shin", "sole", ""),
        joint("rail", "prismatic", "pelvis", "slider", ""),
        joint("grip", "revolute", "slider", "finger_a", ""),
        joint(
            "grip_mimic",
            "revolute",
            "slider",
            "finger_b",
            r#"<mimic joint="grip" multiplier="-2" offset="0.1"/>"#,
        ),
    ])
}

#[test]
fn joint_types_frames_and_order() {
    let m = load(&good()).unwrap();
    assert_eq!(
        m.joint_names().collect::<Vec<_>>(),
        ["hip", "knee", "rail", "grip", "grip_mimic"]
    );
    assert_eq!(m.base(), BaseJoint::Floating);
    assert_eq!(m.bodies().len(), 6); // sole merged into shin
    assert!(m.frame_id("sole").is_ok());
    assert_eq!(m.frames().len(), 7);
    assert!(matches!(m.bodies()[3].joint, JointKind::Prismatic { .. }));
    assert!((m.total_mass() - 6.0 * 1.5).abs() < 1e-12);
    let mimic = m.joints()[4].mimic.unwrap();
    assert_eq!(
        (mimic.leader.0, mimic.multiplier, mimic.offset),
        (3, -2.0, 0.1)
    );
    assert!(m
        .joint_id("ankle_fixed")
        .unwrap_err()
        .to_string()
        .contains("`ankle_fixed`"));
}

#[test]
fn fixed_base_option() {
    let m = Model::from_urdf_str(&good(), "t", &UrdfOptions::with_base(BaseJoint::Fixed)).unwrap();
    assert_eq!(m.base(), BaseJoint::Fixed);
}

#[test]
fn mimic_follows_leader_unless_given_its_own_value() {
    use copzmp::algorithms::kinematics::forward_kinematics;
    use copzmp::model::Data;
    let m = load(&good()).unwrap();
    let mut data = Data::new(&m);
    let mut s = State::new(&m);
    let grip = m.joint_id("grip").unwrap().0;
    let mimic = m.joint_id("grip_mimic").unwrap();
    let b_frame = m.frame_id("finger_b").unwrap();
    s.positions_mut()[grip] = 0.3;
    s.positions_mut()[mimic.0] = 5.0; // ignored while following
    let follow = forward_kinematics(&m, &mut data, &s)
        .unwrap()
        .frame_pose(b_frame);
    let mut explicit = s.clone();
    explicit.set_mimic_mode(mimic, MimicMode::OwnValue).unwrap();
    explicit.positions_mut()[mimic.0] = -2.0 * 0.3 + 0.1;
    let own = forward_kinematics(&m, &mut data, &explicit)
        .unwrap()
        .frame_pose(b_frame);
    assert!((follow.rotation.angle_to(&own.rotation)).abs() < 1e-12);
    explicit.positions_mut()[mimic.0] = 5.0;
    let other = forward_kinematics(&m, &mut data, &explicit)
        .unwrap()
        .frame_pose(b_frame);
    assert!(follow.rotation.angle_to(&other.rotation) > 0.1);
    assert_eq!(explicit.mimic_mode(mimic), Some(MimicMode::OwnValue));
}

#[test]
fn world_root_with_floating_joint_is_the_base() {
    let text = robot(&[
        r#"<link name="world"/>"#.into(),
        link("base_link"),
        link("leg"),
        r#"<joint name="free" type="floating"><parent link="world"/><child link="base_link"/></joint>"#.into(),
        joint("hip", "revolute", "base_link", "leg", ""),
    ]);
    let m = load(&text).unwrap();
    assert_eq!(m.bodies()[0].name, "base_link");
    assert!(m.frame_id("world").is_err());
}

fn err(text: &str) -> String {
    load(text).unwrap_err().to_string()
}

#[test]
fn massless_moving_links_load_as_in_pinocchio() {
    // A moving link without <inertial> (the human model's virtual foot links, Romeo's fingers),
    // and one with zero mass: both load; the massless bodies add nothing to the mass.
    let m = load(&robot(&[
        link("a"),
        r#"<link name="b"/>"#.into(),
        r#"<link name="c"><inertial><mass value="0"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>"#.into(),
        joint("j", "revolute", "a", "b", ""),
        joint("k", "revolute", "b", "c", ""),
    ]))
    .unwrap();
    assert_eq!(m.joint_count(), 2);
    assert_eq!(m.total_mass(), 1.5);
    assert!(m.warnings().is_empty(), "{:?}", m.warnings());
    // A robot with no mass at all is still refused.
    let e = err(&robot(&[
        r#"<link name="a"/>"#.into(),
        r#"<link name="b"/>"#.into(),
        joint("j", "revolute", "a", "b", ""),
    ]));
    assert!(e.contains("total mass is zero"), "{e}");
}

#[test]
fn two_parents_and_loops() {
    let e = err(&robot(&[
        link("a"),
        link("b"),
        link("c"),
        joint("j1", "revolute", "a", "c", ""),
        joint("j2", "revolute", "b", "c", ""),
    ]));
    assert!(
        e.contains("two parents") && e.contains("`c`") && e.contains("`j1`") && e.contains("`j2`"),
        "{e}"
    );
    let e = err(&robot(&[
        link("a"),
        link("b"),
        joint("j1", "revolute", "a", "b", ""),
        joint("j2", "revolute", "b", "a", ""),
    ]));
    assert!(e.contains("loop"), "{e}");
    // A loop detached from a valid root.
    let e = err(&robot(&[
        link("r"),
        link("a"),
        link("b"),
        joint("j1", "revolute", "a", "b", ""),
        joint("j2", "revolute", "b", "a", ""),
    ]));
    assert!(e.contains("loop"), "{e}");
    let e = err(&robot(&[link("a"), link("b")]));
    assert!(
        e.contains("`a`") && e.contains("`b`") && e.contains("no parent"),
        "{e}"
    );
}

#[test]
fn unknown_link_and_joint_type() {
    let e = err(&robot(&[
        link("a"),
        joint("j", "revolute", "a", "ghost", ""),
    ]));
    assert!(e.contains("`j`") && e.contains("`ghost`"), "{e}");
    let e = err(&robot(&[
        link("a"),
        link("b"),
        joint("j", "ball", "a", "b", ""),
    ]));
    assert!(
        e.contains("test.urdf:1:")
            && e.contains("`j`")
            && e.contains("`ball` (not a URDF joint type)"),
        "{e}"
    );
    let e = err(&robot(&[
        link("a"),
        link("b"),
        joint("j", "planar", "a", "b", ""),
    ]));
    assert!(e.contains("`j`") && e.contains("planar"), "{e}");
    let e = err(&robot(&[
        link("a"),
        link("b"),
        link("c"),
        joint("j", "revolute", "a", "b", ""),
        joint("f", "floating", "b", "c", ""),
    ]));
    assert!(e.contains("`f`") && e.contains("floating"), "{e}");
}

#[test]
fn non_finite_numbers() {
    let bad_link = r#"<link name="b"><inertial><mass value="nan"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>"#;
    let e = err(&robot(&[
        link("a"),
        bad_link.into(),
        joint("j", "revolute", "a", "b", ""),
    ]));
    assert!(e.contains("`b`") && e.contains("not finite"), "{e}");
    let text = robot(&[link("a"), link("b"), joint("j", "revolute", "a", "b", "")])
        .replace(r#"xyz="0 0.1 -0.2""#, r#"xyz="0 inf 0""#);
    let e = err(&text);
    assert!(e.contains("`j`") && e.contains("not finite"), "{e}");
}

#[test]
fn bad_inertia_and_axis_and_mimic() {
    let indefinite = r#"<link name="b"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0.5" ixz="0" iyz="0"/></inertial></link>"#;
    let text = robot(&[
        link("a"),
        indefinite.into(),
        joint("j", "revolute", "a", "b", ""),
    ]);
    let warned = load(&text).unwrap();
    assert_eq!(warned.warnings().len(), 1, "{:?}", warned.warnings());
    let w = &warned.warnings()[0];
    assert!(
        w.contains("`b`") && w.contains("positive semi-definite") && w.contains("negative by 4e-1"),
        "{w}"
    );
    let e = Model::from_urdf_str(
        &text,
        "test.urdf",
        &UrdfOptions::default().strict_inertia(true),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("test.urdf:1:") && e.contains("`b`") && e.contains("positive semi-definite"),
        "{e}"
    );
    let negative = r#"<link name="b"><inertial><mass value="-1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>"#;
    let e = err(&robot(&[
        link("a"),
        negative.into(),
        joint("j", "revolute", "a", "b", ""),
    ]));
    assert!(e.contains("`b`") && e.contains("negative mass"), "{e}");
    let text = robot(&[link("a"), link("b"), joint("j", "revolute", "a", "b", "")])
        .replace(r#"<axis xyz="0 1 0"/>"#, r#"<axis xyz="0 0 0"/>"#);
    let e = err(&text);
    assert!(e.contains("`j`") && e.contains("zero axis"), "{e}");
    // A mimic of a joint that does not exist (Alex's Psyonic hands): Pinocchio loads it; the joint
    // keeps its own coordinate, with a warning.
    let m = load(&robot(&[
        link("a"),
        link("b"),
        joint("j", "revolute", "a", "b", r#"<mimic joint="nobody"/>"#),
    ]))
    .unwrap();
    assert!(m.joints()[0].mimic.is_none());
    assert!(
        m.warnings().len() == 1
            && m.warnings()[0].contains("`j`")
            && m.warnings()[0].contains("`nobody`"),
        "{:?}",
        m.warnings()
    );
    // A chain (the Inspire hands of Unitree's G1) is composed: j3 = 3·(2·j1 + 0.1) + 0.2.
    let m = load(&robot(&[
        link("a"),
        link("b"),
        link("c"),
        link("d"),
        joint("j1", "revolute", "a", "b", ""),
        joint(
            "j2",
            "revolute",
            "b",
            "c",
            r#"<mimic joint="j1" multiplier="2" offset="0.1"/>"#,
        ),
        joint(
            "j3",
            "revolute",
            "c",
            "d",
            r#"<mimic joint="j2" multiplier="3" offset="0.2"/>"#,
        ),
    ]))
    .unwrap();
    let j3 = m.joints()[m.joint_id("j3").unwrap().0].mimic.unwrap();
    assert_eq!(j3.leader, m.joint_id("j1").unwrap());
    assert!((j3.multiplier - 6.0).abs() < 1e-15 && (j3.offset - 0.5).abs() < 1e-15);
    // A cycle is refused, naming a joint of it.
    let e = err(&robot(&[
        link("a"),
        link("b"),
        link("c"),
        joint("j1", "revolute", "a", "b", r#"<mimic joint="j2"/>"#),
        joint("j2", "revolute", "b", "c", r#"<mimic joint="j1"/>"#),
    ]));
    assert!(e.contains("`j1`") && e.contains("cycle"), "{e}");
}

#[test]
fn unreadable_file_is_named() {
    let e = Model::from_urdf_file("/nonexistent/robot.urdf")
        .unwrap_err()
        .to_string();
    assert!(e.contains("/nonexistent/robot.urdf"), "{e}");
    let e = err("<robot name=\"x\"><link name=");
    assert!(e.contains("test.urdf"), "{e}");
}

#[test]
fn committed_robots_load() {
    let talos = multibody::robot("talos_full_v2.urdf");
    assert_eq!(talos.name(), "talos");
    let bolt = multibody::robot("bolt.urdf");
    assert_eq!(bolt.joint_count(), 6);
    // Gripper joints of Talos mimic their leader.
    let mimics = talos.joints().iter().filter(|j| j.mimic.is_some()).count();
    assert!(mimics >= 10, "{mimics}");
}

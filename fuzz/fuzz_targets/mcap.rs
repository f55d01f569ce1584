//! ROS 2 bag reader (MCAP records, CDR payloads of every fixed type, joint-name handling,
//! resampling onto the motion timeline) on arbitrary bytes: must return Ok or a typed error.
#![no_main]
use copzmp::algorithms::differentiate::Scheme;
use copzmp::io::mcap::{info_from, read_topics_from, MotionTopics, TimeSource, TopicRequest, Want};
use copzmp::model::{BaseJoint, Model, UrdfOptions};
use libfuzzer_sys::fuzz_target;

const URDF: &str = r#"<robot name="leg">
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="thigh"><inertial><origin xyz="0 0 -0.2"/><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hip" type="revolute"><parent link="base"/><child link="thigh"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>"#;

fuzz_target!(|data: &[u8]| {
    let _ = info_from("fuzz.mcap", data);
    let requests = [
        TopicRequest::new("/joint_states", Want::JointStates),
        TopicRequest::new("/base_pose", Want::Pose { child_frame: Some("base".into()) }),
        TopicRequest::new("/ft", Want::Wrench),
        TopicRequest::new("/imu", Want::Imu),
    ];
    let Ok(bag) = read_topics_from("fuzz.mcap", data, &requests, TimeSource::HeaderStamp) else {
        return;
    };
    let model = Model::from_urdf_str(URDF, "leg.urdf", &UrdfOptions::with_base(BaseJoint::Floating))
        .expect("fixed test model");
    let topics = MotionTopics::new("/joint_states", Some("/base_pose".into()));
    if let Ok(timeline) = topics.timeline(&bag) {
        if timeline.len() < 100_000 {
            let _ = topics.motion(&model, &bag, &timeline, Scheme::CentralDifference);
        }
    }
});

//! The ROS 2 bag reader (`copzmp::io::mcap`) on the bundled flat trial's bag
//! `examples/flat/run.mcap`, written by `tools/generate_examples.py` with the Python `mcap` and
//! `mcap-ros2-support` packages (an independent MCAP writer and CDR encoder) from the same MuJoCo
//! run as the CSV trial: joint states and base odometry at 500 Hz, the two ankle F/T sensors at
//! 1 kHz, wall-clock stamps, F/T messages logged out of stamp order. The generator stores the
//! values the CSV files hold (7 significant digits), so at the CSV's instants (every 5 ms; the
//! common instants of 500 Hz and 200 Hz are every 10 ms) the bag must give the CSV's numbers.

use std::path::{Path, PathBuf};

use copzmp::algorithms::differentiate::Scheme;
use copzmp::algorithms::resample::Uncovered;
use copzmp::io::mcap::{
    info, read_motion, read_topics, resample_wrenches, GapLimit, MotionTopics, Series, TimeSource,
    Timeline, TopicRequest, Want,
};
use copzmp::io::motion::Motion;
use copzmp::io::table::Table;
use copzmp::model::Model;

/// `BAG_START_NS` of tools/generate_examples.py: the bag's first stamp.
const BAG_START_NS: i64 = 1_765_000_000_000_000_000;

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn bag() -> PathBuf {
    examples().join("flat/run.mcap")
}

fn topics() -> MotionTopics {
    MotionTopics::new("/joint_states", Some("/odom".into()))
}

#[test]
fn info_lists_topics_counts_and_rates() {
    let i = info(&bag()).unwrap();
    let names: Vec<&str> = i.topics.iter().map(|t| t.topic.as_str()).collect();
    assert_eq!(
        names,
        [
            "/joint_states",
            "/left_ankle_ft",
            "/odom",
            "/right_ankle_ft"
        ]
    );
    let by = |n: &str| i.topics.iter().find(|t| t.topic == n).unwrap();
    assert_eq!(by("/joint_states").messages, 3751);
    assert_eq!(
        by("/joint_states").message_type,
        "sensor_msgs/msg/JointState"
    );
    assert_eq!(by("/odom").message_type, "nav_msgs/msg/Odometry");
    assert_eq!(by("/left_ankle_ft").messages, 7501);
    assert_eq!(by("/left_ankle_ft").schema_encoding, "ros2msg");
    assert_eq!(by("/left_ankle_ft").message_encoding, "cdr");
    // Rates by log time (transport delays vary by up to 1.2 ms at the ends).
    assert!((by("/joint_states").rate_hz().unwrap() - 500.0).abs() < 0.1);
    assert!((by("/right_ankle_ft").rate_hz().unwrap() - 1000.0).abs() < 0.5);
}

#[test]
fn bag_carries_the_csv_numbers_at_the_csv_instants() {
    let model = Model::from_urdf_file(examples().join("biped/biped.urdf")).unwrap();
    let csv = Motion::read_csv(
        &model,
        &examples().join("flat/motion.csv"),
        Scheme::CentralDifference,
    )
    .unwrap();
    let (bag_motion, provenance) =
        read_motion(&bag(), &model, &topics(), Scheme::CentralDifference).unwrap();
    assert_eq!(provenance.start_ns, BAG_START_NS);
    assert!(provenance.warnings.is_empty(), "{:?}", provenance.warnings);
    assert_eq!(provenance.velocities_from_messages, 12);
    assert_eq!(bag_motion.len(), 3751);
    // Epoch stamps become seconds from the first: exactly the CSV's times at common instants.
    assert_eq!(bag_motion.times()[0], 0.0);
    assert_eq!(*bag_motion.times().last().unwrap(), 7.5);
    let mut compared = 0;
    for (i, &t) in csv.times().iter().enumerate() {
        let Some(k) = bag_motion.times().iter().position(|&s| s == t) else {
            continue;
        };
        compared += 1;
        assert_eq!(bag_motion.positions(k), csv.positions(i), "t = {t}");
        assert_eq!(bag_motion.velocities(k), csv.velocities(i), "t = {t}");
        let (a, b) = (bag_motion.base(k).unwrap(), csv.base(i).unwrap());
        assert_eq!(a.pose, b.pose, "t = {t}");
        // Odometry's twist is in the pelvis frame: rotated there and back (1e-7 rounding of the
        // quaternion in between).
        assert!(
            (a.linear_velocity - b.linear_velocity).norm() < 1e-6,
            "t = {t}"
        );
        assert!(
            (a.angular_velocity - b.angular_velocity).norm() < 1e-6,
            "t = {t}"
        );
    }
    assert_eq!(compared, 751, "every 10 ms instant of 7.5 s");
}

#[test]
fn wrenches_sorted_and_resampled_equal_the_csv() {
    let requests = [
        TopicRequest::new("/joint_states", Want::JointStates),
        TopicRequest::new("/left_ankle_ft", Want::Wrench),
        TopicRequest::new("/right_ankle_ft", Want::Wrench),
    ];
    let bag = read_topics(&bag(), &requests, TimeSource::HeaderStamp).unwrap();
    // Logged out of order (delays of 0.2/0.8/1.4 ms), sorted by stamp, none merged.
    assert!(bag.warnings.is_empty(), "{:?}", bag.warnings);
    let Some(Series::Wrenches(left)) = bag.get("/left_ankle_ft") else {
        panic!("wrench series")
    };
    assert_eq!(left.frame_id, "l_ankle_ft");
    assert!(left.stamps.windows(2).all(|w| w[1] - w[0] == 1_000_000));
    let ft = Table::read_csv(&examples().join("flat/ft.csv")).unwrap();
    // On the CSV's own instants (200 Hz, every one is a 1 kHz stamp): exact.
    let csv_stamps: Vec<i64> = ft
        .column("time")
        .unwrap()
        .iter()
        .map(|t| BAG_START_NS + (t * 1e9).round() as i64)
        .collect();
    let timeline = Timeline::from_stamps("run.mcap", &csv_stamps).unwrap();
    assert_eq!(timeline.times, ft.column("time").unwrap());
    for (topic, prefix) in [("/left_ankle_ft", "left"), ("/right_ankle_ft", "right")] {
        let Some(Series::Wrenches(s)) = bag.get(topic) else {
            panic!("wrench series")
        };
        let values = resample_wrenches(s, &timeline, GapLimit::default());
        for (k, c) in ["fx", "fy", "fz", "tx", "ty", "tz"].iter().enumerate() {
            let col = ft.column(&format!("{prefix}.{c}")).unwrap();
            for (i, v) in values.iter().enumerate() {
                assert_eq!(v.unwrap()[k], col[i], "{topic} {c} row {i}");
            }
        }
        // Half-way between two stamps: the mean of the two (linear interpolation).
        let mid = Timeline::from_stamps("run.mcap", &[s.stamps[10] + 500_000]).unwrap();
        let v = resample_wrenches(s, &mid, GapLimit::default())[0].unwrap();
        let expect = 0.5 * (s.wrenches[10][2] + s.wrenches[11][2]);
        assert!((v[2] - expect).abs() < 1e-12 * expect.abs());
        // Outside the span: a status, not an extrapolation.
        let after = Timeline::from_stamps("run.mcap", &[*s.stamps.last().unwrap() + 1]).unwrap();
        assert_eq!(
            resample_wrenches(s, &after, GapLimit::default())[0],
            Err(Uncovered::OutsideSpan)
        );
    }
}

#[test]
fn log_time_and_a_given_rate() {
    let model = Model::from_urdf_file(examples().join("biped/biped.urdf")).unwrap();
    let mut t = topics();
    t.rate = Some(200.0);
    let (m, p) = read_motion(&bag(), &model, &t, Scheme::CentralDifference).unwrap();
    assert_eq!((m.len(), p.start_ns), (1501, BAG_START_NS));
    assert!((m.times()[1] - 0.005).abs() < 1e-15);
    // Log time: joint states were logged 0.3 ms after their stamp, odometry 0.4 ms: the first
    // joint-state instant is before the first odometry message, which is reported (no
    // extrapolation), naming the topic and the instant.
    let mut t = topics();
    t.time = TimeSource::LogTime;
    let e = read_motion(&bag(), &model, &t, Scheme::CentralDifference)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("topic `/odom` (base pose): 1 of 3751 instants have no value, the first at t = 0.000000 s (outside_span"),
        "{e}"
    );
}

#[test]
fn missing_topic_names_the_topics_of_the_bag() {
    let model = Model::from_urdf_file(examples().join("biped/biped.urdf")).unwrap();
    let t = MotionTopics::new("/joint_state", Some("/odom".into()));
    let e = read_motion(&bag(), &model, &t, Scheme::CentralDifference)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("no topic `/joint_state`") && e.contains("/joint_states, /left_ankle_ft"),
        "{e}"
    );
    let e = read_topics(
        &bag(),
        &[TopicRequest::new("/odom", Want::Wrench)],
        TimeSource::HeaderStamp,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("topic `/odom`, message 0: type `nav_msgs/msg/Odometry`, expected geometry_msgs/msg/WrenchStamped"),
        "{e}"
    );
}

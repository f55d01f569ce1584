//! ROS 2 bags in MCAP (rosbag2's default storage; `docs/formats.md`, "ROS 2 bags"): joint
//! states, the floating-base pose and force/torque wrenches, read without a ROS installation and
//! put on one timeline.
//!
//! - **Reading** streams the file once ([`mcap::sans_io::LinearReader`], chunks compressed with
//!   zstd or lz4, chunk CRCs checked) and decodes only the requested topics' messages with the
//!   fixed CDR layouts of [`crate::io::cdr`]; other topics (a camera) are skipped without
//!   keeping them, so memory is linear in what is kept, not in the bag's size
//!   ([`read_topics`]). A requested topic without a schema, of another type, or with a payload
//!   that does not fit is an error naming the topic and the message index
//!   ([`McapReadError`]).
//! - **Time**: `header.stamp` by default ([`TimeSource`]); messages logged out of order are
//!   sorted, equal stamps merged (the last one kept). [`Timeline`] is the joint-state stamps or
//!   a given rate; every other signal is interpolated onto it by
//!   [`crate::algorithms::resample`] (linear, slerp for orientations), and an instant in a gap
//!   longer than the [`GapLimit`] or outside a topic's span has no value — an error for the
//!   motion, a missing cell (`missing_data`) for a sensor. Output times are seconds from the
//!   timeline's first stamp; [`Timeline::start_ns`] keeps the absolute start.
//! - **Joint names** ([`motion_table`]): mimic joints may be omitted (they follow their leader),
//!   fixed joints are not model joints; names the model lacks are ignored with one warning; a
//!   model joint no message names is an error naming it.

use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

use mcap::sans_io::{LinearReadEvent, LinearReader, LinearReaderOptions};

use crate::algorithms::differentiate::Scheme;
use crate::algorithms::resample::{
    brackets, median_interval, Coverage, Uncovered, DEFAULT_GAP_PERIODS,
};
use crate::io::cdr::{self, CdrError, StampedPose};
use crate::io::motion::{Motion, MotionError, MAX_NAMES_IN_ERROR};
use crate::io::table::{Table, TableError};
use crate::model::{BaseJoint, Model};

/// `sensor_msgs/msg/JointState`.
pub const JOINT_STATE: &str = "sensor_msgs/msg/JointState";
/// `geometry_msgs/msg/PoseStamped`.
pub const POSE_STAMPED: &str = "geometry_msgs/msg/PoseStamped";
/// `nav_msgs/msg/Odometry`.
pub const ODOMETRY: &str = "nav_msgs/msg/Odometry";
/// `geometry_msgs/msg/TransformStamped`.
pub const TRANSFORM_STAMPED: &str = "geometry_msgs/msg/TransformStamped";
/// `tf2_msgs/msg/TFMessage`.
pub const TF_MESSAGE: &str = "tf2_msgs/msg/TFMessage";
/// `geometry_msgs/msg/WrenchStamped`.
pub const WRENCH_STAMPED: &str = "geometry_msgs/msg/WrenchStamped";
/// `sensor_msgs/msg/Imu`.
pub const IMU: &str = "sensor_msgs/msg/Imu";

/// Schema encodings accepted for the fixed types (the schema text itself is not needed: the
/// layout is fixed by the type name).
pub const SCHEMA_ENCODINGS: [&str; 2] = ["ros2msg", "ros2idl"];

/// Largest MCAP record accepted (a chunk, compressed or not, or a message inside one): 256 MiB.
/// rosbag2 writes chunks of a few MiB and a 4K camera frame is ~25 MB. A larger length field is
/// refused (an error naming the file) before anything is buffered for it. This is also the most
/// the reader may reserve for a record of a compressed chunk before it finds the chunk's data
/// short: the MCAP decoder reserves a record's declared length when it starts decompressing it
/// (found by fuzzing: with the former 1 GiB limit a 3 kB file reserved 1 GiB).
pub const MAX_RECORD_BYTES: usize = 1 << 28;

/// Bytes handed to the MCAP reader per read call.
const READ_BLOCK: usize = 1 << 20;

/// Errors reading a bag. Each names the file; those about messages name the topic and the
/// message index (0-based, in file order, counting every message of the topic).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum McapReadError {
    /// The file could not be opened or read.
    #[error("{file}: {source}")]
    Io {
        /// File name.
        file: String,
        /// The cause.
        source: std::io::Error,
    },
    /// Not a valid MCAP file: bad magic, truncated, a CRC mismatch, a broken record.
    #[error("{file}: not a valid MCAP file: {error}")]
    Format {
        /// File name.
        file: String,
        /// What the MCAP reader said.
        error: mcap::McapError,
    },
    /// A Schema, Channel or Message record whose fields do not fit in it.
    #[error("{file}: not a valid MCAP file: a {record} record: {problem}")]
    BadRecord {
        /// File name.
        file: String,
        /// The record type.
        record: &'static str,
        /// What does not fit.
        problem: &'static str,
    },
    /// A requested topic is not in the bag.
    #[error("{file}: no topic `{topic}` (topics: {})", if available.is_empty() { "none".to_owned() } else { available.join(", ") })]
    MissingTopic {
        /// File name.
        file: String,
        /// The topic asked for.
        topic: String,
        /// The topics the bag has.
        available: Vec<String>,
    },
    /// A requested topic has a channel but no message.
    #[error("{file}: topic `{topic}` has no message{}", if frame.is_empty() { String::new() } else { format!(" with child frame `{frame}`") })]
    NoMessages {
        /// File name.
        file: String,
        /// The topic.
        topic: String,
        /// For `/tf`: the child frame looked for.
        frame: String,
    },
    /// A message of a requested topic that cannot be read as the expected type.
    #[error("{file}: topic `{topic}`, message {index}: {problem}")]
    Message {
        /// File name.
        file: String,
        /// The topic.
        topic: String,
        /// 0-based message index within the topic.
        index: u64,
        /// What is wrong (no schema, wrong type or encoding, a duplicate joint name).
        problem: String,
    },
    /// A CDR payload that does not fit its type.
    #[error("{file}: topic `{topic}` ({message_type}), message {index}: {error}")]
    Decode {
        /// File name.
        file: String,
        /// The topic.
        topic: String,
        /// Its type.
        message_type: String,
        /// 0-based message index within the topic.
        index: u64,
        /// The decoding error (boxed: keeps the error type small).
        error: Box<CdrError>,
    },
    /// Joints of the model that no JointState message names (mimic joints excepted).
    #[error("{file}: topic `{topic}`: {} of model `{model}` named by no message: {}", if joints.len() == 1 { "joint" } else { "joints" }, joints.iter().map(|j| format!("`{j}`")).collect::<Vec<_>>().join(", "))]
    MissingJoints {
        /// File name.
        file: String,
        /// The JointState topic.
        topic: String,
        /// The model's name.
        model: String,
        /// The first [`MAX_NAMES_IN_ERROR`] joints.
        joints: Vec<String>,
    },
    /// Instants of the timeline where a motion topic has no value (a gap longer than the limit,
    /// or outside the topic's span): the motion cannot be interpolated there.
    #[error("{file}: topic `{topic}` ({quantity}): {count} of {total} instants have no value, the first at t = {time:.6} s ({}; gap limit {limit:.6} s)", reason.code())]
    Uncovered {
        /// File name.
        file: String,
        /// The topic.
        topic: String,
        /// The quantity (a joint name, `base pose`).
        quantity: String,
        /// The first such instant, s from the timeline's start.
        time: f64,
        /// Why.
        reason: Uncovered,
        /// How many instants.
        count: usize,
        /// Timeline length.
        total: usize,
        /// The gap limit used, s.
        limit: f64,
    },
    /// A timeline that cannot be built (no stamps, a non-positive rate).
    #[error("{file}: {problem}")]
    Timeline {
        /// File name.
        file: String,
        /// What is wrong.
        problem: String,
    },
    /// The resampled motion was rejected (e.g. too few samples to differentiate).
    #[error(transparent)]
    Motion(#[from] MotionError),
    /// An internal table could not be built.
    #[error(transparent)]
    Table(#[from] TableError),
}

// ---------------------------------------------------------------------------------------------
// Streaming over the records.
// ---------------------------------------------------------------------------------------------

struct ChannelEntry {
    topic: String,
    schema_id: u16,
    message_encoding: String,
}

struct SchemaEntry {
    name: String,
    encoding: String,
}

/// What the stream gives to its consumer per message: the channel's topic, the schema (if any),
/// the log time and the payload.
struct MessageEvent<'a> {
    channel: &'a ChannelEntry,
    schema: Option<&'a SchemaEntry>,
    log_time: u64,
    data: &'a [u8],
}

/// Streams every record of `reader` once; calls `on_message` per message record.
fn stream<R: Read>(
    file: &str,
    mut reader: R,
    mut on_message: impl FnMut(MessageEvent<'_>) -> Result<(), McapReadError>,
) -> Result<(), McapReadError> {
    let format = |error| McapReadError::Format {
        file: file.to_owned(),
        error,
    };
    let mut linear = LinearReader::new_with_options(
        LinearReaderOptions::default()
            .with_validate_chunk_crcs(true)
            .with_validate_data_section_crc(true)
            .with_validate_summary_section_crc(true)
            .with_record_length_limit(MAX_RECORD_BYTES),
    );
    let mut channels: HashMap<u16, ChannelEntry> = HashMap::new();
    let mut schemas: HashMap<u16, SchemaEntry> = HashMap::new();
    while let Some(event) = linear.next_event() {
        match event.map_err(format)? {
            LinearReadEvent::ReadRequest(need) => {
                let buf = linear.insert(need.clamp(1, READ_BLOCK));
                let n = loop {
                    match reader.read(buf) {
                        Ok(n) => break n,
                        Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                        Err(source) => {
                            return Err(McapReadError::Io {
                                file: file.to_owned(),
                                source,
                            })
                        }
                    }
                };
                linear.notify_read(n);
            }
            // Only the three records the reader needs are decoded, by [`Fields`] (every length
            // checked against the record's own bytes before anything is read or allocated):
            // `mcap::parse_record` reserves a string's declared length first, so a 60-byte
            // record could ask for gigabytes (found by fuzzing, a MetadataIndex record).
            LinearReadEvent::Record { opcode, data } => match opcode {
                OP_SCHEMA => {
                    let bad = |problem| bad_record(file, "Schema", problem);
                    let mut f = Fields::new(data);
                    let id = f.u16().ok_or_else(|| bad("no id"))?;
                    let name = f
                        .string()
                        .ok_or_else(|| bad("its name runs past the record"))?;
                    let encoding = f
                        .string()
                        .ok_or_else(|| bad("its encoding runs past the record"))?;
                    if id == 0 {
                        return Err(bad("id 0 (reserved for \"no schema\")"));
                    }
                    schemas.insert(
                        id,
                        SchemaEntry {
                            name: name.to_owned(),
                            encoding: encoding.to_owned(),
                        },
                    );
                }
                OP_CHANNEL => {
                    let bad = |problem| bad_record(file, "Channel", problem);
                    let mut f = Fields::new(data);
                    let (Some(id), Some(schema_id)) = (f.u16(), f.u16()) else {
                        return Err(bad("no id or schema id"));
                    };
                    let topic = f
                        .string()
                        .ok_or_else(|| bad("its topic runs past the record"))?;
                    let encoding = f
                        .string()
                        .ok_or_else(|| bad("its message encoding runs past the record"))?;
                    channels.insert(
                        id,
                        ChannelEntry {
                            topic: topic.to_owned(),
                            schema_id,
                            message_encoding: encoding.to_owned(),
                        },
                    );
                }
                OP_MESSAGE => {
                    let mut f = Fields::new(data);
                    let (Some(channel_id), Some(sequence), Some(log_time), Some(_publish)) =
                        (f.u16(), f.u32(), f.u64(), f.u64())
                    else {
                        return Err(bad_record(file, "Message", "shorter than its header"));
                    };
                    let Some(channel) = channels.get(&channel_id) else {
                        return Err(format(mcap::McapError::UnknownChannel(
                            sequence, channel_id,
                        )));
                    };
                    let schema = if channel.schema_id == 0 {
                        None
                    } else {
                        schemas.get(&channel.schema_id)
                    };
                    on_message(MessageEvent {
                        channel,
                        schema,
                        log_time,
                        data: f.rest(),
                    })?;
                }
                _ => {}
            },
        }
    }
    Ok(())
}

/// MCAP opcodes of the records the reader decodes (MCAP specification, "Records").
const OP_SCHEMA: u8 = 0x03;
const OP_CHANNEL: u8 = 0x04;
const OP_MESSAGE: u8 = 0x05;

fn bad_record(file: &str, record: &'static str, problem: &'static str) -> McapReadError {
    McapReadError::BadRecord {
        file: file.to_owned(),
        record,
        problem,
    }
}

/// Little-endian fields of one record (MCAP: integers little endian, a string is a `u32` byte
/// length then UTF-8 bytes); each read is checked against the bytes left, nothing is allocated.
struct Fields<'a> {
    data: &'a [u8],
}

impl<'a> Fields<'a> {
    fn new(data: &'a [u8]) -> Self {
        Self { data }
    }

    fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        if n > self.data.len() {
            return None;
        }
        let (head, rest) = self.data.split_at(n);
        self.data = rest;
        Some(head)
    }

    fn array<const N: usize>(&mut self) -> Option<[u8; N]> {
        self.take(N).and_then(|b| b.try_into().ok())
    }

    fn u16(&mut self) -> Option<u16> {
        self.array().map(u16::from_le_bytes)
    }

    fn u32(&mut self) -> Option<u32> {
        self.array().map(u32::from_le_bytes)
    }

    fn u64(&mut self) -> Option<u64> {
        self.array().map(u64::from_le_bytes)
    }

    /// A string; `None` when its length runs past the record or it is not UTF-8.
    fn string(&mut self) -> Option<&'a str> {
        let n = usize::try_from(self.u32()?).ok()?;
        std::str::from_utf8(self.take(n)?).ok()
    }

    fn rest(self) -> &'a [u8] {
        self.data
    }
}

fn open(path: &Path) -> Result<(String, std::io::BufReader<std::fs::File>), McapReadError> {
    let file = path.display().to_string();
    let f = std::fs::File::open(path).map_err(|source| McapReadError::Io {
        file: file.clone(),
        source,
    })?;
    Ok((file, std::io::BufReader::with_capacity(READ_BLOCK, f)))
}

// ---------------------------------------------------------------------------------------------
// Info.
// ---------------------------------------------------------------------------------------------

/// One topic of a bag, as `copzmp mcap --info` lists it.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicSummary {
    /// Topic name.
    pub topic: String,
    /// Schema name (the message type, `sensor_msgs/msg/JointState`), empty without a schema.
    pub message_type: String,
    /// Schema encoding (`ros2msg`), empty without a schema.
    pub schema_encoding: String,
    /// Message encoding (`cdr`).
    pub message_encoding: String,
    /// Number of messages.
    pub messages: u64,
    /// First and last log time, ns.
    pub log_time_ns: (u64, u64),
}

impl TopicSummary {
    /// Mean rate over the topic's span, Hz (`(messages − 1)/span`); `None` for fewer than two
    /// messages or a zero span.
    pub fn rate_hz(&self) -> Option<f64> {
        let span = self.log_time_ns.1.saturating_sub(self.log_time_ns.0) as f64 / 1e9;
        (self.messages >= 2 && span > 0.0).then(|| (self.messages - 1) as f64 / span)
    }
}

/// What a bag holds: its topics and time span (by log time).
#[derive(Debug, Clone, PartialEq)]
pub struct BagInfo {
    /// File name.
    pub file: String,
    /// Topics in order of first appearance of their channel's first message, by name.
    pub topics: Vec<TopicSummary>,
    /// First and last log time of any message, ns (`(0, 0)` for an empty bag).
    pub log_time_ns: (u64, u64),
}

/// Lists the topics of a bag: types, message counts, rates and time span. Reads the whole file
/// (so a broken one is reported), decoding no payload.
pub fn info(path: &Path) -> Result<BagInfo, McapReadError> {
    let (file, reader) = open(path)?;
    info_from(&file, reader)
}

/// [`info`] from any reader; `file` names it in errors.
pub fn info_from<R: Read>(file: &str, reader: R) -> Result<BagInfo, McapReadError> {
    let mut topics: Vec<TopicSummary> = Vec::new();
    let mut index: HashMap<String, usize> = HashMap::new();
    stream(file, reader, |m| {
        let i = match index.get(&m.channel.topic) {
            Some(&i) => i,
            None => {
                index.insert(m.channel.topic.clone(), topics.len());
                topics.push(TopicSummary {
                    topic: m.channel.topic.clone(),
                    message_type: m.schema.map(|s| s.name.clone()).unwrap_or_default(),
                    schema_encoding: m.schema.map(|s| s.encoding.clone()).unwrap_or_default(),
                    message_encoding: m.channel.message_encoding.clone(),
                    messages: 0,
                    log_time_ns: (m.log_time, m.log_time),
                });
                topics.len() - 1
            }
        };
        let t = &mut topics[i];
        t.messages += 1;
        t.log_time_ns.0 = t.log_time_ns.0.min(m.log_time);
        t.log_time_ns.1 = t.log_time_ns.1.max(m.log_time);
        Ok(())
    })?;
    topics.sort_by(|a, b| a.topic.cmp(&b.topic));
    let log_time_ns = topics
        .iter()
        .map(|t| t.log_time_ns)
        .reduce(|a, b| (a.0.min(b.0), a.1.max(b.1)))
        .unwrap_or((0, 0));
    Ok(BagInfo {
        file: file.to_owned(),
        topics,
        log_time_ns,
    })
}

// ---------------------------------------------------------------------------------------------
// Reading topics.
// ---------------------------------------------------------------------------------------------

/// Which time a message is placed at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TimeSource {
    /// `header.stamp` (when the data was measured; the default).
    #[default]
    HeaderStamp,
    /// The MCAP log time (when the recorder received it).
    LogTime,
}

/// What to read from one topic.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Want {
    /// `sensor_msgs/msg/JointState`.
    JointStates,
    /// The floating base: `PoseStamped`, `Odometry`, `TransformStamped`, or `TFMessage` (then
    /// `child_frame` selects the transform; it is required for `TFMessage`).
    Pose {
        /// The child frame of a `/tf` topic (ignored by the other types).
        child_frame: Option<String>,
    },
    /// `geometry_msgs/msg/WrenchStamped`.
    Wrench,
    /// `sensor_msgs/msg/Imu`.
    Imu,
}

impl Want {
    fn accepts(&self, message_type: &str) -> bool {
        match self {
            Want::JointStates => message_type == JOINT_STATE,
            Want::Pose { .. } => {
                [POSE_STAMPED, ODOMETRY, TRANSFORM_STAMPED, TF_MESSAGE].contains(&message_type)
            }
            Want::Wrench => message_type == WRENCH_STAMPED,
            Want::Imu => message_type == IMU,
        }
    }

    fn expected(&self) -> &'static str {
        match self {
            Want::JointStates => JOINT_STATE,
            Want::Pose { .. } => "geometry_msgs/msg/PoseStamped, nav_msgs/msg/Odometry, geometry_msgs/msg/TransformStamped or tf2_msgs/msg/TFMessage",
            Want::Wrench => WRENCH_STAMPED,
            Want::Imu => IMU,
        }
    }
}

/// One topic to read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TopicRequest {
    /// Topic name (`/joint_states`).
    pub topic: String,
    /// What it holds.
    pub want: Want,
}

impl TopicRequest {
    /// A request.
    pub fn new(topic: impl Into<String>, want: Want) -> Self {
        Self {
            topic: topic.into(),
            want,
        }
    }
}

/// Joint states of one topic, sorted by stamp. Names are the union over the messages in order of
/// first appearance; a message that does not name a joint has NaN there.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct JointSeries {
    /// Stamps, ns, strictly increasing.
    pub stamps: Vec<i64>,
    /// Joint names.
    pub names: Vec<String>,
    /// `positions[j][i]`: joint `j` at stamp `i`, rad or m (NaN when message `i` lacks it).
    pub positions: Vec<Vec<f64>>,
    /// `velocities[j][i]`, rad/s or m/s (NaN when absent).
    pub velocities: Vec<Vec<f64>>,
}

/// Poses of one topic, sorted by stamp.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PoseSeries {
    /// Stamps, ns, strictly increasing.
    pub stamps: Vec<i64>,
    /// The message type.
    pub message_type: String,
    /// `header.frame_id` of the first message (the parent frame).
    pub frame_id: String,
    /// `child_frame_id` of the first message (empty for PoseStamped).
    pub child_frame_id: String,
    /// Position of the child frame origin in the parent frame, m.
    pub positions: Vec<[f64; 3]>,
    /// Orientation `[w, x, y, z]` (`parent_from_child`), as in the messages.
    pub orientations: Vec<[f64; 4]>,
    /// Odometry only: twist `[vx, vy, vz, wx, wy, wz]` rotated to the **parent** axes (the
    /// message gives it in the child frame, REP 105).
    pub twists: Option<Vec<[f64; 6]>>,
}

/// Wrenches of one topic, sorted by stamp.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WrenchSeries {
    /// Stamps, ns, strictly increasing.
    pub stamps: Vec<i64>,
    /// `header.frame_id` of the first message (the sensor frame).
    pub frame_id: String,
    /// `[fx, fy, fz, tx, ty, tz]`, N and N·m, sensor frame.
    pub wrenches: Vec<[f64; 6]>,
}

/// IMU readings of one topic, sorted by stamp.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ImuSeries {
    /// Stamps, ns, strictly increasing.
    pub stamps: Vec<i64>,
    /// `header.frame_id` of the first message.
    pub frame_id: String,
    /// Orientation `[w, x, y, z]`.
    pub orientations: Vec<[f64; 4]>,
    /// Angular velocity, rad/s, IMU frame.
    pub angular_velocities: Vec<[f64; 3]>,
    /// Linear (proper) acceleration, m/s², IMU frame.
    pub linear_accelerations: Vec<[f64; 3]>,
}

/// The data of one requested topic.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Series {
    /// From [`Want::JointStates`].
    Joints(JointSeries),
    /// From [`Want::Pose`].
    Poses(PoseSeries),
    /// From [`Want::Wrench`].
    Wrenches(WrenchSeries),
    /// From [`Want::Imu`].
    Imu(ImuSeries),
}

impl Series {
    /// The stamps, ns, strictly increasing.
    pub fn stamps(&self) -> &[i64] {
        match self {
            Series::Joints(s) => &s.stamps,
            Series::Poses(s) => &s.stamps,
            Series::Wrenches(s) => &s.stamps,
            Series::Imu(s) => &s.stamps,
        }
    }
}

/// The requested topics of a bag.
#[derive(Debug, Clone, PartialEq)]
pub struct Bag {
    /// File name.
    pub file: String,
    /// One per request, in request order.
    pub series: Vec<(String, Series)>,
    /// Messages merged because their stamp repeated one of the same topic (the last kept),
    /// per topic; warnings name them.
    pub warnings: Vec<String>,
}

impl Bag {
    /// The series of `topic`.
    pub fn get(&self, topic: &str) -> Option<&Series> {
        self.series.iter().find(|(t, _)| t == topic).map(|(_, s)| s)
    }
}

/// Per-topic accumulator while streaming.
struct Collector {
    request: TopicRequest,
    messages: u64,
    series: Series,
    /// JointState: the previous message's names and their columns (most messages repeat them).
    last_names: Vec<String>,
    last_map: Vec<usize>,
    name_index: HashMap<String, usize>,
    checked_channel: Option<u16>,
}

fn rotate(q: &[f64; 4], v: [f64; 3]) -> [f64; 3] {
    let r = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        q[0], q[1], q[2], q[3],
    ));
    let w = r * nalgebra::Vector3::new(v[0], v[1], v[2]);
    [w.x, w.y, w.z]
}

impl Collector {
    fn new(request: TopicRequest) -> Self {
        let series = match request.want {
            Want::JointStates => Series::Joints(JointSeries::default()),
            Want::Pose { .. } => Series::Poses(PoseSeries::default()),
            Want::Wrench => Series::Wrenches(WrenchSeries::default()),
            Want::Imu => Series::Imu(ImuSeries::default()),
        };
        Self {
            request,
            messages: 0,
            series,
            last_names: Vec::new(),
            last_map: Vec::new(),
            name_index: HashMap::new(),
            checked_channel: None,
        }
    }
}

/// Reusable decode buffers.
#[derive(Default)]
struct Scratch {
    position: Vec<f64>,
    velocity: Vec<f64>,
}

/// Reads the requested topics of a bag (see the [module docs](self)). Every requested topic must
/// exist and have messages; the others are skipped.
pub fn read_topics(
    path: &Path,
    requests: &[TopicRequest],
    time: TimeSource,
) -> Result<Bag, McapReadError> {
    let (file, reader) = open(path)?;
    read_topics_from(&file, reader, requests, time)
}

/// [`read_topics`] from any reader; `file` names it in errors.
pub fn read_topics_from<R: Read>(
    file: &str,
    reader: R,
    requests: &[TopicRequest],
    time: TimeSource,
) -> Result<Bag, McapReadError> {
    let mut collectors: Vec<Collector> = requests.iter().cloned().map(Collector::new).collect();
    let mut all_topics: Vec<String> = Vec::new();
    let mut scratch = Scratch::default();
    let mut names_buf: Vec<std::ops::Range<usize>> = Vec::new();
    stream(file, reader, |m| {
        if !all_topics.contains(&m.channel.topic) && all_topics.len() < 1000 {
            all_topics.push(m.channel.topic.clone());
        }
        for c in collectors
            .iter_mut()
            .filter(|c| c.request.topic == m.channel.topic)
        {
            let index = c.messages;
            c.messages += 1;
            accept(file, c, &m, index, time, &mut scratch, &mut names_buf)?;
        }
        Ok(())
    })?;
    let mut series = Vec::with_capacity(collectors.len());
    let mut warnings = Vec::new();
    for c in collectors {
        let topic = c.request.topic.clone();
        if c.messages == 0 {
            all_topics.sort();
            return Err(McapReadError::MissingTopic {
                file: file.to_owned(),
                topic,
                available: all_topics,
            });
        }
        let mut s = c.series;
        if s.stamps().is_empty() {
            let frame = match &c.request.want {
                Want::Pose { child_frame } => child_frame.clone().unwrap_or_default(),
                _ => String::new(),
            };
            return Err(McapReadError::NoMessages {
                file: file.to_owned(),
                topic,
                frame,
            });
        }
        let merged = sort_series(&mut s);
        if merged > 0 {
            warnings.push(format!(
                "{file}: topic `{topic}`: {merged} messages repeat the stamp of an earlier one; the last of each is kept"
            ));
        }
        series.push((topic, s));
    }
    Ok(Bag {
        file: file.to_owned(),
        series,
        warnings,
    })
}

fn accept(
    file: &str,
    c: &mut Collector,
    m: &MessageEvent<'_>,
    index: u64,
    time: TimeSource,
    scratch: &mut Scratch,
    names_buf: &mut Vec<std::ops::Range<usize>>,
) -> Result<(), McapReadError> {
    let topic = &c.request.topic;
    let problem = |p: String| McapReadError::Message {
        file: file.to_owned(),
        topic: topic.clone(),
        index,
        problem: p,
    };
    let Some(schema) = m.schema else {
        return Err(problem(format!(
            "the channel has no schema (expected {})",
            c.request.want.expected()
        )));
    };
    let id = m.channel.schema_id;
    if c.checked_channel != Some(id) {
        if !c.request.want.accepts(&schema.name) {
            return Err(problem(format!(
                "type `{}`, expected {}",
                schema.name,
                c.request.want.expected()
            )));
        }
        if !SCHEMA_ENCODINGS.contains(&schema.encoding.as_str()) {
            return Err(problem(format!(
                "schema encoding `{}`, expected ros2msg or ros2idl",
                schema.encoding
            )));
        }
        if m.channel.message_encoding != "cdr" {
            return Err(problem(format!(
                "message encoding `{}`, expected cdr",
                m.channel.message_encoding
            )));
        }
        if schema.name == TF_MESSAGE
            && !matches!(
                &c.request.want,
                Want::Pose {
                    child_frame: Some(_)
                }
            )
        {
            return Err(problem(
                "a tf2_msgs/msg/TFMessage topic needs the child frame to follow (base_frame)"
                    .into(),
            ));
        }
        c.checked_channel = Some(id);
    }
    let decode = |error| McapReadError::Decode {
        file: file.to_owned(),
        topic: topic.clone(),
        message_type: schema.name.clone(),
        index,
        error: Box::new(error),
    };
    let stamp_of = |h: &cdr::Header<'_>| match time {
        TimeSource::HeaderStamp => h.stamp,
        TimeSource::LogTime => i64::try_from(m.log_time).unwrap_or(i64::MAX),
    };
    match &mut c.series {
        Series::Joints(s) => {
            let h = cdr::decode_joint_state(
                m.data,
                names_buf,
                &mut scratch.position,
                &mut scratch.velocity,
            )
            .map_err(decode)?;
            let name = |r: &std::ops::Range<usize>| {
                // UTF-8 checked by the decoder.
                std::str::from_utf8(&m.data[r.clone()]).unwrap_or_default()
            };
            let same = names_buf.len() == c.last_names.len()
                && names_buf
                    .iter()
                    .zip(&c.last_names)
                    .all(|(a, b)| m.data[a.clone()] == *b.as_bytes());
            if !same {
                c.last_names.clear();
                c.last_map.clear();
                for (k, r) in names_buf.iter().enumerate() {
                    let name = name(r);
                    if names_buf[..k]
                        .iter()
                        .any(|q| m.data[q.clone()] == *name.as_bytes())
                    {
                        return Err(problem(format!("joint `{name}` is named twice")));
                    }
                    let j = match c.name_index.get(name) {
                        Some(&j) => j,
                        None => {
                            let j = s.names.len();
                            s.names.push(name.to_owned());
                            s.positions.push(vec![f64::NAN; s.stamps.len()]);
                            s.velocities.push(vec![f64::NAN; s.stamps.len()]);
                            c.name_index.insert(name.to_owned(), j);
                            j
                        }
                    };
                    c.last_names.push(name.to_owned());
                    c.last_map.push(j);
                }
            }
            s.stamps.push(stamp_of(&h.header));
            for (p, v) in s.positions.iter_mut().zip(s.velocities.iter_mut()) {
                p.push(f64::NAN);
                v.push(f64::NAN);
            }
            let row = s.stamps.len() - 1;
            for (k, &j) in c.last_map.iter().enumerate() {
                s.positions[j][row] = scratch.position[k];
                if h.has_velocity {
                    s.velocities[j][row] = scratch.velocity[k];
                }
            }
        }
        Series::Poses(s) => {
            let pose: Option<StampedPose<'_>> = match schema.name.as_str() {
                POSE_STAMPED => Some(cdr::decode_pose_stamped(m.data).map_err(decode)?),
                ODOMETRY => Some(cdr::decode_odometry(m.data).map_err(decode)?),
                TRANSFORM_STAMPED => Some(cdr::decode_transform_stamped(m.data).map_err(decode)?),
                _ => {
                    let child = match &c.request.want {
                        Want::Pose {
                            child_frame: Some(f),
                        } => f.as_str(),
                        _ => "",
                    };
                    cdr::decode_tf_child(m.data, child).map_err(decode)?
                }
            };
            let Some(p) = pose else { return Ok(()) };
            if s.stamps.is_empty() {
                s.message_type = schema.name.clone();
                s.frame_id = p.header.frame_id.to_owned();
                s.child_frame_id = p.child_frame_id.to_owned();
                if p.twist_child.is_some() {
                    s.twists = Some(Vec::new());
                }
            }
            s.stamps.push(stamp_of(&p.header));
            s.positions.push(p.pose.position);
            s.orientations.push(p.pose.orientation_wxyz);
            if let (Some(tw), Some(out)) = (p.twist_child, s.twists.as_mut()) {
                let q = &p.pose.orientation_wxyz;
                let v = rotate(q, [tw[0], tw[1], tw[2]]);
                let w = rotate(q, [tw[3], tw[4], tw[5]]);
                out.push([v[0], v[1], v[2], w[0], w[1], w[2]]);
            }
        }
        Series::Wrenches(s) => {
            let (h, w) = cdr::decode_wrench_stamped(m.data).map_err(decode)?;
            if s.stamps.is_empty() {
                s.frame_id = h.frame_id.to_owned();
            }
            s.stamps.push(stamp_of(&h));
            s.wrenches.push(w);
        }
        Series::Imu(s) => {
            let imu = cdr::decode_imu(m.data).map_err(decode)?;
            if s.stamps.is_empty() {
                s.frame_id = imu.header.frame_id.to_owned();
            }
            s.stamps.push(stamp_of(&imu.header));
            s.orientations.push(imu.orientation_wxyz);
            s.angular_velocities.push(imu.angular_velocity);
            s.linear_accelerations.push(imu.linear_acceleration);
        }
    }
    Ok(())
}

/// The permutation that sorts `stamps` (stable) keeping the last of equal stamps, or `None`
/// when they already increase strictly.
fn sort_order(stamps: &[i64]) -> Option<Vec<usize>> {
    if stamps.windows(2).all(|w| w[0] < w[1]) {
        return None;
    }
    let mut order: Vec<usize> = (0..stamps.len()).collect();
    order.sort_by_key(|&i| stamps[i]);
    let mut kept: Vec<usize> = Vec::with_capacity(order.len());
    for i in order {
        match kept.last_mut() {
            Some(last) if stamps[*last] == stamps[i] => *last = i,
            _ => kept.push(i),
        }
    }
    Some(kept)
}

fn permute<T: Copy>(v: &mut Vec<T>, order: &[usize]) {
    *v = order.iter().map(|&i| v[i]).collect();
}

/// Sorts a series by stamp, merging equal stamps; returns how many were merged.
fn sort_series(s: &mut Series) -> usize {
    let Some(order) = sort_order(s.stamps()) else {
        return 0;
    };
    let merged = s.stamps().len() - order.len();
    match s {
        Series::Joints(j) => {
            permute(&mut j.stamps, &order);
            for c in j.positions.iter_mut().chain(j.velocities.iter_mut()) {
                permute(c, &order);
            }
        }
        Series::Poses(p) => {
            permute(&mut p.stamps, &order);
            permute(&mut p.positions, &order);
            permute(&mut p.orientations, &order);
            if let Some(t) = p.twists.as_mut() {
                permute(t, &order);
            }
        }
        Series::Wrenches(w) => {
            permute(&mut w.stamps, &order);
            permute(&mut w.wrenches, &order);
        }
        Series::Imu(m) => {
            permute(&mut m.stamps, &order);
            permute(&mut m.orientations, &order);
            permute(&mut m.angular_velocities, &order);
            permute(&mut m.linear_accelerations, &order);
        }
    }
    merged
}

// ---------------------------------------------------------------------------------------------
// Timeline and resampling.
// ---------------------------------------------------------------------------------------------

/// The instants every signal is resampled onto.
#[derive(Debug, Clone, PartialEq)]
pub struct Timeline {
    /// The first instant, ns (since the epoch for wall-clock stamps; `summary.json` reports it).
    pub start_ns: i64,
    /// Instants, ns, strictly increasing.
    pub stamps: Vec<i64>,
    /// Instants, s from `start_ns` (`(stamp − start)/1e9`, correctly rounded: a stamp of
    /// 5 000 000 ns is exactly the `f64` nearest 0.005, as a CSV reader would parse it).
    pub times: Vec<f64>,
}

fn seconds(ns: i64, start: i64) -> f64 {
    (ns - start) as f64 / 1e9
}

impl Timeline {
    /// The given stamps (strictly increasing, e.g. a JointState topic's).
    pub fn from_stamps(file: &str, stamps: &[i64]) -> Result<Self, McapReadError> {
        let Some(&start_ns) = stamps.first() else {
            return Err(McapReadError::Timeline {
                file: file.to_owned(),
                problem: "the timeline has no instant".into(),
            });
        };
        Ok(Self {
            start_ns,
            stamps: stamps.to_vec(),
            times: stamps.iter().map(|&s| seconds(s, start_ns)).collect(),
        })
    }

    /// Instants at `rate` Hz from `start_ns` to `end_ns` inclusive, `start + round(k·1e9/rate)`
    /// ns.
    pub fn uniform(
        file: &str,
        start_ns: i64,
        end_ns: i64,
        rate: f64,
    ) -> Result<Self, McapReadError> {
        if !(rate.is_finite() && rate > 0.0 && rate <= 1e6) || end_ns < start_ns {
            return Err(McapReadError::Timeline {
                file: file.to_owned(),
                problem: format!("rate {rate} Hz over [{start_ns}, {end_ns}] ns: the rate must be in (0, 1e6] Hz"),
            });
        }
        let period = 1e9 / rate;
        let n = ((end_ns - start_ns) as f64 / period).floor() as i64 + 1;
        let stamps: Vec<i64> = (0..n)
            .map(|k| start_ns + (k as f64 * period).round() as i64)
            .collect();
        Self::from_stamps(file, &stamps)
    }

    /// Number of instants.
    pub fn len(&self) -> usize {
        self.stamps.len()
    }

    /// True without instants.
    pub fn is_empty(&self) -> bool {
        self.stamps.is_empty()
    }
}

/// How long a gap between two samples of a signal may be bridged by interpolation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GapLimit {
    /// This many times the signal's median sample interval (default
    /// [`DEFAULT_GAP_PERIODS`] = 3).
    Periods(f64),
    /// Seconds.
    Seconds(f64),
}

impl Default for GapLimit {
    fn default() -> Self {
        GapLimit::Periods(DEFAULT_GAP_PERIODS)
    }
}

impl GapLimit {
    /// The limit in seconds for a signal sampled at `times` (s).
    pub fn seconds(&self, times: &[f64]) -> f64 {
        match *self {
            GapLimit::Seconds(s) => s,
            GapLimit::Periods(k) => median_interval(times).map_or(0.0, |m| k * m),
        }
    }
}

/// The brackets of a signal sampled at `stamps` on `timeline`, with the gap limit used (s).
pub fn coverage(stamps: &[i64], timeline: &Timeline, gap: GapLimit) -> (Vec<Coverage>, f64) {
    let times: Vec<f64> = stamps
        .iter()
        .map(|&s| seconds(s, timeline.start_ns))
        .collect();
    let limit = gap.seconds(&times);
    (brackets(&times, &timeline.times, limit), limit)
}

/// A wrench topic on the timeline: per instant `[fx, fy, fz, tx, ty, tz]` (linear
/// interpolation) or why there is no value.
pub fn resample_wrenches(
    series: &WrenchSeries,
    timeline: &Timeline,
    gap: GapLimit,
) -> Vec<Result<[f64; 6], Uncovered>> {
    let (cov, _) = coverage(&series.stamps, timeline, gap);
    let mut column = vec![0.0; series.wrenches.len()];
    let mut out: Vec<Result<[f64; 6], Uncovered>> =
        cov.iter().map(|c| c.map(|_| [0.0; 6])).collect();
    for k in 0..6 {
        for (x, w) in column.iter_mut().zip(&series.wrenches) {
            *x = w[k];
        }
        for (o, c) in out.iter_mut().zip(&cov) {
            if let (Ok(o), Ok(b)) = (o, c) {
                o[k] = b.lerp(&column);
            }
        }
    }
    out
}

/// A wrench topic on the timeline as the F/T sensor columns `<prefix>.fx .fy .fz .tx .ty .tz`
/// (`docs/formats.md`), with `time`; instants without a value are missing cells (NaN), so the
/// analysis marks them `missing_data` or rejects them by its `missing_samples` rule. The table's
/// file is `FILE topic TOPIC`.
pub fn wrench_table(
    file: &str,
    topic: &str,
    series: &WrenchSeries,
    prefix: &str,
    timeline: &Timeline,
    gap: GapLimit,
) -> Result<Table, McapReadError> {
    let values = resample_wrenches(series, timeline, gap);
    let mut names = vec!["time".to_owned()];
    let mut columns = vec![timeline.times.clone()];
    for (k, s) in ["fx", "fy", "fz", "tx", "ty", "tz"].iter().enumerate() {
        names.push(format!("{prefix}.{s}"));
        columns.push(
            values
                .iter()
                .map(|v| v.map_or(f64::NAN, |w| w[k]))
                .collect(),
        );
    }
    Ok(Table::from_columns(
        &format!("{file} topic {topic}"),
        names,
        columns,
    )?)
}

/// [`McapReadError::Uncovered`] when some instant of `timeline` has no value from the wrench
/// topic (a gap or outside its span), naming the topic and the first such time; for trials that
/// reject missing samples.
pub fn require_covered(
    file: &str,
    topic: &str,
    series: &WrenchSeries,
    timeline: &Timeline,
    gap: GapLimit,
) -> Result<(), McapReadError> {
    let (cov, limit) = coverage(&series.stamps, timeline, gap);
    let bad: Vec<(usize, Uncovered)> = cov
        .iter()
        .enumerate()
        .filter_map(|(i, c)| c.err().map(|e| (i, e)))
        .collect();
    match bad.first() {
        None => Ok(()),
        Some(&(i, reason)) => Err(McapReadError::Uncovered {
            file: file.to_owned(),
            topic: topic.to_owned(),
            quantity: "wrench".to_owned(),
            time: timeline.times[i],
            reason,
            count: bad.len(),
            total: timeline.len(),
            limit,
        }),
    }
}

/// How the motion of a bag was put together (for messages and `summary.json`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MotionProvenance {
    /// The timeline's first stamp, ns.
    pub start_ns: i64,
    /// Joint names of the messages that the model does not have (ignored).
    pub ignored_names: Vec<String>,
    /// Mimic joints of the model no message names (they follow their leader).
    pub following_mimics: Vec<String>,
    /// Joints whose velocity came from the messages (the others are differentiated).
    pub velocities_from_messages: usize,
    /// Warnings to show (one for ignored names, merged stamps).
    pub warnings: Vec<String>,
}

/// Builds a motion table (`docs/formats.md`, "Motion file" columns) from a JointState series
/// and, for a floating base, a pose series, on `timeline`:
///
/// - `time` (s from the timeline start); `base.x .y .z .qw .qx .qy .qz` (linear and slerp), and
///   `base.vx … base.wz` when the pose topic is Odometry (its twist, rotated to world axes);
/// - one column per model joint that a message names (linear), and `<joint>.v` when every
///   message naming it gave a velocity. Mimic joints may be absent (they follow their leader);
///   any other model joint absent is [`McapReadError::MissingJoints`]; names the model does not
///   have are listed once in [`MotionProvenance::warnings`].
///
/// An instant where a joint or the base has no value (gap, outside the span) is
/// [`McapReadError::Uncovered`] naming the topic, the quantity and the first such time.
#[allow(clippy::too_many_arguments)] // file, two topics, their series, timeline, gap: all needed
pub fn motion_table(
    file: &str,
    model: &Model,
    joint_topic: &str,
    joints: &JointSeries,
    base: Option<(&str, &PoseSeries)>,
    timeline: &Timeline,
    gap: GapLimit,
) -> Result<(Table, MotionProvenance), McapReadError> {
    let mut prov = MotionProvenance {
        start_ns: timeline.start_ns,
        ..Default::default()
    };
    let n = timeline.len();
    let uncovered = |topic: &str, quantity: &str, cov: &[Coverage], limit: f64| {
        let bad: Vec<(usize, Uncovered)> = cov
            .iter()
            .enumerate()
            .filter_map(|(i, c)| c.err().map(|e| (i, e)))
            .collect();
        bad.first().map(|&(i, reason)| McapReadError::Uncovered {
            file: file.to_owned(),
            topic: topic.to_owned(),
            quantity: quantity.to_owned(),
            time: timeline.times[i],
            reason,
            count: bad.len(),
            total: n,
            limit,
        })
    };

    // Joint names against the model.
    let model_names: Vec<&str> = model.joint_names().collect();
    let mut missing = Vec::new();
    for (name, info) in model_names.iter().zip(model.joints()) {
        if !joints.names.iter().any(|n| n == name) {
            if info.mimic.is_some() {
                prov.following_mimics.push((*name).to_owned());
            } else {
                missing.push((*name).to_owned());
            }
        }
    }
    if !missing.is_empty() {
        missing.truncate(MAX_NAMES_IN_ERROR);
        return Err(McapReadError::MissingJoints {
            file: file.to_owned(),
            topic: joint_topic.to_owned(),
            model: model.name().to_owned(),
            joints: missing,
        });
    }
    prov.ignored_names = joints
        .names
        .iter()
        .filter(|n| !model_names.contains(&n.as_str()))
        .cloned()
        .collect();
    if !prov.ignored_names.is_empty() {
        let shown: Vec<String> = prov
            .ignored_names
            .iter()
            .take(MAX_NAMES_IN_ERROR)
            .map(|n| format!("`{n}`"))
            .collect();
        prov.warnings.push(format!(
            "{file}: topic `{joint_topic}`: {} not in model `{}`, ignored: {}{}",
            if prov.ignored_names.len() == 1 {
                "joint"
            } else {
                "joints"
            },
            model.name(),
            shown.join(", "),
            if prov.ignored_names.len() > shown.len() {
                format!(" and {} more", prov.ignored_names.len() - shown.len())
            } else {
                String::new()
            }
        ));
    }

    let mut names = vec!["time".to_owned()];
    let mut columns = vec![timeline.times.clone()];

    // Base.
    if model.base() == BaseJoint::Floating {
        let Some((base_topic, poses)) = base else {
            return Err(McapReadError::Timeline {
                file: file.to_owned(),
                problem: format!(
                    "model `{}` has a floating base: a base pose topic is needed",
                    model.name()
                ),
            });
        };
        let (cov, limit) = coverage(&poses.stamps, timeline, gap);
        if let Some(e) = uncovered(base_topic, "base pose", &cov, limit) {
            return Err(e);
        }
        let brackets: Vec<_> = cov.into_iter().map(|c| c.unwrap_or(BRACKET0)).collect();
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            let col: Vec<f64> = poses.positions.iter().map(|p| p[k]).collect();
            names.push(format!("base.{axis}"));
            columns.push(brackets.iter().map(|b| b.lerp(&col)).collect());
        }
        let q: Vec<[f64; 4]> = brackets
            .iter()
            .map(|b| b.slerp(&poses.orientations))
            .collect();
        for (k, c) in ["qw", "qx", "qy", "qz"].iter().enumerate() {
            names.push(format!("base.{c}"));
            columns.push(q.iter().map(|q| q[k]).collect());
        }
        if let Some(tw) = &poses.twists {
            for (k, c) in ["vx", "vy", "vz", "wx", "wy", "wz"].iter().enumerate() {
                let col: Vec<f64> = tw.iter().map(|t| t[k]).collect();
                names.push(format!("base.{c}"));
                columns.push(brackets.iter().map(|b| b.lerp(&col)).collect());
            }
        }
    }

    // Joints, in model order.
    let (topic_cov, topic_limit) = coverage(&joints.stamps, timeline, gap);
    for name in &model_names {
        let Some(j) = joints.names.iter().position(|n| n == name) else {
            continue; // a following mimic joint
        };
        let complete = joints.positions[j].iter().all(|x| !x.is_nan());
        let (pos, vel, cov, limit): (Vec<f64>, Vec<f64>, Vec<Coverage>, f64);
        if complete {
            pos = joints.positions[j].clone();
            vel = joints.velocities[j].clone();
            cov = topic_cov.clone();
            limit = topic_limit;
        } else {
            // Messages that do not name this joint: bracket on the ones that do.
            let all = &joints.positions[j];
            let keep: Vec<usize> = (0..all.len()).filter(|&i| !all[i].is_nan()).collect();
            let s: Vec<i64> = keep.iter().map(|&i| joints.stamps[i]).collect();
            (cov, limit) = coverage(&s, timeline, gap);
            pos = keep.iter().map(|&i| joints.positions[j][i]).collect();
            vel = keep.iter().map(|&i| joints.velocities[j][i]).collect();
        }
        if let Some(e) = uncovered(joint_topic, name, &cov, limit) {
            return Err(e);
        }
        let brackets: Vec<_> = cov.into_iter().map(|c| c.unwrap_or(BRACKET0)).collect();
        names.push((*name).to_owned());
        columns.push(brackets.iter().map(|b| b.lerp(&pos)).collect());
        if vel.iter().all(|v| !v.is_nan()) {
            names.push(format!("{name}.v"));
            columns.push(brackets.iter().map(|b| b.lerp(&vel)).collect());
            prov.velocities_from_messages += 1;
        }
    }
    let table = Table::from_columns(&format!("{file} topic {joint_topic}"), names, columns)?;
    Ok((table, prov))
}

const BRACKET0: crate::algorithms::resample::Bracket = crate::algorithms::resample::Bracket {
    lower: 0,
    alpha: 0.0,
};

/// Where the motion of a bag comes from.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionTopics {
    /// The JointState topic (`/joint_states`).
    pub joint_states: String,
    /// The base pose topic (`/base_pose`); `None` for a fixed base.
    pub base_pose: Option<String>,
    /// For a `tf2_msgs/msg/TFMessage` base topic: the child frame (default the model's root
    /// link).
    pub base_frame: Option<String>,
    /// `header.stamp` or log time.
    pub time: TimeSource,
    /// The joint-state stamps (`None`) or a rate, Hz.
    pub rate: Option<f64>,
    /// Gap limit.
    pub gap: GapLimit,
}

impl MotionTopics {
    /// Joint states and base pose topics with the defaults (header stamps, the joint-state
    /// stamps as timeline, [`GapLimit::default`]).
    pub fn new(joint_states: impl Into<String>, base_pose: Option<String>) -> Self {
        Self {
            joint_states: joint_states.into(),
            base_pose,
            base_frame: None,
            time: TimeSource::HeaderStamp,
            rate: None,
            gap: GapLimit::default(),
        }
    }

    /// The topic requests for [`read_topics`] (plus `extra`, e.g. wrench topics).
    pub fn requests(&self, model: &Model, extra: &[TopicRequest]) -> Vec<TopicRequest> {
        let mut r = vec![TopicRequest::new(&self.joint_states, Want::JointStates)];
        if let Some(b) = &self.base_pose {
            if model.base() == BaseJoint::Floating {
                let root = model.bodies().first().map(|b| b.name.clone());
                r.push(TopicRequest::new(
                    b,
                    Want::Pose {
                        child_frame: self.base_frame.clone().or(root),
                    },
                ));
            }
        }
        r.extend(extra.iter().cloned());
        r
    }

    /// The timeline for the joint-state series of `bag`.
    pub fn timeline(&self, bag: &Bag) -> Result<Timeline, McapReadError> {
        let stamps = bag
            .get(&self.joint_states)
            .map(Series::stamps)
            .unwrap_or(&[]);
        match self.rate {
            None => Timeline::from_stamps(&bag.file, stamps),
            Some(rate) => {
                let (a, b) = (
                    stamps.first().copied().unwrap_or(0),
                    stamps.last().copied().unwrap_or(0),
                );
                Timeline::uniform(&bag.file, a, b, rate)
            }
        }
    }

    /// The motion of `bag` for `model` on `timeline` (see [`motion_table`]), differentiated
    /// with `scheme` where the bag gives no velocity or acceleration.
    pub fn motion(
        &self,
        model: &Model,
        bag: &Bag,
        timeline: &Timeline,
        scheme: Scheme,
    ) -> Result<(Motion, MotionProvenance), McapReadError> {
        let Some(Series::Joints(joints)) = bag.get(&self.joint_states) else {
            return Err(McapReadError::MissingTopic {
                file: bag.file.clone(),
                topic: self.joint_states.clone(),
                available: bag.series.iter().map(|(t, _)| t.clone()).collect(),
            });
        };
        let base = match (&self.base_pose, model.base()) {
            (Some(t), BaseJoint::Floating) => match bag.get(t) {
                Some(Series::Poses(p)) => Some((t.as_str(), p)),
                _ => None,
            },
            _ => None,
        };
        let (table, mut prov) = motion_table(
            &bag.file,
            model,
            &self.joint_states,
            joints,
            base,
            timeline,
            self.gap,
        )?;
        prov.warnings.extend(bag.warnings.iter().cloned());
        let motion = Motion::from_table(model, &table, scheme)?;
        Ok((motion, prov))
    }
}

/// Reads the motion of a bag for `model` in one call: the topics of `topics`, the timeline, the
/// resampled and differentiated [`Motion`].
pub fn read_motion(
    path: &Path,
    model: &Model,
    topics: &MotionTopics,
    scheme: Scheme,
) -> Result<(Motion, MotionProvenance), McapReadError> {
    let bag = read_topics(path, &topics.requests(model, &[]), topics.time)?;
    let timeline = topics.timeline(&bag)?;
    topics.motion(model, &bag, &timeline, scheme)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sort_order_keeps_the_last_of_equal_stamps() {
        assert_eq!(sort_order(&[1, 2, 3]), None);
        assert_eq!(sort_order(&[3, 1, 2, 1]), Some(vec![3, 2, 0]));
    }

    #[test]
    fn timeline_seconds_are_correctly_rounded() {
        let t = Timeline::from_stamps("x", &[1_700_000_000_000_000_000, 1_700_000_000_005_000_000])
            .unwrap();
        assert_eq!(t.times, vec![0.0, "0.005".parse::<f64>().unwrap()]);
        let u = Timeline::uniform("x", 0, 10_000_000, 500.0).unwrap();
        assert_eq!(
            u.stamps,
            vec![0, 2_000_000, 4_000_000, 6_000_000, 8_000_000, 10_000_000]
        );
        assert!(Timeline::uniform("x", 0, 1, 0.0).is_err());
        assert!(Timeline::from_stamps("x", &[]).is_err());
    }

    #[test]
    fn garbage_is_a_format_error() {
        let e = info_from("junk.mcap", &b"not an mcap file at all"[..]).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("junk.mcap: not a valid MCAP file"),
            "{e}"
        );
        let e = info_from("empty.mcap", &b""[..]).unwrap_err();
        assert!(e.to_string().contains("empty.mcap"), "{e}");
    }

    /// An MCAP file of the given data records (header, data end without CRC, footer).
    fn bag_of(records: &[u8]) -> Vec<u8> {
        let rec = |op: u8, body: &[u8]| {
            let mut r = vec![op];
            r.extend_from_slice(&(body.len() as u64).to_le_bytes());
            r.extend_from_slice(body);
            r
        };
        let s = |t: &str| [&(t.len() as u32).to_le_bytes()[..], t.as_bytes()].concat();
        let mut out = b"\x89MCAP0\r\n".to_vec();
        out.extend(rec(0x01, &[s("ros2"), s("test")].concat()));
        out.extend_from_slice(records);
        out.extend(rec(0x0F, &0u32.to_le_bytes()));
        out.extend(rec(0x02, &[0u8; 20]));
        out.extend_from_slice(b"\x89MCAP0\r\n");
        out
    }

    /// The fuzz finding: a record whose string declares 4 GB (here a MetadataIndex, which the
    /// reader does not need) is read past without allocating; in a record the reader needs it
    /// is an error naming the record.
    #[test]
    fn a_hostile_string_length_allocates_nothing() {
        let mut index = vec![0x0Du8];
        let body = [&[0u8; 16][..], &0xFFFF_FF00u32.to_le_bytes()[..], b"m"].concat();
        index.extend_from_slice(&(body.len() as u64).to_le_bytes());
        index.extend_from_slice(&body);
        let info = info_from("index.mcap", &bag_of(&index)[..]).unwrap();
        assert!(info.topics.is_empty());
        let mut channel = vec![0x04u8];
        let body = [
            &[1u8, 0, 0, 0][..],
            &0xFFFF_FFF0u32.to_le_bytes()[..],
            b"/t",
        ]
        .concat();
        channel.extend_from_slice(&(body.len() as u64).to_le_bytes());
        channel.extend_from_slice(&body);
        let e = info_from("channel.mcap", &bag_of(&channel)[..]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "channel.mcap: not a valid MCAP file: a Channel record: its topic runs past the record"
        );
    }
}

//! Reading a ROS 2 bag against reading the same samples from CSV (`docs/benchmarks.md`, "ROS 2
//! bags"):
//!
//! ```text
//! cargo run --release -p copzmp-bench --example mcap_vs_csv -- write DIR SECONDS [CAMERA_BYTES]
//! cargo run --release -p copzmp-bench --example mcap_vs_csv -- time DIR [ROUNDS]
//! cargo run --release -p copzmp-bench --example mcap_vs_csv -- read DIR BAG   (peak RSS probe)
//! ```
//!
//! `write` makes, for a 30-joint random model (`model::sample::random_model`, floating base),
//! SECONDS of 1 kHz data: `bag.mcap` (JointState of 30 joints with velocities, PoseStamped base,
//! two WrenchStamped; zstd chunks) and `bag_none.mcap` (the same, uncompressed), and the same
//! samples as `motion.csv` (time, base pose, joints, joint velocities) and `ft.csv`. With
//! CAMERA_BYTES it also writes `camera.mcap`: the same topics plus a 30 Hz `/camera/image_raw`
//! topic of CAMERA_BYTES-byte messages (uncompressed, as cameras are recorded).
//! `time` reads each form ROUNDS times, alternating, and prints the medians: CSV (two tables and
//! the motion) against the bag (topics decoded, resampled onto the joint-state stamps, the
//! motion). `read` reads one bag and prints the process's peak resident memory.
use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;
use std::time::Instant;

use copzmp::algorithms::differentiate::Scheme;
use copzmp::io::mcap::{
    read_topics, wrench_table, GapLimit, MotionTopics, Series, TimeSource, TopicRequest, Want,
};
use copzmp::io::motion::Motion;
use copzmp::io::table::Table;
use copzmp::model::{sample, BaseJoint, Model};

const JOINTS: usize = 31; // bodies: the root and 30 jointed bodies
const START_NS: i64 = 1_765_000_000_000_000_000;

type Res<T> = Result<T, Box<dyn std::error::Error>>;

fn model() -> Model {
    sample::random_model(7, JOINTS, BaseJoint::Floating)
}

struct Cdr(Vec<u8>);
impl Cdr {
    fn new() -> Self {
        Cdr(vec![0, 1, 0, 0])
    }
    fn align(&mut self, n: usize) {
        while (self.0.len() - 4).rem_euclid(n) != 0 {
            self.0.push(0);
        }
    }
    fn u32(&mut self, v: u32) {
        self.align(4);
        self.0.extend(v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.align(8);
        self.0.extend(v.to_le_bytes());
    }
    fn string(&mut self, s: &str) {
        self.u32(s.len() as u32 + 1);
        self.0.extend(s.as_bytes());
        self.0.push(0);
    }
    fn header(&mut self, ns: i64, frame: &str) {
        self.u32((ns / 1_000_000_000) as u32);
        self.u32((ns % 1_000_000_000) as u32);
        self.string(frame);
    }
}

/// The sample at step `i` (1 ms): smooth, distinct per joint.
fn q(i: usize, j: usize) -> (f64, f64) {
    let t = i as f64 * 1e-3;
    let w = 1.0 + 0.1 * j as f64;
    (0.3 * (w * t).sin(), 0.3 * w * (w * t).cos())
}

fn write(dir: &Path, seconds: f64, camera: Option<usize>) -> Res<()> {
    std::fs::create_dir_all(dir)?;
    let m = model();
    let names: Vec<String> = m.joint_names().map(str::to_owned).collect();
    let n = (seconds * 1000.0).round() as usize + 1;
    // CSV.
    let mut motion = BufWriter::new(File::create(dir.join("motion.csv"))?);
    let mut header = vec!["time".to_owned()];
    header.extend(
        ["x", "y", "z", "qw", "qx", "qy", "qz"]
            .iter()
            .map(|c| format!("base.{c}")),
    );
    header.extend(names.iter().cloned());
    header.extend(names.iter().map(|n| format!("{n}.v")));
    writeln!(motion, "{}", header.join(","))?;
    let mut ft = BufWriter::new(File::create(dir.join("ft.csv"))?);
    writeln!(
        ft,
        "time,l.fx,l.fy,l.fz,l.tx,l.ty,l.tz,r.fx,r.fy,r.fz,r.tx,r.ty,r.tz"
    )?;
    let mut row = String::new();
    for i in 0..n {
        use std::fmt::Write as _;
        row.clear();
        let t = i as f64 * 1e-3;
        write!(row, "{t},0.01,0.0,{},1,0,0,0", 0.9 + 0.01 * t.sin())?;
        for j in 0..names.len() {
            write!(row, ",{}", q(i, j).0)?;
        }
        for j in 0..names.len() {
            write!(row, ",{}", q(i, j).1)?;
        }
        writeln!(motion, "{row}")?;
        let f = 300.0 + 10.0 * t.sin();
        writeln!(ft, "{t},1,2,{f},0.1,0.2,0.3,1,2,{f},0.1,0.2,0.3")?;
    }
    motion.flush()?;
    ft.flush()?;
    // Bags.
    let mut outputs = vec![
        ("bag.mcap", Some(mcap::Compression::Zstd), false),
        ("bag_none.mcap", None, false),
    ];
    if camera.is_some() {
        outputs.push(("camera.mcap", None, true));
    }
    for (file, compression, with_camera) in outputs {
        let mut w = mcap::WriteOptions::new()
            .compression(compression)
            .profile("ros2")
            .create(BufWriter::new(File::create(dir.join(file))?))?;
        let meta = BTreeMap::new();
        let s_js = w.add_schema("sensor_msgs/msg/JointState", "ros2msg", b"")?;
        let s_pose = w.add_schema("geometry_msgs/msg/PoseStamped", "ros2msg", b"")?;
        let s_ft = w.add_schema("geometry_msgs/msg/WrenchStamped", "ros2msg", b"")?;
        let s_img = w.add_schema("sensor_msgs/msg/Image", "ros2msg", b"")?;
        let c_js = w.add_channel(s_js, "/joint_states", "cdr", &meta)?;
        let c_pose = w.add_channel(s_pose, "/base_pose", "cdr", &meta)?;
        let c_l = w.add_channel(s_ft, "/l_ft", "cdr", &meta)?;
        let c_r = w.add_channel(s_ft, "/r_ft", "cdr", &meta)?;
        let c_img = w.add_channel(s_img, "/camera/image_raw", "cdr", &meta)?;
        let image = vec![0x5au8; camera.unwrap_or(0)];
        let mut seq = 0u32;
        let mut put = |w: &mut mcap::Writer<_>, ch: u16, ns: i64, data: &[u8]| -> Res<()> {
            seq += 1;
            let h = mcap::records::MessageHeader {
                channel_id: ch,
                sequence: seq,
                log_time: ns as u64,
                publish_time: ns as u64,
            };
            w.write_to_known_channel(&h, data)?;
            Ok(())
        };
        for i in 0..n {
            let ns = START_NS + i as i64 * 1_000_000;
            let t = i as f64 * 1e-3;
            let mut c = Cdr::new();
            c.header(ns, "");
            c.u32(names.len() as u32);
            for name in &names {
                c.string(name);
            }
            c.u32(names.len() as u32);
            for j in 0..names.len() {
                c.f64(q(i, j).0);
            }
            c.u32(names.len() as u32);
            for j in 0..names.len() {
                c.f64(q(i, j).1);
            }
            c.u32(0);
            put(&mut w, c_js, ns, &c.0)?;
            let mut c = Cdr::new();
            c.header(ns, "world");
            for v in [0.01, 0.0, 0.9 + 0.01 * t.sin(), 0.0, 0.0, 0.0, 1.0] {
                c.f64(v);
            }
            put(&mut w, c_pose, ns, &c.0)?;
            for ch in [c_l, c_r] {
                let mut c = Cdr::new();
                c.header(ns, "sensor");
                for v in [1.0, 2.0, 300.0 + 10.0 * t.sin(), 0.1, 0.2, 0.3] {
                    c.f64(v);
                }
                put(&mut w, ch, ns, &c.0)?;
            }
            if with_camera && i % 33 == 0 {
                put(&mut w, c_img, ns, &image)?;
            }
        }
        w.finish()?;
    }
    Ok(())
}

fn read_csv(dir: &Path, m: &Model) -> Res<(usize, usize)> {
    let table = Table::read_csv(&dir.join("motion.csv"))?;
    let motion = Motion::from_table(m, &table, Scheme::CentralDifference)?;
    let ft = Table::read_csv(&dir.join("ft.csv"))?;
    Ok((motion.len(), ft.rows()))
}

fn read_bag(path: &Path, m: &Model) -> Res<(usize, usize)> {
    let topics = MotionTopics::new("/joint_states", Some("/base_pose".into()));
    let extra = [
        TopicRequest::new("/l_ft", Want::Wrench),
        TopicRequest::new("/r_ft", Want::Wrench),
    ];
    let bag = read_topics(path, &topics.requests(m, &extra), TimeSource::HeaderStamp)?;
    let timeline = topics.timeline(&bag)?;
    let (motion, _) = topics.motion(m, &bag, &timeline, Scheme::CentralDifference)?;
    let mut rows = 0;
    for (topic, prefix) in [("/l_ft", "l"), ("/r_ft", "r")] {
        let Some(Series::Wrenches(s)) = bag.get(topic) else {
            return Err("wrench topic".into());
        };
        rows = wrench_table(&bag.file, topic, s, prefix, &timeline, GapLimit::default())?.rows();
    }
    Ok((motion.len(), rows))
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn peak_rss_kib() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse().ok())
        })
        .unwrap_or(0)
}

fn main() -> Res<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage =
        "usage: mcap_vs_csv write DIR SECONDS [CAMERA_BYTES] | time DIR [ROUNDS] | read DIR BAG";
    let dir = Path::new(args.get(1).ok_or(usage)?);
    match args.first().map(String::as_str) {
        Some("write") => {
            let seconds: f64 = args.get(2).ok_or(usage)?.parse()?;
            let camera = args.get(3).map(|s| s.parse()).transpose()?;
            write(dir, seconds, camera)
        }
        Some("time") => {
            let rounds: usize = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(5);
            let m = model();
            let (mut csv, mut zstd, mut none) = (vec![], vec![], vec![]);
            for _ in 0..rounds.max(1) {
                let t = Instant::now();
                let a = read_csv(dir, &m)?;
                csv.push(t.elapsed().as_secs_f64());
                let t = Instant::now();
                let b = read_bag(&dir.join("bag.mcap"), &m)?;
                zstd.push(t.elapsed().as_secs_f64());
                let t = Instant::now();
                let c = read_bag(&dir.join("bag_none.mcap"), &m)?;
                none.push(t.elapsed().as_secs_f64());
                assert_eq!(a, b, "same samples");
                assert_eq!(b, c, "same samples");
            }
            println!("csv {:.3} s", median(csv));
            println!("mcap_zstd {:.3} s", median(zstd));
            println!("mcap_uncompressed {:.3} s", median(none));
            Ok(())
        }
        Some("read") => {
            let bag = dir.join(args.get(2).ok_or(usage)?);
            let m = model();
            let t = Instant::now();
            let (n, _) = read_bag(&bag, &m)?;
            println!(
                "{}: {n} samples in {:.3} s, peak RSS {} MiB",
                bag.display(),
                t.elapsed().as_secs_f64(),
                peak_rss_kib() / 1024
            );
            Ok(())
        }
        _ => Err(usage.into()),
    }
}

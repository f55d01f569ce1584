//! `copzmp zmp`: the model ZMP of a URDF robot or a segment model over a motion file. Argument
//! parsing and printing only: the computation is `copzmp::algorithms::zmp_series`.

use std::path::PathBuf;

use anyhow::{bail, Context};
use copzmp::algorithms::differentiate::Scheme;
use copzmp::algorithms::zmp_series::{zmp_series, zmp_series_of_segments, ZmpOptions, ZmpSample};
use copzmp::balance::DEFAULT_MIN_NORMAL_FORCE;
use copzmp::io::lowpass::is_quaternion_column;
use copzmp::io::mcap::{read_motion, GapLimit, MotionTopics, TimeSource};
use copzmp::io::motion::{mujoco_vectors_to_named, Motion};
use copzmp::io::robot::load_robot;
use copzmp::io::segments::{read_segment_model, segment_motion_from_table};
use copzmp::io::table::Table;
use copzmp::io::zmp_csv::write_zmp_csv;
use copzmp::model::{BaseJoint, Model, UrdfOptions};
use copzmp::spatial::{Plane, Point3, Vec3};

const EXAMPLES: &str = "\
Examples:
  copzmp zmp --model robot.urdf --motion motion.csv -o zmp.csv
  copzmp zmp --model humanoid.xml --motion qpos.csv -o zmp.csv   (MJCF; MuJoCo's qpos/qvel/qacc)
  copzmp zmp --model arm.urdf --fixed-base --motion arm.csv --plane 0,0,0.1,0,0,1 -o zmp.csv
  copzmp zmp --segments segments.toml --motion capture.csv --differentiate savgol:21:3 -o zmp.csv
  copzmp zmp --model robot.urdf --motion run.mcap --joint-states /joint_states --base-pose /odom -o zmp.csv
  copzmp zmp --segments segments.toml --motion capture.csv --lowpass 6 -o zmp.csv

Output columns (docs/formats.md, \"ZMP output\"): time, mass, com.x..z, com_acc.x..z, dhg.x..z,
zmp.x..z, status (`ok`, or why the ZMP is undefined, e.g. `no_contact`: its cells are then empty).";

/// Arguments of `copzmp zmp`.
#[derive(clap::Args, Debug)]
#[command(after_help = EXAMPLES)]
#[command(group = clap::ArgGroup::new("body").required(true).args(["model", "segments"]))]
pub struct Args {
    /// URDF or MJCF (MuJoCo XML, told by its `<mujoco>` root) of the robot (with `--motion` a
    /// motion file: base pose and joint columns, or MuJoCo's `qpos*`, `qvel*`, `qacc*`).
    #[arg(long, value_name = "URDF|MJCF")]
    model: Option<PathBuf>,
    /// Segment file (TOML; with `--motion` a segment motion file).
    #[arg(long, value_name = "TOML")]
    segments: Option<PathBuf>,
    /// Motion CSV (docs/formats.md), or a ROS 2 bag (`.mcap`, with `--joint-states` and, for a
    /// floating base, `--base-pose`).
    #[arg(long, value_name = "CSV|MCAP")]
    motion: PathBuf,
    /// Bag: the sensor_msgs/msg/JointState topic; its stamps are the output's instants.
    #[arg(long, value_name = "TOPIC")]
    joint_states: Option<String>,
    /// Bag: the floating base's topic (PoseStamped, Odometry, TransformStamped or TFMessage).
    #[arg(long, value_name = "TOPIC")]
    base_pose: Option<String>,
    /// Bag, a tf2_msgs/msg/TFMessage base topic: the child frame (default: the root link).
    #[arg(long, value_name = "FRAME")]
    base_frame: Option<String>,
    /// Bag: place messages at their log time instead of header.stamp.
    #[arg(long)]
    log_time: bool,
    /// Bag: resample onto this rate (Hz) instead of the joint-state stamps.
    #[arg(long, value_name = "HZ")]
    rate: Option<f64>,
    /// Bag: longest gap between two messages of a topic that is interpolated, s (default: 3
    /// times the topic's median interval).
    #[arg(long, value_name = "S")]
    max_gap: Option<f64>,
    /// Ground plane: a point and a normal, world frame, m: `ox,oy,oz,nx,ny,nz`.
    #[arg(long, value_name = "OX,OY,OZ,NX,NY,NZ", default_value = "0,0,0,0,0,1")]
    plane: String,
    /// The robot's root link is fixed to the world (the `base.*` columns are ignored).
    #[arg(long, requires = "model")]
    fixed_base: bool,
    /// Refuse a URDF whose inertias are physically doubtful (a negative principal moment, the
    /// triangle inequality broken) instead of loading it with one warning per link.
    #[arg(long, requires = "model")]
    strict_inertia: bool,
    /// N: below this normal force the ZMP is undefined (status `no_contact`).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_MIN_NORMAL_FORCE)]
    min_normal_force: f64,
    /// How absent velocities and accelerations are computed: `central` or
    /// `savgol:WINDOW:ORDER` (Savitzky–Golay, for noisy capture data).
    #[arg(long, value_name = "SCHEME", default_value = "central")]
    differentiate: String,
    /// Zero-lag Butterworth low-pass of the motion columns before differentiation, cut-off in
    /// Hz (double pass, Winter's correction; quaternion columns are left as they are). The time
    /// base must be uniform.
    #[arg(long, value_name = "HZ")]
    lowpass: Option<f64>,
    /// Order of each pass of --lowpass.
    #[arg(long, value_name = "N", default_value_t = copzmp::algorithms::lowpass::DEFAULT_ORDER, requires = "lowpass")]
    lowpass_order: usize,
    /// Output CSV (written atomically).
    #[arg(short = 'o', long = "output", value_name = "CSV")]
    output: PathBuf,
}

fn parse_plane(text: &str) -> anyhow::Result<Plane> {
    let values: Vec<f64> = text
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .with_context(|| format!("--plane `{text}`: expected six numbers ox,oy,oz,nx,ny,nz"))?;
    let [ox, oy, oz, nx, ny, nz] = values[..] else {
        bail!(
            "--plane `{text}`: expected six numbers ox,oy,oz,nx,ny,nz, got {}",
            values.len()
        );
    };
    Plane::new(Point3::new(ox, oy, oz), Vec3::new(nx, ny, nz))
        .with_context(|| format!("--plane `{text}`"))
}

fn is_mcap(path: &std::path::Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("mcap"))
}

fn read_bag_motion(model: &Model, args: &Args, scheme: Scheme) -> anyhow::Result<Motion> {
    let joint_states = args
        .joint_states
        .clone()
        .context("a bag --motion needs --joint-states TOPIC (see `copzmp mcap --info FILE`)")?;
    if model.base() == BaseJoint::Floating && args.base_pose.is_none() {
        bail!("a bag --motion with a floating base needs --base-pose TOPIC (or --fixed-base)");
    }
    let mut topics = MotionTopics::new(joint_states, args.base_pose.clone());
    topics.base_frame = args.base_frame.clone();
    topics.rate = args.rate;
    if args.log_time {
        topics.time = TimeSource::LogTime;
    }
    if let Some(g) = args.max_gap {
        anyhow::ensure!(
            g.is_finite() && g >= 0.0,
            "--max-gap {g}: expected seconds >= 0"
        );
        topics.gap = GapLimit::Seconds(g);
    }
    let (motion, provenance) = read_motion(&args.motion, model, &topics, scheme)
        .context("reading the motion from the bag")?;
    for w in &provenance.warnings {
        eprintln!("warning: {w}");
    }
    eprintln!(
        "{}: {} samples from `{}`, time 0 = stamp {} ns",
        args.motion.display(),
        motion.len(),
        topics.joint_states,
        provenance.start_ns
    );
    Ok(motion)
}

/// The motion file as a table, low-pass filtered when `--lowpass` is given (quaternion
/// components excepted: a motion in MuJoCo's `qpos`/`qvel`/`qacc` vectors of `model` is first
/// rewritten with named columns, so its quaternions can be told apart).
fn read_motion_table(args: &Args, model: Option<&Model>) -> anyhow::Result<Table> {
    let mut table = Table::read_csv(&args.motion).context("reading the motion file")?;
    if let Some(hz) = args.lowpass {
        if let (Some(model), true) = (model, table.index_of("qpos0").is_some()) {
            table = mujoco_vectors_to_named(model, &table).context("reading the motion file")?;
        }
        table
            .lowpass_columns("time", args.lowpass_order, hz, is_quaternion_column)
            .with_context(|| format!("--lowpass {hz}"))?;
    }
    Ok(table)
}

/// Runs `copzmp zmp`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let scheme = Scheme::parse(&args.differentiate).context("--differentiate")?;
    if !(args.min_normal_force.is_finite() && args.min_normal_force >= 0.0) {
        bail!(
            "--min-normal-force {}: expected a finite value ≥ 0 N",
            args.min_normal_force
        );
    }
    let options = ZmpOptions {
        plane: parse_plane(&args.plane)?,
        min_normal_force: args.min_normal_force,
        ..ZmpOptions::default()
    };
    let series: Vec<ZmpSample> = if let Some(urdf) = &args.model {
        let base = if args.fixed_base {
            BaseJoint::Fixed
        } else {
            BaseJoint::Floating
        };
        let urdf_options = UrdfOptions::with_base(base).strict_inertia(args.strict_inertia);
        // The error names the file (and line): the context does not repeat it.
        let robot = load_robot(urdf, &urdf_options).context("reading the model")?;
        for warning in robot.model.warnings() {
            eprintln!("warning: {warning}");
        }
        for note in &robot.notes {
            eprintln!("{}: note: {note}", urdf.display());
        }
        let model = robot.model;
        let motion = if is_mcap(&args.motion) {
            if args.lowpass.is_some() {
                bail!("--lowpass filters CSV motion columns; a bag --motion is resampled, not filtered (filter the bag's topics, or export them to CSV)");
            }
            read_bag_motion(&model, &args, scheme)?
        } else {
            let table = read_motion_table(&args, Some(&model))?;
            Motion::from_table(&model, &table, scheme).context("reading the motion file")?
        };
        zmp_series(&model, &motion, &options).context("computing the ZMP")?
    } else if let Some(toml) = &args.segments {
        let model = read_segment_model(toml).context("reading the segment file")?;
        let table = read_motion_table(&args, None)?;
        let motion = segment_motion_from_table(&model, &table, scheme)
            .context("reading the segment motion file")?;
        zmp_series_of_segments(&model, &motion, &options).context("computing the ZMP")?
    } else {
        bail!("give --model URDF|MJCF or --segments TOML");
    };
    copzmp::io::atomic::write_atomically(&args.output, |w| write_zmp_csv(w, &series))
        .with_context(|| format!("writing {}", args.output.display()))?;
    let undefined = series.iter().filter(|s| s.zmp.is_err()).count();
    eprintln!(
        "{}: {} samples, ZMP undefined for {undefined}",
        args.output.display(),
        series.len()
    );
    Ok(())
}

//! `copzmp zmp`: the model ZMP of a URDF robot or a segment model over a motion file. Argument
//! parsing and printing only: the computation is `copzmp::algorithms::zmp_series`.

use std::path::PathBuf;

use anyhow::{bail, Context};
use copzmp::algorithms::differentiate::Scheme;
use copzmp::algorithms::zmp_series::{zmp_series, zmp_series_of_segments, ZmpOptions, ZmpSample};
use copzmp::balance::DEFAULT_MIN_NORMAL_FORCE;
use copzmp::io::motion::Motion;
use copzmp::io::segments::{read_segment_model, read_segment_motion};
use copzmp::io::zmp_csv::write_zmp_csv;
use copzmp::model::{BaseJoint, Model, UrdfOptions};
use copzmp::spatial::{Plane, Point3, Vec3};

const EXAMPLES: &str = "\
Examples:
  copzmp zmp --model robot.urdf --motion motion.csv -o zmp.csv
  copzmp zmp --model arm.urdf --fixed-base --motion arm.csv --plane 0,0,0.1,0,0,1 -o zmp.csv
  copzmp zmp --segments segments.toml --motion capture.csv --differentiate savgol:21:3 -o zmp.csv

Output columns (docs/formats.md, \"ZMP output\"): time, mass, com.x..z, com_acc.x..z, dhg.x..z,
zmp.x..z, status (`ok`, or why the ZMP is undefined, e.g. `no_contact`: its cells are then empty).";

/// Arguments of `copzmp zmp`.
#[derive(clap::Args, Debug)]
#[command(after_help = EXAMPLES)]
#[command(group = clap::ArgGroup::new("body").required(true).args(["model", "segments"]))]
pub struct Args {
    /// URDF of the robot (with `--motion` a motion file: base pose and joint columns).
    #[arg(long, value_name = "URDF")]
    model: Option<PathBuf>,
    /// Segment file (TOML; with `--motion` a segment motion file).
    #[arg(long, value_name = "TOML")]
    segments: Option<PathBuf>,
    /// Motion CSV (docs/formats.md).
    #[arg(long, value_name = "CSV")]
    motion: PathBuf,
    /// Ground plane: a point and a normal, world frame, m: `ox,oy,oz,nx,ny,nz`.
    #[arg(long, value_name = "OX,OY,OZ,NX,NY,NZ", default_value = "0,0,0,0,0,1")]
    plane: String,
    /// The robot's root link is fixed to the world (the `base.*` columns are ignored).
    #[arg(long, requires = "model")]
    fixed_base: bool,
    /// N: below this normal force the ZMP is undefined (status `no_contact`).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_MIN_NORMAL_FORCE)]
    min_normal_force: f64,
    /// How absent velocities and accelerations are computed: `central` or
    /// `savgol:WINDOW:ORDER` (Savitzky–Golay, for noisy capture data).
    #[arg(long, value_name = "SCHEME", default_value = "central")]
    differentiate: String,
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
        let model = Model::from_urdf_file_with(urdf, &UrdfOptions::with_base(base))
            .with_context(|| format!("reading the model {}", urdf.display()))?;
        let motion =
            Motion::read_csv(&model, &args.motion, scheme).context("reading the motion file")?;
        zmp_series(&model, &motion, &options).context("computing the ZMP")?
    } else if let Some(toml) = &args.segments {
        let model = read_segment_model(toml).context("reading the segment file")?;
        let motion = read_segment_motion(&model, &args.motion, scheme)
            .context("reading the segment motion file")?;
        zmp_series_of_segments(&model, &motion, &options).context("computing the ZMP")?
    } else {
        bail!("give --model URDF or --segments TOML");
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

//! `copzmp c3d`: force plates of a C3D file. Thin: reading and computing are in
//! `copzmp::io::c3d`.

use std::io::Write;
use std::path::PathBuf;

use anyhow::Context;
use copzmp::io::c3d::{
    length_unit_of, write_plate_csv, C3d, C3dWarning, LengthUnit, PlateOptions, PlateSign,
};

/// Arguments of `copzmp c3d`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  copzmp c3d walk.c3d -o walk_plates.csv     per-plate wrench, CoP, free moment and combined CoP
  copzmp c3d --info walk.c3d                 points, analog channels, plates, events, warnings
  copzmp c3d --plate-sign action old.c3d     a file whose plates store the force on the plate

Warnings (what the reader read on despite, see docs/formats.md) go to standard error.

Output columns (SI, lab frame) are described in docs/formats.md, \"C3D force plates\".")]
pub struct Args {
    /// The C3D file.
    file: PathBuf,
    /// Print what the file holds (plates, types, rates, units, channels) instead of the series.
    #[arg(long)]
    info: bool,
    /// Output CSV (default: standard output).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Normal force below which a plate counts as unloaded, N.
    #[arg(long, default_value_t = copzmp::contact::force_plate::DEFAULT_PLATE_THRESHOLD)]
    threshold: f64,
    /// Subtract each plate channel's mean over the FORCE_PLATFORM:ZERO frames.
    #[arg(long)]
    zero_baseline: bool,
    /// Which way the stored plate forces point: auto (detect per plate, default), reaction (on
    /// the subject, the C3D convention) or action (on the plate: flip).
    #[arg(long, default_value = "auto", value_parser = parse_sign)]
    plate_sign: PlateSign,
    /// Length unit of the plate geometry (mm, cm, m, in, ...), whatever POINT:UNITS says
    /// (default: POINT:UNITS, inferred from the plate size when absent).
    #[arg(long, value_parser = parse_unit)]
    length_unit: Option<f64>,
    /// Do not apply the type-3 COP correction polynomial FORCE_PLATFORM:FPCOPPOLY.
    #[arg(long)]
    no_cop_polynomial: bool,
}

fn parse_sign(s: &str) -> Result<PlateSign, String> {
    PlateSign::parse(s).ok_or_else(|| format!("`{s}`: expected auto, reaction or action"))
}

fn parse_unit(s: &str) -> Result<f64, String> {
    length_unit_of(s).ok_or_else(|| format!("`{s}`: expected mm, cm, dm, m, in or ft"))
}

fn print_warnings(name: &str, warnings: &[C3dWarning]) {
    let mut e = std::io::stderr().lock();
    for w in warnings {
        let _ = writeln!(e, "warning: {name}: {w}");
    }
}

/// Runs `copzmp c3d`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let name = args.file.display().to_string();
    let file = C3d::read(&args.file).with_context(|| format!("reading the C3D file {name}"))?;
    anyhow::ensure!(
        args.threshold.is_finite() && args.threshold >= 0.0,
        "--threshold must be a finite number of newtons >= 0, got {}",
        args.threshold
    );
    let options = PlateOptions {
        threshold: args.threshold,
        zero_baseline: args.zero_baseline,
        sign: args.plate_sign,
        length_unit: args
            .length_unit
            .map(LengthUnit::Fixed)
            .unwrap_or(LengthUnit::Auto),
        cop_polynomial: !args.no_cop_polynomial,
        ..PlateOptions::default()
    };
    if args.info {
        return print_info(&name, &file, &options);
    }
    let series = match file.force_plate_series(&options) {
        Ok(s) => s,
        Err(e) => {
            print_warnings(&name, &file.warnings);
            return Err(e).with_context(|| format!("computing the force plates of {name}"));
        }
    };
    print_warnings(&name, &series.warnings);
    anyhow::ensure!(
        !series.plates.is_empty(),
        "{name} has no force plate (FORCE_PLATFORM:USED is 0 or absent); `copzmp c3d --info` describes what it holds"
    );
    match &args.output {
        Some(out) => {
            // Atomic: a failure mid-write leaves no truncated file under the final name.
            copzmp::io::atomic::write_atomically(out, |w| write_plate_csv(&series, w))
                .with_context(|| format!("writing {}", out.display()))?;
        }
        None => {
            let stdout = std::io::stdout();
            let mut w = std::io::BufWriter::new(stdout.lock());
            write_plate_csv(&series, &mut w)
                .and_then(|_| w.flush())
                .context("writing to standard output")?;
        }
    }
    Ok(())
}

fn print_info(name: &str, f: &C3d, options: &PlateOptions) -> anyhow::Result<()> {
    let mut o = std::io::stdout().lock();
    writeln!(o, "{name}")?;
    writeln!(
        o,
        "  processor {}, {} storage",
        f.processor.name(),
        if f.header.scale < 0.0 {
            "float"
        } else {
            "integer"
        }
    )?;
    writeln!(
        o,
        "  {} frames at {} Hz (header frames {}..{}), {} points in {:?}",
        f.frame_count,
        f.frame_rate,
        f.header.first_frame,
        f.header.last_frame,
        f.points.count,
        f.points.units
    )?;
    if !f.points.labels.is_empty() {
        let shown: Vec<&str> = f
            .points
            .labels
            .iter()
            .take(f.points.count.min(40))
            .map(String::as_str)
            .collect();
        let more = f.points.count.saturating_sub(shown.len());
        writeln!(
            o,
            "    points: {}{}",
            shown.join(" "),
            if more > 0 {
                format!(" (+{more})")
            } else {
                String::new()
            }
        )?;
    }
    writeln!(
        o,
        "  {} analog channels at {} Hz ({} samples per frame)",
        f.analog.channel_count, f.analog.rate, f.analog.samples_per_frame
    )?;
    for c in 0..f.analog.channel_count {
        let label = f.analog.labels.get(c).map(String::as_str).unwrap_or("");
        let unit = f.analog.units.get(c).map(String::as_str).unwrap_or("");
        writeln!(o, "    ch{:<3} {label:<12} {unit}", c + 1)?;
    }
    let mut warnings = f.warnings.clone();
    match f.force_plates(options) {
        Ok(set) => {
            writeln!(o, "  {} force plates", set.plates.len())?;
            // The series decides the sign of each plate (from its data).
            let flipped: Vec<bool> = match f.force_plate_series(options) {
                Ok(series) => {
                    warnings = series.warnings.clone();
                    series.plates.iter().map(|p| p.flipped).collect()
                }
                Err(e) => {
                    warnings.extend(set.warnings.iter().cloned());
                    writeln!(o, "    (no series: {e})")?;
                    vec![false; set.plates.len()]
                }
            };
            for (p, flip) in set.plates.iter().zip(flipped) {
                match &p.plate {
                    Ok(plate) => {
                        let c = plate.surface.point;
                        let n = plate.surface.normal;
                        let chans: Vec<String> =
                            p.channels.iter().map(|c| (c + 1).to_string()).collect();
                        writeln!(
                            o,
                            "    fp{}: type {}, channels {}, centre ({:.4}, {:.4}, {:.4}) m, normal ({:.3}, {:.3}, {:.3}){}{}",
                            p.number,
                            plate.kind.c3d_type(),
                            chans.join(" "),
                            c.x, c.y, c.z, n.x, n.y, n.z,
                            if plate.cop_polynomial.is_some() { ", FPCOPPOLY applied" } else { "" },
                            if flip { ", sign flipped (force on the plate)" } else { "" },
                        )?;
                    }
                    Err(status) => writeln!(
                        o,
                        "    fp{}: type {}, {} ({status})",
                        p.number,
                        p.plate_type,
                        status.code()
                    )?,
                }
            }
        }
        Err(e) => {
            warnings = f.warnings.clone();
            writeln!(o, "  force plates: {e}")?
        }
    }
    let events = events(f);
    writeln!(o, "  {} events", events.len())?;
    for (label, context, t) in &events {
        writeln!(o, "    {t:.4} s  {context} {label}")?;
    }
    writeln!(o, "  {} warnings", warnings.len())?;
    for w in &warnings {
        writeln!(o, "    {}: {w}", w.code())?;
    }
    Ok(())
}

/// `EVENT:LABELS`, `EVENT:CONTEXTS` and `EVENT:TIMES` (minutes and seconds per event), as many as
/// `EVENT:USED` and the parameters hold.
fn events(f: &C3d) -> Vec<(String, String, f64)> {
    let p = &f.parameters;
    let used = p
        .get("EVENT", "USED")
        .and_then(|u| u.integers())
        .and_then(|v| v.first().copied())
        .unwrap_or(0)
        .max(0) as usize;
    let times = p
        .get("EVENT", "TIMES")
        .and_then(|t| t.numbers())
        .unwrap_or_default();
    let labels = p
        .get("EVENT", "LABELS")
        .and_then(|t| t.strings())
        .unwrap_or_default();
    let contexts = p
        .get("EVENT", "CONTEXTS")
        .and_then(|t| t.strings())
        .unwrap_or_default();
    (0..used.min(times.len() / 2))
        .map(|i| {
            (
                labels.get(i).cloned().unwrap_or_default(),
                contexts.get(i).cloned().unwrap_or_default(),
                times[2 * i] * 60.0 + times[2 * i + 1],
            )
        })
        .collect()
}

//! `copzmp c3d`: force plates of a C3D file. Thin: reading and computing are in
//! `copzmp::io::c3d`.

use std::io::Write;
use std::path::PathBuf;

use anyhow::Context;
use copzmp::algorithms::gait_events::{EventOptions, GaitEvent};
use copzmp::io::c3d::{
    length_unit_of, write_events_csv, write_plate_csv, C3d, C3dWarning, LengthUnit, PlateOptions,
    PlateSign, LAB_MATCH_WINDOW,
};
use copzmp::io::opensim::{write_trc, ExternalLoads, OpenSimAxes};

/// Arguments of `copzmp c3d`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  copzmp c3d walk.c3d -o walk_plates.csv     per-plate wrench, CoP, free moment and combined CoP
  copzmp c3d --info walk.c3d                 points, analog channels, plates, events, warnings
  copzmp c3d --plate-sign action old.c3d     a file whose plates store the force on the plate
  copzmp c3d walk.c3d --events events.csv    foot strikes and foot offs per plate, beside the lab's
  copzmp c3d walk.c3d --lowpass 20 --mot walk_grf.mot --opensim-axes --trc walk.trc
                                             zero-lag 20 Hz plates, OpenSim ground reactions, markers

Warnings (what the reader read on despite, see docs/formats.md) go to standard error.

Output columns (SI, lab frame) are described in docs/formats.md, \"C3D force plates\", \"Gait
events\" and \"OpenSim files\".")]
pub struct Args {
    /// The C3D file.
    file: PathBuf,
    /// Print what the file holds (plates, types, rates, units, channels) instead of the series.
    #[arg(long)]
    info: bool,
    /// Output CSV (default: standard output, unless --events, --mot or --trc is given).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Write the gait events (foot strike, foot off) of every plate to this CSV.
    #[arg(long, value_name = "CSV")]
    events: Option<PathBuf>,
    /// Force above the unloaded level that confirms a contact, N.
    #[arg(long, value_name = "N", default_value_t = EventOptions::default().on_threshold)]
    event_on: f64,
    /// Force above the unloaded level that ends a contact and times both events, N.
    #[arg(long, value_name = "N", default_value_t = EventOptions::default().off_threshold)]
    event_off: f64,
    /// Shortest stance kept, s (shorter loads are spikes).
    #[arg(long, value_name = "S", default_value_t = EventOptions::default().min_stance)]
    min_stance: f64,
    /// Shortest unloaded gap between two stances, s (shorter ones are force dips).
    #[arg(long, value_name = "S", default_value_t = EventOptions::default().min_swing)]
    min_swing: f64,
    /// Zero-lag Butterworth low-pass of the plate channels, cut-off in Hz (double pass, Winter's
    /// correction), before anything is computed.
    #[arg(long, value_name = "HZ")]
    lowpass: Option<f64>,
    /// Order of each pass of --lowpass.
    #[arg(long, value_name = "N", default_value_t = copzmp::algorithms::lowpass::DEFAULT_ORDER, requires = "lowpass")]
    lowpass_order: usize,
    /// Write the plates' ground reactions as an OpenSim external-loads .mot file.
    #[arg(long, value_name = "MOT")]
    mot: Option<PathBuf>,
    /// Rotate --mot and --trc to OpenSim's y-up axes: (x, y, z) -> (x, z, -y).
    #[arg(long)]
    opensim_axes: bool,
    /// Write the 3-D points (markers) as an OpenSim .trc file, in metres.
    #[arg(long, value_name = "TRC")]
    trc: Option<PathBuf>,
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
    let bytes = std::fs::read(&args.file)
        .with_context(|| format!("reading the C3D file: cannot read {name}"))?;
    let mut file =
        C3d::from_bytes(&bytes).with_context(|| format!("reading the C3D file {name}"))?;
    let event_options = EventOptions {
        on_threshold: args.event_on,
        off_threshold: args.event_off,
        min_stance: args.min_stance,
        min_swing: args.min_swing,
        ..EventOptions::default()
    };
    if let Some(hz) = args.lowpass {
        file.lowpass_plate_channels(args.lowpass_order, hz)
            .with_context(|| format!("--lowpass {hz} on {name}"))?;
    }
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
        return print_info(&name, &file, &bytes, &options, &event_options);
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
    if let Some(out) = &args.events {
        let plates = series
            .gait_events(&event_options)
            .context("--event-on/--event-off/--min-stance/--min-swing")?;
        let lab = file.lab_events(&bytes).unwrap_or_else(|e| {
            eprintln!("warning: {name}: lab events not read: {e}");
            Vec::new()
        });
        copzmp::io::atomic::write_atomically(out, |w| write_events_csv(&plates, &lab, w))
            .with_context(|| format!("writing {}", out.display()))?;
        let count: usize = plates.iter().map(|p| p.detection.events.len()).sum();
        eprintln!(
            "{}: {count} events on {} plates",
            out.display(),
            plates.len()
        );
    }
    let axes = if args.opensim_axes {
        OpenSimAxes::YUp
    } else {
        OpenSimAxes::Lab
    };
    if let Some(out) = &args.mot {
        let loads = ExternalLoads::from_plates(&series, axes);
        let stem = out
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "ground_reactions".into());
        copzmp::io::atomic::write_atomically(out, |w| loads.write_mot(&stem, w))
            .with_context(|| format!("writing {}", out.display()))?;
    }
    if let Some(out) = &args.trc {
        let fname = out
            .file_name()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        copzmp::io::atomic::write_atomically(out, |w| {
            write_trc(&file, &fname, axes, w).map_err(std::io::Error::other)
        })
        .with_context(|| format!("writing {}", out.display()))?;
    }
    let to_stdout = args.events.is_none() && args.mot.is_none() && args.trc.is_none();
    match &args.output {
        None if !to_stdout => {}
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

fn print_info(
    name: &str,
    f: &C3d,
    bytes: &[u8],
    options: &PlateOptions,
    event_options: &EventOptions,
) -> anyhow::Result<()> {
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
    writeln!(o, "  {} warnings", warnings.len())?;
    for w in &warnings {
        writeln!(o, "    {}: {w}", w.code())?;
    }
    print_lab_events(&mut o, f, bytes, options, event_options)
}

/// The lab's events, each beside the nearest detected event of the same kind.
fn print_lab_events(
    o: &mut impl Write,
    f: &C3d,
    bytes: &[u8],
    plate_options: &PlateOptions,
    options: &EventOptions,
) -> anyhow::Result<()> {
    let lab = match f.lab_events(bytes) {
        Ok(lab) => lab,
        Err(e) => {
            writeln!(o, "  lab events: {e}")?;
            return Ok(());
        }
    };
    writeln!(o, "  {} lab events", lab.len())?;
    if lab.is_empty() {
        return Ok(());
    }
    let detected: Vec<(usize, GaitEvent)> = f
        .force_plate_series(plate_options)
        .ok()
        .and_then(|s| s.gait_events(options).ok())
        .unwrap_or_default()
        .into_iter()
        .flat_map(|p| p.detection.events.into_iter().map(move |e| (p.plate, e)))
        .collect();
    let events: Vec<GaitEvent> = detected.iter().map(|(_, e)| *e).collect();
    for e in &lab {
        let what = if e.context.is_empty() {
            e.label.clone()
        } else {
            format!("{} {}", e.context, e.label)
        };
        let near = e.kind().and_then(|k| {
            copzmp::algorithms::gait_events::nearest_event(k, e.time, &events, LAB_MATCH_WINDOW)
        });
        match near {
            Some((i, dt)) => writeln!(
                o,
                "    {:>9.4} s  {what:<20} detected fp{} {} at {:.4} s ({:+.1} ms)",
                e.time,
                detected[i].0,
                events[i].kind.code(),
                events[i].time,
                1e3 * dt
            )?,
            None => writeln!(
                o,
                "    {:>9.4} s  {what:<20} (no detected event of this kind within {} ms)",
                e.time,
                1e3 * LAB_MATCH_WINDOW
            )?,
        }
    }
    Ok(())
}

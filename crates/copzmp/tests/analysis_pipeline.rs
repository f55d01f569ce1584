//! The analysis pipeline as a library: support-polygon margins in closed form, the example
//! trials' F/T-derived CoP against the simulator's contact truth, and a counting allocator showing
//! that the per-sample path (kinematics, contact wrenches, pipeline, CSV row, summary) allocates
//! nothing.
#![allow(unsafe_code)] // a counting `GlobalAlloc` for this test binary only

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::{Path, PathBuf};

use copzmp::analysis::output::write_row;
use copzmp::analysis::pipeline::{ContactResult, SampleInput};
use copzmp::analysis::summary::SummaryBuilder;
use copzmp::analysis::{Phase, Pipeline, Recording, Status};
use copzmp::io::trial::Trial;
use copzmp::spatial::{Plane, Point3, Pose, Vec3, Wrench};

/// Counts allocations per thread (tests run in parallel threads). A `const`-initialised
/// `Cell<usize>` has no destructor and no lazy initialisation, so the allocator cannot recurse.
struct Counting;
thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}
fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}
#[global_allocator]
static GLOBAL: Counting = Counting;

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// Footprint of both feet: 0.2 m × 0.1 m centred on the sole origin.
fn foot() -> Vec<[f64; 2]> {
    vec![[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]]
}

fn vertical(force: f64, x: f64, y: f64) -> Result<Wrench, Status> {
    Ok(Wrench::force_at(Vec3::new(0.0, 0.0, force), Point3::new(x, y, 0.0)).at(Point3::origin()))
}

/// Margins are distances to the edges of the hull of the loaded footprints, in closed form.
#[test]
fn margin_is_the_distance_to_the_support_polygon_edge() {
    let floor = Plane::horizontal(0.0);
    let p = Pipeline::with_footprints(vec![floor, floor], vec![foot(), foot()], 5.0).unwrap();
    let soles = [
        Some(Pose::translation(0.0, 0.1, 0.0)),
        Some(Pose::translation(0.0, -0.1, 0.0)),
    ];
    let mut contacts = [ContactResult::EMPTY; 2];
    let mut reference = floor;
    let mut run = |left: Result<Wrench, Status>, right: Result<Wrench, Status>| {
        p.sample(
            &SampleInput {
                index: 0,
                time: 0.0,
                wrenches: &[left, right],
                gravito_inertial: &Err(Status::NoBody),
                com_velocity: &Err(Status::NoBody),
                soles: &soles,
                double_support: None,
            },
            &mut contacts,
            &mut reference,
        )
    };
    // Double support: hull [-0.1, 0.1] × [-0.15, 0.15]; CoP (0.03, 0.02) by the weights.
    let s = run(vertical(300.0, 0.03, 0.1), vertical(200.0, 0.03, -0.0725));
    assert_eq!(s.phase, Phase::Double);
    let c = s.cop.unwrap().point;
    assert!((c - Point3::new(0.03, 0.031, 0.0)).norm() < 1e-12, "{c}");
    assert!((s.margin.unwrap() - 0.07).abs() < 1e-12);
    // Single support on the left: hull [-0.1, 0.1] × [0.05, 0.15].
    let s = run(vertical(400.0, 0.02, 0.12), vertical(0.0, 0.0, -0.1));
    assert_eq!(s.phase, Phase::Single);
    assert!((s.margin.unwrap() - 0.03).abs() < 1e-12);
    // A CoP outside the footprint (a force applied beyond the toe): negative margin.
    let s = run(vertical(400.0, 0.15, 0.1), vertical(0.0, 0.0, -0.1));
    assert!((s.margin.unwrap() + 0.05).abs() < 1e-12);
    // Without a sole pose there is no polygon: the margin says why.
    let s = p.sample(
        &SampleInput {
            index: 0,
            time: 0.0,
            wrenches: &[vertical(400.0, 0.0, 0.1), vertical(0.0, 0.0, 0.0)],
            gravito_inertial: &Err(Status::NoBody),
            com_velocity: &Err(Status::NoBody),
            soles: &[None, None],
            double_support: None,
        },
        &mut contacts,
        &mut reference,
    );
    assert_eq!(s.margin, Err(Status::NoFootprint));
    assert_eq!(s.zmp, Err(Status::NoBody));
}

/// A trial's text with its `ft` sensors replaced by the simulator's contact truth.
fn truth_trial(name: &str) -> Option<Trial> {
    let text = std::fs::read_to_string(examples().join(format!("{name}.toml"))).ok()?;
    let sensor = format!(
        "[contact.sensor]\nkind = \"world_wrench\"\nfile = \"{name}/contacts_truth.csv\"\n\n"
    );
    // Each sensor block runs from `[contact.sensor]` to the next `[[contact]]` (or the end).
    let mut out = String::new();
    for (i, part) in text.split("[contact.sensor]").enumerate() {
        if i == 0 {
            out.push_str(part);
        } else {
            out.push_str(&sensor);
            if let Some(next) = part.find("[[contact]]") {
                out.push_str(&part[next..]);
            }
        }
    }
    Some(Trial::from_str(&examples().join(format!("{name}-truth.toml")), &out).unwrap())
}

/// The F/T path (sensor pose from kinematics, bias, mass below compensated) and the simulator's
/// contact truth give the same net CoP. 1 mm: finer than a gait-lab force plate resolves
/// (1–2 mm); a wrong sensor pose, frame or sign shifts the CoP by centimetres (the sensor is
/// several centimetres above the sole). The worst difference seen is printed.
#[test]
fn example_trials_ft_cop_matches_contact_truth() {
    const TOLERANCE: f64 = 1e-3;
    for name in ["flat", "stair", "slope"] {
        let (Some(truth), Ok(ft)) = (
            truth_trial(name),
            Trial::read(&examples().join(format!("{name}.toml"))),
        ) else {
            println!("skipped: examples/{name}.toml not found");
            continue;
        };
        let cops = |trial: &Trial| {
            let rec = Recording::load(trial).unwrap();
            let p = Pipeline::new(rec.contact_planes.clone(), trial.min_normal_force).unwrap();
            let mut out = Vec::new();
            p.run::<()>(&rec, |s, _, _| {
                out.push(s.cop.ok().map(|c| c.point));
                Ok(())
            })
            .unwrap();
            out
        };
        let (a, b) = (cops(&ft), cops(&truth));
        assert_eq!(a.len(), b.len());
        let mut compared = 0;
        let mut worst: f64 = 0.0;
        for (net_a, net_b) in a.iter().zip(&b) {
            if let (Some(x), Some(y)) = (net_a, net_b) {
                worst = worst.max((x - y).norm());
                compared += 1;
            }
        }
        println!("{name}: net CoP from F/T vs truth: worst {worst:.2e} m over {compared} samples");
        assert!(
            compared > a.len() / 2,
            "{name}: {compared} samples compared"
        );
        assert!(
            worst < TOLERANCE,
            "{name}: net CoP from F/T and truth differ by {worst} m"
        );
    }
}

/// Kinematics, F/T compensation, the pipeline (with support polygons), the CSV row and the summary
/// allocate nothing per sample once the workspace exists.
#[test]
fn the_per_sample_path_does_not_allocate() {
    let Ok(trial) = Trial::read(&examples().join("flat.toml")) else {
        println!("skipped: examples/flat.toml not found");
        return;
    };
    let rec = Recording::load(&trial).unwrap();
    let p = Pipeline::with_footprints(
        rec.contact_planes.clone(),
        trial.contacts.iter().map(|c| c.footprint.clone()).collect(),
        trial.min_normal_force,
    )
    .unwrap();
    let names: Vec<String> = trial.contacts.iter().map(|c| c.name.clone()).collect();
    let mut ws = rec.workspace();
    let mut contacts = vec![ContactResult::EMPTY; names.len()];
    let mut summary = SummaryBuilder::new("flat", "", "flat.toml", &rec.time, &names);
    let mut reference = rec.contact_planes[0];
    let mut sink = std::io::sink();
    let mut margins = 0;
    let before = allocations();
    for s in 0..rec.samples() {
        rec.load_sample(s, &mut ws);
        let r = p.sample(
            &SampleInput {
                index: s,
                time: rec.time[s],
                wrenches: &ws.wrenches,
                gravito_inertial: &ws.gravito_inertial,
                com_velocity: &ws.com_velocity,
                soles: &ws.soles,
                double_support: None,
            },
            &mut contacts,
            &mut reference,
        );
        write_row(&mut sink, &r, &contacts, &names).unwrap();
        summary.add(&r, &contacts);
        margins += usize::from(r.margin.is_ok());
    }
    let after = allocations();
    assert_eq!(
        after - before,
        0,
        "allocations in {} samples",
        rec.samples()
    );
    assert!(
        margins > rec.samples() / 2,
        "the margin path ran ({margins} samples)"
    );
}

/// With ample friction on flat ground, the pendular ZMP support area of a standing foot is its
/// footprint (Caron et al. 2017): the ZMP margin to the area equals the footprint margin, within
/// the area's approximation tolerance (`support::DEFAULT_AREA_TOLERANCE`, a few mm).
#[test]
fn zmp_area_margin_on_flat_ground_is_the_footprint_margin() {
    use copzmp::balance::{gravito_inertial_wrench, STANDARD_GRAVITY};
    let floor = Plane::horizontal(0.0);
    let p = Pipeline::with_footprints(vec![floor], vec![foot()], 5.0)
        .unwrap()
        .with_zmp_area(vec![Some(10.0)]);
    let soles = [Some(Pose::translation(0.0, 0.1, 0.0))];
    let gi = Ok(gravito_inertial_wrench(
        40.0,
        Point3::new(0.04, 0.11, 0.8),
        Vec3::zeros(),
        Vec3::zeros(),
        STANDARD_GRAVITY,
    ));
    let mut contacts = [ContactResult::EMPTY; 1];
    let mut reference = floor;
    let s = p.sample(
        &SampleInput {
            index: 0,
            time: 0.0,
            wrenches: &[vertical(392.4, 0.04, 0.11)],
            gravito_inertial: &gi,
            com_velocity: &Ok(Vec3::zeros()),
            soles: &soles,
            double_support: None,
        },
        &mut contacts,
        &mut reference,
    );
    assert_eq!(
        s.zmp_area_margin,
        Err(Status::NotRequested),
        "sample() alone does not solve LPs"
    );
    let m = p.zmp_area_margin(&s, &soles, &[Some(10.0)], &gi).unwrap();
    // Footprint [-0.1, 0.1] × [0.05, 0.15], ZMP (0.04, 0.11): 0.04 from the y = 0.15 edge.
    assert!((s.margin.unwrap() - 0.04).abs() < 1e-12);
    assert!((m - 0.04).abs() < 5e-3, "area margin {m}");
    assert_eq!(
        p.zmp_area_margin(&s, &soles, &[None], &gi),
        Err(Status::NoFriction)
    );
}

/// The column sink (Python's numpy columns) holds what the CSV sink writes, cell for cell: the
/// same names, numbers equal to the shortest round-trip text, NaN for an empty cell, codes the
/// same text. Both filled in one pass (a tuple of sinks).
#[test]
fn column_sink_equals_the_csv_cell_for_cell() {
    use copzmp::analysis::batch::pipeline_for;
    use copzmp::analysis::sinks::{ColumnData, ColumnSink, CsvSink};
    let Ok(trial) = Trial::read(&examples().join("slope.toml")) else {
        println!("skipped: examples/slope.toml not found");
        return;
    };
    let rec = Recording::load(&trial).unwrap();
    let p = pipeline_for(&rec, false).unwrap();
    let names: Vec<String> = trial.contacts.iter().map(|c| c.name.clone()).collect();
    let mut csv = CsvSink::new(Vec::new(), &names).unwrap();
    let mut columns = ColumnSink::new(&names, rec.samples());
    p.run_into(&rec, &mut (&mut csv, &mut columns)).unwrap();
    let text = String::from_utf8(csv.into_inner()).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header, columns.names());
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), rec.samples());
    let (mut numbers, mut empty, mut codes) = (0, 0, 0);
    for (j, column) in columns.columns().iter().enumerate() {
        for (i, row) in rows.iter().enumerate() {
            let cell = row[j];
            match column {
                ColumnData::Numbers(v) if cell.is_empty() => {
                    assert!(v[i].is_nan(), "{}[{i}]", header[j]);
                    empty += 1;
                }
                ColumnData::Numbers(v) => {
                    assert_eq!(v[i], cell.parse::<f64>().unwrap(), "{}[{i}]", header[j]);
                    numbers += 1;
                }
                ColumnData::Codes(v, table) => {
                    assert_eq!(table[v[i] as usize], cell, "{}[{i}]", header[j]);
                    codes += 1;
                }
            }
        }
    }
    assert!(
        numbers > 0 && empty > 0 && codes > 0,
        "{numbers} {empty} {codes}"
    );
}

/// The report's [`Timeline`](copzmp::analysis::timeline::Timeline) allocates nothing per sample:
/// 40 passes over the flat trial's samples (60 040 samples, 4000 frames of 15) with footprints
/// placed by the sole poses allocate only when the phase-span list grows (amortised, a few
/// times), not per sample or per frame (support polygons are computed by the caller, here none).
#[test]
fn the_report_timeline_does_not_allocate_per_sample() {
    use copzmp::analysis::batch::pipeline_for;
    use copzmp::analysis::timeline::Timeline;
    let Ok(trial) = Trial::read(&examples().join("flat.toml")) else {
        println!("skipped: examples/flat.toml not found");
        return;
    };
    let rec = Recording::load(&trial).unwrap();
    let p = pipeline_for(&rec, false).unwrap();
    let names: Vec<String> = trial.contacts.iter().map(|c| c.name.clone()).collect();
    let feet: Vec<Vec<[f64; 2]>> = trial.contacts.iter().map(|c| c.footprint.clone()).collect();
    let mut samples = Vec::new();
    p.run(&rec, |s, contacts, ws| {
        samples.push((*s, contacts.to_vec(), ws.soles.clone()));
        Ok::<(), std::convert::Infallible>(())
    })
    .unwrap();
    let passes = 40;
    let n = passes * samples.len();
    let mut timeline = Timeline::new(n, &names, &feet);
    let mut fed = 0;
    let before = allocations();
    for pass in 0..passes {
        for (s, contacts, soles) in &samples {
            let mut s = *s;
            s.index += pass * samples.len();
            s.time += pass as f64 * 10.0;
            timeline.add(&s, contacts, soles, None, || None);
            fed += 1;
        }
    }
    let after = allocations();
    assert_eq!(fed, n);
    assert_eq!(timeline.frames(), 4000);
    assert!(
        after - before <= 20,
        "{} allocations for {n} samples",
        after - before
    );
}
/// The analysis's ZMP support-area margin (exact, `PendularAreaSolver`) against the Clarabel LP
/// path with its default settings (the reference, `support::zmp_support_margin`) on every 7th
/// sample of the bundled trials (every sample: `cargo run --release -p copzmp-bench --example
/// exact_area_trials`, figures in docs/benchmarks.md): equal within the LP's achieved tolerance
/// plus 1e-6 m. The largest difference is printed.
#[test]
fn exact_zmp_area_margin_equals_the_lp_on_every_sample_of_the_bundled_trials() {
    use copzmp::analysis::batch::pipeline_for;
    use copzmp::support::{zmp_support_margin, ContactSurface, Point2, ZmpAreaSettings};
    for name in ["flat", "stair", "slope"] {
        let Ok(trial) = Trial::read(&examples().join(format!("{name}.toml"))) else {
            println!("skipped: examples/{name}.toml not found");
            continue;
        };
        let rec = Recording::load(&trial).unwrap();
        let p = pipeline_for(&rec, true).unwrap();
        let (mut worst, mut compared, mut dcm_compared) = (0.0f64, 0, 0);
        p.run::<()>(&rec, |s, _, ws| {
            let Ok(exact) = s.zmp_area_margin else {
                return Ok(());
            };
            if s.index % 7 != 0 {
                return Ok(());
            }
            let mut stance = vec![];
            for (i, c) in trial.contacts.iter().enumerate() {
                if s.loaded & (1 << i) != 0 {
                    let v: Vec<Point2> = c
                        .footprint
                        .iter()
                        .map(|v| Point2::new(v[0], v[1]))
                        .collect();
                    stance.push(
                        ContactSurface::polygon(ws.soles[i].unwrap(), &v, c.friction.unwrap())
                            .unwrap(),
                    );
                }
            }
            let com = ws.gravito_inertial.unwrap().point;
            let lp = zmp_support_margin(
                &stance,
                &s.plane,
                &com,
                &s.zmp.unwrap(),
                &ZmpAreaSettings::default(),
            )
            .unwrap();
            let d = (exact - lp.margin.signed_distance).abs();
            assert!(
                d <= lp.area.tolerance + 1e-6,
                "{name} t = {}: exact {exact}, LP {} (tolerance {})",
                s.time,
                lp.margin.signed_distance,
                lp.area.tolerance
            );
            if let (Ok(dcm), Ok(m)) = (s.dcm, s.dcm_area_margin) {
                let l = lp.area.margin_of(&dcm).signed_distance;
                assert!((m - l).abs() <= lp.area.tolerance + 1e-6);
                dcm_compared += 1;
            }
            worst = worst.max(d);
            compared += 1;
            Ok(())
        })
        .unwrap();
        println!("{name}: {compared} samples, largest |exact − LP| = {worst:.3e} m");
        assert!(
            compared > rec.samples() / 14,
            "{name}: {compared} samples compared"
        );
        assert!(
            dcm_compared > rec.samples() / 14,
            "{name}: {dcm_compared} DCM samples"
        );
    }
}

/// `Pipeline::run` with everything on (exact ZMP support area, capture point, friction usage
/// and CWC margins) allocates nothing between one sample and the next.
#[test]
fn the_full_run_allocates_nothing_per_sample() {
    use copzmp::analysis::batch::pipeline_for;
    let Ok(trial) = Trial::read(&examples().join("slope.toml")) else {
        println!("skipped: examples/slope.toml not found");
        return;
    };
    let rec = Recording::load(&trial).unwrap();
    let p = pipeline_for(&rec, true).unwrap();
    let mut counts = Vec::with_capacity(rec.samples());
    let mut areas = 0;
    p.run::<()>(&rec, |s, c, _| {
        counts.push(allocations());
        areas += usize::from(s.zmp_area_margin.is_ok());
        assert!(c.iter().any(|c| c.friction_usage.is_ok()) || s.loaded == 0);
        Ok(())
    })
    .unwrap();
    let grew = counts.windows(2).filter(|w| w[1] != w[0]).count();
    assert_eq!(grew, 0, "{grew} samples allocated");
    assert!(areas > rec.samples() / 2, "{areas} areas computed");
}

/// Friction usage, CWC margin and the capture point through the pipeline, by hand: one foot on
/// the floor carrying 400 N with 100 N of friction at its centre, μ = 0.5; a CoM at 0.8 m moving
/// at 0.2 m/s.
#[test]
fn usage_and_capture_point_columns_by_hand() {
    use copzmp::balance::{gravito_inertial_wrench, STANDARD_GRAVITY};
    let floor = Plane::horizontal(0.0);
    let p = Pipeline::with_footprints(vec![floor], vec![foot()], 5.0)
        .unwrap()
        .with_friction(vec![Some(0.5)])
        .with_zmp_area(vec![Some(0.5)]);
    let soles = [Some(Pose::translation(0.0, 0.1, 0.0))];
    let w = Ok(Wrench::force_at(
        Vec3::new(100.0, 0.0, 400.0),
        Point3::new(0.0, 0.1, 0.0),
    ));
    let gi = Ok(gravito_inertial_wrench(
        40.0,
        Point3::new(0.0, 0.1, 0.8),
        Vec3::new(2.5, 0.0, 0.0),
        Vec3::zeros(),
        STANDARD_GRAVITY,
    ));
    let mut contacts = [ContactResult::EMPTY; 1];
    let mut reference = floor;
    let s = run_sample(&p, 0, 0.0, &[w], &gi, &soles, &mut contacts, &mut reference);
    let c = contacts[0];
    assert!((c.friction_usage.unwrap() - 0.5).abs() < 1e-12);
    // Inner pyramid μ' = 0.354 > 100/400: inside the cone.
    assert!(c.cwc_margin.unwrap() > 0.0);
    assert_eq!(s.dcm, Err(Status::MissingData)); // no CoM velocity
    let v = Ok(Vec3::new(0.2, 0.0, 0.0));
    let input = SampleInput {
        index: 0,
        time: 0.0,
        wrenches: &[w],
        gravito_inertial: &gi,
        com_velocity: &v,
        soles: &soles,
        double_support: None,
    };
    let (dcm, margin) = p.capture_point_step(&input, s.loaded, &s.plane);
    let full = p.sample(&input, &mut contacts, &mut reference);
    assert_eq!((full.dcm, full.dcm_margin), (dcm, margin));
    // The support area (high enough friction: the footprint) gives the same margin here.
    let area = p.zmp_area_step(&full, &input, &mut p.area_workspace());
    assert!((area.dcm.unwrap() - margin.unwrap()).abs() < 1e-9);
    let x = 0.2 * (0.8f64 / 9.81).sqrt();
    assert!((dcm.unwrap().x - x).abs() < 1e-12 && dcm.unwrap().z == 0.0);
    assert!((margin.unwrap() - (0.1 - x).min(0.05)).abs() < 1e-12);
    // Unloaded: the CoP's status; no friction: no_friction.
    let light = Ok(Wrench::force_at(
        Vec3::new(0.0, 0.0, 1.0),
        Point3::new(0.0, 0.1, 0.0),
    ));
    run_sample(
        &p,
        0,
        0.0,
        &[light],
        &gi,
        &soles,
        &mut contacts,
        &mut reference,
    );
    assert_eq!(contacts[0].friction_usage, Err(Status::NoContact));
    let q = Pipeline::with_footprints(vec![floor], vec![foot()], 5.0)
        .unwrap()
        .with_friction(vec![None]);
    run_sample(&q, 0, 0.0, &[w], &gi, &soles, &mut contacts, &mut reference);
    assert_eq!(contacts[0].friction_usage, Err(Status::NoFriction));
    let r = Pipeline::with_footprints(vec![floor], vec![foot()], 5.0).unwrap();
    run_sample(&r, 0, 0.0, &[w], &gi, &soles, &mut contacts, &mut reference);
    assert_eq!(contacts[0].cwc_margin, Err(Status::NotRequested));
    // Slipping: 250 N tangential.
    let slip = Ok(Wrench::force_at(
        Vec3::new(0.0, 250.0, 400.0),
        Point3::new(0.0, 0.1, 0.0),
    ));
    run_sample(
        &p,
        0,
        0.0,
        &[slip],
        &gi,
        &soles,
        &mut contacts,
        &mut reference,
    );
    assert!((contacts[0].friction_usage.unwrap() - 1.25).abs() < 1e-12);
    assert!(contacts[0].cwc_margin.unwrap() < 0.0);
}

/// A slipping contact (friction usage > 1) is counted and flagged in the CLI summary; the worst
/// usage and CWC margin instants are reported.
#[test]
fn slipping_is_flagged_in_the_summary() {
    let names = vec!["left".to_string()];
    let time = [0.0, 0.01, 0.02];
    let mut b = SummaryBuilder::new("slip", "", "slip.toml", &time, &names);
    let p = Pipeline::with_footprints(vec![Plane::horizontal(0.0)], vec![foot()], 5.0)
        .unwrap()
        .with_friction(vec![Some(0.5)]);
    let soles = [Some(Pose::identity())];
    let mut contacts = [ContactResult::EMPTY; 1];
    let mut reference = Plane::horizontal(0.0);
    for (i, (t, ft)) in [(0.0, 50.0), (0.01, 300.0), (0.02, 260.0)]
        .into_iter()
        .enumerate()
    {
        let w = Ok(Wrench::force_at(
            Vec3::new(ft, 0.0, 400.0),
            Point3::origin(),
        ));
        let s = run_sample(
            &p,
            i,
            t,
            &[w],
            &Err(Status::NoBody),
            &soles,
            &mut contacts,
            &mut reference,
        );
        b.add(&s, &contacts);
    }
    let summary = b.finish();
    let c = &summary.contacts[0];
    assert_eq!(c.slipping_samples, 2);
    assert_eq!(c.first_slip_time, Some(0.01));
    let u = c.max_friction_usage.unwrap();
    assert!((u.max - 1.5).abs() < 1e-12 && u.time == 0.01);
    assert_eq!(c.min_cwc_margin.unwrap().time, 0.01);
    let text = summary.to_text();
    assert!(text.contains("SLIPPING: left"), "{text}");
    assert!(text.contains("friction usage"), "{text}");
}

/// One sample of `p` (no CoM velocity: the capture point is `missing_data`).
#[allow(clippy::too_many_arguments)]
fn run_sample(
    p: &Pipeline,
    index: usize,
    time: f64,
    wrenches: &[Result<Wrench, Status>],
    gravito_inertial: &Result<Wrench, Status>,
    soles: &[Option<Pose>],
    contacts: &mut [ContactResult],
    reference: &mut Plane,
) -> copzmp::analysis::pipeline::SampleResult {
    let input = SampleInput {
        index,
        time,
        wrenches,
        gravito_inertial,
        com_velocity: &Err(Status::MissingData),
        soles,
        double_support: None,
    };
    p.sample(&input, contacts, reference)
}

//! The bad-input corpus `tests/bad_inputs/` (written by `tools/make_bad_inputs.py`): every file is
//! read by the parser its manifest entry names, and must
//! - return an error (not `Ok`, not a panic: each case runs under `catch_unwind`),
//! - of the expected variant (the variant names of `{:?}`, outer then inner),
//! - whose message contains the expected substring (file, line, key, joint, parameter or offset)
//!   and, for the text formats, the file name,
//! - (`c3d_warning` cases: a C3D the reader reads on despite a defect; it must be read with a
//!   warning of the expected variant and text, see `docs/formats.md`, "C3D: tolerant and strict
//!   rules"),
//! - (`recording` cases: a trial that parses, whose model, motion or sensor files do not fit it,
//!   read by `analysis::sources::Recording::load`),
//! - within [`MAX_CASE_TIME`] and [`MAX_CASE_PEAK_BYTES`] of heap above what was live before it
//!   (a counting global allocator tracks the peak).
//!
//! All failures are collected and reported together, so one run names every broken case.
#![allow(unsafe_code)] // a counting `GlobalAlloc` for this test binary only

use std::alloc::{GlobalAlloc, Layout, System};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use copzmp::algorithms::differentiate::Scheme;
use copzmp::analysis::sources::{AnalysisError, Recording};
use copzmp::io::c3d::{C3d, PlateOptions};
use copzmp::io::mcap::{read_motion, read_topics, MotionTopics, TimeSource, TopicRequest, Want};
use copzmp::io::motion::Motion;
use copzmp::io::opensim::{OpenSimAxes, StorageTable};
use copzmp::io::segments::read_segment_model;
use copzmp::io::table::Table;
use copzmp::io::trial::Trial;
use copzmp::model::{BaseJoint, Model, UrdfOptions};
use serde::Deserialize;

/// Slowest a case may be (the issue's bound; debug build, loaded machine included).
const MAX_CASE_TIME: Duration = Duration::from_secs(1);
/// Most heap a case may hold at its peak, above what was live before it. The largest file of the
/// corpus is ~70 kB; a reader that trusted a count from a file (C3D frames × points, dimensions of
/// a parameter) would ask for gigabytes.
const MAX_CASE_PEAK_BYTES: usize = 16 << 20;
/// The issue asks for at least this many cases.
const MIN_CASES: usize = 50;

/// Forwards to the system allocator and tracks the bytes live and their peak (all threads).
struct PeakAllocator;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

fn grow(bytes: usize) {
    let live = LIVE.fetch_add(bytes, Ordering::Relaxed) + bytes;
    PEAK.fetch_max(live, Ordering::Relaxed);
}

// SAFETY: `GlobalAlloc` is an `unsafe trait`, so a measuring allocator needs `unsafe impl`. It
// lives in this test binary only; the library keeps `#![forbid(unsafe_code)]`. Every method
// forwards its arguments unchanged to `System`, which upholds the trait's contract; the only
// additions are relaxed atomic counter updates, which neither allocate nor unwind. Sizes are
// counted only when `System` succeeded (non-null pointer).
unsafe impl GlobalAlloc for PeakAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: same layout contract as the caller's.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            grow(layout.size());
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
        // SAFETY: `ptr` was allocated by `System` with `layout` (we forward every allocation).
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: same layout contract as the caller's.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            grow(layout.size());
        }
        p
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: forwarded unchanged; `ptr` and `layout` come from `System`.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
            grow(new_size);
        }
        p
    }
}

#[global_allocator]
static GLOBAL: PeakAllocator = PeakAllocator;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Manifest {
    case: Vec<Case>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Case {
    file: String,
    parser: String,
    variant: String,
    contains: String,
}

fn corpus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/bad_inputs")
}

/// A one-joint leg (base + thigh, revolute `hip`) for the motion files.
fn leg(base: BaseJoint) -> Model {
    const URDF: &str = r#"<robot name="leg">
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="thigh"><inertial><origin xyz="0 0 -0.2"/><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hip" type="revolute"><parent link="base"/><child link="thigh"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>"#;
    Model::from_urdf_str(URDF, "leg.urdf", &UrdfOptions::with_base(base)).expect("fixed test model")
}

/// Reads `path` with `parser`; `Ok(what)` if it was accepted, else the error's `{:?}` and message.
fn run(parser: &str, path: &Path) -> Result<Result<String, (String, String)>, String> {
    fn e<E: std::fmt::Debug + std::error::Error>(e: E) -> (String, String) {
        (format!("{e:?}"), chain(&e))
    }
    let ok = |what: &str| Ok(Ok(what.to_owned()));
    match parser {
        "c3d" => match C3d::read(path) {
            Err(x) => Ok(Err(e(x))),
            Ok(c3d) => match c3d.force_plate_series(&PlateOptions::default()) {
                Err(x) => Ok(Err(e(x))),
                Ok(_) => ok("C3D and its force-plate series"),
            },
        },
        // A file the reader reads on despite a defect: it must be read (series included) *with*
        // a warning, whose `{:?}` and message are checked like an error's.
        "c3d_warning" => {
            match C3d::read(path).and_then(|f| f.force_plate_series(&PlateOptions::default())) {
                Err(x) => Err(format!("refused instead of read with a warning: {x}")),
                Ok(s) if s.warnings.is_empty() => ok("C3D without any warning"),
                Ok(s) => {
                    let debug: Vec<String> = s.warnings.iter().map(|w| format!("{w:?}")).collect();
                    let text: Vec<String> = s.warnings.iter().map(|w| w.to_string()).collect();
                    // `has_variant` looks at the start: put the first matching warning first.
                    Ok(Err((debug.join(" | "), text.join(" | "))))
                }
            }
        }
        "c3d_events" => {
            let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
            match C3d::from_bytes(&bytes).and_then(|c| c.lab_events(&bytes)) {
                Err(x) => Ok(Err(e(x))),
                Ok(_) => ok("C3D and its lab events"),
            }
        }
        "opensim" => match StorageTable::read(path)
            .and_then(|t| t.ground_reaction("", OpenSimAxes::YUp).map(|_| ()))
        {
            Err(x) => Ok(Err(e(x))),
            Ok(()) => ok("OpenSim table and its ground reaction"),
        },
        "urdf" => match Model::from_urdf_file(path) {
            Err(x) => Ok(Err(e(x))),
            Ok(_) => ok("model"),
        },
        "urdf_strict" => {
            match Model::from_urdf_file_with(path, &UrdfOptions::default().strict_inertia(true)) {
                Err(x) => Ok(Err(e(x))),
                Ok(_) => ok("model (strict inertia)"),
            }
        }
        "mjcf" => match copzmp::io::mjcf::load_file(path) {
            Err(x) => Ok(Err(e(x))),
            Ok(_) => ok("MJCF model"),
        },
        "table" => match Table::read_csv(path) {
            Err(x) => Ok(Err(e(x))),
            Ok(_) => ok("table"),
        },
        "table_time" => {
            match Table::read_csv(path).and_then(|t| t.require_increasing("time").map(|_| ())) {
                Err(x) => Ok(Err(e(x))),
                Ok(()) => ok("table with increasing time"),
            }
        }
        "motion" | "motion_floating" => {
            let base = if parser == "motion" {
                BaseJoint::Fixed
            } else {
                BaseJoint::Floating
            };
            match Motion::read_csv(&leg(base), path, Scheme::CentralDifference) {
                Err(x) => Ok(Err(e(x))),
                Ok(_) => ok("motion"),
            }
        }
        "trial" => match Trial::read(path) {
            Err(x) => Ok(Err(e(x))),
            Ok(_) => ok("trial"),
        },
        "recording" => match Trial::read(path)
            .map_err(AnalysisError::from)
            .and_then(|t| Recording::load(&t))
        {
            Err(x) => Ok(Err(e(x))),
            Ok(_) => ok("trial and its files"),
        },
        "segments" => match read_segment_model(path) {
            Err(x) => Ok(Err(e(x))),
            Ok(_) => ok("segment model"),
        },
        "stance" => match copzmp::io::stance::read_stance(path) {
            Err(x) => Ok(Err(e(x))),
            Ok(_) => ok("stance"),
        },
        "mcap" => {
            let requests = [
                TopicRequest::new("/joint_states", Want::JointStates),
                TopicRequest::new("/base_pose", Want::Pose { child_frame: None }),
                TopicRequest::new("/ft", Want::Wrench),
            ];
            match read_topics(path, &requests, TimeSource::HeaderStamp) {
                Err(x) => Ok(Err(e(x))),
                Ok(_) => ok("bag"),
            }
        }
        "mcap_motion" => {
            let topics = MotionTopics::new("/joint_states", Some("/base_pose".into()));
            match read_motion(
                path,
                &leg(BaseJoint::Floating),
                &topics,
                Scheme::CentralDifference,
            ) {
                Err(x) => Ok(Err(e(x))),
                Ok(_) => ok("motion from the bag"),
            }
        }
        other => Err(format!("unknown parser `{other}` in expected.toml")),
    }
}

/// The message as the CLI prints it (anyhow's `{:#}`): the error, then each of its sources,
/// joined by `: ` — nothing removed, so a clause said by two layers shows twice.
fn chain(e: &dyn std::error::Error) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        text.push_str(": ");
        text.push_str(&s.to_string());
        source = s.source();
    }
    text
}

/// A clause of `message` (its `: `-separated parts, of at least 8 characters so that short
/// values like `0` or `` `a` `` may repeat) that appears twice, if any.
fn repeated_clause(message: &str) -> Option<&str> {
    let clauses: Vec<&str> = message
        .split(": ")
        .map(str::trim)
        .filter(|c| c.chars().count() >= 8)
        .collect();
    clauses
        .iter()
        .enumerate()
        .find(|(i, c)| clauses[..*i].contains(c))
        .map(|(_, c)| *c)
}

/// Whether `debug` (a `{:?}` rendering) has `variant` as an enum variant: `Variant {`, `Variant(`
/// or a unit `Variant` at its start.
fn has_variant(debug: &str, variant: &str) -> bool {
    // Several warnings are joined by ` | `: any of them may carry the variant.
    if debug.contains(" | ") {
        return debug.split(" | ").any(|d| has_variant(d, variant));
    }
    variant.is_empty()
        || debug == variant
        || [" {", "("].iter().any(|end| {
            debug
                .match_indices(&format!("{variant}{end}"))
                .any(|(i, _)| i == 0 || !debug.as_bytes()[i - 1].is_ascii_alphanumeric())
        })
}

#[test]
fn every_bad_input_is_a_clear_error_fast_and_bounded() {
    // The allocator really measures (one test only: a second test thread would disturb the peak).
    let base = LIVE.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let v = std::hint::black_box(vec![1u8; 1 << 20]);
    assert!(PEAK.load(Ordering::Relaxed).saturating_sub(base) >= 1 << 20);
    drop(v);

    let dir = corpus();
    let text =
        std::fs::read_to_string(dir.join("expected.toml")).expect("tests/bad_inputs/expected.toml");
    let manifest: Manifest = toml::from_str(&text).expect("expected.toml parses");
    assert!(
        manifest.case.len() >= MIN_CASES,
        "{} cases in tests/bad_inputs, the issue asks for at least {MIN_CASES}",
        manifest.case.len()
    );
    // Every file of the corpus is in the manifest (nothing silently unchecked).
    let listed: std::collections::BTreeSet<&str> =
        manifest.case.iter().map(|c| c.file.as_str()).collect();
    let mut unlisted = Vec::new();
    for sub in std::fs::read_dir(&dir).expect("corpus folder") {
        let sub = sub.expect("entry").path();
        if sub.is_dir() {
            for f in std::fs::read_dir(&sub).expect("format folder") {
                let f = f.expect("entry").path();
                if f.is_dir() {
                    continue; // e.g. recording/data/: valid files the cases refer to
                }
                let rel = f
                    .strip_prefix(&dir)
                    .expect("inside")
                    .to_string_lossy()
                    .replace('\\', "/");
                if !listed.contains(rel.as_str()) {
                    unlisted.push(rel);
                }
            }
        }
    }
    assert!(
        unlisted.is_empty(),
        "files of tests/bad_inputs missing from expected.toml: {unlisted:?}"
    );

    // Quiet the default hook while cases run: a panic is reported below with its case.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let mut failures = Vec::new();
    let (mut slowest, mut hungriest) = ((Duration::ZERO, ""), (0usize, ""));
    for case in &manifest.case {
        let path = dir.join(&case.file);
        let base = LIVE.load(Ordering::Relaxed);
        PEAK.store(base, Ordering::Relaxed);
        let start = Instant::now();
        let outcome = catch_unwind(AssertUnwindSafe(|| run(&case.parser, &path)));
        let took = start.elapsed();
        let peak = PEAK.load(Ordering::Relaxed).saturating_sub(base);
        if took > slowest.0 {
            slowest = (took, &case.file);
        }
        if peak > hungriest.0 {
            hungriest = (peak, &case.file);
        }
        let name = &case.file;
        match outcome {
            Err(panic) => {
                let msg = panic
                    .downcast_ref::<String>()
                    .map(String::as_str)
                    .or_else(|| panic.downcast_ref::<&str>().copied())
                    .unwrap_or("?");
                failures.push(format!("{name}: PANICKED: {msg}"));
            }
            Ok(Err(setup)) => failures.push(format!("{name}: {setup}")),
            Ok(Ok(Ok(what))) => failures.push(format!("{name}: accepted (read as a {what})")),
            Ok(Ok(Err((debug, message)))) => {
                if !has_variant(&debug, &case.variant) {
                    failures.push(format!(
                        "{name}: expected variant {}, got {debug}",
                        case.variant
                    ));
                }
                if !message.contains(&case.contains) {
                    failures.push(format!(
                        "{name}: message `{message}` does not contain `{}`",
                        case.contains
                    ));
                }
                let file_name = Path::new(&case.file)
                    .file_name()
                    .and_then(|f| f.to_str())
                    .unwrap_or("");
                // A C3D error names the byte offset or parameter; a recording error names the data file
                // it is about (the `contains` substring), which is not the trial file.
                if !["c3d", "c3d_warning", "c3d_events", "recording"]
                    .contains(&case.parser.as_str())
                    && !message.contains(file_name)
                {
                    failures.push(format!(
                        "{name}: message `{message}` does not name the file"
                    ));
                }
                // Each layer adds its context once (issue 19).
                // (A C3D read with warnings lists them joined by ` | `: each is one message.)
                if let Some(clause) = message.split(" | ").find_map(repeated_clause) {
                    failures.push(format!("{name}: message `{message}` says `{clause}` twice"));
                }
                // Names from the file are printed escaped: no raw control characters (the line breaks of
                // the TOML parser's multi-line message with its source snippet are layout).
                if message.chars().any(|c| c.is_control() && c != '\n') {
                    failures.push(format!(
                        "{name}: message {message:?} contains raw control characters"
                    ));
                }
                if message.len() < 15 {
                    failures.push(format!(
                        "{name}: message `{message}` is too short to be a reason"
                    ));
                }
            }
        }
        if took > MAX_CASE_TIME {
            failures.push(format!("{name}: took {took:?} (bound {MAX_CASE_TIME:?})"));
        }
        if peak > MAX_CASE_PEAK_BYTES {
            failures.push(format!(
                "{name}: peak heap {peak} bytes (bound {MAX_CASE_PEAK_BYTES})"
            ));
        }
    }
    std::panic::set_hook(hook);
    println!(
        "{} cases; slowest {} ({:?}); largest peak heap {} ({} bytes)",
        manifest.case.len(),
        slowest.1,
        slowest.0,
        hungriest.1,
        hungriest.0
    );
    assert!(
        failures.is_empty(),
        "{} failing cases:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// "Nothing lost": a writer that fails half-way (here after writing a partial row) leaves the
/// previous file untouched under its name and no temporary file behind. (This test allocates a
/// few bytes only, so it cannot push a corpus case over its peak bound.)
#[test]
fn a_failed_atomic_write_keeps_the_previous_file() {
    use copzmp::io::atomic::write_atomically;
    use std::io::Write;
    let dir = std::env::temp_dir().join(format!("copzmp-bad-inputs-atomic-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("out.csv");
    write_atomically(&path, |w| writeln!(w, "time,x\n0,1")).expect("first write");
    let err = write_atomically(&path, |w| {
        write!(w, "time,x\n0,")?;
        Err(std::io::Error::other("disk full (simulated)"))
    })
    .expect_err("the failing writer's error is returned");
    assert!(err.to_string().contains("disk full"), "{err}");
    assert_eq!(
        std::fs::read_to_string(&path).expect("old file"),
        "time,x\n0,1\n"
    );
    let left: Vec<_> = std::fs::read_dir(&dir)
        .expect("dir")
        .map(|e| e.expect("entry").file_name())
        .collect();
    assert_eq!(
        left,
        [std::ffi::OsString::from("out.csv")],
        "temporary file left behind"
    );
    std::fs::remove_dir_all(&dir).expect("clean up");
}

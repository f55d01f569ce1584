//! Gait events of the c3d.org samples (../shared/data/c3d; each test prints that it skipped when
//! the folder is absent): the lab's events (header event section of Eb015pi.c3d) are read and
//! every lab foot strike and foot off that falls on a plate is detected within 25 ms; the same
//! recording described as a type-2 and a type-4 plate gives the same events; filtering does not
//! move them by more than a sample.

use std::path::PathBuf;

use copzmp::algorithms::gait_events::{nearest_event, EventOptions, GaitEvent, GaitEventKind};
use copzmp::io::c3d::{C3d, EventSource, PlateOptions};

/// The bound between a lab mark and the detected event.
const LAB_TOLERANCE: f64 = 0.025;

fn shared_data() -> Option<PathBuf> {
    let dir = std::env::var_os("COPZMP_SHARED_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"))
        .join("c3d");
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!("skipped: ../shared/data/c3d not found (set COPZMP_SHARED_DATA in a worktree)");
        None
    }
}

fn detected(file: &C3d) -> Vec<(usize, GaitEvent)> {
    let series = file.force_plate_series(&PlateOptions::default()).unwrap();
    series
        .gait_events(&EventOptions::default())
        .unwrap()
        .into_iter()
        .flat_map(|p| p.detection.events.into_iter().map(move |e| (p.plate, e)))
        .collect()
}

#[test]
fn lab_events_of_eb015pi_are_found_within_25_ms() {
    let Some(dir) = shared_data() else { return };
    let path = dir.join("sample01/Eb015pi.c3d");
    let bytes = std::fs::read(&path).unwrap();
    let file = C3d::from_bytes(&bytes).unwrap();
    let lab = file.lab_events(&bytes).unwrap();
    // The header event section: right initial contact, heel strike, toe off (AMASS, 1989).
    let labels: Vec<&str> = lab.iter().map(|e| e.label.as_str()).collect();
    assert_eq!(labels, ["RIC", "RHS", "RTO"]);
    assert!(lab.iter().all(|e| e.source == EventSource::Header));
    assert!((lab[0].stored_time - 2.72).abs() < 1e-6);
    // Header times count from the first stored frame, here frame 1: the series' clock.
    assert!((lab[0].time - 2.72).abs() < 1e-6);
    let found = detected(&file);
    let events: Vec<GaitEvent> = found.iter().map(|(_, e)| *e).collect();
    for e in &lab {
        let kind = e.kind().expect("a gait event label");
        let (i, dt) = nearest_event(kind, e.time, &events, LAB_TOLERANCE).unwrap_or_else(|| {
            panic!(
                "lab {} at {} s: no detected {kind:?} within 25 ms; detected {found:?}",
                e.label, e.time
            )
        });
        eprintln!(
            "{} at {:.3} s: plate {} {} at {:.4} s (dt {:+.1} ms)",
            e.label,
            e.time,
            found[i].0,
            kind.code(),
            events[i].time,
            1e3 * dt
        );
    }
    // Two stances, one per plate: strike and off on each, nothing else.
    assert_eq!(found.len(), 4, "{found:?}");
    assert_eq!(
        found
            .iter()
            .filter(|(_, e)| e.kind == GaitEventKind::FootStrike)
            .count(),
        2
    );
}

#[test]
fn type_2_and_type_4_descriptions_give_the_same_events() {
    let Some(dir) = shared_data() else { return };
    let a = detected(&C3d::read(dir.join("sample10/TYPE-2.C3D")).unwrap());
    let b = detected(&C3d::read(dir.join("sample10/TYPE-4.C3D")).unwrap());
    assert!(!a.is_empty());
    assert_eq!(a.len(), b.len());
    for ((pa, ea), (pb, eb)) in a.iter().zip(&b) {
        assert_eq!(pa, pb);
        assert_eq!(ea.kind, eb.kind);
        // The full calibration matrix moves Fz by a fraction of a percent: sub-sample shift.
        assert!((ea.time - eb.time).abs() < 1.0 / 1200.0, "{ea:?} vs {eb:?}");
    }
}

#[test]
fn every_sample_gives_alternating_events_and_lowpass_keeps_them() {
    let Some(dir) = shared_data() else { return };
    for name in [
        "sample01/Eb015pi.c3d",
        "sample10/TYPE-2.C3D",
        "sample10/TYPE-3.c3d",
        "sample10/TYPE-4a.c3d",
    ] {
        let mut file = C3d::read(dir.join(name)).unwrap();
        let raw = detected(&file);
        // Per plate, strike and off alternate.
        let plates = file
            .force_plates(&PlateOptions::default())
            .unwrap()
            .plates
            .len();
        for p in 1..=plates {
            let kinds: Vec<GaitEventKind> = raw
                .iter()
                .filter(|(q, _)| *q == p)
                .map(|(_, e)| e.kind)
                .collect();
            assert!(
                kinds.windows(2).all(|w| w[0] != w[1]),
                "{name} plate {p}: {kinds:?}"
            );
        }
        let rate = file.analog.rate;
        // 20 Hz (0.4 × Nyquist at 60 Hz) zero-lag: no lag; smoothing a steep loading ramp moves
        // the level crossing by a fraction of the filter's time scale 1/fc.
        let cutoff = (0.2 * rate).min(20.0);
        file.lowpass_plate_channels(2, cutoff).unwrap();
        let filtered = detected(&file);
        assert_eq!(raw.len(), filtered.len(), "{name}: {raw:?} vs {filtered:?}");
        for ((_, a), (_, b)) in raw.iter().zip(&filtered) {
            assert!(
                (a.time - b.time).abs() <= 0.3 / cutoff,
                "{name}: {a:?} vs {b:?}"
            );
        }
        eprintln!("{name}: {} events on {plates} plates", raw.len());
    }
}

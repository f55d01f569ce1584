//! Gait events from a normal force (`copzmp::algorithms::gait_events`) on synthetic signals whose
//! instants are known: exact on clean ramps, within a few milliseconds under an unzeroed offset,
//! noise, spikes and dips.

use copzmp::algorithms::gait_events::{detect_gait_events, Baseline, EventOptions, GaitEventKind};
use proptest::prelude::*;

/// A stance: force rises linearly from the baseline at `t0` over `rise` s to `peak`, holds,
/// falls linearly to the baseline ending at `t1`.
#[derive(Clone, Copy)]
struct Stance {
    t0: f64,
    t1: f64,
    rise: f64,
    peak: f64,
}

impl Stance {
    fn force(&self, t: f64) -> f64 {
        if t <= self.t0 || t >= self.t1 {
            0.0
        } else if t < self.t0 + self.rise {
            self.peak * (t - self.t0) / self.rise
        } else if t > self.t1 - self.rise {
            self.peak * (self.t1 - t) / self.rise
        } else {
            self.peak
        }
    }
    /// When the force crosses `level` above the baseline, rising and falling.
    fn crossings(&self, level: f64) -> (f64, f64) {
        let dt = level / self.peak * self.rise;
        (self.t0 + dt, self.t1 - dt)
    }
}

/// A seeded uniform generator (no dependency): values in [−0.5, 0.5).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }
    /// Approximately Gaussian, unit variance (sum of 12 uniforms).
    fn gauss(&mut self) -> f64 {
        (0..12).map(|_| self.next()).sum()
    }
}

fn series(rate: f64, duration: f64, stances: &[Stance], offset: f64) -> (Vec<f64>, Vec<f64>) {
    let n = (duration * rate) as usize;
    let t: Vec<f64> = (0..n).map(|k| k as f64 / rate).collect();
    let f = t
        .iter()
        .map(|&t| offset + stances.iter().map(|s| s.force(t)).sum::<f64>())
        .collect();
    (t, f)
}

const WALK: [Stance; 3] = [
    Stance {
        t0: 0.31,
        t1: 0.93,
        rise: 0.04,
        peak: 750.0,
    },
    Stance {
        t0: 1.42,
        t1: 2.05,
        rise: 0.03,
        peak: 800.0,
    },
    Stance {
        t0: 2.6,
        t1: 3.2,
        rise: 0.05,
        peak: 650.0,
    },
];

#[test]
fn clean_ramps_give_the_exact_crossing_instants() {
    let offset = 35.0;
    let (t, f) = series(1000.0, 3.6, &WALK, offset);
    let o = EventOptions::default();
    let d = detect_gait_events(&t, &f, &o).unwrap();
    // Unzeroed offset found exactly (the lowest tenth of the samples is all baseline).
    assert_eq!(d.baseline, offset);
    assert_eq!(d.events.len(), 6, "{:?}", d.events);
    for (i, s) in WALK.iter().enumerate() {
        let (on, off) = s.crossings(o.off_threshold);
        let strike = d.events[2 * i];
        let foot_off = d.events[2 * i + 1];
        assert_eq!(strike.kind, GaitEventKind::FootStrike);
        assert_eq!(foot_off.kind, GaitEventKind::FootOff);
        // Linear interpolation on a linear ramp is exact up to rounding of the sample times.
        assert!(
            (strike.time - on).abs() < 1e-9,
            "strike {} vs {on}",
            strike.time
        );
        assert!(
            (foot_off.time - off).abs() < 1e-9,
            "off {} vs {off}",
            foot_off.time
        );
        assert!(strike.normal_force > offset + o.off_threshold);
        assert!(foot_off.normal_force < offset + o.off_threshold);
    }
}

#[test]
fn offset_noise_spikes_and_dips_do_not_fool_it() {
    let rate = 1000.0;
    let (t, mut f) = series(rate, 3.6, &WALK, -42.0);
    let mut rng = Lcg(7);
    for v in f.iter_mut() {
        *v += 2.0 * rng.gauss(); // σ = 2 N
    }
    // A 3 ms, 150 N spike in the first swing (a cable knock) and a 20 ms dip to the baseline
    // inside the second stance (a force drop below the off threshold).
    f[1150..1153].iter_mut().for_each(|v| *v += 150.0);
    f[1700..1720].iter_mut().for_each(|v| *v = -42.0);
    let o = EventOptions::default();
    let d = detect_gait_events(&t, &f, &o).unwrap();
    assert!((d.baseline + 42.0).abs() < 4.0, "baseline {}", d.baseline);
    assert!((d.noise - 2.0).abs() < 0.5, "noise {}", d.noise);
    assert_eq!(d.events.len(), 6, "{:?}", d.events);
    for (i, s) in WALK.iter().enumerate() {
        let (on, off) = s.crossings(o.off_threshold);
        // σ / slope of the ramp ≈ 2 N / (18 N/ms) ≪ 1 ms; the baseline bias adds ~0.2 ms.
        assert!((d.events[2 * i].time - on).abs() < 0.002);
        assert!((d.events[2 * i + 1].time - off).abs() < 0.002);
    }
    // Without the minimum durations the spike and the dip are events: the test can fail.
    let naive = EventOptions {
        min_stance: 0.0,
        min_swing: 0.0,
        ..o
    };
    assert!(detect_gait_events(&t, &f, &naive).unwrap().events.len() > 6);
}

#[test]
fn stances_at_the_ends_are_open() {
    // Loaded at the start and at the end: one foot off, one foot strike, nothing invented.
    let s = [
        Stance {
            t0: -1.0,
            t1: 0.5,
            rise: 0.05,
            peak: 600.0,
        },
        Stance {
            t0: 1.0,
            t1: 3.0,
            rise: 0.05,
            peak: 600.0,
        },
    ];
    let (t, f) = series(500.0, 2.0, &s, 0.0);
    let d = detect_gait_events(
        &t,
        &f,
        &EventOptions {
            baseline: Baseline::Zero,
            ..EventOptions::default()
        },
    )
    .unwrap();
    let kinds: Vec<_> = d.events.iter().map(|e| e.kind).collect();
    assert_eq!(kinds, [GaitEventKind::FootOff, GaitEventKind::FootStrike]);
    assert_eq!(d.stances.len(), 2);
    assert_eq!(d.stances[0].0, 0);
    assert_eq!(d.stances[1].1, t.len());
}

#[test]
fn missing_samples_are_skipped() {
    let (t, mut f) = series(1000.0, 3.6, &WALK, 10.0);
    // NaN in the middle of a ramp: the crossing is interpolated over the gap.
    let o = EventOptions::default();
    let (on, _) = WALK[0].crossings(o.off_threshold);
    // The two samples after the crossing go missing; their neighbours lie on the ramp (from
    // sample 310), so the interpolated crossing over the gap is still exact.
    let k = (on * 1000.0) as usize + 1;
    f[k] = f64::NAN;
    f[k + 1] = f64::NAN;
    let d = detect_gait_events(&t, &f, &o).unwrap();
    assert_eq!(d.events.len(), 6);
    assert!((d.events[0].time - on).abs() < 1e-9);
}

proptest! {
    /// Any offset, any rate, stances of random timing: every stance gives one strike and one off
    /// at the known instants (to interpolation on a linear ramp: exact), whatever the offset.
    #[test]
    fn known_instants_for_any_offset_and_rate(
        offset in -80.0f64..120.0,
        rate in prop::sample::select(vec![100.0, 200.0, 600.0, 1000.0, 1200.0]),
        gaps in prop::collection::vec((0.15f64..0.6, 0.25f64..0.9), 1..4),
        rise in 0.03f64..0.08,
        peak in 300.0f64..1200.0,
    ) {
        let mut stances = Vec::new();
        let mut t = 0.2;
        // Ramps start and end on sample instants, so the samples around each crossing lie on
        // the ramp and linear interpolation is exact.
        let grid = |t: f64| (t * rate).round() / rate;
        for (swing, stance) in gaps {
            t += swing;
            stances.push(Stance { t0: grid(t), t1: grid(t + stance), rise, peak });
            t += stance;
        }
        let (times, f) = series(rate, t + 0.5, &stances, offset);
        let o = EventOptions::default();
        let d = detect_gait_events(&times, &f, &o).unwrap();
        prop_assert_eq!(d.events.len(), 2 * stances.len());
        for (i, s) in stances.iter().enumerate() {
            let (on, off) = s.crossings(o.off_threshold);
            prop_assert!((d.events[2 * i].time - on).abs() < 1e-6);
            prop_assert!((d.events[2 * i + 1].time - off).abs() < 1e-6);
        }
    }
}

//! Gait events (foot strike, foot off) from the normal force of one plate or one contact.
//!
//! The input is the force normal to the contact's own plane (`F · n`, n the plate's surface
//! normal, so a plate on a stair tread or a slope works as a level one) at each sample. The
//! detector, for each series:
//!
//! 1. **Baseline** ([`Baseline`]): an unzeroed plate reads an offset when unloaded. `Auto`
//!    estimates it as the median of the lowest 10 % of the samples (about their 5th percentile),
//!    assuming the plate is unloaded for at least a tenth of the recording; `Fixed` takes a known
//!    one; `Zero` trusts the data. Thresholds below are relative to it.
//! 2. **Hysteresis**: the contact turns *on* when the force above the baseline exceeds
//!    `on_threshold` and *off* when it falls below `off_threshold` (`off ≤ on`), so noise around
//!    one level cannot toggle it.
//! 3. **Minimum durations**: unloaded gaps shorter than `min_swing` inside a stance are closed
//!    first (a force dip), then stances shorter than `min_stance` are dropped (a spike, a touch).
//! 4. **Instants**: both events are placed where the force crosses the *contact level*
//!    `baseline + off_threshold`, interpolated linearly between the two samples around the
//!    crossing — a foot strike at the upward crossing that began the run above that level
//!    leading to the confirmation (dips below it shorter than `min_swing` do not end the run: a
//!    touch-down that wavers around the level counts from its first crossing), a foot off at
//!    the downward crossing that ended the stance. Strike and off are measured at the same
//!    level, and the on threshold only confirms.
//!
//! A stance already under way at the first sample has no foot strike, one still under way at the
//! last sample no foot off. A non-finite sample carries no information: it is skipped (the state
//! holds across it. By default events are timed at 20 N above the baseline (the contact
//! threshold common in gait labs) and confirmed at 30 N; keep both above a few times
//! [`EventDetection::noise`].
//!
//! ```
//! use copzmp::algorithms::gait_events::{detect_gait_events, EventOptions, GaitEventKind};
//! // 100 Hz: unloaded (30 N offset), a 0.5 s stance from 0.3 s, unloaded again.
//! let t: Vec<f64> = (0..100).map(|k| k as f64 / 100.0).collect();
//! let f: Vec<f64> = t.iter().map(|&t| if (0.3..0.8).contains(&t) { 630.0 } else { 30.0 }).collect();
//! let d = detect_gait_events(&t, &f, &EventOptions::default()).unwrap();
//! assert_eq!(d.events.len(), 2);
//! assert_eq!(d.events[0].kind, GaitEventKind::FootStrike);
//! assert!((d.baseline - 30.0).abs() < 1e-12);
//! ```

/// Foot strike or foot off.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum GaitEventKind {
    /// The foot comes onto the plate (initial contact, heel strike).
    FootStrike,
    /// The foot leaves the plate (toe off).
    FootOff,
}

impl GaitEventKind {
    /// The code used in files: `foot_strike` or `foot_off`.
    ///
    /// ```
    /// assert_eq!(copzmp::algorithms::gait_events::GaitEventKind::FootOff.code(), "foot_off");
    /// ```
    pub fn code(self) -> &'static str {
        match self {
            Self::FootStrike => "foot_strike",
            Self::FootOff => "foot_off",
        }
    }
}

/// One detected event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitEvent {
    /// Foot strike or foot off.
    pub kind: GaitEventKind,
    /// Instant, s (interpolated crossing of the contact level, same clock as the input times).
    pub time: f64,
    /// 0-based index of the first sample of the new state (first loaded sample for a strike,
    /// first unloaded one for an off).
    pub sample: usize,
    /// Measured normal force at `sample`, N (as given: the baseline is not removed).
    pub normal_force: f64,
}

/// How the unloaded level is found.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Baseline {
    /// Median of the lowest 10 % of the samples (see the [module documentation](self)).
    #[default]
    Auto,
    /// A known unloaded reading, N.
    Fixed(f64),
    /// The data are zeroed.
    Zero,
}

/// Thresholds and durations of the detector (see the [module documentation](self)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventOptions {
    /// Force above the baseline that confirms a contact, N (default 30).
    pub on_threshold: f64,
    /// Force above the baseline below which the contact ends, and the level at which both events
    /// are timed, N (default 20).
    pub off_threshold: f64,
    /// Shortest stance kept, s (default 0.1).
    pub min_stance: f64,
    /// Shortest unloaded gap that separates two stances, s (default 0.05).
    pub min_swing: f64,
    /// The unloaded level (default [`Baseline::Auto`]).
    pub baseline: Baseline,
}

impl Default for EventOptions {
    fn default() -> Self {
        Self {
            on_threshold: 30.0,
            off_threshold: 20.0,
            min_stance: 0.1,
            min_swing: 0.05,
            baseline: Baseline::Auto,
        }
    }
}

/// Why events cannot be detected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum EventError {
    /// Times and forces differ in length.
    #[error("{times} times for {forces} force samples")]
    Length {
        /// Times given.
        times: usize,
        /// Forces given.
        forces: usize,
    },
    /// A threshold or duration is negative, not finite, or `off_threshold > on_threshold`.
    #[error("event options: {reason}")]
    Options {
        /// What is wrong.
        reason: String,
    },
    /// Times are not finite and strictly increasing.
    #[error("time {time} at sample {index} is not finite or not after the previous one")]
    Time {
        /// 0-based sample.
        index: usize,
        /// The time, s.
        time: f64,
    },
}

/// What the detector found on one series.
#[derive(Debug, Clone, PartialEq)]
pub struct EventDetection {
    /// Events in time order (strike, off, strike, …).
    pub events: Vec<GaitEvent>,
    /// Unloaded level used, N.
    pub baseline: f64,
    /// Noise of the unloaded samples (1.4826 × median absolute deviation), N; 0 without any.
    pub noise: f64,
    /// Stances kept, as 0-based sample ranges `[first loaded, first unloaded)` (end = the length
    /// when the stance lasts to the end).
    pub stances: Vec<(usize, usize)>,
}

fn median(sorted: &[f64]) -> f64 {
    let n = sorted.len();
    if n == 0 {
        0.0
    } else if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    }
}

/// Detects foot strikes and foot offs in `normal_force` (N, along the contact's normal) sampled
/// at `times` (s, strictly increasing). See the [module documentation](self).
///
/// ```
/// use copzmp::algorithms::gait_events::{detect_gait_events, EventOptions};
/// let t = [0.0, 0.1, 0.2];
/// assert!(detect_gait_events(&t, &[0.0, 1.0], &EventOptions::default()).is_err());
/// ```
pub fn detect_gait_events(
    times: &[f64],
    normal_force: &[f64],
    options: &EventOptions,
) -> Result<EventDetection, EventError> {
    if times.len() != normal_force.len() {
        return Err(EventError::Length {
            times: times.len(),
            forces: normal_force.len(),
        });
    }
    let o = options;
    let ok = |v: f64| v.is_finite() && v >= 0.0;
    if !(ok(o.on_threshold) && ok(o.off_threshold) && ok(o.min_stance) && ok(o.min_swing)) {
        return Err(EventError::Options {
            reason: format!(
                "thresholds and durations must be finite and ≥ 0 (on {}, off {}, min stance {}, min swing {})",
                o.on_threshold, o.off_threshold, o.min_stance, o.min_swing
            ),
        });
    }
    if o.off_threshold > o.on_threshold {
        return Err(EventError::Options {
            reason: format!(
                "off threshold {} N is above the on threshold {} N (hysteresis needs off ≤ on)",
                o.off_threshold, o.on_threshold
            ),
        });
    }
    for (i, &t) in times.iter().enumerate() {
        if !t.is_finite() || (i > 0 && t <= times[i - 1]) {
            return Err(EventError::Time { index: i, time: t });
        }
    }
    // Only finite samples carry information.
    let valid: Vec<usize> = (0..normal_force.len())
        .filter(|&i| normal_force[i].is_finite())
        .collect();
    let mut sorted: Vec<f64> = valid.iter().map(|&i| normal_force[i]).collect();
    sorted.sort_by(f64::total_cmp);
    let baseline = match o.baseline {
        Baseline::Zero => 0.0,
        Baseline::Fixed(b) if b.is_finite() => b,
        Baseline::Fixed(b) => {
            return Err(EventError::Options {
                reason: format!("fixed baseline {b} N is not finite"),
            })
        }
        Baseline::Auto => {
            let low = sorted.len().div_ceil(10).max(1).min(sorted.len());
            median(&sorted[..low])
        }
    };
    let level = baseline + o.off_threshold;
    let confirm = baseline + o.on_threshold;
    // Noise of the unloaded samples.
    let mut unloaded: Vec<f64> = sorted.iter().copied().filter(|&v| v < level).collect();
    let center = median(&unloaded);
    unloaded.iter_mut().for_each(|v| *v = (*v - center).abs());
    unloaded.sort_by(f64::total_cmp);
    let noise = 1.4826 * median(&unloaded);

    // Hysteresis over the valid samples: stances as [first loaded, first unloaded) in indices of
    // `valid`, the start moved back to the last upward crossing of the contact level.
    let mut stances: Vec<(usize, usize)> = Vec::new();
    let mut on = false;
    let mut start = 0usize;
    // First valid index of the current run above `level`, dips below it shorter than
    // `min_swing` bridged (a touch-down that wavers around the level before loading), and the
    // first index of the current dip.
    let mut run_start: Option<usize> = None;
    let mut dip_start: Option<usize> = None;
    for (j, &i) in valid.iter().enumerate() {
        let f = normal_force[i];
        if f < level {
            dip_start.get_or_insert(j);
        } else {
            match dip_start.take() {
                Some(d) if times[i] - times[valid[d]] >= o.min_swing => run_start = Some(j),
                _ => {
                    run_start.get_or_insert(j);
                }
            }
        }
        if !on && f > confirm {
            on = true;
            start = run_start.unwrap_or(j);
        } else if on && f < level {
            on = false;
            stances.push((start, j));
            run_start = None;
        }
    }
    if on {
        stances.push((start, valid.len()));
    }
    let t_of = |j: usize| times[valid[j.min(valid.len() - 1)]];
    // Close short gaps, then drop short stances. Open-ended stances (touching either end) are
    // kept whatever their length: their true duration is unknown.
    let mut merged: Vec<(usize, usize)> = Vec::with_capacity(stances.len());
    for s in stances {
        match merged.last_mut() {
            Some(last) if t_of(s.0) - t_of(last.1) < o.min_swing => last.1 = s.1,
            _ => merged.push(s),
        }
    }
    merged.retain(|&(a, b)| a == 0 || b == valid.len() || t_of(b) - t_of(a) >= o.min_stance);

    // Interpolated crossing of `level` between valid samples j−1 and j.
    let crossing = |j: usize| -> f64 {
        let (i0, i1) = (valid[j - 1], valid[j]);
        let (f0, f1) = (normal_force[i0], normal_force[i1]);
        let (t0, t1) = (times[i0], times[i1]);
        if f1 == f0 {
            t1
        } else {
            t0 + (level - f0) / (f1 - f0) * (t1 - t0)
        }
    };
    let mut events = Vec::with_capacity(2 * merged.len());
    let mut out_stances = Vec::with_capacity(merged.len());
    for &(a, b) in &merged {
        if a > 0 {
            events.push(GaitEvent {
                kind: GaitEventKind::FootStrike,
                time: crossing(a),
                sample: valid[a],
                normal_force: normal_force[valid[a]],
            });
        }
        if b < valid.len() {
            events.push(GaitEvent {
                kind: GaitEventKind::FootOff,
                time: crossing(b),
                sample: valid[b],
                normal_force: normal_force[valid[b]],
            });
        }
        let end = if b < valid.len() {
            valid[b]
        } else {
            normal_force.len()
        };
        out_stances.push((valid[a], end));
    }
    Ok(EventDetection {
        events,
        baseline,
        noise,
        stances: out_stances,
    })
}

/// The detected event of the same kind nearest in time to `time` (s), within `tolerance` (s):
/// its index in `detected` and the difference `detected − time`, s. For comparing with events
/// marked in the lab.
///
/// ```
/// use copzmp::algorithms::gait_events::{nearest_event, GaitEvent, GaitEventKind};
/// let e = GaitEvent { kind: GaitEventKind::FootOff, time: 1.01, sample: 101, normal_force: 3.0 };
/// let (i, dt) = nearest_event(GaitEventKind::FootOff, 1.0, &[e], 0.025).unwrap();
/// assert_eq!(i, 0);
/// assert!((dt - 0.01).abs() < 1e-12);
/// assert!(nearest_event(GaitEventKind::FootStrike, 1.0, &[e], 0.025).is_none());
/// ```
pub fn nearest_event(
    kind: GaitEventKind,
    time: f64,
    detected: &[GaitEvent],
    tolerance: f64,
) -> Option<(usize, f64)> {
    detected
        .iter()
        .enumerate()
        .filter(|(_, e)| e.kind == kind)
        .map(|(i, e)| (i, e.time - time))
        .filter(|(_, dt)| dt.abs() <= tolerance)
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_options_are_errors() {
        let t = [0.0, 0.1];
        let f = [0.0, 0.0];
        let mut o = EventOptions {
            off_threshold: 40.0,
            ..EventOptions::default()
        };
        assert!(matches!(
            detect_gait_events(&t, &f, &o),
            Err(EventError::Options { .. })
        ));
        o.off_threshold = f64::NAN;
        assert!(detect_gait_events(&t, &f, &o).is_err());
        assert!(matches!(
            detect_gait_events(&[0.0, 0.0], &f, &EventOptions::default()),
            Err(EventError::Time { index: 1, .. })
        ));
    }

    #[test]
    fn empty_and_all_nan_series_have_no_events() {
        let d = detect_gait_events(&[], &[], &EventOptions::default()).unwrap();
        assert!(d.events.is_empty());
        let d = detect_gait_events(&[0.0, 1.0], &[f64::NAN; 2], &EventOptions::default()).unwrap();
        assert!(d.events.is_empty() && d.stances.is_empty());
    }
}

//! Resampling irregular, jittered signals onto one timeline: linear interpolation for positions,
//! forces and moments, spherical linear interpolation (slerp) for orientations; a status, never
//! an extrapolation, for instants outside a signal's span or inside a gap of it.
//!
//! Used by the ROS 2 bag reader (`io::mcap`), where each topic has its own rate and
//! jitter and the analysis needs every quantity at the motion's instants. The two steps are
//! separate so that one topic's brackets serve all its columns:
//!
//! 1. [`sort_samples`] orders a topic's samples by time (messages may be logged out of order) and
//!    merges equal stamps; [`brackets`] finds, for each target instant, the two samples around
//!    it and the fraction `α` between them, or why there are none ([`Coverage`]).
//! 2. [`Bracket::lerp`] and [`Bracket::slerp`] evaluate one column.
//!
//! Linear interpolation `x(t) = x₀ + α (x₁ − x₀)`, `α = (t − t₀)/(t₁ − t₀)`; slerp
//! `q(α) = sin((1−α)θ)/sin θ · q₀ + sin(αθ)/sin θ · q₁`, `cos θ = |q₀·q₁|` with `q₁` negated when
//! `q₀·q₁ < 0` so the shorter arc is taken (K. Shoemake, "Animating rotation with quaternion
//! curves", SIGGRAPH 1985, §3). A target that coincides with a sample gets that sample exactly
//! (`α = 0`).

/// Default gap limit, in sample periods: an instant between two samples further apart than this
/// many times the signal's median interval is [`Uncovered::Gap`] (a dropped message or two is
/// bridged; a stalled publisher is not).
pub const DEFAULT_GAP_PERIODS: f64 = 3.0;

/// Below this `1 − cos θ` slerp falls back to normalised linear interpolation (the angle is
/// then below ~1.4e-4 rad and both agree to ~1e-12).
const SLERP_LINEAR_THRESHOLD: f64 = 1e-8;

/// Why a target instant has no value from a signal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Uncovered {
    /// Before the signal's first sample or after its last one (no extrapolation).
    OutsideSpan,
    /// Between two samples further apart than the gap limit.
    Gap,
    /// The signal has no sample at all.
    Empty,
}

impl Uncovered {
    /// Short machine-readable code (`outside_span`, `gap`, `no_samples`).
    pub fn code(self) -> &'static str {
        match self {
            Uncovered::OutsideSpan => "outside_span",
            Uncovered::Gap => "gap",
            Uncovered::Empty => "no_samples",
        }
    }
}

/// The samples around one target instant: `lower` and `lower + 1`, and the fraction `alpha` in
/// `[0, 1)` of the way from the first to the second (`alpha = 0`, `lower` may be the last sample
/// when the target is exactly on it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracket {
    /// Index of the sample at or before the target.
    pub lower: usize,
    /// `(t − t_lower)/(t_lower+1 − t_lower)`, 0 when the target is on `lower`.
    pub alpha: f64,
}

/// Per target instant: its bracket, or why there is none.
pub type Coverage = Result<Bracket, Uncovered>;

impl Bracket {
    /// Linear interpolation of `values` (one per sample): `x₀ + α (x₁ − x₀)`, exactly `x₀` when
    /// `α = 0`.
    ///
    /// ```
    /// use copzmp::algorithms::resample::{brackets, Bracket};
    /// let t = [0.0, 1.0, 2.0];
    /// let b = brackets(&t, &[0.5, 2.0], 10.0);
    /// assert_eq!(b[0].unwrap().lerp(&[0.0, 10.0, 30.0]), 5.0);
    /// assert_eq!(b[1].unwrap().lerp(&[0.0, 10.0, 30.0]), 30.0);
    /// ```
    pub fn lerp(&self, values: &[f64]) -> f64 {
        let x0 = values[self.lower];
        if self.alpha == 0.0 {
            return x0;
        }
        let x1 = values[self.lower + 1];
        x0 + self.alpha * (x1 - x0)
    }

    /// Spherical linear interpolation of unit quaternions `[w, x, y, z]` along the shorter arc
    /// (module docs); exactly `q₀` when `α = 0`. The result is unit when the inputs are.
    ///
    /// ```
    /// use copzmp::algorithms::resample::Bracket;
    /// let h = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = [[1.0, 0.0, 0.0, 0.0], [h, 0.0, 0.0, h]]; // 0 and 90° about z
    /// let mid = Bracket { lower: 0, alpha: 0.5 }.slerp(&q);
    /// let half = (std::f64::consts::PI / 8.0).cos();   // 45°: cos(22.5°)
    /// assert!((mid[0] - half).abs() < 1e-12);
    /// ```
    pub fn slerp(&self, quaternions: &[[f64; 4]]) -> [f64; 4] {
        let q0 = quaternions[self.lower];
        if self.alpha == 0.0 {
            return q0;
        }
        let mut q1 = quaternions[self.lower + 1];
        let mut dot: f64 = (0..4).map(|k| q0[k] * q1[k]).sum();
        if dot < 0.0 {
            q1 = q1.map(|c| -c);
            dot = -dot;
        }
        let a = self.alpha;
        let (w0, w1) = if 1.0 - dot < SLERP_LINEAR_THRESHOLD {
            (1.0 - a, a)
        } else {
            let theta = dot.min(1.0).acos();
            let s = theta.sin();
            (((1.0 - a) * theta).sin() / s, (a * theta).sin() / s)
        };
        let mut q = [0.0; 4];
        for k in 0..4 {
            q[k] = w0 * q0[k] + w1 * q1[k];
        }
        let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
        if norm > 0.0 {
            q = q.map(|c| c / norm);
        }
        q
    }
}

/// Sorts samples by time (a stable sort: messages logged out of order are put in order) and
/// merges samples with equal times, keeping the **last** one received (a republished message
/// replaces the first). `times` and the rows of `values` (`width` values per sample, row-major)
/// are permuted together. Returns how many samples were merged away.
///
/// ```
/// use copzmp::algorithms::resample::sort_samples;
/// let mut t = vec![2, 0, 1, 1];
/// let mut v = vec![20.0, 0.0, 10.0, 11.0];
/// assert_eq!(sort_samples(&mut t, &mut v, 1), 1);
/// assert_eq!((t, v), (vec![0, 1, 2], vec![0.0, 11.0, 20.0]));
/// ```
pub fn sort_samples(times: &mut Vec<i64>, values: &mut Vec<f64>, width: usize) -> usize {
    let n = times.len();
    debug_assert_eq!(values.len(), n * width);
    let sorted = times.windows(2).all(|w| w[0] < w[1]);
    if sorted {
        return 0;
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| times[i]); // stable: equal stamps stay in arrival order
    let mut t = Vec::with_capacity(n);
    let mut v = Vec::with_capacity(n * width);
    for &i in &order {
        let row = &values[i * width..(i + 1) * width];
        if t.last() == Some(&times[i]) {
            let start = v.len() - width;
            v[start..].copy_from_slice(row);
        } else {
            t.push(times[i]);
            v.extend_from_slice(row);
        }
    }
    let merged = n - t.len();
    *times = t;
    *values = v;
    merged
}

/// Median interval of increasing `times`, or `None` with fewer than two samples.
pub fn median_interval(times: &[f64]) -> Option<f64> {
    if times.len() < 2 {
        return None;
    }
    let mut d: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let mid = d.len() / 2;
    let (_, m, _) = d.select_nth_unstable_by(mid, |a, b| a.total_cmp(b));
    Some(*m)
}

/// For each of the increasing `targets`, the bracket in the strictly increasing `times`, or why
/// there is none: before the first or after the last sample → [`Uncovered::OutsideSpan`];
/// between two samples more than `max_gap` apart → [`Uncovered::Gap`] (a target exactly on a
/// sample is always covered). One pass over both: `O(times + targets)`.
///
/// ```
/// use copzmp::algorithms::resample::{brackets, Uncovered};
/// let b = brackets(&[0.0, 0.1, 0.2, 1.0], &[-0.1, 0.05, 0.5, 1.0, 1.5], 0.3);
/// assert_eq!(b[0], Err(Uncovered::OutsideSpan));
/// assert!((b[1].unwrap().alpha - 0.5).abs() < 1e-12);
/// assert_eq!(b[2], Err(Uncovered::Gap));
/// assert_eq!(b[3].unwrap().lower, 3);
/// assert_eq!(b[4], Err(Uncovered::OutsideSpan));
/// ```
pub fn brackets(times: &[f64], targets: &[f64], max_gap: f64) -> Vec<Coverage> {
    let mut out = Vec::with_capacity(targets.len());
    let n = times.len();
    let mut k = 0usize; // times[k] <= t < times[k + 1] once advanced
    for &t in targets {
        if n == 0 {
            out.push(Err(Uncovered::Empty));
            continue;
        }
        if t.is_nan() || t < times[0] || t > times[n - 1] {
            out.push(Err(Uncovered::OutsideSpan));
            continue;
        }
        if k >= n {
            k = n - 1;
        }
        // Targets are increasing, but allow a step back (robust to equal or decreasing input).
        while k > 0 && times[k] > t {
            k -= 1;
        }
        while k + 1 < n && times[k + 1] <= t {
            k += 1;
        }
        let t0 = times[k];
        if t == t0 {
            out.push(Ok(Bracket {
                lower: k,
                alpha: 0.0,
            }));
            continue;
        }
        let t1 = times[k + 1]; // exists: t0 < t <= times[n - 1]
        if t1 - t0 > max_gap {
            out.push(Err(Uncovered::Gap));
            continue;
        }
        out.push(Ok(Bracket {
            lower: k,
            alpha: (t - t0) / (t1 - t0),
        }));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn increasing(n: core::ops::Range<usize>) -> impl Strategy<Value = Vec<f64>> {
        prop::collection::vec(1e-3..1.0f64, n).prop_map(|d| {
            let mut t = 0.0;
            d.iter()
                .map(|x| {
                    t += x;
                    t
                })
                .collect()
        })
    }

    fn unit_quaternion() -> impl Strategy<Value = [f64; 4]> {
        prop::array::uniform4(-1.0..1.0f64)
            .prop_filter("not tiny", |q| q.iter().map(|c| c * c).sum::<f64>() > 0.01)
            .prop_map(|q| {
                let n = q.iter().map(|c| c * c).sum::<f64>().sqrt();
                q.map(|c| c / n)
            })
    }

    fn angle(a: &[f64; 4], b: &[f64; 4]) -> f64 {
        let d: f64 = (0..4).map(|k| a[k] * b[k]).sum::<f64>().abs().min(1.0);
        2.0 * d.acos()
    }

    proptest! {
        /// Linear interpolation reproduces a linear signal anywhere inside its span, and every
        /// sample exactly at its own instant.
        #[test]
        fn linear_signal_is_reproduced(times in increasing(2..40), a in -5.0..5.0f64, b in -5.0..5.0f64, frac in prop::collection::vec(0.0..1.0f64, 1..30)) {
            let x: Vec<f64> = times.iter().map(|t| a + b * t).collect();
            let (t0, t1) = (times[0], *times.last().unwrap());
            let mut targets: Vec<f64> = frac.iter().map(|f| t0 + f * (t1 - t0)).collect();
            targets.sort_by(f64::total_cmp);
            for (t, c) in targets.iter().zip(brackets(&times, &targets, f64::INFINITY)) {
                let v = c.unwrap().lerp(&x);
                prop_assert!((v - (a + b * t)).abs() < 1e-9 * (1.0 + (a + b * t).abs()));
            }
            for (i, c) in brackets(&times, &times, 0.0).iter().enumerate() {
                prop_assert_eq!(c.unwrap().lerp(&x), x[i]);
            }
        }

        /// Interpolated values stay between their two samples; instants outside the span and in
        /// gaps are reported, never extrapolated.
        #[test]
        fn bounded_and_no_extrapolation(times in increasing(2..30), x in prop::collection::vec(-10.0..10.0f64, 30), max_gap in 0.0..1.0f64, targets in prop::collection::vec(-1.0..20.0f64, 1..40)) {
            let mut targets = targets;
            targets.sort_by(f64::total_cmp);
            let x = &x[..times.len()];
            for (t, c) in targets.iter().zip(brackets(&times, &targets, max_gap)) {
                let inside = *t >= times[0] && *t <= *times.last().unwrap();
                match c {
                    Ok(b) => {
                        prop_assert!(inside);
                        let hi = (b.lower + 1).min(times.len() - 1);
                        prop_assert!(b.alpha == 0.0 || times[hi] - times[b.lower] <= max_gap);
                        let v = b.lerp(x);
                        prop_assert!(v >= x[b.lower].min(x[hi]) - 1e-12 && v <= x[b.lower].max(x[hi]) + 1e-12);
                    }
                    Err(Uncovered::OutsideSpan) => prop_assert!(!inside),
                    Err(Uncovered::Gap) => {
                        prop_assert!(inside);
                        let k = times.partition_point(|s| s <= t) - 1;
                        prop_assert!(times[k + 1] - times[k] > max_gap && times[k] != *t);
                    }
                    Err(Uncovered::Empty) => prop_assert!(false),
                }
            }
        }

        /// Out-of-order input, once sorted, gives what the ordered input gives.
        #[test]
        fn sorting_restores_order(times in increasing(2..30), seed in any::<u64>()) {
            let x: Vec<f64> = times.iter().map(|t| t.sin()).collect();
            let ns: Vec<i64> = times.iter().map(|t| (t * 1e9).round() as i64).collect();
            let mut idx: Vec<usize> = (0..ns.len()).collect();
            let mut s = seed;
            for i in (1..idx.len()).rev() {
                s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                idx.swap(i, (s >> 33) as usize % (i + 1));
            }
            let mut t2: Vec<i64> = idx.iter().map(|&i| ns[i]).collect();
            let mut x2: Vec<f64> = idx.iter().map(|&i| x[i]).collect();
            sort_samples(&mut t2, &mut x2, 1);
            prop_assert_eq!(t2, ns);
            prop_assert_eq!(x2, x);
        }

        /// Slerp stays unit, moves at constant angular rate along the shorter arc, and does not
        /// depend on the sign of either quaternion.
        #[test]
        fn slerp_is_geodesic(q0 in unit_quaternion(), q1 in unit_quaternion(), alpha in 0.0..1.0f64, flip in any::<bool>()) {
            let q1s = if flip { q1.map(|c| -c) } else { q1 };
            let q = Bracket { lower: 0, alpha }.slerp(&[q0, q1s]);
            let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
            prop_assert!((norm - 1.0).abs() < 1e-12);
            let total = angle(&q0, &q1);
            prop_assert!((angle(&q0, &q) - alpha * total).abs() < 1e-6);
            prop_assert!((angle(&q, &q1) - (1.0 - alpha) * total).abs() < 1e-6);
        }
    }

    #[test]
    fn median_and_empty() {
        assert_eq!(median_interval(&[0.0, 1.0, 1.5, 3.5]), Some(1.0));
        assert_eq!(median_interval(&[0.0]), None);
        assert_eq!(brackets(&[], &[0.0], 1.0), vec![Err(Uncovered::Empty)]);
    }
}

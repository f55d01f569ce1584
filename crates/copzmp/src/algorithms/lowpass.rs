//! Zero-lag Butterworth low-pass filter: a digital Butterworth filter run forward and then
//! backward over a whole signal (the "dual-pass" filter of D. A. Winter, *Biomechanics and Motor
//! Control of Human Movement*, 4th ed., Wiley 2009, §3.4.4), so the phase lags of the two passes
//! cancel.
//!
//! **Design.** Order `N` per pass (1 ≤ `N` ≤ [`MAX_ORDER`]). The analogue prototype
//! `|H(jΩ)|² = 1 / (1 + (Ω/Ω_c)^{2N})` is mapped to the digital domain by the bilinear transform
//! with pre-warping, `Ω_c = tan(π f_c / f_s)`, and factored into second-order sections (one
//! first-order section when `N` is odd), run in transposed direct form II.
//!
//! **Cut-off correction.** Two passes square the magnitude response, so the −3 dB point of the
//! pair falls below the single pass's. Winter (§3.4.4.3) corrects the design cut-off by
//! `C = (2^{1/n} − 1)^{1/4}` for `n` passes of a second-order filter, applied to the warped
//! frequency: `Ω_design = tan(π f_c / f_s) / C`. The same derivation for order `N` gives
//! `C = (2^{1/n} − 1)^{1/(2N)}` ([`winter_correction`]); with it the **double pass** has exactly
//! `1/√2` amplitude gain at the requested `f_c` ([`ZeroLagLowPass::gain`]).
//!
//! **Edge padding.** Before the forward pass the signal is extended at each end by `3 (N + 1)`
//! samples, the odd (point-symmetric) reflection about the end value:
//! `x[−j] = 2 x[0] − x[j]`, `x[n−1+j] = 2 x[n−1] − x[n−1−j]`, `j = 1…3(N+1)`; each pass starts
//! from the steady state of a constant input equal to its first value. The padding is removed
//! after the backward pass. This is exactly what `scipy.signal.filtfilt(b, a, x)` does with its
//! defaults (`padtype="odd"`, `padlen = 3·max(len(a), len(b))`, `method="pad"`), and the tests
//! compare with it to 1e-9. A signal must be longer than the padding.
//!
//! **Allocation.** [`ZeroLagLowPass::new`] computes the coefficients once; filtering
//! ([`ZeroLagLowPass::filter_in_place`], [`ZeroLagLowPass::filter`]) uses fixed-size stack
//! buffers and allocates nothing.
//!
//! ```
//! use copzmp::algorithms::lowpass::ZeroLagLowPass;
//! // 6 Hz cut-off on a 100 Hz signal, second order per pass (fourth order overall, zero lag).
//! let filter = ZeroLagLowPass::new(2, 6.0, 100.0).unwrap();
//! let mut x: Vec<f64> = (0..200).map(|k| (k as f64 * 0.05).sin()).collect();
//! filter.filter_in_place(&mut x).unwrap();
//! assert!((filter.gain(6.0) - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);
//! ```

/// Largest order per pass accepted (the double pass then has order 16).
pub const MAX_ORDER: usize = 8;
/// Sections of the largest order.
const MAX_SECTIONS: usize = MAX_ORDER.div_ceil(2);
/// Samples of padding for the largest order, `3 (MAX_ORDER + 1)`.
const MAX_PAD: usize = 3 * (MAX_ORDER + 1);
/// Order per pass used when none is given (Winter's second-order filter, run twice).
pub const DEFAULT_ORDER: usize = 2;

/// Why a filter cannot be built or applied.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FilterError {
    /// The order is outside `1..=MAX_ORDER`.
    #[error("filter order {order} is outside 1..={MAX_ORDER}")]
    Order {
        /// The order given.
        order: usize,
    },
    /// The cut-off is not strictly between 0 and the Nyquist frequency.
    #[error("cut-off {cutoff_hz} Hz must be > 0 and below the Nyquist frequency {nyquist_hz} Hz (sample rate {sample_rate_hz} Hz)")]
    Cutoff {
        /// The cut-off given, Hz.
        cutoff_hz: f64,
        /// Half the sample rate, Hz.
        nyquist_hz: f64,
        /// The sample rate, Hz.
        sample_rate_hz: f64,
    },
    /// The sample rate is not a finite positive number.
    #[error("sample rate {sample_rate_hz} Hz must be finite and > 0")]
    SampleRate {
        /// The sample rate given, Hz.
        sample_rate_hz: f64,
    },
    /// The signal is not longer than the edge padding.
    #[error("a signal of {samples} samples is too short for zero-lag filtering (at least {needed} needed: the edge padding is {padding})")]
    TooShort {
        /// Samples given.
        samples: usize,
        /// Samples needed.
        needed: usize,
        /// Padding at each end, samples.
        padding: usize,
    },
    /// A value of the signal is NaN or infinite.
    #[error("sample {index} of the signal is not finite ({value})")]
    NotFinite {
        /// 0-based sample.
        index: usize,
        /// The value.
        value: f64,
    },
    /// The output slice does not have the input's length.
    #[error("output of {output} samples for an input of {input}")]
    Length {
        /// Input samples.
        input: usize,
        /// Output samples.
        output: usize,
    },
}

/// One second-order section `(b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Section {
    b: [f64; 3],
    a: [f64; 2],
}

impl Section {
    /// Transposed direct form II step (the form of `scipy.signal.lfilter`).
    #[inline]
    fn step(&self, z: &mut [f64; 2], x: f64) -> f64 {
        let y = self.b[0] * x + z[0];
        z[0] = self.b[1] * x - self.a[0] * y + z[1];
        z[1] = self.b[2] * x - self.a[1] * y;
        y
    }

    /// State after an infinitely long constant input `x`: output `g x`, `g` the DC gain.
    fn steady_state(&self, x: f64) -> ([f64; 2], f64) {
        let g = (self.b[0] + self.b[1] + self.b[2]) / (1.0 + self.a[0] + self.a[1]);
        let y = g * x;
        let z1 = self.b[2] * x - self.a[1] * y;
        let z0 = self.b[1] * x - self.a[0] * y + z1;
        ([z0, z1], y)
    }

    /// Complex response at `e^{jω}`: `(re, im)`.
    fn response(&self, omega: f64) -> (f64, f64) {
        let (c1, s1) = (omega.cos(), -omega.sin());
        let (c2, s2) = ((2.0 * omega).cos(), -(2.0 * omega).sin());
        let nr = self.b[0] + self.b[1] * c1 + self.b[2] * c2;
        let ni = self.b[1] * s1 + self.b[2] * s2;
        let dr = 1.0 + self.a[0] * c1 + self.a[1] * c2;
        let di = self.a[0] * s1 + self.a[1] * s2;
        let d = dr * dr + di * di;
        ((nr * dr + ni * di) / d, (ni * dr - nr * di) / d)
    }
}

/// Winter's cut-off correction factor `C = (2^{1/passes} − 1)^{1/(2·order)}` (Winter 2009,
/// §3.4.4.3, for `order = 2`: `(2^{1/n} − 1)^{1/4}`, 0.802 for two passes). The design frequency
/// is the warped cut-off divided by `C`.
///
/// ```
/// let c = copzmp::algorithms::lowpass::winter_correction(2, 2);
/// assert!((c - 0.8022).abs() < 1e-4);
/// ```
pub fn winter_correction(order: usize, passes: usize) -> f64 {
    let n = passes.max(1) as f64;
    (2f64.powf(1.0 / n) - 1.0).powf(1.0 / (2.0 * order.max(1) as f64))
}

/// A zero-lag (forward–backward) Butterworth low-pass filter of a uniformly sampled signal; see
/// the [module documentation](self) for the design, the cut-off correction and the edge padding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZeroLagLowPass {
    order: usize,
    cutoff_hz: f64,
    sample_rate_hz: f64,
    sections: [Section; MAX_SECTIONS],
    section_count: usize,
    padding: usize,
}

impl ZeroLagLowPass {
    /// A filter of `order` per pass (1..=[`MAX_ORDER`]) whose double pass has its −3 dB point at
    /// `cutoff_hz` (Hz, `0 < cutoff_hz < sample_rate_hz / 2`) for a signal sampled at
    /// `sample_rate_hz` (Hz). The design cut-off is corrected as Winter prescribes
    /// ([`winter_correction`]).
    ///
    /// ```
    /// use copzmp::algorithms::lowpass::{FilterError, ZeroLagLowPass};
    /// assert!(ZeroLagLowPass::new(2, 6.0, 100.0).is_ok());
    /// assert!(matches!(ZeroLagLowPass::new(2, 60.0, 100.0), Err(FilterError::Cutoff { .. })));
    /// ```
    pub fn new(order: usize, cutoff_hz: f64, sample_rate_hz: f64) -> Result<Self, FilterError> {
        if order == 0 || order > MAX_ORDER {
            return Err(FilterError::Order { order });
        }
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
            return Err(FilterError::SampleRate { sample_rate_hz });
        }
        let nyquist_hz = sample_rate_hz / 2.0;
        if !(cutoff_hz.is_finite() && cutoff_hz > 0.0 && cutoff_hz < nyquist_hz) {
            return Err(FilterError::Cutoff {
                cutoff_hz,
                nyquist_hz,
                sample_rate_hz,
            });
        }
        // Pre-warped cut-off, corrected for the double pass (Winter 2009, §3.4.4.3).
        let w =
            (std::f64::consts::PI * cutoff_hz / sample_rate_hz).tan() / winter_correction(order, 2);
        let w2 = w * w;
        let mut sections = [Section::default(); MAX_SECTIONS];
        let pairs = order / 2;
        for (k, s) in sections.iter_mut().enumerate().take(pairs) {
            // Conjugate pole pair of the normalised Butterworth polynomial:
            // s² + q s + 1, q = 2 sin(π (2k+1) / (2N)); bilinear s = (1 − z⁻¹)/(1 + z⁻¹) / Ω.
            let q = 2.0 * (std::f64::consts::PI * (2 * k + 1) as f64 / (2 * order) as f64).sin();
            let a0 = 1.0 + q * w + w2;
            let b0 = w2 / a0;
            *s = Section {
                b: [b0, 2.0 * b0, b0],
                a: [2.0 * (w2 - 1.0) / a0, (1.0 - q * w + w2) / a0],
            };
        }
        let mut section_count = pairs;
        if order % 2 == 1 {
            // Real pole: Ω / (s + Ω).
            let b0 = w / (1.0 + w);
            sections[pairs] = Section {
                b: [b0, b0, 0.0],
                a: [(w - 1.0) / (w + 1.0), 0.0],
            };
            section_count += 1;
        }
        Ok(Self {
            order,
            cutoff_hz,
            sample_rate_hz,
            sections,
            section_count,
            padding: 3 * (order + 1),
        })
    }

    /// Order per pass.
    ///
    /// ```
    /// assert_eq!(copzmp::algorithms::lowpass::ZeroLagLowPass::new(4, 10.0, 1000.0).unwrap().order(), 4);
    /// ```
    pub fn order(&self) -> usize {
        self.order
    }

    /// The −3 dB frequency of the double pass, Hz (as given).
    ///
    /// ```
    /// assert_eq!(copzmp::algorithms::lowpass::ZeroLagLowPass::new(2, 10.0, 1000.0).unwrap().cutoff_hz(), 10.0);
    /// ```
    pub fn cutoff_hz(&self) -> f64 {
        self.cutoff_hz
    }

    /// Cut-off of one pass after Winter's correction, Hz: `f_s/π · atan(tan(π f_c/f_s) / C)`.
    /// Pass this (as `Wn = 2 f / f_s`) to `scipy.signal.butter` to get the same coefficients.
    ///
    /// ```
    /// let f = copzmp::algorithms::lowpass::ZeroLagLowPass::new(2, 6.0, 100.0).unwrap();
    /// assert!(f.design_cutoff_hz() > 6.0);
    /// ```
    pub fn design_cutoff_hz(&self) -> f64 {
        let pi = std::f64::consts::PI;
        let w =
            (pi * self.cutoff_hz / self.sample_rate_hz).tan() / winter_correction(self.order, 2);
        self.sample_rate_hz / pi * w.atan()
    }

    /// Sample rate the filter was designed for, Hz.
    ///
    /// ```
    /// assert_eq!(copzmp::algorithms::lowpass::ZeroLagLowPass::new(2, 10.0, 1000.0).unwrap().sample_rate_hz(), 1000.0);
    /// ```
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }

    /// Samples of odd-reflection padding at each end, `3 (order + 1)`; a signal needs at least
    /// one more sample than this.
    ///
    /// ```
    /// assert_eq!(copzmp::algorithms::lowpass::ZeroLagLowPass::new(2, 10.0, 1000.0).unwrap().padding(), 9);
    /// ```
    pub fn padding(&self) -> usize {
        self.padding
    }

    /// Amplitude gain of the forward–backward pair at `frequency_hz` (Hz): `|H(e^{jω})|²`,
    /// `ω = 2π f / f_s`, with zero phase. 1 at DC, `1/√2` at the cut-off.
    ///
    /// ```
    /// let f = copzmp::algorithms::lowpass::ZeroLagLowPass::new(2, 6.0, 100.0).unwrap();
    /// assert!((f.gain(0.0) - 1.0).abs() < 1e-12);
    /// assert!(f.gain(30.0) < 0.01);
    /// ```
    pub fn gain(&self, frequency_hz: f64) -> f64 {
        let omega = 2.0 * std::f64::consts::PI * frequency_hz / self.sample_rate_hz;
        let (mut re, mut im) = (1.0, 0.0);
        for s in &self.sections[..self.section_count] {
            let (r, i) = s.response(omega);
            (re, im) = (re * r - im * i, re * i + im * r);
        }
        re * re + im * im
    }

    /// Runs the cascade over one value.
    #[inline]
    fn step(&self, states: &mut [[f64; 2]; MAX_SECTIONS], x: f64) -> f64 {
        let mut v = x;
        for (s, z) in self.sections[..self.section_count]
            .iter()
            .zip(states.iter_mut())
        {
            v = s.step(z, v);
        }
        v
    }

    /// The cascade's steady state for a constant input `x` (each section fed the previous
    /// section's steady output, as `scipy.signal.sosfilt_zi`).
    fn steady_state(&self, x: f64) -> [[f64; 2]; MAX_SECTIONS] {
        let mut states = [[0.0; 2]; MAX_SECTIONS];
        let mut v = x;
        for (s, z) in self.sections[..self.section_count]
            .iter()
            .zip(states.iter_mut())
        {
            let (state, y) = s.steady_state(v);
            *z = state;
            v = y;
        }
        states
    }

    /// Filters `signal` (uniformly sampled at the design rate) in place: odd padding, forward
    /// pass, backward pass (see the [module documentation](self)). Allocates nothing.
    ///
    /// ```
    /// use copzmp::algorithms::lowpass::ZeroLagLowPass;
    /// let f = ZeroLagLowPass::new(2, 5.0, 100.0).unwrap();
    /// let mut x = vec![3.0; 50];
    /// f.filter_in_place(&mut x).unwrap();
    /// assert!(x.iter().all(|v| (v - 3.0).abs() < 1e-12)); // a constant passes unchanged
    /// ```
    pub fn filter_in_place(&self, signal: &mut [f64]) -> Result<(), FilterError> {
        let n = signal.len();
        let p = self.padding;
        if n <= p {
            return Err(FilterError::TooShort {
                samples: n,
                needed: p + 1,
                padding: p,
            });
        }
        if let Some((index, &value)) = signal.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(FilterError::NotFinite { index, value });
        }
        let (first, last) = (signal[0], signal[n - 1]);
        // Odd reflection at the end, kept before the signal is overwritten.
        let mut tail = [0.0; MAX_PAD];
        for (j, t) in tail.iter_mut().enumerate().take(p) {
            *t = 2.0 * last - signal[n - 2 - j];
        }
        // Forward pass over head padding, signal, tail padding.
        let head0 = 2.0 * first - signal[p];
        let mut states = self.steady_state(head0);
        for j in 0..p {
            self.step(&mut states, 2.0 * first - signal[p - j]);
        }
        for v in signal.iter_mut() {
            *v = self.step(&mut states, *v);
        }
        for t in tail.iter_mut().take(p) {
            *t = self.step(&mut states, *t);
        }
        // Backward pass from the end of the tail; the head's backward outputs are discarded.
        let mut states = self.steady_state(tail[p - 1]);
        for j in (0..p).rev() {
            self.step(&mut states, tail[j]);
        }
        for v in signal.iter_mut().rev() {
            *v = self.step(&mut states, *v);
        }
        Ok(())
    }

    /// Filters `input` into `output` (same length). Allocates nothing.
    ///
    /// ```
    /// use copzmp::algorithms::lowpass::ZeroLagLowPass;
    /// let f = ZeroLagLowPass::new(2, 5.0, 100.0).unwrap();
    /// let x: Vec<f64> = (0..100).map(|k| k as f64).collect();
    /// let mut y = vec![0.0; 100];
    /// f.filter(&x, &mut y).unwrap();
    /// assert!((y[50] - 50.0).abs() < 1.0); // a ramp passes (odd padding keeps the trend)
    /// ```
    pub fn filter(&self, input: &[f64], output: &mut [f64]) -> Result<(), FilterError> {
        if input.len() != output.len() {
            return Err(FilterError::Length {
                input: input.len(),
                output: output.len(),
            });
        }
        output.copy_from_slice(input);
        self.filter_in_place(output)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_have_unit_dc_gain() {
        for order in 1..=MAX_ORDER {
            let f = ZeroLagLowPass::new(order, 7.0, 250.0).unwrap();
            assert!((f.gain(0.0) - 1.0).abs() < 1e-12, "order {order}");
            // Winter's correction puts the double pass's −3 dB point at the requested cut-off.
            assert!(
                (f.gain(7.0) - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12,
                "order {order}: {}",
                f.gain(7.0)
            );
        }
    }

    #[test]
    fn short_and_bad_signals_are_errors() {
        let f = ZeroLagLowPass::new(2, 7.0, 250.0).unwrap();
        assert!(matches!(
            f.filter_in_place(&mut [0.0; 9]),
            Err(FilterError::TooShort { needed: 10, .. })
        ));
        let mut x = [0.0; 20];
        x[4] = f64::NAN;
        assert!(matches!(
            f.filter_in_place(&mut x),
            Err(FilterError::NotFinite { index: 4, .. })
        ));
        assert!(matches!(
            ZeroLagLowPass::new(0, 7.0, 250.0),
            Err(FilterError::Order { .. })
        ));
        assert!(matches!(
            ZeroLagLowPass::new(2, 7.0, f64::NAN),
            Err(FilterError::SampleRate { .. })
        ));
    }
}

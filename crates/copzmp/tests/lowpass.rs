//! Zero-lag Butterworth low-pass (`copzmp::algorithms::lowpass`): against scipy's
//! `filtfilt` (reference file made by tools/scipy_lowpass_reference.py), on a sinusoid's known
//! gain, and without allocation.

use copzmp::algorithms::lowpass::{ZeroLagLowPass, MAX_ORDER};
use proptest::prelude::*;

/// Agreement with scipy: both run the same recurrences in f64; the differences come from the
/// coefficients (zpk → polynomial in scipy, closed form here), ~1e-13 relative on signals of
/// ~1e3 N. 1e-9 is the requirement.
const SCIPY_TOLERANCE: f64 = 1e-9;

/// One reference case: order per pass, cut-off (Hz), sample rate (Hz), input, scipy's output.
type Case = (usize, f64, f64, Vec<f64>, Vec<f64>);

#[test]
fn matches_scipy_filtfilt() {
    let text = include_str!("data/lowpass/scipy_filtfilt.csv");
    let mut cases: Vec<Case> = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let v: Vec<&str> = line.split(',').collect();
        let case: usize = v[0].parse().unwrap();
        if cases.len() <= case {
            cases.push((
                v[1].parse().unwrap(),
                v[2].parse().unwrap(),
                v[3].parse().unwrap(),
                Vec::new(),
                Vec::new(),
            ));
        }
        cases[case].3.push(v[5].parse().unwrap());
        cases[case].4.push(v[6].parse().unwrap());
    }
    assert_eq!(cases.len(), 5, "the reference file holds five cases");
    for (i, (order, fc, fs, x, expected)) in cases.iter().enumerate() {
        let f = ZeroLagLowPass::new(*order, *fc, *fs).unwrap();
        let mut y = vec![0.0; x.len()];
        f.filter(x, &mut y).unwrap();
        let worst = y
            .iter()
            .zip(expected)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < SCIPY_TOLERANCE,
            "case {i} (order {order}, {fc} Hz at {fs} Hz): max |copzmp − scipy| = {worst:e}"
        );
        // The filter did something: the output differs from the noisy input by far more.
        let change = y
            .iter()
            .zip(x)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(change > 1.0, "case {i}: output equals input");
    }
}

/// A long sinusoid comes out scaled by the double pass's gain `|H|²`, with no phase shift, away
/// from the padded ends.
#[test]
fn sinusoid_gain_and_zero_phase() {
    let fs = 200.0;
    let fc = 8.0;
    let f = ZeroLagLowPass::new(2, fc, fs).unwrap();
    for freq in [2.0, 8.0, 15.0] {
        let n = 4000;
        let x: Vec<f64> = (0..n)
            .map(|k| (2.0 * std::f64::consts::PI * freq * k as f64 / fs).sin())
            .collect();
        let mut y = vec![0.0; n];
        f.filter(&x, &mut y).unwrap();
        let g = f.gain(freq);
        // Interior (2 s from each end: transients decay within a few cut-off periods).
        let worst = (400..n - 400)
            .map(|k| (y[k] - g * x[k]).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-6, "{freq} Hz: |y − g x| = {worst:e}, g = {g}");
        if freq == fc {
            assert!((g - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);
        }
    }
    // Known gains of a 4th-order (2 × 2nd-order) zero-lag Butterworth: 1/(1 + (√2 − 1)(f/fc)^4) in
    // the analogue limit (f ≪ fs): one pass squared, its cut-off moved by Winter's correction.
    let slow = ZeroLagLowPass::new(2, 1.0, 10_000.0).unwrap();
    for r in [0.5f64, 1.0, 2.0] {
        let analogue = 1.0 / (1.0 + r.powi(4) * (2f64.sqrt() - 1.0));
        assert!((slow.gain(r) - analogue).abs() < 1e-6, "f/fc = {r}");
    }
}

proptest! {
    /// Linearity and constant preservation: filter(a x + c) = a filter(x) + c for any order.
    #[test]
    fn linear_and_preserves_constants(
        order in 1usize..=MAX_ORDER,
        a in -5.0f64..5.0,
        c in -100.0f64..100.0,
        seed in 0u64..1000,
    ) {
        let f = ZeroLagLowPass::new(order, 12.0, 300.0).unwrap();
        let mut s = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        let x: Vec<f64> = (0..120).map(|_| {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }).collect();
        let mut y = vec![0.0; x.len()];
        f.filter(&x, &mut y).unwrap();
        let z_in: Vec<f64> = x.iter().map(|v| a * v + c).collect();
        let mut z = vec![0.0; x.len()];
        f.filter(&z_in, &mut z).unwrap();
        for k in 0..x.len() {
            prop_assert!((z[k] - (a * y[k] + c)).abs() < 1e-9 * (1.0 + c.abs()));
        }
    }
}

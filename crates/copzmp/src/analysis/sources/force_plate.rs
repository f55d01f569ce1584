//! `kind = "force_plate"`: a force plate of a C3D file, resampled at the recording's times
//! (nearest plate sample, [`nearest_plate_sample`]) once they are known: the wrench on the
//! subject, lab (world) frame; the plate's top is the contact's plane.

use std::path::Path;

use super::{AnalysisError, ContactSource, LoadContext, SampleInputs, TIME_TOLERANCE};
use crate::analysis::Status;
use crate::io::c3d::{C3dError, ForcePlateSeries, PlateSign};
use crate::spatial::{Plane, Wrench};

/// A force plate, its series kept until [`ContactSource::align`] resamples it.
#[derive(Debug, Clone)]
pub struct ForcePlate {
    /// 0-based plate index in its file.
    pub plate: usize,
    /// The plate's top surface.
    pub surface: Plane,
    /// The plate series of its file (dropped once resampled).
    series: Option<ForcePlateSeries>,
    /// The wrench at each sample of the recording ([`Status::MissingData`] when no plate
    /// sample is within half a plate period of that time).
    pub wrenches: Vec<Result<Wrench, Status>>,
}

impl ForcePlate {
    /// Plate `plate` (0-based) of C3D file `file`, for contact `i`; with its `lowpass_hz`, the
    /// plate channels are filtered at the analog rate before the series is computed
    /// ([`LoadContext::c3d`]).
    pub(crate) fn load(
        i: usize,
        file: &Path,
        plate: usize,
        sign: PlateSign,
        cx: &mut LoadContext<'_>,
    ) -> Result<Self, AnalysisError> {
        let trial_file = cx.trial_file.clone();
        let (hz, key) = cx.contact_lowpass(i);
        let series = cx.c3d(file, sign, hz, &key)?;
        if plate >= series.plates.len() || series.is_empty() {
            return Err(AnalysisError::NoSuchPlate {
                file: trial_file,
                key: format!("contact[{i}].sensor.plate"),
                plate: plate + 1,
                file_c3d: file.display().to_string(),
                plates: series.plates.len(),
            });
        }
        // A plate the file cannot compute: the trial asked for it, so an error naming it.
        let Some(first) = series.sample(0, plate) else {
            let status = series.plates[plate].plate.clone().err();
            return Err(AnalysisError::C3d {
                file: file.display().to_string(),
                error: C3dError::NoUsablePlate {
                    reasons: format!(
                        "force plate {} (`contact[{i}].sensor.plate`): {}",
                        plate + 1,
                        status.map(|s| s.to_string()).unwrap_or_default()
                    ),
                },
            });
        };
        Ok(Self {
            plate,
            surface: first.surface,
            series: Some(series.clone()),
            wrenches: Vec::new(),
        })
    }
}

impl ContactSource for ForcePlate {
    fn kind(&self) -> &'static str {
        "force_plate"
    }

    #[inline]
    fn wrench(&self, sample: usize, _inputs: &SampleInputs<'_>) -> Result<Wrench, Status> {
        self.wrenches
            .get(sample)
            .copied()
            .unwrap_or(Err(Status::MissingData))
    }

    fn surface(&self) -> Option<Plane> {
        Some(self.surface)
    }

    fn align(&mut self, time: &[f64]) {
        if let Some(series) = self.series.take() {
            self.wrenches = resample_plate(&series, self.plate, time);
        }
    }
}

/// The plate sample to use at time `t` (s) for a plate series starting at `start` (s), sampled at
/// `rate` (Hz) with `len` samples: the **nearest** sample (no interpolation: a gait-lab plate at
/// 1 kHz against a 100–200 Hz motion is off by at most half a millisecond, and a nearest sample
/// is a wrench that was measured, with its CoP on the plate). `None` when `t` is more than half
/// a plate period (plus [`TIME_TOLERANCE`]) outside the series.
///
/// ```
/// use copzmp::analysis::sources::nearest_plate_sample;
/// assert_eq!(nearest_plate_sample(0.0123, 0.0, 1000.0, 100), Some(12));
/// assert_eq!(nearest_plate_sample(0.0126, 0.0, 1000.0, 100), Some(13));
/// assert_eq!(nearest_plate_sample(0.2, 0.0, 1000.0, 100), None);
/// ```
pub fn nearest_plate_sample(t: f64, start: f64, rate: f64, len: usize) -> Option<usize> {
    if len == 0 || !rate.is_finite() || rate <= 0.0 || !t.is_finite() || !start.is_finite() {
        return None;
    }
    let k = ((t - start) * rate).round();
    let k = k.clamp(0.0, (len - 1) as f64);
    let dt = (t - (start + k / rate)).abs();
    if dt <= 0.5 / rate + TIME_TOLERANCE {
        Some(k as usize)
    } else {
        None
    }
}

/// The wrench of plate `plate` of `series` at each time of `time` (nearest plate sample).
fn resample_plate(
    series: &ForcePlateSeries,
    plate: usize,
    time: &[f64],
) -> Vec<Result<Wrench, Status>> {
    time.iter()
        .map(|&t| {
            let k = nearest_plate_sample(t, series.start_time, series.rate, series.len())
                .ok_or(Status::MissingData)?;
            let w = series.sample(k, plate).ok_or(Status::MissingData)?.wrench;
            if w.is_finite() {
                Ok(w)
            } else {
                Err(Status::MissingData)
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::nearest_plate_sample;

    /// A 1 kHz plate from t = 0.1 s, 500 samples, against a 100 Hz motion from 0.1 s: every
    /// motion time lands on plate sample 10·i exactly, times between plate samples go to the
    /// nearer one, and motion times outside the plate record get none.
    #[test]
    fn plate_samples_at_motion_times() {
        let (start, rate, len) = (0.1, 1000.0, 500);
        for i in 0..50 {
            let t = 0.1 + i as f64 * 0.01;
            assert_eq!(
                nearest_plate_sample(t, start, rate, len),
                Some(10 * i),
                "t = {t}"
            );
        }
        assert_eq!(nearest_plate_sample(0.10249, start, rate, len), Some(2));
        assert_eq!(nearest_plate_sample(0.10251, start, rate, len), Some(3));
        // Last plate sample at 0.599 s: 0.5994 s is within half a period of it, 0.5996 s is not.
        assert_eq!(nearest_plate_sample(0.5994, start, rate, len), Some(499));
        assert_eq!(nearest_plate_sample(0.5996, start, rate, len), None);
        assert_eq!(nearest_plate_sample(0.0994, start, rate, len), None);
        assert_eq!(nearest_plate_sample(0.0996, start, rate, len), Some(0));
        assert_eq!(nearest_plate_sample(f64::NAN, start, rate, len), None);
        assert_eq!(nearest_plate_sample(0.2, start, 0.0, len), None);
        assert_eq!(nearest_plate_sample(0.2, start, rate, 0), None);
    }
}

//! Zero-lag low-pass filtering of analog channels (force-plate channels before the wrench and
//! CoP are computed), with [`crate::algorithms::lowpass::ZeroLagLowPass`].

use super::{Analog, C3d, C3dError};
use crate::algorithms::lowpass::{FilterError, ZeroLagLowPass};

/// Why analog channels cannot be filtered.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum AnalogFilterError {
    /// The filter cannot be built for the analog rate.
    #[error("low-pass filter of the analog channels ({rate} Hz): {source}")]
    Design {
        /// Analog rate, Hz.
        rate: f64,
        /// Why.
        source: FilterError,
    },
    /// A channel cannot be filtered (too short, not finite).
    #[error("low-pass filter of analog channel {channel} ({label:?}): {source}")]
    Channel {
        /// 1-based channel.
        channel: usize,
        /// Its label (empty when the file gives none).
        label: String,
        /// Why.
        source: FilterError,
    },
    /// The plates cannot be read (to know their channels).
    #[error(transparent)]
    C3d(#[from] C3dError),
}

impl Analog {
    /// Filters the 0-based `channels` in place with `filter` (designed for this rate). One
    /// buffer of a channel's length is allocated per call, none per sample.
    ///
    /// ```
    /// use copzmp::algorithms::lowpass::ZeroLagLowPass;
    /// use copzmp::io::c3d::Analog;
    /// let mut a = Analog { channel_count: 2, samples_per_frame: 1, rate: 100.0, labels: vec![],
    ///     units: vec![], values: (0..200).map(|k| (k % 2) as f64).collect() };
    /// a.lowpass_channels(&[1], &ZeroLagLowPass::new(2, 5.0, 100.0).unwrap()).unwrap();
    /// assert_eq!(a.sample(10)[0], 0.0); // channel 0 untouched
    /// ```
    pub fn lowpass_channels(
        &mut self,
        channels: &[usize],
        filter: &ZeroLagLowPass,
    ) -> Result<(), AnalogFilterError> {
        let n = self.sample_count();
        let stride = self.channel_count;
        let mut buf = vec![0.0; n];
        for &c in channels {
            if c >= stride {
                continue;
            }
            for (k, b) in buf.iter_mut().enumerate() {
                *b = self.values[k * stride + c];
            }
            filter
                .filter_in_place(&mut buf)
                .map_err(|source| AnalogFilterError::Channel {
                    channel: c + 1,
                    label: self.labels.get(c).cloned().unwrap_or_default(),
                    source,
                })?;
            for (k, b) in buf.iter().enumerate() {
                self.values[k * stride + c] = *b;
            }
        }
        Ok(())
    }
}

impl C3d {
    /// Low-pass filters every force-plate channel in place: zero-lag Butterworth of `order` per
    /// pass with its double-pass cut-off at `cutoff_hz` (Hz) at the analog rate. Filtering the
    /// channels before the plate calibration is the same as filtering forces and moments
    /// (the calibration is linear) and comes before the CoP, which is not.
    ///
    /// ```no_run
    /// let mut f = copzmp::io::c3d::C3d::read("walk.c3d").unwrap();
    /// f.lowpass_plate_channels(2, 20.0).unwrap();
    /// ```
    pub fn lowpass_plate_channels(
        &mut self,
        order: usize,
        cutoff_hz: f64,
    ) -> Result<(), AnalogFilterError> {
        let rate = self.analog.rate;
        let filter = ZeroLagLowPass::new(order, cutoff_hz, rate)
            .map_err(|source| AnalogFilterError::Design { rate, source })?;
        let mut channels: Vec<usize> = self
            .force_plates(&super::PlateOptions::default())?
            .plates
            .iter()
            .flat_map(|p| p.channels.iter().copied())
            .collect();
        channels.sort_unstable();
        channels.dedup();
        self.analog.lowpass_channels(&channels, &filter)
    }
}

//! `kind = "opensim_grf"`: the ground reaction of one body of an OpenSim `.mot` / `.sto` file
//! (`io::opensim::StorageTable::ground_reaction`), turned to lab axes and resampled at the
//! recording's times once they are known (the nearest row within half the file's local step):
//! the force on the subject at the CoP with the free moment, world frame. The contact's plane is
//! the trial's surface (the file holds no plate geometry). With the contact's `lowpass_hz` the
//! reaction is filtered as a plate's channels would be: the force and its moment about the lab
//! origin (`p × F + T`, linear in what the plate measured), not the CoP columns (which jump
//! where the foot lands and are a placeholder on unloaded rows).

use std::path::Path;

use super::{AnalysisError, ContactSource, LoadContext, SampleInputs, TIME_TOLERANCE};
use crate::algorithms::lowpass::{FilterError, ZeroLagLowPass, DEFAULT_ORDER};
use crate::analysis::Status;
use crate::io::lowpass::uniform_rate;
use crate::io::opensim::{GroundReaction, OpenSimAxes, StorageTable};
use crate::spatial::{Point3, Vec3, Wrench};

/// The ground reaction of one body of an OpenSim file.
#[derive(Debug, Clone)]
pub struct OpenSimGrf {
    /// Times of the file's rows, s.
    times: Vec<f64>,
    /// Its reactions, lab axes.
    reactions: Vec<GroundReaction>,
    /// The wrench at each sample of the recording ([`Status::MissingData`] when no row is within
    /// half a step of that time, or a value is not finite).
    pub wrenches: Vec<Result<Wrench, Status>>,
}

impl OpenSimGrf {
    /// Columns `<prefix>ground_force_v*`, `…_p*`, `<prefix>ground_torque_*` of `file`, in
    /// `axes`, for contact `i`; with its `lowpass_hz`, filtered by [`lowpass_reactions`].
    pub(crate) fn load(
        i: usize,
        file: &Path,
        prefix: &str,
        axes: OpenSimAxes,
        cx: &LoadContext<'_>,
    ) -> Result<Self, AnalysisError> {
        let table = StorageTable::read(file)?;
        let mut reactions = table.ground_reaction(prefix, axes)?;
        if let (Some(hz), key) = cx.contact_lowpass(i) {
            lowpass_reactions(table.time(), &mut reactions, DEFAULT_ORDER, hz).map_err(
                |problem| AnalysisError::Lowpass {
                    file: cx.trial_file.clone(),
                    key,
                    hz,
                    problem: format!("{}: {problem}", table.file),
                },
            )?;
        }
        Ok(Self {
            times: table.time().to_vec(),
            reactions,
            wrenches: Vec::new(),
        })
    }
}

/// Low-pass filters ground reactions sampled at `times` (uniform, s) in place: the zero-lag
/// Butterworth of `order` per pass with its double-pass cut-off at `cutoff_hz`
/// ([`ZeroLagLowPass`], Winter 2009 §3.4.4) applied to the six components of the force `F` and
/// of its moment about the origin `M_O = p × F + T` (Appendix I-A's transport of a moment, with
/// `p` the CoP and `T` the free moment), which is what filtering a plate's channels gives (the
/// calibration is linear). Each reaction is then `F` at the origin with moment `M_O` (the
/// contact computes its CoP from that wrench). `Err` says why not (a non-uniform step, a
/// cut-off at or above the Nyquist frequency, too few rows, a non-finite value and its time).
///
/// ```
/// use copzmp::analysis::sources::opensim_grf::lowpass_reactions;
/// use copzmp::io::opensim::GroundReaction;
/// use copzmp::spatial::{Point3, Vec3};
/// let times: Vec<f64> = (0..200).map(|k| k as f64 / 100.0).collect();
/// let mut r: Vec<GroundReaction> = (0..200).map(|k| GroundReaction {
///     force: Vec3::new(0.0, 0.0, 700.0 + if k % 2 == 0 { 50.0 } else { -50.0 }),
///     point: Point3::new(0.1, 0.0, 0.0), torque: Vec3::zeros() }).collect();
/// lowpass_reactions(&times, &mut r, 2, 6.0).unwrap();
/// assert!((r[100].force.z - 700.0).abs() < 1.0); // the 50 Hz alternation is gone
/// assert!(lowpass_reactions(&times, &mut r, 2, 60.0).unwrap_err().contains("Nyquist"));
/// ```
pub fn lowpass_reactions(
    times: &[f64],
    reactions: &mut [GroundReaction],
    order: usize,
    cutoff_hz: f64,
) -> Result<(), String> {
    let rate = uniform_rate(times)
        .map_err(|p| format!("low-pass filter needs a uniform `time` column: {p}"))?;
    let filter = ZeroLagLowPass::new(order, cutoff_hz, rate).map_err(|e| e.to_string())?;
    let mut channels: [Vec<f64>; 6] = std::array::from_fn(|_| Vec::with_capacity(reactions.len()));
    for r in reactions.iter() {
        let m = r.point.coords.cross(&r.force) + r.torque;
        for (c, v) in channels
            .iter_mut()
            .zip([r.force.x, r.force.y, r.force.z, m.x, m.y, m.z])
        {
            c.push(v);
        }
    }
    const NAMES: [&str; 6] = [
        "force x", "force y", "force z", "moment x", "moment y", "moment z",
    ];
    for (c, name) in channels.iter_mut().zip(NAMES) {
        filter.filter_in_place(c).map_err(|e| match e {
            FilterError::NotFinite { index, .. } => format!(
                "ground reaction {name} at time {} s (row {}): {e}",
                times[index],
                index + 1
            ),
            other => format!("ground reaction {name}: {other}"),
        })?;
    }
    for (k, r) in reactions.iter_mut().enumerate() {
        let v = |c: usize| Vec3::new(channels[c][k], channels[c + 1][k], channels[c + 2][k]);
        *r = GroundReaction {
            force: v(0),
            point: Point3::origin(),
            torque: v(3),
        };
    }
    Ok(())
}

/// The row of `times` (strictly increasing) nearest `t`, if within half the local step (plus
/// [`TIME_TOLERANCE`]).
///
/// ```
/// use copzmp::analysis::sources::opensim_grf::nearest_row;
/// let t = [0.0, 0.01, 0.02];
/// assert_eq!(nearest_row(&t, 0.0121), Some(1));
/// assert_eq!(nearest_row(&t, 0.5), None);
/// ```
pub fn nearest_row(times: &[f64], t: f64) -> Option<usize> {
    if times.is_empty() || !t.is_finite() {
        return None;
    }
    let k = times.partition_point(|&x| x < t);
    let candidates = [k.checked_sub(1), (k < times.len()).then_some(k)];
    let best = candidates
        .into_iter()
        .flatten()
        .min_by(|&a, &b| (times[a] - t).abs().total_cmp(&(times[b] - t).abs()))?;
    let step = if times.len() > 1 {
        let j = best.min(times.len() - 2);
        times[j + 1] - times[j]
    } else {
        0.0
    };
    ((times[best] - t).abs() <= 0.5 * step + TIME_TOLERANCE).then_some(best)
}

impl ContactSource for OpenSimGrf {
    fn kind(&self) -> &'static str {
        "opensim_grf"
    }

    #[inline]
    fn wrench(&self, sample: usize, _inputs: &SampleInputs<'_>) -> Result<Wrench, Status> {
        self.wrenches
            .get(sample)
            .copied()
            .unwrap_or(Err(Status::MissingData))
    }

    fn align(&mut self, time: &[f64]) {
        self.wrenches = time
            .iter()
            .map(|&t| {
                let r = self.reactions[nearest_row(&self.times, t).ok_or(Status::MissingData)?];
                let w = Wrench::new(r.force, r.torque, r.point);
                if w.is_finite() {
                    Ok(w)
                } else {
                    Err(Status::MissingData)
                }
            })
            .collect();
    }
}

//! `kind = "opensim_grf"`: the ground reaction of one body of an OpenSim `.mot` / `.sto` file
//! (`io::opensim::StorageTable::ground_reaction`), turned to lab axes and resampled at the
//! recording's times once they are known (the nearest row within half the file's local step):
//! the force on the subject at the CoP with the free moment, world frame. The contact's plane is
//! the trial's surface (the file holds no plate geometry).

use std::path::Path;

use super::{AnalysisError, ContactSource, SampleInputs, TIME_TOLERANCE};
use crate::analysis::Status;
use crate::io::opensim::{GroundReaction, OpenSimAxes, StorageTable};
use crate::spatial::Wrench;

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
    /// `axes`.
    pub(crate) fn load(
        file: &Path,
        prefix: &str,
        axes: OpenSimAxes,
    ) -> Result<Self, AnalysisError> {
        let table = StorageTable::read(file)?;
        let reactions = table.ground_reaction(prefix, axes)?;
        Ok(Self {
            times: table.time().to_vec(),
            reactions,
            wrenches: Vec::new(),
        })
    }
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

    /// The times of the file's rows.
    fn own_times(&self) -> Option<Vec<f64>> {
        Some(self.times.clone())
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

//! `kind = "world_wrench"`: six columns `<prefix>.fx fy fz mx my mz` of a CSV file, the contact
//! wrench in world coordinates with its moment about the world origin (a simulator's contact
//! force, or a wrench already computed elsewhere).

use std::path::Path;

use super::{cells, AnalysisError, ContactSource, LoadContext, SampleInputs};
use crate::analysis::Status;
use crate::spatial::{Point3, Vec3, Wrench};

/// A contact wrench read as it is (world frame, moment about the origin).
#[derive(Debug, Clone, PartialEq)]
pub struct WorldWrench {
    /// Index into the recording's tables.
    pub table: usize,
    /// Column indices of `fx fy fz mx my mz`.
    pub columns: [usize; 6],
}

impl WorldWrench {
    /// Reads the columns of `<prefix>.*` in `file` for contact `i`, low-pass filtered with its
    /// `lowpass_hz` ([`LoadContext::lowpass_columns`]).
    pub(crate) fn load(
        i: usize,
        file: &Path,
        prefix: &str,
        cx: &mut LoadContext<'_>,
    ) -> Result<Self, AnalysisError> {
        let table = cx.table(file)?;
        let columns = cx.columns(table, prefix, ["fx", "fy", "fz", "mx", "my", "mz"])?;
        let (hz, key) = cx.contact_lowpass(i);
        cx.lowpass_columns(table, &columns, hz, &key)?;
        Ok(Self { table, columns })
    }
}

impl ContactSource for WorldWrench {
    fn kind(&self) -> &'static str {
        "world_wrench"
    }

    #[inline]
    fn wrench(&self, sample: usize, inputs: &SampleInputs<'_>) -> Result<Wrench, Status> {
        let v = cells(&inputs.tables[self.table], &self.columns, sample)?;
        Ok(Wrench::new(
            Vec3::new(v[0], v[1], v[2]),
            Vec3::new(v[3], v[4], v[5]),
            Point3::origin(),
        ))
    }
}

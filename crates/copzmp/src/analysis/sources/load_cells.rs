//! `kind = "load_cells"`: load cells in a sole at known points (`<prefix>.f<k>`, 1-axis normal
//! forces, or `<prefix>.f<k>.x y z`, 3-axis forces in the sole frame), summed by
//! [`LoadCellSet`] (eqs. 2–3); the sole pose comes from the model's kinematics.

use std::path::Path;

use super::{cell, AnalysisError, ContactSource, LoadContext, SampleInputs};
use crate::analysis::Status;
use crate::contact::load_cells::LoadCellSet;
use crate::spatial::{Point3, Vec3, Wrench};

/// The load cells of one sole.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadCells {
    /// Index into the recording's tables.
    pub table: usize,
    /// Column of each cell (1-axis: one per cell; 3-axis: `x y z` per cell).
    pub columns: Vec<usize>,
    /// Contact point of each cell, m, sole frame.
    pub positions: Vec<Point3>,
    /// 3-axis cells (else 1-axis, normal force).
    pub three_axis: bool,
}

impl LoadCells {
    /// The cells of contact `i` at `cells` (sole frame, m) with `axes` (1 or 3) force
    /// components each, low-pass filtered with its `lowpass_hz` ([`LoadContext::lowpass_columns`]).
    pub(crate) fn load(
        i: usize,
        file: &Path,
        prefix: &str,
        cells: &[[f64; 3]],
        axes: u8,
        cx: &mut LoadContext<'_>,
    ) -> Result<Self, AnalysisError> {
        let table = cx.table(file)?;
        let mut columns = Vec::with_capacity(cells.len() * usize::from(axes));
        for k in 1..=cells.len() {
            if axes == 3 {
                columns.extend(cx.columns(table, &format!("{prefix}.f{k}"), ["x", "y", "z"])?);
            } else {
                columns.push(cx.column(table, &format!("{prefix}.f{k}"))?);
            }
        }
        let (hz, key) = cx.contact_lowpass(i);
        cx.lowpass_columns(table, &columns, hz, &key)?;
        Ok(Self {
            table,
            columns,
            positions: cells.iter().map(|c| Point3::from(*c)).collect(),
            three_axis: axes == 3,
        })
    }
}

impl ContactSource for LoadCells {
    fn kind(&self) -> &'static str {
        "load_cells"
    }

    #[inline]
    fn wrench(&self, sample: usize, inputs: &SampleInputs<'_>) -> Result<Wrench, Status> {
        let Some(world_from_sole) = inputs.sole else {
            return Err(Status::NoFootprint);
        };
        let t = &inputs.tables[self.table];
        // Every cell present first (a missing one is the sample's status), then summed.
        for &c in &self.columns {
            cell(t, c, sample)?;
        }
        let value = |c: usize| cell(t, c, sample).unwrap_or(0.0);
        let cells = LoadCellSet::new(&self.positions);
        let w = if self.three_axis {
            cells.contact_wrench_3axis(
                self.columns
                    .chunks_exact(3)
                    .map(|c| Vec3::new(value(c[0]), value(c[1]), value(c[2]))),
                &world_from_sole,
            )
        } else {
            cells.contact_wrench(self.columns.iter().map(|&c| value(c)), &world_from_sole)
        };
        Ok(w)
    }
}

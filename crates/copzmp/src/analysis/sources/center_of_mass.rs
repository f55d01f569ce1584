//! `[body] kind = "com"`: a CoM trajectory (`com.x y z`, `com.ax ay az`, optionally
//! `hdot.x y z`, the rate of angular momentum about the CoM) and the total mass: the
//! gravito-inertial wrench of eqs. (8)–(9) directly.

use std::path::Path;

use super::{cells, AnalysisError, BodySource, BodyWorkspace, ContactFrames, LoadContext};
use crate::analysis::Status;
use crate::balance::gravito_inertial_wrench;
use crate::io::table::Table;
use crate::spatial::{Point3, Vec3, Wrench};

/// A CoM trajectory with its mass.
#[derive(Debug, Clone, PartialEq)]
pub struct CenterOfMass {
    /// Index into the recording's tables.
    pub table: usize,
    /// Columns of the CoM position, world, m.
    pub com: [usize; 3],
    /// Columns of the CoM velocity, world, m/s (optional: central differences without).
    pub velocity: Option<[usize; 3]>,
    /// The table's `time` column (for the central differences).
    pub time: Option<usize>,
    /// Columns of the CoM acceleration, world, m/s².
    pub acceleration: [usize; 3],
    /// Columns of the rate of angular momentum about the CoM, world axes, N·m.
    pub angular_momentum_rate: Option<[usize; 3]>,
    /// Total mass, kg.
    pub mass: f64,
    /// Gravity, m/s², world.
    pub gravity: Vec3,
}

impl CenterOfMass {
    /// The CoM columns of `file`, total mass `mass` (kg); with `[body] lowpass_hz` every column
    /// read is low-pass filtered ([`LoadContext::lowpass_columns`]).
    pub(crate) fn load(
        file: &Path,
        mass: f64,
        cx: &mut LoadContext<'_>,
    ) -> Result<Self, AnalysisError> {
        let table = cx.table(file)?;
        let com = cx.columns(table, "com", ["x", "y", "z"])?;
        let acceleration = cx.columns(table, "com", ["ax", "ay", "az"])?;
        let t = cx.table_at(table);
        let has_velocity = t.index_of("com.vx").is_some()
            || t.index_of("com.vy").is_some()
            || t.index_of("com.vz").is_some();
        let time = t.index_of("time");
        let angular_momentum_rate = if t.index_of("hdot.x").is_some()
            || t.index_of("hdot.y").is_some()
            || t.index_of("hdot.z").is_some()
        {
            Some(cx.columns(table, "hdot", ["x", "y", "z"])?)
        } else {
            None
        };
        let velocity = if has_velocity {
            Some(cx.columns(table, "com", ["vx", "vy", "vz"])?)
        } else {
            None
        };
        // The CoM velocity columns, when given, are filtered with the positions.
        let mut read: Vec<usize> = com.iter().chain(&acceleration).copied().collect();
        read.extend(angular_momentum_rate.iter().flatten());
        read.extend(velocity.iter().flatten());
        cx.lowpass_columns(table, &read, cx.trial.motion_lowpass_hz, "body.lowpass_hz")?;
        Ok(Self {
            table,
            com,
            velocity,
            time,
            acceleration,
            angular_momentum_rate,
            mass,
            gravity: cx.trial.gravity,
        })
    }
}

impl CenterOfMass {
    /// The CoM velocity at `sample`: the `com.v*` columns, else the central difference of the
    /// positions over the neighbouring rows (one-sided at the ends). `None` when a cell is
    /// missing or the table has one row.
    fn velocity(&self, t: &Table, sample: usize) -> Option<Vec3> {
        if let Some(v) = &self.velocity {
            let v = cells(t, v, sample).ok()?;
            return Some(Vec3::new(v[0], v[1], v[2]));
        }
        let n = t.rows();
        let time = self.time?;
        if n < 2 || sample >= n {
            return None;
        }
        let (a, b) = if sample == 0 {
            (0, 1)
        } else if sample + 1 >= n {
            (n - 2, n - 1)
        } else {
            (sample - 1, sample + 1)
        };
        let pa = cells(t, &self.com, a).ok()?;
        let pb = cells(t, &self.com, b).ok()?;
        let ta = cells(t, &[time], a).ok()?[0];
        let tb = cells(t, &[time], b).ok()?[0];
        Some(Vec3::new(pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]) / (tb - ta))
    }
}

impl BodySource for CenterOfMass {
    fn kind(&self) -> &'static str {
        "com"
    }

    /// Eqs. (8)–(9) from the row's CoM, its acceleration and `dH_G/dt` (0 when not given).
    #[inline]
    fn gravito_inertial(
        &self,
        sample: usize,
        tables: &[Table],
        ws: &mut BodyWorkspace,
        _frames: &mut ContactFrames<'_>,
    ) -> Result<Wrench, Status> {
        let t = &tables[self.table];
        ws.com_velocity = self.velocity(t, sample);
        let g = cells(t, &self.com, sample)?;
        let a = cells(t, &self.acceleration, sample)?;
        let h = match &self.angular_momentum_rate {
            Some(c) => cells(t, c, sample)?,
            None => [0.0; 3],
        };
        Ok(gravito_inertial_wrench(
            self.mass,
            Point3::new(g[0], g[1], g[2]),
            Vec3::new(a[0], a[1], a[2]),
            Vec3::new(h[0], h[1], h[2]),
            self.gravity,
        ))
    }
}

//! Zero-lag low-pass filtering of sampled files: the columns of a [`Table`] (motion, F/T and
//! load-cell files), with [`crate::algorithms::lowpass::ZeroLagLowPass`]. The time base must be
//! uniform; a missing cell cannot be filtered and is an error naming its line and column.

use super::table::Table;
use crate::algorithms::lowpass::{FilterError, ZeroLagLowPass};

/// Largest deviation of a time step from the mean step, relative, for a time base to count as
/// uniform: 1 % covers times printed with 4–5 significant digits (5e-5 s on a 5 ms step).
pub const UNIFORM_STEP_TOLERANCE: f64 = 0.01;

/// Why a table cannot be filtered.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TableFilterError {
    /// The time column is absent, too short or not uniform.
    #[error("{file}: low-pass filter needs a uniform `{column}` column: {problem}")]
    TimeBase {
        /// File name.
        file: String,
        /// The time column's name.
        column: String,
        /// What is wrong.
        problem: String,
    },
    /// A column cannot be filtered.
    #[error("{file}:{line}: column `{column}`: {source}")]
    Column {
        /// File name.
        file: String,
        /// 1-based line of the offending row (of the first row when it is not one row's fault).
        line: u64,
        /// Column name.
        column: String,
        /// Why.
        source: FilterError,
    },
}

/// The sample rate of a uniform time base, Hz: `(n − 1) / (t_last − t_first)`, after checking
/// every step is within [`UNIFORM_STEP_TOLERANCE`] of the mean. `Err` says why not.
///
/// ```
/// assert_eq!(copzmp::io::lowpass::uniform_rate(&[0.0, 0.01, 0.02]).unwrap(), 100.0);
/// assert!(copzmp::io::lowpass::uniform_rate(&[0.0, 0.01, 0.03]).is_err());
/// ```
pub fn uniform_rate(times: &[f64]) -> Result<f64, String> {
    let n = times.len();
    if n < 2 {
        return Err(format!("{n} samples"));
    }
    let mean = (times[n - 1] - times[0]) / (n - 1) as f64;
    if !(mean.is_finite() && mean > 0.0) {
        return Err(format!("times run from {} to {} s", times[0], times[n - 1]));
    }
    for (k, w) in times.windows(2).enumerate() {
        let step = w[1] - w[0];
        let close = (step - mean).abs() <= UNIFORM_STEP_TOLERANCE * mean; // false for NaN
        if !close {
            return Err(format!(
                "step {step} s between rows {} and {} differs from the mean step {mean} s by more than {} %",
                k + 1,
                k + 2,
                100.0 * UNIFORM_STEP_TOLERANCE
            ));
        }
    }
    Ok(1.0 / mean)
}

/// Whether a motion column is a quaternion component (`….qw`, `….qx`, `….qy`, `….qz`): a linear
/// filter ignores the unit norm and the `q ≡ −q` sign ambiguity, so these are left as they are.
///
/// ```
/// assert!(copzmp::io::lowpass::is_quaternion_column("base.qw"));
/// assert!(!copzmp::io::lowpass::is_quaternion_column("base.x"));
/// ```
pub fn is_quaternion_column(name: &str) -> bool {
    [".qw", ".qx", ".qy", ".qz"]
        .iter()
        .any(|s| name.ends_with(s))
}

impl Table {
    /// Filters every column except `time_column` and those `skip` selects, in place, with a
    /// zero-lag Butterworth of `order` per pass whose double pass has its −3 dB point at
    /// `cutoff_hz`, at the table's sample rate (from `time_column`, which must be uniform).
    ///
    /// ```
    /// use copzmp::io::table::Table;
    /// let csv = (0..100).map(|k| format!("{},{}\n", k as f64 / 100.0, (k % 2) as f64)).collect::<String>();
    /// let mut t = Table::from_reader("x.csv", format!("time,x\n{csv}").as_bytes()).unwrap();
    /// t.lowpass_columns("time", 2, 5.0, |_| false).unwrap();
    /// assert!((t.column("x").unwrap()[50] - 0.5).abs() < 0.05); // the 50 Hz alternation is gone
    /// ```
    pub fn lowpass_columns(
        &mut self,
        time_column: &str,
        order: usize,
        cutoff_hz: f64,
        skip: impl Fn(&str) -> bool,
    ) -> Result<(), TableFilterError> {
        let ti = self.index_of(time_column);
        let columns: Vec<usize> = (0..self.names().len())
            .filter(|&c| Some(c) != ti && !skip(&self.names()[c]))
            .collect();
        self.lowpass_column_indices(time_column, order, cutoff_hz, &columns)
    }

    /// Filters the columns of index `columns` in place (as [`Table::lowpass_columns`]; the
    /// time column is never filtered, even if listed). The filter is designed once, at the rate
    /// of `time_column`, which must be uniform ([`uniform_rate`]).
    /// Runs at load time, not per sample.
    ///
    /// ```
    /// use copzmp::io::table::Table;
    /// let csv = (0..100).map(|k| format!("{},{},{}\n", k as f64 / 100.0, (k % 2) as f64, (k % 2) as f64)).collect::<String>();
    /// let mut t = Table::from_reader("x.csv", format!("time,x,y\n{csv}").as_bytes()).unwrap();
    /// t.lowpass_column_indices("time", 2, 5.0, &[2]).unwrap();
    /// assert_eq!(t.column("x").unwrap()[50], 0.0); // `x` untouched
    /// assert!((t.column("y").unwrap()[50] - 0.5).abs() < 0.05);
    /// ```
    pub fn lowpass_column_indices(
        &mut self,
        time_column: &str,
        order: usize,
        cutoff_hz: f64,
        columns: &[usize],
    ) -> Result<(), TableFilterError> {
        let file = self.file().to_string();
        let time_err = |problem: String| TableFilterError::TimeBase {
            file: file.clone(),
            column: time_column.to_string(),
            problem,
        };
        let ti = self
            .index_of(time_column)
            .ok_or_else(|| time_err("no such column".to_string()))?;
        let rate = uniform_rate(self.column_at(ti).unwrap_or(&[])).map_err(time_err)?;
        let first_line = self.line_of_row(0);
        let filter = ZeroLagLowPass::new(order, cutoff_hz, rate).map_err(|source| {
            TableFilterError::Column {
                file: file.clone(),
                line: first_line,
                column: time_column.to_string(),
                source,
            }
        })?;
        for &c in columns {
            if c == ti {
                continue;
            }
            let result = match self.column_at_mut(c) {
                Some(col) => filter.filter_in_place(col),
                None => Ok(()),
            };
            if let Err(source) = result {
                let line = match source {
                    FilterError::NotFinite { index, .. } => self.line_of_row(index),
                    _ => first_line,
                };
                return Err(TableFilterError::Column {
                    file,
                    line,
                    column: self.names().get(c).cloned().unwrap_or_default(),
                    source,
                });
            }
        }
        Ok(())
    }
}

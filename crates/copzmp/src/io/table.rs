//! Numeric CSV tables with named columns: the common reader of motion, sensor and truth files
//! (`docs/formats.md`).
//!
//! Columns are found by name, in any order. Storage is column-major so a column is a slice.
//! Text where a number is expected is an error naming the file, line and column. Cells that hold
//! `nan`, `NaN` or nothing are *kept* as missing values and listed in [`Table::missing`], so a
//! caller can mark those samples instead of rejecting the whole file (or call
//! [`Table::require_complete`] to reject it).

use std::fmt;
use std::io::Read;
use std::path::Path;

/// Most columns a table may have: far above any motion file (a 50-joint robot with velocities and
/// accelerations has ~170), low enough that a hostile header cannot make us allocate much.
pub const MAX_COLUMNS: usize = 10_000;

/// A cell that held no number (`nan`, `NaN` or empty).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MissingCell {
    /// 1-based line in the file (the header is line 1).
    pub line: u64,
    /// Column index (0-based) in the table.
    pub column: usize,
}

/// Errors reading a table. Every variant names the file; most name the line and the column.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TableError {
    /// The file could not be opened or read.
    #[error("{file}: {error}")]
    Io {
        /// File name.
        file: String,
        /// The I/O error (in the message, so not repeated as a source: a chain prints it once).
        error: std::io::Error,
    },
    /// The CSV structure is broken (bad quoting, invalid UTF-8 in the header, …).
    #[error("{file}:{line}: malformed CSV: {message}")]
    Malformed {
        /// File name.
        file: String,
        /// 1-based line.
        line: u64,
        /// What the CSV parser said.
        message: String,
    },
    /// The file has no header row.
    #[error("{file}: empty file, expected a header row")]
    Empty {
        /// File name.
        file: String,
    },
    /// A header cell is empty or a name appears twice.
    #[error("{file}:1: column {index} {problem}")]
    BadHeader {
        /// File name.
        file: String,
        /// 0-based column index.
        index: usize,
        /// "is empty" or "`x` appears twice".
        problem: String,
    },
    /// More columns than [`MAX_COLUMNS`].
    #[error("{file}:1: {count} columns, more than the {max} accepted")]
    TooManyColumns {
        /// File name.
        file: String,
        /// Number of header cells.
        count: usize,
        /// The bound.
        max: usize,
    },
    /// A row with a different number of cells than the header.
    #[error("{file}:{line}: {found} cells, but the header has {expected}")]
    RaggedRow {
        /// File name.
        file: String,
        /// 1-based line.
        line: u64,
        /// Header cells.
        expected: usize,
        /// Cells in this row.
        found: usize,
    },
    /// A cell that is not a number.
    #[error("{file}:{line}: column `{column}`: `{value}` is not a number")]
    NotANumber {
        /// File name.
        file: String,
        /// 1-based line.
        line: u64,
        /// Column name.
        column: String,
        /// The cell's text (truncated to 40 characters).
        value: String,
    },
    /// A required column is absent.
    #[error("{file}: missing column `{column}`")]
    MissingColumn {
        /// File name.
        file: String,
        /// Column name.
        column: String,
    },
    /// A cell with no number where one is required.
    #[error("{file}:{line}: column `{column}` has no value (NaN or empty)")]
    MissingValue {
        /// File name.
        file: String,
        /// 1-based line.
        line: u64,
        /// Column name.
        column: String,
    },
    /// A column that must increase strictly does not.
    #[error(
        "{file}:{line}: column `{column}` is not strictly increasing ({previous} then {value})"
    )]
    NotIncreasing {
        /// File name.
        file: String,
        /// 1-based line.
        line: u64,
        /// Column name.
        column: String,
        /// Value on the line before.
        previous: f64,
        /// Value on this line.
        value: f64,
    },
}

/// A numeric table read from CSV.
#[derive(Clone, PartialEq)]
pub struct Table {
    file: String,
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
    missing: Vec<MissingCell>,
}

impl fmt::Debug for Table {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Table")
            .field("file", &self.file)
            .field("columns", &self.names)
            .field("rows", &self.rows())
            .field("missing", &self.missing.len())
            .finish()
    }
}

impl Table {
    /// Reads a CSV file.
    pub fn read_csv(path: &Path) -> Result<Self, TableError> {
        let file = path.display().to_string();
        let reader = std::fs::File::open(path).map_err(|error| TableError::Io {
            file: file.clone(),
            error,
        })?;
        Self::from_reader(&file, std::io::BufReader::with_capacity(1 << 16, reader))
    }

    /// Reads CSV from any reader; `file` names the source in error messages.
    ///
    /// ```
    /// use copzmp::io::table::Table;
    /// let t = Table::from_reader("mem.csv", "time,a\n0.0,1.5\n0.1,nan\n".as_bytes()).unwrap();
    /// assert_eq!(t.column("a").unwrap()[0], 1.5);
    /// assert_eq!(t.missing().len(), 1);
    /// assert!(Table::from_reader("bad.csv", "time\nabc\n".as_bytes()).unwrap_err().to_string().contains("bad.csv:2"));
    /// ```
    pub fn from_reader<R: Read>(file: &str, reader: R) -> Result<Self, TableError> {
        let mut csv = csv::ReaderBuilder::new()
            .has_headers(false)
            .flexible(true)
            .trim(csv::Trim::All)
            .from_reader(reader);
        let mut record = csv::ByteRecord::new();
        let malformed = |e: csv::Error, line: u64| TableError::Malformed {
            file: file.to_owned(),
            line,
            message: e.to_string(),
        };
        let has_header = csv
            .read_byte_record(&mut record)
            .map_err(|e| malformed(e, 1))?;
        if !has_header {
            return Err(TableError::Empty {
                file: file.to_owned(),
            });
        }
        if record.len() > MAX_COLUMNS {
            return Err(TableError::TooManyColumns {
                file: file.to_owned(),
                count: record.len(),
                max: MAX_COLUMNS,
            });
        }
        let mut names: Vec<String> = Vec::with_capacity(record.len());
        // A set, not `names.contains`: the check was quadratic in the column count (10 000
        // columns took > 1 s under the fuzzer).
        let mut seen = std::collections::HashSet::with_capacity(record.len());
        for (index, cell) in record.iter().enumerate() {
            let name = String::from_utf8_lossy(cell).into_owned();
            if name.is_empty() {
                return Err(TableError::BadHeader {
                    file: file.to_owned(),
                    index,
                    problem: "is empty".into(),
                });
            }
            if !seen.insert(name.clone()) {
                return Err(TableError::BadHeader {
                    file: file.to_owned(),
                    index,
                    problem: format!("`{name}` appears twice"),
                });
            }
            names.push(name);
        }
        let width = names.len();
        let mut columns: Vec<Vec<f64>> = vec![Vec::new(); width];
        let mut missing = Vec::new();
        let mut line: u64 = 1;
        loop {
            let more = csv
                .read_byte_record(&mut record)
                .map_err(|e| malformed(e, line + 1))?;
            if !more {
                break;
            }
            line = record.position().map_or(line + 1, |p| p.line());
            if record.len() == 1 && record.get(0).is_some_and(|c| c.is_empty()) && width > 1 {
                continue; // blank line
            }
            if record.len() != width {
                return Err(TableError::RaggedRow {
                    file: file.to_owned(),
                    line,
                    expected: width,
                    found: record.len(),
                });
            }
            for (index, cell) in record.iter().enumerate() {
                let value = match parse_number(cell) {
                    Some(v) => v,
                    None if is_missing(cell) => {
                        missing.push(MissingCell {
                            line,
                            column: index,
                        });
                        f64::NAN
                    }
                    None => {
                        let text: String = String::from_utf8_lossy(cell).chars().take(40).collect();
                        return Err(TableError::NotANumber {
                            file: file.to_owned(),
                            line,
                            column: crate::io::escaped(&names[index]),
                            value: crate::io::escaped(&text),
                        });
                    }
                };
                columns[index].push(value);
            }
        }
        Ok(Self {
            file: file.to_owned(),
            names,
            columns,
            missing,
        })
    }

    /// A table from columns already in memory (numpy arrays, a simulator's log, a binary reader
    /// such as [`crate::io::mcap`]): `names[i]` heads `columns[i]`. Checked like a CSV file:
    /// names non-empty and unique, at most [`MAX_COLUMNS`], every column as long as the first; a
    /// NaN is a missing cell and an infinity is rejected, both named by the line the row would
    /// have in a CSV file (row + 2). `file` names the table in errors.
    ///
    /// ```
    /// use copzmp::io::table::Table;
    /// let t = Table::from_columns("arrays", vec!["time".into(), "x".into()], vec![vec![0.0, 0.1], vec![1.0, f64::NAN]]).unwrap();
    /// assert_eq!((t.rows(), t.missing().len()), (2, 1));
    /// assert_eq!(t.column("x").unwrap()[0], 1.0);
    /// assert!(t.require_complete(&["x"]).unwrap_err().to_string().contains("arrays:3"));
    /// assert!(Table::from_columns("arrays", vec!["x".into(), "x".into()], vec![vec![], vec![]]).is_err());
    /// assert!(Table::from_columns("arrays", vec!["a".into()], vec![]).is_err());
    /// ```
    pub fn from_columns(
        file: &str,
        names: Vec<String>,
        columns: Vec<Vec<f64>>,
    ) -> Result<Self, TableError> {
        let bad = |index: usize, problem: String| TableError::BadHeader {
            file: file.to_owned(),
            index,
            problem,
        };
        if names.is_empty() {
            return Err(TableError::Empty {
                file: file.to_owned(),
            });
        }
        if names.len() > MAX_COLUMNS {
            return Err(TableError::TooManyColumns {
                file: file.to_owned(),
                count: names.len(),
                max: MAX_COLUMNS,
            });
        }
        if names.len() != columns.len() {
            return Err(bad(
                names.len().min(columns.len()),
                format!("{} names for {} columns", names.len(), columns.len()),
            ));
        }
        let rows = columns.first().map_or(0, Vec::len);
        let mut seen = std::collections::HashSet::with_capacity(names.len());
        for (index, (name, column)) in names.iter().zip(&columns).enumerate() {
            if name.is_empty() {
                return Err(bad(index, "is empty".into()));
            }
            if !seen.insert(name.as_str()) {
                return Err(bad(index, format!("`{name}` appears twice")));
            }
            if column.len() != rows {
                return Err(bad(
                    index,
                    format!(
                        "`{name}` has {} rows, the first column {rows}",
                        column.len()
                    ),
                ));
            }
        }
        let mut missing = Vec::new();
        for row in 0..rows {
            for (column, values) in columns.iter().enumerate() {
                let v = values[row];
                if v.is_nan() {
                    missing.push(MissingCell {
                        line: row as u64 + 2,
                        column,
                    });
                } else if v.is_infinite() {
                    return Err(TableError::NotANumber {
                        file: file.to_owned(),
                        line: row as u64 + 2,
                        column: names[column].clone(),
                        value: v.to_string(),
                    });
                }
            }
        }
        Ok(Self {
            file: file.to_owned(),
            names,
            columns,
            missing,
        })
    }

    /// The name of the source file.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// Number of data rows.
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// Column names, in file order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Index of a column, if present.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// A column by name (missing cells are NaN and listed in [`Table::missing`]).
    pub fn column(&self, name: &str) -> Result<&[f64], TableError> {
        self.optional_column(name)
            .ok_or_else(|| TableError::MissingColumn {
                file: self.file.clone(),
                column: name.to_owned(),
            })
    }

    /// A column by name, or `None` if the table has no such column.
    pub fn optional_column(&self, name: &str) -> Option<&[f64]> {
        self.index_of(name).map(|i| self.columns[i].as_slice())
    }

    /// Column by index.
    pub fn column_at(&self, index: usize) -> Option<&[f64]> {
        self.columns.get(index).map(Vec::as_slice)
    }

    /// Column by index, mutable (to filter it in place, [`crate::io::lowpass`]).
    pub fn column_at_mut(&mut self, index: usize) -> Option<&mut [f64]> {
        self.columns.get_mut(index).map(Vec::as_mut_slice)
    }

    /// Cells that held no number, in file order.
    pub fn missing(&self) -> &[MissingCell] {
        &self.missing
    }

    /// The 1-based file line of data row `row` (blank lines are skipped when reading, so this
    /// is exact only for files without blank lines; errors use the exact line).
    pub fn line_of_row(&self, row: usize) -> u64 {
        row as u64 + 2
    }

    /// Rejects the table if any cell of the named columns (all columns when `names` is empty)
    /// is missing, naming the first such cell.
    pub fn require_complete(&self, names: &[&str]) -> Result<(), TableError> {
        for cell in &self.missing {
            let name = &self.names[cell.column];
            if names.is_empty() || names.contains(&name.as_str()) {
                return Err(TableError::MissingValue {
                    file: self.file.clone(),
                    line: cell.line,
                    column: name.clone(),
                });
            }
        }
        Ok(())
    }

    /// Checks that column `name` exists, has no missing value and increases strictly (a time
    /// column), naming the first offending line.
    ///
    /// ```
    /// use copzmp::io::table::Table;
    /// let t = Table::from_reader("t.csv", "time\n0.0\n0.2\n0.1\n".as_bytes()).unwrap();
    /// let e = t.require_increasing("time").unwrap_err().to_string();
    /// assert!(e.contains("t.csv:4"), "{e}");
    /// ```
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // `!(b > a)` also rejects NaN, on purpose
    pub fn require_increasing(&self, name: &str) -> Result<&[f64], TableError> {
        self.require_complete(&[name])?;
        let column = self.column(name)?;
        for (row, pair) in column.windows(2).enumerate() {
            // Not greater, NaN included.
            if pair[1].partial_cmp(&pair[0]) != Some(core::cmp::Ordering::Greater) {
                return Err(TableError::NotIncreasing {
                    file: self.file.clone(),
                    line: self.line_of_row(row + 1),
                    column: name.to_owned(),
                    previous: pair[0],
                    value: pair[1],
                });
            }
        }
        Ok(column)
    }

    /// Three columns `<prefix>x`, `<prefix>y`, `<prefix>z` style: returns the slices for
    /// `prefix` + each suffix, e.g. `columns3("base.", ["x", "y", "z"])`.
    pub fn columns3(&self, prefix: &str, suffixes: [&str; 3]) -> Result<[&[f64]; 3], TableError> {
        Ok([
            self.column(&format!("{prefix}{}", suffixes[0]))?,
            self.column(&format!("{prefix}{}", suffixes[1]))?,
            self.column(&format!("{prefix}{}", suffixes[2]))?,
        ])
    }
}

fn is_missing(cell: &[u8]) -> bool {
    cell.is_empty() || cell.eq_ignore_ascii_case(b"nan")
}

fn parse_number(cell: &[u8]) -> Option<f64> {
    let text = std::str::from_utf8(cell).ok()?;
    let v: f64 = text.parse().ok()?;
    // "nan" parses as NaN: treat it as missing, not as a number. "inf" is rejected as text.
    if v.is_finite() {
        Some(v)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Result<Table, TableError> {
        Table::from_reader("x.csv", text.as_bytes())
    }

    /// A table from columns is the table of the same values written as CSV: names, values,
    /// missing cells and their lines; and the CSV reader's checks hold.
    #[test]
    fn from_columns_is_the_csv_table_of_the_same_values() {
        let csv = read("time,a,b\n0,1.5,\n0.1,-2,3\n0.2,,4\n").unwrap();
        let cols = Table::from_columns(
            "x.csv",
            vec!["time".into(), "a".into(), "b".into()],
            vec![
                vec![0.0, 0.1, 0.2],
                vec![1.5, -2.0, f64::NAN],
                vec![f64::NAN, 3.0, 4.0],
            ],
        )
        .unwrap();
        assert_eq!(cols.names(), csv.names());
        for name in ["time", "a", "b"] {
            let (x, y) = (cols.column(name).unwrap(), csv.column(name).unwrap());
            assert!(x
                .iter()
                .zip(y)
                .all(|(p, q)| p == q || (p.is_nan() && q.is_nan())));
        }
        assert_eq!(
            cols.require_complete(&[]).unwrap_err().to_string(),
            csv.require_complete(&[]).unwrap_err().to_string()
        );
        let t = |names: Vec<&str>, columns: Vec<Vec<f64>>| {
            Table::from_columns("m", names.into_iter().map(String::from).collect(), columns)
        };
        assert!(matches!(t(vec![], vec![]), Err(TableError::Empty { .. })));
        assert!(matches!(
            t(vec!["a", "a"], vec![vec![], vec![]]),
            Err(TableError::BadHeader { .. })
        ));
        assert!(matches!(
            t(vec!["a", ""], vec![vec![], vec![]]),
            Err(TableError::BadHeader { .. })
        ));
        assert!(matches!(
            t(vec!["a", "b"], vec![vec![1.0], vec![]]),
            Err(TableError::BadHeader { index: 1, .. })
        ));
        assert!(matches!(
            t(vec!["a", "b"], vec![vec![1.0]]),
            Err(TableError::BadHeader { index: 1, .. })
        ));
        assert!(matches!(
            t(vec!["a"], vec![vec![0.0, f64::INFINITY]]),
            Err(TableError::NotANumber { line: 3, .. })
        ));
    }

    #[test]
    fn reads_columns_by_name_in_any_order() {
        let t = read("b,time,a\n1,0,2\n3,1,4\n").unwrap();
        assert_eq!(t.column("a").unwrap(), &[2.0, 4.0]);
        assert_eq!(t.column("time").unwrap(), &[0.0, 1.0]);
        assert_eq!(t.rows(), 2);
    }

    #[test]
    fn errors_name_file_line_and_column() {
        let e = read("time,a\n0,1\n1,x1\n").unwrap_err();
        assert!(
            matches!(&e, TableError::NotANumber { line: 3, column, .. } if column == "a"),
            "{e}"
        );
        let e = read("time,a\n0,1\n1\n").unwrap_err();
        assert!(matches!(
            e,
            TableError::RaggedRow {
                line: 3,
                expected: 2,
                found: 1,
                ..
            }
        ));
        let e = read("time,time\n").unwrap_err();
        assert!(matches!(e, TableError::BadHeader { index: 1, .. }));
        assert!(matches!(read("").unwrap_err(), TableError::Empty { .. }));
        assert!(matches!(
            read("a\n1\n").unwrap().column("b").unwrap_err(),
            TableError::MissingColumn { .. }
        ));
    }

    #[test]
    fn infinities_are_rejected_and_nan_is_missing() {
        assert!(matches!(
            read("a\ninf\n").unwrap_err(),
            TableError::NotANumber { .. }
        ));
        let t = read("time,a\n0,NaN\n1,\n").unwrap();
        assert_eq!(
            t.missing(),
            &[
                MissingCell { line: 2, column: 1 },
                MissingCell { line: 3, column: 1 }
            ]
        );
        assert!(matches!(
            t.require_complete(&["a"]).unwrap_err(),
            TableError::MissingValue { line: 2, .. }
        ));
        assert!(t.require_complete(&["time"]).is_ok());
    }

    #[test]
    fn time_must_increase_strictly() {
        let t = read("time\n0\n1\n1\n").unwrap();
        assert!(matches!(
            t.require_increasing("time").unwrap_err(),
            TableError::NotIncreasing { line: 4, .. }
        ));
        let t = read("time\n0\nnan\n").unwrap();
        assert!(matches!(
            t.require_increasing("time").unwrap_err(),
            TableError::MissingValue { line: 3, .. }
        ));
    }

    #[test]
    fn too_many_columns_is_bounded() {
        let header: Vec<String> = (0..MAX_COLUMNS + 1).map(|i| format!("c{i}")).collect();
        let text = header.join(",") + "\n";
        assert!(matches!(
            read(&text).unwrap_err(),
            TableError::TooManyColumns { .. }
        ));
    }
}

//! OpenSim files: the `.mot` external-loads (ground reaction) writer, the `.trc` marker writer,
//! and a `.mot` / `.sto` reader (OpenSim "Storage" text format), written from OpenSim's format
//! documentation ("Storage (.sto) files", "Motion (.mot) files", "Marker (.trc) files",
//! "External Loads") and checked by loading the files with the OpenSim 4.6 Python package
//! (`tools/opensim_check.py`).
//!
//! **Storage format.** Header lines (the first is the table's name; `version=1`,
//! `nRows=…`, `nColumns=…` counting the time column, `inDegrees=yes|no`), a line `endheader`,
//! the column labels (tab-separated, the first `time`), then one row of numbers per sample.
//!
//! **Ground reactions.** Per plate `i` (1-based), nine columns: `i_ground_force_vx vy vz` (N,
//! the force of the ground on the subject), `i_ground_force_px py pz` (m, the CoP) and
//! `i_ground_torque_x y z` (N·m, the free moment about the CoP, `T_n · n` with `n` the plate's
//! surface normal): the three identifiers an OpenSim `ExternalForce` names with
//! `force_identifier = i_ground_force_v`, `point_identifier = i_ground_force_p`,
//! `torque_identifier = i_ground_torque_`, forces and points in ground. **Unloaded samples**
//! (normal force below the plate threshold, the CoP undefined) are written as zero force, zero
//! torque and the point at the plate's surface centre: no force is applied, and the point stays
//! on the plate so OpenSim's spline through the point columns does not swing through the lab
//! origin at each foot contact. No cell of a `.mot` is NaN.
//!
//! **Axes.** The lab is z-up; OpenSim is y-up. [`OpenSimAxes::YUp`] rotates every vector and
//! point by `R = Rx(−90°)`: `(x, y, z)_OpenSim = (x, z, −y)_lab` (lab x, the walking direction
//! of most labs, stays OpenSim's x). [`OpenSimAxes::Lab`] writes lab axes unchanged.

use std::io::Write;

use crate::spatial::{Point3, Vec3};

/// Axes of the written vectors and points.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OpenSimAxes {
    /// Lab axes as they are (z-up).
    #[default]
    Lab,
    /// OpenSim's y-up: `(x, y, z) → (x, z, −y)`.
    YUp,
}

impl OpenSimAxes {
    /// `v` in these axes (from lab axes).
    ///
    /// ```
    /// use copzmp::io::opensim::OpenSimAxes;
    /// use copzmp::spatial::Vec3;
    /// assert_eq!(OpenSimAxes::YUp.from_lab(Vec3::new(1.0, 2.0, 3.0)), Vec3::new(1.0, 3.0, -2.0));
    /// ```
    pub fn from_lab(self, v: Vec3) -> Vec3 {
        match self {
            Self::Lab => v,
            Self::YUp => Vec3::new(v.x, v.z, -v.y),
        }
    }

    /// `v` in lab axes (from these axes): the inverse of [`OpenSimAxes::from_lab`].
    ///
    /// ```
    /// use copzmp::io::opensim::OpenSimAxes;
    /// use copzmp::spatial::Vec3;
    /// let v = Vec3::new(0.3, -1.0, 2.0);
    /// assert_eq!(OpenSimAxes::YUp.to_lab(OpenSimAxes::YUp.from_lab(v)), v);
    /// ```
    pub fn to_lab(self, v: Vec3) -> Vec3 {
        match self {
            Self::Lab => v,
            Self::YUp => Vec3::new(v.x, -v.z, v.y),
        }
    }
}

/// One sample of one body's ground reaction: force (N), point of application (m) and torque
/// about the point (N·m), same axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundReaction {
    /// Force on the subject, N.
    pub force: Vec3,
    /// Point of application (the CoP), m.
    pub point: Point3,
    /// Torque about the point (the free moment), N·m.
    pub torque: Vec3,
}

/// Ground reactions of several bodies (plates) over one time base, ready for a `.mot` file.
#[derive(Debug, Clone, PartialEq)]
pub struct ExternalLoads {
    /// Sample times, s.
    pub time: Vec<f64>,
    /// Column prefix of each body (`1_`, `2_`, …; may be empty for one body).
    pub prefixes: Vec<String>,
    /// `samples[k · bodies + b]`: sample `k` of body `b`, in `axes`.
    pub samples: Vec<GroundReaction>,
    /// Axes of the vectors and points.
    pub axes: OpenSimAxes,
}

/// Column suffixes of one body, in file order.
pub const GROUND_REACTION_COLUMNS: [&str; 9] = [
    "ground_force_vx",
    "ground_force_vy",
    "ground_force_vz",
    "ground_force_px",
    "ground_force_py",
    "ground_force_pz",
    "ground_torque_x",
    "ground_torque_y",
    "ground_torque_z",
];

impl ExternalLoads {
    /// The plates of a C3D force-plate series, prefixes `1_`, `2_`, …, unloaded samples as the
    /// [module documentation](self) says.
    ///
    /// ```
    /// use copzmp::io::opensim::{ExternalLoads, OpenSimAxes};
    /// fn loads(s: &copzmp::io::c3d::ForcePlateSeries) -> ExternalLoads {
    ///     ExternalLoads::from_plates(s, OpenSimAxes::YUp)
    /// }
    /// ```
    pub fn from_plates(series: &super::c3d::ForcePlateSeries, axes: OpenSimAxes) -> Self {
        // Only the plates that can be computed (an unusable plate has no samples; its status is
        // in the series' warnings): prefixes keep the plate numbers.
        let usable: Vec<usize> = (0..series.plates.len())
            .filter(|&p| series.plates[p].plate.is_ok())
            .collect();
        let mut samples = Vec::with_capacity(series.len() * usable.len());
        for k in 0..series.len() {
            for &p in &usable {
                let Some(s) = series.sample(k, p) else {
                    continue; // unreachable: `usable` holds computable plates only
                };
                let lab = match &s.cop {
                    Ok(c) => GroundReaction {
                        force: s.wrench.force,
                        point: c.point,
                        torque: s.surface.normal.into_inner() * c.free_moment,
                    },
                    Err(_) => GroundReaction {
                        force: Vec3::zeros(),
                        point: s.surface.point,
                        torque: Vec3::zeros(),
                    },
                };
                samples.push(GroundReaction {
                    force: axes.from_lab(lab.force),
                    point: Point3::from(axes.from_lab(lab.point.coords)),
                    torque: axes.from_lab(lab.torque),
                });
            }
        }
        Self {
            time: (0..series.len()).map(|k| series.time(k)).collect(),
            prefixes: usable.iter().map(|p| format!("{}_", p + 1)).collect(),
            samples,
            axes,
        }
    }

    /// Number of bodies.
    ///
    /// ```
    /// use copzmp::io::opensim::{ExternalLoads, OpenSimAxes};
    /// let l = ExternalLoads { time: vec![], prefixes: vec!["1_".into()], samples: vec![], axes: OpenSimAxes::Lab };
    /// assert_eq!(l.bodies(), 1);
    /// ```
    pub fn bodies(&self) -> usize {
        self.prefixes.len()
    }

    /// Writes the loads as an OpenSim `.mot` file named `name` (its first header line).
    ///
    /// ```
    /// use copzmp::io::opensim::{ExternalLoads, GroundReaction, OpenSimAxes};
    /// use copzmp::spatial::{Point3, Vec3};
    /// let r = GroundReaction { force: Vec3::new(0.0, 0.0, 700.0), point: Point3::new(0.1, 0.2, 0.0), torque: Vec3::zeros() };
    /// let l = ExternalLoads { time: vec![0.0], prefixes: vec!["1_".into()], samples: vec![r], axes: OpenSimAxes::Lab };
    /// let mut out = Vec::new();
    /// l.write_mot("walk_grf", &mut out).unwrap();
    /// let text = String::from_utf8(out).unwrap();
    /// assert!(text.starts_with("walk_grf\nversion=1\nnRows=1\nnColumns=10\n"));
    /// ```
    pub fn write_mot(&self, name: &str, mut w: impl Write) -> std::io::Result<()> {
        let nb = self.bodies();
        let name = name.replace(['\n', '\r'], " ");
        writeln!(w, "{name}")?;
        writeln!(w, "version=1")?;
        writeln!(w, "nRows={}", self.time.len())?;
        writeln!(w, "nColumns={}", 1 + 9 * nb)?;
        writeln!(w, "inDegrees=no")?;
        writeln!(w, "endheader")?;
        let mut line = String::from("time");
        for p in &self.prefixes {
            for c in GROUND_REACTION_COLUMNS {
                line.push('\t');
                line.push_str(p);
                line.push_str(c);
            }
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
        let mut ryu = ryu::Buffer::new();
        let mut buf = Vec::with_capacity(64 * 1024);
        for (k, &t) in self.time.iter().enumerate() {
            buf.extend_from_slice(ryu.format(t).as_bytes());
            for r in &self.samples[k * nb..(k + 1) * nb] {
                let p = r.point;
                for v in [
                    r.force.x, r.force.y, r.force.z, p.x, p.y, p.z, r.torque.x, r.torque.y,
                    r.torque.z,
                ] {
                    buf.push(b'\t');
                    buf.extend_from_slice(ryu.format(v).as_bytes());
                }
            }
            buf.push(b'\n');
            if buf.len() > 60 * 1024 {
                w.write_all(&buf)?;
                buf.clear();
            }
        }
        w.write_all(&buf)
    }
}

/// Writes the 3-D points of a C3D file as an OpenSim `.trc` marker file (PathFileType 4), in
/// metres, in `axes`. A point the file marks invalid (negative residual) is written as `NaN`
/// in its three cells: OpenSim's own mark of a missing marker (its `TRCFileAdapter` reads it as
/// a gap; empty cells at the end of a row make it reject the row). The other points are written
/// as stored.
///
/// ```no_run
/// use copzmp::io::opensim::{write_trc, OpenSimAxes};
/// let f = copzmp::io::c3d::C3d::read("walk.c3d").unwrap();
/// write_trc(&f, "walk.trc", OpenSimAxes::YUp, std::io::stdout().lock()).unwrap();
/// ```
pub fn write_trc(
    file: &super::c3d::C3d,
    name: &str,
    axes: OpenSimAxes,
    mut w: impl Write,
) -> Result<(), TrcError> {
    let unit = file.length_unit().map_err(TrcError::C3d)?;
    let pts = &file.points;
    let rate = file.frame_rate;
    if !(rate > 0.0 && rate.is_finite()) {
        return Err(TrcError::Rate { rate });
    }
    let n = pts.count;
    let name = name.replace(['\n', '\r', '\t'], " ");
    let first = file.header.first_frame.max(1) as usize;
    let io = |e: std::io::Error| TrcError::Io(e);
    writeln!(w, "PathFileType\t4\t(X/Y/Z)\t{name}").map_err(io)?;
    writeln!(
        w,
        "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames"
    )
    .map_err(io)?;
    writeln!(
        w,
        "{rate}\t{rate}\t{}\t{n}\tm\t{rate}\t{first}\t{}",
        file.frame_count, file.frame_count
    )
    .map_err(io)?;
    let mut labels = String::from("Frame#\tTime");
    let mut axes_line = String::from("\t");
    for i in 0..n {
        let label = pts
            .labels
            .get(i)
            .filter(|l| !l.is_empty())
            .cloned()
            .unwrap_or_else(|| format!("M{}", i + 1))
            .replace(['\t', '\n', '\r'], " ");
        labels.push('\t');
        labels.push_str(&label);
        labels.push_str("\t\t");
        axes_line.push_str(&format!("\tX{0}\tY{0}\tZ{0}", i + 1));
    }
    writeln!(w, "{labels}").map_err(io)?;
    writeln!(w, "{axes_line}").map_err(io)?;
    writeln!(w).map_err(io)?;
    let mut ryu = ryu::Buffer::new();
    let mut buf = Vec::with_capacity(64 * 1024);
    let start = file.start_time();
    for f in 0..file.frame_count {
        buf.extend_from_slice(format!("{}\t", first + f).as_bytes());
        buf.extend_from_slice(ryu.format(start + f as f64 / rate).as_bytes());
        for i in 0..n {
            let [x, y, z, residual] = pts.data[f * n + i];
            if residual < 0.0 || ![x, y, z].iter().all(|v| v.is_finite()) {
                buf.extend_from_slice(b"\tNaN\tNaN\tNaN");
                continue;
            }
            let v = axes.from_lab(Vec3::new(x, y, z) * unit);
            for c in [v.x, v.y, v.z] {
                buf.push(b'\t');
                buf.extend_from_slice(ryu.format(c).as_bytes());
            }
        }
        buf.push(b'\n');
        if buf.len() > 60 * 1024 {
            w.write_all(&buf).map_err(io)?;
            buf.clear();
        }
    }
    w.write_all(&buf).map_err(io)
}

/// Why a `.trc` file cannot be written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TrcError {
    /// The C3D's units are unknown.
    #[error(transparent)]
    C3d(super::c3d::C3dError),
    /// The frame rate is unusable.
    #[error("no usable 3-D frame rate ({rate} Hz) for the .trc time column")]
    Rate {
        /// The rate, Hz.
        rate: f64,
    },
    /// Writing failed.
    #[error(transparent)]
    Io(std::io::Error),
}

/// Most columns a Storage file may have (a full-body model's states have a few hundred).
pub const MAX_STORAGE_COLUMNS: usize = 10_000;

/// Why a `.mot` / `.sto` file cannot be read. Every variant names the file; most the line and
/// column.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StorageError {
    /// The file cannot be read.
    #[error("{file}: {source}")]
    Io {
        /// File name.
        file: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// No `endheader` line.
    #[error("{file}: no `endheader` line (an OpenSim .mot/.sto header ends with it)")]
    NoEndHeader {
        /// File name.
        file: String,
    },
    /// The labels line is missing, empty, does not start with `time`, or repeats a label.
    #[error("{file}:{line}: column labels: {problem}")]
    BadLabels {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// What is wrong.
        problem: String,
    },
    /// A header value is malformed or contradicts the data.
    #[error("{file}:{line}: header `{key}`: {problem}")]
    BadHeader {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// The key (`nRows`, `nColumns`, `inDegrees`).
        key: String,
        /// What is wrong.
        problem: String,
    },
    /// A cell is not a number.
    #[error("{file}:{line}: column {column} ({label}): `{text}` is not a number")]
    BadNumber {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// Its label.
        label: String,
        /// The cell.
        text: String,
    },
    /// A row has the wrong number of cells.
    #[error("{file}:{line}: {found} cells, the labels line has {expected}")]
    RowLength {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// Cells found.
        found: usize,
        /// Labels.
        expected: usize,
    },
    /// Times are not strictly increasing (or not finite).
    #[error("{file}:{line}: time {time} is not finite or not after the previous row's")]
    Time {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// The time, s.
        time: f64,
    },
    /// A column the caller needs is absent.
    #[error("{file}: no column `{column}` (columns: {available})")]
    MissingColumn {
        /// File name.
        file: String,
        /// The column.
        column: String,
        /// The labels of the file, abbreviated.
        available: String,
    },
}

/// An OpenSim Storage table (`.mot`, `.sto`): labels and numeric columns.
#[derive(Debug, Clone, PartialEq)]
pub struct StorageTable {
    /// File name (for messages).
    pub file: String,
    /// Header lines before `endheader`, as written.
    pub header: Vec<String>,
    /// Column labels, `time` first.
    pub labels: Vec<String>,
    /// Columns, `columns[c][row]`; `columns[0]` is the time, s.
    pub columns: Vec<Vec<f64>>,
    /// `inDegrees=yes` in the header.
    pub in_degrees: bool,
}

impl StorageTable {
    /// Reads a `.mot` / `.sto` file.
    ///
    /// ```
    /// let e = copzmp::io::opensim::StorageTable::read("/nonexistent.mot").unwrap_err();
    /// assert!(e.to_string().contains("/nonexistent.mot"));
    /// ```
    pub fn read(path: impl AsRef<std::path::Path>) -> Result<Self, StorageError> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|source| StorageError::Io {
            file: file.clone(),
            source,
        })?;
        Self::parse(&file, &String::from_utf8_lossy(&bytes))
    }

    /// Parses the text of a `.mot` / `.sto` file named `file` (for messages). Cells are
    /// separated by tabs or spaces; blank lines after the labels are skipped.
    ///
    /// ```
    /// use copzmp::io::opensim::StorageTable;
    /// let t = StorageTable::parse("a.sto", "a\nversion=1\nnRows=2\nnColumns=2\nendheader\ntime\tx\n0\t1\n0.1\t2\n").unwrap();
    /// assert_eq!(t.column("x").unwrap(), &[1.0, 2.0]);
    /// ```
    pub fn parse(file: &str, text: &str) -> Result<Self, StorageError> {
        let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
        let mut header = Vec::new();
        let mut n_rows: Option<(usize, usize)> = None;
        let mut n_cols: Option<(usize, usize)> = None;
        let mut in_degrees = false;
        let mut ended = false;
        for (no, line) in lines.by_ref() {
            let l = line.trim();
            if l.eq_ignore_ascii_case("endheader") {
                ended = true;
                break;
            }
            if let Some((k, v)) = l.split_once('=') {
                let (k, v) = (k.trim(), v.trim());
                let bad = |problem: String| StorageError::BadHeader {
                    file: file.to_string(),
                    line: no,
                    key: k.to_string(),
                    problem,
                };
                match k {
                    "nRows" | "datarows" => {
                        n_rows = Some((
                            v.parse()
                                .map_err(|_| bad(format!("`{v}` is not a row count")))?,
                            no,
                        ))
                    }
                    "nColumns" | "datacolumns" => {
                        n_cols = Some((
                            v.parse()
                                .map_err(|_| bad(format!("`{v}` is not a column count")))?,
                            no,
                        ))
                    }
                    "inDegrees" => {
                        in_degrees = match v {
                            "yes" => true,
                            "no" => false,
                            _ => return Err(bad(format!("`{v}`: expected yes or no"))),
                        }
                    }
                    _ => {}
                }
            }
            header.push(line.to_string());
        }
        if !ended {
            return Err(StorageError::NoEndHeader {
                file: file.to_string(),
            });
        }
        // Labels: the first non-blank line after `endheader`.
        let (label_line, labels) = loop {
            match lines.next() {
                None => {
                    return Err(StorageError::BadLabels {
                        file: file.to_string(),
                        line: text.lines().count() + 1,
                        problem: "missing (the file ends after `endheader`)".to_string(),
                    })
                }
                Some((_, l)) if l.trim().is_empty() => continue,
                Some((no, l)) => break (no, split_cells(l)),
            }
        };
        let bad_labels = |problem: String| StorageError::BadLabels {
            file: file.to_string(),
            line: label_line,
            problem,
        };
        if labels.len() > MAX_STORAGE_COLUMNS {
            return Err(bad_labels(format!(
                "{} columns, more than the {MAX_STORAGE_COLUMNS} accepted",
                labels.len()
            )));
        }
        if !labels
            .first()
            .is_some_and(|l| l.eq_ignore_ascii_case("time"))
        {
            return Err(bad_labels(format!(
                "the first label is `{}`, expected `time`",
                labels.first().copied().unwrap_or("")
            )));
        }
        for (i, l) in labels.iter().enumerate() {
            if labels[..i].contains(l) {
                return Err(bad_labels(format!("`{l}` appears twice")));
            }
        }
        if let Some((n, no)) = n_cols {
            if n != labels.len() {
                return Err(StorageError::BadHeader {
                    file: file.to_string(),
                    line: no,
                    key: "nColumns".to_string(),
                    problem: format!("{n}, but the labels line has {} columns", labels.len()),
                });
            }
        }
        let mut columns: Vec<Vec<f64>> = vec![Vec::new(); labels.len()];
        let mut last_time = f64::NEG_INFINITY;
        for (no, line) in lines {
            if line.trim().is_empty() {
                continue;
            }
            let cells = split_cells(line);
            if cells.len() != labels.len() {
                return Err(StorageError::RowLength {
                    file: file.to_string(),
                    line: no,
                    found: cells.len(),
                    expected: labels.len(),
                });
            }
            for (c, cell) in cells.iter().enumerate() {
                let v: f64 = cell.parse().map_err(|_| StorageError::BadNumber {
                    file: file.to_string(),
                    line: no,
                    column: c + 1,
                    label: labels[c].to_string(),
                    text: cell.chars().take(40).collect(),
                })?;
                if c == 0 {
                    if !(v.is_finite() && v > last_time) {
                        return Err(StorageError::Time {
                            file: file.to_string(),
                            line: no,
                            time: v,
                        });
                    }
                    last_time = v;
                }
                columns[c].push(v);
            }
        }
        if let Some((n, no)) = n_rows {
            if n != columns[0].len() {
                return Err(StorageError::BadHeader {
                    file: file.to_string(),
                    line: no,
                    key: "nRows".to_string(),
                    problem: format!("{n}, but the file has {} data rows", columns[0].len()),
                });
            }
        }
        Ok(Self {
            file: file.to_string(),
            header,
            labels: labels.iter().map(|s| s.to_string()).collect(),
            columns,
            in_degrees,
        })
    }

    /// Sample times, s.
    ///
    /// ```
    /// use copzmp::io::opensim::StorageTable;
    /// let t = StorageTable::parse("a.sto", "a\nendheader\ntime x\n0 1\n").unwrap();
    /// assert_eq!(t.time(), &[0.0]);
    /// ```
    pub fn time(&self) -> &[f64] {
        &self.columns[0]
    }

    /// The column labelled `name`.
    ///
    /// ```
    /// use copzmp::io::opensim::StorageTable;
    /// let t = StorageTable::parse("a.sto", "a\nendheader\ntime x\n0 1\n").unwrap();
    /// assert!(t.column("y").unwrap_err().to_string().contains("no column `y`"));
    /// ```
    pub fn column(&self, name: &str) -> Result<&[f64], StorageError> {
        self.labels
            .iter()
            .position(|l| l == name)
            .map(|i| self.columns[i].as_slice())
            .ok_or_else(|| {
                let mut available = self.labels[..self.labels.len().min(12)].join(", ");
                if self.labels.len() > 12 {
                    available.push_str(", …");
                }
                StorageError::MissingColumn {
                    file: self.file.clone(),
                    column: name.to_string(),
                    available,
                }
            })
    }

    /// The ground reaction of the body whose columns start with `prefix` (e.g. `1_`, `r_`, or
    /// empty): `{prefix}ground_force_vx…`, `…_px…`, `{prefix}ground_torque_x…`, converted to lab
    /// axes from `axes`.
    ///
    /// ```
    /// use copzmp::io::opensim::{OpenSimAxes, StorageTable};
    /// let text = "g\nendheader\ntime\tground_force_vx\tground_force_vy\tground_force_vz\tground_force_px\tground_force_py\tground_force_pz\tground_torque_x\tground_torque_y\tground_torque_z\n0\t0\t700\t0\t0.1\t0\t-0.2\t0\t1\t0\n";
    /// let t = StorageTable::parse("g.mot", text).unwrap();
    /// let r = t.ground_reaction("", OpenSimAxes::YUp).unwrap();
    /// assert_eq!(r[0].force.z, 700.0); // OpenSim's y is the lab's z
    /// ```
    pub fn ground_reaction(
        &self,
        prefix: &str,
        axes: OpenSimAxes,
    ) -> Result<Vec<GroundReaction>, StorageError> {
        let cols: Vec<&[f64]> = GROUND_REACTION_COLUMNS
            .iter()
            .map(|c| self.column(&format!("{prefix}{c}")))
            .collect::<Result<_, _>>()?;
        Ok((0..self.time().len())
            .map(|k| {
                let v = |i: usize| Vec3::new(cols[i][k], cols[i + 1][k], cols[i + 2][k]);
                GroundReaction {
                    force: axes.to_lab(v(0)),
                    point: Point3::from(axes.to_lab(v(3))),
                    torque: axes.to_lab(v(6)),
                }
            })
            .collect())
    }
}

/// Cells of a line: tab-separated when it holds a tab, else whitespace-separated.
fn split_cells(line: &str) -> Vec<&str> {
    if line.contains('\t') {
        line.trim_end().split('\t').map(str::trim).collect()
    } else {
        line.split_whitespace().collect()
    }
}

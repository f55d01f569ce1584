//! The error of loading a trial's sources.

use std::path::PathBuf;

use crate::io::c3d::C3dError;
use crate::io::motion::MotionError;
use crate::io::segments::SegmentError;
use crate::io::table::TableError;
use crate::io::trial::TrialError;
use crate::model::ModelError;

/// Errors preparing a trial's analysis (reading its files). Each names the file and, where it
/// applies, the line, column or key.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum AnalysisError {
    /// The trial file is invalid.
    #[error(transparent)]
    Trial(#[from] TrialError),
    /// A data file is invalid (missing column, text cell, non-monotonic time, …).
    #[error(transparent)]
    Table(#[from] TableError),
    /// A data file's times differ from the reference file's.
    #[error("{file}:{line}: time {found} s differs from {expected} s in {reference} (same row): files must share one time base")]
    TimeMismatch {
        /// The file.
        file: String,
        /// 1-based line.
        line: u64,
        /// Time in the reference file, s.
        expected: f64,
        /// Time in this file, s.
        found: f64,
        /// The reference file (the first contact's sensor file).
        reference: String,
    },
    /// The robot model could not be loaded.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The motion file is invalid for the model.
    #[error(transparent)]
    Motion(#[from] MotionError),
    /// A link named in the trial is not a link or frame of the model.
    #[error("{file}: `{key}`: unknown link `{link}` (not a link or frame of {model})")]
    UnknownLink {
        /// The trial file.
        file: String,
        /// The key, e.g. `contact[0].sensor.link`.
        key: String,
        /// The link name.
        link: String,
        /// The model (URDF) file.
        model: String,
    },
    /// A data file has a different number of rows than the reference file.
    #[error(
        "{file}: {rows} data rows, but {reference} has {expected}: files must share one time base"
    )]
    RowCount {
        /// The file.
        file: String,
        /// Its rows.
        rows: usize,
        /// Rows of the reference file.
        expected: usize,
        /// The reference file.
        reference: String,
    },
    /// The data file has no data row.
    #[error("{file}: no data rows")]
    NoSamples {
        /// The file.
        file: String,
    },
    /// A feature of the trial this build cannot run yet.
    #[error("{file}: `{key}`: {what} is not supported by this build")]
    Unsupported {
        /// The trial file.
        file: String,
        /// The key.
        key: String,
        /// What.
        what: String,
    },
    /// The segment model or the segment motion is invalid.
    #[error(transparent)]
    Segments(#[from] SegmentError),
    /// A C3D file could not be read or has no usable force plates.
    #[error("{file}: {source}")]
    C3d {
        /// The C3D file.
        file: String,
        /// The error.
        source: C3dError,
    },
    /// A force plate named in the trial is not in its C3D file.
    #[error("{file}: `{key}`: plate {plate} does not exist ({file_c3d} has {plates} plates)")]
    NoSuchPlate {
        /// The trial file.
        file: String,
        /// The key, e.g. `contact[0].sensor.plate`.
        key: String,
        /// The plate number asked for (1-based).
        plate: usize,
        /// The C3D file.
        file_c3d: String,
        /// Plates in it.
        plates: usize,
    },
    /// A contact without `surface` whose sole is never near any surface.
    #[error("{file}: `{key}`: contact `{contact}`: its sole is never within {tolerance} m of a surface (nearest {nearest} m); give `surface`")]
    NoNearSurface {
        /// The trial file.
        file: String,
        /// The key, e.g. `contact[0].surface`.
        key: String,
        /// The contact's name.
        contact: String,
        /// Smallest sole-to-plane distance over the trial, m.
        nearest: f64,
        /// The tolerance, m ([`SURFACE_TOLERANCE`](super::SURFACE_TOLERANCE)).
        tolerance: f64,
    },
    /// Writing an output file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
}

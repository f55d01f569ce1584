//! Errors of the C3D reader.

use crate::contact::force_plate::ForcePlateError;

/// Why a C3D file cannot be read. Every variant names what is wrong and where (byte offset,
/// parameter name, plate number); none is a panic.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum C3dError {
    /// The file could not be read.
    #[error("cannot read {path}: {error}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error (in the message, so not repeated as a source).
        error: std::io::Error,
    },
    /// The file ends before a field it must hold.
    #[error(
        "file truncated: {what} needs bytes {offset}..{end} but the file has {file_len} bytes"
    )]
    Truncated {
        /// The field.
        what: &'static str,
        /// Its first byte.
        offset: u64,
        /// One past its last byte.
        end: u64,
        /// File length.
        file_len: u64,
    },
    /// The second header byte is not the C3D key 0x50.
    #[error("not a C3D file: header byte 1 is {found:#04x}, expected 0x50")]
    NotC3d {
        /// The byte found.
        found: u8,
    },
    /// A block pointer (parameter section, data section) points outside the file or is zero.
    #[error("{what} points to block {block} (byte offset {offset}), outside the file of {file_len} bytes")]
    BadPointer {
        /// Which pointer.
        what: &'static str,
        /// The 1-based 512-byte block it names.
        block: u64,
        /// The byte offset of that block.
        offset: u64,
        /// File length.
        file_len: u64,
    },
    /// The processor byte of the parameter section is not Intel (84), DEC (85) or MIPS (86).
    #[error("unknown processor type {code} at byte offset {offset} (expected 84 Intel, 85 DEC or 86 MIPS)")]
    UnknownProcessor {
        /// The byte found.
        code: u8,
        /// Its offset.
        offset: u64,
    },
    /// A parameter-section entry is malformed (bad offset, bad type, runs past the section).
    #[error("parameter section, entry {entry} at byte offset {offset}: {reason}")]
    BadEntry {
        /// Name of the group or parameter (or `?` when the name itself is unreadable).
        entry: String,
        /// Byte offset of the entry.
        offset: u64,
        /// What is wrong.
        reason: String,
    },
    /// A required parameter is missing.
    #[error("parameter {group}:{name} is missing")]
    MissingParameter {
        /// Group.
        group: String,
        /// Parameter.
        name: String,
    },
    /// A parameter has a value that cannot be used.
    #[error("parameter {group}:{name}: {reason}")]
    BadParameter {
        /// Group.
        group: String,
        /// Parameter.
        name: String,
        /// What is wrong.
        reason: String,
    },
    /// A count read from the file does not fit the file (frames × frame size beyond its end, …).
    #[error("{what} = {count} does not fit the file: {reason}")]
    AbsurdCount {
        /// Which count.
        what: &'static str,
        /// Its value.
        count: u64,
        /// Why it is rejected.
        reason: String,
    },
    /// The file contradicts itself and no reading fits its data.
    #[error("the file contradicts itself: {what}: {reason}")]
    Inconsistent {
        /// What disagrees.
        what: &'static str,
        /// The values and why none fits.
        reason: String,
    },
    /// Plates are declared but none can be computed (each plate's reason is listed).
    #[error("no force plate can be computed: {reasons}")]
    NoUsablePlate {
        /// `force plate i: reason` for each declared plate, `; `-separated.
        reasons: String,
    },
    /// A force plate type this reader does not compute.
    #[error("force plate {plate}: unsupported plate type {plate_type}")]
    UnsupportedPlateType {
        /// 1-based plate number.
        plate: usize,
        /// `FORCE_PLATFORM:TYPE` of that plate.
        plate_type: i64,
    },
    /// A force plate whose geometry or calibration is invalid.
    #[error("force plate {plate}: {error}")]
    Plate {
        /// 1-based plate number.
        plate: usize,
        /// The problem (in the message, so not repeated as a source: a chain prints it once).
        error: ForcePlateError,
    },
}

impl C3dError {
    pub(crate) fn bad_param(group: &str, name: &str, reason: impl Into<String>) -> Self {
        // Names come from the file: printed escaped (a broken name is raw bytes).
        C3dError::BadParameter {
            group: crate::io::escaped(group),
            name: crate::io::escaped(name),
            reason: reason.into(),
        }
    }

    pub(crate) fn missing(group: &str, name: &str) -> Self {
        C3dError::MissingParameter {
            group: crate::io::escaped(group),
            name: crate::io::escaped(name),
        }
    }
}

//! What the C3D reader read on despite: the tolerant rules of `docs/formats.md` ("C3D: tolerant
//! and strict rules"). A warning is output, never a silent repair: the CLI prints them, the Python
//! reader returns them and `analyze` records them in `summary.json`.

/// A defect of a C3D file that the reader read on despite (each rule in `docs/formats.md`), or a
/// decision it took for the user (plate sign, length unit). [`C3dWarning::code`] is a stable
/// machine-readable name; the `Display` text says what was found and what was done.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum C3dWarning {
    /// Parameter entries continue past the parameter blocks the header declares, before the data
    /// section: read on to the data section (as BTK does).
    #[error("parameter section: entry {entry} at byte {offset} lies past the {declared_blocks} parameter blocks the header declares (end at byte {declared_end}); read on up to the data section at byte {limit}")]
    ParameterSectionOverrun {
        /// The first entry past the declared end.
        entry: String,
        /// Its byte offset.
        offset: u64,
        /// Parameter blocks declared.
        declared_blocks: u64,
        /// Declared end, byte.
        declared_end: u64,
        /// Where reading stopped at the latest (the data section), byte.
        limit: u64,
    },
    /// An entry's offset to the next entry points outside the parameter section; the next entry
    /// was taken right after this entry's own bytes.
    #[error("parameter section: entry {entry} at byte {offset}: offset to the next entry {stored} points outside the section; continued right after the entry's content (byte {used})")]
    ParameterOffsetRepaired {
        /// The entry.
        entry: String,
        /// Its byte offset.
        offset: u64,
        /// The offset stored.
        stored: i16,
        /// The byte where reading continued.
        used: u64,
    },
    /// An entry whose value cannot be decoded (unknown type, too many dimensions, value overrunning
    /// the next entry) was skipped; the entries after it are read.
    #[error("parameter section: entry {entry} at byte {offset} skipped: {reason}")]
    ParameterEntrySkipped {
        /// The entry.
        entry: String,
        /// Its byte offset.
        offset: u64,
        /// Why.
        reason: String,
    },
    /// An entry that cannot be read (and all after it) was skipped.
    #[error("parameter section: unreadable entry at byte {offset} ({reason}); it and the rest of the section are skipped")]
    ParameterSectionCut {
        /// Byte offset of the unreadable entry.
        offset: u64,
        /// Why it cannot be read.
        reason: String,
    },
    /// `ANALOG:SCALE` or `ANALOG:OFFSET` holds fewer values than channels: the missing ones are
    /// taken as 1 (scale) or 0 (offset), as BTK and ezc3d do.
    #[error("ANALOG:{name}: {found} values for {channels} channels; channels {first_missing} to {channels} use {filled}")]
    AnalogScalingShort {
        /// `SCALE` or `OFFSET`.
        name: &'static str,
        /// Values found.
        found: usize,
        /// Channels.
        channels: usize,
        /// First channel (1-based) without a value.
        first_missing: usize,
        /// The value used for them.
        filled: f64,
    },
    /// `ANALOG:OFFSET` stored as floats with non-integral values (the format says integers); used
    /// as stored.
    #[error("ANALOG:OFFSET is stored as floats with non-integral values (e.g. {example}); used as stored")]
    NonIntegerOffset {
        /// The first non-integral value.
        example: f64,
    },
    /// The header's points per frame and `POINT:USED` disagree; the count that fits the data
    /// section was taken.
    #[error("points per frame: header says {header}, {parameter} says {other}; {chosen} taken (from {taken_from}) because {reason}")]
    PointCountConflict {
        /// Header word 2.
        header: usize,
        /// `POINT:USED`.
        parameter: &'static str,
        /// The value disagreeing with the one taken.
        other: usize,
        /// Points per frame read.
        chosen: usize,
        /// Where it came from.
        taken_from: &'static str,
        /// Why.
        reason: String,
    },
    /// Two sources of the frame count disagree; the one that fits the data section was taken.
    #[error("frame count: header says {header} frames, {parameter} says {other}; {chosen} frames taken because {reason}")]
    FrameCountConflict {
        /// Frames from the header (last − first + 1).
        header: usize,
        /// The parameter disagreeing (`POINT:FRAMES`, `TRIAL:ACTUAL_START_FIELD/END_FIELD`).
        parameter: &'static str,
        /// Its frame count.
        other: usize,
        /// Frames read.
        chosen: usize,
        /// Why.
        reason: String,
    },
    /// The analog samples per frame of the header disagree with `ANALOG:RATE / POINT:RATE` (or
    /// header word 10); the count that fits the data section was taken.
    #[error("analog samples per frame: header word 3 gives {header} ({values} values for {channels} channels), {other_source} gives {other}; {chosen} taken because {reason}")]
    AnalogSamplesConflict {
        /// From header word 3 / `ANALOG:USED` (0 when not a whole number).
        header: usize,
        /// Header word 3.
        values: usize,
        /// `ANALOG:USED`.
        channels: usize,
        /// The other source.
        other_source: &'static str,
        /// Its value.
        other: usize,
        /// Samples per frame read.
        chosen: usize,
        /// Why.
        reason: String,
    },
    /// `ANALOG:USED` disagrees with the analog values per frame of the header, and the data
    /// section fits the header.
    #[error("ANALOG:USED = {used} but the header stores {values} analog values per frame and the data section fits the header; {channels} channels read")]
    AnalogUsedConflict {
        /// `ANALOG:USED`.
        used: usize,
        /// Header word 3.
        values: usize,
        /// Channels read.
        channels: usize,
    },
    /// No usable `ANALOG:RATE`: the analog rate is the frame rate times the samples per frame.
    #[error("ANALOG:RATE is absent, not usable or does not match the samples read; analog rate taken as {rate} Hz (frame rate × {samples_per_frame} samples per frame)")]
    AnalogRateMissing {
        /// The rate used, Hz.
        rate: f64,
        /// Samples per frame.
        samples_per_frame: usize,
    },
    /// `ANALOG:FORMAT = UNSIGNED` with offsets stored as negative 16-bit integers: read
    /// as unsigned, as BTK does (see `docs/formats.md`, "UNSIGNED analog offsets").
    #[error("ANALOG:FORMAT is UNSIGNED and {count} ANALOG:OFFSET values are stored as negative 16-bit integers (e.g. {example}); read as unsigned ({example} is {unsigned}), as BTK does", unsigned = *.example as u16)]
    UnsignedNegativeOffsets {
        /// Negative offsets found.
        count: usize,
        /// One of them, as stored.
        example: i64,
    },
    /// `POINT:UNITS` absent: the length unit was inferred from the plate size.
    #[error("POINT:UNITS is absent; plates are {size} length units across, so lengths are read as {unit} (--length-unit to force)")]
    LengthUnitInferred {
        /// Largest plate edge, file units.
        size: f64,
        /// The unit taken (`mm` or `m`).
        unit: &'static str,
    },
    /// A declared plate that cannot be computed; its columns carry the status, the others are
    /// computed.
    #[error("force plate {plate}: {status}; its columns are empty with status {code}", code = .status.code())]
    PlateUnusable {
        /// 1-based plate number.
        plate: usize,
        /// Why.
        status: super::PlateStatus,
    },
    /// The plate's loaded normal force is negative: the file stores the force on the plate; read
    /// as the reaction (sign flipped).
    #[error("force plate {plate}: the loaded normal force is negative ({low:.1} N at its extreme, {high:.1} N on the other side): the file stores the force on the plate; the sign is flipped (--plate-sign to force)")]
    PlateSignFlipped {
        /// 1-based plate number.
        plate: usize,
        /// Low quantile of the normal force, N (before flipping).
        low: f64,
        /// High quantile, N.
        high: f64,
    },
    /// The plate's normal force barely changes over the trial: its sign cannot be told from an
    /// offset, so it is read as the reaction (as stored).
    #[error("force plate {plate}: the normal force stays within {low:.1}..{high:.1} N over the trial: whether the file stores the reaction or the force on the plate cannot be detected; read as the reaction (--plate-sign action to flip)")]
    PlateSignUndecided {
        /// 1-based plate number.
        plate: usize,
        /// Low quantile, N.
        low: f64,
        /// High quantile, N.
        high: f64,
    },
    /// `FORCE_PLATFORM:ORIGIN` with `z > 0` was negated (the AMTI description sign), as ezc3d
    /// and Visual3D do.
    #[error("force plate {plate}: FORCE_PLATFORM:ORIGIN z = {z} > 0 read as {neg} (the surface is above the transducer origin)", neg = -.z)]
    OriginNegated {
        /// 1-based plate number.
        plate: usize,
        /// The stored `z`.
        z: f64,
    },
}

impl C3dWarning {
    /// A short, stable name of the rule (for `summary.json` and scripts).
    ///
    /// ```
    /// use copzmp::io::c3d::C3dWarning;
    /// let w = C3dWarning::AnalogRateMissing { rate: 100.0, samples_per_frame: 1 };
    /// assert_eq!(w.code(), "analog_rate_missing");
    /// ```
    pub fn code(&self) -> &'static str {
        match self {
            C3dWarning::ParameterSectionOverrun { .. } => "parameter_section_overrun",
            C3dWarning::ParameterOffsetRepaired { .. } => "parameter_offset_repaired",
            C3dWarning::ParameterSectionCut { .. } => "parameter_section_cut",
            C3dWarning::ParameterEntrySkipped { .. } => "parameter_entry_skipped",
            C3dWarning::AnalogScalingShort { .. } => "analog_scaling_short",
            C3dWarning::NonIntegerOffset { .. } => "non_integer_offset",
            C3dWarning::PointCountConflict { .. } => "point_count_conflict",
            C3dWarning::FrameCountConflict { .. } => "frame_count_conflict",
            C3dWarning::AnalogSamplesConflict { .. } => "analog_samples_conflict",
            C3dWarning::AnalogUsedConflict { .. } => "analog_used_conflict",
            C3dWarning::AnalogRateMissing { .. } => "analog_rate_missing",
            C3dWarning::UnsignedNegativeOffsets { .. } => "unsigned_negative_offsets",
            C3dWarning::LengthUnitInferred { .. } => "length_unit_inferred",
            C3dWarning::PlateUnusable { .. } => "plate_unusable",
            C3dWarning::PlateSignFlipped { .. } => "plate_sign_flipped",
            C3dWarning::PlateSignUndecided { .. } => "plate_sign_undecided",
            C3dWarning::OriginNegated { .. } => "origin_negated",
        }
    }
}

//! The `FORCE_PLATFORM` group: plates of a C3D file and their per-sample series.

use super::{C3d, C3dError, C3dWarning};
use crate::balance::{center_of_pressure, Undefined};
use crate::contact::force_plate::{
    combined_center_of_pressure, CombineError, CombinedCop, CoplanarTolerance, ForcePlate,
    PlateKind, PlateSample, DEFAULT_PLATE_THRESHOLD,
};
use crate::spatial::{Plane, Point3, Vec3, Wrench};
use nalgebra::SMatrix;
use std::io::Write;

/// Why a declared plate cannot be computed. Its columns stay empty with [`PlateStatus::code`] as
/// status; the other plates are computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlateStatus {
    /// Corners or origin do not describe a plate (not a plane, not finite, absurd size).
    #[error("invalid geometry: {reason}")]
    InvalidGeometry {
        /// What is wrong.
        reason: String,
    },
    /// The plate's channels are not in the file (no analog data, channel numbers outside
    /// `ANALOG:USED`).
    #[error("no analog data: {reason}")]
    NoAnalogData {
        /// What is missing.
        reason: String,
    },
    /// A plate type this reader does not compute (types 5 and 6: the 6×8 and 12×12 calibration
    /// layouts have no public sample to test against; any other number is not a C3D type).
    #[error("unsupported plate type {plate_type}")]
    UnsupportedType {
        /// `FORCE_PLATFORM:TYPE` of the plate.
        plate_type: i64,
    },
    /// The plate's `CAL_MATRIX` is missing or of the wrong size.
    #[error("bad calibration: {reason}")]
    BadCalibration {
        /// What is wrong.
        reason: String,
    },
    /// A `FORCE_PLATFORM` parameter the plate needs is missing or too short.
    #[error("missing parameter: {reason}")]
    MissingParameter {
        /// Which, and what it holds.
        reason: String,
    },
}

impl PlateStatus {
    /// A short, stable code for the status columns.
    ///
    /// ```
    /// use copzmp::io::c3d::PlateStatus;
    /// assert_eq!(PlateStatus::UnsupportedType { plate_type: 5 }.code(), "unsupported_type");
    /// ```
    pub fn code(&self) -> &'static str {
        match self {
            PlateStatus::InvalidGeometry { .. } => "invalid_geometry",
            PlateStatus::NoAnalogData { .. } => "no_analog_data",
            PlateStatus::UnsupportedType { .. } => "unsupported_type",
            PlateStatus::BadCalibration { .. } => "bad_calibration",
            PlateStatus::MissingParameter { .. } => "missing_parameter",
        }
    }
}

/// A declared plate of a C3D file: the plate and where its channels are, or why it cannot be
/// computed.
#[derive(Debug, Clone, PartialEq)]
pub struct C3dPlate {
    /// 1-based plate number (`FORCE_PLATFORM` order).
    pub number: usize,
    /// `FORCE_PLATFORM:TYPE` as stored (0 when absent).
    pub plate_type: i64,
    /// The plate (geometry, kind, units), or why it cannot be computed.
    pub plate: Result<ForcePlate, PlateStatus>,
    /// 0-based analog channel of each plate channel (`FORCE_PLATFORM:CHANNEL` − 1); empty for an
    /// unusable plate.
    pub channels: Vec<usize>,
    /// `FORCE_PLATFORM:ZERO`: 1-based frame range of the baseline, `None` when `[0, 0]` or absent.
    pub zero: Option<(usize, usize)>,
    /// True when the plate's wrenches are the negated stored values (the file stores the force on
    /// the plate; see [`PlateSign`]). Set by [`C3d::force_plate_series`].
    pub flipped: bool,
}

impl C3dPlate {
    /// The plate when it can be computed.
    ///
    /// ```
    /// fn types(plates: &[copzmp::io::c3d::C3dPlate]) -> Vec<u8> {
    ///     plates.iter().filter_map(|p| p.usable()).map(|p| p.kind.c3d_type()).collect()
    /// }
    /// ```
    pub fn usable(&self) -> Option<&ForcePlate> {
        self.plate.as_ref().ok()
    }
}

/// Which way the plates' stored forces point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PlateSign {
    /// Detect per plate (default): a plate whose loaded normal force is negative stores the force
    /// on the plate and is flipped, with a warning. The rule (`docs/formats.md`, "Plate sign"):
    /// over the trial take the 0.2 % and 99.8 % quantiles of the normal force; when they span at
    /// least [`SIGN_MIN_SPAN`] the load is the quantile farther from zero (the other is the rest
    /// level, offset included) and the plate is flipped when it is negative; a plate whose force
    /// barely changes is read as stored, with a warning when it is not near zero.
    #[default]
    Auto,
    /// Every plate stores the reaction on the subject (the C3D convention; ezc3d).
    Reaction,
    /// Every plate stores the force on the plate: all are flipped.
    Action,
}

impl PlateSign {
    /// Parses `auto`, `reaction` or `action`.
    ///
    /// ```
    /// use copzmp::io::c3d::PlateSign;
    /// assert_eq!(PlateSign::parse("action"), Some(PlateSign::Action));
    /// assert_eq!(PlateSign::parse("up"), None);
    /// ```
    pub fn parse(s: &str) -> Option<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "auto" => Some(PlateSign::Auto),
            "reaction" => Some(PlateSign::Reaction),
            "action" => Some(PlateSign::Action),
            _ => None,
        }
    }
}

/// Smallest span of a plate's normal force over the trial (0.2 %–99.8 % quantiles) that counts
/// as a load for [`PlateSign::Auto`], N: five times the default threshold, far above the noise of
/// an unloaded plate (< 5 N on the c3d.org samples) and far below a foot's load.
pub const SIGN_MIN_SPAN: f64 = 50.0;

/// The length unit of the plate geometry.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum LengthUnit {
    /// `POINT:UNITS`; when it is absent, millimetres if a plate is more than
    /// [`MM_INFERENCE_SIZE`] units across, else metres (with a warning either way).
    #[default]
    Auto,
    /// Metres per file length unit (1e-3 for mm), whatever the file says.
    Fixed(f64),
}

/// A plate larger than this many length units across is in millimetres when `POINT:UNITS` is
/// absent: no force plate is 10 m across, and none is 10 mm.
pub const MM_INFERENCE_SIZE: f64 = 10.0;

/// Options of [`C3d::force_plate_series`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlateOptions {
    /// Normal force below which a plate is unloaded, N (default [`DEFAULT_PLATE_THRESHOLD`]).
    pub threshold: f64,
    /// Subtract from each plate channel its mean over the `FORCE_PLATFORM:ZERO` frames. Off by
    /// default, as in ezc3d: the c3d.org samples (and most files) hold zeroed data, and a subject
    /// already on a plate during those frames would corrupt the baseline.
    pub zero_baseline: bool,
    /// When loaded plates count as one plane for the combined CoP.
    pub coplanar: CoplanarTolerance,
    /// Which way the stored forces point (default: detect per plate).
    pub sign: PlateSign,
    /// Length unit of the plate geometry (default: `POINT:UNITS`, inferred when absent).
    pub length_unit: LengthUnit,
    /// Apply the type-3 COP correction polynomial `FORCE_PLATFORM:FPCOPPOLY` when present
    /// (default true, as ezc3d).
    pub cop_polynomial: bool,
}

impl Default for PlateOptions {
    fn default() -> Self {
        Self {
            threshold: DEFAULT_PLATE_THRESHOLD,
            zero_baseline: false,
            coplanar: CoplanarTolerance::default(),
            sign: PlateSign::Auto,
            length_unit: LengthUnit::Auto,
            cop_polynomial: true,
        }
    }
}

/// The declared plates of a file with what was decided for them.
#[derive(Debug, Clone, PartialEq)]
pub struct PlateSet {
    /// Every declared plate, usable or not.
    pub plates: Vec<C3dPlate>,
    /// Metres per file length unit used for the geometry.
    pub length_unit: f64,
    /// Plate-level warnings (unusable plates, inferred unit, negated origins).
    pub warnings: Vec<C3dWarning>,
}

/// Every analog sample of every plate, lab frame, SI, and the combined balance point.
#[derive(Debug, Clone)]
pub struct ForcePlateSeries {
    /// The declared plates (an unusable plate has no samples: [`ForcePlateSeries::sample`] is
    /// `None` for it).
    pub plates: Vec<C3dPlate>,
    /// Analog rate, Hz.
    pub rate: f64,
    /// Time of sample 0, s.
    pub start_time: f64,
    /// Sample-major: `samples[k · plates + p]` (placeholders for unusable plates, never exposed).
    samples: Vec<PlateSample>,
    /// Combined CoP (coplanar plates) or pseudo-CoP-ZMP (two planes) of each sample.
    pub combined: Vec<Result<CombinedCop, CombineError>>,
    /// The file's warnings followed by the plates' (unusable plates, sign flips, unit).
    pub warnings: Vec<C3dWarning>,
}

impl ForcePlateSeries {
    /// Number of samples.
    ///
    /// ```
    /// fn samples(series: &copzmp::io::c3d::ForcePlateSeries) -> usize {
    ///     series.len()
    /// }
    /// ```
    pub fn len(&self) -> usize {
        self.combined.len()
    }

    /// True when there is no sample.
    ///
    /// ```
    /// fn has_data(series: &copzmp::io::c3d::ForcePlateSeries) -> bool {
    ///     !series.is_empty()
    /// }
    /// ```
    pub fn is_empty(&self) -> bool {
        self.combined.is_empty()
    }

    /// Sample `k` of plate `p` (0-based); `None` when the plate cannot be computed (its
    /// [`C3dPlate::plate`] says why).
    ///
    /// ```
    /// // Vertical force of plate 0 over the whole recording (empty if the plate is unusable).
    /// fn fz(series: &copzmp::io::c3d::ForcePlateSeries) -> Vec<f64> {
    ///     (0..series.len()).filter_map(|k| series.sample(k, 0)).map(|s| s.wrench.force.z).collect()
    /// }
    /// ```
    pub fn sample(&self, k: usize, p: usize) -> Option<&PlateSample> {
        if self.plates[p].plate.is_ok() {
            Some(&self.samples[k * self.plates.len() + p])
        } else {
            None
        }
    }

    /// Time of sample `k`, s.
    ///
    /// ```
    /// fn times(series: &copzmp::io::c3d::ForcePlateSeries) -> Vec<f64> {
    ///     (0..series.len()).map(|k| series.time(k)).collect()
    /// }
    /// ```
    pub fn time(&self, k: usize) -> f64 {
        self.start_time + k as f64 / self.rate
    }
}

/// Metres per unit of `POINT:UNITS`.
///
/// ```
/// assert_eq!(copzmp::io::c3d::length_unit_of("mm"), Some(1e-3));
/// assert_eq!(copzmp::io::c3d::length_unit_of("furlong"), None);
/// ```
pub fn length_unit_of(units: &str) -> Option<f64> {
    match units.trim().to_ascii_lowercase().as_str() {
        "mm" => Some(1e-3),
        "cm" => Some(1e-2),
        "dm" => Some(1e-1),
        "m" | "mete" | "meter" | "meters" | "metre" | "metres" => Some(1.0),
        "in" | "inch" | "inches" => Some(0.0254),
        "ft" => Some(0.3048),
        _ => None,
    }
}

const FP: &str = "FORCE_PLATFORM";

/// The `p`-quantile (0..1) of `v` (reordered in place), by selection.
fn quantile(v: &mut [f64], p: f64) -> f64 {
    let k = ((v.len() - 1) as f64 * p).round() as usize;
    *v.select_nth_unstable_by(k, |a, b| a.total_cmp(b)).1
}

impl C3d {
    /// Metres per length unit of the file (`POINT:UNITS`; metres when absent, as ezc3d; see
    /// [`C3d::force_plates`] for the inference from the plate size).
    ///
    /// ```no_run
    /// let f = copzmp::io::c3d::C3d::read("walk.c3d").unwrap();
    /// assert_eq!(f.length_unit().unwrap(), 1e-3);
    /// ```
    pub fn length_unit(&self) -> Result<f64, C3dError> {
        if self.points.units.is_empty() {
            return Ok(1.0);
        }
        length_unit_of(&self.points.units).ok_or_else(|| {
            C3dError::bad_param(
                "POINT",
                "UNITS",
                format!("unknown length unit {:?}", self.points.units),
            )
        })
    }

    /// The declared plates of `FORCE_PLATFORM` (none when the group or `USED` is absent or
    /// zero), each usable or with the [`PlateStatus`] that says why not: one bad plate costs
    /// that plate only.
    ///
    /// `ORIGIN` is the surface centre relative to the transducer origin in plate axes, `z ≤ 0`;
    /// for types 1–4 and 7 a positive `z` is the writer's sign error (the AMTI description sign)
    /// and the vector is negated, as ezc3d and Visual3D do (with a warning). Without
    /// `POINT:UNITS` the length unit is millimetres when a plate is more than
    /// [`MM_INFERENCE_SIZE`] units across (else metres), with a warning; `options.length_unit`
    /// forces it. The error cases are file-level: an unknown `POINT:UNITS`, a `USED` that is not
    /// an integer.
    ///
    /// ```no_run
    /// use copzmp::io::c3d::{C3d, PlateOptions};
    /// let f = C3d::read("walk.c3d").unwrap();
    /// for p in f.force_plates(&PlateOptions::default()).unwrap().plates {
    ///     match &p.plate {
    ///         Ok(plate) => println!("fp{}: type {}", p.number, plate.kind.c3d_type()),
    ///         Err(why) => println!("fp{}: {why}", p.number),
    ///     }
    /// }
    /// ```
    pub fn force_plates(&self, options: &PlateOptions) -> Result<PlateSet, C3dError> {
        let params = &self.parameters;
        let mut warnings = Vec::new();
        let used = match params.integer(FP, "USED")? {
            None => 0,
            Some(u) if u <= 0 => 0,
            Some(u) => u as usize,
        };
        if used == 0 {
            return Ok(PlateSet {
                plates: Vec::new(),
                length_unit: self.length_unit().unwrap_or(1.0),
                warnings,
            });
        }
        let ints = |name: &str| params.get(FP, name).and_then(|p| p.integers());
        let nums = |name: &str| params.numbers_extended(FP, name).ok().flatten();
        let types = ints("TYPE").unwrap_or_default();
        let corners = nums("CORNERS").unwrap_or_default();
        let origins = nums("ORIGIN").unwrap_or_default();
        let channel_param = params.get(FP, "CHANNEL");
        let channel_ids = channel_param.and_then(|p| p.integers()).unwrap_or_default();
        let per_plate = channel_param
            .and_then(|p| p.dimensions.first().copied())
            .unwrap_or(channel_ids.len());
        let poly = if options.cop_polynomial {
            nums("FPCOPPOLY").unwrap_or_default()
        } else {
            Vec::new()
        };
        let zero = match ints("ZERO") {
            Some(z) if z.len() >= 2 && z[0] > 0 && z[1] >= z[0] => {
                Some((z[0] as usize, z[1] as usize))
            }
            _ => None,
        };
        let unit = match options.length_unit {
            LengthUnit::Fixed(u) => u,
            LengthUnit::Auto if self.points.units.is_empty() => {
                // The largest plate edge of the plates whose corners are all finite.
                let size = (0..used)
                    .filter_map(|i| corners.get(12 * i..12 * (i + 1)))
                    .filter(|c| c.iter().all(|v| v.is_finite() && v.abs() < 1e6))
                    .map(|c| {
                        let p = |k: usize| Vec3::new(c[3 * k], c[3 * k + 1], c[3 * k + 2]);
                        (p(0) - p(1)).norm().max((p(0) - p(3)).norm())
                    })
                    .fold(0.0f64, f64::max);
                let (unit, name) = if size > MM_INFERENCE_SIZE {
                    (1e-3, "mm")
                } else {
                    (1.0, "m")
                };
                if size > 0.0 {
                    warnings.push(C3dWarning::LengthUnitInferred { size, unit: name });
                }
                unit
            }
            LengthUnit::Auto => self.length_unit()?,
        };
        let mut plates = Vec::with_capacity(used.min(1024));
        for i in 0..used.min(1024) {
            let number = i + 1;
            let t = types.get(i).copied().unwrap_or(0);
            let plate = self.one_plate(
                i,
                t,
                &corners,
                &origins,
                &channel_ids,
                per_plate,
                &poly,
                unit,
                &mut warnings,
            );
            let (plate, channels) = match plate {
                Ok((p, c)) => (Ok(p), c),
                Err(status) => {
                    warnings.push(C3dWarning::PlateUnusable {
                        plate: number,
                        status: status.clone(),
                    });
                    (Err(status), Vec::new())
                }
            };
            plates.push(C3dPlate {
                number,
                plate_type: t,
                plate,
                channels,
                zero,
                flipped: false,
            });
        }
        Ok(PlateSet {
            plates,
            length_unit: unit,
            warnings,
        })
    }

    #[allow(clippy::too_many_arguments)]
    fn one_plate(
        &self,
        i: usize,
        t: i64,
        corners: &[f64],
        origins: &[f64],
        channel_ids: &[i64],
        per_plate: usize,
        poly: &[f64],
        unit: f64,
        warnings: &mut Vec<C3dWarning>,
    ) -> Result<(ForcePlate, Vec<usize>), PlateStatus> {
        let missing = |name: &str, have: usize, need: usize| PlateStatus::MissingParameter {
            reason: format!(
                "FORCE_PLATFORM:{name} holds {have} values, plate {} needs {need}",
                i + 1
            ),
        };
        if t == 0 {
            return Err(missing("TYPE", 0, i + 1));
        }
        let kind = match t {
            1 => PlateKind::Type1,
            2 => PlateKind::Type2,
            3 => PlateKind::Type3,
            4 => PlateKind::Type4 {
                calibration: self.calibration::<6>(i)?,
            },
            7 => PlateKind::Type7 {
                calibration: self.calibration::<8>(i)?,
            },
            other => return Err(PlateStatus::UnsupportedType { plate_type: other }),
        };
        let c = corners
            .get(12 * i..12 * (i + 1))
            .ok_or_else(|| missing("CORNERS", corners.len(), 12 * (i + 1)))?;
        let o = origins
            .get(3 * i..3 * (i + 1))
            .ok_or_else(|| missing("ORIGIN", origins.len(), 3 * (i + 1)))?;
        let corners4 = [0, 1, 2, 3].map(|k| Point3::new(c[3 * k], c[3 * k + 1], c[3 * k + 2]));
        // A plate larger than 100 m or with corners past 1 km (any unit) is corrupt geometry.
        let extent_m = corners4
            .iter()
            .map(|p| p.coords.amax() * unit)
            .fold(0.0f64, f64::max);
        if extent_m.is_nan() || extent_m > 1000.0 {
            return Err(PlateStatus::InvalidGeometry {
                reason: format!(
                    "corners {:?} are not finite or lie {extent_m:e} m from the lab origin",
                    &c[..3]
                ),
            });
        }
        let mut origin = Vec3::new(o[0], o[1], o[2]);
        if origin.z > 0.0 {
            warnings.push(C3dWarning::OriginNegated {
                plate: i + 1,
                z: origin.z,
            });
            origin = -origin;
        }
        let n = kind.channel_count();
        if per_plate < n || channel_ids.len() < per_plate * (i + 1) {
            return Err(PlateStatus::NoAnalogData {
                reason: format!(
                    "plate {} (type {t}) needs {n} channels; FORCE_PLATFORM:CHANNEL holds {} values, {per_plate} per plate",
                    i + 1,
                    channel_ids.len()
                ),
            });
        }
        let mut channels = Vec::with_capacity(n);
        for (j, &id) in channel_ids[per_plate * i..per_plate * i + n]
            .iter()
            .enumerate()
        {
            if id < 1 || id as usize > self.analog.channel_count {
                return Err(PlateStatus::NoAnalogData {
                    reason: format!(
                        "FORCE_PLATFORM:CHANNEL: plate channel {} is analog channel {id}, which does not exist (the file has {})",
                        j + 1,
                        self.analog.channel_count
                    ),
                });
            }
            channels.push(id as usize - 1);
        }
        let mut plate = ForcePlate::new(kind, corners4, origin, unit).map_err(|e| {
            PlateStatus::InvalidGeometry {
                reason: e.to_string(),
            }
        })?;
        if t == 3 {
            if let Some(p) = poly.get(12 * i..12 * (i + 1)) {
                if p.iter().any(|v| *v != 0.0) && p.iter().all(|v| v.is_finite()) {
                    let mut a = [0.0; 12];
                    a.copy_from_slice(p);
                    plate = plate.with_cop_polynomial(a);
                }
            }
        }
        Ok((plate, channels))
    }

    /// `FORCE_PLATFORM:CAL_MATRIX` of plate `i` (0-based), `N × N`, stored column by column
    /// (C3D User Guide: `CAL_MATRIX(1,2,1)` is the first element of the second column). An empty
    /// parameter is the identity (Motion Analysis files), as in ezc3d.
    fn calibration<const N: usize>(&self, i: usize) -> Result<SMatrix<f64, N, N>, PlateStatus> {
        let p =
            self.parameters
                .get(FP, "CAL_MATRIX")
                .ok_or_else(|| PlateStatus::BadCalibration {
                    reason: "FORCE_PLATFORM:CAL_MATRIX is missing".into(),
                })?;
        let v = p.numbers().ok_or_else(|| PlateStatus::BadCalibration {
            reason: "FORCE_PLATFORM:CAL_MATRIX holds characters, expected numbers".into(),
        })?;
        if v.is_empty() {
            return Ok(SMatrix::identity());
        }
        let d = &p.dimensions;
        if d.len() < 2 || d[0] != N || d[1] != N || v.len() < N * N * (i + 1) {
            return Err(PlateStatus::BadCalibration {
                reason: format!(
                    "plate {} needs a {N}×{N} FORCE_PLATFORM:CAL_MATRIX; the parameter has dimensions {d:?}",
                    i + 1
                ),
            });
        }
        let m = SMatrix::<f64, N, N>::from_column_slice(&v[N * N * i..N * N * (i + 1)]);
        if !m.iter().all(|c| c.is_finite()) {
            return Err(PlateStatus::BadCalibration {
                reason: "FORCE_PLATFORM:CAL_MATRIX is not finite".into(),
            });
        }
        Ok(m)
    }

    /// Every analog sample of every plate: the wrench on the subject (lab frame, SI, about the
    /// plate's surface centre), the CoP on the surface with normal force, friction and free moment
    /// (undefined when unloaded), and the combined point of all loaded plates (see
    /// [`crate::contact::force_plate::combined_center_of_pressure`]). Unusable plates have no
    /// samples (their status says why) and a warning; when plates are declared and none can be
    /// computed the result is [`C3dError::NoUsablePlate`]. The sign of each plate follows
    /// `options.sign` (see [`PlateSign`]).
    ///
    /// ```no_run
    /// use copzmp::io::c3d::{C3d, PlateOptions};
    /// let s = C3d::read("walk.c3d").unwrap().force_plate_series(&PlateOptions::default()).unwrap();
    /// println!("{} samples at {} Hz", s.len(), s.rate);
    /// ```
    pub fn force_plate_series(&self, options: &PlateOptions) -> Result<ForcePlateSeries, C3dError> {
        let set = self.force_plates(options)?;
        let mut plates = set.plates;
        let mut warnings = self.warnings.clone();
        warnings.extend(set.warnings);
        if !plates.is_empty() && plates.iter().all(|p| p.plate.is_err()) {
            let reasons: Vec<String> = plates
                .iter()
                .filter_map(|p| {
                    p.plate
                        .as_ref()
                        .err()
                        .map(|e| format!("force plate {}: {e}", p.number))
                })
                .collect();
            return Err(C3dError::NoUsablePlate {
                reasons: reasons.join("; "),
            });
        }
        let analog = &self.analog;
        let usable_rate = analog.rate > 0.0 && analog.rate.is_finite();
        if !plates.is_empty() && !usable_rate {
            // Without a rate every sample time would be NaN or ∞ (`k / 0`).
            return Err(C3dError::bad_param(
                "ANALOG",
                "RATE",
                format!(
                    "no usable analog rate ({} Hz; header and POINT:RATE give none either)",
                    analog.rate
                ),
            ));
        }
        let n = analog.sample_count();
        let np = plates.len();
        let mut baselines: Vec<Vec<f64>> = Vec::with_capacity(np);
        for p in plates.iter() {
            let mut b = vec![0.0; p.channels.len()];
            if options.zero_baseline && p.plate.is_ok() {
                if let Some((first, last)) = p.zero {
                    let spf = analog.samples_per_frame;
                    let (k0, k1) = ((first - 1) * spf, last * spf);
                    if last > self.frame_count || k1 <= k0 {
                        return Err(C3dError::bad_param(
                            FP,
                            "ZERO",
                            format!(
                                "plate {}: baseline frames {first}..={last} outside the {} frames",
                                p.number, self.frame_count
                            ),
                        ));
                    }
                    for k in k0..k1 {
                        let s = analog.sample(k);
                        for (j, &c) in p.channels.iter().enumerate() {
                            b[j] += s[c];
                        }
                    }
                    let count = (k1 - k0) as f64;
                    b.iter_mut().for_each(|v| *v /= count);
                }
            }
            baselines.push(b);
        }
        let placeholder = PlateSample {
            wrench: Wrench::zero_at(Point3::origin()),
            surface: Plane::horizontal(0.0),
            cop: Err(Undefined::NonFinite {
                what: "unusable plate",
            }),
        };
        let mut samples = Vec::with_capacity(n * np);
        let mut buf = [0.0f64; 8];
        for k in 0..n {
            let s = analog.sample(k);
            for (p, base) in plates.iter().zip(&baselines) {
                let Ok(plate) = &p.plate else {
                    samples.push(placeholder);
                    continue;
                };
                for (j, &c) in p.channels.iter().enumerate() {
                    buf[j] = s[c] - base[j];
                }
                let sample = plate
                    .sample(&buf[..p.channels.len()], options.threshold)
                    .map_err(|error| C3dError::Plate {
                        plate: p.number,
                        error,
                    })?; // unreachable: channel counts match by construction
                samples.push(sample);
            }
        }
        // Sign: per plate, from its normal force over the whole trial.
        let mut normal = Vec::with_capacity(if n > 0 { n } else { 0 });
        for (i, p) in plates.iter_mut().enumerate() {
            let Ok(plate) = &p.plate else { continue };
            let flip = match options.sign {
                PlateSign::Reaction => false,
                PlateSign::Action => true,
                PlateSign::Auto if n == 0 => false,
                PlateSign::Auto => {
                    normal.clear();
                    normal.extend((0..n).map(|k| {
                        let f = samples[k * np + i].wrench.force.dot(&plate.surface.normal);
                        if f.is_finite() {
                            f
                        } else {
                            0.0
                        }
                    }));
                    let low = quantile(&mut normal, 0.002);
                    let high = quantile(&mut normal, 0.998);
                    if high - low >= SIGN_MIN_SPAN {
                        let flip = low.abs() > high.abs() && low < 0.0;
                        if flip {
                            warnings.push(C3dWarning::PlateSignFlipped {
                                plate: p.number,
                                low,
                                high,
                            });
                        }
                        flip
                    } else {
                        let mid = quantile(&mut normal, 0.5);
                        if mid.abs() >= options.threshold {
                            warnings.push(C3dWarning::PlateSignUndecided {
                                plate: p.number,
                                low,
                                high,
                            });
                        }
                        false
                    }
                }
            };
            if flip {
                p.flipped = true;
                for k in 0..n {
                    let s = &mut samples[k * np + i];
                    s.wrench = -s.wrench;
                    s.cop = center_of_pressure(&s.wrench, &s.surface, options.threshold);
                }
            }
        }
        // Only usable plates take part in the combined point; one buffer for every sample (no
        // per-sample allocation).
        let mut combined = Vec::with_capacity(n);
        let mut usable: Vec<PlateSample> = Vec::with_capacity(np);
        for k in 0..n {
            usable.clear();
            usable.extend(
                plates
                    .iter()
                    .zip(&samples[k * np..(k + 1) * np])
                    .filter(|(p, _)| p.plate.is_ok())
                    .map(|(_, s)| *s),
            );
            combined.push(combined_center_of_pressure(
                &usable,
                &options.coplanar,
                options.threshold,
            ));
        }
        Ok(ForcePlateSeries {
            plates,
            rate: analog.rate,
            start_time: self.start_time(),
            samples,
            combined,
            warnings,
        })
    }
}

/// Writes a series as CSV (columns in `docs/formats.md`, "C3D force plates"): `time`, then per
/// plate `fp<i>.fx fy fz` (N) and `fp<i>.mx my mz` (N·m, about the lab origin) of the wrench on
/// the subject, `fp<i>.copx copy copz` (m), `fp<i>.tz` (free moment, N·m), `fp<i>.status`, then
/// `combined.copx copy copz`, `combined.fn` (N), `combined.case` and `combined.status`. Cells of
/// an undefined point are empty and its status says why (`no_contact`, …); all cells of a plate
/// that cannot be computed are empty and its status is its [`PlateStatus::code`].
///
/// ```no_run
/// use copzmp::io::c3d::{write_plate_csv, C3d, PlateOptions};
/// let s = C3d::read("walk.c3d").unwrap().force_plate_series(&PlateOptions::default()).unwrap();
/// write_plate_csv(&s, std::io::stdout().lock()).unwrap();
/// ```
pub fn write_plate_csv(series: &ForcePlateSeries, mut w: impl Write) -> std::io::Result<()> {
    let np = series.plates.len();
    let mut line = String::with_capacity(64 + np * 200);
    line.push_str("time");
    for i in 1..=np {
        for c in [
            "fx", "fy", "fz", "mx", "my", "mz", "copx", "copy", "copz", "tz", "status",
        ] {
            line.push_str(&format!(",fp{i}.{c}"));
        }
    }
    line.push_str(
        ",combined.copx,combined.copy,combined.copz,combined.fn,combined.case,combined.status\n",
    );
    w.write_all(line.as_bytes())?;
    let mut buf = Vec::with_capacity(64 * 1024);
    let mut ryu = ryu::Buffer::new();
    let mut num = |buf: &mut Vec<u8>, v: f64, comma: bool| {
        if comma {
            buf.push(b',');
        }
        buf.extend_from_slice(ryu.format(v).as_bytes());
    };
    for k in 0..series.len() {
        num(&mut buf, series.time(k), false);
        for p in 0..np {
            let Some(s) = series.sample(k, p) else {
                // An unusable plate: every cell empty, its status says why.
                buf.extend_from_slice(b",,,,,,,,,,,");
                if let Err(status) = &series.plates[p].plate {
                    buf.extend_from_slice(status.code().as_bytes());
                }
                continue;
            };
            let m = s.wrench.moment_at(&Point3::origin());
            let f = s.wrench.force;
            for v in [f.x, f.y, f.z, m.x, m.y, m.z] {
                num(&mut buf, v, true);
            }
            match &s.cop {
                Ok(c) => {
                    for v in [c.point.x, c.point.y, c.point.z, c.free_moment] {
                        num(&mut buf, v, true);
                    }
                    buf.extend_from_slice(b",ok");
                }
                Err(e) => {
                    buf.extend_from_slice(b",,,,,");
                    buf.extend_from_slice(e.code().as_bytes());
                }
            }
        }
        match &series.combined[k] {
            Ok(c) => {
                let cop = c.cop();
                for v in [cop.point.x, cop.point.y, cop.point.z, cop.normal_force] {
                    num(&mut buf, v, true);
                }
                buf.push(b',');
                buf.extend_from_slice(c.case_code().as_bytes());
                buf.extend_from_slice(b",ok");
            }
            Err(e) => {
                buf.extend_from_slice(b",,,,,,");
                buf.extend_from_slice(e.code().as_bytes());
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

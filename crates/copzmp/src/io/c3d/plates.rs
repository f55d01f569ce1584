//! The `FORCE_PLATFORM` group: plates of a C3D file and their per-sample series.

use super::{C3d, C3dError};
use crate::contact::force_plate::{
    combined_center_of_pressure, CombineError, CombinedCop, CoplanarTolerance, ForcePlate,
    PlateKind, PlateSample, DEFAULT_PLATE_THRESHOLD,
};
use crate::spatial::{Point3, Vec3};
use nalgebra::SMatrix;
use std::io::Write;

/// A plate of a C3D file and where its channels are.
#[derive(Debug, Clone, PartialEq)]
pub struct C3dPlate {
    /// The plate (geometry, kind, units).
    pub plate: ForcePlate,
    /// 0-based analog channel of each plate channel (`FORCE_PLATFORM:CHANNEL` − 1).
    pub channels: Vec<usize>,
    /// `FORCE_PLATFORM:ZERO`: 1-based frame range of the baseline, `None` when `[0, 0]` or absent.
    pub zero: Option<(usize, usize)>,
}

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
}

impl Default for PlateOptions {
    fn default() -> Self {
        Self {
            threshold: DEFAULT_PLATE_THRESHOLD,
            zero_baseline: false,
            coplanar: CoplanarTolerance::default(),
        }
    }
}

/// Every analog sample of every plate, lab frame, SI, and the combined balance point.
#[derive(Debug, Clone)]
pub struct ForcePlateSeries {
    /// The plates.
    pub plates: Vec<C3dPlate>,
    /// Analog rate, Hz.
    pub rate: f64,
    /// Time of sample 0, s.
    pub start_time: f64,
    /// Sample-major: `samples[k · plates + p]`.
    pub samples: Vec<PlateSample>,
    /// Combined CoP (coplanar plates) or pseudo-CoP-ZMP (two planes) of each sample.
    pub combined: Vec<Result<CombinedCop, CombineError>>,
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

    /// Sample `k` of plate `p` (0-based).
    ///
    /// ```
    /// // Vertical force of plate 0 over the whole recording.
    /// fn fz(series: &copzmp::io::c3d::ForcePlateSeries) -> Vec<f64> {
    ///     (0..series.len()).map(|k| series.sample(k, 0).wrench.force.z).collect()
    /// }
    /// ```
    pub fn sample(&self, k: usize, p: usize) -> &PlateSample {
        &self.samples[k * self.plates.len() + p]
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
fn length_unit(units: &str) -> Option<f64> {
    match units.trim().to_ascii_lowercase().as_str() {
        "mm" => Some(1e-3),
        "cm" => Some(1e-2),
        "dm" => Some(1e-1),
        "m" => Some(1.0),
        "in" | "inch" | "inches" => Some(0.0254),
        "ft" => Some(0.3048),
        _ => None,
    }
}

const FP: &str = "FORCE_PLATFORM";

impl C3d {
    /// Metres per length unit of the file (`POINT:UNITS`; metres when absent, as ezc3d).
    ///
    /// ```no_run
    /// let f = copzmp::io::c3d::C3d::read("walk.c3d").unwrap();
    /// assert_eq!(f.length_unit().unwrap(), 1e-3);
    /// ```
    pub fn length_unit(&self) -> Result<f64, C3dError> {
        if self.points.units.is_empty() {
            return Ok(1.0);
        }
        length_unit(&self.points.units).ok_or_else(|| {
            C3dError::bad_param(
                "POINT",
                "UNITS",
                format!("unknown length unit {:?}", self.points.units),
            )
        })
    }

    /// The plates of `FORCE_PLATFORM` (none when the group or `USED` is absent or zero).
    ///
    /// `ORIGIN` is the surface centre relative to the transducer origin in plate axes, `z ≤ 0`;
    /// for types 1–4 and 7 a positive `z` is the writer's sign error (the AMTI description sign)
    /// and the vector is negated, as ezc3d and Visual3D do.
    ///
    /// ```no_run
    /// let f = copzmp::io::c3d::C3d::read("walk.c3d").unwrap();
    /// for p in f.force_plates().unwrap() { println!("type {}", p.plate.kind.c3d_type()); }
    /// ```
    pub fn force_plates(&self) -> Result<Vec<C3dPlate>, C3dError> {
        let params = &self.parameters;
        let used = match params.integer(FP, "USED")? {
            None => return Ok(Vec::new()),
            Some(u) if u <= 0 => return Ok(Vec::new()),
            Some(u) => u as usize,
        };
        let types = params
            .get(FP, "TYPE")
            .ok_or_else(|| C3dError::missing(FP, "TYPE"))?
            .integers()
            .ok_or_else(|| C3dError::bad_param(FP, "TYPE", "expected integers"))?;
        if types.len() < used {
            return Err(C3dError::bad_param(
                FP,
                "TYPE",
                format!("{} values for USED = {used} plates", types.len()),
            ));
        }
        let corners = params
            .numbers_extended(FP, "CORNERS")?
            .ok_or_else(|| C3dError::missing(FP, "CORNERS"))?;
        if corners.len() < 12 * used {
            return Err(C3dError::bad_param(
                FP,
                "CORNERS",
                format!(
                    "{} values for USED = {used} plates (12 each)",
                    corners.len()
                ),
            ));
        }
        let origins = params
            .numbers_extended(FP, "ORIGIN")?
            .ok_or_else(|| C3dError::missing(FP, "ORIGIN"))?;
        if origins.len() < 3 * used {
            return Err(C3dError::bad_param(
                FP,
                "ORIGIN",
                format!("{} values for USED = {used} plates (3 each)", origins.len()),
            ));
        }
        let channel_param = params
            .get(FP, "CHANNEL")
            .ok_or_else(|| C3dError::missing(FP, "CHANNEL"))?;
        let channel_ids = channel_param
            .integers()
            .ok_or_else(|| C3dError::bad_param(FP, "CHANNEL", "expected integers"))?;
        let per_plate = channel_param
            .dimensions
            .first()
            .copied()
            .unwrap_or(channel_ids.len());
        let zero = match params.get(FP, "ZERO").and_then(|p| p.integers()) {
            Some(z) if z.len() >= 2 && z[0] > 0 && z[1] >= z[0] => {
                Some((z[0] as usize, z[1] as usize))
            }
            _ => None,
        };
        let unit = self.length_unit()?;
        let mut plates = Vec::with_capacity(used);
        for i in 0..used {
            let plate_no = i + 1;
            let t = types[i];
            let c = &corners[12 * i..12 * (i + 1)];
            let corners4 = [0, 1, 2, 3].map(|k| Point3::new(c[3 * k], c[3 * k + 1], c[3 * k + 2]));
            let mut origin = Vec3::new(origins[3 * i], origins[3 * i + 1], origins[3 * i + 2]);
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
                other => {
                    return Err(C3dError::UnsupportedPlateType {
                        plate: plate_no,
                        plate_type: other,
                    })
                }
            };
            if origin.z > 0.0 {
                origin = -origin;
            }
            let n = kind.channel_count();
            if per_plate < n || channel_ids.len() < per_plate * (i + 1) {
                return Err(C3dError::bad_param(
                    FP,
                    "CHANNEL",
                    format!(
                        "plate {plate_no} (type {t}) needs {n} channels; CHANNEL has dimensions {:?}",
                        channel_param.dimensions
                    ),
                ));
            }
            let mut channels = Vec::with_capacity(n);
            for (j, &id) in channel_ids[per_plate * i..per_plate * i + n]
                .iter()
                .enumerate()
            {
                if id < 1 || id as usize > self.analog.channel_count {
                    return Err(C3dError::bad_param(
                        FP,
                        "CHANNEL",
                        format!(
                            "plate {plate_no}, channel {}: analog channel {id} does not exist (the file has {})",
                            j + 1,
                            self.analog.channel_count
                        ),
                    ));
                }
                channels.push(id as usize - 1);
            }
            let plate =
                ForcePlate::new(kind, corners4, origin, unit).map_err(|error| C3dError::Plate {
                    plate: plate_no,
                    error,
                })?;
            plates.push(C3dPlate {
                plate,
                channels,
                zero,
            });
        }
        Ok(plates)
    }

    /// `FORCE_PLATFORM:CAL_MATRIX` of plate `i` (0-based), `N × N`, stored column by column
    /// (C3D User Guide: `CAL_MATRIX(1,2,1)` is the first element of the second column). An empty
    /// parameter is the identity (Motion Analysis files), as in ezc3d.
    fn calibration<const N: usize>(&self, i: usize) -> Result<SMatrix<f64, N, N>, C3dError> {
        let p = self
            .parameters
            .get(FP, "CAL_MATRIX")
            .ok_or_else(|| C3dError::missing(FP, "CAL_MATRIX"))?;
        let v = p
            .numbers()
            .ok_or_else(|| C3dError::bad_param(FP, "CAL_MATRIX", "expected numbers"))?;
        if v.is_empty() {
            return Ok(SMatrix::identity());
        }
        let d = &p.dimensions;
        if d.len() < 2 || d[0] != N || d[1] != N || v.len() < N * N * (i + 1) {
            return Err(C3dError::bad_param(
                FP,
                "CAL_MATRIX",
                format!(
                    "plate {} needs a {N}×{N} matrix; the parameter has dimensions {d:?}",
                    i + 1
                ),
            ));
        }
        Ok(SMatrix::from_column_slice(&v[N * N * i..N * N * (i + 1)]))
    }

    /// Every analog sample of every plate: the wrench on the subject (lab frame, SI, about the
    /// plate's surface centre), the CoP on the surface with normal force, friction and free moment
    /// (undefined when unloaded), and the combined point of all loaded plates (see
    /// [`crate::contact::force_plate::combined_center_of_pressure`]).
    ///
    /// ```no_run
    /// use copzmp::io::c3d::{C3d, PlateOptions};
    /// let s = C3d::read("walk.c3d").unwrap().force_plate_series(&PlateOptions::default()).unwrap();
    /// println!("{} samples at {} Hz", s.len(), s.rate);
    /// ```
    pub fn force_plate_series(&self, options: &PlateOptions) -> Result<ForcePlateSeries, C3dError> {
        let plates = self.force_plates()?;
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
        let mut baselines: Vec<Vec<f64>> = Vec::with_capacity(plates.len());
        for (i, p) in plates.iter().enumerate() {
            let mut b = vec![0.0; p.channels.len()];
            if options.zero_baseline {
                if let Some((first, last)) = p.zero {
                    let spf = analog.samples_per_frame;
                    let (k0, k1) = ((first - 1) * spf, last * spf);
                    if last > self.frame_count || k1 <= k0 {
                        return Err(C3dError::bad_param(
                            FP,
                            "ZERO",
                            format!(
                                "plate {}: baseline frames {first}..={last} outside the {} frames",
                                i + 1,
                                self.frame_count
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
        let mut samples = Vec::with_capacity(n * plates.len());
        let mut combined = Vec::with_capacity(n);
        let mut buf = [0.0f64; 8];
        for k in 0..n {
            let s = analog.sample(k);
            let first = samples.len();
            for (i, (p, base)) in plates.iter().zip(&baselines).enumerate() {
                for (j, &c) in p.channels.iter().enumerate() {
                    buf[j] = s[c] - base[j];
                }
                let sample = p
                    .plate
                    .sample(&buf[..p.channels.len()], options.threshold)
                    .map_err(|error| C3dError::Plate {
                        plate: i + 1,
                        error,
                    })?; // unreachable: channel counts match by construction
                samples.push(sample);
            }
            combined.push(combined_center_of_pressure(
                &samples[first..],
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
        })
    }
}

/// Writes a series as CSV (columns in `docs/formats.md`, "C3D force plates"): `time`, then per
/// plate `fp<i>.fx fy fz` (N) and `fp<i>.mx my mz` (N·m, about the lab origin) of the wrench on
/// the subject, `fp<i>.copx copy copz` (m), `fp<i>.tz` (free moment, N·m), `fp<i>.status`, then
/// `combined.copx copy copz`, `combined.fn` (N), `combined.case` and `combined.status`. Cells of
/// an undefined point are empty and its status says why (`no_contact`, …).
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
            let s = series.sample(k, p);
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

//! Per-sample sources of a trial: a *contact source* per contact (its ground contact wrench,
//! world frame) and one *body source* (the whole-body gravito-inertial wrench), read from the files
//! the trial names and checked to share one time base.

use std::path::{Path, PathBuf};

use super::Status;
use crate::algorithms::centroidal;
use crate::algorithms::differentiate::Scheme;
use crate::algorithms::kinematics::forward_kinematics;
use crate::balance::gravito_inertial_wrench;
use crate::contact::ft_sensor::{FootMotion, FtReading, FtSensor, MassBelow};
use crate::contact::load_cells::LoadCells;
use crate::io::c3d::{C3d, C3dError, ForcePlateSeries, PlateOptions};
use crate::io::motion::{Motion, MotionError};
use crate::io::table::{Table, TableError};
use crate::io::trial::{BodySpec, MissingPolicy, SensorSpec, Trial, TrialError};
use crate::model::segments::{SegmentError, SegmentModel, SegmentMotion};
use crate::model::{BaseJoint, Data, FrameId, Model, ModelError, State, UrdfOptions};
use crate::spatial::{Plane, Point3, Pose, Vec3, Wrench};

/// Two files share a time base when their `time` cells differ by less than this, s. 1 µs is far
/// below any sampling period used in gait labs or on robots (≤ 10 kHz), and far above the
/// rounding of times written with 6 decimals or more.
pub const TIME_TOLERANCE: f64 = 1e-6;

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
        /// The tolerance, m ([`SURFACE_TOLERANCE`]).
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

/// Where a contact's wrench comes from, per sample.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ContactSource {
    /// Six columns of a table: the contact wrench in world, moment about the world origin.
    WorldWrench {
        /// Index into the recording's tables.
        table: usize,
        /// Column indices of `fx fy fz mx my mz`.
        columns: [usize; 6],
    },
    /// A six-axis F/T sensor on a model frame (`fx fy fz tx ty tz`, sensor frame), with bias
    /// and mass-below compensation ([`FtSensor::contact_wrench`]).
    ForceTorque {
        /// Index into the recording's tables.
        table: usize,
        /// Column indices of `fx fy fz tx ty tz`.
        columns: [usize; 6],
        /// The sensor calibration.
        sensor: Box<FtSensor>,
        /// The model frame of the sensor.
        frame: FrameId,
    },
    /// Load cells in a sole (`contact::load_cells`), the sole pose from the model.
    LoadCells {
        /// Index into the recording's tables.
        table: usize,
        /// Column of each cell (1-axis: one per cell; 3-axis: `x y z` per cell).
        columns: Vec<usize>,
        /// Contact point of each cell, m, sole frame.
        positions: Vec<Point3>,
        /// 3-axis cells (else 1-axis, normal force).
        three_axis: bool,
    },
    /// A force plate of a C3D file, resampled at the recording's times (nearest plate sample,
    /// see [`nearest_plate_sample`]) when the recording is loaded: the wrench on the subject,
    /// lab (world) frame.
    ForcePlate {
        /// 0-based plate index in its file.
        plate: usize,
        /// The wrench at each sample of the recording ([`Status::MissingData`] when no plate
        /// sample is within half a plate period of that time).
        wrenches: Vec<Result<Wrench, Status>>,
    },
}

/// The plate sample to use at time `t` (s) for a plate series starting at `start` (s), sampled at
/// `rate` (Hz) with `len` samples: the **nearest** sample (no interpolation: a gait-lab plate at
/// 1 kHz against a 100–200 Hz motion is off by at most half a millisecond, and a nearest sample
/// is a wrench that was measured, with its CoP on the plate). `None` when `t` is more than half
/// a plate period (plus [`TIME_TOLERANCE`]) outside the series.
///
/// ```
/// use copzmp::analysis::source::nearest_plate_sample;
/// assert_eq!(nearest_plate_sample(0.0123, 0.0, 1000.0, 100), Some(12));
/// assert_eq!(nearest_plate_sample(0.0126, 0.0, 1000.0, 100), Some(13));
/// assert_eq!(nearest_plate_sample(0.2, 0.0, 1000.0, 100), None);
/// ```
pub fn nearest_plate_sample(t: f64, start: f64, rate: f64, len: usize) -> Option<usize> {
    if len == 0 || !rate.is_finite() || rate <= 0.0 || !t.is_finite() || !start.is_finite() {
        return None;
    }
    let k = ((t - start) * rate).round();
    let k = k.clamp(0.0, (len - 1) as f64);
    let dt = (t - (start + k / rate)).abs();
    if dt <= 0.5 / rate + TIME_TOLERANCE {
        Some(k as usize)
    } else {
        None
    }
}

/// The wrench of plate `plate` of `series` at each time of `time` (nearest plate sample).
fn resample_plate(
    series: &ForcePlateSeries,
    plate: usize,
    time: &[f64],
) -> Vec<Result<Wrench, Status>> {
    time.iter()
        .map(|&t| {
            let k = nearest_plate_sample(t, series.start_time, series.rate, series.len())
                .ok_or(Status::MissingData)?;
            let w = series.sample(k, plate).wrench;
            if w.is_finite() {
                Ok(w)
            } else {
                Err(Status::MissingData)
            }
        })
        .collect()
}

/// Where the whole-body gravito-inertial wrench comes from, per sample.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum BodySource {
    /// No body source: the ZMP is not computed ([`Status::NoBody`]).
    None,
    /// A CoM trajectory (eqs. 8–9 with the given mass).
    CenterOfMass {
        /// Index into the recording's tables.
        table: usize,
        /// Columns of the CoM position, world, m.
        com: [usize; 3],
        /// Columns of the CoM velocity, world, m/s (optional: central differences without).
        velocity: Option<[usize; 3]>,
        /// Columns of the CoM acceleration, world, m/s².
        acceleration: [usize; 3],
        /// Columns of the rate of angular momentum about the CoM, world axes, N·m.
        angular_momentum_rate: Option<[usize; 3]>,
        /// Total mass, kg.
        mass: f64,
        /// Gravity, m/s², world.
        gravity: Vec3,
    },
    /// A URDF model and its motion: kinematics per sample, then eqs. (8)–(9).
    Model {
        /// The model.
        model: Box<Model>,
        /// The motion, one sample per row of the reference file.
        motion: Box<Motion>,
        /// Gravity, m/s², world.
        gravity: Vec3,
    },
    /// A segment model and its segment motion (gait labs): centroidal dynamics of the segments
    /// per sample, then eqs. (8)–(9).
    Segments {
        /// The model.
        model: Box<SegmentModel>,
        /// The motion, one sample per recording sample.
        motion: Box<SegmentMotion>,
        /// Gravity, m/s², world.
        gravity: Vec3,
    },
}

/// The per-sample workspace of a [`Recording`] (Model/Data style): filled by
/// [`Recording::load_sample`] without allocating.
#[derive(Debug, Clone)]
pub struct Workspace {
    data: Option<Data>,
    state: Option<State>,
    /// Contact wrench of each contact, world frame.
    pub wrenches: Vec<Result<Wrench, Status>>,
    /// The gravito-inertial wrench.
    pub gravito_inertial: Result<Wrench, Status>,
    /// The CoM velocity, m/s, world (for the capture point): from the model's kinematics, the
    /// segments' centroidal dynamics, or a CoM file's `com.vx com.vy com.vz` columns (central
    /// differences of `com.x com.y com.z` when it has none).
    pub com_velocity: Result<Vec3, Status>,
    /// `world_from_sole` of each contact, when a model gives it.
    pub soles: Vec<Option<Pose>>,
    sensors: Vec<Option<(Pose, FootMotion)>>,
}

/// The data of a trial, read and checked, ready for the per-sample pipeline.
#[derive(Debug, Clone)]
pub struct Recording {
    /// The trial.
    pub trial: Trial,
    /// Sample times, s, strictly increasing.
    pub time: Vec<f64>,
    /// The tables read (each file once).
    pub tables: Vec<Table>,
    /// One contact source per contact of the trial, in trial order.
    pub contacts: Vec<ContactSource>,
    /// The body source.
    pub body: BodySource,
    /// The surface plane of each contact.
    pub contact_planes: Vec<Plane>,
    /// The model frame of each contact's sole (`contact.link`), when there is a model.
    pub sole_frames: Vec<Option<FrameId>>,
}

struct Loader<'a> {
    trial: &'a Trial,
    tables: Vec<(PathBuf, Table)>,
}

impl Loader<'_> {
    fn table(&mut self, path: &Path) -> Result<usize, AnalysisError> {
        if let Some(i) = self.tables.iter().position(|(p, _)| p == path) {
            return Ok(i);
        }
        let table = Table::read_csv(path)?;
        table.require_increasing("time")?;
        if table.rows() == 0 {
            return Err(AnalysisError::NoSamples {
                file: table.file().to_owned(),
            });
        }
        self.tables.push((path.to_path_buf(), table));
        Ok(self.tables.len() - 1)
    }

    fn columns<const N: usize>(
        &self,
        table: usize,
        prefix: &str,
        suffixes: [&str; N],
    ) -> Result<[usize; N], AnalysisError> {
        let t = &self.tables[table].1;
        let mut out = [0; N];
        for (o, s) in out.iter_mut().zip(suffixes) {
            let name = format!("{prefix}.{s}");
            *o = t.index_of(&name).ok_or_else(|| TableError::MissingColumn {
                file: t.file().to_owned(),
                column: name.clone(),
            })?;
            if self.trial.missing_samples == MissingPolicy::Error {
                t.require_complete(&[&name])?;
            }
        }
        Ok(out)
    }
}

impl Recording {
    /// Reads every file of `trial`, checks columns, times and values, and returns the
    /// recording. Errors name the file and line/column or key.
    pub fn load(trial: &Trial) -> Result<Self, AnalysisError> {
        let trial_file = trial.path.display().to_string();
        let mut loader = Loader {
            trial,
            tables: Vec::new(),
        };
        let model = match &trial.body {
            Some(BodySpec::Urdf {
                urdf,
                floating_base,
                ..
            }) => {
                let base = if *floating_base {
                    BaseJoint::Floating
                } else {
                    BaseJoint::Fixed
                };
                Some((
                    Model::from_urdf_file_with(urdf, &UrdfOptions::with_base(base))?,
                    urdf.display().to_string(),
                ))
            }
            _ => None,
        };
        let frame = |key: String, link: &str| -> Result<FrameId, AnalysisError> {
            let Some((m, urdf)) = &model else {
                return Err(AnalysisError::Unsupported {
                    file: trial_file.clone(),
                    key,
                    what: "a link without a [model]".to_owned(),
                });
            };
            m.frame_id(link).map_err(|_| AnalysisError::UnknownLink {
                file: trial_file.clone(),
                key,
                link: link.to_owned(),
                model: urdf.clone(),
            })
        };
        let mut contacts = Vec::with_capacity(trial.contacts.len());
        let mut contact_planes = Vec::with_capacity(trial.contacts.len());
        let mut c3ds: Vec<(PathBuf, ForcePlateSeries)> = Vec::new();
        let mut plate_of: Vec<Option<usize>> = Vec::with_capacity(trial.contacts.len());
        let mut pending_surface: Vec<usize> = Vec::new();
        let mut sole_frames = Vec::with_capacity(trial.contacts.len());
        for (i, c) in trial.contacts.iter().enumerate() {
            sole_frames.push(match (&c.link, &model) {
                (Some(link), Some(_)) => Some(frame(format!("contact[{i}].link"), link)?),
                _ => None,
            });
            match &c.sensor {
                SensorSpec::WorldWrench { file, prefix } => {
                    let table = loader.table(file)?;
                    let columns =
                        loader.columns(table, prefix, ["fx", "fy", "fz", "mx", "my", "mz"])?;
                    contacts.push(ContactSource::WorldWrench { table, columns });
                }
                SensorSpec::ForceTorque {
                    file,
                    prefix,
                    link,
                    mass_below,
                    com_below,
                    bias,
                } => {
                    let frame = frame(format!("contact[{i}].sensor.link"), link)?;
                    let table = loader.table(file)?;
                    let columns =
                        loader.columns(table, prefix, ["fx", "fy", "fz", "tx", "ty", "tz"])?;
                    let mut sensor =
                        FtSensor::new(Pose::identity()).with_bias(FtReading::from_array(*bias));
                    if *mass_below > 0.0 {
                        sensor = sensor
                            .with_mass_below(MassBelow::point_mass(
                                *mass_below,
                                Point3::from(*com_below),
                            ))
                            .map_err(|e| AnalysisError::Unsupported {
                                file: trial_file.clone(),
                                key: format!("contact[{i}].sensor.mass_below"),
                                what: e.to_string(),
                            })?;
                    }
                    contacts.push(ContactSource::ForceTorque {
                        table,
                        columns,
                        sensor: Box::new(sensor),
                        frame,
                    });
                }
                SensorSpec::LoadCells {
                    file,
                    prefix,
                    cells,
                    axes,
                } => {
                    let table = loader.table(file)?;
                    let mut columns = Vec::with_capacity(cells.len() * usize::from(*axes));
                    for k in 1..=cells.len() {
                        if *axes == 3 {
                            columns.extend(loader.columns(
                                table,
                                &format!("{prefix}.f{k}"),
                                ["x", "y", "z"],
                            )?);
                        } else {
                            let name = format!("{prefix}.f{k}");
                            let t = &loader.tables[table].1;
                            let col =
                                t.index_of(&name).ok_or_else(|| TableError::MissingColumn {
                                    file: t.file().to_owned(),
                                    column: name.clone(),
                                })?;
                            if trial.missing_samples == MissingPolicy::Error {
                                t.require_complete(&[&name])?;
                            }
                            columns.push(col);
                        }
                    }
                    contacts.push(ContactSource::LoadCells {
                        table,
                        columns,
                        positions: cells.iter().map(|c| Point3::from(*c)).collect(),
                        three_axis: *axes == 3,
                    });
                }
                SensorSpec::ForcePlate { file, plate } => {
                    let index = match c3ds.iter().position(|(p, _)| p == file) {
                        Some(k) => k,
                        None => {
                            let c3d_err = |source| AnalysisError::C3d {
                                file: file.display().to_string(),
                                source,
                            };
                            let series = C3d::read(file)
                                .map_err(c3d_err)?
                                .force_plate_series(&PlateOptions::default())
                                .map_err(c3d_err)?;
                            c3ds.push((file.clone(), series));
                            c3ds.len() - 1
                        }
                    };
                    let series = &c3ds[index].1;
                    if *plate >= series.plates.len() || series.is_empty() {
                        return Err(AnalysisError::NoSuchPlate {
                            file: trial_file,
                            key: format!("contact[{i}].sensor.plate"),
                            plate: plate + 1,
                            file_c3d: file.display().to_string(),
                            plates: series.plates.len(),
                        });
                    }
                    // The plate surface is the contact plane.
                    contact_planes.push(series.sample(0, *plate).surface);
                    contacts.push(ContactSource::ForcePlate {
                        plate: index, // file index for now; resampled below
                        wrenches: Vec::new(),
                    });
                    plate_of.push(Some(*plate));
                    continue;
                }
                other => {
                    return Err(AnalysisError::Unsupported {
                        file: trial_file,
                        key: format!("contact[{i}].sensor.kind"),
                        what: format!("sensor kind `{}`", other.kind()),
                    })
                }
            }
            plate_of.push(None);
            match c.surface {
                Some(surface) => contact_planes.push(trial.surfaces[surface].plane),
                None => {
                    // Chosen below from the sole pose (nearest surface); a placeholder until then.
                    pending_surface.push(i);
                    contact_planes.push(trial.surfaces[0].plane);
                }
            }
        }
        let body = match &trial.body {
            None => BodySource::None,
            Some(BodySpec::CenterOfMass { file, mass }) => {
                let table = loader.table(file)?;
                let com = loader.columns(table, "com", ["x", "y", "z"])?;
                let acceleration = loader.columns(table, "com", ["ax", "ay", "az"])?;
                let t = &loader.tables[table].1;
                let has_velocity = t.index_of("com.vx").is_some()
                    || t.index_of("com.vy").is_some()
                    || t.index_of("com.vz").is_some();
                let angular_momentum_rate = if t.index_of("hdot.x").is_some()
                    || t.index_of("hdot.y").is_some()
                    || t.index_of("hdot.z").is_some()
                {
                    Some(loader.columns(table, "hdot", ["x", "y", "z"])?)
                } else {
                    None
                };
                let velocity = if has_velocity {
                    Some(loader.columns(table, "com", ["vx", "vy", "vz"])?)
                } else {
                    None
                };
                BodySource::CenterOfMass {
                    table,
                    com,
                    velocity,
                    acceleration,
                    angular_momentum_rate,
                    mass: *mass,
                    gravity: trial.gravity,
                }
            }
            Some(BodySpec::Urdf { motion, .. }) => {
                let Some((model, _)) = model else {
                    return Err(AnalysisError::Unsupported {
                        file: trial_file,
                        key: "model".to_owned(),
                        what: "a model that did not load".to_owned(),
                    });
                };
                let motion = Motion::read_csv(&model, motion, Scheme::CentralDifference)?;
                BodySource::Model {
                    model: Box::new(model),
                    motion: Box::new(motion),
                    gravity: trial.gravity,
                }
            }
            Some(BodySpec::Segments { segments, motion }) => {
                let model = SegmentModel::from_toml_file(segments)?;
                let motion = SegmentMotion::read_csv(&model, motion, Scheme::CentralDifference)?;
                if motion.is_empty() {
                    return Err(AnalysisError::NoSamples {
                        file: motion_file(trial),
                    });
                }
                BodySource::Segments {
                    model: Box::new(model),
                    motion: Box::new(motion),
                    gravity: trial.gravity,
                }
            }
        };
        let tables: Vec<Table> = loader.tables.into_iter().map(|(_, t)| t).collect();
        // The time base: the first CSV file read, else the segment motion (force plates are
        // resampled at it).
        let time = match (tables.first(), &body) {
            (Some(reference), _) => {
                let time = reference.column("time")?.to_vec();
                for t in &tables[1..] {
                    check_same_time(reference, t.file(), t.column("time")?, |row| {
                        t.line_of_row(row)
                    })?;
                }
                if let BodySource::Segments { motion, .. } = &body {
                    check_same_time(reference, &motion_file(trial), motion.times(), |row| {
                        row as u64 + 2
                    })?;
                }
                time
            }
            (None, BodySource::Segments { motion, .. }) => motion.times().to_vec(),
            (None, _) => {
                return Err(AnalysisError::Unsupported {
                    file: trial_file,
                    key: "contact".to_owned(),
                    what: "force plates without a segment motion to give the time base".to_owned(),
                })
            }
        };
        for &i in &pending_surface {
            contact_planes[i] =
                trial.surfaces[choose_surface(trial, i, &body, &sole_frames)?].plane;
        }
        for (source, plate) in contacts.iter_mut().zip(&plate_of) {
            if let (ContactSource::ForcePlate { plate: p, wrenches }, Some(in_file)) =
                (source, plate)
            {
                *wrenches = resample_plate(&c3ds[*p].1, *in_file, &time);
                *p = *in_file;
            }
        }
        if let (
            Some(reference),
            BodySource::Model { motion, .. },
            Some(BodySpec::Urdf { motion: file, .. }),
        ) = (tables.first(), &body, &trial.body)
        {
            check_same_time(
                reference,
                &file.display().to_string(),
                motion.times(),
                |row| row as u64 + 2,
            )?;
        }
        Ok(Self {
            trial: trial.clone(),
            time,
            tables,
            contacts,
            body,
            contact_planes,
            sole_frames,
        })
    }

    /// Number of samples.
    pub fn samples(&self) -> usize {
        self.time.len()
    }

    /// A workspace for [`Recording::load_sample`] (allocated once, reused for every sample).
    pub fn workspace(&self) -> Workspace {
        let k = self.contacts.len();
        let (data, state) = match &self.body {
            BodySource::Model { model, motion, .. } => {
                (Some(Data::new(model)), Some(motion.new_state(model)))
            }
            _ => (None, None),
        };
        Workspace {
            data,
            state,
            wrenches: vec![Err(Status::MissingData); k],
            gravito_inertial: Err(Status::NoBody),
            com_velocity: Err(Status::NoBody),
            soles: vec![None; k],
            sensors: vec![None; k],
        }
    }

    /// Fills `ws` with sample `sample`: kinematics (with a model), the gravito-inertial wrench,
    /// the sole poses and every contact wrench. Allocates nothing.
    pub fn load_sample(&self, sample: usize, ws: &mut Workspace) {
        ws.gravito_inertial = match &self.body {
            BodySource::Model {
                model,
                motion,
                gravity,
            } => self.kinematics(model, motion, *gravity, sample, ws),
            _ => self.gravito_inertial(sample),
        };
        if !matches!(self.body, BodySource::Model { .. }) {
            ws.com_velocity = self.com_velocity(sample);
        }
        for c in 0..self.contacts.len() {
            ws.wrenches[c] = self.contact_wrench(c, sample, ws);
        }
    }

    fn kinematics(
        &self,
        model: &Model,
        motion: &Motion,
        gravity: Vec3,
        sample: usize,
        ws: &mut Workspace,
    ) -> Result<Wrench, Status> {
        ws.soles.iter_mut().for_each(|s| *s = None);
        ws.sensors.iter_mut().for_each(|s| *s = None);
        ws.com_velocity = Err(Status::NoBody);
        let (Some(data), Some(state)) = (ws.data.as_mut(), ws.state.as_mut()) else {
            return Err(Status::NoBody);
        };
        if !motion.fill_state(sample, state) {
            ws.com_velocity = Err(Status::MissingData);
            return Err(Status::MissingData);
        }
        let Ok(kin) = forward_kinematics(model, data, state) else {
            ws.com_velocity = Err(Status::NonFinite);
            return Err(Status::NonFinite);
        };
        let v = centroidal::centroidal_dynamics(&kin).com_velocity;
        ws.com_velocity = if crate::spatial::is_finite3(&v) {
            Ok(v)
        } else {
            Err(Status::NonFinite)
        };
        for (c, f) in self.sole_frames.iter().enumerate() {
            ws.soles[c] = f.map(|f| kin.frame_pose(f));
        }
        for (c, source) in self.contacts.iter().enumerate() {
            if let ContactSource::ForceTorque { frame, sensor, .. } = source {
                let pose = kin.frame_pose(*frame);
                let twist = kin.frame_velocity(*frame);
                let acc = kin.frame_acceleration(*frame);
                let com = sensor
                    .mass_below
                    .map_or(Point3::from(pose.translation.vector), |b| {
                        pose * b.com_in_sensor
                    });
                let foot = FootMotion {
                    com_acceleration: acc.linear_at(&com, &twist.angular),
                    angular_velocity: twist.angular,
                    angular_acceleration: acc.angular,
                };
                ws.sensors[c] = Some((pose, foot));
            }
        }
        let gi = centroidal::gravito_inertial_wrench(&kin, gravity); // eqs. (8)–(9)
        if gi.is_finite() {
            Ok(gi)
        } else {
            Err(Status::NonFinite)
        }
    }

    /// The contact wrench of contact `contact` at sample `sample`, world frame; needs the
    /// workspace filled for that sample (sensor poses). [`Status::MissingData`] when a cell of
    /// its row is missing.
    #[inline]
    pub fn contact_wrench(
        &self,
        contact: usize,
        sample: usize,
        ws: &Workspace,
    ) -> Result<Wrench, Status> {
        match &self.contacts[contact] {
            ContactSource::WorldWrench { table, columns } => {
                let v = self.cells(*table, columns, sample)?;
                Ok(Wrench::new(
                    Vec3::new(v[0], v[1], v[2]),
                    Vec3::new(v[3], v[4], v[5]),
                    Point3::origin(),
                ))
            }
            ContactSource::ForceTorque {
                table,
                columns,
                sensor,
                ..
            } => {
                let v = self.cells(*table, columns, sample)?;
                let Some((world_from_sensor, foot)) = &ws.sensors[contact] else {
                    return Err(Status::NoBody);
                };
                let gravity = match &self.body {
                    BodySource::Model { gravity, .. } => *gravity,
                    _ => self.trial.gravity,
                };
                Ok(sensor.contact_wrench(
                    &FtReading::from_array(v),
                    world_from_sensor,
                    gravity,
                    Some(foot),
                ))
            }
            ContactSource::LoadCells {
                table,
                columns,
                positions,
                three_axis,
            } => {
                let Some(world_from_sole) = ws.soles[contact] else {
                    return Err(Status::NoFootprint);
                };
                let t = &self.tables[*table];
                let cell = |c: usize| -> Result<f64, Status> {
                    let v = t
                        .column_at(c)
                        .and_then(|col| col.get(sample))
                        .copied()
                        .ok_or(Status::MissingData)?;
                    if v.is_finite() {
                        Ok(v)
                    } else {
                        Err(Status::MissingData)
                    }
                };
                // Each cell through `contact::load_cells` (eqs. 2–3 for discrete points), summed.
                let mut total = Wrench::zero_at(Point3::from(world_from_sole.translation.vector));
                for (k, p) in positions.iter().enumerate() {
                    let one = LoadCells::new([*p]);
                    let w = if *three_axis {
                        let f = Vec3::new(
                            cell(columns[3 * k])?,
                            cell(columns[3 * k + 1])?,
                            cell(columns[3 * k + 2])?,
                        );
                        one.contact_wrench_3axis(&[f], &world_from_sole)
                    } else {
                        one.contact_wrench(&[cell(columns[k])?], &world_from_sole)
                    };
                    total = total.plus(&w);
                }
                Ok(total)
            }
            ContactSource::ForcePlate { wrenches, .. } => wrenches
                .get(sample)
                .copied()
                .unwrap_or(Err(Status::MissingData)),
        }
    }

    /// Eqs. (8)–(9): the gravito-inertial wrench at sample `sample` from a CoM body source,
    /// world frame, about the CoM; [`Status::NoBody`] without one (a model's wrench comes from
    /// [`Recording::load_sample`]).
    #[inline]
    pub fn gravito_inertial(&self, sample: usize) -> Result<Wrench, Status> {
        match &self.body {
            BodySource::None | BodySource::Model { .. } => Err(Status::NoBody),
            BodySource::Segments {
                model,
                motion,
                gravity,
            } => {
                if sample >= motion.len() {
                    return Err(Status::MissingData);
                }
                let c = model
                    .centroidal(motion.sample(sample))
                    .map_err(|_| Status::NonFinite)?;
                let gi = c.gravito_inertial_wrench(*gravity); // eqs. (8)–(9)
                if gi.is_finite() {
                    Ok(gi)
                } else {
                    Err(Status::NonFinite)
                }
            }
            BodySource::CenterOfMass {
                table,
                com,
                acceleration,
                angular_momentum_rate,
                mass,
                gravity,
                ..
            } => {
                let g = self.cells(*table, com, sample)?;
                let a = self.cells(*table, acceleration, sample)?;
                let h = match angular_momentum_rate {
                    Some(c) => self.cells(*table, c, sample)?,
                    None => [0.0; 3],
                };
                Ok(gravito_inertial_wrench(
                    *mass,
                    Point3::new(g[0], g[1], g[2]),
                    Vec3::new(a[0], a[1], a[2]),
                    Vec3::new(h[0], h[1], h[2]),
                    *gravity,
                ))
            }
        }
    }

    /// The CoM velocity at `sample`, m/s, world, for the bodies without a model (filled by
    /// [`Recording::load_sample`] for a model): the segments' centroidal dynamics; a CoM file's
    /// `com.vx com.vy com.vz` columns, else the central difference of its positions (one-sided
    /// at the ends, Fornberg 1988 second order).
    pub fn com_velocity(&self, sample: usize) -> Result<Vec3, Status> {
        match &self.body {
            BodySource::None | BodySource::Model { .. } => Err(Status::NoBody),
            BodySource::Segments { model, motion, .. } => {
                if sample >= motion.len() {
                    return Err(Status::MissingData);
                }
                let c = model
                    .centroidal(motion.sample(sample))
                    .map_err(|_| Status::NonFinite)?;
                Ok(c.com_velocity)
            }
            BodySource::CenterOfMass {
                table,
                com,
                velocity,
                ..
            } => {
                if let Some(v) = velocity {
                    let v = self.cells(*table, v, sample)?;
                    return Ok(Vec3::new(v[0], v[1], v[2]));
                }
                let n = self.time.len();
                if n < 2 {
                    return Err(Status::MissingData);
                }
                let (a, b) = if sample == 0 {
                    (0, 1)
                } else if sample + 1 >= n {
                    (n - 2, n - 1)
                } else {
                    (sample - 1, sample + 1)
                };
                let pa = self.cells(*table, com, a)?;
                let pb = self.cells(*table, com, b)?;
                let dt = self.time[b] - self.time[a];
                let v = Vec3::new(pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]) / dt;
                if crate::spatial::is_finite3(&v) {
                    Ok(v)
                } else {
                    Err(Status::NonFinite)
                }
            }
        }
    }

    #[inline]
    fn cells<const N: usize>(
        &self,
        table: usize,
        columns: &[usize; N],
        sample: usize,
    ) -> Result<[f64; N], Status> {
        let t = &self.tables[table];
        let mut out = [0.0; N];
        for (o, &c) in out.iter_mut().zip(columns) {
            let v = t
                .column_at(c)
                .and_then(|col| col.get(sample))
                .copied()
                .ok_or(Status::MissingData)?;
            if !v.is_finite() {
                return Err(Status::MissingData);
            }
            *o = v;
        }
        Ok(out)
    }
}

/// How far (m) the sole origin may be from a surface's plane for [`nearest_surface`] to pick it
/// when a contact gives no `surface`: 2 cm, more than the thickness of a shoe sole or of the
/// rubber of a robot foot (the sole frame may sit on it), less than a stair riser (≥ 10 cm).
pub const SURFACE_TOLERANCE: f64 = 0.02;

/// The index of the surface whose plane is nearest to `sole` (world, m), if within `tolerance`;
/// else the distance to the nearest plane (`Err(f64::INFINITY)` without surfaces).
///
/// ```
/// use copzmp::analysis::source::nearest_surface;
/// use copzmp::io::trial::Surface;
/// use copzmp::spatial::{Plane, Point3};
/// let s = |name: &str, z: f64| Surface { name: name.into(), plane: Plane::horizontal(z) };
/// let surfaces = [s("floor", 0.0), s("step", 0.15)];
/// assert_eq!(nearest_surface(&surfaces, &Point3::new(0.0, 0.0, 0.16), 0.02), Ok(1));
/// assert!(nearest_surface(&surfaces, &Point3::new(0.0, 0.0, 0.08), 0.02).is_err());
/// ```
pub fn nearest_surface(
    surfaces: &[crate::io::trial::Surface],
    sole: &Point3,
    tolerance: f64,
) -> Result<usize, f64> {
    let mut best: Option<(usize, f64)> = None;
    for (k, s) in surfaces.iter().enumerate() {
        let d = s.plane.signed_distance(sole).abs();
        if d.is_finite() && best.is_none_or(|(_, b)| d < b) {
            best = Some((k, d));
        }
    }
    match best {
        Some((k, d)) if d <= tolerance => Ok(k),
        Some((_, d)) => Err(d),
        None => Err(f64::INFINITY),
    }
}

/// The surface of contact `i` (no `surface` given): the one nearest to its sole at the first
/// sample where the sole is within [`SURFACE_TOLERANCE`] of some surface (the contact keeps it
/// for the whole trial).
fn choose_surface(
    trial: &Trial,
    i: usize,
    body: &BodySource,
    sole_frames: &[Option<FrameId>],
) -> Result<usize, AnalysisError> {
    let c = &trial.contacts[i];
    let unsupported = |what: String| AnalysisError::Unsupported {
        file: trial.path.display().to_string(),
        key: format!("contact[{i}].surface"),
        what,
    };
    let (BodySource::Model { model, motion, .. }, Some(frame)) = (body, sole_frames[i]) else {
        return Err(unsupported(format!(
            "contact `{}`: choosing the surface nearest to the sole without a URDF [model] and the contact's `link` (give `surface`)",
            c.name
        )));
    };
    let mut data = Data::new(model);
    let mut state = motion.new_state(model);
    let mut nearest = f64::INFINITY;
    for sample in 0..motion.times().len() {
        if !motion.fill_state(sample, &mut state) {
            continue;
        }
        let Ok(kin) = forward_kinematics(model, &mut data, &state) else {
            continue;
        };
        let sole = Point3::from(kin.frame_pose(frame).translation.vector);
        match nearest_surface(&trial.surfaces, &sole, SURFACE_TOLERANCE) {
            Ok(k) => return Ok(k),
            Err(d) => nearest = nearest.min(d),
        }
    }
    Err(AnalysisError::NoNearSurface {
        file: trial.path.display().to_string(),
        key: format!("contact[{i}].surface"),
        contact: c.name.clone(),
        nearest,
        tolerance: SURFACE_TOLERANCE,
    })
}

fn motion_file(trial: &Trial) -> String {
    match &trial.body {
        Some(BodySpec::Segments { motion, .. } | BodySpec::Urdf { motion, .. }) => {
            motion.display().to_string()
        }
        _ => String::new(),
    }
}

fn check_same_time(
    reference: &Table,
    file: &str,
    b: &[f64],
    line_of_row: impl Fn(usize) -> u64,
) -> Result<(), AnalysisError> {
    let a = reference.column("time")?;
    if a.len() != b.len() {
        return Err(AnalysisError::RowCount {
            file: file.to_owned(),
            rows: b.len(),
            expected: a.len(),
            reference: reference.file().to_owned(),
        });
    }
    for (row, (x, y)) in a.iter().zip(b).enumerate() {
        if (x - y).abs().partial_cmp(&TIME_TOLERANCE) != Some(std::cmp::Ordering::Less) {
            return Err(AnalysisError::TimeMismatch {
                file: file.to_owned(),
                line: line_of_row(row),
                expected: *x,
                found: *y,
                reference: reference.file().to_owned(),
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::nearest_plate_sample;

    /// A 1 kHz plate from t = 0.1 s, 500 samples, against a 100 Hz motion from 0.1 s: every
    /// motion time lands on plate sample 10·i exactly, times between plate samples go to the
    /// nearer one, and motion times outside the plate record get none.
    #[test]
    fn plate_samples_at_motion_times() {
        let (start, rate, len) = (0.1, 1000.0, 500);
        for i in 0..50 {
            let t = 0.1 + i as f64 * 0.01;
            assert_eq!(
                nearest_plate_sample(t, start, rate, len),
                Some(10 * i),
                "t = {t}"
            );
        }
        assert_eq!(nearest_plate_sample(0.10249, start, rate, len), Some(2));
        assert_eq!(nearest_plate_sample(0.10251, start, rate, len), Some(3));
        // Last plate sample at 0.599 s: 0.5994 s is within half a period of it, 0.5996 s is not.
        assert_eq!(nearest_plate_sample(0.5994, start, rate, len), Some(499));
        assert_eq!(nearest_plate_sample(0.5996, start, rate, len), None);
        assert_eq!(nearest_plate_sample(0.0994, start, rate, len), None);
        assert_eq!(nearest_plate_sample(0.0996, start, rate, len), Some(0));
        assert_eq!(nearest_plate_sample(f64::NAN, start, rate, len), None);
        assert_eq!(nearest_plate_sample(0.2, start, 0.0, len), None);
        assert_eq!(nearest_plate_sample(0.2, start, rate, 0), None);
    }
}

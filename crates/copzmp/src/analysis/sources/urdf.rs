//! `[model]`: a URDF model and its motion CSV; per sample forward kinematics, then eqs. (8)–(9)
//! from the centroidal sums, and the poses of the contacts' soles and sensor frames.

use std::path::Path;

use super::{AnalysisError, BodySource, BodyWorkspace, ContactFrames, LoadContext};
use crate::algorithms::centroidal;
use crate::algorithms::differentiate::Scheme;
use crate::algorithms::kinematics::forward_kinematics;
use crate::algorithms::lowpass::DEFAULT_ORDER;
use crate::analysis::Status;
use crate::io::motion::{mujoco_vectors_to_named, Motion};
use crate::io::table::Table;
use crate::model::{Data, Model};
use crate::spatial::{Vec3, Wrench};

/// A URDF model over its joint motion.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfBody {
    /// The model.
    pub model: Model,
    /// The motion, one sample per row of the reference file.
    pub motion: Motion,
    /// The motion file, for errors.
    pub file: String,
    /// Gravity, m/s², world.
    pub gravity: Vec3,
}

impl UrdfBody {
    /// The model [`LoadContext`] read from `[model] urdf`, with the motion `motion`.
    pub(crate) fn load(motion: &Path, cx: &mut LoadContext<'_>) -> Result<Self, AnalysisError> {
        let Some((model, _)) = cx.take_model() else {
            return Err(AnalysisError::Unsupported {
                file: cx.trial_file.clone(),
                key: "model".to_owned(),
                what: "a model that did not load".to_owned(),
            });
        };
        let file = motion.display().to_string();
        let motion = match cx.take_bag_motion() {
            Some(m) => m, // a ROS 2 bag motion, read by `sources::bag` (never filtered)
            None => {
                let mut table = Table::read_csv(motion)?;
                if let Some(hz) = cx.trial.motion_lowpass_hz {
                    if table.index_of("qpos0").is_some() {
                        // MuJoCo's vectors hold quaternions unnamed: named columns first.
                        table = mujoco_vectors_to_named(&model, &table)?;
                    }
                    // Scalar joints (`<joint>`, `.v`, `.a`) and ball joints (`<ball>.wx …`).
                    let joints: Vec<&str> = model
                        .joint_names()
                        .chain(model.ball_joints().iter().map(|b| b.name.as_str()))
                        .collect();
                    let columns = motion_columns(&table, |name| {
                        name.starts_with("base.")
                            || joints.iter().any(|j| {
                                name.strip_prefix(j)
                                    .is_some_and(|rest| rest.is_empty() || rest.starts_with('.'))
                            })
                    });
                    lowpass_motion(&mut table, &columns, hz, cx)?;
                }
                Motion::from_table(&model, &table, Scheme::CentralDifference)?
            }
        };
        Ok(Self {
            model,
            motion,
            file,
            gravity: cx.trial.gravity,
        })
    }
}

/// The indices of the motion columns of `table` that `[motion] lowpass_hz` filters: those
/// `is_motion` selects, except `time` and quaternion components
/// ([`crate::io::lowpass::is_quaternion_column`]: a linear filter breaks their unit norm and
/// sign). Other columns of the file (a sensor's, kept in the same file) are left as they are.
pub(crate) fn motion_columns(table: &Table, is_motion: impl Fn(&str) -> bool) -> Vec<usize> {
    table
        .names()
        .iter()
        .enumerate()
        .filter(|(_, n)| {
            n.as_str() != "time" && is_motion(n) && !crate::io::lowpass::is_quaternion_column(n)
        })
        .map(|(c, _)| c)
        .collect()
}

/// Filters `columns` of the motion `table` with `[motion] lowpass_hz` = `hz` before
/// differentiation (zero-lag Butterworth, order [`DEFAULT_ORDER`] per pass, at the file's
/// uniform rate); errors name the trial key and the motion file.
pub(crate) fn lowpass_motion(
    table: &mut Table,
    columns: &[usize],
    hz: f64,
    cx: &LoadContext<'_>,
) -> Result<(), AnalysisError> {
    table
        .lowpass_column_indices("time", DEFAULT_ORDER, hz, columns)
        .map_err(|e| AnalysisError::Lowpass {
            file: cx.trial_file.clone(),
            key: "motion.lowpass_hz".to_owned(),
            hz,
            problem: e.to_string(),
        })
}

impl BodySource for UrdfBody {
    fn kind(&self) -> &'static str {
        "urdf"
    }

    fn gravito_inertial(
        &self,
        sample: usize,
        _tables: &[Table],
        ws: &mut BodyWorkspace,
        frames: &mut ContactFrames<'_>,
    ) -> Result<Wrench, Status> {
        frames.soles.iter_mut().for_each(|s| *s = None);
        frames.sensors.iter_mut().for_each(|s| *s = None);
        let (Some(data), Some(state)) = (ws.data.as_mut(), ws.state.as_mut()) else {
            return Err(Status::NoBody);
        };
        if !self.motion.fill_state(sample, state) {
            return Err(Status::MissingData);
        }
        let Ok(kin) = forward_kinematics(&self.model, data, state) else {
            return Err(Status::NonFinite);
        };
        for (sole, f) in frames.soles.iter_mut().zip(frames.sole_frames) {
            *sole = f.map(|f| kin.frame_pose(f));
        }
        for (sensor, source) in frames.sensors.iter_mut().zip(frames.contacts) {
            *sensor = source.sensor_motion(&kin);
        }
        ws.com_velocity = Some(centroidal::centroidal_dynamics(&kin).com_velocity);
        let gi = centroidal::whole_body_gravito_inertial_wrench(&kin, self.gravity); // eqs. (8)–(9)
        if gi.is_finite() {
            Ok(gi)
        } else {
            Err(Status::NonFinite)
        }
    }

    fn workspace(&self) -> BodyWorkspace {
        BodyWorkspace {
            data: Some(Data::new(&self.model)),
            state: Some(self.motion.new_state(&self.model)),
            com_velocity: None,
        }
    }

    fn model(&self) -> Option<(&Model, &Motion)> {
        Some((&self.model, &self.motion))
    }

    fn times(&self) -> Option<(&[f64], String)> {
        Some((self.motion.times(), self.file.clone()))
    }
}

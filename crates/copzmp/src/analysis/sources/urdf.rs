//! `[model]`: a URDF model and its motion CSV; per sample forward kinematics, then eqs. (8)–(9)
//! from the centroidal sums, and the poses of the contacts' soles and sensor frames.

use std::path::Path;

use super::{AnalysisError, BodySource, BodyWorkspace, ContactFrames, LoadContext};
use crate::algorithms::centroidal;
use crate::algorithms::differentiate::Scheme;
use crate::algorithms::kinematics::forward_kinematics;
use crate::analysis::Status;
use crate::io::motion::Motion;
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
            Some(m) => m, // a ROS 2 bag motion, read by `sources::bag`
            None => Motion::read_csv(&model, motion, Scheme::CentralDifference)?,
        };
        Ok(Self {
            model,
            motion,
            file,
            gravity: cx.trial.gravity,
        })
    }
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

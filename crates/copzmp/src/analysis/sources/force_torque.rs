//! `kind = "ft"`: a six-axis force/torque sensor on a model frame (`<prefix>.fx fy fz tx ty tz`,
//! sensor frame), with bias and mass-below compensation ([`FtSensor::contact_wrench`]); the
//! sensor's pose and motion come from the model's kinematics.

use std::path::Path;

use super::{cells, AnalysisError, ContactSource, LoadContext, SampleInputs};
use crate::algorithms::kinematics::Kinematics;
use crate::analysis::Status;
use crate::contact::ft_sensor::{FootMotion, FtReading, FtSensor, MassBelow};
use crate::model::FrameId;
use crate::spatial::{Point3, Pose, Wrench};

/// An F/T sensor between a foot and the leg.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceTorque {
    /// Index into the recording's tables.
    pub table: usize,
    /// Column indices of `fx fy fz tx ty tz`.
    pub columns: [usize; 6],
    /// The sensor calibration.
    pub sensor: FtSensor,
    /// The model frame of the sensor.
    pub frame: FrameId,
}

impl ForceTorque {
    /// The sensor of contact `i`: its columns, its model frame `link`, its bias and the point
    /// mass below it (`mass_below` kg at `com_below`, sensor frame; none when 0). With `topic`,
    /// the columns are that topic of the ROS 2 bag `file`, resampled onto the bag motion's
    /// timeline, and an empty `link` is the messages' `header.frame_id`. With the contact's
    /// `lowpass_hz` the six columns are low-pass filtered ([`LoadContext::lowpass_columns`];
    /// a bag topic after its resampling, at the bag motion's rate).
    #[allow(clippy::too_many_arguments)] // the fields of the trial's `[contact.sensor]`
    pub(crate) fn load(
        i: usize,
        file: &Path,
        prefix: &str,
        link: &str,
        topic: Option<&str>,
        mass_below: f64,
        com_below: crate::spatial::Vec3,
        bias: [f64; 6],
        cx: &mut LoadContext<'_>,
    ) -> Result<Self, AnalysisError> {
        let (table, frame) = match topic {
            None => (
                cx.table(file)?,
                cx.frame(format!("contact[{i}].sensor.link"), link)?,
            ),
            // A topic of a ROS 2 bag: its messages name the sensor frame unless `link` does.
            Some(topic) => {
                let key = format!("contact[{i}].sensor.topic");
                let (table, frame_id) = cx.bag_table(key.clone(), file, topic, prefix)?;
                let frame = if link.is_empty() {
                    let frame_id = frame_id.to_owned();
                    cx.frame(
                        format!("{key} `{topic}` header.frame_id (or give `link`)"),
                        &frame_id,
                    )?
                } else {
                    cx.frame(format!("contact[{i}].sensor.link"), link)?
                };
                (table, frame)
            }
        };
        let columns = cx.columns(table, prefix, ["fx", "fy", "fz", "tx", "ty", "tz"])?;
        let (hz, key) = cx.contact_lowpass(i);
        cx.lowpass_columns(table, &columns, hz, &key)?;
        let mut sensor = FtSensor::new(Pose::identity()).with_bias(FtReading::from_array(bias));
        if mass_below > 0.0 {
            sensor = sensor
                .with_mass_below(MassBelow::point_mass(mass_below, Point3::from(com_below)))
                .map_err(|e| AnalysisError::Unsupported {
                    file: cx.trial_file.clone(),
                    key: format!("contact[{i}].sensor.mass_below"),
                    what: e.to_string(),
                })?;
        }
        Ok(Self {
            table,
            columns,
            sensor,
            frame,
        })
    }
}

impl ContactSource for ForceTorque {
    fn kind(&self) -> &'static str {
        "ft"
    }

    #[inline]
    fn wrench(&self, sample: usize, inputs: &SampleInputs<'_>) -> Result<Wrench, Status> {
        let v = cells(&inputs.tables[self.table], &self.columns, sample)?;
        let Some((world_from_sensor, foot)) = inputs.sensor else {
            return Err(Status::NoBody);
        };
        Ok(self.sensor.contact_wrench(
            &FtReading::from_array(v),
            world_from_sensor,
            inputs.gravity,
            Some(foot),
        ))
    }

    /// The sensor frame's pose, and the motion of the mass below it (at its CoM, or at the
    /// sensor origin without one): what the mass-below compensation needs.
    fn sensor_motion(&self, kin: &Kinematics<'_>) -> Option<(Pose, FootMotion)> {
        let pose = kin.frame_pose(self.frame);
        let twist = kin.frame_velocity(self.frame);
        let acc = kin.frame_acceleration(self.frame);
        let com = self
            .sensor
            .mass_below
            .map_or(Point3::from(pose.translation.vector), |b| {
                pose * b.com_in_sensor
            });
        let foot = FootMotion {
            com_acceleration: acc.linear_at(&com, &twist.angular),
            angular_velocity: twist.angular,
            angular_acceleration: acc.angular,
        };
        Some((pose, foot))
    }
}

//! ROS 2 bags: the topics of an MCAP file as numpy columns. Thin: array conversion over
//! `copzmp::io::mcap`.

use numpy::{IntoPyArray, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{chain, copzmp_error};

/// The topics of a ROS 2 bag (MCAP) as numpy columns, sorted by stamp (`copzmp::io::mcap`):
/// `{topic: {stamp_ns (N,) int64, time (N,) s from the earliest first stamp of the topics read,
/// frame_id, …}}` with, per type, JointState `name` (list), `position` and `velocity` `(N, J)`
/// (NaN where a message lacks the joint); poses `position (N, 3)`, `orientation (N, 4)` `w, x, y,
/// z`, `child_frame_id`, and for Odometry `twist (N, 6)` in the parent frame's axes;
/// WrenchStamped `force`, `torque (N, 3)`; Imu `orientation (N, 4)`, `angular_velocity`,
/// `linear_acceleration (N, 3)`. The type of each topic comes from its schema; a TFMessage topic
/// needs its child frame in `frames`. Also `start_ns` (int), the stamp of time 0.
#[pyfunction]
#[pyo3(signature = (path, topics, frames=None, log_time=false))]
fn read_mcap<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    topics: Vec<String>,
    frames: Option<std::collections::HashMap<String, String>>,
    log_time: bool,
) -> PyResult<Bound<'py, PyDict>> {
    use copzmp::io::mcap::{self as bag, Series, TimeSource, TopicRequest, Want};
    let frames = frames.unwrap_or_default();
    let read = py.detach(|| -> Result<bag::Bag, String> {
        let info = bag::info(&path).map_err(|e| chain(&e))?;
        let mut requests = Vec::with_capacity(topics.len());
        for t in &topics {
            let ty = info
                .topics
                .iter()
                .find(|s| &s.topic == t)
                .map(|s| s.message_type.as_str())
                .unwrap_or("");
            let want = match ty {
                bag::JOINT_STATE => Want::JointStates,
                bag::WRENCH_STAMPED => Want::Wrench,
                bag::IMU => Want::Imu,
                // POSE_STAMPED, ODOMETRY, TRANSFORM_STAMPED, TF_MESSAGE; a missing topic or an
                // unknown type is reported by read_topics, naming it.
                _ => Want::Pose {
                    child_frame: frames.get(t).cloned(),
                },
            };
            requests.push(TopicRequest::new(t, want));
        }
        let time = if log_time {
            TimeSource::LogTime
        } else {
            TimeSource::HeaderStamp
        };
        bag::read_topics(&path, &requests, time).map_err(|e| chain(&e))
    });
    let read = read.map_err(|m| copzmp_error(py, "file", m))?;
    let start = read
        .series
        .iter()
        .filter_map(|(_, s)| s.stamps().first().copied())
        .min()
        .unwrap_or(0);
    let out = PyDict::new(py);
    out.set_item("start_ns", start)?;
    for (topic, series) in read.series {
        let d = PyDict::new(py);
        let stamps = series.stamps().to_vec();
        let n = stamps.len();
        let time: Vec<f64> = stamps.iter().map(|&s| (s - start) as f64 / 1e9).collect();
        d.set_item("stamp_ns", stamps.into_pyarray(py))?;
        d.set_item("time", time.into_pyarray(py))?;
        let rows = |v: Vec<f64>, w: usize| -> PyResult<Bound<'py, PyAny>> {
            Ok(v.into_pyarray(py).reshape([n, w])?.into_any())
        };
        match series {
            Series::Joints(j) => {
                let nj = j.names.len();
                let mut pos = vec![0.0; n * nj];
                let mut vel = vec![0.0; n * nj];
                for k in 0..nj {
                    for i in 0..n {
                        pos[i * nj + k] = j.positions[k][i];
                        vel[i * nj + k] = j.velocities[k][i];
                    }
                }
                d.set_item("name", j.names)?;
                d.set_item("position", rows(pos, nj)?)?;
                d.set_item("velocity", rows(vel, nj)?)?;
            }
            Series::Poses(p) => {
                d.set_item("frame_id", p.frame_id)?;
                d.set_item("child_frame_id", p.child_frame_id)?;
                d.set_item("position", rows(p.positions.concat(), 3)?)?;
                d.set_item("orientation", rows(p.orientations.concat(), 4)?)?;
                if let Some(t) = p.twists {
                    d.set_item("twist", rows(t.concat(), 6)?)?;
                }
            }
            Series::Wrenches(w) => {
                d.set_item("frame_id", w.frame_id)?;
                let f: Vec<f64> = w.wrenches.iter().flat_map(|x| x[..3].to_vec()).collect();
                let m: Vec<f64> = w.wrenches.iter().flat_map(|x| x[3..].to_vec()).collect();
                d.set_item("force", rows(f, 3)?)?;
                d.set_item("torque", rows(m, 3)?)?;
            }
            Series::Imu(m) => {
                d.set_item("frame_id", m.frame_id)?;
                d.set_item("orientation", rows(m.orientations.concat(), 4)?)?;
                d.set_item("angular_velocity", rows(m.angular_velocities.concat(), 3)?)?;
                d.set_item(
                    "linear_acceleration",
                    rows(m.linear_accelerations.concat(), 3)?,
                )?;
            }
            _ => {}
        }
        out.set_item(topic, d)?;
    }
    Ok(out)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(read_mcap, m)?)?;
    Ok(())
}

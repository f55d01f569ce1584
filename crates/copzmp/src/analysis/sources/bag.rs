//! A ROS 2 bag motion (`[motion] file = "run.mcap"`, `joint_states`, `base_pose`; `docs/formats.md`,
//! "ROS 2 bags"): read once, before the sources load, into the [`LoadContext`]: the motion on
//! the joint-state timeline (taken by [`super::UrdfBody`]) and each F/T topic of the contacts
//! resampled onto that timeline as a table (read by [`super::ForceTorque`] like a CSV file), so
//! the sources themselves do not change.

use std::path::{Path, PathBuf};

use super::{AnalysisError, LoadContext};
use crate::algorithms::differentiate::Scheme;
use crate::analysis::summary::InputWarning;
use crate::io::mcap::{
    read_topics, require_covered, wrench_table, Bag, GapLimit, McapReadError, MotionTopics, Series,
    TimeSource, TopicRequest, Want,
};
use crate::io::motion::Motion;
use crate::io::trial::{BagMotion, BodySpec, MissingPolicy, SensorSpec};

/// What the bag gave [`LoadContext`].
#[derive(Debug, Default)]
pub(crate) struct BagRead {
    /// The motion, until the URDF body takes it.
    pub motion: Option<Motion>,
    /// The timeline's first stamp, ns.
    pub start_ns: i64,
    /// Per F/T table key ([`table_key`]): the messages' `header.frame_id`.
    pub frames: Vec<(PathBuf, String)>,
}

/// The [`LoadContext`] key of an F/T topic's table (no CSV file has this name).
pub(crate) fn table_key(file: &Path, topic: &str, prefix: &str) -> PathBuf {
    PathBuf::from(format!("{}#{topic}#{prefix}", file.display()))
}

fn motion_topics(spec: &BagMotion) -> MotionTopics {
    let mut topics = MotionTopics::new(spec.joint_states.clone(), spec.base_pose.clone());
    topics.base_frame = spec.base_frame.clone();
    topics.rate = spec.rate;
    if spec.log_time {
        topics.time = TimeSource::LogTime;
    }
    if let Some(g) = spec.max_gap {
        topics.gap = GapLimit::Seconds(g);
    }
    topics
}

/// Reads the bag motion of the trial, if it has one, and every F/T topic of its contacts (each
/// bag file once; F/T topics of another bag on the same clock too) into `cx`.
pub(crate) fn load(cx: &mut LoadContext<'_>) -> Result<(), AnalysisError> {
    let trial = cx.trial;
    let (
        Some(spec),
        Some(BodySpec::Urdf {
            motion: motion_file,
            ..
        }),
    ) = (&trial.motion_bag, &trial.body)
    else {
        return Ok(());
    };
    let Some((model, _)) = cx.model.as_ref() else {
        return Ok(()); // the body source reports the missing model
    };
    let topics = motion_topics(spec);
    // F/T topics per bag file, in contact order, each (topic, prefix) once.
    let mut files: Vec<(PathBuf, Vec<(String, String)>)> = Vec::new();
    for c in &trial.contacts {
        if let SensorSpec::ForceTorque {
            file,
            topic: Some(topic),
            prefix,
            ..
        } = &c.sensor
        {
            let k = match files.iter().position(|(f, _)| f == file) {
                Some(k) => k,
                None => {
                    files.push((file.clone(), Vec::new()));
                    files.len() - 1
                }
            };
            let entry = (topic.clone(), prefix.clone());
            if !files[k].1.contains(&entry) {
                files[k].1.push(entry);
            }
        }
    }
    let requests = |list: &[(String, String)]| -> Vec<TopicRequest> {
        let mut r: Vec<TopicRequest> = Vec::new();
        for (t, _) in list {
            if !r.iter().any(|q| &q.topic == t) {
                r.push(TopicRequest::new(t.clone(), Want::Wrench));
            }
        }
        r
    };
    let in_motion_bag = files
        .iter()
        .position(|(f, _)| f == motion_file)
        .map(|k| files.remove(k).1)
        .unwrap_or_default();
    let bag = read_topics(
        motion_file,
        &topics.requests(model, &requests(&in_motion_bag)),
        topics.time,
    )?;
    let timeline = topics.timeline(&bag)?;
    let (motion, provenance) = topics.motion(model, &bag, &timeline, Scheme::CentralDifference)?;
    let strict = trial.missing_samples == MissingPolicy::Error;
    let mut read = BagRead {
        motion: Some(motion),
        start_ns: timeline.start_ns,
        frames: Vec::new(),
    };
    let mut add = |bag: &Bag, file: &Path, list: &[(String, String)], cx: &mut LoadContext<'_>| {
        for (topic, prefix) in list {
            let Some(Series::Wrenches(series)) = bag.get(topic) else {
                continue; // read_topics returned every requested topic, or failed
            };
            if strict {
                require_covered(&bag.file, topic, series, &timeline, topics.gap)?;
            }
            let table = wrench_table(&bag.file, topic, series, prefix, &timeline, topics.gap)?;
            let key = table_key(file, topic, prefix);
            read.frames.push((key.clone(), series.frame_id.clone()));
            cx.tables.push((key, table));
        }
        Ok::<(), McapReadError>(())
    };
    add(&bag, motion_file, &in_motion_bag, cx)?;
    let mut warnings: Vec<(&Path, Vec<String>)> = vec![(motion_file, provenance.warnings)];
    for (file, list) in &files {
        let other = read_topics(file, &requests(list), topics.time)?;
        add(&other, file, list, cx)?;
        warnings.push((file.as_path(), other.warnings));
    }
    for (file, list) in warnings {
        cx.warnings
            .extend(list.into_iter().map(|message| InputWarning {
                file: file.display().to_string(),
                code: "ros2_bag".to_owned(),
                message,
            }));
    }
    cx.bag = Some(read);
    Ok(())
}

//! A robot model file, URDF or MJCF, told apart by its content (an MJCF file's root element is
//! `<mujoco>`, [`super::mjcf::is_mjcf`]).

use std::path::Path;

use super::mjcf::{self, MjcfError};
use crate::model::{BaseJoint, Model, ModelError, UrdfOptions};

/// Errors loading a robot file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RobotFileError {
    /// The file could not be read.
    #[error("{file}: cannot read: {message}")]
    Read {
        /// File path.
        file: String,
        /// The system's message.
        message: String,
    },
    /// A URDF error.
    #[error(transparent)]
    Urdf(#[from] ModelError),
    /// An MJCF error.
    #[error(transparent)]
    Mjcf(#[from] MjcfError),
    /// A fixed base was asked for an MJCF model with a free joint.
    #[error("{file}: the MJCF model has a free joint (a floating base); a fixed base is an MJCF model without one")]
    FixedBaseOfFreeModel {
        /// File path.
        file: String,
    },
}

/// A loaded robot and the notes of what its reader skipped (empty for URDF).
#[derive(Debug, Clone, PartialEq)]
pub struct RobotFile {
    /// The model.
    pub model: Model,
    /// One line per thing skipped (MJCF tendons, actuators, …).
    pub notes: Vec<String>,
    /// True for an MJCF file.
    pub is_mjcf: bool,
}

/// Loads `path` as MJCF when its root element is `<mujoco>`, else as URDF with `options`. An
/// MJCF model's base is its own (floating with a free joint); asking a fixed base
/// (`options.base`) of a floating MJCF model is an error.
///
/// ```
/// use copzmp::io::robot::load_robot;
/// use copzmp::model::{BaseJoint, UrdfOptions};
/// let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/biped");
/// let urdf = load_robot(&dir.join("biped.urdf"), &UrdfOptions::with_base(BaseJoint::Floating)).unwrap();
/// let mjcf = load_robot(&dir.join("biped.xml"), &UrdfOptions::with_base(BaseJoint::Floating)).unwrap();
/// assert!(!urdf.is_mjcf && mjcf.is_mjcf);
/// assert!((urdf.model.total_mass() - mjcf.model.total_mass()).abs() < 1e-12);
/// ```
pub fn load_robot(path: &Path, options: &UrdfOptions) -> Result<RobotFile, RobotFileError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| RobotFileError::Read {
        file: file.clone(),
        message: e.to_string(),
    })?;
    if mjcf::is_mjcf(&text) {
        let m = mjcf::load_str(&text, &file)?;
        if options.base == BaseJoint::Fixed && m.model.base() == BaseJoint::Floating {
            return Err(RobotFileError::FixedBaseOfFreeModel { file });
        }
        Ok(RobotFile {
            model: m.model,
            notes: m.notes,
            is_mjcf: true,
        })
    } else {
        let model = Model::from_urdf_str(&text, &file, options)?;
        Ok(RobotFile {
            model,
            notes: Vec::new(),
            is_mjcf: false,
        })
    }
}

//! The segment model of motion capture and simulators: rigid bodies given directly (mass and
//! inertia about their CoM, pose per sample), no joints. Files in `docs/formats.md`, "Segment
//! file and segment motion".
//!
//! [`SegmentModel`] is immutable (validated segments); a [`SegmentMotion`] holds, per sample and
//! segment, the [`SegmentState`] (CoM, orientation, their derivatives, world frame).
//! The types only: reading `segments.toml` and the segment motion CSV (differentiating what the
//! file does not give) is `crate::io::segments`; summing one sample into the whole-body
//! quantities of eqs. (8)–(9) is `SegmentModel::centroidal`, in `crate::algorithms::segments`.

use nalgebra::{Matrix3, SymmetricEigen};

use crate::spatial::{Point3, Rotation, Vec3};

/// Relative tolerance of the triangle inequalities of principal moments, `I₁ + I₂ ≥ I₃`, as a
/// fraction of `I₁ + I₂ + I₃`: a thin plate meets the bound with equality, and files print
/// inertias with ~6–10 significant digits, so 1e-6 accepts a plate written to 7 digits while
/// rejecting any physically impossible body by more than round-off.
pub const TRIANGLE_TOLERANCE: f64 = 1e-6;

/// Quaternions shorter than this are rejected rather than normalised (`docs/formats.md`).
pub const MIN_QUATERNION_NORM: f64 = 1e-6;

/// Why a segment's mass or inertia is not physical.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum InertiaProblem {
    /// Mass not finite and positive.
    #[error("mass {mass} kg is not positive and finite")]
    BadMass {
        /// kg.
        mass: f64,
    },
    /// An inertia entry is NaN or infinite.
    #[error("inertia has a non-finite entry")]
    NonFinite,
    /// The inertia matrix has a principal moment ≤ 0.
    #[error("inertia is not positive definite (principal moments {principal:?} kg·m²)")]
    NotPositiveDefinite {
        /// Principal moments, ascending, kg·m².
        principal: [f64; 3],
    },
    /// The principal moments violate `I₁ + I₂ ≥ I₃`: no mass distribution has this inertia.
    #[error("principal moments {principal:?} kg·m² violate the triangle inequality I1 + I2 >= I3")]
    TriangleInequality {
        /// Principal moments, ascending, kg·m².
        principal: [f64; 3],
    },
}

/// A rigid segment: mass and inertia about its CoM, in the segment frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    name: String,
    mass: f64,
    inertia: Matrix3<f64>,
}

impl Segment {
    /// A validated segment.
    ///
    /// * `mass` — kg, positive.
    /// * `inertia` — `[ixx, iyy, izz, ixy, ixz, iyz]`, kg·m², about the CoM, segment frame; the
    ///   products are the off-diagonal *entries of the matrix* (as in URDF), so the matrix is
    ///   `[[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]`. It must be positive definite and
    ///   its principal moments must satisfy the triangle inequalities (within
    ///   [`TRIANGLE_TOLERANCE`]).
    ///
    /// ```
    /// use copzmp::model::segments::Segment;
    /// assert!(Segment::new("thigh", 7.5, [0.11, 0.11, 0.02, 0.0, 0.0, 0.0]).is_ok());
    /// assert!(Segment::new("bad", 1.0, [0.01, 0.01, 0.05, 0.0, 0.0, 0.0]).is_err()); // 0.01 + 0.01 < 0.05
    /// assert!(Segment::new("bad", -1.0, [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]).is_err());
    /// ```
    pub fn new(name: &str, mass: f64, inertia: [f64; 6]) -> Result<Self, InertiaProblem> {
        if !(mass.is_finite() && mass > 0.0) {
            return Err(InertiaProblem::BadMass { mass });
        }
        if inertia.iter().any(|v| !v.is_finite()) {
            return Err(InertiaProblem::NonFinite);
        }
        let [ixx, iyy, izz, ixy, ixz, iyz] = inertia;
        let matrix = Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
        let eigen = SymmetricEigen::new(matrix);
        let mut principal = [
            eigen.eigenvalues[0],
            eigen.eigenvalues[1],
            eigen.eigenvalues[2],
        ];
        principal.sort_by(f64::total_cmp);
        if principal[0] <= 0.0 {
            return Err(InertiaProblem::NotPositiveDefinite { principal });
        }
        let sum: f64 = principal.iter().sum();
        if principal[0] + principal[1] < principal[2] - TRIANGLE_TOLERANCE * sum {
            return Err(InertiaProblem::TriangleInequality { principal });
        }
        Ok(Self {
            name: name.to_owned(),
            mass,
            inertia: matrix,
        })
    }

    /// The segment's name (its column prefix in the motion file).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Mass, kg.
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Inertia about the CoM, segment frame, kg·m².
    pub fn inertia(&self) -> &Matrix3<f64> {
        &self.inertia
    }
}

/// Errors building a segment model or a segment motion from values (the file readers of
/// `crate::io::segments` report theirs with file, line and column).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SegmentModelError {
    /// No segment.
    #[error("no segment")]
    NoSegments,
    /// Two segments with one name.
    #[error("segment name `{name}` is used by segments {first} and {second} (0-based)")]
    DuplicateName {
        /// The name.
        name: String,
        /// Index of the first segment with it.
        first: usize,
        /// Index of the second.
        second: usize,
    },
    /// A sample with a different number of segment states than the model has segments.
    #[error("{found} segment states for a model of {expected} segments")]
    StateCount {
        /// Segments in the model (or samples × segments).
        expected: usize,
        /// States given.
        found: usize,
    },
}

/// An immutable set of segments (see the [module documentation](self)).
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentModel {
    segments: Vec<Segment>,
    mass: f64,
}

impl SegmentModel {
    /// A model from validated segments; names must be unique and there must be at least one.
    ///
    /// ```
    /// use copzmp::model::segments::{Segment, SegmentModel};
    /// let s = Segment::new("a", 1.0, [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]).unwrap();
    /// assert_eq!(SegmentModel::new(vec![s.clone()]).unwrap().mass(), 1.0);
    /// assert!(SegmentModel::new(vec![s.clone(), s]).is_err());
    /// ```
    pub fn new(segments: Vec<Segment>) -> Result<Self, SegmentModelError> {
        if segments.is_empty() {
            return Err(SegmentModelError::NoSegments);
        }
        for (i, s) in segments.iter().enumerate() {
            if let Some(first) = segments[..i].iter().position(|o| o.name == s.name) {
                return Err(SegmentModelError::DuplicateName {
                    name: s.name.clone(),
                    first,
                    second: i,
                });
            }
        }
        let mass = segments.iter().map(|s| s.mass).sum();
        Ok(Self { segments, mass })
    }

    /// The segments, in file order (the order of [`SegmentMotion::sample`]).
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// Total mass, kg.
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Index of a segment by name.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.segments.iter().position(|s| s.name == name)
    }
}

/// The state of one segment at one sample, world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentState {
    /// CoM position `cᵢ`, m.
    pub com: Point3,
    /// Orientation of the segment frame in world (`world_from_segment`).
    pub world_from_segment: Rotation,
    /// CoM velocity `vᵢ`, m/s.
    pub com_velocity: Vec3,
    /// CoM acceleration `aᵢ`, m/s².
    pub com_acceleration: Vec3,
    /// Angular velocity `ωᵢ`, rad/s, world axes.
    pub angular_velocity: Vec3,
    /// Angular acceleration `ω̇ᵢ`, rad/s², world axes.
    pub angular_acceleration: Vec3,
}

impl SegmentState {
    /// A segment at rest at `com` with orientation `world_from_segment`.
    ///
    /// ```
    /// use copzmp::model::segments::SegmentState;
    /// use copzmp::spatial::{Point3, Rotation, Vec3};
    /// let s = SegmentState::at_rest(Point3::new(0.0, 0.0, 1.0), Rotation::identity());
    /// assert_eq!(s.com_acceleration, Vec3::zeros());
    /// ```
    pub fn at_rest(com: Point3, world_from_segment: Rotation) -> Self {
        Self {
            com,
            world_from_segment,
            com_velocity: Vec3::zeros(),
            com_acceleration: Vec3::zeros(),
            angular_velocity: Vec3::zeros(),
            angular_acceleration: Vec3::zeros(),
        }
    }
}

/// A segment motion: times and, per sample, one [`SegmentState`] per segment of the model.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentMotion {
    times: Vec<f64>,
    segments: usize,
    states: Vec<SegmentState>,
}

impl SegmentMotion {
    /// A motion from states already computed (`states[i * segments + j]` is segment `j` at
    /// sample `i`), e.g. from a simulator or from a chain's kinematics.
    ///
    /// ```
    /// use copzmp::model::segments::{SegmentMotion, SegmentState};
    /// use copzmp::spatial::{Point3, Rotation};
    /// let s = SegmentState::at_rest(Point3::origin(), Rotation::identity());
    /// assert_eq!(SegmentMotion::from_states(vec![0.0, 0.1], 1, vec![s, s]).unwrap().len(), 2);
    /// assert!(SegmentMotion::from_states(vec![0.0, 0.1], 2, vec![s, s]).is_err());
    /// ```
    pub fn from_states(
        times: Vec<f64>,
        segments: usize,
        states: Vec<SegmentState>,
    ) -> Result<Self, SegmentModelError> {
        if states.len() != times.len() * segments {
            return Err(SegmentModelError::StateCount {
                expected: times.len() * segments,
                found: states.len(),
            });
        }
        Ok(Self {
            times,
            segments,
            states,
        })
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Sample times, s.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The states of sample `i`, in the model's segment order (empty when out of range).
    pub fn sample(&self, i: usize) -> &[SegmentState] {
        self.states
            .get(i * self.segments..(i + 1) * self.segments)
            .unwrap_or(&[])
    }
}

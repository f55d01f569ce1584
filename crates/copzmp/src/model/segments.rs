//! The segment model of motion capture and simulators: rigid bodies given directly (mass and
//! inertia about their CoM, pose per sample), no joints. Files in `docs/formats.md`, "Segment
//! file and segment motion".
//!
//! [`SegmentModel`] is immutable (read from `segments.toml` and validated); a [`SegmentMotion`]
//! holds, per sample and segment, the [`SegmentState`] (CoM, orientation, their derivatives,
//! world frame), differentiating what the file does not give; [`SegmentModel::centroidal`]
//! sums one sample into the whole-body quantities of eqs. (8)–(9) without allocating.

use std::path::Path;

use nalgebra::{Matrix3, SymmetricEigen};
use serde::Deserialize;
use toml::Spanned;

use crate::algorithms::centroidal::CentroidalDynamics;
use crate::algorithms::differentiate::{
    angular_velocity_from_components, differentiate_columns, DifferentiateError, Scheme,
};
use crate::io::table::{Table, TableError};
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

/// Errors reading a segment file or a segment motion.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SegmentError {
    /// The file could not be read.
    #[error("{file}: {error}")]
    Io {
        /// File name.
        file: String,
        /// The I/O error (in the message, so not repeated as a source: a chain prints it once).
        error: std::io::Error,
    },
    /// TOML syntax error or a key of the wrong type, unknown or missing.
    #[error("{file}:{line}:{column}: {message}")]
    Toml {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column (characters).
        column: usize,
        /// What the parser said.
        message: String,
    },
    /// A segment whose mass or inertia is not physical.
    #[error("{file}:{line}:{column}: segment `{segment}`: {problem}")]
    BadSegment {
        /// File name.
        file: String,
        /// 1-based line of the offending key.
        line: usize,
        /// 1-based column.
        column: usize,
        /// Segment name.
        segment: String,
        /// What is wrong.
        problem: InertiaProblem,
    },
    /// `inertia` without exactly six numbers.
    #[error("{file}:{line}:{column}: segment `{segment}`: `inertia` has {found} values, expected 6 (ixx iyy izz ixy ixz iyz)")]
    InertiaLength {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// Segment name.
        segment: String,
        /// Values found.
        found: usize,
    },
    /// Two segments with one name.
    #[error(
        "{file}:{line}:{column}: segment name `{name}` is used twice (first on line {first_line})"
    )]
    DuplicateName {
        /// File name.
        file: String,
        /// 1-based line of the second use.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The name.
        name: String,
        /// Line of the first use.
        first_line: usize,
    },
    /// An empty or invalid segment name.
    #[error(
        "{file}:{line}:{column}: segment name `{name}` must be non-empty, without `,` or `\"`"
    )]
    BadName {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The name.
        name: String,
    },
    /// A file with no `[[segment]]`.
    #[error("{file}: no [[segment]] table")]
    NoSegments {
        /// File name.
        file: String,
    },
    /// The motion table could not be read.
    #[error(transparent)]
    Table(#[from] TableError),
    /// Pose columns of a segment are absent.
    #[error("{file}: segment `{segment}`: missing columns {}", columns.join(", "))]
    MissingColumns {
        /// File name.
        file: String,
        /// Segment name.
        segment: String,
        /// The absent columns.
        columns: Vec<String>,
    },
    /// A pose column for a segment the model does not have (its mass would be ignored).
    #[error(
        "{file}: column `{column}` is for segment `{segment}`, which is not in the segment file"
    )]
    UnknownSegment {
        /// File name.
        file: String,
        /// Column name.
        column: String,
        /// Its segment prefix.
        segment: String,
    },
    /// An optional derivative group given in part (e.g. `s.vx` without `s.vz`).
    #[error("{file}: column `{present}` is given but `{missing}` is not (give all three or none)")]
    IncompleteGroup {
        /// File name.
        file: String,
        /// A column of the group that is present.
        present: String,
        /// A column of the group that is absent.
        missing: String,
    },
    /// A quaternion too short to normalise.
    #[error("{file}:{line}: segment `{segment}`: quaternion norm {norm:e} is below 1e-6")]
    ZeroQuaternion {
        /// File name.
        file: String,
        /// 1-based line.
        line: u64,
        /// Segment name.
        segment: String,
        /// The norm.
        norm: f64,
    },
    /// Derivatives could not be computed (e.g. too few samples for the scheme).
    #[error("{file}: differentiating `{column}`: {error}")]
    Differentiate {
        /// File name.
        file: String,
        /// First column of the group being differentiated.
        column: String,
        /// The cause (in the message, so not repeated as a source: a chain prints it once).
        error: DifferentiateError,
    },
    /// A sample with a different number of segment states than the model has segments.
    #[error("{found} segment states for a model of {expected} segments")]
    StateCount {
        /// Segments in the model.
        expected: usize,
        /// States given.
        found: usize,
    },
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentsToml {
    #[serde(default)]
    segment: Vec<SegmentToml>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentToml {
    name: Spanned<String>,
    mass: Spanned<f64>,
    inertia: Spanned<Vec<f64>>,
}

/// 1-based line and column (in characters) of byte `offset` of `text`.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = text.get(..offset).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before[start..].chars().count() + 1;
    (line, column)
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
    pub fn new(segments: Vec<Segment>) -> Result<Self, SegmentError> {
        let file = "(segments)".to_owned();
        if segments.is_empty() {
            return Err(SegmentError::NoSegments { file });
        }
        for (i, s) in segments.iter().enumerate() {
            if let Some(first) = segments[..i].iter().position(|o| o.name == s.name) {
                return Err(SegmentError::DuplicateName {
                    file,
                    line: i + 1,
                    column: 1,
                    name: s.name.clone(),
                    first_line: first + 1,
                });
            }
        }
        let mass = segments.iter().map(|s| s.mass).sum();
        Ok(Self { segments, mass })
    }

    /// Reads `segments.toml`.
    pub fn from_toml_file(path: &Path) -> Result<Self, SegmentError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|error| SegmentError::Io {
            file: file.clone(),
            error,
        })?;
        Self::from_toml_str(&file, &text)
    }

    /// Parses the text of a segment file; `file` names it in errors, which carry the line and
    /// column of the offending key.
    ///
    /// ```
    /// use copzmp::model::segments::SegmentModel;
    /// let text = "[[segment]]\nname = \"trunk\"\nmass = 30\ninertia = [1.2, 1.0, 0.4, 0, 0, 0]\n";
    /// assert_eq!(SegmentModel::from_toml_str("s.toml", text).unwrap().segments()[0].name(), "trunk");
    /// let e = SegmentModel::from_toml_str("s.toml", &text.replace("30", "-3")).unwrap_err().to_string();
    /// assert!(e.starts_with("s.toml:3:8: segment `trunk`"), "{e}");
    /// ```
    pub fn from_toml_str(file: &str, text: &str) -> Result<Self, SegmentError> {
        let parsed: SegmentsToml = toml::from_str(text).map_err(|e| {
            let (line, column) = e
                .span()
                .map_or((1, 1), |span| line_column(text, span.start));
            SegmentError::Toml {
                file: file.to_owned(),
                line,
                column,
                message: e.message().trim().to_owned(),
            }
        })?;
        if parsed.segment.is_empty() {
            return Err(SegmentError::NoSegments {
                file: file.to_owned(),
            });
        }
        let at = |span: std::ops::Range<usize>| line_column(text, span.start);
        let mut segments: Vec<Segment> = Vec::with_capacity(parsed.segment.len());
        let mut lines: Vec<usize> = Vec::with_capacity(parsed.segment.len());
        for s in &parsed.segment {
            let name = s.name.get_ref();
            let (line, column) = at(s.name.span());
            if name.is_empty() || name.contains([',', '"']) {
                return Err(SegmentError::BadName {
                    file: file.to_owned(),
                    line,
                    column,
                    name: name.clone(),
                });
            }
            if let Some(first) = segments.iter().position(|o| &o.name == name) {
                return Err(SegmentError::DuplicateName {
                    file: file.to_owned(),
                    line,
                    column,
                    name: name.clone(),
                    first_line: lines[first],
                });
            }
            let values = s.inertia.get_ref();
            let inertia: [f64; 6] = values.as_slice().try_into().map_err(|_| {
                let (line, column) = at(s.inertia.span());
                SegmentError::InertiaLength {
                    file: file.to_owned(),
                    line,
                    column,
                    segment: name.clone(),
                    found: values.len(),
                }
            })?;
            let segment = Segment::new(name, *s.mass.get_ref(), inertia).map_err(|problem| {
                let span = match problem {
                    InertiaProblem::BadMass { .. } => s.mass.span(),
                    _ => s.inertia.span(),
                };
                let (line, column) = at(span);
                SegmentError::BadSegment {
                    file: file.to_owned(),
                    line,
                    column,
                    segment: name.clone(),
                    problem,
                }
            })?;
            segments.push(segment);
            lines.push(line);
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

    /// Whole-body quantities of one sample (`states` in the model's segment order), allocation
    /// free:
    ///
    /// - `m = Σ mᵢ`, `G = Σ mᵢ cᵢ / m`, `a_G = Σ mᵢ aᵢ / m`;
    /// - `dH_G/dt = Σ [Rᵢ Iᵢ Rᵢᵀ ω̇ᵢ + ωᵢ × (Rᵢ Iᵢ Rᵢᵀ ωᵢ) + (cᵢ − G) × mᵢ aᵢ]`: the derivative of
    ///   `H_G = Σ [Iᵢʷ ωᵢ + (cᵢ − G) × mᵢ (vᵢ − v_G)]` (König), where the terms in `v_G` and
    ///   `a_G` vanish because `Σ mᵢ (cᵢ − G) = 0` and `d/dt (Iᵢʷ) ωᵢ = ωᵢ × Iᵢʷ ωᵢ` (Euler).
    ///
    /// Also the momentum: `m v_G = Σ mᵢ vᵢ` and `H_G = Σ [Iᵢʷ ωᵢ + (cᵢ − G) × mᵢ vᵢ]`.
    /// These feed eqs. (8)–(9) ([`CentroidalDynamics::gravito_inertial_wrench`]).
    ///
    /// ```
    /// use copzmp::model::segments::{SegmentModel, SegmentState};
    /// use copzmp::spatial::{Point3, Rotation, Vec3};
    /// let m = SegmentModel::from_toml_str("s.toml", "[[segment]]\nname = \"a\"\nmass = 2\ninertia = [0.1, 0.1, 0.1, 0, 0, 0]\n[[segment]]\nname = \"b\"\nmass = 2\ninertia = [0.1, 0.1, 0.1, 0, 0, 0]\n").unwrap();
    /// let state = |x: f64| SegmentState { com: Point3::new(x, 0.0, 1.0), ..SegmentState::at_rest(Point3::origin(), Rotation::identity()) };
    /// let c = m.centroidal(&[state(0.0), state(1.0)]).unwrap();
    /// assert_eq!((c.mass, c.com), (4.0, Point3::new(0.5, 0.0, 1.0)));
    /// ```
    pub fn centroidal(&self, states: &[SegmentState]) -> Result<CentroidalDynamics, SegmentError> {
        if states.len() != self.segments.len() {
            return Err(SegmentError::StateCount {
                expected: self.segments.len(),
                found: states.len(),
            });
        }
        let m = self.mass;
        // Local origin at the first CoM: keeps precision for lab frames far from the origin.
        let origin = states.first().map_or(Point3::origin(), |s| s.com);
        let mut moment = Vec3::zeros();
        let mut momentum = Vec3::zeros(); // Σ mᵢ vᵢ
        let mut force = Vec3::zeros(); // Σ mᵢ aᵢ
        for (seg, s) in self.segments.iter().zip(states) {
            moment += (s.com - origin) * seg.mass;
            momentum += s.com_velocity * seg.mass;
            force += s.com_acceleration * seg.mass;
        }
        let com = origin + moment / m;
        let mut h = Vec3::zeros();
        let mut dh = Vec3::zeros();
        for (seg, s) in self.segments.iter().zip(states) {
            // Rᵢ Iᵢ Rᵢᵀ x as R (I (Rᵀ x)): matrix-vector products only.
            let r = s.world_from_segment.to_rotation_matrix();
            let r = r.matrix();
            let w = s.angular_velocity;
            let arm = s.com - com;
            let spin = r * (seg.inertia * r.tr_mul(&w));
            let euler = r * (seg.inertia * r.tr_mul(&s.angular_acceleration));
            h += spin + arm.cross(&(s.com_velocity * seg.mass));
            dh += euler + w.cross(&spin) + arm.cross(&(s.com_acceleration * seg.mass));
        }
        Ok(CentroidalDynamics {
            mass: m,
            com,
            com_velocity: momentum / m,
            com_acceleration: force / m,
            linear_momentum: momentum,
            angular_momentum: h,
            angular_momentum_rate: dh,
        })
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

/// Column suffixes of a segment's pose, and of its optional derivative groups (v, a, ω, ω̇).
const POSE_SUFFIXES: [&str; 7] = ["x", "y", "z", "qw", "qx", "qy", "qz"];
const OPTIONAL_GROUPS: [[&str; 3]; 4] = [
    ["vx", "vy", "vz"],
    ["ax", "ay", "az"],
    ["wx", "wy", "wz"],
    ["dwx", "dwy", "dwz"],
];

impl SegmentMotion {
    /// Reads a segment motion CSV for `model` (see [`SegmentMotion::from_table`]).
    pub fn read_csv(
        model: &SegmentModel,
        path: &Path,
        scheme: Scheme,
    ) -> Result<Self, SegmentError> {
        let table = Table::read_csv(path)?;
        Self::from_table(model, &table, scheme)
    }

    /// Builds the motion from a table with the columns of `docs/formats.md`: `time` (strictly
    /// increasing); per segment `<seg>.x .y .z` (CoM, world) and `<seg>.qw .qx .qy .qz`
    /// (`world_from_segment`, normalised); optionally `<seg>.vx .vy .vz`, `.ax .ay .az`,
    /// `.wx .wy .wz`, `.dwx .dwy .dwz` (world), each group all-or-none.
    ///
    /// Absent derivatives are computed with `scheme`: the velocity from the position; the
    /// acceleration from the given velocity if there is one, else from the position; `ω` and
    /// `ω̇` likewise from the given `ω` or from the quaternions
    /// ([`angular_velocity_from_components`], world axes). Pose columns of a segment the model
    /// lacks are an error (its mass would silently be left out); other columns are ignored.
    /// Missing cells are errors naming the line and column.
    ///
    /// ```
    /// use copzmp::algorithms::differentiate::Scheme;
    /// use copzmp::io::table::Table;
    /// use copzmp::model::segments::{SegmentModel, SegmentMotion};
    /// let model = SegmentModel::from_toml_str("s.toml", "[[segment]]\nname = \"b\"\nmass = 1\ninertia = [0.1, 0.1, 0.1, 0, 0, 0]\n").unwrap();
    /// let csv = "time,b.x,b.y,b.z,b.qw,b.qx,b.qy,b.qz\n0,0,0,0,1,0,0,0\n1,1,0,0,1,0,0,0\n2,4,0,0,1,0,0,0\n3,9,0,0,1,0,0,0\n";
    /// let motion = SegmentMotion::from_table(&model, &Table::from_reader("m.csv", csv.as_bytes()).unwrap(), Scheme::CentralDifference).unwrap();
    /// assert!((motion.sample(0)[0].com_acceleration.x - 2.0).abs() < 1e-12); // x = t²
    /// let bad = Table::from_reader("m.csv", csv.replace("b.qz", "b.qk").as_bytes()).unwrap();
    /// assert!(SegmentMotion::from_table(&model, &bad, Scheme::CentralDifference).unwrap_err().to_string().contains("b.qz"));
    /// ```
    pub fn from_table(
        model: &SegmentModel,
        table: &Table,
        scheme: Scheme,
    ) -> Result<Self, SegmentError> {
        let file = table.file().to_owned();
        scheme
            .validate()
            .map_err(|error| SegmentError::Differentiate {
                file: file.clone(),
                column: "time".into(),
                error,
            })?;
        // Columns that look like a segment's pose or derivatives but name no segment.
        for name in table.names() {
            if let Some((prefix, suffix)) = name.rsplit_once('.') {
                let known = POSE_SUFFIXES.contains(&suffix)
                    || OPTIONAL_GROUPS.iter().any(|g| g.contains(&suffix));
                if known && model.index_of(prefix).is_none() {
                    return Err(SegmentError::UnknownSegment {
                        file,
                        column: name.clone(),
                        segment: prefix.to_owned(),
                    });
                }
            }
        }
        let times = table.require_increasing("time")?.to_vec();
        let n = times.len();
        let k = model.segments.len();
        let mut states = vec![SegmentState::at_rest(Point3::origin(), Rotation::identity()); n * k];
        let differentiate_error = |column: &str, error| SegmentError::Differentiate {
            file: file.clone(),
            column: column.to_owned(),
            error,
        };
        for (j, seg) in model.segments.iter().enumerate() {
            let name = &seg.name;
            let col = |suffix: &str| format!("{name}.{suffix}");
            let missing: Vec<String> = POSE_SUFFIXES
                .iter()
                .map(|s| col(s))
                .filter(|c| table.index_of(c).is_none())
                .collect();
            if !missing.is_empty() {
                return Err(SegmentError::MissingColumns {
                    file,
                    segment: name.clone(),
                    columns: missing,
                });
            }
            let pose_names: Vec<String> = POSE_SUFFIXES.iter().map(|s| col(s)).collect();
            let pose_refs: Vec<&str> = pose_names.iter().map(String::as_str).collect();
            table.require_complete(&pose_refs)?;
            let pose: Vec<&[f64]> = pose_refs
                .iter()
                .map(|c| table.column(c))
                .collect::<Result<_, _>>()?;
            let mut groups: [Option<[&[f64]; 3]>; 4] = [None; 4];
            for (g, suffixes) in OPTIONAL_GROUPS.iter().enumerate() {
                groups[g] = optional_group(table, &col, suffixes)?;
            }
            let [given_v, given_a, given_w, given_dw] = groups;
            // Linear part.
            let position = [pose[0], pose[1], pose[2]];
            let derived_position = if given_v.is_none() {
                Some(
                    differentiate_columns(&times, &position, scheme)
                        .map_err(|e| differentiate_error(&col("x"), e))?,
                )
            } else {
                None
            };
            let derived_velocity = match (given_v, given_a) {
                (Some(v), None) => Some(
                    differentiate_columns(&times, &v, scheme)
                        .map_err(|e| differentiate_error(&col("vx"), e))?,
                ),
                _ => None,
            };
            // Angular part.
            let mut quaternions = Vec::with_capacity(n);
            #[allow(clippy::needless_range_loop)] // one index into four parallel columns
            for i in 0..n {
                let q = [pose[3][i], pose[4][i], pose[5][i], pose[6][i]];
                let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
                if norm.is_nan() || norm < MIN_QUATERNION_NORM {
                    return Err(SegmentError::ZeroQuaternion {
                        file,
                        line: table.line_of_row(i),
                        segment: name.clone(),
                        norm,
                    });
                }
                quaternions.push(q);
            }
            let derived_angular = if given_w.is_none() {
                Some(
                    angular_velocity_from_components(&times, &quaternions, scheme)
                        .map_err(|e| differentiate_error(&col("qw"), e))?,
                )
            } else {
                None
            };
            let derived_omega = match (given_w, given_dw) {
                (Some(w), None) => Some(
                    differentiate_columns(&times, &w, scheme)
                        .map_err(|e| differentiate_error(&col("wx"), e))?,
                ),
                _ => None,
            };
            for i in 0..n {
                let q = quaternions[i];
                let rotation =
                    Rotation::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]));
                let v3 = |c: &[&[f64]; 3]| Vec3::new(c[0][i], c[1][i], c[2][i]);
                let com_velocity = match (&given_v, &derived_position) {
                    (Some(v), _) => v3(v),
                    (None, Some(d)) => Vec3::new(d[0].first[i], d[1].first[i], d[2].first[i]),
                    (None, None) => Vec3::zeros(), // unreachable: position derived when v absent
                };
                let com_acceleration = match (&given_a, &derived_velocity, &derived_position) {
                    (Some(a), _, _) => v3(a),
                    (None, Some(d), _) => Vec3::new(d[0].first[i], d[1].first[i], d[2].first[i]),
                    (None, None, Some(d)) => {
                        Vec3::new(d[0].second[i], d[1].second[i], d[2].second[i])
                    }
                    (None, None, None) => Vec3::zeros(), // unreachable
                };
                let angular_velocity = match (&given_w, &derived_angular) {
                    (Some(w), _) => v3(w),
                    (None, Some(d)) => d.velocity[i],
                    (None, None) => Vec3::zeros(), // unreachable
                };
                let angular_acceleration = match (&given_dw, &derived_omega, &derived_angular) {
                    (Some(dw), _, _) => v3(dw),
                    (None, Some(d), _) => Vec3::new(d[0].first[i], d[1].first[i], d[2].first[i]),
                    (None, None, Some(d)) => d.acceleration[i],
                    (None, None, None) => Vec3::zeros(), // unreachable
                };
                states[i * k + j] = SegmentState {
                    com: Point3::new(pose[0][i], pose[1][i], pose[2][i]),
                    world_from_segment: rotation,
                    com_velocity,
                    com_acceleration,
                    angular_velocity,
                    angular_acceleration,
                };
            }
        }
        Ok(Self {
            times,
            segments: k,
            states,
        })
    }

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
    ) -> Result<Self, SegmentError> {
        if states.len() != times.len() * segments {
            return Err(SegmentError::StateCount {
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

/// The three columns `<seg>.<suffix>` of an optional group: all present, all absent, or an
/// error naming a present and a missing one. Present columns must be complete.
fn optional_group<'t>(
    table: &'t Table,
    col: &dyn Fn(&str) -> String,
    suffixes: &[&str; 3],
) -> Result<Option<[&'t [f64]; 3]>, SegmentError> {
    let names = suffixes.map(col);
    let found = names.each_ref().map(|n| table.optional_column(n));
    match found {
        [Some(a), Some(b), Some(c)] => {
            table.require_complete(&[&names[0], &names[1], &names[2]])?;
            Ok(Some([a, b, c]))
        }
        [None, None, None] => Ok(None),
        _ => {
            let present = names
                .iter()
                .zip(&found)
                .find(|(_, f)| f.is_some())
                .map(|(n, _)| n.clone())
                .unwrap_or_default();
            let missing = names
                .iter()
                .zip(&found)
                .find(|(_, f)| f.is_none())
                .map(|(n, _)| n.clone())
                .unwrap_or_default();
            Err(SegmentError::IncompleteGroup {
                file: table.file().to_owned(),
                present,
                missing,
            })
        }
    }
}

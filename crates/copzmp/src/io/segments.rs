//! Readers of the segment model (`segments.toml`) and of the segment motion CSV (formats in
//! `docs/formats.md`, "Segment file and segment motion"), into the types of
//! [`crate::model::segments`]. Errors name the file and the line and column (TOML) or the
//! column and line (CSV) of what they reject.

use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use crate::algorithms::differentiate::{
    angular_velocity_from_components, differentiate_columns, DifferentiateError, Scheme,
};
use crate::io::table::{Table, TableError};
use crate::model::segments::{
    InertiaProblem, Segment, SegmentModel, SegmentModelError, SegmentMotion, SegmentState,
    MIN_QUATERNION_NORM,
};
use crate::spatial::{Point3, Rotation, Vec3};

/// Errors reading a segment file or a segment motion.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SegmentError {
    /// The file could not be read.
    #[error("{file}: {source}")]
    Io {
        /// File name.
        file: String,
        /// The I/O error.
        source: std::io::Error,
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
    #[error("{file}: differentiating `{column}`: {source}")]
    Differentiate {
        /// File name.
        file: String,
        /// First column of the group being differentiated.
        column: String,
        /// The cause.
        source: DifferentiateError,
    },
    /// The segments read do not make a model (see [`SegmentModelError`]).
    #[error(transparent)]
    Model(#[from] SegmentModelError),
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

/// Reads `segments.toml` (see [`parse_segment_model`]).
pub fn read_segment_model(path: &Path) -> Result<SegmentModel, SegmentError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| SegmentError::Io {
        file: file.clone(),
        source,
    })?;
    parse_segment_model(&file, &text)
}

/// Parses the text of a segment file; `file` names it in errors, which carry the line and
/// column of the offending key.
///
/// ```
/// use copzmp::io::segments::parse_segment_model;
/// let text = "[[segment]]\nname = \"trunk\"\nmass = 30\ninertia = [1.2, 1.0, 0.4, 0, 0, 0]\n";
/// assert_eq!(parse_segment_model("s.toml", text).unwrap().segments()[0].name(), "trunk");
/// let e = parse_segment_model("s.toml", &text.replace("30", "-3")).unwrap_err().to_string();
/// assert!(e.starts_with("s.toml:3:8: segment `trunk`"), "{e}");
/// ```
pub fn parse_segment_model(file: &str, text: &str) -> Result<SegmentModel, SegmentError> {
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
        if let Some(first) = segments.iter().position(|o| o.name() == name) {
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
    Ok(SegmentModel::new(segments)?)
}

/// Column suffixes of a segment's pose, and of its optional derivative groups (v, a, ω, ω̇).
const POSE_SUFFIXES: [&str; 7] = ["x", "y", "z", "qw", "qx", "qy", "qz"];
const OPTIONAL_GROUPS: [[&str; 3]; 4] = [
    ["vx", "vy", "vz"],
    ["ax", "ay", "az"],
    ["wx", "wy", "wz"],
    ["dwx", "dwy", "dwz"],
];

/// Reads a segment motion CSV for `model` (see [`segment_motion_from_table`]).
pub fn read_segment_motion(
    model: &SegmentModel,
    path: &Path,
    scheme: Scheme,
) -> Result<SegmentMotion, SegmentError> {
    let table = Table::read_csv(path)?;
    segment_motion_from_table(model, &table, scheme)
}

/// Builds the motion from a table with the columns of `docs/formats.md`: `time` (strictly
/// increasing); per segment `<seg>.x .y .z` (CoM, world) and `<seg>.qw .qx .qy .qz`
/// (`world_from_segment`, normalised); optionally `<seg>.vx .vy .vz`, `.ax .ay .az`,
/// `.wx .wy .wz`, `.dwx .dwy .dwz` (world), each group all-or-none.
///
/// Absent derivatives are computed with `scheme`: the velocity from the position; the
/// acceleration from the given velocity if there is one, else from the position; `ω` and
/// `ω̇` likewise from the given `ω` or from the quaternions
/// ([`angular_velocity_from_components`](crate::algorithms::differentiate::angular_velocity_from_components), world axes). Pose columns of a segment the model
/// lacks are an error (its mass would silently be left out); other columns are ignored.
/// Missing cells are errors naming the line and column.
///
/// ```
/// use copzmp::algorithms::differentiate::Scheme;
/// use copzmp::io::table::Table;
/// use copzmp::io::segments::{parse_segment_model, segment_motion_from_table};
/// let model = parse_segment_model("s.toml", "[[segment]]\nname = \"b\"\nmass = 1\ninertia = [0.1, 0.1, 0.1, 0, 0, 0]\n").unwrap();
/// let csv = "time,b.x,b.y,b.z,b.qw,b.qx,b.qy,b.qz\n0,0,0,0,1,0,0,0\n1,1,0,0,1,0,0,0\n2,4,0,0,1,0,0,0\n3,9,0,0,1,0,0,0\n";
/// let motion = segment_motion_from_table(&model, &Table::from_reader("m.csv", csv.as_bytes()).unwrap(), Scheme::CentralDifference).unwrap();
/// assert!((motion.sample(0)[0].com_acceleration.x - 2.0).abs() < 1e-12); // x = t²
/// let bad = Table::from_reader("m.csv", csv.replace("b.qz", "b.qk").as_bytes()).unwrap();
/// assert!(segment_motion_from_table(&model, &bad, Scheme::CentralDifference).unwrap_err().to_string().contains("b.qz"));
/// ```
pub fn segment_motion_from_table(
    model: &SegmentModel,
    table: &Table,
    scheme: Scheme,
) -> Result<SegmentMotion, SegmentError> {
    let file = table.file().to_owned();
    scheme
        .validate()
        .map_err(|source| SegmentError::Differentiate {
            file: file.clone(),
            column: "time".into(),
            source,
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
    let k = model.segments().len();
    let mut states = vec![SegmentState::at_rest(Point3::origin(), Rotation::identity()); n * k];
    let differentiate_error = |column: &str, source| SegmentError::Differentiate {
        file: file.clone(),
        column: column.to_owned(),
        source,
    };
    for (j, seg) in model.segments().iter().enumerate() {
        let name = seg.name();
        let col = |suffix: &str| format!("{name}.{suffix}");
        let missing: Vec<String> = POSE_SUFFIXES
            .iter()
            .map(|s| col(s))
            .filter(|c| table.index_of(c).is_none())
            .collect();
        if !missing.is_empty() {
            return Err(SegmentError::MissingColumns {
                file,
                segment: name.to_owned(),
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
                    segment: name.to_owned(),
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
                (None, None, Some(d)) => Vec3::new(d[0].second[i], d[1].second[i], d[2].second[i]),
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
    Ok(SegmentMotion::from_states(times, k, states)?)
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

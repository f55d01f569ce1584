//! The motion file of a URDF robot (`docs/formats.md`, "Motion file"): base pose and joint
//! coordinates per sample, with optional velocities and accelerations; what is absent is
//! differentiated ([`crate::algorithms::differentiate`]).
//!
//! [`Motion::from_table`] checks the columns against a [`Model`]: every column other than `time`
//! and (floating base) `base.*` must be a joint of the model, `<joint>.v` or `<joint>.a`; unknown
//! columns and missing joints are reported by name, all at once. The result is a batch in the
//! model's coordinate order ([`Model::joint_names`]) that fills a reusable [`State`] per sample
//! without allocating ([`Motion::fill_state`]), or a `Vec<State>` for the parallel batch
//! algorithms ([`Motion::states`]).

use std::path::Path;

use crate::algorithms::differentiate::{
    angular_velocity_from_components, differentiate_columns, Derivatives, DifferentiateError,
    Scheme,
};
use crate::io::table::{Table, TableError};
use crate::model::{BallId, BaseJoint, BaseMotion, JointId, JointKind, MimicMode, Model, State};
use crate::spatial::{Pose, Rotation, Vec3};

/// Quaternions shorter than this are rejected rather than normalised (`docs/formats.md`).
pub const MIN_QUATERNION_NORM: f64 = 1e-6;

/// Most names listed in one error (the rest are counted), so that a file for another robot does
/// not produce a thousand-line message.
pub const MAX_NAMES_IN_ERROR: usize = 20;

/// Errors reading a motion file. Each names the file; most name the line, the column or the
/// joints at fault.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MotionError {
    /// The table could not be read, a cell is missing or `time` does not increase.
    #[error(transparent)]
    Table(#[from] TableError),
    /// Columns that are neither `time`, `base.*`, a joint of the model, nor `<joint>.v`/`.a`,
    /// and joints of the model with no column (mimic joints may be absent: they follow their
    /// leader). Both lists are reported together: a typo shows as one of each.
    #[error("{file}: {}", joint_columns_message(model, unknown, *unknown_count, missing, *missing_count))]
    JointColumns {
        /// File name.
        file: String,
        /// The model's name.
        model: String,
        /// The first [`MAX_NAMES_IN_ERROR`] unknown columns.
        unknown: Vec<String>,
        /// How many unknown columns there are.
        unknown_count: usize,
        /// The first [`MAX_NAMES_IN_ERROR`] joints without a column.
        missing: Vec<String>,
        /// How many joints have no column.
        missing_count: usize,
    },
    /// A required base column is absent (floating base).
    #[error("{file}: missing column `{column}` (the model has a floating base; use a fixed base to ignore base.*)")]
    MissingBase {
        /// File name.
        file: String,
        /// The column.
        column: String,
    },
    /// An optional group given in part (`base.vx` without `base.vz`).
    #[error("{file}: column `{present}` is given but `{missing}` is not (give all three or none)")]
    IncompleteGroup {
        /// File name.
        file: String,
        /// A column of the group that is present.
        present: String,
        /// A column of the group that is absent.
        missing: String,
    },
    /// `<joint>.v` or `<joint>.a` of a mimic joint whose position column is absent.
    #[error("{file}: column `{column}` is given but `{joint}` is not (a mimic joint without a column follows its leader)")]
    DerivativeWithoutPosition {
        /// File name.
        file: String,
        /// The derivative column.
        column: String,
        /// The joint.
        joint: String,
    },
    /// A base quaternion too short to normalise.
    #[error("{file}:{line}: base quaternion norm {norm:e} is below 1e-6")]
    ZeroQuaternion {
        /// File name.
        file: String,
        /// 1-based line.
        line: u64,
        /// The norm.
        norm: f64,
    },
    /// A motion in MuJoCo's vectors (`qpos*`, `qvel*`, `qacc*`) whose columns do not fit the
    /// model's `nq`/`nv`.
    #[error("{file}: {message}")]
    MujocoColumns {
        /// File name.
        file: String,
        /// What does not fit, with the expected numbers.
        message: String,
    },
    /// Derivatives could not be computed (e.g. too few samples for the scheme).
    #[error("{file}: differentiating `{column}`: {error}")]
    Differentiate {
        /// File name.
        file: String,
        /// The (first) column being differentiated.
        column: String,
        /// The cause (in the message, so not repeated as a source: a chain prints it once).
        error: DifferentiateError,
    },
}

fn joint_columns_message(
    model: &str,
    unknown: &[String],
    unknown_count: usize,
    missing: &[String],
    missing_count: usize,
) -> String {
    let mut parts = Vec::new();
    if unknown_count > 0 {
        parts.push(format!(
            "{} not a joint of model `{model}`: {}",
            if unknown_count == 1 {
                "column is"
            } else {
                "columns are"
            },
            list(unknown, unknown_count)
        ));
    }
    if missing_count > 0 {
        parts.push(format!(
            "{} of model `{model}` without a column: {}",
            if missing_count == 1 {
                "joint"
            } else {
                "joints"
            },
            list(missing, missing_count)
        ));
    }
    parts.join("; ")
}

fn list(names: &[String], count: usize) -> String {
    let mut s = names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ");
    if count > names.len() {
        s += &format!(" and {} more", count - names.len());
    }
    s
}

/// Column suffixes of a ball joint `<joint>.…`: its quaternion (`parent_from_body`, w first),
/// optionally its angular velocity and acceleration in body axes (MuJoCo's `qvel`/`qacc`).
const BALL_QUATERNION: [&str; 4] = ["qw", "qx", "qy", "qz"];
const BALL_GROUPS: [[&str; 3]; 2] = [["wx", "wy", "wz"], ["dwx", "dwy", "dwz"]];

const BASE_POSE: [&str; 7] = [
    "base.x", "base.y", "base.z", "base.qw", "base.qx", "base.qy", "base.qz",
];
const BASE_GROUPS: [[&str; 3]; 4] = [
    ["base.vx", "base.vy", "base.vz"],
    ["base.wx", "base.wy", "base.wz"],
    ["base.ax", "base.ay", "base.az"],
    ["base.dwx", "base.dwy", "base.dwz"],
];

/// What the file gave and what was differentiated (for reports and logs).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct MotionProvenance {
    /// Base groups given by the file, among `v`, `w`, `a`, `dw` (empty for a fixed base).
    pub base_given: Vec<&'static str>,
    /// Joints whose velocity column was given.
    pub velocities_given: Vec<JointId>,
    /// Joints whose acceleration column was given.
    pub accelerations_given: Vec<JointId>,
    /// Mimic joints that have their own column (they do not follow their leader).
    pub own_valued_mimics: Vec<JointId>,
    /// Mimic joints without a column (they follow their leader).
    pub following_mimics: Vec<JointId>,
}

/// A motion of a URDF robot, in the model's coordinate order (see the [module docs](self)).
#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    times: Vec<f64>,
    base: Vec<BaseMotion>,
    joints: usize,
    /// Row-major `samples × joints`.
    q: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    balls: usize,
    /// Row-major `samples × balls`.
    ball_q: Vec<Rotation>,
    ball_v: Vec<Vec3>,
    ball_a: Vec<Vec3>,
    provenance: MotionProvenance,
}

impl Motion {
    /// Reads a motion CSV for `model` (see [`Motion::from_table`]).
    pub fn read_csv(model: &Model, path: &Path, scheme: Scheme) -> Result<Self, MotionError> {
        let table = Table::read_csv(path)?;
        Self::from_table(model, &table, scheme)
    }

    /// Builds the motion from a table (columns by name, any order):
    ///
    /// - `time`, s, strictly increasing;
    /// - floating base: `base.x .y .z` (root-frame origin, world) and `base.qw .qx .qy .qz`
    ///   (`world_from_base`, normalised), optionally `base.vx .vy .vz` / `base.wx .wy .wz` (world
    ///   axes) and `base.ax .ay .az` / `base.dwx .dwy .dwz`, each group all-or-none. A fixed-base
    ///   model ignores every `base.*` column;
    /// - one column per joint of the model named exactly as the joint (rad or m), optionally
    ///   `<joint>.v` and `<joint>.a`. A mimic joint without a column follows its leader
    ///   ([`MimicMode::FollowLeader`]); with one it takes its own values
    ///   ([`MimicMode::OwnValue`]).
    ///
    /// Absent derivatives are computed with `scheme`: a velocity from the position, an
    /// acceleration from the given velocity if any, else from the position; the base angular
    /// velocity and acceleration from the given `ω` or from the quaternions (world axes,
    /// [`angular_velocity_from_components`]). Joint angles must be continuous (not wrapped to
    /// ±π) for their derivatives to make sense. Missing cells are errors naming line and column.
    ///
    /// ```
    /// use copzmp::algorithms::differentiate::Scheme;
    /// use copzmp::io::motion::Motion;
    /// use copzmp::io::table::Table;
    /// use copzmp::model::{sample, BaseJoint, State};
    /// let model = sample::random_model(1, 3, BaseJoint::Fixed); // joints joint_1, joint_2
    /// let csv = "time,joint_2,joint_1\n0,0,0\n0.1,0.01,0\n0.2,0.04,0\n0.3,0.09,0\n";
    /// let table = Table::from_reader("m.csv", csv.as_bytes()).unwrap();
    /// let motion = Motion::from_table(&model, &table, Scheme::CentralDifference).unwrap();
    /// let mut state = motion.new_state(&model);
    /// motion.fill_state(3, &mut state);
    /// assert_eq!(state.positions()[1], 0.09);               // model order, not file order
    /// assert!((state.accelerations()[1] - 2.0).abs() < 1e-9); // q = t²
    /// let bad = Table::from_reader("m.csv", csv.replace("joint_1", "joint_9").as_bytes()).unwrap();
    /// let e = Motion::from_table(&model, &bad, Scheme::CentralDifference).unwrap_err().to_string();
    /// assert!(e.contains("`joint_9`"), "{e}");
    /// ```
    pub fn from_table(model: &Model, table: &Table, scheme: Scheme) -> Result<Self, MotionError> {
        let file = table.file().to_owned();
        let diff_err = |column: &str, error| MotionError::Differentiate {
            file: file.clone(),
            column: column.to_owned(),
            error,
        };
        scheme.validate().map_err(|e| diff_err("time", e))?;
        let floating = model.base() == BaseJoint::Floating;
        if table.index_of("qpos0").is_some() {
            let named = mujoco_vectors_to_named(model, table)?;
            return Self::from_table(model, &named, scheme);
        }
        let joint_names: Vec<&str> = model.joint_names().collect();
        let nj = joint_names.len();
        let ball_names: Vec<&str> = model
            .ball_joints()
            .iter()
            .map(|b| b.name.as_str())
            .collect();
        let is_ball_column = |name: &str| {
            name.rsplit_once('.').is_some_and(|(j, suffix)| {
                ball_names.contains(&j)
                    && (BALL_QUATERNION.contains(&suffix)
                        || BALL_GROUPS.iter().flatten().any(|s| *s == suffix))
            })
        };

        // 1. Classify every column; collect unknown ones.
        let mut unknown: Vec<String> = Vec::new();
        let mut unknown_count = 0usize;
        for name in table.names() {
            let known = name == "time"
                || name.starts_with("base.")
                    && (!floating
                        || BASE_POSE.contains(&name.as_str())
                        || BASE_GROUPS.iter().any(|g| g.contains(&name.as_str())))
                || joint_names.contains(&name.as_str())
                || is_ball_column(name)
                || name
                    .strip_suffix(".v")
                    .or_else(|| name.strip_suffix(".a"))
                    .is_some_and(|j| joint_names.contains(&j));
            if !known {
                unknown_count += 1;
                if unknown.len() < MAX_NAMES_IN_ERROR {
                    unknown.push(name.clone());
                }
            }
        }

        // 2. Joints: position columns, mimic modes, missing joints.
        let mut provenance = MotionProvenance::default();
        let mut missing: Vec<String> = Vec::new();
        let mut missing_count = 0usize;
        let mut position_cols: Vec<Option<&[f64]>> = Vec::with_capacity(nj);
        for (j, (name, info)) in joint_names.iter().zip(model.joints()).enumerate() {
            let col = table.optional_column(name);
            match (col, info.mimic.is_some()) {
                (Some(_), true) => provenance.own_valued_mimics.push(JointId(j)),
                (None, true) => {
                    for suffix in [".v", ".a"] {
                        let d = format!("{name}{suffix}");
                        if table.index_of(&d).is_some() {
                            return Err(MotionError::DerivativeWithoutPosition {
                                file,
                                column: d,
                                joint: (*name).to_owned(),
                            });
                        }
                    }
                    provenance.following_mimics.push(JointId(j));
                }
                (None, false) => {
                    missing_count += 1;
                    if missing.len() < MAX_NAMES_IN_ERROR {
                        missing.push((*name).to_owned());
                    }
                }
                (Some(_), false) => {}
            }
            position_cols.push(col);
        }
        for b in &ball_names {
            for suffix in BALL_QUATERNION {
                let c = format!("{b}.{suffix}");
                if table.index_of(&c).is_none() {
                    missing_count += 1;
                    if missing.len() < MAX_NAMES_IN_ERROR {
                        missing.push(c);
                    }
                }
            }
        }
        if unknown_count > 0 || missing_count > 0 {
            return Err(MotionError::JointColumns {
                file,
                model: model.name().to_owned(),
                unknown,
                unknown_count,
                missing,
                missing_count,
            });
        }

        // 3. Base columns present and complete; time.
        let mut required: Vec<String> = Vec::new();
        if floating {
            for c in BASE_POSE {
                if table.index_of(c).is_none() {
                    return Err(MotionError::MissingBase {
                        file,
                        column: c.to_owned(),
                    });
                }
                required.push(c.to_owned());
            }
        }
        let mut base_groups: [Option<[&[f64]; 3]>; 4] = [None; 4];
        if floating {
            for (g, names) in BASE_GROUPS.iter().enumerate() {
                base_groups[g] = group(table, names)?;
                if base_groups[g].is_some() {
                    required.extend(names.iter().map(|s| (*s).to_owned()));
                    provenance.base_given.push(["v", "w", "a", "dw"][g]);
                }
            }
        }
        for (name, col) in joint_names.iter().zip(&position_cols) {
            if col.is_some() {
                required.push((*name).to_owned());
                for suffix in [".v", ".a"] {
                    let d = format!("{name}{suffix}");
                    if table.index_of(&d).is_some() {
                        required.push(d);
                    }
                }
            }
        }
        let mut ball_groups: Vec<[Option<[&[f64]; 3]>; 2]> = Vec::with_capacity(ball_names.len());
        for b in &ball_names {
            required.extend(BALL_QUATERNION.iter().map(|s| format!("{b}.{s}")));
            let mut g = [None, None];
            for (k, suffixes) in BALL_GROUPS.iter().enumerate() {
                let names = suffixes.map(|s| format!("{b}.{s}"));
                let refs = [names[0].as_str(), names[1].as_str(), names[2].as_str()];
                g[k] = group(table, &refs)?;
                if g[k].is_some() {
                    required.extend(names);
                }
            }
            ball_groups.push(g);
        }
        let required_refs: Vec<&str> = required.iter().map(String::as_str).collect();
        table.require_complete(&required_refs)?;
        let times = table.require_increasing("time")?.to_vec();
        let n = times.len();

        // 4. Joint derivatives: one batch per kind, sharing the time grid's weights.
        let mut q = vec![0.0; n * nj];
        let mut v = vec![0.0; n * nj];
        let mut a = vec![0.0; n * nj];
        let mut need_q_diff: Vec<usize> = Vec::new(); // joints whose v (and maybe a) come from q
        let mut need_v_diff: Vec<usize> = Vec::new(); // joints with v given, a absent
        let mut v_cols: Vec<Option<&[f64]>> = vec![None; nj];
        let mut a_cols: Vec<Option<&[f64]>> = vec![None; nj];
        for (j, name) in joint_names.iter().enumerate() {
            let Some(qc) = position_cols[j] else { continue };
            v_cols[j] = table.optional_column(&format!("{name}.v"));
            a_cols[j] = table.optional_column(&format!("{name}.a"));
            if v_cols[j].is_some() {
                provenance.velocities_given.push(JointId(j));
            }
            if a_cols[j].is_some() {
                provenance.accelerations_given.push(JointId(j));
            }
            match (v_cols[j], a_cols[j]) {
                (None, _) => need_q_diff.push(j),
                (Some(_), None) => need_v_diff.push(j),
                (Some(_), Some(_)) => {}
            }
            for i in 0..n {
                q[i * nj + j] = qc[i];
            }
        }
        let from_q: Vec<Derivatives> = if need_q_diff.is_empty() {
            Vec::new()
        } else {
            let cols: Vec<&[f64]> = need_q_diff
                .iter()
                .filter_map(|&j| position_cols[j])
                .collect();
            differentiate_columns(&times, &cols, scheme)
                .map_err(|e| diff_err(joint_names[need_q_diff[0]], e))?
        };
        let from_v: Vec<Derivatives> = if need_v_diff.is_empty() {
            Vec::new()
        } else {
            let cols: Vec<&[f64]> = need_v_diff.iter().filter_map(|&j| v_cols[j]).collect();
            differentiate_columns(&times, &cols, scheme)
                .map_err(|e| diff_err(&format!("{}.v", joint_names[need_v_diff[0]]), e))?
        };
        for (j, (&vc, &ac)) in v_cols.iter().zip(&a_cols).enumerate() {
            if position_cols[j].is_none() {
                continue;
            }
            let dq = need_q_diff.iter().position(|&k| k == j).map(|k| &from_q[k]);
            let dv = need_v_diff.iter().position(|&k| k == j).map(|k| &from_v[k]);
            for i in 0..n {
                v[i * nj + j] = match (vc, dq) {
                    (Some(c), _) => c[i],
                    (None, Some(d)) => d.first[i],
                    (None, None) => 0.0, // unreachable: joints without v are in need_q_diff
                };
                a[i * nj + j] = match (ac, dv, dq) {
                    (Some(c), _, _) => c[i],
                    (None, Some(d), _) => d.first[i],
                    (None, None, Some(d)) => d.second[i],
                    (None, None, None) => 0.0, // unreachable
                };
            }
        }

        // 5. Base.
        let base = if floating {
            base_motion(table, &times, &base_groups, scheme, &diff_err)?
        } else {
            vec![BaseMotion::at_rest(Pose::identity()); n]
        };
        let nb = ball_names.len();
        let mut ball_q = vec![Rotation::identity(); n * nb];
        let mut ball_v = vec![Vec3::zeros(); n * nb];
        let mut ball_a = vec![Vec3::zeros(); n * nb];
        for (k, (b, groups)) in ball_names.iter().zip(&ball_groups).enumerate() {
            let cols: Vec<&[f64]> = BALL_QUATERNION
                .iter()
                .map(|s| table.column(&format!("{b}.{s}")))
                .collect::<Result<_, _>>()?;
            let mut comps = Vec::with_capacity(n);
            for i in 0..n {
                let c = [cols[0][i], cols[1][i], cols[2][i], cols[3][i]];
                let norm = c.iter().map(|x| x * x).sum::<f64>().sqrt();
                if norm.is_nan() || norm < MIN_QUATERNION_NORM {
                    return Err(MotionError::ZeroQuaternion {
                        file: table.file().to_owned(),
                        line: table.line_of_row(i),
                        norm,
                    });
                }
                comps.push(c);
                ball_q[i * nb + k] =
                    Rotation::from_quaternion(nalgebra::Quaternion::new(c[0], c[1], c[2], c[3]));
            }
            let qname = format!("{b}.qw");
            match groups {
                [Some(w), dw] => {
                    let from_w = match dw {
                        Some(_) => None,
                        None => Some(
                            differentiate_columns(&times, w, scheme)
                                .map_err(|e| diff_err(&format!("{b}.wx"), e))?,
                        ),
                    };
                    for i in 0..n {
                        ball_v[i * nb + k] = Vec3::new(w[0][i], w[1][i], w[2][i]);
                        ball_a[i * nb + k] = match (dw, &from_w) {
                            (Some(d), _) => Vec3::new(d[0][i], d[1][i], d[2][i]),
                            (None, Some(d)) => {
                                Vec3::new(d[0].first[i], d[1].first[i], d[2].first[i])
                            }
                            (None, None) => Vec3::zeros(), // unreachable: from_w is computed
                        };
                    }
                }
                [None, dw] => {
                    let d = angular_velocity_from_components(&times, &comps, scheme)
                        .map_err(|e| diff_err(&qname, e))?;
                    for i in 0..n {
                        // ω and dω/dt in parent axes; body axes: Rᵀω and d(Rᵀω)/dt = Rᵀ dω/dt.
                        let r = ball_q[i * nb + k];
                        ball_v[i * nb + k] = r.inverse_transform_vector(&d.velocity[i]);
                        ball_a[i * nb + k] = match dw {
                            Some(c) => Vec3::new(c[0][i], c[1][i], c[2][i]),
                            None => r.inverse_transform_vector(&d.acceleration[i]),
                        };
                    }
                }
            }
        }
        Ok(Self {
            times,
            base,
            joints: nj,
            q,
            v,
            a,
            balls: nb,
            ball_q,
            ball_v,
            ball_a,
            provenance,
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

    /// Base motion of sample `i` (identity at rest for a fixed base); `None` out of range.
    pub fn base(&self, i: usize) -> Option<&BaseMotion> {
        self.base.get(i)
    }

    /// Joint positions of sample `i`, model order (empty out of range).
    pub fn positions(&self, i: usize) -> &[f64] {
        self.row(&self.q, i)
    }

    /// Joint velocities of sample `i`, model order (empty out of range).
    pub fn velocities(&self, i: usize) -> &[f64] {
        self.row(&self.v, i)
    }

    /// Joint accelerations of sample `i`, model order (empty out of range).
    pub fn accelerations(&self, i: usize) -> &[f64] {
        self.row(&self.a, i)
    }

    fn row<'a>(&self, data: &'a [f64], i: usize) -> &'a [f64] {
        data.get(i * self.joints..(i + 1) * self.joints)
            .unwrap_or(&[])
    }

    /// What the file gave and what was differentiated.
    pub fn provenance(&self) -> &MotionProvenance {
        &self.provenance
    }

    /// A [`State`] for `model` with the mimic modes of this file (mimic joints with a column use
    /// their own values); refill it per sample with [`Motion::fill_state`].
    ///
    /// `model` must be the model the motion was read for (a state of another size is refused by
    /// the algorithms with [`crate::model::StateError::WrongSize`]).
    pub fn new_state(&self, model: &Model) -> State {
        let mut state = State::new(model);
        for &j in &self.provenance.own_valued_mimics {
            // Cannot fail: the joint was found to be a mimic joint of this model.
            let _ = state.set_mimic_mode(j, MimicMode::OwnValue);
        }
        state
    }

    /// Writes sample `i` into `state` (from [`Motion::new_state`]); allocates nothing. Returns
    /// false (and leaves `state` unchanged) when `i` is out of range or `state` has another size.
    pub fn fill_state(&self, i: usize, state: &mut State) -> bool {
        let Some(base) = self.base.get(i) else {
            return false;
        };
        if state.positions().len() != self.joints || state.ball_rotations().len() != self.balls {
            return false;
        }
        let balls = i * self.balls..(i + 1) * self.balls;
        let (bq, bv, ba) = state.balls_mut();
        bq.copy_from_slice(&self.ball_q[balls.clone()]);
        bv.copy_from_slice(&self.ball_v[balls.clone()]);
        ba.copy_from_slice(&self.ball_a[balls]);
        state.base = *base;
        let range = i * self.joints..(i + 1) * self.joints;
        let (q, v, a) = state.joints_mut();
        q.copy_from_slice(&self.q[range.clone()]);
        v.copy_from_slice(&self.v[range.clone()]);
        a.copy_from_slice(&self.a[range]);
        true
    }

    /// Every sample as a [`State`] (for the batch algorithms, e.g.
    /// [`crate::algorithms::centroidal::whole_body_gravito_inertial_wrenches`]).
    ///
    /// ```
    /// use copzmp::algorithms::differentiate::Scheme;
    /// use copzmp::io::{motion::Motion, table::Table};
    /// use copzmp::model::{sample, BaseJoint};
    /// let model = sample::random_model(1, 2, BaseJoint::Fixed);
    /// let t = Table::from_reader("m.csv", "time,joint_1\n0,0\n1,1\n2,2\n3,3\n".as_bytes()).unwrap();
    /// let states = Motion::from_table(&model, &t, Scheme::CentralDifference).unwrap().states(&model);
    /// assert_eq!(states.len(), 4);
    /// assert!((states[2].velocities()[0] - 1.0).abs() < 1e-12);
    /// ```
    pub fn states(&self, model: &Model) -> Vec<State> {
        let template = self.new_state(model);
        (0..self.len())
            .map(|i| {
                let mut s = template.clone();
                self.fill_state(i, &mut s);
                s
            })
            .collect()
    }
}

/// One joint of MuJoCo's `qpos`/`qvel` layout ([`mujoco_layout`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MujocoCoordinate {
    /// The free joint of a floating base: 7 `qpos` (position, w-first quaternion), 6 `qvel`
    /// (linear velocity of the body origin in world axes, angular velocity in body axes).
    FreeBase,
    /// A hinge or slide joint: 1 `qpos`, 1 `qvel`.
    Scalar(JointId),
    /// A ball joint: 4 `qpos` (w-first quaternion), 3 `qvel` (body axes).
    Ball(BallId),
}

impl MujocoCoordinate {
    /// Sizes in `qpos` and in `qvel`.
    pub fn sizes(self) -> (usize, usize) {
        match self {
            Self::FreeBase => (7, 6),
            Self::Scalar(_) => (1, 1),
            Self::Ball(_) => (4, 3),
        }
    }
}

/// The joints of `model` in MuJoCo's order of `qpos` and `qvel`: the free base first (floating
/// base), then the bodies in topological order (MuJoCo's body order for a model read by
/// [`crate::io::mjcf`]).
///
/// ```
/// use copzmp::io::motion::{mujoco_layout, MujocoCoordinate};
/// use copzmp::model::{sample, BaseJoint};
/// let m = sample::random_model(1, 3, BaseJoint::Floating);
/// let l = mujoco_layout(&m);
/// assert_eq!(l[0], MujocoCoordinate::FreeBase);
/// assert_eq!(l.iter().map(|c| c.sizes().0).sum::<usize>(), 7 + 2);
/// ```
pub fn mujoco_layout(model: &Model) -> Vec<MujocoCoordinate> {
    let mut out = Vec::with_capacity(model.bodies().len());
    if model.base() == BaseJoint::Floating {
        out.push(MujocoCoordinate::FreeBase);
    }
    for b in model.bodies() {
        match b.joint {
            JointKind::Revolute { joint, .. } | JointKind::Prismatic { joint, .. } => {
                out.push(MujocoCoordinate::Scalar(joint))
            }
            JointKind::Spherical { ball } => out.push(MujocoCoordinate::Ball(ball)),
            _ => {}
        }
    }
    out
}

/// Rewrites a motion in MuJoCo's vectors (`time, qpos0…, qvel0…, qacc0…`) as named columns
/// (`base.x … base.qz`, `<joint>`, `<joint>.v`, `<ball>.qw …`; docs/formats.md, "Motion file"),
/// e.g. so that a filter can leave the quaternion components out.
///
/// ```
/// use copzmp::io::motion::mujoco_vectors_to_named;
/// let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/biped");
/// let model = copzmp::io::mjcf::load_file(&dir.join("biped.xml")).unwrap().model;
/// let nq = 7 + model.joint_names().count();
/// let names: Vec<String> = std::iter::once("time".to_owned()).chain((0..nq).map(|i| format!("qpos{i}"))).collect();
/// let mut columns = vec![vec![0.0, 0.01]];
/// for i in 0..nq { columns.push(vec![if i == 3 { 1.0 } else { 0.0 }; 2]); }
/// let table = copzmp::io::table::Table::from_columns("q.csv", names, columns).unwrap();
/// let named = mujoco_vectors_to_named(&model, &table).unwrap();
/// assert_eq!(named.column("base.qw").unwrap(), &[1.0, 1.0]);
/// ```
pub fn mujoco_vectors_to_named(model: &Model, table: &Table) -> Result<Table, MotionError> {
    let file = table.file().to_owned();
    let layout = mujoco_layout(model);
    let nq: usize = layout.iter().map(|c| c.sizes().0).sum();
    let nv: usize = layout.iter().map(|c| c.sizes().1).sum();
    let err = |message: String| MotionError::MujocoColumns {
        file: file.clone(),
        message,
    };
    let mut extra = Vec::new();
    for name in table.names() {
        let ok = name == "time"
            || [("qpos", nq), ("qvel", nv), ("qacc", nv)]
                .iter()
                .any(|(p, n)| {
                    name.strip_prefix(p)
                        .and_then(|k| k.parse::<usize>().ok())
                        .is_some_and(|k| k < *n && format!("{p}{k}") == *name)
                });
        if !ok {
            extra.push(format!("`{name}`"));
        }
    }
    if !extra.is_empty() {
        extra.truncate(MAX_NAMES_IN_ERROR);
        return Err(err(format!(
            "columns {} are not time or qpos0…qpos{}, qvel0…qvel{}, qacc0…qacc{} of model `{}` (nq = {nq}, nv = {nv})",
            extra.join(", "),
            nq.saturating_sub(1),
            nv.saturating_sub(1),
            nv.saturating_sub(1),
            model.name()
        )));
    }
    let vector = |prefix: &str,
                  n: usize,
                  required: bool|
     -> Result<Option<Vec<&[f64]>>, MotionError> {
        let cols: Vec<Option<&[f64]>> = (0..n)
            .map(|k| table.optional_column(&format!("{prefix}{k}")))
            .collect();
        match cols.iter().position(Option::is_none) {
            None => Ok(Some(cols.into_iter().flatten().collect())),
            Some(_) if !required && cols.iter().all(Option::is_none) => Ok(None),
            Some(k) => Err(err(format!(
                "missing column `{prefix}{k}`: model `{}` has {n} (give all of {prefix}0…{prefix}{} or none)",
                model.name(),
                n.saturating_sub(1)
            ))),
        }
    };
    let qpos = vector("qpos", nq, true)?.unwrap_or_default();
    let qvel = vector("qvel", nv, false)?;
    let qacc = vector("qacc", nv, false)?;
    let mut names: Vec<&str> = vec!["time"];
    names.extend(
        table
            .names()
            .iter()
            .map(String::as_str)
            .filter(|n| *n != "time"),
    );
    table.require_complete(&names)?;
    let rows = table.rows();
    let mut out_names: Vec<String> = vec!["time".into()];
    let mut out_cols: Vec<Vec<f64>> = vec![table.column("time")?.to_vec()];
    let mut push = |name: String, col: Vec<f64>| {
        out_names.push(name);
        out_cols.push(col);
    };
    let (mut a, mut d) = (0usize, 0usize);
    for c in &layout {
        match *c {
            MujocoCoordinate::FreeBase => {
                for (k, n) in BASE_POSE.iter().enumerate() {
                    push((*n).into(), qpos[a + k].to_vec());
                }
                // World axes for the angular parts (MuJoCo gives them in body axes).
                let rot: Vec<Rotation> = (0..rows)
                    .map(|i| {
                        let q = nalgebra::Quaternion::new(
                            qpos[a + 3][i],
                            qpos[a + 4][i],
                            qpos[a + 5][i],
                            qpos[a + 6][i],
                        );
                        if q.norm() >= MIN_QUATERNION_NORM {
                            Rotation::from_quaternion(q)
                        } else {
                            Rotation::identity() // rejected with its line by from_table
                        }
                    })
                    .collect();
                for (vec, [lin, ang]) in [(&qvel, [0usize, 1]), (&qacc, [2, 3])] {
                    let Some(v) = vec else { continue };
                    for (k, n) in BASE_GROUPS[lin].iter().enumerate() {
                        push((*n).into(), v[d + k].to_vec());
                    }
                    let world: Vec<Vec3> = (0..rows)
                        .map(|i| rot[i] * Vec3::new(v[d + 3][i], v[d + 4][i], v[d + 5][i]))
                        .collect();
                    for (k, n) in BASE_GROUPS[ang].iter().enumerate() {
                        push((*n).into(), world.iter().map(|w| w[k]).collect());
                    }
                }
            }
            MujocoCoordinate::Scalar(j) => {
                let name = &model.joints()[j.0].name;
                push(name.clone(), qpos[a].to_vec());
                if let Some(v) = &qvel {
                    push(format!("{name}.v"), v[d].to_vec());
                }
                if let Some(v) = &qacc {
                    push(format!("{name}.a"), v[d].to_vec());
                }
            }
            MujocoCoordinate::Ball(b) => {
                let name = &model.ball_joints()[b.0].name;
                for (k, s) in BALL_QUATERNION.iter().enumerate() {
                    push(format!("{name}.{s}"), qpos[a + k].to_vec());
                }
                for (vec, g) in [(&qvel, 0usize), (&qacc, 1)] {
                    let Some(v) = vec else { continue };
                    for (k, s) in BALL_GROUPS[g].iter().enumerate() {
                        push(format!("{name}.{s}"), v[d + k].to_vec());
                    }
                }
            }
        }
        let (sq, sv) = c.sizes();
        a += sq;
        d += sv;
    }
    Ok(Table::from_columns(&file, out_names, out_cols)?)
}

/// An all-or-none group of three columns.
fn group<'t>(table: &'t Table, names: &[&str; 3]) -> Result<Option<[&'t [f64]; 3]>, MotionError> {
    let found = names.map(|n| table.optional_column(n));
    match found {
        [Some(a), Some(b), Some(c)] => Ok(Some([a, b, c])),
        [None, None, None] => Ok(None),
        _ => {
            let pick = |want: bool| {
                names
                    .iter()
                    .zip(&found)
                    .find(|(_, f)| f.is_some() == want)
                    .map(|(n, _)| (*n).to_owned())
                    .unwrap_or_default()
            };
            Err(MotionError::IncompleteGroup {
                file: table.file().to_owned(),
                present: pick(true),
                missing: pick(false),
            })
        }
    }
}

fn base_motion(
    table: &Table,
    times: &[f64],
    groups: &[Option<[&[f64]; 3]>; 4],
    scheme: Scheme,
    diff_err: &dyn Fn(&str, DifferentiateError) -> MotionError,
) -> Result<Vec<BaseMotion>, MotionError> {
    let n = times.len();
    let pose: Vec<&[f64]> = BASE_POSE
        .iter()
        .map(|c| table.column(c))
        .collect::<Result<_, _>>()?;
    let mut quaternions = Vec::with_capacity(n);
    #[allow(clippy::needless_range_loop)] // one index into four parallel columns
    for i in 0..n {
        let q = [pose[3][i], pose[4][i], pose[5][i], pose[6][i]];
        let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
        if norm.is_nan() || norm < MIN_QUATERNION_NORM {
            return Err(MotionError::ZeroQuaternion {
                file: table.file().to_owned(),
                line: table.line_of_row(i),
                norm,
            });
        }
        quaternions.push(q);
    }
    let [given_v, given_w, given_a, given_dw] = *groups;
    let position = [pose[0], pose[1], pose[2]];
    let from_position = match given_v {
        None => Some(
            differentiate_columns(times, &position, scheme).map_err(|e| diff_err("base.x", e))?,
        ),
        Some(_) => None,
    };
    let from_velocity = match (given_v, given_a) {
        (Some(v), None) => {
            Some(differentiate_columns(times, &v, scheme).map_err(|e| diff_err("base.vx", e))?)
        }
        _ => None,
    };
    let from_quaternions = match given_w {
        None => Some(
            angular_velocity_from_components(times, &quaternions, scheme)
                .map_err(|e| diff_err("base.qw", e))?,
        ),
        Some(_) => None,
    };
    let from_omega = match (given_w, given_dw) {
        (Some(w), None) => {
            Some(differentiate_columns(times, &w, scheme).map_err(|e| diff_err("base.wx", e))?)
        }
        _ => None,
    };
    let first = |d: &Option<Vec<Derivatives>>, i: usize| {
        d.as_ref()
            .map(|d| Vec3::new(d[0].first[i], d[1].first[i], d[2].first[i]))
    };
    let second = |d: &Option<Vec<Derivatives>>, i: usize| {
        d.as_ref()
            .map(|d| Vec3::new(d[0].second[i], d[1].second[i], d[2].second[i]))
    };
    let mut out = Vec::with_capacity(n);
    for (i, q) in quaternions.iter().enumerate() {
        let v3 = |c: Option<[&[f64]; 3]>| c.map(|c| Vec3::new(c[0][i], c[1][i], c[2][i]));
        let rotation = Rotation::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]));
        let translation = nalgebra::Translation3::new(pose[0][i], pose[1][i], pose[2][i]);
        // Each `or` chain is complete by construction: a quantity is given, or the source it
        // is differentiated from was computed above.
        out.push(BaseMotion {
            pose: Pose::from_parts(translation, rotation),
            linear_velocity: v3(given_v).or(first(&from_position, i)).unwrap_or_default(),
            angular_velocity: v3(given_w)
                .or(from_quaternions.as_ref().map(|d| d.velocity[i]))
                .unwrap_or_default(),
            linear_acceleration: v3(given_a)
                .or(first(&from_velocity, i))
                .or(second(&from_position, i))
                .unwrap_or_default(),
            angular_acceleration: v3(given_dw)
                .or(first(&from_omega, i))
                .or(from_quaternions.as_ref().map(|d| d.acceleration[i]))
                .unwrap_or_default(),
        });
    }
    Ok(out)
}

impl crate::model::JointMotion for Motion {
    fn times(&self) -> &[f64] {
        Motion::times(self)
    }
    fn new_state(&self, model: &Model) -> State {
        Motion::new_state(self, model)
    }
    fn fill_state(&self, i: usize, state: &mut State) -> bool {
        Motion::fill_state(self, i, state)
    }
}

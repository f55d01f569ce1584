//! How much of its friction a contact uses, and whether its measured wrench is in its contact
//! wrench cone (CWC).
//!
//! - **Friction usage** `|f_t| / (μ f_n)`: the tangential force over the Coulomb limit, with the
//!   circular cone (`> 1`: the contact slips). With a torsional friction model
//!   ([`ContactSurface::torsional_friction`]) also the **torsional usage** `|τ_n| / (μ_τ f_n)`,
//!   `τ_n` the moment about the normal at the contact's CoP (the free yaw moment).
//! - **CWC margin**: the face (H-) representation of the contact's wrench cone, computed once per
//!   contact in its own frame ([`ContactWrenchCone::of_contact`]); per sample the measured
//!   wrench (moved to the contact frame origin, contact-frame coordinates) is tested against
//!   every face `a·w ≤ 0` (`|a| = 1` in N and N·m units), and the margin is
//!   `min_k (−a_k·w) / f_n`: positive inside, zero on the boundary, negative outside, the same for
//!   any load (homogeneous of degree 0). For the CoP faces of a rectangle it is the distance of
//!   the CoP to the sole's edge over `√(1 + Y²)` (`Y` the half-width, m); for the friction faces
//!   `(μ' − |f_x|/f_n) / √(1 + μ'²)`.
//!
//! The faces are found by enumerating the 5-subsets of the span generators
//! ([`ContactSurface::wrench_generators`]): a subset of rank 5 defines a hyperplane through the
//! origin, a face when every generator lies on one side (the definition of a facet of a
//! polyhedral cone, e.g. Ziegler, *Lectures on polytopes*, 1995, §1–2). For a rectangle this
//! gives the 16 faces of the closed form of Caron, Pham & Nakamura (ICRA 2015, "Stability of
//! surface contacts for humanoid robots"), which the tests check.

// Dense 5 × 5 and 6-column eliminations read best with explicit indices.
#![allow(clippy::needless_range_loop)]

use super::contact_surface::{ContactSurface, FrictionPyramid};
use crate::spatial::{Vec3, Wrench};

/// Generators above which the face enumeration is refused (its cost grows as `C(n, 5)`): a
/// rectangle with torsional friction, or an 8-vertex outline without.
pub const MAX_CWC_GENERATORS: usize = 32;

/// Why a contact's wrench cone or usage cannot be computed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum UsageError {
    /// More generators than [`MAX_CWC_GENERATORS`].
    #[error("{count} wrench generators, more than the {max} of the face enumeration")]
    TooManyGenerators {
        /// Generators of the contact.
        count: usize,
        /// [`MAX_CWC_GENERATORS`].
        max: usize,
    },
    /// The cone is not full-dimensional (a point or segment contact without torsional
    /// friction, or zero friction): it has no faces in the 6-D sense.
    #[error("the contact wrench cone is not full-dimensional (rank {rank} < 6)")]
    Degenerate {
        /// Rank of the generators.
        rank: usize,
    },
    /// The normal force is below the threshold: the contact is not loaded.
    #[error("normal force {normal_force} N is below the threshold {threshold} N")]
    NotLoaded {
        /// The normal force, N.
        normal_force: f64,
        /// The threshold, N.
        threshold: f64,
    },
    /// A non-finite wrench.
    #[error("the wrench is not finite")]
    NonFinite,
}

impl UsageError {
    /// A short, stable code for output status columns.
    ///
    /// ```
    /// use copzmp::support::UsageError;
    /// assert_eq!(UsageError::NonFinite.code(), "non_finite");
    /// ```
    pub fn code(&self) -> &'static str {
        match self {
            UsageError::TooManyGenerators { .. } => "too_many_generators",
            UsageError::Degenerate { .. } => "degenerate_cwc",
            UsageError::NotLoaded { .. } => "no_contact",
            UsageError::NonFinite => "non_finite",
        }
    }
}

/// The face representation of one contact's wrench cone, in its contact frame, wrench at the
/// contact frame origin: unit rows `a = (a_f, a_τ)` with `a_f·f + a_τ·τ ≤ 0` for every wrench of
/// the cone.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactWrenchCone {
    faces: Vec<[f64; 6]>,
    pyramid: FrictionPyramid,
}

/// The generalised cross product of five 6-vectors: the vector orthogonal to all of them
/// (cofactors of the 6 × 6 matrix with a free row); zero when they are dependent.
fn normal_of(rows: &[[f64; 6]; 5]) -> [f64; 6] {
    let mut out = [0.0; 6];
    for (c, o) in out.iter_mut().enumerate() {
        // 5 × 5 minor without column c, by Gaussian elimination with partial pivoting.
        let mut m = [[0.0; 5]; 5];
        for (r, row) in rows.iter().enumerate() {
            let mut k = 0;
            for (j, v) in row.iter().enumerate() {
                if j != c {
                    m[r][k] = *v;
                    k += 1;
                }
            }
        }
        let mut det = 1.0;
        for i in 0..5 {
            let p = (i..5)
                .max_by(|a, b| m[*a][i].abs().total_cmp(&m[*b][i].abs()))
                .unwrap_or(i);
            if m[p][i] == 0.0 {
                det = 0.0;
                break;
            }
            if p != i {
                m.swap(p, i);
                det = -det;
            }
            det *= m[i][i];
            for r in i + 1..5 {
                let f = m[r][i] / m[i][i];
                for k in i..5 {
                    m[r][k] -= f * m[i][k];
                }
            }
        }
        *o = if c % 2 == 0 { det } else { -det };
    }
    out
}

fn dot6(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Rank of a set of 6-vectors (Gaussian elimination, relative tolerance 1e-9).
fn rank(rows: &[[f64; 6]]) -> usize {
    let mut m: Vec<[f64; 6]> = rows.to_vec();
    let scale = m
        .iter()
        .flat_map(|r| r.iter())
        .fold(0.0f64, |s, v| s.max(v.abs()));
    let mut rank = 0;
    for c in 0..6 {
        let Some(p) = (rank..m.len())
            .filter(|r| m[*r][c].abs() > 1e-9 * scale)
            .max_by(|a, b| m[*a][c].abs().total_cmp(&m[*b][c].abs()))
        else {
            continue;
        };
        m.swap(rank, p);
        for r in 0..m.len() {
            if r != rank {
                let f = m[r][c] / m[rank][c];
                for k in 0..6 {
                    m[r][k] -= f * m[rank][k];
                }
            }
        }
        rank += 1;
    }
    rank
}

impl ContactWrenchCone {
    /// The faces of the wrench cone of `contact` (span of its generators with `pyramid`), in its
    /// contact frame, found by enumerating the 5-subsets of the generators (see the module doc).
    /// Built once per contact (allocates).
    ///
    /// ```
    /// use copzmp::spatial::Pose;
    /// use copzmp::support::{ContactSurface, ContactWrenchCone, FrictionPyramid};
    /// let sole = ContactSurface::rectangle(Pose::identity(), 0.1, 0.05, 0.7).unwrap();
    /// let cwc = ContactWrenchCone::of_contact(&sole, FrictionPyramid::Inner).unwrap();
    /// assert_eq!(cwc.faces().len(), 16); // Caron et al. (2015): 16 faces for a rectangle
    /// ```
    pub fn of_contact(
        contact: &ContactSurface,
        pyramid: FrictionPyramid,
    ) -> Result<Self, UsageError> {
        let count = contact.generator_count();
        if count > MAX_CWC_GENERATORS {
            return Err(UsageError::TooManyGenerators {
                count,
                max: MAX_CWC_GENERATORS,
            });
        }
        let mut local = *contact;
        local.world_from_contact = crate::spatial::Pose::identity();
        let gens: Vec<[f64; 6]> = local
            .wrench_generators(pyramid)
            .map(|g| {
                let m = g.moment_about(&crate::spatial::Point3::origin());
                [g.force.x, g.force.y, g.force.z, m.x, m.y, m.z]
            })
            .collect();
        let r = rank(&gens);
        if r < 6 {
            return Err(UsageError::Degenerate { rank: r });
        }
        let scale = gens
            .iter()
            .map(|g| dot6(g, g).sqrt())
            .fold(0.0f64, f64::max);
        let eps = 1e-9 * scale;
        let n = gens.len();
        let mut faces: Vec<[f64; 6]> = Vec::new();
        let mut idx = [0usize, 1, 2, 3, 4];
        loop {
            let rows = idx.map(|i| gens[i]);
            let a = normal_of(&rows);
            let norm = dot6(&a, &a).sqrt();
            if norm > 1e-12 * scale.powi(5) {
                let mut a = a.map(|v| v / norm);
                let (mut lo, mut hi) = (0.0f64, 0.0f64);
                for g in &gens {
                    let d = dot6(&a, g);
                    lo = lo.min(d);
                    hi = hi.max(d);
                }
                let face = if hi <= eps {
                    true
                } else if lo >= -eps {
                    a = a.map(|v| -v);
                    true
                } else {
                    false
                };
                if face && !faces.iter().any(|f| dot6(f, &a) > 1.0 - 1e-9) {
                    faces.push(a);
                }
            }
            // Next 5-subset in lexicographic order.
            let mut k = 5;
            loop {
                if k == 0 {
                    return Ok(Self { faces, pyramid });
                }
                k -= 1;
                if idx[k] < n - 5 + k {
                    idx[k] += 1;
                    for j in k + 1..5 {
                        idx[j] = idx[j - 1] + 1;
                    }
                    break;
                }
            }
        }
    }

    /// The unit face normals `(a_f, a_τ)` (contact frame, wrench at its origin).
    ///
    /// ```
    /// use copzmp::spatial::Pose;
    /// use copzmp::support::{ContactSurface, ContactWrenchCone, FrictionPyramid};
    /// let sole = ContactSurface::rectangle(Pose::identity(), 0.1, 0.05, 0.7).unwrap();
    /// let cwc = ContactWrenchCone::of_contact(&sole, FrictionPyramid::Outer).unwrap();
    /// assert!(cwc.faces().iter().all(|a| (a.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12));
    /// ```
    pub fn faces(&self) -> &[[f64; 6]] {
        &self.faces
    }

    /// The friction pyramid the cone was built with.
    ///
    /// ```
    /// use copzmp::spatial::Pose;
    /// use copzmp::support::{ContactSurface, ContactWrenchCone, FrictionPyramid};
    /// let sole = ContactSurface::rectangle(Pose::identity(), 0.1, 0.05, 0.7).unwrap();
    /// assert_eq!(ContactWrenchCone::of_contact(&sole, FrictionPyramid::Inner).unwrap().pyramid(), FrictionPyramid::Inner);
    /// ```
    pub fn pyramid(&self) -> FrictionPyramid {
        self.pyramid
    }

    /// `min_k (−a_k·w)` over the faces for the wrench `(force, moment)` given in the contact
    /// frame at its origin (N, N·m): ≥ 0 exactly when the wrench is in the cone.
    ///
    /// ```
    /// use copzmp::spatial::{Pose, Vec3};
    /// use copzmp::support::{ContactSurface, ContactWrenchCone, FrictionPyramid};
    /// let sole = ContactSurface::rectangle(Pose::identity(), 0.1, 0.05, 0.7).unwrap();
    /// let cwc = ContactWrenchCone::of_contact(&sole, FrictionPyramid::Inner).unwrap();
    /// assert!(cwc.slack(&Vec3::new(0.0, 0.0, 100.0), &Vec3::zeros()) > 0.0);
    /// assert!(cwc.slack(&Vec3::new(0.0, 0.0, 100.0), &Vec3::new(20.0, 0.0, 0.0)) < 0.0); // CoP 0.2 m off
    /// ```
    #[inline]
    pub fn slack(&self, force: &Vec3, moment: &Vec3) -> f64 {
        let w = [force.x, force.y, force.z, moment.x, moment.y, moment.z];
        self.faces
            .iter()
            .map(|a| -dot6(a, &w))
            .fold(f64::INFINITY, f64::min)
    }
}

/// The Coulomb friction usage `|f_t| / (μ f_n)` of a contact force `force` (N, world) on a
/// surface of unit normal `normal` (world, toward the foot), circular cone: `> 1` slips. `None`
/// when `f_n ≤ 0` or the ratio is not finite (`μ = 0` with a tangential force).
///
/// ```
/// use copzmp::spatial::Vec3;
/// use copzmp::support::friction_usage;
/// let u = friction_usage(&Vec3::new(30.0, 40.0, 100.0), &Vec3::z(), 0.5).unwrap();
/// assert!((u - 1.0).abs() < 1e-15); // 50 N tangential = 0.5 × 100 N: on the cone
/// ```
#[inline]
#[allow(clippy::neg_cmp_op_on_partial_ord)] // `!(f > 0)` also rejects NaN
pub fn friction_usage(force: &Vec3, normal: &Vec3, friction: f64) -> Option<f64> {
    let fn_ = force.dot(normal);
    if !(fn_ > 0.0) {
        return None;
    }
    let ft = (force - normal * fn_).norm();
    let u = if ft == 0.0 {
        0.0
    } else {
        ft / (friction * fn_)
    };
    u.is_finite().then_some(u)
}

/// How much of its friction one loaded contact uses (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactUsage {
    /// Normal force `f·n`, N.
    pub normal_force: f64,
    /// `|f_t| / (μ f_n)` with the circular Coulomb cone: > 1 slips. Infinite when `μ = 0` and
    /// there is a tangential force.
    pub friction_usage: f64,
    /// `|τ_n| / (μ_τ f_n)`, `τ_n` the moment about the normal at the CoP, when the contact has
    /// torsional friction.
    pub torsional_usage: Option<f64>,
    /// CWC margin `min_k (−a_k·w) / f_n` (m-like, see the module doc), when a cone is given:
    /// positive inside the contact wrench cone, negative outside.
    pub cwc_margin: Option<f64>,
}

/// The friction usage of `contact` under the measured `wrench` (world frame, any reference
/// point), and with `cwc` (its [`ContactWrenchCone`]) the CWC margin. Allocation-free. The
/// contact is loaded when `f·n ≥ min_normal_force` (N).
///
/// ```
/// use copzmp::spatial::{Point3, Pose, Vec3, Wrench};
/// use copzmp::support::{contact_usage, ContactSurface, ContactWrenchCone, FrictionPyramid};
/// let sole = ContactSurface::rectangle(Pose::identity(), 0.1, 0.05, 0.5).unwrap();
/// let cwc = ContactWrenchCone::of_contact(&sole, FrictionPyramid::Inner).unwrap();
/// // 400 N normal, 100 N sideways, at the sole centre: usage 100 / (0.5 · 400) = 0.5.
/// let w = Wrench::force_at(Vec3::new(100.0, 0.0, 400.0), Point3::origin());
/// let u = contact_usage(&sole, Some(&cwc), &w, 5.0).unwrap();
/// assert!((u.friction_usage - 0.5).abs() < 1e-12);
/// assert!(u.cwc_margin.unwrap() > 0.0);
/// ```
pub fn contact_usage(
    contact: &ContactSurface,
    cwc: Option<&ContactWrenchCone>,
    wrench: &Wrench,
    min_normal_force: f64,
) -> Result<ContactUsage, UsageError> {
    if !(crate::spatial::is_finite3(&wrench.force)
        && crate::spatial::is_finite3(&wrench.moment)
        && crate::spatial::is_finite3(&wrench.point.coords))
    {
        return Err(UsageError::NonFinite);
    }
    let pose = contact.world_from_contact;
    let origin = pose * crate::spatial::Point3::origin();
    let inv = pose.rotation.inverse();
    let f = inv * wrench.force;
    let tau = inv * wrench.moment_at(&origin);
    let fn_ = f.z;
    // `!(a >= b)` also rejects NaN.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if !(fn_ >= min_normal_force) || fn_ <= 0.0 {
        return Err(UsageError::NotLoaded {
            normal_force: fn_,
            threshold: min_normal_force,
        });
    }
    let friction_usage = friction_usage(&f, &Vec3::z(), contact.friction).unwrap_or(f64::INFINITY);
    let torsional_usage = contact.torsional_friction.map(|mu_t| {
        // Moment about the normal at the CoP: the CoP (x, y) = (−τ_y, τ_x)/f_z at the origin
        // plane; τ_n at it is τ_z − (x f_y − y f_x).
        let x = -tau.y / fn_;
        let y = tau.x / fn_;
        let tn = tau.z - (x * f.y - y * f.x);
        if tn == 0.0 {
            0.0
        } else {
            tn.abs() / (mu_t * fn_)
        }
    });
    Ok(ContactUsage {
        normal_force: fn_,
        friction_usage,
        torsional_usage,
        cwc_margin: cwc.map(|c| c.slack(&f, &tau) / fn_),
    })
}

//! ZMP support areas of frictional, non-coplanar contacts (Caron, Pham & Nakamura, "ZMP support
//! areas for multi-contact mobility under frictional constraints", IEEE T-RO 33(1), 2017), on a
//! plane of **any** orientation.
//!
//! The contact wrench cone (CWC) of the stance is the cone spanned by the generators of its
//! contacts ([`ContactSurface::wrench_generators`]): every contact wrench is `w = Σ λ_i w_i`,
//! `λ ≥ 0`. Two areas are computed, both as the linear image of a polytope in `λ`:
//!
//! - **Pendular** area ([`zmp_support_area`]), the one of the linear pendulum mode: no angular
//!   momentum change about the CoM `G`, so the contact wrench is a pure force `f` whose line
//!   passes through `G` (`Σ λ_i (p_i − G) × g_i = 0`). Its ZMP on the plane `(O, n)` is where that
//!   line meets the plane. Normalising `n·f = 1`, `Z = G − h f` with `h = n·(G − O) > 0` the CoM
//!   height above the plane: the set of feasible ZMPs is the image of the polytope
//!   `{λ ≥ 0 : Σ λ_i (p_i − G) × g_i = 0, n·Σ λ_i g_i = 1}` under the linear map `λ ↦ G − h Σ λ_i g_i`.
//!   It depends on the whole CoM position, and shrinks when friction decreases even on a flat
//!   floor (Caron et al. 2017, "pendular support area").
//! - **Full** area ([`full_zmp_support_area`]): any wrench of the CWC; its ZMP on the plane is
//!   `OZ = n × M_O / (f·n)` (eq. 20 of Sardain & Bessonnet, written for the contact wrench), which
//!   with `n·f = 1` is linear in `λ` (Caron et al. 2017, "full support area").
//!
//! Both polygons are computed by the recursive projection of Bretl & Lall ("Testing static
//! equilibrium for legged robots", IEEE T-RO 24(4), 2008): each support-function evaluation
//! `max_z d·z` is a linear program in `λ`, solved with Clarabel. Starting from a triangle, the
//! edge whose outer region is largest is probed in the direction of its outward normal until
//! every point of the true area is within [`ZmpArea::tolerance`] of the returned polygon (outer
//! bound from the support lines of the LPs, see `edge_error`). The returned vertices are LP
//! optima, points of the true area (to the LP accuracy, ~1e-8 relative): the polygon is an inner
//! approximation, never larger than the true area by more than the solver's accuracy.
//!
//! Caron's pymanoid, the only public implementation, fixes the plane horizontal; here the plane
//! is any [`Plane`] (default: the paper's virtual plane, [`default_plane`]).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

use super::contact_surface::{ContactSurface, FrictionPyramid};
use super::polygon::{
    Margin, PlaneFrame, Point2, PolygonError, SupportPolygon, Vec2, MAX_POLYGON_VERTICES,
};
use crate::balance::{virtual_plane, Undefined};
use crate::spatial::{Plane, Point3, UnitVec3, Vec3};

/// Default computing tolerance of a ZMP support area, m: 1 mm, a tenth of the repeatability of
/// a force-plate CoP (±2–5 mm) and well below the size of a sole.
pub const DEFAULT_AREA_TOLERANCE: f64 = 1e-3;

/// Upper bound on the number of wrench generators of a stance (bounds the LP's allocation):
/// 8 contacts of 16 vertices with torsional friction.
pub const MAX_GENERATORS: usize = 1024;

/// Default limit on the number of LPs of one area (the two-foot areas take 15–40).
pub const DEFAULT_MAX_LPS: usize = 200;

/// Settings of the support-area computation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZmpAreaSettings {
    /// Requested tolerance, m: every point of the true area is within it of the polygon.
    pub tolerance: f64,
    /// Friction-pyramid approximation of the Coulomb cones.
    pub pyramid: FrictionPyramid,
    /// Maximum number of LPs; when reached, the achieved tolerance is reported.
    pub max_lps: usize,
}

impl Default for ZmpAreaSettings {
    fn default() -> Self {
        Self {
            tolerance: DEFAULT_AREA_TOLERANCE,
            pyramid: FrictionPyramid::Inner,
            max_lps: DEFAULT_MAX_LPS,
        }
    }
}

/// Why a support area cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ZmpAreaError {
    /// No contact was given.
    #[error("no contact: the support area is empty")]
    NoContact,
    /// Too many wrench generators.
    #[error("{count} wrench generators, more than the maximum {max}")]
    TooManyGenerators {
        /// Generators of the stance.
        count: usize,
        /// [`MAX_GENERATORS`].
        max: usize,
    },
    /// The CoM is not strictly above the plane (pendular area).
    #[error("the CoM is {height} m above the plane: it must be strictly above it")]
    ComNotAbovePlane {
        /// Signed height, m.
        height: f64,
    },
    /// A non-finite input.
    #[error("{what} is not finite")]
    NonFinite {
        /// Which input.
        what: &'static str,
    },
    /// A tolerance that is not a positive number.
    #[error("tolerance {tolerance} m must be finite and > 0")]
    BadTolerance {
        /// The tolerance, m.
        tolerance: f64,
    },
    /// No contact force in the friction cones gives a ZMP on the plane (for the pendular area:
    /// no force line through the CoM is feasible — the stance cannot hold the CoM there).
    #[error("no feasible contact force: the support area is empty")]
    Infeasible,
    /// Feasible ZMPs go to infinity (contact forces parallel to the plane are feasible, e.g.
    /// hands on facing walls).
    #[error("the support area is unbounded on this plane")]
    Unbounded,
    /// The LP solver did not converge.
    #[error("the LP solver stopped with status {status}")]
    Solver {
        /// Clarabel's status.
        status: String,
    },
    /// The default plane could not be built.
    #[error("default plane: {0}")]
    Plane(Undefined),
    /// The result did not fit a polygon.
    #[error(transparent)]
    Polygon(#[from] PolygonError),
}

impl ZmpAreaError {
    /// A short, stable code for output status columns.
    ///
    /// ```
    /// use copzmp::support::ZmpAreaError;
    /// assert_eq!(ZmpAreaError::Infeasible.code(), "infeasible");
    /// ```
    pub fn code(&self) -> &'static str {
        match self {
            ZmpAreaError::NoContact => "no_contact",
            ZmpAreaError::TooManyGenerators { .. } => "too_many_generators",
            ZmpAreaError::ComNotAbovePlane { .. } => "com_not_above_plane",
            ZmpAreaError::NonFinite { .. } => "non_finite",
            ZmpAreaError::BadTolerance { .. } => "bad_tolerance",
            ZmpAreaError::Infeasible => "infeasible",
            ZmpAreaError::Unbounded => "unbounded",
            ZmpAreaError::Solver { .. } => "solver_failed",
            ZmpAreaError::Plane(_) => "bad_plane",
            ZmpAreaError::Polygon(_) => "polygon",
        }
    }
}

/// A ZMP support area: the polygon of feasible ZMPs on a plane, with the tolerance achieved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZmpArea {
    /// The polygon (vertices counter-clockwise about the plane normal), in its plane's frame.
    pub polygon: SupportPolygon,
    /// Achieved tolerance, m: every feasible ZMP is within this distance of `polygon` (it is
    /// ≤ the requested one unless the LP or vertex budget ran out).
    pub tolerance: f64,
    /// LPs solved.
    pub lp_count: usize,
}

impl ZmpArea {
    /// The margin of a world point (projected orthogonally on the plane) to the area, m,
    /// positive inside. See [`SupportPolygon::margin`].
    ///
    /// ```
    /// use copzmp::spatial::{Plane, Point3, Pose};
    /// use copzmp::support::{full_zmp_support_area, ContactSurface, ZmpAreaSettings};
    /// let sole = ContactSurface::rectangle(Pose::identity(), 0.1, 0.05, 0.5).unwrap();
    /// let area = full_zmp_support_area(&[sole], &Plane::horizontal(0.0), &ZmpAreaSettings::default()).unwrap();
    /// assert!((area.margin_of(&Point3::new(0.0, 0.0, 0.3)).signed_distance - 0.05).abs() < 1e-3);
    /// ```
    #[inline]
    pub fn margin_of(&self, p: &Point3) -> Margin {
        self.polygon.margin_of_world_point(p)
    }
}

/// The area and the margin of one point to it: what the trial runner stores per sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SupportMargin {
    /// The pendular ZMP support area.
    pub area: ZmpArea,
    /// Margin of the point, m, positive inside.
    pub margin: Margin,
}

impl From<Undefined> for ZmpAreaError {
    /// The default plane could not be built (the cause is in the message, not a source, so a
    /// chain prints it once).
    fn from(e: Undefined) -> Self {
        ZmpAreaError::Plane(e)
    }
}

/// The default plane of the area, Caron et al.'s and Sardain & Bessonnet's virtual plane: one
/// contact, its own plane; two contacts, the virtual plane of eqs. (25)–(26) with equal weights
/// (`α = 1/2`: the normal bisects the two, the plane contains their intersection line, or lies
/// half-way between parallel planes), see [`virtual_plane`]; more contacts, the plane through
/// the mean of the contact origins with the normalised mean normal (an extension: the paper
/// treats two).
///
/// ```
/// use copzmp::spatial::{Pose, Vec3};
/// use copzmp::support::{default_plane, ContactSurface};
/// let l = ContactSurface::rectangle(Pose::translation(0.0, 0.1, 0.0), 0.1, 0.05, 0.7).unwrap();
/// let r = ContactSurface::rectangle(Pose::translation(0.0, -0.1, 0.0), 0.1, 0.05, 0.7).unwrap();
/// let plane = default_plane(&[l, r]).unwrap();
/// assert!((plane.normal.into_inner() - Vec3::z()).norm() < 1e-12 && plane.point.z.abs() < 1e-12);
/// ```
pub fn default_plane(contacts: &[ContactSurface]) -> Result<Plane, ZmpAreaError> {
    match contacts {
        [] => Err(ZmpAreaError::NoContact),
        [c] => Ok(c.plane()),
        [a, b] => {
            let pa = a.plane();
            let pb = b.plane();
            let near = Point3::from((pa.point.coords + pb.point.coords) * 0.5);
            let (plane, _, _) = virtual_plane(&pa, &pb, 0.5, &near)?;
            Ok(plane)
        }
        many => {
            let k = many.len() as f64;
            let mut point = Vec3::zeros();
            let mut normal = Vec3::zeros();
            for c in many {
                let p = c.plane();
                point += p.point.coords / k;
                normal += p.normal.into_inner();
            }
            let norm = normal.norm();
            if norm.is_nan() || norm <= 1e-9 {
                return Err(Undefined::OpposedPlanes { norm }.into());
            }
            Ok(Plane {
                point: Point3::from(point),
                normal: UnitVec3::new_unchecked(normal / norm),
            })
        }
    }
}

/// A CoM `height` (m) above `plane`, over the mean of the contact frame origins projected on
/// it: the CoM to use when only its height is known (the pendular area depends on the whole CoM
/// position, so this fixes its in-plane position at the middle of the stance).
///
/// ```
/// use copzmp::spatial::{Plane, Pose};
/// use copzmp::support::{com_above_stance, ContactSurface};
/// let l = ContactSurface::rectangle(Pose::translation(0.1, 0.1, 0.0), 0.1, 0.05, 0.7).unwrap();
/// let r = ContactSurface::rectangle(Pose::translation(0.0, -0.1, 0.0), 0.1, 0.05, 0.7).unwrap();
/// let g = com_above_stance(&[l, r], &Plane::horizontal(0.0), 0.8).unwrap();
/// assert!((g.x - 0.05).abs() < 1e-12 && g.y.abs() < 1e-12 && (g.z - 0.8).abs() < 1e-12);
/// ```
pub fn com_above_stance(
    contacts: &[ContactSurface],
    plane: &Plane,
    height: f64,
) -> Result<Point3, ZmpAreaError> {
    if contacts.is_empty() {
        return Err(ZmpAreaError::NoContact);
    }
    if !height.is_finite() {
        return Err(ZmpAreaError::NonFinite { what: "CoM height" });
    }
    let k = contacts.len() as f64;
    let mean = contacts
        .iter()
        .map(|c| plane.project(&c.plane().point).coords / k)
        .sum::<Vec3>();
    Ok(Point3::from(mean) + plane.normal.into_inner() * height)
}

/// The pendular ZMP support area (Caron et al. 2017) of `contacts` on `plane` for the
/// CoM at `com` (m, world; strictly above the plane): the polygon of ZMPs `Z` such that a pure
/// force along `G − Z` through the CoM is a feasible contact wrench. See the module doc for the
/// LP. On coplanar contacts with enough friction it is the convex hull of the contact vertices.
///
/// ```
/// use copzmp::spatial::{Plane, Point3, Pose};
/// use copzmp::support::{zmp_support_area, ContactSurface, ZmpAreaSettings};
/// let l = ContactSurface::rectangle(Pose::translation(0.0, 0.1, 0.0), 0.1, 0.05, 10.0).unwrap();
/// let r = ContactSurface::rectangle(Pose::translation(0.0, -0.1, 0.0), 0.1, 0.05, 10.0).unwrap();
/// let settings = ZmpAreaSettings::default();
/// let area = zmp_support_area(&[l, r], &Plane::horizontal(0.0), &Point3::new(0.0, 0.0, 0.8), &settings).unwrap();
/// // High friction, flat floor: the hull of the two soles, 0.2 m × 0.3 m.
/// assert!((area.polygon.area() - 0.06).abs() < 0.06 * 0.02);
/// ```
pub fn zmp_support_area(
    contacts: &[ContactSurface],
    plane: &Plane,
    com: &Point3,
    settings: &ZmpAreaSettings,
) -> Result<ZmpArea, ZmpAreaError> {
    if !crate::spatial::is_finite3(&com.coords) {
        return Err(ZmpAreaError::NonFinite { what: "CoM" });
    }
    let frame = PlaneFrame::from_plane(plane);
    let n = plane.normal.into_inner();
    let height = plane.signed_distance(com);
    if height.is_nan() || height <= 0.0 {
        return Err(ZmpAreaError::ComNotAbovePlane { height });
    }
    let z0 = frame.to_plane(com);
    let lp = LinearMap::build(contacts, settings, 4, |g, eq, map| {
        let m = g.moment_about(com); // Σ λ (p − G) × g = 0: the force line passes through G
        eq[0] = m.x;
        eq[1] = m.y;
        eq[2] = m.z;
        eq[3] = g.force.dot(&n); // n·f = 1
        let t = frame.vector_to_plane(&g.force);
        *map = -t * height; // Z = G − h f
    })?;
    project(lp, &[0.0, 0.0, 0.0, 1.0], z0, frame, settings)
}

/// The full ZMP support area (Caron et al. 2017) of `contacts` on `plane`: ZMPs of
/// all wrenches of the contact wrench cone, with no condition on the CoM or the angular
/// momentum. On coplanar contacts it is the convex hull of the contact vertices whatever the
/// friction.
///
/// ```
/// use copzmp::spatial::{Plane, Pose};
/// use copzmp::support::{full_zmp_support_area, ContactSurface, ZmpAreaSettings};
/// let sole = ContactSurface::rectangle(Pose::identity(), 0.1, 0.05, 0.1).unwrap();
/// let area = full_zmp_support_area(&[sole], &Plane::horizontal(0.0), &ZmpAreaSettings::default()).unwrap();
/// assert!((area.polygon.area() - 0.02).abs() < 0.02 * 0.02);
/// ```
pub fn full_zmp_support_area(
    contacts: &[ContactSurface],
    plane: &Plane,
    settings: &ZmpAreaSettings,
) -> Result<ZmpArea, ZmpAreaError> {
    let frame = PlaneFrame::from_plane(plane);
    let n = plane.normal.into_inner();
    let o = plane.point;
    let lp = LinearMap::build(contacts, settings, 1, |g, eq, map| {
        eq[0] = g.force.dot(&n); // n·f = 1
        let m_o = g.moment_about(&o);
        *map = frame.vector_to_plane(&n.cross(&m_o)); // OZ = n × M_O / (n·f), eq. (20)
    })?;
    project(lp, &[1.0], Point2::origin(), frame, settings)
}

/// Per-sample entry of the trial runner: the pendular area of `contacts` on `plane` for the CoM
/// `com`, and the margin of `point` (a measured CoP or a model ZMP on that plane, m, world;
/// projected orthogonally on it) to the area, m, positive inside. Solves LPs (allocates).
///
/// ```
/// use copzmp::spatial::{Plane, Point3, Pose};
/// use copzmp::support::{zmp_support_margin, ContactSurface, ZmpAreaSettings};
/// let sole = ContactSurface::rectangle(Pose::identity(), 0.1, 0.05, 1.0).unwrap();
/// let m = zmp_support_margin(&[sole], &Plane::horizontal(0.0), &Point3::new(0.0, 0.0, 0.8),
///     &Point3::new(0.05, 0.0, 0.0), &ZmpAreaSettings::default()).unwrap();
/// assert!((m.margin.signed_distance - 0.05).abs() < 2e-3);
/// ```
pub fn zmp_support_margin(
    contacts: &[ContactSurface],
    plane: &Plane,
    com: &Point3,
    point: &Point3,
    settings: &ZmpAreaSettings,
) -> Result<SupportMargin, ZmpAreaError> {
    if !crate::spatial::is_finite3(&point.coords) {
        return Err(ZmpAreaError::NonFinite { what: "point" });
    }
    let area = zmp_support_area(contacts, plane, com, settings)?;
    Ok(SupportMargin {
        margin: area.margin_of(point),
        area,
    })
}

/// The LP data: equality rows `E λ = e` over the generator multipliers `λ ≥ 0`, and the linear
/// map `z = z0 + C λ` to plane coordinates.
struct LinearMap {
    rows: usize,
    /// `E`, column-major, `rows` entries per generator.
    eq: Vec<f64>,
    /// Columns of `C`.
    map: Vec<Vec2>,
}

impl LinearMap {
    fn build(
        contacts: &[ContactSurface],
        settings: &ZmpAreaSettings,
        rows: usize,
        mut column: impl FnMut(&super::contact_surface::WrenchGenerator, &mut [f64], &mut Vec2),
    ) -> Result<Self, ZmpAreaError> {
        if contacts.is_empty() {
            return Err(ZmpAreaError::NoContact);
        }
        if !(settings.tolerance.is_finite() && settings.tolerance > 0.0) {
            return Err(ZmpAreaError::BadTolerance {
                tolerance: settings.tolerance,
            });
        }
        let count: usize = contacts.iter().map(|c| c.generator_count()).sum();
        if count > MAX_GENERATORS {
            return Err(ZmpAreaError::TooManyGenerators {
                count,
                max: MAX_GENERATORS,
            });
        }
        let mut eq = vec![0.0; rows * count];
        let mut map = vec![Vec2::zeros(); count];
        let mut j = 0;
        for c in contacts {
            for g in c.wrench_generators(settings.pyramid) {
                column(&g, &mut eq[j * rows..(j + 1) * rows], &mut map[j]);
                j += 1;
            }
        }
        if !eq.iter().all(|v| v.is_finite()) || !map.iter().all(|v| v.iter().all(|c| c.is_finite()))
        {
            return Err(ZmpAreaError::NonFinite {
                what: "contact geometry",
            });
        }
        Ok(Self { rows, eq, map })
    }
}

/// The support function `d ↦ argmax_{z ∈ area} d·z`, one Clarabel LP per call. The solver is set
/// up once (symbolic factorisation, equilibration) and only the cost vector changes.
struct SupportFunction {
    solver: DefaultSolver<f64>,
    map: Vec<Vec2>,
    z0: Point2,
    q: Vec<f64>,
    lp_count: usize,
}

fn lp_settings() -> DefaultSettings<f64> {
    // Defaults (gap and feasibility tolerances 1e-8) except: silent; no presolve, so that the
    // cost can be updated in place; no iterative refinement of the KKT solves, which halves the
    // time of these small, well-scaled LPs (32 variables, 4 equalities for two soles) without
    // measurable loss: the tests' sampling checks hold to 1e-6 m.
    DefaultSettings {
        verbose: false,
        presolve_enable: false,
        iterative_refinement_enable: false,
        ..DefaultSettings::default()
    }
}

impl SupportFunction {
    fn new(lp: LinearMap, rhs: &[f64], z0: Point2) -> Result<Self, ZmpAreaError> {
        let n = lp.map.len();
        let m = lp.rows;
        // A = [E; −I], b = [e; 0], cones: zero (equalities), nonnegative (λ ≥ 0 as −λ + s = 0).
        let mut colptr = Vec::with_capacity(n + 1);
        let mut rowval = Vec::with_capacity(n * (m + 1));
        let mut nzval = Vec::with_capacity(n * (m + 1));
        colptr.push(0);
        for j in 0..n {
            for r in 0..m {
                rowval.push(r);
                nzval.push(lp.eq[j * m + r]);
            }
            rowval.push(m + j);
            nzval.push(-1.0);
            colptr.push(rowval.len());
        }
        let a = CscMatrix::new(m + n, n, colptr, rowval, nzval);
        let p = CscMatrix::zeros((n, n));
        let mut b = vec![0.0; m + n];
        b[..m].copy_from_slice(rhs);
        let cones = [
            SupportedConeT::ZeroConeT(m),
            SupportedConeT::NonnegativeConeT(n),
        ];
        let q = vec![0.0; n];
        let solver = DefaultSolver::new(&p, &q, &a, &b, &cones, lp_settings()).map_err(|e| {
            ZmpAreaError::Solver {
                status: e.to_string(),
            }
        })?;
        Ok(Self {
            solver,
            map: lp.map,
            z0,
            q,
            lp_count: 0,
        })
    }

    /// The point of the area farthest along `d` (plane coordinates).
    fn support(&mut self, d: &Vec2) -> Result<Point2, ZmpAreaError> {
        for (qj, cj) in self.q.iter_mut().zip(&self.map) {
            *qj = -cj.dot(d); // minimise −d·(C λ)
        }
        self.solver
            .update_q(&self.q)
            .map_err(|e| ZmpAreaError::Solver {
                status: e.to_string(),
            })?;
        self.solver.solve();
        self.lp_count += 1;
        match self.solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                return Err(ZmpAreaError::Infeasible)
            }
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
                return Err(ZmpAreaError::Unbounded)
            }
            other => {
                return Err(ZmpAreaError::Solver {
                    status: format!("{other:?}"),
                })
            }
        }
        let mut z = self.z0;
        for (x, cj) in self.solver.solution.x.iter().zip(&self.map) {
            z += cj * x.max(0.0);
        }
        if !(z.x.is_finite() && z.y.is_finite()) {
            return Err(ZmpAreaError::Solver {
                status: "non-finite solution".into(),
            });
        }
        Ok(z)
    }
}

/// A vertex of the inner polygon with the first and last LP directions that returned it (both
/// are support directions at it).
#[derive(Debug, Clone, Copy)]
struct Vertex {
    p: Point2,
    d_first: Vec2,
    d_last: Vec2,
}

/// Keeps `x` with `n·x ≤ c` (Sutherland–Hodgman, one half-plane). Fixed capacity 8.
fn clip(poly: &[Point2], n: &Vec2, c: f64, out: &mut [Point2; 8]) -> usize {
    let mut k = 0;
    for i in 0..poly.len() {
        let a = poly[i];
        let b = poly[(i + 1) % poly.len()];
        let fa = n.dot(&a.coords) - c;
        let fb = n.dot(&b.coords) - c;
        if fa <= 0.0 && k < 8 {
            out[k] = a;
            k += 1;
        }
        if (fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0) {
            let t = fa / (fa - fb);
            if k < 8 {
                out[k] = a + (b - a) * t;
                k += 1;
            }
        }
    }
    k
}

fn distance_to_segment(q: &Point2, a: &Point2, b: &Point2) -> f64 {
    let ab = b - a;
    let l2 = ab.norm_squared();
    if l2 == 0.0 {
        return (q - a).norm();
    }
    let t = ((q - a).dot(&ab) / l2).clamp(0.0, 1.0);
    (q - (a + ab * t)).norm()
}

/// Bound on how far the true area extends beyond the inner edge `ab`: the largest distance to
/// the segment of the outer region `{x beyond ab, d_a·(x − a) ≤ 0, d_b·(x − b) ≤ 0,
/// d_e·(x − a) ≤ cut}`, where `d_a`, `d_b` are support directions at `a`, `b` and `cut` the gain of
/// the LP along the edge normal `d_e` (a valid support line). The region contains every point of
/// the true area beyond the edge line.
fn edge_error(a: &Vertex, b: &Vertex, d_e: &Vec2, cut: f64) -> f64 {
    let ab = b.p - a.p;
    let len = ab.norm();
    if len == 0.0 {
        return cut.max(0.0);
    }
    let t = ab / len;
    // Half-width of the clipping strip: far beyond any bounded wedge (an unbounded one, at a
    // vertex sharper than ~0.1°, reports an error of about `far`).
    let far = 1e3 * (len + if cut.is_finite() { cut.max(0.0) } else { len }) + 1.0;
    let h = cut.clamp(0.0, far);
    if h == 0.0 {
        return 0.0;
    }
    let quad = [
        a.p - t * far,
        b.p + t * far,
        b.p + t * far + d_e * h,
        a.p - t * far + d_e * h,
    ];
    let mut tmp = [Point2::origin(); 8];
    let mut out = [Point2::origin(); 8];
    let k = clip(&quad, &a.d_last, a.d_last.dot(&a.p.coords), &mut tmp);
    let k = clip(&tmp[..k], &b.d_first, b.d_first.dot(&b.p.coords), &mut out);
    out[..k]
        .iter()
        .map(|q| distance_to_segment(q, &a.p, &b.p))
        .fold(0.0, f64::max)
}

/// Bretl & Lall's recursive projection (IEEE T-RO 24(4), 2008) of the LP's feasible set on the
/// plane, to the requested tolerance.
fn project(
    lp: LinearMap,
    rhs: &[f64],
    z0: Point2,
    frame: PlaneFrame,
    settings: &ZmpAreaSettings,
) -> Result<ZmpArea, ZmpAreaError> {
    let tol = settings.tolerance;
    // Points closer than this are one vertex (LP optima of nearby directions at one vertex
    // differ by the solver's accuracy).
    let merge = (tol * 1e-2).max(1e-9);
    let max_lps = settings.max_lps.max(3);
    let mut sf = SupportFunction::new(lp, rhs, z0)?;

    let mut verts: Vec<Vertex> = Vec::with_capacity(MAX_POLYGON_VERTICES);
    for k in 0..3 {
        let angle = k as f64 * 2.0 * core::f64::consts::PI / 3.0;
        let d = Vec2::new(angle.cos(), angle.sin());
        let p = sf.support(&d)?;
        match verts.last_mut() {
            Some(last) if (last.p - p).norm() <= merge => last.d_last = d,
            _ => verts.push(Vertex {
                p,
                d_first: d,
                d_last: d,
            }),
        }
    }
    if verts.len() > 1 && (verts[0].p - verts[verts.len() - 1].p).norm() <= merge {
        let last = verts.pop().unwrap_or(verts[0]);
        verts[0].d_first = last.d_first;
    }
    // error[i]: None while edge i → i+1 is unprobed, else its bound.
    let mut error: Vec<Option<f64>> = vec![None; verts.len()];
    if verts.len() == 1 {
        // Three support lines 120° apart through one point: the area is that point.
        error[0] = Some(0.0);
    }
    while let Some(i) = error.iter().position(|e| e.is_none()) {
        let j = (i + 1) % verts.len();
        let (a, b) = (verts[i], verts[j]);
        let ab = b.p - a.p;
        let len = ab.norm();
        if len <= merge {
            error[i] = Some(len);
            continue;
        }
        let d_e = Vec2::new(ab.y, -ab.x) / len; // outward normal, counter-clockwise polygon
        if sf.lp_count >= max_lps {
            // Budget spent: bound the edge by its support wedge alone.
            error[i] = Some(edge_error(&a, &b, &d_e, f64::INFINITY));
            continue;
        }
        let v = sf.support(&d_e)?;
        let gain = d_e.dot(&(v - a.p));
        let err = edge_error(&a, &b, &d_e, gain);
        let distinct = (v - a.p).norm() > merge && (v - b.p).norm() > merge;
        if distinct && (gain > tol || err > tol) && verts.len() < MAX_POLYGON_VERTICES {
            verts.insert(
                i + 1,
                Vertex {
                    p: v,
                    d_first: d_e,
                    d_last: d_e,
                },
            );
            error[i] = None;
            error.insert(i + 1, None);
        } else {
            if (v - a.p).norm() <= merge {
                verts[i].d_last = d_e;
            }
            if (v - b.p).norm() <= merge {
                verts[j].d_first = d_e;
            }
            error[i] = Some(err);
        }
    }
    let achieved = error.iter().flatten().fold(0.0, |m: f64, e| m.max(*e));
    let points: Vec<Point2> = verts.iter().map(|v| v.p).collect();
    let polygon = SupportPolygon::from_plane_points(&frame, &points)?;
    Ok(ZmpArea {
        polygon,
        tolerance: achieved,
        lp_count: sf.lp_count,
    })
}

//! Uneven terrain (Section IV): the pseudo-CoP-ZMP on a virtual plane (eqs. 25–33), Honda's
//! time-weighted virtual ZMP (eqs. 23–24) for comparison, and stairs (eqs. 34–35).

use super::cop::finite_cop;
use super::{center_of_pressure, CenterOfPressure, Undefined};
use crate::spatial::{is_finite3, Line, Plane, Point3, UnitVec3, Vec3, Wrench};

/// Angle between two contact normals (rad) below which the planes are reported as parallel
/// (stairs, eqs. 34–35, [`TerrainCase::Parallel`], no intersection line) instead of intersecting
/// (eqs. 25–29). At 1e-4 rad the intersection line of a 0.2 m step is 2 km away and carries no
/// useful information. The virtual plane itself is computed by one formula valid on both sides
/// (see [`virtual_plane`]), so the pseudo-CoP-ZMP does not jump at this tolerance (a first version
/// used the weighted height on one side and the line on the other and jumped by ~`gap·angle²`,
/// 7e-9 m; `tests/terrain.rs` now bounds the jump by 1e-12 m).
pub const PARALLEL_PLANES_TOLERANCE_RAD: f64 = 1e-4;

/// `sin(PARALLEL_PLANES_TOLERANCE_RAD)` by its Taylor series `x − x³/6` (the next term, x⁵/120,
/// is 1e-22: below f64 resolution at 1e-4).
const SIN_PARALLEL_PLANES_TOLERANCE: f64 = PARALLEL_PLANES_TOLERANCE_RAD
    - PARALLEL_PLANES_TOLERANCE_RAD * PARALLEL_PLANES_TOLERANCE_RAD * PARALLEL_PLANES_TOLERANCE_RAD
        / 6.0;

/// Two parallel planes closer than this (m) are the same plane: one CoP (eq. 13). 1 µm is far
/// below any floor or force-plate levelling error and far above roundoff at lab scales (1e5 m ×
/// 1e-16). The virtual plane is placed at the weighted height in both cases, so crossing this
/// tolerance moves nothing.
pub const COPLANAR_DISTANCE_TOLERANCE: f64 = 1e-6;

/// One contact of a two-contact stance: the contact wrench on the walker and the plane it acts on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneContact {
    /// Contact wrench on the walker, N and N·m, world frame, about any point.
    pub wrench: Wrench,
    /// Contact plane, normal toward the foot.
    pub plane: Plane,
}

/// Which geometry a two-plane stance has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TerrainCase {
    /// Both contacts on one plane: the ordinary CoP (eq. 13).
    Coplanar,
    /// Parallel planes at different heights (stairs, eqs. 34–35).
    Parallel,
    /// Planes meeting along a line (eqs. 25–29).
    Intersecting,
}

impl TerrainCase {
    /// A short, stable name for output files.
    ///
    /// ```
    /// use copzmp::balance::TerrainCase;
    /// assert_eq!(TerrainCase::Parallel.code(), "parallel");
    /// ```
    pub fn code(&self) -> &'static str {
        match self {
            TerrainCase::Coplanar => "coplanar",
            TerrainCase::Parallel => "parallel",
            TerrainCase::Intersecting => "intersecting",
        }
    }
}

/// The pseudo-CoP-ZMP `C` of a two-plane stance and its virtual plane `Π`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PseudoCopZmp {
    /// The total contact wrench's CoP on the virtual plane (its moment there is normal to `Π`).
    pub cop: CenterOfPressure,
    /// Weights `(α1, α2)` of the two normals (eq. 30; eq. 26/35 uses the pressure forces).
    pub weights: [f64; 2],
    /// Which geometry was used.
    pub case: TerrainCase,
    /// The intersection line `(O, u)` of `Π1` and `Π2` (eq. 25), for intersecting planes.
    pub intersection: Option<Line>,
}

/// Honda's virtual ZMP (eqs. 23–24) and how far it is from the CoP-ZMP condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VirtualZmpHonda {
    /// `C = (1 − h) C1 + h C2`, m (eq. 23).
    pub point: Point3,
    /// `n ∝ (1 − h) n1 + h n2`, normalised (eq. 24).
    pub normal: UnitVec3,
    /// The weight `h ∈ [0, 1]`.
    pub h: f64,
    /// Angle between the contact moment at `C` and `n`, rad: the violation of the CoP-ZMP
    /// condition (zero for a true CoP), see [`moment_normal_angle`].
    pub violation_angle: f64,
}

/// Eq. (31): `OC = OA3 u + A3C v`, the coordinates of a point of the virtual plane along the
/// intersection line `u` and across it `v = n × u`, from the line's point `O`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VirtualPlaneDecomposition {
    /// `OA3`, m, along `u`.
    pub along: f64,
    /// `A3C`, m, along `v`.
    pub across: f64,
    /// `u`, the direction of the intersection line (eq. 25).
    pub u: UnitVec3,
    /// `v = n × u`, in the plane and perpendicular to the line.
    pub v: UnitVec3,
}

/// The angle (rad, in `[0, π/2]`) between the moment of `w` at `point` and the line of `normal`:
/// `atan2(|M × n|, |M·n|)`. Zero at a CoP or ZMP (eqs. 7, 10); the paper's test that Honda's
/// point is not one (Section IV-A). A zero moment counts as parallel (angle 0); a moment at
/// roundoff level (a frictionless contact has no free moment, so `M_C ≈ 0` at its CoP) gives a
/// meaningless angle: then compare [`super::tipping_moment`] with `|R|` × a length instead.
/// A non-finite input gives NaN (this function has no error channel; the balance functions that
/// call it check their inputs first).
///
/// ```
/// use copzmp::balance::moment_normal_angle;
/// use copzmp::spatial::{Point3, Vec3, Wrench};
/// let w = Wrench::new(Vec3::z(), Vec3::new(1.0, 0.0, 1.0), Point3::origin());
/// let a = moment_normal_angle(&w, &Point3::origin(), &Vec3::z());
/// assert!((a - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
/// ```
#[inline]
pub fn moment_normal_angle(w: &Wrench, point: &Point3, normal: &Vec3) -> f64 {
    let n_norm = normal.norm();
    if n_norm == 0.0 {
        return 0.0;
    }
    angle_to_unit_normal(&w.moment_at(point), &(normal / n_norm))
}

/// `atan2(|M × n|, |M·n|)` for a unit `n` (0 for a zero moment), without normalising anything.
#[inline]
fn angle_to_unit_normal(m: &Vec3, n: &Vec3) -> f64 {
    if *m == Vec3::zeros() {
        return 0.0;
    }
    crate::spatial::math::atan2(m.cross(n).norm(), m.dot(n).abs())
}

/// Eqs. (25)–(26), and (30) for general weights: the virtual plane `Π` of a two-plane stance.
/// For intersecting planes it contains their intersection line `(O, u)` (eq. 25) and has the
/// normal `n ∝ α1 n1 + α2 n2`; for parallel planes (stairs) it is parallel to them at the
/// weighted height `α1 h1 + α2 h2`, the plane of the point of eq. (34); for coincident planes it is
/// that plane. One formula covers the three cases, `n·X = (α1 n1·P1 + α2 n2·P2)/|α1 n1 + α2 n2|`
/// (see `docs/theory.md`), so the plane is continuous across [`PARALLEL_PLANES_TOLERANCE_RAD`].
/// `near` (m) is a point of the data: the plane's point is its projection and the line's point
/// the point of the line closest to it (precision far from the world origin).
///
/// ```
/// use copzmp::balance::{virtual_plane, TerrainCase};
/// use copzmp::spatial::{Plane, Point3, Vec3};
/// let floor = Plane::horizontal(0.0);
/// let slope = Plane::new(Point3::new(0.5, 0.0, 0.0), Vec3::new(-0.2, 0.0, 1.0)).unwrap();
/// let (pi, case, line) = virtual_plane(&floor, &slope, 0.5, &Point3::new(0.5, 0.0, 0.0)).unwrap();
/// assert_eq!(case, TerrainCase::Intersecting);
/// let u = line.unwrap().direction;
/// assert!(pi.normal.dot(&u).abs() < 1e-12);
/// ```
#[inline]
pub fn virtual_plane(
    plane1: &Plane,
    plane2: &Plane,
    alpha2: f64,
    near: &Point3,
) -> Result<(Plane, TerrainCase, Option<Line>), Undefined> {
    if !(0.0..=1.0).contains(&alpha2) {
        return Err(Undefined::WeightOutOfRange { alpha: alpha2 });
    }
    if !near.coords.iter().all(|c| c.is_finite()) {
        return Err(Undefined::NonFinite {
            what: "reference point",
        });
    }
    if !(plane1.is_valid() && plane2.is_valid()) {
        return Err(Undefined::NonFinite {
            what: "contact plane (non-finite, or normal not unit)",
        });
    }
    let alpha1 = 1.0 - alpha2;
    let n1 = plane1.normal.into_inner();
    let n2 = plane2.normal.into_inner();
    let weighted = n1 * alpha1 + n2 * alpha2; // eq. (26)/(30) before normalisation
                                              // The angle between unit normals compared with the tolerance without an `atan2`:
                                              // angle < tol ⟺ |n1 × n2| < sin(tol) and n1·n2 > 0 (and > π − tol with n1·n2 < 0).
    let n1_x_n2 = n1.cross(&n2);
    let sin_angle = n1_x_n2.norm();
    let cos_angle = n1.dot(&n2);
    let nearly_parallel = sin_angle < SIN_PARALLEL_PLANES_TOLERANCE;
    if nearly_parallel && cos_angle < 0.0 {
        return Err(Undefined::OpposedPlanes {
            norm: weighted.norm(),
        });
    }
    let norm = weighted.norm();
    if !(norm > 1e-9) {
        return Err(Undefined::OpposedPlanes { norm });
    }
    let n = UnitVec3::new_unchecked(weighted / norm);
    // One formula for every case. A point X of the line Π1 ∩ Π2 satisfies n_i·X = n_i·P_i, so
    // every such X satisfies n·X = (α1 n1·P1 + α2 n2·P2)/|α1 n1 + α2 n2|: that is the virtual
    // plane through the line (eq. 25) with normal n (eq. 26/30). For parallel planes (n1 = n2)
    // the same expression is the plane at the weighted height α1 h1 + α2 h2 of eq. (34). Written
    // relative to `near` (e_i = n_i·(P_i − near)) it keeps precision far from the world origin
    // and does not depend on the line, which recedes to infinity as the planes become parallel:
    // the result is continuous across `PARALLEL_PLANES_TOLERANCE_RAD` and
    // `COPLANAR_DISTANCE_TOLERANCE`, which only choose the reported case and line.
    let e1 = (plane1.point - near).dot(&n1);
    let e2 = (plane2.point - near).dot(&n2);
    let offset = (alpha1 * e1 + alpha2 * e2) / norm;
    let plane = Plane {
        point: near + n.into_inner() * offset,
        normal: n,
    };
    if !plane.is_finite() {
        return Err(Undefined::NonFinite {
            what: "virtual plane (overflow)",
        });
    }
    if nearly_parallel {
        let gap = e2 - e1; // distance between the (nearly) parallel planes at `near`
        let case = if gap.abs() < COPLANAR_DISTANCE_TOLERANCE {
            TerrainCase::Coplanar
        } else {
            TerrainCase::Parallel
        };
        return Ok((plane, case, None));
    }
    // Eq. (25), as in `Plane::intersection_line` but reusing n1 × n2 and e_i computed above: the
    // point X = near + a n1 + b n2 of the line closest to `near`, with n_i·(X − near) = e_i.
    let u = n1_x_n2 / sin_angle;
    let det = sin_angle * sin_angle; // = 1 − (n1·n2)², without cancellation
    let a = (e1 - cos_angle * e2) / det;
    let b = (e2 - cos_angle * e1) / det;
    let line_point = near + n1 * a + n2 * b;
    if !(is_finite3(&line_point.coords) && is_finite3(&u)) {
        return Err(Undefined::NonFinite {
            what: "intersection line (overflow)",
        });
    }
    let line = Line {
        point: line_point,
        direction: UnitVec3::new_unchecked(u),
    };
    Ok((plane, TerrainCase::Intersecting, Some(line)))
}

/// Pressure weights of eqs. (26) and (35): `α_i = R_i^p / (R_1^p + R_2^p)`, with
/// `R_i^p = max(R_i·n_i, 0)`. Returns `(α2, R_1^p + R_2^p)`.
#[inline]
fn pressure_weight(c1: &PlaneContact, c2: &PlaneContact) -> (f64, f64) {
    let r1 = c1.wrench.force.dot(&c1.plane.normal).max(0.0);
    let r2 = c2.wrench.force.dot(&c2.plane.normal).max(0.0);
    let total = r1 + r2;
    if total > 0.0 {
        (r2 / total, total)
    } else {
        (0.5, total)
    }
}

#[inline]
fn data_point(c1: &PlaneContact, c2: &PlaneContact) -> Point3 {
    let a = c1.plane.project(&c1.wrench.point);
    let b = c2.plane.project(&c2.wrench.point);
    Point3::from((a.coords + b.coords) * 0.5)
}

/// Eqs. (25)–(29): the paper's pseudo-CoP-ZMP. The virtual plane contains the intersection line
/// of `Π1` and `Π2` (eq. 25) with the pressure-weighted normal (eq. 26); `C` is where the total
/// contact wrench (eqs. 28–29) has its moment normal to it (eq. 27). Parallel planes use the
/// stairs plane of eqs. (34)–(35), coincident planes the ordinary CoP.
///
/// `min_normal_force` (N) applies to the total normal force on the virtual plane; a foot whose
/// own normal force is ≤ 0 gets weight 0.
///
/// ```
/// use copzmp::balance::{pseudo_cop_zmp, PlaneContact, moment_normal_angle};
/// use copzmp::spatial::{Plane, Point3, Vec3, Wrench};
/// let floor = Plane::horizontal(0.0);
/// let slope = Plane::new(Point3::new(0.0, -0.1, 0.0), Vec3::new(0.0, 0.3, 1.0)).unwrap();
/// // Each foot: a pressure force and a 2 N·m free (yaw) moment about its own normal, at its CoP.
/// let n2 = slope.normal.into_inner();
/// let left = PlaneContact { wrench: Wrench::new(Vec3::new(0.0, 0.0, 300.0), Vec3::new(0.0, 0.0, 2.0), Point3::new(0.0, 0.1, 0.0)), plane: floor };
/// let right = PlaneContact { wrench: Wrench::new(n2 * 200.0, n2 * 2.0, Point3::new(0.0, -0.2, -0.03)), plane: slope };
/// let c = pseudo_cop_zmp(&left, &right, 5.0).unwrap();
/// let total = left.wrench.plus(&right.wrench);
/// // Eq. (27): the total contact moment at C is along the virtual normal.
/// assert!(moment_normal_angle(&total, &c.cop.point, &c.cop.plane.normal) < 1e-9);
/// assert!((c.weights[1] - 0.4).abs() < 1e-12); // eq. (26): 200 N of 500 N
/// ```
pub fn pseudo_cop_zmp(
    c1: &PlaneContact,
    c2: &PlaneContact,
    min_normal_force: f64,
) -> Result<PseudoCopZmp, Undefined> {
    let (alpha2, _) = pressure_weight(c1, c2);
    pseudo_cop_zmp_weighted(c1, c2, alpha2, min_normal_force)
}

/// Eqs. (27)–(30): the pseudo-CoP-ZMP on the virtual plane of normal `n ∝ α1 n1 + α2 n2`
/// (eq. 30, normalised), `α1 = 1 − α2`, for any weight `α2 ∈ [0, 1]`.
///
/// ```
/// use copzmp::balance::{pseudo_cop_zmp_weighted, PlaneContact};
/// use copzmp::spatial::{Plane, Point3, Vec3, Wrench};
/// let floor = Plane::horizontal(0.0);
/// let a = PlaneContact { wrench: Wrench::force_at(Vec3::new(0.0, 0.0, 100.0), Point3::new(0.0, 0.1, 0.0)), plane: floor };
/// let b = PlaneContact { wrench: Wrench::force_at(Vec3::new(0.0, 0.0, 100.0), Point3::new(0.0, -0.1, 0.0)), plane: floor };
/// let c = pseudo_cop_zmp_weighted(&a, &b, 0.3, 5.0).unwrap();
/// assert!(c.cop.point.y.abs() < 1e-12); // coplanar: the weights do not matter
/// ```
#[inline]
pub fn pseudo_cop_zmp_weighted(
    c1: &PlaneContact,
    c2: &PlaneContact,
    alpha2: f64,
    min_normal_force: f64,
) -> Result<PseudoCopZmp, Undefined> {
    if !(c1.wrench.is_finite() && c2.wrench.is_finite()) {
        return Err(Undefined::NonFinite {
            what: "contact wrench",
        });
    }
    let near = data_point(c1, c2);
    let (plane, case, intersection) = virtual_plane(&c1.plane, &c2.plane, alpha2, &near)?;
    let o = plane.project(&near);
    let total = c1.wrench.at(o).plus(&c2.wrench); // eqs. (28)–(29)
    let cop = center_of_pressure(&total, &plane, min_normal_force)?; // eq. (27)
    Ok(PseudoCopZmp {
        cop,
        weights: [1.0 - alpha2, alpha2],
        case,
        intersection,
    })
}

/// Eqs. (34)–(35), stairs: for parallel planes, `C = α1 C1 + α2 C2` with the pressure weights,
/// from the two local CoPs. A foot whose normal force is below `min_normal_force` gets weight 0;
/// with both below, or with a total normal force below the threshold, the point is undefined.
/// The returned plane is parallel to the treads through `C`.
///
/// **Friction caveat.** With no tangential (friction) force on either foot this point is exactly
/// [`pseudo_cop_zmp`]'s on parallel planes, and the contact moment there is normal to the treads.
/// With friction, the height difference `Δh` between the treads gives the friction forces a
/// tangential moment at `C` (about `Δh·|R^f|`), which [`pseudo_cop_zmp`] accounts for (its point is
/// where the total contact wrench's moment is normal, eq. 27) and this formula does not: the two
/// differ by about `Δh·|R^f|/R^p`, and the result's [`CenterOfPressure::wrench`] then omits that
/// tangential moment. The paper's "whatever the weight factors" (Section IV-C) also needs care: on
/// a virtual plane parallel to the treads, eq. (27) respects the CoP-ZMP condition for any height
/// (any weights), but the point `α1 C1 + α2 C2` does so only with the pressure weights (35).
/// The weight of a foot jumps from 0 to `threshold/(R1^p + R2^p)` when its force crosses the
/// threshold, so the point jumps by that fraction of `|C1C2|`: use [`pseudo_cop_zmp`] (continuous
/// in the forces) for time series.
///
/// ```
/// use copzmp::balance::{stairs_cop_zmp, PlaneContact};
/// use copzmp::spatial::{Plane, Point3, Vec3, Wrench};
/// let low = PlaneContact { wrench: Wrench::force_at(Vec3::new(0.0, 0.0, 300.0), Point3::new(0.0, 0.0, 0.0)), plane: Plane::horizontal(0.0) };
/// let high = PlaneContact { wrench: Wrench::force_at(Vec3::new(0.0, 0.0, 100.0), Point3::new(0.3, 0.0, 0.15)), plane: Plane::horizontal(0.15) };
/// let c = stairs_cop_zmp(&low, &high, 5.0).unwrap();
/// assert!((c.cop.point - Point3::new(0.075, 0.0, 0.0375)).norm() < 1e-12);
/// ```
pub fn stairs_cop_zmp(
    c1: &PlaneContact,
    c2: &PlaneContact,
    min_normal_force: f64,
) -> Result<PseudoCopZmp, Undefined> {
    if !(c1.wrench.is_finite() && c2.wrench.is_finite()) {
        return Err(Undefined::NonFinite {
            what: "contact wrench",
        });
    }
    if !(c1.plane.is_valid() && c2.plane.is_valid()) {
        return Err(Undefined::NonFinite {
            what: "contact plane (non-finite, or normal not unit)",
        });
    }
    let cop1 = center_of_pressure(&c1.wrench, &c1.plane, min_normal_force);
    let cop2 = center_of_pressure(&c2.wrench, &c2.plane, min_normal_force);
    let (point, alpha2) = match (&cop1, &cop2) {
        (Ok(a), Ok(b)) => {
            let alpha2 = b.normal_force / (a.normal_force + b.normal_force); // eq. (35)
            (
                Point3::from(a.point.coords * (1.0 - alpha2) + b.point.coords * alpha2),
                alpha2,
            ) // eq. (34)
        }
        (Ok(a), Err(_)) => (a.point, 0.0),
        (Err(_), Ok(b)) => (b.point, 1.0),
        (Err(e), Err(_)) => return Err(*e),
    };
    let weighted =
        c1.plane.normal.into_inner() * (1.0 - alpha2) + c2.plane.normal.into_inner() * alpha2;
    let norm = weighted.norm();
    if !(norm > 1e-9) {
        return Err(Undefined::OpposedPlanes { norm });
    }
    let n = UnitVec3::new_unchecked(weighted / norm);
    let plane = Plane { point, normal: n };
    let total = c1.wrench.at(point).plus(&c2.wrench);
    let r_n = total.force.dot(&n);
    if !(r_n >= min_normal_force) || r_n <= 0.0 {
        // One foot above the threshold, the other pulling harder: no net support.
        return Err(Undefined::NoNormalForce {
            normal_force: r_n,
            threshold: min_normal_force,
        });
    }
    let cop = finite_cop(CenterOfPressure {
        point,
        normal_force: r_n,
        friction_force: total.force - n.into_inner() * r_n,
        free_moment: total.moment.dot(&n),
        plane,
    })?;
    Ok(PseudoCopZmp {
        cop,
        weights: [1.0 - alpha2, alpha2],
        case: TerrainCase::Parallel,
        intersection: None,
    })
}

/// Eqs. (23)–(24): Honda's virtual ZMP, `OC = (1 − h) OC1 + h OC2` and
/// `n ∝ (1 − h) n1 + h n2`, from the two local CoPs and a weight `h ∈ [0, 1]` that grows with time
/// over the double support (`h = (t − t_start)/(t_end − t_start)`, see
/// [`VirtualZmpHonda::weight_from_time`]). Both feet must be loaded. The result carries the
/// angle by which the contact moment at that point leaves the normal: the paper shows it is not
/// zero in general (Section IV-A).
///
/// ```
/// use copzmp::balance::{virtual_zmp_honda, PlaneContact};
/// use copzmp::spatial::{Plane, Point3, Vec3, Wrench};
/// let floor = Plane::horizontal(0.0);
/// let a = PlaneContact { wrench: Wrench::force_at(Vec3::new(0.0, 0.0, 100.0), Point3::new(0.0, 0.1, 0.0)), plane: floor };
/// let b = PlaneContact { wrench: Wrench::force_at(Vec3::new(0.0, 0.0, 300.0), Point3::new(0.0, -0.1, 0.0)), plane: floor };
/// let v = virtual_zmp_honda(&a, &b, 0.5, 5.0).unwrap();
/// assert!(v.point.y.abs() < 1e-12 && v.violation_angle > 1.0); // the true CoP is at y = -0.05
/// ```
pub fn virtual_zmp_honda(
    c1: &PlaneContact,
    c2: &PlaneContact,
    h: f64,
    min_normal_force: f64,
) -> Result<VirtualZmpHonda, Undefined> {
    if !(0.0..=1.0).contains(&h) {
        return Err(Undefined::WeightOutOfRange { alpha: h });
    }
    let cop1 = center_of_pressure(&c1.wrench, &c1.plane, min_normal_force)?;
    let cop2 = center_of_pressure(&c2.wrench, &c2.plane, min_normal_force)?;
    let point = Point3::from(cop1.point.coords * (1.0 - h) + cop2.point.coords * h); // eq. (23)
    let weighted = c1.plane.normal.into_inner() * (1.0 - h) + c2.plane.normal.into_inner() * h; // eq. (24)
    let norm = weighted.norm();
    if !(norm > 1e-9) {
        return Err(Undefined::OpposedPlanes { norm });
    }
    let normal = UnitVec3::new_unchecked(weighted / norm);
    let total = c1.wrench.at(point).plus(&c2.wrench); // its moment is about `point`
    let violation_angle = angle_to_unit_normal(&total.moment, &normal);
    if !(is_finite3(&point.coords) && violation_angle.is_finite()) {
        return Err(Undefined::NonFinite {
            what: "result (overflow)",
        });
    }
    Ok(VirtualZmpHonda {
        point,
        normal,
        h,
        violation_angle,
    })
}

impl VirtualZmpHonda {
    /// Honda's weight `h = (t − t_start) / (t_end − t_start)`, clamped to `[0, 1]`
    /// (0 when the interval is empty or not finite).
    ///
    /// ```
    /// use copzmp::balance::VirtualZmpHonda;
    /// assert_eq!(VirtualZmpHonda::weight_from_time(1.5, 1.0, 2.0), 0.5);
    /// assert_eq!(VirtualZmpHonda::weight_from_time(3.0, 1.0, 2.0), 1.0);
    /// ```
    pub fn weight_from_time(t: f64, t_start: f64, t_end: f64) -> f64 {
        let span = t_end - t_start;
        if !(span > 0.0) || !t.is_finite() {
            return 0.0;
        }
        ((t - t_start) / span).clamp(0.0, 1.0)
    }
}

/// Eq. (31): decompose `OC = OA3 u + A3C v` for a point `c` of the virtual plane, with `O` and `u`
/// the intersection line (eq. 25) and `v = n × u` (`n` the virtual normal). See
/// `docs/theory.md` for the derivation of Appendix III, which is missing from our copy of the
/// paper. The same call with a real plane's normal `n_i` gives `OA_i` and `A_iC_i` of a local
/// CoP `C_i`. `normal` must be perpendicular to the line (as every plane through it is); if it is
/// (nearly) parallel to the line, `v` is an arbitrary unit vector perpendicular to `u`.
///
/// ```
/// use copzmp::balance::decompose_on_virtual_plane;
/// use copzmp::spatial::{Line, Point3, UnitVec3, Vec3};
/// let line = Line::new(Point3::origin(), Vec3::x()).unwrap();
/// let d = decompose_on_virtual_plane(&Point3::new(0.2, 0.3, 0.0), &line, &UnitVec3::new_normalize(Vec3::z()));
/// assert!((d.along - 0.2).abs() < 1e-12 && (d.across - 0.3).abs() < 1e-12);
/// ```
pub fn decompose_on_virtual_plane(
    c: &Point3,
    line: &Line,
    normal: &UnitVec3,
) -> VirtualPlaneDecomposition {
    let u = line.direction;
    let nu = normal.cross(&u);
    let v = if nu.norm() > 1e-12 {
        UnitVec3::new_normalize(nu)
    } else {
        // Degenerate input: any direction perpendicular to u (never NaN).
        let helper = if u.x.abs() < 0.9 {
            Vec3::x()
        } else {
            Vec3::y()
        };
        UnitVec3::new_normalize(u.cross(&helper))
    };
    let oc = c - line.point;
    VirtualPlaneDecomposition {
        along: oc.dot(&u),
        across: oc.dot(&v),
        u,
        v,
    }
}

/// A moment smaller than this lever arm times the force (m) is rounding noise: 1 nm, far below any
/// foot dimension and ~1e7 ulps of metre-scale coordinates. Below it the direction of the moment
/// means nothing, and the violation angle is reported as 0.
pub const MOMENT_NOISE_LENGTH: f64 = 1e-9;

/// The angle by which the moment of `w` at `point` leaves `normal` ([`moment_normal_angle`]),
/// 0 when the moment is rounding noise (see [`MOMENT_NOISE_LENGTH`]).
///
/// ```
/// use copzmp::balance::violation_angle;
/// use copzmp::spatial::{Point3, Vec3, Wrench};
/// let w = Wrench::force_at(Vec3::new(0.0, 0.0, 100.0), Point3::new(0.1, 0.0, 0.0));
/// assert_eq!(violation_angle(&w, &Point3::new(0.1, 0.0, 0.0), &Vec3::z()), 0.0);
/// assert!((violation_angle(&w, &Point3::origin(), &Vec3::z()) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
pub fn violation_angle(w: &Wrench, point: &Point3, normal: &Vec3) -> f64 {
    if w.moment_at(point).norm() <= MOMENT_NOISE_LENGTH * w.force.norm() {
        0.0
    } else {
        moment_normal_angle(w, point, normal)
    }
}

//! Strategies, random generators and geometric helpers shared by the integration tests.
//! Each test binary uses a subset, hence the `dead_code` allowance.
#![allow(dead_code)]

use copzmp::spatial::{Plane, Point3, UnitVec3, Vec3, Wrench};
use proptest::prelude::*;

/// Relative roundoff budget for a few dozen f64 operations: ~1000 × ε (ε = 2.2e-16). Absolute
/// tolerances in the tests are this × the natural scale of the quantity (|R|·L for a moment).
pub const REL_TOL: f64 = 1e-12;

/// The same point (m) computed by two routes, or a computed point's distance to its own plane:
/// coordinates of lab scale (≤ 10 m) carry ~1e-15 m of roundoff; 1e-10 m leaves a 1e5 margin and
/// is still far below anything physical (a sensor resolves ~1e-4 m).
pub const POINT_M: f64 = 1e-10;

/// A unit vector or an angle (rad) computed by two routes: ~1e-16 roundoff per operation.
pub const DIRECTION: f64 = 1e-12;

/// A derived force (N), moment (N·m) or length (m) whose inputs reach ~1e3 N, ~1e3 N·m or
/// ~1e2 m (far axes, far intersection lines): 1e-12 relative of that, as an absolute bound.
pub const RESIDUAL: f64 = 1e-9;

/// Two numbers that differ by more than this count as "different" in the tests that count how
/// often a formula fails (eq. 21 on slopes, eqs. 32–33): 1e3 × [`RESIDUAL`], so roundoff never
/// counts as a difference, and far below the mm–cm effects being detected.
pub const DIFFERENT: f64 = 1e-6;

/// A coordinate in metres, lab scale (a few metres around the local origin).
pub fn coord() -> impl Strategy<Value = f64> {
    -2.0..2.0f64
}

/// A 3-vector with components in `[-s, s]`.
pub fn vec3(s: f64) -> impl Strategy<Value = Vec3> {
    (-s..s, -s..s, -s..s).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

/// A point in a 4 m cube around the origin.
pub fn point() -> impl Strategy<Value = Point3> {
    (coord(), coord(), coord()).prop_map(|(x, y, z)| Point3::new(x, y, z))
}

/// A unit vector within `max_tilt` rad of `+z` (a walkable ground normal).
pub fn normal_within(max_tilt: f64) -> impl Strategy<Value = UnitVec3> {
    (0.0..max_tilt, 0.0..core::f64::consts::TAU).prop_map(|(tilt, az)| tilted_normal(tilt, az))
}

/// The unit vector at `tilt` rad from `+z`, toward azimuth `az`.
pub fn tilted_normal(tilt: f64, az: f64) -> UnitVec3 {
    UnitVec3::new_normalize(Vec3::new(
        tilt.sin() * az.cos(),
        tilt.sin() * az.sin(),
        tilt.cos(),
    ))
}

/// A plane through a lab-scale point with a normal within `max_tilt` of `+z`.
pub fn plane(max_tilt: f64) -> impl Strategy<Value = Plane> {
    (point(), normal_within(max_tilt)).prop_map(|(point, normal)| Plane { point, normal })
}

/// Two unit vectors `(e1, e2)` spanning the plane, with `e1 × e2 = n`.
pub fn plane_basis(n: &UnitVec3) -> (Vec3, Vec3) {
    let helper = if n.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    let e1 = n.cross(&helper).normalize();
    let e2 = n.cross(&e1);
    (e1, e2)
}

/// 2-D coordinates of `p` in the plane's basis, from the plane's point.
pub fn to_plane_2d(plane: &Plane, p: &Point3) -> [f64; 2] {
    let (e1, e2) = plane_basis(&plane.normal);
    let d = p - plane.point;
    [d.dot(&e1), d.dot(&e2)]
}

/// The point of the plane at 2-D coordinates `xy`.
pub fn from_plane_2d(plane: &Plane, xy: [f64; 2]) -> Point3 {
    let (e1, e2) = plane_basis(&plane.normal);
    plane.point + e1 * xy[0] + e2 * xy[1]
}

/// A contact wrench acting at a point `c` of `plane`: normal force `normal_force` (N), a
/// tangential force `friction` (N, its normal part removed) and a free moment `free_moment`
/// (N·m) about the normal, then referred to `reference`.
pub fn contact_at(
    plane: &Plane,
    c: &Point3,
    normal_force: f64,
    friction: &Vec3,
    free_moment: f64,
    reference: Point3,
) -> Wrench {
    let n = plane.normal.into_inner();
    let f_t = friction - n * friction.dot(&n);
    Wrench::new(n * normal_force + f_t, n * free_moment, *c).at(reference)
}

/// Cross product of `ob` and `oa` in 2-D (positive: counter-clockwise turn o → a → b).
fn cross2(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Convex hull of 2-D points (Andrew's monotone chain), counter-clockwise, no repeated end.
pub fn convex_hull(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut pts = points.to_vec();
    pts.sort_by(|a, b| a.partial_cmp(b).expect("finite test points"));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross2(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// Signed distance (m) from `p` to the boundary of the convex polygon `hull`
/// (counter-clockwise): ≥ 0 inside, < 0 outside. For a degenerate hull (a segment or a point)
/// the distance to it is returned negated, so "inside within tolerance" reads the same way.
pub fn inside_margin(hull: &[[f64; 2]], p: [f64; 2]) -> f64 {
    if hull.len() < 3 {
        let d = match hull {
            [a] => ((p[0] - a[0]).powi(2) + (p[1] - a[1]).powi(2)).sqrt(),
            [a, b] => segment_distance(*a, *b, p),
            _ => f64::INFINITY,
        };
        return -d;
    }
    let mut margin = f64::INFINITY;
    for i in 0..hull.len() {
        let a = hull[i];
        let b = hull[(i + 1) % hull.len()];
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        margin = margin.min(cross2(a, b, p) / len);
    }
    margin
}

fn segment_distance(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1]];
    let ap = [p[0] - a[0], p[1] - a[1]];
    let t = ((ap[0] * ab[0] + ap[1] * ab[1]) / (ab[0] * ab[0] + ab[1] * ab[1])).clamp(0.0, 1.0);
    ((ap[0] - t * ab[0]).powi(2) + (ap[1] - t * ab[1]).powi(2)).sqrt()
}

/// The tests that count a *fraction* of random cases (proptest shrinks failures of a property; a
/// fraction is not a property of one case) draw from the library's seeded SplitMix64 generator.
#[allow(unused_imports)] // not every test binary that includes this module draws random cases
pub use copzmp::model::sample::SampleRng;

/// One rigid body of a random multibody system, with its motion at one instant (world frame).
#[derive(Debug, Clone, Copy)]
pub struct Body {
    /// Mass, kg.
    pub mass: f64,
    /// CoM, m.
    pub com: Point3,
    /// CoM acceleration, m/s².
    pub com_acceleration: Vec3,
    /// Rotational inertia about the CoM, world axes, kg·m² (symmetric positive definite).
    pub inertia: nalgebra::Matrix3<f64>,
    /// Angular velocity, rad/s.
    pub angular_velocity: Vec3,
    /// Angular acceleration, rad/s².
    pub angular_acceleration: Vec3,
}

impl Body {
    /// Euler: `Ḣ_Gi = I α + ω × I ω`, N·m.
    pub fn angular_momentum_rate(&self) -> Vec3 {
        self.inertia * self.angular_acceleration
            + self
                .angular_velocity
                .cross(&(self.inertia * self.angular_velocity))
    }
}

/// A random body: 0.5–20 kg, CoM 0.2–1.6 m above the origin's horizontal plane, accelerations up
/// to 5 m/s² and 20 rad/s², angular velocity up to 5 rad/s.
pub fn body() -> impl Strategy<Value = Body> {
    (
        0.5..20.0f64,
        (coord(), coord(), 0.2..1.6f64),
        vec3(5.0),
        (vec3(0.6), vec3(0.6), vec3(0.6)),
        vec3(5.0),
        vec3(20.0),
    )
        .prop_map(|(mass, (x, y, z), a, (r0, r1, r2), w, alpha)| {
            let a_mat = nalgebra::Matrix3::from_columns(&[r0, r1, r2]);
            Body {
                mass,
                com: Point3::new(x, y, z),
                com_acceleration: a,
                inertia: a_mat * a_mat.transpose() + nalgebra::Matrix3::identity() * 0.01,
                angular_velocity: w,
                angular_acceleration: alpha,
            }
        })
}

/// Whole-body quantities of a system of bodies: `(m, G, a_G, Ḣ_G)` with
/// `Ḣ_G = Σ (Ḣ_Gi + GG_i × m_i a_i)` (the velocity terms cancel, see `docs/theory.md`).
pub fn whole_body(bodies: &[Body]) -> (f64, Point3, Vec3, Vec3) {
    let m: f64 = bodies.iter().map(|b| b.mass).sum();
    let g = bodies
        .iter()
        .fold(Vec3::zeros(), |a, b| a + b.com.coords * b.mass)
        / m;
    let a_g = bodies
        .iter()
        .fold(Vec3::zeros(), |a, b| a + b.com_acceleration * b.mass)
        / m;
    let h_dot = bodies.iter().fold(Vec3::zeros(), |acc, b| {
        acc + b.angular_momentum_rate() + (b.com.coords - g).cross(&(b.com_acceleration * b.mass))
    });
    (m, Point3::from(g), a_g, h_dot)
}

/// The contact wrench that satisfies Newton–Euler (eqs. 14–15) for the system, about `q`,
/// computed body by body (independently of [`whole_body`]):
/// `R^c = Σ m_i (a_i − g)`, `M^c_Q = Σ [Ḣ_Gi + QG_i × m_i (a_i − g)]`.
pub fn newton_euler_contact(bodies: &[Body], gravity: &Vec3, q: Point3) -> Wrench {
    let mut f = Vec3::zeros();
    let mut m = Vec3::zeros();
    for b in bodies {
        let net = (b.com_acceleration - gravity) * b.mass;
        f += net;
        m += b.angular_momentum_rate() + (b.com - q).cross(&net);
    }
    Wrench::new(f, m, q)
}

//! The per-sample pipeline: the CoP of each loaded contact; the net CoP when all loaded contacts
//! lie on one plane, otherwise the paper's pseudo-CoP-ZMP (eqs. 25–35) with Honda's virtual ZMP
//! (eqs. 23–24) beside it and the angle by which each violates the CoP-ZMP condition; the model
//! ZMP on the same (virtual) plane (eq. 20); their distance and the Newton–Euler residuals
//! (eqs. 18, 22); the support margins (polygon, exact pendular ZMP support area), the capture
//! point and its margins, and the friction usage and CWC margin of each loaded contact.
//!
//! [`Pipeline`] is immutable (built once per trial); [`Pipeline::sample`] writes the per-contact
//! results into a caller's buffer and returns a fixed-size [`SampleResult`]: no allocation per
//! sample.

use super::phase::{double_support_intervals, DoubleSupport, Phase};
use super::sources::{Recording, Workspace};
use super::Status;
use crate::balance::{
    capture_point, center_of_pressure, coincidence, moment_normal_angle, pseudo_cop_zmp,
    virtual_plane, virtual_zmp_honda, zero_moment_point, PlaneContact, TerrainCase,
    VirtualZmpHonda,
};
use crate::spatial::{Plane, Point3, Pose, Vec3, Wrench};
use crate::support::{
    friction_usage, zmp_support_area, ContactSurface, ContactWrenchCone, FrictionPyramid,
    PendularAreaSolver, PlaneFrame, Point2, SupportPolygon, ZmpArea, ZmpAreaError, ZmpAreaSettings,
    MAX_CONTACT_VERTICES,
};

/// The per-contact part of a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactResult {
    /// Normal force on the contact's own surface, `R·n`, N (may be below the threshold or
    /// negative); [`Status::MissingData`] when its row has a missing value.
    pub normal_force: Result<f64, Status>,
    /// Eq. (13): the contact's own CoP on its surface, m, world.
    pub cop: Result<Point3, Status>,
    /// Whether the contact is loaded (its CoP is defined).
    pub loaded: bool,
    /// `|f_t| / (μ f_n)` on the contact's surface plane, circular Coulomb cone
    /// (`support::friction_usage`): > 1 slips. [`Status::NotRequested`] when the pipeline has no
    /// friction ([`Pipeline::with_friction`]), [`Status::NoFriction`] for a contact without one,
    /// the CoP's status when unloaded.
    pub friction_usage: Result<f64, Status>,
    /// Signed margin of the measured wrench to the contact's wrench cone (face representation in
    /// the sole frame, inner pyramid; `support::ContactWrenchCone::slack` over the normal force),
    /// positive inside. [`Status::NotApplicable`] when the cone has no faces (a point or segment
    /// footprint, zero friction, more than `MAX_CWC_GENERATORS` generators).
    pub cwc_margin: Result<f64, Status>,
}

impl ContactResult {
    /// A contact with no data yet (used to size buffers).
    pub const EMPTY: ContactResult = ContactResult {
        normal_force: Err(Status::MissingData),
        cop: Err(Status::MissingData),
        loaded: false,
        friction_usage: Err(Status::NotRequested),
        cwc_margin: Err(Status::NotRequested),
    };
}

/// Which geometry the loaded contacts of a sample have.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Terrain {
    /// No loaded contact.
    None,
    /// All loaded contacts on one plane: the net CoP (eq. 13 with eqs. 28–29).
    OnePlane,
    /// Two parallel planes (stairs): the pseudo-CoP-ZMP on the plane of eq. (34).
    Parallel,
    /// Two intersecting planes: the pseudo-CoP-ZMP on the virtual plane (eqs. 25–27).
    Intersecting,
    /// More than two planes: no pseudo-CoP-ZMP.
    ManyPlanes,
}

impl Terrain {
    /// The code written in the output.
    pub fn code(&self) -> &'static str {
        match self {
            Terrain::None => "none",
            Terrain::OnePlane => "one_plane",
            Terrain::Parallel => "parallel",
            Terrain::Intersecting => "intersecting",
            Terrain::ManyPlanes => "many_planes",
        }
    }
}

/// The net contact point of a sample: the CoP (one plane) or the pseudo-CoP-ZMP (two planes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NetCop {
    /// The point, m, world.
    pub point: Point3,
    /// Total normal force on the (virtual) plane, N.
    pub normal_force: f64,
    /// Angle between the total contact moment at the point and the plane normal, rad
    /// ([`moment_normal_angle`]): zero for a true CoP (eq. 7), up to rounding.
    pub violation_angle: f64,
}

/// CoP–ZMP agreement of a sample (eqs. 18, 22).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Agreement {
    /// `|CD|`, m.
    pub distance: f64,
    /// `R^c + R^gi`, N.
    pub force_residual: Vec3,
    /// `M^c_C + M^gi_C`, N·m.
    pub moment_residual: Vec3,
}

/// Everything computed for one sample (fixed size).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleResult {
    /// Sample index.
    pub index: usize,
    /// Time, s.
    pub time: f64,
    /// Loaded contacts: bit `i` set when contact `i` is loaded.
    pub loaded: u64,
    /// Support phase.
    pub phase: Phase,
    /// Geometry of the loaded contacts.
    pub terrain: Terrain,
    /// The plane of the CoP and ZMP: the contacts' plane, the virtual plane, or (flight, many
    /// planes) the last plane used.
    pub plane: Plane,
    /// Net CoP or pseudo-CoP-ZMP.
    pub cop: Result<NetCop, Status>,
    /// Honda's virtual ZMP (two-plane stances only).
    pub honda: Result<VirtualZmpHonda, Status>,
    /// Eq. (20): the model ZMP on [`SampleResult::plane`].
    pub zmp: Result<Point3, Status>,
    /// CoP–ZMP distance and residuals.
    pub agreement: Result<Agreement, Status>,
    /// Signed distance of the CoP to the edge of the support polygon, m (> 0 inside).
    pub margin: Result<f64, Status>,
    /// Signed distance of the model ZMP to the edge of the pendular ZMP support area (Caron et
    /// al. 2017, with friction), m (> 0 inside); see [`Pipeline::zmp_area_margin`].
    pub zmp_area_margin: Result<f64, Status>,
    /// The instantaneous capture point (DCM `ξ = c + ċ/ω`, `ω = √(g/h)`, `h` the CoM height
    /// above [`SampleResult::plane`]) projected on that plane, m, world
    /// ([`crate::balance::capture_point`]).
    pub dcm: Result<Point3, Status>,
    /// Signed distance of the capture point to the edge of the support polygon, m (> 0 inside).
    pub dcm_margin: Result<f64, Status>,
    /// Signed distance of the capture point to the edge of the pendular ZMP support area, m.
    pub dcm_area_margin: Result<f64, Status>,
}

/// The immutable per-trial part of the pipeline: the contacts' planes and the threshold.
#[derive(Debug, Clone, PartialEq)]
pub struct Pipeline {
    /// Compute the ZMP support-area margin in [`Pipeline::run`].
    zmp_area: Option<Vec<Option<f64>>>,
    /// Per contact, with [`Pipeline::with_friction`]: its frictional surface in its own frame
    /// and the faces of its wrench cone, or why there is none. Empty without friction.
    surfaces: Vec<Result<ContactModel, Status>>,
    /// Coulomb coefficient of each contact ([`Pipeline::with_friction`]).
    friction: Vec<Option<f64>>,
    /// Gravity, m/s², world (for the capture point).
    gravity: Vec3,
    planes: Vec<Plane>,
    /// Footprint polygon of each contact, sole frame (z = 0), m; empty when not given.
    footprints: Vec<Vec<[f64; 2]>>,
    /// For each contact, the lowest index of a contact on the same plane.
    plane_group: Vec<usize>,
    min_normal_force: f64,
}

/// A contact with friction: its surface (footprint, friction; pose set per sample) and its
/// wrench cone's faces (or why they are missing).
#[derive(Debug, Clone, PartialEq)]
struct ContactModel {
    surface: ContactSurface,
    cone: Option<ContactWrenchCone>,
}

/// One plane's share of a sample: the total wrench of its loaded contacts.
#[derive(Clone, Copy)]
struct Group {
    id: usize,
    wrench: Wrench,
    contacts: u64,
}

impl Pipeline {
    /// A pipeline for contacts standing on `planes` (one per contact), with the minimal normal
    /// force `min_normal_force` (N) of a loaded contact and of a defined CoP or ZMP. Without
    /// footprints (see [`Pipeline::with_footprints`]) the margin is [`Status::NoFootprint`].
    ///
    /// ```
    /// use copzmp::analysis::Pipeline;
    /// use copzmp::spatial::Plane;
    /// let p = Pipeline::new(vec![Plane::horizontal(0.0), Plane::horizontal(0.0)], 5.0);
    /// assert_eq!(p.contacts(), 2);
    /// ```
    pub fn new(planes: Vec<Plane>, min_normal_force: f64) -> Self {
        let k = planes.len();
        Self::with_footprints(planes, vec![Vec::new(); k], min_normal_force)
    }

    /// [`Pipeline::new`] with the footprint polygon of each contact (sole frame, z = 0, m; an
    /// empty one for a contact without), for the support polygon and the margin.
    ///
    /// ```
    /// use copzmp::analysis::Pipeline;
    /// use copzmp::spatial::Plane;
    /// let square = vec![[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]];
    /// let p = Pipeline::with_footprints(vec![Plane::horizontal(0.0)], vec![square], 5.0);
    /// assert_eq!(p.contacts(), 1);
    /// ```
    pub fn with_footprints(
        planes: Vec<Plane>,
        footprints: Vec<Vec<[f64; 2]>>,
        min_normal_force: f64,
    ) -> Self {
        let mut plane_group = Vec::with_capacity(planes.len());
        for (i, p) in planes.iter().enumerate() {
            let group = planes[..i]
                .iter()
                .position(|q| same_plane(p, q))
                .unwrap_or(i);
            plane_group.push(group);
        }
        Self {
            zmp_area: None,
            surfaces: Vec::new(),
            friction: Vec::new(),
            gravity: crate::balance::STANDARD_GRAVITY,
            planes,
            footprints,
            plane_group,
            min_normal_force,
        }
    }

    /// The same pipeline computing, in [`Pipeline::run`], the margin of the ZMP to the pendular
    /// ZMP support area with the friction coefficient of each contact (`None`: no friction given,
    /// the margin is [`Status::NoFriction`] while that contact is loaded). Solves LPs per sample.
    ///
    /// ```
    /// use copzmp::analysis::Pipeline;
    /// use copzmp::spatial::Plane;
    /// let p = Pipeline::new(vec![Plane::horizontal(0.0)], 5.0).with_zmp_area(vec![Some(0.8)]);
    /// assert_eq!(p.contacts(), 1);
    /// ```
    pub fn with_zmp_area(mut self, friction: Vec<Option<f64>>) -> Self {
        self = self.with_friction(friction.clone());
        self.zmp_area = Some(friction);
        self
    }

    /// The same pipeline with the Coulomb coefficient of each contact (`None`: none given), for
    /// the friction usage and the CWC margin of each loaded contact (the ZMP support area is
    /// [`Pipeline::with_zmp_area`]). Builds each contact's wrench cone once.
    ///
    /// ```
    /// use copzmp::analysis::Pipeline;
    /// use copzmp::spatial::Plane;
    /// let square = vec![[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]];
    /// let p = Pipeline::with_footprints(vec![Plane::horizontal(0.0)], vec![square], 5.0)
    ///     .with_friction(vec![Some(0.8)]);
    /// assert_eq!(p.contacts(), 1);
    /// ```
    pub fn with_friction(mut self, friction: Vec<Option<f64>>) -> Self {
        self.friction = friction.clone();
        self.surfaces = (0..self.planes.len())
            .map(|i| {
                let mu = friction
                    .get(i)
                    .copied()
                    .flatten()
                    .ok_or(Status::NoFriction)?;
                let footprint = self.footprints.get(i).filter(|f| !f.is_empty());
                let footprint = footprint.ok_or(Status::NoFootprint)?;
                if footprint.len() > MAX_CONTACT_VERTICES {
                    return Err(Status::AreaFailed);
                }
                let mut v = [Point2::origin(); MAX_CONTACT_VERTICES];
                for (d, s) in v.iter_mut().zip(footprint) {
                    *d = Point2::new(s[0], s[1]);
                }
                let surface = ContactSurface::polygon(Pose::identity(), &v[..footprint.len()], mu)
                    .map_err(|_| Status::AreaFailed)?;
                let cone = ContactWrenchCone::of_contact(&surface, FrictionPyramid::Inner).ok();
                Ok(ContactModel { surface, cone })
            })
            .collect();
        self
    }

    /// The same pipeline with gravity `gravity` (m/s², world; default
    /// [`crate::balance::STANDARD_GRAVITY`]), for the capture point's `ω = √(|g|/h)`.
    ///
    /// ```
    /// use copzmp::analysis::Pipeline;
    /// use copzmp::spatial::{Plane, Vec3};
    /// let p = Pipeline::new(vec![Plane::horizontal(0.0)], 5.0).with_gravity(Vec3::new(0.0, 0.0, -1.62));
    /// assert_eq!(p.contacts(), 1);
    /// ```
    pub fn with_gravity(mut self, gravity: Vec3) -> Self {
        self.gravity = gravity;
        self
    }

    /// Number of contacts.
    pub fn contacts(&self) -> usize {
        self.planes.len()
    }

    /// Eq. (13): the state of contact `i` given its wrench (world frame, any reference point).
    ///
    /// ```
    /// use copzmp::analysis::Pipeline;
    /// use copzmp::spatial::{Plane, Point3, Vec3, Wrench};
    /// let p = Pipeline::new(vec![Plane::horizontal(0.0)], 5.0);
    /// let w = Wrench::force_at(Vec3::new(0.0, 0.0, 100.0), Point3::new(0.1, 0.0, 0.0)).at(Point3::origin());
    /// let c = p.contact(0, &Ok(w));
    /// assert!(c.loaded && (c.cop.unwrap().x - 0.1).abs() < 1e-12);
    /// ```
    #[inline]
    pub fn contact(&self, i: usize, wrench: &Result<Wrench, Status>) -> ContactResult {
        let w = match wrench {
            Ok(w) => w,
            Err(s) => {
                return ContactResult {
                    normal_force: Err(*s),
                    cop: Err(*s),
                    loaded: false,
                    ..ContactResult::EMPTY
                }
            }
        };
        let plane = &self.planes[i];
        let normal_force = w.force.dot(&plane.normal);
        match center_of_pressure(w, plane, self.min_normal_force) {
            Ok(c) => ContactResult {
                normal_force: Ok(normal_force),
                cop: Ok(c.point),
                loaded: true,
                ..ContactResult::EMPTY
            },
            Err(e) => ContactResult {
                normal_force: if normal_force.is_finite() {
                    Ok(normal_force)
                } else {
                    Err(Status::NonFinite)
                },
                cop: Err(e.into()),
                loaded: false,
                ..ContactResult::EMPTY
            },
        }
    }

    /// The friction usage and CWC margin of contact `i` (see [`ContactResult`]) under its wrench
    /// `w`, with its sole pose `sole` when known. Allocation-free.
    #[inline]
    fn usage(
        &self,
        i: usize,
        w: &Result<Wrench, Status>,
        c: &ContactResult,
        sole: Option<Pose>,
    ) -> (Result<f64, Status>, Result<f64, Status>) {
        let Some(model) = self.surfaces.get(i) else {
            return (Err(Status::NotRequested), Err(Status::NotRequested));
        };
        let (Ok(w), true) = (w, c.loaded) else {
            let s = c.cop.err().unwrap_or(Status::NoContact);
            return (Err(s), Err(s));
        };
        let model = match model {
            Ok(m) => m,
            Err(Status::NoFootprint) => {
                // The usage needs only the surface normal and μ.
                let mu = self.zmp_area_friction_of(i);
                let usage = match mu {
                    Some(mu) => friction_usage(&w.force, &self.planes[i].normal, mu)
                        .ok_or(Status::NonFinite),
                    None => Err(Status::NoFriction),
                };
                return (usage, Err(Status::NoFootprint));
            }
            Err(s) => return (Err(*s), Err(*s)),
        };
        let usage = friction_usage(&w.force, &self.planes[i].normal, model.surface.friction)
            .ok_or(Status::NonFinite);
        let cwc = match (&model.cone, sole) {
            (None, _) => Err(Status::NotApplicable),
            (_, None) => Err(Status::NoFootprint),
            (Some(cone), Some(sole)) => {
                let inv = sole.rotation.inverse();
                let origin = Point3::from(sole.translation.vector);
                let f = inv * w.force;
                let m = inv * w.moment_at(&origin);
                let margin = cone.slack(&f, &m) / f.z;
                if f.z > 0.0 && margin.is_finite() {
                    Ok(margin)
                } else {
                    Err(Status::NoContact)
                }
            }
        };
        (usage, cwc)
    }

    fn zmp_area_friction_of(&self, i: usize) -> Option<f64> {
        self.friction.get(i).copied().flatten()
    }

    /// One sample: from the contact wrenches (`wrenches[i]` for contact `i`, world frame, any
    /// reference point), the gravito-inertial wrench and the double-support interval the sample
    /// belongs to (for Honda's weight), fills `contacts` (one per contact) and returns the
    /// sample's result. `reference_plane` is the plane used when no contact is loaded; it is
    /// updated to the plane of each sample with contacts. `soles[i]` is `world_from_sole` of
    /// contact `i` when known (for the support polygon of the footprints).
    ///
    /// ```
    /// use copzmp::analysis::{pipeline::ContactResult, Phase, Pipeline, Terrain};
    /// use copzmp::balance::{gravito_inertial_wrench, STANDARD_GRAVITY};
    /// use copzmp::spatial::{Plane, Point3, Vec3, Wrench};
    /// let p = Pipeline::new(vec![Plane::horizontal(0.0), Plane::horizontal(0.0)], 5.0);
    /// let left = Wrench::force_at(Vec3::new(0.0, 0.0, 300.0), Point3::new(0.0, 0.1, 0.0));
    /// let right = Wrench::force_at(Vec3::new(0.0, 0.0, 100.0), Point3::new(0.0, -0.1, 0.0));
    /// let gi = gravito_inertial_wrench(400.0 / 9.81, Point3::new(0.0, 0.05, 0.9), Vec3::zeros(), Vec3::zeros(), STANDARD_GRAVITY);
    /// let mut contacts = [ContactResult::EMPTY; 2];
    /// let mut reference = Plane::horizontal(0.0);
    /// let s = p.sample(0, 0.0, &[Ok(left), Ok(right)], &Ok(gi), &[None, None], None, &mut contacts, &mut reference);
    /// assert_eq!((s.phase, s.terrain), (Phase::Double, Terrain::OnePlane));
    /// assert!((s.cop.unwrap().point.y - 0.05).abs() < 1e-12);
    /// assert!(s.agreement.unwrap().distance < 1e-9);
    /// ```
    #[allow(clippy::too_many_arguments)]
    pub fn sample(
        &self,
        index: usize,
        time: f64,
        wrenches: &[Result<Wrench, Status>],
        gravito_inertial: &Result<Wrench, Status>,
        soles: &[Option<Pose>],
        double_support: Option<&DoubleSupport>,
        contacts: &mut [ContactResult],
        reference_plane: &mut Plane,
    ) -> SampleResult {
        let mut loaded = 0u64;
        let mut groups = [None::<Group>; 2];
        let mut many_planes = false;
        let mut missing = false;
        // Every contact with data, loaded or not, for the Newton–Euler residuals (a foot below
        // the threshold still carries its few newtons).
        let mut all: Option<Wrench> = None;
        for (i, (w, out)) in wrenches.iter().zip(contacts.iter_mut()).enumerate() {
            *out = self.contact(i, w);
            let (usage, cwc) = self.usage(i, w, out, soles.get(i).copied().flatten());
            out.friction_usage = usage;
            out.cwc_margin = cwc;
            if matches!(w, Err(Status::MissingData)) {
                missing = true;
            }
            if let Ok(w) = w {
                all = Some(match all {
                    Some(a) => a.plus(w),
                    None => *w,
                });
            }
            let (Ok(w), Ok(cop)) = (w, out.cop) else {
                continue;
            };
            loaded |= 1 << i;
            let id = self.plane_group[i];
            let slot = groups.iter_mut().find(|g| g.is_none_or(|g| g.id == id));
            match slot {
                Some(Some(g)) => {
                    g.wrench = g.wrench.plus(w);
                    g.contacts |= 1 << i;
                }
                Some(empty) => {
                    *empty = Some(Group {
                        id,
                        wrench: w.at(cop), // a reference point near the data, for precision
                        contacts: 1 << i,
                    })
                }
                None => many_planes = true,
            }
        }
        let phase = Phase::of_mask(loaded);
        let not_applicable = Err(Status::NotApplicable);
        let (terrain, plane, total, cop, honda) = match (groups, many_planes) {
            (_, true) => (
                Terrain::ManyPlanes,
                *reference_plane,
                None,
                Err(Status::TooManyPlanes),
                not_applicable,
            ),
            ([None, _], false) => (
                Terrain::None,
                *reference_plane,
                None,
                // A missing row can hide a loaded contact: say so rather than "flight".
                Err(if missing {
                    Status::MissingData
                } else {
                    Status::Flight
                }),
                not_applicable,
            ),
            ([Some(g), None], false) => {
                let plane = self.planes[g.id];
                let cop = self.net_cop(&g.wrench, &plane);
                (
                    Terrain::OnePlane,
                    plane,
                    Some(g.wrench),
                    cop,
                    not_applicable,
                )
            }
            ([Some(a), Some(b)], false) => {
                // Honda's foot 2 is the one the weight goes to (h: 0 → 1).
                let (g1, g2) = match double_support {
                    Some(ds) if a.contacts & (1 << ds.leading) != 0 => (b, a),
                    _ => (a, b),
                };
                let c1 = PlaneContact {
                    wrench: g1.wrench,
                    plane: self.planes[g1.id],
                };
                let c2 = PlaneContact {
                    wrench: g2.wrench,
                    plane: self.planes[g2.id],
                };
                let total = g1.wrench.plus(&g2.wrench);
                let honda = match double_support {
                    Some(ds) => {
                        let h = VirtualZmpHonda::weight_from_time(time, ds.t_start, ds.t_end);
                        virtual_zmp_honda(&c1, &c2, h, self.min_normal_force).map_err(Status::from)
                    }
                    None => Err(Status::NotApplicable),
                };
                match pseudo_cop_zmp(&c1, &c2, self.min_normal_force) {
                    Ok(ps) => {
                        let plane = ps.cop.plane;
                        let terrain = match ps.case {
                            TerrainCase::Coplanar => Terrain::OnePlane,
                            TerrainCase::Parallel => Terrain::Parallel,
                            TerrainCase::Intersecting => Terrain::Intersecting,
                        };
                        let cop = Ok(NetCop {
                            point: ps.cop.point,
                            normal_force: ps.cop.normal_force,
                            violation_angle: violation_angle(&total, &ps.cop.point, &plane.normal),
                        });
                        (terrain, plane, Some(total), cop, honda)
                    }
                    Err(e) => (
                        Terrain::Intersecting,
                        *reference_plane,
                        None,
                        Err(e.into()),
                        honda,
                    ),
                }
            }
        };
        if terrain != Terrain::None && terrain != Terrain::ManyPlanes {
            *reference_plane = plane;
        }
        let zmp = match gravito_inertial {
            Ok(gi) => zero_moment_point(gi, &plane, self.min_normal_force)
                .map(|z| z.point)
                .map_err(Status::from),
            Err(s) => Err(*s),
        };
        let agreement = match (&cop, &zmp, total, gravito_inertial) {
            (Ok(_), Ok(_), Some(total), Ok(gi)) => {
                coincidence(&total, gi, &plane, self.min_normal_force)
                    .map(|c| {
                        // Eqs. (18), (22) with every contact: R^c + R^gi, M^c_C + M^gi_C.
                        let all = all.unwrap_or(total);
                        let at = c.cop.point;
                        Agreement {
                            distance: c.distance,
                            force_residual: all.force + gi.force,
                            moment_residual: all.moment_at(&at) + gi.moment_at(&at),
                        }
                    })
                    .map_err(Status::from)
            }
            (Err(s), _, _, _) | (_, Err(s), _, _) => Err(*s),
            (_, _, _, Err(s)) => Err(*s),
            _ => Err(Status::NotApplicable),
        };
        let margin = match &cop {
            Ok(c) => self.margin(loaded, soles, &plane, &c.point),
            Err(s) => Err(*s),
        };
        SampleResult {
            index,
            time,
            loaded,
            phase,
            terrain,
            plane,
            cop,
            honda,
            zmp,
            agreement,
            margin,
            zmp_area_margin: Err(Status::NotRequested),
            dcm: Err(Status::NotRequested),
            dcm_margin: Err(Status::NotRequested),
            dcm_area_margin: Err(Status::NotRequested),
        }
    }

    /// The capture point of sample `s` (on its plane) and its margin to the support polygon
    /// ([`SampleResult::dcm`], [`SampleResult::dcm_margin`]), from the CoM of
    /// `gravito_inertial` (its reference point) and the CoM velocity. Allocation-free.
    pub fn capture_point(
        &self,
        s: &SampleResult,
        soles: &[Option<Pose>],
        gravito_inertial: &Result<Wrench, Status>,
        com_velocity: &Result<Vec3, Status>,
    ) -> (Result<Point3, Status>, Result<f64, Status>) {
        let dcm = match (gravito_inertial, com_velocity) {
            (Ok(gi), Ok(v)) => capture_point(&gi.point, v, &s.plane, &self.gravity)
                .map(|c| c.point)
                .map_err(Status::from),
            (Err(e), _) | (_, Err(e)) => Err(*e),
        };
        let margin = match (&dcm, s.loaded) {
            (Err(e), _) => Err(*e),
            (Ok(_), 0) => Err(Status::Flight),
            (Ok(p), loaded) => self.margin(loaded, soles, &s.plane, p),
        };
        (dcm, margin)
    }

    /// The exact pendular ZMP support area of the sample's loaded contacts on its plane for the
    /// CoM of `gravito_inertial` ([`PendularAreaSolver`], allocation-free with `solver` and
    /// `stance` of capacity ≥ the contacts). Falls back to the LP reference
    /// ([`zmp_support_area`], allocates) if the simplex reports a numerical failure.
    fn exact_area(
        &self,
        solver: &mut PendularAreaSolver,
        stance: &mut Vec<ContactSurface>,
        s: &SampleResult,
        soles: &[Option<Pose>],
        gravito_inertial: &Result<Wrench, Status>,
    ) -> Result<ZmpArea, Status> {
        let com = (*gravito_inertial)?.point;
        stance.clear();
        for i in (0..self.planes.len()).filter(|i| s.loaded & (1 << i) != 0) {
            let model = self
                .surfaces
                .get(i)
                .ok_or(Status::NoFriction)?
                .as_ref()
                .map_err(|e| *e)?;
            let sole = soles.get(i).copied().flatten().ok_or(Status::NoFootprint)?;
            let mut c = model.surface;
            c.world_from_contact = sole;
            stance.push(c);
        }
        if stance.is_empty() {
            return Err(Status::Flight);
        }
        match solver.area(stance, &s.plane, &com, FrictionPyramid::Inner) {
            Ok(a) => Ok(a),
            Err(ZmpAreaError::Solver { .. }) => {
                zmp_support_area(stance, &s.plane, &com, &ZmpAreaSettings::default())
                    .map_err(|_| Status::AreaFailed)
            }
            Err(_) => Err(Status::AreaFailed),
        }
    }

    /// The margin of the sample's model ZMP to the pendular ZMP support area of its loaded
    /// contacts (footprints placed by `soles`, Coulomb friction `friction[i]`) on the sample's
    /// plane, for the CoM of `gravito_inertial` (Caron et al. 2017; exact, by
    /// [`PendularAreaSolver`]). Allocates its workspace: [`Pipeline::run`] keeps one instead.
    /// See [`Pipeline::zmp_area`] for the area.
    pub fn zmp_area_margin(
        &self,
        s: &SampleResult,
        soles: &[Option<Pose>],
        friction: &[Option<f64>],
        gravito_inertial: &Result<Wrench, Status>,
    ) -> Result<f64, Status> {
        self.zmp_area(s, soles, friction, gravito_inertial)
            .map(|m| m.margin.signed_distance)
    }

    /// The pendular ZMP support area of the sample's loaded contacts and the margin of its model
    /// ZMP to it (what [`Pipeline::zmp_area_margin`] reduces to a distance; used by the plots
    /// to draw the area at a few instants).
    ///
    /// ```
    /// use copzmp::analysis::pipeline::Pipeline;
    /// use copzmp::spatial::Plane;
    /// let p = Pipeline::new(vec![Plane::horizontal(0.0)], 5.0).with_zmp_area(vec![Some(0.8)]);
    /// assert_eq!(p.contacts(), 1);
    /// ```
    pub fn zmp_area(
        &self,
        s: &SampleResult,
        soles: &[Option<Pose>],
        friction: &[Option<f64>],
        gravito_inertial: &Result<Wrench, Status>,
    ) -> Result<crate::support::SupportMargin, Status> {
        let zmp = s.zmp?;
        let com = (*gravito_inertial)?.point;
        let mut surfaces = Vec::with_capacity(self.planes.len());
        for i in (0..self.planes.len()).filter(|i| s.loaded & (1 << i) != 0) {
            let mu = friction
                .get(i)
                .copied()
                .flatten()
                .ok_or(Status::NoFriction)?;
            let sole = soles.get(i).copied().flatten().ok_or(Status::NoFootprint)?;
            if self.footprints[i].is_empty() {
                return Err(Status::NoFootprint);
            }
            let vertices: Vec<crate::support::Point2> = self.footprints[i]
                .iter()
                .map(|v| crate::support::Point2::new(v[0], v[1]))
                .collect();
            surfaces.push(
                crate::support::ContactSurface::polygon(sole, &vertices, mu)
                    .map_err(|_| Status::AreaFailed)?,
            );
        }
        if surfaces.is_empty() {
            return Err(Status::Flight);
        }
        PendularAreaSolver::new()
            .margin(&surfaces, &s.plane, &com, &zmp, FrictionPyramid::Inner)
            .or_else(|e| match e {
                ZmpAreaError::Solver { .. } => crate::support::zmp_support_margin(
                    &surfaces,
                    &s.plane,
                    &com,
                    &zmp,
                    &ZmpAreaSettings::default(),
                ),
                e => Err(e),
            })
            .map_err(|_| Status::AreaFailed)
    }

    /// The friction coefficients the pipeline computes the ZMP support area with, if it does
    /// ([`Pipeline::with_zmp_area`]).
    ///
    /// ```
    /// use copzmp::analysis::pipeline::Pipeline;
    /// use copzmp::spatial::Plane;
    /// let p = Pipeline::new(vec![Plane::horizontal(0.0)], 5.0);
    /// assert!(p.zmp_area_friction().is_none());
    /// ```
    pub fn zmp_area_friction(&self) -> Option<&[Option<f64>]> {
        self.zmp_area.as_deref()
    }

    /// The signed distance of `point` to the edge of the support polygon (Section III-C): the
    /// convex hull of the loaded contacts' footprints (placed by `soles`) projected on `plane`;
    /// positive inside, m.
    fn margin(
        &self,
        loaded: u64,
        soles: &[Option<Pose>],
        plane: &Plane,
        point: &Point3,
    ) -> Result<f64, Status> {
        for i in 0..self.planes.len() {
            if loaded & (1 << i) != 0
                && (self.footprints[i].is_empty() || soles.get(i).copied().flatten().is_none())
            {
                return Err(Status::NoFootprint);
            }
        }
        let frame = PlaneFrame::from_plane(plane);
        let vertices = (0..self.planes.len())
            .filter(|i| loaded & (1 << i) != 0)
            .flat_map(|i| {
                let sole = soles[i].unwrap_or(Pose::identity());
                self.footprints[i]
                    .iter()
                    .map(move |v| sole * Point3::new(v[0], v[1], 0.0))
            });
        let polygon =
            SupportPolygon::from_points(&frame, vertices).map_err(|_| Status::NoFootprint)?;
        let m = polygon.margin_of_world_point(point).signed_distance;
        if m.is_finite() {
            Ok(m)
        } else {
            Err(Status::NonFinite)
        }
    }

    /// The support polygon of the contacts in `loaded` on `plane` (for plots), or `None`.
    pub fn support_polygon(
        &self,
        loaded: u64,
        soles: &[Option<Pose>],
        plane: &Plane,
    ) -> Option<SupportPolygon> {
        let frame = PlaneFrame::from_plane(plane);
        let mut any = false;
        let vertices = (0..self.planes.len())
            .filter(|i| loaded & (1 << i) != 0)
            .filter_map(|i| soles.get(i).copied().flatten().map(|s| (i, s)))
            .flat_map(|(i, sole)| {
                self.footprints[i]
                    .iter()
                    .map(move |v| sole * Point3::new(v[0], v[1], 0.0))
            })
            .inspect(|_| any = true);
        let polygon = SupportPolygon::from_points(&frame, vertices).ok();
        polygon.filter(|_| any)
    }

    fn net_cop(&self, total: &Wrench, plane: &Plane) -> Result<NetCop, Status> {
        let c = center_of_pressure(total, plane, self.min_normal_force)?;
        Ok(NetCop {
            point: c.point,
            normal_force: c.normal_force,
            violation_angle: violation_angle(total, &c.point, &plane.normal),
        })
    }

    /// Runs the whole recording: a first pass finds the loaded contacts and the double-support
    /// intervals, a second computes every sample and hands it to `sink` with the per-contact
    /// results and the sample's workspace (sole poses). The per-sample step allocates nothing; the buffers are allocated once here.
    pub fn run<E>(
        &self,
        recording: &Recording,
        mut sink: impl FnMut(&SampleResult, &[ContactResult], &Workspace) -> Result<(), E>,
    ) -> Result<(), E> {
        let n = recording.samples();
        let k = self.contacts();
        let mut ws = recording.workspace();
        let mut loaded = Vec::with_capacity(n);
        for s in 0..n {
            recording.load_sample(s, &mut ws);
            let mut mask = 0u64;
            for (c, w) in ws.wrenches.iter().enumerate() {
                if self.contact(c, w).loaded {
                    mask |= 1 << c;
                }
            }
            loaded.push(mask);
        }
        let intervals = double_support_intervals(&recording.time, &loaded);
        drop(loaded);
        let mut contacts = vec![ContactResult::EMPTY; k];
        let mut reference = self
            .planes
            .first()
            .copied()
            .unwrap_or(Plane::horizontal(0.0));
        let mut next = 0; // cursor into `intervals`
        let mut solver = self.zmp_area.as_ref().map(|_| PendularAreaSolver::new());
        let mut stance = Vec::with_capacity(k);
        for s in 0..n {
            recording.load_sample(s, &mut ws);
            while next < intervals.len() && intervals[next].last < s {
                next += 1;
            }
            let ds = intervals.get(next).filter(|d| d.first <= s);
            let mut result = self.sample(
                s,
                recording.time[s],
                &ws.wrenches,
                &ws.gravito_inertial,
                &ws.soles,
                ds,
                &mut contacts,
                &mut reference,
            );
            let (dcm, dcm_margin) =
                self.capture_point(&result, &ws.soles, &ws.gravito_inertial, &ws.com_velocity);
            result.dcm = dcm;
            result.dcm_margin = dcm_margin;
            if let Some(solver) = solver.as_mut() {
                let area = self.exact_area(
                    solver,
                    &mut stance,
                    &result,
                    &ws.soles,
                    &ws.gravito_inertial,
                );
                let margin = |p: &Result<Point3, Status>| -> Result<f64, Status> {
                    let p = (*p)?;
                    let a = area.as_ref().map_err(|e| *e)?;
                    let m = a.margin_of(&p).signed_distance;
                    if m.is_finite() {
                        Ok(m)
                    } else {
                        Err(Status::NonFinite)
                    }
                };
                result.zmp_area_margin = margin(&result.zmp);
                result.dcm_area_margin = margin(&result.dcm);
            }
            sink(&result, &contacts, &ws)?;
        }
        Ok(())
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
/// use copzmp::analysis::pipeline::violation_angle;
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

/// Whether two planes are one (the theory's own test: [`virtual_plane`] says `Coplanar`).
fn same_plane(a: &Plane, b: &Plane) -> bool {
    matches!(
        virtual_plane(a, b, 0.5, &a.point),
        Ok((_, TerrainCase::Coplanar, _))
    )
}

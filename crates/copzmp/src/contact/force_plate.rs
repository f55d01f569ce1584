//! Laboratory force plates: the plate types of the C3D format, per-plate CoP and free moment, the
//! combined CoP of several plates on one plane and the pseudo-CoP-ZMP of plates that are not
//! coplanar (inclined plates, stairs).
//!
//! # Plate frame and sign conventions
//! - The **plate axes** come from the four surface corners, numbered as in the C3D format (quadrants
//!   `+x+y, −x+y, −x−y, +x−y` of the plate's own axes): `x ∥ c1 − c2`, `z ∥ x × (c1 − c4)`,
//!   `y = z × x`. With the usual corner order the plate `z` axis points *into* the plate (down).
//! - The **plate origin** used here is the centre of the working surface, the mean of the corners.
//!   `origin` is the position of that surface centre relative to the transducer origin (the point
//!   where a force produces no moment signal), plate axes: its `z` is negative for a plate whose
//!   `z` points down.
//! - The contact **normal** is `n = −z_plate`, out of the surface toward the subject.
//! - The plate output, rotated to the lab frame, is taken as the wrench exerted **on the subject**
//!   (the ground reaction: `F·n > 0` when loaded), as in the c3d.org sample files and ezc3d.
//! - Units: the plate is described in the file's units (lengths in `length_unit` metres, e.g. 1e-3
//!   for mm; forces in N; moments in N × the length unit). Every output is SI (m, N, N·m).

use crate::balance::{
    center_of_pressure, pseudo_cop_zmp, CenterOfPressure, PlaneContact, PseudoCopZmp, Undefined,
};
use crate::spatial::{Plane, Point3, Pose, Rotation, UnitVec3, Vec3, Wrench};
use nalgebra::{Matrix3, SMatrix, Vector6};

/// Default threshold below which a plate counts as unloaded, N. 10 N is ~25 counts of the 12-bit
/// plates of the c3d.org samples (0.37–0.74 N per count on Fz) and twice the zero drift seen on
/// their unloaded plates, and far below the load of a foot (hundreds of N within a few
/// milliseconds of heel strike).
pub const DEFAULT_PLATE_THRESHOLD: f64 = 10.0;

/// How a plate's analog channels turn into a force and a moment (C3D `FORCE_PLATFORM:TYPE`).
// The 8×8 matrix makes type 7 larger than the others; plates are few and built once, and `no_std`
// has no Box.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum PlateKind {
    /// Type 1: six channels `Fx Fy Fz CoPx CoPy Tz` (CoP on the surface, relative to its centre;
    /// `Tz` the free moment about the plate `z` axis at the CoP). `origin` is not used.
    Type1,
    /// Type 2: six channels `Fx Fy Fz Mx My Mz`, moments about the transducer origin.
    Type2,
    /// Type 3 (Kistler): eight channels `Fx12 Fx34 Fy14 Fy23 Fz1 Fz2 Fz3 Fz4`; `origin` holds
    /// `(a, b, az0)`: half the sensor spacing along `x` and `y` and the surface offset.
    Type3,
    /// Type 4: as type 2 after the 6×6 calibration matrix: `[F; M] = C · channels`.
    Type4 {
        /// Calibration matrix `C` (rows `Fx Fy Fz Mx My Mz`).
        calibration: SMatrix<f64, 6, 6>,
    },
    /// Type 7 (Kistler): as type 3 after the 8×8 calibration matrix applied to the channels.
    Type7 {
        /// Calibration matrix applied to the eight channels.
        calibration: SMatrix<f64, 8, 8>,
    },
}

impl PlateKind {
    /// Number of analog channels this kind reads.
    ///
    /// ```
    /// use copzmp::contact::force_plate::PlateKind;
    /// assert_eq!(PlateKind::Type3.channel_count(), 8);
    /// assert_eq!(PlateKind::Type2.channel_count(), 6);
    /// ```
    pub fn channel_count(&self) -> usize {
        match self {
            PlateKind::Type1 | PlateKind::Type2 | PlateKind::Type4 { .. } => 6,
            PlateKind::Type3 | PlateKind::Type7 { .. } => 8,
        }
    }

    /// The C3D type number.
    ///
    /// ```
    /// use copzmp::contact::force_plate::PlateKind;
    /// assert_eq!(PlateKind::Type1.c3d_type(), 1);
    /// ```
    pub fn c3d_type(&self) -> u8 {
        match self {
            PlateKind::Type1 => 1,
            PlateKind::Type2 => 2,
            PlateKind::Type3 => 3,
            PlateKind::Type4 { .. } => 4,
            PlateKind::Type7 { .. } => 7,
        }
    }
}

/// Why a plate cannot be built.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ForcePlateError {
    /// The corners do not span a plane (coincident or aligned corners), or are not finite.
    #[error("force plate corners do not define a plane (|x × y| = {cross_norm:e})")]
    DegenerateCorners {
        /// Length of the cross product of the two edge vectors.
        cross_norm: f64,
    },
    /// A non-finite origin, calibration or unit.
    #[error("force plate {what} is not finite or not positive")]
    NonFinite {
        /// Which input.
        what: &'static str,
    },
    /// A sample has fewer channel values than the plate reads.
    #[error("force plate needs {expected} channel values, got {got}")]
    ChannelCount {
        /// Channels the plate reads.
        expected: usize,
        /// Values given.
        got: usize,
    },
}

/// A force plate: its kind, its place in the lab and its units. Immutable; [`ForcePlate::sample`]
/// computes one sample without allocating.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForcePlate {
    /// How channels become a wrench.
    pub kind: PlateKind,
    /// The four surface corners, lab frame, file length units (C3D quadrant order).
    pub corners: [Point3; 4],
    /// Surface centre relative to the transducer origin, plate axes, file length units (type 3:
    /// `(a, b, az0)`).
    pub origin: Vec3,
    /// Metres per file length unit (1e-3 for mm).
    pub length_unit: f64,
    /// Pose of the plate frame (axes from the corners, origin at the surface centre, in m) in the
    /// lab.
    pub lab_from_plate: Pose,
    /// The working surface, lab frame, m, normal `−z_plate` (toward the subject).
    pub surface: Plane,
    /// Type 3: the Kistler COP correction polynomial (`FORCE_PLATFORM:FPCOPPOLY`, 12
    /// coefficients), see [`ForcePlate::with_cop_polynomial`].
    pub cop_polynomial: Option<[f64; 12]>,
    /// Half the edge lengths `(|c1 − c2|, |c1 − c4|) / 2`, file units (where the polynomial
    /// applies).
    half_size: (f64, f64),
    /// Surface centre in file units (the reference point of the moments before conversion).
    centre: Point3,
    /// Rotation matrix of `lab_from_plate` (kept as a matrix for the per-sample products).
    lab_from_plate_r: Matrix3<f64>,
}

/// One sample of one plate, lab frame, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlateSample {
    /// The wrench on the subject, lab frame, about the surface centre.
    pub wrench: Wrench,
    /// The plate surface (normal toward the subject).
    pub surface: Plane,
    /// CoP on the surface, normal force, friction force and free moment; undefined when the plate
    /// is unloaded (normal force below the threshold).
    pub cop: Result<CenterOfPressure, Undefined>,
}

impl PlateSample {
    /// True when the normal force is below the threshold (or the sample is not finite).
    ///
    /// ```
    /// use copzmp::contact::force_plate::{ForcePlate, PlateKind};
    /// use copzmp::spatial::Point3;
    /// let plate = ForcePlate::new(PlateKind::Type2, [
    ///     Point3::new(0.2, -0.3, 0.0), Point3::new(-0.2, -0.3, 0.0),
    ///     Point3::new(-0.2, 0.3, 0.0), Point3::new(0.2, 0.3, 0.0)], nalgebra::Vector3::zeros(), 1.0).unwrap();
    /// assert!(plate.sample(&[0.0; 6], 10.0).unwrap().unloaded());
    /// ```
    pub fn unloaded(&self) -> bool {
        self.cop.is_err()
    }
}

impl ForcePlate {
    /// A plate from its kind, corners (lab, file units), origin (plate axes, file units) and the
    /// metres per file length unit.
    ///
    /// ```
    /// use copzmp::contact::force_plate::{ForcePlate, PlateKind};
    /// use copzmp::spatial::{Point3, Vec3};
    /// // Corners in mm; plate z down (corner order of the C3D format seen from above, x along lab x).
    /// let corners = [Point3::new(464.0, 0.0, 0.0), Point3::new(0.0, 0.0, 0.0),
    ///                Point3::new(0.0, 508.0, 0.0), Point3::new(464.0, 508.0, 0.0)];
    /// let plate = ForcePlate::new(PlateKind::Type2, corners, Vec3::new(0.0, 0.0, -40.0), 1e-3).unwrap();
    /// assert!((plate.surface.normal.z - 1.0).abs() < 1e-12);
    /// assert!((plate.surface.point - Point3::new(0.232, 0.254, 0.0)).norm() < 1e-12);
    /// ```
    pub fn new(
        kind: PlateKind,
        corners: [Point3; 4],
        origin: Vec3,
        length_unit: f64,
    ) -> Result<Self, ForcePlateError> {
        if !(length_unit.is_finite() && length_unit > 0.0) {
            return Err(ForcePlateError::NonFinite {
                what: "length unit",
            });
        }
        if !origin.iter().all(|c| c.is_finite()) {
            return Err(ForcePlateError::NonFinite { what: "origin" });
        }
        let cal_ok = match &kind {
            PlateKind::Type4 { calibration } => calibration.iter().all(|c| c.is_finite()),
            PlateKind::Type7 { calibration } => calibration.iter().all(|c| c.is_finite()),
            _ => true,
        };
        if !cal_ok {
            return Err(ForcePlateError::NonFinite {
                what: "calibration matrix",
            });
        }
        let x = corners[0] - corners[1];
        let y0 = corners[0] - corners[3];
        let half_size = (x.norm() / 2.0, y0.norm() / 2.0);
        let z = x.cross(&y0);
        let cross_norm = z.norm();
        let scale = x.norm() * y0.norm();
        if !(cross_norm.is_finite() && cross_norm > 1e-9 * scale && cross_norm > 0.0) {
            return Err(ForcePlateError::DegenerateCorners { cross_norm });
        }
        let z = z / cross_norm;
        let x = x / x.norm();
        let y = z.cross(&x);
        let r = Matrix3::from_columns(&[x, y, z]);
        let centre = Point3::from(
            (corners[0].coords + corners[1].coords + corners[2].coords + corners[3].coords) / 4.0,
        );
        let rotation =
            Rotation::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(r));
        let centre_m = Point3::from(centre.coords * length_unit);
        Ok(Self {
            kind,
            corners,
            origin,
            length_unit,
            lab_from_plate: Pose::from_parts(centre_m.coords.into(), rotation),
            surface: Plane {
                point: centre_m,
                normal: UnitVec3::new_unchecked(-z),
            },
            cop_polynomial: None,
            half_size,
            centre,
            lab_from_plate_r: r,
        })
    }

    /// The working surface as a sole frame and the plate's outline in it: `world_from_surface`
    /// (origin at the surface centre, m; x along `c1 − c2`; z the surface normal, toward the
    /// subject: the plate frame turned half a turn about its x axis) and the four corners in that
    /// frame (x, y, m; their z is 0 up to the corners' flatness). A plates-only trial uses them as
    /// the contact's footprint (C3D User Guide, `FORCE_PLATFORM:CORNERS`).
    ///
    /// ```
    /// use copzmp::contact::force_plate::{ForcePlate, PlateKind};
    /// use copzmp::spatial::{Point3, Vec3};
    /// let corners = [Point3::new(464.0, 0.0, 0.0), Point3::new(0.0, 0.0, 0.0),
    ///                Point3::new(0.0, 508.0, 0.0), Point3::new(464.0, 508.0, 0.0)];
    /// let plate = ForcePlate::new(PlateKind::Type2, corners, Vec3::new(0.0, 0.0, -40.0), 1e-3).unwrap();
    /// let (world_from_surface, outline) = plate.surface_outline();
    /// assert!((world_from_surface * nalgebra::Vector3::z() - Vec3::z()).norm() < 1e-12);
    /// let c0 = world_from_surface * Point3::new(outline[0][0], outline[0][1], 0.0);
    /// assert!((c0 - Point3::new(0.464, 0.0, 0.0)).norm() < 1e-12);
    /// ```
    pub fn surface_outline(&self) -> (Pose, [[f64; 2]; 4]) {
        let flip = Rotation::from_axis_angle(&Vec3::x_axis(), core::f64::consts::PI);
        let world_from_surface = self.lab_from_plate * Pose::from_parts(Vec3::zeros().into(), flip);
        let outline = self.corners.map(|c| {
            let p = world_from_surface
                .inverse_transform_point(&Point3::from(c.coords * self.length_unit));
            [p.x, p.y]
        });
        (world_from_surface, outline)
    }

    /// The plate with the type-3 COP correction polynomial `p` (`FORCE_PLATFORM:FPCOPPOLY`, file
    /// units). With the CoP `(x, y)` of the Kistler formulas (plate axes, relative to the surface
    /// centre) the corrected CoP is `(x − Δx, y − Δy)` with (Kistler, *Multicomponent force plate
    /// for biomechanics*, COP correction; as ezc3d applies it)
    /// `Δx = (p₁y⁴ + p₂y² + p₃)x³ + (p₄y⁴ + p₅y² + p₆)x` and
    /// `Δy = (p₇x⁴ + p₈x² + p₉)y³ + (p₁₀x⁴ + p₁₁x² + p₁₂)y`. The force and the free moment about
    /// the CoP are unchanged; the moment about the centre is that of the force at the corrected
    /// CoP. Applied only where the uncorrected CoP lies on the plate (the polynomial is a fit over
    /// the surface; an unloaded plate's CoP is noise far outside it). Other types ignore it.
    ///
    /// ```
    /// use copzmp::contact::force_plate::{ForcePlate, PlateKind};
    /// use copzmp::spatial::{Point3, Vec3};
    /// let c = [Point3::new(200.0, -300.0, 0.0), Point3::new(-200.0, -300.0, 0.0),
    ///          Point3::new(-200.0, 300.0, 0.0), Point3::new(200.0, 300.0, 0.0)];
    /// let plain = ForcePlate::new(PlateKind::Type3, c, Vec3::new(120.0, 200.0, -50.0), 1e-3).unwrap();
    /// let mut p = [0.0; 12];
    /// p[5] = 0.01; // Δx = 0.01 x: the CoP moves 1 % toward the centre along x
    /// let corrected = plain.with_cop_polynomial(p);
    /// let ch = [0.0, 0.0, 0.0, 0.0, -300.0, -100.0, -100.0, -100.0];
    /// let (a, b) = (plain.sample(&ch, 10.0).unwrap(), corrected.sample(&ch, 10.0).unwrap());
    /// let (ca, cb) = (a.cop.unwrap().point, b.cop.unwrap().point);
    /// assert!((cb.x - 0.99 * ca.x).abs() < 1e-12 && (cb.y - ca.y).abs() < 1e-12);
    /// ```
    pub fn with_cop_polynomial(mut self, p: [f64; 12]) -> Self {
        self.cop_polynomial = Some(p);
        self
    }

    /// The COP correction of [`ForcePlate::with_cop_polynomial`] on the moment about the centre.
    fn corrected_moment(&self, f: Vec3, m: Vec3, p: &[f64; 12]) -> Vec3 {
        if f.z == 0.0 {
            return m;
        }
        let (x, y) = (-m.y / f.z, m.x / f.z);
        if !(x.abs() <= self.half_size.0 && y.abs() <= self.half_size.1) {
            return m;
        }
        let (x2, y2) = (x * x, y * y);
        let dx =
            (p[0] * y2 * y2 + p[1] * y2 + p[2]) * x2 * x + (p[3] * y2 * y2 + p[4] * y2 + p[5]) * x;
        let dy = (p[6] * x2 * x2 + p[7] * x2 + p[8]) * y2 * y
            + (p[9] * x2 * x2 + p[10] * x2 + p[11]) * y;
        let (xc, yc) = (x - dx, y - dy);
        let tz = m.z - (x * f.y - y * f.x);
        Vec3::new(yc * f.z, -xc * f.z, tz + xc * f.y - yc * f.x)
    }

    /// Number of analog channels the plate reads.
    ///
    /// ```
    /// use copzmp::contact::force_plate::{ForcePlate, PlateKind};
    /// use copzmp::spatial::{Point3, Vec3};
    /// let c = [Point3::new(1.0, 1.0, 0.0), Point3::new(-1.0, 1.0, 0.0), Point3::new(-1.0, -1.0, 0.0), Point3::new(1.0, -1.0, 0.0)];
    /// assert_eq!(ForcePlate::new(PlateKind::Type3, c, Vec3::zeros(), 1.0).unwrap().channel_count(), 8);
    /// ```
    pub fn channel_count(&self) -> usize {
        self.kind.channel_count()
    }

    /// The force and the moment about the surface centre, plate axes, file units.
    fn plate_wrench(&self, ch: &[f64]) -> (Vec3, Vec3) {
        match &self.kind {
            PlateKind::Type1 => {
                let f = Vec3::new(ch[0], ch[1], ch[2]);
                let cop = Vec3::new(ch[3], ch[4], 0.0);
                // Moment at the centre of a force f at the CoP plus the free moment Tz z.
                let m = Vec3::new(0.0, 0.0, ch[5]) + cop.cross(&f);
                (f, m)
            }
            PlateKind::Type2 => {
                let f = Vec3::new(ch[0], ch[1], ch[2]);
                let m_o = Vec3::new(ch[3], ch[4], ch[5]);
                (f, m_o + f.cross(&self.origin)) // M_centre = M_o + F × (centre − o)
            }
            PlateKind::Type4 { calibration } => {
                let v = calibration * Vector6::new(ch[0], ch[1], ch[2], ch[3], ch[4], ch[5]);
                let f = Vec3::new(v[0], v[1], v[2]);
                let m_o = Vec3::new(v[3], v[4], v[5]);
                (f, m_o + f.cross(&self.origin))
            }
            PlateKind::Type3 => {
                let (f, m) =
                    self.kistler(&[ch[0], ch[1], ch[2], ch[3], ch[4], ch[5], ch[6], ch[7]]);
                match &self.cop_polynomial {
                    Some(p) => (f, self.corrected_moment(f, m, p)),
                    None => (f, m),
                }
            }
            PlateKind::Type7 { calibration } => {
                let raw = nalgebra::SVector::<f64, 8>::from_column_slice(&ch[..8]);
                let v = calibration * raw;
                self.kistler(&[v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]])
            }
        }
    }

    /// The Kistler eight-channel formulas (type 3), `origin = (a, b, az0)`.
    fn kistler(&self, c: &[f64; 8]) -> (Vec3, Vec3) {
        let (a, b, az0) = (self.origin.x, self.origin.y, self.origin.z);
        let f = Vec3::new(c[0] + c[1], c[2] + c[3], c[4] + c[5] + c[6] + c[7]);
        let m_o = Vec3::new(
            b * (c[4] + c[5] - c[6] - c[7]),
            a * (-c[4] + c[5] + c[6] - c[7]),
            b * (c[1] - c[0]) + a * (c[2] - c[3]),
        );
        (f, m_o + f.cross(&Vec3::new(0.0, 0.0, az0)))
    }

    /// The wrench on the subject for one sample of the plate's channels (in the plate's channel
    /// order, file units: N and N × length unit), lab frame, SI, about the surface centre.
    ///
    /// ```
    /// use copzmp::contact::force_plate::{ForcePlate, PlateKind};
    /// use copzmp::spatial::{Point3, Vec3};
    /// let c = [Point3::new(0.2, -0.3, 0.0), Point3::new(-0.2, -0.3, 0.0), Point3::new(-0.2, 0.3, 0.0), Point3::new(0.2, 0.3, 0.0)];
    /// // Plate z is down here (x along lab x, y along lab −y): Fz = −500 in plate axes is 500 N up.
    /// let plate = ForcePlate::new(PlateKind::Type2, c, Vec3::zeros(), 1.0).unwrap();
    /// let w = plate.wrench(&[0.0, 0.0, -500.0, 0.0, 0.0, 0.0]).unwrap();
    /// assert!((w.force - Vec3::new(0.0, 0.0, 500.0)).norm() < 1e-9);
    /// ```
    pub fn wrench(&self, channels: &[f64]) -> Result<Wrench, ForcePlateError> {
        let need = self.channel_count();
        if channels.len() < need {
            return Err(ForcePlateError::ChannelCount {
                expected: need,
                got: channels.len(),
            });
        }
        let (f, m) = self.plate_wrench(channels);
        Ok(Wrench::new(
            self.lab_from_plate_r * f,
            self.lab_from_plate_r * m * self.length_unit,
            self.surface.point,
        ))
    }

    /// One sample: the wrench (see [`ForcePlate::wrench`]) and, when the normal force reaches
    /// `threshold` (N, e.g. [`DEFAULT_PLATE_THRESHOLD`]), the CoP on the surface with the free
    /// moment (eq. 13).
    ///
    /// ```
    /// use copzmp::contact::force_plate::{ForcePlate, PlateKind};
    /// use copzmp::spatial::{Point3, Vec3};
    /// let c = [Point3::new(0.2, -0.3, 0.0), Point3::new(-0.2, -0.3, 0.0), Point3::new(-0.2, 0.3, 0.0), Point3::new(0.2, 0.3, 0.0)];
    /// let plate = ForcePlate::new(PlateKind::Type1, c, Vec3::zeros(), 1.0).unwrap();
    /// // Type 1 gives the CoP directly (plate axes: x along lab x, y along lab −y).
    /// let s = plate.sample(&[0.0, 0.0, -500.0, 0.05, 0.1, 0.0], 10.0).unwrap();
    /// let cop = s.cop.unwrap();
    /// assert!((cop.point - Point3::new(0.05, -0.1, 0.0)).norm() < 1e-12);
    /// ```
    pub fn sample(&self, channels: &[f64], threshold: f64) -> Result<PlateSample, ForcePlateError> {
        let wrench = self.wrench(channels)?;
        Ok(PlateSample {
            wrench,
            surface: self.surface,
            cop: center_of_pressure(&wrench, &self.surface, threshold),
        })
    }
}

/// Tolerances under which plates count as one plane: force plates surveyed with a motion-capture
/// system have corner heights off by a millimetre or two and tilts of a few milliradians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoplanarTolerance {
    /// Largest angle between two plate normals, rad.
    pub angle: f64,
    /// Largest distance from one plate's centre to the other's plane, m.
    pub distance: f64,
}

impl Default for CoplanarTolerance {
    /// 1° and 5 mm: above survey errors (the c3d.org samples: ≤ 3 mrad, ≤ 2 mm), below any
    /// inclined plate (≥ 5°) or stair step (≥ 0.1 m).
    fn default() -> Self {
        Self {
            angle: 1.0_f64.to_radians(),
            distance: 0.005,
        }
    }
}

impl CoplanarTolerance {
    /// Whether planes `a` and `b` count as one: their normals within `angle` and `b`'s point
    /// within `distance` of `a`.
    ///
    /// ```
    /// use copzmp::contact::force_plate::CoplanarTolerance;
    /// use copzmp::spatial::{Plane, Point3, Vec3};
    /// let a = Plane::horizontal(0.0);
    /// let b = Plane::new(Point3::new(0.5, 0.0, 0.002), Vec3::new(0.003, 0.0, 1.0)).unwrap();
    /// assert!(CoplanarTolerance::default().holds(&a, &b));
    /// assert!(!CoplanarTolerance::default().holds(&a, &Plane::horizontal(0.1)));
    /// ```
    pub fn holds(&self, a: &Plane, b: &Plane) -> bool {
        a.normal.dot(&b.normal) >= <f64 as nalgebra::ComplexField>::cos(self.angle)
            && a.signed_distance(&b.point).abs() <= self.distance
    }
}

/// The balance point of all loaded plates of one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CombinedCop {
    /// All loaded plates on one plane: the CoP of their summed wrench (eq. 13 with eqs. 28–29).
    Coplanar(CenterOfPressure),
    /// Loaded plates on two planes: the pseudo-CoP-ZMP (eqs. 25–35).
    TwoPlanes(PseudoCopZmp),
}

impl CombinedCop {
    /// The point.
    ///
    /// ```
    /// use copzmp::contact::force_plate::CombinedCop;
    /// use copzmp::balance::center_of_pressure;
    /// use copzmp::spatial::{Plane, Point3, Vec3, Wrench};
    /// let cop = center_of_pressure(&Wrench::force_at(Vec3::z() * 100.0, Point3::new(1.0, 0.0, 0.0)), &Plane::horizontal(0.0), 5.0).unwrap();
    /// assert_eq!(CombinedCop::Coplanar(cop).point(), Point3::new(1.0, 0.0, 0.0));
    /// ```
    pub fn point(&self) -> Point3 {
        self.cop().point
    }

    /// The CoP (of the virtual plane for two planes).
    ///
    /// ```
    /// use copzmp::contact::force_plate::CombinedCop;
    /// use copzmp::balance::center_of_pressure;
    /// use copzmp::spatial::{Plane, Point3, Vec3, Wrench};
    /// let cop = center_of_pressure(&Wrench::force_at(Vec3::z() * 100.0, Point3::origin()), &Plane::horizontal(0.0), 5.0).unwrap();
    /// assert_eq!(CombinedCop::Coplanar(cop).cop().normal_force, 100.0);
    /// ```
    pub fn cop(&self) -> &CenterOfPressure {
        match self {
            CombinedCop::Coplanar(c) => c,
            CombinedCop::TwoPlanes(p) => &p.cop,
        }
    }

    /// `coplanar`, or the [`crate::balance::TerrainCase`] code of the two-plane case.
    ///
    /// ```
    /// use copzmp::contact::force_plate::CombinedCop;
    /// use copzmp::balance::center_of_pressure;
    /// use copzmp::spatial::{Plane, Point3, Vec3, Wrench};
    /// let cop = center_of_pressure(&Wrench::force_at(Vec3::z() * 100.0, Point3::origin()), &Plane::horizontal(0.0), 5.0).unwrap();
    /// assert_eq!(CombinedCop::Coplanar(cop).case_code(), "coplanar");
    /// ```
    pub fn case_code(&self) -> &'static str {
        match self {
            CombinedCop::Coplanar(_) => "coplanar",
            CombinedCop::TwoPlanes(p) => p.case.code(),
        }
    }
}

/// Why the combined point of a sample cannot be computed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CombineError {
    /// No loaded plate, or the balance point is undefined.
    #[error(transparent)]
    Undefined(#[from] Undefined),
    /// Loaded plates lie on more than two planes: the paper's construction covers two.
    #[error("loaded plates lie on more than two planes")]
    MoreThanTwoPlanes,
}

impl CombineError {
    /// A short, stable code for output status columns.
    ///
    /// ```
    /// use copzmp::contact::force_plate::CombineError;
    /// assert_eq!(CombineError::MoreThanTwoPlanes.code(), "more_than_two_planes");
    /// ```
    pub fn code(&self) -> &'static str {
        match self {
            CombineError::Undefined(u) => u.code(),
            CombineError::MoreThanTwoPlanes => "more_than_two_planes",
        }
    }
}

/// Loaded plates of one plane: summed wrench and the normal-force-weighted mean plane.
struct PlaneGroup {
    reference: Plane,
    wrench: Wrench,
    weighted_normal: Vec3,
    weighted_point: Vec3,
    weight: f64,
}

impl PlaneGroup {
    fn new(s: &PlateSample, normal_force: f64) -> Self {
        let mut g = Self {
            reference: s.surface,
            wrench: Wrench::zero_at(s.surface.point),
            weighted_normal: Vec3::zeros(),
            weighted_point: Vec3::zeros(),
            weight: 0.0,
        };
        g.add(s, normal_force);
        g
    }

    fn add(&mut self, s: &PlateSample, normal_force: f64) {
        self.wrench = self.wrench.plus(&s.wrench);
        self.weighted_normal += s.surface.normal.into_inner() * normal_force;
        self.weighted_point += s.surface.point.coords * normal_force;
        self.weight += normal_force;
    }

    /// Same plane within the tolerance; `cos_angle` is `cos(tol.angle)`.
    fn holds(&self, s: &PlateSample, cos_angle: f64, tol: &CoplanarTolerance) -> bool {
        self.reference.normal.dot(&s.surface.normal) >= cos_angle
            && self.reference.signed_distance(&s.surface.point).abs() <= tol.distance
    }

    fn plane(&self) -> Plane {
        let n = UnitVec3::new_normalize(self.weighted_normal);
        Plane {
            point: Point3::from(self.weighted_point / self.weight),
            normal: n,
        }
    }
}

/// The combined balance point of one sample of several plates. Unloaded plates (undefined CoP) are
/// left out. Loaded plates on one plane (within `tolerance`) give the CoP of their summed wrench on
/// their normal-force-weighted mean plane (eq. 13 with eqs. 28–29); loaded plates on two planes
/// give the pseudo-CoP-ZMP of [`crate::balance::pseudo_cop_zmp`] (eqs. 25–35) from the two planes'
/// summed wrenches. Allocation-free.
///
/// * `threshold` — N, applied to the combined normal force.
///
/// ```
/// use copzmp::contact::force_plate::{combined_center_of_pressure, CoplanarTolerance, ForcePlate, PlateKind};
/// use copzmp::spatial::{Point3, Vec3};
/// let plate_at = |x0: f64| {
///     // C3D corner order of a plate whose z points down (plate y = lab −y).
///     let c = [Point3::new(x0 + 0.2, -0.3, 0.0), Point3::new(x0 - 0.2, -0.3, 0.0),
///              Point3::new(x0 - 0.2, 0.3, 0.0), Point3::new(x0 + 0.2, 0.3, 0.0)];
///     ForcePlate::new(PlateKind::Type2, c, Vec3::zeros(), 1.0).unwrap()
/// };
/// let (a, b) = (plate_at(0.0), plate_at(1.0));
/// // 300 N on the first plate's centre, 100 N on the second's: combined CoP at x = 0.25.
/// let s = [a.sample(&[0.0, 0.0, -300.0, 0.0, 0.0, 0.0], 10.0).unwrap(),
///          b.sample(&[0.0, 0.0, -100.0, 0.0, 0.0, 0.0], 10.0).unwrap()];
/// let c = combined_center_of_pressure(&s, &CoplanarTolerance::default(), 10.0).unwrap();
/// assert!((c.point() - Point3::new(0.25, 0.0, 0.0)).norm() < 1e-12);
/// ```
pub fn combined_center_of_pressure(
    samples: &[PlateSample],
    tolerance: &CoplanarTolerance,
    threshold: f64,
) -> Result<CombinedCop, CombineError> {
    let mut first: Option<PlaneGroup> = None;
    let mut second: Option<PlaneGroup> = None;
    let mut total_normal = 0.0;
    let cos_angle = <f64 as nalgebra::ComplexField>::cos(tolerance.angle);
    for s in samples {
        let Ok(cop) = &s.cop else { continue };
        let fn_ = cop.normal_force;
        total_normal += fn_;
        match (&mut first, &mut second) {
            (None, _) => first = Some(PlaneGroup::new(s, fn_)),
            (Some(g1), _) if g1.holds(s, cos_angle, tolerance) => g1.add(s, fn_),
            (Some(_), None) => second = Some(PlaneGroup::new(s, fn_)),
            (Some(_), Some(g2)) if g2.holds(s, cos_angle, tolerance) => g2.add(s, fn_),
            _ => return Err(CombineError::MoreThanTwoPlanes),
        }
    }
    match (first, second) {
        (None, _) => Err(Undefined::NoNormalForce {
            normal_force: total_normal,
            threshold,
        }
        .into()),
        (Some(g1), None) => {
            let plane = g1.plane();
            Ok(CombinedCop::Coplanar(center_of_pressure(
                &g1.wrench, &plane, threshold,
            )?))
        }
        (Some(g1), Some(g2)) => {
            let c1 = PlaneContact {
                wrench: g1.wrench,
                plane: g1.plane(),
            };
            let c2 = PlaneContact {
                wrench: g2.wrench,
                plane: g2.plane(),
            };
            Ok(CombinedCop::TwoPlanes(pseudo_cop_zmp(&c1, &c2, threshold)?))
        }
    }
}

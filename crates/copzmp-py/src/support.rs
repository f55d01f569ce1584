//! Support regions: support polygon, contact surfaces, ZMP support areas (library `support`).

use crate::convert::*;
use copzmp::spatial::{Point3, Pose, Rotation, Vec3};
use copzmp::support::{
    contact_usage, default_plane, full_zmp_support_area, zmp_support_area, ContactSurface,
    ContactWrenchCone, FrictionPyramid, PlaneFrame, Point2, SupportPolygon, ZmpAreaSettings,
};
use numpy::{IntoPyArray, PyArray2, PyArrayMethods, PyReadonlyArrayDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

pub(crate) fn points_arg(name: &str, a: &PyReadonlyArrayDyn<'_, f64>) -> PyResult<Vec<Point3>> {
    let r = rows::<3>(name, a)?;
    Ok((0..r.n).map(|i| Point3::from(r.get(i))).collect())
}

/// A convex support polygon on a plane (Section III-C): the hull of contact points projected on
/// the plane, or a ZMP support area.
#[pyclass(module = "copzmp._copzmp", frozen)]
pub(crate) struct SupportPolygonPy {
    polygon: SupportPolygon,
    tolerance: Option<f64>,
    lp_count: Option<usize>,
}

#[pymethods]
impl SupportPolygonPy {
    /// The convex hull of `points` ((M, 3), world, m) projected on `plane` ((6,)).
    #[new]
    fn new(points: PyReadonlyArrayDyn<'_, f64>, plane: [f64; 6]) -> PyResult<Self> {
        let pts = points_arg("points", &points)?;
        let frame = PlaneFrame::from_plane(&plane_arg("plane", plane)?);
        let polygon = SupportPolygon::from_points(&frame, pts)
            .map_err(|e| PyValueError::new_err(format!("points: {}", chain(&e))))?;
        Ok(Self {
            polygon,
            tolerance: None,
            lp_count: None,
        })
    }

    /// Vertices, world frame, (K, 3), counter-clockwise about the plane normal.
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let f = self.polygon.frame();
        let v: Vec<f64> = self
            .polygon
            .vertices()
            .iter()
            .flat_map(|q| p3(&f.to_world(q)))
            .collect();
        let k = self.polygon.len();
        v.into_pyarray(py).reshape([k, 3])
    }

    /// Vertices in plane coordinates, (K, 2).
    #[getter]
    fn vertices_in_plane<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let v: Vec<f64> = self
            .polygon
            .vertices()
            .iter()
            .flat_map(|q| [q.x, q.y])
            .collect();
        let k = self.polygon.len();
        v.into_pyarray(py).reshape([k, 2])
    }

    /// The plane, `[px py pz nx ny nz]`.
    #[getter]
    fn plane(&self) -> [f64; 6] {
        let p = self.polygon.plane();
        let n = p.normal;
        [p.point.x, p.point.y, p.point.z, n.x, n.y, n.z]
    }

    /// Area, m².
    #[getter]
    fn area(&self) -> f64 {
        self.polygon.area()
    }

    /// Perimeter, m.
    #[getter]
    fn perimeter(&self) -> f64 {
        self.polygon.perimeter()
    }

    /// For a ZMP support area: the tolerance achieved, m (None for a hull).
    #[getter]
    fn tolerance(&self) -> Option<f64> {
        self.tolerance
    }

    /// For a ZMP support area: LPs solved (None for a hull).
    #[getter]
    fn lp_count(&self) -> Option<usize> {
        self.lp_count
    }

    fn __len__(&self) -> usize {
        self.polygon.len()
    }

    /// Signed margin of world points ((N, 3) or (3,), projected on the plane): `{signed_distance,
    /// closest_edge, closest_point (world)}`; NaN and status `non_finite` for a non-finite point.
    fn margin<'py>(
        &self,
        py: Python<'py>,
        points: PyReadonlyArrayDyn<'py, f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let p = rows::<3>("points", &points)?;
        let n = p.n;
        let poly = self.polygon;
        let non_finite = status_index("non_finite");
        let (out, edges) = py.detach(|| {
            let mut o = Out::default();
            let (sd, cp) = (
                o.float("signed_distance", 1, n),
                o.float("closest_point", 3, n),
            );
            let st = o.codes("status", n);
            let mut edges = Vec::with_capacity(n);
            for i in 0..n {
                let q = Point3::from(p.get(i));
                if !q.coords.iter().all(|v| v.is_finite()) {
                    o.nan(sd);
                    o.nan(cp);
                    o.code(st, non_finite);
                    edges.push(-1i64);
                    continue;
                }
                let m = poly.margin_of_world_point(&q);
                o.push(sd, &[m.signed_distance]);
                o.push(cp, &p3(&poly.frame().to_world(&m.closest_point)));
                o.code(st, 0);
                edges.push(m.closest_edge as i64);
            }
            (o, edges)
        });
        let d = out.into_dict(py, n)?;
        d.set_item("closest_edge", edges.into_pyarray(py))?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "SupportPolygon({} vertices, area {:.6} m²)",
            self.polygon.len(),
            self.polygon.area()
        )
    }
}

pub(crate) fn pose_arg(name: &str, m: [[f64; 4]; 4]) -> PyResult<Pose> {
    const ORTHONORMAL_TOLERANCE: f64 = 1e-6; // a rotation matrix stored as float32 is ~1e-7 off
    let r = nalgebra::Matrix3::from_fn(|i, j| m[i][j]);
    let t = Vec3::new(m[0][3], m[1][3], m[2][3]);
    let ok = r.iter().chain(t.iter()).all(|v| v.is_finite())
        && (r.transpose() * r - nalgebra::Matrix3::identity()).norm() < ORTHONORMAL_TOLERANCE
        && r.determinant() > 0.0
        && m[3] == [0.0, 0.0, 0.0, 1.0];
    if !ok {
        return Err(PyValueError::new_err(format!(
            "{name}: expected a 4×4 rigid transform (rotation with det +1, last row 0 0 0 1), got {m:?}"
        )));
    }
    let rot = Rotation::from_matrix(&r);
    Ok(Pose::from_parts(t.into(), rot))
}

/// A frictional contact surface (a polygon of the contact frame's xy plane).
#[pyclass(module = "copzmp._copzmp", frozen)]
#[derive(Clone)]
pub(crate) struct ContactSurfacePy {
    surface: ContactSurface,
}

#[pymethods]
impl ContactSurfacePy {
    /// A rectangle `±half_length × ±half_width` (m) of the contact frame `world_from_contact`
    /// (4×4), Coulomb friction `friction`, torsional friction `torsional_friction` (m) if given.
    #[staticmethod]
    #[pyo3(signature = (world_from_contact, half_length, half_width, friction, torsional_friction=None))]
    fn rectangle(
        world_from_contact: [[f64; 4]; 4],
        half_length: f64,
        half_width: f64,
        friction: f64,
        torsional_friction: Option<f64>,
    ) -> PyResult<Self> {
        let pose = pose_arg("world_from_contact", world_from_contact)?;
        let s = ContactSurface::rectangle(pose, half_length, half_width, friction)
            .map_err(|e| PyValueError::new_err(chain(&e)))?;
        Self::torsion(s, torsional_friction)
    }

    /// A polygon of vertices `(K, 2)` (m, contact frame xy).
    #[staticmethod]
    #[pyo3(signature = (world_from_contact, vertices, friction, torsional_friction=None))]
    fn polygon(
        world_from_contact: [[f64; 4]; 4],
        vertices: Vec<[f64; 2]>,
        friction: f64,
        torsional_friction: Option<f64>,
    ) -> PyResult<Self> {
        let pose = pose_arg("world_from_contact", world_from_contact)?;
        let v: Vec<Point2> = vertices.iter().map(|q| Point2::new(q[0], q[1])).collect();
        let s = ContactSurface::polygon(pose, &v, friction)
            .map_err(|e| PyValueError::new_err(chain(&e)))?;
        Self::torsion(s, torsional_friction)
    }

    /// The vertices in the world frame, (K, 3).
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let v: Vec<f64> = self
            .surface
            .vertices_in_world()
            .flat_map(|p| p3(&p))
            .collect();
        let k = v.len() / 3;
        v.into_pyarray(py).reshape([k, 3])
    }

    /// Coulomb friction coefficient.
    #[getter]
    fn friction(&self) -> f64 {
        self.surface.friction
    }
}

impl ContactSurfacePy {
    fn torsion(s: ContactSurface, t: Option<f64>) -> PyResult<Self> {
        let surface = match t {
            Some(mu) => s
                .with_torsional_friction(mu)
                .map_err(|e| PyValueError::new_err(chain(&e)))?,
            None => s,
        };
        Ok(Self { surface })
    }
}

/// The support polygon of contact surfaces on `plane` (default: the contacts' default plane).
#[pyfunction]
#[pyo3(signature = (contacts, plane=None))]
pub(crate) fn support_polygon_of_contacts(
    contacts: Vec<Bound<'_, ContactSurfacePy>>,
    plane: Option<[f64; 6]>,
) -> PyResult<SupportPolygonPy> {
    let surfaces: Vec<ContactSurface> = contacts.iter().map(|c| c.get().surface).collect();
    let plane = match plane {
        Some(p) => plane_arg("plane", p)?,
        None => default_plane(&surfaces).map_err(|e| PyValueError::new_err(chain(&e)))?,
    };
    let polygon = copzmp::support::support_polygon_of_contacts(&surfaces, &plane)
        .map_err(|e| PyValueError::new_err(chain(&e)))?;
    Ok(SupportPolygonPy {
        polygon,
        tolerance: None,
        lp_count: None,
    })
}

/// The pendular ZMP support area (Caron et al. 2017) for the CoM `com`, or the full one
/// (`com` None), on `plane` (default: the contacts' virtual plane).
#[pyfunction]
#[pyo3(signature = (contacts, com=None, plane=None, tolerance=1e-3))]
pub(crate) fn zmp_support_area_py(
    py: Python<'_>,
    contacts: Vec<Bound<'_, ContactSurfacePy>>,
    com: Option<[f64; 3]>,
    plane: Option<[f64; 6]>,
    tolerance: f64,
) -> PyResult<SupportPolygonPy> {
    let surfaces: Vec<ContactSurface> = contacts.iter().map(|c| c.get().surface).collect();
    let plane = match plane {
        Some(p) => plane_arg("plane", p)?,
        None => default_plane(&surfaces).map_err(|e| PyValueError::new_err(chain(&e)))?,
    };
    let settings = ZmpAreaSettings {
        tolerance,
        ..ZmpAreaSettings::default()
    };
    let area = py
        .detach(|| match com {
            Some(c) => zmp_support_area(&surfaces, &plane, &Point3::from(c), &settings),
            None => full_zmp_support_area(&surfaces, &plane, &settings),
        })
        .map_err(|e| copzmp_error(py, "error", format!("{} ({})", chain(&e), e.code())))?;
    Ok(SupportPolygonPy {
        polygon: area.polygon,
        tolerance: Some(area.tolerance),
        lp_count: Some(area.lp_count),
    })
}

/// Per row: the pendular ZMP support area for the CoM row and the margin of the point row.
/// Returns `{margin, area, status}` (status: the `ZmpAreaError` code).
#[pyfunction]
#[pyo3(signature = (contacts, coms, points, plane=None, tolerance=1e-3))]
pub(crate) fn zmp_support_margin_batch<'py>(
    py: Python<'py>,
    contacts: Vec<Bound<'_, ContactSurfacePy>>,
    coms: PyReadonlyArrayDyn<'py, f64>,
    points: PyReadonlyArrayDyn<'py, f64>,
    plane: Option<[f64; 6]>,
    tolerance: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let surfaces: Vec<ContactSurface> = contacts.iter().map(|c| c.get().surface).collect();
    let plane = match plane {
        Some(p) => plane_arg("plane", p)?,
        None => default_plane(&surfaces).map_err(|e| PyValueError::new_err(chain(&e)))?,
    };
    let c = rows::<3>("coms", &coms)?;
    let p = rows::<3>("points", &points)?;
    let n = sample_count(&[("coms", c.n, c.single), ("points", p.n, p.single)])?;
    let settings = ZmpAreaSettings {
        tolerance,
        ..ZmpAreaSettings::default()
    };
    let out = py.detach(|| {
        let mut o = Out::default();
        let (mc, ac) = (o.float("margin", 1, n), o.float("area", 1, n));
        let st = o.codes("status", n);
        for i in 0..n {
            match copzmp::support::zmp_support_margin(
                &surfaces,
                &plane,
                &Point3::from(c.get(i)),
                &Point3::from(p.get(i)),
                &settings,
            ) {
                Ok(m) => {
                    o.push(mc, &[m.margin.signed_distance]);
                    o.push(ac, &[m.area.polygon.area()]);
                    o.code(st, 0);
                }
                Err(e) => {
                    o.nan(mc);
                    o.nan(ac);
                    o.code(st, status_index(e.code()));
                }
            }
        }
        o
    });
    out.into_dict(py, n)
}

/// Adds this area's functions and classes to the extension module.
/// Friction usage per row of one contact (`support::contact_usage`): `|f_t| / (μ f_n)` in its
/// contact frame, the torsional usage when it has torsional friction, and the margin of the
/// wrench to its contact wrench cone (inner pyramid; faces after Caron, Pham & Nakamura, RSS
/// 2015). Returns `{friction_usage, torsional_usage, cwc_margin, normal_force, status,
/// cwc_status}`: `cwc_status` is the margin's own status (`degenerate_cwc` when the cone has no
/// 6-D faces); `torsional_usage` is NaN for a contact without torsional friction.
#[pyfunction]
pub(crate) fn contact_usage_batch<'py>(
    py: Python<'py>,
    contact: Bound<'_, ContactSurfacePy>,
    wrenches: PyReadonlyArrayDyn<'py, f64>,
    points: PyReadonlyArrayDyn<'py, f64>,
    min_normal_force: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let surface = contact.get().surface;
    let w = rows::<6>("wrenches", &wrenches)?;
    let p = rows::<3>("points", &points)?;
    let n = sample_count(&[("wrenches", w.n, w.single), ("points", p.n, p.single)])?;
    let cone = ContactWrenchCone::of_contact(&surface, FrictionPyramid::Inner);
    let out = py.detach(|| {
        let mut o = Out::default();
        let (fu, tu, cm, nf) = (
            o.float("friction_usage", 1, n),
            o.float("torsional_usage", 1, n),
            o.float("cwc_margin", 1, n),
            o.float("normal_force", 1, n),
        );
        let st = o.codes("status", n);
        let cst = o.codes("cwc_status", n);
        for i in 0..n {
            match contact_usage(
                &surface,
                cone.as_ref().ok(),
                &wrench(w.get(i), p.get(i)),
                min_normal_force,
            ) {
                Ok(u) => {
                    o.push(fu, &[u.friction_usage]);
                    o.push(tu, &[u.torsional_usage.unwrap_or(f64::NAN)]);
                    o.push(cm, &[u.cwc_margin.unwrap_or(f64::NAN)]);
                    o.push(nf, &[u.normal_force]);
                    o.code(st, 0);
                    let code = match &cone {
                        Err(e) => status_index(e.code()),
                        Ok(_) => 0,
                    };
                    o.code(cst, code);
                }
                Err(e) => {
                    for k in [fu, tu, cm, nf] {
                        o.nan(k);
                    }
                    o.code(st, status_index(e.code()));
                    o.code(cst, status_index(e.code()));
                }
            }
        }
        o
    });
    out.into_dict(py, n)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(support_polygon_of_contacts, m)?)?;
    m.add_function(wrap_pyfunction!(zmp_support_area_py, m)?)?;
    m.add_function(wrap_pyfunction!(zmp_support_margin_batch, m)?)?;
    m.add_function(wrap_pyfunction!(contact_usage_batch, m)?)?;
    m.add_class::<SupportPolygonPy>()?;
    m.add_class::<ContactSurfacePy>()?;
    Ok(())
}

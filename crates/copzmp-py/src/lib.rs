//! Python bindings of copzmp: array conversion only. Every physical computation is the Rust
//! library's; each function here reads numpy arrays, runs the library's per-sample function over
//! the rows with the GIL released (`Python::detach`), and returns numpy arrays.
//!
//! Conventions (the Python wrappers in `python/copzmp/__init__.py` check and convert first):
//! - wrenches are `(N, 6)` float64 `[fx fy fz mx my mz]`, world frame, N and N·m, about the rows
//!   of `points` (`(N, 3)` or one `(3,)` point, m);
//! - planes are `(N, 6)` or one `(6,)` `[px py pz nx ny nz]` (a point and a normal, world frame);
//! - a sample that cannot be computed has its status (`uint8`, an index into [`STATUS_CODES`]) set
//!   and its numbers NaN: the status says why, the numbers are never read without it.
#![forbid(unsafe_code)]

use std::error::Error;

use copzmp::algorithms::differentiate::Scheme;
use copzmp::algorithms::zmp_series::{zmp_series, ZmpOptions};
use copzmp::analysis::summary::SummaryBuilder;
use copzmp::analysis::{Pipeline, Recording};
use copzmp::balance::{
    center_of_pressure, gravito_inertial_wrench, pseudo_cop_zmp, pseudo_cop_zmp_weighted,
    stairs_cop_zmp, virtual_zmp_honda, zero_moment_point, PlaneContact, PseudoCopZmp, TerrainCase,
    Undefined,
};
use copzmp::io::c3d::{C3d, PlateOptions};
use copzmp::io::motion::Motion;
use copzmp::io::table::Table;
use copzmp::io::trial::Trial;
use copzmp::model::{BaseJoint, Model, UrdfOptions};
use copzmp::spatial::{central_axis, noncentral_axis, Plane, Point3, Pose, Rotation, Vec3, Wrench};
use copzmp::support::{
    default_plane, full_zmp_support_area, zmp_support_area, ContactSurface, PlaneFrame, Point2,
    SupportPolygon, ZmpAreaSettings,
};
use numpy::{IntoPyArray, PyArray2, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

/// Status codes: index `k` of a `status` array means `STATUS_CODES[k]`. `ok` (0) is a defined
/// value; the others are the library's `Undefined::code()`, `analysis::Status::code()`,
/// `CombineError::code()` and `ZmpAreaError::code()`, and `no_axis` for a wrench without the
/// requested axis. The last, `unknown`, stands for a code added to the library after this table.
pub const STATUS_CODES: [&str; 25] = [
    "ok",
    "no_contact",
    "non_finite",
    "opposed_planes",
    "weight_out_of_range",
    "no_axis",
    "missing_data",
    "flight",
    "no_body",
    "not_applicable",
    "too_many_planes",
    "no_footprint",
    "more_than_two_planes",
    "no_contact_surface",
    "com_not_above_plane",
    "infeasible",
    "unbounded",
    "solver_failed",
    "bad_plane",
    "polygon",
    "too_many_generators",
    "lp_budget",
    "contact",
    "bad_tolerance",
    "unknown",
];

fn status_index(code: &str) -> u8 {
    STATUS_CODES
        .iter()
        .position(|c| *c == code)
        .unwrap_or(STATUS_CODES.len() - 1) as u8
}

/// The terrain cases of `pseudo_cop_zmp` (`case` arrays), index = code.
pub const TERRAIN_CASES: [&str; 3] = ["coplanar", "parallel", "intersecting"];

fn case_index(c: TerrainCase) -> u8 {
    status_like(c.code(), &TERRAIN_CASES)
}

fn status_like(code: &str, table: &[&str]) -> u8 {
    table.iter().position(|c| *c == code).unwrap_or(255) as u8
}

// ---------------------------------------------------------------------------------------------
// Errors

/// The message of an error and of its sources, `outer: inner: …`.
fn chain(e: &dyn Error) -> String {
    let mut msg = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        let text = s.to_string();
        if !msg.contains(&text) {
            msg.push_str(": ");
            msg.push_str(&text);
        }
        source = s.source();
    }
    msg
}

/// A `copzmp.CopzmpError` (kind "error") or `copzmp.CopzmpFileError` (kind "file", also an
/// `OSError`), classes defined in `copzmp/_errors.py`.
fn copzmp_error(py: Python<'_>, kind: &str, msg: String) -> PyErr {
    let class = if kind == "file" {
        "CopzmpFileError"
    } else {
        "CopzmpError"
    };
    match py
        .import("copzmp._errors")
        .and_then(|m| m.getattr(class))
        .and_then(|c| c.call1((msg.clone(),)))
    {
        Ok(value) => PyErr::from_value(value),
        Err(_) => PyValueError::new_err(msg),
    }
}

fn file_error(py: Python<'_>, e: &dyn Error) -> PyErr {
    copzmp_error(py, "file", chain(e))
}

// ---------------------------------------------------------------------------------------------
// Array inputs

/// Rows of `K` numbers: `n` rows, or one row broadcast to every sample (`n == 1`, `single`).
#[derive(Clone, Copy)]
struct Rows<'a, const K: usize> {
    data: &'a [f64],
    n: usize,
    single: bool,
}

impl<const K: usize> Rows<'_, K> {
    #[inline]
    fn get(&self, i: usize) -> [f64; K] {
        let i = if self.single { 0 } else { i };
        let mut out = [0.0; K];
        out.copy_from_slice(&self.data[i * K..i * K + K]);
        out
    }
}

fn rows<'a, const K: usize>(
    name: &str,
    a: &'a PyReadonlyArrayDyn<'_, f64>,
) -> PyResult<Rows<'a, K>> {
    let shape = a.shape().to_vec();
    let data = a.as_slice().map_err(|_| {
        PyValueError::new_err(format!(
            "{name}: expected a C-contiguous float64 array, got a non-contiguous one of shape {shape:?}"
        ))
    })?;
    match shape[..] {
        [k] if k == K => Ok(Rows {
            data,
            n: 1,
            single: true,
        }),
        [n, k] if k == K => Ok(Rows {
            data,
            n,
            single: false,
        }),
        _ => Err(PyValueError::new_err(format!(
            "{name}: expected shape (N, {K}) or ({K},), got {shape:?}"
        ))),
    }
}

/// The common number of samples of arrays that are either `N` rows or one broadcast row.
fn sample_count(inputs: &[(&str, usize, bool)]) -> PyResult<usize> {
    let n = inputs
        .iter()
        .filter(|(_, _, single)| !single)
        .map(|(_, n, _)| *n)
        .max()
        .unwrap_or(1);
    for (_, rows, single) in inputs {
        if !single && *rows != n {
            let all: Vec<String> = inputs
                .iter()
                .map(|(name, r, s)| {
                    if *s {
                        format!("{name}: one row")
                    } else {
                        format!("{name}: {r} rows")
                    }
                })
                .collect();
            return Err(PyValueError::new_err(format!(
                "arrays have different numbers of rows ({}): give N rows or one row each",
                all.join(", ")
            )));
        }
    }
    Ok(n)
}

/// Planes of a call, built once (a single plane is normalised once, not per sample).
enum Planes {
    One(Result<Plane, Undefined>),
    Many(Vec<Result<Plane, Undefined>>),
}

impl Planes {
    #[inline]
    fn get(&self, i: usize) -> Result<Plane, Undefined> {
        match self {
            Planes::One(p) => *p,
            Planes::Many(v) => v[i],
        }
    }
}

fn plane_of(row: [f64; 6], name: &str, index: usize) -> PyResult<Result<Plane, Undefined>> {
    if !row.iter().all(|v| v.is_finite()) {
        return Ok(Err(Undefined::NonFinite { what: "plane" }));
    }
    Plane::new(
        Point3::new(row[0], row[1], row[2]),
        Vec3::new(row[3], row[4], row[5]),
    )
    .map(Ok)
    .map_err(|e| PyValueError::new_err(format!("{name} row {index}: {}", chain(&e))))
}

fn planes(name: &str, r: &Rows<'_, 6>) -> PyResult<Planes> {
    if r.single {
        return Ok(Planes::One(plane_of(r.get(0), name, 0)?));
    }
    (0..r.n)
        .map(|i| plane_of(r.get(i), name, i))
        .collect::<PyResult<Vec<_>>>()
        .map(Planes::Many)
}

#[inline]
fn wrench(w: [f64; 6], p: [f64; 3]) -> Wrench {
    Wrench::new(
        Vec3::new(w[0], w[1], w[2]),
        Vec3::new(w[3], w[4], w[5]),
        Point3::new(p[0], p[1], p[2]),
    )
}

// ---------------------------------------------------------------------------------------------
// Array outputs

/// Output columns of a batch call: `(name, values, width)`; width 0 is a `uint8` status column.
#[derive(Default)]
struct Out {
    float: Vec<(&'static str, Vec<f64>, usize)>,
    codes: Vec<(&'static str, Vec<u8>)>,
}

impl Out {
    fn float(&mut self, name: &'static str, width: usize, n: usize) -> usize {
        self.float
            .push((name, Vec::with_capacity(n * width), width));
        self.float.len() - 1
    }
    fn codes(&mut self, name: &'static str, n: usize) -> usize {
        self.codes.push((name, Vec::with_capacity(n)));
        self.codes.len() - 1
    }
    #[inline]
    fn push(&mut self, col: usize, values: &[f64]) {
        self.float[col].1.extend_from_slice(values);
    }
    #[inline]
    fn nan(&mut self, col: usize) {
        let w = self.float[col].2;
        let v = &mut self.float[col].1;
        v.extend(std::iter::repeat_n(f64::NAN, w));
    }
    #[inline]
    fn code(&mut self, col: usize, c: u8) {
        self.codes[col].1.push(c);
    }

    fn into_dict(self, py: Python<'_>, n: usize) -> PyResult<Bound<'_, PyDict>> {
        let d = PyDict::new(py);
        for (name, values, width) in self.float {
            let a = values.into_pyarray(py);
            if width == 1 {
                d.set_item(name, a)?;
            } else {
                d.set_item(name, a.reshape([n, width])?)?;
            }
        }
        for (name, values) in self.codes {
            d.set_item(name, values.into_pyarray(py))?;
        }
        Ok(d)
    }
}

#[inline]
fn p3(p: &Point3) -> [f64; 3] {
    [p.x, p.y, p.z]
}

#[inline]
fn v3(v: &Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

// ---------------------------------------------------------------------------------------------
// Balance points

/// Eq. (13) per row. Returns `{point, normal_force, friction_force, free_moment, status}`.
#[pyfunction]
fn center_of_pressure_batch<'py>(
    py: Python<'py>,
    wrenches: PyReadonlyArrayDyn<'py, f64>,
    points: PyReadonlyArrayDyn<'py, f64>,
    planes_: PyReadonlyArrayDyn<'py, f64>,
    min_normal_force: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let w = rows::<6>("wrenches", &wrenches)?;
    let p = rows::<3>("points", &points)?;
    let pl = rows::<6>("plane", &planes_)?;
    let n = sample_count(&[
        ("wrenches", w.n, w.single),
        ("points", p.n, p.single),
        ("plane", pl.n, pl.single),
    ])?;
    let planes = planes("plane", &pl)?;
    let out = py.detach(|| {
        let mut o = Out::default();
        let (cp, fn_, ff, fm) = (
            o.float("point", 3, n),
            o.float("normal_force", 1, n),
            o.float("friction_force", 3, n),
            o.float("free_moment", 1, n),
        );
        let st = o.codes("status", n);
        for i in 0..n {
            let r = planes.get(i).and_then(|plane| {
                center_of_pressure(&wrench(w.get(i), p.get(i)), &plane, min_normal_force)
            });
            match r {
                Ok(c) => {
                    o.push(cp, &p3(&c.point));
                    o.push(fn_, &[c.normal_force]);
                    o.push(ff, &v3(&c.friction_force));
                    o.push(fm, &[c.free_moment]);
                    o.code(st, 0);
                }
                Err(e) => {
                    for c in [cp, fn_, ff, fm] {
                        o.nan(c);
                    }
                    o.code(st, status_index(e.code()));
                }
            }
        }
        o
    });
    out.into_dict(py, n)
}

/// Eq. (20) per row. Returns `{point, normal_force, normal_moment, status}`.
#[pyfunction]
fn zero_moment_point_batch<'py>(
    py: Python<'py>,
    wrenches: PyReadonlyArrayDyn<'py, f64>,
    points: PyReadonlyArrayDyn<'py, f64>,
    planes_: PyReadonlyArrayDyn<'py, f64>,
    min_normal_force: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let w = rows::<6>("gravito_inertial", &wrenches)?;
    let p = rows::<3>("points", &points)?;
    let pl = rows::<6>("plane", &planes_)?;
    let n = sample_count(&[
        ("gravito_inertial", w.n, w.single),
        ("points", p.n, p.single),
        ("plane", pl.n, pl.single),
    ])?;
    let planes = planes("plane", &pl)?;
    let out = py.detach(|| {
        let mut o = Out::default();
        let (zp, nf, nm) = (
            o.float("point", 3, n),
            o.float("normal_force", 1, n),
            o.float("normal_moment", 1, n),
        );
        let st = o.codes("status", n);
        for i in 0..n {
            let r = planes.get(i).and_then(|plane| {
                zero_moment_point(&wrench(w.get(i), p.get(i)), &plane, min_normal_force)
            });
            match r {
                Ok(z) => {
                    o.push(zp, &p3(&z.point));
                    o.push(nf, &[z.normal_force]);
                    o.push(nm, &[z.normal_moment]);
                    o.code(st, 0);
                }
                Err(e) => {
                    for c in [zp, nf, nm] {
                        o.nan(c);
                    }
                    o.code(st, status_index(e.code()));
                }
            }
        }
        o
    });
    out.into_dict(py, n)
}

/// Eqs. (8)–(9) per row. Returns `{wrench (N, 6), point (N, 3)}` (the wrench is about the CoM).
#[pyfunction]
fn gravito_inertial_wrench_batch<'py>(
    py: Python<'py>,
    mass: f64,
    com: PyReadonlyArrayDyn<'py, f64>,
    com_acceleration: PyReadonlyArrayDyn<'py, f64>,
    angular_momentum_rate: PyReadonlyArrayDyn<'py, f64>,
    gravity: [f64; 3],
) -> PyResult<Bound<'py, PyDict>> {
    let c = rows::<3>("com", &com)?;
    let a = rows::<3>("com_acceleration", &com_acceleration)?;
    let h = rows::<3>("angular_momentum_rate", &angular_momentum_rate)?;
    let n = sample_count(&[
        ("com", c.n, c.single),
        ("com_acceleration", a.n, a.single),
        ("angular_momentum_rate", h.n, h.single),
    ])?;
    let g = Vec3::from(gravity);
    let out = py.detach(|| {
        let mut o = Out::default();
        let (wc, pc) = (o.float("wrench", 6, n), o.float("point", 3, n));
        for i in 0..n {
            let gi = gravito_inertial_wrench(
                mass,
                Point3::from(c.get(i)),
                Vec3::from(a.get(i)),
                Vec3::from(h.get(i)),
                g,
            );
            let v = gi.to_vector6();
            o.push(wc, v.as_slice());
            o.push(pc, &p3(&gi.point));
        }
        o
    });
    out.into_dict(py, n)
}

/// The two contacts of a two-plane function, row `i`.
struct TwoContacts<'a> {
    w1: Rows<'a, 6>,
    p1: Rows<'a, 3>,
    pl1: Planes,
    w2: Rows<'a, 6>,
    p2: Rows<'a, 3>,
    pl2: Planes,
}

impl TwoContacts<'_> {
    #[inline]
    fn get(&self, i: usize) -> Result<(PlaneContact, PlaneContact), Undefined> {
        Ok((
            PlaneContact {
                wrench: wrench(self.w1.get(i), self.p1.get(i)),
                plane: self.pl1.get(i)?,
            },
            PlaneContact {
                wrench: wrench(self.w2.get(i), self.p2.get(i)),
                plane: self.pl2.get(i)?,
            },
        ))
    }
}

#[allow(clippy::too_many_arguments)]
fn two_contacts<'a>(
    w1: &'a PyReadonlyArrayDyn<'_, f64>,
    p1: &'a PyReadonlyArrayDyn<'_, f64>,
    pl1: &'a PyReadonlyArrayDyn<'_, f64>,
    w2: &'a PyReadonlyArrayDyn<'_, f64>,
    p2: &'a PyReadonlyArrayDyn<'_, f64>,
    pl2: &'a PyReadonlyArrayDyn<'_, f64>,
    extra: &[(&str, usize, bool)],
) -> PyResult<(TwoContacts<'a>, usize)> {
    let w1 = rows::<6>("wrenches1", w1)?;
    let p1 = rows::<3>("points1", p1)?;
    let pl1 = rows::<6>("plane1", pl1)?;
    let w2 = rows::<6>("wrenches2", w2)?;
    let p2 = rows::<3>("points2", p2)?;
    let pl2 = rows::<6>("plane2", pl2)?;
    let mut all = vec![
        ("wrenches1", w1.n, w1.single),
        ("points1", p1.n, p1.single),
        ("plane1", pl1.n, pl1.single),
        ("wrenches2", w2.n, w2.single),
        ("points2", p2.n, p2.single),
        ("plane2", pl2.n, pl2.single),
    ];
    all.extend_from_slice(extra);
    let n = sample_count(&all)?;
    Ok((
        TwoContacts {
            w1,
            p1,
            pl1: planes("plane1", &pl1)?,
            w2,
            p2,
            pl2: planes("plane2", &pl2)?,
        },
        n,
    ))
}

fn scalars<'a>(name: &str, a: &'a PyReadonlyArrayDyn<'_, f64>) -> PyResult<Rows<'a, 1>> {
    let shape = a.shape().to_vec();
    let data = a.as_slice().map_err(|_| {
        PyValueError::new_err(format!("{name}: expected a C-contiguous float64 array"))
    })?;
    match shape[..] {
        [] => Ok(Rows {
            data,
            n: 1,
            single: true,
        }),
        [n] => Ok(Rows {
            data,
            n,
            single: n == 1,
        }),
        _ => Err(PyValueError::new_err(format!(
            "{name}: expected shape (N,) or a scalar, got {shape:?}"
        ))),
    }
}

/// Eqs. (25)–(35) per row: `mode` is "pressure" (eq. 26, the pressure weights), "weighted"
/// (eq. 30 with `weight` = α2 per row) or "stairs" (eqs. 34–35). Returns `{point, normal,
/// normal_force, free_moment, weights (N, 2), case, status}`.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn pseudo_cop_zmp_batch<'py>(
    py: Python<'py>,
    wrenches1: PyReadonlyArrayDyn<'py, f64>,
    points1: PyReadonlyArrayDyn<'py, f64>,
    plane1: PyReadonlyArrayDyn<'py, f64>,
    wrenches2: PyReadonlyArrayDyn<'py, f64>,
    points2: PyReadonlyArrayDyn<'py, f64>,
    plane2: PyReadonlyArrayDyn<'py, f64>,
    mode: &str,
    weight: PyReadonlyArrayDyn<'py, f64>,
    min_normal_force: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let wt = scalars("weight", &weight)?;
    let (tc, n) = two_contacts(
        &wrenches1,
        &points1,
        &plane1,
        &wrenches2,
        &points2,
        &plane2,
        &[("weight", wt.n, wt.single)],
    )?;
    let which = match mode {
        "pressure" => 0,
        "weighted" => 1,
        "stairs" => 2,
        other => {
            return Err(PyValueError::new_err(format!(
                "mode: expected \"pressure\", \"weighted\" or \"stairs\", got {other:?}"
            )))
        }
    };
    let out = py.detach(|| {
        let mut o = Out::default();
        let (cp, nn, nf, fm, ws) = (
            o.float("point", 3, n),
            o.float("normal", 3, n),
            o.float("normal_force", 1, n),
            o.float("free_moment", 1, n),
            o.float("weights", 2, n),
        );
        let (case, st) = (o.codes("case", n), o.codes("status", n));
        for i in 0..n {
            let r: Result<PseudoCopZmp, Undefined> = tc.get(i).and_then(|(a, b)| match which {
                0 => pseudo_cop_zmp(&a, &b, min_normal_force),
                1 => pseudo_cop_zmp_weighted(&a, &b, wt.get(i)[0], min_normal_force),
                _ => stairs_cop_zmp(&a, &b, min_normal_force),
            });
            match r {
                Ok(c) => {
                    o.push(cp, &p3(&c.cop.point));
                    o.push(nn, &v3(&c.cop.plane.normal));
                    o.push(nf, &[c.cop.normal_force]);
                    o.push(fm, &[c.cop.free_moment]);
                    o.push(ws, &c.weights);
                    o.code(case, case_index(c.case));
                    o.code(st, 0);
                }
                Err(e) => {
                    for c in [cp, nn, nf, fm, ws] {
                        o.nan(c);
                    }
                    o.code(case, 255);
                    o.code(st, status_index(e.code()));
                }
            }
        }
        o
    });
    out.into_dict(py, n)
}

/// Eqs. (23)–(24) per row. Returns `{point, normal, h, violation_angle, status}`.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn virtual_zmp_honda_batch<'py>(
    py: Python<'py>,
    wrenches1: PyReadonlyArrayDyn<'py, f64>,
    points1: PyReadonlyArrayDyn<'py, f64>,
    plane1: PyReadonlyArrayDyn<'py, f64>,
    wrenches2: PyReadonlyArrayDyn<'py, f64>,
    points2: PyReadonlyArrayDyn<'py, f64>,
    plane2: PyReadonlyArrayDyn<'py, f64>,
    h: PyReadonlyArrayDyn<'py, f64>,
    min_normal_force: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let hs = scalars("h", &h)?;
    let (tc, n) = two_contacts(
        &wrenches1,
        &points1,
        &plane1,
        &wrenches2,
        &points2,
        &plane2,
        &[("h", hs.n, hs.single)],
    )?;
    let out = py.detach(|| {
        let mut o = Out::default();
        let (cp, nn, hh, va) = (
            o.float("point", 3, n),
            o.float("normal", 3, n),
            o.float("h", 1, n),
            o.float("violation_angle", 1, n),
        );
        let st = o.codes("status", n);
        for i in 0..n {
            let r = tc
                .get(i)
                .and_then(|(a, b)| virtual_zmp_honda(&a, &b, hs.get(i)[0], min_normal_force));
            match r {
                Ok(v) => {
                    o.push(cp, &p3(&v.point));
                    o.push(nn, &v3(&v.normal));
                    o.push(hh, &[v.h]);
                    o.push(va, &[v.violation_angle]);
                    o.code(st, 0);
                }
                Err(e) => {
                    for c in [cp, nn, hh, va] {
                        o.nan(c);
                    }
                    o.code(st, status_index(e.code()));
                }
            }
        }
        o
    });
    out.into_dict(py, n)
}

/// Appendix I-A per row: the central axis (`directions` empty) or the noncentral axis for the
/// rows of `directions`. Returns `{point, direction, status}` (`no_axis` when there is none).
#[pyfunction]
fn axis_batch<'py>(
    py: Python<'py>,
    wrenches: PyReadonlyArrayDyn<'py, f64>,
    points: PyReadonlyArrayDyn<'py, f64>,
    directions: Option<PyReadonlyArrayDyn<'py, f64>>,
    min_force: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let w = rows::<6>("wrenches", &wrenches)?;
    let p = rows::<3>("points", &points)?;
    let d = directions
        .as_ref()
        .map(|d| rows::<3>("direction", d))
        .transpose()?;
    let mut shapes = vec![("wrenches", w.n, w.single), ("points", p.n, p.single)];
    if let Some(d) = &d {
        shapes.push(("direction", d.n, d.single));
    }
    let n = sample_count(&shapes)?;
    let no_axis = status_index("no_axis");
    let out = py.detach(|| {
        let mut o = Out::default();
        let (pc, dc) = (o.float("point", 3, n), o.float("direction", 3, n));
        let st = o.codes("status", n);
        for i in 0..n {
            let wr = wrench(w.get(i), p.get(i));
            let axis = match &d {
                None => central_axis(&wr, min_force),
                Some(d) => noncentral_axis(&wr, &Vec3::from(d.get(i)), min_force),
            };
            match axis {
                Some(a) => {
                    o.push(pc, &p3(&a.point));
                    o.push(dc, &v3(&a.direction));
                    o.code(st, 0);
                }
                None => {
                    o.nan(pc);
                    o.nan(dc);
                    o.code(st, no_axis);
                }
            }
        }
        o
    });
    out.into_dict(py, n)
}

// ---------------------------------------------------------------------------------------------
// Support regions

fn plane_arg(name: &str, row: [f64; 6]) -> PyResult<Plane> {
    match plane_of(row, name, 0)? {
        Ok(p) => Ok(p),
        Err(_) => Err(PyValueError::new_err(format!("{name}: not finite"))),
    }
}

fn points_arg(name: &str, a: &PyReadonlyArrayDyn<'_, f64>) -> PyResult<Vec<Point3>> {
    let r = rows::<3>(name, a)?;
    Ok((0..r.n).map(|i| Point3::from(r.get(i))).collect())
}

/// A convex support polygon on a plane (Section III-C): the hull of contact points projected on
/// the plane, or a ZMP support area.
#[pyclass(module = "copzmp._copzmp", frozen)]
struct SupportPolygonPy {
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

fn pose_arg(name: &str, m: [[f64; 4]; 4]) -> PyResult<Pose> {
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
struct ContactSurfacePy {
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
fn support_polygon_of_contacts(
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
fn zmp_support_area_py(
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
fn zmp_support_margin_batch<'py>(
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

// ---------------------------------------------------------------------------------------------
// Model

/// A multibody model loaded from URDF (immutable; the per-sample workspaces live in the library's
/// series functions).
#[pyclass(module = "copzmp._copzmp", frozen)]
struct ModelPy {
    model: Model,
}

/// CSV text of named columns (Rust's shortest round-trip float form; NaN is an empty cell,
/// which the table reader records as missing).
fn csv_of_columns(names: &[String], values: &[f64], n: usize) -> String {
    use std::fmt::Write;
    let k = names.len();
    let mut s = String::with_capacity(n * k * 12 + 64);
    s.push_str(&names.join(","));
    s.push('\n');
    for i in 0..n {
        for j in 0..k {
            if j > 0 {
                s.push(',');
            }
            let v = values[i * k + j];
            if v.is_finite() {
                let _ = write!(s, "{v}");
            }
        }
        s.push('\n');
    }
    s
}

#[pymethods]
impl ModelPy {
    /// Loads a URDF file; `floating_base` False fixes the root link to the world.
    #[staticmethod]
    #[pyo3(signature = (path, floating_base=true))]
    fn from_urdf(py: Python<'_>, path: std::path::PathBuf, floating_base: bool) -> PyResult<Self> {
        let base = if floating_base {
            BaseJoint::Floating
        } else {
            BaseJoint::Fixed
        };
        let model = py
            .detach(|| Model::from_urdf_file_with(&path, &UrdfOptions::with_base(base)))
            .map_err(|e| file_error(py, &e))?;
        Ok(Self { model })
    }

    /// Model name.
    #[getter]
    fn name(&self) -> String {
        self.model.name().to_owned()
    }

    /// Total mass, kg.
    #[getter]
    fn total_mass(&self) -> f64 {
        self.model.total_mass()
    }

    /// True for a floating base.
    #[getter]
    fn floating_base(&self) -> bool {
        self.model.base() == BaseJoint::Floating
    }

    /// Joint names, in model order (the motion columns).
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.model.joint_names().map(str::to_owned).collect()
    }

    /// The ZMP series of a motion given as columns `names` and rows `values` (N, K): per sample
    /// eqs. (8)–(9) and (20). Returns `{time, mass, com, com_acceleration,
    /// angular_momentum_rate, wrench, zmp, normal_force, status}`.
    #[pyo3(signature = (names, values, plane, min_normal_force, gravity, differentiate="central"))]
    #[allow(clippy::too_many_arguments)] // the Python signature
    fn motion_series<'py>(
        &self,
        py: Python<'py>,
        names: Vec<String>,
        values: PyReadonlyArrayDyn<'py, f64>,
        plane: [f64; 6],
        min_normal_force: f64,
        gravity: [f64; 3],
        differentiate: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        let shape = values.shape().to_vec();
        let k = names.len();
        let n = match shape[..] {
            [n, kk] if kk == k => n,
            _ => {
                return Err(PyValueError::new_err(format!(
                    "motion: expected values of shape (N, {k}) for {k} column names, got {shape:?}"
                )))
            }
        };
        let data = values
            .as_slice()
            .map_err(|_| PyValueError::new_err("motion: expected a C-contiguous float64 array"))?;
        let scheme = Scheme::parse(differentiate)
            .map_err(|e| PyValueError::new_err(format!("differentiate: {}", chain(&e))))?;
        let options = ZmpOptions {
            plane: plane_arg("plane", plane)?,
            min_normal_force,
            gravity: Vec3::from(gravity),
        };
        let model = &self.model;
        let result = py.detach(|| {
            let text = csv_of_columns(&names, data, n);
            let table = Table::from_reader("<motion>", text.as_bytes()).map_err(|e| chain(&e))?;
            let motion = Motion::from_table(model, &table, scheme).map_err(|e| chain(&e))?;
            let series = zmp_series(model, &motion, &options).map_err(|e| chain(&e))?;
            let mut o = Out::default();
            let m = series.len();
            let cols = [
                o.float("time", 1, m),
                o.float("mass", 1, m),
                o.float("com", 3, m),
                o.float("com_acceleration", 3, m),
                o.float("angular_momentum_rate", 3, m),
                o.float("wrench", 6, m),
                o.float("zmp", 3, m),
                o.float("normal_force", 1, m),
            ];
            let st = o.codes("status", m);
            for s in &series {
                let c = &s.centroidal;
                o.push(cols[0], &[s.time]);
                o.push(cols[1], &[c.mass]);
                o.push(cols[2], &p3(&c.com));
                o.push(cols[3], &v3(&c.com_acceleration));
                o.push(cols[4], &v3(&c.angular_momentum_rate));
                o.push(
                    cols[5],
                    c.gravito_inertial_wrench(options.gravity)
                        .to_vector6()
                        .as_slice(),
                );
                match &s.zmp {
                    Ok(z) => {
                        o.push(cols[6], &p3(&z.point));
                        o.push(cols[7], &[z.normal_force]);
                        o.code(st, 0);
                    }
                    Err(e) => {
                        o.nan(cols[6]);
                        o.nan(cols[7]);
                        o.code(st, status_index(e.code()));
                    }
                }
            }
            Ok::<_, String>((o, m))
        });
        match result {
            Ok((o, m)) => o.into_dict(py, m),
            Err(msg) => Err(copzmp_error(py, "error", msg)),
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "Model({:?}, {} joints, {:.3} kg, {} base)",
            self.model.name(),
            self.model.joint_count(),
            self.model.total_mass(),
            if self.floating_base() {
                "floating"
            } else {
                "fixed"
            }
        )
    }
}

// ---------------------------------------------------------------------------------------------
// C3D force plates

/// Every analog sample of every force plate of a C3D file, lab frame, SI. Returns `{time (N,),
/// force (N, P, 3), moment (N, P, 3) about the plate surface centre, cop (N, P, 3), normal_force
/// (N, P), free_moment (N, P), cop_status (N, P), combined_cop (N, 3), combined_status (N,),
/// plate_corners (P, 4, 3), plate_normal (P, 3)}`.
#[pyfunction]
#[pyo3(signature = (path, threshold, zero_baseline=false))]
fn read_c3d_plates<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    threshold: f64,
    zero_baseline: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let options = PlateOptions {
        threshold,
        zero_baseline,
        ..PlateOptions::default()
    };
    let series = py
        .detach(|| C3d::read(&path).and_then(|f| f.force_plate_series(&options)))
        .map_err(|e| file_error(py, &e))?;
    let n = series.len();
    let np = series.plates.len();
    let (o, plates) = py.detach(|| {
        let mut o = Out::default();
        let np_n = n * np;
        let cols = [
            o.float("time", 1, n),
            o.float("force", 3, np_n),
            o.float("moment", 3, np_n),
            o.float("cop", 3, np_n),
            o.float("normal_force", 1, np_n),
            o.float("free_moment", 1, np_n),
            o.float("combined_cop", 3, n),
        ];
        let (cs, ccs) = (o.codes("cop_status", np_n), o.codes("combined_status", n));
        for k in 0..n {
            o.push(cols[0], &[series.time(k)]);
            for p in 0..np {
                let s = series.sample(k, p);
                o.push(cols[1], &v3(&s.wrench.force));
                o.push(cols[2], &v3(&s.wrench.moment));
                match &s.cop {
                    Ok(c) => {
                        o.push(cols[3], &p3(&c.point));
                        o.push(cols[4], &[c.normal_force]);
                        o.push(cols[5], &[c.free_moment]);
                        o.code(cs, 0);
                    }
                    Err(e) => {
                        o.nan(cols[3]);
                        // The normal force is still known when the plate is merely unloaded.
                        let nf = s.wrench.force.dot(&s.surface.normal);
                        o.push(cols[4], &[nf]);
                        o.nan(cols[5]);
                        o.code(cs, status_index(e.code()));
                    }
                }
            }
            match &series.combined[k] {
                Ok(c) => {
                    o.push(cols[6], &p3(&c.point()));
                    o.code(ccs, 0);
                }
                Err(e) => {
                    o.nan(cols[6]);
                    o.code(ccs, status_index(e.code()));
                }
            }
        }
        let plates: Vec<(Vec<f64>, [f64; 3])> = series
            .plates
            .iter()
            .enumerate()
            .map(|(i, p)| {
                // Sample 0 of plate i is at index i (sample-major); its surface is the plate's.
                let s = series.samples.get(i).map(|s| s.surface);
                let normal = s.map(|s| v3(&s.normal)).unwrap_or([f64::NAN; 3]);
                (p.plate.corners.iter().flat_map(p3).collect(), normal)
            })
            .collect();
        (o, plates)
    });
    let d = PyDict::new(py);
    for (name, values, width) in o.float {
        let a = values.into_pyarray(py);
        match (name, width) {
            ("time", _) | ("combined_cop", _) if width == 1 => d.set_item(name, a)?,
            ("combined_cop", _) => d.set_item(name, a.reshape([n, 3])?)?,
            (_, 1) => d.set_item(name, a.reshape([n, np])?)?,
            _ => d.set_item(name, a.reshape([n, np, width])?)?,
        }
    }
    for (name, values) in o.codes {
        let a = values.into_pyarray(py);
        if name == "cop_status" {
            d.set_item(name, a.reshape([n, np])?)?;
        } else {
            d.set_item(name, a)?;
        }
    }
    let corners: Vec<f64> = plates.iter().flat_map(|(c, _)| c.iter().copied()).collect();
    let normals: Vec<f64> = plates
        .iter()
        .flat_map(|(_, nn)| nn.iter().copied())
        .collect();
    d.set_item(
        "plate_corners",
        corners.into_pyarray(py).reshape([np, 4, 3])?,
    )?;
    d.set_item("plate_normal", normals.into_pyarray(py).reshape([np, 3])?)?;
    d.set_item("rate", series.rate)?;
    Ok(d)
}

// ---------------------------------------------------------------------------------------------
// Trial runner

/// A column of `analyze`: numbers, or codes (status, phase, terrain, loaded) interned as indices
/// into the column's own table of strings.
enum Column {
    Float(Vec<f64>),
    Code(Vec<u32>, Vec<String>),
}

fn is_code_column(name: &str) -> bool {
    name == "phase" || name == "terrain" || name == "loaded" || name.ends_with("status")
}

/// Runs a trial file through the library's pipeline (no files written). Each sample's row is the
/// library's own `analysis::output::write_row` (the CLI's `timeseries.csv` line), split into
/// columns: numbers are read back exactly (the row holds shortest round-trip floats), an empty
/// cell is NaN (its status column says why), code columns are interned. Returns `(columns,
/// summary_json)`, `columns` a list of `(name, values)` or `(name, (indices, table))`.
#[pyfunction]
#[pyo3(signature = (trial, zmp_area=true))]
fn analyze_trial<'py>(
    py: Python<'py>,
    trial: std::path::PathBuf,
    zmp_area: bool,
) -> PyResult<Bound<'py, PyTuple>> {
    let result = py.detach(|| -> Result<_, (&'static str, String)> {
        let spec = Trial::read(&trial).map_err(|e| ("file", chain(&e)))?;
        let recording = Recording::load(&spec).map_err(|e| ("file", chain(&e)))?;
        let names: Vec<String> = spec.contacts.iter().map(|c| c.name.clone()).collect();
        // The same pipeline as `copzmp analyze` (ZMP support area on when a contact has friction).
        let pipeline = copzmp::analysis::batch::pipeline_for(&recording, zmp_area);
        let n = recording.samples();
        let mut summary = SummaryBuilder::new(
            &spec.name,
            &spec.description,
            &spec.path.display().to_string(),
            &recording.time,
            &names,
        );
        let header = copzmp::analysis::output::header(&names);
        let col_names: Vec<String> = header.split(',').map(str::to_owned).collect();
        let mut cols: Vec<Column> = col_names
            .iter()
            .map(|c| {
                if is_code_column(c) {
                    Column::Code(Vec::with_capacity(n), Vec::new())
                } else {
                    Column::Float(Vec::with_capacity(n))
                }
            })
            .collect();
        let mut line: Vec<u8> = Vec::with_capacity(4096);
        let run = pipeline.run(&recording, |s, contacts, _| {
            line.clear();
            copzmp::analysis::output::write_row(&mut line, s, contacts, &names)
                .map_err(|e| ("error", e.to_string()))?;
            let text = std::str::from_utf8(&line).map_err(|e| ("error", e.to_string()))?;
            let cells = text.trim_end_matches('\n').split(',');
            let mut count = 0;
            for (j, (cell, col)) in cells.zip(cols.iter_mut()).enumerate() {
                count += 1;
                match col {
                    Column::Float(v) => v.push(if cell.is_empty() {
                        f64::NAN
                    } else {
                        cell.parse::<f64>().map_err(|_| {
                            (
                                "error",
                                format!(
                                    "column `{}` of sample {}: {cell:?} is not a number",
                                    col_names[j], s.index
                                ),
                            )
                        })?
                    }),
                    Column::Code(v, table) => {
                        let k = match table.iter().position(|t| t == cell) {
                            Some(k) => k,
                            None => {
                                table.push(cell.to_owned());
                                table.len() - 1
                            }
                        };
                        v.push(k as u32);
                    }
                }
            }
            if count != col_names.len() {
                return Err((
                    "error",
                    format!(
                        "sample {}: {count} cells for {} columns",
                        s.index,
                        col_names.len()
                    ),
                ));
            }
            summary.add(s, contacts);
            Ok(())
        });
        run?;
        let summary = summary.finish();
        let json = serde_json::to_string(&summary).map_err(|e| ("error", e.to_string()))?;
        Ok((col_names, cols, json))
    });
    let (col_names, cols, json) = result.map_err(|(kind, msg)| copzmp_error(py, kind, msg))?;
    let list = PyList::empty(py);
    for (name, col) in col_names.iter().zip(cols) {
        match col {
            Column::Float(v) => list.append((name, v.into_pyarray(py)))?,
            Column::Code(v, table) => list.append((name, (v.into_pyarray(py), table)))?,
        }
    }
    PyTuple::new(py, [list.into_any(), json.into_pyobject(py)?.into_any()])
}

// ---------------------------------------------------------------------------------------------

/// The extension module `copzmp._copzmp` (the public API is `copzmp`, in Python).
#[pymodule]
fn _copzmp(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(center_of_pressure_batch, m)?)?;
    m.add_function(wrap_pyfunction!(zero_moment_point_batch, m)?)?;
    m.add_function(wrap_pyfunction!(gravito_inertial_wrench_batch, m)?)?;
    m.add_function(wrap_pyfunction!(pseudo_cop_zmp_batch, m)?)?;
    m.add_function(wrap_pyfunction!(virtual_zmp_honda_batch, m)?)?;
    m.add_function(wrap_pyfunction!(axis_batch, m)?)?;
    m.add_function(wrap_pyfunction!(support_polygon_of_contacts, m)?)?;
    m.add_function(wrap_pyfunction!(zmp_support_area_py, m)?)?;
    m.add_function(wrap_pyfunction!(zmp_support_margin_batch, m)?)?;
    m.add_function(wrap_pyfunction!(read_c3d_plates, m)?)?;
    m.add_function(wrap_pyfunction!(analyze_trial, m)?)?;
    m.add_class::<SupportPolygonPy>()?;
    m.add_class::<ContactSurfacePy>()?;
    m.add_class::<ModelPy>()?;
    m.add("STATUS_CODES", STATUS_CODES.to_vec())?;
    m.add("TERRAIN_CASES", TERRAIN_CASES.to_vec())?;
    m.add(
        "DEFAULT_MIN_NORMAL_FORCE",
        copzmp::balance::DEFAULT_MIN_NORMAL_FORCE,
    )?;
    m.add(
        "DEFAULT_PLATE_THRESHOLD",
        copzmp::contact::force_plate::DEFAULT_PLATE_THRESHOLD,
    )?;
    Ok(())
}

//! Balance points: CoP, ZMP, gravito-inertial wrench, pseudo-CoP-ZMP, Honda, axes (library `balance`, `spatial::axis`).

use crate::convert::*;
use copzmp::balance::{
    capture_point, center_of_pressure, gravito_inertial_wrench, pseudo_cop_zmp,
    pseudo_cop_zmp_weighted, stairs_cop_zmp, virtual_zmp_honda, zero_moment_point, PlaneContact,
    PseudoCopZmp, Undefined,
};
use copzmp::spatial::{central_axis, noncentral_axis, Point3, Vec3};
use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

// Balance points

/// Eq. (13) per row. Returns `{point, normal_force, friction_force, free_moment, status}`.
#[pyfunction]
pub(crate) fn center_of_pressure_batch<'py>(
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
pub(crate) fn zero_moment_point_batch<'py>(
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
pub(crate) fn gravito_inertial_wrench_batch<'py>(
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
pub(crate) struct TwoContacts<'a> {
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
pub(crate) fn two_contacts<'a>(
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

pub(crate) fn scalars<'a>(name: &str, a: &'a PyReadonlyArrayDyn<'_, f64>) -> PyResult<Rows<'a, 1>> {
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
pub(crate) fn pseudo_cop_zmp_batch<'py>(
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
pub(crate) fn virtual_zmp_honda_batch<'py>(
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
pub(crate) fn axis_batch<'py>(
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

/// Adds this area's functions and classes to the extension module.
/// The capture point (DCM) per row (`balance::capture_point`; Pratt et al. 2006, Englsberger
/// et al. 2015): `ξ = c + ċ/ω`, `ω = √(|g|/h)`, `h` the CoM height above the plane along its
/// normal. Returns `{point (N, 3)` (on the plane), `dcm (N, 3)`, `omega (N,)`, `status}`.
#[pyfunction]
pub(crate) fn capture_point_batch<'py>(
    py: Python<'py>,
    com: PyReadonlyArrayDyn<'py, f64>,
    com_velocity: PyReadonlyArrayDyn<'py, f64>,
    planes_: PyReadonlyArrayDyn<'py, f64>,
    gravity: [f64; 3],
) -> PyResult<Bound<'py, PyDict>> {
    let c = rows::<3>("com", &com)?;
    let v = rows::<3>("com_velocity", &com_velocity)?;
    let pl = rows::<6>("plane", &planes_)?;
    let n = sample_count(&[
        ("com", c.n, c.single),
        ("com_velocity", v.n, v.single),
        ("plane", pl.n, pl.single),
    ])?;
    let planes = planes("plane", &pl)?;
    let g = Vec3::from(gravity);
    let out = py.detach(|| {
        let mut o = Out::default();
        let (cp, dc, om) = (
            o.float("point", 3, n),
            o.float("dcm", 3, n),
            o.float("omega", 1, n),
        );
        let st = o.codes("status", n);
        for i in 0..n {
            let r = planes.get(i).and_then(|plane| {
                capture_point(&Point3::from(c.get(i)), &Vec3::from(v.get(i)), &plane, &g)
            });
            match r {
                Ok(x) => {
                    o.push(cp, &p3(&x.point));
                    o.push(dc, &p3(&x.dcm));
                    o.push(om, &[x.omega]);
                    o.code(st, 0);
                }
                Err(e) => {
                    for k in [cp, dc, om] {
                        o.nan(k);
                    }
                    o.code(st, status_index(e.code()));
                }
            }
        }
        o
    });
    out.into_dict(py, n)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(center_of_pressure_batch, m)?)?;
    m.add_function(wrap_pyfunction!(zero_moment_point_batch, m)?)?;
    m.add_function(wrap_pyfunction!(gravito_inertial_wrench_batch, m)?)?;
    m.add_function(wrap_pyfunction!(pseudo_cop_zmp_batch, m)?)?;
    m.add_function(wrap_pyfunction!(virtual_zmp_honda_batch, m)?)?;
    m.add_function(wrap_pyfunction!(axis_batch, m)?)?;
    m.add_function(wrap_pyfunction!(capture_point_batch, m)?)?;
    Ok(())
}

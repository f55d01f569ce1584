//! Conversions shared by every area: status codes, errors, numpy rows in and out.

use std::error::Error;

use copzmp::balance::{TerrainCase, Undefined};
use copzmp::spatial::{Plane, Point3, Vec3, Wrench};
use numpy::{IntoPyArray, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Status codes: index `k` of a `status` array means `STATUS_CODES[k]`, the library's one list
/// ([`copzmp::analysis::STATUS_CODES`]); its last, `unknown`, stands for a code not in it.
pub(crate) use copzmp::analysis::STATUS_CODES;

/// The index of `code` in [`STATUS_CODES`], as a `status` array's `uint8`.
pub(crate) fn status_index(code: &str) -> u8 {
    const _: () = assert!(STATUS_CODES.len() <= 256, "status codes are uint8");
    copzmp::analysis::status_index(code) as u8
}

/// The terrain cases of `pseudo_cop_zmp` (`case` arrays), index = code.
pub(crate) const TERRAIN_CASES: [&str; 3] = ["coplanar", "parallel", "intersecting"];

pub(crate) fn case_index(c: TerrainCase) -> u8 {
    status_like(c.code(), &TERRAIN_CASES)
}

pub(crate) fn status_like(code: &str, table: &[&str]) -> u8 {
    table.iter().position(|c| *c == code).unwrap_or(255) as u8
}

// ---------------------------------------------------------------------------------------------
// Errors

/// The message of an error and of its sources, `outer: inner: …`.
pub(crate) fn chain(e: &dyn Error) -> String {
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
pub(crate) fn copzmp_error(py: Python<'_>, kind: &str, msg: String) -> PyErr {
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

pub(crate) fn file_error(py: Python<'_>, e: &dyn Error) -> PyErr {
    copzmp_error(py, "file", chain(e))
}

// ---------------------------------------------------------------------------------------------
// Array inputs

/// Rows of `K` numbers: `n` rows, or one row broadcast to every sample (`n == 1`, `single`).
#[derive(Clone, Copy)]
pub(crate) struct Rows<'a, const K: usize> {
    pub(crate) data: &'a [f64],
    pub(crate) n: usize,
    pub(crate) single: bool,
}

impl<const K: usize> Rows<'_, K> {
    #[inline]
    pub(crate) fn get(&self, i: usize) -> [f64; K] {
        let i = if self.single { 0 } else { i };
        let mut out = [0.0; K];
        out.copy_from_slice(&self.data[i * K..i * K + K]);
        out
    }
}

pub(crate) fn rows<'a, const K: usize>(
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
pub(crate) fn sample_count(inputs: &[(&str, usize, bool)]) -> PyResult<usize> {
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
pub(crate) enum Planes {
    One(Result<Plane, Undefined>),
    Many(Vec<Result<Plane, Undefined>>),
}

impl Planes {
    #[inline]
    pub(crate) fn get(&self, i: usize) -> Result<Plane, Undefined> {
        match self {
            Planes::One(p) => *p,
            Planes::Many(v) => v[i],
        }
    }
}

pub(crate) fn plane_of(
    row: [f64; 6],
    name: &str,
    index: usize,
) -> PyResult<Result<Plane, Undefined>> {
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

pub(crate) fn planes(name: &str, r: &Rows<'_, 6>) -> PyResult<Planes> {
    if r.single {
        return Ok(Planes::One(plane_of(r.get(0), name, 0)?));
    }
    (0..r.n)
        .map(|i| plane_of(r.get(i), name, i))
        .collect::<PyResult<Vec<_>>>()
        .map(Planes::Many)
}

#[inline]
pub(crate) fn wrench(w: [f64; 6], p: [f64; 3]) -> Wrench {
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
pub(crate) struct Out {
    pub(crate) float: Vec<(&'static str, Vec<f64>, usize)>,
    pub(crate) codes: Vec<(&'static str, Vec<u8>)>,
}

impl Out {
    pub(crate) fn float(&mut self, name: &'static str, width: usize, n: usize) -> usize {
        self.float
            .push((name, Vec::with_capacity(n * width), width));
        self.float.len() - 1
    }
    pub(crate) fn codes(&mut self, name: &'static str, n: usize) -> usize {
        self.codes.push((name, Vec::with_capacity(n)));
        self.codes.len() - 1
    }
    #[inline]
    pub(crate) fn push(&mut self, col: usize, values: &[f64]) {
        self.float[col].1.extend_from_slice(values);
    }
    #[inline]
    pub(crate) fn nan(&mut self, col: usize) {
        let w = self.float[col].2;
        let v = &mut self.float[col].1;
        v.extend(std::iter::repeat_n(f64::NAN, w));
    }
    #[inline]
    pub(crate) fn code(&mut self, col: usize, c: u8) {
        self.codes[col].1.push(c);
    }

    pub(crate) fn into_dict(self, py: Python<'_>, n: usize) -> PyResult<Bound<'_, PyDict>> {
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
pub(crate) fn p3(p: &Point3) -> [f64; 3] {
    [p.x, p.y, p.z]
}

#[inline]
pub(crate) fn v3(v: &Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// One plane argument `[px py pz nx ny nz]`, an error naming `name` when not finite.
pub(crate) fn plane_arg(name: &str, row: [f64; 6]) -> PyResult<Plane> {
    match plane_of(row, name, 0)? {
        Ok(p) => Ok(p),
        Err(_) => Err(PyValueError::new_err(format!("{name}: not finite"))),
    }
}

//! C3D force plates (library `io::c3d`, `contact::force_plate`).

use crate::convert::*;
use copzmp::io::c3d::{length_unit_of, C3d, LengthUnit, PlateOptions, PlateSign};
use copzmp::spatial::Point3;
use numpy::{IntoPyArray, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

// C3D force plates

/// Every analog sample of every force plate of a C3D file, lab frame, SI. Returns `{time (N,),
/// force (N, P, 3), moment (N, P, 3) about the plate surface centre, cop (N, P, 3), normal_force
/// (N, P), free_moment (N, P), cop_status (N, P), combined_cop (N, 3), combined_status (N,),
/// plate_corners (P, 4, 3) m, plate_normal (P, 3), plate_status [P str: `ok` or the plate's
/// status code], warnings [{code, message}]}`. A plate that cannot be computed has NaN numbers
/// and its status code in `cop_status`.
#[pyfunction]
#[pyo3(signature = (path, threshold, zero_baseline=false, plate_sign="auto", length_unit=None, cop_polynomial=true))]
pub(crate) fn read_c3d_plates<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    threshold: f64,
    zero_baseline: bool,
    plate_sign: &str,
    length_unit: Option<&str>,
    cop_polynomial: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let sign = PlateSign::parse(plate_sign).ok_or_else(|| {
        PyValueError::new_err(format!(
            "plate_sign: `{plate_sign}`: expected \"auto\", \"reaction\" or \"action\""
        ))
    })?;
    let length_unit = match length_unit {
        None => LengthUnit::Auto,
        Some(u) => LengthUnit::Fixed(length_unit_of(u).ok_or_else(|| {
            PyValueError::new_err(format!(
                "length_unit: `{u}`: expected mm, cm, dm, m, in or ft"
            ))
        })?),
    };
    let options = PlateOptions {
        threshold,
        zero_baseline,
        sign,
        length_unit,
        cop_polynomial,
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
                let Some(s) = series.sample(k, p) else {
                    // A plate that cannot be computed: NaN, its status says why.
                    for c in &cols[1..6] {
                        o.nan(*c);
                    }
                    let code = series.plates[p].plate.as_ref().err().map(|e| e.code());
                    o.code(cs, status_index(code.unwrap_or("unknown")));
                    continue;
                };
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
        let plates: Vec<(Vec<f64>, [f64; 3], [f64; 3])> = series
            .plates
            .iter()
            .map(|p| match p.usable() {
                // Corners in metres (the plate's length unit), normal toward the subject, the
                // surface centre in metres.
                Some(plate) => (
                    plate
                        .corners
                        .iter()
                        .flat_map(|c| p3(&Point3::from(c.coords * plate.length_unit)))
                        .collect(),
                    v3(&plate.surface.normal),
                    p3(&plate.surface.point),
                ),
                None => (vec![f64::NAN; 12], [f64::NAN; 3], [f64::NAN; 3]),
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
    let corners: Vec<f64> = plates
        .iter()
        .flat_map(|(c, _, _)| c.iter().copied())
        .collect();
    let normals: Vec<f64> = plates
        .iter()
        .flat_map(|(_, nn, _)| nn.iter().copied())
        .collect();
    let centres: Vec<f64> = plates
        .iter()
        .flat_map(|(_, _, c)| c.iter().copied())
        .collect();
    d.set_item(
        "plate_corners",
        corners.into_pyarray(py).reshape([np, 4, 3])?,
    )?;
    d.set_item("plate_normal", normals.into_pyarray(py).reshape([np, 3])?)?;
    let status: Vec<&str> = series
        .plates
        .iter()
        .map(|p| p.plate.as_ref().err().map(|e| e.code()).unwrap_or("ok"))
        .collect();
    d.set_item("plate_status", PyList::new(py, status)?)?;
    let warnings = PyList::empty(py);
    for w in &series.warnings {
        let item = PyDict::new(py);
        item.set_item("code", w.code())?;
        item.set_item("message", w.to_string())?;
        warnings.append(item)?;
    }
    d.set_item("warnings", warnings)?;
    d.set_item("plate_centre", centres.into_pyarray(py).reshape([np, 3])?)?;
    d.set_item("rate", series.rate)?;
    Ok(d)
}

/// Adds this area's functions and classes to the extension module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(read_c3d_plates, m)?)?;
    Ok(())
}

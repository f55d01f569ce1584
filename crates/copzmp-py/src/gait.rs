//! Gait-lab functions: zero-lag low-pass, gait events, OpenSim `.mot` writing. Thin: array
//! conversion over `copzmp::algorithms::{lowpass, gait_events}` and `copzmp::io::opensim`.

use copzmp::algorithms::gait_events::{detect_gait_events, Baseline, EventOptions};
use copzmp::algorithms::lowpass::ZeroLagLowPass;
use copzmp::io::opensim::{ExternalLoads, GroundReaction, OpenSimAxes};
use copzmp::spatial::{Point3, Vec3};
use numpy::{IntoPyArray, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Filters each column of `x` (`(N,)` or `(N, C)`, C-contiguous float64), returning a new array.
#[pyfunction]
#[pyo3(signature = (x, rate, cutoff, order))]
fn lowpass_batch<'py>(
    py: Python<'py>,
    x: PyReadonlyArrayDyn<'py, f64>,
    rate: f64,
    cutoff: f64,
    order: usize,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let shape = x.shape().to_vec();
    let data = x
        .as_slice()
        .map_err(|_| PyValueError::new_err("x: expected a C-contiguous float64 array"))?
        .to_vec();
    let (n, c) = match shape[..] {
        [n] => (n, 1),
        [n, c] => (n, c),
        _ => {
            return Err(PyValueError::new_err(format!(
                "x: expected shape (N,) or (N, C), got {shape:?}"
            )))
        }
    };
    let out = py.detach(move || -> Result<Vec<f64>, String> {
        let f = ZeroLagLowPass::new(order, cutoff, rate).map_err(|e| e.to_string())?;
        let mut out = data;
        let mut col = vec![0.0; n];
        for j in 0..c {
            for (k, v) in col.iter_mut().enumerate() {
                *v = out[k * c + j];
            }
            f.filter_in_place(&mut col)
                .map_err(|e| format!("x column {j}: {e}"))?;
            for (k, v) in col.iter().enumerate() {
                out[k * c + j] = *v;
            }
        }
        Ok(out)
    });
    let out = out.map_err(PyValueError::new_err)?;
    out.into_pyarray(py).reshape(shape)
}

/// Gait events of one normal-force series: a dict of arrays and the baseline and noise.
#[allow(clippy::too_many_arguments)]
#[pyfunction]
#[pyo3(signature = (time, normal_force, on_threshold, off_threshold, min_stance, min_swing, baseline))]
fn detect_events_batch<'py>(
    py: Python<'py>,
    time: PyReadonlyArrayDyn<'py, f64>,
    normal_force: PyReadonlyArrayDyn<'py, f64>,
    on_threshold: f64,
    off_threshold: f64,
    min_stance: f64,
    min_swing: f64,
    baseline: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let t = time
        .as_slice()
        .map_err(|_| PyValueError::new_err("time: expected a C-contiguous float64 array"))?;
    let f = normal_force.as_slice().map_err(|_| {
        PyValueError::new_err("normal_force: expected a C-contiguous float64 array")
    })?;
    if time.shape().len() != 1 || normal_force.shape().len() != 1 {
        return Err(PyValueError::new_err(format!(
            "time and normal_force: expected 1-D arrays, got shapes {:?} and {:?}",
            time.shape(),
            normal_force.shape()
        )));
    }
    let options = EventOptions {
        on_threshold,
        off_threshold,
        min_stance,
        min_swing,
        baseline: baseline.map_or(Baseline::Auto, Baseline::Fixed),
    };
    let d = detect_gait_events(t, f, &options).map_err(|e| PyValueError::new_err(e.to_string()))?;
    let out = PyDict::new(py);
    let times: Vec<f64> = d.events.iter().map(|e| e.time).collect();
    let kinds: Vec<&str> = d.events.iter().map(|e| e.kind.code()).collect();
    let samples: Vec<u64> = d.events.iter().map(|e| e.sample as u64).collect();
    let forces: Vec<f64> = d.events.iter().map(|e| e.normal_force).collect();
    out.set_item("time", times.into_pyarray(py))?;
    out.set_item("event", kinds)?;
    out.set_item("sample", samples.into_pyarray(py))?;
    out.set_item("normal_force", forces.into_pyarray(py))?;
    out.set_item("baseline", d.baseline)?;
    out.set_item("noise", d.noise)?;
    let stances: Vec<(usize, usize)> = d.stances;
    out.set_item("stances", stances)?;
    Ok(out)
}

/// Writes an OpenSim external-loads `.mot`: `force`, `point`, `torque` of shape `(N, B, 3)` in
/// lab axes (SI); a body's sample with a non-finite force or torque is written unloaded (zero
/// force and torque, at its point when finite, else at its last finite point, or the first one
/// before any).
#[allow(clippy::too_many_arguments)]
#[pyfunction]
#[pyo3(signature = (path, time, force, point, torque, prefixes, opensim_axes))]
fn write_mot_file(
    path: std::path::PathBuf,
    time: PyReadonlyArrayDyn<'_, f64>,
    force: PyReadonlyArrayDyn<'_, f64>,
    point: PyReadonlyArrayDyn<'_, f64>,
    torque: PyReadonlyArrayDyn<'_, f64>,
    prefixes: Vec<String>,
    opensim_axes: bool,
) -> PyResult<()> {
    let t = time
        .as_slice()
        .map_err(|_| PyValueError::new_err("time: expected a C-contiguous float64 array"))?;
    let n = t.len();
    let b = prefixes.len();
    let arr = |name: &str, a: &PyReadonlyArrayDyn<'_, f64>| -> PyResult<Vec<f64>> {
        if a.shape() != [n, b, 3] {
            return Err(PyValueError::new_err(format!(
                "{name}: expected shape ({n}, {b}, 3), got {:?}",
                a.shape()
            )));
        }
        Ok(a.as_slice()
            .map_err(|_| {
                PyValueError::new_err(format!("{name}: expected a C-contiguous float64 array"))
            })?
            .to_vec())
    };
    let (f, p, m) = (
        arr("force", &force)?,
        arr("point", &point)?,
        arr("torque", &torque)?,
    );
    if let Some(k) = t
        .iter()
        .enumerate()
        .position(|(k, v)| !v.is_finite() || (k > 0 && *v <= t[k - 1]))
    {
        return Err(PyValueError::new_err(format!(
            "time[{k}] = {} is not finite or not after the previous time",
            t[k]
        )));
    }
    let axes = if opensim_axes {
        OpenSimAxes::YUp
    } else {
        OpenSimAxes::Lab
    };
    let v3 = |a: &[f64], i: usize| Vec3::new(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
    let finite = |v: Vec3| v.iter().all(|x| x.is_finite());
    let mut samples = Vec::with_capacity(n * b);
    for body in 0..b {
        // First finite point of the body (for unloaded samples before any).
        let first = (0..n)
            .map(|k| v3(&p, k * b + body))
            .find(|v| finite(*v))
            .unwrap_or_else(Vec3::zeros);
        let mut last = first;
        for k in 0..n {
            let i = k * b + body;
            let (fv, pv, mv) = (v3(&f, i), v3(&p, i), v3(&m, i));
            let r = if finite(fv) && finite(pv) && finite(mv) {
                last = pv;
                GroundReaction {
                    force: fv,
                    point: Point3::from(pv),
                    torque: mv,
                }
            } else {
                let at = if finite(pv) { pv } else { last };
                GroundReaction {
                    force: Vec3::zeros(),
                    point: Point3::from(at),
                    torque: Vec3::zeros(),
                }
            };
            samples.push((k, body, r));
        }
    }
    samples.sort_by_key(|(k, body, _)| (*k, *body));
    let loads = ExternalLoads {
        time: t.to_vec(),
        prefixes,
        samples: samples
            .into_iter()
            .map(|(_, _, r)| GroundReaction {
                force: axes.from_lab(r.force),
                point: Point3::from(axes.from_lab(r.point.coords)),
                torque: axes.from_lab(r.torque),
            })
            .collect(),
        axes,
    };
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "ground_reactions".into());
    copzmp::io::atomic::write_atomically(&path, |w| loads.write_mot(&name, w)).map_err(|e| {
        pyo3::exceptions::PyOSError::new_err(format!("writing {}: {e}", path.display()))
    })
}

/// The gait functions of the extension module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(lowpass_batch, m)?)?;
    m.add_function(wrap_pyfunction!(detect_events_batch, m)?)?;
    m.add_function(wrap_pyfunction!(write_mot_file, m)?)?;
    Ok(())
}

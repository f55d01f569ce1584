//! `Model` from URDF and its ZMP series (library `model`, `algorithms`).

use crate::convert::*;
use copzmp::algorithms::differentiate::Scheme;
use copzmp::algorithms::zmp_series::{zmp_series, ZmpOptions};
use copzmp::io::motion::Motion;
use copzmp::io::table::Table;
use copzmp::model::{BaseJoint, Model, UrdfOptions};
use copzmp::spatial::Vec3;
use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

// Model

/// A multibody model loaded from URDF (immutable; the per-sample workspaces live in the library's
/// series functions).
#[pyclass(module = "copzmp._copzmp", frozen)]
pub(crate) struct ModelPy {
    model: Model,
}

/// The motion table of `n` rows of named columns stored row-major in `values` (`n × names`),
/// through `Table::from_columns` (checked as a CSV file would be; NaN is a missing cell).
pub(crate) fn table_of_rows(
    names: &[String],
    values: &[f64],
    n: usize,
) -> Result<Table, copzmp::io::table::TableError> {
    let k = names.len();
    let columns = (0..k)
        .map(|j| (0..n).map(|i| values[i * k + j]).collect())
        .collect();
    Table::from_columns("<motion>", names.to_vec(), columns)
}

#[pymethods]
impl ModelPy {
    /// Loads a URDF file; `floating_base` False fixes the root link to the world;
    /// `strict_inertia` True refuses physically doubtful inertias instead of loading them with a
    /// warning per link (`Model.warnings`).
    #[staticmethod]
    #[pyo3(signature = (path, floating_base=true, strict_inertia=false))]
    fn from_urdf(
        py: Python<'_>,
        path: std::path::PathBuf,
        floating_base: bool,
        strict_inertia: bool,
    ) -> PyResult<Self> {
        let base = if floating_base {
            BaseJoint::Floating
        } else {
            BaseJoint::Fixed
        };
        let options = UrdfOptions::with_base(base).strict_inertia(strict_inertia);
        let model = py
            .detach(|| Model::from_urdf_file_with(&path, &options))
            .map_err(|e| file_error(py, &e))?;
        Ok(Self { model })
    }

    /// What the URDF reader found doubtful but loaded (one message per link: file, line, what
    /// is wrong and by how much).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.model.warnings().to_vec()
    }

    /// Loads an MJCF (MuJoCo XML) file (`docs/formats.md`, "MJCF models"): the base is the
    /// model's own (floating with a free joint); motions may be MuJoCo's `qpos*`, `qvel*`,
    /// `qacc*` columns.
    #[staticmethod]
    fn from_mjcf(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        let model = py
            .detach(|| Model::from_mjcf_file(&path))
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
            let table = table_of_rows(&names, data, n).map_err(|e| chain(&e))?;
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
                    copzmp::balance::gravito_inertial_wrench(
                        c.mass,
                        c.com,
                        c.com_acceleration,
                        c.angular_momentum_rate,
                        options.gravity,
                    )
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

/// Adds this area's functions and classes to the extension module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<ModelPy>()?;
    Ok(())
}

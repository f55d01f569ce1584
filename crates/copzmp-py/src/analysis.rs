//! The trial runner behind `copzmp.analyze` (library `analysis`).

use crate::convert::*;
use copzmp::analysis::summary::SummaryBuilder;
use copzmp::analysis::Recording;
use copzmp::io::trial::Trial;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};

// Trial runner

/// A column of `analyze`: numbers, or codes (status, phase, terrain, loaded) interned as indices
/// into the column's own table of strings.
enum Column {
    Float(Vec<f64>),
    Code(Vec<u32>, Vec<String>),
}

pub(crate) fn is_code_column(name: &str) -> bool {
    name == "phase" || name == "terrain" || name == "loaded" || name.ends_with("status")
}

/// Runs a trial file through the library's pipeline (no files written). Each sample's row is the
/// library's own `analysis::output::write_row` (the CLI's `timeseries.csv` line), split into
/// columns: numbers are read back exactly (the row holds shortest round-trip floats), an empty
/// cell is NaN (its status column says why), code columns are interned. Returns `(columns,
/// summary_json)`, `columns` a list of `(name, values)` or `(name, (indices, table))`.
#[pyfunction]
#[pyo3(signature = (trial, zmp_area=true))]
pub(crate) fn analyze_trial<'py>(
    py: Python<'py>,
    trial: std::path::PathBuf,
    zmp_area: bool,
) -> PyResult<Bound<'py, PyTuple>> {
    let result = py.detach(|| -> Result<_, (&'static str, String)> {
        let spec = Trial::read(&trial).map_err(|e| ("file", chain(&e)))?;
        let recording = Recording::load(&spec).map_err(|e| ("file", chain(&e)))?;
        let names: Vec<String> = spec.contacts.iter().map(|c| c.name.clone()).collect();
        // The same pipeline as `copzmp analyze` (ZMP support area on when a contact has friction).
        let pipeline = copzmp::analysis::batch::pipeline_for(&recording, zmp_area)
            .map_err(|e| ("file", chain(&e)))?;
        let n = recording.samples();
        let mut summary = SummaryBuilder::new(
            &spec.name,
            &spec.description,
            &spec.path.display().to_string(),
            &recording.time,
            &names,
        )
        .with_origin(recording.start_stamp_ns)
        .with_event_options(recording.event_options())
        .with_body_mass(spec.body_mass);
        summary.set_warnings(recording.warnings.clone());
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

/// Adds this area's functions and classes to the extension module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(analyze_trial, m)?)?;
    Ok(())
}

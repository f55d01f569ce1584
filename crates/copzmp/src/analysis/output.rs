//! Output files: the time-series CSV (`timeseries.csv`, one row per input sample, a status column
//! per quantity, an empty cell where a value is undefined — never a dropped row, never a NaN) and
//! `summary.json`. Columns are documented in `docs/formats.md` ("Analysis output").

use std::io::{self, Write};
use std::path::Path;

use super::pipeline::{ContactResult, SampleResult};
use super::status_code;
use super::summary::Summary;
use crate::io::atomic::write_atomically;

/// Columns of each contact, after its name and a dot (`left.normal_force`, …).
pub const CONTACT_COLUMNS: [&str; 10] = [
    "normal_force",
    "loaded",
    "cop.x",
    "cop.y",
    "cop.z",
    "cop.status",
    "friction_usage",
    "friction_usage.status",
    "cwc_margin",
    "cwc_margin.status",
];

/// Columns after the per-contact ones.
pub const SAMPLE_COLUMNS: [&str; 39] = [
    "cop.x",
    "cop.y",
    "cop.z",
    "cop.normal_force",
    "cop.angle",
    "cop.status",
    "plane.nx",
    "plane.ny",
    "plane.nz",
    "honda.x",
    "honda.y",
    "honda.z",
    "honda.h",
    "honda.angle",
    "honda.status",
    "zmp.x",
    "zmp.y",
    "zmp.z",
    "zmp.status",
    "distance",
    "residual.fx",
    "residual.fy",
    "residual.fz",
    "residual.mx",
    "residual.my",
    "residual.mz",
    "agreement.status",
    "margin",
    "margin.status",
    "zmp_area_margin",
    "zmp_area_margin.status",
    "dcm.x",
    "dcm.y",
    "dcm.z",
    "dcm.status",
    "dcm_margin",
    "dcm_margin.status",
    "dcm_area_margin",
    "dcm_area_margin.status",
];

/// The header of the time-series CSV for contacts `contact_names`.
///
/// ```
/// use copzmp::analysis::output::header;
/// let h = header(&["left".to_string()]);
/// assert!(h.starts_with("time,phase,terrain,loaded,left.normal_force,"));
/// assert!(h.contains("left.friction_usage,left.friction_usage.status,left.cwc_margin,"));
/// assert!(h.ends_with("dcm_margin,dcm_margin.status,dcm_area_margin,dcm_area_margin.status"));
/// ```
pub fn header(contact_names: &[String]) -> String {
    let mut cols: Vec<String> = vec![
        "time".into(),
        "phase".into(),
        "terrain".into(),
        "loaded".into(),
    ];
    for c in contact_names {
        cols.extend(CONTACT_COLUMNS.iter().map(|k| format!("{c}.{k}")));
    }
    cols.extend(SAMPLE_COLUMNS.iter().map(|s| (*s).to_owned()));
    cols.join(",")
}

#[inline]
fn num(w: &mut impl Write, v: f64) -> io::Result<()> {
    if v.is_finite() {
        // Shortest round-trip digits (ryu): several times faster than `Display` for f64.
        let mut buf = ryu::Buffer::new();
        w.write_all(b",")?;
        w.write_all(buf.format_finite(v).as_bytes())
    } else {
        w.write_all(b",") // never a NaN: an empty cell (a status column says why)
    }
}

#[inline]
fn empty(w: &mut impl Write, n: usize) -> io::Result<()> {
    for _ in 0..n {
        w.write_all(b",")?;
    }
    Ok(())
}

/// Writes one row of the time-series CSV (no allocation).
pub fn write_row(
    w: &mut impl Write,
    s: &SampleResult,
    contacts: &[ContactResult],
    contact_names: &[String],
) -> io::Result<()> {
    let mut buf = ryu::Buffer::new();
    w.write_all(buf.format(s.time).as_bytes())?;
    write!(w, ",{},{},", s.phase.code(), s.terrain.code())?;
    let mut first = true;
    for (i, name) in contact_names.iter().enumerate() {
        if s.loaded & (1 << i) != 0 {
            if !first {
                w.write_all(b"+")?;
            }
            w.write_all(name.as_bytes())?;
            first = false;
        }
    }
    if first {
        w.write_all(b"-")?;
    }
    for c in contacts {
        match c.normal_force {
            Ok(f) => num(w, f)?,
            Err(_) => empty(w, 1)?,
        }
        write!(w, ",{}", u8::from(c.loaded))?;
        match c.cop {
            Ok(p) => {
                num(w, p.x)?;
                num(w, p.y)?;
                num(w, p.z)?;
            }
            Err(_) => empty(w, 3)?,
        }
        write!(w, ",{}", status_code(&c.cop))?;
        value(w, &c.friction_usage)?;
        value(w, &c.cwc_margin)?;
    }
    match &s.cop {
        Ok(c) => {
            num(w, c.point.x)?;
            num(w, c.point.y)?;
            num(w, c.point.z)?;
            num(w, c.normal_force)?;
            num(w, c.violation_angle)?;
        }
        Err(_) => empty(w, 5)?,
    }
    write!(w, ",{}", status_code(&s.cop))?;
    let n = s.plane.normal;
    num(w, n.x)?;
    num(w, n.y)?;
    num(w, n.z)?;
    match &s.honda {
        Ok(h) => {
            num(w, h.point.x)?;
            num(w, h.point.y)?;
            num(w, h.point.z)?;
            num(w, h.h)?;
            num(w, h.violation_angle)?;
        }
        Err(_) => empty(w, 5)?,
    }
    write!(w, ",{}", status_code(&s.honda))?;
    match &s.zmp {
        Ok(p) => {
            num(w, p.x)?;
            num(w, p.y)?;
            num(w, p.z)?;
        }
        Err(_) => empty(w, 3)?,
    }
    write!(w, ",{}", status_code(&s.zmp))?;
    match &s.agreement {
        Ok(a) => {
            num(w, a.distance)?;
            for v in a.force_residual.iter().chain(a.moment_residual.iter()) {
                num(w, *v)?;
            }
        }
        Err(_) => empty(w, 7)?,
    }
    write!(w, ",{}", status_code(&s.agreement))?;
    match &s.margin {
        Ok(m) => num(w, *m)?,
        Err(_) => empty(w, 1)?,
    }
    write!(w, ",{}", status_code(&s.margin))?;
    value(w, &s.zmp_area_margin)?;
    match &s.dcm {
        Ok(p) => {
            num(w, p.x)?;
            num(w, p.y)?;
            num(w, p.z)?;
        }
        Err(_) => empty(w, 3)?,
    }
    write!(w, ",{}", status_code(&s.dcm))?;
    value(w, &s.dcm_margin)?;
    value(w, &s.dcm_area_margin)?;
    writeln!(w)
}

/// A value column and its status column.
#[inline]
fn value(w: &mut impl Write, v: &Result<f64, super::Status>) -> io::Result<()> {
    match v {
        Ok(m) => num(w, *m)?,
        Err(_) => empty(w, 1)?,
    }
    write!(w, ",{}", status_code(v))
}

/// Writes `summary.json` atomically.
pub fn write_summary(path: &Path, summary: &Summary) -> io::Result<()> {
    write_atomically(path, |w| {
        serde_json::to_writer_pretty(&mut *w, summary).map_err(io::Error::other)?;
        w.write_all(b"\n")
    })
}

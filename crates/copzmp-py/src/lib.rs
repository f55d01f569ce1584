//! Python bindings of copzmp: array conversion only. Every physical computation is the Rust
//! library's; each function here reads numpy arrays, runs the library's per-sample function over
//! the rows with the GIL released (`Python::detach`), and returns numpy arrays.
//!
//! Conventions (the Python wrappers in `python/copzmp/__init__.py` check and convert first):
//! - wrenches are `(N, 6)` float64 `[fx fy fz mx my mz]`, world frame, N and N·m, about the rows
//!   of `points` (`(N, 3)` or one `(3,)` point, m);
//! - planes are `(N, 6)` or one `(6,)` `[px py pz nx ny nz]` (a point and a normal, world frame);
//! - a sample that cannot be computed has its status (`uint8`, an index into `STATUS_CODES`, exposed
//!   to Python) set and its numbers NaN: the status says why, the numbers are never read without it.
//!
//! One file per area of the library, as Pinocchio's bindings mirror its modules: `balance`,
//! `support`, `model`, `c3d`, `analysis`, `gait`, `mcap`; `convert` holds what they share.
#![forbid(unsafe_code)]

mod analysis;
mod balance;
mod c3d;
mod convert;
mod gait;
mod mcap;
mod model;
mod support;

use pyo3::prelude::*;

/// The extension module `copzmp._copzmp` (the public API is `copzmp`, in Python).
#[pymodule]
fn _copzmp(m: &Bound<'_, PyModule>) -> PyResult<()> {
    balance::register(m)?;
    support::register(m)?;
    model::register(m)?;
    c3d::register(m)?;
    analysis::register(m)?;
    gait::register(m)?;
    mcap::register(m)?;
    m.add("STATUS_CODES", convert::STATUS_CODES.to_vec())?;
    m.add("TERRAIN_CASES", convert::TERRAIN_CASES.to_vec())?;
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

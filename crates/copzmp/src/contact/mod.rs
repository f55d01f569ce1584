//! Contact sensing: the instruments that measure the contact side of the CoP-ZMP (Section III-C of
//! Sardain & Bessonnet, 2004: "the major advantage of the CoP-ZMP concept is that this point can be
//! measured").
//!
//! - [`ft_sensor`]: a 6-axis force/torque sensor above the sole (ankle sensor of a humanoid), with
//!   bias removal and compensation of the mass below it.
//! - [`load_cells`]: 1-axis or 3-axis load cells at known points of the sole.
//! - [`pressure_array`]: a grid of pressure cells (insole, mat).
//! - [`force_plate`]: laboratory force plates (C3D plate types 1–4 and 7), per-plate CoP, free
//!   moment, combined CoP across plates and the pseudo-CoP-ZMP across non-coplanar plates.
//!
//! Calibration (poses, masses, gains, plate geometry) lives in the sensor structs; readings are
//! plain arrays passed to their methods, so one sensor value serves every sample without
//! allocating. Everything here is `no_std`.

pub mod force_plate;
pub mod ft_sensor;
pub mod load_cells;
pub mod pressure_array;

use crate::balance::Undefined;

/// Errors of the contact sensor models: a reading that does not fit the sensor, a bad
/// calibration, or a contact point that cannot be computed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ContactError {
    /// A reading has the wrong number of values for the sensor.
    #[error("{what}: expected {expected} values, got {got}")]
    ReadingLength {
        /// Which reading.
        what: &'static str,
        /// Values the sensor needs.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// A calibration value is invalid (non-finite, negative mass or area, degenerate geometry).
    #[error("invalid calibration: {what}")]
    Calibration {
        /// What is wrong.
        what: &'static str,
    },
    /// The contact point is undefined for this sample (no load, non-finite reading, …).
    #[error(transparent)]
    Undefined(#[from] Undefined),
}

impl ContactError {
    /// A short, stable code for output status columns (the [`Undefined::code`] of an undefined
    /// point, `bad_reading` or `bad_calibration` otherwise).
    ///
    /// ```
    /// use copzmp::contact::ContactError;
    /// let e = ContactError::ReadingLength { what: "pressures", expected: 4, got: 3 };
    /// assert_eq!(e.code(), "bad_reading");
    /// ```
    pub fn code(&self) -> &'static str {
        match self {
            ContactError::ReadingLength { .. } => "bad_reading",
            ContactError::Calibration { .. } => "bad_calibration",
            ContactError::Undefined(u) => u.code(),
        }
    }
}

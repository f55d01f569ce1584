//! A pressure array (insole, pressure mat): a regular grid of cells of known area.

use super::ContactError;
use crate::balance::{center_of_pressure, CenterOfPressure};
use crate::spatial::{Plane, Point3, Pose, Vec3, Wrench};

/// A `rows × cols` grid of pressure cells on the sole plane. Cell `(r, c)` is centred at
/// `first_cell_in_sole + (c · pitch[0], r · pitch[1], 0)` in the sole frame; readings are given row
/// by row (`index = r · cols + c`), in Pa.
///
/// A cell cannot pull: a negative reading (noise around zero) counts as zero pressure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureArray {
    /// Number of rows (along the sole `y` axis).
    pub rows: usize,
    /// Number of columns (along the sole `x` axis).
    pub cols: usize,
    /// Centre of cell `(0, 0)`, m, sole frame (on the sole plane, `z = 0`).
    pub first_cell_in_sole: Point3,
    /// Distance between cell centres along the sole `x` (columns) and `y` (rows) axes, m.
    pub pitch: [f64; 2],
    /// Sensing area of one cell, m².
    pub cell_area: f64,
}

impl PressureArray {
    /// A grid, checked: at least one cell, finite positive pitch and area.
    ///
    /// ```
    /// use copzmp::contact::pressure_array::PressureArray;
    /// use copzmp::spatial::Point3;
    /// assert!(PressureArray::new(2, 3, Point3::origin(), [0.01, 0.01], 1e-4).is_ok());
    /// assert!(PressureArray::new(2, 3, Point3::origin(), [0.01, 0.01], -1.0).is_err());
    /// ```
    pub fn new(
        rows: usize,
        cols: usize,
        first_cell_in_sole: Point3,
        pitch: [f64; 2],
        cell_area: f64,
    ) -> Result<Self, ContactError> {
        if rows == 0 || cols == 0 || rows.checked_mul(cols).is_none() {
            return Err(ContactError::Calibration {
                what: "pressure array needs at least one row and one column",
            });
        }
        if !(pitch.iter().all(|p| p.is_finite() && *p > 0.0)
            && cell_area.is_finite()
            && cell_area > 0.0
            && first_cell_in_sole.coords.iter().all(|c| c.is_finite()))
        {
            return Err(ContactError::Calibration {
                what: "pressure array pitch and cell area must be finite and > 0",
            });
        }
        Ok(Self {
            rows,
            cols,
            first_cell_in_sole,
            pitch,
            cell_area,
        })
    }

    /// Number of cells.
    ///
    /// ```
    /// use copzmp::contact::pressure_array::PressureArray;
    /// use copzmp::spatial::Point3;
    /// assert_eq!(PressureArray::new(2, 3, Point3::origin(), [0.01, 0.01], 1e-4).unwrap().len(), 6);
    /// ```
    pub fn len(&self) -> usize {
        self.rows * self.cols
    }

    /// Always false: a grid has at least one cell.
    ///
    /// ```
    /// use copzmp::contact::pressure_array::PressureArray;
    /// use copzmp::spatial::Point3;
    /// assert!(!PressureArray::new(1, 1, Point3::origin(), [0.01, 0.01], 1e-4).unwrap().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Eqs. (2)–(3): the pressure wrench of the field, world frame, about the sole origin:
    /// `R^p = Σ p A` along the sole normal, moment `(Σ p A OP) × n`. Allocation-free.
    ///
    /// ```
    /// use copzmp::contact::pressure_array::PressureArray;
    /// use copzmp::spatial::{Point3, Pose};
    /// let grid = PressureArray::new(1, 2, Point3::origin(), [0.1, 0.1], 1e-4).unwrap();
    /// let w = grid.contact_wrench(&[1.0e5, 3.0e5], &Pose::identity()).unwrap();
    /// assert!((w.force.z - 40.0).abs() < 1e-9);
    /// ```
    pub fn contact_wrench(
        &self,
        pressures: &[f64],
        world_from_sole: &Pose,
    ) -> Result<Wrench, ContactError> {
        if pressures.len() != self.len() {
            return Err(ContactError::ReadingLength {
                what: "pressure array reading",
                expected: self.len(),
                got: pressures.len(),
            });
        }
        let mut r_p = 0.0; // eq. (2)
        let mut first_moment = Vec3::zeros(); // Σ p A OP, sole frame
        for r in 0..self.rows {
            for c in 0..self.cols {
                let p = pressures[r * self.cols + c];
                if !p.is_finite() {
                    return Err(crate::balance::Undefined::NonFinite {
                        what: "pressure reading",
                    }
                    .into());
                }
                let load = p.max(0.0) * self.cell_area;
                let point = self.first_cell_in_sole.coords
                    + Vec3::new(c as f64 * self.pitch[0], r as f64 * self.pitch[1], 0.0);
                r_p += load;
                first_moment += point * load;
            }
        }
        let n = Vec3::z();
        let in_sole = Wrench::new(n * r_p, first_moment.cross(&n), Point3::origin()); // eq. (3)
        Ok(Wrench::in_frame(world_from_sole, &in_sole))
    }

    /// Eq. (12): the CoP of the pressure field on the sole plane, world frame. A pressure field
    /// has no friction: the result's friction force and free moment are zero.
    ///
    /// * `min_normal_force` — N, see [`crate::balance::DEFAULT_MIN_NORMAL_FORCE`].
    ///
    /// ```
    /// use copzmp::contact::pressure_array::PressureArray;
    /// use copzmp::spatial::{Point3, Pose};
    /// let grid = PressureArray::new(1, 2, Point3::origin(), [0.1, 0.1], 1e-4).unwrap();
    /// let cop = grid.center_of_pressure(&[1.0e5, 3.0e5], &Pose::identity(), 5.0).unwrap();
    /// assert!((cop.point.x - 0.075).abs() < 1e-12);
    /// ```
    pub fn center_of_pressure(
        &self,
        pressures: &[f64],
        world_from_sole: &Pose,
        min_normal_force: f64,
    ) -> Result<CenterOfPressure, ContactError> {
        let w = self.contact_wrench(pressures, world_from_sole)?;
        Ok(center_of_pressure(
            &w,
            &Plane::from_frame_z(world_from_sole),
            min_normal_force,
        )?)
    }
}

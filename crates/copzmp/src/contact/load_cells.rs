//! Load cells at known points of a sole: 1-axis cells measuring the normal force, or 3-axis cells
//! measuring the whole force, giving the same per-contact result as the theory engine (CoP,
//! normal force, friction force, free moment).

use super::{sole_plane, ContactError};
use crate::balance::{center_of_pressure_from_load_cells, CenterOfPressure, LoadCell};
use crate::spatial::{Point3, Pose, Vec3, Wrench};

/// `N` load cells in a sole, with their linear calibration `force = gain · (raw − offset)`.
///
/// Positions are where each cell touches the ground, m, in the sole frame (origin on the sole
/// plane, `z` normal to it toward the leg). A 1-axis cell measures the force along the sole
/// normal (+z, the ground pushing on the foot); a 3-axis cell all three components (sole axes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadCells<const N: usize> {
    /// Contact point of each cell, m, sole frame.
    pub positions_in_sole: [Point3; N],
    /// Gain of each cell, N per raw unit (1 when readings are already in N).
    pub gains: [f64; N],
    /// Raw reading of each unloaded cell.
    pub offsets: [f64; N],
}

impl<const N: usize> LoadCells<N> {
    /// Cells at `positions_in_sole` (m), readings in N (unit gains, zero offsets).
    ///
    /// ```
    /// use copzmp::contact::load_cells::LoadCells;
    /// use copzmp::spatial::Point3;
    /// let cells = LoadCells::new([Point3::new(0.1, 0.0, 0.0), Point3::new(-0.1, 0.0, 0.0)]);
    /// assert_eq!(cells.gains, [1.0, 1.0]);
    /// ```
    pub fn new(positions_in_sole: [Point3; N]) -> Self {
        Self {
            positions_in_sole,
            gains: [1.0; N],
            offsets: [0.0; N],
        }
    }

    /// The forces (N) of 1-axis cells from raw readings: `gain · (raw − offset)`.
    ///
    /// ```
    /// use copzmp::contact::load_cells::LoadCells;
    /// use copzmp::spatial::Point3;
    /// let mut cells = LoadCells::new([Point3::origin()]);
    /// cells.gains = [2.0];
    /// cells.offsets = [1.0];
    /// assert_eq!(cells.forces(&[6.0]), [10.0]);
    /// ```
    pub fn forces(&self, raw: &[f64; N]) -> [f64; N] {
        core::array::from_fn(|i| self.gains[i] * (raw[i] - self.offsets[i]))
    }

    /// The contact wrench on the foot from 1-axis cells, world frame, about the sole origin:
    /// `Σ f_i n` at the cells (eqs. 2–3 for discrete pressure points).
    ///
    /// ```
    /// use copzmp::contact::load_cells::LoadCells;
    /// use copzmp::spatial::{Point3, Pose};
    /// let cells = LoadCells::new([Point3::new(0.1, 0.0, 0.0), Point3::new(-0.1, 0.0, 0.0)]);
    /// let w = cells.contact_wrench(&[30.0, 10.0], &Pose::identity());
    /// assert_eq!(w.force.z, 40.0);
    /// assert!((w.moment.y + 2.0).abs() < 1e-12); // (0.1·30 − 0.1·10) about −y
    /// ```
    pub fn contact_wrench(&self, raw: &[f64; N], world_from_sole: &Pose) -> Wrench {
        let f = self.forces(raw);
        let cells: [LoadCell; N] =
            core::array::from_fn(|i| LoadCell::normal(self.positions_in_sole[i], f[i], &Vec3::z()));
        self.sum_in_world(&cells, world_from_sole)
    }

    /// The contact wrench on the foot from 3-axis cells (each force in sole axes, already in N),
    /// world frame, about the sole origin.
    ///
    /// ```
    /// use copzmp::contact::load_cells::LoadCells;
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let cells = LoadCells::new([Point3::origin()]);
    /// let w = cells.contact_wrench_3axis(&[Vec3::new(2.0, 0.0, 20.0)], &Pose::identity());
    /// assert_eq!(w.force, Vec3::new(2.0, 0.0, 20.0));
    /// ```
    pub fn contact_wrench_3axis(
        &self,
        forces_in_sole: &[Vec3; N],
        world_from_sole: &Pose,
    ) -> Wrench {
        let cells: [LoadCell; N] = core::array::from_fn(|i| LoadCell {
            position: self.positions_in_sole[i],
            force: forces_in_sole[i],
        });
        self.sum_in_world(&cells, world_from_sole)
    }

    fn sum_in_world(&self, cells: &[LoadCell; N], world_from_sole: &Pose) -> Wrench {
        let in_sole = cells
            .iter()
            .fold(Wrench::zero_at(Point3::origin()), |acc, c| {
                acc.plus(&Wrench::force_at(c.force, c.position))
            });
        Wrench::in_frame(world_from_sole, &in_sole)
    }

    /// The CoP of 1-axis cells on the sole plane, world frame
    /// ([`crate::balance::center_of_pressure_from_load_cells`], eq. 13). With non-negative
    /// forces it lies in the convex hull of the cells (a property test checks it).
    ///
    /// * `min_normal_force` — N, see [`crate::balance::DEFAULT_MIN_NORMAL_FORCE`].
    ///
    /// ```
    /// use copzmp::contact::load_cells::LoadCells;
    /// use copzmp::spatial::{Point3, Pose};
    /// let cells = LoadCells::new([Point3::new(0.0, 0.0, 0.0), Point3::new(0.2, 0.0, 0.0)]);
    /// let cop = cells.center_of_pressure(&[100.0, 300.0], &Pose::translation(1.0, 0.0, 0.0), 5.0).unwrap();
    /// assert!((cop.point.x - 1.15).abs() < 1e-12);
    /// ```
    pub fn center_of_pressure(
        &self,
        raw: &[f64; N],
        world_from_sole: &Pose,
        min_normal_force: f64,
    ) -> Result<CenterOfPressure, ContactError> {
        let f = self.forces(raw);
        let n = world_from_sole.rotation * Vec3::z();
        let cells: [LoadCell; N] = core::array::from_fn(|i| {
            LoadCell::normal(world_from_sole * self.positions_in_sole[i], f[i], &n)
        });
        Ok(center_of_pressure_from_load_cells(
            &cells,
            &sole_plane(world_from_sole),
            min_normal_force,
        )?)
    }

    /// The CoP of 3-axis cells on the sole plane, world frame: normal force, friction force and
    /// free moment of the whole contact (eqs. 6–7, 13).
    ///
    /// ```
    /// use copzmp::contact::load_cells::LoadCells;
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let cells = LoadCells::new([Point3::new(0.0, 0.05, 0.0), Point3::new(0.0, -0.05, 0.0)]);
    /// // Opposite tangential forces: a free moment about the normal.
    /// let f = [Vec3::new(10.0, 0.0, 100.0), Vec3::new(-10.0, 0.0, 100.0)];
    /// let cop = cells.center_of_pressure_3axis(&f, &Pose::identity(), 5.0).unwrap();
    /// assert!((cop.free_moment + 1.0).abs() < 1e-12);
    /// ```
    pub fn center_of_pressure_3axis(
        &self,
        forces_in_sole: &[Vec3; N],
        world_from_sole: &Pose,
        min_normal_force: f64,
    ) -> Result<CenterOfPressure, ContactError> {
        let cells: [LoadCell; N] = core::array::from_fn(|i| LoadCell {
            position: world_from_sole * self.positions_in_sole[i],
            force: world_from_sole.rotation * forces_in_sole[i],
        });
        Ok(center_of_pressure_from_load_cells(
            &cells,
            &sole_plane(world_from_sole),
            min_normal_force,
        )?)
    }
}

/// Load cells whose number is known only at run time (read from a trial file): the contact
/// points are borrowed, so the type needs no allocation and works without `std`. The same
/// equations as [`LoadCells`] (eqs. 2–3 for discrete contact points: the resultant force and its
/// moment, summed in the sole frame, then expressed in world), with unit gains and no offsets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadCellSet<'a> {
    /// Contact point of each cell, m, sole frame.
    pub positions_in_sole: &'a [Point3],
}

impl<'a> LoadCellSet<'a> {
    /// Cells at `positions_in_sole` (sole frame, m).
    pub fn new(positions_in_sole: &'a [Point3]) -> Self {
        Self { positions_in_sole }
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.positions_in_sole.len()
    }

    /// True without cells.
    pub fn is_empty(&self) -> bool {
        self.positions_in_sole.is_empty()
    }

    /// Eqs. (2)–(3): the contact wrench (world, about the sole origin) of 1-axis cells measuring
    /// `normal_forces` (N, along the sole's z axis, one per cell in order; extra values are
    /// ignored, missing ones count as 0).
    ///
    /// ```
    /// use copzmp::contact::load_cells::LoadCellSet;
    /// use copzmp::spatial::{Point3, Pose};
    /// let cells = [Point3::new(0.1, 0.0, 0.0), Point3::new(-0.1, 0.0, 0.0)];
    /// let w = LoadCellSet::new(&cells).contact_wrench([30.0, 10.0], &Pose::identity());
    /// assert!((w.force.z - 40.0).abs() < 1e-12);
    /// assert!((w.moment_at(&Point3::new(0.05, 0.0, 0.0)).norm()) < 1e-12); // CoP at x = 0.05
    /// ```
    pub fn contact_wrench(
        &self,
        normal_forces: impl IntoIterator<Item = f64>,
        world_from_sole: &Pose,
    ) -> Wrench {
        self.contact_wrench_3axis(
            normal_forces.into_iter().map(|f| Vec3::new(0.0, 0.0, f)),
            world_from_sole,
        )
    }

    /// Eqs. (2)–(3) for 3-axis cells measuring `forces_in_sole` (N, sole frame, one per cell).
    ///
    /// ```
    /// use copzmp::contact::load_cells::LoadCellSet;
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let cells = [Point3::origin()];
    /// let w = LoadCellSet::new(&cells).contact_wrench_3axis([Vec3::new(5.0, 0.0, 50.0)], &Pose::identity());
    /// assert_eq!(w.force, Vec3::new(5.0, 0.0, 50.0));
    /// ```
    pub fn contact_wrench_3axis(
        &self,
        forces_in_sole: impl IntoIterator<Item = Vec3>,
        world_from_sole: &Pose,
    ) -> Wrench {
        let in_sole = self
            .positions_in_sole
            .iter()
            .zip(forces_in_sole)
            .fold(Wrench::zero_at(Point3::origin()), |acc, (p, f)| {
                acc.plus(&Wrench::force_at(f, *p))
            });
        Wrench::in_frame(world_from_sole, &in_sole)
    }
}

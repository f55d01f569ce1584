//! Mass properties of a rigid body.

use crate::spatial::{Point3, Pose, Vec3};
use nalgebra::Matrix3;

/// Mass, centre of mass and rotational inertia of a rigid body, in the body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyInertia {
    /// Mass, kg (≥ 0).
    pub mass: f64,
    /// Centre of mass, m, body frame.
    pub com: Point3,
    /// Rotational inertia about the CoM, kg·m², body axes (symmetric).
    pub inertia_at_com: Matrix3<f64>,
}

impl BodyInertia {
    /// No mass.
    /// ```
    /// assert_eq!(copzmp::model::BodyInertia::zero().mass, 0.0);
    /// ```
    pub fn zero() -> Self {
        Self {
            mass: 0.0,
            com: Point3::origin(),
            inertia_at_com: Matrix3::zeros(),
        }
    }

    /// From mass (kg), CoM (m, body frame) and the six URDF components about the CoM
    /// (`ixx iyy izz ixy ixz iyz`, kg·m², body axes).
    ///
    /// ```
    /// use copzmp::model::BodyInertia;
    /// use copzmp::spatial::Point3;
    /// let b = BodyInertia::from_components(2.0, Point3::new(0.0, 0.0, 0.1), [0.1, 0.2, 0.3, 0.0, 0.0, 0.0]);
    /// assert_eq!(b.inertia_at_com[(1, 1)], 0.2);
    /// assert!(b.check().is_ok());
    /// ```
    pub fn from_components(mass: f64, com: Point3, i: [f64; 6]) -> Self {
        let [ixx, iyy, izz, ixy, ixz, iyz] = i;
        Self {
            mass,
            com,
            inertia_at_com: Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz),
        }
    }

    /// Checks the physics: finite numbers, `mass ≥ 0` ([`BodyInertia::check_finite_mass`]) and
    /// no [`BodyInertia::physical_doubt`] (a positive semi-definite inertia whose principal moments
    /// satisfy the triangle inequality). A zero mass with a nonzero inertia is accepted (Bolt's
    /// feet have one; Pinocchio keeps it too, and so do the sums of eqs. 8-9). The error says what
    /// is wrong, with the numbers.
    ///
    /// ```
    /// use copzmp::model::BodyInertia;
    /// use copzmp::spatial::Point3;
    /// let bad = BodyInertia::from_components(1.0, Point3::origin(), [0.1, 0.1, 0.1, 0.5, 0.0, 0.0]);
    /// assert!(bad.check().unwrap_err().contains("positive semi-definite"));
    /// let rod = BodyInertia::from_components(1.0, Point3::origin(), [0.1, 0.1, 0.3, 0.0, 0.0, 0.0]);
    /// assert!(rod.check().unwrap_err().contains("triangle"));
    /// ```
    pub fn check(&self) -> Result<(), String> {
        self.check_finite_mass()?;
        match self.physical_doubt() {
            Some(doubt) => Err(doubt),
            None => Ok(()),
        }
    }

    /// The checks no model can do without: finite numbers and `mass ≥ 0`. An inertia that fails
    /// them cannot be computed with (NaN would spread into every output).
    ///
    /// ```
    /// use copzmp::model::BodyInertia;
    /// use copzmp::spatial::Point3;
    /// let neg = BodyInertia::from_components(-1.0, Point3::origin(), [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]);
    /// assert!(neg.check_finite_mass().unwrap_err().contains("negative mass"));
    /// let rod = BodyInertia::from_components(1.0, Point3::origin(), [0.1, 0.1, 0.3, 0.0, 0.0, 0.0]);
    /// assert!(rod.check_finite_mass().is_ok()); // doubtful, but computable
    /// ```
    pub fn check_finite_mass(&self) -> Result<(), String> {
        let finite = self.mass.is_finite()
            && self.com.coords.iter().all(|v| v.is_finite())
            && self.inertia_at_com.iter().all(|v| v.is_finite());
        if !finite {
            return Err("mass, centre of mass or inertia is not finite".into());
        }
        if self.mass < 0.0 {
            return Err(format!("negative mass {} kg", self.mass));
        }
        Ok(())
    }

    /// What makes a (finite) inertia physically doubtful, with the amount, or `None`: an
    /// asymmetric matrix, a negative principal moment (not positive semi-definite), or principal
    /// moments that break the triangle inequality `λ1 + λ2 ≥ λ3` that every rigid body satisfies
    /// (each principal moment is a sum `Σ m (a² + b²)` over the two other axes; Featherstone,
    /// *Rigid Body Dynamics Algorithms*, 2008, §2.13). Tolerance: 1e-9 of the largest moment
    /// (rounding of inertias printed with 6–9 digits). Such inertias come from CAD exports that
    /// round (`3e-6, -2.2e-22, 0`); they can still be computed with (Pinocchio loads them).
    ///
    /// ```
    /// use copzmp::model::BodyInertia;
    /// use copzmp::spatial::Point3;
    /// let flat = BodyInertia::from_components(1.0, Point3::origin(), [3e-6, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// let doubt = flat.physical_doubt().unwrap();
    /// assert!(doubt.contains("triangle") && doubt.contains("by 3e-6"), "{doubt}");
    /// let ok = BodyInertia::from_components(1.0, Point3::origin(), [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]);
    /// assert!(ok.physical_doubt().is_none());
    /// ```
    pub fn physical_doubt(&self) -> Option<String> {
        let i = &self.inertia_at_com;
        let asym = (i - i.transpose()).abs().max();
        if asym > 1e-12 * i.abs().max().max(1.0) {
            return Some(format!("inertia is not symmetric (asymmetry {asym:e})"));
        }
        // Principal moments: all ≥ 0 (positive semi-definite: a point mass, zero inertia, is a
        // valid limit; Talos's camera frames are such) and the triangle inequality.
        let ev = i.symmetric_eigenvalues();
        let largest = ev.abs().max();
        let tol = 1e-9 * largest;
        let (l1, l2, l3) = (ev[0], ev[1], ev[2]);
        let lowest = l1.min(l2).min(l3);
        let (r1, r2, r3) = (round4(l1), round4(l2), round4(l3));
        let share = |by: f64| {
            if largest > 0.0 {
                format!(" ({:.2} % of the largest moment)", 100.0 * by / largest)
            } else {
                String::new()
            }
        };
        if lowest < -tol {
            return Some(format!(
                "inertia [ixx {} iyy {} izz {} ixy {} ixz {} iyz {}] kg·m² is not positive semi-definite (principal moments {r1}, {r2}, {r3}: negative by {} kg·m²{})",
                i[(0, 0)],
                i[(1, 1)],
                i[(2, 2)],
                i[(0, 1)],
                i[(0, 2)],
                i[(1, 2)],
                round4(-lowest),
                share(-lowest)
            ));
        }
        let sum = l1 + l2 + l3;
        // λa + λb − λc = sum − 2 λc: the worst violation is at the largest moment.
        let worst = [l1, l2, l3]
            .iter()
            .map(|&l| sum - 2.0 * l)
            .fold(f64::INFINITY, f64::min);
        if worst < -tol {
            return Some(format!(
                "principal moments {r1}, {r2}, {r3} kg·m² violate the triangle inequality by {} kg·m²{}: no rigid body has them",
                round4(-worst),
                share(-worst)
            ));
        }
        None
    }

    /// The same mass properties expressed in frame `a`, given `a_from_b` with `self` in `b`:
    /// `c_a = a_from_b · c_b`, `I_a = R I_b Rᵀ`.
    ///
    /// ```
    /// use copzmp::model::BodyInertia;
    /// use copzmp::spatial::{Point3, Pose};
    /// let b = BodyInertia::from_components(1.0, Point3::new(0.1, 0.0, 0.0), [1.0, 2.0, 3.0, 0.0, 0.0, 0.0]);
    /// let a = b.transformed(&Pose::translation(0.0, 0.0, 1.0));
    /// assert_eq!(a.com, Point3::new(0.1, 0.0, 1.0));
    /// ```
    pub fn transformed(&self, a_from_b: &Pose) -> Self {
        let r = a_from_b.rotation.to_rotation_matrix().into_inner();
        Self {
            mass: self.mass,
            com: a_from_b * self.com,
            inertia_at_com: r * self.inertia_at_com * r.transpose(),
        }
    }

    /// The union of two bodies given in the same frame: total mass, joint CoM and the inertia
    /// about it (parallel-axis theorem, `I_G = Σ I_i + m_i ([d_i]ᵀ[d_i])`, `d_i = c_i − G`).
    ///
    /// ```
    /// use copzmp::model::BodyInertia;
    /// use copzmp::spatial::Point3;
    /// let a = BodyInertia::from_components(1.0, Point3::new(-1.0, 0.0, 0.0), [0.0; 6]);
    /// let b = BodyInertia::from_components(1.0, Point3::new(1.0, 0.0, 0.0), [0.0; 6]);
    /// let ab = a.combined(&b);
    /// assert_eq!(ab.com, Point3::origin());
    /// assert_eq!(ab.inertia_at_com[(2, 2)], 2.0); // two unit masses 1 m from the z axis
    /// ```
    pub fn combined(&self, other: &Self) -> Self {
        let mass = self.mass + other.mass;
        if mass == 0.0 {
            return Self {
                mass: 0.0,
                com: Point3::origin(),
                inertia_at_com: self.inertia_at_com + other.inertia_at_com,
            };
        }
        let com =
            Point3::from((self.com.coords * self.mass + other.com.coords * other.mass) / mass);
        let shift = |b: &Self| -> Matrix3<f64> {
            let d: Vec3 = b.com - com;
            (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * b.mass
        };
        Self {
            mass,
            com,
            inertia_at_com: self.inertia_at_com + shift(self) + other.inertia_at_com + shift(other),
        }
    }
}

/// `x` rounded to 4 significant digits, for messages (`6.667e-1`, not `6.666666666666667e-1`;
/// `0`, not `0e0`).
fn round4(x: f64) -> String {
    let r: f64 = format!("{x:.3e}").parse().unwrap_or(x);
    if r == 0.0 {
        "0".into()
    } else {
        format!("{r:e}")
    }
}

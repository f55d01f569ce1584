//! Whole-body quantities of a segment model (eqs. 8–9 inputs): [`SegmentModel::centroidal`].
//! The model type is in [`crate::model::segments`]; this floor adds the computation.

use super::centroidal::CentroidalDynamics;
use crate::model::segments::{SegmentModel, SegmentModelError, SegmentState};
use crate::spatial::{Point3, Vec3};

impl SegmentModel {
    /// Whole-body quantities of one sample (`states` in the model's segment order), allocation
    /// free:
    ///
    /// - `m = Σ mᵢ`, `G = Σ mᵢ cᵢ / m`, `a_G = Σ mᵢ aᵢ / m`;
    /// - `dH_G/dt = Σ [Rᵢ Iᵢ Rᵢᵀ ω̇ᵢ + ωᵢ × (Rᵢ Iᵢ Rᵢᵀ ωᵢ) + (cᵢ − G) × mᵢ aᵢ]`: the derivative of
    ///   `H_G = Σ [Iᵢʷ ωᵢ + (cᵢ − G) × mᵢ (vᵢ − v_G)]` (König), where the terms in `v_G` and
    ///   `a_G` vanish because `Σ mᵢ (cᵢ − G) = 0` and `d/dt (Iᵢʷ) ωᵢ = ωᵢ × Iᵢʷ ωᵢ` (Euler).
    ///
    /// Also the momentum: `m v_G = Σ mᵢ vᵢ` and `H_G = Σ [Iᵢʷ ωᵢ + (cᵢ − G) × mᵢ vᵢ]`.
    /// These feed eqs. (8)–(9) ([`CentroidalDynamics::gravito_inertial_wrench`]).
    ///
    /// ```
    /// use copzmp::io::segments::parse_segment_model;
    /// use copzmp::model::segments::SegmentState;
    /// use copzmp::spatial::{Point3, Rotation, Vec3};
    /// let m = parse_segment_model("s.toml", "[[segment]]\nname = \"a\"\nmass = 2\ninertia = [0.1, 0.1, 0.1, 0, 0, 0]\n[[segment]]\nname = \"b\"\nmass = 2\ninertia = [0.1, 0.1, 0.1, 0, 0, 0]\n").unwrap();
    /// let state = |x: f64| SegmentState { com: Point3::new(x, 0.0, 1.0), ..SegmentState::at_rest(Point3::origin(), Rotation::identity()) };
    /// let c = m.centroidal(&[state(0.0), state(1.0)]).unwrap();
    /// assert_eq!((c.mass, c.com), (4.0, Point3::new(0.5, 0.0, 1.0)));
    /// ```
    pub fn centroidal(
        &self,
        states: &[SegmentState],
    ) -> Result<CentroidalDynamics, SegmentModelError> {
        let segments = self.segments();
        if states.len() != segments.len() {
            return Err(SegmentModelError::StateCount {
                expected: segments.len(),
                found: states.len(),
            });
        }
        let m = self.mass();
        // Local origin at the first CoM: keeps precision for lab frames far from the origin.
        let origin = states.first().map_or(Point3::origin(), |s| s.com);
        let mut moment = Vec3::zeros();
        let mut momentum = Vec3::zeros(); // Σ mᵢ vᵢ
        let mut force = Vec3::zeros(); // Σ mᵢ aᵢ
        for (seg, s) in segments.iter().zip(states) {
            moment += (s.com - origin) * seg.mass();
            momentum += s.com_velocity * seg.mass();
            force += s.com_acceleration * seg.mass();
        }
        let com = origin + moment / m;
        let mut h = Vec3::zeros();
        let mut dh = Vec3::zeros();
        for (seg, s) in segments.iter().zip(states) {
            // Rᵢ Iᵢ Rᵢᵀ x as R (I (Rᵀ x)): matrix-vector products only.
            let r = s.world_from_segment.to_rotation_matrix();
            let r = r.matrix();
            let w = s.angular_velocity;
            let arm = s.com - com;
            let spin = r * (seg.inertia() * r.tr_mul(&w));
            let euler = r * (seg.inertia() * r.tr_mul(&s.angular_acceleration));
            h += spin + arm.cross(&(s.com_velocity * seg.mass()));
            dh += euler + w.cross(&spin) + arm.cross(&(s.com_acceleration * seg.mass()));
        }
        Ok(CentroidalDynamics {
            mass: m,
            com,
            com_velocity: momentum / m,
            com_acceleration: force / m,
            linear_momentum: momentum,
            angular_momentum: h,
            angular_momentum_rate: dh,
        })
    }
}

//! Wrenches (force + moment about a point) and twists (velocity field of a rigid body).

use super::{Point3, Pose, Vec3};

/// A wrench: a resultant force `R` and its moment `M_Q` about the reference point `Q`.
///
/// All three (force in N, moment in N·m, point in m) are in the coordinates of the same frame,
/// the world frame unless the variable's name says otherwise. The moment field of the wrench is
/// `M_P = M_Q + R × QP` (Appendix I-A of Sardain & Bessonnet, 2004).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wrench {
    /// Resultant force `R`, N.
    pub force: Vec3,
    /// Moment `M_Q` about [`Wrench::point`], N·m.
    pub moment: Vec3,
    /// Reference point `Q` the moment is taken about, m.
    pub point: Point3,
}

impl Wrench {
    /// A wrench of force `force` (N) and moment `moment` (N·m) about `point` (m), the pair
    /// `{R, M_Q}` of the paper (Appendix I-A).
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Vec3, Wrench};
    /// let w = Wrench::new(Vec3::z(), Vec3::x(), Point3::new(1.0, 0.0, 0.0));
    /// assert_eq!(w.point, Point3::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    pub const fn new(force: Vec3, moment: Vec3, point: Point3) -> Self {
        Self {
            force,
            moment,
            point,
        }
    }

    /// The zero wrench, referred to `point`.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Vec3, Wrench};
    /// let w = Wrench::zero_at(Point3::origin());
    /// assert_eq!(w.moment_at(&Point3::new(3.0, 2.0, 1.0)), Vec3::zeros());
    /// ```
    #[inline]
    pub fn zero_at(point: Point3) -> Self {
        Self::new(Vec3::zeros(), Vec3::zeros(), point)
    }

    /// A pure force `force` (N) applied at `point` (m): zero moment about that point (eq. 11
    /// read backwards: a force at the CoP has no moment there).
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Vec3, Wrench};
    /// let w = Wrench::force_at(Vec3::new(0.0, 0.0, 100.0), Point3::new(0.1, 0.0, 0.0));
    /// // About the origin: M_O = OC × R (eq. 11).
    /// assert!((w.moment_at(&Point3::origin()) - Vec3::new(0.0, -10.0, 0.0)).norm() < 1e-12);
    /// ```
    #[inline]
    pub fn force_at(force: Vec3, point: Point3) -> Self {
        Self::new(force, Vec3::zeros(), point)
    }

    /// Appendix I-A: the moment of the field at any point `p`, `M_P = M_Q + R × QP`.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Vec3, Wrench};
    /// let w = Wrench::force_at(Vec3::new(0.0, 0.0, 10.0), Point3::origin());
    /// let m = w.moment_at(&Point3::new(1.0, 0.0, 0.0));
    /// assert_eq!(m, Vec3::new(0.0, 10.0, 0.0));
    /// ```
    #[inline]
    pub fn moment_at(&self, p: &Point3) -> Vec3 {
        self.moment + self.force.cross(&(p - self.point))
    }

    /// The same wrench referred to another point `p` (transport of the moment, Appendix I-A).
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Vec3, Wrench};
    /// let w = Wrench::new(Vec3::new(1.0, 2.0, 30.0), Vec3::new(0.5, -1.0, 0.2), Point3::origin());
    /// let p = Point3::new(0.3, -0.2, 0.1);
    /// let back = w.at(p).at(Point3::origin());
    /// assert!((back.moment - w.moment).norm() < 1e-12);
    /// ```
    #[inline]
    pub fn at(&self, p: Point3) -> Self {
        Self::new(self.force, self.moment_at(&p), p)
    }

    /// The sum of `self` and `other`, referred to `self`'s point (`other` is transported first).
    /// Eq. (28)–(29) are this sum for two contacts.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Vec3, Wrench};
    /// let a = Wrench::force_at(Vec3::new(0.0, 0.0, 10.0), Point3::new(-0.1, 0.0, 0.0));
    /// let b = Wrench::force_at(Vec3::new(0.0, 0.0, 10.0), Point3::new(0.1, 0.0, 0.0));
    /// let s = a.at(Point3::origin()).plus(&b);
    /// assert_eq!(s.force.z, 20.0);
    /// assert!(s.moment.norm() < 1e-12);
    /// ```
    #[inline]
    pub fn plus(&self, other: &Wrench) -> Self {
        Self::new(
            self.force + other.force,
            self.moment + other.moment_at(&self.point),
            self.point,
        )
    }

    /// The sum of any number of wrenches, referred to `point`.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Vec3, Wrench};
    /// let ws = [
    ///     Wrench::force_at(Vec3::z(), Point3::new(1.0, 0.0, 0.0)),
    ///     Wrench::force_at(Vec3::z(), Point3::new(-1.0, 0.0, 0.0)),
    /// ];
    /// let s = Wrench::sum_at(Point3::origin(), ws.iter());
    /// assert_eq!(s.force, Vec3::new(0.0, 0.0, 2.0));
    /// ```
    pub fn sum_at<'a>(point: Point3, wrenches: impl IntoIterator<Item = &'a Wrench>) -> Self {
        wrenches
            .into_iter()
            .fold(Self::zero_at(point), |acc, w| acc.plus(w))
    }

    /// Change of frame: `a_from_b.transform_wrench(w_in_b)` gives the same wrench in frame `a`
    /// (force and moment rotated, point mapped).
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Pose, Vec3, Wrench};
    /// let world_from_sensor = Pose::translation(0.0, 0.0, 0.1);
    /// let w_in_sensor = Wrench::force_at(Vec3::new(0.0, 0.0, 5.0), Point3::origin());
    /// let w = Wrench::in_frame(&world_from_sensor, &w_in_sensor);
    /// assert_eq!(w.point, Point3::new(0.0, 0.0, 0.1));
    /// ```
    #[inline]
    pub fn in_frame(a_from_b: &Pose, w_in_b: &Wrench) -> Self {
        Self::new(
            a_from_b.rotation * w_in_b.force,
            a_from_b.rotation * w_in_b.moment,
            a_from_b * w_in_b.point,
        )
    }

    /// Power of this wrench on a rigid body moving with `twist` (W): `R·v_P + M_P·ω` (the
    /// wrench–twist pairing), independent of the point `P` used: transporting the wrench adds
    /// `R × QP·ω` to the moment part and the twist removes the same from the force part.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Twist, Vec3, Wrench};
    /// let w = Wrench::force_at(Vec3::new(2.0, 0.0, 0.0), Point3::origin());
    /// let t = Twist::new(Vec3::new(3.0, 0.0, 0.0), Vec3::zeros(), Point3::origin());
    /// assert_eq!(w.power(&t), 6.0);
    /// ```
    #[inline]
    pub fn power(&self, twist: &Twist) -> f64 {
        self.force.dot(&twist.linear_at(&self.point)) + self.moment.dot(&twist.angular)
    }

    /// True when force, moment and point are all finite.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Vec3, Wrench};
    /// assert!(Wrench::zero_at(Point3::origin()).is_finite());
    /// assert!(!Wrench::force_at(Vec3::new(f64::NAN, 0.0, 0.0), Point3::origin()).is_finite());
    /// ```
    #[inline]
    pub fn is_finite(&self) -> bool {
        super::is_finite3(&self.force)
            && super::is_finite3(&self.moment)
            && super::is_finite3(&self.point.coords)
    }

    /// The 6-vector `[force; moment]` (moment about [`Wrench::point`]): the order fixed for the
    /// whole crate (Pinocchio's `Force` uses the same `[linear; angular]` order).
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Vec3, Wrench};
    /// let w = Wrench::new(Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0), Point3::origin());
    /// assert_eq!(w.to_vector6()[2], 3.0);
    /// assert_eq!(w.to_vector6()[3], 4.0);
    /// ```
    #[inline]
    pub fn to_vector6(&self) -> nalgebra::Vector6<f64> {
        nalgebra::Vector6::new(
            self.force.x,
            self.force.y,
            self.force.z,
            self.moment.x,
            self.moment.y,
            self.moment.z,
        )
    }

    /// The inverse of [`Wrench::to_vector6`]: `[force; moment]` with the moment about `point`.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Vec3, Wrench};
    /// let w = Wrench::new(Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0), Point3::origin());
    /// assert_eq!(Wrench::from_vector6(&w.to_vector6(), w.point), w);
    /// ```
    #[inline]
    pub fn from_vector6(v: &nalgebra::Vector6<f64>, point: Point3) -> Self {
        Self::new(
            Vec3::new(v[0], v[1], v[2]),
            Vec3::new(v[3], v[4], v[5]),
            point,
        )
    }

    /// The power's two pieces `(R·v_P, M_P·ω)` at this wrench's point `P`, W: the power of the
    /// force through the velocity of the point and that of the moment through the rotation. Their
    /// sum, [`Wrench::power`], does not depend on `P`; each piece does.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Twist, Vec3, Wrench};
    /// let w = Wrench::force_at(Vec3::new(0.0, 0.0, 10.0), Point3::new(1.0, 0.0, 0.0));
    /// let t = Twist::new(Vec3::zeros(), Vec3::new(0.0, 1.0, 0.0), Point3::origin());
    /// let (force_part, moment_part) = w.power_parts(&t);
    /// assert!((force_part + 10.0).abs() < 1e-12 && moment_part == 0.0);
    /// let (f2, m2) = w.at(Point3::origin()).power_parts(&t);
    /// assert!(f2 == 0.0 && (m2 + 10.0).abs() < 1e-12);
    /// ```
    #[inline]
    pub fn power_parts(&self, twist: &Twist) -> (f64, f64) {
        (
            self.force.dot(&twist.linear_at(&self.point)),
            self.moment.dot(&twist.angular),
        )
    }

    /// The tangential and normal parts of the moment about this wrench's point for a unit
    /// `normal`: `(M − (M·n) n, M·n)`. At a CoP the first vanishes (eq. 7), at a ZMP too (eq. 10).
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Vec3, Wrench};
    /// let w = Wrench::new(Vec3::z(), Vec3::new(1.0, 2.0, 3.0), Point3::origin());
    /// let (t, n) = w.moment_split(&Vec3::z());
    /// assert_eq!((t, n), (Vec3::new(1.0, 2.0, 0.0), 3.0));
    /// ```
    #[inline]
    pub fn moment_split(&self, normal: &Vec3) -> (Vec3, f64) {
        let mn = self.moment.dot(normal);
        (self.moment - normal * mn, mn)
    }
}

/// The opposite wrench `-w` (same point). Eqs. (18)–(19): contact = −gravito-inertial.
///
/// ```
/// use copzmp::spatial::{Point3, Vec3, Wrench};
/// let w = Wrench::new(Vec3::z(), Vec3::x(), Point3::origin());
/// let s = w.plus(&-w);
/// assert_eq!((s.force, s.moment), (Vec3::zeros(), Vec3::zeros()));
/// ```
impl core::ops::Neg for Wrench {
    type Output = Wrench;
    /// `-w`: force and moment negated, same point.
    #[inline]
    fn neg(self) -> Wrench {
        Wrench::new(-self.force, -self.moment, self.point)
    }
}

/// A twist: the velocity field of a rigid body, linear velocity `v_Q` (m/s) of the reference
/// point `Q` and angular velocity `ω` (rad/s), in the coordinates of one frame.
/// `v_P = v_Q + ω × QP`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Twist {
    /// Linear velocity of the body point coinciding with [`Twist::point`], m/s.
    pub linear: Vec3,
    /// Angular velocity, rad/s.
    pub angular: Vec3,
    /// Reference point, m.
    pub point: Point3,
}

impl Twist {
    /// A twist of linear velocity `linear` (m/s) of the body point at `point` (m) and angular
    /// velocity `angular` (rad/s).
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Twist, Vec3};
    /// let t = Twist::new(Vec3::x(), Vec3::z(), Point3::origin());
    /// assert_eq!(t.angular, Vec3::z());
    /// ```
    #[inline]
    pub const fn new(linear: Vec3, angular: Vec3, point: Point3) -> Self {
        Self {
            linear,
            angular,
            point,
        }
    }

    /// The velocity of the body point at `p`: `v_P = v_Q + ω × QP`.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Twist, Vec3};
    /// let spin = Twist::new(Vec3::zeros(), Vec3::z(), Point3::origin());
    /// assert!((spin.linear_at(&Point3::new(1.0, 0.0, 0.0)) - Vec3::y()).norm() < 1e-15);
    /// ```
    #[inline]
    pub fn linear_at(&self, p: &Point3) -> Vec3 {
        self.linear + self.angular.cross(&(p - self.point))
    }

    /// The same twist referred to point `p`.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Twist, Vec3};
    /// let t = Twist::new(Vec3::x(), Vec3::new(0.1, 0.2, 0.3), Point3::origin());
    /// let back = t.at(Point3::new(1.0, -2.0, 0.5)).at(Point3::origin());
    /// assert!((back.linear - t.linear).norm() < 1e-12);
    /// ```
    #[inline]
    pub fn at(&self, p: Point3) -> Self {
        Self::new(self.linear_at(&p), self.angular, p)
    }

    /// Change of frame: the same twist in frame `a` from its coordinates in frame `b`.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Pose, Twist, Vec3};
    /// let world_from_body = Pose::translation(1.0, 0.0, 0.0);
    /// let t_in_body = Twist::new(Vec3::x(), Vec3::z(), Point3::origin());
    /// let t = Twist::in_frame(&world_from_body, &t_in_body);
    /// assert_eq!(t.point, Point3::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    pub fn in_frame(a_from_b: &Pose, t_in_b: &Twist) -> Self {
        Self::new(
            a_from_b.rotation * t_in_b.linear,
            a_from_b.rotation * t_in_b.angular,
            a_from_b * t_in_b.point,
        )
    }

    /// The 6-vector `[linear; angular]` (linear velocity of the body point at [`Twist::point`]).
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Twist, Vec3};
    /// let t = Twist::new(Vec3::x(), Vec3::z(), Point3::origin());
    /// assert_eq!(t.to_vector6()[0], 1.0);
    /// assert_eq!(t.to_vector6()[5], 1.0);
    /// ```
    #[inline]
    pub fn to_vector6(&self) -> nalgebra::Vector6<f64> {
        nalgebra::Vector6::new(
            self.linear.x,
            self.linear.y,
            self.linear.z,
            self.angular.x,
            self.angular.y,
            self.angular.z,
        )
    }

    /// True when linear velocity, angular velocity and point are all finite.
    ///
    /// ```
    /// use copzmp::spatial::{Point3, Twist, Vec3};
    /// assert!(Twist::new(Vec3::x(), Vec3::z(), Point3::origin()).is_finite());
    /// ```
    #[inline]
    pub fn is_finite(&self) -> bool {
        super::is_finite3(&self.linear)
            && super::is_finite3(&self.angular)
            && super::is_finite3(&self.point.coords)
    }
}

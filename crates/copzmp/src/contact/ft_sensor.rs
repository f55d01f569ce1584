//! A 6-axis force/torque sensor mounted above the sole (the ankle sensor of Bip and most
//! humanoids).
//!
//! Reading convention (`docs/formats.md`, "Force/torque sensor file"): the wrench exerted **by the
//! part below the sensor (foot side) on the part above it (leg side)**, force in N and moment about
//! the sensor origin in N·m, both in the sensor frame. When the foot stands still the reading is
//! the ground reaction minus the weight of what is below the sensor.

use super::ContactError;
use crate::balance::{center_of_pressure, gravito_inertial_wrench, CenterOfPressure};
use crate::spatial::{Plane, Point3, Pose, Vec3, Wrench};
use nalgebra::Matrix3;

/// One reading of a 6-axis F/T sensor: force (N) and torque about the sensor origin (N·m), sensor
/// frame, exerted by the foot side on the leg side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FtReading {
    /// Force, N, sensor frame.
    pub force: Vec3,
    /// Torque about the sensor origin, N·m, sensor frame.
    pub torque: Vec3,
}

impl FtReading {
    /// A reading from the six columns `fx fy fz tx ty tz` of the sensor file.
    ///
    /// ```
    /// use copzmp::contact::ft_sensor::FtReading;
    /// let r = FtReading::from_array([1.0, 2.0, 3.0, 0.1, 0.2, 0.3]);
    /// assert_eq!(r.force.z, 3.0);
    /// assert_eq!(r.torque.x, 0.1);
    /// ```
    pub fn from_array(v: [f64; 6]) -> Self {
        Self {
            force: Vec3::new(v[0], v[1], v[2]),
            torque: Vec3::new(v[3], v[4], v[5]),
        }
    }

    /// The zero reading.
    ///
    /// ```
    /// use copzmp::contact::ft_sensor::FtReading;
    /// assert_eq!(FtReading::zero().force.norm(), 0.0);
    /// ```
    pub fn zero() -> Self {
        Self::from_array([0.0; 6])
    }

    /// The reading as a wrench in the sensor frame, about the sensor origin.
    ///
    /// ```
    /// use copzmp::contact::ft_sensor::FtReading;
    /// use copzmp::spatial::Point3;
    /// let w = FtReading::from_array([0.0, 0.0, 5.0, 0.0, 0.0, 0.0]).wrench_in_sensor();
    /// assert_eq!(w.point, Point3::origin());
    /// ```
    pub fn wrench_in_sensor(&self) -> Wrench {
        Wrench::new(self.force, self.torque, Point3::origin())
    }
}

/// The rigid part below the sensor (sole plate, foot): what the sensor carries besides the ground
/// contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassBelow {
    /// Mass, kg (≥ 0).
    pub mass: f64,
    /// Its centre of mass, m, sensor frame.
    pub com_in_sensor: Point3,
    /// Its inertia tensor about its centre of mass, kg·m², sensor axes. Used only when the
    /// angular velocity and acceleration are known ([`FootMotion`]).
    pub inertia_in_sensor: Matrix3<f64>,
}

impl MassBelow {
    /// A point mass `mass` (kg) at `com_in_sensor` (m, sensor frame), no rotational inertia.
    ///
    /// ```
    /// use copzmp::contact::ft_sensor::MassBelow;
    /// use copzmp::spatial::Point3;
    /// let m = MassBelow::point_mass(0.35, Point3::new(0.0, 0.0, -0.03));
    /// assert_eq!(m.inertia_in_sensor.norm(), 0.0);
    /// ```
    pub fn point_mass(mass: f64, com_in_sensor: Point3) -> Self {
        Self {
            mass,
            com_in_sensor,
            inertia_in_sensor: Matrix3::zeros(),
        }
    }
}

/// The motion of the part below the sensor, when known (from the robot's kinematics), world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FootMotion {
    /// Acceleration of its centre of mass, m/s², world frame.
    pub com_acceleration: Vec3,
    /// Angular velocity, rad/s, world frame.
    pub angular_velocity: Vec3,
    /// Angular acceleration, rad/s², world frame.
    pub angular_acceleration: Vec3,
}

impl FootMotion {
    /// A foot at rest (zero accelerations and velocity).
    ///
    /// ```
    /// use copzmp::contact::ft_sensor::FootMotion;
    /// assert_eq!(FootMotion::at_rest().com_acceleration.norm(), 0.0);
    /// ```
    pub fn at_rest() -> Self {
        Self {
            com_acceleration: Vec3::zeros(),
            angular_velocity: Vec3::zeros(),
            angular_acceleration: Vec3::zeros(),
        }
    }
}

/// A 6-axis force/torque sensor and its calibration: mounting pose relative to the sole, bias and
/// the mass below it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FtSensor {
    /// Pose of the sensor frame in the sole frame (`sole_from_sensor`): the sole frame has its
    /// origin on the sole plane and its `z` axis normal to it, toward the leg.
    pub sole_from_sensor: Pose,
    /// Subtracted from every reading (the reading of the unloaded sensor), sensor frame.
    pub bias: FtReading,
    /// The part below the sensor; `None` when its weight is negligible or already compensated.
    pub mass_below: Option<MassBelow>,
}

impl FtSensor {
    /// A sensor mounted at `sole_from_sensor`, no bias, no mass below.
    ///
    /// ```
    /// use copzmp::contact::ft_sensor::FtSensor;
    /// use copzmp::spatial::Pose;
    /// let s = FtSensor::new(Pose::translation(0.0, 0.0, 0.1));
    /// assert!(s.mass_below.is_none());
    /// ```
    pub fn new(sole_from_sensor: Pose) -> Self {
        Self {
            sole_from_sensor,
            bias: FtReading::zero(),
            mass_below: None,
        }
    }

    /// The same sensor with a bias (offset) to remove from every reading.
    ///
    /// ```
    /// use copzmp::contact::ft_sensor::{FtReading, FtSensor};
    /// use copzmp::spatial::Pose;
    /// let s = FtSensor::new(Pose::identity()).with_bias(FtReading::from_array([0.0, 0.0, 2.0, 0.0, 0.0, 0.0]));
    /// let r = s.unbiased(&FtReading::from_array([0.0, 0.0, 10.0, 0.0, 0.0, 0.0]));
    /// assert_eq!(r.force.z, 8.0);
    /// ```
    pub fn with_bias(mut self, bias: FtReading) -> Self {
        self.bias = bias;
        self
    }

    /// The same sensor compensating the mass below it. A negative or non-finite mass is rejected.
    ///
    /// ```
    /// use copzmp::contact::ft_sensor::{FtSensor, MassBelow};
    /// use copzmp::spatial::{Point3, Pose};
    /// let s = FtSensor::new(Pose::identity()).with_mass_below(MassBelow::point_mass(0.4, Point3::origin()));
    /// assert!(s.is_ok());
    /// let bad = FtSensor::new(Pose::identity()).with_mass_below(MassBelow::point_mass(-1.0, Point3::origin()));
    /// assert!(bad.is_err());
    /// ```
    pub fn with_mass_below(mut self, below: MassBelow) -> Result<Self, ContactError> {
        if !(below.mass >= 0.0 && below.mass.is_finite()) {
            return Err(ContactError::Calibration {
                what: "mass below the sensor must be finite and >= 0 kg",
            });
        }
        if !(below.com_in_sensor.coords.iter().all(|c| c.is_finite())
            && below.inertia_in_sensor.iter().all(|c| c.is_finite()))
        {
            return Err(ContactError::Calibration {
                what: "centre of mass or inertia below the sensor is not finite",
            });
        }
        self.mass_below = Some(below);
        Ok(self)
    }

    /// The reading minus the bias.
    ///
    /// ```
    /// use copzmp::contact::ft_sensor::{FtReading, FtSensor};
    /// use copzmp::spatial::Pose;
    /// let s = FtSensor::new(Pose::identity());
    /// let r = FtReading::from_array([1.0; 6]);
    /// assert_eq!(s.unbiased(&r), r);
    /// ```
    pub fn unbiased(&self, reading: &FtReading) -> FtReading {
        FtReading {
            force: reading.force - self.bias.force,
            torque: reading.torque - self.bias.torque,
        }
    }

    /// The unbiased reading transported to the sole: the same wrench (foot side on leg side) in
    /// sole coordinates, about the sole origin (Appendix I-A transport `M_O = M_S + R × SO`). No
    /// mass compensation.
    ///
    /// ```
    /// use copzmp::contact::ft_sensor::{FtReading, FtSensor};
    /// use copzmp::spatial::{Point3, Pose};
    /// // Sensor 0.1 m above the sole; a lateral force of 10 N along x at the sensor.
    /// let s = FtSensor::new(Pose::translation(0.0, 0.0, 0.1));
    /// let w = s.wrench_in_sole(&FtReading::from_array([10.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
    /// assert_eq!(w.point, Point3::origin());
    /// assert!((w.moment.y - 1.0).abs() < 1e-12); // R × SO = (10,0,0) × (0,0,-0.1) = (0, 1, 0)
    /// ```
    pub fn wrench_in_sole(&self, reading: &FtReading) -> Wrench {
        let w_in_sensor = self.unbiased(reading).wrench_in_sensor();
        Wrench::in_frame(&self.sole_from_sensor, &w_in_sensor).at(Point3::origin())
    }

    /// The inverse of [`FtSensor::wrench_in_sole`]: the reading (bias included) this sensor gives
    /// for a wrench `w_in_sole` (sole frame, any reference point). A wrench transported to the sole
    /// and back is unchanged (a property test checks it).
    ///
    /// ```
    /// use copzmp::contact::ft_sensor::{FtReading, FtSensor};
    /// use copzmp::spatial::Pose;
    /// let s = FtSensor::new(Pose::translation(0.01, -0.02, 0.1));
    /// let r = FtReading::from_array([3.0, -2.0, 50.0, 0.4, -0.1, 0.05]);
    /// let back = s.reading_from_sole_wrench(&s.wrench_in_sole(&r));
    /// assert!((back.torque - r.torque).norm() < 1e-12);
    /// ```
    pub fn reading_from_sole_wrench(&self, w_in_sole: &Wrench) -> FtReading {
        let sensor_from_sole = self.sole_from_sensor.inverse();
        let w = Wrench::in_frame(&sensor_from_sole, w_in_sole).at(Point3::origin());
        FtReading {
            force: w.force + self.bias.force,
            torque: w.moment + self.bias.torque,
        }
    }

    /// The ground contact wrench on the foot, world frame, about the sole origin.
    ///
    /// Newton–Euler equations of the part below the sensor — eqs. (8)–(9) applied to that one body:
    /// `W_contact + W_gravity − W_reading = {m a_G, dH_G/dt}`, i.e.
    /// `W_contact = W_reading − W^gi_below` with `W^gi_below = {m g − m a_G, −dH_G/dt}` about its
    /// CoM `G`, `dH_G/dt = I ω̇ + ω × I ω` (world axes). With `motion = None` the part below is
    /// taken at rest (gravity only); with no [`MassBelow`] the reading is the contact wrench.
    ///
    /// * `reading` — raw sensor reading (bias is removed here).
    /// * `world_from_sensor` — pose of the sensor frame in the world.
    /// * `gravity` — m/s², world frame (e.g. [`crate::balance::STANDARD_GRAVITY`]).
    ///
    /// ```
    /// use copzmp::balance::STANDARD_GRAVITY;
    /// use copzmp::contact::ft_sensor::{FtReading, FtSensor, MassBelow};
    /// use copzmp::spatial::{Point3, Pose};
    /// // Foot of 0.5 kg at rest, sensor reads 100 N up: the ground pushes 100 + 4.905 N.
    /// let s = FtSensor::new(Pose::translation(0.0, 0.0, 0.1))
    ///     .with_mass_below(MassBelow::point_mass(0.5, Point3::new(0.0, 0.0, -0.05))).unwrap();
    /// let world_from_sensor = Pose::translation(0.0, 0.0, 0.1);
    /// let w = s.contact_wrench(&FtReading::from_array([0.0, 0.0, 100.0, 0.0, 0.0, 0.0]), &world_from_sensor, STANDARD_GRAVITY, None);
    /// assert!((w.force.z - 104.905).abs() < 1e-9);
    /// ```
    pub fn contact_wrench(
        &self,
        reading: &FtReading,
        world_from_sensor: &Pose,
        gravity: Vec3,
        motion: Option<&FootMotion>,
    ) -> Wrench {
        let world_from_sole = world_from_sensor * self.sole_from_sensor.inverse();
        let sole_origin: Point3 = world_from_sole.translation.vector.into();
        let w_reading = Wrench::in_frame(
            world_from_sensor,
            &self.unbiased(reading).wrench_in_sensor(),
        )
        .at(sole_origin);
        let Some(below) = &self.mass_below else {
            return w_reading;
        };
        let com = world_from_sensor * below.com_in_sensor;
        let (a_g, h_dot) = match motion {
            None => (Vec3::zeros(), Vec3::zeros()),
            Some(m) => {
                let r = world_from_sensor.rotation.to_rotation_matrix();
                let inertia_world = r.matrix() * below.inertia_in_sensor * r.matrix().transpose();
                let h_dot = inertia_world * m.angular_acceleration
                    + m.angular_velocity
                        .cross(&(inertia_world * m.angular_velocity));
                (m.com_acceleration, h_dot)
            }
        };
        let gi_below = gravito_inertial_wrench(below.mass, com, a_g, h_dot, gravity); // eqs. (8)–(9)
        w_reading.plus(&-gi_below)
    }

    /// The CoP of this foot on its sole plane (eq. 13 applied to [`FtSensor::contact_wrench`]).
    /// For a ground plane other than the sole, pass the contact wrench to
    /// [`crate::balance::center_of_pressure`] with that plane.
    ///
    /// * `min_normal_force` — N, see [`crate::balance::DEFAULT_MIN_NORMAL_FORCE`].
    ///
    /// ```
    /// use copzmp::balance::STANDARD_GRAVITY;
    /// use copzmp::contact::ft_sensor::{FtReading, FtSensor};
    /// use copzmp::spatial::Pose;
    /// // Sensor 0.1 m above the sole: 200 N down through the sensor and a torque of 4 N·m about y
    /// // put the CoP 0.02 m behind the sensor axis (x = -My/Fz).
    /// let s = FtSensor::new(Pose::translation(0.0, 0.0, 0.1));
    /// let cop = s.center_of_pressure(&FtReading::from_array([0.0, 0.0, 200.0, 0.0, 4.0, 0.0]),
    ///     &Pose::translation(0.0, 0.0, 0.1), STANDARD_GRAVITY, None, 5.0).unwrap();
    /// assert!((cop.point.x + 0.02).abs() < 1e-12);
    /// ```
    pub fn center_of_pressure(
        &self,
        reading: &FtReading,
        world_from_sensor: &Pose,
        gravity: Vec3,
        motion: Option<&FootMotion>,
        min_normal_force: f64,
    ) -> Result<CenterOfPressure, ContactError> {
        let world_from_sole = world_from_sensor * self.sole_from_sensor.inverse();
        let w = self.contact_wrench(reading, world_from_sensor, gravity, motion);
        Ok(center_of_pressure(
            &w,
            &Plane::from_frame_z(&world_from_sole),
            min_normal_force,
        )?)
    }
}

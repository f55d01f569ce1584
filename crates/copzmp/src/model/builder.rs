//! Programmatic construction of a [`Model`] (used by the URDF loader and the sample builder).

use super::{
    BallId, BallJointInfo, BaseJoint, Body, BodyConst, BodyId, BodyInertia, Frame, FrameId,
    JointId, JointInfo, JointKind, Mimic, Model, ModelError,
};
use crate::spatial::{Pose, UnitVec3, Vec3};
use nalgebra::Matrix3;
use std::collections::HashSet;

/// Builds a [`Model`] body by body. Bodies are added below an existing parent, so the order of
/// insertion is a topological order; joints get coordinates in insertion order.
///
/// ```
/// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
/// use copzmp::spatial::{Point3, Pose, Vec3};
/// let box_inertia = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
/// let mut b = ModelBuilder::new("pendulum", BaseJoint::Fixed, "base", box_inertia);
/// let root = b.root();
/// let (_link, hinge) = b
///     .add_revolute(root, "link", "hinge", Vec3::y(), Pose::translation(0.0, 0.0, 1.0), box_inertia)
///     .unwrap();
/// let model = b.build().unwrap();
/// assert_eq!(model.joint_id("hinge").unwrap(), hinge);
/// ```
#[derive(Debug, Clone)]
pub struct ModelBuilder {
    source_name: String,
    name: String,
    base: BaseJoint,
    bodies: Vec<Body>,
    joints: Vec<JointInfo>,
    frames: Vec<Frame>,
    /// Accept inertias with a [`BodyInertia::physical_doubt`] (the reader warned about them).
    tolerate_doubtful_inertia: bool,
    warnings: Vec<String>,
    balls: Vec<BallJointInfo>,
}

impl ModelBuilder {
    /// A model with only a root body `root_name` (also a frame of that name).
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// assert_eq!(b.build().unwrap().bodies().len(), 1);
    /// ```
    pub fn new(name: &str, base: BaseJoint, root_name: &str, root_inertia: BodyInertia) -> Self {
        Self {
            source_name: "<builder>".into(),
            name: name.into(),
            base,
            bodies: vec![Body {
                name: root_name.into(),
                parent: None,
                parent_from_joint: Pose::identity(),
                joint: JointKind::Root,
                inertia: root_inertia,
            }],
            joints: Vec::new(),
            frames: vec![Frame {
                name: root_name.into(),
                body: BodyId(0),
                body_from_frame: Pose::identity(),
            }],
            tolerate_doubtful_inertia: false,
            warnings: Vec::new(),
            balls: Vec::new(),
        }
    }

    /// Lets [`ModelBuilder::build`] accept inertias that are finite with `mass ≥ 0` but
    /// physically doubtful ([`BodyInertia::physical_doubt`]); by default they are refused. A
    /// reader that tolerates them says so with one [`ModelBuilder::warn`] per link.
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::Point3;
    /// let flat = BodyInertia::from_components(1.0, Point3::origin(), [1e-3, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// assert!(ModelBuilder::new("m", BaseJoint::Floating, "base", flat).build().is_err());
    /// let b = ModelBuilder::new("m", BaseJoint::Floating, "base", flat).tolerate_doubtful_inertia(true);
    /// assert!(b.build().is_ok());
    /// ```
    pub fn tolerate_doubtful_inertia(mut self, tolerate: bool) -> Self {
        self.tolerate_doubtful_inertia = tolerate;
        self
    }

    /// Records a warning about the model being built (kept by the model: [`Model::warnings`]).
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::Point3;
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// b.warn("robot.urdf:3:5: link `base`: something doubtful");
    /// assert_eq!(b.build().unwrap().warnings().len(), 1);
    /// ```
    pub fn warn(&mut self, message: impl Into<String>) {
        self.warnings.push(message.into());
    }

    /// Sets the file name used in error messages.
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// let e = b.source_name("robot.urdf").add_frame("f", copzmp::model::BodyId(9), Pose::identity()).unwrap_err();
    /// assert!(e.to_string().contains("out of range"));
    /// ```
    pub fn source_name(mut self, source_name: &str) -> Self {
        self.source_name = source_name.into();
        self
    }

    /// The root body.
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// assert_eq!(root.0, 0);
    /// ```
    pub fn root(&self) -> BodyId {
        BodyId(0)
    }

    fn check_body(&self, b: BodyId) -> Result<(), ModelError> {
        if b.0 >= self.bodies.len() {
            return Err(ModelError::BadIndex {
                what: "body",
                index: b.0,
                len: self.bodies.len(),
            });
        }
        Ok(())
    }

    fn axis(&self, joint: &str, axis: Vec3) -> Result<UnitVec3, ModelError> {
        if !axis.iter().all(|v| v.is_finite()) {
            return Err(ModelError::NonFinite {
                source_name: self.source_name.clone(),
                element: "joint",
                name: joint.into(),
                what: "axis",
            });
        }
        let n = axis.norm();
        if n < 1e-9 {
            return Err(ModelError::ZeroAxis {
                source_name: self.source_name.clone(),
                joint: joint.into(),
            });
        }
        Ok(UnitVec3::new_unchecked(axis / n))
    }

    #[allow(clippy::too_many_arguments)] // private helper behind add_revolute/add_prismatic
    fn add_moving(
        &mut self,
        parent: BodyId,
        body_name: &str,
        joint_name: &str,
        revolute: bool,
        axis: Vec3,
        parent_from_joint: Pose,
        inertia: BodyInertia,
    ) -> Result<(BodyId, JointId), ModelError> {
        self.check_body(parent)?;
        let axis = self.axis(joint_name, axis)?;
        let joint = JointId(self.joints.len());
        let body = BodyId(self.bodies.len());
        self.bodies.push(Body {
            name: body_name.into(),
            parent: Some(parent),
            parent_from_joint,
            joint: if revolute {
                JointKind::Revolute { axis, joint }
            } else {
                JointKind::Prismatic { axis, joint }
            },
            inertia,
        });
        self.joints.push(JointInfo {
            name: joint_name.into(),
            body,
            mimic: None,
        });
        self.frames.push(Frame {
            name: body_name.into(),
            body,
            body_from_frame: Pose::identity(),
        });
        Ok((body, joint))
    }

    /// Adds body `body_name` below `parent`, moved by revolute joint `joint_name` about `axis`
    /// (joint frame; normalised here) placed at `parent_from_joint`; the body is also a frame.
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// let (body, joint) = b.add_revolute(root, "arm", "shoulder", Vec3::z(), Pose::identity(), i).unwrap();
    /// assert_eq!((body.0, joint.0), (1, 0));
    /// assert!(b.add_revolute(root, "x", "y", Vec3::zeros(), Pose::identity(), i).is_err());
    /// ```
    pub fn add_revolute(
        &mut self,
        parent: BodyId,
        body_name: &str,
        joint_name: &str,
        axis: Vec3,
        parent_from_joint: Pose,
        inertia: BodyInertia,
    ) -> Result<(BodyId, JointId), ModelError> {
        self.add_moving(
            parent,
            body_name,
            joint_name,
            true,
            axis,
            parent_from_joint,
            inertia,
        )
    }

    /// Adds a body moved by a prismatic joint (see [`ModelBuilder::add_revolute`]).
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// let (_, j) = b.add_prismatic(root, "slider", "rail", Vec3::x(), Pose::identity(), i).unwrap();
    /// assert_eq!(b.build().unwrap().joint_id("rail").unwrap(), j);
    /// ```
    pub fn add_prismatic(
        &mut self,
        parent: BodyId,
        body_name: &str,
        joint_name: &str,
        axis: Vec3,
        parent_from_joint: Pose,
        inertia: BodyInertia,
    ) -> Result<(BodyId, JointId), ModelError> {
        self.add_moving(
            parent,
            body_name,
            joint_name,
            false,
            axis,
            parent_from_joint,
            inertia,
        )
    }

    /// Adds body `body_name` below `parent`, moved by spherical (ball) joint `joint_name` whose
    /// centre is the joint-frame origin `parent_from_joint`; the body is also a frame. Its
    /// orientation is a quaternion of the state ([`super::State::ball_rotations`]).
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// let (_, ball) = b.add_spherical(root, "head", "neck", Pose::translation(0.0, 0.0, 0.3), i).unwrap();
    /// let m = b.build().unwrap();
    /// assert_eq!((m.ball_id("neck").unwrap(), m.joint_count()), (ball, 0));
    /// ```
    pub fn add_spherical(
        &mut self,
        parent: BodyId,
        body_name: &str,
        joint_name: &str,
        parent_from_joint: Pose,
        inertia: BodyInertia,
    ) -> Result<(BodyId, BallId), ModelError> {
        self.check_body(parent)?;
        let ball = BallId(self.balls.len());
        let body = BodyId(self.bodies.len());
        self.bodies.push(Body {
            name: body_name.into(),
            parent: Some(parent),
            parent_from_joint,
            joint: JointKind::Spherical { ball },
            inertia,
        });
        self.balls.push(BallJointInfo {
            name: joint_name.into(),
            body,
        });
        self.frames.push(Frame {
            name: body_name.into(),
            body,
            body_from_frame: Pose::identity(),
        });
        Ok((body, ball))
    }

    /// Adds the mass of a rigidly attached part, `inertia_in_body` given in the body frame
    /// (a merged fixed link).
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// b.add_inertia(root, &i).unwrap();
    /// assert_eq!(b.body_mass(root), 2.0);
    /// ```
    pub fn add_inertia(
        &mut self,
        body: BodyId,
        inertia_in_body: &BodyInertia,
    ) -> Result<(), ModelError> {
        self.check_body(body)?;
        let b = &mut self.bodies[body.0];
        b.inertia = b.inertia.combined(inertia_in_body);
        Ok(())
    }

    /// Adds a named frame on `body` at `body_from_frame`.
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// b.add_frame("sole", root, Pose::translation(0.0, 0.0, -0.1)).unwrap();
    /// assert!(b.build().unwrap().frame_id("sole").is_ok());
    /// ```
    pub fn add_frame(
        &mut self,
        name: &str,
        body: BodyId,
        body_from_frame: Pose,
    ) -> Result<FrameId, ModelError> {
        self.check_body(body)?;
        self.frames.push(Frame {
            name: name.into(),
            body,
            body_from_frame,
        });
        Ok(FrameId(self.frames.len() - 1))
    }

    /// Moves an existing frame (e.g. the one a body gets by default) to `body_from_frame` on its
    /// body.
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, FrameId, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// b.move_frame(FrameId(0), Pose::translation(0.0, 0.0, 0.1)).unwrap();
    /// assert!(b.move_frame(FrameId(5), Pose::identity()).is_err());
    /// assert_eq!(b.build().unwrap().frames()[0].body_from_frame.translation.z, 0.1);
    /// ```
    pub fn move_frame(&mut self, frame: FrameId, body_from_frame: Pose) -> Result<(), ModelError> {
        let len = self.frames.len();
        let f = self.frames.get_mut(frame.0).ok_or(ModelError::BadIndex {
            what: "frame",
            index: frame.0,
            len,
        })?;
        f.body_from_frame = body_from_frame;
        Ok(())
    }

    /// The number of frames added so far (the id of the next one).
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::Point3;
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// assert_eq!(ModelBuilder::new("m", BaseJoint::Floating, "base", i).frame_count(), 1);
    /// ```
    pub fn frame_count(&self) -> usize {
        self.frames.len()
    }

    /// Whether a frame of that name exists so far.
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::Point3;
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// assert!(ModelBuilder::new("m", BaseJoint::Floating, "base", i).has_frame("base"));
    /// ```
    pub fn has_frame(&self, name: &str) -> bool {
        self.frames.iter().any(|f| f.name == name)
    }

    /// Makes `joint` a mimic of `leader`: `q = multiplier · q_leader + offset`.
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// let (_, a) = b.add_revolute(root, "a", "ja", Vec3::z(), Pose::identity(), i).unwrap();
    /// let (_, c) = b.add_revolute(root, "c", "jc", Vec3::z(), Pose::identity(), i).unwrap();
    /// b.set_mimic(c, a, -1.0, 0.0).unwrap();
    /// assert_eq!(b.build().unwrap().joints()[1].mimic.unwrap().leader, a);
    /// ```
    pub fn set_mimic(
        &mut self,
        joint: JointId,
        leader: JointId,
        multiplier: f64,
        offset: f64,
    ) -> Result<(), ModelError> {
        for j in [joint, leader] {
            if j.0 >= self.joints.len() {
                return Err(ModelError::BadIndex {
                    what: "joint",
                    index: j.0,
                    len: self.joints.len(),
                });
            }
        }
        let name = self.joints[joint.0].name.clone();
        if !(multiplier.is_finite() && offset.is_finite()) {
            return Err(ModelError::NonFinite {
                source_name: self.source_name.clone(),
                element: "joint",
                name,
                what: "mimic multiplier or offset",
            });
        }
        self.joints[joint.0].mimic = Some(Mimic {
            leader,
            multiplier,
            offset,
        });
        Ok(())
    }

    /// Mass of a body so far, kg (0 for an unknown index).
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// assert_eq!(b.body_mass(root), 1.0);
    /// ```
    pub fn body_mass(&self, body: BodyId) -> f64 {
        self.bodies.get(body.0).map_or(0.0, |b| b.inertia.mass)
    }

    /// Total mass so far, kg.
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::Point3;
    /// let i = BodyInertia::from_components(2.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// b.scale_masses(1.5);
    /// assert_eq!(b.total_mass(), 3.0);
    /// ```
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.inertia.mass).sum()
    }

    /// Multiplies every mass and inertia by `factor` (MJCF `compiler settotalmass`).
    pub fn scale_masses(&mut self, factor: f64) {
        for b in &mut self.bodies {
            b.inertia.mass *= factor;
            b.inertia.inertia_at_com *= factor;
        }
    }

    /// The joint of that name added so far.
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// assert!(b.joint_by_name("nope").is_none());
    /// ```
    pub fn joint_by_name(&self, name: &str) -> Option<JointId> {
        self.joints.iter().position(|j| j.name == name).map(JointId)
    }

    /// Checks the model (names unique, mimic leaders valid, mass positive) and freezes it.
    /// ```
    /// use copzmp::model::{BaseJoint, BodyInertia, ModelBuilder};
    /// use copzmp::spatial::{Point3, Pose, Vec3};
    /// let i = BodyInertia::from_components(1.0, Point3::origin(), [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]);
    /// let mut b = ModelBuilder::new("m", BaseJoint::Floating, "base", i);
    /// let root = b.root();
    /// b.add_frame("base", root, Pose::identity()).unwrap(); // duplicate name
    /// assert!(b.build().is_err());
    /// ```
    pub fn build(self) -> Result<Model, ModelError> {
        let src = &self.source_name;
        let mut seen = HashSet::new();
        for f in &self.frames {
            if !seen.insert(f.name.as_str()) {
                return Err(ModelError::DuplicateName {
                    source_name: src.clone(),
                    name: f.name.clone(),
                });
            }
        }
        let mut seen: HashSet<&str> = self.balls.iter().map(|b| b.name.as_str()).collect();
        if seen.len() < self.balls.len() {
            let mut names = HashSet::new();
            if let Some(b) = self.balls.iter().find(|b| !names.insert(b.name.as_str())) {
                return Err(ModelError::DuplicateName {
                    source_name: src.clone(),
                    name: b.name.clone(),
                });
            }
        }
        for (i, j) in self.joints.iter().enumerate() {
            if !seen.insert(j.name.as_str()) {
                return Err(ModelError::DuplicateName {
                    source_name: src.clone(),
                    name: j.name.clone(),
                });
            }
            if let Some(m) = j.mimic {
                let leader = &self.joints[m.leader.0];
                let why = if m.leader.0 == i {
                    Some("is the joint itself")
                } else if leader.mimic.is_some() {
                    Some("is itself a mimic joint (chains are not supported)")
                } else {
                    None
                };
                if let Some(why) = why {
                    return Err(ModelError::BadMimic {
                        source_name: src.clone(),
                        joint: j.name.clone(),
                        leader: leader.name.clone(),
                        why,
                    });
                }
            }
        }
        for b in &self.bodies {
            let checked = if self.tolerate_doubtful_inertia {
                b.inertia.check_finite_mass()
            } else {
                b.inertia.check()
            };
            if let Err(what) = checked {
                return Err(ModelError::BadInertia {
                    source_name: src.clone(),
                    link: b.name.clone(),
                    what,
                });
            }
        }
        let total_mass: f64 = self.bodies.iter().map(|b| b.inertia.mass).sum();
        if total_mass.is_nan() || total_mass <= 0.0 {
            return Err(ModelError::NoMass {
                source_name: src.clone(),
            });
        }
        let consts = self
            .bodies
            .iter()
            .map(|b| {
                let parent_rot = b
                    .parent_from_joint
                    .rotation
                    .to_rotation_matrix()
                    .into_inner();
                let (kind, axis, coord) = match b.joint {
                    JointKind::Root => (0u8, Vec3::zeros(), 0usize),
                    JointKind::Revolute { axis, joint } => (1, axis.into_inner(), joint.0),
                    JointKind::Prismatic { axis, joint } => (2, axis.into_inner(), joint.0),
                    JointKind::Spherical { ball } => (3, Vec3::z(), ball.0),
                };
                let mimic = if kind == 0 || kind == 3 {
                    None
                } else {
                    self.joints[coord]
                        .mimic
                        .map(|m| (m.leader.0, m.multiplier, m.offset))
                };
                let (axis_index, axis_sign) = (0..3)
                    .find_map(|i| {
                        let e = Vec3::ith(i, 1.0);
                        if axis == e {
                            Some((i as u8, 1.0))
                        } else if axis == -e {
                            Some((i as u8, -1.0))
                        } else {
                            None
                        }
                    })
                    .unwrap_or((3, 1.0));
                BodyConst {
                    axis_index,
                    axis_sign,
                    parent: b.parent.map_or(usize::MAX, |p| p.0),
                    parent_rot_is_identity: parent_rot == Matrix3::identity(),
                    parent_rot,
                    parent_trans: b.parent_from_joint.translation.vector,
                    kind,
                    axis,
                    coord,
                    mimic,
                    mass: b.inertia.mass,
                    com: b.inertia.com.coords,
                    inertia: b.inertia.inertia_at_com,
                }
            })
            .collect();
        Ok(Model {
            name: self.name,
            base: self.base,
            bodies: self.bodies,
            joints: self.joints,
            frames: self.frames,
            balls: self.balls,
            total_mass,
            consts,
            warnings: self.warnings,
        })
    }
}

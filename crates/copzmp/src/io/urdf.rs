//! URDF reader: the links' `<inertial>`, the joints (type, parent, child, `<origin>`, `<axis>`,
//! `<mimic>`) and nothing else, built into a [`Model`] through [`ModelBuilder`] — fixed joints
//! merged, every link kept as a frame.
//!
//! What dynamics does not need is never read, so it never stops a load: `<visual>`,
//! `<collision>`, `<material>` (nameless or given twice), `<mesh>` without `filename`, `<limit>`,
//! `<dynamics>`, `<transmission>`, `<gazebo>` and any element of another tool. Every error names
//! the file, the line and column of the element, and the element (`link `x``, `joint `y``).
//!
//! Tolerated as Pinocchio tolerates them (the ZMP stays computable):
//! - **doubtful inertias** (a negative principal moment, the triangle inequality broken by
//!   rounding): loaded with one warning per link ([`Model::warnings`]) saying what is wrong and
//!   by how much; [`UrdfOptions::strict_inertia`] refuses them instead;
//! - **massless moving links** (no `<inertial>`, or zero mass), even whole massless moving
//!   subtrees: the ZMP and CoP (eqs. 8-9, 20 of Sardain & Bessonnet 2004) sum `m·a` and
//!   `dH/dt` over the bodies, to which a massless body adds exactly zero, and copzmp never
//!   inverts the joint-space mass matrix (the one computation a massless moving subtree makes
//!   singular). Only a robot of zero total mass is refused ([`ModelError::NoMass`]);
//! - **mimic chains** (a mimic joint following a mimic joint): composed into one relation to
//!   the first non-mimic joint, `q = a₁(a₂ q + b₂) + b₁`; a cycle of mimic joints is refused.
//!
//! Refused, with the element named: malformed XML, missing required attributes, numbers that
//! do not parse, NaN or infinite numbers, negative masses, loops, two parents, several roots,
//! unknown links, unknown and unsupported joint types (planar, spherical, a floating joint
//! that is not the base's), zero axes, cycles of mimic joints. A mimic joint whose leader does not
//! exist or does not move keeps its own coordinate, with a warning (Pinocchio loads such files).

use super::escaped;
use crate::model::{BodyId, BodyInertia, Model, ModelBuilder, ModelError, UrdfOptions};
use crate::spatial::{Point3, Pose, Vec3};
use nalgebra::{Translation3, UnitQuaternion};
use roxmltree::{Document, Node};
use std::collections::HashMap;
use std::path::Path;

/// Most XML nodes a URDF may have: the largest URDFs of `example-robot-data` have ~40 000; the
/// bound keeps a hostile file from growing the tree without end.
const MAX_NODES: u32 = 5_000_000;

impl Model {
    /// Loads a URDF file with the default options (floating base, doubtful inertias warned
    /// about: [`Model::warnings`]). The reader is [`crate::io::urdf`].
    ///
    /// ```no_run
    /// let model = copzmp::model::Model::from_urdf_file("robot.urdf").unwrap();
    /// println!("{} joints", model.joint_names().count());
    /// ```
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Self, ModelError> {
        read_file(path.as_ref(), &UrdfOptions::default())
    }

    /// Loads a URDF file with options (fixed base, strict inertia check, …).
    ///
    /// ```no_run
    /// use copzmp::model::{BaseJoint, Model, UrdfOptions};
    /// let opts = UrdfOptions::with_base(BaseJoint::Fixed);
    /// let arm = Model::from_urdf_file_with("arm.urdf", &opts).unwrap();
    /// ```
    pub fn from_urdf_file_with(
        path: impl AsRef<Path>,
        options: &UrdfOptions,
    ) -> Result<Self, ModelError> {
        read_file(path.as_ref(), options)
    }

    /// Parses URDF text; `source_name` is used in error messages.
    ///
    /// ```
    /// use copzmp::model::{Model, UrdfOptions};
    /// let urdf = r#"<robot name="r">
    ///   <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
    ///   <link name="leg"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
    ///   <link name="sole"/>
    ///   <joint name="hip" type="revolute"><parent link="base"/><child link="leg"/><axis xyz="0 1 0"/>
    ///     <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    ///   <joint name="ankle_fixed" type="fixed"><parent link="leg"/><child link="sole"/><origin xyz="0 0 -0.5"/></joint>
    /// </robot>"#;
    /// let model = Model::from_urdf_str(urdf, "inline.urdf", &UrdfOptions::default()).unwrap();
    /// assert_eq!(model.joint_names().collect::<Vec<_>>(), ["hip"]);
    /// assert_eq!(model.bodies().len(), 2);           // the sole is merged into the leg…
    /// assert!(model.frame_id("sole").is_ok());        // …but stays a named frame
    /// assert_eq!(model.total_mass(), 3.0);
    /// ```
    pub fn from_urdf_str(
        text: &str,
        source_name: &str,
        options: &UrdfOptions,
    ) -> Result<Self, ModelError> {
        read_str(text, source_name, options)
    }
}

/// Reads a URDF file (see the [module documentation](self)).
///
/// ```no_run
/// use copzmp::model::UrdfOptions;
/// let model = copzmp::io::urdf::read_file("robot.urdf".as_ref(), &UrdfOptions::default()).unwrap();
/// for w in model.warnings() { eprintln!("warning: {w}"); }
/// ```
pub fn read_file(path: &Path, options: &UrdfOptions) -> Result<Model, ModelError> {
    let source_name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| ModelError::Urdf {
        source_name: source_name.clone(),
        message: e.to_string(),
    })?;
    read_str(&text, &source_name, options)
}

/// Reads URDF text; `source_name` (a path, or `<string>`) starts every error and warning.
///
/// ```
/// use copzmp::model::UrdfOptions;
/// let text = r#"<robot name="r"><link name="a"><inertial><mass value="1"/>
///   <inertia ixx="3e-6" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
///   <visual><material/><geometry><mesh/></geometry></visual></link></robot>"#;
/// let m = copzmp::io::urdf::read_str(text, "r.urdf", &UrdfOptions::default()).unwrap();
/// assert!(m.warnings()[0].starts_with("r.urdf:1:32: link `a`"), "{}", m.warnings()[0]);
/// let strict = UrdfOptions::default().strict_inertia(true);
/// let e = copzmp::io::urdf::read_str(text, "r.urdf", &strict).unwrap_err().to_string();
/// assert!(e.contains("r.urdf:1:32") && e.contains("triangle"), "{e}");
/// ```
pub fn read_str(text: &str, source_name: &str, options: &UrdfOptions) -> Result<Model, ModelError> {
    let parse_options = roxmltree::ParsingOptions {
        allow_dtd: true,
        nodes_limit: MAX_NODES,
        ..roxmltree::ParsingOptions::default()
    };
    let doc = Document::parse_with_options(text, parse_options).map_err(|e| {
        let pos = e.pos();
        // roxmltree gives no position for a file that ends too early: the end is where it is.
        let (row, col) = if matches!(e, roxmltree::Error::UnexpectedEndOfStream) {
            let last = text.rsplit('\n').next().unwrap_or("");
            (text.matches('\n').count() + 1, last.chars().count() + 1)
        } else {
            (pos.row as usize, pos.col as usize)
        };
        ModelError::Urdf {
            source_name: format!("{source_name}:{row}:{col}"),
            message: format!("not well-formed XML: {}", xml_error_text(&e)),
        }
    })?;
    let robot = Robot::read(&doc, source_name)?;
    Loader::new(&robot, source_name)?.build(options)
}

/// roxmltree's message without the `at L:C` it appends (the location starts our message).
fn xml_error_text(e: &roxmltree::Error) -> String {
    let text = e.to_string();
    let pos = e.pos();
    let suffix = format!(" at {}:{}", pos.row, pos.col);
    text.strip_suffix(&suffix).unwrap_or(&text).to_owned()
}

/// Line and column of an element (1-based), as `file:line:column`.
#[derive(Clone, Copy)]
struct Loc {
    row: u32,
    col: u32,
}

impl Loc {
    fn of(doc: &Document, node: Node) -> Self {
        let p = doc.text_pos_at(node.range().start);
        Self {
            row: p.row,
            col: p.col,
        }
    }
    fn at(self, src: &str) -> String {
        format!("{src}:{}:{}", self.row, self.col)
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
    Spherical,
}

struct Inertial {
    loc: Loc,
    origin: Pose,
    finite: bool,
    mass: f64,
    i6: [f64; 6],
}

struct Link {
    name: String,
    loc: Loc,
    inertial: Option<Inertial>,
}

struct MimicSpec {
    leader: String,
    multiplier: f64,
    offset: f64,
}

struct Joint {
    name: String,
    loc: Loc,
    kind: Kind,
    parent: String,
    child: String,
    origin: Pose,
    axis: Vec3,
    finite_origin: bool,
    mimic: Option<MimicSpec>,
}

struct Robot {
    name: String,
    links: Vec<Link>,
    joints: Vec<Joint>,
}

/// Reading the elements of one document (errors located in it).
struct Reader<'d, 'i> {
    doc: &'d Document<'i>,
    src: &'d str,
}

impl<'d, 'i> Reader<'d, 'i> {
    fn loc(&self, node: Node) -> Loc {
        Loc::of(self.doc, node)
    }

    fn err(&self, node: Node, message: String) -> ModelError {
        ModelError::Urdf {
            source_name: self.loc(node).at(self.src),
            message,
        }
    }

    /// A required attribute of `node`; `what` names the element for the message.
    fn required<'a>(
        &self,
        node: Node<'a, 'i>,
        key: &str,
        what: &str,
    ) -> Result<&'a str, ModelError> {
        node.attribute(key)
            .ok_or_else(|| self.err(node, format!("{what} has no `{key}` attribute")))
    }

    /// `N` numbers separated by white space (URDF `xyz`, `rpy`).
    fn numbers<const N: usize>(
        &self,
        node: Node,
        key: &str,
        what: &str,
        default: [f64; N],
    ) -> Result<[f64; N], ModelError> {
        let Some(text) = node.attribute(key) else {
            return Ok(default);
        };
        let mut out = [0.0; N];
        let mut parts = text.split_ascii_whitespace();
        for slot in out.iter_mut() {
            let part = parts.next().ok_or_else(|| {
                self.err(
                    node,
                    format!(
                        "{what}: `{key}` needs {N} numbers, got \"{}\"",
                        escaped(text)
                    ),
                )
            })?;
            *slot = self.number_text(node, part, key, what)?;
        }
        if parts.next().is_some() {
            return Err(self.err(
                node,
                format!(
                    "{what}: `{key}` needs {N} numbers, got \"{}\"",
                    escaped(text)
                ),
            ));
        }
        Ok(out)
    }

    fn number_text(
        &self,
        node: Node,
        text: &str,
        key: &str,
        what: &str,
    ) -> Result<f64, ModelError> {
        text.trim().parse::<f64>().map_err(|_| {
            self.err(
                node,
                format!("{what}: `{key}` = \"{}\" is not a number", escaped(text)),
            )
        })
    }

    fn number(&self, node: Node, key: &str, what: &str) -> Result<f64, ModelError> {
        let text = self.required(node, key, what)?;
        self.number_text(node, text, key, what)
    }

    fn optional_number(
        &self,
        node: Node,
        key: &str,
        what: &str,
        default: f64,
    ) -> Result<f64, ModelError> {
        match node.attribute(key) {
            None => Ok(default),
            Some(text) => self.number_text(node, text, key, what),
        }
    }

    /// `<origin xyz rpy>` among the children of `node` (identity if absent), and whether its
    /// numbers are finite.
    fn origin(&self, node: Node, what: &str) -> Result<(Pose, bool), ModelError> {
        let Some(o) = child(node, "origin") else {
            return Ok((Pose::identity(), true));
        };
        let what = format!("{what} <origin>");
        let [x, y, z] = self.numbers(o, "xyz", &what, [0.0; 3])?;
        let [r, p, w] = self.numbers(o, "rpy", &what, [0.0; 3])?;
        let finite = [x, y, z, r, p, w].iter().all(|v| v.is_finite());
        let pose = Pose::from_parts(
            Translation3::new(x, y, z),
            UnitQuaternion::from_euler_angles(r, p, w),
        );
        Ok((pose, finite))
    }

    fn link(&self, node: Node) -> Result<Link, ModelError> {
        let name = self.required(node, "name", "<link>")?.to_owned();
        let what = format!("link `{}`", escaped(&name));
        // URDF allows one <inertial>; like urdfdom, the first counts.
        let inertial = match child(node, "inertial") {
            None => None,
            Some(n) => {
                let (origin, finite_origin) = self.origin(n, &what)?;
                let mass_node = child(n, "mass")
                    .ok_or_else(|| self.err(n, format!("{what}: <inertial> has no <mass>")))?;
                let mass = self.number(mass_node, "value", &format!("{what} <mass>"))?;
                let inertia_node = child(n, "inertia")
                    .ok_or_else(|| self.err(n, format!("{what}: <inertial> has no <inertia>")))?;
                let mut i6 = [0.0; 6];
                let what_i = format!("{what} <inertia>");
                for (slot, key) in i6
                    .iter_mut()
                    .zip(["ixx", "iyy", "izz", "ixy", "ixz", "iyz"])
                {
                    *slot = self.number(inertia_node, key, &what_i)?;
                }
                Some(Inertial {
                    loc: self.loc(n),
                    origin,
                    finite: finite_origin && mass.is_finite() && i6.iter().all(|v| v.is_finite()),
                    mass,
                    i6,
                })
            }
        };
        Ok(Link {
            name,
            loc: self.loc(node),
            inertial,
        })
    }

    fn joint(&self, node: Node) -> Result<Joint, ModelError> {
        let name = self.required(node, "name", "<joint>")?.to_owned();
        let what = format!("joint `{}`", escaped(&name));
        let kind_text = self.required(node, "type", &what)?;
        let kind = match kind_text {
            "revolute" => Kind::Revolute,
            "continuous" => Kind::Continuous,
            "prismatic" => Kind::Prismatic,
            "fixed" => Kind::Fixed,
            "floating" => Kind::Floating,
            "planar" => Kind::Planar,
            "spherical" => Kind::Spherical,
            other => {
                return Err(ModelError::UnsupportedJoint {
                    source_name: self.loc(node).at(self.src),
                    joint: escaped(&name),
                    kind: format!("`{}` (not a URDF joint type)", escaped(other)),
                })
            }
        };
        let link_of = |tag: &str| -> Result<String, ModelError> {
            let n =
                child(node, tag).ok_or_else(|| self.err(node, format!("{what} has no <{tag}>")))?;
            Ok(self
                .required(n, "link", &format!("{what} <{tag}>"))?
                .to_owned())
        };
        let parent = link_of("parent")?;
        let child_link = link_of("child")?;
        let (origin, finite_origin) = self.origin(node, &what)?;
        let axis = match child(node, "axis") {
            None => Vec3::x(),
            Some(a) => {
                Vec3::from(self.numbers(a, "xyz", &format!("{what} <axis>"), [1.0, 0.0, 0.0])?)
            }
        };
        let mimic = match child(node, "mimic") {
            None => None,
            Some(m) => {
                let what_m = format!("{what} <mimic>");
                Some(MimicSpec {
                    leader: self.required(m, "joint", &what_m)?.to_owned(),
                    multiplier: self.optional_number(m, "multiplier", &what_m, 1.0)?,
                    offset: self.optional_number(m, "offset", &what_m, 0.0)?,
                })
            }
        };
        Ok(Joint {
            name,
            loc: self.loc(node),
            kind,
            parent,
            child: child_link,
            origin,
            axis,
            finite_origin,
            mimic,
        })
    }
}

/// The first child element of `node` called `tag`.
fn child<'a, 'i>(node: Node<'a, 'i>, tag: &str) -> Option<Node<'a, 'i>> {
    node.children()
        .find(|c| c.is_element() && c.tag_name().name() == tag)
}

impl Robot {
    fn read(doc: &Document, src: &str) -> Result<Self, ModelError> {
        let r = Reader { doc, src };
        let root = doc.root_element();
        if root.tag_name().name() != "robot" {
            return Err(r.err(
                root,
                format!(
                    "the root element is <{}>, not <robot>",
                    escaped(root.tag_name().name())
                ),
            ));
        }
        let name = root.attribute("name").unwrap_or("robot").to_owned();
        let mut links = Vec::new();
        let mut joints = Vec::new();
        // Only direct children: a <joint> inside <transmission> is not a kinematic joint.
        for node in root.children().filter(|n| n.is_element()) {
            match node.tag_name().name() {
                "link" => links.push(r.link(node)?),
                "joint" => joints.push(r.joint(node)?),
                _ => {}
            }
        }
        Ok(Self {
            name,
            links,
            joints,
        })
    }
}

struct Loader<'r> {
    robot: &'r Robot,
    src: &'r str,
    link_index: HashMap<&'r str, usize>,
    joint_index: HashMap<&'r str, usize>,
    /// Joints by parent link, file order.
    children: Vec<Vec<usize>>,
    root: usize,
}

impl<'r> Loader<'r> {
    fn new(robot: &'r Robot, src: &'r str) -> Result<Self, ModelError> {
        let mut link_index = HashMap::new();
        for (i, l) in robot.links.iter().enumerate() {
            if link_index.insert(l.name.as_str(), i).is_some() {
                return Err(ModelError::DuplicateName {
                    source_name: l.loc.at(src),
                    name: escaped(&l.name),
                });
            }
            if let Some(ine) = &l.inertial {
                if !ine.finite {
                    return Err(ModelError::NonFinite {
                        source_name: ine.loc.at(src),
                        element: "link",
                        name: escaped(&l.name),
                        what: "a number of <inertial>",
                    });
                }
            }
        }
        if robot.links.is_empty() {
            return Err(ModelError::NoMass {
                source_name: src.into(),
            });
        }
        let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
        let mut children = vec![Vec::new(); robot.links.len()];
        let mut joint_index = HashMap::new();
        for (j, joint) in robot.joints.iter().enumerate() {
            let at = joint.loc.at(src);
            if joint_index.insert(joint.name.as_str(), j).is_some() {
                return Err(ModelError::DuplicateName {
                    source_name: at,
                    name: escaped(&joint.name),
                });
            }
            let non_finite = |what| ModelError::NonFinite {
                source_name: at.clone(),
                element: "joint",
                name: escaped(&joint.name),
                what,
            };
            if !joint.finite_origin {
                return Err(non_finite("<origin>"));
            }
            if !joint.axis.iter().all(|v| v.is_finite()) {
                return Err(non_finite("<axis>"));
            }
            let find = |name: &str| {
                link_index
                    .get(name)
                    .copied()
                    .ok_or_else(|| ModelError::UnknownLink {
                        source_name: at.clone(),
                        joint: escaped(&joint.name),
                        link: escaped(name),
                    })
            };
            let p = find(&joint.parent)?;
            let c = find(&joint.child)?;
            if let Some(first) = parent_joint[c] {
                return Err(ModelError::TwoParents {
                    source_name: at.clone(),
                    link: escaped(&joint.child),
                    first_joint: escaped(&robot.joints[first].name),
                    second_joint: escaped(&joint.name),
                });
            }
            parent_joint[c] = Some(j);
            children[p].push(j);
        }
        let mut roots = parent_joint
            .iter()
            .enumerate()
            .filter(|(_, p)| p.is_none())
            .map(|(i, _)| i);
        let root = match (roots.next(), roots.next()) {
            (None, _) => {
                return Err(ModelError::Loop {
                    source_name: robot.links[0].loc.at(src),
                    link: escaped(&robot.links[0].name),
                })
            }
            (Some(a), Some(b)) => {
                return Err(ModelError::SeveralRoots {
                    source_name: robot.links[b].loc.at(src),
                    first: escaped(&robot.links[a].name),
                    second: escaped(&robot.links[b].name),
                })
            }
            (Some(r), None) => r,
        };
        // Links unreachable from the root lie on a loop (each link has at most one parent).
        let mut seen = vec![false; robot.links.len()];
        let mut stack = vec![root];
        while let Some(l) = stack.pop() {
            seen[l] = true;
            for &j in &children[l] {
                stack.push(link_index[robot.joints[j].child.as_str()]);
            }
        }
        if let Some(l) = seen.iter().position(|s| !s) {
            return Err(ModelError::Loop {
                source_name: robot.links[l].loc.at(src),
                link: escaped(&robot.links[l].name),
            });
        }
        Ok(Self {
            robot,
            src,
            link_index,
            joint_index,
            children,
            root,
        })
    }

    fn child_of(&self, j: usize) -> usize {
        self.link_index[self.robot.joints[j].child.as_str()]
    }

    fn mass_of(&self, l: usize) -> f64 {
        self.robot.links[l]
            .inertial
            .as_ref()
            .map_or(0.0, |i| i.mass)
    }

    /// The link inertia in its own link frame: refused if it cannot be computed with; if
    /// doubtful, refused under `strict`, else warned about once.
    fn link_inertia(
        &self,
        b: &mut ModelBuilder,
        l: usize,
        strict: bool,
    ) -> Result<Option<BodyInertia>, ModelError> {
        let link = &self.robot.links[l];
        let Some(ine) = &link.inertial else {
            return Ok(None);
        };
        let in_inertial = BodyInertia::from_components(ine.mass, Point3::origin(), ine.i6);
        let bad = |what: String| ModelError::BadInertia {
            source_name: ine.loc.at(self.src),
            link: escaped(&link.name),
            what,
        };
        in_inertial.check_finite_mass().map_err(bad)?;
        if let Some(doubt) = in_inertial.physical_doubt() {
            if strict {
                return Err(bad(doubt));
            }
            b.warn(format!(
                "{}: link `{}`: {doubt}; loaded as given (strict inertia checking refuses it)",
                ine.loc.at(self.src),
                escaped(&link.name)
            ));
        }
        Ok(Some(in_inertial.transformed(&ine.origin)))
    }

    fn build(&self, options: &UrdfOptions) -> Result<Model, ModelError> {
        let links = &self.robot.links;
        // A massless root joined by a floating joint (`world`) is not part of the robot: the base
        // is its child, and the root is not a frame of the model (the floating joint's origin is
        // only an initial pose).
        let mut base_link = self.root;
        if let [only] = self.children[self.root][..] {
            if self.robot.joints[only].kind == Kind::Floating && self.mass_of(self.root) == 0.0 {
                base_link = self.child_of(only);
            }
        }
        let mut b = ModelBuilder::new(
            &self.robot.name,
            options.base,
            &links[base_link].name,
            BodyInertia::zero(),
        )
        .source_name(self.src)
        .tolerate_doubtful_inertia(!options.strict_inertia);
        self.visit(
            &mut b,
            base_link,
            BodyId(0),
            Pose::identity(),
            options.strict_inertia,
        )?;
        for joint in &self.robot.joints {
            let Some(m) = &joint.mimic else { continue };
            let Some(jid) = b.joint_by_name(&joint.name) else {
                continue; // a fixed joint with <mimic>: nothing moves
            };
            let (leader, multiplier, offset) = match self.resolve_mimic(joint)? {
                Some(found) => found,
                None => {
                    // Pinocchio's parser loads such a file (it ignores <mimic>): keep the joint
                    // with its own coordinate, and say so.
                    b.warn(format!(
                        "{}: mimic joint `{}` follows `{}`, which does not exist or is not a moving joint; the joint moves on its own coordinate",
                        joint.loc.at(self.src),
                        escaped(&joint.name),
                        escaped(&m.leader)
                    ));
                    continue;
                }
            };
            match b.joint_by_name(leader) {
                Some(lid) => b.set_mimic(jid, lid, multiplier, offset)?,
                None => b.warn(format!(
                    "{}: mimic joint `{}` follows `{}`, which is not a moving joint; the joint moves on its own coordinate",
                    joint.loc.at(self.src),
                    escaped(&joint.name),
                    escaped(leader)
                )),
            }
        }
        b.build()
    }

    /// The first non-mimic joint at the end of `joint`'s mimic chain and the composed relation
    /// `q = multiplier·q_leader + offset`: for `q = a₁ q₁ + b₁` and `q₁ = a₂ q₂ + b₂`,
    /// `q = (a₁a₂) q₂ + (a₁b₂ + b₁)`; `None` if the chain names a joint that does not exist.
    /// A cycle is refused.
    fn resolve_mimic(&self, joint: &'r Joint) -> Result<Option<(&'r str, f64, f64)>, ModelError> {
        let (mut multiplier, mut offset) = (1.0, 0.0);
        let mut current = joint;
        for _ in 0..=self.robot.joints.len() {
            let Some(m) = &current.mimic else {
                return Ok(Some((current.name.as_str(), multiplier, offset)));
            };
            // q = multiplier·q_current + offset, q_current = m.multiplier·q_next + m.offset.
            offset += multiplier * m.offset;
            multiplier *= m.multiplier;
            match self.joint_index.get(m.leader.as_str()) {
                Some(&next) if !std::ptr::eq(&self.robot.joints[next], joint) => {
                    current = &self.robot.joints[next];
                }
                Some(_) => break,
                None => return Ok(None),
            }
        }
        let leader = joint.mimic.as_ref().map_or("", |m| m.leader.as_str());
        Err(ModelError::BadMimic {
            source_name: joint.loc.at(self.src),
            joint: escaped(&joint.name),
            leader: escaped(leader),
            why: "starts a chain of mimic joints that forms a cycle",
        })
    }

    /// Adds link `l` (rigidly attached to `body` at `body_from_link`) and its subtree.
    fn visit(
        &self,
        b: &mut ModelBuilder,
        l: usize,
        body: BodyId,
        body_from_link: Pose,
        strict: bool,
    ) -> Result<(), ModelError> {
        // The frame of link `l` was added by whoever attached it (builder root, moving body or
        // the fixed-joint branch below).
        if let Some(inertia) = self.link_inertia(b, l, strict)? {
            if inertia.mass > 0.0 || inertia.inertia_at_com.abs().max() > 0.0 {
                b.add_inertia(body, &inertia.transformed(&body_from_link))?;
            }
        }
        for &j in &self.children[l] {
            let joint = &self.robot.joints[j];
            let c = self.child_of(j);
            let at = joint.loc.at(self.src);
            let body_from_joint = body_from_link * joint.origin;
            let unsupported = |kind: &str| ModelError::UnsupportedJoint {
                source_name: at.clone(),
                joint: escaped(&joint.name),
                kind: kind.into(),
            };
            let child_name = &self.robot.links[c].name;
            let moving = match joint.kind {
                Kind::Fixed => {
                    b.add_frame(child_name, body, body_from_joint)
                        .map_err(|e| located(e, &at))?;
                    self.visit(b, c, body, body_from_joint, strict)?;
                    continue;
                }
                Kind::Revolute | Kind::Continuous => true,
                Kind::Prismatic => false,
                Kind::Floating => return Err(unsupported(
                    "`floating` (only the joint of the base, from a massless root link, may float)",
                )),
                Kind::Planar => return Err(unsupported("`planar`")),
                Kind::Spherical => return Err(unsupported("`spherical`")),
            };
            let added = if moving {
                b.add_revolute(
                    body,
                    child_name,
                    &joint.name,
                    joint.axis,
                    body_from_joint,
                    BodyInertia::zero(),
                )
            } else {
                b.add_prismatic(
                    body,
                    child_name,
                    &joint.name,
                    joint.axis,
                    body_from_joint,
                    BodyInertia::zero(),
                )
            };
            let (child_body, _) = added.map_err(|e| located(e, &at))?;
            self.visit(b, c, child_body, Pose::identity(), strict)?;
        }
        Ok(())
    }
}

/// An error of the builder about one joint, given that joint's location (the builder only knows
/// the file).
fn located(e: ModelError, at: &str) -> ModelError {
    match e {
        ModelError::ZeroAxis { joint, .. } => ModelError::ZeroAxis {
            source_name: at.into(),
            joint: escaped(&joint),
        },
        ModelError::NonFinite {
            element,
            name,
            what,
            ..
        } => ModelError::NonFinite {
            source_name: at.into(),
            element,
            name: escaped(&name),
            what,
        },
        other => other,
    }
}

//! MJCF (MuJoCo XML) models into a [`Model`] (`docs/formats.md`, "MJCF models").
//!
//! Read: the `worldbody` tree, body `pos` and orientation (`quat`, `axisangle`, `euler` with
//! `compiler eulerseq`, `xyaxes`, `zaxis`), `compiler angle`, `default` classes (nested) with
//! `class`/`childclass`, `include` files, `frame` elements, joints `hinge`, `slide`, `ball`
//! ([`crate::model::JointKind::Spherical`]) and `free` (the floating base), several joints in
//! one body, `inertial` and `inertiafromgeom` (sphere, capsule, cylinder, box, ellipsoid, mesh
//! geoms from STL/OBJ files, [`super::mesh`]), `site`s as named frames. Static bodies and geoms
//! of the worldbody are terrain: not part of the model. Tendons, actuators, equality
//! constraints, sensors, contacts and keyframes do not change the ZMP of a given motion: they are
//! skipped with one note ([`Mjcf::notes`]).
//!
//! # Mapping to the [`Model`]
//! - The body with the free joint is the root (floating base, its frame is the MuJoCo body frame,
//!   so MuJoCo's free-joint `qpos` is the base pose). Without a free joint the base is fixed and
//!   the root is `world`.
//! - A body with joints becomes one model body per joint, chained: the joint frame of a hinge or
//!   ball is at its `pos` (the body rotates about it), the joint frames of the first joints are
//!   massless bodies named `<body>/<joint>`, and the last one carries the body's mass and is
//!   named after the MuJoCo body. Every MuJoCo body is a named frame placed exactly where MuJoCo
//!   puts it (`xpos`, `xquat`).
//! - A hinge's or slide's coordinate is MuJoCo's `qpos` (its `ref` is built into the joint
//!   placement). Bodies without joints are merged into their parent (their frame stays).
//! - Unnamed bodies and joints get MuJoCo-style names `body<i>`/`joint<i>` (their MuJoCo ids);
//!   a site whose name is taken by a body is the frame `site:<name>`.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use super::mesh;
use crate::model::{BaseJoint, BodyId, BodyInertia, Model, ModelBuilder, ModelError};
use crate::spatial::{Point3, Pose, Rotation, Vec3};
use nalgebra::{Matrix3, Translation3, Unit};

/// Deepest element nesting accepted (a bound on recursion for hostile files).
pub const MAX_DEPTH: usize = 200;
/// Most `include` files in one model.
pub const MAX_INCLUDES: usize = 256;

/// Errors reading an MJCF model. Each names the file; most name the element and its line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MjcfError {
    /// The file (or an included file) could not be read.
    #[error("{file}: cannot read: {message}")]
    Read {
        /// File path.
        file: String,
        /// The system's message.
        message: String,
    },
    /// Not well-formed XML (the message has the line and column), or not an `<mujoco>` root.
    #[error("{file}: {message}")]
    Xml {
        /// File path.
        file: String,
        /// What is wrong, with its position.
        message: String,
    },
    /// An element or attribute that is invalid or unsupported.
    #[error("{file}:{line}: <{element}>: {message}")]
    Element {
        /// File path (the included file for elements that come from one).
        file: String,
        /// 1-based line.
        line: u32,
        /// The element (with its name when it has one).
        element: String,
        /// What is wrong.
        message: String,
    },
    /// The model could not be built (e.g. a name used twice).
    #[error(transparent)]
    Model(#[from] ModelError),
}

/// A loaded MJCF model with the notes of what was skipped.
#[derive(Debug, Clone, PartialEq)]
pub struct Mjcf {
    /// The model.
    pub model: Model,
    /// What was read but has no effect on the model (tendons, actuators, …), one line each.
    pub notes: Vec<String>,
}

/// True when `text` is an MJCF model: its root element is `<mujoco`.
///
/// ```
/// assert!(copzmp::io::mjcf::is_mjcf("<?xml version=\"1.0\"?>\n<!-- x -->\n<mujoco model=\"m\"/>"));
/// assert!(!copzmp::io::mjcf::is_mjcf("<robot name=\"r\"/>"));
/// ```
pub fn is_mjcf(text: &str) -> bool {
    let mut rest = text.trim_start_matches('\u{feff}');
    loop {
        rest = rest.trim_start();
        if let Some(r) = rest.strip_prefix("<?") {
            match r.find("?>") {
                Some(i) => rest = &r[i + 2..],
                None => return false,
            }
        } else if let Some(r) = rest.strip_prefix("<!--") {
            match r.find("-->") {
                Some(i) => rest = &r[i + 3..],
                None => return false,
            }
        } else if let Some(r) = rest.strip_prefix("<!") {
            match r.find('>') {
                Some(i) => rest = &r[i + 1..],
                None => return false,
            }
        } else {
            return rest.strip_prefix("<mujoco").is_some_and(|r| {
                r.starts_with(|c: char| c.is_whitespace() || c == '>' || c == '/')
            });
        }
    }
}

impl Model {
    /// Loads an MJCF (MuJoCo XML) file (see [`crate::io::mjcf`]); the notes of what was skipped
    /// are dropped (use [`load_file`] to get them).
    ///
    /// ```no_run
    /// let model = copzmp::model::Model::from_mjcf_file("humanoid.xml").unwrap();
    /// println!("{} hinges, {} balls", model.joint_count(), model.ball_joints().len());
    /// ```
    pub fn from_mjcf_file(path: impl AsRef<Path>) -> Result<Self, MjcfError> {
        load_file(path.as_ref()).map(|m| m.model)
    }

    /// Parses MJCF text; `source_name` is used in messages and its directory resolves `include`
    /// and mesh files.
    ///
    /// ```
    /// use copzmp::model::Model;
    /// let xml = r#"<mujoco model="pendulum">
    ///   <worldbody>
    ///     <body name="arm" pos="0 0 1">
    ///       <joint name="hinge" axis="0 1 0" pos="0 0 0.5"/>
    ///       <geom type="capsule" fromto="0 0 0.5 0 0 0" size="0.05"/>
    ///     </body>
    ///   </worldbody>
    /// </mujoco>"#;
    /// let m = Model::from_mjcf_str(xml, "pendulum.xml").unwrap();
    /// assert_eq!(m.joint_names().collect::<Vec<_>>(), ["hinge"]);
    /// assert!((m.total_mass() - 1000.0 * std::f64::consts::PI * 0.05f64.powi(2) * (0.5 + 4.0 / 3.0 * 0.05)).abs() < 1e-9);
    /// ```
    pub fn from_mjcf_str(text: &str, source_name: &str) -> Result<Self, MjcfError> {
        load_str(text, source_name).map(|m| m.model)
    }
}

/// Loads an MJCF file with its notes.
pub fn load_file(path: &Path) -> Result<Mjcf, MjcfError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| MjcfError::Read {
        file: file.clone(),
        message: e.to_string(),
    })?;
    load_str(&text, &file)
}

/// Parses MJCF text with its notes; `source_name` names it in messages and its directory resolves
/// `include` and mesh files.
pub fn load_str(text: &str, source_name: &str) -> Result<Mjcf, MjcfError> {
    let dir = Path::new(source_name)
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default();
    let mut reader = Reader {
        files: vec![source_name.to_owned()],
        dir,
        includes: 0,
    };
    let root = reader.parse_document(text, 0, 0, &mut vec![canonical(Path::new(source_name))])?;
    if root.name != "mujoco" {
        return Err(MjcfError::Xml {
            file: source_name.to_owned(),
            message: format!("the root element is <{}>, not <mujoco>", root.name),
        });
    }
    Loader::new(&root, &reader)?.build()
}

fn canonical(p: &Path) -> PathBuf {
    std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf())
}

/// An element of the model with `include`s expanded: owned, with its file and line.
#[derive(Debug, Clone)]
struct El {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<El>,
    file: usize,
    line: u32,
}

impl El {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
    fn label(&self) -> String {
        match self.attr("name") {
            Some(n) => format!("{} name=\"{n}\"", self.name),
            None => self.name.clone(),
        }
    }
}

struct Reader {
    files: Vec<String>,
    dir: PathBuf,
    includes: usize,
}

impl Reader {
    fn err(&self, el: &El, message: impl Into<String>) -> MjcfError {
        MjcfError::Element {
            file: self.files[el.file].clone(),
            line: el.line,
            element: el.label(),
            message: message.into(),
        }
    }

    fn parse_document(
        &mut self,
        text: &str,
        file: usize,
        depth: usize,
        stack: &mut Vec<PathBuf>,
    ) -> Result<El, MjcfError> {
        let opts = roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        };
        let doc =
            roxmltree::Document::parse_with_options(text, opts).map_err(|e| MjcfError::Xml {
                file: self.files[file].clone(),
                message: e.to_string(),
            })?;
        self.convert(&doc, doc.root_element(), file, depth, stack)
    }

    fn convert(
        &mut self,
        doc: &roxmltree::Document,
        node: roxmltree::Node,
        file: usize,
        depth: usize,
        stack: &mut Vec<PathBuf>,
    ) -> Result<El, MjcfError> {
        let line = doc.text_pos_at(node.range().start).row;
        let mut el = El {
            name: node.tag_name().name().to_owned(),
            attrs: node
                .attributes()
                .map(|a| (a.name().to_owned(), a.value().to_owned()))
                .collect(),
            children: Vec::new(),
            file,
            line,
        };
        if depth > MAX_DEPTH {
            return Err(self.err(&el, format!("elements nested deeper than {MAX_DEPTH}")));
        }
        for child in node.children().filter(|n| n.is_element()) {
            if child.tag_name().name() == "include" {
                let inc = self.convert(doc, child, file, depth + 1, stack)?;
                el.children.extend(self.include(&inc, depth + 1, stack)?);
            } else {
                el.children
                    .push(self.convert(doc, child, file, depth + 1, stack)?);
            }
        }
        Ok(el)
    }

    /// The children of the included file's `<mujoco>` root (MuJoCo: the file path is relative to
    /// the directory of the main model file).
    fn include(
        &mut self,
        inc: &El,
        depth: usize,
        stack: &mut Vec<PathBuf>,
    ) -> Result<Vec<El>, MjcfError> {
        let Some(name) = inc.attr("file") else {
            return Err(self.err(inc, "needs a `file` attribute"));
        };
        self.includes += 1;
        if self.includes > MAX_INCLUDES {
            return Err(self.err(inc, format!("more than {MAX_INCLUDES} includes")));
        }
        let path = self.dir.join(name);
        let canon = canonical(&path);
        if let Some(i) = stack.iter().position(|p| *p == canon) {
            let chain: Vec<String> = stack[i..]
                .iter()
                .chain(std::iter::once(&canon))
                .map(|p| p.display().to_string())
                .collect();
            return Err(self.err(inc, format!("includes form a loop: {}", chain.join(" -> "))));
        }
        let text = std::fs::read_to_string(&path)
            .map_err(|e| self.err(inc, format!("cannot read `{}`: {e}", path.display())))?;
        self.files.push(path.display().to_string());
        let file = self.files.len() - 1;
        stack.push(canon);
        let root = self.parse_document(&text, file, depth, stack)?;
        stack.pop();
        if root.name != "mujoco" {
            return Err(self.err(
                inc,
                format!(
                    "included file `{}` has the root <{}>, not <mujoco>",
                    path.display(),
                    root.name
                ),
            ));
        }
        Ok(root.children)
    }
}

/// Default attributes per element kind of one class (already merged with its parent classes).
#[derive(Debug, Clone, Default)]
struct Class {
    joint: Vec<(String, String)>,
    geom: Vec<(String, String)>,
    site: Vec<(String, String)>,
    mesh: Vec<(String, String)>,
}

impl Class {
    fn of(&self, kind: &str) -> &[(String, String)] {
        match kind {
            "joint" => &self.joint,
            "geom" => &self.geom,
            "site" => &self.site,
            "mesh" => &self.mesh,
            _ => &[],
        }
    }
}

fn merge(into: &mut Vec<(String, String)>, attrs: &[(String, String)]) {
    for (k, v) in attrs {
        match into.iter_mut().find(|(kk, _)| kk == k) {
            Some(slot) => slot.1 = v.clone(),
            None => into.push((k.clone(), v.clone())),
        }
    }
}

/// An element seen through its default class.
struct Res<'a> {
    el: &'a El,
    defaults: &'a [(String, String)],
}

impl<'a> Res<'a> {
    fn get(&self, key: &str) -> Option<&'a str> {
        self.el.attr(key).or_else(|| {
            self.defaults
                .iter()
                .find(|(k, _)| k == key)
                .map(|(_, v)| v.as_str())
        })
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum FromGeom {
    False,
    True,
    Auto,
}

/// Settings of `<compiler>`.
struct Compiler {
    degrees: bool,
    eulerseq: [u8; 3],
    from_geom: FromGeom,
    group_range: (i64, i64),
    meshdir: PathBuf,
    boundmass: f64,
    boundinertia: f64,
    settotalmass: f64,
}

/// A mesh asset: its solid's mass properties per unit density, computed once.
struct MeshAsset<'a> {
    el: &'a El,
    unit: Option<Result<BodyInertia, String>>,
}

/// The content of one body: its joints, inertial, geoms, sites and child bodies, with the
/// `frame` elements resolved into poses relative to the body.
#[derive(Default)]
struct Content<'a> {
    joints: Vec<(&'a El, String)>,
    inertial: Option<&'a El>,
    geoms: Vec<(Pose, &'a El, String)>,
    sites: Vec<(Pose, &'a El, String)>,
    bodies: Vec<(Pose, &'a El, String)>,
}

struct Loader<'a> {
    reader: &'a Reader,
    root: &'a El,
    compiler: Compiler,
    classes: HashMap<String, Class>,
    meshes: HashMap<String, MeshAsset<'a>>,
    notes: Vec<String>,
    body_counter: usize,
    joint_counter: usize,
}

const IGNORED_SECTIONS: [&str; 9] = [
    "tendon",
    "actuator",
    "equality",
    "sensor",
    "contact",
    "keyframe",
    "custom",
    "extension",
    "deformable",
];
const UNSUPPORTED_IN_BODY: [&str; 5] = ["replicate", "attach", "composite", "flexcomp", "plugin"];

impl<'a> Loader<'a> {
    fn err(&self, el: &El, message: impl Into<String>) -> MjcfError {
        self.reader.err(el, message)
    }

    fn new(root: &'a El, reader: &'a Reader) -> Result<Self, MjcfError> {
        let mut loader = Loader {
            reader,
            root,
            compiler: Compiler {
                degrees: true,
                eulerseq: *b"xyz",
                from_geom: FromGeom::Auto,
                group_range: (0, 5),
                meshdir: reader.dir.clone(),
                boundmass: 0.0,
                boundinertia: 0.0,
                settotalmass: -1.0,
            },
            classes: HashMap::new(),
            meshes: HashMap::new(),
            notes: Vec::new(),
            body_counter: 0,
            joint_counter: 0,
        };
        let mut assetdir: Option<&str> = None;
        let mut meshdir: Option<&str> = None;
        for c in root.children.iter().filter(|c| c.name == "compiler") {
            for (k, v) in &c.attrs {
                match k.as_str() {
                    "angle" => match v.as_str() {
                        "degree" => loader.compiler.degrees = true,
                        "radian" => loader.compiler.degrees = false,
                        _ => {
                            return Err(loader
                                .err(c, format!("angle must be `degree` or `radian`, not `{v}`")))
                        }
                    },
                    "eulerseq" => {
                        let b = v.as_bytes();
                        if b.len() != 3 || !b.iter().all(|c| b"xyzXYZ".contains(c)) {
                            return Err(loader.err(
                                c,
                                format!("eulerseq must be three of x y z X Y Z, not `{v}`"),
                            ));
                        }
                        loader.compiler.eulerseq = [b[0], b[1], b[2]];
                    }
                    "inertiafromgeom" => {
                        loader.compiler.from_geom = match v.as_str() {
                            "true" => FromGeom::True,
                            "false" => FromGeom::False,
                            "auto" => FromGeom::Auto,
                            _ => {
                                return Err(loader.err(
                                    c,
                                    format!(
                                        "inertiafromgeom must be true, false or auto, not `{v}`"
                                    ),
                                ))
                            }
                        }
                    }
                    "inertiagrouprange" => {
                        let [a, b] = loader.numbers::<2>(c, k, v)?;
                        loader.compiler.group_range = (a as i64, b as i64);
                    }
                    "meshdir" => meshdir = Some(v),
                    "assetdir" => assetdir = Some(v),
                    "boundmass" => loader.compiler.boundmass = loader.numbers::<1>(c, k, v)?[0],
                    "boundinertia" => {
                        loader.compiler.boundinertia = loader.numbers::<1>(c, k, v)?[0]
                    }
                    "settotalmass" => {
                        loader.compiler.settotalmass = loader.numbers::<1>(c, k, v)?[0]
                    }
                    "coordinate" if v == "global" => {
                        return Err(loader.err(
                            c,
                            "coordinate=\"global\" is not supported (MuJoCo removed it in 2.3.3)",
                        ))
                    }
                    "balanceinertia" if v == "true" => loader.notes.push(
                        "compiler balanceinertia is not applied: inertias are used as given".into(),
                    ),
                    _ => {}
                }
            }
        }
        if let Some(d) = meshdir.or(assetdir) {
            loader.compiler.meshdir = reader.dir.join(d);
        }
        // Default classes.
        let mut classes = HashMap::new();
        for d in root.children.iter().filter(|c| c.name == "default") {
            loader.default_class(d, &Class::default(), true, &mut classes)?;
        }
        classes.entry("main".to_owned()).or_default();
        loader.classes = classes;
        // Meshes.
        for asset in root.children.iter().filter(|c| c.name == "asset") {
            for m in asset.children.iter().filter(|c| c.name == "mesh") {
                let name = match (m.attr("name"), m.attr("file")) {
                    (Some(n), _) => n.to_owned(),
                    (None, Some(f)) => Path::new(f)
                        .file_stem()
                        .and_then(|s| s.to_str())
                        .unwrap_or(f)
                        .to_owned(),
                    (None, None) => return Err(loader.err(m, "a mesh needs a `name` or a `file`")),
                };
                loader.meshes.insert(name, MeshAsset { el: m, unit: None });
            }
        }
        let mut ignored: Vec<&str> = IGNORED_SECTIONS
            .iter()
            .copied()
            .filter(|s| root.children.iter().any(|c| c.name == *s))
            .collect();
        ignored.dedup();
        if !ignored.is_empty() {
            loader.notes.push(format!(
                "ignored: {} (they do not change the ZMP of a given motion)",
                ignored.join(", ")
            ));
        }
        if let Some(o) = root.children.iter().find(|c| c.name == "option") {
            if let Some(g) = o.attr("gravity") {
                let g = loader.numbers::<3>(o, "gravity", g)?;
                if Vec3::from(g) != Vec3::new(0.0, 0.0, -9.81) {
                    loader.notes.push(format!(
                        "option gravity is {} {} {}: copzmp uses the gravity of its own options",
                        g[0], g[1], g[2]
                    ));
                }
            }
        }
        Ok(loader)
    }

    fn default_class(
        &self,
        d: &El,
        parent: &Class,
        top: bool,
        out: &mut HashMap<String, Class>,
    ) -> Result<(), MjcfError> {
        let name = match d.attr("class") {
            Some(c) => c.to_owned(),
            None if top => "main".to_owned(),
            None => return Err(self.err(d, "a nested <default> needs a `class`")),
        };
        // Several top-level <default>s (an included file's and the main file's) add to `main`.
        let mut class = match out.get(&name) {
            Some(existing) if top && name == "main" => existing.clone(),
            Some(_) => return Err(self.err(d, format!("default class `{name}` is defined twice"))),
            None => parent.clone(),
        };
        for c in &d.children {
            match c.name.as_str() {
                "joint" => merge(&mut class.joint, &c.attrs),
                "geom" => merge(&mut class.geom, &c.attrs),
                "site" => merge(&mut class.site, &c.attrs),
                "mesh" => merge(&mut class.mesh, &c.attrs),
                _ => {}
            }
        }
        for c in d.children.iter().filter(|c| c.name == "default") {
            self.default_class(c, &class, false, out)?;
        }
        out.insert(name, class);
        Ok(())
    }

    fn class_of(&self, el: &El, childclass: &str) -> Result<&Class, MjcfError> {
        let name = el.attr("class").unwrap_or(childclass);
        self.classes
            .get(name)
            .ok_or_else(|| self.err(el, format!("unknown default class `{name}`")))
    }

    fn res<'b>(&'b self, el: &'b El, kind: &str, childclass: &str) -> Result<Res<'b>, MjcfError> {
        Ok(Res {
            el,
            defaults: self.class_of(el, childclass)?.of(kind),
        })
    }

    fn numbers<const N: usize>(&self, el: &El, key: &str, v: &str) -> Result<[f64; N], MjcfError> {
        let mut out = [0.0; N];
        let mut k = 0;
        for w in v.split_whitespace() {
            let x: f64 = w
                .parse()
                .map_err(|_| self.err(el, format!("attribute `{key}`: `{w}` is not a number")))?;
            if !x.is_finite() {
                return Err(self.err(el, format!("attribute `{key}`: `{w}` is not finite")));
            }
            if k == N {
                return Err(self.err(el, format!("attribute `{key}` has more than {N} numbers")));
            }
            out[k] = x;
            k += 1;
        }
        if k != N {
            return Err(self.err(
                el,
                format!("attribute `{key}` needs {N} numbers, found {k}: `{v}`"),
            ));
        }
        Ok(out)
    }

    /// Up to `N` numbers (the rest 0), at least `min`.
    fn some_numbers<const N: usize>(
        &self,
        el: &El,
        key: &str,
        v: &str,
        min: usize,
    ) -> Result<[f64; N], MjcfError> {
        let words: Vec<&str> = v.split_whitespace().collect();
        if words.len() < min || words.len() > N {
            return Err(self.err(
                el,
                format!(
                    "attribute `{key}` needs {min} to {N} numbers, found {}: `{v}`",
                    words.len()
                ),
            ));
        }
        let mut out = [0.0; N];
        for (o, w) in out.iter_mut().zip(&words) {
            *o = w
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    self.err(
                        el,
                        format!("attribute `{key}`: `{w}` is not a finite number"),
                    )
                })?;
        }
        Ok(out)
    }

    fn angle(&self, a: f64) -> f64 {
        if self.compiler.degrees {
            a.to_radians()
        } else {
            a
        }
    }

    fn vec_attr(&self, r: &Res, key: &str) -> Result<Option<Vec3>, MjcfError> {
        r.get(key)
            .map(|v| self.numbers::<3>(r.el, key, v).map(Vec3::from))
            .transpose()
    }

    /// `pos` and the orientation (`quat`, `axisangle`, `euler`, `xyaxes`, `zaxis`; at most one)
    /// of an element relative to its parent frame.
    fn pose(&self, r: &Res) -> Result<Pose, MjcfError> {
        let pos = self.vec_attr(r, "pos")?.unwrap_or_else(Vec3::zeros);
        let rot = self.orientation(r)?;
        Ok(Pose::from_parts(Translation3::from(pos), rot))
    }

    fn orientation(&self, r: &Res) -> Result<Rotation, MjcfError> {
        let el = r.el;
        let given: Vec<&str> = ["quat", "axisangle", "euler", "xyaxes", "zaxis"]
            .into_iter()
            .filter(|k| el.attr(k).is_some())
            .collect();
        if given.len() > 1 {
            return Err(self.err(
                el,
                format!("orientation given twice ({})", given.join(" and ")),
            ));
        }
        let get = |k: &str| {
            el.attr(k)
                .or_else(|| if given.is_empty() { r.get(k) } else { None })
        };
        if let Some(v) = get("quat") {
            let [w, x, y, z] = self.numbers::<4>(el, "quat", v)?;
            let q = nalgebra::Quaternion::new(w, x, y, z);
            if q.norm() < 1e-10 {
                return Err(self.err(el, "quat has zero length"));
            }
            return Ok(Rotation::from_quaternion(q));
        }
        if let Some(v) = get("axisangle") {
            let [x, y, z, a] = self.numbers::<4>(el, "axisangle", v)?;
            let axis = Vec3::new(x, y, z);
            if axis.norm() < 1e-10 {
                return Err(self.err(el, "axisangle has a zero axis"));
            }
            return Ok(Rotation::from_axis_angle(
                &Unit::new_normalize(axis),
                self.angle(a),
            ));
        }
        if let Some(v) = get("euler") {
            let e = self.numbers::<3>(el, "euler", v)?;
            let mut q = Rotation::identity();
            for (k, c) in self.compiler.eulerseq.iter().enumerate() {
                let axis = match c.to_ascii_lowercase() {
                    b'x' => Vec3::x_axis(),
                    b'y' => Vec3::y_axis(),
                    _ => Vec3::z_axis(),
                };
                let r = Rotation::from_axis_angle(&axis, self.angle(e[k]));
                // Lower case: rotating (intrinsic) axes; upper case: fixed (extrinsic) axes.
                q = if c.is_ascii_lowercase() { q * r } else { r * q };
            }
            return Ok(q);
        }
        if let Some(v) = get("xyaxes") {
            let a = self.numbers::<6>(el, "xyaxes", v)?;
            let x = Vec3::new(a[0], a[1], a[2]);
            let y = Vec3::new(a[3], a[4], a[5]);
            let xn = x.norm();
            if xn < 1e-10 {
                return Err(self.err(el, "xyaxes has a zero x axis"));
            }
            let x = x / xn;
            let y = y - x * x.dot(&y);
            let yn = y.norm();
            if yn < 1e-10 {
                return Err(self.err(el, "xyaxes: the y axis is parallel to the x axis"));
            }
            let y = y / yn;
            let z = x.cross(&y);
            let m = Matrix3::from_columns(&[x, y, z]);
            return Ok(Rotation::from_rotation_matrix(
                &nalgebra::Rotation3::from_matrix_unchecked(m),
            ));
        }
        if let Some(v) = get("zaxis") {
            let z = Vec3::from(self.numbers::<3>(el, "zaxis", v)?);
            if z.norm() < 1e-10 {
                return Err(self.err(el, "zaxis has zero length"));
            }
            return Ok(z_to(&z));
        }
        Ok(Rotation::identity())
    }

    /// Joints, inertial, geoms, sites and bodies of `el` (a body or the worldbody), through its
    /// `frame` elements (poses relative to the body; `childclass` inherited).
    fn content(
        &self,
        el: &'a El,
        body_from_el: Pose,
        childclass: &str,
        out: &mut Content<'a>,
        depth: usize,
    ) -> Result<(), MjcfError> {
        for c in &el.children {
            match c.name.as_str() {
                "joint" | "freejoint" => {
                    if depth > 0 {
                        return Err(self.err(c, "a joint cannot be inside a <frame>"));
                    }
                    out.joints.push((c, childclass.to_owned()));
                }
                "inertial" => out.inertial = Some(c),
                "geom" => out.geoms.push((body_from_el, c, childclass.to_owned())),
                "site" => out.sites.push((body_from_el, c, childclass.to_owned())),
                "body" => out.bodies.push((body_from_el, c, childclass.to_owned())),
                "frame" => {
                    let cc = c.attr("childclass").unwrap_or(childclass);
                    let r = self.res(c, "frame", cc)?;
                    let p = body_from_el * self.pose(&r)?;
                    self.content(c, p, cc, out, depth + 1)?;
                }
                n if UNSUPPORTED_IN_BODY.contains(&n) => {
                    return Err(self.err(
                        c,
                        "is not supported: expand it in MuJoCo first (mj_saveLastXML)",
                    ));
                }
                _ => {}
            }
        }
        Ok(())
    }

    fn body_name(&mut self, el: &El) -> String {
        self.body_counter += 1;
        el.attr("name")
            .map(str::to_owned)
            .unwrap_or_else(|| format!("body{}", self.body_counter))
    }

    /// True when the subtree of `el` has a joint.
    fn has_joint(el: &El) -> bool {
        el.children.iter().any(|c| {
            matches!(c.name.as_str(), "joint" | "freejoint")
                || (matches!(c.name.as_str(), "body" | "frame") && Self::has_joint(c))
        })
    }

    fn count_bodies(el: &El) -> usize {
        el.children
            .iter()
            .map(|c| match c.name.as_str() {
                "body" => 1 + Self::count_bodies(c),
                "frame" => Self::count_bodies(c),
                _ => 0,
            })
            .sum()
    }

    fn build(mut self) -> Result<Mjcf, MjcfError> {
        let root = self.root;
        let model_name = root.attr("model").unwrap_or("MuJoCo Model").to_owned();
        let worlds: Vec<&El> = root
            .children
            .iter()
            .filter(|c| c.name == "worldbody")
            .collect();
        let mut world = Content::default();
        for w in &worlds {
            self.content(w, Pose::identity(), "main", &mut world, 0)?;
        }
        if let Some((j, _)) = world.joints.first() {
            return Err(self.err(j, "the worldbody cannot have joints"));
        }
        let is_free = |j: &El, cc: &str| -> Result<bool, MjcfError> {
            Ok(j.name == "freejoint" || self.res(j, "joint", cc)?.get("type") == Some("free"))
        };
        let mut free_tops = Vec::new();
        for (k, (_, b, cc)) in world.bodies.iter().enumerate() {
            let cc = b.attr("childclass").unwrap_or(cc);
            for c in b
                .children
                .iter()
                .filter(|c| matches!(c.name.as_str(), "joint" | "freejoint"))
            {
                if is_free(c, cc)? {
                    free_tops.push(k);
                    break;
                }
            }
        }
        if free_tops.len() > 1 {
            let (_, b, _) = &world.bodies[free_tops[1]];
            return Err(self.err(b, "a second body with a free joint: copzmp models one robot (one tree); remove the other free bodies"));
        }
        let static_count = world
            .bodies
            .iter()
            .filter(|(_, b, _)| !Self::has_joint(b))
            .count();
        let mut builder;
        if let Some(&k) = free_tops.first() {
            if let Some((_, b, _)) = world
                .bodies
                .iter()
                .enumerate()
                .find(|(i, (_, b, _))| *i != k && Self::has_joint(b))
                .map(|(_, x)| x)
            {
                return Err(self.err(b, "a moving body beside the free-floating robot: copzmp models one robot (one tree)"));
            }
            // Bodies before the robot count for the MuJoCo ids of unnamed bodies.
            for (_, b, _) in &world.bodies[..k] {
                self.body_counter += 1 + Self::count_bodies(b);
            }
            let (_, b, cc) = &world.bodies[k];
            let b: &'a El = b;
            let cc = b.attr("childclass").unwrap_or(cc).to_owned();
            let mut content = Content::default();
            self.content(b, Pose::identity(), &cc, &mut content, 0)?;
            if content.joints.len() != 1 {
                return Err(self.err(b, "a body with a free joint can have no other joint"));
            }
            self.joint_counter += 1;
            let name = self.body_name(b);
            let inertia = self.body_inertia(b, &content)?;
            builder = ModelBuilder::new(&model_name, BaseJoint::Floating, &name, inertia)
                .source_name(&self.reader.files[0]);
            let root_id = builder.root();
            self.sites(&mut builder, root_id, &Pose::identity(), &content)?;
            for (p, c, cc) in &content.bodies {
                self.body(&mut builder, c, cc, root_id, *p, 1)?;
            }
            if static_count > 0 {
                self.notes.push(format!(
                    "{static_count} static bodies of the worldbody are terrain: not part of the model"
                ));
            }
        } else {
            builder =
                ModelBuilder::new(&model_name, BaseJoint::Fixed, "world", BodyInertia::zero())
                    .source_name(&self.reader.files[0]);
            let root_id = builder.root();
            self.sites(&mut builder, root_id, &Pose::identity(), &world)?;
            let mut any = false;
            for (p, b, cc) in &world.bodies {
                if Self::has_joint(b) {
                    any = true;
                    self.body(&mut builder, b, cc, root_id, *p, 1)?;
                } else {
                    self.body_counter += 1 + Self::count_bodies(b);
                }
            }
            if !any {
                return Err(MjcfError::Xml {
                    file: self.reader.files[0].clone(),
                    message: "the model has no joint: nothing moves (a robot needs a free joint or hinges)".into(),
                });
            }
            if static_count > 0 {
                self.notes.push(format!(
                    "{static_count} static bodies of the worldbody are terrain: not part of the model"
                ));
            }
        }
        if self.compiler.settotalmass > 0.0 && builder.total_mass() > 0.0 {
            builder.scale_masses(self.compiler.settotalmass / builder.total_mass());
        }
        let model = builder.build()?;
        Ok(Mjcf {
            model,
            notes: self.notes,
        })
    }

    fn sites(
        &self,
        builder: &mut ModelBuilder,
        body: BodyId,
        body_from_mj: &Pose,
        content: &Content,
    ) -> Result<(), MjcfError> {
        for (p, s, cc) in &content.sites {
            let Some(name) = s.attr("name") else { continue };
            let r = self.res(s, "site", cc)?;
            let local = match r.el.attr("fromto") {
                Some(v) => {
                    let [a, b, c, d, e, f] = self.numbers::<6>(s, "fromto", v)?;
                    let (from, to) = (Vec3::new(a, b, c), Vec3::new(d, e, f));
                    Pose::from_parts(Translation3::from((from + to) * 0.5), z_to(&(to - from)))
                }
                None => self.pose(&r)?,
            };
            let frame_name = if builder.has_frame(name) {
                format!("site:{name}")
            } else {
                name.to_owned()
            };
            builder.add_frame(&frame_name, body, body_from_mj * p * local)?;
        }
        Ok(())
    }

    /// A body and its subtree. `our_from_local` places the enclosing frame (parent body or
    /// `frame`) in the model body `parent`.
    fn body(
        &mut self,
        builder: &mut ModelBuilder,
        el: &'a El,
        childclass: &str,
        parent: BodyId,
        our_from_local: Pose,
        depth: usize,
    ) -> Result<(), MjcfError> {
        let cc = el.attr("childclass").unwrap_or(childclass).to_owned();
        if !self.classes.contains_key(&cc) {
            return Err(self.err(el, format!("unknown childclass `{cc}`")));
        }
        let name = self.body_name(el);
        let local = self.pose(&Res { el, defaults: &[] })?;
        let parent_from_b0 = our_from_local * local;
        let mut content = Content::default();
        self.content(el, Pose::identity(), &cc, &mut content, 0)?;
        let inertia = self.body_inertia(el, &content)?;
        if content.joints.is_empty() {
            builder.add_inertia(parent, &inertia.transformed(&parent_from_b0))?;
            builder.add_frame(&name, parent, parent_from_b0)?;
            self.sites(builder, parent, &parent_from_b0, &content)?;
            for (p, c, ccc) in &content.bodies {
                self.body(builder, c, ccc, parent, parent_from_b0 * p, depth + 1)?;
            }
            return Ok(());
        }
        if inertia.mass <= 0.0 && !self.subtree_has_mass(&content)? {
            return Err(self.err(
                el,
                format!(
                    "body `{name}` is moved by joint `{}` but has no mass (no <inertial>, no geom with mass, nor any body below with mass)",
                    content.joints[0].0.attr("name").unwrap_or("(unnamed)")
                ),
            ));
        }
        let n = content.joints.len();
        let mut prev = parent;
        let mut prev_anchor = Vec3::zeros();
        for (k, (j, jcc)) in content.joints.iter().enumerate() {
            self.joint_counter += 1;
            let r = self.res(j, "joint", jcc)?;
            let kind = if j.name == "freejoint" {
                "free"
            } else {
                r.get("type").unwrap_or("hinge")
            };
            let jname = j
                .attr("name")
                .map(str::to_owned)
                .unwrap_or_else(|| format!("joint{}", self.joint_counter - 1));
            let anchor = self.vec_attr(&r, "pos")?.unwrap_or_else(Vec3::zeros);
            let axis = self.vec_attr(&r, "axis")?.unwrap_or_else(Vec3::z);
            let reference = match r.get("ref") {
                Some(v) => self.numbers::<1>(j, "ref", v)?[0],
                None => 0.0,
            };
            let step = if k == 0 {
                parent_from_b0 * Translation3::from(anchor)
            } else {
                Pose::from_parts(
                    Translation3::from(anchor - prev_anchor),
                    Rotation::identity(),
                )
            };
            let last = k + 1 == n;
            let body_name = if last {
                name.clone()
            } else {
                format!("{name}/{jname}")
            };
            let inertia_here = if last {
                inertia.transformed(&Pose::translation(-anchor.x, -anchor.y, -anchor.z))
            } else {
                BodyInertia::zero()
            };
            if matches!(kind, "hinge" | "slide") && axis.norm() < 1e-10 {
                return Err(self.err(j, format!("joint `{jname}` has a zero axis")));
            }
            let (id, _) = match kind {
                "hinge" => {
                    let unit = Unit::new_normalize(axis);
                    let placed = step * Rotation::from_axis_angle(&unit, -self.angle(reference));
                    let (b, j) = builder.add_revolute(prev, &body_name, &jname, axis, placed, inertia_here)?;
                    (b, j.0)
                }
                "slide" => {
                    let shift = axis.normalize() * -reference;
                    let placed = step * Translation3::from(shift);
                    let (b, j) = builder.add_prismatic(prev, &body_name, &jname, axis, placed, inertia_here)?;
                    (b, j.0)
                }
                "ball" => {
                    let (b, j) = builder.add_spherical(prev, &body_name, &jname, step, inertia_here)?;
                    (b, j.0)
                }
                "free" => {
                    return Err(self.err(j, format!("free joint `{jname}` is not on a body of the worldbody: MuJoCo allows free joints only there")))
                }
                other => {
                    return Err(self.err(j, format!("joint `{jname}` has unknown type `{other}` (hinge, slide, ball or free)")))
                }
            };
            prev = id;
            prev_anchor = anchor;
        }
        let b_in_last = Pose::translation(-prev_anchor.x, -prev_anchor.y, -prev_anchor.z);
        // The MuJoCo body frame: the frame the builder made for the last body, moved off the anchor.
        let frame = crate::model::FrameId(builder.frame_count() - 1);
        builder.move_frame(frame, b_in_last)?;
        self.sites(builder, prev, &b_in_last, &content)?;
        if depth > MAX_DEPTH {
            return Err(self.err(el, format!("bodies nested deeper than {MAX_DEPTH}")));
        }
        for (p, c, ccc) in &content.bodies {
            self.body(builder, c, ccc, prev, b_in_last * p, depth + 1)?;
        }
        Ok(())
    }

    fn subtree_has_mass(&mut self, content: &Content<'a>) -> Result<bool, MjcfError> {
        for (_, b, cc) in &content.bodies {
            let cc = b.attr("childclass").unwrap_or(cc).to_owned();
            let mut c = Content::default();
            self.content(b, Pose::identity(), &cc, &mut c, 0)?;
            if self.body_inertia(b, &c)?.mass > 0.0 || self.subtree_has_mass(&c)? {
                return Ok(true);
            }
        }
        Ok(false)
    }

    /// Mass properties of one MuJoCo body in its own frame: from `<inertial>` or from its geoms
    /// (`compiler inertiafromgeom`), then `boundmass`/`boundinertia`.
    fn body_inertia(&mut self, el: &El, content: &Content<'a>) -> Result<BodyInertia, MjcfError> {
        let use_geoms = match self.compiler.from_geom {
            FromGeom::True => true,
            FromGeom::False => false,
            FromGeom::Auto => content.inertial.is_none(),
        };
        let mut inertia = if use_geoms {
            let mut sum = BodyInertia::zero();
            for (p, g, cc) in &content.geoms {
                if let Some(gi) = self.geom_inertia(g, cc)? {
                    sum = sum.combined(&gi.transformed(p));
                }
            }
            sum
        } else {
            match content.inertial {
                Some(i) => self.inertial(i)?,
                None => BodyInertia::zero(),
            }
        };
        if inertia.mass > 0.0 || !content.joints.is_empty() {
            if self.compiler.boundmass > 0.0 && inertia.mass < self.compiler.boundmass {
                inertia.mass = self.compiler.boundmass;
            }
            if self.compiler.boundinertia > 0.0 {
                let eig = inertia.inertia_at_com.symmetric_eigen();
                let d = eig.eigenvalues.map(|x| x.max(self.compiler.boundinertia));
                let v = eig.eigenvectors;
                inertia.inertia_at_com = v * Matrix3::from_diagonal(&d) * v.transpose();
            }
        }
        if let Err(what) = inertia.check() {
            return Err(self.err(el, format!("mass properties: {what}")));
        }
        Ok(inertia)
    }

    fn inertial(&self, el: &El) -> Result<BodyInertia, MjcfError> {
        let r = Res { el, defaults: &[] };
        let pos = self
            .vec_attr(&r, "pos")?
            .ok_or_else(|| self.err(el, "needs `pos`"))?;
        let mass = match el.attr("mass") {
            Some(v) => self.numbers::<1>(el, "mass", v)?[0],
            None => return Err(self.err(el, "needs `mass`")),
        };
        let rot = self.orientation(&r)?.to_rotation_matrix().into_inner();
        let local = match (el.attr("diaginertia"), el.attr("fullinertia")) {
            (Some(d), None) => {
                Matrix3::from_diagonal(&Vec3::from(self.numbers::<3>(el, "diaginertia", d)?))
            }
            (None, Some(f)) => {
                let [xx, yy, zz, xy, xz, yz] = self.numbers::<6>(el, "fullinertia", f)?;
                Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
            }
            (Some(_), Some(_)) => {
                return Err(self.err(el, "give `diaginertia` or `fullinertia`, not both"))
            }
            (None, None) => return Err(self.err(el, "needs `diaginertia` or `fullinertia`")),
        };
        let b = BodyInertia {
            mass,
            com: Point3::from(pos),
            inertia_at_com: rot * local * rot.transpose(),
        };
        b.check().map_err(|what| self.err(el, what))?;
        Ok(b)
    }

    /// Mass properties of one geom in its parent body's frame position `pos`/orientation (`None`
    /// for geoms without mass: planes, height fields, groups outside `inertiagrouprange`).
    fn geom_inertia(&mut self, g: &El, cc: &str) -> Result<Option<BodyInertia>, MjcfError> {
        let class = self.class_of(g, cc)?.geom.clone();
        let r = Res {
            el: g,
            defaults: &class,
        };
        let group = match r.get("group") {
            Some(v) => self.numbers::<1>(g, "group", v)?[0] as i64,
            None => 0,
        };
        if group < self.compiler.group_range.0 || group > self.compiler.group_range.1 {
            return Ok(None);
        }
        let kind = r.get("type").unwrap_or("sphere");
        if matches!(kind, "plane" | "hfield") {
            return Ok(None);
        }
        let mut size = match r.get("size") {
            Some(v) => self.some_numbers::<3>(g, "size", v, 1)?,
            None => [0.0; 3],
        };
        let fromto = match g.attr("fromto").or_else(|| r.get("fromto")) {
            Some(v) if matches!(kind, "capsule" | "cylinder" | "box" | "ellipsoid") => {
                let [a, b, c, d, e, f] = self.numbers::<6>(g, "fromto", v)?;
                let (from, to) = (Vec3::new(a, b, c), Vec3::new(d, e, f));
                let half = (to - from).norm() / 2.0;
                if half < 1e-12 {
                    return Err(self.err(g, "fromto has zero length"));
                }
                if matches!(kind, "capsule" | "cylinder") {
                    size[1] = half;
                } else {
                    size[2] = half;
                }
                Some(Pose::from_parts(
                    Translation3::from((from + to) * 0.5),
                    z_to(&(to - from)),
                ))
            }
            _ => None,
        };
        let pose = match fromto {
            Some(p) => p,
            None => self.pose(&r)?,
        };
        let density = match r.get("density") {
            Some(v) => self.numbers::<1>(g, "density", v)?[0],
            None => 1000.0,
        };
        let mass = match r.get("mass") {
            Some(v) => Some(self.numbers::<1>(g, "mass", v)?[0]),
            None => None,
        };
        if mass == Some(0.0) || (mass.is_none() && density == 0.0) {
            return Ok(None);
        }
        let unit: BodyInertia = if kind == "mesh" {
            let Some(mname) = r.get("mesh") else {
                return Err(self.err(g, "a mesh geom needs a `mesh` attribute"));
            };
            self.mesh_unit(g, mname)?
        } else {
            let need = match kind {
                "sphere" => 1,
                "capsule" | "cylinder" => 2,
                "box" | "ellipsoid" => 3,
                "sdf" => {
                    return Err(self.err(
                        g,
                        "sdf geoms are not supported for inertia: give the body an <inertial>",
                    ))
                }
                other => return Err(self.err(g, format!("unknown geom type `{other}`"))),
            };
            if size[..need].iter().any(|s| *s <= 0.0) {
                return Err(self.err(
                    g,
                    format!("a {kind} geom needs {need} positive size values"),
                ));
            }
            primitive_unit(kind, &size)
        };
        let volume = unit.mass;
        let density = match mass {
            Some(m) => m / volume,
            None => density,
        };
        if !(density.is_finite() && density >= 0.0) {
            return Err(self.err(g, format!("density {density} is not a non-negative number")));
        }
        let local = BodyInertia {
            mass: unit.mass * density,
            com: unit.com,
            inertia_at_com: unit.inertia_at_com * density,
        };
        Ok(Some(local.transformed(&pose)))
    }

    /// The mesh's solid at unit density (its mass is its volume), in the geom frame.
    fn mesh_unit(&mut self, g: &El, name: &str) -> Result<BodyInertia, MjcfError> {
        let Some(asset) = self.meshes.get(name) else {
            return Err(self.err(g, format!("unknown mesh `{name}`")));
        };
        let mel = asset.el;
        if let Some(u) = &asset.unit {
            return u.clone().map_err(|m| self.err(mel, m));
        }
        let result = self.read_mesh(mel, name);
        let unit = result.clone().map_err(|m| self.err(mel, m));
        if let Some(a) = self.meshes.get_mut(name) {
            a.unit = Some(result);
        }
        unit
    }

    fn read_mesh(&self, m: &El, name: &str) -> Result<BodyInertia, String> {
        let class = self
            .classes
            .get(m.attr("class").unwrap_or("main"))
            .map(|c| c.mesh.clone())
            .unwrap_or_default();
        let r = Res {
            el: m,
            defaults: &class,
        };
        let scale = match r.get("scale") {
            Some(v) => self
                .numbers::<3>(m, "scale", v)
                .map_err(|e| e.to_string())?,
            None => [1.0; 3],
        };
        let mut tris = match (m.attr("file"), m.attr("vertex")) {
            (Some(f), _) => {
                let path = self.compiler.meshdir.join(f);
                mesh::read_mesh_file(&path)
                    .map_err(|e| format!("mesh `{name}`: cannot read `{}`: {e}", path.display()))?
            }
            (None, Some(v)) => {
                let vs: Vec<f64> = v
                    .split_whitespace()
                    .map(|w| w.parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| {
                        format!("mesh `{name}`: `vertex` has a value that is not a number")
                    })?;
                let face = m.attr("face").ok_or_else(|| {
                    format!("mesh `{name}`: inline vertices without `face` (MuJoCo would use their convex hull; give faces)")
                })?;
                let fs: Vec<usize> = face
                    .split_whitespace()
                    .map(|w| w.parse::<usize>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| {
                        format!("mesh `{name}`: `face` has a value that is not an index")
                    })?;
                if vs.len() % 3 != 0 || fs.len() % 3 != 0 {
                    return Err(format!(
                        "mesh `{name}`: `vertex` and `face` need multiples of three values"
                    ));
                }
                let nv = vs.len() / 3;
                let v3 = |k: usize| Vec3::new(vs[3 * k], vs[3 * k + 1], vs[3 * k + 2]);
                let mut out = Vec::with_capacity(fs.len() / 3);
                for f in fs.chunks(3) {
                    if f.iter().any(|&k| k >= nv) {
                        return Err(format!(
                            "mesh `{name}`: face index out of range ({nv} vertices)"
                        ));
                    }
                    out.push([v3(f[0]), v3(f[1]), v3(f[2])]);
                }
                out
            }
            (None, None) => return Err(format!("mesh `{name}` has neither `file` nor `vertex`")),
        };
        let s = Vec3::from(scale);
        for t in &mut tris {
            for v in t.iter_mut() {
                *v = v.component_mul(&s);
            }
        }
        mesh::solid_inertia(&tris, 1.0).map_err(|e| format!("mesh `{name}`: {e}"))
    }
}

/// The rotation taking `+z` to the direction of `z` by the shortest arc (MuJoCo's `zaxis` and
/// `fromto`; a half turn about `x` for `−z`).
fn z_to(z: &Vec3) -> Rotation {
    let z = z.normalize();
    Rotation::rotation_between(&Vec3::z(), &z).unwrap_or_else(|| {
        if z.z > 0.0 {
            Rotation::identity()
        } else {
            Rotation::from_axis_angle(&Vec3::x_axis(), std::f64::consts::PI)
        }
    })
}

/// Volume and inertia at unit density of a primitive geom about its centre, geom axes (`mass` is
/// the volume): sphere `2/5 m r²`; cylinder `m (3r² + L²)/12`, `m r²/2`; box `m (b² + c²)/3` from
/// half sizes; ellipsoid `m (b² + c²)/5`; capsule = cylinder + two hemispheres of CoM `3r/8`
/// from their base and transverse inertia `83/320 m r²` about it (parallel-axis theorem).
fn primitive_unit(kind: &str, s: &[f64; 3]) -> BodyInertia {
    use std::f64::consts::PI;
    let (v, d) = match kind {
        "sphere" => {
            let r = s[0];
            let v = 4.0 / 3.0 * PI * r.powi(3);
            (v, Vec3::repeat(0.4 * v * r * r))
        }
        "cylinder" => {
            let (r, h) = (s[0], 2.0 * s[1]);
            let v = PI * r * r * h;
            let t = v * (3.0 * r * r + h * h) / 12.0;
            (v, Vec3::new(t, t, v * r * r / 2.0))
        }
        "box" => {
            let (a, b, c) = (s[0], s[1], s[2]);
            let v = 8.0 * a * b * c;
            (
                v,
                Vec3::new(
                    v * (b * b + c * c),
                    v * (a * a + c * c),
                    v * (a * a + b * b),
                ) / 3.0,
            )
        }
        "ellipsoid" => {
            let (a, b, c) = (s[0], s[1], s[2]);
            let v = 4.0 / 3.0 * PI * a * b * c;
            (
                v,
                Vec3::new(
                    v * (b * b + c * c),
                    v * (a * a + c * c),
                    v * (a * a + b * b),
                ) / 5.0,
            )
        }
        _ => {
            // capsule
            let (r, h) = (s[0], 2.0 * s[1]);
            let vc = PI * r * r * h;
            let vh = 2.0 / 3.0 * PI * r.powi(3);
            let offset = h / 2.0 + 3.0 / 8.0 * r;
            let t = vc * (3.0 * r * r + h * h) / 12.0
                + 2.0 * (83.0 / 320.0 * vh * r * r + vh * offset * offset);
            let a = vc * r * r / 2.0 + 2.0 * (0.4 * vh * r * r);
            (vc + 2.0 * vh, Vec3::new(t, t, a))
        }
    };
    BodyInertia {
        mass: v,
        com: Point3::origin(),
        inertia_at_com: Matrix3::from_diagonal(&d),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn capsule_is_a_cylinder_plus_a_sphere_in_volume() {
        let c = primitive_unit("capsule", &[0.1, 0.3, 0.0]);
        let v = std::f64::consts::PI * 0.01 * 0.6 + 4.0 / 3.0 * std::f64::consts::PI * 1e-3;
        assert!((c.mass - v).abs() < 1e-15);
        // A zero-length capsule is a sphere.
        let s = primitive_unit("capsule", &[0.1, 0.0, 0.0]);
        let sphere = primitive_unit("sphere", &[0.1, 0.0, 0.0]);
        assert!((s.inertia_at_com - sphere.inertia_at_com).norm() < 1e-15);
    }

    #[test]
    fn euler_sequences_follow_mujoco() {
        let xml = |seq: &str, euler: &str| {
            format!(
                r#"<mujoco><compiler angle="radian" eulerseq="{seq}"/><worldbody><body name="b" euler="{euler}"><joint/><geom size="0.1"/><site name="s"/></body></worldbody></mujoco>"#
            )
        };
        // Intrinsic x then y equals extrinsic Y then X.
        let a = load_str(&xml("xyz", "0.3 0.5 0"), "a.xml").unwrap().model;
        let b = load_str(&xml("YXZ", "0.5 0.3 0"), "b.xml").unwrap().model;
        let fa = &a.frames()[a.frame_id("s").unwrap().0];
        let fb = &b.frames()[b.frame_id("s").unwrap().0];
        let pa = a.bodies()[1].parent_from_joint * fa.body_from_frame;
        let pb = b.bodies()[1].parent_from_joint * fb.body_from_frame;
        assert!(pa.rotation.angle_to(&pb.rotation) < 1e-12);
    }
}

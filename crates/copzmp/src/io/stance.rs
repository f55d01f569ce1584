//! The stance file of `copzmp support` (format: "Stance file" in `docs/formats.md`): frictional
//! contacts (pose, rectangle or polygon, friction), the CoM or its height, the plane and the
//! settings of the ZMP support area, read and checked into a [`Stance`]. The schema is the
//! `*Section` structs below (unknown keys are errors). Every error names the file and the
//! contact or key.

use std::path::Path;

use serde::Deserialize;

use crate::spatial::{Plane, Point3, Pose, Rotation, Vec3};
use crate::support::{
    com_above_stance, default_plane, ContactSurface, FrictionPyramid, PlaneFrame, Point2,
    ZmpAreaSettings, DEFAULT_AREA_TOLERANCE, DEFAULT_MAX_LPS, MAX_CONTACT_VERTICES,
};

/// Errors reading a stance file. The message names the file; a bad contact is named by its
/// number and name (`[[contact]] #2 (`right`)`), a bad setting by its key.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StanceError {
    /// The file could not be read.
    #[error("reading stance file {file}")]
    Io {
        /// The file.
        file: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// TOML syntax error, or a key unknown, missing or of the wrong type (the parser's message
    /// gives the line and column).
    #[error("parsing stance file {file}")]
    Toml {
        /// The file.
        file: String,
        /// The parser's error.
        source: Box<toml::de::Error>,
    },
    /// A value that does not make a stance.
    #[error("stance file {file}: {message}")]
    Invalid {
        /// The file.
        file: String,
        /// What is wrong, with the contact or key, and its cause.
        message: String,
    },
}

/// `what: cause: cause's cause…` (the error chain on one line).
fn because(what: impl std::fmt::Display, cause: &dyn std::error::Error) -> String {
    let mut s = format!("{what}: {cause}");
    let mut next = cause.source();
    while let Some(e) = next {
        s.push_str(&format!(": {e}"));
        next = e.source();
    }
    s
}

#[derive(Deserialize, Debug, Default)]
#[serde(deny_unknown_fields)]
struct StanceSection {
    name: Option<String>,
    com: Option<[f64; 3]>,
    com_height: Option<f64>,
    area: Option<String>,
    pyramid: Option<String>,
    tolerance: Option<f64>,
    max_lps: Option<usize>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct PlaneSection {
    point: [f64; 3],
    normal: [f64; 3],
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct ContactSection {
    name: Option<String>,
    position: [f64; 3],
    orientation: Option<[f64; 4]>,
    normal: Option<[f64; 3]>,
    half_length: Option<f64>,
    half_width: Option<f64>,
    vertices: Option<Vec<[f64; 2]>>,
    friction: f64,
    torsional_friction: Option<f64>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct StanceFile {
    #[serde(default)]
    stance: StanceSection,
    plane: Option<PlaneSection>,
    #[serde(default)]
    contact: Vec<ContactSection>,
}

/// Which area the stance asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AreaKind {
    /// The pendular ZMP support area (needs the CoM).
    Pendular,
    /// The full ZMP support area (any CoM).
    Full,
}

fn v3(a: [f64; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

/// `world_from_contact` from a quaternion, or from a normal (z axis) with x the projection of
/// the world x axis (world y when the normal is near x).
fn contact_rotation(c: &ContactSection, label: &str) -> Result<Rotation, String> {
    match (c.orientation, c.normal) {
        (Some(_), Some(_)) => Err(format!("{label}: give `orientation` or `normal`, not both")),
        (Some([w, x, y, z]), None) => {
            let q = nalgebra::Quaternion::new(w, x, y, z);
            let norm = q.norm();
            if !(norm.is_finite() && norm >= 1e-6) {
                return Err(format!(
                    "{label}: `orientation` has norm {norm}, below 1e-6"
                ));
            }
            Ok(Rotation::from_quaternion(q / norm))
        }
        (None, Some(n)) => {
            let plane = Plane::new(Point3::origin(), v3(n))
                .map_err(|e| because(format!("{label}: bad `normal`"), &e))?;
            Ok(PlaneFrame::from_plane(&plane).rotation())
        }
        (None, None) => Ok(Rotation::identity()),
    }
}

fn contact(c: &ContactSection, index: usize) -> Result<(String, ContactSurface), String> {
    let name = c.name.clone().unwrap_or_else(|| format!("contact{index}"));
    let label = format!("[[contact]] #{} (`{name}`)", index + 1);
    let pose = Pose::from_parts(v3(c.position).into(), contact_rotation(c, &label)?);
    let surface = match (&c.vertices, c.half_length, c.half_width) {
        (Some(v), None, None) => {
            if v.is_empty() || v.len() > MAX_CONTACT_VERTICES {
                return Err(format!(
                    "{label}: `vertices` has {} points, 1 to {MAX_CONTACT_VERTICES} allowed",
                    v.len()
                ));
            }
            let pts: Vec<Point2> = v.iter().map(|p| Point2::new(p[0], p[1])).collect();
            ContactSurface::polygon(pose, &pts, c.friction)
        }
        (None, Some(l), Some(w)) => ContactSurface::rectangle(pose, l, w, c.friction),
        _ => {
            return Err(format!(
                "{label}: give either `vertices` or both `half_length` and `half_width`"
            ))
        }
    }
    .map_err(|e| because(&label, &e))?;
    let surface = match c.torsional_friction {
        Some(mu) => surface
            .with_torsional_friction(mu)
            .map_err(|e| because(&label, &e))?,
        None => surface,
    };
    Ok((name, surface))
}

/// Everything read from a stance file, checked.
#[derive(Debug, Clone)]
pub struct Stance {
    /// `[stance] name`, else the file stem.
    pub name: String,
    /// The contacts' names (`contact<i>` when not given), in file order.
    pub names: Vec<String>,
    /// The contacts, in file order.
    pub contacts: Vec<ContactSurface>,
    /// The plane of the area: `[plane]`, else the default (virtual) plane of the contacts.
    pub plane: Plane,
    /// Whether [`Stance::plane`] is the default plane (no `[plane]`).
    pub plane_is_default: bool,
    /// The CoM, m, world (`com`, or `com_height` above the stance), if given.
    pub com: Option<Point3>,
    /// The area asked for.
    pub kind: AreaKind,
    /// Tolerance, friction pyramid and LP budget of the area.
    pub settings: ZmpAreaSettings,
}

/// Reads and checks a stance file (see [`parse_stance`]).
pub fn read_stance(path: &Path) -> Result<Stance, StanceError> {
    let text = std::fs::read_to_string(path).map_err(|source| StanceError::Io {
        file: path.display().to_string(),
        source,
    })?;
    parse_stance(path, &text)
}

/// Parses and checks the text of a stance file; `path` names it in errors (and its stem is the
/// default name).
///
/// ```
/// use copzmp::io::stance::{parse_stance, AreaKind};
/// let text = "[stance]\ncom_height = 0.9\n[[contact]]\nposition = [0, 0, 0]\nhalf_length = 0.1\nhalf_width = 0.05\nfriction = 0.7\n";
/// let s = parse_stance("feet.toml".as_ref(), text).unwrap();
/// assert_eq!((s.name.as_str(), s.kind, s.contacts.len()), ("feet", AreaKind::Pendular, 1));
/// let e = parse_stance("feet.toml".as_ref(), &text.replace("friction", "frition")).unwrap_err();
/// assert!(e.to_string().contains("feet.toml"), "{e}");
/// ```
pub fn parse_stance(path: &Path, text: &str) -> Result<Stance, StanceError> {
    let file = path.display().to_string();
    let parsed: StanceFile = toml::from_str(text).map_err(|source| StanceError::Toml {
        file: file.clone(),
        source: Box::new(source),
    })?;
    check(path, &parsed).map_err(|message| StanceError::Invalid { file, message })
}

fn check(path: &Path, file: &StanceFile) -> Result<Stance, String> {
    if file.contact.is_empty() {
        return Err("no [[contact]]".into());
    }
    let mut names = vec![];
    let mut contacts = vec![];
    for (i, c) in file.contact.iter().enumerate() {
        let (name, s) = contact(c, i)?;
        names.push(name);
        contacts.push(s);
    }
    let (plane, plane_is_default) = match &file.plane {
        Some(p) => (
            Plane::new(Point3::from(v3(p.point)), v3(p.normal))
                .map_err(|e| because("[plane]", &e))?,
            false,
        ),
        None => (
            default_plane(&contacts)
                .map_err(|e| because("default (virtual) plane of the contacts", &e))?,
            true,
        ),
    };
    let st = &file.stance;
    let kind = match st.area.as_deref().unwrap_or("pendular") {
        "pendular" => AreaKind::Pendular,
        "full" => AreaKind::Full,
        other => {
            return Err(format!(
                "[stance] area = {other:?}: expected \"pendular\" or \"full\""
            ))
        }
    };
    let pyramid = match st.pyramid.as_deref().unwrap_or("inner") {
        "inner" => FrictionPyramid::Inner,
        "outer" => FrictionPyramid::Outer,
        other => {
            return Err(format!(
                "[stance] pyramid = {other:?}: expected \"inner\" or \"outer\""
            ))
        }
    };
    let com = match (st.com, st.com_height) {
        (Some(_), Some(_)) => return Err("[stance] give `com` or `com_height`, not both".into()),
        (Some(c), None) => Some(Point3::from(v3(c))),
        (None, Some(h)) => Some(
            com_above_stance(&contacts, &plane, h)
                .map_err(|e| because("[stance] com_height", &e))?,
        ),
        (None, None) => None,
    };
    if kind == AreaKind::Pendular && com.is_none() {
        return Err(
            "the pendular area needs [stance] `com` or `com_height` (or set area = \"full\")"
                .into(),
        );
    }
    let settings = ZmpAreaSettings {
        tolerance: st.tolerance.unwrap_or(DEFAULT_AREA_TOLERANCE),
        pyramid,
        max_lps: st.max_lps.unwrap_or(DEFAULT_MAX_LPS),
    };
    let name = st.name.clone().unwrap_or_else(|| {
        path.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "stance".into())
    });
    Ok(Stance {
        name,
        names,
        contacts,
        plane,
        plane_is_default,
        com,
        kind,
        settings,
    })
}

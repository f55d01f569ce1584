//! Triangle meshes of MJCF mesh geoms (STL, binary or ASCII, and Wavefront OBJ) and their mass
//! properties by the divergence theorem.
//!
//! A closed, consistently oriented (outward) triangle surface bounds a solid whose volume
//! integrals are sums over signed tetrahedra `(0, a, b, c)`, one per triangle (Gauss's divergence
//! theorem; Mirtich, "Fast and accurate computation of polyhedral mass properties", J. Graphics
//! Tools 1(2), 1996; the covariance form of Blow & Binstock, "How to find the inertia tensor (or
//! other mass properties) of a 3D solid body represented by a triangle mesh", 2004):
//! `D = a · (b × c)`, `V = Σ D/6`, `∫x dV = Σ D (a + b + c)/24`,
//! `∫x xᵀ dV = Σ D/120 (a aᵀ + b bᵀ + c cᵀ + (a + b + c)(a + b + c)ᵀ)`.

use crate::model::BodyInertia;
use crate::spatial::{Point3, Vec3};
use nalgebra::Matrix3;

/// Largest mesh file read, bytes (a bound on what a hostile file makes us allocate).
pub const MAX_MESH_BYTES: usize = 256 << 20;

/// The triangles of a mesh, vertices in the mesh's own frame, m (after scaling).
pub type Triangles = Vec<[Vec3; 3]>;

/// Reads an STL (binary or ASCII) or OBJ file by its extension; the error says what is wrong
/// (without the file name, which the caller adds with the mesh name).
pub fn read_mesh_file(path: &std::path::Path) -> Result<Triangles, String> {
    let bytes = std::fs::read(path).map_err(|e| e.to_string())?;
    if bytes.len() > MAX_MESH_BYTES {
        return Err(format!("file is larger than {MAX_MESH_BYTES} bytes"));
    }
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    match ext.as_str() {
        "stl" => parse_stl(&bytes),
        "obj" => parse_obj(&String::from_utf8_lossy(&bytes)),
        other => Err(format!(
            "unsupported mesh format `.{other}` (STL and OBJ are read)"
        )),
    }
}

/// Parses an STL file, binary or ASCII.
///
/// ```
/// let ascii = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
/// let tris = copzmp::io::mesh::parse_stl(ascii.as_bytes()).unwrap();
/// assert_eq!(tris.len(), 1);
/// assert!(copzmp::io::mesh::parse_stl(b"solid x\nvertex 1 2\n").is_err());
/// ```
pub fn parse_stl(bytes: &[u8]) -> Result<Triangles, String> {
    if bytes.len() >= 84 {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
        if n.checked_mul(50).and_then(|b| b.checked_add(84)) == Some(bytes.len()) {
            let mut out = Vec::with_capacity(n);
            for t in 0..n {
                let base = 84 + 50 * t + 12;
                let f = |k: usize| {
                    let o = base + 4 * k;
                    f32::from_le_bytes([bytes[o], bytes[o + 1], bytes[o + 2], bytes[o + 3]]) as f64
                };
                out.push([
                    Vec3::new(f(0), f(1), f(2)),
                    Vec3::new(f(3), f(4), f(5)),
                    Vec3::new(f(6), f(7), f(8)),
                ]);
            }
            return Ok(out);
        }
    }
    let text = std::str::from_utf8(bytes).map_err(|_| {
        "neither a binary STL (size does not match its triangle count) nor ASCII".to_string()
    })?;
    if !text.trim_start().starts_with("solid") {
        return Err("neither a binary STL (size does not match its triangle count) nor an ASCII STL (`solid`)".into());
    }
    let mut out = Vec::new();
    let mut current: Vec<Vec3> = Vec::with_capacity(3);
    for (i, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        if words.next() == Some("vertex") {
            let v: Vec<f64> = words
                .map(|w| w.parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| format!("line {}: a vertex needs three numbers", i + 1))?;
            if v.len() != 3 || !v.iter().all(|x| x.is_finite()) {
                return Err(format!(
                    "line {}: a vertex needs three finite numbers",
                    i + 1
                ));
            }
            current.push(Vec3::new(v[0], v[1], v[2]));
            if current.len() == 3 {
                out.push([current[0], current[1], current[2]]);
                current.clear();
            }
        }
    }
    if !current.is_empty() {
        return Err("the last facet has fewer than three vertices".into());
    }
    Ok(out)
}

/// Parses the vertices (`v`) and faces (`f`, polygons fanned into triangles, 1-based or negative
/// indices, `v/vt/vn` forms) of a Wavefront OBJ file.
///
/// ```
/// let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
/// let tris = copzmp::io::mesh::parse_obj(obj).unwrap();
/// assert_eq!(tris.len(), 4);
/// assert!(copzmp::io::mesh::parse_obj("v 0 0 0\nf 1 2 3\n").unwrap_err().contains("line 2"));
/// ```
pub fn parse_obj(text: &str) -> Result<Triangles, String> {
    let mut vertices: Vec<Vec3> = Vec::new();
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => {
                let v: Vec<f64> = words
                    .take(3)
                    .map(|w| w.parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| format!("line {}: a vertex needs three numbers", i + 1))?;
                if v.len() != 3 || !v.iter().all(|x| x.is_finite()) {
                    return Err(format!(
                        "line {}: a vertex needs three finite numbers",
                        i + 1
                    ));
                }
                vertices.push(Vec3::new(v[0], v[1], v[2]));
            }
            Some("f") => {
                let mut idx = Vec::with_capacity(4);
                for w in words {
                    let first = w.split('/').next().unwrap_or("");
                    let k: i64 = first
                        .parse()
                        .map_err(|_| format!("line {}: bad face index `{w}`", i + 1))?;
                    let n = vertices.len() as i64;
                    let k = if k < 0 { n + k } else { k - 1 };
                    if k < 0 || k >= n {
                        return Err(format!(
                            "line {}: face index `{w}` is out of range ({n} vertices so far)",
                            i + 1
                        ));
                    }
                    idx.push(k as usize);
                }
                if idx.len() < 3 {
                    return Err(format!(
                        "line {}: a face needs at least three vertices",
                        i + 1
                    ));
                }
                for k in 1..idx.len() - 1 {
                    out.push([vertices[idx[0]], vertices[idx[k]], vertices[idx[k + 1]]]);
                }
            }
            _ => {}
        }
    }
    Ok(out)
}

/// Mass properties of the solid bounded by `triangles` (closed, outward-oriented) of uniform
/// `density` (kg/m³), by the divergence theorem (module doc): a [`BodyInertia`] in the mesh frame.
/// Errors when the volume is not positive (an open surface, or inward normals).
///
/// ```
/// use copzmp::io::mesh::{parse_obj, solid_inertia};
/// // The unit right tetrahedron: volume 1/6, centroid (1/4, 1/4, 1/4).
/// let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
/// let b = solid_inertia(&parse_obj(obj).unwrap(), 6.0).unwrap();
/// assert!((b.mass - 1.0).abs() < 1e-12 && (b.com.x - 0.25).abs() < 1e-12);
/// ```
pub fn solid_inertia(triangles: &[[Vec3; 3]], density: f64) -> Result<BodyInertia, String> {
    let (mut vol, mut first, mut cov) = (0.0, Vec3::zeros(), Matrix3::zeros());
    for [a, b, c] in triangles {
        let d = a.dot(&b.cross(c));
        let s = a + b + c;
        vol += d / 6.0;
        first += s * (d / 24.0);
        cov += (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose())
            * (d / 120.0);
    }
    if !(vol.is_finite() && vol > 0.0) {
        return Err(format!(
            "its volume is {vol:e} m³: the mesh must be a closed surface with outward normals"
        ));
    }
    let com = first / vol;
    let cov_g = cov - com * com.transpose() * vol;
    let inertia = (Matrix3::identity() * cov_g.trace() - cov_g) * density;
    Ok(BodyInertia {
        mass: density * vol,
        com: Point3::from(com),
        inertia_at_com: (inertia + inertia.transpose()) * 0.5,
    })
}

/// Volume of the solid bounded by `triangles` (see [`solid_inertia`]), m³.
/// ```
/// let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
/// let v = copzmp::io::mesh::volume(&copzmp::io::mesh::parse_obj(obj).unwrap());
/// assert!((v - 1.0 / 6.0).abs() < 1e-15);
/// ```
pub fn volume(triangles: &[[Vec3; 3]]) -> f64 {
    triangles
        .iter()
        .map(|[a, b, c]| a.dot(&b.cross(c)) / 6.0)
        .sum()
}

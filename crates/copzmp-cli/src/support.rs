//! `copzmp support STANCE.toml -o DIR`: the support polygon and the ZMP support area of a
//! stance (format: "Stance file" in `docs/formats.md`), written as CSV, JSON and SVG.
//!
//! Reading and checking the stance file is `copzmp::io::stance`; every computation is in
//! `copzmp::support`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use copzmp::io::stance::{read_stance, AreaKind};
use copzmp::spatial::{Line, Vec3};
use copzmp::support::{
    full_zmp_support_area, support_polygon_of_contacts, svg_drawing, zmp_support_area,
    SupportPolygon, SvgLayer, SvgMarker,
};

/// Arguments of `copzmp support`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  copzmp support stance.toml -o out/stance    ZMP support area + support polygon: CSV, JSON, SVG

A stance lists frictional contacts (pose, rectangle or polygon, friction), the CoM and optionally
the plane (default: the virtual plane of the contacts); format in docs/formats.md, \"Stance file\".
Exit code 2 on bad input; the message names the file and the line, column or key.")]
pub struct Args {
    /// Stance file (TOML, see docs/formats.md, "Stance file").
    pub stance: PathBuf,
    /// Output folder (created if missing).
    #[arg(short = 'o', long = "out", default_value = "support")]
    pub out: PathBuf,
}

fn polygon_csv(poly: &SupportPolygon) -> String {
    let mut s = String::from("vertex,x,y,z,u,v\n");
    for (i, q) in poly.vertices().iter().enumerate() {
        let w = poly.frame().to_world(q);
        let _ = writeln!(s, "{i},{},{},{},{},{}", w.x, w.y, w.z, q.x, q.y);
    }
    s
}

fn polygon_json(poly: &SupportPolygon) -> serde_json::Value {
    let world: Vec<[f64; 3]> = poly
        .vertices()
        .iter()
        .map(|q| {
            let w = poly.frame().to_world(q);
            [w.x, w.y, w.z]
        })
        .collect();
    let plane: Vec<[f64; 2]> = poly.vertices().iter().map(|q| [q.x, q.y]).collect();
    serde_json::json!({
        "vertices_world": world,
        "vertices_plane": plane,
        "area_m2": poly.area(),
    })
}

fn write(path: &Path, text: &str) -> Result<()> {
    copzmp::io::atomic::write_bytes_atomically(path, text.as_bytes())
        .with_context(|| format!("writing {}", path.display()))
}

/// Runs `copzmp support`.
pub fn run(args: Args) -> Result<()> {
    let stance = read_stance(&args.stance)?;
    let hull = support_polygon_of_contacts(&stance.contacts, &stance.plane)
        .context("support polygon of the contact vertices")?;
    let area = match (stance.kind, stance.com) {
        (AreaKind::Pendular, Some(com)) => {
            zmp_support_area(&stance.contacts, &stance.plane, &com, &stance.settings)
        }
        _ => full_zmp_support_area(&stance.contacts, &stance.plane, &stance.settings),
    }
    .with_context(|| format!("ZMP support area of {}", args.stance.display()))?;

    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating output folder {}", args.out.display()))?;
    write(&args.out.join("zmp_area.csv"), &polygon_csv(&area.polygon))?;
    write(&args.out.join("support_polygon.csv"), &polygon_csv(&hull))?;

    let frame = area.polygon.frame();
    let com_json = stance.com.map(|c| [c.x, c.y, c.z]);
    // The static ZMP: where the vertical through the CoM meets the plane (the ZMP when the CoM
    // is at rest), and its margin to the area.
    let static_zmp = stance.com.and_then(|c| {
        Line::new(c, -Vec3::z())
            .ok()
            .and_then(|l| stance.plane.intersect_line(&l))
    });
    let static_margin = static_zmp.map(|z| area.margin_of(&z).signed_distance);
    let json = serde_json::json!({
        "name": stance.name,
        "area": match stance.kind { AreaKind::Pendular => "pendular", AreaKind::Full => "full" },
        "pyramid": stance.settings.pyramid.code(),
        "plane": {
            "point": [frame.origin.x, frame.origin.y, frame.origin.z],
            "normal": [frame.normal.x, frame.normal.y, frame.normal.z],
            "x_axis": [frame.x_axis.x, frame.x_axis.y, frame.x_axis.z],
            "y_axis": [frame.y_axis.x, frame.y_axis.y, frame.y_axis.z],
            "default_virtual_plane": stance.plane_is_default,
        },
        "com": com_json,
        "static_zmp": static_zmp.map(|z| [z.x, z.y, z.z]),
        "static_zmp_margin_m": static_margin,
        "contacts": stance.names,
        "tolerance_requested_m": stance.settings.tolerance,
        "tolerance_m": area.tolerance,
        "lp_count": area.lp_count,
        "zmp_area": polygon_json(&area.polygon),
        "support_polygon": polygon_json(&hull),
    });
    let text = serde_json::to_string_pretty(&json).context("serialising support.json")?;
    write(&args.out.join("support.json"), &(text + "\n"))?;

    // Both polygons in the area's plane frame (the hull is built on the same plane).
    let mut markers = vec![];
    if let Some(z) = static_zmp {
        markers.push(SvgMarker {
            point: frame.to_plane(&z),
            color: "#d62728",
            label: "static ZMP (below the CoM)",
        });
    }
    let svg = svg_drawing(
        &[
            SvgLayer {
                polygon: &hull,
                stroke: "#7f7f7f",
                fill: "#c7c7c7",
                label: "support polygon (hull of contact vertices)",
            },
            SvgLayer {
                polygon: &area.polygon,
                stroke: "#1f77b4",
                fill: "#1f77b4",
                label: "ZMP support area",
            },
        ],
        &markers,
        600.0,
    );
    write(&args.out.join("support.svg"), &svg)?;
    println!(
        "{}: ZMP support area {:.6} m² ({} vertices, tolerance {:.2e} m, {} LPs), support polygon {:.6} m²; wrote {}",
        stance.name,
        area.polygon.area(),
        area.polygon.len(),
        area.tolerance,
        area.lp_count,
        hull.area(),
        args.out.display()
    );
    Ok(())
}

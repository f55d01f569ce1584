//! Plots of a trial's analysis, each written as SVG and PNG: the top view of the CoP, ZMP,
//! pseudo-CoP-ZMP and Honda paths with the contacts' own CoPs; the horizontal components against
//! time with the phases shaded; the CoP–ZMP distance and force residual against time.
//!
//! Text is drawn with DejaVu Sans, shipped in `src/analysis/font/` with its licence (Bitstream Vera
//! licence, redistributable) and loaded from bytes: no system font is needed.

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::pipeline::{ContactResult, SampleResult};
use super::timeline::{COLORS, FOOT_COLORS};
use super::Phase;
use crate::spatial::Pose;

/// Most points drawn per series: longer trials are decimated (every k-th sample). 4000 points is
/// more than the horizontal pixels of the figures, so nothing visible is lost.
pub const MAX_PLOT_POINTS: usize = 4000;
/// Most shaded phase spans drawn (a trial with more phase changes is shaded up to there).
pub const MAX_PHASE_SPANS: usize = 20_000;

/// The figures, as `(file stem, title)`: each is written as `<stem>.svg` and `<stem>.png`.
pub const PLOTS: [(&str, &str); 3] = [
    ("top_view", "Top view: CoP, ZMP and pseudo-CoP-ZMP paths"),
    ("components", "CoP and ZMP components against time"),
    (
        "residual",
        "CoP-ZMP distance, force residual and ZMP support-area margin against time",
    ),
];

const FONT: &[u8] = include_bytes!("font/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";
static REGISTER: Once = Once::new();

fn register_font() {
    REGISTER.call_once(|| {
        // The shipped font is valid TrueType; were it not, plotters would report the missing
        // font when drawing text, which reaches the caller as an error.
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT);
    });
}

type P3 = Option<[f64; 3]>;

/// The (decimated) series the plots draw, collected sample by sample.
#[derive(Debug, Clone, Default)]
pub struct PlotData {
    stride: usize,
    /// Contact names.
    pub contact_names: Vec<String>,
    /// Sample times, s.
    pub time: Vec<f64>,
    /// Net CoP or pseudo-CoP-ZMP.
    pub cop: Vec<P3>,
    /// Model ZMP.
    pub zmp: Vec<P3>,
    /// Honda's virtual ZMP.
    pub honda: Vec<P3>,
    /// The capture point (DCM) on the sample's plane.
    pub dcm: Vec<P3>,
    /// Each contact's own CoP.
    pub contact_cops: Vec<Vec<P3>>,
    /// CoP–ZMP distance, m.
    pub distance: Vec<Option<f64>>,
    /// `|R^c + R^gi|`, N.
    pub force_residual: Vec<Option<f64>>,
    /// Phase spans `(start, end, phase)`, s, at full resolution.
    pub spans: Vec<(f64, f64, Phase)>,
    /// Whether some sample has Honda's point (a two-plane stance): for titles.
    pub pseudo: bool,
    /// Support polygons (world vertices, closed) at each change of the loaded contacts.
    pub polygons: Vec<Vec<[f64; 3]>>,
    /// Signed distance of the ZMP to the edge of the pendular ZMP support area, m.
    pub zmp_area_margin: Vec<Option<f64>>,
    /// ZMP support areas (sample time, s; world vertices, closed) at up to [`ZMP_AREA_INSTANTS`]
    /// instants spread over the trial.
    pub zmp_areas: Vec<(f64, Vec<[f64; 3]>)>,
    /// Footprints (contact index; world vertices, closed) of the loaded contacts, each time the
    /// loaded set changes and the foot has moved since its last drawn footprint.
    pub footprints: Vec<(usize, Vec<[f64; 3]>)>,
    /// Each contact's footprint polygon, sole frame, m (empty: none).
    footprint_shapes: Vec<Vec<[f64; 2]>>,
    /// Gait events `(time s, foot strike?)`, marked on the time plots (from
    /// [`crate::analysis::summary::Summary::events`], set before [`write_plots`]).
    pub events: Vec<(f64, bool)>,
    last_loaded: Option<u64>,
    last_feet: Option<u64>,
}

/// Most support polygons drawn in the top view (one per change of the loaded set).
pub const MAX_POLYGONS: usize = 500;
/// Most footprints drawn in the top view.
pub const MAX_FOOTPRINTS: usize = 200;
/// A foot that moved less than this since its last drawn footprint is not drawn again, m.
const FOOTPRINT_MOVED: f64 = 0.005;
/// ZMP support areas drawn in the top view: at the first sample with an area at or after each
/// of the times `k/(N+1)` of the trial, `k = 1..=N` (one: at mid-trial; the interactive report
/// shows the area at every instant).
pub const ZMP_AREA_INSTANTS: usize = 1;

fn closed_world(p: &crate::support::SupportPolygon) -> Vec<[f64; 3]> {
    let mut v: Vec<[f64; 3]> = (0..p.len())
        .filter_map(|i| p.vertex_in_world(i))
        .map(|q| [q.x, q.y, q.z])
        .collect();
    if let Some(first) = v.first().copied() {
        v.push(first);
    }
    v
}

impl PlotData {
    /// Collects up to [`MAX_PLOT_POINTS`] points of a trial of `samples` samples.
    pub fn new(samples: usize, contact_names: &[String]) -> Self {
        let stride = samples.div_ceil(MAX_PLOT_POINTS).max(1);
        let cap = samples / stride + 1;
        Self {
            stride,
            contact_names: contact_names.to_vec(),
            time: Vec::with_capacity(cap),
            cop: Vec::with_capacity(cap),
            zmp: Vec::with_capacity(cap),
            honda: Vec::with_capacity(cap),
            dcm: Vec::with_capacity(cap),
            contact_cops: vec![Vec::with_capacity(cap); contact_names.len()],
            distance: Vec::with_capacity(cap),
            force_residual: Vec::with_capacity(cap),
            spans: Vec::new(),
            pseudo: false,
            polygons: Vec::new(),
            zmp_area_margin: Vec::with_capacity(cap),
            zmp_areas: Vec::new(),
            footprints: Vec::new(),
            footprint_shapes: Vec::new(),
            events: Vec::new(),
            last_loaded: None,
            last_feet: None,
        }
    }

    /// Adds the support polygon of sample `s` (from `polygon`, called only when the loaded
    /// contacts changed since the previous sample).
    pub fn add_support(
        &mut self,
        s: &SampleResult,
        polygon: impl FnOnce() -> Option<crate::support::SupportPolygon>,
    ) {
        if self.last_loaded == Some(s.loaded) || self.polygons.len() >= MAX_POLYGONS {
            return;
        }
        self.last_loaded = Some(s.loaded);
        if let Some(p) = polygon() {
            self.polygons.push(closed_world(&p));
        }
    }

    /// The same collector drawing the footprints of the contacts (sole frame, m; an empty one
    /// for a contact without), see [`PlotData::add_footprints`].
    pub fn with_footprints(mut self, footprints: &[Vec<[f64; 2]>]) -> Self {
        self.footprint_shapes = footprints.to_vec();
        self
    }

    /// Adds the footprints ([`PlotData::with_footprints`], placed by `soles`) of the contacts
    /// loaded in sample `s` when the loaded set changed since the previous sample, skipping a
    /// foot that has not moved since its last drawn footprint.
    pub fn add_footprints(&mut self, s: &SampleResult, soles: &[Option<Pose>]) {
        if self.last_feet == Some(s.loaded) || self.footprints.len() >= MAX_FOOTPRINTS {
            return;
        }
        self.last_feet = Some(s.loaded);
        for (i, foot) in self.footprint_shapes.iter().enumerate() {
            if s.loaded & (1 << i) == 0 || foot.is_empty() {
                continue;
            }
            let Some(sole) = soles.get(i).copied().flatten() else {
                continue;
            };
            let mut v: Vec<[f64; 3]> = foot
                .iter()
                .map(|q| sole * nalgebra::Point3::new(q[0], q[1], 0.0))
                .map(|p| [p.x, p.y, p.z])
                .collect();
            v.push(v[0]);
            let moved = self
                .footprints
                .iter()
                .rev()
                .find(|(c, _)| *c == i)
                .is_none_or(|(_, old)| {
                    old.iter()
                        .zip(&v)
                        .any(|(a, b)| (a[0] - b[0]).hypot(a[1] - b[1]) > FOOTPRINT_MOVED)
                });
            if moved {
                self.footprints.push((i, v));
            }
        }
    }

    /// Adds the ZMP support area of sample `s` of a trial of `samples` samples when it is due
    /// (see [`ZMP_AREA_INSTANTS`]; `area` is called only then, and only for a sample whose
    /// ZMP area margin was computed).
    pub fn add_zmp_area(
        &mut self,
        s: &SampleResult,
        samples: usize,
        area: impl FnOnce() -> Option<crate::support::SupportPolygon>,
    ) {
        let k = self.zmp_areas.len();
        if k >= ZMP_AREA_INSTANTS || s.zmp_area_margin.is_err() {
            return;
        }
        let due = samples.saturating_mul(k + 1) / (ZMP_AREA_INSTANTS + 1);
        if s.index < due {
            return;
        }
        if let Some(p) = area() {
            self.zmp_areas.push((s.time, closed_world(&p)));
        }
    }

    /// Adds a sample (kept when its index is a multiple of the stride; phases always).
    pub fn add(&mut self, s: &SampleResult, contacts: &[ContactResult]) {
        let full = self.spans.len() >= MAX_PHASE_SPANS;
        match self.spans.last_mut() {
            Some(last) if last.2 == s.phase || full => last.1 = s.time,
            Some(last) => {
                last.1 = s.time; // a span lasts until the next one starts
                self.spans.push((s.time, s.time, s.phase));
            }
            None => self.spans.push((s.time, s.time, s.phase)),
        }
        if s.honda.is_ok() {
            self.pseudo = true;
        }
        if s.index % self.stride != 0 {
            return;
        }
        let p = |q: &nalgebra::Point3<f64>| Some([q.x, q.y, q.z]);
        self.time.push(s.time);
        self.cop.push(s.cop.as_ref().ok().and_then(|c| p(&c.point)));
        self.zmp.push(s.zmp.as_ref().ok().and_then(p));
        self.honda
            .push(s.honda.as_ref().ok().and_then(|h| p(&h.point)));
        self.dcm.push(s.dcm.as_ref().ok().and_then(p));
        for (series, c) in self.contact_cops.iter_mut().zip(contacts) {
            series.push(c.cop.as_ref().ok().and_then(p));
        }
        self.distance
            .push(s.agreement.as_ref().ok().map(|a| a.distance));
        self.force_residual
            .push(s.agreement.as_ref().ok().map(|a| a.force_residual.norm()));
        self.zmp_area_margin.push(s.zmp_area_margin.ok());
    }
}

/// Errors drawing or writing a plot.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// The drawing library failed.
    #[error("{file}: drawing failed: {message}")]
    Draw {
        /// The output file.
        file: String,
        /// What plotters said.
        message: String,
    },
    /// Writing the file failed.
    #[error("{file}: {error}")]
    Io {
        /// The output file.
        file: String,
        /// The error.
        error: std::io::Error,
    },
}

type DrawResult = Result<(), String>;

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// Runs of consecutive defined points, for lines with gaps where a quantity is undefined.
fn runs<'a, T: Copy + 'a>(
    time: &'a [f64],
    values: &'a [Option<T>],
) -> impl Iterator<Item = Vec<(f64, T)>> + 'a {
    let mut i = 0;
    std::iter::from_fn(move || {
        while i < values.len() && values[i].is_none() {
            i += 1;
        }
        if i >= values.len() {
            return None;
        }
        let mut run = Vec::new();
        while i < values.len() {
            match values[i] {
                Some(v) => run.push((time[i], v)),
                None => break,
            }
            i += 1;
        }
        Some(run)
    })
}

fn range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let mut r: Option<(f64, f64)> = None;
    for v in values.filter(|v| v.is_finite()) {
        r = Some(match r {
            None => (v, v),
            Some((a, b)) => (a.min(v), b.max(v)),
        });
    }
    r
}

fn padded((a, b): (f64, f64), min_span: f64) -> (f64, f64) {
    let span = (b - a).max(min_span);
    let mid = 0.5 * (a + b);
    (mid - 0.55 * span, mid + 0.55 * span)
}

/// A colour of [`COLORS`] / [`FOOT_COLORS`] (one per quantity across the report and figures).
fn hex(code: &str) -> RGBColor {
    let n = u32::from_str_radix(code.trim_start_matches('#'), 16).unwrap_or(0);
    RGBColor((n >> 16) as u8, (n >> 8) as u8, n as u8)
}

fn color(key: &str) -> RGBColor {
    COLORS
        .iter()
        .find(|(k, _)| *k == key)
        .map_or(BLACK, |(_, c)| hex(c))
}

fn foot_color(i: usize) -> RGBColor {
    hex(FOOT_COLORS[i % FOOT_COLORS.len()])
}

const DOUBLE: RGBColor = RGBColor(255, 200, 120);
const FLIGHT: RGBColor = RGBColor(190, 190, 255);

/// An axis tick label: at most three decimals, no trailing zeros, never "-0".
fn tick(v: &f64) -> String {
    let s = super::readable::fixed(*v, 3);
    if s.contains('.') {
        let t = s.trim_end_matches('0').trim_end_matches('.');
        if t == "-0" {
            "0".into()
        } else {
            t.to_owned()
        }
    } else {
        s
    }
}

/// How a legend entry is drawn.
#[derive(Clone, Copy)]
enum Key {
    /// A line of this colour and width.
    Line(RGBColor, u32),
    /// A filled box (with its outline colour).
    Fill(RGBAColor, RGBColor),
    /// A dot.
    Dot(RGBColor),
}

/// Draws a legend into its own area (outside the data): entries in rows, wrapping.
fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    items: &[(String, Key)],
    size: u32,
    vertical: bool,
) -> DrawResult {
    let (w, _) = area.dim_in_pixel();
    let (mut x, mut y) = (8i32, 6i32);
    let row = size as i32 + 8;
    let font = (FAMILY, size).into_font().color(&BLACK);
    for (label, key) in items {
        let text_w = (label.chars().count() as f64 * size as f64 * 0.55) as i32;
        let entry_w = 28 + text_w + 18;
        if !vertical && x > 8 && x + entry_w > w as i32 {
            x = 8;
            y += row;
        }
        let cy = y + size as i32 / 2;
        match key {
            Key::Line(c, width) => area
                .draw(&PathElement::new(
                    vec![(x, cy), (x + 22, cy)],
                    c.stroke_width(*width),
                ))
                .map_err(err)?,
            Key::Fill(fill, stroke) => {
                area.draw(&Rectangle::new(
                    [(x, cy - 6), (x + 22, cy + 6)],
                    fill.filled(),
                ))
                .map_err(err)?;
                area.draw(&Rectangle::new(
                    [(x, cy - 6), (x + 22, cy + 6)],
                    stroke.stroke_width(1),
                ))
                .map_err(err)?
            }
            Key::Dot(c) => area
                .draw(&Circle::new((x + 11, cy), 3, c.filled()))
                .map_err(err)?,
        }
        area.draw(&Text::new(label.clone(), (x + 28, y), font.clone()))
            .map_err(err)?;
        if vertical {
            y += row;
        } else {
            x += entry_w;
        }
    }
    Ok(())
}

fn top_view<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, d: &PlotData) -> DrawResult {
    root.fill(&WHITE).map_err(err)?;
    let (w, _) = root.dim_in_pixel();
    let (plot_area, legend_area) = root.split_horizontally(w.saturating_sub(250));
    let all = d
        .cop
        .iter()
        .chain(&d.zmp)
        .chain(&d.honda)
        .chain(&d.dcm)
        .chain(d.contact_cops.iter().flatten())
        .flatten()
        .chain(d.polygons.iter().flatten())
        .chain(d.footprints.iter().flat_map(|f| &f.1))
        .chain(d.zmp_areas.iter().flat_map(|a| &a.1));
    let xr = range(all.clone().map(|p| p[0])).unwrap_or((-0.5, 0.5));
    let yr = range(all.map(|p| p[1])).unwrap_or((-0.5, 0.5));
    // One scale on both axes (the plot is square).
    let span = (xr.1 - xr.0).max(yr.1 - yr.0).max(0.05);
    let (x0, x1) = padded(
        ((xr.0 + xr.1 - span) / 2.0, (xr.0 + xr.1 + span) / 2.0),
        span,
    );
    let (y0, y1) = padded(
        ((yr.0 + yr.1 - span) / 2.0, (yr.0 + yr.1 + span) / 2.0),
        span,
    );
    let cop_label = if d.pseudo {
        "CoP / pseudo-CoP-ZMP"
    } else {
        "CoP"
    };
    let title = if d.pseudo {
        "Top view: CoP / pseudo-CoP-ZMP, ZMP, Honda virtual ZMP"
    } else {
        "Top view: CoP and ZMP"
    };
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(title, (FAMILY, 18))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("x (m, world)")
        .y_desc("y (m, world)")
        .label_style((FAMILY, 13))
        .light_line_style(WHITE)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .draw()
        .map_err(err)?;
    let xy = |p: [f64; 3]| (p[0], p[1]);
    let mut items: Vec<(String, Key)> = Vec::new();
    let mut seen_feet = vec![false; d.contact_names.len()];
    for (i, foot) in &d.footprints {
        let c = foot_color(*i);
        let pts: Vec<(f64, f64)> = foot.iter().map(|p| xy(*p)).collect();
        chart
            .draw_series(std::iter::once(Polygon::new(
                pts.clone(),
                c.mix(0.35).filled(),
            )))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(PathElement::new(pts, c.stroke_width(1))))
            .map_err(err)?;
        if let Some(seen) = seen_feet.get_mut(*i) {
            if !*seen {
                *seen = true;
                items.push((
                    format!("{} footprint (loaded)", d.contact_names[*i]),
                    Key::Fill(c.mix(0.35), c),
                ));
            }
        }
    }
    let support = color("support");
    for poly in &d.polygons {
        chart
            .draw_series(std::iter::once(PathElement::new(
                poly.iter().map(|p| xy(*p)).collect::<Vec<_>>(),
                support.mix(0.6).stroke_width(1),
            )))
            .map_err(err)?;
    }
    if !d.polygons.is_empty() {
        items.push(("support polygons".into(), Key::Line(support, 1)));
    }
    let area_color = color("zmp_area");
    for (time, poly) in &d.zmp_areas {
        chart
            .draw_series(std::iter::once(PathElement::new(
                poly.iter().map(|p| xy(*p)).collect::<Vec<_>>(),
                area_color.stroke_width(2),
            )))
            .map_err(err)?;
        items.push((
            format!("ZMP support area at t = {time:.2} s"),
            Key::Line(area_color, 2),
        ));
    }
    let contact = color("contact_cop");
    for series in &d.contact_cops {
        let pts: Vec<(f64, f64)> = series.iter().flatten().map(|p| xy(*p)).collect();
        chart
            .draw_series(pts.iter().map(|p| Pixel::new(*p, contact)))
            .map_err(err)?;
    }
    if d.contact_cops.iter().flatten().any(Option::is_some) {
        items.push(("each contact's CoP".into(), Key::Dot(contact)));
    }
    // Thin paths; the ZMP drawn over the CoP so that both show where they coincide.
    let mut line = |values: &[P3], color: RGBColor, width: u32| -> Result<bool, String> {
        let mut any = false;
        for run in runs(&d.time, values) {
            chart
                .draw_series(LineSeries::new(
                    run.into_iter().map(|(_, p)| xy(p)),
                    color.stroke_width(width),
                ))
                .map_err(err)?;
            any = true;
        }
        Ok(any)
    };
    if line(&d.cop, color("cop"), 2)? {
        items.push((cop_label.into(), Key::Line(color("cop"), 2)));
    }
    if line(&d.zmp, color("zmp"), 1)? {
        items.push(("ZMP (model)".into(), Key::Line(color("zmp"), 1)));
    }
    if line(&d.honda, color("honda"), 1)? {
        items.push(("Honda virtual ZMP".into(), Key::Line(color("honda"), 1)));
    }
    if line(&d.dcm, color("dcm"), 1)? {
        items.push(("capture point (DCM)".into(), Key::Line(color("dcm"), 1)));
    }
    legend(&legend_area.margin(60, 0, 0, 0), &items, 13, true)?;
    root.present().map_err(err)
}

fn shade<DB: DrawingBackend>(
    chart: &mut ChartContext<
        '_,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    spans: &[(f64, f64, Phase)],
    y0: f64,
    y1: f64,
) -> DrawResult {
    chart
        .draw_series(spans.iter().filter(|s| s.2 != Phase::Single).map(|s| {
            let color = if s.2 == Phase::Double { DOUBLE } else { FLIGHT };
            Rectangle::new([(s.0, y0), (s.1, y1)], color.mix(0.5).filled())
        }))
        .map_err(err)?;
    Ok(())
}

/// Vertical marks at the gait events: foot strikes dark green, foot offs purple.
fn event_marks<DB: DrawingBackend>(
    chart: &mut ChartContext<
        '_,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    events: &[(f64, bool)],
    y0: f64,
    y1: f64,
) -> DrawResult {
    let strike = RGBColor(0, 110, 50);
    let off = RGBColor(120, 40, 140);
    chart
        .draw_series(events.iter().map(|&(t, is_strike)| {
            let c = if is_strike { strike } else { off };
            PathElement::new(vec![(t, y0), (t, y1)], c.stroke_width(1))
        }))
        .map_err(err)?;
    Ok(())
}

fn time_range(d: &PlotData) -> (f64, f64) {
    let t0 = d.spans.first().map_or(0.0, |s| s.0);
    let t1 = d.spans.last().map_or(1.0, |s| s.1);
    if t1 > t0 {
        (t0, t1)
    } else {
        (t0, t0 + 1.0)
    }
}

fn components<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, d: &PlotData) -> DrawResult {
    root.fill(&WHITE).map_err(err)?;
    let (t0, t1) = time_range(d);
    let (legend_area, plots) = root.split_vertically(34);
    let panels = plots.split_evenly((2, 1));
    let lines: [(&Vec<P3>, RGBColor, u32, &str); 3] = [
        (
            &d.cop,
            color("cop"),
            2,
            if d.pseudo {
                "CoP / pseudo-CoP-ZMP"
            } else {
                "CoP"
            },
        ),
        (&d.zmp, color("zmp"), 1, "ZMP (model)"),
        (&d.honda, color("honda"), 1, "Honda virtual ZMP"),
    ];
    for (axis, area) in panels.iter().enumerate() {
        let name = ["x", "y"][axis];
        let values = d
            .cop
            .iter()
            .chain(&d.zmp)
            .chain(&d.honda)
            .flatten()
            .map(|p| 1000.0 * p[axis]);
        let (y0, y1) = padded(range(values).unwrap_or((-500.0, 500.0)), 20.0);
        let mut chart = ChartBuilder::on(area)
            .caption(
                format!("{name} against time (shaded: double support orange, flight blue; lines: foot strike green, foot off purple)"),
                (FAMILY, 16),
            )
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(65)
            .build_cartesian_2d(t0..t1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc(format!("{name} (mm, world)"))
            .label_style((FAMILY, 13))
            .light_line_style(WHITE)
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .draw()
            .map_err(err)?;
        shade(&mut chart, &d.spans, y0, y1)?;
        event_marks(&mut chart, &d.events, y0, y1)?;
        for (values, color, width, _) in lines {
            for run in runs(&d.time, values) {
                chart
                    .draw_series(LineSeries::new(
                        run.into_iter().map(|(t, p)| (t, 1000.0 * p[axis])),
                        color.stroke_width(width),
                    ))
                    .map_err(err)?;
            }
        }
    }
    let mut items: Vec<(String, Key)> = lines
        .iter()
        .filter(|l| l.0.iter().any(Option::is_some))
        .map(|l| (l.3.to_owned(), Key::Line(l.1, l.2)))
        .collect();
    items.extend(phase_keys(d));
    legend(&legend_area, &items, 13, false)?;
    root.present().map_err(err)
}

/// Legend entries of the shaded phases present in the trial.
fn phase_keys(d: &PlotData) -> Vec<(String, Key)> {
    let mut items = Vec::new();
    if d.spans.iter().any(|s| s.2 == Phase::Double) {
        items.push(("double support".into(), Key::Fill(DOUBLE.mix(0.5), DOUBLE)));
    }
    if d.spans.iter().any(|s| s.2 == Phase::Flight) {
        items.push(("flight".into(), Key::Fill(FLIGHT.mix(0.5), FLIGHT)));
    }
    items
}

/// A panel of the residual figure: values, title, axis label, scale to the axis unit, colour.
type Panel<'a> = (&'a [Option<f64>], &'a str, &'a str, f64, RGBColor);

fn residual<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, d: &PlotData) -> DrawResult {
    root.fill(&WHITE).map_err(err)?;
    let (t0, t1) = time_range(d);
    let (legend_area, plots) = root.split_vertically(34);
    let mut series: Vec<Panel<'_>> = vec![
        (
            &d.distance,
            "CoP-ZMP distance |CD|",
            "distance (mm)",
            1000.0,
            color("distance"),
        ),
        (
            &d.force_residual,
            "Newton-Euler force residual |R^c + R^gi|",
            "force (N)",
            1.0,
            color("force_residual"),
        ),
    ];
    if d.zmp_area_margin.iter().any(Option::is_some) {
        series.push((
            &d.zmp_area_margin,
            "ZMP margin to the ZMP support area (> 0 inside)",
            "margin (mm)",
            1000.0,
            color("zmp_area"),
        ));
    }
    let panels = plots.split_evenly((series.len(), 1));
    for (area, (values, title, unit, scale, color)) in panels.iter().zip(series) {
        let (lo, hi) = range(values.iter().flatten().map(|v| scale * v)).unwrap_or((0.0, 1.0));
        let y0 = if lo < 0.0 { lo * 1.1 } else { 0.0 };
        let y1 = if hi > 0.0 { hi * 1.1 } else { 1.0 };
        let mut chart = ChartBuilder::on(area)
            .caption(title, (FAMILY, 15))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(75)
            .build_cartesian_2d(t0..t1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc(unit)
            .label_style((FAMILY, 13))
            .light_line_style(WHITE)
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .draw()
            .map_err(err)?;
        shade(&mut chart, &d.spans, y0, y1)?;
        if y0 < 0.0 {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(t0, 0.0), (t1, 0.0)],
                    BLACK.stroke_width(1),
                )))
                .map_err(err)?;
        }
        for run in runs(&d.time, values) {
            chart
                .draw_series(LineSeries::new(
                    run.into_iter().map(|(t, v)| (t, scale * v)),
                    color.stroke_width(1),
                ))
                .map_err(err)?;
        }
    }
    legend(&legend_area, &phase_keys(d), 13, false)?;
    root.present().map_err(err)
}

const SIZES: [(u32, u32); 3] = [(1000, 760), (1000, 720), (1000, 820)];

fn draw_one<DB: DrawingBackend>(
    stem: &str,
    root: &DrawingArea<DB, Shift>,
    d: &PlotData,
) -> DrawResult {
    match stem {
        "top_view" => top_view(root, d),
        "components" => components(root, d),
        _ => residual(root, d),
    }
}

/// Draws every plot of [`PLOTS`] into `dir` as SVG and PNG (each written to a temporary file and
/// renamed, so a failure leaves no partial plot). Returns the files written.
pub fn write_plots(dir: &Path, d: &PlotData) -> Result<Vec<PathBuf>, PlotError> {
    register_font();
    let mut written = Vec::with_capacity(2 * PLOTS.len());
    for ((stem, _), size) in PLOTS.iter().zip(SIZES) {
        let svg_path = dir.join(format!("{stem}.svg"));
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
            draw_one(stem, &root, d).map_err(|message| PlotError::Draw {
                file: svg_path.display().to_string(),
                message,
            })?;
        }
        crate::io::atomic::write_bytes_atomically(&svg_path, svg.as_bytes()).map_err(|error| {
            PlotError::Io {
                file: svg_path.display().to_string(),
                error,
            }
        })?;
        written.push(svg_path);

        let png_path = dir.join(format!("{stem}.png"));
        // The extension stays `.png`: the encoder picks the format from it.
        let tmp = dir.join(format!(".{stem}.tmp-{}.png", std::process::id()));
        let drawn = {
            let root = BitMapBackend::new(&tmp, size).into_drawing_area();
            draw_one(stem, &root, d)
        };
        if let Err(message) = drawn {
            let _ = std::fs::remove_file(&tmp);
            return Err(PlotError::Draw {
                file: png_path.display().to_string(),
                message,
            });
        }
        std::fs::rename(&tmp, &png_path).map_err(|error| PlotError::Io {
            file: png_path.display().to_string(),
            error,
        })?;
        written.push(png_path);
    }
    Ok(written)
}

//! `report.html`: one self-contained page (no external URL, no linked file) that opens in any
//! browser: the summary in units for reading, the interactive part (a time cursor driving a top
//! view of the feet, support polygon, ZMP support area and the CoP / ZMP points, a readout, and
//! time series with zoom, pan, hover, phases and marked instants) drawn by a small canvas script
//! from the data of a [`Timeline`], and the static figures as inline SVG.

use std::fmt::Write as _;
use std::path::Path;

use super::plots::PLOTS;
use super::readable::{degrees, fixed, mm, newton_metres, newtons, seconds};
use super::summary::Summary;
use super::timeline::Timeline;
use super::Status;

/// Escapes text for HTML.
///
/// ```
/// assert_eq!(copzmp::analysis::report::escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
/// ```
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// Drops an XML prolog and the SVG namespace declaration (implied inside HTML), so the page holds
/// no URL at all.
fn inline_svg(svg: &str) -> String {
    let start = svg.find("<svg").unwrap_or(0);
    svg[start..].replacen(" xmlns=\"http://www.w3.org/2000/svg\"", "", 1)
}

/// The page's stylesheet and script, shipped in `src/analysis/report_page/` (plain canvas code
/// written for copzmp; no charting library, see docs/formats.md, "report.html").
const CSS: &str = include_str!("report_page/report.css");
const JS: &str = include_str!("report_page/report.js");

/// Records script errors and `console.error` calls before anything else runs, for the page's
/// self-test (and writes a failed self-test if the main script never ran).
const ERROR_CATCHER: &str = "window.__copzmpErrors = [];\n\
window.addEventListener('error', function (e) { window.__copzmpErrors.push(String(e.message)); });\n\
(function () { var ce = console.error; console.error = function () { window.__copzmpErrors.push(Array.prototype.join.call(arguments, ' ')); return ce.apply(console, arguments); }; })();\n\
window.addEventListener('load', function () { if (/selftest/.test(location.hash) && !document.getElementById('selftest')) { var p = document.createElement('pre'); p.id = 'selftest'; p.textContent = JSON.stringify({ ok: false, errors: window.__copzmpErrors, note: 'the report script did not finish' }); document.body.appendChild(p); } });\n";

/// Largest SVG figure inlined in the page, bytes: long trials draw figures of several hundred
/// kB (thousands of phase spans) that would dominate the page; the interactive part shows the
/// same data, and the files stay next to the page.
pub const MAX_INLINE_SVG: usize = 500_000;

fn at(value: String, time: f64) -> String {
    format!("{value} at t = {}", seconds(time))
}

/// The rows of the summary table, in units for reading.
fn summary_rows(summary: &Summary) -> Vec<(String, String)> {
    let p = &summary.phases;
    let pct = |n: usize| {
        if summary.samples > 0 {
            format!("{}%", fixed(100.0 * n as f64 / summary.samples as f64, 1))
        } else {
            "—".into()
        }
    };
    let mut rows: Vec<(String, String)> = vec![
        ("samples".into(), summary.samples.to_string()),
        (
            "duration".into(),
            format!(
                "{} at {} Hz",
                seconds(summary.duration),
                fixed(summary.sample_rate, 1)
            ),
        ),
        (
            "single support".into(),
            format!("{} ({})", seconds(p.single.seconds), pct(p.single.samples)),
        ),
        (
            "double support".into(),
            format!(
                "{} ({}, {} intervals)",
                seconds(p.double.seconds),
                pct(p.double.samples),
                p.double_support_intervals
            ),
        ),
        (
            "flight".into(),
            format!("{} ({})", seconds(p.flight.seconds), pct(p.flight.samples)),
        ),
        (
            "max CoP–ZMP distance".into(),
            summary
                .cop_zmp_distance
                .map_or("—".into(), |d| at(mm(d.max), d.time)),
        ),
        (
            "RMS CoP–ZMP distance".into(),
            summary.cop_zmp_distance.map_or("—".into(), |d| mm(d.rms)),
        ),
        (
            "max force residual".into(),
            summary
                .force_residual
                .map_or("—".into(), |d| at(newtons(d.max), d.time)),
        ),
        (
            "max moment residual".into(),
            summary
                .moment_residual
                .map_or("—".into(), |d| at(newton_metres(d.max), d.time)),
        ),
        (
            "max Honda violation angle".into(),
            summary
                .honda_violation_angle
                .map_or("—".into(), |d| at(degrees(d.max), d.time)),
        ),
        (
            "minimum CoP margin to the support polygon".into(),
            summary
                .min_margin
                .map_or("— (no footprints)".into(), |m| at(mm(m.min), m.time)),
        ),
        (
            "minimum ZMP support-area margin".into(),
            summary.min_zmp_area_margin.map_or(
                "— (not computed: --no-zmp-area, or no contact has a friction)".into(),
                |m| at(mm(m.min), m.time),
            ),
        ),
        (
            "minimum capture-point (DCM) margin to the support polygon".into(),
            summary
                .min_dcm_margin
                .map_or("—".into(), |m| at(mm(m.min), m.time)),
        ),
        (
            "minimum capture-point margin to the ZMP support area".into(),
            summary
                .min_dcm_area_margin
                .map_or("—".into(), |m| at(mm(m.min), m.time)),
        ),
    ];
    for c in &summary.contacts {
        rows.push((
            format!("{}: loaded, max normal force", c.name),
            format!(
                "{} ({}), {}",
                c.loaded_samples,
                pct(c.loaded_samples),
                c.max_normal_force.map_or("—".into(), newtons)
            ),
        ));
        if let Some(u) = c.max_friction_usage {
            rows.push((
                format!("{}: max friction usage |f_t|/(μ f_n)", c.name),
                at(fixed(u.max, 3), u.time),
            ));
        }
        if let Some(m) = c.min_cwc_margin {
            rows.push((
                format!("{}: minimum CWC margin", c.name),
                at(fixed(m.min, 4), m.time),
            ));
        }
        if c.slipping_samples > 0 {
            rows.push((
                format!("⚠ {} SLIPPING", c.name),
                format!(
                    "friction usage > 1 in {} samples, first at t = {}",
                    c.slipping_samples,
                    c.first_slip_time.map_or("?".to_owned(), seconds)
                ),
            ));
        }
    }
    for (q, reasons) in &summary.undefined {
        let reasons: Vec<_> = reasons
            .iter()
            .filter(|(k, _)| {
                k.as_str() != Status::NotApplicable.code()
                    && k.as_str() != Status::NotRequested.code()
            })
            .collect();
        if !reasons.is_empty() {
            let r: Vec<String> = reasons.iter().map(|(k, v)| format!("{k}: {v}")).collect();
            rows.push((format!("{q} undefined (samples)"), r.join(", ")));
        }
    }
    rows
}

/// The HTML page of `summary` with the SVG plots read from `dir` (`<stem>.svg` for each of
/// [`PLOTS`]; a plot that cannot be read is named with a note instead) and, with a
/// [`Timeline`], the interactive part: time cursor, top view, readout and time series.
///
/// ```
/// use copzmp::analysis::{report::html, summary::SummaryBuilder};
/// let s = SummaryBuilder::new("demo", "", "demo.toml", &[0.0, 1.0], &[]).finish();
/// let page = html(&s, std::path::Path::new("/nonexistent"), None);
/// assert!(page.contains("top_view.svg") && !page.contains("http://"));
/// ```
pub fn html(summary: &Summary, dir: &Path, timeline: Option<&Timeline>) -> String {
    let mut h = String::new();
    let name = escape(&summary.trial);
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>copzmp analysis: {name}</title>\n<style>\n{CSS}</style>\n<script>\n{ERROR_CATCHER}</script>\n</head>\n<body>\n"
    );
    let _ = writeln!(h, "<h1>copzmp analysis: {name}</h1>");
    if !summary.description.is_empty() {
        let _ = writeln!(h, "<p>{}</p>", escape(&summary.description));
    }
    let _ = writeln!(
        h,
        "<p>Trial file <code>{}</code>. CoP and ZMP after Sardain &amp; Bessonnet (2004): the CoP \
         from the contact wrenches (eq. 13), the pseudo-CoP-ZMP when the feet are on two planes \
         (eqs. 25–35), Honda's virtual ZMP beside it (eqs. 23–24), the model ZMP on the same plane \
         (eq. 20). Lengths in mm, angles in degrees, forces in N; <code>summary.json</code> and \
         <code>timeseries.csv</code> hold the same in SI units.</p>",
        escape(&summary.trial_file)
    );
    h.push_str("<h2>Summary</h2>\n<table id=\"summary\">\n");
    for (k, v) in summary_rows(summary) {
        let _ = writeln!(
            h,
            "<tr><th>{}</th><td class=\"num\">{}</td></tr>",
            escape(&k),
            escape(&v)
        );
    }
    h.push_str("</table>\n");
    h.push_str(&events_table(summary));
    if timeline.is_some() {
        h.push_str(
            "<section id=\"explorer\">\n<h2>Explore the trial</h2>\n\
             <p class=\"hint\">Move the time cursor (slider, arrow keys, Shift+arrow: 10 frames, \
             Space: play/pause). On the time series: wheel to zoom, drag to pan, double-click to \
             reset, click to move the cursor; the marked instants are clickable. Shaded: double \
             support (orange), flight (blue).</p>\n\
             <div class=\"controls\"><button id=\"play\" type=\"button\">Play</button>\
             <input type=\"range\" id=\"cursor\" min=\"0\" max=\"0\" value=\"0\" step=\"1\" aria-label=\"time cursor\">\
             <select id=\"speed\" aria-label=\"playback speed\"><option value=\"0.1\">0.1×</option>\
             <option value=\"0.25\">0.25×</option><option value=\"1\" selected>1×</option>\
             <option value=\"4\">4×</option><option value=\"20\">20×</option></select>\
             <span id=\"time-label\"></span></div>\n\
             <div class=\"explorer\"><div><canvas id=\"top-view\" width=\"560\" height=\"560\"></canvas>\
             <div class=\"legend\" id=\"top-legend\"></div></div>\n\
             <div><table id=\"readout\"></table>\n<h3>Worst instants and events</h3>\
             <div class=\"marks\" id=\"marks\"></div></div></div>\n\
             <p class=\"hint\" id=\"decimation\"></p>\n<div id=\"charts\"></div>\n</section>\n\
             <noscript><p>The interactive part needs JavaScript; the summary and figures do not.</p></noscript>\n",
        );
    }
    h.push_str("<h2>Figures for papers</h2>\n");
    for (stem, title) in PLOTS {
        let _ = writeln!(h, "<figure id=\"{stem}\">");
        match std::fs::read_to_string(dir.join(format!("{stem}.svg"))) {
            Ok(svg) if svg.len() > MAX_INLINE_SVG => {
                let _ = write!(
                    h,
                    "<p>(figure of {} kB, too large to inline: open <code>{stem}.svg</code> or \
                     <code>{stem}.png</code> next to this page)</p>",
                    svg.len() / 1000
                );
            }
            Ok(svg) => h.push_str(&inline_svg(&svg)),
            Err(e) => {
                let _ = write!(h, "<p>(plot not available: {})</p>", escape(&e.to_string()));
            }
        }
        let _ = writeln!(
            h,
            "\n<figcaption>{} — files <code>{stem}.svg</code> and <code>{stem}.png</code></figcaption>\n</figure>",
            escape(title)
        );
    }
    h.push_str(
        "<p>Time series: <code>timeseries.csv</code>; summary: <code>summary.json</code>.</p>\n",
    );
    if let Some(timeline) = timeline {
        // `<` escaped so that no text of the data can close the script element.
        let data = timeline.to_json(summary).replace('<', "\\u003c");
        let _ = write!(
            h,
            "<script type=\"application/json\" id=\"copzmp-data\">{data}</script>\n<script>\n{JS}</script>\n"
        );
    }
    h.push_str("</body>\n</html>\n");
    h
}

/// The gait events of the contacts as an HTML table (empty without events).
///
/// ```
/// use copzmp::analysis::report::events_table;
/// use copzmp::analysis::summary::SummaryBuilder;
/// assert_eq!(events_table(&SummaryBuilder::new("t", "", "t.toml", &[0.0], &[]).finish()), "");
/// ```
pub fn events_table(summary: &Summary) -> String {
    if summary.events.is_empty() {
        return String::new();
    }
    let mut h = String::from(
        "<h2>Gait events</h2>\n<table>\n<tr><th>time (s)</th><th>contact</th><th>event</th><th>normal force (N)</th></tr>\n",
    );
    for e in &summary.events {
        let _ = writeln!(
            h,
            "<tr><td>{:.4}</td><td>{}</td><td>{}</td><td>{:.1}</td></tr>",
            e.time,
            escape(&e.contact),
            e.event.replace('_', " "),
            e.normal_force
        );
    }
    h.push_str("</table>\n");
    h
}

/// Writes `report.html` into `dir` atomically.
pub fn write_report(dir: &Path, summary: &Summary, timeline: &Timeline) -> std::io::Result<()> {
    let page = html(summary, dir, Some(timeline));
    crate::io::atomic::write_bytes_atomically(&dir.join("report.html"), page.as_bytes())
}

//! `report.html`: one self-contained page (no external URL, no linked file) with the summary and
//! every plot embedded as inline SVG, that opens in any browser.

use std::fmt::Write as _;
use std::path::Path;

use super::plots::PLOTS;
use super::summary::Summary;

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

fn opt(v: Option<f64>, digits: usize, unit: &str) -> String {
    match v {
        Some(v) => format!("{v:.digits$} {unit}"),
        None => "—".to_owned(),
    }
}

/// The HTML page of `summary` with the SVG plots read from `dir` (`<stem>.svg` for each of
/// [`PLOTS`]; a plot that cannot be read is named with a note instead).
///
/// ```
/// use copzmp::analysis::{report::html, summary::SummaryBuilder};
/// let s = SummaryBuilder::new("demo", "", "demo.toml", &[0.0, 1.0], &[]).finish();
/// let page = html(&s, std::path::Path::new("/nonexistent"));
/// assert!(page.contains("top_view.svg") && !page.contains("http://"));
/// ```
pub fn html(summary: &Summary, dir: &Path) -> String {
    let mut h = String::new();
    let name = escape(&summary.trial);
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>copzmp analysis: {name}</title>\n<style>\n\
         body {{ font-family: sans-serif; max-width: 1100px; margin: 2em auto; color: #222; }}\n\
         table {{ border-collapse: collapse; margin: 1em 0; }}\n\
         td, th {{ border: 1px solid #bbb; padding: 0.3em 0.7em; text-align: left; }}\n\
         figure {{ margin: 2em 0; }} figure svg {{ max-width: 100%; height: auto; }}\n\
         figcaption {{ font-size: 0.95em; color: #444; }}\n</style>\n</head>\n<body>\n"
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
         (eq. 20).</p>",
        escape(&summary.trial_file)
    );
    let p = &summary.phases;
    let mut rows: Vec<(String, String)> = vec![
        ("samples".into(), summary.samples.to_string()),
        (
            "duration".into(),
            format!("{:.3} s at {:.1} Hz", summary.duration, summary.sample_rate),
        ),
        (
            "single support".into(),
            format!("{:.3} s ({} samples)", p.single.seconds, p.single.samples),
        ),
        (
            "double support".into(),
            format!(
                "{:.3} s ({} samples, {} intervals)",
                p.double.seconds, p.double.samples, p.double_support_intervals
            ),
        ),
        (
            "flight".into(),
            format!("{:.3} s ({} samples)", p.flight.seconds, p.flight.samples),
        ),
        (
            "max CoP–ZMP distance".into(),
            match &summary.cop_zmp_distance {
                Some(d) => format!("{:.4} m at t = {:.3} s", d.max, d.time),
                None => "—".into(),
            },
        ),
        (
            "RMS CoP–ZMP distance".into(),
            opt(summary.cop_zmp_distance.map(|d| d.rms), 4, "m"),
        ),
        (
            "max force residual".into(),
            opt(summary.force_residual.map(|d| d.max), 3, "N"),
        ),
        (
            "max moment residual".into(),
            opt(summary.moment_residual.map(|d| d.max), 3, "N·m"),
        ),
        (
            "max Honda violation angle".into(),
            opt(
                summary.honda_violation_angle.map(|d| d.max.to_degrees()),
                2,
                "°",
            ),
        ),
        (
            "minimum margin".into(),
            match &summary.min_margin {
                Some(m) => format!("{:.4} m at t = {:.3} s", m.min, m.time),
                None => "—".into(),
            },
        ),
        (
            "minimum ZMP support-area margin".into(),
            match &summary.min_zmp_area_margin {
                Some(m) => format!("{:.4} m at t = {:.3} s", m.min, m.time),
                None => "— (not computed: --no-zmp-area, or no contact has a friction)".into(),
            },
        ),
        (
            "minimum capture-point (DCM) margin".into(),
            match &summary.min_dcm_margin {
                Some(m) => format!("{:.4} m at t = {:.3} s", m.min, m.time),
                None => "—".into(),
            },
        ),
        (
            "minimum capture-point margin to the ZMP support area".into(),
            match &summary.min_dcm_area_margin {
                Some(m) => format!("{:.4} m at t = {:.3} s", m.min, m.time),
                None => "—".into(),
            },
        ),
    ];
    for c in &summary.contacts {
        if let Some(u) = c.max_friction_usage {
            rows.push((
                format!("{} max friction usage", c.name),
                format!("{:.3} at t = {:.3} s", u.max, u.time),
            ));
        }
        if let Some(m) = c.min_cwc_margin {
            rows.push((
                format!("{} minimum CWC margin", c.name),
                format!("{:.4} at t = {:.3} s", m.min, m.time),
            ));
        }
        if c.slipping_samples > 0 {
            rows.push((
                format!("⚠ {} SLIPPING", c.name),
                format!(
                    "friction usage > 1 in {} samples, first at t = {:.3} s",
                    c.slipping_samples,
                    c.first_slip_time.unwrap_or(f64::NAN)
                ),
            ));
        }
    }
    for (q, reasons) in &summary.undefined {
        let reasons: Vec<_> = reasons
            .iter()
            .filter(|(k, _)| k.as_str() != "not_requested")
            .collect();
        if !reasons.is_empty() {
            let r: Vec<String> = reasons.iter().map(|(k, v)| format!("{k}: {v}")).collect();
            rows.push((format!("{q} undefined"), r.join(", ")));
        }
    }
    h.push_str("<table>\n");
    for (k, v) in rows {
        let _ = writeln!(h, "<tr><th>{}</th><td>{}</td></tr>", escape(&k), escape(&v));
    }
    h.push_str("</table>\n");
    for (stem, title) in PLOTS {
        let _ = writeln!(h, "<figure id=\"{stem}\">");
        match std::fs::read_to_string(dir.join(format!("{stem}.svg"))) {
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
    h.push_str("<p>Time series: <code>timeseries.csv</code>; summary: <code>summary.json</code>.</p>\n</body>\n</html>\n");
    h
}

/// Writes `report.html` into `dir` atomically.
pub fn write_report(dir: &Path, summary: &Summary) -> std::io::Result<()> {
    let page = html(summary, dir);
    crate::io::atomic::write_bytes_atomically(&dir.join("report.html"), page.as_bytes())
}

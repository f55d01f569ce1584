//! `report.html` in a real browser: headless Chromium (Debian's `chromium`, installed by
//! `.ci/run`) opens the report of the bundled flat trial and of a stair trial and
//! - runs the page's self-test (`#selftest`): no script error and no `console.error`, moving
//!   the cursor (slider, then an arrow key) changes the readout and the top view, the top view
//!   and the first time series are drawn;
//! - takes a screenshot, which must not be blank.
//!
//! Skipped, with a message saying so, when no Chromium is found (`COPZMP_CHROMIUM` names the
//! binary; else `chromium`, `chromium-browser`, `google-chrome` on the `PATH`) — unless
//! `COPZMP_REQUIRE_BROWSER` is set, as `.ci/run` does after installing Debian's `chromium`.

use std::path::{Path, PathBuf};
use std::process::Command;

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn tmp(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("report-browser-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("COPZMP_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    for name in ["chromium", "chromium-browser", "google-chrome"] {
        for dir in std::env::split_paths(&path) {
            let p = dir.join(name);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

/// Runs headless Chromium with the flags of an offline, fresh profile, plus `extra`, on `url`.
/// Returns (stdout, stderr).
fn run_chromium(browser: &Path, profile: &Path, extra: &[&str], url: &str) -> (String, String) {
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--hide-scrollbars",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(extra)
        .arg(url)
        .output()
        .expect("chromium runs");
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn analyze(trial: &Path, out: &Path, extra: &[&str]) {
    let run = Command::new(env!("CARGO_BIN_EXE_copzmp"))
        .arg("analyze")
        .arg(trial)
        .arg("-o")
        .arg(out)
        .args(extra)
        .output()
        .expect("copzmp runs");
    assert!(
        run.status.success(),
        "copzmp analyze failed: {}",
        String::from_utf8_lossy(&run.stderr)
    );
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&")
}

/// Fraction of pixels that are not (near) white, and the number of distinct colours, of a PNG.
fn ink(png_path: &Path) -> (f64, usize) {
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(png_path).unwrap(),
    ));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    let bytes = &buf[..info.buffer_size()];
    let mut inked = 0usize;
    let mut colours = std::collections::HashSet::new();
    let pixels = bytes.len() / channels;
    for px in bytes.chunks(channels) {
        let rgb = if channels >= 3 {
            [px[0], px[1], px[2]]
        } else {
            [px[0]; 3]
        };
        if rgb.iter().any(|c| *c < 235) {
            inked += 1;
        }
        if colours.len() < 10_000 {
            colours.insert(rgb);
        }
    }
    (inked as f64 / pixels.max(1) as f64, colours.len())
}

fn check_report(browser: &Path, trial: &str, extra: &[&str]) {
    let dir = tmp(trial);
    let out = dir.join("out");
    analyze(&examples().join(format!("{trial}.toml")), &out, extra);
    let report = out.join("report.html");
    let url = format!("file://{}", report.display());

    let profile = dir.join("profile-dom");
    std::fs::create_dir_all(&profile).unwrap();
    let (dom, log) = run_chromium(
        browser,
        &profile,
        &[
            "--virtual-time-budget=5000",
            "--window-size=1280,1600",
            "--dump-dom",
        ],
        &format!("{url}#selftest"),
    );
    // The last one: the script's own comment names the element too.
    let start = dom
        .rfind("<pre id=\"selftest\">")
        .unwrap_or_else(|| panic!("{trial}: no self-test result in the page; browser log:\n{log}"));
    let rest = &dom[start + "<pre id=\"selftest\">".len()..];
    let json = unescape(&rest[..rest.find("</pre>").unwrap()]);
    let r: serde_json::Value = serde_json::from_str(&json).unwrap();
    println!("{trial}: self-test {r}");
    assert_eq!(r["errors"], serde_json::json!([]), "{trial}: script errors");
    for line in log.lines().filter(|l| l.contains(":CONSOLE")) {
        assert!(
            !line.contains("Uncaught") && !line.contains("Error"),
            "{trial}: console: {line}"
        );
    }
    for key in ["readout_changed", "top_view_changed", "arrow_moved", "ok"] {
        assert_eq!(r[key], true, "{trial}: {key} in {r}");
    }
    assert!(
        r["charts"].as_u64().unwrap() >= 5,
        "{trial}: charts drawn: {r}"
    );
    assert!(r["top_view_ink"].as_u64().unwrap() > 2000, "{trial}: {r}");

    let profile = dir.join("profile-shot");
    std::fs::create_dir_all(&profile).unwrap();
    let shot = dir.join("screenshot.png");
    let (_, log) = run_chromium(
        browser,
        &profile,
        &[
            "--virtual-time-budget=5000",
            "--window-size=1280,1600",
            &format!("--screenshot={}", shot.display()),
        ],
        &format!("{url}#t=4.2"),
    );
    assert!(
        shot.is_file(),
        "{trial}: no screenshot; browser log:\n{log}"
    );
    let (ink, colours) = ink(&shot);
    println!(
        "{trial}: screenshot {:.1}% inked, {colours} colours",
        100.0 * ink
    );
    assert!(ink > 0.05, "{trial}: screenshot nearly blank ({ink})");
    assert!(colours > 50, "{trial}: screenshot has {colours} colours");
}

#[test]
fn report_runs_in_headless_chromium() {
    let Some(browser) = chromium() else {
        assert!(
            std::env::var_os("COPZMP_REQUIRE_BROWSER").is_none(),
            "COPZMP_REQUIRE_BROWSER is set (.ci/run) but no Chromium was found"
        );
        println!(
            "skipped: no Chromium found (set COPZMP_CHROMIUM or install Debian's `chromium`; .ci/run does)"
        );
        return;
    };
    if !examples().join("flat.toml").is_file() {
        println!("skipped: examples/flat.toml not found");
        return;
    }
    check_report(&browser, "flat", &[]);
    // Two planes (pseudo-CoP-ZMP and Honda's point); without the ZMP support area, which the
    // flat run covers, to keep the test short.
    check_report(&browser, "stair", &["--no-zmp-area"]);
}

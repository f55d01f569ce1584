//! End-to-end tests of `copzmp c3d`: warnings on stderr and in `--info`, one bad plate costing
//! one plate, `--plate-sign`, `--length-unit`, and files without plates. The inputs are the
//! generated regression files of `tests/bad_inputs/c3d` (tools/make_bad_inputs.py).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn copzmp(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_copzmp"))
        .args(args)
        .output()
        .expect("the copzmp binary runs")
}

fn corpus(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/bad_inputs/c3d")
        .join(name)
        .display()
        .to_string()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("copzmp-cli-c3d-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn one_bad_plate_costs_one_plate_with_a_warning() {
    let dir = scratch("bad-plate");
    let out = dir.join("plates.csv");
    let o = copzmp(&[
        "c3d",
        &corpus("second_plate_corrupt_corners.c3d"),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert_eq!(
        err.matches("force plate 2: invalid geometry").count(),
        1,
        "the reason once:\n{err}"
    );
    assert!(err.starts_with("warning: "), "{err}");
    let csv = std::fs::read_to_string(&out).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let status2 = header.iter().position(|h| *h == "fp2.status").unwrap();
    let status1 = header.iter().position(|h| *h == "fp1.status").unwrap();
    let mut loaded = 0;
    for line in csv.lines().skip(1) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells[status2], "invalid_geometry");
        assert!(
            cells[status2 - 10..status2].iter().all(|c| c.is_empty()),
            "{line}"
        );
        loaded += (cells[status1] == "ok") as usize;
    }
    assert!(loaded > 0, "plate 1 is computed");
    // --info lists the plate's status and the warning with its code.
    let o = copzmp(&["c3d", "--info", &corpus("second_plate_corrupt_corners.c3d")]);
    assert!(o.status.success());
    let info = text(&o.stdout);
    assert!(info.contains("fp2: type 2, invalid_geometry"), "{info}");
    assert!(info.contains("plate_unusable: force plate 2"), "{info}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn plate_sign_auto_flips_and_can_be_forced() {
    let file = corpus("plate_stores_action.c3d");
    let auto = copzmp(&["c3d", &file]);
    assert!(auto.status.success());
    assert!(
        text(&auto.stderr).contains("sign is flipped"),
        "{}",
        text(&auto.stderr)
    );
    let reaction = copzmp(&["c3d", &file, "--plate-sign", "reaction"]);
    assert!(reaction.status.success());
    assert!(!text(&reaction.stderr).contains("flipped"));
    let fz = |o: &Output| -> Vec<f64> {
        let t = text(&o.stdout);
        t.lines()
            .skip(1)
            .map(|l| l.split(',').nth(3).unwrap().parse().unwrap())
            .collect()
    };
    let (a, r) = (fz(&auto), fz(&reaction));
    assert_eq!(a.len(), r.len());
    assert!(a.iter().zip(&r).all(|(x, y)| x == &-y));
    assert!(a.iter().any(|v| *v > 100.0), "loaded upward after the flip");
    let bad = copzmp(&["c3d", &file, "--plate-sign", "up"]);
    assert!(!bad.status.success());
    assert!(text(&bad.stderr).contains("expected auto, reaction or action"));
}

#[test]
fn length_unit_is_inferred_and_can_be_forced() {
    let file = corpus("units_absent_mm.c3d");
    let o = copzmp(&["c3d", "--info", &file]);
    let info = text(&o.stdout);
    assert!(info.contains("centre (0.2000, 0.3000, 0.0000) m"), "{info}");
    assert!(info.contains("length_unit_inferred"), "{info}");
    let o = copzmp(&["c3d", "--info", "--length-unit", "m", &file]);
    let info = text(&o.stdout);
    assert!(
        info.contains("centre (200.0000, 300.0000, 0.0000) m"),
        "{info}"
    );
    assert!(!info.contains("length_unit_inferred"), "{info}");
}

#[test]
fn info_describes_a_file_without_plates_and_the_series_refuses_it() {
    let dir = scratch("no-plates");
    // The valid corpus file with FORCE_PLATFORM:USED = 0 (entry: 04 03 "USED" offset type ndims).
    let mut b = std::fs::read(corpus("units_absent_mm.c3d")).unwrap();
    let at = (0..b.len())
        .find(|&i| b[i..].starts_with(b"\x04\x03USED"))
        .unwrap();
    b[at + 10..at + 12].copy_from_slice(&0i16.to_le_bytes());
    let file = dir.join("no_plates.c3d");
    std::fs::write(&file, &b).unwrap();
    let f = file.to_str().unwrap();
    let o = copzmp(&["c3d", "--info", f]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let info = text(&o.stdout);
    for part in [
        "2 points",
        "8 analog channels",
        "0 force plates",
        "0 lab events",
        "warnings",
    ] {
        assert!(info.contains(part), "{part}: {info}");
    }
    let o = copzmp(&["c3d", f]);
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("has no force plate"),
        "{}",
        text(&o.stderr)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_file_whose_only_plate_is_bad_is_a_clear_error() {
    let o = copzmp(&["c3d", &corpus("unsupported_plate_type.c3d")]);
    assert!(!o.status.success());
    let err = text(&o.stderr);
    assert!(
        err.contains("no force plate can be computed: force plate 1: unsupported plate type 9"),
        "{err}"
    );
    let o = copzmp(&["c3d", "--info", &corpus("unsupported_plate_type.c3d")]);
    assert!(o.status.success());
    assert!(text(&o.stdout).contains("fp1: type 9, unsupported_type"));
}

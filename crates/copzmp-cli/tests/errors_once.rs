//! Errors said once (issue 19), as the CLI prints them (the whole chain, anyhow's `{:#}`): every
//! trial, recording and C3D-trial case of the bad-input corpus (`tests/bad_inputs/`) through
//! `copzmp analyze`, and every URDF case through `copzmp zmp`, fails with exit code 2 and a message in
//! which no clause is said twice and no raw control character appears.

use std::path::{Path, PathBuf};
use std::process::Command;

fn corpus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/bad_inputs")
}

/// A clause of `message` (its `: `-separated parts of at least 8 characters) said twice.
fn repeated_clause(message: &str) -> Option<&str> {
    let clauses: Vec<&str> = message
        .split(": ")
        .map(str::trim)
        .filter(|c| c.chars().count() >= 8)
        .collect();
    clauses
        .iter()
        .enumerate()
        .find(|(i, c)| clauses[..*i].contains(c))
        .map(|(_, c)| *c)
}

fn files(sub: &str, ext: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(corpus().join(sub))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == ext))
        .collect();
    v.sort();
    v
}

#[test]
fn cli_messages_say_each_clause_once() {
    let out = std::env::temp_dir().join(format!("copzmp-errors-once-{}", std::process::id()));
    let motion = corpus().join("recording/data/motion.csv");
    let mut runs: Vec<(PathBuf, Vec<String>)> = Vec::new();
    for trial in files("trial", "toml")
        .into_iter()
        .chain(files("recording", "toml"))
        .chain(files("c3d_trial", "c3d"))
        .chain(files("c3d_trial", "toml"))
    {
        let args = vec![
            "analyze".into(),
            "--no-plots".into(),
            trial.display().to_string(),
            "-o".into(),
            out.display().to_string(),
        ];
        runs.push((trial, args));
    }
    for urdf in files("urdf", "urdf") {
        let args = vec![
            "zmp".into(),
            "--model".into(),
            urdf.display().to_string(),
            "--motion".into(),
            motion.display().to_string(),
            "-o".into(),
            out.join("zmp.csv").display().to_string(),
        ];
        runs.push((urdf, args));
    }
    assert!(runs.len() >= 40, "{} cases", runs.len());
    let mut failures = Vec::new();
    for (input, args) in &runs {
        let r = Command::new(env!("CARGO_BIN_EXE_copzmp"))
            .args(args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        let message = err.lines().find(|l| l.starts_with("error: ")).unwrap_or("");
        let name = input.file_name().unwrap().to_string_lossy();
        if r.status.code() != Some(2) || message.is_empty() {
            failures.push(format!("{name}: exit {:?}, stderr {err}", r.status.code()));
            continue;
        }
        if let Some(clause) = repeated_clause(message) {
            failures.push(format!("{name}: `{message}` says `{clause}` twice"));
        }
        if message.chars().any(|c| c.is_control() && c != '\n') {
            failures.push(format!("{name}: {message:?} has raw control characters"));
        }
    }
    let _ = std::fs::remove_dir_all(&out);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

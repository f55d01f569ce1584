//! The floors of the library (ARCHITECTURE.md): a module imports only from floors below it.
//! Parses every `crate::<module>` path in the code (not in comments) of every file under `src/`
//! and fails on one that points to the same floor of another module or to a higher floor.

use std::path::{Path, PathBuf};

/// The floors, bottom up; modules on one floor are siblings and may not import each other.
const FLOORS: [(&str, u8); 8] = [
    ("spatial", 0),
    ("balance", 1),
    ("contact", 2),
    ("support", 2),
    ("model", 3),
    ("algorithms", 4),
    ("io", 5),
    ("analysis", 6),
];

fn floor(module: &str) -> Option<u8> {
    FLOORS.iter().find(|(m, _)| *m == module).map(|(_, f)| *f)
}

/// The top-level modules named by `crate::` paths in `code` (comments removed), with 1-based
/// line numbers. `use crate::{a, b::c}` names `a` and `b`.
fn imports(code: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (n, line) in code.lines().enumerate() {
        let line = line.split("//").next().unwrap_or("");
        let mut rest = line;
        while let Some(i) = rest.find("crate::") {
            rest = &rest[i + "crate::".len()..];
            if let Some(group) = rest.strip_prefix('{') {
                for part in group.split([',', '}']) {
                    let name: String = part
                        .trim()
                        .chars()
                        .take_while(|c| c.is_alphanumeric() || *c == '_')
                        .collect();
                    if !name.is_empty() {
                        out.push((n + 1, name));
                    }
                    if part.contains('}') {
                        break;
                    }
                }
            } else {
                let name: String = rest
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                out.push((n + 1, name));
            }
        }
    }
    out
}

/// Upward or sideways imports of a file of module `own`: `(line, module)`.
fn violations(own: &str, code: &str) -> Vec<(usize, String)> {
    let Some(own_floor) = floor(own) else {
        return Vec::new();
    };
    imports(code)
        .into_iter()
        .filter(|(_, m)| m != own && floor(m).is_none_or(|f| f >= own_floor))
        .collect()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn every_import_points_down() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let mut checked = 0;
    let mut bad = Vec::new();
    for file in &files {
        let relative = file.strip_prefix(&src).unwrap();
        let Some(own) = relative.components().next() else {
            continue;
        };
        let own = own.as_os_str().to_string_lossy();
        let own = own.trim_end_matches(".rs");
        if own == "lib" {
            continue; // the crate root declares the modules
        }
        assert!(
            floor(own).is_some(),
            "{}: module `{own}` has no floor in this test's FLOORS (add it, and to ARCHITECTURE.md)",
            relative.display()
        );
        let code = std::fs::read_to_string(file).unwrap();
        for (line, module) in violations(own, &code) {
            bad.push(format!(
                "src/{}:{line}: `{own}` imports `crate::{module}`",
                relative.display()
            ));
        }
        checked += 1;
    }
    assert!(
        checked > 40,
        "only {checked} files found under {}",
        src.display()
    );
    assert!(
        bad.is_empty(),
        "imports from the same or a higher floor (ARCHITECTURE.md):\n{}",
        bad.join("\n")
    );
}

/// The checker itself finds what it must: an upward path, a sibling, a group, and not comments.
#[test]
fn the_checker_sees_upward_sideways_and_grouped_imports() {
    let code = "use crate::spatial::Vec3;\nuse crate::io::table::Table; // upward\n/// [`crate::analysis::Status`]\nuse crate::{balance::cop, support::Point2};\nlet x = crate::model::Model::new();\n";
    let found = violations("contact", code);
    assert_eq!(
        found,
        vec![
            (2, "io".to_owned()),
            (4, "support".to_owned()),
            (5, "model".to_owned())
        ]
    );
    assert!(violations("analysis", code).is_empty());
    assert_eq!(violations("spatial", "use crate::spatial::Vec3;\n"), vec![]);
}

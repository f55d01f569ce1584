#!/usr/bin/env bash
# Minimum supported Rust version: the workspace's `rust-version` (1.89, the floor that the
# dependencies set: nalgebra 0.35, wide and safe_arch declare 1.89).
#
# What is checked:
# 1. no locked dependency declares a rust-version above ours (else `cargo build` on our MSRV
#    would refuse);
# 2. our own code uses no standard-library API newer than the MSRV: clippy's `incompatible_msrv`
#    lint reads `rust-version` (run by `cargo clippy` in .ci/run, warnings as errors);
# 3. the workspace builds with a rustc of exactly that version, when one is installed (a rustup
#    toolchain named after it).
# On this project's machines no such compiler can be had: rustup downloads no toolchain, and
# Debian offers rustc-web 1.85 (too old: wide 1.7 uses `f32::next_down`, stable in 1.86) and 1.96.
# Step 3 then says plainly that it did not run.
set -euo pipefail
cd "$(dirname "$0")/.."
declared="$(sed -n 's/^rust-version = "\(.*\)"/\1/p' Cargo.toml | head -1)"
cargo metadata --format-version 1 --locked | python3 -c '
import json, sys
declared = sys.argv[1]
key = lambda v: tuple(int(x) for x in v.split(".")) + (0,) * (3 - len(v.split(".")))
m = json.load(sys.stdin)
ws = set(m["workspace_members"])
deps = [(key(p["rust_version"]), p["rust_version"], p["name"]) for p in m["packages"]
        if p.get("rust_version") and p["id"] not in ws]
top = max(deps)
print(f"check_msrv: declared rust-version {declared}; highest among the locked dependencies: {top[1]} ({top[2]})")
if top[0] > key(declared):
    print(f"check_msrv: FAILED: {top[2]} needs Rust {top[1]}, above the declared {declared}", file=sys.stderr)
    sys.exit(1)
' "$declared"
if command -v rustup > /dev/null && rustup toolchain list | grep -q "^$declared"; then
  cargo "+$declared" check --workspace --all-targets --locked --target-dir target/msrv
  echo "check_msrv: the workspace builds with rustc $declared"
else
  echo "check_msrv: NOT RUN: the build with rustc $declared itself (no such toolchain on this machine;"
  echo "check_msrv: rustup cannot download one here). Checks 1 and 2 (dependencies, clippy) did run."
fi

#!/usr/bin/env bash
# Minimum supported Rust version (the workspace's `rust-version`) — checked with a compiler no
# newer than it.
#
# The declared MSRV is the floor that the dependencies set (nalgebra 0.35, wide and safe_arch
# declare 1.89). Exactly 1.89 cannot be installed on this project's machines (rustup downloads no
# toolchain; Debian offers rustc-web 1.85 and 1.96), so the check builds the whole workspace with
# Debian's rustc 1.85, older than the MSRV, telling cargo to ignore the dependencies' declared
# versions. Code that compiles on 1.85 compiles on every later release (Rust's stability
# promise), so a pass shows that 1.89 builds everything; clippy's `incompatible_msrv` lint (in
# `cargo clippy`) checks our own code against the declared version's standard library as well.
#
#   bash tools/check_msrv.sh        (installs rustc-web/cargo-web 1.85 with apt-get when missing)
set -euo pipefail
cd "$(dirname "$0")/.."
old=1.85.0
deb="1.85.0+dfsg3-1~deb12u3"
declared="$(sed -n 's/^rust-version = "\(.*\)"/\1/p' Cargo.toml | head -1)"
rustc_old=/usr/bin/rustc
cargo_old=/usr/bin/cargo
if ! "$rustc_old" --version 2>/dev/null | grep -q "^rustc $old"; then
  if command -v apt-get > /dev/null && [ "$(id -u)" = 0 ]; then
    echo "check_msrv: installing Debian's rustc-web $old"
    apt-get update -qq > /dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
      "rustc-web=$deb" "cargo-web=$deb" "libstd-rust-web-dev=$deb" "libstd-rust-web-1.85=$deb" > /dev/null
  fi
fi
if ! "$rustc_old" --version 2>/dev/null | grep -q "^rustc $old"; then
  echo "check_msrv: FAILED: rustc $old is not installed and could not be (needs apt-get as root)" >&2
  exit 1
fi
# The declared MSRV must not be below the compiler checked here, nor below what the locked
# dependencies declare (else `cargo build` on that version would refuse).
if [ "$(printf '%s\n%s\n' "$old" "$declared" | sort -V | head -1)" != "$old" ]; then
  echo "check_msrv: FAILED: rust-version $declared is below the checked compiler $old" >&2
  exit 1
fi
need="$(cargo metadata --format-version 1 --locked 2>/dev/null | python3 -c '
import json, sys
m = json.load(sys.stdin)
ws = set(m["workspace_members"])
vs = [(p["rust_version"], p["name"]) for p in m["packages"] if p.get("rust_version") and p["id"] not in ws]
def key(v): return tuple(int(x) for x in v[0].split("."))
print(max(vs, key=key)[0], max(vs, key=key)[1])
')"
echo "check_msrv: declared rust-version $declared; highest rust-version among the dependencies: $need"
if [ "$(printf '%s\n%s\n' "${need%% *}" "$declared" | sort -V | tail -1)" != "$declared" ]; then
  echo "check_msrv: FAILED: a dependency needs Rust ${need%% *}, above the declared $declared" >&2
  exit 1
fi
PATH=/usr/bin:$PATH RUSTC="$rustc_old" "$cargo_old" check --workspace --all-targets --locked \
  --ignore-rust-version --target-dir target/msrv
echo "check_msrv: the workspace builds with rustc $old (≤ the declared $declared)"

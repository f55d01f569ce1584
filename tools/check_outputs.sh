#!/usr/bin/env bash
# The bundled trials' outputs must not change unnoticed: runs `copzmp analyze` on examples/*.toml
# and compares the SHA-256 of every timeseries.csv, summary.json and summaries.csv with
# tools/expected_outputs.sha256. A deliberate change of the outputs (new column, regenerated
# examples) updates that file in the same commit: `bash tools/check_outputs.sh --update`.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build -p copzmp-cli --locked --quiet
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Relative trial paths: summary.json records the trial file as given.
./target/debug/copzmp analyze examples/*.toml -o "$out" --no-plots >/dev/null
sums=$(cd "$out" && sha256sum */timeseries.csv */summary.json summaries.csv)
if [ "${1:-}" = "--update" ]; then
  echo "$sums" > tools/expected_outputs.sha256
  echo "updated tools/expected_outputs.sha256"
  exit 0
fi
if ! diff <(echo "$sums") tools/expected_outputs.sha256; then
  echo "check_outputs: the bundled trials' outputs changed (lines above: < now, > expected)" >&2
  exit 1
fi
echo "check_outputs: $(echo "$sums" | wc -l) output files of examples/*.toml unchanged"

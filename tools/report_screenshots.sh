#!/usr/bin/env bash
# Screenshots of the report of the three bundled trials, for docs/examples.md (docs/images/):
# `copzmp analyze` each trial, then headless Chromium (Debian's `chromium`) shoots report.html
# with the cursor at a telling instant. Usage: bash tools/report_screenshots.sh [COPZMP_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/copzmp}
browser=${COPZMP_CHROMIUM:-$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)}
if [ -z "$browser" ]; then
  echo "no Chromium found (install Debian's chromium or set COPZMP_CHROMIUM)" >&2
  exit 1
fi
[ -x "$bin" ] || cargo build --release -p copzmp-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The instant shown: single support on the left foot, right foot lifted (3.6–3.9 s held).
for trial in flat stair slope; do
  "$bin" analyze "examples/$trial.toml" -o "$work/$trial" > /dev/null
  profile="$work/profile-$trial"
  mkdir -p "$profile"
  "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" --hide-scrollbars --virtual-time-budget=5000 \
    --window-size=1280,1700 --screenshot="docs/images/report_$trial.png" \
    "file://$work/$trial/report.html#t=4.8" 2> /dev/null
  echo "docs/images/report_$trial.png"
done

#!/usr/bin/env bash
# Builds and tests the Python package from a clean machine: a venv under target/, the pinned test
# dependencies, `pip install ./crates/copzmp-py` (maturin, release build, cargo target dir
# target/py reused between runs), the `copzmp` CLI (the Rust reference of the tests), then pytest.
# Exits non-zero on any failure, and when pytest collects or runs no test.
#
#   tools/test_python.sh [pytest args…]
#   PYTHON=python3.12 tools/test_python.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
PYTHON=${PYTHON:-python3}
VENV=$ROOT/target/pyvenv
# Versions verified together (CPython 3.11, Linux x86_64) when this script was written. scipy: the
# reference of copzmp.lowpass (tests/test_gait.py), 1.17.1 being the last release for CPython 3.11.
PINS=(maturin==1.16.0 numpy==2.4.6 pytest==9.2.0 pandas==3.1.2 pyarrow==26.0.1 scipy==1.17.1
      dask==2026.11.0 distributed==2026.11.0
      mcap==1.6.0 mcap-ros2-support==0.6.0)  # the independent decoder test_mcap.py compares with

if [ ! -x "$VENV/bin/python" ]; then
    "$PYTHON" -m venv "$VENV"
fi
"$VENV/bin/python" -m pip install -q --disable-pip-version-check "${PINS[@]}"

export CARGO_TARGET_DIR=$ROOT/target/py
"$VENV/bin/python" -m pip install -q --disable-pip-version-check --force-reinstall --no-deps ./crates/copzmp-py

# The tests compare with the CLI on the same files.
cargo build -q -p copzmp-cli --target-dir "$ROOT/target"
export COPZMP_CLI=$ROOT/target/debug/copzmp

cd crates/copzmp-py
set +e
"$VENV/bin/python" -m pytest -q -rs "$@" | tee "$ROOT/target/pytest.log"
status=${PIPESTATUS[0]}
set -e
if [ "$status" -eq 5 ]; then
    echo "test_python.sh: pytest collected no tests" >&2
    exit 1
fi
if [ "$status" -ne 0 ]; then
    exit "$status"
fi
if ! grep -Eq '[0-9]+ passed' "$ROOT/target/pytest.log"; then
    echo "test_python.sh: no test passed" >&2
    exit 1
fi

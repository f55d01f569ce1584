"""C3D force plates to arrays against the `copzmp c3d` CLI on the shared sample files."""

import csv
from pathlib import Path

import numpy as np
import pytest

import copzmp
from conftest import SHARED_DATA, run_cli


def c3d_files():
    root = SHARED_DATA / "c3d"
    return sorted(root.glob("*/*.c3d")) if root.exists() else []


@pytest.mark.parametrize("path", c3d_files() or [None])
def test_plates_match_cli(path, cli, tmp_path):
    if path is None:
        pytest.skip(f"skipped: {SHARED_DATA / 'c3d'} not found")
    out = tmp_path / "plates.csv"
    r = run_cli(cli, "c3d", path, "-o", out)
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    col = {h: j for j, h in enumerate(header)}
    d = copzmp.read_c3d_plates(path)
    n, p = d["normal_force"].shape
    assert n == len(rows) and d["force"].shape == (n, p, 3) and d["plate_corners"].shape == (p, 4, 3)
    status = copzmp.status_names(d["cop_status"])
    step = max(1, n // 500)
    for k in range(0, n, step):
        row = rows[k]
        assert float(row[col["time"]]) == pytest.approx(d["time"][k], abs=1e-12)
        for i in range(p):
            pre = f"fp{i + 1}."
            for a, name in enumerate(("fx", "fy", "fz")):
                assert float(row[col[pre + name]]) == d["force"][k, i, a]
            assert row[col[pre + "status"]] == status[k, i]
            if status[k, i] == "ok":
                for a, name in enumerate(("copx", "copy", "copz")):
                    assert float(row[col[pre + name]]) == d["cop"][k, i, a]
            else:
                assert np.isnan(d["cop"][k, i]).all()
        assert row[col["combined.status"]] == copzmp.status_names(d["combined_status"][k])


def test_missing_c3d_is_a_file_error(tmp_path):
    with pytest.raises(copzmp.CopzmpFileError, match="missing.c3d"):
        copzmp.read_c3d_plates(tmp_path / "missing.c3d")
    bad = tmp_path / "bad.c3d"
    bad.write_bytes(b"\x00" * 100)
    with pytest.raises(copzmp.CopzmpFileError):
        copzmp.read_c3d_plates(bad)


BAD_INPUTS = Path(__file__).resolve().parents[3] / "tests" / "bad_inputs" / "c3d"


def test_warnings_and_plate_status_are_returned():
    # tools/make_bad_inputs.py: two plates, the second with corners of 1e10.
    d = copzmp.read_c3d_plates(BAD_INPUTS / "second_plate_corrupt_corners.c3d")
    assert d["plate_status"] == ["ok", "invalid_geometry"]
    codes = [w["code"] for w in d["warnings"]]
    assert "plate_unusable" in codes
    msg = next(w["message"] for w in d["warnings"] if w["code"] == "plate_unusable")
    assert msg.startswith("force plate 2: invalid geometry")
    # The unusable plate's numbers are NaN and its status says why; the good plate is computed.
    assert np.isnan(d["force"][:, 1]).all() and np.isnan(d["cop"][:, 1]).all()
    assert set(copzmp.status_names(d["cop_status"][:, 1])) == {"invalid_geometry"}
    assert (copzmp.status_names(d["cop_status"][:, 0]) == "ok").any()


def test_plate_sign_and_length_unit_options():
    path = BAD_INPUTS / "plate_stores_action.c3d"
    auto = copzmp.read_c3d_plates(path)
    reaction = copzmp.read_c3d_plates(path, plate_sign="reaction")
    assert "plate_sign_flipped" in [w["code"] for w in auto["warnings"]]
    assert np.array_equal(auto["force"], -reaction["force"])
    with pytest.raises(ValueError, match="plate_sign"):
        copzmp.read_c3d_plates(path, plate_sign="up")
    units = BAD_INPUTS / "units_absent_mm.c3d"
    mm = copzmp.read_c3d_plates(units)
    m = copzmp.read_c3d_plates(units, length_unit="m")
    assert np.allclose(m["plate_corners"], mm["plate_corners"] * 1e3)
    assert "length_unit_inferred" in [w["code"] for w in mm["warnings"]]

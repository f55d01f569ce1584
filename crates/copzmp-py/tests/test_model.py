"""URDF model ZMP over a motion (arrays or a DataFrame) against the `copzmp zmp` CLI on the
same files, and the error types."""

import csv

import numpy as np
import pytest

import copzmp
from conftest import EXAMPLES, run_cli

URDF = EXAMPLES / "biped" / "biped.urdf"
MOTION = EXAMPLES / "flat" / "motion.csv"


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def motion_columns():
    header, rows = read_csv(MOTION)
    values = np.array([[float(v) if v else np.nan for v in r] for r in rows])
    return {h: values[:, j] for j, h in enumerate(header)}


def test_model_properties():
    m = copzmp.Model.from_urdf(URDF)
    assert m.floating_base and m.total_mass > 0 and "l_knee" in m.joint_names
    assert not copzmp.Model.from_urdf(URDF, floating_base=False).floating_base


def test_zmp_matches_cli(cli, tmp_path):
    out = tmp_path / "zmp.csv"
    run_cli(cli, "zmp", "--model", URDF, "--motion", MOTION, "-o", out)
    header, rows = read_csv(out)
    col = {h: j for j, h in enumerate(header)}
    model = copzmp.Model.from_urdf(URDF)
    r = model.zmp(motion_columns())
    assert len(rows) == len(r["time"])
    status = copzmp.status_names(r["status"])
    for i, row in enumerate(rows):
        assert status[i] == row[col["status"]]
        assert float(row[col["time"]]) == r["time"][i]
        for k, axis in enumerate("xyz"):
            # The CLI prints shortest round-trip floats: equal to the bit.
            assert float(row[col[f"com.{axis}"]]) == r["com"][i, k]
            if row[col["status"]] == "ok":
                assert float(row[col[f"zmp.{axis}"]]) == r["zmp"][i, k]
            else:
                assert np.isnan(r["zmp"][i, k]) and row[col[f"zmp.{axis}"]] == ""


def test_zmp_from_dataframe_equals_arrays():
    pd = pytest.importorskip("pandas")
    model = copzmp.Model.from_urdf(URDF)
    cols = motion_columns()
    a = model.zmp(cols)
    b = model.zmp(pd.DataFrame(cols))
    np.testing.assert_array_equal(a["zmp"], b["zmp"])
    gi = model.gravito_inertial_wrench(pd.DataFrame(cols))
    z = copzmp.zero_moment_point(gi["wrench"], gi["point"])
    np.testing.assert_allclose(z["point"], a["zmp"], atol=1e-12)


def test_errors_are_python_exceptions_with_the_rust_message(tmp_path):
    with pytest.raises(copzmp.CopzmpFileError, match="nope.urdf"):
        copzmp.Model.from_urdf(tmp_path / "nope.urdf")
    assert issubclass(copzmp.CopzmpFileError, OSError)
    model = copzmp.Model.from_urdf(URDF)
    cols = motion_columns()
    cols["no_such_joint"] = cols["time"]
    with pytest.raises(copzmp.CopzmpError, match="no_such_joint"):
        model.zmp(cols)
    with pytest.raises(ValueError, match="differentiate"):
        model.zmp(motion_columns(), differentiate="savgol:10:3")
    with pytest.raises(ValueError, match="motion"):
        model.zmp([1, 2, 3])


def test_doubtful_inertia_warns_and_strict_refuses(tmp_path):
    urdf = tmp_path / "flat.urdf"
    urdf.write_text(
        '<robot name="r"><link name="a"><inertial><mass value="1"/>'
        '<inertia ixx="3e-6" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>'
        '<visual><material/><geometry><mesh/></geometry></visual></link></robot>'
    )
    m = copzmp.Model.from_urdf(urdf)
    assert len(m.warnings) == 1 and "triangle inequality" in m.warnings[0]
    assert copzmp.Model.from_urdf(URDF).warnings == []
    with pytest.raises(copzmp.CopzmpFileError, match="flat.urdf:1:"):
        copzmp.Model.from_urdf(urdf, strict_inertia=True)


MJCF_DATA = EXAMPLES.parent / "crates" / "copzmp" / "tests" / "data" / "mjcf"


def test_mjcf_model_zmp_is_mujocos_cop():
    """Model.from_mjcf and a motion in MuJoCo's qpos/qvel/qacc columns: the ZMP on the tilted
    floor is the CoP of MuJoCo's contact forces (tools/mujoco_mjcf_reference.py)."""
    import json

    m = copzmp.Model.from_mjcf(MJCF_DATA / "features" / "features.xml")
    assert m.floating_base and "l_knee" in m.joint_names
    ref = json.loads((MJCF_DATA / "features.json").read_text())["tilted"]
    header, rows = read_csv(MJCF_DATA / "features_tilted.csv")
    values = np.array([[float(v) for v in r] for r in rows])
    r = m.zmp({h: values[:, j] for j, h in enumerate(header)}, plane=ref["plane"])
    cop = np.array([s["cop"] for s in ref["samples"]])
    assert np.abs(r["zmp"] - cop).max() < 1e-9
    with pytest.raises(copzmp.CopzmpFileError, match="no_such.xml"):
        copzmp.Model.from_mjcf("no_such.xml")

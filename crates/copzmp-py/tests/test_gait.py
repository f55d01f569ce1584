"""Gait-lab functions: copzmp.lowpass against scipy.signal.filtfilt (pinned in
tools/test_python.sh) and the committed reference file, copzmp.detect_events on a synthetic force
with known instants and against `copzmp c3d --events`, copzmp.write_mot against `copzmp c3d --mot`."""

import csv
import pathlib

import numpy as np
import pytest

import copzmp
from conftest import REPO, SHARED_DATA, run_cli

REFERENCE = REPO / "crates" / "copzmp" / "tests" / "data" / "lowpass" / "scipy_filtfilt.csv"


def winter_design(order, fc, fs):
    """The single-pass cut-off after Winter's correction, as tools/scipy_lowpass_reference.py."""
    c = (2.0 ** 0.5 - 1.0) ** (1.0 / (2 * order))
    return fs / np.pi * np.arctan(np.tan(np.pi * fc / fs) / c)


def test_lowpass_matches_the_committed_scipy_reference():
    rows = [r for r in csv.reader(open(REFERENCE)) if r and not r[0].startswith("#")][1:]
    cases = {}
    for case, order, fc, fs, _k, x, y in rows:
        cases.setdefault(int(case), (int(order), float(fc), float(fs), [], []))
        cases[int(case)][3].append(float(x))
        cases[int(case)][4].append(float(y))
    assert len(cases) == 5
    for order, fc, fs, x, y in cases.values():
        out = copzmp.lowpass(np.array(x), fs, fc, order)
        assert np.max(np.abs(out - np.array(y))) < 1e-9


def test_lowpass_matches_scipy_filtfilt():
    signal = pytest.importorskip("scipy.signal", reason="skipped: scipy not installed")
    rng = np.random.default_rng(3)
    x = np.cumsum(rng.normal(size=(500, 3)), axis=0)
    for order, fc, fs in [(2, 6.0, 100.0), (4, 50.0, 1000.0), (3, 12.0, 250.0)]:
        b, a = signal.butter(order, 2 * winter_design(order, fc, fs) / fs)
        expected = signal.filtfilt(b, a, x, axis=0)
        got = copzmp.lowpass(x, fs, fc, order)
        assert got.shape == x.shape
        assert np.max(np.abs(got - expected)) < 1e-9
    # One column at a time equals the 2-D call.
    assert np.array_equal(copzmp.lowpass(x[:, 1], 100.0, 6.0), copzmp.lowpass(x, 100.0, 6.0)[:, 1])


def test_lowpass_sinusoid_gain_and_errors():
    fs, fc = 200.0, 10.0
    t = np.arange(4000) / fs
    y = copzmp.lowpass(np.sin(2 * np.pi * fc * t), fs, fc)
    # The double pass has 1/sqrt(2) gain at the cut-off, zero phase (interior samples).
    assert np.max(np.abs(y[400:-400] - np.sin(2 * np.pi * fc * t[400:-400]) / np.sqrt(2))) < 1e-6
    with pytest.raises(ValueError, match="Nyquist"):
        copzmp.lowpass(np.zeros(100), 100.0, 60.0)
    with pytest.raises(ValueError, match="too short"):
        copzmp.lowpass(np.zeros(5), 100.0, 6.0)
    with pytest.raises(ValueError, match="not finite"):
        copzmp.lowpass(np.array([0.0] * 20 + [np.nan] + [0.0] * 20), 100.0, 6.0)


def test_detect_events_known_instants():
    fs = 1000.0
    t = np.arange(3000) / fs
    f = np.full_like(t, 37.0)  # unzeroed offset
    ramp = 0.04
    for t0, t1 in [(0.5, 1.1), (1.7, 2.4)]:
        up = (t >= t0) & (t < t0 + ramp)
        f[up] += 700.0 * (t[up] - t0) / ramp
        f[(t >= t0 + ramp) & (t <= t1 - ramp)] += 700.0
        down = (t > t1 - ramp) & (t <= t1)
        f[down] += 700.0 * (t1 - t[down]) / ramp
    d = copzmp.detect_events(t, f)
    assert list(d["event"]) == ["foot_strike", "foot_off", "foot_strike", "foot_off"]
    assert d["baseline"] == 37.0
    level = 20.0 / 700.0 * ramp
    expected = [0.5 + level, 1.1 - level, 1.7 + level, 2.4 - level]
    assert np.max(np.abs(d["time"] - expected)) < 1e-9
    with pytest.raises(ValueError, match="hysteresis"):
        copzmp.detect_events(t, f, on_threshold=10.0, off_threshold=20.0)


def shared(rel):
    p = SHARED_DATA / "c3d" / rel
    if not p.exists():
        pytest.skip(f"skipped: {p} not found")
    return p


def test_detect_events_equals_the_cli(cli, tmp_path):
    path = shared("sample01/Eb015pi.c3d")
    out = tmp_path / "events.csv"
    run_cli(cli, "c3d", path, "--events", out)
    rows = list(csv.DictReader(open(out)))
    d = copzmp.read_c3d_plates(path)
    got = []
    for p in range(d["normal_force"].shape[1]):
        e = copzmp.detect_events(d["time"], d["normal_force"][:, p])
        got += [(t, p + 1, k) for t, k in zip(e["time"], e["event"])]
    got.sort()
    assert len(got) == len(rows) == 4
    for (t, p, k), r in zip(got, rows):
        assert int(r["plate"]) == p and r["event"] == k
        assert abs(float(r["time"]) - t) < 1e-12


def test_write_mot_equals_the_cli_and_opensim_axes(cli, tmp_path):
    path = shared("sample10/TYPE-4a.c3d")
    for axes in (False, True):
        cli_mot = tmp_path / f"cli_{axes}.mot"
        py_mot = tmp_path / f"cli_{axes}.py.mot"
        args = ["c3d", path, "--mot", cli_mot] + (["--opensim-axes"] if axes else [])
        run_cli(cli, *args)
        copzmp.write_mot(py_mot, copzmp.read_c3d_plates(path), opensim_axes=axes)
        a = cli_mot.read_text().splitlines()
        b = py_mot.read_text().splitlines()
        assert a[1:] == b[1:]  # line 0 is the file's own name
    # Arrays of one body: NaN force is written unloaded at the given point.
    t = np.array([0.0, 0.01, 0.02])
    force = np.array([[0, 0, 700.0], [np.nan] * 3, [0, 0, 650.0]])
    point = np.array([[0.1, 0.2, 0.0]] * 3)
    out = tmp_path / "one.mot"
    copzmp.write_mot(out, t, force, point, opensim_axes=True)
    lines = out.read_text().splitlines()
    assert lines[6].split("\t")[:4] == ["time", "1_ground_force_vx", "1_ground_force_vy", "1_ground_force_vz"]
    row = [float(v) for v in lines[8].split("\t")]
    assert row[1:4] == [0.0, 0.0, 0.0] and row[4:7] == [0.1, 0.0, -0.2]
    assert float(lines[7].split("\t")[2]) == 700.0  # y-up: vertical force in vy

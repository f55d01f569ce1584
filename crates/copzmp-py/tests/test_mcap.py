"""read_mcap() on the flat trial's ROS 2 bag: against the independent decoder of the pinned
`mcap` / `mcap-ros2-support` packages (which wrote it), and against the CSV trial's numbers at its
instants; analyze() of the bag trial is covered by test_analyze.py (every examples/*.toml)."""

import csv

import numpy as np
import pytest

import copzmp
from conftest import EXAMPLES

BAG = EXAMPLES / "flat" / "run.mcap"
START_NS = 1_765_000_000_000_000_000


def test_read_mcap_columns():
    d = copzmp.read_mcap(BAG, ["/joint_states", "/odom", "/left_ankle_ft"])
    assert d["start_ns"] == START_NS
    js, odom, ft = d["/joint_states"], d["/odom"], d["/left_ankle_ft"]
    assert js["position"].shape == (3751, 12) and js["velocity"].shape == (3751, 12)
    assert len(js["name"]) == 12 and js["name"][0] == "l_hip_yaw"
    assert js["time"][0] == 0.0 and js["time"][-1] == 7.5
    assert np.all(np.diff(js["stamp_ns"]) == 2_000_000)
    assert odom["position"].shape == (3751, 3) and odom["twist"].shape == (3751, 6)
    assert odom["child_frame_id"] == "pelvis" and odom["frame_id"] == "world"
    # Logged out of order, returned sorted by stamp.
    assert ft["force"].shape == (7501, 3) and np.all(np.diff(ft["stamp_ns"]) == 1_000_000)
    assert ft["frame_id"] == "l_ankle_ft"


def test_read_mcap_equals_the_csv_at_its_instants():
    d = copzmp.read_mcap(BAG, ["/joint_states", "/left_ankle_ft"])
    with open(EXAMPLES / "flat" / "motion.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    js = d["/joint_states"]
    col = {h: j for j, h in enumerate(header)}
    index = {round(t * 1000): i for i, t in enumerate(js["time"])}
    compared = 0
    for row in rows:
        i = index.get(round(float(row[0]) * 1000))
        if i is None or abs(js["time"][i] - float(row[0])) > 1e-12:
            continue
        compared += 1
        for j, name in enumerate(js["name"]):
            assert js["position"][i, j] == float(row[col[name]])
            assert js["velocity"][i, j] == float(row[col[name + ".v"]])
    assert compared == 751
    with open(EXAMPLES / "flat" / "ft.csv", newline="") as f:
        ft_rows = list(csv.reader(f))[1:]
    ft = d["/left_ankle_ft"]
    for row in ft_rows[::50]:
        i = int(round(float(row[0]) * 1000))
        assert ft["force"][i].tolist() == [float(x) for x in row[1:4]]
        assert ft["torque"][i].tolist() == [float(x) for x in row[4:7]]


def test_read_mcap_matches_the_mcap_ros2_decoder():
    reader_mod = pytest.importorskip("mcap.reader", reason="skipped: pip package mcap not installed")
    decoder = pytest.importorskip("mcap_ros2.decoder", reason="skipped: mcap-ros2-support not installed")
    ours = copzmp.read_mcap(BAG, ["/odom", "/right_ankle_ft"])
    theirs = {"/odom": [], "/right_ankle_ft": []}
    with open(BAG, "rb") as f:
        reader = reader_mod.make_reader(f, decoder_factories=[decoder.DecoderFactory()])
        for _, channel, _, msg in reader.iter_decoded_messages(topics=list(theirs)):
            t = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
            if channel.topic == "/odom":
                p, q = msg.pose.pose.position, msg.pose.pose.orientation
                theirs["/odom"].append((t, [p.x, p.y, p.z], [q.w, q.x, q.y, q.z]))
            else:
                w = msg.wrench
                theirs["/right_ankle_ft"].append((t, [w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z]))
    odom = sorted(theirs["/odom"])
    assert ours["/odom"]["stamp_ns"].tolist() == [o[0] for o in odom]
    assert ours["/odom"]["position"].tolist() == [o[1] for o in odom]
    assert ours["/odom"]["orientation"].tolist() == [o[2] for o in odom]
    ft = sorted(theirs["/right_ankle_ft"])
    o = ours["/right_ankle_ft"]
    assert o["stamp_ns"].tolist() == [x[0] for x in ft]
    assert np.hstack([o["force"], o["torque"]]).tolist() == [x[1] for x in ft]


def test_read_mcap_errors_name_the_topic(tmp_path):
    with pytest.raises(copzmp.CopzmpFileError, match="no topic `/nope`"):
        copzmp.read_mcap(BAG, ["/nope"])
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(b"not a bag")
    with pytest.raises(copzmp.CopzmpFileError, match="bad.mcap: not a valid MCAP file"):
        copzmp.read_mcap(bad, ["/joint_states"])

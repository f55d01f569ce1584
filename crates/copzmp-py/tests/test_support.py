"""Support polygon, margin and ZMP support areas against the Rust doc-test numbers
(crates/copzmp/src/support) and closed forms."""

import numpy as np
import pytest

import copzmp


def pose(x=0.0, y=0.0, z=0.0):
    m = np.eye(4)
    m[:3, 3] = [x, y, z]
    return m.tolist()


def test_support_polygon_hull_and_margin():
    feet = [[0, 0, 0], [0.2, 0, 0], [0.2, 0.1, 0], [0, 0.1, 0], [0.1, 0.05, 0], [0.1, 0, 0]]
    poly = copzmp.support_polygon(feet)
    assert len(poly) == 4
    assert abs(poly.area - 0.02) < 1e-15
    assert abs(poly.perimeter - 0.6) < 1e-15
    m = copzmp.support_polygon([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]).margin(
        [[0.5, 0.2, 0.7], [2.0, 0.5, 0.0], [np.nan, 0, 0]]
    )
    assert abs(m["signed_distance"][0] - 0.2) < 1e-15  # inside, 0.2 from the edge y = 0
    assert abs(m["signed_distance"][1] + 1.0) < 1e-15  # outside, 1 m from x = 1
    assert np.abs(m["closest_point"][1] - [1.0, 0.5, 0.0]).max() < 1e-15
    assert copzmp.status_names(m["status"]).tolist() == ["ok", "ok", "non_finite"]


def test_support_polygon_errors():
    with pytest.raises(ValueError, match="points"):
        copzmp.support_polygon(np.zeros((65, 3)))  # more than MAX_POLYGON_VERTICES


def test_contact_surfaces_and_zmp_areas():
    l = copzmp.ContactSurface.rectangle(pose(0, 0.1), 0.1, 0.05, 10.0)
    r = copzmp.ContactSurface.rectangle(pose(0, -0.1), 0.1, 0.05, 10.0)
    hull = copzmp.support_polygon_of_contacts([l, r])
    assert abs(hull.area - 0.2 * 0.3) < 1e-12
    # High friction, flat floor: the pendular area is the hull of the two soles (within 2 %).
    area = copzmp.zmp_support_area([l, r], com=[0, 0, 0.8])
    assert abs(area.area - 0.06) < 0.06 * 0.02 and area.lp_count > 0 and area.tolerance <= 1e-3
    sole = copzmp.ContactSurface.rectangle(pose(), 0.1, 0.05, 0.1)
    full = copzmp.zmp_support_area([sole])
    assert abs(full.area - 0.02) < 0.02 * 0.02
    sole = copzmp.ContactSurface.rectangle(pose(), 0.1, 0.05, 1.0)
    m = copzmp.zmp_support_margin([sole], [[0, 0, 0.8], [0, 0, -0.5]], [[0.05, 0, 0], [0, 0, 0]])
    assert abs(m["margin"][0] - 0.05) < 2e-3
    assert copzmp.status_names(m["status"]).tolist() == ["ok", "com_not_above_plane"]


def test_contact_surface_rejects_bad_pose():
    bad = np.eye(4)
    bad[0, 0] = 2.0
    with pytest.raises(ValueError, match="world_from_contact: expected a 4×4 rigid transform"):
        copzmp.ContactSurface.rectangle(bad.tolist(), 0.1, 0.05, 0.5)
    with pytest.raises(ValueError):
        copzmp.ContactSurface.rectangle(pose(), -0.1, 0.05, 0.5)


def test_capture_point_is_the_textbook_formula_and_flags_bad_rows():
    com = [[0.1, -0.2, 0.85], [0.0, 0.0, -0.1], [np.nan, 0.0, 1.0]]
    vel = [[0.4, -0.1, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]
    r = copzmp.capture_point(com, vel)
    t = np.sqrt(0.85 / 9.81)
    assert np.abs(r["point"][0] - [0.1 + 0.4 * t, -0.2 - 0.1 * t, 0.0]).max() < 1e-14
    assert abs(r["omega"][0] - 1 / t) < 1e-12
    assert copzmp.status_names(r["status"]).tolist() == ["ok", "com_not_above_plane", "non_finite"]
    assert np.isnan(r["point"][1]).all()


def test_contact_usage_and_cwc_margin():
    sole = copzmp.ContactSurface.rectangle(pose(), 0.1, 0.05, 0.5)
    # 400 N normal; 100 N, then 250 N tangential at the centre; a CoP off the sole; unloaded.
    w = [[100, 0, 400, 0, 0, 0], [0, 250, 400, 0, 0, 0], [0, 0, 400, 0, -0.13 * 400, 0],
         [0, 0, 1, 0, 0, 0]]
    r = copzmp.contact_usage(sole, w)
    assert abs(r["friction_usage"][0] - 0.5) < 1e-12 and r["cwc_margin"][0] > 0
    assert abs(r["friction_usage"][1] - 1.25) < 1e-12 and r["cwc_margin"][1] < 0
    assert r["friction_usage"][2] == 0.0 and r["cwc_margin"][2] < 0
    assert copzmp.status_names(r["status"]).tolist() == ["ok", "ok", "ok", "no_contact"]
    assert copzmp.status_names(r["cwc_status"]).tolist() == ["ok", "ok", "ok", "no_contact"]
    assert np.isnan(r["torsional_usage"][:3]).all()
    tip = copzmp.ContactSurface.polygon(pose(), [[0.0, 0.0]], 0.5)
    r = copzmp.contact_usage(tip, [[10, 0, 400, 0, 0, 0]])
    assert copzmp.status_names(r["cwc_status"]).tolist() == ["degenerate_cwc"]
    assert abs(r["friction_usage"][0] - 0.05) < 1e-12
    soft = copzmp.ContactSurface.rectangle(pose(), 0.1, 0.05, 0.5, torsional_friction=0.02)
    r = copzmp.contact_usage(soft, [[0, 0, 400, 0, 0, 3.0]])
    assert abs(r["torsional_usage"][0] - 3.0 / 8.0) < 1e-12

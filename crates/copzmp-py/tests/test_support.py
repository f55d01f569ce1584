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

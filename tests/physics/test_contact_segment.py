"""The segment contact's figures against geometry and finite differences of direct solves."""

from __future__ import annotations

import math

import pytest

from tubenet_cli.physics.contact.curve import contact_section, contact_state
from tubenet_cli.physics.rods.section import seam_coordinates


@pytest.mark.parametrize("key", [(3000.0, 10.0, 0.0), (3000.0, 1000.0, 0.05)])
def test_segment_ends_lie_on_the_wall_one_contact_length_apart(key):
    c = contact_section(*key, opening=False)
    assert c.kind == "segment" and len(c.contact_xy) == 2
    (x1, y1), (x2, y2) = c.contact_xy
    assert math.hypot(x2 - x1, y2 - y1) == pytest.approx(c.contact_length, rel=1e-9)
    xj, yj = c.junction
    for x, y in c.contact_xy:  # the wall u = e / (2 W) of the seam frame
        u, _ = seam_coordinates(x, y, xj, yj, c.phi)
        assert u == pytest.approx(0.5 * key[2], abs=1e-9)


def test_segment_force_sensitivity_is_the_difference_of_direct_solves():
    """d F_c / d ln P* from the Newton Jacobian against a central difference in ln P*."""
    p, r, e = 3000.0, 10.0, 0.0
    state = contact_state(p, r, e)
    assert state.kind == "segment"
    h = 1e-3
    up, down = (contact_state(p * math.exp(s * h), r, e).force for s in (1, -1))
    assert state.value("force", "logp") == pytest.approx((up - down) / (2 * h), rel=1e-5)
    assert state.value("force") == pytest.approx(state.force, rel=1e-14)

"""A pair whose first contact lies in the last interval of the scan (just below its top).

Reference: the same pair searched over the whole P* range (a different scan grid);
lowering the top of the search to just above that pressure must find the same root,
to just below it must find none.
"""

from __future__ import annotations

import pytest

from tests.factories import MM, make_tubes
from tubenet_cli.network.neighbour_contact import _pair, seam_contacts

SEAM = 1.0 * MM


@pytest.fixture(scope="module")
def pair():
    a, b = make_tubes([15 * MM, 12 * MM], patch_faces=["verso"], patch_b=10e-3)
    return a, b, _pair(a, b, SEAM, True)


@pytest.mark.parametrize("above", [1.0005, 1.02])
def test_contact_in_the_last_scan_interval_is_found(pair, above):
    a, b, full = pair
    assert full.method == "pair" and full.pressure is not None
    top = full.pressure * above  # the root lies between the last two scan points
    found = _pair(a, b, SEAM, True, up_to=top)
    assert found.method == "pair" and found.searched_up_to == top
    assert found.pressure == pytest.approx(full.pressure, rel=1e-6)
    assert found.p_stars == pytest.approx(full.p_stars, rel=1e-6)
    assert found.phis == pytest.approx(full.phis, rel=1e-6)


def test_just_below_the_contact_there_is_none(pair):
    a, b, full = pair
    top = full.pressure * 0.9995
    found = _pair(a, b, SEAM, True, up_to=top)
    assert found.pressure is None and found.searched_up_to == top
    (c,) = seam_contacts((a, b), SEAM, up_to=top)
    assert c.pressure is None and c.searched_up_to == top
    (c,) = seam_contacts((a, b), SEAM, up_to=full.pressure * 1.0005)
    assert c.pressure == pytest.approx(full.pressure, rel=1e-6) and c.seam == 1

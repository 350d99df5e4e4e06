"""``predict_network(contact_up_to=...)`` bounds the pair search of differing neighbours.

Reference: the same pair searched without a bound (first contact at about 1.55 MPa).
"""

from __future__ import annotations

import pytest

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.network.predict import predict_network


def test_the_pair_search_stops_at_contact_up_to():
    tubes = make_tubes([15 * MM, 12 * MM], patch_faces=["verso"], patch_b=10e-3)
    design = make_design(tubes=tubes, pressures=(60e3,))
    (free,) = predict_network(design, opening=False).contacts
    assert free.pressure is not None and free.pressure > 1e6
    (bounded,) = predict_network(design, opening=False, contact_up_to=1e6).contacts
    assert bounded.pressure is None and bounded.searched_up_to == 1e6
    (above,) = predict_network(design, opening=False, contact_up_to=2e6).contacts
    assert above.pressure == pytest.approx(free.pressure, rel=1e-6)
    assert above.searched_up_to == 2e6

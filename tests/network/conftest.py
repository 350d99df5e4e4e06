"""Fixtures shared by the network tests."""

from __future__ import annotations

import pytest

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.surface import tube_meshes


@pytest.fixture(scope="module")
def meshes():
    """The meshes of three tubes (15, 12, 15 mm, a patch on the verso) at 30 kPa, 24
    outline points: what the 3-D view tests draw (a module may define its own)."""
    tubes = make_tubes([15 * MM, 12 * MM, 15 * MM], patch_faces=["verso"], patch_b=10e-3)
    design = make_design(tubes=tubes, pressures=(30e3,))
    state = predict_network(design, contact=False).states[0]
    return tube_meshes(design, state, points=24)

"""Each tube's regime in the prediction is its cross-section's (or "flat" at zero pressure).

Reference: ``cross_section`` of the tube's own P* and r, solved directly for the check,
at pressures that put the tubes of r = 10 in different regimes.
"""

from __future__ import annotations

import pytest

from tests.network.test_predict import p_of, r10_design
from tubenet_cli.network.predict import predict_network
from tubenet_cli.physics import cross_section


@pytest.mark.parametrize("p_star", [0.5, 6.0, 300.0])
def test_the_regime_is_the_cross_sections(p_star):
    design = r10_design(n=3)
    state = predict_network(design, [p_of(p_star)], contact=False).states[0]
    expected = cross_section(p_star, 10.0, direct=True).regime
    assert [t.regime for t in state.tubes] == [expected] * 3


def test_no_pressure_is_flat():
    state = predict_network(r10_design(n=3), [0.0], contact=False).states[0]
    assert [t.regime for t in state.tubes] == ["flat"] * 3

"""Regime names against the boundary-layer definition of the text (Supp. D).

A rod is a string when its boundary layer l = sqrt(pi B / (P W)) is shorter than
W/10. The reference below evaluates that definition on physical values (B+ = 1 mN*m,
B- = B+/r, W = 20 mm) with ``boundary_layer_lengths``, not with the P* threshold.
"""

import pytest

from tubenet_cli.physics import boundary_layer_lengths, cross_section
from tubenet_cli.physics.rods.section import regime

B_PLUS, WIDTH = 1e-3, 0.02


def by_boundary_layers(p_star: float, ratio: float) -> str:
    pressure = p_star * B_PLUS / WIDTH**3
    l_plus, l_minus = boundary_layer_lengths(B_PLUS, B_PLUS / ratio, pressure, WIDTH)
    stiff, soft = l_plus < WIDTH / 10, l_minus < WIDTH / 10
    return "string-string" if stiff and soft else "rod-string" if soft else "rod-rod"


CASES = [
    (p, r)
    for r in (1.0, 3.0, 10.0, 300.0)
    for p in (0.1, 1.0, 5.0, 30.0, 100.0, 300.0, 330.0, 3000.0)
]


@pytest.mark.parametrize(("p_star", "ratio"), CASES)
def test_regime_follows_the_boundary_layer_definition(p_star, ratio):
    assert regime(p_star, ratio) == by_boundary_layers(p_star, ratio)


def test_regime_reported_by_table_and_direct_solves():
    names = set()
    for p_star, ratio in ((30.0, 3.0), (50.0, 10.0), (500.0, 10.0), (2.0, 300.0)):
        expected = by_boundary_layers(p_star, ratio)
        assert cross_section(p_star, ratio).regime == expected
        assert cross_section(p_star, ratio, direct=True).regime == expected
        names.add(expected)
    assert names == {"rod-rod", "rod-string", "string-string"}

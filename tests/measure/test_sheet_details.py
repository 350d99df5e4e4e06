"""measure sheet: the method named, each input's share, and the refusals."""

from __future__ import annotations

import math

import pytest

from tubenet_cli.measure.sheet import (
    bending_length_ratio,
    cantilever_stiffness,
    ribbon_stiffness,
)
from tubenet_cli.measure.values import Measured


def _m(value, sigma):
    return Measured(value, sigma)


def test_each_input_share_is_its_exponent_times_its_relative_error():
    """B = w g c^3: shares (1, 3) sigma/x; B = mu (2 pi f)^2 L^4 / beta^4: (1, 2, 4)."""
    cant = cantilever_stiffness(_m(0.05, 0.001), _m(0.2, 0.004))
    assert cant.method == "cantilever"
    assert cant.details["share_areal_density"] == pytest.approx(0.02, rel=1e-12)
    assert cant.details["share_overhang"] == pytest.approx(3 * 0.02, rel=1e-12)
    assert cant.relative == pytest.approx(math.hypot(0.02, 0.06), rel=1e-12)
    rib = ribbon_stiffness(_m(12.0, 0.12), _m(0.04, 0.0004), _m(0.2, 0.002))
    assert rib.method == "ribbon"
    assert {k: round(v, 12) for k, v in rib.details.items()} == {
        "share_areal_density": 0.01,
        "share_frequency": 0.02,
        "share_length": 0.04,
    }


@pytest.mark.parametrize("value", [0.0, -1.0, math.inf])
def test_a_zero_negative_or_infinite_input_is_refused_by_name(value):
    with pytest.raises(ValueError, match="^overhang must be positive$"):
        cantilever_stiffness(_m(value, 0.001), _m(0.2, 0.004))
    with pytest.raises(ValueError, match="^areal density must be positive$"):
        ribbon_stiffness(_m(12.0, 0.1), _m(0.04, 0.001), _m(value, 0.002))


@pytest.mark.parametrize("angle", [0.0, math.radians(61)])
def test_a_plane_angle_outside_the_model_is_refused(angle):
    with pytest.raises(ValueError, match="between 0 and 60 deg"):
        bending_length_ratio(angle)

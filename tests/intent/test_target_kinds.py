"""Target quantities are a closed set of types, each measured and worded by one table entry."""

from __future__ import annotations

import pytest

from tubenet_cli.design.target_spec import QUANTITIES, RADIAL_QUANTITIES, TargetSpec
from tubenet_cli.design.targets import HelixWanted, resolve_targets
from tubenet_cli.intent.evaluate import MEASURES
from tubenet_cli.intent.radial_targets import CONE_FIGURES


def test_every_quantity_has_exactly_one_way_to_be_measured():
    over_a_run = {"first_contact", "load"}  # the contact search, the load model
    assert set(MEASURES) | over_a_run | set(CONE_FIGURES) == set(QUANTITIES)
    assert not set(MEASURES) & over_a_run and set(CONE_FIGURES) == set(RADIAL_QUANTITIES)
    assert not set(MEASURES) & set(CONE_FIGURES)


def test_wanted_is_typed_per_quantity():
    specs = [
        TargetSpec.model_validate(x)
        for x in (
            {"pressure": "20 kPa", "radius": "30 mm", "tolerance": "1 mm"},
            {
                "pressure": "20 kPa",
                "helix": {"radius": "9 mm", "pitch": "40 mm"},
                "tolerance": "5 %",
            },
            {
                "pressure": "20 kPa",
                "profile": {"points": [[0, 0], [10, 2], [20, 8]]},
                "tolerance": "1 mm",
            },
        )
    ]
    (radius, helix, profile), findings = resolve_targets(specs, [("main", 0.3)])
    assert findings == []
    assert radius.value == pytest.approx(0.03) and isinstance(radius.wanted, float)
    assert helix.helix == HelixWanted(pytest.approx(9e-3), pytest.approx(40e-3))
    assert helix.tolerances == pytest.approx((0.05 * 9e-3, 0.05 * 40e-3))
    assert profile.points[1] == pytest.approx((10e-3, 2e-3))
    for wrong in (lambda: helix.value, lambda: radius.helix, lambda: radius.points):
        with pytest.raises(AssertionError, match="target"):
            wrong()

"""plan_toolpath's refusals read back: file, key path and message of each problem."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest
from shapely.geometry import LineString

from tests.fabrication.test_toolpath import pattern_from_lines
from tests.factories import default_rig
from tubenet_cli.design.errors import DesignError
from tubenet_cli.fabrication.toolpath import plan_toolpath

MM = 1e-3
SOURCE = "designs/some-design.yaml"
LINE = [LineString([(10, 0), (40, 0)])]


def _refusal(pattern, rig):
    with pytest.raises(DesignError) as caught:
        plan_toolpath(pattern, rig, source=SOURCE)
    (problem,) = caught.value.problems
    assert problem.file == SOURCE
    return problem.path, problem.message


def test_empty_pattern_and_non_finite_rig_name_the_rig():
    empty = replace(pattern_from_lines(LINE), seams=())
    expected = ("rig", "the rig settings or the seam pattern are empty or not finite")
    assert _refusal(empty, default_rig()) == expected
    assert _refusal(pattern_from_lines(LINE), default_rig(seam_speed=math.nan)) == expected


def test_travel_height_must_clear_the_sealing_height():
    rig = default_rig(travel_height=1 * MM, seal_height=1 * MM)
    assert _refusal(pattern_from_lines(LINE), rig) == (
        "rig.travel_height",
        "must be above rig.seal_height",
    )
    plan = plan_toolpath(pattern_from_lines(LINE), default_rig(travel_height=1.001 * MM))
    assert max(m.z for m in plan.moves) == pytest.approx(1.001)  # mm, just above 0


def test_park_height_at_the_travel_height_is_allowed_below_it_refused():
    rig = default_rig(travel_height=5 * MM, park_height=5 * MM)
    plan = plan_toolpath(pattern_from_lines(LINE), rig)  # "at or above": equal is fine
    assert plan.settings.park_z == plan.settings.travel_z == 5.0
    low = default_rig(travel_height=5 * MM, park_height=4.999 * MM)
    assert _refusal(pattern_from_lines(LINE), low) == (
        "rig.park_height",
        "must be at or above rig.travel_height",
    )


@pytest.mark.parametrize(
    "change", [{"seam_speed": 0.0}, {"travel_speed": -1.0}, {"plunge_speed": 0.0}, {"passes": 0}]
)
def test_speeds_and_passes(change):
    assert _refusal(pattern_from_lines(LINE), default_rig(**change)) == (
        "rig",
        "speeds must be positive and passes at least 1",
    )


@pytest.mark.filterwarnings("ignore:invalid value encountered:RuntimeWarning")
def test_non_finite_coordinate_names_the_network():
    pattern = pattern_from_lines(LINE)
    broken = replace(pattern, seams=(LineString([(10, 0), (math.inf, 0)]),))
    assert _refusal(broken, default_rig()) == (
        "network",
        "the toolpath has a non-finite coordinate",
    )

"""Lead ramps along the stroke's own first and last segments; stroke numbers on every move.

Reference: the geometry of the stroke (the direction of its first and last segment),
independent of how the planner computes the ramp.
"""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import LineString

from tests.fabrication.test_toolpath import pattern_from_lines
from tests.factories import default_rig
from tubenet_cli.fabrication.settings import ToolSettings
from tubenet_cli.fabrication.strokes import Stroke
from tubenet_cli.fabrication.toolpath import _moves, plan_toolpath

MM = 1e-3


def _unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def test_lead_ramps_follow_a_bent_strokes_first_and_last_segment():
    rig = default_rig(origin=(0.05, 0.05), lead=3 * MM)
    plan = plan_toolpath(pattern_from_lines([LineString([(10, 0), (40, 0), (40, 30)])]), rig)
    moves = plan.moves
    k_in = next(i for i, m in enumerate(moves) if m.kind == "lead_in")
    start = np.array([moves[k_in - 1].x, moves[k_in - 1].y])  # where the ramp begins
    touch = np.array([moves[k_in].x, moves[k_in].y])
    seals = np.array([(m.x, m.y) for m in moves if m.kind == "seal"])
    first = _unit(seals[0] - touch)  # the stroke's first segment, as sealed
    assert np.linalg.norm(touch - start) == pytest.approx(3.0)
    assert _unit(touch - start) == pytest.approx(first, abs=1e-12)
    (out,) = [m for m in moves if m.kind == "lead_out"]
    last = _unit(seals[-1] - seals[-2])
    ramp = np.array([out.x, out.y]) - seals[-1]
    assert np.linalg.norm(ramp) == pytest.approx(3.0)
    assert _unit(ramp) == pytest.approx(last, abs=1e-12)
    assert abs(float(first @ last)) < 1e-12  # a right-angle bend: the two differ


def test_every_move_carries_its_stroke_number():
    lines = [LineString([(10, 0), (40, 0)]), LineString([(10, 20), (40, 20)])]
    plan = plan_toolpath(pattern_from_lines(lines), default_rig(origin=(0.05, 0.05)))
    assert plan.moves[0].stroke == 0
    numbers = [m.stroke for m in plan.moves[1:]]
    assert all(type(n) is int for n in numbers)
    kinds = [(m.kind, m.stroke) for m in plan.moves[1:]]
    per_stroke = ["travel", "plunge", "dwell", "seal", "lift"]
    assert kinds == [(k, 1) for k in per_stroke] + [(k, 2) for k in per_stroke]


def test_a_single_point_stroke_is_touched_without_ramps():
    settings = ToolSettings.from_rig(default_rig(lead=3 * MM))
    moves = _moves([Stroke(path=((5.0, 7.0),), seams=(0,))], settings)
    assert [m.kind for m in moves] == ["lift", "travel", "plunge", "dwell", "lift"]
    assert all((m.x, m.y) == (5.0, 7.0) for m in moves[1:])

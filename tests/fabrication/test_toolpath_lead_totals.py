"""With lead ramps: stroke numbers on every move, and the ramps counted as travel.

Reference: the move list itself (XY distance of each move summed here by kind).
"""

from __future__ import annotations

import math

import pytest
from shapely.geometry import LineString

from tests.fabrication.test_toolpath import pattern_from_lines
from tests.factories import default_rig
from tubenet_cli.fabrication.toolpath import plan_toolpath

MM = 1e-3


def test_ramped_moves_carry_their_stroke_and_count_as_travel():
    lines = [LineString([(10, 0), (40, 0)]), LineString([(10, 20), (40, 20)])]
    plan = plan_toolpath(pattern_from_lines(lines), default_rig(origin=(0.05, 0.05), lead=3 * MM))
    per_stroke = ["travel", "lead_in", "dwell", "seal", "lead_out"]
    kinds = [(m.kind, m.stroke) for m in plan.moves[1:]]
    assert kinds == [(k, 1) for k in per_stroke] + [(k, 2) for k in per_stroke]
    assert all(type(m.stroke) is int for m in plan.moves)
    steps = zip(plan.moves[:-1], plan.moves[1:], strict=True)
    travel = sum(
        math.hypot(b.x - a.x, b.y - a.y)
        for a, b in steps
        if b.kind in ("travel", "lead_in", "lead_out")
    )
    assert plan.travel_length == pytest.approx(travel, rel=1e-12)
    ramps = sum(1 for m in plan.moves if m.kind in ("lead_in", "lead_out"))
    assert ramps == 4 and travel > 4 * 3.0  # four 3 mm ramps, plus the travels

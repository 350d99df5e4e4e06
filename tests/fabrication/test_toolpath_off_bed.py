"""plan_toolpath's own bed check (the moves, leads included) and its default source name.

Reference: the span of the moves computed by hand from the line, the origin, the lead
ramps along the line (a straight stroke: its end tangents are the line's direction) and
the head's start on the zero mark, the design's (0, 0) at the origin. A lone line has no
junction: no overlap.
"""

from __future__ import annotations

import pytest
from shapely.geometry import LineString

from tests.fabrication.test_toolpath import pattern_from_lines
from tests.factories import default_rig
from tubenet_cli.design.errors import DesignError
from tubenet_cli.fabrication.toolpath import plan_toolpath

MM = 1e-3
LINE = [LineString([(10, 0), (40, 0)])]  # mm, design frame


def _problem(rig):
    with pytest.raises(DesignError) as caught:
        plan_toolpath(pattern_from_lines(LINE), rig)
    (problem,) = caught.value.problems
    assert problem.file == "<design>"  # no source given
    return problem


def test_moves_wider_than_the_bed_blame_the_bed_size():
    bed = (55 * MM, 0.75)
    rig = default_rig(origin=(20 * MM, 100 * MM), lead=15 * MM, bed_size=bed)
    problem = _problem(rig)  # x from the lead-in, 20 + 10 - 15, to the lead-out, 20 + 40 + 15
    assert problem.path == "rig.bed_size"
    assert problem.message.startswith(
        "the toolpath (welds, leads and marks) spans x 15.0..75.0 mm, y 100.0..100.0 mm"
    )
    assert "it needs 60.0 x 0.0 mm" in problem.message
    wider = default_rig(origin=(20 * MM, 100 * MM), lead=15 * MM, bed_size=(75 * MM, 0.75))
    assert plan_toolpath(pattern_from_lines(LINE), wider).bounds == pytest.approx(
        (15.0, 100.0, 75.0, 100.0)
    )
    start = default_rig(origin=(-5 * MM, 100 * MM), lead=0.0, bed_size=(40 * MM, 0.75))
    problem = _problem(start)  # the strokes fit (5..35 mm), the zero mark at x -5 does not
    assert problem.path == "rig.origin" and "spans x -5.0..35.0 mm" in problem.message


def test_moves_below_the_bed_corner_blame_the_origin():
    rig = default_rig(origin=(-20 * MM, 100 * MM), lead=15 * MM)
    problem = _problem(rig)  # lead-in from -20 + 10 - 15 = -25, lead-out to -20 + 40 + 15
    assert problem.path == "rig.origin"
    assert problem.message.startswith(
        "the toolpath (welds, leads and marks) spans x -25.0..35.0 mm, y 100.0..100.0 mm"
    )

"""The G-code header and stroke comments say what the file does (read back from the text)."""

from __future__ import annotations

import math
import re
from dataclasses import replace

import pytest

from tests.fabrication.test_gcode_readback import length, read_program
from tests.fabrication.test_rrf_checker import check_rrf
from tests.factories import default_rig, make_design
from tubenet_cli.design.errors import DesignError
from tubenet_cli.fabrication.gcode import fmt, gcode_text
from tubenet_cli.fabrication.seams import seam_pattern
from tubenet_cli.fabrication.toolpath import plan_toolpath

DESIGN = make_design(n=5, rig=default_rig(origin=(0.03, 0.07), passes=2))


def program(design=DESIGN):
    plan = plan_toolpath(seam_pattern(design), design.rig)
    return plan, gcode_text(design, plan)


def test_header_bounds_and_counts_match_the_moves():
    plan, text = program()
    number = r"(-?[\d.]+)"
    found = re.search(
        rf"; welds X{number}\.\.{number} Y{number}\.\.{number} mm \(leads and travel:"
        rf" X{number}\.\.{number} Y{number}\.\.{number}\)",
        text,
    )
    v = list(map(float, found.groups()))
    # the welds: the pattern's welded area placed at the origin (the start is not counted)
    x0, y0, x1, y1 = seam_pattern(DESIGN).welded.bounds
    ox, oy = plan.origin
    assert (v[0], v[2], v[1], v[3]) == pytest.approx((x0 + ox, y0 + oy, x1 + ox, y1 + oy), abs=1e-3)
    assert (v[4], v[6], v[5], v[7]) == pytest.approx(plan.bounds, abs=1e-3)
    assert abs(v[1] - v[3]) > 1.0  # x and y differ
    assert f"; zero mark (the design's 0,0) at X{fmt(ox)} Y{fmt(oy)};" in text
    comments = re.findall(r"^; stroke (\d+)/(\d+): seams [\d,]+, ([\d.]+) mm x (\d+)$", text, re.M)
    assert f"; {len(comments)} strokes," in text and len(comments) == len(plan.strokes)
    strokes, _ = read_program(text, DESIGN.rig.seal_height * 1e3)
    for (_, total, stroke_length, passes), (_, sealed) in zip(
        comments, strokes.values(), strict=True
    ):
        assert int(total) == len(comments) and int(passes) == 2
        # the comment's length is one pass of the sealed path, to 0.1 mm
        assert float(stroke_length) == pytest.approx(length(sealed) / 2, abs=0.051)


def test_a_long_design_name_keeps_every_line_within_rrf_limits():
    design = replace(DESIGN, name="gripper " * 40)
    _, text = program(design)
    assert check_rrf(text, seal_z=0.0) == []
    assert max(len(line) for line in text.splitlines()) <= 255


def test_a_move_below_the_seal_height_is_refused():
    plan, _ = program()
    moves = list(plan.moves)
    k = next(i for i, m in enumerate(moves) if m.kind == "seal")
    moves[k] = moves[k]._replace(z=plan.settings.seal_z - 0.5)
    with pytest.raises(DesignError) as error:
        gcode_text(DESIGN, replace(plan, moves=tuple(moves)))
    (problem,) = error.value.problems
    assert problem.path == "rig.seal_height" and f"move {k} goes below" in problem.message


def test_non_finite_numbers_are_refused_by_name():
    for value in (math.nan, math.inf):
        with pytest.raises(ValueError, match=f"^refusing to write a non-finite number: {value!r}$"):
            fmt(value)

"""The writer's "line N is longer" refusal names the first long line, counted from 1.

Reference: the file written with the normal RRF limit, read back: the first line longer
than a lower limit that is not a comment (the writer cuts header and stroke comments to
the limit itself), numbered as an editor numbers it.
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from tests.fabrication.test_check_gcode import DESIGN, PLAN
from tubenet_cli.design.errors import DesignError
from tubenet_cli.fabrication.gcode import gcode_text
from tubenet_cli.fabrication.rrf_dialect import RRF


@pytest.mark.parametrize("limit", [30, 60])
def test_the_refusal_names_the_first_long_line_from_one(limit):
    lines = gcode_text(DESIGN, PLAN).splitlines()
    first = next(n for n, line in enumerate(lines, 1) if len(line) > limit and line[0] != ";")
    with pytest.raises(DesignError) as caught:
        gcode_text(DESIGN, PLAN, replace(RRF, max_line=limit))
    (problem,) = caught.value.problems
    assert problem.message.startswith(f"G-code line {first} is longer than {limit} characters")

"""The header's sealing length read back against the sealed moves of the file itself."""

from __future__ import annotations

import re

import pytest

from tests.fabrication.test_gcode_readback import length, read_program
from tests.factories import default_rig, make_design
from tubenet_cli.fabrication.gcode import gcode_text
from tubenet_cli.fabrication.seams import seam_pattern
from tubenet_cli.fabrication.toolpath import plan_toolpath


@pytest.mark.parametrize("passes", [1, 2])
def test_header_sealing_length_is_the_sealed_path_to_a_tenth_of_a_mm(passes):
    design = make_design(n=5, rig=default_rig(origin=(0.03, 0.07), passes=passes))
    text = gcode_text(design, plan_toolpath(seam_pattern(design), design.rig))
    (stated,) = re.findall(r"; \d+ strokes, sealing ([\d.]+) mm, travel [\d.]+ mm", text)
    strokes, _ = read_program(text, design.rig.seal_height * 1e3)
    sealed = sum(length(path) for _, path in strokes.values())
    assert float(stated) == pytest.approx(sealed, abs=0.051)
    assert abs(sealed - round(sealed)) > 0.06  # so a whole-mm rounding would show

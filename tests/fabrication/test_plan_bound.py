"""``predict`` skips the toolpath plan only where it cannot add a problem.

``plan_cannot_refuse`` is a sufficient test (``fabrication/plan_bound.py``): where it
says True, ``plan_toolpath`` and ``check_gcode`` must not refuse (checked here by
running them, on the shipped designs and on rigs pushed to the edges: the bed just
fitting the job, long leads, a job off the bed, inconsistent heights, line limits
just above and below the longest line); where the plan refuses, it must say False.
And ``preflight(plan=False)`` gives the problems of the full preflight, always.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from tests.factories import make_design
from tubenet_cli.design import load_design
from tubenet_cli.design.errors import DesignError
from tubenet_cli.design.radial import is_radial_file
from tubenet_cli.fabrication.gcode import check_gcode, gcode_text
from tubenet_cli.fabrication.placement import sealing_extent
from tubenet_cli.fabrication.plan_bound import plan_cannot_refuse
from tubenet_cli.fabrication.preflight import preflight
from tubenet_cli.fabrication.rrf_dialect import RRF
from tubenet_cli.fabrication.seams import seam_pattern
from tubenet_cli.fabrication.settings import ToolSettings
from tubenet_cli.fabrication.toolpath import plan_toolpath

DESIGNS = [
    p
    for p in sorted((Path(__file__).resolve().parents[2] / "designs").glob("*.yaml"))
    if not is_radial_file(str(p))
]


def _refused(design, dialect=RRF) -> bool:
    pattern = seam_pattern(design)
    try:
        check_gcode(design, plan_toolpath(pattern, design.rig, source=design.source), dialect)
    except DesignError:
        return True
    return False


def _sound(design, dialect=RRF) -> bool:
    """The bound's answer, checked against planning; returns the answer."""
    free = plan_cannot_refuse(design, seam_pattern(design), dialect)
    if free:
        assert not _refused(design, dialect)
    return free


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_shipped_designs_skip_the_plan_with_the_same_problems(path):
    design = load_design(path)
    full, quick = preflight(design, text=False), preflight(design, text=False, plan=False)
    assert quick.problems == full.problems
    assert full.plan is not None and quick.plan is None  # really skipped
    assert _sound(design)


def _fitted(design, margin_mm: float):
    """The design on a bed ``margin_mm`` larger than its job, at the automatic origin."""
    settings = ToolSettings.from_rig(design.rig)
    x0, y0, x1, y1 = sealing_extent(seam_pattern(design), settings)
    bed = ((x1 - x0 + margin_mm) / 1e3, (y1 - y0 + margin_mm) / 1e3)
    return replace(design, rig=replace(design.rig, bed_size=bed))


@pytest.mark.parametrize("margin", [0.0, 1e-9, 1e-6, 0.5, 20.0])
@pytest.mark.parametrize("lead", [0.0, 3e-3, 40e-3])
def test_tight_beds_and_long_leads(margin, lead):
    base = make_design(n=4, alpha_deg=10.0)
    design = _fitted(replace(base, rig=replace(base.rig, lead=lead)), margin)
    free = _sound(design)
    assert free or _refused(design)  # on these rigs the bound is exact


def test_a_job_off_the_bed_is_planned():
    base = make_design(n=4)
    design = replace(base, rig=replace(base.rig, origin=(0.79, 0.1)))  # 150 mm tubes at 790 mm
    assert _refused(design) and not plan_cannot_refuse(design, seam_pattern(design), RRF)


def test_inconsistent_heights_are_planned():
    base = make_design(n=3)
    rig = replace(base.rig, travel_height=base.rig.seal_height)
    design = replace(base, rig=rig)
    assert not plan_cannot_refuse(design, seam_pattern(design), RRF)
    with pytest.raises(DesignError):
        plan_toolpath(seam_pattern(design), design.rig)


def test_line_limits_around_the_longest_line():
    design = make_design(n=3)
    text = gcode_text(design, plan_toolpath(seam_pattern(design), design.rig))
    longest = max(len(line) for line in text.splitlines() if not line.startswith(";"))
    answers = {}
    for limit in range(longest - 3, longest + 40):
        answers[limit] = _sound(design, replace(RRF, max_line=limit))
    assert not answers[longest - 1] and _refused(design, replace(RRF, max_line=longest - 1))
    assert answers[longest + 39]  # the bound clears the limit with room to spare

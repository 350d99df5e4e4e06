"""Every fabrication check of a radial design: what ``validate``, ``svg``, ``gcode`` run.

The same checks as a strip's (:mod:`tubenet_cli.fabrication.preflight`) on
the radial seam pattern: rig plausibility, seam crossings and tip spacing,
airtightness (one air region reaching the inlet: every spoke's volume is
fed, no pocket, no passage narrower than ``min_channel``), patches, bed fit
of the whole job, then the toolpath and the G-code (or its check). Key paths
of the strip checks (``network.tubes[k]``) name the spokes.
"""

from __future__ import annotations

import dataclasses

from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.radial import RadialDesign
from tubenet_cli.fabrication import seam_checks
from tubenet_cli.fabrication.airtight import air_problems
from tubenet_cli.fabrication.gcode import check_gcode, gcode_text
from tubenet_cli.fabrication.preflight import Preflight
from tubenet_cli.fabrication.radial_seams import radial_pattern
from tubenet_cli.fabrication.rig_limits import rig_problems
from tubenet_cli.fabrication.toolpath import plan_toolpath

__all__ = ["radial_preflight", "spoke_problem"]


def spoke_problem(problem: Problem) -> Problem:
    """A strip check's problem worded for spokes (``network.tubes[3]`` -> ``network.spokes``)."""
    path = "network.spokes" if problem.path.startswith("network.tubes") else problem.path
    message = problem.message.replace("tubes ", "spokes ").replace("tube ", "spoke ")
    return dataclasses.replace(problem, path=path, message=message)


def radial_preflight(design: RadialDesign, *, text: bool = True) -> Preflight:
    """Run every fabrication check of a radial design (see the module docstring)."""
    strip = design.strip
    pattern = radial_pattern(design)
    problems = rig_problems(strip)
    problems += seam_checks.crossing_problems(strip, pattern)
    problems += seam_checks.spacing_problems(strip, pattern)
    problems += air_problems(strip, pattern)
    problems += seam_checks.patch_problems(strip, pattern)
    problems += seam_checks.bed_problems(strip, pattern)
    plan = program = None
    if not any(p.severity == "error" for p in problems):
        try:
            plan = plan_toolpath(pattern, strip.rig, source=strip.source)
            if text:
                program = gcode_text(strip, plan)
            else:
                check_gcode(strip, plan)
        except DesignError as error:
            problems += error.problems
            plan = program = None
    return Preflight(pattern, plan, program, tuple(spoke_problem(p) for p in problems))

"""Every fabrication check, in one place: what ``validate``, ``svg``, ``gcode`` run.

``preflight(design)`` runs, in order,

1. the rig's plausibility and consistency (``rig_limits``: hard ranges are
   errors, typical ranges warnings; travel height above the seal height,
   park height above the travel height, firmware temperature below the
   board's heater limit);
2. rules on the design's own seams (zero-length extra seams) and the
   plausibility warnings (``plausibility``: a pressure above what heat-sealed
   seams hold, a weld outside every sheet outline);
3. the seam pattern's geometry and airtightness (``airtight.check_pattern``:
   channels, crossings, tip spacing, pockets, narrow passages, bed fit of
   the whole job, leads included);
4. when nothing above is an error, the toolpath plan and the G-code text
   themselves (``plan_toolpath``, ``gcode_text``), whose refusals become
   problems too. Only ``gcode`` needs the text: ``validate``, ``svg`` and
   ``predict`` ask for ``text=False`` and get the writer's refusals from
   ``check_gcode``, which refuses exactly what ``gcode_text`` refuses
   (``tests/fabrication/test_check_gcode.py``) without formatting every move.

So ``validate`` refuses exactly what ``gcode`` refuses: both read the same
result. ``predict`` reports the errors as warnings (:func:`as_warnings`), and skips
step 4 where ``plan_bound.plan_cannot_refuse`` shows it can add no problem
(``plan=False``: the same problems, no plan).

``plan=False`` first runs steps 2 and 3 on the *quick* pattern: the checks that need
no union of the welds on ``bare_pattern`` (seams, patches, marks, the welds' box: their
problems are kept as found), then the others on ``with_welds(..., quick=True)`` (the
welded area merged in another order, the same area; 0.8-1.7 s less at 3000 tubes). When
those find no problem, no piece of air has an area within a factor 2 of the checks'
sliver limit, and the plan cannot refuse (or an error skips it), those are the answers: every decision there is a yes/no answer on the same point
set (in or out, connected or not, on the bed or not), which rounding could change only
at a threshold. Otherwise everything is run again on the exact pattern, so every
message that prints a position or an area of the welds or the air comes from the exact
pattern. ``tests/fabrication/test_quick_preflight.py`` compares both on designs that
trip each check and on every shipped design.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.layout import Design
from tubenet_cli.fabrication import seam_checks
from tubenet_cli.fabrication.airtight import _MIN_AREA, air_problems, check_pattern
from tubenet_cli.fabrication.gcode import check_gcode, gcode_text
from tubenet_cli.fabrication.pattern import SeamPattern
from tubenet_cli.fabrication.plan_bound import plan_cannot_refuse
from tubenet_cli.fabrication.plausibility import pressure_problems, weld_problems
from tubenet_cli.fabrication.rig_limits import rig_problems
from tubenet_cli.fabrication.rrf_dialect import RRF, Dialect
from tubenet_cli.fabrication.seams import bare_pattern, polygons_of, seam_pattern, with_welds
from tubenet_cli.fabrication.toolpath import ToolpathPlan, plan_toolpath

__all__ = ["Preflight", "preflight", "seam_rule_problems", "as_warnings"]


@dataclass(frozen=True)
class Preflight:
    """The result of every fabrication check of one design.

    Attributes:
        pattern: the seam pattern (mm), built whatever the problems.
        plan: the toolpath plan, or None when a check failed.
        gcode: the G-code text, or None when a check failed (or not asked for).
        problems: errors and warnings, not yet located in the file.
    """

    pattern: SeamPattern
    plan: ToolpathPlan | None
    gcode: str | None
    problems: tuple[Problem, ...]

    @property
    def errors(self) -> list[Problem]:
        """The problems that stop fabrication."""
        return [p for p in self.problems if p.severity == "error"]


def seam_rule_problems(design: Design) -> list[Problem]:
    """Extra seams of zero length: the iron would stand on one spot (a burnt dot)."""
    out = []
    for i, (a, b) in enumerate(design.network.extra_seams):
        if a == b:
            out.append(
                Problem(
                    design.source,
                    f"network.extra_seams[{i}]",
                    f"zero-length seam: from and to are both ({a[0] * 1e3:.4g}, {a[1] * 1e3:.4g})"
                    " mm; the hot iron would stand on one spot and burn a hole",
                )
            )
    return out


def preflight(
    design: Design, dialect: Dialect = RRF, *, text: bool = True, plan: bool = True
) -> Preflight:
    """Run every fabrication check of ``design``; see the module docstring.

    With ``text=False`` (``validate``, ``svg``, ``predict``) the G-code is checked
    by :func:`~tubenet_cli.fabrication.gcode.check_gcode` (the writer's refusals,
    exactly) and not rendered: ``Preflight.gcode`` is then None. With ``plan=False``
    (``predict``: the problems only) the plan is skipped where
    :func:`~tubenet_cli.fabrication.plan_bound.plan_cannot_refuse` shows that it
    adds no problem: ``Preflight.plan`` is then None, the problems the same, and
    ``Preflight.pattern`` may be the quick pattern (see the module docstring): not
    for drawing.
    """
    problems = rig_problems(design) + seam_rule_problems(design)
    if plan:
        pattern = seam_pattern(design)
    else:
        bare, buffers = bare_pattern(design)
        quick = _quick(design, dialect, bare, buffers, problems + pressure_problems(design))
        if quick is not None:
            return quick
        pattern = with_welds(bare, buffers)  # = seam_pattern(design)
    problems += pressure_problems(design) + weld_problems(design, pattern)
    problems += check_pattern(design, pattern)
    planned = program = None
    if not any(p.severity == "error" for p in problems) and (
        plan or not plan_cannot_refuse(design, pattern, dialect)
    ):
        try:
            planned = plan_toolpath(pattern, design.rig, source=design.source)
            if text:
                program = gcode_text(design, planned, dialect)
            else:
                check_gcode(design, planned, dialect)
        except DesignError as error:
            problems += error.problems
            planned = program = None
    return Preflight(pattern, planned, program, tuple(problems))


def _quick(
    design: Design, dialect: Dialect, bare: SeamPattern, buffers, problems: list[Problem]
) -> Preflight | None:
    """``preflight(design, plan=False)`` on the quick pattern, or None: run it on the exact one.

    ``problems``: those of the rig, the seam rules and the pressure (no pattern). The checks
    that need no union are run on the bare pattern (the same seams, patches and marks and
    the welds' box: the same answers, messages included, as on the exact pattern); their
    problems are kept, in ``check_pattern``'s order. The checks of the welded area and the
    air must find nothing on the quick pattern (a problem there is written from the exact
    pattern). So a 3000-tube coil off its bed is reported without the exact union.
    """
    width = seam_checks.width_problems(design, bare)
    crossing = seam_checks.crossing_problems(design, bare)
    spacing = seam_checks.spacing_problems(design, bare)
    patch = seam_checks.patch_problems(design, bare)
    bed = seam_checks.bed_problems(design, bare)
    pattern = with_welds(bare, buffers, quick=True)
    if pattern.welded.bounds != bare.welded.bounds:
        return None  # the union moved a vertex (GEOS snapped): the exact pattern decides
    if weld_problems(design, pattern) or air_problems(design, pattern):
        return None  # a problem: its message is written from the exact pattern
    if any(_MIN_AREA / 2 <= p.area <= 2 * _MIN_AREA for p in polygons_of(pattern.air)):
        return None  # a sliver near the limit: the exact pattern decides
    # what preflight adds after the pressure: weld_problems and check_pattern (air: none)
    problems = problems + width + crossing + spacing + patch + bed
    if not any(p.severity == "error" for p in problems) and not plan_cannot_refuse(
        design,
        bare,
        dialect,  # the bare pattern's strokes and extent: already built
    ):
        return None  # the plan would run: on the exact pattern
    return Preflight(pattern, None, None, tuple(problems))


def as_warnings(problems: list[Problem] | tuple[Problem, ...]) -> list[Problem]:
    """The same problems, every one a warning (for ``predict``)."""
    return [dataclasses.replace(p, severity="warning") for p in problems]

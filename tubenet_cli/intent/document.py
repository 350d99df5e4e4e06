"""The output of ``tubenet design``, assembled: the solved design's text, or why there is none.

:func:`solved_document` runs the search (``intent.solve`` for strips,
``intent.radial_targets`` for radial goals), and when every target is met
writes the values into the goal's text under a header comment (each target,
the value achieved, the margin), keeps a relative ``$schema=`` comment pointing
at the same file from the folder it is written to, loads the text back with the
strict loader and keeps it only if the fabrication checks ``validate`` runs pass.
When a target is missed it says why (the nearest achievable value and what
limits it; a target missed with others but met alone contradicts them). The
CLI only prints and writes what it returns. Units: SI inside, mm/kPa in words.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from dataclasses import dataclass

from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.goal import Goal, solved_text
from tubenet_cli.design.layout import Design
from tubenet_cli.intent.evaluate import TargetResult
from tubenet_cli.intent.target_report import (
    header_comment,
    infeasible_problems,
    missed_problems,
    target_rows,
    with_header,
)
from tubenet_cli.notices import TARGET_PULLED_STRAIGHT, Notice, describe

__all__ = ["SolvedDocument", "solved_document", "straight_load_notices", "rebase_schema"]

Say = Callable[[str], None]


@dataclass(frozen=True)
class SolvedDocument:
    """What ``tubenet design`` writes and reports.

    Attributes:
        text: the solved design (YAML text), or None when nothing is to be written.
        problems: the errors that stop it (text None), ending with "no design written"
            where the search ran; else empty.
        warnings: located warnings about a written design (a load target met only by a
            chain pulled straight).
        done: the closing progress line ("all 3 target(s) met; 120 candidates").
        wrote_now: the "wrote FILE" note is printed at once (radial goals) rather than
            once the file is committed.
    """

    text: str | None
    problems: tuple[Problem, ...] = ()
    warnings: tuple[Problem, ...] = ()
    done: str = ""
    wrote_now: bool = False


def _nothing(source: str) -> Problem:
    return Problem(source, "", "no design written")


def _refused(problems: list[Problem]) -> SolvedDocument:
    return SolvedDocument(None, tuple(problems))


def solved_document(goal: Goal, folder: str, name: str, progress: Say) -> SolvedDocument:
    """The solved design of ``goal`` (or the reasons it has none).

    Args:
        goal: the parsed goal (``design.goal.read_goal``).
        folder: the folder the design is written to (for a relative ``$schema``).
        name: what the solved design is called in messages (the output file).
        progress: called with each progress line (targets, search steps).

    Raises:
        physics.SolverError: the cross-section solver failed.
    """
    from tubenet_cli.design.radial_spec import is_radial
    from tubenet_cli.intent.solve import GoalError, solve_goal

    try:
        if is_radial(goal.data):  # network.layout: radial (issue 26)
            return _radial_document(goal, progress)
        progress(f"{len(goal.free)} free parameter(s): " + ", ".join(p.key for p in goal.free))
        solution = solve_goal(goal, progress=progress)
    except (DesignError, GoalError) as error:
        return _refused(error.problems)
    _say_targets(solution.results, progress)
    if not solution.feasible:
        alone = {}
        if len(solution.results) > 1:
            for r in solution.results:
                if not r.ok:
                    progress(f"trying {r.target.name} alone")
                    solo = solve_goal(goal, targets=[r.target.index])
                    alone[r.target.index] = solo.results[0]
        return _refused(infeasible_problems(goal, solution, alone) + [_nothing(goal.source)])
    header = header_comment(solution.results, goal.source, solution.evaluations)
    text = with_header(solved_text(goal, solution.values), header)
    text = rebase_schema(text, goal.source, folder)
    design, errors = _loaded_back(text, name, solution.fabricable)
    if design is None or errors:
        return _refused(errors + [_nothing(goal.source)])
    warnings = tuple(
        Problem(
            goal.source,
            "",
            f"targets[{index}] ({design.targets[index].name}): {describe(notice)}",
            severity="warning",
        )
        for index, notice in straight_load_notices(design)
    )
    done = f"all {len(solution.results)} target(s) met; {solution.evaluations} candidates"
    return SolvedDocument(text, (), warnings, done)


def _say_targets(results: tuple[TargetResult, ...], progress: Say) -> None:
    for row in target_rows(results):
        progress(f"{row[0]}: {row[2]}; achieved {row[3]}, margin {row[4]}")


def _loaded_back(text: str, name: str, checked: bool) -> tuple[Design | None, list[Problem]]:
    """The solved text loaded back (strict loader) and, unless the search ``checked`` it
    already, its fabrication errors, with lines."""
    from tubenet_cli.design.loader import load_design_text, locate_problems
    from tubenet_cli.fabrication.preflight import preflight

    try:
        design, _ = load_design_text(text, name)
    except DesignError as error:  # cannot happen for a candidate that loaded; kept honest
        return None, list(error.problems)
    if checked:
        return design, []
    problems = locate_problems(list(preflight(design, text=False).problems))
    return design, [p for p in problems if p.severity == "error"]


def straight_load_notices(design: Design) -> list[tuple[int, Notice]]:
    """(target index, ``target-pulled-straight`` notice) of each load target met only by a
    chain pulled straight: met by the model, not by the network."""
    from tubenet_cli.mechanics import LoadError, load_network, straight_from

    out = []
    for target in design.targets:
        if target.load is None or target.pressure is None:
            continue
        case, force, direction = target.load
        try:
            result = load_network(design, target.pressure, case, [force], direction=direction)
        except LoadError:
            continue
        if straight_from(result) is not None:
            angle = direction if case == "cantilever" else None
            out.append((target.index, Notice(TARGET_PULLED_STRAIGHT, value=force, angle=angle)))
    return out


def rebase_schema(text: str, goal_file: str, folder: str) -> str:
    """Keep a relative ``$schema=`` comment pointing at the same file from ``folder``
    (where the solved design is written; the current folder for stdout)."""
    match = re.match(r"(# yaml-language-server: \$schema=)(\S+)", text)
    if match is None or "://" in match.group(2) or os.path.isabs(match.group(2)):
        return text
    schema = os.path.join(os.path.dirname(os.path.abspath(goal_file)), match.group(2))
    moved = os.path.relpath(schema, folder)
    return match.group(1) + moved.replace(os.sep, "/") + text[match.end() :]


def _radial_document(goal: Goal, progress: Say) -> SolvedDocument:
    """A radial goal (the cone targets): the solved design, or the missed targets."""
    from tubenet_cli.intent.radial_targets import solve_radial_goal

    progress(f"{len(goal.free)} free parameter(s): " + ", ".join(p.key for p in goal.free))
    values, results, count = solve_radial_goal(goal, progress=progress)
    _say_targets(results, progress)
    if not all(r.ok for r in results):
        return _refused(missed_problems(results, goal) + [_nothing(goal.source)])
    text = with_header(solved_text(goal, values), header_comment(results, goal.source, count))
    return SolvedDocument(text, done=f"all {len(results)} target(s) met; {count} candidates",
                          wrote_now=True)  # fmt: skip

"""``tubenet design GOAL.yaml -o DESIGN.yaml``: values for the free parameters that meet the targets.

stdout (or ``-o``) carries only the solved design; progress, the targets
summary and the reasons of an infeasible goal go to stderr. Exit 0 when every
target is met and the design passes ``validate``, 1 otherwise (nothing written).
"""

from __future__ import annotations

import sys

import click

from tubenet_cli.cli.common import emit, pattern_problems, warn, wrote
from tubenet_cli.cli.paths import (
    CheckedCommand,
    InputPath,
    output_option,
)
from tubenet_cli.design.errors import DesignError

__all__ = ["design_command", "COMMANDS"]


def _fail(problems) -> None:
    for problem in problems:
        warn(str(problem))
    sys.exit(1)


@click.command("design", cls=CheckedCommand)
@click.argument("goal_file", type=InputPath("goal file"))
@output_option(
    "solved design",
    ("yaml",),
    None,
    "Write the solved design to FILE (atomically) instead of stdout.",
)
@click.option("-q", "--quiet", is_flag=True, help="No progress messages on stderr.")
def design_command(goal_file: str, output: str | None, quiet: bool) -> None:
    """Find values for the free parameters of GOAL_FILE that meet its targets.

    \b
    A goal is a design file whose values may be free: {between: [LO, HI]}
    or {choose: [A, B, ...]}, with a `targets:` list. The search minimises
    the worst normalised miss (miss / tolerance); among designs that meet
    every target it prefers the simplest (fewest distinct widths and
    patches, then the widest tubes). The solved design is the goal's text
    with the values written in, and a header comment giving each target,
    the value achieved and the margin. Deterministic.
      tubenet design designs/goals/lifter.yaml -o designs/lifter.yaml
    Infeasible goals exit 1 with the nearest achievable value of each target
    and what limits it.
    """
    from tubenet_cli.design.goal import read_goal, solved_text
    from tubenet_cli.design.loader import load_design_text
    from tubenet_cli.intent.report import (
        header_comment,
        infeasible_problems,
        target_rows,
        with_header,
    )
    from tubenet_cli.intent.solve import GoalError, solve_goal
    from tubenet_cli.physics import SolverError

    def say(message: str) -> None:
        if not quiet:
            warn(f"{goal_file}: {message}")

    try:
        goal = read_goal(goal_file)
        from tubenet_cli.design.radial_spec import is_radial

        if is_radial(goal.data):  # network.layout: radial (issue 26)
            from tubenet_cli.cli.radial_cmds import radial_design

            return radial_design(goal, output, say)
        say(f"{len(goal.free)} free parameter(s): " + ", ".join(p.key for p in goal.free))
        solution = solve_goal(goal, progress=say)
    except (DesignError, GoalError) as error:
        _fail(error.problems)
        return
    except SolverError as error:
        raise click.ClickException(f"the cross-section solver failed: {error}") from None
    for row in target_rows(solution.results):
        say(f"{row[0]}: {row[2]}; achieved {row[3]}, margin {row[4]}")
    if not solution.feasible:
        alone = {}
        if len(solution.results) > 1:
            for r in solution.results:
                if not r.ok:
                    say(f"trying {r.target.name} alone")
                    solo = solve_goal(goal, targets=[r.target.index])
                    alone[r.target.index] = solo.results[0]
        _fail(infeasible_problems(goal, solution, alone) + [_nothing(goal_file)])
    header = header_comment(solution.results, goal_file, solution.evaluations)
    text = with_header(solved_text(goal, solution.values), header)
    text = _rebase_schema(text, goal_file, output)
    try:
        design, _ = load_design_text(text, output or "<solved design>")
    except DesignError as error:  # cannot happen for a candidate that loaded; kept honest
        _fail(error.problems + [_nothing(goal_file)])
        return
    _, problems = pattern_problems(design)
    errors = [p for p in problems if p.severity == "error"]
    if errors:
        _fail(errors + [_nothing(goal_file)])
    _warn_straight_loads(design, goal_file)
    emit(text, output)
    say(f"all {len(solution.results)} target(s) met; {solution.evaluations} candidates")
    if output:
        wrote(f"wrote {output}")


def _warn_straight_loads(design, goal_file: str) -> None:  # type: ignore[no-untyped-def]
    """A load target met only by a chain pulled straight is met by the model, not the network."""
    import math

    from tubenet_cli.mechanics import LoadError, load_network, straight_from

    for target in design.targets:
        if target.load is None or target.pressure is None:
            continue
        case, force, direction = target.load
        try:
            result = load_network(design, target.pressure, case, [force], direction=direction)
        except LoadError:
            continue
        if straight_from(result) is not None:
            warn(
                f"{goal_file}: warning: targets[{target.index}] ({target.name}): at"
                f" {force:.4g} N ({case}"
                + (f", {math.degrees(direction):.4g} deg" if case == "cantilever" else "")
                + ") the chain is pulled straight: the span is its full length whatever the"
                " design, and seams and sheets are not modelled to stretch or fail"
            )


def _rebase_schema(text: str, goal_file: str, output: str | None) -> str:
    """Keep a relative ``$schema=`` comment pointing at the same file from the output's folder.

    On stdout the folder is the current one (where ``> design.yaml`` writes it).
    """
    import os
    import re

    match = re.match(r"(# yaml-language-server: \$schema=)(\S+)", text)
    if match is None or "://" in match.group(2) or os.path.isabs(match.group(2)):
        return text
    schema = os.path.join(os.path.dirname(os.path.abspath(goal_file)), match.group(2))
    folder = os.getcwd() if output in (None, "-") else os.path.dirname(os.path.abspath(output))
    moved = os.path.relpath(schema, folder)
    return match.group(1) + moved.replace(os.sep, "/") + text[match.end() :]


def _nothing(goal_file: str):
    from tubenet_cli.design.errors import Problem

    return Problem(goal_file, "", "no design written")


COMMANDS = [design_command]

"""``tubenet design GOAL.yaml -o DESIGN.yaml``: values for the free parameters that meet the targets.

stdout (or ``-o``) carries only the solved design; progress, the targets
summary and the reasons of an infeasible goal go to stderr. Exit 0 when every
target is met and the design passes ``validate``, 1 otherwise (nothing written).
"""

from __future__ import annotations

import sys

import click

from tubenet_cli.cli.common import emit, warn, wrote
from tubenet_cli.cli.options import output_option
from tubenet_cli.cli.paths import CheckedCommand, InputPath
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
    import os

    from tubenet_cli.design.goal import read_goal
    from tubenet_cli.intent.document import solved_document
    from tubenet_cli.physics import SolverError

    def say(message: str) -> None:
        if not quiet:
            warn(f"{goal_file}: {message}")

    try:
        goal = read_goal(goal_file)
    except DesignError as error:
        _fail(error.problems)
        return
    to_stdout = output in (None, "-")
    folder = os.getcwd() if to_stdout else os.path.dirname(os.path.abspath(str(output)))
    try:
        document = solved_document(goal, folder, output or "<solved design>", say)
    except SolverError as error:
        raise click.ClickException(f"the cross-section solver failed: {error}") from None
    if document.text is None:
        _fail(document.problems)
        return
    for problem in document.warnings:
        warn(str(problem))
    emit(document.text, output)
    say(document.done)
    if output:
        (warn if document.wrote_now else wrote)(f"wrote {output}")


COMMANDS = [design_command]

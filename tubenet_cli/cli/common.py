"""Helpers shared by the CLI commands: loading designs, reporting, writing."""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, TypeVar

import click

from tubenet_cli.cli.paths import PathError
from tubenet_cli.io import Data, after_commit, write_atomic, write_stdout

if TYPE_CHECKING:  # annotations only: `section` needs neither shapely nor the design model
    from tubenet_cli.design.errors import Problem  # (nor the design errors: 1 ms)
    from tubenet_cli.design.layout import Design
    from tubenet_cli.design.radial import RadialDesign
    from tubenet_cli.fabrication.pattern import SeamPattern
    from tubenet_cli.fabrication.preflight import Preflight

__all__ = [
    "load_or_exit",
    "loaded_or_exit",
    "warn_or_refuse",
    "MODEL_RANGE_ERRORS",
    "checked_pattern_or_exit",
    "checked_or_exit",
    "fabrication_check",
    "pattern_problems",
    "emit",
    "parse_file_value",
    "check_option_pressures",
    "fabrication_lines",
    "EarlyWarnings",
    "pressure_range_warnings",
    "warn",
    "write_file",
    "write_files",
    "written_error",
    "wrote",
    "output_format",
]


def warn(message: str) -> None:
    """Print a message on stderr (never on stdout)."""
    click.echo(message, err=True)


MODEL_RANGE_ERRORS = "tubenet.model_range_errors"
"""``click`` context ``meta`` flag set by ``predict``: see :func:`load_or_exit`."""


def load_or_exit(path: str) -> Design:
    """Load and validate a design; on errors print them on stderr and exit 1.

    Warnings are printed on stderr and do not stop the command. When the
    command sets ``ctx.meta[MODEL_RANGE_ERRORS]`` (``predict``), the warnings
    about stiffness outside the cross-section model (code ``notices.OUTSIDE_MODEL``,
    ``checks.model_range_findings``) are errors, printed once.
    """
    from tubenet_cli.design.loader import load_design_with_warnings

    ctx = click.get_current_context(silent=True)
    refuse = bool(ctx is not None and ctx.meta.get(MODEL_RANGE_ERRORS))
    return loaded_or_exit(load_design_with_warnings, path, refuse)


Loaded = TypeVar("Loaded", bound="Design | RadialDesign")


def loaded_or_exit(
    load: Callable[[str], tuple[Loaded, list[Problem]]], path: str, refuse_outside: bool
) -> Loaded:
    """``load(path)`` (a strip or radial loader: the design and its warnings); on errors
    print them on stderr and exit 1; the warnings then, through :func:`warn_or_refuse`."""
    from tubenet_cli.design.errors import DesignError

    try:
        design, warnings = load(path)
    except DesignError as error:
        for problem in error.problems:
            warn(str(problem))
        sys.exit(1)
    warn_or_refuse(design.source, warnings, refuse_outside)
    return design


def warn_or_refuse(source: str, warnings: Sequence[Problem], refuse_outside: bool) -> None:
    """Print ``warnings`` on stderr; with ``refuse_outside`` (``predict``) those of code
    ``notices.OUTSIDE_MODEL`` (stiffness outside the cross-section model) are errors: then
    exit 1, nothing predicted."""
    import dataclasses

    from tubenet_cli.notices import OUTSIDE_MODEL

    refused = 0
    for problem in warnings:
        if refuse_outside and problem.code == OUTSIDE_MODEL:
            problem = dataclasses.replace(problem, severity="error")
            refused += 1
        warn(str(problem))
    if refused:
        warn(f"{source}: outside the cross-section model; nothing predicted")
        sys.exit(1)


def fabrication_check(
    design: Design, text: bool = True, plan: bool = True
) -> tuple[Preflight, list[Problem]]:
    """Every fabrication check (``fabrication.preflight``) and its problems, with lines.

    ``text=False``: the G-code is checked but not rendered (``Preflight.gcode`` is None);
    ``plan=False``: the plan skipped where it cannot add a problem (the problems only).
    """
    from tubenet_cli.design.loader import locate_problems
    from tubenet_cli.fabrication.preflight import preflight

    result = preflight(design, text=text, plan=plan)
    return result, locate_problems(list(result.problems))


def pattern_problems(design: Design) -> tuple[SeamPattern, list[Problem]]:
    """The seam pattern and every fabrication problem (rig, geometry, bed, G-code), with lines."""
    result, problems = fabrication_check(design, text=False)
    return result.pattern, problems


def checked_or_exit(design: Design, what: str, text: bool = True) -> Preflight:
    """The fabrication check; its warnings on stderr; on errors print them and exit 1.

    ``what`` names the output that is then not written (``"SVG"``, ``"G-code"``);
    ``text=False`` checks the G-code without rendering it.
    """
    result, problems = fabrication_check(design, text)
    problems_or_exit(design.source, problems, what)
    return result


def problems_or_exit(source: str, problems: Sequence[Problem], what: str) -> None:
    """Print ``problems`` on stderr; if any is an error, exit 1: no ``what`` written."""
    for problem in problems:
        warn(str(problem))
    errors = sum(problem.severity == "error" for problem in problems)
    if errors:
        warn(f"{source}: {errors} error(s); no {what} written")
        sys.exit(1)


def checked_pattern_or_exit(design: Design, what: str) -> SeamPattern:
    """The seam pattern of a design that passes every fabrication check (else exit 1)."""
    return checked_or_exit(design, what, text=False).pattern


def parse_file_value(text: str, annotation: object, option: str) -> float:
    """Parse a CLI override with the design file's own type (parser and bounds).

    ``annotation`` is the schema's field type (e.g. ``schema.PositivePressure``),
    so ``--pressure 0kPa`` is refused as the file refuses ``"0 kPa"``.
    """
    from pydantic import TypeAdapter, ValidationError

    try:
        return float(TypeAdapter(annotation).validate_python(text))  # type: ignore[arg-type]
    except ValidationError as error:
        message = "; ".join(e["msg"].removeprefix("Value error, ") for e in error.errors())
        raise click.BadParameter(f"{text!r}: {message}", param_hint=option) from None


def check_option_pressures(design: Design, pressures, option: str = "--pressure") -> None:  # type: ignore[no-untyped-def]
    """The design file's one pressure check (``checks.pressure_range_findings``) for
    pressures given on the command line: a pressure the model cannot answer is a usage
    error (exit 2), one beyond its range or implausible a warning (stderr)."""
    from tubenet_cli.design.checks import pressure_range_findings

    for finding in pressure_range_findings(design, pressures, ()):
        if finding.severity == "error":
            raise click.BadParameter(finding.message, param_hint=option)
        warn(f"warning: {option}: {finding.message}")


pressure_range_warnings = check_option_pressures  # the name main's commands call


def fabrication_lines(design: Design) -> list[str]:
    """Every fabrication problem as a warning line (for ``predict``: :class:`EarlyWarnings`)."""
    from tubenet_cli.fabrication.preflight import as_warnings

    return [str(p) for p in as_warnings(fabrication_check(design, text=False, plan=False)[1])]


AHEAD_FROM = 500
"""Tubes from which ``predict`` checks the fabrication in a forked child while it
predicts (:class:`EarlyWarnings`): about 0.8 s of a 3000-tube network's preflight."""


class EarlyWarnings:
    """What ``predict`` prints on stderr before its results: the fabrication warnings
    (what ``validate`` and ``gcode`` would refuse), then the option pressures' range
    warnings; printed once, in that order, when called (before the first output or
    error). For a design of :data:`AHEAD_FROM` tubes or more the fabrication check runs
    in a forked child from the start (``forked.Forked``), alongside the prediction."""

    def __init__(self, design: Design, pressures: Sequence[float] | None) -> None:
        from tubenet_cli.forked import Forked

        self.design, self.pressures, self.printed = design, pressures, False
        self.ahead: Forked | None = None
        self.lines: list[str] = []
        if len(design.network.tubes) >= AHEAD_FROM:
            self.ahead = Forked(lambda: fabrication_lines(design))
        else:  # now, as the command always did
            self.lines = fabrication_lines(design)

    def __call__(self) -> None:
        if self.printed:
            return
        self.printed = True
        for line in self.ahead.result() if self.ahead is not None else self.lines:
            warn(line)
        if self.pressures is not None:  # the file's own pressures were checked as it loaded
            pressure_range_warnings(self.design, self.pressures)

    def stop(self) -> None:
        """Let the check go unprinted (^C)."""
        self.printed = True
        if self.ahead is not None:
            self.ahead.stop()


def emit(text: Data, output: str | None) -> None:
    """Write generated output to ``output`` atomically, or to stdout if None.

    Call only once generation has succeeded, so nothing is half-written.
    """
    write_files([], (text, output))


def write_files(
    files: Sequence[tuple[str, Data]], main: tuple[Data, str | None] | None = None
) -> None:
    """Write every file (and ``main``, the requested output: to its file or stdout).

    Inside a command (``paths.CheckedCommand``) the files are held and written
    with every other output once the command has succeeded (all or none,
    ``tubenet_cli.io.all_or_nothing``); stdout last.
    """
    to_stdout = main is not None and (main[1] is None or main[1] == "-")
    if main is not None and not to_stdout:
        files = [(str(main[1]), main[0]), *files]
    try:
        for path, data in files:
            write_atomic(path, data)
    except OSError as error:
        raise PathError(written_error(error)) from None
    if main is not None and to_stdout:
        write_stdout(main[0])


def written_error(error: OSError) -> str:
    """The one-line message of an output that could not be written."""
    return f"{error.filename or 'output'}: cannot write the file: {error.strerror or error}"


def wrote(message: str) -> None:
    """A ``wrote FILE`` note on stderr, printed once the file really is written."""
    after_commit(lambda: warn(message))


def write_file(path: str, data: str | bytes) -> None:
    """Write ``path`` atomically; a failure is a clean error naming the file."""
    write_files([(path, data)])


_EXTENSIONS = {".json": "json", ".csv": "csv", ".txt": "text"}


def output_format(output: str | None, as_json: bool, as_csv: bool) -> str:
    """'json', 'csv' or 'text': from --json/--csv, else from ``-o``'s extension.

    Raises:
        click.UsageError: both flags, or a flag that contradicts the extension
            (``--json -o out.csv``).
    """
    import os

    if as_json and as_csv:
        raise click.UsageError("choose one of --json and --csv")
    flag = "json" if as_json else "csv" if as_csv else None
    ext = os.path.splitext(output)[1].lower() if output and output != "-" else ""
    implied = _EXTENSIONS.get(ext)
    if flag and implied and flag != implied:
        raise click.UsageError(
            f"--{flag} contradicts the extension of -o {output} ({implied}); "
            f"use a .{flag} file name or drop --{flag}"
        )
    return flag or implied or "text"

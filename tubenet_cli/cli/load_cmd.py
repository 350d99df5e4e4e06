"""`tubenet load`: the inflated network under an end force (pull or cantilever).

stdout carries only the requested output (table, JSON or CSV); notes on the
model (contact without an opening angle, self-contact, pitched zones) go to
stderr as ``note:`` lines and into the JSON ``notes``.
"""

from __future__ import annotations

import math
import sys

import click

from tubenet_cli.cli.common import (
    check_option_pressures,
    emit,
    load_or_exit,
    output_format,
    warn,
    wrote,
)
from tubenet_cli.cli.options import (
    figure_option,
    format_options,
    output_option,
    pressure_option,
    wide_option,
)
from tubenet_cli.cli.paths import CheckedCommand, InputPath
from tubenet_cli.cli.values import AngleDegrees, check_count

__all__ = ["load_command", "COMMANDS"]


MAX_SELF_WEIGHT_TUBES = 5000
"""The most tubes ``--self-weight`` solves (its Newton steps are O(n), banded; a 3000-tube
coil that snaps under its own weight takes about 5 s of CPU, bench/RESULTS.md issue 24)."""


def _force(text: str, hint: str) -> float:
    from tubenet_cli.units import QuantityError, parse_quantity

    try:
        value = parse_quantity(text, "force")
    except QuantityError as error:
        raise click.BadParameter(str(error), param_hint=hint) from None
    if value < 0:
        raise click.BadParameter(
            f"{text!r}: use a force >= 0 (set its sense with --direction)", param_hint=hint
        )
    return value


def _force_range(text: str) -> list[float]:
    parts = text.split(":")
    if len(parts) != 3:
        raise click.BadParameter(
            f"expected LO:HI:N such as 0N:5N:11, got {text!r}", param_hint="--force-range"
        )
    lo, hi = _force(parts[0], "--force-range"), _force(parts[1], "--force-range")
    try:
        count = int(parts[2])
    except ValueError:
        count = 0
    if count < 1:
        raise click.BadParameter(
            f"N must be a whole number >= 1, got {parts[2]!r}", param_hint="--force-range"
        )
    check_count(count, "forces", "--force-range")
    if count == 1:
        return [lo]
    return [lo + (hi - lo) * k / (count - 1) for k in range(count)]


def _checked(result, stroke_fraction):  # type: ignore[no-untyped-def]
    """The result with a note where the model stops meaning anything; a stroke fraction
    the network meets at rest is refused (nothing is written)."""
    if stroke_fraction is not None and stroke_fraction * result.flat_length <= result.rest_span:
        raise click.BadParameter(
            f"{stroke_fraction:g} x flat length = {stroke_fraction * result.flat_length * 1e3:.4g}"
            f" mm is below the span at F = 0 ({result.rest_span * 1e3:.4g} mm): use a fraction"
            f" above {result.rest_span / result.flat_length:.4g}",
            param_hint="--stroke-fraction",
        )
    from tubenet_cli.mechanics import with_straight_note

    return with_straight_note(result)


def _table(result, output: str | None, wide: bool) -> str:  # type: ignore[no-untyped-def]
    from tubenet_cli.cli.tables import destination, render
    from tubenet_cli.mechanics.load_report import load_table, summary_lines

    return render([load_table(result)], destination(output, wide), summary_lines(result))


@click.command("load", cls=CheckedCommand)
@click.argument("design_file", type=InputPath("design file"))
@pressure_option(
    "Gauge pressure with its unit, e.g. 50kPa (one: a load case is solved at one pressure).",
    required=True,
)
@click.option(
    "--case",
    type=click.Choice(["pull", "cantilever"]),
    default="pull",
    show_default=True,
    help="pull: both ends pinned, pulled apart (traction test, lifter); "
    "cantilever: first tube clamped, force at the free edge (finger).",
)
@click.option(
    "-f",
    "--force",
    "forces",
    multiple=True,
    metavar="FORCE",
    help="End force with its unit: 2N, 500gf, 1kgf (repeatable).",
)
@click.option(
    "--force-range",
    metavar="LO:HI:N",
    help="N evenly spaced forces from LO to HI, e.g. 0N:10N:11 (after --force).",
)
@click.option(
    "--direction",
    type=AngleDegrees(),
    default=None,
    metavar="ANGLE",
    help="cantilever: force direction (90deg, 1.5rad; a bare number is degrees) from the clamped chord "
    "(counter-clockwise; +90 points to the recto side)  [default: -90]",
)
@click.option(
    "--self-weight",
    is_flag=True,
    help="Add the weight of sheets and patches (needs their areal_density).",
)
@click.option(
    "--gravity",
    type=AngleDegrees(),
    default=None,
    metavar="ANGLE",
    help="with --self-weight: direction of gravity in the load frame (-90deg; a bare number "
    "is degrees) from +x "
    "(pull: from the first edge to the last)  [default: -90]",
)
@click.option(
    "--stroke-fraction",
    type=float,
    metavar="FRACTION",
    help="pull: also find the force at which the span is back to this fraction "
    "of the flat length (e.g. 0.8).",
)
@format_options("force")
@figure_option(
    "--plot",
    "plot_file",
    "plot",
    "Also draw the loaded shapes and the force-displacement curve (.svg/.png).",
)
@output_option(
    "output",
    ("json", "csv", "text"),
    "text",
    "Write to this file instead of stdout: .json gives JSON, .csv CSV, any other "
    "name the table (plain, 100 columns wide).",
)
@wide_option("Draw the table in one piece, however wide (default: split to fit the terminal).")
def load_command(
    design_file,
    pressures,
    case,
    forces,
    force_range,
    direction,
    self_weight,
    gravity,
    stroke_fraction,
    as_json,
    as_csv,
    plot_file,
    output,
    wide,
) -> None:
    """The network at a pressure under an end force: span, extension, seam turns,
    contact opening, linear stiffness, B_eff (Supp. F), work, lifter stroke.

    \b
      tubenet load designs/alternating-lifter.yaml -p 50kPa --force-range 0N:10N:6
      tubenet load designs/finger.yaml -p 30kPa --case cantilever -f 20gf --json

    \b
    Units: forces N, lengths mm, angles deg, work mJ, stiffness N/mm,
    B_eff N*m per metre of tube.
    """
    from tubenet_cli.mechanics import LoadError, load_network
    from tubenet_cli.mechanics.load_report import to_csv, to_json
    from tubenet_cli.physics import SolverError
    from tubenet_cli.units import QuantityError, parse_quantity

    fmt = output_format(output, as_json, as_csv)
    if len(pressures) > 1:
        raise click.BadParameter(
            f"one pressure per run (got {', '.join(pressures)}): a load case is solved at one",
            param_hint="--pressure",
        )
    pressure = pressures[0]
    try:
        p = parse_quantity(pressure, "pressure")
    except QuantityError as error:
        raise click.BadParameter(str(error), param_hint="--pressure") from None
    if p < 0:
        raise click.BadParameter(
            f"{pressure!r}: use a gauge pressure >= 0", param_hint="--pressure"
        )
    values = [_force(f, "--force") for f in forces]
    values += _force_range(force_range) if force_range else []
    if not values:
        raise click.UsageError("give --force (repeatable) and/or --force-range")
    check_count(len(values), "forces", "--force")
    if stroke_fraction is not None and not 0 < stroke_fraction <= 1:
        raise click.BadParameter("use a fraction in (0, 1]", param_hint="--stroke-fraction")
    if stroke_fraction is not None and case != "pull":
        raise click.UsageError("--stroke-fraction needs --case pull")
    if direction is not None and case != "cantilever":
        raise click.UsageError("--direction needs --case cantilever (pull acts along the ends)")
    direction = -90.0 if direction is None else direction
    if gravity is not None and not self_weight:
        raise click.UsageError("--gravity needs --self-weight")
    gravity = -90.0 if gravity is None else gravity
    design = load_or_exit(design_file)
    check_option_pressures(design, [p], "--pressure")
    tubes = len(design.network.tubes)
    if self_weight and tubes > MAX_SELF_WEIGHT_TUBES:
        raise click.UsageError(
            f"--self-weight: {design_file} has {tubes} tubes; the weighted chain is solved for"
            f" at most {MAX_SELF_WEIGHT_TUBES} (about 5 s of CPU for 3000)"
        )
    from tubenet_cli.cli.progress import progress

    try:
        with progress(f"solving {len(values)} forces", 0, 0 if len(values) >= 1000 else 1):
            result = load_network(
                design,
                p,
                case,
                values,
                direction=math.radians(direction),
                self_weight=self_weight,
                gravity=math.radians(gravity),
                stroke_fraction=stroke_fraction,
            )
    except LoadError as error:
        if error.problems:
            from tubenet_cli.design.errors import Problem
            from tubenet_cli.design.loader import locate_problems

            found = [Problem(design_file, path, text) for path, text in error.problems]
            for problem in locate_problems(found):
                warn(str(problem))
            sys.exit(1)
        raise click.ClickException(f"{design_file}: {error}") from None
    except SolverError as error:
        raise click.ClickException(f"the cross-section solver failed: {error}") from None
    if plot_file:
        from tubenet_cli.mechanics.plot import write_load_plot

        write_load_plot(result, plot_file)
        wrote(f"wrote {plot_file}")
    result = _checked(result, stroke_fraction)
    text = (
        to_json(result)
        if fmt == "json"
        else to_csv(result)
        if fmt == "csv"
        else _table(result, output, wide)
    )
    emit(text, output)
    from tubenet_cli.notices import describe

    for note in result.notes:
        warn(f"note: {describe(note)}")


COMMANDS = [load_command]

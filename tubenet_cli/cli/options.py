"""Options that several commands declare alike: -o, a figure, --wide, --json/--csv, -p.

Each returns a click decorator; the help text is the command's own.
"""

from __future__ import annotations

from typing import Any

import click

from tubenet_cli.cli.paths import OutputPath

__all__ = ["output_option", "figure_option", "wide_option", "format_options", "pressure_option"]


def output_option(what: str, formats: tuple[str, ...], other: str | None, help: str) -> Any:
    """The ``-o/--output`` option of a command: a file for ``what`` in one of ``formats``
    (``other``: the format of any other extension, None to refuse it); stdout if absent."""
    return click.option("-o", "--output", type=OutputPath(what, formats, other), help=help)


def figure_option(flag: str, dest: str, what: str, help: str) -> Any:
    """An option naming a figure file to draw (.svg or .png), never stdout."""
    kind = OutputPath(what, ("svg", "png"), None, allow_dash=False)
    return click.option(flag, dest, type=kind, help=help)


def format_options(rows: str) -> Any:
    """``--json`` and ``--csv`` of a report command (``rows``: what one CSV row is)."""
    as_json = click.option(
        "--json", "as_json", is_flag=True, help="Print JSON (keys carry the units)."
    )
    as_csv = click.option("--csv", "as_csv", is_flag=True, help=f"Print CSV, one row per {rows}.")
    return lambda command: as_json(as_csv(command))


def wide_option(help: str) -> Any:
    """The ``--wide`` flag of a table command (tables in one piece, however wide)."""
    return click.option("--wide", is_flag=True, help=help)


def pressure_option(help: str, required: bool = False) -> Any:
    """``-p/--pressure`` (repeatable, with its unit), collected as ``pressures``."""
    return click.option(
        "-p", "--pressure", "pressures", required=required, multiple=True, metavar="PRESSURE",
        help=help,
    )  # fmt: skip

"""Tables rendered for their destination: a terminal of any width, a pipe, a file.

A :class:`~tubenet_cli.network.prediction_report.TableSpec` is drawn with rich at its
natural width, never shrunk: when it does not fit the width it is split into
parts that each repeat the key columns (pressure, tubes...), so every number
is shown whole at 80 columns. ``width=None`` (``--wide``) draws every table in
one piece whatever its width.

Destination (:func:`destination`): a terminal gets its own width and colour;
a pipe gets ``COLUMNS`` when set, else ``FILE_WIDTH``, no colour; a file
written with ``-o`` gets ``FILE_WIDTH`` and no colour whatever the terminal.
"""

from __future__ import annotations

import io
import shutil
import sys
from collections.abc import Iterable, Sequence

from rich import box
from rich.console import Console
from rich.measure import Measurement
from rich.table import Table
from rich.text import Text

from tubenet_cli.table_spec import TableSpec

__all__ = ["FILE_WIDTH", "Destination", "destination", "render", "split_to_fit"]

FILE_WIDTH = 100
"""Width of tables written to a file (``-o``) or a pipe without ``COLUMNS``, columns."""

Destination = tuple[int | None, bool]
"""(width in columns or None for unlimited, colour)."""


def destination(output: str | None, wide: bool = False) -> Destination:
    """Width and colour for tables written to ``output`` (None or '-': stdout)."""
    to_file = output not in (None, "-")
    if to_file:
        return (None if wide else FILE_WIDTH), False
    terminal = sys.stdout.isatty()
    if wide:
        return None, terminal
    # shutil honours COLUMNS first, then the terminal's size, then the fallback
    return shutil.get_terminal_size((FILE_WIDTH, 24)).columns, terminal


def _table(spec: TableSpec, columns: Sequence[int], title: str) -> Table:
    table = Table(
        title=Text(title),
        box=box.SIMPLE_HEAD,
        title_justify="left",
        padding=(0, 1, 0, 0),
        pad_edge=False,
        expand=False,
    )
    for i in columns:
        table.add_column(
            Text(spec.headers[i]),
            justify="left" if i in spec.left else "right",
            overflow="fold",  # never an ellipsis: a cell too wide for the line wraps
        )
    for row in spec.rows:
        table.add_row(*(Text(row[i]) for i in columns))  # text as is: no rich markup
    return table


def _width(console: Console, table: Table) -> int:
    """Natural width of ``table`` (measured without the console's width limit), columns."""
    return Measurement.get(console, console.options.update_width(100_000), table).maximum


def split_to_fit(spec: TableSpec, width: int | None, console: Console) -> list[list[int]]:
    """Column groups, each with the key columns first, whose tables fit ``width``."""
    keys = list(range(spec.keys))
    rest = list(range(spec.keys, len(spec.headers)))
    if width is None:
        return [keys + rest]
    parts: list[list[int]] = []
    current: list[int] = []
    for column in rest:
        trial = keys + current + [column]
        if current and _width(console, _table(spec, trial, "")) > width:
            parts.append(keys + current)
            current = [column]
        else:
            current.append(column)
    parts.append(keys + current)
    return parts


def render(specs: Iterable[TableSpec], dest: Destination, lines: Iterable[str] = ()) -> str:
    """Text of the tables (split to fit the width) followed by ``lines`` (wrapped at the width).

    Trailing spaces are stripped; with ``colour`` False the text has no escape codes.
    """
    width, colour = dest
    buffer = io.StringIO()
    console = Console(
        file=buffer,
        width=width or 100_000,
        force_terminal=colour,
        color_system="standard" if colour else None,
        no_color=not colour,
        highlight=False,
        emoji=False,
        legacy_windows=False,
    )
    for spec in specs:
        parts = split_to_fit(spec, width, console)
        for k, columns in enumerate(parts):
            title = spec.title if len(parts) == 1 else f"{spec.title} ({k + 1}/{len(parts)})"
            console.print(_table(spec, columns, title))
    for line in lines:
        console.print(Text(line), soft_wrap=width is None)
    return "\n".join(line.rstrip() for line in buffer.getvalue().splitlines()) + "\n"

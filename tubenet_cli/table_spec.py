"""TableSpec: a table to render (title, headers, rows of cell text), drawn by ``cli/tables``.

Its own small module so that a command printing a table (``section``) need not import
the prediction report (shapely, the network model) for it.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["TableSpec"]


@dataclass(frozen=True)
class TableSpec:
    """A table to render: title, column headers (with units) and rows of cell text.

    Attributes:
        title: shown above the table.
        headers: one per column; a newline splits a header over lines (name, then unit).
        rows: cell texts.
        keys: the leading columns that identify a row; a renderer that splits the
            table to fit a width repeats them in every part.
        left: indices of the left-aligned (text) columns; the others are numbers.
    """

    title: str
    headers: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    keys: int = 1
    left: tuple[int, ...] = ()

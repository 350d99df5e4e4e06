"""One pressure's lines of ``predict --csv``, a line per tube (columns:
:data:`CSV_COLUMNS`): :func:`csv_text`, from the numbers ``row_text`` gathers where it can
(``tests/network/test_csv_text.py`` compares it with the lines of :func:`.pressure_row`)."""

from __future__ import annotations

import csv
import io
from collections.abc import Callable, Iterable, Sequence
from typing import Any

from tubenet_cli.network.predict import PressureState
from tubenet_cli.network.pressure_row import _side, pressure_row
from tubenet_cli.network.row_numbers import (
    Pattern,
    fill,
    pattern_texts,
    patterns_texts,
    template_parts,
)
from tubenet_cli.network.row_text import _S, NETWORK_KEYS, TUBE_KEYS, _gather, _Templates, runs

__all__ = ["csv_text", "csv_texts", "CSV_COLUMNS", "CSV_HEADER"]


def csv_text(state: PressureState) -> str:
    """The CSV lines of one pressure, a line per tube (no header): by :func:`_fast_csv`
    where it can, else from :func:`pressure_row` (``tests/network/test_csv_text.py``
    compares the two)."""
    text = _fast_csv(state)
    return _general_csv(state) if text is None else text


_CSV_NETWORK = NETWORK_KEYS[:-1]  # the network's columns (``centre_line_mm`` is the edges')
_CSV_TUBE = tuple(  # a tube's, named apart from the network's
    f"tube_{k}" if k in _CSV_NETWORK else k for k in TUBE_KEYS
)
CSV_COLUMNS = (
    "pressure_kpa",
    *_CSV_TUBE,
    "edge_u0_mm",
    "edge_z0_mm",
    "edge_u1_mm",
    "edge_z1_mm",
    *_CSV_NETWORK,
)
"""The columns of :func:`to_csv`, in order (its header)."""


def _csv_writer(out: io.StringIO) -> Any:
    return csv.writer(out, lineterminator="\n")


def _csv_line(fields: Iterable[object]) -> str:
    """A line of ``fields`` as the CSV writer writes it."""
    out = io.StringIO()
    _csv_writer(out).writerow(fields)
    return out.getvalue()


CSV_HEADER = _csv_line(CSV_COLUMNS)


def _general_csv(state: PressureState) -> str:
    """The CSV lines of one pressure (no header), from :func:`pressure_row`."""
    entry = pressure_row(state)
    net = {k: v for k, v in entry["network"].items() if k != "centre_line_mm"}
    line = entry["network"]["centre_line_mm"]
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=CSV_COLUMNS, lineterminator="\n")
    for i, row in enumerate(entry["tubes"]):
        edges = {  # the centre line at the tube's two edges (seams i and i + 1), mm
            "edge_u0_mm": line[i][0],
            "edge_z0_mm": line[i][1],
            "edge_u1_mm": line[i + 1][0],
            "edge_z1_mm": line[i + 1][1],
        }
        own = {(f"tube_{k}" if k in net else k): v for k, v in row.items()}
        record = {"pressure_kpa": entry["pressure_kpa"], **own, **edges, **net}
        if list(record) != list(CSV_COLUMNS):
            raise ValueError(f"CSV columns {list(record)} are not {list(CSV_COLUMNS)}")
        writer.writerow({k: ("" if v is None else v) for k, v in record.items()})  # repr floats
    return out.getvalue()


_CSV_ROWS = _Templates()  # a pressure's shape -> (its lines' template parts, picks, Pattern)


def csv_texts(states: Sequence[PressureState]) -> list[str]:
    """:func:`csv_text` of each state (the pressures of a batch), the numbers of those
    :func:`_fast_csv` writes written together (:func:`.row_numbers.patterns_texts`), up
    to ``row_text.NUMBERS`` of them at a time (``row_text.runs``)."""
    lines = []
    for run in runs(states, _made):
        fast = [(one[3], one[2]) for _, one in run if one is not None]
        texts = iter(patterns_texts(fast))
        for state, one in run:
            own = None if one is None else next(texts)
            if one is None or own is None:
                lines.append(_general_csv(state))
            else:
                lines.append(fill(one[0], one[1](own)))
    return lines


def _fast_csv(state: PressureState) -> str | None:
    """:func:`_general_csv` of a state :func:`_made` and ``pattern_texts`` take (else
    None)."""
    one = _made(state)
    if one is None:
        return None
    parts, pick, pattern, values = one
    texts = pattern_texts(values, pattern)
    return None if texts is None else fill(parts, pick(texts))


def _made(state: PressureState) -> tuple[list[str], Callable, Pattern, list] | None:
    """A state's lines' template parts, made once per shape (:data:`_CSV_ROWS`), which of
    the numbers' texts go where (each line repeats the pressure and the network's, and
    the edges are the centre line's points), its numbers' ``Pattern`` and its numbers
    (``_gather``); None for a state the general path writes."""
    gathered = _gather(state, False)
    if gathered is None:
        return None
    values, shape, has_radius, _ = gathered
    if not state.tubes or len(state.chain.vertices) < len(state.tubes) + 1:
        return None
    key = (*shape, *map(type, shape))
    made = _CSV_ROWS.get(key)
    if made is None:
        template, pick = _csv_template(state, has_radius)
        made = _CSV_ROWS.add(key, (template_parts(template), pick, Pattern()), template)
    parts, pick, pattern = made
    return parts, pick, pattern, values


def _csv_field(value: object) -> str:
    """A value's text in a CSV template (None empty, quoted as the writer quotes it, its
    ``%`` doubled)."""
    return _csv_line(["" if value is None else value, ""])[:-2].replace("%", "%%")


def _csv_template(state: PressureState, has_radius: bool) -> tuple[str, Callable]:
    """The lines of :func:`_fast_csv` with ``%s`` for numbers, and the positions in the
    numbers :func:`_gather` gathers (``pressure_kpa``, ``network``, its centre line, then
    the tubes') of the number each ``%s`` takes."""
    from operator import itemgetter

    tubes, seams, chain = state.tubes, state.seams, state.chain
    at = 2  # after the pressure (0) and the mean curvature (1)
    radius = at if has_radius else None
    at += has_radius
    largest = at if seams else None
    at += bool(seams)
    shrink = at  # then the end-to-end length and the wrap
    at += 3
    k_min = at if seams else None
    at += 2 if seams else 0
    points = at
    at += 2 * len(chain.vertices)
    network = [
        1,
        radius,
        largest,
        shrink,
        shrink + 1,
        shrink + 2,
        _csv_field(chain.closed),
        _csv_field(sum(s.in_contact for s in seams)),
        _csv_field(len(seams)),
        k_min,
        k_min,
    ]
    lines, picks = [], []
    for i, t in enumerate(tubes):
        own = at + 11 * i  # the tube's 11 numbers, in their columns' order
        fields = [
            0,
            _csv_field(t.index),
            _csv_field(t.zone),
            own,
            own + 1,
            own + 2,
            _csv_field(_side(t.curl)),
            *range(own + 3, own + 9),
            _csv_field(t.regime),
            own + 9,
            own + 10,
            *range(points + 2 * i, points + 2 * i + 4),
            *network,
        ]
        texts = []
        for field in fields:
            if isinstance(field, str):
                texts.append(field)
            elif field is None:
                texts.append("")
            else:
                texts.append(_S)
                picks.append(field)
        lines.append(",".join(texts) + "\n")
    return "".join(lines), itemgetter(*picks)

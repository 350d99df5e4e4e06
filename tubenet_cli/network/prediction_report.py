"""NetworkPrediction -> rows, JSON and CSV in the user's units (no click, no rich).

JSON and CSV carry every number at full float precision (``repr``: parsing
gives back the same double); only the table cells are rounded, to
``SIGNIFICANT`` digits (``cell``). Units (carried by the keys and headers):
pressure kPa, lengths mm, angles deg, curvature 1/m, stiffness N*m/rad per m
of seam (``_n_m_per_rad_m``). Values that do not exist (no contact, a flat
network's radius) are ``null`` in JSON, empty in CSV and "-" in the table.

One sign convention: every curvature is positive when the network curls
towards the recto (top) sheet (``tubes[].curvature_per_m`` as
``network.curvature_per_m``). Kept for one release, with their old values:
``tubes[].kappa0_per_m`` (unsigned) and the ``_nm_per_rad_m`` keys
(:data:`RENAMED`).

This module writes the documents and tables; one pressure's row is made in
:mod:`.pressure_row` (as a dict), :mod:`.row_text` (its JSON text, from templates) and
:mod:`.row_csv` (its CSV lines).
"""

from __future__ import annotations

import dataclasses
import itertools
import json
import math
import operator
from collections.abc import Callable, Iterable, Iterator
from typing import Any

from tubenet_cli.design.layout import Design
from tubenet_cli.network.predict import NetworkPrediction, PressureState
from tubenet_cli.network.pressure_row import pressure_row
from tubenet_cli.network.row_csv import CSV_COLUMNS, CSV_HEADER, csv_text, csv_texts
from tubenet_cli.network.row_text import NEW_LINE, row_text, rows_text
from tubenet_cli.network.warning_report import run_warnings
from tubenet_cli.table_spec import TableSpec
from tubenet_cli.units import display

__all__ = [
    "SIGNIFICANT",
    "RENAMED",
    "TableSpec",
    "to_dict",
    "to_json",
    "to_csv",
    "iter_csv",
    "pressure_row",
    "json_document",
    "streamed_document",
    "iter_rows",
    "row_text",
    "csv_text",
    "CSV_COLUMNS",
    "tables",
    "cell",
    "measured_marker",
    "spool_text",
    "spooled_chunks",
    "BATCH",
]

SIGNIFICANT = 4
# old key -> its replacement; the old keys are still written, for this release only
RENAMED = {
    "kappa0_per_m": "curvature_per_m",
    "k_junction_nm_per_rad_m": "k_junction_n_m_per_rad_m",
    "k_seam_min_nm_per_rad_m": "k_seam_min_n_m_per_rad_m",
    "k_seam_nm_per_rad_m": "k_seam_n_m_per_rad_m",
    "k_seam_free_nm_per_rad_m": "k_seam_free_n_m_per_rad_m",
}


_r = display  # SI -> the output unit at full precision; None for missing or infinite values


def cell(value: object) -> str:
    """Table text of a value: floats rounded to SIGNIFICANT digits, None as '-'."""
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.{SIGNIFICANT}g}"
    return str(value)


def _head(prediction: NetworkPrediction, warnings: list[dict] | None = None) -> dict:
    """Every entry of :func:`to_dict` but ``pressures``, in its order (``warnings``: the
    run's, if gathered elsewhere: ``warning_report.WarningTally``)."""
    contacts = [
        {
            "seam": c.seam,
            "pressure_kpa": _r(c.pressure, 1e-3),
            "method": c.method,
            "p_star_below": _r(c.p_star_below),
            "p_star_above": _r(c.p_star_above),
            "phi_below_deg": _r(None if c.phi_below is None else math.degrees(c.phi_below)),
            "phi_above_deg": _r(None if c.phi_above is None else math.degrees(c.phi_above)),
            "searched_up_to_kpa": _r(c.searched_up_to, 1e-3),
        }
        for c in prediction.contacts
    ]
    return {
        "design": prediction.design,
        "slender_pressure_kpa": _r(prediction.slender_pressure, 1e-3),
        "first_contact_kpa": _r(prediction.first_contact, 1e-3),
        "contacts": contacts,
        "warnings": run_warnings(prediction) if warnings is None else warnings,
    }


def to_dict(prediction: NetworkPrediction) -> dict:
    """The whole prediction as plain JSON-able data (full precision, units in the keys).

    ``warnings`` lists every warning of the run once (code, fields,
    ``pressures_kpa`` where it holds, message); each pressure's ``warnings``
    lists those holding there (code, fields, message). ``network.centre_line_mm``
    is the centre line at every tube edge (seams 0..n), [u, z] in mm in the
    cross-section plane (``network.chain``); for a network that rolls up, the
    rolled one (``self_contact``: the touching pairs, their forces per metre of
    tube, and the centre line as it would be without self-contact).
    """
    return {**_head(prediction), "pressures": [pressure_row(s) for s in prediction.states]}


def json_document(prediction: NetworkPrediction, **more: object) -> dict:
    """:func:`to_dict` with ``pressures`` as :class:`~tubenet_cli.json_text.Rows`, made
    while the text is written (``json_text.iter_json``: one row in memory at a time), and
    the entries ``more`` after it (``targets``). The same JSON value as
    ``{**to_dict(prediction), **more}``, and the same text."""
    from tubenet_cli.json_text import Rows

    head = _head(prediction)
    head["pressures"] = Rows(pressure_row(state) for state in prediction.states)
    head.update(more)
    return head


def streamed_document(
    head: NetworkPrediction, warnings: list[dict], rows: Iterable[str], **more: object
) -> dict:
    """:func:`json_document` of a prediction streamed past: ``head`` (its fields but
    ``states``), its run's ``warnings`` (``WarningTally.entries``) and the text of its
    ``pressures`` (:func:`iter_rows` of its states, spooled). The same text."""
    from tubenet_cli.json_text import Text

    document = _head(head, warnings)
    document["pressures"] = Text(rows)
    document.update(more)
    return document


BATCH = 64
"""States taken from a stream before their rows are written (:func:`iter_rows`,
:func:`iter_csv`): the rows' code and tables stay in the processor's caches from one row
to the next instead of being evicted by the states' solves in between (10 000 rows of
the 4-tube sweep in ``predict --json``: 0.51 -> 0.40 s CPU). The states are made in the
same order; 64 of them are a few hundred kB."""


def _batches(states: Iterable[PressureState]) -> Iterator[list[PressureState]]:
    """``states`` in lists of up to :data:`BATCH`, in their order."""
    it = iter(states)
    while batch := list(itertools.islice(it, BATCH)):
        yield batch


def iter_rows(states: Iterable[PressureState]) -> Iterator[str]:
    """The text of the document's ``pressures`` (``json_text.iter_rows`` of their
    :func:`pressure_row`), a chunk per :data:`BATCH` of states (:func:`row_text` of
    each, by :func:`.row_text.rows_text`: their numbers written together)."""
    inner = NEW_LINE[2]
    between = "," + inner
    start = "[" + inner
    for batch in _batches(states):
        texts = rows_text(batch)
        texts[0] = start + texts[0]
        yield between.join(texts)
        start = between
    yield "[]" if start != between else NEW_LINE[1] + "]"


def to_json(prediction: NetworkPrediction) -> str:
    """JSON text (indented, ends with a newline)."""
    return json.dumps(to_dict(prediction), indent=2, ensure_ascii=False) + "\n"


TUBE_COLUMNS = (
    ("p_star", "P*"),
    ("phi_deg", "φ\n(deg)"),
    ("phi_used_deg", "φ seams\n(deg)"),
    ("curls_to", "curls\nto"),
    ("w_eff_mm", "W_eff\n(mm)"),
    ("h_eff_mm", "H_eff\n(mm)"),
    ("curvature_per_m", "κ0\n(1/m)"),
    ("k_junction_n_m_per_rad_m", "K junct.\n(N·m/rad/m)"),
)
NETWORK_COLUMNS = (
    ("curvature_per_m", "κ mean\n(1/m)"),
    ("radius_mm", "R\n(mm)"),
    ("max_curvature_per_m", "|κ| max\n(1/m)"),
    ("shrink_ratio", "L/L0"),
    ("end_to_end_mm", "L\n(mm)"),
    ("k_seam_min_n_m_per_rad_m", "K seam min\n(N·m/rad/m)"),
)
HELIX_COLUMNS = (
    ("alpha_deg", "α\n(deg)"),
    ("radius_mm", "radius\n(mm)"),
    ("pitch_mm", "pitch\n(mm)"),
    ("contraction", "contraction"),
)
PRESSURE_HEADER = "P\n(kPa)"


def _tube_label(first: int, last: int) -> str:
    return str(first) if first == last else f"{first}-{last}"


def tables(prediction: NetworkPrediction) -> tuple[TableSpec, ...]:
    """Tube, network and helix tables (consecutive tubes whose cells read the same share a row)."""
    data = to_dict(prediction)
    keys = [k for k, _ in TUBE_COLUMNS]
    tube_rows, net_rows, helix_rows = [], [], []
    for entry in data["pressures"]:
        p = cell(entry["pressure_kpa"])
        groups: list[list[tuple[int, tuple[str, ...]]]] = []
        for row in entry["tubes"]:
            cells = tuple(cell(row[k]) for k in keys)
            if groups and groups[-1][-1][1] == cells:
                groups[-1].append((row["tube"], cells))
            else:
                groups.append([(row["tube"], cells)])
        for group in groups:
            label = _tube_label(group[0][0], group[-1][0])
            tube_rows.append((p, label) + group[0][1])
        net = entry["network"]
        contact = f"{net['seams_in_contact']}/{net['seams']}"
        net_rows.append(
            (p,)
            + tuple(cell(net[k]) for k, _ in NETWORK_COLUMNS)
            + (contact, "yes" if net["closes_on_itself"] else "no")
        )
        for h in entry["helices"]:
            helix_rows.append((p, h["zone"]) + tuple(cell(h[k]) for k, _ in HELIX_COLUMNS))
    specs = [
        TableSpec(
            f"{prediction.design}: tubes",
            (PRESSURE_HEADER, "tubes") + tuple(h for _, h in TUBE_COLUMNS),
            tuple(tube_rows),
            keys=2,
            left=(1, 5),
        ),
        TableSpec(
            f"{prediction.design}: network",
            (PRESSURE_HEADER,)
            + tuple(h for _, h in NETWORK_COLUMNS)
            + ("seams in\ncontact", "closes"),
            tuple(net_rows),
            keys=1,
            left=(len(NETWORK_COLUMNS) + 2,),
        ),
    ]
    if helix_rows:
        specs.append(
            TableSpec(
                f"{prediction.design}: helix zones",
                (PRESSURE_HEADER, "zone") + tuple(h for _, h in HELIX_COLUMNS),
                tuple(helix_rows),
                keys=2,
                left=(1,),
            )
        )
    return tuple(specs)


def contact_lines(prediction: NetworkPrediction) -> tuple[str, ...]:
    """One line per group of consecutive seams with the same first contact."""
    lines, data = [], to_dict(prediction)["contacts"]
    rounded = [{k: (cell(v) if k != "seam" else v) for k, v in c.items()} for c in data]
    groups: list[list[dict]] = []
    for c in rounded:
        same = groups and {k: v for k, v in groups[-1][-1].items() if k != "seam"} == {
            k: v for k, v in c.items() if k != "seam"
        }
        groups[-1].append(c) if same else groups.append([c])
    for g in groups:
        c, label = g[0], _tube_label(g[0]["seam"], g[-1]["seam"])
        label = ("seam " if len(g) == 1 else "seams ") + label
        if c["pressure_kpa"] == "-":
            limit = c["searched_up_to_kpa"]
            tail = f" up to {limit} kPa" if limit != "-" else ""
            lines.append(f"{label}: no contact between neighbours{tail}")
        else:
            lines.append(
                f"{label}: neighbours first touch at {c['pressure_kpa']} kPa "
                f"(P* = {c['p_star_below']}/{c['p_star_above']}, "
                f"φ = {c['phi_below_deg']}/{c['phi_above_deg']} deg)"
            )
    return tuple(lines) + self_contact_lines(prediction)


def self_contact_lines(prediction: NetworkPrediction) -> tuple[str, ...]:
    """One short line per pressure at which the network rolls up: which tubes touch, how hard."""
    lines = []
    for state in prediction.states:
        sc = state.self_contact
        if sc is None or not sc.rolled:
            continue
        pairs = ", ".join(f"{c.tube_a}/{c.tube_b} {cell(c.force)} N/m" for c in sc.contacts)
        lines.append(f"rolls up at {cell(state.pressure / 1e3)} kPa: tubes touching {pairs}")
    return tuple(lines)


__all__ += ["contact_lines", "self_contact_lines"]


def to_csv(prediction: NetworkPrediction) -> str:
    """CSV text: one row per pressure and tube, network columns repeated on each row.

    Full precision; ``edge_u0_mm``... give the centre line at the tube's two edges.
    A tube column named as a network column is prefixed ``tube_``
    (``tube_curvature_per_m``; ``curvature_per_m`` is the network's).
    """
    return "".join(iter_csv(prediction))


def iter_csv(prediction: NetworkPrediction | Iterable[PressureState]) -> Iterator[str]:
    """:func:`to_csv` in chunks, a :data:`BATCH` of pressures' lines each (made as they
    are written); of a prediction or of its states (:func:`csv_text` of each; the header
    with the first line)."""
    states = prediction.states if isinstance(prediction, NetworkPrediction) else prediction
    header = CSV_HEADER
    for batch in _batches(states):
        text = "".join(csv_texts(batch))
        if header and text:
            text, header = header + text, ""
        yield text


def measured_marker(design: Design) -> Callable[[Any], Any]:
    """``validity.with_measured_sheets`` for one state at a time (or for a prediction's own
    ``warnings``): each slender-sheet warning told whether its sheet was measured (a
    notice met again, as a sweep's states share them, marked as before: the same copy)."""
    from tubenet_cli.network.validity import measured_faces
    from tubenet_cli.notices import SLENDER

    faces = measured_faces(design)
    seen: dict[int, tuple[Any, Any]] = {}  # id(notice) -> (the notice, it marked)

    def marked(n: Any) -> Any:
        known = seen.get(id(n))
        if known is not None and known[0] is n:
            return known[1]
        out = n
        if n.code == SLENDER and n.measured != (n.sheet in faces):
            out = dataclasses.replace(n, measured=n.sheet in faces)
        if len(seen) >= 4096:
            seen.clear()
        seen[id(n)] = (n, out)  # the notice kept: its id not another's
        return out

    def mark(item: Any) -> Any:
        notices = item.warnings
        if not notices:
            return item
        new = tuple(map(marked, notices))  # unchanged notices kept: with_measured_sheets's
        if all(map(operator.is_, new, notices)):
            return item
        return dataclasses.replace(item, warnings=new)

    return mark


def spool_text(chunks: Iterable[str]) -> Any:
    """The chunks written to a rewound spool (memory up to ``io.SPOOL``, then a temporary
    file, gone once closed); nothing is left if making them fails."""
    import tempfile

    from tubenet_cli.io import SPOOL, write_chunks

    spool = tempfile.SpooledTemporaryFile(max_size=SPOOL, mode="w+", encoding="utf-8", newline="")
    try:
        write_chunks(spool, chunks)
        spool.seek(0)
    except BaseException:
        spool.close()
        raise
    return spool


def spooled_chunks(spool: Any) -> Iterator[str]:
    """The text of a :func:`spool_text` spool in 1 MB chunks; closes it once read."""
    try:
        while block := spool.read(1 << 20):
            yield block
    finally:
        spool.close()

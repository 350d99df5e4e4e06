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
"""

from __future__ import annotations

import csv
import dataclasses
import io
import itertools
import json
import math
from array import array
from collections.abc import Callable, Iterable, Iterator
from typing import Any

import numpy as np

from tubenet_cli.design.layout import Design
from tubenet_cli.json_text import scalar_text, value_text
from tubenet_cli.network.predict import NetworkPrediction, PressureState
from tubenet_cli.network.warning_report import run_warnings
from tubenet_cli.notices import as_dict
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


def _side(curl: int) -> str:
    return {1: "recto", -1: "verso", 0: "none"}[curl]


def _tube_row(state: PressureState, i: int) -> dict:
    t = state.tubes[i]
    n = len(state.tubes)
    used = [t.phi_bottom] if i > 0 else []
    used += [t.phi_top] if i < n - 1 else []
    return {
        "tube": t.index,
        "zone": t.zone,
        "p_star": _r(t.p_star),
        "phi_deg": _r(math.degrees(t.phi)),
        "phi_used_deg": _r(math.degrees(min(used) if used else t.phi)),
        "curls_to": _side(t.curl),
        "w_eff_mm": _r(t.w_eff, 1e3),
        "h_eff_mm": _r(t.h_eff, 1e3),
        "w_eff_used_mm": _r(t.w_eff_used, 1e3),
        "h_eff_used_mm": _r(t.h_eff_used, 1e3),
        "curvature_per_m": _r(t.curl * abs(t.kappa0)),  # > 0 towards recto
        "k_junction_n_m_per_rad_m": _r(t.stiffness),
        "regime": t.regime,
        "kappa0_per_m": _r(t.kappa0),  # old, unsigned: this release only
        "k_junction_nm_per_rad_m": _r(t.stiffness),  # old name: this release only
    }


def _network_row(state: PressureState) -> dict:
    chain, seams = state.chain, state.seams
    return {
        "curvature_per_m": _r(chain.mean_curvature),
        "radius_mm": _r(chain.radius, 1e3),
        "max_curvature_per_m": _r(max((abs(s.curvature) for s in seams), default=None)),
        "shrink_ratio": _r(chain.shrink_ratio),
        "end_to_end_mm": _r(chain.end_to_end, 1e3),
        "wrap_deg": _r(math.degrees(chain.wrap)),
        "closes_on_itself": chain.closed,
        "seams_in_contact": sum(s.in_contact for s in seams),
        "seams": len(seams),
        "k_seam_min_n_m_per_rad_m": _r(min((s.stiffness for s in seams), default=None)),
        "k_seam_min_nm_per_rad_m": _r(min((s.stiffness for s in seams), default=None)),  # old
        "centre_line_mm": [[float(u) * 1e3, float(z) * 1e3] for u, z in chain.vertices],
    }


def _self_contact_row(state: PressureState) -> dict | None:
    """``self_contact``: rolled or not, the touching pairs and their forces (None: not computed)."""
    sc = state.self_contact
    if sc is None:
        return None
    return {
        "rolled": sc.rolled,
        "first_self_contact_kpa": _r(sc.first_pressure, 1e-3),
        "contacts": [
            {
                "tube_a": c.tube_a,
                "tube_b": c.tube_b,
                "seam": c.seam,
                "force_n_per_m": _r(c.force),
                "gap_mm": _r(c.gap, 1e3),
                "point_a_mm": [float(x) * 1e3 for x in c.point_a],
                "point_b_mm": [float(x) * 1e3 for x in c.point_b],
            }
            for c in sc.contacts
        ],
        "capsule_radius_mm": [r * 1e3 for r in sc.radii],
        "balance_residual_n_m_per_m": _r(sc.balance_residual),
        "neighbour_moment_n_m_per_m": [_r(m) for m in sc.seam_reactions],
        "unrolled_centre_line_mm": [
            [float(u) * 1e3, float(z) * 1e3] for u, z in sc.unrolled.vertices
        ],
    }


def pressure_row(state: PressureState) -> dict:
    """One entry of ``pressures`` in the JSON (:func:`to_dict`)."""
    return {
        "pressure_kpa": _r(state.pressure, 1e-3),
        "network": _network_row(state),
        "tubes": [_tube_row(state, i) for i in range(len(state.tubes))],
        "seams": [
            {
                "seam": s.seam,
                "turn_deg": _r(math.degrees(s.turn)),
                "curvature_per_m": _r(s.curvature),
                "in_contact": s.in_contact,
                "k_seam_n_m_per_rad_m": _r(s.stiffness),
                "k_seam_free_n_m_per_rad_m": _r(s.stiffness_free),
                "opening_turn_deg": (
                    None if s.opening_turn is None else _r(math.degrees(s.opening_turn))
                ),
                "k_seam_nm_per_rad_m": _r(s.stiffness),  # old names: this release
                "k_seam_free_nm_per_rad_m": _r(s.stiffness_free),
            }
            for s in state.seams
        ],
        "helices": [
            {
                "zone": name,
                "alpha_deg": _r(math.degrees(h.alpha)),
                "radius_mm": _r(h.radius, 1e3),
                "pitch_mm": _r(h.pitch, 1e3),
                "contraction": _r(h.contraction),
            }
            for name, h in state.helices
        ],
        "warnings": [as_dict(n) for n in state.warnings],
        "self_contact": _self_contact_row(state),
    }


_NL = tuple("\n" + "  " * k for k in range(16))  # a new line at nesting k


def _template(keys: tuple[str, ...], level: int) -> str:
    """The text of a dict of these keys at nesting ``level``, a ``%s`` for each value."""
    inner = _NL[level + 1]
    items = (f"{'{' if i == 0 else ','}{inner}{json.dumps(k)}: %s" for i, k in enumerate(keys))
    return "".join(items) + _NL[level] + "}"


def _list(texts: list[str], level: int) -> str:
    """The text of a list at nesting ``level`` of items already written (at ``level + 1``)."""
    if not texts:
        return "[]"
    inner = _NL[level + 1]
    return "[" + inner + ("," + inner).join(texts) + _NL[level] + "]"


_repr = float.__repr__


def _num(value: float | None) -> str:
    """The text of ``_r(value)`` (a finite float, the common case, quickly: x - x is 0
    for finite x only)."""
    if type(value) is float and value - value == 0.0:
        return _repr(value)
    return scalar_text(_r(value))


def _mm(value: float | None) -> str:
    """The text of ``_r(value, 1e3)``."""
    if type(value) is float:
        scaled = value * 1e3
        if scaled - scaled == 0.0:
            return _repr(scaled)
    return scalar_text(_r(value, 1e3))


def _kpa(value: float | None) -> str:
    """The text of ``_r(value, 1e-3)`` (``units.scaled``: divided by 1000)."""
    if type(value) is float:
        scaled = value / 1000
        if scaled - scaled == 0.0:
            return _repr(scaled)
    return scalar_text(_r(value, 1e-3))


def _floats(values: list[float]) -> list[str]:
    """The texts of floats as they are (``json``'s: NaN and infinities by name)."""
    return [_repr(x) if type(x) is float and x - x == 0.0 else scalar_text(x) for x in values]


def _points(vertices: Any, level: int) -> str:
    """The text of ``[[float(u) * 1e3, float(z) * 1e3] for u, z in vertices]`` at ``level``
    (the products those of numpy's float64: the same doubles)."""
    inner, close = _NL[level + 2], _NL[level + 1] + "]"
    points = np.asarray(vertices, dtype=float)
    if points.ndim != 2 or points.shape[1] != 2:  # not a centre line: as the row has it
        return value_text([[float(u) * 1e3, float(z) * 1e3] for u, z in vertices], level)
    flat = _floats((points * 1e3).ravel().tolist())
    texts = [
        "[" + inner + flat[i] + "," + inner + flat[i + 1] + close for i in range(0, len(flat), 2)
    ]
    return _list(texts, level)


_ROW = _template(
    ("pressure_kpa", "network", "tubes", "seams", "helices", "warnings", "self_contact"), 2
)
_NETWORK_KEYS = (  # a row's "network" in its order; the CSV's network columns but the last
    "curvature_per_m",
    "radius_mm",
    "max_curvature_per_m",
    "shrink_ratio",
    "end_to_end_mm",
    "wrap_deg",
    "closes_on_itself",
    "seams_in_contact",
    "seams",
    "k_seam_min_n_m_per_rad_m",
    "k_seam_min_nm_per_rad_m",
    "centre_line_mm",
)
_NETWORK = _template(_NETWORK_KEYS, 3)
_TUBE = _template(
    (
        "tube",
        "zone",
        "p_star",
        "phi_deg",
        "phi_used_deg",
        "curls_to",
        "w_eff_mm",
        "h_eff_mm",
        "w_eff_used_mm",
        "h_eff_used_mm",
        "curvature_per_m",
        "k_junction_n_m_per_rad_m",
        "regime",
        "kappa0_per_m",
        "k_junction_nm_per_rad_m",
    ),
    4,
)
_SEAM = _template(
    (
        "seam",
        "turn_deg",
        "curvature_per_m",
        "in_contact",
        "k_seam_n_m_per_rad_m",
        "k_seam_free_n_m_per_rad_m",
        "opening_turn_deg",
        "k_seam_nm_per_rad_m",
        "k_seam_free_nm_per_rad_m",
    ),
    4,
)
_HELIX = _template(("zone", "alpha_deg", "radius_mm", "pitch_mm", "contraction"), 4)
_CONTACT = _template(
    ("tube_a", "tube_b", "seam", "force_n_per_m", "gap_mm", "point_a_mm", "point_b_mm"), 5
)
_SELF_CONTACT = _template(
    (
        "rolled",
        "first_self_contact_kpa",
        "contacts",
        "capsule_radius_mm",
        "balance_residual_n_m_per_m",
        "neighbour_moment_n_m_per_m",
        "unrolled_centre_line_mm",
    ),
    3,
)
_NOTICES: dict[Any, str] = {}  # a notice's text in a row (a sweep repeats them)


def _notice_text(notice: Any) -> str:
    """The text of ``as_dict(notice)`` in a row (nesting 4), cached: equal notices, the
    same text (their numbers' types too: equal notices of 200 and 200.0 are their own)."""
    key = (notice, type(notice.threshold), type(notice.value), type(notice.angle))
    text = _NOTICES.get(key)
    if text is None:
        if len(_NOTICES) >= 4096:
            _NOTICES.clear()
        text = _NOTICES[key] = value_text(as_dict(notice), 4)
    return text


def _general_row(state: PressureState) -> str:
    """:func:`row_text` of any state, a value at a time (``_num``, ``_mm``...): the rows
    :func:`_fast_row` leaves (non-finite or missing numbers, numpy scalars, negative
    zeros...)."""
    tubes, seams = state.tubes, state.seams
    chain = state.chain
    n = len(tubes)
    network = _NETWORK % (
        _num(chain.mean_curvature),
        _mm(chain.radius),
        _num(max((abs(s.curvature) for s in seams), default=None)),
        _num(chain.shrink_ratio),
        _mm(chain.end_to_end),
        _num(math.degrees(chain.wrap)),
        scalar_text(chain.closed),
        scalar_text(sum(s.in_contact for s in seams)),
        scalar_text(len(seams)),
        _num(min((s.stiffness for s in seams), default=None)),
        _num(min((s.stiffness for s in seams), default=None)),
        _points(chain.vertices, 4),
    )
    tube_texts = []
    for i, t in enumerate(tubes):
        used = [t.phi_bottom] if i > 0 else []
        used += [t.phi_top] if i < n - 1 else []
        stiffness = _num(t.stiffness)
        tube_texts.append(
            _TUBE
            % (
                scalar_text(t.index),
                scalar_text(t.zone),
                _num(t.p_star),
                _num(math.degrees(t.phi)),
                _num(math.degrees(min(used) if used else t.phi)),
                scalar_text(_side(t.curl)),
                _mm(t.w_eff),
                _mm(t.h_eff),
                _mm(t.w_eff_used),
                _mm(t.h_eff_used),
                _num(t.curl * abs(t.kappa0)),
                stiffness,
                scalar_text(t.regime),
                _num(t.kappa0),
                stiffness,
            )
        )
    seam_texts = []
    for sm in seams:
        k, k_free = _num(sm.stiffness), _num(sm.stiffness_free)
        seam_texts.append(
            _SEAM
            % (
                scalar_text(sm.seam),
                _num(math.degrees(sm.turn)),
                _num(sm.curvature),
                scalar_text(sm.in_contact),
                k,
                k_free,
                "null" if sm.opening_turn is None else _num(math.degrees(sm.opening_turn)),
                k,
                k_free,
            )
        )
    helix_texts = [
        _HELIX
        % (
            scalar_text(name),
            _num(math.degrees(h.alpha)),
            _mm(h.radius),
            _mm(h.pitch),
            _num(h.contraction),
        )
        for name, h in state.helices
    ]
    notices = [_notice_text(notice) for notice in state.warnings]
    return _ROW % (
        _kpa(state.pressure),
        network,
        _list(tube_texts, 3),
        _list(seam_texts, 3),
        _list(helix_texts, 3),
        _list(notices, 3),
        _self_contact_text(state),
    )


_LIMIT = 4096  # templates kept (beyond, or beyond _BUDGET: all forgotten, made again)
_BUDGET = 1 << 25  # their text and keys, about 32 MB (a 3000-tube row's template is 3.5 MB)


class _Templates:
    """Templates by row shape (a sweep repeats a few shapes), bounded in number
    (:data:`_LIMIT`) and in size (:data:`_BUDGET`: a network of many tubes may have a
    shape of its own at each pressure)."""

    def __init__(self) -> None:
        self.made: dict[tuple, Any] = {}
        self.size = 0  # characters of the templates, 16 per item of their keys

    def get(self, key: tuple) -> Any:
        return self.made.get(key)

    def add(self, key: tuple, template: Any, text: str) -> Any:
        size = len(text) + 16 * len(key)
        if len(self.made) >= _LIMIT or self.size + size > _BUDGET:
            self.made.clear()
            self.size = 0
        self.made[key] = template
        self.size += size
        return template


_ROWS = _Templates()  # a row's shape -> its template
_NEGATIVE_ZERO = array("d", [-0.0]).tobytes()
_DOUBLE = len(_NEGATIVE_ZERO)


def row_text(state: PressureState) -> str:
    """The text of :func:`pressure_row` as an item of the document's ``pressures`` (nesting
    2): what ``json_text`` writes for it, made from the state without the row's dicts
    (``tests/network/test_row_text.py`` compares the two): by :func:`_fast_row` where it
    can, else a value at a time."""
    text = _fast_row(state)
    return _general_row(state) if text is None else text


def _fast_row(state: PressureState) -> str | None:
    """:func:`row_text` of a state whose numbers are all finite and of a float's value (the
    common case), else None (:func:`_gather`, :func:`_number_texts`): the row's template,
    made once per shape (:data:`_ROWS`), given the texts of its numbers."""
    gathered = _gather(state, True)
    if gathered is None:
        return None
    values, shape, has_radius, notices = gathered
    texts = _number_texts(values)
    if texts is None:
        return None
    key = (*shape, *map(type, shape))  # equal values of other types are other shapes
    template = _ROWS.get(key)
    if template is None:
        template = _row_template(state, has_radius, notices)
        _ROWS.add(key, template, template)
    return template % texts


def _gather(state: PressureState, whole: bool) -> tuple[list, list, bool, list[str]] | None:
    """The numbers of a state's row in the order of its text, scaled as ``_num``, ``_mm``,
    ``_kpa`` and ``_points`` scale them (``pressure_kpa``, then ``network``, ``tubes`` and
    ``seams``; with ``whole``, ``helices`` and ``self_contact`` too), with its shape:
    everything else the text depends on (counts, names, integers, booleans, which numbers
    are null, the notices' texts). None for a state the general path must write (an
    error met here is its to raise) or not a centre line of points."""
    try:
        degrees = math.degrees
        tubes, seams, chain = state.tubes, state.seams, state.chain
        n = len(tubes)
        vertices = np.asarray(chain.vertices, dtype=float)
        if vertices.ndim != 2 or vertices.shape[1] != 2:
            return None
        radius = chain.radius
        has_radius = radius - radius == 0.0  # finite (else null)
        notices = [_notice_text(notice) for notice in state.warnings] if whole else []
        shape: list[Any] = [n, len(seams), len(vertices), len(notices), has_radius, chain.closed]
        seam_values: list[Any] = []
        for sm in seams:
            k, k_free, opening = sm.stiffness, sm.stiffness_free, sm.opening_turn
            shape += (sm.seam, sm.in_contact, opening is None)
            seam_values += (degrees(sm.turn), sm.curvature, k, k_free)
            if opening is not None:
                seam_values.append(degrees(opening))
            seam_values += (k, k_free)
        values: list[Any] = [state.pressure / 1000, chain.mean_curvature]
        if has_radius:
            values.append(radius * 1e3)
        if seams:
            values.append(max([abs(sm.curvature) for sm in seams]))
        values += (chain.shrink_ratio, chain.end_to_end * 1e3, degrees(chain.wrap))
        if seams:
            k_min = min([sm.stiffness for sm in seams])
            values += (k_min, k_min)
        centre = [x * 1e3 for x in vertices.ravel().tolist()]  # numpy's products: the same
        values += centre
        last = n - 1
        for i, t in enumerate(tubes):
            if n == 1:
                used = t.phi
            elif i == 0:
                used = t.phi_top
            elif i == last:
                used = t.phi_bottom
            else:
                used = min(t.phi_bottom, t.phi_top)
            k, kappa0 = t.stiffness, t.kappa0
            shape += (t.index, t.zone, t.curl, t.regime)
            values += (
                t.p_star,
                degrees(t.phi),
                degrees(used),
                t.w_eff * 1e3,
                t.h_eff * 1e3,
                t.w_eff_used * 1e3,
                t.h_eff_used * 1e3,
                t.curl * abs(kappa0),
                k,
                kappa0,
                k,
            )
        values += seam_values
        if whole:
            shape += notices
            shape.append(len(state.helices))
            for name, h in state.helices:
                shape.append(name)
                values += (degrees(h.alpha), h.radius * 1e3, h.pitch * 1e3, h.contraction)
            sc = state.self_contact
            same = sc is not None and sc.unrolled is chain  # not rolled: the same numbers
            if not _gather_self_contact(sc, values, shape, centre if same else None):
                return None
    except Exception:  # the general path writes it, or raises its own error
        return None
    return values, shape, has_radius, notices


def _gather_self_contact(sc: Any, values: list, shape: list, centre: list | None) -> bool:
    """:func:`_gather` of ``self_contact`` (False: not points where the row has points;
    ``centre``: the centre line's numbers if its unrolled chain is the state's)."""
    if sc is None:
        shape.append(None)
        return True
    first = sc.first_pressure
    has_first = first is not None and first - first == 0.0
    unrolled = np.asarray(sc.unrolled.vertices, dtype=float)
    if unrolled.ndim != 2 or unrolled.shape[1] != 2:
        return False
    shape += (
        sc.rolled,
        has_first,
        len(sc.contacts),
        len(sc.radii),
        len(sc.seam_reactions),
        len(unrolled),
    )
    if has_first:
        values.append(first / 1000)
    for c in sc.contacts:
        a = np.asarray(c.point_a, dtype=float)
        b = np.asarray(c.point_b, dtype=float)
        if a.ndim != 1 or b.ndim != 1:
            return False
        shape += (c.tube_a, c.tube_b, c.seam, len(a), len(b))
        values += (c.force, c.gap * 1e3)
        values += [x * 1e3 for x in a.tolist()]
        values += [x * 1e3 for x in b.tolist()]
    values += [r * 1e3 for r in sc.radii]
    values.append(sc.balance_residual)
    values += sc.seam_reactions
    values += [x * 1e3 for x in unrolled.ravel().tolist()] if centre is None else centre
    return True


def _number_texts(values: list) -> tuple[str, ...] | None:
    """The text of each of ``values``, each distinct number written once (``repr`` of
    their list: each one's ``float.__repr__``); None unless all are finite and the
    distinct ones floats.

    Values equal as numbers share an entry: an integer or numpy scalar equal to a float
    has that float's text, which is what ``_r`` (``float(x * factor)``) writes for it.
    -0.0 equals 0.0 but has a text of its own: where there is one, each zero is written
    on its own. Non-finite numbers are null or NaN by their place: the general path's."""
    try:
        if not math.isfinite(sum(values)):  # NaN, an infinity (or an overflowing sum)
            return None
        distinct = list(dict.fromkeys(values))
        if set(map(type, distinct)) != {float}:
            return None
        texts = dict(zip(distinct, repr(distinct)[1:-1].split(", "), strict=True))
        if 0.0 in texts and _negative_zero(values):  # each zero its own sign's text
            return tuple(repr(float(x)) if x == 0.0 else texts[x] for x in values)
    except Exception:  # not numbers (None...): the general path's
        return None
    return tuple(map(texts.__getitem__, values))


def _negative_zero(values: list) -> bool:
    """Whether a -0.0 is among ``values`` (its bytes at the start of one of theirs)."""
    data = array("d", values).tobytes()
    at = data.find(_NEGATIVE_ZERO)
    while at >= 0:
        if at % _DOUBLE == 0:
            return True
        at = data.find(_NEGATIVE_ZERO, at + 1)
    return False


_S = "%s"  # a number's place in a template


def _literal(value: object) -> str:
    """A value's JSON text in a template (its ``%`` doubled)."""
    return scalar_text(value).replace("%", "%%")


def _places(count: int, level: int) -> str:
    """A list of ``count`` numbers at nesting ``level`` in a template."""
    return _list([_S] * count, level)


def _point_places(count: int, level: int) -> str:
    """:func:`_points` of ``count`` points at ``level`` in a template."""
    inner = _NL[level + 2]
    point = "[" + inner + _S + "," + inner + _S + _NL[level + 1] + "]"
    return _list([point] * count, level)


def _row_template(state: PressureState, has_radius: bool, notices: list[str]) -> str:
    """The text of :func:`row_text` with ``%s`` for each number :func:`_gather` gathers,
    in its order; everything else as :func:`_general_row` writes it (``%`` doubled)."""
    tubes, seams, chain, sc = state.tubes, state.seams, state.chain, state.self_contact
    some = _S if seams else "null"
    network = _NETWORK % (
        _S,
        _S if has_radius else "null",
        some,
        _S,
        _S,
        _S,
        _literal(chain.closed),
        _literal(sum(s.in_contact for s in seams)),
        _literal(len(seams)),
        some,
        some,
        _point_places(len(chain.vertices), 4),
    )
    tube_texts = [
        _TUBE
        % (
            _literal(t.index),
            _literal(t.zone),
            *(_S,) * 3,
            _literal(_side(t.curl)),
            *(_S,) * 6,
            _literal(t.regime),
            _S,
            _S,
        )
        for t in tubes
    ]
    seam_texts = [
        _SEAM
        % (
            _literal(sm.seam),
            _S,
            _S,
            _literal(sm.in_contact),
            _S,
            _S,
            "null" if sm.opening_turn is None else _S,
            _S,
            _S,
        )
        for sm in seams
    ]
    helix_texts = [_HELIX % (_literal(name), _S, _S, _S, _S) for name, _ in state.helices]
    if sc is None:
        self_contact = "null"
    else:
        first = sc.first_pressure
        contacts = [
            _CONTACT
            % (
                _literal(c.tube_a),
                _literal(c.tube_b),
                _literal(c.seam),
                _S,
                _S,
                _places(len(c.point_a), 6),
                _places(len(c.point_b), 6),
            )
            for c in sc.contacts
        ]
        self_contact = _SELF_CONTACT % (
            _literal(sc.rolled),
            _S if first is not None and first - first == 0.0 else "null",
            _list(contacts, 4),
            _places(len(sc.radii), 4),
            _S,
            _places(len(sc.seam_reactions), 4),
            _point_places(len(sc.unrolled.vertices), 4),
        )
    return _ROW % (
        _S,
        network,
        _list(tube_texts, 3),
        _list(seam_texts, 3),
        _list(helix_texts, 3),
        _list([text.replace("%", "%%") for text in notices], 3),
        self_contact,
    )


def _self_contact_text(state: PressureState) -> str:
    """The text of :func:`_self_contact_row` at nesting 3."""
    sc = state.self_contact
    if sc is None:
        return "null"
    contacts = [
        _CONTACT
        % (
            scalar_text(c.tube_a),
            scalar_text(c.tube_b),
            scalar_text(c.seam),
            _num(c.force),
            _mm(c.gap),
            _list(_floats((np.asarray(c.point_a, dtype=float) * 1e3).tolist()), 6),
            _list(_floats((np.asarray(c.point_b, dtype=float) * 1e3).tolist()), 6),
        )
        for c in sc.contacts
    ]
    return _SELF_CONTACT % (
        scalar_text(sc.rolled),
        _kpa(sc.first_pressure),
        _list(contacts, 4),
        _list(_floats([r * 1e3 for r in sc.radii]), 4),
        _num(sc.balance_residual),
        _list([_num(m) for m in sc.seam_reactions], 4),
        _points(sc.unrolled.vertices, 4),
    )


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
    :func:`pressure_row`), a row a chunk (:func:`row_text`; the states taken
    :data:`BATCH` at a time)."""
    inner = _NL[2]
    first = True
    for batch in _batches(states):
        for state in batch:
            yield ("[" if first else ",") + inner + row_text(state)
            first = False
    yield "[]" if first else _NL[1] + "]"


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
    """:func:`to_csv` in chunks, one pressure's rows each (made as they are written); of a
    prediction or of its states (:func:`csv_text` of each, taken :data:`BATCH` at a
    time; the header with the first line)."""
    states = prediction.states if isinstance(prediction, NetworkPrediction) else prediction
    header = _CSV_HEADER
    for batch in _batches(states):
        for state in batch:
            text = csv_text(state)
            if header and text:
                text, header = header + text, ""
            yield text


def csv_text(state: PressureState) -> str:
    """The CSV lines of one pressure, a line per tube (no header): by :func:`_fast_csv`
    where it can, else from :func:`pressure_row` (``tests/network/test_csv_text.py``
    compares the two)."""
    text = _fast_csv(state)
    return _general_csv(state) if text is None else text


_CSV_NETWORK = _NETWORK_KEYS[:-1]  # the network's columns (``centre_line_mm`` is the edges')
_CSV_TUBE = (  # a tube's, named apart from the network's
    "tube",
    "zone",
    "p_star",
    "phi_deg",
    "phi_used_deg",
    "curls_to",
    "w_eff_mm",
    "h_eff_mm",
    "w_eff_used_mm",
    "h_eff_used_mm",
    "tube_curvature_per_m",
    "k_junction_n_m_per_rad_m",
    "regime",
    "kappa0_per_m",
    "k_junction_nm_per_rad_m",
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


_CSV_HEADER = _csv_line(CSV_COLUMNS)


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


_CSV_ROWS = _Templates()  # a pressure's shape -> (the template of its lines, their picks)


def _fast_csv(state: PressureState) -> str | None:
    """:func:`_general_csv` of a state :func:`_gather` and :func:`_number_texts` take
    (else None): a template per shape (:data:`_CSV_ROWS`) and which of the numbers'
    texts go where (each line repeats the pressure and the network's, and the edges are
    the centre line's points)."""
    gathered = _gather(state, False)
    if gathered is None:
        return None
    values, shape, has_radius, _ = gathered
    if not state.tubes or len(state.chain.vertices) < len(state.tubes) + 1:
        return None
    texts = _number_texts(values)
    if texts is None:
        return None
    key = (*shape, *map(type, shape))
    made = _CSV_ROWS.get(key)
    if made is None:
        made = _csv_template(state, has_radius)
        _CSV_ROWS.add(key, made, made[0])
    template, pick = made
    return template % pick(texts)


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


def measured_marker(design: Design) -> Callable[[Any], Any]:
    """``validity.with_measured_sheets`` for one state at a time (or for a prediction's own
    ``warnings``): each slender-sheet warning told whether its sheet was measured."""
    from tubenet_cli.network.validity import measured_faces
    from tubenet_cli.notices import SLENDER

    faces = measured_faces(design)

    def mark(item: Any) -> Any:
        notices = item.warnings
        marked = tuple(
            dataclasses.replace(n, measured=n.sheet in faces)
            if n.code == SLENDER and n.measured != (n.sheet in faces)
            else n
            for n in notices
        )  # unchanged notices kept: the same values as with_measured_sheets's copies
        if all(a is b for a, b in zip(marked, notices, strict=True)):
            return item
        return dataclasses.replace(item, warnings=marked)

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

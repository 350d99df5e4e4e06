"""One pressure's row as JSON text without its dict: :func:`row_text` writes what
``json_text`` writes for :func:`.pressure_row.pressure_row` (a template per row shape, its
numbers written once but those its pattern finds repeated, :mod:`.row_numbers`;
``tests/network/test_row_text.py``, ``test_row_caches.py`` and ``test_row_patterns.py``
compare the two)."""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterator, Sequence
from itertools import repeat
from operator import mul
from typing import Any

import numpy as np

from tubenet_cli.json_text import scalar_text, value_text
from tubenet_cli.network.predict import PressureState
from tubenet_cli.network.pressure_row import _side
from tubenet_cli.network.row_numbers import (
    Pattern,
    fill,
    pattern_texts,
    patterns_texts,
    template_parts,
)
from tubenet_cli.notices import as_dict
from tubenet_cli.units import display

_r = display  # SI -> the output unit at full precision; None for missing or infinite values

__all__ = ["row_text", "rows_text", "NETWORK_KEYS", "TUBE_KEYS", "NEW_LINE"]


NEW_LINE = tuple("\n" + "  " * k for k in range(16))  # a new line at nesting k
_NL = NEW_LINE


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
NETWORK_KEYS = (  # a row's "network" in its order; the CSV's network columns but the last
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
_NETWORK = _template(NETWORK_KEYS, 3)
TUBE_KEYS = (  # a row's tube in its order (the CSV's tube columns)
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
)
_TUBE = _template(TUBE_KEYS, 4)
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
    same text (their numbers' types too: equal notices of 200 and 200.0 are their own);
    the same notice (a sweep's states share them) found by identity first."""
    seen = _SEEN.get(id(notice))
    if seen is not None and seen[0] is notice:
        return seen[1]
    key = (notice, type(notice.threshold), type(notice.value), type(notice.angle))
    text = _NOTICES.get(key)
    if text is None:
        if len(_NOTICES) >= 4096:
            _NOTICES.clear()
        text = _NOTICES[key] = value_text(as_dict(notice), 4)
    if len(_SEEN) >= 4096:
        _SEEN.clear()
    _SEEN[id(notice)] = (notice, text)  # the notice kept: its id not another's
    return text


_SEEN: dict[int, tuple[Any, str]] = {}  # id(notice) -> (the notice, its text)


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


_ROWS = _Templates()  # a row's shape -> [its template's parts, its numbers' Pattern]


def row_text(state: PressureState) -> str:
    """The text of :func:`pressure_row` as an item of the document's ``pressures`` (nesting
    2): what ``json_text`` writes for it, made from the state without the row's dicts
    (``tests/network/test_row_text.py`` compares the two): by :func:`_fast_row` where it
    can, else a value at a time."""
    text = _fast_row(state)
    return _general_row(state) if text is None else text


def rows_text(states: Sequence[PressureState]) -> list[str]:
    """:func:`row_text` of each state (the rows of a batch), the numbers of the rows
    :func:`_fast_row` writes written together (:func:`.row_numbers.patterns_texts`), up
    to :data:`NUMBERS` of them at a time (:func:`runs`)."""
    rows = []
    for run in runs(states, _made):
        fast = [(one[2], one[1]) for _, one in run if one is not None]
        texts = iter(patterns_texts(fast))
        for state, one in run:
            own = None if one is None else next(texts)
            rows.append(_general_row(state) if one is None or own is None else fill(one[0], own))
    return rows


NUMBERS = 1 << 16
"""Numbers of rows made (gathered, their templates found) before they are written
together (:func:`rows_text`, ``row_csv.csv_texts``): a batch of a sweep's rows at once
(about 100 numbers each), a large network's two or three at a time (a 3000-tube row has
33 000 numbers and may have a template of 3.5 MB of its own)."""


def runs(states: Sequence[PressureState], made: Callable[[Any], Any]) -> Iterator[list]:
    """``(state, made(state))`` of ``states`` in their order, in lists of up to
    :data:`NUMBERS` numbers (``made``'s last item, or None for the general path's)."""
    run: list[tuple[Any, Any]] = []
    size = 0
    for state in states:
        one = made(state)
        run.append((state, one))
        size += 0 if one is None else len(one[-1])
        if size >= NUMBERS:
            yield run
            run, size = [], 0
    if run:
        yield run


def _fast_row(state: PressureState) -> str | None:
    """:func:`row_text` of a state whose numbers are all finite and of a float's value (the
    common case), else None (:func:`_made`, :func:`.row_numbers.pattern_texts`)."""
    one = _made(state)
    if one is None:
        return None
    parts, pattern, values = one
    texts = pattern_texts(values, pattern)
    return None if texts is None else fill(parts, texts)


def _made(state: PressureState) -> tuple[list[str], Pattern, list] | None:
    """The parts of the template of a state's row shape, made once per shape
    (:data:`_ROWS`), its numbers' :class:`.row_numbers.Pattern` and its numbers
    (:func:`_gather`); None for a state the general path writes."""
    gathered = _gather(state, True)
    if gathered is None:
        return None
    values, shape, has_radius, notices = gathered
    key = (*shape, *map(type, shape))  # equal values of other types are other shapes
    made = _ROWS.get(key)
    if made is None:
        template = _row_template(state, has_radius, notices)
        made = _ROWS.add(key, [template_parts(template), Pattern()], template)
    return made[0], made[1], values


_THOUSAND = repeat(1e3)  # map(mul, xs, _THOUSAND): [x * 1e3 for x in xs]
_ARRAY, _FLOAT = np.ndarray, np.dtype(float)


def _point_list(vertices: Any) -> Any:
    """``vertices`` as an array of float points, or None if they are not points."""
    if type(vertices) is not _ARRAY or vertices.dtype != _FLOAT:
        vertices = np.asarray(vertices, dtype=float)
    return vertices if vertices.ndim == 2 and vertices.shape[1] == 2 else None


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
        vertices = _point_list(chain.vertices)
        if vertices is None:
            return None
        radius = chain.radius
        has_radius = radius - radius == 0.0  # finite (else null)
        notices = list(map(_notice_text, state.warnings)) if whole else []
        shape: list[Any] = [n, len(seams), len(vertices), len(notices), has_radius, chain.closed]
        seam_values: list[Any] = []
        for sm in seams:
            k, k_free, opening = sm.stiffness, sm.stiffness_free, sm.opening_turn
            if opening is None:
                shape += (sm.seam, sm.in_contact, True)
                seam_values += (degrees(sm.turn), sm.curvature, k, k_free, k, k_free)
            else:
                shape += (sm.seam, sm.in_contact, False)
                seam_values += (
                    degrees(sm.turn),
                    sm.curvature,
                    k,
                    k_free,
                    degrees(opening),
                    k,
                    k_free,
                )
        values: list[Any] = [state.pressure / 1000, chain.mean_curvature]
        if has_radius:
            values.append(radius * 1e3)
        if seams:
            values.append(max([abs(sm.curvature) for sm in seams]))
        values += (chain.shrink_ratio, chain.end_to_end * 1e3, degrees(chain.wrap))
        if seams:
            k_min = min([sm.stiffness for sm in seams])
            values += (k_min, k_min)
        centre = list(map(mul, vertices.ravel().tolist(), _THOUSAND))  # numpy's: the same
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
    if centre is None:
        unrolled = _point_list(sc.unrolled.vertices)
        if unrolled is None:
            return False
        centre = list(map(mul, unrolled.ravel().tolist(), _THOUSAND))
    contacts, radii, reactions = sc.contacts, sc.radii, sc.seam_reactions
    shape += (sc.rolled, has_first, len(contacts), len(radii), len(reactions), len(centre) // 2)
    if has_first:
        values.append(first / 1000)
    for c in contacts:
        a = np.asarray(c.point_a, dtype=float)
        b = np.asarray(c.point_b, dtype=float)
        if a.ndim != 1 or b.ndim != 1:
            return False
        shape += (c.tube_a, c.tube_b, c.seam, len(a), len(b))
        values += (c.force, c.gap * 1e3)
        values += map(mul, a.tolist(), _THOUSAND)
        values += map(mul, b.tolist(), _THOUSAND)
    values += map(mul, radii, _THOUSAND)
    values.append(sc.balance_residual)
    values += reactions
    values += centre
    return True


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

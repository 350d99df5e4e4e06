"""Model-validity warnings as codes with data, and their wording (one home for both).

The network and design code emit :class:`Notice` values (a code and the data
that triggered it: which tubes, seams or sheet, the threshold and the value);
the report layers (``network/prediction_report.py`` for predict, ``design/checks.py``
for validate) word them with :func:`describe`, so a rule has one wording
wherever it is reported, and JSON carries the code and the fields next to
the words. The load model (``mechanics``) and the design search (``intent``)
return notices of their own codes (:data:`LOAD_CODES`), worded here too; no
layer below the CLI names a command-line option. No click, no rich. Units:
pressures Pa, lengths m, forces N, masses kg, angles rad, ratios bare.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

__all__ = ["Notice", "CODES", "LOAD_CODES", "OUTSIDE_MODEL", "describe", "span", "as_dict"]

SLENDER = "slender-sheet"
CONTACT = "tubes-touch"
CLOSED = "network-closes"
SHORT = "short-tubes"
NO_THICKNESS = "thickness-unknown"
CONTACT_FAILED = "contact-failed"
ROLL_UP_NOT_SOLVED = "roll-up-not-solved"

CODES = (SLENDER, CONTACT, CLOSED, SHORT, NO_THICKNESS, CONTACT_FAILED, ROLL_UP_NOT_SOLVED)
"""Every warning code of a prediction, stable names for scripts (JSON ``code``)."""

OUTSIDE_MODEL = "stiffness-outside-model"
"""The code of the design checks' stiffness findings beyond the cross-section model
(``design.checks.model_range_findings``): warnings for ``validate``, errors for ``predict``."""

# the load model's notes (``mechanics``) and the design search's (``intent``)
CONTACT_NO_OPENING = "contact-without-opening"  # seams: the touching seams
PITCH_IN_PLANE = "pitch-loaded-in-plane"
CHAIN_CLOSED = "chain-closes"
STROKE_UNREACHABLE = "stroke-unreachable"  # value: the span fraction; threshold: the straight one
CHAIN_CROSSES = "chain-crosses"  # count: forces at which it crosses; value: the first, N
STRAIGHT_ALONG_LOAD = "straight-along-load"
SELF_WEIGHT = "self-weight"  # value: the mass, kg; angle: gravity in the load frame
B_EFF_ONE_WAY = "b-eff-needs-one-curl"
B_EFF_OPEN = "b-eff-needs-open-curl"
PULLED_STRAIGHT = "pulled-straight"  # value: the first force, N; threshold: the arc length, m
TARGET_PULLED_STRAIGHT = "target-pulled-straight"  # value: force, N; angle: cantilever direction

LOAD_CODES = (
    CONTACT_NO_OPENING,
    PITCH_IN_PLANE,
    CHAIN_CLOSED,
    STROKE_UNREACHABLE,
    CHAIN_CROSSES,
    STRAIGHT_ALONG_LOAD,
    SELF_WEIGHT,
    B_EFF_ONE_WAY,
    B_EFF_OPEN,
    PULLED_STRAIGHT,
    TARGET_PULLED_STRAIGHT,
)
"""The codes of the load model's notes (``tubenet load``) and of a load target the design
search meets only with a chain pulled straight (``tubenet design``)."""


@dataclass(frozen=True, slots=True)
class Notice:
    """One model-validity warning, as data.

    Attributes:
        code: one of :data:`CODES`.
        tubes: 0-based indices of the tubes concerned (empty: the whole network;
            for ``network-closes``, the tube at the inside end of the rolled spiral).
        seams: interior seams concerned (seam k between tubes k - 1 and k).
        sheet: ``"recto"`` or ``"verso"`` when one sheet is concerned.
        threshold: the limit crossed, in SI (Pa for ``slender-sheet``, for
            ``tubes-touch`` its first contact, for ``network-closes`` the first contact
            between non-neighbours; the L/W ratio for ``short-tubes``; the most tubes
            rolled for ``roll-up-not-solved``), or None.
        value: the design's value compared with the threshold (same unit), or None.
        measured: the sheet concerned is the user's own (not a library entry): the
            advice is then not to measure it.
        count: how many (``chain-crosses``: the forces at which the chain crosses
            itself), or None.
        angle: rad (``self-weight``: gravity in the load frame; ``target-pulled-straight``:
            the cantilever force direction, None for a pull), or None.
    """

    code: str
    tubes: tuple[int, ...] = ()
    seams: tuple[int, ...] = ()
    sheet: str | None = None
    threshold: float | None = None
    value: float | None = None
    measured: bool = False
    count: int | None = None
    angle: float | None = None


def span(indices: Sequence[int], noun: str = "tube") -> str:
    """'tube 3', 'tubes 0-11' or 'tubes 0-2, 5' for sorted indices."""
    runs: list[list[int]] = []
    for i in indices:
        if runs and i == runs[-1][-1] + 1:
            runs[-1].append(i)
        else:
            runs.append([i])
    text = ", ".join(str(r[0]) if len(r) == 1 else f"{r[0]}-{r[-1]}" for r in runs)
    return f"{noun}{'s' if len(indices) > 1 else ''} {text}"


def _kpa(pa: float) -> str:
    return f"{pa / 1e3:.4g} kPa"


def describe(notice: Notice, subject: bool = True) -> str:
    """The warning in words: what holds, where, the threshold and what to do.

    Args:
        notice: the warning.
        subject: start with the tubes/seams/sheet concerned ("tubes 0-11, verso
            sheet: ..."); False when the caller names them itself.
    """
    if notice.code in _LOAD_WORDS:
        return _LOAD_WORDS[notice.code](notice)
    who = []
    if notice.tubes:
        who.append(span(notice.tubes))
    if notice.seams:
        who.append(span(notice.seams, "seam"))
    if notice.sheet:
        who.append(f"{notice.sheet} sheet")
    head = f"{', '.join(who)}: " if subject and who else ""
    code, limit, value = notice.code, notice.threshold, notice.value
    if code == SLENDER and limit is not None:
        advice = (
            "stay below that pressure, or use narrower tubes or a sheet stiffer for its "
            "thickness (the limit grows as B/(W t^2))"
            if notice.measured
            else "measure B and t of this sheet (library values are typical, not yours) or "
            "stay below that pressure"
        )
        body = (
            f"the pressure exceeds this sheet's slenderness limit, {_kpa(limit)} (Supp. D): "
            "the sheet bends at the seams more sharply than the rod model allows for its "
            f"thickness, so expect less curl than predicted and possible creases; {advice}"
        )
    elif code == CONTACT:
        start = f" from {_kpa(limit)}" if limit is not None else ""
        body = (
            f"neighbouring tubes touch{start}: the wall of each neighbour pushes the junction "
            "back, so beyond first contact the junction angle falls and the network uncurls "
            "(rod model with contact, as the paper measures, Supp. E); for more curl, keep "
            "below that pressure or space the tubes (wider seams)"
        )
    elif code == CLOSED and notice.tubes:
        head = ""  # the tube is named in the sentence
        start = f" from {_kpa(limit)}" if limit is not None else ""
        body = (
            f"the network curls past a full turn and rolls up{start}: tube "
            f"{notice.tubes[0]}, at the inside end of the spiral, presses on the tubes of "
            "the turn outside it (frictionless contact between rigid chords; which tubes "
            "touch and how hard: `self_contact` in --json); the shape shown is the rolled "
            "one; for an open curl, lower the pressure or use fewer or narrower tubes"
        )
    elif code == CLOSED:
        body = (
            "the network curls past a full turn: it rolls up, its end tube pressing on the "
            "tubes it meets (the rolled shape is computed by `tubenet predict`); for an "
            "open curl, lower the pressure or use fewer or narrower tubes"
        )
    elif code == ROLL_UP_NOT_SOLVED and limit is not None and value is not None:
        body = (
            "the network curls past a full turn: it rolls up, its end tube pressing on the "
            f"tubes it meets, but tubenet solves the rolled shape only for networks of at most "
            f"{limit:.0f} tubes (this one has {value:.0f}); the shape shown passes through "
            "itself; for an open curl, lower the pressure or use fewer or narrower tubes"
        )
    elif code == SHORT and limit is not None and value is not None:
        body = (
            f"only {value:.3g} widths long (the model assumes L/W > {limit:g}, "
            "Supp. C): near their ends the tubes are held flat, so expect a weaker curl "
            "than predicted; make the tubes longer or narrower"
        )
    elif code == NO_THICKNESS:
        body = (
            "sheet thickness unknown: the slenderness limit (Supp. D) is not checked; "
            "give `thickness` for both sheets"
        )
    elif code == CONTACT_FAILED:
        body = "the contact between neighbours could not be computed (solver failure)"
    else:
        body = code
    return head + body


def _num(x: float | None) -> float:
    assert x is not None, "a load notice without its figure"
    return x


def _target_straight(n: Notice) -> str:
    how = "pull" if n.angle is None else f"cantilever, {math.degrees(n.angle):.4g} deg"
    return (
        f"at {_num(n.value):.4g} N ({how}) the chain is pulled straight: the span is its full"
        " length whatever the design, and seams and sheets are not modelled to stretch or fail"
    )


_LOAD_WORDS: dict[str, Callable[[Notice], str]] = {
    CONTACT_NO_OPENING: lambda n: (
        f"seams {list(n.seams)} touch but the contact model gives no opening angle: their "
        "contact-free stiffness K_eff is used (contact stiffening not modelled)"
    ),
    PITCH_IN_PLANE: lambda n: (
        "zones with a pitch angle are loaded in the plane across their tubes (the helix "
        "is not modelled)"
    ),
    CHAIN_CLOSED: lambda n: "the network curls past a full turn: self-contact is not modelled",
    STROKE_UNREACHABLE: lambda n: (
        f"a span of {_num(n.value):g} x the flat length is beyond the straight "
        f"chain ({_num(n.threshold):.4g} x): no force reaches it"
    ),
    CHAIN_CROSSES: lambda n: (
        f"the loaded chain crosses itself at {n.count} of the forces (from "
        f"{_num(n.value):.4g} N): self-contact is not modelled"
    ),
    STRAIGHT_ALONG_LOAD: lambda n: "the network is straight along the load: no extension at F -> 0",
    SELF_WEIGHT: lambda n: (
        f"self-weight: {_num(n.value) * 1e3:.4g} g under gravity at "
        f"{math.degrees(_num(n.angle)):.4g} deg in the load frame"
    ),
    B_EFF_ONE_WAY: lambda n: "B_eff (Supp. F) needs a network curled one way: not defined here",
    B_EFF_OPEN: lambda n: (
        "B_eff (Supp. F) needs kappa0 L < 2 pi (no self-contact): not defined here"
    ),
    PULLED_STRAIGHT: lambda n: (
        f"from F = {_num(n.value):.4g} N the chain is straight (its span is its arc length,"
        f" {_num(n.threshold) * 1e3:.4g} mm): the rows beyond repeat the straight chain;"
        " seams and sheets are not modelled to stretch or fail, so the network may tear"
        " before such a force"
    ),
    TARGET_PULLED_STRAIGHT: _target_straight,
}
"""The words of each load code (:data:`LOAD_CODES`); the notice names its own seams."""


def as_dict(notice: Notice) -> dict:
    """JSON form: code, fields, message; ``threshold_kpa`` / ``value_kpa`` (pressures),
    ``threshold_length_over_width`` / ``value_length_over_width`` (short tubes) or
    ``threshold_tubes`` / ``value_tubes`` (a roll-up not solved)."""
    out: dict = {
        "code": notice.code,
        "tubes": list(notice.tubes),
        "seams": list(notice.seams),
        "sheet": notice.sheet,
        "threshold": notice.threshold,
        "value": notice.value,
    }
    # the same numbers under keys that carry their unit ("threshold" and "value",
    # unit-less, are kept for this release only)
    if notice.code in (SLENDER, CONTACT, CLOSED):
        for key in ("threshold", "value"):
            if out[key] is not None:
                out[f"{key}_kpa"] = out[key] / 1e3
    elif notice.code == SHORT:
        for key in ("threshold", "value"):
            if out[key] is not None:
                out[f"{key}_length_over_width"] = out[key]
    elif notice.code == ROLL_UP_NOT_SOLVED:
        for key in ("threshold", "value"):
            if out[key] is not None:
                out[f"{key}_tubes"] = out[key]
    out["message"] = describe(notice)
    for key in list(out):
        if isinstance(out[key], float) and not math.isfinite(out[key]):
            out[key] = None
    return out

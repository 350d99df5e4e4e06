"""Model-validity warnings as codes with data, and their wording (one home for both).

The network and design code emit :class:`Notice` values (a code and the data
that triggered it: which tubes, seams or sheet, the threshold and the value);
the report layers (``network/report.py`` for predict, ``design/checks.py``
for validate) word them with :func:`describe`, so a rule has one wording
wherever it is reported, and JSON carries the code and the fields next to
the words. No click, no rich. Units: pressures Pa, lengths m, ratios bare.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

__all__ = ["Notice", "CODES", "describe", "span", "as_dict"]

SLENDER = "slender-sheet"
CONTACT = "tubes-touch"
CLOSED = "network-closes"
SHORT = "short-tubes"
NO_THICKNESS = "thickness-unknown"
CONTACT_FAILED = "contact-failed"
ROLL_UP_NOT_SOLVED = "roll-up-not-solved"

CODES = (SLENDER, CONTACT, CLOSED, SHORT, NO_THICKNESS, CONTACT_FAILED, ROLL_UP_NOT_SOLVED)
"""Every warning code, stable names for scripts (JSON ``code``)."""


@dataclass(frozen=True)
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
    """

    code: str
    tubes: tuple[int, ...] = ()
    seams: tuple[int, ...] = ()
    sheet: str | None = None
    threshold: float | None = None
    value: float | None = None
    measured: bool = False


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

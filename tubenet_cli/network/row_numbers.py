"""The texts of a row's numbers and the templates they fill (``row_text``, ``row_csv``).

:func:`number_texts` writes each distinct number of a row once. :func:`pattern_texts`
does the same without finding the distinct ones: a row shape's :class:`Pattern`
remembers which of its numbers have equalled an earlier one in every row so far (a
sweep's identical tubes, a stiffness written twice, the unrolled centre line of a state
not rolled), checks that they still do, and writes only the others; where one does not,
the row is written by :func:`number_texts` and the pattern forgets it.
:func:`patterns_texts` does it for the rows of a batch, their numbers written together.
Numbers are written by :func:`.float_texts.float_texts` (a list at once). A template is
kept as its literal pieces (:func:`template_parts`), filled by one ``join``.
"""

from __future__ import annotations

import math
from array import array
from collections.abc import Callable, Sequence
from operator import itemgetter
from typing import Any

from tubenet_cli.network.float_texts import float_texts

__all__ = [
    "number_texts",
    "negative_zero",
    "Pattern",
    "pattern_own",
    "pattern_texts",
    "patterns_texts",
    "template_parts",
    "fill",
]

_NEGATIVE_ZERO = array("d", [-0.0]).tobytes()
_DOUBLE = len(_NEGATIVE_ZERO)


def number_texts(values: list) -> tuple[str, ...] | None:
    """The text of each of ``values``, each distinct number written once (each one's
    ``float.__repr__``, by :func:`.float_texts.float_texts`); None unless all are finite
    and the distinct ones floats.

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
        texts = dict(zip(distinct, float_texts(distinct), strict=True))
        if 0.0 in texts and negative_zero(values):  # each zero its own sign's text
            return tuple(repr(float(x)) if x == 0.0 else texts[x] for x in values)
    except Exception:  # not numbers (None...): the general path's
        return None
    return tuple(map(texts.__getitem__, values))


def negative_zero(values: list) -> bool:
    """Whether a -0.0 is among ``values`` (its bytes at the start of one of theirs)."""
    data = array("d", values).tobytes()
    at = data.find(_NEGATIVE_ZERO)
    while at >= 0:
        if at % _DOUBLE == 0:
            return True
        at = data.find(_NEGATIVE_ZERO, at + 1)
    return False


def _getter(places: Sequence[int]) -> Callable[[Sequence], tuple]:
    """The items of a sequence at ``places``, always as a tuple (``itemgetter``'s, fast)."""
    if len(places) == 1:
        (at,) = places
        return lambda items: (items[at],)
    if not places:
        return lambda items: ()
    return itemgetter(*places)


class Pattern:
    """Which of a row shape's numbers have equalled an earlier one (``same[i]``, else
    ``i``) in every row written by :func:`number_texts` so far; zeros never (-0.0 equals
    0.0 but is written on its own)."""

    __slots__ = ("met", "same", "check")

    def __init__(self) -> None:
        self.met = False  # a row of the shape written: learn from the next (a shape met
        # once, as a large network's may be at each pressure, costs nothing more)
        self.same: list[int] | None = None
        # (the repeats, the numbers they repeat, the others, each number's text among theirs)
        self.check: tuple[Callable, Callable, Callable, Callable] | None = None

    def learn(self, values: list) -> None:
        """Keep only what held in ``values`` too (a row :func:`number_texts` wrote)."""
        same = self.same
        if same is None or len(same) != len(values):
            first: dict[Any, int] = {}
            same = [first.setdefault(x, i) if x else i for i, x in enumerate(values)]
        else:
            for i, j in enumerate(same):
                if j != i and not (values[i] and values[i] == values[j]):
                    same[i] = i
        self.same = same
        repeats = [i for i, j in enumerate(same) if j != i]
        others = [i for i, j in enumerate(same) if j == i]
        rank = {i: k for k, i in enumerate(others)}
        self.check = (
            _getter(repeats),
            _getter([same[i] for i in repeats]),
            _getter(others),
            _getter([rank[j] for j in same]),
        )


def pattern_own(values: list, pattern: Pattern) -> tuple[tuple, Callable] | None:
    """The numbers of ``values`` :func:`pattern_texts` writes (``pattern``'s others) and
    what spreads their texts to all places, where its repeats hold (bit for bit: no zero
    among them, where a sign could differ); else None."""
    check = pattern.check
    if check is not None:
        repeats, repeated, others, spread = check
        try:
            again = repeats(values)
            if again == repeated(values) and all(again):
                return others(values), spread
        except Exception:  # not numbers (None...): number_texts decides
            pass
    return None


def _finite_floats(values: Sequence) -> bool:
    """Whether ``values`` are all finite and exactly floats (``float_texts``' own)."""
    return set(map(type, values)) == {float} and math.isfinite(sum(values))


def pattern_texts(values: list, pattern: Pattern) -> tuple[str, ...] | None:
    """:func:`number_texts` of ``values`` (the same texts), writing only the numbers
    ``pattern`` does not find equal to an earlier one, where its repeats still hold
    (:func:`pattern_own`); else :func:`number_texts`, and the pattern learns from the row
    (from its shape's second row on)."""
    found = pattern_own(values, pattern)
    if found is not None and _finite_floats(found[0]):
        return found[1](float_texts(found[0]))
    texts = number_texts(values)
    if texts is not None:
        if pattern.met:
            pattern.learn(values)
        pattern.met = True
    return texts


def patterns_texts(rows: Sequence[tuple[list, Pattern]]) -> list[tuple[str, ...] | None]:
    """:func:`pattern_texts` of each row's values and pattern, in their order, the numbers
    of the rows whose repeats hold written together (one :func:`.float_texts.float_texts`
    of them all, the rows of a batch)."""
    texts: list[tuple[str, ...] | None] = [None] * len(rows)
    pending: list[tuple[int, int, Callable]] = []  # (row, its numbers, its spreading)
    numbers: list[float] = []
    for i, (values, pattern) in enumerate(rows):
        found = pattern_own(values, pattern)
        if found is None:
            texts[i] = pattern_texts(values, pattern)  # the exact way (and learnt from)
        else:
            pending.append((i, len(found[0]), found[1]))
            numbers += found[0]
    if not pending:
        return texts
    if not _finite_floats(numbers):  # one row's not: each on its own
        for i, _, _ in pending:
            texts[i] = pattern_texts(*rows[i])
        return texts
    written, at = float_texts(numbers), 0
    for i, count, spread in pending:
        texts[i] = spread(written[at : at + count])
        at += count
    return texts


def template_parts(template: str) -> list[str]:
    """A ``%s`` template's literal pieces (``%%`` as ``%``) with an empty slot between each
    two: :func:`fill` of the texts is ``template % texts``."""
    pieces = template.split("%s")  # each % that of a %s (no %%: no literal %), else
    if "%%" in template or template.count("%") != len(pieces) - 1:  # one % at a time
        pieces = _pieces(template)
    parts = [""] * (2 * len(pieces) - 1)
    parts[::2] = pieces
    return parts


def _pieces(template: str) -> list[str]:
    """A ``%s`` template's literal pieces (``%%`` as ``%``), between its ``%s``."""
    pieces, piece, at = [], [], 0
    while (mark := template.find("%", at)) >= 0:
        piece.append(template[at:mark])
        kind = template[mark + 1 : mark + 2]
        if kind == "s":
            pieces.append("".join(piece))
            piece = []
        elif kind == "%":
            piece.append("%")
        else:
            raise ValueError(f"not a %s template: {template[mark : mark + 2]!r}")
        at = mark + 2
    piece.append(template[at:])
    pieces.append("".join(piece))
    return pieces


def fill(parts: list[str], texts: Sequence[str]) -> str:
    """The template of ``parts`` (:func:`template_parts`) with ``texts`` in its slots (as
    many as it has: else ValueError)."""
    parts[1::2] = texts
    return "".join(parts)

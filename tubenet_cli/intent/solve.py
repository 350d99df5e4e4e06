"""``tubenet design``: free parameters -> values that meet every target (deterministic).

Search (documented choices):

1. discrete parameters (``choose``, integer ranges) are enumerated, at most
   ``MAX_COMBINATIONS`` combinations;
2. for each, the continuous ones (``between``), scaled to [0, 1], are fitted
   by bounded least squares (``scipy.optimize.least_squares``, trust region)
   on the targets' normalised residuals (``intent.evaluate``), from the
   centre of the box and, when a target is still missed, from two more
   corners of a fixed grid (0.25, 0.75); a fit stops as soon as every target is
   met with half its tolerance to spare; width ranges are first narrowed to
   what the iron tip allows (W - seam >= tip, the ``validate`` rule);
3. the inner loop predicts without contact (exact below first contact);
   the best ``CONTACT_CHECKS`` candidates are then predicted with contact, and
   refitted with contact if a seam touches at a target's pressure;
4. values are rounded to what a maker can set (0.01 mm, 0.01 deg, 4
   significant digits) and checked again, with the fabrication checks
   ``validate`` runs (``fabrication.preflight``: tip, channels, airtightness,
   bed, G-code); a candidate that fails them gives way to the next;
5. when least squares leaves a target missed, the worst normalised miss itself
   is minimised (epigraph form, SLSQP) from its answer;
6. the answer minimises the worst normalised miss; among candidates that
   meet every target the simplest wins: fewest distinct widths, then fewest
   distinct patches, then the widest narrowest tube. Free widths are also
   tried tied to one common value.

Every candidate goes through the same strict loader as a design file
(``design.goal.goal_design``) and ``predict_network``; nothing else.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from tubenet_cli.design.errors import DesignError
from tubenet_cli.design.free import FreeParameter
from tubenet_cli.design.goal import Goal, default_values, goal_design
from tubenet_cli.design.layout import Design
from tubenet_cli.intent.evaluate import TargetResult, worst_miss
from tubenet_cli.intent.search import GoalError, Search, is_width

__all__ = [
    "Bound",
    "GoalError",
    "Solution",
    "solve_goal",
    "MAX_COMBINATIONS",
    "CONTACT_CHECKS",
    "simplicity",
]

MAX_COMBINATIONS = 64
CONTACT_CHECKS = 3
"""Candidates (the best ranked without contact) checked with contact, at most."""
_AT_BOUND = 1e-3  # fraction of a range: a value this close to an end sits on it


@dataclass(frozen=True)
class Bound:
    """A free parameter that ends on a bound of its range.

    Attributes:
        param: the parameter.
        side: ``"lower"`` or ``"upper"``.
        value: the bound, SI.
        reason: ``"range"`` (the file's range) or ``"tip"`` (the iron tip's minimum width).
    """

    param: FreeParameter
    side: str
    value: float
    reason: str


@dataclass(frozen=True)
class Solution:
    """The values found for a goal.

    Attributes:
        values: one per free parameter (SI numbers or the choice), rounded.
        design: the design with these values.
        results: every target measured with contact.
        bounds: continuous parameters that end on a bound.
        evaluations: candidate designs predicted.
        tip_width: the narrowest width the iron tip allows, m.
        fabricable: the design passed the fabrication checks ``validate`` runs (False:
            not checked, or failed them: the best candidate none of which passed).
    """

    values: list[Any]
    design: Design
    results: tuple[TargetResult, ...]
    bounds: tuple[Bound, ...]
    evaluations: int
    tip_width: float
    fabricable: bool = False

    @property
    def feasible(self) -> bool:
        """Every target is met."""
        return all(r.ok for r in self.results)

    @property
    def worst(self) -> float:
        """The worst normalised miss."""
        return worst_miss(self.results)


def simplicity(design: Design) -> tuple[int, int, float]:
    """Sort key, smaller is simpler: distinct widths, distinct patches, -narrowest width."""
    tubes = design.network.tubes
    widths = {round(t.width, 7) for t in tubes}
    patches = {
        (t.patch.face, round(t.patch.laminate_stiffness, 9), t.patch.material.name)
        for t in tubes
        if t.patch is not None
    }
    return (len(widths), len(patches), -min(t.width for t in tubes))


def _fabricable(design: Design) -> bool:
    """The fabrication checks ``validate`` runs (tip, channels, airtightness, bed, G-code) pass."""
    from tubenet_cli.fabrication.preflight import preflight

    return not preflight(design).errors


Entry = tuple[list[Any], Design | None, tuple[TargetResult, ...]]
"""A candidate: its values, its design (None: refused by the loader), its results."""


def _rank(entry: Entry) -> tuple[float, ...]:
    values, design, results = entry
    if design is None:
        return (2, math.inf)
    worst = worst_miss(results)
    if worst <= 1.0:
        return (0, *simplicity(design), worst)
    return (1, worst)


def solve_goal(
    goal: Goal,
    progress: Callable[[str], None] | None = None,
    targets: Sequence[int] | None = None,
) -> Solution:
    """Values of the goal's free parameters that meet its targets (or come nearest).

    Args:
        goal: the parsed goal (``design.goal.read_goal``).
        progress: called with short messages (the CLI prints them on stderr).
        targets: indices of the targets to meet (default all; used to tell a
            contradiction from a limit).

    Raises:
        GoalError: no targets, too many combinations, or no valid candidate at all.
    """
    search = Search(goal, targets, progress)
    say = search.progress
    combos = list(itertools.product(*(goal.free[i].options() for i in search.disc)))
    if len(combos) > MAX_COMBINATIONS:
        from tubenet_cli.design.errors import Problem

        first = goal.free[search.disc[0]]
        raise GoalError(
            [
                Problem(
                    goal.source,
                    first.key,
                    f"{len(combos)} combinations of the discrete free parameters; "
                    f"at most {MAX_COMBINATIONS} are searched: narrow the choices",
                    first.line,
                    first.column,
                )
            ]
        )
    widths = [i for i in search.cont if is_width(goal.free[i])]
    tie = len(widths) >= 2 and max(search.low[i] for i in widths) < min(
        search.high[i] for i in widths
    )
    entries: list[Entry] = []
    for n, combo in enumerate(combos, start=1):
        say(f"combination {n}/{len(combos)}" if len(combos) > 1 else "fitting")
        for tied in [True, False] if tie else [False]:
            count = len(search.cont) - (len(widths) - 1 if tied else 0)
            for start in (0.5, 0.25, 0.75):
                values = search.fit(combo, [start] * count, False, tied, 60 * (count + 1))
                entry = (values, *search.evaluate(values, False))
                entries.append(entry)
                if entry[1] is not None and worst_miss(entry[2]) <= 1.0:
                    break
                if not search.cont:
                    break
    entries.sort(key=_rank)
    if entries and search.cont and _rank(entries[0])[0] == 1 and search.size > 1:
        say("minimising the worst miss")
        values = search.minimax(entries[0][0], [entries[0][0][i] for i in search.disc])
        entries.append((values, *search.evaluate(values, False)))
        entries.sort(key=_rank)
    best = None
    fabricable = False
    checked = 0
    for values, design, _ in entries:
        if design is None or checked >= CONTACT_CHECKS:
            break
        checked += 1
        say("checking with contact")
        values = search.rounded(values)
        design, results = search.evaluate(values, True)
        if design is not None and search.cont and any(r.in_contact for r in results):
            if worst_miss(results) > 1.0:
                say("refitting with contact")
                tied = False
                values = search.fit(
                    [values[i] for i in search.disc],
                    search.u_of(values),
                    True,
                    tied,
                    8 * (len(search.cont) + 1),
                )
                values = search.rounded(values)
                design, results = search.evaluate(values, True)
        candidate = (values, design, results)
        if design is not None and worst_miss(results) <= 1.0:
            if _fabricable(design):
                best, fabricable = candidate, True
                break
            say("a candidate fails the fabrication checks; trying the next")
            if best is None:
                best = candidate
            continue
        if best is None or _rank(candidate) < _rank(best):
            best = candidate
    if best is None or best[1] is None:
        failed = entries[0][0] if entries else default_values(goal)
        try:
            goal_design(goal, failed)
        except DesignError as error:
            raise GoalError(error.problems) from None
        raise GoalError([])
    values, design, results = best
    assert design is not None
    bounds = []
    for i in search.cont:
        p = goal.free[i]
        span = search.high[i] - search.low[i]
        if values[i] <= search.low[i] + _AT_BOUND * span:
            bounds.append(Bound(p, "lower", search.low[i], search.reason.get(i, "range")))
        elif values[i] >= search.high[i] - _AT_BOUND * span:
            bounds.append(Bound(p, "upper", search.high[i], "range"))
    return Solution(
        values, design, results, tuple(bounds), search.count, search.tip_width, fabricable
    )

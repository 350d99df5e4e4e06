"""Targets of a radial layout (``cone_angle``, ``height``): measured and met (SI).

``cone_targets`` measures each target on :func:`tubenet_cli.network.cone.predict_cone`
at the target's pressure: ``cone_angle`` is ``pressures[].cone.apex_angle_deg``
(rad here), ``height`` is ``height_mm`` (m here). ``solve_radial_goal`` finds
values for a radial goal's free parameters the same way ``tubenet design``
does for strips, in a smaller search: every combination of the discrete
parameters (choices, integer ranges such as ``spokes``), and for each a
bounded least-squares fit of the continuous ones on the normalised misses
(miss / tolerance), started from the middle of their ranges; candidates that
do not load (a rule refuses them) count as a large miss. The best candidate
that meets every target wins (ties: the first in order).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.free import substitute
from tubenet_cli.design.goal import Goal, default_values
from tubenet_cli.design.radial import RadialDesign, load_radial_data
from tubenet_cli.design.targets import Quantity
from tubenet_cli.intent.evaluate import TargetResult, _scalar, residuals, worst_miss

if TYPE_CHECKING:  # the cone model is imported when a cone is predicted
    from tubenet_cli.network.cone import ConeState

__all__ = ["CONE_FIGURES", "cone_targets", "solve_radial_goal", "MAX_RADIAL_COMBINATIONS"]

MAX_RADIAL_COMBINATIONS = 200
"""At most this many combinations of discrete values are searched."""
_PENALTY = 1e3


CONE_FIGURES: dict[Quantity, Callable[[ConeState], float]] = {
    "cone_angle": lambda state: math.radians(state.apex_deg),
    "height": lambda state: state.height,
}
"""How each radial quantity is read off the cone at the target's pressure (SI)."""


def cone_targets(
    design: RadialDesign, contact_model: str = "rod", points: int | None = None
) -> tuple[TargetResult, ...]:
    """Every target of a radial design, measured on its cone."""
    from tubenet_cli.network.cone import GRID, predict_cone

    targets = design.strip.targets
    if not targets:
        return ()
    pressures = sorted({t.pressure for t in targets if t.pressure is not None})
    prediction = predict_cone(design, pressures, contact_model=contact_model, points=points or GRID)
    by_pressure = {s.pressure: s for s in prediction.states}
    out = []
    for target in targets:
        assert target.pressure is not None
        state = by_pressure[float(target.pressure)]
        out.append(_scalar(target, CONE_FIGURES[target.quantity](state)))
    return tuple(out)


def _candidate(goal: Goal, values: list[Any]) -> RadialDesign | None:
    try:
        design, _ = load_radial_data(substitute(goal.data, goal.free, values), goal.positions, "")
    except DesignError:
        return None
    return design


def solve_radial_goal(
    goal: Goal, progress: Callable[[str], None] | None = None
) -> tuple[list[Any], tuple[TargetResult, ...], int]:
    """(values, target results, candidates evaluated) of the best candidate found.

    Raises:
        DesignError: no targets, too many combinations, or no candidate loads.
    """
    from scipy.optimize import least_squares

    say = progress or (lambda message: None)
    cont = [i for i, p in enumerate(goal.free) if p.continuous]
    disc = [i for i, p in enumerate(goal.free) if not p.continuous]
    combos = list(itertools.product(*(goal.free[i].options() for i in disc)))
    if len(combos) > MAX_RADIAL_COMBINATIONS:
        first = goal.free[disc[0]]
        message = (
            f"{len(combos)} combinations of the discrete free parameters; at most"
            f" {MAX_RADIAL_COMBINATIONS} are searched for a radial layout: narrow the choices"
        )
        raise DesignError([Problem(goal.source, first.key, message, first.line, first.column)])
    baseline = _candidate(goal, default_values(goal))
    if baseline is not None and not baseline.strip.targets:
        raise DesignError([Problem(goal.source, "targets", "the goal has no targets to meet")])
    count = 0
    cache: dict[tuple[Any, ...], tuple[TargetResult, ...] | None] = {}

    def values_of(combo: Sequence[Any], u: Sequence[float] | np.ndarray) -> list[Any]:
        values = default_values(goal)
        for i, c in zip(disc, combo, strict=True):
            values[i] = c
        for i, x in zip(cont, u, strict=True):
            p = goal.free[i]
            assert p.low is not None and p.high is not None
            values[i] = p.low + float(np.clip(x, 0.0, 1.0)) * (p.high - p.low)
        return values

    def evaluate(values: list[Any]) -> tuple[TargetResult, ...] | None:
        nonlocal count
        key = tuple(values)
        if key not in cache:
            count += 1
            design = _candidate(goal, values)
            cache[key] = None if design is None else cone_targets(design, points=17)
        return cache[key]

    best: tuple[float, list[Any]] | None = None
    for n, combo in enumerate(combos, start=1):
        say(f"combination {n}/{len(combos)}" if len(combos) > 1 else "fitting")
        if cont:

            def fun(u: np.ndarray, combo: Sequence[Any] = combo) -> np.ndarray:
                results = evaluate(values_of(combo, u))
                return np.full(1, _PENALTY) if results is None else residuals(results)

            fit = least_squares(
                fun, np.full(len(cont), 0.5), bounds=(0.0, 1.0), diff_step=1e-3, max_nfev=40
            )
            values = values_of(combo, fit.x.tolist())
        else:
            values = values_of(combo, [])
        results = evaluate(values)
        miss = _PENALTY if results is None else worst_miss(results)
        if best is None or miss < best[0]:
            best = (miss, values)
    if best is None or evaluate(best[1]) is None:
        raise DesignError([Problem(goal.source, "", "no candidate of the goal is a valid design")])
    values = best[1]
    design = _candidate(goal, values)
    assert design is not None
    return values, cone_targets(design), count

"""The search space of a goal: candidates, their residuals, and the two fits (SI).

``_Search`` turns values in [0, 1] into candidate designs (``design.goal``),
evaluates their targets (``intent.evaluate``, cached), and fits them: bounded
least squares on the normalised residuals (``fit``, with the poses of profile
targets as extra free variables) and the minimax refinement (``minimax``).
Used by ``intent.solve``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from tubenet_cli.design.checks import TIP_MARGIN, narrowest_width
from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.free import FreeParameter
from tubenet_cli.design.goal import Goal, default_values, goal_design
from tubenet_cli.design.layout import Design
from tubenet_cli.design.targets import Target
from tubenet_cli.intent.evaluate import (
    TargetResult,
    evaluate_targets,
    measure_targets,
    residuals,
    targets_prediction,
    worst_miss,
)
from tubenet_cli.network.predict import NetworkPrediction

__all__ = ["GoalError", "Search", "is_width", "PENALTY", "GOOD_ENOUGH"]

PENALTY = 1e3
PREDICTIONS = 32
"""Predictions kept by ``Search`` (the latest designs: a difference quotient's centre, and
the designs least squares comes back to a few evaluations later: 8 designs of the J-finger's
search were predicted twice with 8 kept, none with 32)."""


GOOD_ENOUGH = 0.5
"""A fit stops once every target is met with half its tolerance to spare (margin for rounding)."""


_Predicted = tuple[Design, tuple[Target, ...], NetworkPrediction] | None
"""A candidate's design, its targets and their prediction (None: refused by the loader)."""


class _GoodEnough(Exception):
    def __init__(self, u: np.ndarray) -> None:
        self.u = u


class GoalError(Exception):
    """A goal that cannot be searched (no targets, no valid candidate, too many choices)."""

    def __init__(self, problems: list[Problem]) -> None:
        self.problems = problems
        super().__init__("\n".join(str(p) for p in problems))


def is_width(p: FreeParameter) -> bool:
    return p.kind == "length" and ("width" in p.path or "repeat" in p.path)


def _round(p: FreeParameter, value: float) -> float:
    if p.kind == "length":
        return round(value / 1e-5) * 1e-5  # 0.01 mm
    if p.kind == "angle":
        step = math.radians(0.01)
        return round(value / step) * step
    return float(f"{value:.4g}")


class Search:
    """Evaluations of one goal, cached; residual vectors of a fixed length."""

    def __init__(
        self, goal: Goal, targets: Sequence[int] | None, progress: Callable[[str], None] | None
    ) -> None:
        self.goal = goal
        self.progress = progress or (lambda message: None)
        self.count = 0
        self.cache: dict[tuple[Any, ...], tuple[Design | None, tuple[TargetResult, ...]]] = {}
        self.predictions: dict[tuple[Any, ...], _Predicted] = {}  # by values, not poses: _predicted
        self.cont = [i for i, p in enumerate(goal.free) if p.continuous]
        self.disc = [i for i, p in enumerate(goal.free) if not p.continuous]
        design = self._baseline()
        self.targets = [design.targets[i] for i in targets] if targets is not None else None
        chosen = self.targets if self.targets is not None else design.targets
        if not chosen:
            from tubenet_cli.design.errors import Problem

            raise GoalError([Problem(goal.source, "targets", "the goal has no targets to meet")])
        self.size = len(residuals(evaluate_targets(design, chosen, contact=False)))
        tip = narrowest_width(design.network.seam_width, design.rig.tip_diameter)
        self.tip_width = tip
        self.low: dict[int, float] = {}
        self.high: dict[int, float] = {}
        self.reason: dict[int, str] = {}
        for i in self.cont:
            p = goal.free[i]
            assert p.low is not None and p.high is not None
            low = p.low
            if is_width(p) and low < tip + TIP_MARGIN:
                low, self.reason[i] = min(tip + TIP_MARGIN, p.high), "tip"
            self.low[i], self.high[i] = low, p.high

    def _baseline(self) -> Design:
        """A valid candidate to read the tip, seams and targets from: mid, upper or lower values."""
        first_error = None
        for end in (None, "high", "low"):
            values = default_values(self.goal)
            for i in self.cont:
                if end is not None:  # the parameter's upper or lower bound
                    values[i] = getattr(self.goal.free[i], end)
            try:
                return goal_design(self.goal, values)[0]
            except DesignError as error:
                first_error = first_error or error
        assert first_error is not None
        raise GoalError(first_error.problems)

    def values(self, u: Any, combo: Sequence[Any], tied: bool = False) -> list[Any]:
        out: list[Any] = [None] * len(self.goal.free)
        for i, choice in zip(self.disc, combo, strict=True):
            out[i] = choice
        widths = [i for i in self.cont if is_width(self.goal.free[i])]
        k = 0
        for i in self.cont:
            if tied and i in widths[1:]:
                continue
            out[i] = self.low[i] + float(u[k]) * (self.high[i] - self.low[i])
            k += 1
        if tied and widths:
            lo = max(self.low[i] for i in widths)
            hi = min(self.high[i] for i in widths)
            first = widths[0]
            frac = (out[first] - self.low[first]) / (self.high[first] - self.low[first])
            for i in widths:
                out[i] = lo + frac * (hi - lo)
        return out

    def evaluate(
        self, values: list[Any], contact: bool, poses: dict[int, Any] | None = None
    ) -> tuple[Design | None, tuple[TargetResult, ...]]:
        key = (
            contact,
            *(round(v, 12) if isinstance(v, float) else repr(v) for v in values),
            *(tuple(p) for p in (poses or {}).values()),
        )
        if key not in self.cache:
            self.count += 1
            found = self._predicted(values, contact)
            self.cache[key] = (None, ())
            if found is not None:
                design, chosen, prediction = found
                try:
                    results = measure_targets(design, chosen, prediction, poses)
                    self.cache[key] = (design, results)
                except DesignError:
                    pass
        return self.cache[key]

    def _predicted(self, values: list[Any], contact: bool) -> _Predicted:
        """(design, its targets, their prediction) of ``values``, None if the loader refuses.

        The poses of profile targets are not in the prediction, only in its measures:
        least squares moves them one at a time (a column of its difference quotient) at
        the same design, which is predicted once (the last PREDICTIONS designs are kept,
        by their exact values: not rounded like ``evaluate``'s key).
        """
        key = (contact, *(v if isinstance(v, float) else repr(v) for v in values))
        if key in self.predictions:
            return self.predictions[key]
        found: _Predicted = None
        try:
            design, _ = goal_design(self.goal, values)
            chosen = tuple(design.targets if self.targets is None else self.targets)
            # not empty: a goal without targets is refused by __init__
            found = (design, chosen, targets_prediction(design, chosen, contact=contact))
        except DesignError:
            found = None
        if len(self.predictions) >= PREDICTIONS:
            del self.predictions[next(iter(self.predictions))]
        self.predictions[key] = found
        return found

    def vector(
        self, values: list[Any], contact: bool, poses: dict[int, Any] | None = None
    ) -> np.ndarray:
        design, results = self.evaluate(values, contact, poses)
        if design is None:
            return np.full(self.size, PENALTY)
        vec = residuals(results)
        clipped: np.ndarray = np.clip(np.nan_to_num(vec, nan=PENALTY), -PENALTY, PENALTY)
        return clipped

    def fit(
        self, combo: Sequence[Any], start: Sequence[float], contact: bool, tied: bool, nfev: int
    ) -> list[Any]:
        """Least squares over the continuous values (and the poses of profile targets)."""
        from tubenet_cli.scipy_parts import optimize_module

        least_squares = optimize_module("_lsq.least_squares").least_squares

        if not len(start):  # nothing continuous: no widths to tie either
            return self.values([], combo)
        n = len(start)
        design, results = self.evaluate(self.values(start, combo, tied), contact)
        profiles = [r for r in results if r.pose is not None]
        pose0 = [v for r in profiles for v in r.pose or ()]
        sizes = [float(np.ptp(np.asarray(r.target.points), axis=0).max()) for r in profiles]

        def fun(x: np.ndarray) -> np.ndarray:
            poses = {
                r.target.index: tuple(x[n + 3 * k : n + 3 * k + 3]) for k, r in enumerate(profiles)
            }
            values = self.values(x[:n], combo, tied)
            vector = self.vector(values, contact, poses or None)
            found = self.evaluate(values, contact, poses or None)
            if found[0] is not None and worst_miss(found[1]) <= GOOD_ENOUGH:
                raise _GoodEnough(x[:n].copy())
            return vector

        if design is None:
            pose0, profiles, sizes = [], [], []
        lower = [0.0] * n + [-np.inf] * len(pose0)
        upper = [1.0] * n + [np.inf] * len(pose0)
        scale = [1.0] * n + [v for size in sizes for v in (1.0, size, size)]
        try:
            fit = least_squares(
                fun,
                np.asarray([*start, *pose0], dtype=float),
                bounds=(lower, upper),
                method="trf",
                diff_step=1e-6,
                x_scale=np.asarray(scale),
                max_nfev=nfev,
                xtol=1e-10,
                ftol=1e-10,
            )
        except _GoodEnough as good:
            return self.values(good.u, combo, tied)
        return self.values(fit.x[:n], combo, tied)

    def minimax(self, start: list[Any], combo: Sequence[Any]) -> list[Any]:
        """Minimise the worst normalised miss from ``start`` (epigraph form, SLSQP).

        Least squares balances the squares of the misses; when that leaves a
        target missed, the worst miss itself is minimised: min s subject to
        s >= miss_i(u), u in [0, 1].
        """
        from scipy.optimize import minimize

        u0 = self.u_of(start)
        n = len(u0)

        def misses(x: np.ndarray) -> np.ndarray:
            design, results = self.evaluate(self.values(x[:n], combo), False)
            if design is None:
                return np.full(len(self.targets or ()) or 1, PENALTY)
            return np.array([min(r.miss, PENALTY) for r in results])

        s0 = float(misses(np.asarray(u0)).max())
        fit = minimize(
            lambda x: x[n],
            np.asarray([*u0, s0]),
            method="SLSQP",
            bounds=[(0.0, 1.0)] * n + [(0.0, None)],
            constraints=[{"type": "ineq", "fun": lambda x: x[n] - misses(x)}],
            options={"maxiter": 60, "ftol": 1e-6, "eps": 1e-6},
        )
        u = np.clip(fit.x[:n], 0.0, 1.0)
        candidate = self.values(u, combo)
        if float(misses(np.asarray(u)).max()) <= s0:
            return candidate
        return start

    def u_of(self, values: list[Any]) -> list[float]:
        """The continuous values scaled to [0, 1] (untied: one u per continuous parameter)."""
        return [(values[i] - self.low[i]) / (self.high[i] - self.low[i]) for i in self.cont]

    def rounded(self, values: list[Any]) -> list[Any]:
        out = list(values)
        for i in self.cont:
            p = self.goal.free[i]
            out[i] = min(max(_round(p, values[i]), self.low[i]), self.high[i])
        return out

"""Pressure continuation of the cross-section, in ln P*, with adaptive steps.

The path starts from the small-pressure solution of :mod:`.linear` at
P* = min(1e-3, first target) and climbs in ln P*. Each step predicts with the
exact tangent dy/dlnP* (returned by the Newton solve), moves to the mesh
graded for the new P* (Hermite resampling), and corrects by Newton. A step
that fails (no Newton convergence, or a corrected junction angle far from the
prediction, a sign of branch jumping) is halved and retried; after a run of
easy steps the step grows again. A target that cannot be reached raises
:class:`SolverError` naming P*, r and the reason: no unconverged answer is
ever returned.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence

import numpy as np

from tubenet_cli.physics.errors import SolverError
from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.collocation import (
    NewtonFailure,
    NewtonResult,
    hermite_resample,
    make_mesh,
    newton,
)
from tubenet_cli.physics.rods.linear import linear_guess
from tubenet_cli.physics.rods.records import Record

__all__ = ["Solution", "continue_to", "continue_each", "continue_from", "P_MIN", "START_P"]

START_P = 1e-3  # continuation starts here (or lower, at the first target)
P_MIN = 1e-6  # below, the axial forces are fixed by an O(P*^2) condition lost in round-off
_STEP_INIT, _STEP_MAX, _STEP_MIN = 0.5, 1.2, 1e-4
_MAX_PHI_JUMP = 0.05  # rad between predicted and corrected phi


class Solution(Record):
    """A converged half cross-section (internal state, see :mod:`.equations`)."""

    FIELDS = ("p_star", "ratio", "s", "newton", "steps", "refine")
    p_star: float
    ratio: float
    s: np.ndarray
    newton: NewtonResult
    steps: int  # accepted continuation steps from the start of the path
    refine: float

    def __init__(
        self,
        p_star: float,
        ratio: float,
        s: np.ndarray,
        newton: NewtonResult,
        steps: int,
        refine: float,
    ) -> None:
        self.p_star, self.ratio, self.s, self.newton = p_star, ratio, s, newton
        self.steps, self.refine = steps, refine

    @property
    def y(self) -> np.ndarray:
        return self.newton.y


def _check(p_star: float, ratio: float) -> None:
    if not (math.isfinite(p_star) and math.isfinite(ratio)):
        raise SolverError(p_star, ratio, "P* and r must be finite numbers")
    if ratio < 1.0:
        raise SolverError(p_star, ratio, "r = B+/B- must be >= 1 (B+ is the stiffer sheet)")
    if p_star < P_MIN:
        raise SolverError(
            p_star, ratio, f"P* below {P_MIN:g}: use the linear limit phi = P* dphi/dP*(0)"
        )


def _start(p_star: float, ratio: float, refine: float, torque_tangent: bool = True) -> Solution:
    mesh = make_mesh(p_star, ratio, refine)
    try:
        guess = linear_guess(mesh.s, p_star, ratio)
        res = newton(mesh.s, guess, p_star, ratio, torque_tangent=torque_tangent)
    except NewtonFailure as exc:
        raise SolverError(p_star, ratio, f"no convergence from the linear limit ({exc})") from exc
    return Solution(p_star, ratio, mesh.s, res, 0, refine)


def _predict(sol: Solution, prev: Solution | None, dlog: float) -> np.ndarray:
    """Predicted state at ln P* + dlog on the mesh of ``sol``.

    Cubic Hermite extrapolation through the last two solutions and their exact
    tangents when they share a mesh (error O(dlog^4)), else first order.
    """
    tangent = sol.newton.dy_dlogp
    if prev is None or prev.s is not sol.s:
        first: np.ndarray = sol.y + dlog * tangent
        return first
    span = math.log(sol.p_star / prev.p_star)
    x = 1.0 + dlog / span
    h00, h10 = 2 * x**3 - 3 * x**2 + 1, x**3 - 2 * x**2 + x
    h01, h11 = -2 * x**3 + 3 * x**2, x**3 - x**2
    cubic: np.ndarray = (
        h00 * prev.y + h10 * span * prev.newton.dy_dlogp + h01 * sol.y + h11 * span * tangent
    )
    return cubic


def _advance(
    sol: Solution, prev: Solution | None, target: float, step: float, torque_tangent: bool = True
) -> tuple[Solution, Solution | None, float]:
    """Continue ``sol`` up to ``target``; returns the solution there, its predecessor, next step.

    ``torque_tangent`` False: each Newton solve leaves dy/dM* until it is read
    (:func:`.collocation.newton`); the path and its states are the same bits."""
    r = sol.ratio
    while sol.p_star < target * (1 - 1e-14):
        remaining = math.log(target / sol.p_star)
        dlog = min(step, remaining)
        if prev is not None:  # cubic extrapolation: stay within one previous span
            dlog = min(dlog, 1.5 * math.log(sol.p_star / prev.p_star))
        p_new = target if dlog >= remaining else sol.p_star * math.exp(dlog)
        mesh = make_mesh(p_new, r, sol.refine)
        guess = _predict(sol, prev, dlog)
        if mesh.s is not sol.s:
            guess = hermite_resample(sol.s, guess, mesh.s, eq.rhs(guess, p_new, r))
        phi_pred = float(guess[eq.TH_P, -1])
        try:
            res = newton(mesh.s, guess, p_new, r, torque_tangent=torque_tangent)
            if abs(res.y[eq.TH_P, -1] - phi_pred) > _MAX_PHI_JUMP:
                raise NewtonFailure("corrected junction angle far from prediction")
        except NewtonFailure as exc:
            step = 0.5 * dlog
            prev = None
            if step < _STEP_MIN:
                raise SolverError(
                    target,
                    r,
                    f"continuation stalled at P* = {sol.p_star:.6g} (step in ln P* "
                    f"below {_STEP_MIN:g}; last failure: {exc})",
                ) from exc
            continue
        prev = sol
        sol = Solution(p_new, r, mesh.s, res, sol.steps + 1, sol.refine)
        if res.iterations <= 3:
            step = min(step * 1.6, _STEP_MAX)
        elif res.iterations >= 6:
            step *= 0.7
    return sol, prev, step


def continue_to(
    p_stars: Sequence[float] | np.ndarray, ratio: float, *, refine: float = 1.0
) -> list[Solution]:
    """Solutions at every P* of ``p_stars`` (any order) for r = ``ratio``, by continuation.

    Raises:
        SolverError: a point is out of range or cannot be reached.
    """
    out: list[Solution | None] = [None] * len(p_stars)
    for k, sol in continue_each(p_stars, ratio, refine=refine):
        out[k] = sol
    return [s for s in out if s is not None]


def continue_each(
    p_stars: Sequence[float] | np.ndarray,
    ratio: float,
    *,
    refine: float = 1.0,
    torque_tangent: bool = True,
) -> Iterator[tuple[int, Solution]]:
    """(k, solution at ``p_stars[k]``) along the path of :func:`continue_to` (increasing
    P*), each as soon as it is solved: a caller that keeps only what it reads of each
    (a curve's figures) holds a few solutions at a time instead of all of them.
    ``torque_tangent`` False: for a caller that reads no stiffness, every LU solve one
    right-hand side fewer (about 5 % of a 200-point curve's solve; the same states, see
    :func:`_advance`).

    Raises:
        SolverError: a point is out of range (before the first is yielded) or cannot be
            reached.
    """
    targets = [float(p) for p in p_stars]
    if not targets:
        return
    for p in targets:
        _check(p, float(ratio))
    order = sorted(range(len(targets)), key=targets.__getitem__)
    first = targets[order[0]]
    sol = _start(min(START_P, first), float(ratio), refine, torque_tangent)
    step = _STEP_INIT
    prev: Solution | None = None
    for k in order:
        sol, prev, step = _advance(sol, prev, targets[k], step, torque_tangent)
        yield k, sol


def continue_from(sol: Solution, p_stars: Sequence[float] | np.ndarray) -> list[Solution]:
    """Solutions at every P* of ``p_stars`` (each >= ``sol.p_star``), continued from ``sol``.

    The warm start of the contact searches (issue 12): the path climbs from a solved
    state instead of from P* = 1e-3; the mesh at each target is the one
    :func:`continue_to` uses, so both converge to the same discrete solution.

    Raises:
        SolverError: a target below ``sol.p_star``, out of range or unreachable.
    """
    targets = [float(p) for p in p_stars]
    for p in targets:
        _check(p, sol.ratio)
        if p < sol.p_star:
            raise SolverError(p, sol.ratio, f"cannot continue down from P* = {sol.p_star:.6g}")
    order = sorted(range(len(targets)), key=targets.__getitem__)
    out: list[Solution | None] = [None] * len(targets)
    step, prev = _STEP_INIT, None
    for k in order:
        sol, prev, step = _advance(sol, prev, targets[k], step)
        out[k] = sol
    return [s for s in out if s is not None]

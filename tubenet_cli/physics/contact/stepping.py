"""The steps shared by the contact paths (mirror wall :mod:`.path`, opening :mod:`.opening`,
pair sites :mod:`.sites_path`, :mod:`.sites_opening`): Newton in ln P* on one scalar, the
continuation in ln P* with adaptive steps, and Newton in M* to the opening torque.

Both act on any converged contact state with a P*, an applied M* and a piece solution
(:class:`ContactState`); the caller supplies the correction at a new P* (predict, re-mesh,
Newton: it raises :class:`.pieces.PieceFailure` when it fails) and the checks.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Literal, Protocol, TypeVar

import numpy as np

from tubenet_cli.physics.contact.pieces import PieceFailure, PieceSolution, PieceSystem
from tubenet_cli.physics.errors import SolverError

__all__ = ["ContactState", "Which", "predict", "newton_in_logp", "climb", "newton_in_torque"]

Which = Literal["state", "logp", "torque"]
"""A solution's value itself, or its derivative d/dlnP* or d/dM* (linear in the tangents)."""


class ContactState(Protocol):
    """A converged contact solution at ``p_star`` under the junction torque ``torque``."""

    @property
    def p_star(self) -> float: ...

    @property
    def torque(self) -> float: ...

    @property
    def sol(self) -> PieceSolution: ...

    @property
    def system(self) -> PieceSystem: ...


S = TypeVar("S", bound=ContactState)


def predict(
    state: ContactState, p_star: float, torque: float | None = None
) -> tuple[list[np.ndarray], np.ndarray]:
    """Tangent predictor: (piece states, parameters) of ``state`` moved to P* along dz/dlnP*
    and, with ``torque``, to M* along dz/dM* (the exact sensitivities of the solution)."""
    sol = state.sol
    z = state.system.pack(sol.states, sol.q) + math.log(p_star / state.p_star) * sol.dz_dlogp
    if torque is not None:
        z = z + (torque - state.torque) * sol.dz_dtorque
    return state.system.unpack(z)


def newton_in_logp(
    state: S,
    residual: Callable[[S], tuple[float, float]],
    solve_at: Callable[[S, float], S],
    *,
    iterations: int,
    value_tol: float = 0.0,
    step_tol: float = 0.0,
) -> S:
    """Newton's method in ln P* on g(ln P*) = 0 from ``state``, M* fixed.

    ``residual(state)`` = (g, dg/dlnP*) (exact, from the solution's tangent);
    ``solve_at(state, P*)`` the corrected state at the new P*. Stops when |g| <
    ``value_tol``, when the step |d ln P*| < ``step_tol``, or after ``iterations`` steps.
    """
    for _ in range(iterations):
        g, dg = residual(state)
        if abs(g) < value_tol:
            break
        dlog = -g / dg
        if abs(dlog) < step_tol:
            break
        state = solve_at(state, state.p_star * math.exp(dlog))
    return state


def climb(
    state: S,
    target: float,
    correct: Callable[[S, float, float], S],
    *,
    step: float,
    step_max: float,
    step_min: float,
    stalled: Callable[[S, PieceFailure], SolverError],
    accept: Callable[[S], None] | None = None,
) -> tuple[S, float]:
    """Continue in ln P* from ``state`` up to ``target``; (state at ``target``, next step).

    ``correct(state, P*, d ln P*)`` is the state at the new P* (a :class:`PieceFailure`
    halves the step; below ``step_min`` the path raises ``stalled(state, failure)``);
    ``accept(new)`` may raise :class:`SolverError` for a solution that is converged but not
    physical. After an easy step (<= 3 Newton iterations) the step grows by 1.5 up to
    ``step_max``, after a hard one it shrinks by 0.8.
    """
    while state.p_star < target * (1 - 1e-13):
        dlog = min(step, math.log(target / state.p_star))
        p_new = target if dlog >= math.log(target / state.p_star) else state.p_star * math.exp(dlog)
        try:
            new = correct(state, p_new, dlog)
        except PieceFailure as exc:
            step *= 0.5
            if step < step_min:
                raise stalled(state, exc) from exc
            continue
        if accept is not None:
            accept(new)
        state = new
        step = min(step * 1.5, step_max) if state.sol.iterations <= 3 else step * 0.8
    return state, step


def newton_in_torque(
    state: S,
    residual: Callable[[S], tuple[float, float, bool]],
    turn_rates: Callable[[S], list[float]],
    at_torque: Callable[[S, float], S],
    to_point: Callable[[S], S],
    *,
    failed: Callable[[S, PieceFailure], Exception],
    not_found: Callable[[S], SolverError],
) -> S:
    """Newton's method in M* (P* fixed) to the torque at which a contact opens.

    ``residual(state)`` = (g, dg/dM*, is the point force): a segment's (arc's) length
    first, which at 0 turns the contact into a point (``to_point``), then the point
    force, which at 0 is the answer. Each step is limited to 0.02 rad of predicted turn
    of any junction (``turn_rates``: d phi/dM* of each), the limit halved on a
    :class:`PieceFailure`; below 1e-6 rad, ``failed`` is raised; after 200 steps,
    ``not_found``.
    """
    limit = 0.02
    for _ in range(200):
        g, dg, point = residual(state)
        if abs(g) < 1e-11:
            if point:
                return state
            state = to_point(state)
            continue
        delta = -g / dg
        turn = max(abs(delta * rate) for rate in turn_rates(state))
        if turn > limit:
            delta *= limit / turn
        try:
            state = at_torque(state, state.torque + delta)
        except PieceFailure as exc:
            limit *= 0.5
            if limit < 1e-6:
                raise failed(state, exc) from None
    raise not_found(state)

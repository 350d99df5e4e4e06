"""The opening branch: the torque M*_open(P*) at which identical neighbours separate.

At the opening torque the contact force has fallen to zero (Supp. F with contact;
:func:`.path.torque_to_opening` reaches it by a continuation in M* at one
P*): the soft rod touches the mirror wall u = a at one point s_c, tangentially
(theta-(s_c) = phi - pi/2), with F_c = 0. Those are the point-contact equations
of :mod:`.bvp` with F_c fixed to 0 and M* unknown instead, so the
parameters are q = (s_c, M*_open)::

    u(s_c) = a,  theta-(s_c) = phi - pi/2,  ka+ + ka-/r = M*_open (junction, Supp. F)

At the onset P*_on the contact solution itself has F_c = 0 at M* = 0: the
branch starts there (M*_open = 0) and is followed in ln P* by the tangent
predictor of :mod:`.pieces` (one continuation per (r, e/W), instead of one
continuation in M* per P*). The opening angle at P* is phi(P*, M* = 0) -
phi_open(P*), phi from the contact branch (direct or table).

Units: torques over B+/W (per unit tube length), angles in rad, lengths over W.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tubenet_cli.physics.contact import path as cp
from tubenet_cli.physics.contact.bvp import point_system
from tubenet_cli.physics.contact.pieces import TH, Ends, PieceFailure, PieceSystem, resample
from tubenet_cli.physics.contact.stepping import climb, predict
from tubenet_cli.physics.errors import SolverError

__all__ = ["Opening", "opening_system", "opening_branch", "find_openings"]

_STEP_INIT, _STEP_MAX, _STEP_MIN = 0.1, 0.5, 1e-5


@dataclass(frozen=True)
class Opening:
    """Where a torque opens the contact at ``p_star``: M*_open (< 0, B+/W) and phi_open (rad)."""

    p_star: float
    torque: float
    phi: float


def opening_system(taus: Sequence[np.ndarray], ratio: float, a: float) -> PieceSystem:
    """Point-contact pieces of :func:`.point_system` with F_c = 0; q = (s_c, M*_open)."""
    point = point_system(taus, ratio, a)

    def bc(ends: Ends, q: np.ndarray, p_star: Any, torque: Any) -> list[Any]:
        return point.bc(ends, np.array([q[0], 0.0]), p_star, q[1])

    return PieceSystem(point.pieces, 2, bc)


def _solve(old: cp.PathState, p_star: float) -> cp.PathState:
    """Predict from ``old`` (an opening state) to ``p_star``, re-mesh, correct by Newton."""
    states, q = predict(old, p_star)  # along dz/dlnP*, M*_open being one of the unknowns
    if not 0.0 < q[0] < 0.5:
        raise PieceFailure("contact point left the rod")
    taus = cp.mesh("point", q, p_star, old.ratio, old.refine)
    states = resample(old.system, states, q, p_star, taus)
    system = opening_system(taus, old.ratio, old.a)
    sol = system.solve(system.pack(states, q), p_star)
    return cp.PathState("point", p_star, old.ratio, old.a, old.refine, system, sol, float(q[1]))


def _start(onset: cp.PathState) -> cp.PathState:
    """The opening system at the onset (F_c = 0 at M* = 0 there): M*_open = 0."""
    q = np.array([onset.q[0], 0.0])
    system = opening_system(tuple(p.tau for p in onset.system.pieces), onset.ratio, onset.a)
    sol = system.solve(system.pack(onset.sol.states, q), onset.p_star)
    return cp.PathState("point", onset.p_star, onset.ratio, onset.a, onset.refine, system, sol)


def opening_branch(onset: cp.PathState, p_stars: Sequence[float]) -> list[Opening | None]:
    """:class:`Opening` at every P* (any order, each > the onset's P*), from the onset state.

    One continuation in ln P* through the sorted P*; a point it cannot reach (the
    continuation stalls) and every one above it are None.
    """
    out: list[Opening | None] = [None] * len(p_stars)
    try:
        state = _start(onset)
    except PieceFailure:
        return out
    step = _STEP_INIT
    for k in sorted(range(len(p_stars)), key=lambda i: float(p_stars[i])):
        target = float(p_stars[k])
        try:
            state, step = _advance(state, target, step)
        except SolverError:
            break
        q1 = float(state.q[1])
        out[k] = Opening(target, q1, float(state.sol.states[0][TH, -1]))
    return out


def _advance(state: cp.PathState, target: float, step: float) -> tuple[cp.PathState, float]:
    """Continue the opening branch in ln P* up to ``target``; (state, next step)."""

    def correct(old: cp.PathState, p_new: float, dlog: float) -> cp.PathState:
        new = _solve(old, p_new)
        if new.value("kappa") > 0.0:  # the rod would cross the wall beside s_c
            raise PieceFailure("curvature at the contact point positive")
        return new

    def stalled(old: cp.PathState, exc: PieceFailure) -> SolverError:
        return SolverError(target, old.ratio, f"opening branch stalled ({exc})")

    return climb(
        state, target, correct, step=step, step_max=_STEP_MAX, step_min=_STEP_MIN, stalled=stalled
    )


def find_openings(start: cp.PathState | None, p_stars: Sequence[float]) -> list[Opening | None]:
    """:class:`Opening` at every P* from the onset state ``start``; None at or below the onset.

    The opening branch; where it stalls, the contact state is solved at that P*
    (:func:`.path.advance`) and continued in M* to F_c = 0
    (:func:`.path.torque_to_opening`); None if that fails too, or if the
    contact has released there.
    """
    if start is None:
        return [None] * len(p_stars)
    above = [k for k, p in enumerate(p_stars) if float(p) > start.p_star]
    out: list[Opening | None] = [None] * len(p_stars)
    for k, opened in zip(above, opening_branch(start, [p_stars[k] for k in above]), strict=True):
        out[k] = opened if opened is not None else _by_torque(start, float(p_stars[k]))
    return out


def _by_torque(start: cp.PathState, p_star: float) -> Opening | None:
    """The opening at ``p_star`` by continuation in M* from the contact state there."""
    try:
        state = cp.advance(start, p_star)
        if state.force <= 0.0:
            return None
        opened = cp.torque_to_opening(state)
    except (PieceFailure, SolverError):
        return None
    return Opening(p_star, opened.torque, opened.phi)

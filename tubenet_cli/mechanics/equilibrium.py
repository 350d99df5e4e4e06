"""Equilibrium paths of the loaded chain: damped Newton with continuation in the load (SI).

The equations (potential, gradient, Hessian, O(n) solve) are in ``chain_equations.py``.
Newton steps use the branch slope of piecewise seam springs (a semismooth
Newton step, ``springs.py``) and backtrack on the residual; continuation
predicts each step with the exact tangent dz/dF = -J^-1 dR/dF and limits the
predicted chord rotation to ``MAX_STEP``, so a path follows one branch of
equilibria from the unloaded state (self-weight is switched on first, by
continuation in a gravity factor).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tubenet_cli.mechanics.chain_equations import Case, Chain, EquilibriumEquations, Loading
from tubenet_cli.mechanics.fold import fold_ahead as _fold_ahead

__all__ = [
    "Case",
    "Chain",
    "Loading",
    "Equilibrium",
    "EquilibriumEquations",
    "ConvergenceError",
    "solve_path",
    "follow",
    "linear_response",
]

MAX_STEP = 0.2  # rad: largest predicted rotation of a chord per continuation step
_DESCENT_TURN = 3.0  # rad: largest chord rotation of one downhill step past a fold
_DESCENT_STEPS = 20000  # downhill steps at most (a 3000-tube coil unwinding: about 6600)


class ConvergenceError(RuntimeError):
    """Newton did not converge even with the smallest continuation step."""


@dataclass(frozen=True)
class Equilibrium:
    """One equilibrium state.

    Attributes:
        force: end force F, N.
        theta: chord angles, rad.
        lam: end-line multiplier (pull; minus the vertical reaction at r_n), N.
        vertices: (n + 1, 2) seam positions, m.
        turns: seam turns, rad.
        spring_energy: stored energy, J.
        gravity_energy: potential of the weight, -sum m G.c, J.
    """

    force: float
    theta: np.ndarray
    lam: float
    vertices: np.ndarray
    turns: np.ndarray
    spring_energy: float
    gravity_energy: float


def _newton(
    system: EquilibriumEquations, z: np.ndarray, force: float, gamma: float
) -> np.ndarray | None:
    tol = 1e-11 * system.scale(force)
    r = system.residual(z, force, gamma)
    norm = float(np.max(np.abs(r)))
    for _ in range(60):
        try:
            step = system.solve(z, force, gamma, -r)
        except np.linalg.LinAlgError:
            return None
        biggest = float(np.max(np.abs(step[: z.size - (1 if system.pull else 0)]), initial=0.0))
        alpha = min(1.0, 0.5 / biggest) if biggest > 0 else 1.0
        while True:  # backtracking on the residual
            trial = z + alpha * step
            r_trial = system.residual(trial, force, gamma)
            n_trial = float(np.max(np.abs(r_trial)))
            if n_trial <= (1.0 - 1e-4 * alpha) * norm or alpha < 1e-3 or norm <= tol:
                break
            alpha *= 0.5
        z, r, norm = trial, r_trial, n_trial
        if norm <= tol and alpha * biggest < 1e-9:
            return z
        if not np.isfinite(norm):
            return None
    return z if norm <= 10 * tol else None


def _descend(
    system: EquilibriumEquations, z: np.ndarray, force: float, gamma: float
) -> np.ndarray | None:
    """A local minimum of the potential at (force, gamma), downhill from ``z`` (cantilever).

    Past a fold of the path (the smallest eigenvalue of the Hessian reaches zero: a long
    coil under its own weight snaps through), no equilibrium continues the branch and the
    chain snaps, quasi-statically, to a stable state downhill. Levenberg-damped Newton
    steps (H + mu I) dz = -R, with the tridiagonal H of ``chain_equations.py`` shifted until
    positive definite (banded Cholesky, O(n)), accepted when the potential decreases,
    then polished by :func:`_newton`. None for ``pull`` (a constrained saddle, not a
    minimum) or when no minimum is found.
    """
    from tubenet_cli.physics.rods.lapack import routine  # scipy's dptsv, scipy.linalg unread

    dptsv = routine("ptsv")

    if system.pull:
        return None
    tol = 1e-11 * system.scale(force)
    energy = system.lagrangian(z, force, gamma)
    r = system.residual(z, force, gamma)
    mu = 0.0
    for _ in range(_DESCENT_STEPS):
        if float(np.max(np.abs(r))) <= 1e3 * tol:
            return _newton(system, z, force, gamma)
        diag, off, _border = system.parts(z, force, gamma)
        diag, off = diag[1:], off[1:]
        floor = 1e-12 * float(np.max(np.abs(diag), initial=1.0))
        # solveh_banded([[0, off], [diag + mu]], -r, check_finite=False): its ?ptsv call
        _d, _e, step, info = dptsv(diag + mu, off.conj(), -r, False, False, False)
        if info > 0:  # not positive definite: shift further
            mu = max(4.0 * mu, floor * 1e6)
            continue
        if info < 0:
            raise ValueError(f"illegal value in {-info}th argument of internal pbsv")
        biggest = float(np.max(np.abs(step), initial=0.0))
        if biggest > _DESCENT_TURN:  # rad: no chord turns more than this in one step
            step *= _DESCENT_TURN / biggest
        trial = z + step
        e_trial = system.lagrangian(trial, force, gamma)
        if e_trial < energy:
            z, energy, mu = trial, e_trial, mu / 3.0
            r = system.residual(z, force, gamma)
        else:
            mu = max(4.0 * mu, floor * 1e6)
            if mu > 1e30:
                return None
    return None


def _follow(system: EquilibriumEquations, z, start: float, stop: float, param: str, fixed: float):
    """Continuation from start to stop (either way) in the force (param 'force', the gravity
    factor held at ``fixed``) or in the gravity factor (param 'gamma', the force at ``fixed``)."""
    value, depth = start, 0
    sense = 1.0 if stop >= start else -1.0
    tested = False  # the fold test of this converged state (once, at its first failure)
    while sense * (stop - value) > 0:
        force, gamma = (value, fixed) if param == "force" else (fixed, value)
        rhs = system.d_force(z) if param == "force" else system.d_gamma(z)
        try:
            tangent = -system.solve(z, force, gamma, rhs)
        except np.linalg.LinAlgError:
            tangent = np.zeros_like(z)
        speed = float(np.max(np.abs(tangent[: system.chain.n])))
        step = abs(stop - value)
        if speed * step > MAX_STEP:
            step = MAX_STEP / speed
        while True:
            nxt = stop if step >= abs(stop - value) else value + sense * step
            f1, g1 = (nxt, fixed) if param == "force" else (fixed, nxt)
            solved = _newton(system, z + (nxt - value) * tangent, f1, g1)
            if solved is not None:
                z, value, tested = solved, nxt, False
                break
            step *= 0.25
            depth += 1
            f_end, g_end = (stop, fixed) if param == "force" else (fixed, stop)
            if not (tested or system.pull):
                # a fold ahead: descend now rather than after 40 smaller steps (each a full
                # failed Newton); a path that recovers sees no fold and goes on unchanged
                tested = True
                if _fold_ahead(system, z, value, sense, param, fixed, tangent, MAX_STEP):
                    solved = _descend(system, z, f_end, g_end)
                    if solved is not None:
                        z, value = solved, stop
                        break
            if depth > 40:  # the branch ends (a fold): snap downhill under the full load
                solved = _descend(system, z, f_end, g_end)
                if solved is None:
                    where = (
                        f"F = {value:.6g} N" if param == "force"
                        else f"{100 * value:.3g} % of the network's own weight"
                    )  # fmt: skip
                    raise ConvergenceError(
                        f"no equilibrium found beyond {where}: the chain folds or snaps "
                        "through there (the model follows one quasi-static branch)"
                    )
                z, value = solved, stop
                break
    return z


def _state(system: EquilibriumEquations, z: np.ndarray, force: float) -> Equilibrium:
    theta, lam = system.split(z)
    a = system.a
    steps = a[:, None] * np.column_stack([np.cos(theta), np.sin(theta)])
    vertices = np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])
    turns = np.diff(theta)
    gx, gy = system.loading.gravity
    gravity_energy = -float(np.sum(system.w * (gx * np.cos(theta) + gy * np.sin(theta))))
    return Equilibrium(
        force,
        theta.copy(),
        lam,
        vertices,
        turns,
        system.chain.springs.energy(turns),
        gravity_energy,
    )


def _initial(chain: Chain, loading: Loading) -> np.ndarray:
    """Rest angles: chord 0 along x (cantilever) or the end on the +x axis (pull)."""
    theta = np.concatenate([[0.0], np.cumsum(chain.springs.rest)])
    if loading.case == "cantilever":
        return theta[1:]
    end = np.array([np.dot(chain.chords, np.cos(theta)), np.dot(chain.chords, np.sin(theta))])
    if np.hypot(*end) < 1e-9 * chain.chords.sum():
        raise ConvergenceError("the two ends meet at rest: the pull direction is undefined")
    return np.append(theta - np.arctan2(end[1], end[0]), 0.0)


def solve_path(chain: Chain, loading: Loading, forces: Sequence[float]) -> list[Equilibrium]:
    """Equilibria at every force (N, >= 0), in the order given, by continuation from F = 0.

    The first state of the path is the F = 0 state (with self-weight if any),
    reached from rest by continuation in the gravity factor.

    Raises:
        ConvergenceError: no equilibrium found along the path.
        ValueError: a negative force.
    """
    if any(f < 0 for f in forces):
        raise ValueError("forces must be >= 0 (use the direction for the sense)")
    system = EquilibriumEquations(chain, loading)
    z = _initial(chain, loading)
    if any(loading.gravity):
        z = _follow(system, z, 0.0, 1.0, "gamma", 0.0)
    gamma = 1.0 if any(loading.gravity) else 0.0
    solved: dict[float, Equilibrium] = {}
    value = 0.0
    for force in sorted(set(float(f) for f in forces) | {0.0}):
        z = _follow(system, z, value, force, "force", gamma)
        value = force
        solved[force] = _state(system, z, force)
    return [solved[float(f)] for f in forces]


def follow(chain: Chain, loading: Loading, state: Equilibrium, force: float) -> Equilibrium:
    """The equilibrium at ``force`` (N) by continuation from ``state`` (up or down)."""
    system = EquilibriumEquations(chain, loading)
    gamma = 1.0 if any(loading.gravity) else 0.0
    z = state.theta if system.pull else state.theta[1:]
    if system.pull:
        z = np.append(z, state.lam)
    return _state(system, _follow(system, z, state.force, force, "force", gamma), force)


def linear_response(chain: Chain, loading: Loading, state: Equilibrium) -> tuple[float, np.ndarray]:
    """Exact d(tip displacement along the force)/dF at a state, m/N, and dr_n/dF (m/N).

    From the linearised equilibrium J dz/dF = -dR/dF (implicit function theorem).
    """
    system = EquilibriumEquations(chain, loading)
    gamma = 1.0 if any(loading.gravity) else 0.0
    z = state.theta if system.pull else state.theta[1:]
    if system.pull:
        z = np.append(z, state.lam)
    dz = -system.solve(z, state.force, gamma, system.d_force(z))
    dtheta = system.split(dz)[0] if system.pull else np.concatenate([[0.0], dz])
    theta, a = state.theta, system.a
    dr = np.array([-np.dot(a * np.sin(theta), dtheta), np.dot(a * np.cos(theta), dtheta)])
    return float(np.dot(loading.direction, dr)), dr

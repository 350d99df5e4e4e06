"""Continuation in ln P*_A of the pair contact problem of :mod:`.contact_pair`.

Start (as :mod:`.contact_path`): both free sections (:mod:`.continuation`) at
an onset estimate (the first root of :func:`.contact.pair_contact_gap`, or the
caller's, e.g. the network's pair search) are cut at their closest points and
give the point system with F = 0; Newton on F(ln P*) = 0 then gives the onset
of the discrete problem itself, so both phi are continuous there. The path
climbs in ln P*_A (tangent predictor, adaptive steps, P*_B = lam^3/beta P*_A).
The point contact turns into a common arc where the two soft rods' physical
curvatures at the contact add up to 0, kappa_A/W_A + kappa_B/W_B = 0 (beyond,
the point solution penetrates; for identical neighbours this is the mirror
path's kappa(s_c) = 0): the switch is made at that P*, where the zero-length
arc is exact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tubenet_cli.physics import contact_path as cp
from tubenet_cli.physics import equations as eq
from tubenet_cli.physics.collocation import hermite_resample
from tubenet_cli.physics.contact_pair import (
    COMP_TAU,
    PairKey,
    arc_pair_system,
    point_pair_system,
    reaction,
    to_common,
)
from tubenet_cli.physics.continuation import Solution, continue_to
from tubenet_cli.physics.errors import SolverError
from tubenet_cli.physics.pieces import (
    KA,
    TH,
    N,
    PieceFailure,
    PieceSolution,
    PieceSystem,
    T,
    rod_rhs,
)

__all__ = [
    "PairState",
    "start_pair",
    "advance_pair",
    "solve_at",
    "arc_to_point",
    "reactions",
    "state_values",
]

_STEP_INIT, _STEP_MAX, _STEP_MIN = 0.05, 0.4, 1e-5
_B0 = 3  # first piece of B in the point system (4 in the arc system)


@dataclass
class PairState:
    """One converged pair solution: kind "point" or "arc", its system and solution."""

    kind: str
    p_star: float  # P*_A
    key: PairKey
    refine: float
    system: PieceSystem
    sol: PieceSolution
    torque: float = 0.0

    @property
    def b0(self) -> int:
        return _B0 if self.kind == "point" else _B0 + 1

    def value(self, name: str, which: str = "state") -> float:
        """phi_a, phi_b, gap_kappa, force (point), length (arc); or d/dlnP*, d/dM*_A."""
        z = {"state": None, "logp": self.sol.dz_dlogp, "torque": self.sol.dz_dtorque}[which]
        states, q = (self.sol.states, self.q) if z is None else self.system.unpack(z)
        return state_values(self.kind, states, q, self.key)[name]

    @property
    def q(self) -> np.ndarray:
        return self.sol.q

    @property
    def phi_a(self) -> float:
        return self.value("phi_a")

    @property
    def phi_b(self) -> float:
        return self.value("phi_b")


def state_values(kind: str, states, q, key: PairKey) -> dict[str, float]:
    """Quantities linear in the states (so their tangents follow from dz)."""
    b0 = _B0 if kind == "point" else _B0 + 1
    out = {"phi_a": float(states[0][TH, -1]), "phi_b": float(states[b0][TH, -1])}
    if kind == "point":
        out["gap_kappa"] = float(states[1][KA, -1] + states[b0 + 1][KA, -1] / key.lam)
        out["force"] = float(q[2])
    else:
        w_a = key.stiff_comp / key.ratio_a
        out["length"] = float(q[1] - q[0])
        out["f1"] = float(w_a * states[2][T, 0] - states[1][T, -1])  # T_A jumps by F1 at s1
        out["f2"] = float(states[3][T, 0] - w_a * states[2][T, -1])
    return out


def mesh(kind: str, q: np.ndarray, p_star: float, key: PairKey, refine: float) -> list:
    """tau meshes of all pieces (boundary layers of each tube at its own P*, r)."""
    p_b = key.p_scale * p_star
    if kind == "point":
        ta = cp.mesh("point", np.array([q[0], 0.0]), p_star, key.ratio_a, refine)
        tb = cp.mesh("point", np.array([q[1], 0.0]), p_b, key.ratio_b, refine)
        return [*ta, *tb]
    ta = cp.mesh("segment", np.array([q[0], q[1]]), p_star, key.ratio_a, refine)
    tb = cp.mesh("segment", np.array([q[2], q[3]]), p_b, key.ratio_b, refine)
    return [ta[0], ta[1], COMP_TAU, ta[2], *tb]


def _system(kind, taus, key):
    return (point_pair_system if kind == "point" else arc_pair_system)(taus, key)


def _resample(system: PieceSystem, states, q, p_star, taus_new):
    out = []
    for piece, y, tau in zip(system.pieces, states, taus_new, strict=True):
        lo, hi = piece.bounds(q)
        dy = (hi - lo) * rod_rhs(y, p_star, piece.sign, piece.stiff)
        out.append(hermite_resample(piece.tau, y, tau, dy))
    return out


def _valid(kind: str, q: np.ndarray) -> bool:
    if kind == "point":
        return 0.0 < q[0] < 0.5 and 0.0 < q[1] < 0.5
    return all(0.0 < v < 0.5 for v in q) and q[1] - q[0] > -0.05


def solve_at(old: PairState, p_star: float, torque: float, kind=None, guess=None) -> PairState:
    """Predict from ``old`` to (P*_A, M*_A), re-mesh, correct by Newton."""
    kind = kind or old.kind
    if guess is None:
        z = (
            old.system.pack(old.sol.states, old.q)
            + math.log(p_star / old.p_star) * old.sol.dz_dlogp
            + (torque - old.torque) * old.sol.dz_dtorque
        )
        states, q = old.system.unpack(z)
        src = old.system
    else:
        states, q, src = guess
    if not _valid(kind, q):
        raise PieceFailure("contact left the rods")
    taus = mesh(kind, q, p_star, old.key, old.refine)
    states = _resample(src, states, q, p_star, taus)
    system = _system(kind, taus, old.key)
    sol = system.solve(system.pack(states, q), p_star, torque)
    return PairState(kind, p_star, old.key, old.refine, system, sol, torque)


def _dense_soft(free: Solution, n: int = 2001):
    """s, physical states of the soft rod (6, n) and the junction state (stiff rod end)."""
    s = np.linspace(0.0, 0.5, n)
    y = eq.to_physical(
        s, hermite_resample(free.s, free.y, s, eq.rhs(free.y, free.p_star, free.ratio))
    )
    return s, y[6:], y[:6, -1]


def start_pair(key: PairKey, p_guess: float, refine: float = 1.0) -> PairState:
    """Onset of the pair contact near P*_A = ``p_guess``: point system, F = 0 (module docstring)."""
    free_a = continue_to([p_guess], key.ratio_a, refine=refine)[0]
    free_b = continue_to([key.p_scale * p_guess], key.ratio_b, refine=refine)[0]
    sa, ya, ja = _dense_soft(free_a)
    sb, yb, jb = _dense_soft(free_b)
    ua, va, _ = to_common(ya, ja, key, "a")
    ub, vb, _ = to_common(yb, jb, key, "b")
    band = 0.05 * min(1.0, key.lam)
    ia, ib = np.nonzero(va > band)[0][::2], np.nonzero(vb > band)[0][::2]
    dist = (ua[ia, None] - ub[None, ib]) ** 2 + (va[ia, None] - vb[None, ib]) ** 2
    i, j = np.unravel_index(int(np.argmin(dist)), dist.shape)
    q = np.array([sa[ia[i]], sb[ib[j]], 0.0])
    taus = mesh("point", q, p_guess, key, refine)
    states = []
    for free, lo, hi, rod, tau in (
        (free_a, 0.0, 0.5, 0, taus[0]), (free_a, 0.0, q[0], 1, taus[1]),
        (free_a, q[0], 0.5, 1, taus[2]), (free_b, 0.0, 0.5, 0, taus[3]),
        (free_b, 0.0, q[1], 1, taus[4]), (free_b, q[1], 0.5, 1, taus[5]),
    ):  # fmt: skip
        s_new = lo + (hi - lo) * tau
        slopes = eq.rhs(free.y, free.p_star, free.ratio)
        y = eq.to_physical(s_new, hermite_resample(free.s, free.y, s_new, slopes))
        states.append(y[6 * rod : 6 * rod + 6])
    system = point_pair_system(taus, key)
    try:
        sol = system.solve(system.pack(states, q), p_guess)
        state = PairState("point", p_guess, key, refine, system, sol)
        for _ in range(10):  # Newton in ln P* on F = 0
            dlog = -state.value("force") / state.value("force", "logp")
            if abs(dlog) < 1e-12:
                break
            state = solve_at(state, state.p_star * math.exp(dlog), 0.0)
    except PieceFailure as exc:
        raise SolverError(
            p_guess, key.ratio_a, f"pair contact onset not converged ({exc})"
        ) from exc
    return state


def _to_arc(prev: PairState) -> PairState:
    """Point -> arc where kappa_A + kappa_B/lam = 0, by Newton in ln P* from ``prev``."""
    state = prev
    for _ in range(10):
        g, dg = state.value("gap_kappa"), state.value("gap_kappa", "logp")
        if abs(g) < 1e-11:
            break
        state = solve_at(state, state.p_star * math.exp(-g / dg), state.torque)
    st, q, key = state.sol.states, state.q, state.key
    a1, b1 = st[1][:, -1], st[_B0 + 1][:, -1]
    comp = a1.copy()
    comp[N] = a1[N] + key.mu * b1[N]
    comp[T] = a1[T] - key.mu * b1[T]
    zero = np.repeat(comp[:, None], COMP_TAU.size, axis=1)
    states = [st[0], st[1], zero, st[2], st[3], st[4], st[5]]
    q_arc = np.array([q[0], q[0], q[1], q[1]])
    taus_old = [p.tau for p in state.system.pieces]
    arc_src = arc_pair_system([*taus_old[:2], COMP_TAU, *taus_old[2:]], key)
    return solve_at(state, state.p_star, state.torque, "arc", (states, q_arc, arc_src))


def arc_to_point(state: PairState) -> PairState:
    """The point system at a zero-length arc (F = the jump of T_A across it)."""
    st, q = state.sol.states, state.q
    force = float(st[3][T, 0] - st[1][T, -1])
    states = [st[0], st[1], st[3], st[4], st[5], st[6]]
    src = point_pair_system(
        [st_.tau for st_ in (state.system.pieces[k] for k in (0, 1, 3, 4, 5, 6))], state.key
    )
    guess = (states, np.array([q[0], q[2], force]), src)
    return solve_at(state, state.p_star, state.torque, "point", guess)


def advance_pair(state: PairState, target: float) -> PairState:
    """Continue in ln P*_A from ``state`` (M* fixed) up to ``target``."""
    step = _STEP_INIT
    while state.p_star < target * (1 - 1e-13):
        dlog = min(step, math.log(target / state.p_star))
        p_new = target if dlog >= math.log(target / state.p_star) else state.p_star * math.exp(dlog)
        try:
            new = solve_at(state, p_new, state.torque)
            for name in ("phi_a", "phi_b"):
                pred = state.value(name) + dlog * state.value(name, "logp")
                if abs(new.value(name) - pred) > 0.02:
                    raise PieceFailure("junction angle far from prediction")
            if new.kind == "point" and new.value("gap_kappa") > 0.0:
                new = _to_arc(state)
            elif new.kind == "arc" and new.value("length") < 0.0:
                raise PieceFailure("arc length negative")
        except PieceFailure as exc:
            step *= 0.5
            if step < _STEP_MIN:
                raise SolverError(
                    target, state.key.ratio_a,
                    f"pair contact continuation stalled at P*_A = {state.p_star:.6g} ({exc})",
                ) from exc  # fmt: skip
            continue
        state = new
        step = min(step * 1.5, _STEP_MAX) if state.sol.iterations <= 3 else step * 0.8
    return state


def reactions(state: PairState):
    """Contact reactions (Rx, Ry, m_R) on A and on B, each in its own frame and units."""
    st, p, key = state.sol.states, state.p_star, state.key
    b0 = state.b0
    if state.kind == "point":
        ra = reaction(st[1][:, -1], st[2][:, 0], st[0][:, -1], p, key.ratio_a)
    else:
        ra = reaction(st[1][:, -1], st[3][:, 0], st[0][:, -1], p, key.ratio_a)
    rb = reaction(st[b0 + 1][:, -1], st[b0 + 2][:, 0], st[b0][:, -1], key.p_scale * p, key.ratio_b)
    return ra, rb

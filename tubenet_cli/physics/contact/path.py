"""Continuation of the contact problem of :mod:`.bvp` in ln P* and in M*.

Path: the contact-free solution (:mod:`.continuation`) at the onset estimate of
:func:`.onset.contact_onset` is cut at the soft rod's bulge (largest interior
u) and is the point-contact solution with F_c = 0 there; Newton on F_c(ln P*)
then gives the onset of the discrete problem itself, so phi is continuous at
onset by construction. The path then climbs in ln P* (tangent predictor,
adaptive steps). A point contact turns into a segment when the soft rod's
curvature at the contact point reaches 0 (beyond, it would penetrate the wall):
the switch is made at that P*, where the zero-length segment is exact.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np

from tubenet_cli.physics.contact.bvp import CONTACT_KINDS, SYSTEMS, ContactKind, contact_force
from tubenet_cli.physics.contact.pieces import (
    KA,
    TH,
    PieceFailure,
    PieceSolution,
    PieceSystem,
    T,
    X,
    Y,
    resample,
    tau_mesh,
)
from tubenet_cli.physics.contact.stepping import (
    Which,
    climb,
    newton_in_logp,
    newton_in_torque,
    predict,
)
from tubenet_cli.physics.errors import SolverError
from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.collocation import hermite_resample, layer_sizes
from tubenet_cli.physics.rods.continuation import Solution
from tubenet_cli.physics.rods.section import seam_coordinates

__all__ = [
    "PathState",
    "Observables",
    "observables",
    "CONTACT_KINDS",
    "checked_kind",
    "start_from_free",
    "advance",
    "onset_state",
    "torque_to_opening",
    "mesh",
]

_STEP_INIT, _STEP_MAX, _STEP_MIN = 0.05, 0.4, 1e-5


Quantity = Literal["force", "kappa", "length", "phi"]
"""F_c, kappa- at the contact (at s1 for a segment), the segment length, the junction angle."""


def checked_kind(kind: str) -> ContactKind:
    """``kind`` itself if it is one of :data:`CONTACT_KINDS`; a ValueError otherwise."""
    for known in CONTACT_KINDS:
        if kind == known:
            return known
    raise ValueError(f"contact kind must be 'point' or 'segment', not {kind!r}")


@dataclass
class PathState:
    """One converged contact solution: kind "point" or "segment", its system and solution."""

    kind: ContactKind
    p_star: float
    ratio: float
    a: float  # e_seam / (2 W)
    refine: float
    system: PieceSystem
    sol: PieceSolution
    torque: float = 0.0

    def __post_init__(self) -> None:
        checked_kind(self.kind)

    @property
    def q(self) -> np.ndarray:
        return self.sol.q

    @property
    def force(self) -> float:
        t_before = float(self.sol.states[1][T, -1])
        return contact_force(self.kind, self.q, t_before, self.p_star)

    @property
    def phi(self) -> float:
        return float(self.sol.states[0][TH, -1])

    def value(self, name: Quantity, which: Which = "state") -> float:
        """F_c, kappa at the contact, segment length or phi; or their d/dlnP* / d/dM*."""
        z = {"state": None, "logp": self.sol.dz_dlogp, "torque": self.sol.dz_dtorque}[which]
        states, q = (self.sol.states, self.q) if z is None else self.system.unpack(z)
        return _READERS[name](self, states, q, which)


def _force(state: PathState, states: list[np.ndarray], q: np.ndarray, which: Which) -> float:
    force = contact_force(state.kind, q, float(states[1][T, -1]), state.p_star)  # linear
    if which == "logp" and state.kind == "segment":  # and d/dlnP* of the factor P*
        force += state.p_star * float(state.q[1] - state.q[0])
    return force


_READERS: dict[Quantity, Callable[[PathState, list[np.ndarray], np.ndarray, Which], float]] = {
    "force": _force,
    "kappa": lambda state, states, q, which: float(states[1][KA, -1]),
    "length": lambda state, states, q, which: float(q[1] - q[0]),
    "phi": lambda state, states, q, which: float(states[0][TH, -1]),
}


@dataclass(frozen=True)
class Observables:
    """What a contact solution answers at its junction (units of :mod:`.curve`).

    Attributes:
        phi: junction angle theta+(1/2), rad.  w_eff: W_eff/W = 2 x_j.
        h_eff: H_eff/W = y-(0) - y+(0).  compliance: dphi/dM* of the solution (the
            exact linear response, Supp. F with contact), W/B+; ``stiffness`` its inverse.
    """

    phi: float
    w_eff: float
    h_eff: float
    compliance: float

    @property
    def stiffness(self) -> float:
        """K* = dM*/dphi, B+/W per unit length."""
        return 1.0 / self.compliance


def observables(state: PathState) -> Observables:
    """The junction angle, W_eff, H_eff and compliance of a contact solution (the one
    reader: :mod:`.curve` and the table builder read them here)."""
    plus, soft = state.sol.states[0], state.sol.states[1]
    return Observables(
        phi=float(plus[TH, -1]),
        w_eff=2.0 * float(plus[X, -1]),
        h_eff=float(soft[Y, 0] - plus[Y, 0]),
        compliance=float(state.sol.dz_dtorque[state.system.offsets[1] - 6 + TH]),
    )


def mesh(
    kind: str, q: np.ndarray, p_star: float, ratio: float, refine: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """tau meshes of the three pieces for the contact at ``q`` (boundary layers at P*, r)."""
    lm, lp = layer_sizes(p_star, ratio)
    first = float(q[0])
    second = float(q[1]) if checked_kind(kind) == "segment" else first
    return (
        tau_mesh(0.5, [(1, lm), (1, lp)], refine),
        tau_mesh(first, [(1, lm)], refine),
        tau_mesh(0.5 - second, [(0, lm), (1, lm), (1, lp)], refine),
    )


_ON_ROD: dict[ContactKind, Callable[[np.ndarray], bool]] = {
    "point": lambda q: bool(0.0 < q[0] < 0.5),
    "segment": lambda q: bool(0.0 < q[0] < 0.5 and 0.0 < q[1] < 0.5 and q[1] - q[0] > -0.05),
}
"""Whether predicted parameters still lie on the soft rod (a segment may be slightly
negative in length: the Newton correction decides)."""


def _solve_at(
    old: PathState,
    p_star: float,
    torque: float,
    kind: ContactKind | None = None,
    guess: tuple[list[np.ndarray], np.ndarray] | None = None,
) -> PathState:
    """Predict from ``old`` to (P*, M*), re-mesh, correct by Newton; PathState or PieceFailure."""
    kind = old.kind if kind is None else kind
    states, q = predict(old, p_star, torque) if guess is None else guess
    if not _ON_ROD[kind](q):
        raise PieceFailure(f"contact {kind} left the rod")
    taus = mesh(kind, q, p_star, old.ratio, old.refine)
    states = resample(old.system, states, q, p_star, taus)
    system = SYSTEMS[kind](taus, old.ratio, old.a)
    sol = system.solve(system.pack(states, q), p_star, torque)
    return PathState(kind, p_star, old.ratio, old.a, old.refine, system, sol, torque)


def start_from_free(free: Solution, a: float, refine: float = 1.0) -> PathState:
    """Point-contact system at the free solution's P*, cut at the soft rod's bulge."""
    p, r = free.p_star, free.ratio
    s_f = np.linspace(0.0, 0.5, 4001)
    dense = eq.to_physical(s_f, hermite_resample(free.s, free.y, s_f, eq.rhs(free.y, p, r)))
    phi = dense[eq.TH_P, -1]
    u, _ = seam_coordinates(dense[eq.X_M], dense[eq.Y_M], dense[eq.X_M, -1], dense[eq.Y_M, -1], phi)
    du = np.cos(dense[eq.TH_M] - phi)
    peaks = np.nonzero((du[:-2] > 0) & (du[1:-1] <= 0))[0] + 1
    k = int(peaks[np.argmax(u[peaks])]) if peaks.size else int(np.argmin(du[:-1]))
    s_c = float(s_f[k])
    q = np.array([s_c, 0.0])
    taus = mesh("point", q, p, r, refine)
    slopes = eq.rhs(free.y, p, r)
    pieces_s = (0.5 * taus[0], s_c * taus[1], s_c + (0.5 - s_c) * taus[2])
    states = []
    for rod, s_new in zip((0, 1, 1), pieces_s, strict=True):
        y = eq.to_physical(s_new, hermite_resample(free.s, free.y, s_new, slopes))
        states.append(y[6 * rod : 6 * rod + 6])
    system = SYSTEMS["point"](taus, r, a)
    sol = system.solve(system.pack(states, q), p)
    return PathState("point", p, r, a, refine, system, sol)


def onset_state(state: PathState) -> PathState:
    """Newton in ln P* on F_c = 0 (point contact): the onset of the discrete problem."""
    return newton_in_logp(
        state,
        lambda st: (st.value("force"), st.value("force", "logp")),
        _at_p_star,
        iterations=8,
        step_tol=1e-12,
    )


def _at_p_star(state: PathState, p_star: float) -> PathState:
    return _solve_at(state, p_star, state.torque)


def _to_segment(prev: PathState) -> PathState:
    """Point -> segment where kappa(s_c) = 0, by Newton in ln P* from ``prev`` (kappa < 0)."""
    state = newton_in_logp(
        prev,
        lambda st: (st.value("kappa"), st.value("kappa", "logp")),
        _at_p_star,
        iterations=8,
        value_tol=1e-11,
    )
    states, q = state.sol.states, state.q
    q_seg = np.array([q[0], q[0], states[2][T, 0]])
    return _solve_at(state, state.p_star, state.torque, "segment", (states, q_seg))


def _corrected(state: PathState, p_new: float, dlog: float) -> PathState:
    """The next state of :func:`advance`: a point turns into a segment where kappa(s_c) > 0."""
    new = _solve_at(state, p_new, state.torque)
    if abs(new.phi - state.phi - dlog * state.value("phi", "logp")) > 0.02:
        raise PieceFailure("junction angle far from prediction")
    if new.kind == "point" and new.value("kappa") > 0.0:
        new = _to_segment(state)
    elif new.kind == "segment" and (new.value("length") < 0.0):
        raise PieceFailure("segment length negative")
    return new


def _stalled(state: PathState, target: float, exc: PieceFailure) -> SolverError:
    message = f"contact continuation stalled at P* = {state.p_star:.6g} ({exc})"
    return SolverError(target, state.ratio, message)


def advance(state: PathState, target: float) -> PathState:
    """Continue in ln P* from ``state`` (M* fixed) up to ``target`` (:func:`.stepping.climb`)."""
    return climb(
        state,
        target,
        _corrected,
        step=_STEP_INIT,
        step_max=_STEP_MAX,
        step_min=_STEP_MIN,
        stalled=lambda st, exc: _stalled(st, target, exc),
    )[0]


_SHRINKING: dict[ContactKind, Quantity] = {"segment": "length", "point": "force"}
"""What an opening torque drives to zero: a segment's length, then the point force."""


def torque_to_opening(state: PathState) -> PathState:
    """Continue in M* (opening: F_c decreasing) to the torque M*_open at which F_c = 0.

    A segment first shrinks to a point (length 0, switch to the point system
    there), then the point force falls to 0. Newton steps on the length / the
    force, limited to 0.02 rad of predicted junction rotation, halved on failure.
    """

    def residual(st: PathState) -> tuple[float, float, bool]:
        name = _SHRINKING[st.kind]
        return st.value(name), st.value(name, "torque"), st.kind == "point"

    def to_point(st: PathState) -> PathState:
        states, q = st.sol.states, st.q
        force = contact_force("segment", q, states[1][T, -1], st.p_star)
        return _solve_at(st, st.p_star, st.torque, "point", (states, np.array([q[0], force])))

    return newton_in_torque(
        state,
        residual,
        lambda st: [st.value("phi", "torque")],
        lambda st, torque: _solve_at(st, st.p_star, torque),
        to_point,
        failed=lambda st, exc: exc,
        not_found=lambda st: SolverError(st.p_star, st.ratio, "no opening torque found"),
    )

"""Junction states of two differing same-side neighbours, with contact (:mod:`.contact_pair`).

:func:`pair_curve` answers, at every P*_A, both tubes of the pair: before the
pair's first contact their free sections (:func:`.api.cross_section`), after
it the pair solution continued from the onset (:mod:`.contact_pair_path`).
Units: each tube in its own (lengths over its W, torques and stiffnesses over
its B+/W); P*_B = (lam^3/beta) P*_A.

Stiffness with contact: the same physical torque M is applied at both
junctions (M*_A = M W_A/B+_A, M*_B = M W_B/B+_B, as the symmetric torque of
the mirror problem); K_A = dM*_A/dphi_A, K_B = dM*_B/dphi_B at M = 0 (exact
linear response of the Newton Jacobian). The opening torque M_open < 0 (the
contact force falls to 0 under it; an arc first shrinks to a point) and each
tube's opening angle phi(0) - phi(M_open) come from a continuation in M
(:func:`pair_opening`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from tubenet_cli.physics import contact_pair_path as pp
from tubenet_cli.physics.api import cross_section
from tubenet_cli.physics.contact_pair import PairKey
from tubenet_cli.physics.contact_pair_balance import pair_penetration
from tubenet_cli.physics.errors import SolverError
from tubenet_cli.physics.pieces import TH, PieceFailure, X, Y

__all__ = [
    "PairSide",
    "PairSection",
    "pair_curve",
    "pair_opening",
    "pair_onset_estimate",
    "FORCE_TOL",
    "PENETRATION_TOL",
]

FORCE_TOL = 1e-8  # B+_A/W_A^2: allowed negative contact force (point force or arc end forces)
PENETRATION_TOL = 1e-7  # W_A: allowed crossing of the two tubes' rods (dense Hermite check)


@dataclass(frozen=True)
class PairSide:
    """One tube of the pair: phi (rad), w_eff, h_eff (over its W), K* (its B+/W), opening angle."""

    phi: float
    w_eff: float
    h_eff: float
    stiffness: float
    opening_angle: float | None = None


@dataclass(frozen=True)
class PairSection:
    """Both tubes at P*_A: ``a`` and ``b`` (:class:`PairSide`), kind "none", "point" or "arc".

    ``contact_force``: |R| on A (B+_A/W_A^2 per unit length); ``contact_length``: arc
    length over W_A; ``onset_p_star``: P*_A of first contact (None: none found);
    ``penetration``: largest crossing of the rods, W_A (<= :data:`PENETRATION_TOL`).
    ``state``: the raw pair solution (None before the onset).
    """

    p_star: float
    key: PairKey
    kind: str
    a: PairSide
    b: PairSide
    contact_force: float
    contact_length: float
    onset_p_star: float | None
    penetration: float = -math.inf
    state: pp.PairState | None = None

    @property
    def in_contact(self) -> bool:
        return self.kind != "none"


def _side(state: pp.PairState, first: int, scale: float) -> PairSide:
    st = state.sol.states
    plus, minus = st[first], st[first + 1]
    dphi = float(state.sol.dz_dtorque[state.system.offsets[first + 1] - 6 + TH])
    return PairSide(
        phi=float(plus[TH, -1]),
        w_eff=2.0 * float(plus[X, -1]),
        h_eff=float(minus[Y, 0] - plus[Y, 0]),
        stiffness=scale / dphi,
    )


def _from_state(state: pp.PairState, onset: float) -> PairSection:
    vals = pp.state_values(state.kind, state.sol.states, state.q, state.key)
    ends = (vals["force"],) if state.kind == "point" else (vals["f1"], vals["f2"])
    if min(ends) < -FORCE_TOL:
        raise SolverError(state.p_star, state.key.ratio_a,
                          f"pair contact pulls (end forces {ends}): configuration not modelled")  # fmt: skip
    pen = pair_penetration(state)
    if pen > PENETRATION_TOL:
        raise SolverError(state.p_star, state.key.ratio_a,
                          f"pair contact solution crosses the neighbour by {pen:.2e} W")  # fmt: skip
    ra, _ = pp.reactions(state)
    return PairSection(
        p_star=state.p_star,
        key=state.key,
        kind=state.kind,
        a=_side(state, 0, 1.0),
        b=_side(state, state.b0, 1.0 / state.key.nu),  # dM*_B = dM*_A / nu
        contact_force=math.hypot(ra[0], ra[1]),
        contact_length=0.0 if state.kind == "point" else vals["length"],
        onset_p_star=onset,
        penetration=pen,
        state=state,
    )


def _free(p_star: float, key: PairKey, onset: float | None) -> PairSection:
    sides = []
    for p, r in ((p_star, key.ratio_a), (key.p_scale * p_star, key.ratio_b)):
        sec = cross_section(p, r)
        sides.append(PairSide(sec.phi, sec.w_eff, sec.h_eff, sec.stiffness))
    return PairSection(p_star, key, "none", sides[0], sides[1], 0.0, 0.0, onset)


def pair_onset_estimate(
    key: PairKey, lo: float = 1.0, hi: float = 1e4, *, same_side: bool = True
) -> float | None:
    """P*_A of first contact from the free profiles (:func:`.contact.pair_contact_gap`)."""
    from tubenet_cli.physics.api import cross_section
    from tubenet_cli.physics.contact import pair_contact_gap
    from tubenet_cli.physics.roots import brentq

    def gap(log_p: float) -> float:
        p = math.exp(log_p)
        sa = cross_section(p, key.ratio_a, direct=True, profile=True)
        sb = cross_section(key.p_scale * p, key.ratio_b, direct=True, profile=True)
        return pair_contact_gap(sa, 1.0, sb, key.lam, key.seam_a, same_side)

    grid = np.linspace(math.log(lo), math.log(hi), int(4 * math.log10(hi / lo)) + 1)
    prev = None
    for g in grid:
        val = gap(float(g))
        if val <= 0.0:
            return math.exp(g) if prev is None else math.exp(brentq(gap, prev, g, xtol=1e-8))
        prev = float(g)
    return None


@lru_cache(maxsize=64)
def _onset(key: PairKey, guess: float | None, refine: float) -> pp.PairState | None:
    p0 = guess if guess is not None else pair_onset_estimate(key)
    return None if p0 is None else pp.start_pair(key, p0, refine)


def pair_curve(
    p_stars: Sequence[float] | np.ndarray,
    key: PairKey,
    *,
    onset_guess: float | None = None,
    opening: bool = False,
    refine: float = 1.0,
) -> list[PairSection]:
    """Pair sections at every P*_A (any order) for the pair type ``key``.

    ``onset_guess``: P*_A of first contact from elsewhere (the network's pair search),
    else found from the free profiles. ``opening``: also the opening angles.

    Raises:
        SolverError: a point cannot be solved, or its contact pulls.
    """
    start = _onset(key, None if onset_guess is None else float(onset_guess), float(refine))
    onset = None if start is None else start.p_star
    out: list[PairSection | None] = [None] * len(p_stars)
    state = start
    for k in sorted(range(len(p_stars)), key=lambda i: float(p_stars[i])):
        p = float(p_stars[k])
        if state is None or onset is None or p <= onset:
            out[k] = _free(p, key, onset)
            continue
        state = pp.advance_pair(state, p)
        sec = _from_state(state, onset)
        out[k] = pair_opening(sec) if opening else sec
    return [c for c in out if c is not None]


def pair_opening(sec: PairSection) -> PairSection:
    """``sec`` with both opening angles: continue in M*_A < 0 until the contact releases.

    An arc first shrinks to a point (switch there), then the point force falls to 0;
    Newton steps on the length / the force, limited to 0.02 rad of predicted turn of
    either junction, halved on failure.
    """
    from dataclasses import replace

    state = sec.state
    if state is None:
        return sec
    limit = 0.02
    for _ in range(200):
        name = "length" if state.kind == "arc" else "force"
        g, dg = state.value(name), state.value(name, "torque")
        if abs(g) < 1e-11:
            if state.kind == "point":
                a = replace(sec.a, opening_angle=sec.a.phi - state.phi_a)
                b = replace(sec.b, opening_angle=sec.b.phi - state.phi_b)
                return replace(sec, a=a, b=b)
            state = pp.arc_to_point(state)
            continue
        delta = -g / dg
        turn = max(abs(delta * state.value(n, "torque")) for n in ("phi_a", "phi_b"))
        if turn > limit:
            delta *= limit / turn
        try:
            state = pp.solve_at(state, state.p_star, state.torque + delta)
        except PieceFailure:
            limit *= 0.5
            if limit < 1e-6:
                raise SolverError(sec.p_star, sec.key.ratio_a, "pair opening not found") from None
    raise SolverError(sec.p_star, sec.key.ratio_a, "no pair opening torque found")

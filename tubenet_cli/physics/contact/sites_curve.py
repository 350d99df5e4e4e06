"""Junction states of two neighbours in contact at one or two sites (:mod:`.sites`).

:func:`sites_curve` answers, at every P*_A, both tubes of a pair whose stiff
faces lie on opposite sheets (or, with ``same_side``, on the same one): before
the pair's first contact their free sections, after it the site solution
continued from the onset (:mod:`.sites_path`). Units: each tube
in its own (lengths over its W, torques and stiffnesses over its B+/W);
P*_B = (lam^3/beta) P*_A. Stiffness with contact: the same physical seam
moment M at both junctions (of opposite signs in the two own frames for
opposite faces, :meth:`.sites.Layout.tube`), K_A = dM*_A/dphi_A,
K_B = dM*_B/dphi_B at M = 0 (exact linear response of the Newton Jacobian;
for identical same-side tubes the symmetric torque of the mirror problem).
With ``opening`` each tube's opening angle, its junction's turn under the seam
moment that releases the contact (:mod:`.sites_opening`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np

from tubenet_cli.physics.api import cross_section
from tubenet_cli.physics.contact.pair import PairKey
from tubenet_cli.physics.contact.pieces import TH, X, Y
from tubenet_cli.physics.contact.sites import Tube
from tubenet_cli.physics.contact.sites_balance import sites_penetration
from tubenet_cli.physics.contact.sites_opening import sites_opening
from tubenet_cli.physics.contact.sites_path import SitesState, advance_sites, start_sites
from tubenet_cli.physics.errors import SolverError

__all__ = [
    "PairSide",
    "SitesSection",
    "SiteKind",
    "sites_curve",
    "pair_onset_estimate",
    "PENETRATION_TOL",
]

SiteKind = Literal["point", "arc"]
"""A shared contact point of the two tubes, or a common arc of their rods."""

PENETRATION_TOL = 1e-7  # W_A: allowed crossing of the two tubes' rods (dense Hermite check)


@dataclass(frozen=True)
class PairSide:
    """One tube of the pair: phi (rad), w_eff, h_eff (over its W), K* (its B+/W), opening angle."""

    phi: float
    w_eff: float
    h_eff: float
    stiffness: float
    opening_angle: float | None = None


def pair_onset_estimate(
    key: PairKey, lo: float = 1.0, hi: float = 1e4, *, same_side: bool = True
) -> float | None:
    """P*_A of first contact from the free profiles (:func:`.onset.pair_contact_gap`)."""
    from tubenet_cli.physics.contact.onset import pair_contact_gap
    from tubenet_cli.physics.rods.roots import brentq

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


@dataclass(frozen=True)
class SitesSection:
    """Both tubes at P*_A: ``a``, ``b`` (:class:`.PairSide`); ``kinds`` per site ("point",
    "arc"; empty before contact); ``contact_force``: sum of |R| on A (B+_A/W_A^2);
    ``contact_length``: total arc length over W_A; ``state``: the raw solution."""

    p_star: float
    key: PairKey
    kinds: tuple[SiteKind, ...]
    a: PairSide
    b: PairSide
    contact_force: float
    contact_length: float
    onset_p_star: float | None
    penetration: float = -math.inf
    state: SitesState | None = None

    @property
    def in_contact(self) -> bool:
        return bool(self.kinds)


def _side(state: SitesState, tube: Tube, scale: float) -> PairSide:
    layout, st = state.layout, state.sol.states
    plus, minus = layout.indices(tube, 0), layout.indices(tube, 1)
    end = int(state.system.offsets[plus[-1] + 1]) - 6
    return PairSide(
        phi=float(st[plus[-1]][TH, -1]),
        w_eff=2.0 * float(st[plus[-1]][X, -1]),
        h_eff=float(st[minus[0]][Y, 0] - st[plus[0]][Y, 0]),
        stiffness=scale / float(state.sol.dz_dtorque[end + TH]),
    )


def _from_state(state: SitesState, onset: float) -> SitesSection:
    from tubenet_cli.physics.contact.sites_balance import _reactions

    pen = sites_penetration(state)
    if pen > PENETRATION_TOL:
        raise SolverError(state.p_star, state.key.ratio_a,
                          f"site contact solution crosses the neighbour by {pen:.2e} W")  # fmt: skip
    sites = state.layout.sites
    return SitesSection(
        p_star=state.p_star,
        key=state.key,
        kinds=tuple("arc" if s.arc else "point" for s in sites),
        a=_side(state, "a", 1.0),
        b=_side(state, "b", state.layout.tube("b")[2]),  # dM*_B = +-dM*_A / nu
        contact_force=float(sum(math.hypot(r[0], r[1]) for r in _reactions(state, "a"))),
        contact_length=sum(state.value("length", site=k) for k, s in enumerate(sites) if s.arc),
        onset_p_star=onset,
        penetration=pen,
        state=state,
    )


def _free(p_star: float, key: PairKey, onset: float | None) -> SitesSection:
    sides = []
    for p, r in ((p_star, key.ratio_a), (key.p_scale * p_star, key.ratio_b)):
        sec = cross_section(p, r)
        sides.append(PairSide(sec.phi, sec.w_eff, sec.h_eff, sec.stiffness))
    return SitesSection(p_star, key, (), sides[0], sides[1], 0.0, 0.0, onset)


@lru_cache(maxsize=64)
def _onset(key: PairKey, same_side: bool, guess: float | None, refine: float) -> SitesState | None:
    p0 = guess if guess is not None else pair_onset_estimate(key, same_side=same_side)
    return None if p0 is None else start_sites(key, same_side, p0, refine)


def sites_curve(
    p_stars: Sequence[float] | np.ndarray,
    key: PairKey,
    *,
    same_side: bool = False,
    onset_guess: float | None = None,
    refine: float = 1.0,
    opening: bool = False,
) -> list[SitesSection]:
    """Site sections at every P*_A (any order) for the pair type ``key``.

    ``onset_guess``: P*_A of first contact from elsewhere (the network's pair search),
    else found from the free profiles. ``opening``: also the opening angles.

    Raises:
        SolverError: a point cannot be solved, a contact pulls, or the rods cross
            where no site holds them apart (a second site closing later).
    """
    guess = None if onset_guess is None else float(onset_guess)
    start = _onset(key, bool(same_side), guess, float(refine))
    onset = None if start is None else start.p_star
    out: list[SitesSection | None] = [None] * len(p_stars)
    state = start
    for k in sorted(range(len(p_stars)), key=lambda i: float(p_stars[i])):
        p = float(p_stars[k])
        if state is None or onset is None or p <= onset:
            out[k] = _free(p, key, onset)
            continue
        state = advance_sites(state, p)
        sec = _from_state(state, onset)
        if opening:
            from dataclasses import replace

            open_a, open_b, _ = sites_opening(state)
            sec = replace(sec, a=replace(sec.a, opening_angle=open_a),
                          b=replace(sec.b, opening_angle=open_b))  # fmt: skip
        out[k] = sec
    return [c for c in out if c is not None]

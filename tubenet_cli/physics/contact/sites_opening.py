"""Opening of a site contact under a seam moment (:mod:`.sites`, Supp. F).

A seam moment M acts on both junctions, M*_A on A and M*_B = m_B M*_A on B
(own frames and units; m_B = 1/nu same side, -1/nu opposite faces,
:meth:`.sites.Layout.tube`). Its sign is the one that unloads the
contact (-sign of d(force or arc length)/dM*_A). Continuation in M*_A: an arc
first shrinks to a point (:func:`arc_to_point` there), then Newton on the
point force to 0, steps limited to 0.02 rad of predicted turn of either
junction, halved on failure. Each tube's opening angle is its junction's
rotation in the sense of its own torque, sign(M*) (phi(M_open) - phi(0)), so
that the seam's opening turn is their sum, as for same-side pairs; the sum is
> 0, one of them may be < 0 (a tube held back by the contact springs forward
as it releases). At M_open each tube is the free half section under its own
M* (tested against :func:`.bvp.free_system`).
"""

from __future__ import annotations

import math

import numpy as np

from tubenet_cli.physics.contact.pieces import PieceFailure, T
from tubenet_cli.physics.contact.sites import Layout, sites_system
from tubenet_cli.physics.contact.sites_path import SiteQuantity, SitesState, solve_sites_at
from tubenet_cli.physics.contact.stepping import newton_in_torque
from tubenet_cli.physics.errors import SolverError

__all__ = ["arc_to_point", "sites_opening"]


def arc_to_point(state: SitesState, k: int) -> SitesState:
    """Site k's zero-length arc as a point (F = omega_A times the jump of T_A across it)."""
    from dataclasses import replace

    layout, st, q = state.layout, state.sol.states, state.sol.q
    site, j = layout.sites[k], layout.q0(k)
    pcs = layout.indices("a", site.rod_a)
    omega = 1.0 if site.rod_a == 1 else -1.0
    force = omega * float(st[pcs[2]][T, 0] - st[pcs[0]][T, -1])
    states = st[: pcs[1]] + st[pcs[1] + 1 :]
    taus = [p.tau for p in state.system.pieces]
    taus = taus[: pcs[1]] + taus[pcs[1] + 1 :]
    sites = list(layout.sites)
    sites[k] = replace(site, arc=False)
    new = Layout(layout.key, layout.orient, tuple(sites))
    q_point = np.concatenate([q[:j], [q[j], q[j + 2], force], q[j + 4 :]])
    guess = (new, sites_system(taus, new), states, q_point)
    return solve_sites_at(state, state.p_star, state.torque, guess)


def sites_opening(state: SitesState) -> tuple[float, float, float]:
    """(opening angle of A, of B (rad), M*_A at the opening) of a one-site contact state."""
    if len(state.layout.sites) != 1:
        raise SolverError(state.p_star, state.key.ratio_a, "opening of several sites not modelled")
    start = state
    first: SiteQuantity = "length" if state.layout.sites[0].arc else "force"
    direction = -math.copysign(1.0, state.value(first, "torque"))

    def residual(st: SitesState) -> tuple[float, float, bool]:
        arc = st.layout.sites[0].arc
        name: SiteQuantity = "length" if arc else "force"
        return st.value(name), st.value(name, "torque"), not arc

    def failed(st: SitesState, exc: PieceFailure) -> SolverError:
        return SolverError(st.p_star, st.key.ratio_a, "pair opening not found")

    state = newton_in_torque(
        state,
        residual,
        lambda st: [st.value("phi_a", "torque"), st.value("phi_b", "torque")],
        lambda st, torque: solve_sites_at(st, st.p_star, torque),
        lambda st: arc_to_point(st, 0),
        failed=failed,
        not_found=lambda st: SolverError(st.p_star, st.key.ratio_a, "no pair opening torque found"),
    )
    m_b = state.layout.tube("b")[2]
    sign_a = math.copysign(1.0, direction)
    open_a = sign_a * (state.phi_a - start.phi_a)
    open_b = math.copysign(1.0, direction * m_b) * (state.phi_b - start.phi_b)
    return open_a, open_b, float(state.torque)

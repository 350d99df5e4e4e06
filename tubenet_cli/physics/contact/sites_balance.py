"""Free-body check of a site contact solution (:mod:`.sites`), from the shapes.

With the primitives of :mod:`.balance`, for any sites and either orientation. Each
half section (own frame and units): gas on both rods (Simpson on the Hermite
interpolant; -P* n stiff, +P* n soft; on a common arc B's rod is A's
composite piece mapped into B's frame), the mid cut's -F(0), -m(0), the
reactions R, m_R of its sites (:func:`.pair.reaction`, from the rod's
own jumps, gas sign omega), the seam's load F(1/2), m(1/2): ``rods`` is their
resultant, ``centre_cut`` the net load (rods and gas) passed on across the
mid cut (zero in a free network; (0, 0, M*) under an applied torque). Third
law per site: R_A + R_B' = 0 in force and moment about J_A (B mapped by the
rotation or the reflection). :func:`sites_penetration`: the crossing of the
two tubes' rods along the seam line, as :func:`.onset.pair_contact_gap`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tubenet_cli.physics.contact.balance import centre_cut_load, internal_load, pressure_load
from tubenet_cli.physics.contact.pair import reaction
from tubenet_cli.physics.contact.pieces import TH, T, X, Y, dense_piece
from tubenet_cli.physics.contact.sites import Tube, common_point
from tubenet_cli.physics.contact.sites_path import SitesState

__all__ = ["sites_balance", "sites_penetration"]


def _reactions(state: SitesState, tube: Tube) -> list[np.ndarray]:
    """[(Rx, Ry, m_R)] per site on ``tube`` (own frame and units, from the rod's jumps)."""
    scale, ratio, _, _ = state.layout.tube(tube)
    st, out = state.sol.states, []
    junction = st[state.layout.indices(tube, 0)[-1]][:, -1]
    for site in state.layout.sites:
        rod = site.rod_a if tube == "a" else site.rod_b
        pcs = state.layout.indices(tube, rod)
        omega = 1.0 if rod == 1 else -1.0
        r = reaction(st[pcs[0]][:, -1], st[pcs[-1]][:, 0], junction,
                     omega * scale * state.p_star, ratio if rod == 1 else 1.0)  # fmt: skip
        out.append(np.asarray(r, dtype=float))
    return out


def _mapped_arc(state: SitesState, k: int) -> tuple[np.ndarray, np.ndarray]:
    """(s, states) of A's common arc k seen as B's rod (B's frame and units)."""
    layout, st, q = state.layout, state.sol.states, state.sol.q
    key, j = layout.key, layout.q0(k)
    piece = layout.indices("a", layout.sites[k].rod_a)[1]
    s, y = dense_piece(state.system.pieces[piece], st[piece], q, state.p_star)
    ja = st[layout.indices("a", 0)[-1]][:, -1]
    jb = st[layout.indices("b", 0)[-1]][:, -1]
    u, v, a = common_point(y, ja, layout, "a")
    ub, vb = (key.seam_a - u) / key.lam, -layout.orient * v / key.lam
    a_b = -np.pi - a if layout.orient < 0 else a + np.pi
    cb, sb = np.cos(jb[TH]), np.sin(jb[TH])
    out = np.zeros_like(y)
    out[X], out[Y] = jb[X] + ub * cb - vb * sb, jb[Y] + ub * sb + vb * cb
    out[TH] = jb[TH] + a_b
    return q[j + 2] + (s - q[j]) / key.lam, out


def _half(state: SitesState, tube: Tube) -> dict[str, Any]:
    layout, st, q = state.layout, state.sol.states, state.sol.q
    scale, ratio, _, _ = layout.tube(tube)
    p_tube = scale * state.p_star
    plus, minus = layout.indices(tube, 0), layout.indices(tube, 1)
    junction = st[plus[-1]][[X, Y], -1]
    pressure = np.zeros(3)
    for k in plus + minus:  # stiff rod -P* n, soft rod +P* n (A's common arcs included)
        s, y = dense_piece(state.system.pieces[k], st[k], q, state.p_star)
        pressure += pressure_load(s, y, (-1.0 if k in plus else 1.0) * p_tube, junction)
    for k, site in enumerate(layout.sites):
        if tube == "b" and site.arc:
            s, y = _mapped_arc(state, k)
            pressure += pressure_load(s, y, (-1.0, 1.0)[site.rod_b] * p_tube, junction)
    cut, passed_on = centre_cut_load(st[plus[0]][:, 0], st[minus[0]][:, 0], ratio, p_tube, junction)
    end_p, end_m = st[plus[-1]][:, -1], st[minus[-1]][:, -1]
    seam = internal_load(end_p, 1.0) + internal_load(end_m, ratio)
    react = np.sum(_reactions(state, tube), axis=0)
    phi = end_p[TH]
    t_sum = end_p[T] + end_m[T] - react[0] * np.sin(phi) + react[1] * np.cos(phi)
    return {"rods": pressure + cut + seam + react, "centre_cut": passed_on,
            "scale": float(np.max(np.abs(pressure))), "t_sum": float(abs(t_sum))}  # fmt: skip


def _third_law(state: SitesState) -> float:
    """max over sites of |R_A + R_B'| (force, and moment about J_A), A's units."""
    key, o, st = state.key, state.layout.orient, state.sol.states
    ja = st[state.layout.indices("a", 0)[-1]][:, -1]
    jb = st[state.layout.indices("b", 0)[-1]][:, -1]
    worst = 0.0
    for ra, rb in zip(_reactions(state, "a"), _reactions(state, "b"), strict=True):
        ru = rb[0] * np.cos(jb[TH]) + rb[1] * np.sin(jb[TH])
        rv = -rb[0] * np.sin(jb[TH]) + rb[1] * np.cos(jb[TH])
        ru, rv = -key.mu * ru, -o * key.mu * rv  # mapped into the common frame, A's units
        rx = ru * np.cos(ja[TH]) - rv * np.sin(ja[TH])
        ry = ru * np.sin(ja[TH]) + rv * np.cos(ja[TH])
        moment = o * key.nu * rb[2] + key.seam_a * rv  # about J_B, then moved to J_A
        worst = max(worst, abs(ra[0] + rx), abs(ra[1] + ry), abs(ra[2] + moment))
    return float(worst)


def sites_balance(state: SitesState) -> dict[str, Any]:
    """{"a": half, "b": half, "third_law": residual} (module docstring).

    Each half: ``rods`` (F_x, F_y, M about J) of all loads, ``centre_cut`` the net load
    (rods and gas) passed on across the mid cut, ``scale`` the largest component of the
    pressure resultant, ``t_sum`` |T+ + T- + R.e_v| at the junction.
    """
    return {"a": _half(state, "a"), "b": _half(state, "b"), "third_law": _third_law(state)}


def sites_penetration(state: SitesState) -> float:
    """Largest crossing of B's rods into A's along the seam line, in W_A (<= 0: none)."""
    from tubenet_cli.physics.contact.onset import JUNCTION_BAND, _extreme_u

    layout, st, q = state.layout, state.sol.states, state.sol.q
    n_a = sum(layout.count("a", r) for r in (0, 1))
    curves: dict[str, list[np.ndarray]] = {"a": [], "b": []}
    for k, piece in enumerate(state.system.pieces):
        tube: Tube = "a" if k < n_a else "b"
        _, y = dense_piece(piece, st[k], q, state.p_star)
        junction = st[layout.indices(tube, 0)[-1]][:, -1]
        u, v, _ = common_point(y, junction, layout, tube)
        curves[tube].append(np.vstack([u, v]))
    levels = np.unique(np.concatenate([c[1] for c in curves["a"] + curves["b"]]))
    levels = levels[np.abs(levels) >= JUNCTION_BAND * min(1.0, layout.key.lam)]
    gap = _extreme_u(curves["b"], levels, largest=False) - _extreme_u(curves["a"], levels, True)
    gap = gap[np.isfinite(gap)]
    return float(-np.min(gap)) if gap.size else -np.inf

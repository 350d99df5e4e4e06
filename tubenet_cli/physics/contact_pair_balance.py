"""Balance of both half sections of a pair solution, from the shapes, not the BCs.

For each half section (own frame and units), with its loads:

* gas pressure on both rods, integrated numerically (composite Simpson on the
  cubic Hermite interpolant of the states, 8 samples per mesh interval): load
  -P* n on the stiff rod, +P* n on the soft one (n the rod normal, Supp. C);
  on a common arc B's shape is A's composite piece mapped into B's frame;
* the mid cut: -F(0) = -(N t + T n)(0) and -m(0) of both rods, m = kappa/c;
* the contact reaction R, m_R (:func:`.contact_pair.reaction`, from the jumps
  of the soft rod's own states);
* the seam's load read from the junction states: F+(1/2) + F-(1/2) and
  m+(1/2) + m-(1/2);

the resultant force and moment about the junction vanish. Separately, the mid
cut carries no net load: rods plus the gas across the cut line x = 0 (force
P* H e_x, moment -P* H^2/2 about the stiff mid point). And Newton's third law
across the contact: R_A + R_B (mapped into A's frame) = 0 in force and in
moment about J_A. Units of each half: forces B+/W^2, moments B+/W.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tubenet_cli.physics.contact_balance import (
    centre_cut_load,
    dense_piece,
    internal_load,
    pressure_load,
)
from tubenet_cli.physics.contact_pair import to_common
from tubenet_cli.physics.contact_pair_path import PairState, reactions
from tubenet_cli.physics.pieces import TH, T, X, Y

__all__ = ["pair_balance", "pair_penetration"]


def _mapped_arc(a_s, a_y, state: PairState):
    """A's composite arc (A frame) as B's soft rod states (B frame, B units)."""
    key, st = state.key, state.sol.states
    ja, jb = st[0][:, -1], st[4][:, -1]
    ca, sa = np.cos(ja[TH]), np.sin(ja[TH])
    u = (a_y[X] - ja[X]) * ca + (a_y[Y] - ja[Y]) * sa
    v = -(a_y[X] - ja[X]) * sa + (a_y[Y] - ja[Y]) * ca
    ub, vb = (key.seam_a - u) / key.lam, v / key.lam
    cb, sb = np.cos(jb[TH]), np.sin(jb[TH])
    out = np.zeros_like(a_y)
    out[X], out[Y] = jb[X] + ub * cb - vb * sb, jb[Y] + ub * sb + vb * cb
    out[TH] = jb[TH] - np.pi - (a_y[TH] - ja[TH])
    s1a, s1b = state.q[0], state.q[2]
    return s1b + (a_s - s1a) / key.lam, out


def _half(state: PairState, tube: str) -> dict[str, Any]:
    """One half's resultants, with the primitives of :mod:`.contact_balance`."""
    key, st, q = state.key, state.sol.states, state.q
    arc = state.kind == "arc"
    first = 0 if tube == "a" else state.b0
    idx = list(range(first, first + 1 + (3 if (tube == "a" and arc) else 2)))
    p_star = state.p_star * (1.0 if tube == "a" else key.p_scale)
    ratio = key.ratio_a if tube == "a" else key.ratio_b
    junction = st[first][[X, Y], -1]
    pressure = np.zeros(3)
    for k in idx:  # stiff rod -P* n, soft rod (the common arc included) +P* n
        s, y = dense_piece(state.system.pieces[k], st[k], q, state.p_star)
        pressure += pressure_load(s, y, (-1.0 if k == first else 1.0) * p_star, junction)
    if tube == "b" and arc:
        s, y = dense_piece(state.system.pieces[2], st[2], q, state.p_star)
        s_b, y_b = _mapped_arc(s, y, state)
        pressure += pressure_load(s_b, y_b, p_star, junction)
    cut, passed_on = centre_cut_load(st[first][:, 0], st[first + 1][:, 0], ratio, p_star, junction)
    ends = (st[first][:, -1], st[idx[-1]][:, -1])
    seam = internal_load(ends[0], 1.0) + internal_load(ends[1], ratio)
    react = reactions(state)[0 if tube == "a" else 1]
    t_sum = ends[0][T] + ends[1][T] - react[0] * np.sin(st[first][TH, -1])
    return {
        "rods": pressure + cut + seam + np.asarray(react),
        "centre_cut": passed_on,
        "scale": float(np.max(np.abs(pressure))),
        "t_sum": float(abs(t_sum + react[1] * np.cos(st[first][TH, -1]))),
    }


def _third_law(state: PairState) -> float:
    key, st = state.key, state.sol.states
    ra, rb = reactions(state)
    ja, jb = st[0][:, -1], st[state.b0][:, -1]
    ru = rb[0] * np.cos(jb[TH]) + rb[1] * np.sin(jb[TH])
    rv = -rb[0] * np.sin(jb[TH]) + rb[1] * np.cos(jb[TH])
    ru, rv = -key.mu * ru, key.mu * rv  # reflected into the common frame, A's units
    rx = ru * np.cos(ja[TH]) - rv * np.sin(ja[TH])
    ry = ru * np.sin(ja[TH]) + rv * np.cos(ja[TH])
    moment = -key.nu * rb[2] + key.seam_a * rv
    return float(max(abs(ra[0] + rx), abs(ra[1] + ry), abs(ra[2] + moment)))


def pair_balance(state: PairState) -> dict[str, Any]:
    """{"a": half, "b": half, "third_law": residual} (module docstring).

    Each half: ``rods`` (F_x, F_y, M about J) of all loads, ``centre_cut`` the net
    load (rods and gas) passed on across the mid cut, ``scale`` the largest
    component of the pressure resultant, ``t_sum`` |T+ + T- + R.e_v| at the junction.
    Under an applied torque M*_A the centre cut of A carries (0, 0, M*_A).
    """
    return {"a": _half(state, "a"), "b": _half(state, "b"), "third_law": _third_law(state)}


def pair_penetration(state: PairState) -> float:
    """Largest crossing of B's rods into A's along the seam line, in W_A (<= 0: none).

    As :func:`.contact.pair_contact_gap` (levels v within 2 % of the smaller width of
    the seam line skipped), on the Hermite interpolants of all rods of the solution.
    """
    from tubenet_cli.physics.contact import JUNCTION_BAND, _extreme_u

    st, q, key, b0 = state.sol.states, state.q, state.key, state.b0
    curves: dict[str, list[np.ndarray]] = {"a": [], "b": []}
    for k, piece in enumerate(state.system.pieces):
        tube = "a" if k < b0 else "b"
        _, y = dense_piece(piece, st[k], q, state.p_star)
        u, v, _ = to_common(y, st[0 if tube == "a" else b0][:, -1], key, tube)
        curves[tube].append(np.vstack([u, v]))
    levels = np.unique(np.concatenate([c[1] for c in curves["a"] + curves["b"]]))
    levels = levels[np.abs(levels) >= JUNCTION_BAND * min(1.0, key.lam)]
    gap = _extreme_u(curves["b"], levels, largest=False) - _extreme_u(curves["a"], levels, True)
    gap = gap[np.isfinite(gap)]
    return float(-np.min(gap)) if gap.size else -np.inf

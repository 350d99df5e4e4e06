"""Pair contact at one or two *sites*, for either orientation of the neighbour (Supp. C + E).

:mod:`.contact_pair` couples the two soft rods of same-side neighbours. With
opposite stiff faces (alternating patterns) B's half section is A-frame-mapped
by a rotation by pi about the seam's midpoint instead of a reflection: a point
of B with own seam coordinates (u_B, v_B) sits at (e_A - lam u_B, -lam v_B)
and its tangent angle a_B (in its seam frame) maps to a_B - pi (mod 2 pi).
A's soft bulge (+v) then meets B's *stiff* rod, and B's soft bulge (-v) A's
stiff rod: two possible contact *sites* (rod_a, rod_b), rod 0 the stiff rod
(+), 1 the soft rod (-). Same-side pairs have the one site (1, 1) (this
module then reproduces :func:`.contact_pair.point_pair_system`).

Coupling at a site (positions, tangents, forces). The orientation o = +1
(rotation) or -1 (reflection): curvature maps to o kappa_B / lam, B's normal
to o times A's. Both rods pass the contact in the same direction (the tangent
of the rod facing the neighbour turns to -e_v on the upper site, +e_v on the
lower, for A and mapped B alike), so the tangents are parallel:
a_A = a_B' + 2 pi m (m fixed at the start). The reaction on a rod pushes it
inwards, R = -F omega n, omega = +1 on a soft rod (n points out of the
section: gas load +P* n), -1 on a stiff rod (load -P* n); with R = -[T] n the
rod's T jumps by omega F (F > 0 in compression, A's units; F/mu in B's).
Outward normals are opposite at a contact, so R_A + R_B' = 0 (third law) and
its moment about J_A balance without further equations (checked:
:mod:`.contact_pair_sites_path`). Each half section is a free body: its
junction carries the sum of its sites' reactions (``_junction`` of
:mod:`.contact_pair`).

A site's rods are each split at the contact, q_k = (s_A, s_B, F). With n
sites, pieces 2 (2 + n); unknowns 6 * 2 (2 + n) + 3 n = 24 + 15 n. Equations:
per half 7 (mid cut) + 5 (junction: tangent, position, N and moment balance)
+ 6 n (interfaces: theta, kappa, N, x, y continuous, T jumps), twice, plus 3
per site (u, v, tangent) = 24 + 15 n. One site 39, two sites 54.

Beyond a point contact the rods would cross where the relative curvature
omega_A (kappa_A - o kappa_B / lam) turns positive (:func:`gap_kappa`); the
common arc of two such rods is not modelled here (the caller is told).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tubenet_cli.physics.collocation import layer_sizes
from tubenet_cli.physics.contact_pair import PairKey, _junction, _mid, reaction
from tubenet_cli.physics.pieces import KA, TH, N, Piece, PieceSystem, T, X, Y, tau_mesh
from tubenet_cli.physics.section import seam_coordinates

__all__ = ["Site", "Layout", "sites_system", "common_point", "gap_kappa", "sites_mesh", "OPPOSITE"]

OPPOSITE = ((1, 0), (0, 1))  # candidate sites of opposite faces: upper (soft A), lower (soft B)


@dataclass(frozen=True)
class Site:
    """A contact between rod ``rod_a`` of A and ``rod_b`` of B (0 stiff, 1 soft)."""

    rod_a: int
    rod_b: int
    turns: int = 0  # tangent branch m: a_A = a_B' + 2 pi m


@dataclass(frozen=True)
class Layout:
    """Pieces of a site system: per (tube, rod) the piece indices (1, or 2 if split)."""

    key: PairKey
    orient: int  # +1 rotation (opposite faces), -1 reflection (same side)
    sites: tuple[Site, ...]

    def split(self, tube: str, rod: int) -> int | None:
        for k, site in enumerate(self.sites):
            if (site.rod_a if tube == "a" else site.rod_b) == rod:
                return k
        return None

    def indices(self, tube: str, rod: int) -> list[int]:
        count = 0
        for t in ("a", "b"):
            for r in (0, 1):
                n = 1 if self.split(t, r) is None else 2
                if (t, r) == (tube, rod):
                    return list(range(count, count + n))
                count += n
        raise ValueError(tube)

    def tube(self, tube: str):
        """(P* factor, r, torque factor, force unit factor) of a tube, in A's terms."""
        k = self.key
        if tube == "a":
            return 1.0, k.ratio_a, 1.0, 1.0
        return k.p_scale, k.ratio_b, 1.0 / k.nu, 1.0 / k.mu


def common_point(st, junction, layout: Layout, tube: str):
    """(u, v, tangent angle) of a rod state in the common seam frame, A's units."""
    u, v = seam_coordinates(st[X], st[Y], junction[X], junction[Y], junction[TH])
    a = st[TH] - junction[TH]
    key = layout.key
    if tube == "a":
        return u, v, a
    if layout.orient < 0:
        return key.seam_a - key.lam * u, key.lam * v, -math.pi - a
    return key.seam_a - key.lam * u, -key.lam * v, a - math.pi


def gap_kappa(layout: Layout, site: Site, kappa_a: float, kappa_b: float) -> float:
    """omega_A (kappa_A - o kappa_B/lam) at a point contact: > 0, the rods would cross."""
    omega = 1.0 if site.rod_a == 1 else -1.0
    return omega * (kappa_a - layout.orient * kappa_b / layout.key.lam)


def _pieces(layout: Layout, taus) -> list[Piece]:
    out, it = [], iter(taus)
    for tube in ("a", "b"):
        scale, ratio, _, _ = layout.tube(tube)
        for rod in (0, 1):
            sign, stiff = (scale, 1.0) if rod == 0 else (-scale, ratio)
            k = layout.split(tube, rod)
            if k is None:
                out.append(Piece(sign, stiff, 0.0, 0.5, next(it)))
            else:
                j = 3 * k + (0 if tube == "a" else 1)
                out += [Piece(sign, stiff, 0.0, j, next(it)), Piece(sign, stiff, j, 0.5, next(it))]
    return out


def sites_mesh(layout: Layout, q: np.ndarray, p_star: float, refine: float) -> list[np.ndarray]:
    """tau meshes of all pieces (boundary layers of each tube at its own P*, r)."""
    out = []
    for tube in ("a", "b"):
        scale, ratio, _, _ = layout.tube(tube)
        lm, lp = layer_sizes(scale * p_star, ratio)
        for rod in (0, 1):
            k = layout.split(tube, rod)
            if k is None:
                out.append(tau_mesh(0.5, [(1, lm), (1, lp)], refine))
                continue
            s, layer = float(q[3 * k + (0 if tube == "a" else 1)]), (lp, lm)[rod]
            out.append(tau_mesh(s, [(1, layer)], refine))
            out.append(tau_mesh(0.5 - s, [(0, layer), (1, lm), (1, lp)], refine))
    return out


def sites_system(taus, layout: Layout) -> PieceSystem:
    """Point contacts at every site of ``layout`` (24 + 15 n equations, module docstring)."""
    index = {(t, r): layout.indices(t, r) for t in ("a", "b") for r in (0, 1)}

    def bc(ends, q, p_star, torque):
        out, at = [], {}
        for tube in ("a", "b"):
            scale, ratio, m_unit, f_unit = layout.tube(tube)
            plus, minus = index[(tube, 0)], index[(tube, 1)]
            p0, p1 = ends[plus[0]][0], ends[plus[-1]][1]
            m0, m1 = ends[minus[0]][0], ends[minus[-1]][1]
            out += _mid(p0, m0)
            react = [0.0, 0.0, 0.0]
            for rod, pcs in ((0, plus), (1, minus)):
                k = layout.split(tube, rod)
                if k is None:
                    continue
                before, after = ends[pcs[0]][1], ends[pcs[1]][0]
                omega = 1.0 if rod == 1 else -1.0
                out += [after[j] - before[j] for j in (TH, KA, N, X, Y)]
                out.append(after[T] - before[T] - omega * f_unit * q[3 * k + 2])
                r = reaction(before, after, p1, scale * p_star, ratio if rod == 1 else 1.0)
                react = [react[i] + r[i] for i in range(3)]
                at[(tube, k)] = (before, p1)
            out += _junction(p1, m1, ratio, m_unit * torque, react)
        for k, site in enumerate(layout.sites):
            ua, va, aa = common_point(*at[("a", k)], layout, "a")
            ub, vb, ab = common_point(*at[("b", k)], layout, "b")
            out += [ua - ub, va - vb, aa - ab - 2.0 * math.pi * site.turns]
        return out

    return PieceSystem(_pieces(layout, taus), 3 * len(layout.sites), bc)

"""Pair contact at one or two *sites*, for either orientation of the neighbour (Supp. C + E).

:mod:`.pair` couples the two soft rods of same-side neighbours. With
opposite stiff faces (alternating patterns) B's half section is A-frame-mapped
by a rotation by pi about the seam's midpoint instead of a reflection: a point
of B with own seam coordinates (u_B, v_B) sits at (e_A - lam u_B, -lam v_B)
and its tangent angle a_B (in its seam frame) maps to a_B - pi (mod 2 pi).
A's soft bulge (+v) then meets B's *stiff* rod, and B's soft bulge (-v) A's
stiff rod: two possible contact *sites* (rod_a, rod_b), rod 0 the stiff rod
(+), 1 the soft rod (-). Same-side pairs have the one site (1, 1) (this
module then reproduces :mod:`.pair`'s point and arc systems, tested).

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
:mod:`.sites_balance`). Each half section is a free body: its
junction carries the sum of its sites' reactions (:func:`pair_junction`).

A site's rods are each split at the contact, q_k = (s_A, s_B, F). With n
sites, pieces 2 (2 + n); unknowns 6 * 2 (2 + n) + 3 n = 24 + 15 n. Equations:
per half 7 (mid cut) + 5 (junction: tangent, position, N and moment balance)
+ 6 n (interfaces: theta, kappa, N, x, y continuous, T jumps), twice, plus 3
per site (u, v, tangent) = 24 + 15 n. One site 39, two sites 54.

Beyond a point contact the rods would cross where the relative curvature
omega_A (kappa_A - o kappa_B / lam) turns positive (:func:`gap_kappa`); from
there the two contacting sheets share an arc [s1, s2], as in
:mod:`.pair`: A's rod carries a composite piece (zero load: the gas
of both tubes cancels; c = B+_A / (B_A + B_B) of those two sheets), B's rod
is cut out, q_k = (s1A, s2A, s1B, s2B). Unknowns +3 pieces (18) + 4 = 22.
Equations: at s1 the composite from A (theta, kappa, x, y), N and T summed
(B's T enters as o mu T_B: its normal maps to o times A's), B on it (u, v,
tangent, kappa_B = o lam kappa_A); at s2 the same four, three and one, the
sums 2, A's share of N 1 (dN_A = w_A dN_comp, w_A = c_comp / c_A), equal
lengths 1: 22. The reactions follow from each rod's own jumps, gas sign omega.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any, Literal, get_args

import numpy as np

from tubenet_cli.physics.contact.bvp import joined, mid_cut
from tubenet_cli.physics.contact.pair import COMP_TAU, PairKey, reaction
from tubenet_cli.physics.contact.pieces import (
    JUNCTION,
    KA,
    MID,
    TH,
    Ends,
    N,
    Piece,
    PieceSystem,
    T,
    Unknown,
    X,
    Y,
    tau_mesh,
)
from tubenet_cli.physics.rods.collocation import layer_sizes
from tubenet_cli.physics.rods.section import seam_coordinates

__all__ = [
    "Tube",
    "TUBES",
    "Site",
    "Layout",
    "sites_system",
    "common_point",
    "gap_kappa",
    "sites_mesh",
    "OPPOSITE",
]

Tube = Literal["a", "b"]
"""Tube A (its units and seam frame are the pair's, :class:`.pair.PairKey`) or tube B."""
TUBES: tuple[Tube, ...] = get_args(Tube)

OPPOSITE = ((1, 0), (0, 1))  # candidate sites of opposite faces: upper (soft A), lower (soft B)


@dataclass(frozen=True)
class Site:
    """A contact between rod ``rod_a`` of A and ``rod_b`` of B (0 stiff, 1 soft)."""

    rod_a: int
    rod_b: int
    turns: int = 0  # tangent branch m: a_A = a_B' + 2 pi m
    arc: bool = False  # a common arc [s1, s2] instead of a point

    @property
    def n_params(self) -> int:
        return 4 if self.arc else 3


@dataclass(frozen=True)
class Layout:
    """Pieces of a site system: per (tube, rod) the piece indices (1, 2, or 3 with an arc)."""

    key: PairKey
    orient: int  # +1 rotation (opposite faces), -1 reflection (same side)
    sites: tuple[Site, ...]

    def split(self, tube: Tube, rod: int) -> int | None:
        for k, site in enumerate(self.sites):
            if (site.rod_a if tube == "a" else site.rod_b) == rod:
                return k
        return None

    def count(self, tube: Tube, rod: int) -> int:
        k = self.split(tube, rod)
        return 1 if k is None else (3 if tube == "a" and self.sites[k].arc else 2)

    def indices(self, tube: Tube, rod: int) -> list[int]:
        start = 0
        for t in TUBES:
            for r in (0, 1):
                if (t, r) == (tube, rod):
                    return list(range(start, start + self.count(t, r)))
                start += self.count(t, r)
        raise ValueError(tube)

    def q0(self, k: int) -> int:
        """Index of site k's first parameter: (s_A, s_B, F) or (s1A, s2A, s1B, s2B)."""
        return sum(site.n_params for site in self.sites[:k])

    def tube(self, tube: Tube) -> tuple[float, float, float, float]:
        """(P* factor, r, torque factor M*/M*_A, force unit factor) of a tube, in A's terms.

        One physical seam moment: in the common frame its couples on A and B are opposite;
        B's own frame is the mirror image (same side: the same sign in own frames, as the
        symmetric torque of the mirror problem) or the rotated one (opposite faces: the
        opposite sign, as the network's seam turn s_A phi_A + s_B phi_B with s_B = -s_A).
        """
        k = self.key
        if tube == "a":
            return 1.0, k.ratio_a, 1.0, 1.0
        return k.p_scale, k.ratio_b, -self.orient / k.nu, 1.0 / k.mu

    def stiffs(self, site: Site) -> tuple[float, float]:
        """Curvature factors c (1 stiff, r soft) of the site's rods, each in its tube's units."""
        return ((1.0, self.key.ratio_a)[site.rod_a], (1.0, self.key.ratio_b)[site.rod_b])

    def stiff_comp(self, site: Site) -> float:
        """B+_A / (B_A + B_B) of the two contacting sheets: the common arc's c (A's units)."""
        c_a, c_b = self.stiffs(site)
        return 1.0 / (1.0 / c_a + self.key.beta / c_b)

    def with_arc(self, k: int) -> Layout:
        sites = list(self.sites)
        sites[k] = replace(sites[k], arc=True)
        return Layout(self.key, self.orient, tuple(sites))


def pair_junction(
    p1: np.ndarray, m1: np.ndarray, ratio: float, torque: Any, react: Sequence[Any]
) -> list[Any]:
    """Junction of one half section: tangent, position (:func:`.bvp.joined`); N+ + N- =
    -R.e_u, ka+ + ka-/r = M* - m_R with the sum R, m_R of its sites' reactions
    (:mod:`.pair`'s docstring)."""
    c, s = np.cos(p1[TH]), np.sin(p1[TH])
    return joined(p1, m1) + [
        p1[N] + m1[N] + react[0] * c + react[1] * s,
        p1[KA] + m1[KA] / ratio - torque + react[2],
    ]


def common_point(
    st: np.ndarray, junction: np.ndarray, layout: Layout, tube: Tube
) -> tuple[Any, Any, Any]:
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


def _pieces(layout: Layout, taus: Sequence[np.ndarray]) -> list[Piece]:
    out, it = [], iter(taus)
    for tube in TUBES:
        scale, ratio, _, _ = layout.tube(tube)
        for rod in (0, 1):
            sign, stiff = (scale, 1.0) if rod == 0 else (-scale, ratio)
            k = layout.split(tube, rod)
            if k is None:
                out.append(Piece(sign, stiff, MID, JUNCTION, next(it)))
                continue
            j, site = layout.q0(k), layout.sites[k]
            if not site.arc:
                at = Unknown(j if tube == "a" else j + 1)
                out += [
                    Piece(sign, stiff, MID, at, next(it)),
                    Piece(sign, stiff, at, JUNCTION, next(it)),
                ]
            elif tube == "a":
                out += [Piece(sign, stiff, MID, Unknown(j), next(it)),
                        Piece(0.0, layout.stiff_comp(site), Unknown(j), Unknown(j + 1), next(it)),
                        Piece(sign, stiff, Unknown(j + 1), JUNCTION, next(it))]  # fmt: skip
            else:
                out += [Piece(sign, stiff, MID, Unknown(j + 2), next(it)),
                        Piece(sign, stiff, Unknown(j + 3), JUNCTION, next(it))]  # fmt: skip
    return out


def sites_mesh(layout: Layout, q: np.ndarray, p_star: float, refine: float) -> list[np.ndarray]:
    """tau meshes of all pieces (boundary layers of each tube at its own P*, r)."""
    out = []
    for tube in TUBES:
        scale, ratio, _, _ = layout.tube(tube)
        lm, lp = layer_sizes(scale * p_star, ratio)
        for rod in (0, 1):
            k = layout.split(tube, rod)
            if k is None:
                out.append(tau_mesh(0.5, [(1, lm), (1, lp)], refine))
                continue
            j, site, layer = layout.q0(k), layout.sites[k], (lp, lm)[rod]
            if site.arc:
                s1, s2 = (q[j], q[j + 1]) if tube == "a" else (q[j + 2], q[j + 3])
            else:
                s1 = s2 = q[j + (0 if tube == "a" else 1)]
            out.append(tau_mesh(float(s1), [(1, layer)], refine))
            if site.arc and tube == "a":
                out.append(COMP_TAU)
            # opposite faces: the soft rod's junction cusp (theta turns by ~2.4 rad within
            # 2 l-) carries the balance residual; twice the nodes on that piece
            dense = 2.0 if layout.orient > 0 and rod == 1 else 1.0
            layers = [(0, layer), (1, lm), (1, lp)]
            out.append(tau_mesh(0.5 - float(s2), layers, dense * refine))
    return out


_At = tuple[np.ndarray, np.ndarray, np.ndarray, "tuple[np.ndarray, np.ndarray] | None"]
"""A site seen from one tube: states before and after it, the junction, the common arc's ends."""


def _arc(layout: Layout, k: int, at_a: _At, at_b: _At, q: np.ndarray) -> list[Any]:
    """The 12 + 10 coupling equations of a common arc (:mod:`.pair`, generalised)."""
    site, key, o = layout.sites[k], layout.key, layout.orient
    mu, lam, j = key.mu, key.lam, layout.q0(k)
    w_a = layout.stiff_comp(site) / layout.stiffs(site)[0]
    (a1, a2, ja, comp), (b1, b2, jb, _) = at_a, at_b
    assert comp is not None  # A carries the common arc's piece
    c1, c2 = comp

    def touch(sa: np.ndarray, sb: np.ndarray) -> list[Any]:
        ua, va, aa = common_point(sa, ja, layout, "a")
        ub, vb, ab = common_point(sb, jb, layout, "b")
        return [ua - ub, va - vb, aa - ab - 2.0 * math.pi * site.turns]

    out = [c1[i] - a1[i] for i in (TH, KA, X, Y)]  # s1: the arc starts from A, B joins it
    out += [c1[N] - a1[N] - mu * b1[N], c1[T] - a1[T] - o * mu * b1[T]]
    out += touch(a1, b1) + [b1[KA] - o * lam * a1[KA]]
    out += [a2[i] - c2[i] for i in (TH, KA, X, Y)]  # s2: both rods leave it
    out += touch(c2, b2) + [b2[KA] - o * lam * c2[KA]]
    out += [a2[N] + mu * b2[N] - c2[N], a2[T] + o * mu * b2[T] - c2[T]]
    return out + [
        a2[N] - a1[N] - w_a * (c2[N] - c1[N]),
        (q[j + 1] - q[j]) - lam * (q[j + 3] - q[j + 2]),
    ]


def sites_system(taus: Sequence[np.ndarray], layout: Layout) -> PieceSystem:
    """Contacts at every site of ``layout`` (24 + 15 n_point + 22 n_arc equations)."""
    index = {(t, r): layout.indices(t, r) for t in TUBES for r in (0, 1)}

    def bc(ends: Ends, q: np.ndarray, p_star: Any, torque: Any) -> list[Any]:
        out: list[Any] = []
        at: dict[tuple[Tube, int], _At] = {}
        for tube in TUBES:
            scale, ratio, m_unit, f_unit = layout.tube(tube)
            plus, minus = index[(tube, 0)], index[(tube, 1)]
            p0, p1 = ends[plus[0]][0], ends[plus[-1]][1]
            m0, m1 = ends[minus[0]][0], ends[minus[-1]][1]
            out += mid_cut(p0, m0)
            react = [0.0, 0.0, 0.0]
            for rod, pcs in ((0, plus), (1, minus)):
                k = layout.split(tube, rod)
                if k is None:
                    continue
                before, after = ends[pcs[0]][1], ends[pcs[-1]][0]
                omega = 1.0 if rod == 1 else -1.0
                if not layout.sites[k].arc:
                    out += [after[j] - before[j] for j in (TH, KA, N, X, Y)]
                    out.append(after[T] - before[T] - omega * f_unit * q[layout.q0(k) + 2])
                comp = ends[pcs[1]] if len(pcs) == 3 else None
                c = ratio if rod == 1 else 1.0
                r = reaction(before, after, p1, omega * scale * p_star, c)
                react = [react[i] + r[i] for i in range(3)]
                at[(tube, k)] = (before, after, p1, comp)
            out += pair_junction(p1, m1, ratio, m_unit * torque, react)
        for k, site in enumerate(layout.sites):
            if site.arc:
                out += _arc(layout, k, at[("a", k)], at[("b", k)], q)
                continue
            ua, va, aa = common_point(at[("a", k)][0], at[("a", k)][2], layout, "a")
            ub, vb, ab = common_point(at[("b", k)][0], at[("b", k)][2], layout, "b")
            out += [ua - ub, va - vb, aa - ab - 2.0 * math.pi * site.turns]
        return out

    n_params = sum(site.n_params for site in layout.sites)
    return PieceSystem(_pieces(layout, taus), n_params, bc)

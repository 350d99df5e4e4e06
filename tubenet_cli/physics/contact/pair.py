"""Two neighbouring half sections that differ, in contact: the pair, its units, its free bodies.

The shared pieces of the pair problem (Supp. C + E): :class:`PairKey` (the
dimensionless pair type and its unit conversions), the contact reaction read
from a rod's own jumps (:func:`reaction`); the mid-cut and junction conditions
of each half section are those of :func:`.bvp.mid_cut` and :func:`.sites.pair_junction`.
The systems themselves are built by :mod:`.sites`, for either orientation of
the neighbour; this docstring derives the same-side case (site (soft, soft),
B reflected), which it reproduces.

Geometry (common seam frame: A's junction J_A at the origin, u along the seam
towards B, v normal; both soft sheets on the +v side, i.e. same-side pairs)::

                   v ^
        soft A       |       soft B
      .-~~~~~~-.     |     .-~~~~-.
     /          \\   (+)   /        \\     (+): the contact, a common point or
    |            \\__/ \\__/          |         a common arc [s1, s2] of both soft rods
  mid A          J_A=====J_B       mid B  --> u      ===: the seam, straight, width e
    |            /  u=0  u=e \\      |
     \\  stiff A /             \\stiff B/
      '-~~~~~~-'               '-~~~~'
     (W_A, B+_A, r_A)         (W_B, B+_B, r_B)

Opposite stiff faces (alternating patterns: the soft sheet of one tube faces
the stiff sheet of the other): B rotated by pi about the seam's midpoint
instead, :mod:`.sites`.

Each half section keeps its own units (lengths W, forces B+/W^2, moments B+/W,
:mod:`.equations`) and its own frame (mid cut at the origin, theta(0) = 0,
junction at s = 1/2). A point of B with own seam coordinates (u_B, v_B)
(:func:`.section.seam_coordinates`) sits at (e_A - lam u_B, lam v_B) in A's
units, lam = W_B/W_A, e_A = e/W_A. Conversions B -> A: forces mu = beta/lam^2,
moments nu = beta/lam, P*_B = (lam^3/beta) P*_A, beta = B+_B/B+_A. B's pieces
carry sign +-lam^3/beta so one P* (A's) drives both.

Mirror: B's tangent (own angle a_B = theta_B - phi_B in its seam frame) maps to
-pi - a_B; its rod normal to minus A's; its curvature and moment change sign.
Hence tangents parallel: a_A + a_B + pi = 0; a shared curve: kappa_B = -lam kappa_A;
B's internal force (N_B, T_B) appears as (mu N_B, -mu T_B) on A's (t, n).

Free body of each half (PHYSICS-NOTES, "The junction after contact"): the
contact reaction R (from the rod's own jumps: R = F(s1-) - F(s2+) - gas, m_R
about the junction likewise, :func:`reaction`) balances the seam's load:

* N+ + N- = -R . e_u and ka+ + ka-/r = M* - m_R (the mirror's
  N+ + N- = F_c, ka+ + ka-/r = M* + M_wall when R = -F_c e_u);
* the e_v component, T+ + T- = -R . e_v, follows from the closure x-(0) = 0
  (vertical balance P* x-(0) = 0, :mod:`.equations`); checked, not imposed.

Then the seam (rigid, straight) is in balance too: R_A = -R_B, moments add up.

Point contact, pieces A+ [0,1/2], A- [0,s_A], A- [s_A,1/2], same for B;
q = (s_A, s_B, F) (F in A's units; T of A jumps by F, of B by F/mu).
Unknowns 6 x 6 + 3 = 39. Equations: per half 7 (mid cut) + 3 (junction
tangent, position) + 2 (balance) + 6 (interface) = 18, twice = 36; coupling 3
(u_A + lam u_B = e_A, v_A = lam v_B, a_A + a_B + pi = 0). 39.

Arc contact (past kappa_A + kappa_B/lam = 0 at the point, where the point
solution would start to penetrate): both soft rods follow one curve on
[s1, s2]; gas P on both sides cancels, so the pair there is one rod
("composite" piece, A's states, N and T the sums, zero load, stiffness
B+_A/(B-_A + B-_B)). Pieces A+, A- [0,s1A], comp [s1A,s2A], A- [s2A,1/2],
B+, B- [0,s1B], B- [s2B,1/2]; q = (s1A, s2A, s1B, s2B). Unknowns 7 x 6 + 4 = 46.
Equations: mid cuts 14, junctions 10; at s1: comp start 6 (theta, kappa, x, y
of A; N, T summed) + B on it 4 (position 2, tangent, kappa); at s2: A from it
4, B from it 4, N and T sums 2, A's share of N (N_A' = w_A N', w_A = stiff/r_A) 1,
equal lengths W_A (s2A - s1A) = W_B (s2B - s1B) 1. 46. (Both rods straight on
the arc would add kappa = 0 at both ends of both rods and equal end forces:
48 equations for 46 unknowns; identical neighbours are the case where it is
straight.) End point forces and the contact pressure follow from the states.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from tubenet_cli.physics.contact.pieces import KA, TH, N, T, X, Y

__all__ = ["PairKey", "reaction", "COMP_TAU"]

COMP_TAU = np.linspace(0.0, 1.0, 25)  # nodes of the composite piece (short, smooth)


@dataclass(frozen=True)
class PairKey:
    """Dimensionless pair type: r_A, r_B, lam = W_B/W_A, beta = B+_B/B+_A, e_A = e/W_A."""

    ratio_a: float
    ratio_b: float
    lam: float
    beta: float
    seam_a: float

    @property
    def p_scale(self) -> float:
        """P*_B / P*_A = lam^3 / beta."""
        return self.lam**3 / self.beta

    @property
    def mu(self) -> float:
        """B's force unit over A's, (B+_B/W_B^2)/(B+_A/W_A^2)."""
        return self.beta / self.lam**2

    @property
    def nu(self) -> float:
        """B's moment unit over A's, (B+_B/W_B)/(B+_A/W_A)."""
        return self.beta / self.lam

    @property
    def stiff_comp(self) -> float:
        """B+_A / (B-_A + B-_B): curvature factor of the composite rod (A's units)."""
        return 1.0 / (1.0 / self.ratio_a + self.beta / self.ratio_b)

    def swapped(self) -> PairKey:
        """The same pair seen from B."""
        return PairKey(self.ratio_b, self.ratio_a, 1 / self.lam, 1 / self.beta,
                       self.seam_a / self.lam)  # fmt: skip


def _force(st: np.ndarray) -> tuple[Any, Any]:
    """Internal force N t + T n of a rod state, own frame (complex-safe)."""
    c, s = np.cos(st[TH]), np.sin(st[TH])
    return st[N] * c - st[T] * s, st[N] * s + st[T] * c


def reaction(
    before: np.ndarray, after: np.ndarray, junction: np.ndarray, p_star: Any, ratio: float
) -> tuple[Any, Any, Any]:
    """Contact reaction on one soft rod between states ``before`` and ``after``: (Rx, Ry, m_R).

    R = F(s1-) - F(s2+) - P* rot90(x(s2) - x(s1)) (the gas load on the rod between,
    dF/ds = -f); m_R about the junction: H(s1-) - H(s2+) - P*/2 [|x - J|^2], with
    H = kappa/r + (x - J) x F. Own frame and units of that half section.
    """
    fb, fa = _force(before), _force(after)
    dx, dy = after[X] - before[X], after[Y] - before[Y]
    rx = fb[0] - fa[0] + p_star * dy
    ry = fb[1] - fa[1] - p_star * dx

    def moment(st: np.ndarray, f: tuple[Any, Any]) -> tuple[Any, Any]:
        px, py = st[X] - junction[X], st[Y] - junction[Y]
        return st[KA] / ratio + px * f[1] - py * f[0], px * px + py * py

    hb, rb = moment(before, fb)
    ha, ra = moment(after, fa)
    return rx, ry, hb - ha - 0.5 * p_star * (ra - rb)

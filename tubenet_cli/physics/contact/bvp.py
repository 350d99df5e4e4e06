"""The half cross-section against the mirror wall of an identical neighbour (Supp. C + E).

Geometry (seam frame of :func:`.section.seam_coordinates`; a = e_seam / (2 W))::

                 wall u = a (mirror plane between the two tubes, turns with phi)
       soft rod   |
      .-~~~~~-.   |   <- contact: point s_c, or segment [s1, s2] lying on the wall
     /         \\  |
    (           )-+--- seam: straight, along (cos phi, sin phi), tension F_c
     \\         /  |
      '-~~~~~-'   |
       stiff rod

Identical neighbours are mirror images about the plane u = a, a rigid
frictionless wall for the half section. Only the soft rod (-) can reach it
(its tangent turns past phi - pi/2 in the bulge; the stiff rod's does not,
checked on every solution).

Forces (units of B+/W^2 per unit tube length). The wall pushes the soft rod
along -(cos phi, sin phi) with total force F_c; the neighbour pulls the
junction back through the seam with the same F_c along +(cos phi, sin phi).

Free body (main text, "contact applies a counter-torque at the junction";
PHYSICS-NOTES, "The junction after contact"). Nothing acts on the far ends of
a free network, so a cut through the middle of a tube carries no net force
and no net moment (rods and gas together). The half section between its mid
cut and its junction therefore has two other loads only, the wall's reaction
and the seam's load, and they balance:

* force: N+ + N- = F_c, T+ + T- = 0 (Supp. C, junction BCs with the seam force);
* moment about the junction: the wall force -f e_u at the wall point
  a e_u - t e_v (t the distance from the junction along the wall, direction
  (sin phi, -cos phi) = -e_v, i.e. t = -v of :func:`.section.seam_coordinates`)
  has the moment -f t; the seam's moment ka+ + ka-/r on the rods balances it:

      ka+ + ka-/r = M* + M_wall,   M_wall = sum_i F_i t_i + P* (t2^2 - t1^2)/2

  (point contact: M_wall = F_c t_c). The contact lies on the soft side
  (t < 0), so M_wall < 0 turns the junction back: phi falls after contact.

As in :mod:`.equations` we impose the equivalent closure x-(0) = 0 instead of
T+ + T- = 0 (the vertical balance of the half section reads
P* x-(0) = (F_c - F_seam) sin phi = 0), and check T+ + T- = 0 on the solutions.
:mod:`.balance` checks both balances on every solution from the shape
alone (pressure integrated along the rods).

* Point contact at s_c (unknowns s_c, F_c): u(s_c) = a, theta-(s_c) = phi - pi/2
  (tangent to the wall), T- jumps by +F_c, theta, kappa, N, x, y continuous.
* Segment [s1, s2] (unknowns s1, s2, F2): straight on the wall, kappa = T = 0,
  wall pressure = P* (equal pressure on both sides, Supp. E(2)), N constant,
  solved in closed form; at s1: u = a, theta = phi - pi/2, kappa = 0; point
  forces F1 = -T-(s1^-) and F2 = T-(s2^+) at the ends;
  F_c = F1 + F2 + P* (s2 - s1).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any, Literal, get_args

import numpy as np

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
)
from tubenet_cli.physics.rods.section import seam_coordinates

__all__ = [
    "ContactKind",
    "CONTACT_KINDS",
    "SYSTEMS",
    "mid_cut",
    "joined",
    "free_system",
    "point_system",
    "segment_system",
    "contact_force",
    "segment_force",
    "wall_distance",
    "wall_moment",
]


ContactKind = Literal["point", "segment"]
"""A point contact (a line force F_c at s_c) or a contact segment [s1, s2] on the wall."""
CONTACT_KINDS: tuple[ContactKind, ...] = get_args(ContactKind)


def mid_cut(p0: np.ndarray, m0: np.ndarray) -> list[Any]:
    """Supp. C midpoint BCs, with x-(0) = 0 for T+ + T- = 0 (module docstring): the mid cut
    of every half section (mirror wall and pairs)."""
    return [p0[TH], p0[T], p0[X], p0[Y], m0[TH], m0[T], m0[X]]


def joined(p1: np.ndarray, m1: np.ndarray) -> list[Any]:
    """The rods meet at the junction: same tangent, same position (Supp. C junction BCs)."""
    return [p1[TH] - m1[TH], p1[X] - m1[X], p1[Y] - m1[Y]]


def _junction(
    p1: np.ndarray, m1: np.ndarray, force: Any, ratio: float, torque: Any, wall_moment: Any = 0.0
) -> list[Any]:
    """Junction BCs: same tangent and position, N+ + N- = F_c, ka+ + ka-/r = M* + M_wall.

    Supp. C junction BCs with the seam force and the point torque M* of Supp. F;
    M_wall is the wall's counter-torque carried by the seam (module docstring).
    """
    return joined(p1, m1) + [
        p1[N] + m1[N] - force,
        p1[KA] + m1[KA] / ratio - torque - wall_moment,
    ]


def _seam_u(point: np.ndarray, p1: np.ndarray, a: float) -> Any:
    """u - a of ``point`` in the seam frame of the junction state ``p1``."""
    return seam_coordinates(point[X], point[Y], p1[X], p1[Y], p1[TH])[0] - a


def wall_distance(point: np.ndarray, p1: np.ndarray) -> Any:
    """t = -v: distance of ``point`` from the junction ``p1`` along the wall (sin phi, -cos phi)."""
    return -seam_coordinates(point[X], point[Y], p1[X], p1[Y], p1[TH])[1]


def wall_moment(
    forces: Sequence[Any],
    distances: Sequence[Any],
    p_star: Any = 0.0,
    t1: Any = 0.0,
    t2: Any = 0.0,
) -> Any:
    """M_wall = sum F_i t_i + P* (t2^2 - t1^2)/2 (module docstring; units B+/W)."""
    return sum(f * t for f, t in zip(forces, distances, strict=True)) + 0.5 * p_star * (
        t2 * t2 - t1 * t1
    )


def free_system(taus: tuple[np.ndarray, np.ndarray], ratio: float) -> PieceSystem:
    """The contact-free problem on pieces (rod+, rod-), for checks against :mod:`.collocation`."""

    def bc(ends: Ends, q: np.ndarray, p_star: Any, torque: Any) -> list[Any]:
        (p0, p1), (m0, m1) = ends
        return mid_cut(p0, m0) + _junction(p1, m1, 0.0, ratio, torque)

    pieces = [Piece(1.0, 1.0, MID, JUNCTION, taus[0]), Piece(-1.0, ratio, MID, JUNCTION, taus[1])]
    return PieceSystem(pieces, 0, bc)


def point_system(taus: Sequence[np.ndarray], ratio: float, a: float) -> PieceSystem:
    """Pieces rod+ [0, 1/2], rod- [0, s_c], rod- [s_c, 1/2]; parameters q = (s_c, F_c)."""

    def bc(ends: Ends, q: np.ndarray, p_star: Any, torque: Any) -> list[Any]:
        (p0, p1), (m0, mc), (mc2, m1) = ends
        force = q[1]
        interface = [mc2[k] - mc[k] for k in (TH, KA, N, X, Y)] + [mc2[T] - mc[T] - force]
        contact = [_seam_u(mc, p1, a), mc[TH] - (p1[TH] - 0.5 * math.pi)]
        moment = force * wall_distance(mc, p1)
        junction = _junction(p1, m1, force, ratio, torque, moment)
        return mid_cut(p0, m0) + junction + interface + contact

    pieces = [
        Piece(1.0, 1.0, MID, JUNCTION, taus[0]),
        Piece(-1.0, ratio, MID, Unknown(0), taus[1]),
        Piece(-1.0, ratio, Unknown(0), JUNCTION, taus[2]),
    ]
    return PieceSystem(pieces, 2, bc)


def segment_force(f1: Any, f2: Any, p_star: Any, length: Any) -> Any:
    """F_c = F1 + F2 + P* (s2 - s1): the end forces and the wall pressure P* along the
    segment (Supp. E(2)), B+/W^2 per unit length; the one place the total is written
    (the systems, the path and its sensitivities; complex-safe, linear in F1, F2, s2 - s1)."""
    return f1 + f2 + p_star * length


def contact_force(kind: ContactKind, q: np.ndarray, t_before: float, p_star: float) -> float:
    """Total wall force F_c (B+/W^2 per unit length) from the parameters ``q`` of ``kind``:
    q[1] for a point, :func:`segment_force` for a segment (F1 = -T-(s1^-) = -``t_before``)."""
    if kind == "point":
        return float(q[1])
    return float(segment_force(-t_before, q[2], p_star, q[1] - q[0]))


def segment_system(taus: Sequence[np.ndarray], ratio: float, a: float) -> PieceSystem:
    """Pieces rod+ [0, 1/2], rod- [0, s1], rod- [s2, 1/2]; q = (s1, s2, F2)."""

    def bc(ends: Ends, q: np.ndarray, p_star: Any, torque: Any) -> list[Any]:
        (p0, p1), (m0, m_1), (m_2, m1) = ends
        s1, s2, f2 = q[0], q[1], q[2]
        phi = p1[TH]
        wall = phi - 0.5 * math.pi
        length = s2 - s1
        f1 = -m_1[T]
        force = segment_force(f1, f2, p_star, length)
        t1 = wall_distance(m_1, p1)
        moment = wall_moment((f1, f2), (t1, t1 + length), p_star, t1, t1 + length)
        at_s1 = [m_1[TH] - wall, m_1[KA], _seam_u(m_1, p1, a)]
        at_s2 = [
            m_2[TH] - wall,
            m_2[KA],
            m_2[N] - m_1[N],
            m_2[X] - m_1[X] - length * np.sin(phi),  # along the wall, (sin phi, -cos phi)
            m_2[Y] - m_1[Y] + length * np.cos(phi),
            m_2[T] - f2,
        ]
        return mid_cut(p0, m0) + _junction(p1, m1, force, ratio, torque, moment) + at_s1 + at_s2

    pieces = [
        Piece(1.0, 1.0, MID, JUNCTION, taus[0]),
        Piece(-1.0, ratio, MID, Unknown(0), taus[1]),
        Piece(-1.0, ratio, Unknown(1), JUNCTION, taus[2]),
    ]
    return PieceSystem(pieces, 3, bc)


SYSTEMS: dict[ContactKind, Callable[[Sequence[np.ndarray], float, float], PieceSystem]] = {
    "point": point_system,
    "segment": segment_system,
}
"""The piece system of each contact kind, from (tau meshes, r, a = e_seam/(2W))."""

"""Force and moment balance of a half section with contact, from its shape alone.

A check that does not share the boundary conditions of :mod:`.bvp`
(issue 20, item 2). Free body: both rods of the half section, from the centre
cut (s* = 0) to the junction (s* = 1/2), loaded by (units B+/W^2 per unit
length for forces, B+/W for moments, taken about the junction)::

    pressure     -sigma P* n per unit length along each rod (sigma = +1 stiff,
                 -1 soft; n = (-sin theta, cos theta)), integrated by Simpson's
                 rule along the Hermite interpolant of the shape, on the
                 contact segment too (there n = e_u)
    centre cut   -F(0) = -(N t + T n) at each rod's mid point, and -M(0) =
                 -kappa(0) B/B+ (what the other half of the tube exerts)
    wall         -F_c e_u at the contact point; on a segment -F1, -F2 at its
                 ends and -P* e_u per unit length along it (Supp. E(2))
    seam         F(1/2) and M(1/2) of both rods at the junction

Two resultants are returned:

* ``rods``: the sum of all four; it vanishes for any solution of the rod
  equations, whatever its boundary conditions (a check of the numerics and of
  the contact bookkeeping: F_c, the end forces, the contact point).
* ``centre_cut``: the net load that the half section passes on across its
  centre cut to the rest of the network, rods *and* gas (the gas pushes P*
  across the cut line). Nothing acts on the far ends of a free network, so it
  must vanish; under the applied junction torque M* of Supp. F it equals
  (0, 0, M*): the torque travels along the network (PHYSICS-NOTES, "The
  junction after contact"). A solution that forgets the wall's counter-torque
  fails it by -M_wall.

The primitives (:func:`.pieces.dense_piece`, :func:`pressure_load`, :func:`internal_load`,
:func:`point_load`, :func:`centre_cut_load`) also serve the pair balance of
:mod:`.sites_balance`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tubenet_cli.physics.contact.path import PathState
from tubenet_cli.physics.contact.pieces import KA, TH, N, T, X, Y, dense_piece

__all__ = [
    "HalfSectionBalance",
    "half_section_balance",
    "pressure_load",
    "internal_load",
    "point_load",
    "centre_cut_load",
]


@dataclass(frozen=True)
class HalfSectionBalance:
    """Resultants (F_x, F_y, M about the junction) in B+/W^2 and B+/W (module docstring)."""

    rods: np.ndarray
    centre_cut: np.ndarray
    loads: dict[str, np.ndarray]


def _moment(arm_x: Any, arm_y: Any, fx: Any, fy: Any) -> Any:
    return arm_x * fy - arm_y * fx


def pressure_load(s: np.ndarray, y: np.ndarray, density: float, junction: np.ndarray) -> np.ndarray:
    """(F_x, F_y, M about ``junction``) of the normal load ``density`` * n along (s, y).

    Composite Simpson over consecutive pairs of steps of :func:`.pieces.dense_piece`'s samples.
    """
    fx, fy = -density * np.sin(y[TH]), density * np.cos(y[TH])
    values = np.vstack([fx, fy, _moment(y[X] - junction[0], y[Y] - junction[1], fx, fy)])
    h = np.diff(s)[::2]
    total: np.ndarray = np.sum(
        h / 3.0 * (values[:, :-2:2] + 4.0 * values[:, 1:-1:2] + values[:, 2::2]), axis=1
    )
    return total


def internal_load(y: np.ndarray, stiff: float) -> np.ndarray:
    """(F_x, F_y, M) of a rod state (6,): F = N t + T n, M = kappa B/B+ = kappa / stiff."""
    c, s = np.cos(y[TH]), np.sin(y[TH])
    return np.array([y[N] * c - y[T] * s, y[N] * s + y[T] * c, y[KA] / stiff])


def point_load(
    force: np.ndarray | Sequence[Any], at: np.ndarray, junction: np.ndarray
) -> np.ndarray:
    """(F_x, F_y, M about ``junction``) of the force ``force`` applied at ``at``."""
    return np.array([force[0], force[1], _moment(at[0] - junction[0], at[1] - junction[1], *force)])


def _at(y: np.ndarray) -> np.ndarray:
    return np.array([y[X], y[Y]])


def centre_cut_load(
    plus0: np.ndarray, minus0: np.ndarray, ratio: float, p_star: float, junction: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(rods, passed on): the centre cut's load on the half section from the rods'
    mid-point states, and the net load (rods and gas) it passes on across the cut."""
    rods = np.zeros(3)
    for y, stiff in ((plus0, 1.0), (minus0, ratio)):
        load = internal_load(y, stiff)
        rods -= point_load(load[:2], _at(y), junction) + [0.0, 0.0, load[2]]
    chord = _at(minus0) - _at(plus0)  # the cut line, stiff to soft mid point
    gas = p_star * np.array([chord[1], -chord[0]])  # pushes into the half section
    return rods, -(rods + point_load(gas, 0.5 * (_at(plus0) + _at(minus0)), junction))


def half_section_balance(state: PathState) -> HalfSectionBalance:
    """Resultants of the loads on the half section of a contact solution (module docstring)."""
    plus, first, last = state.sol.states
    ratio = state.system.pieces[1].stiff
    junction = _at(plus[:, -1])
    phi = float(plus[TH, -1])
    e_u = np.array([np.cos(phi), np.sin(phi)])
    pressure = np.zeros(3)
    for piece, y in zip(state.system.pieces, state.sol.states, strict=True):
        s, dense = dense_piece(piece, y, state.q, state.p_star)
        pressure += pressure_load(s, dense, -piece.sign * state.p_star, junction)
    cut, passed_on = centre_cut_load(plus[:, 0], first[:, 0], ratio, state.p_star, junction)
    seam = internal_load(plus[:, -1], 1.0) + internal_load(last[:, -1], ratio)
    start, end = _at(first[:, -1]), _at(last[:, 0])
    if state.kind == "point":
        wall = point_load(-state.q[1] * e_u, start, junction)
    else:
        f1, f2 = -first[T, -1], state.q[2]
        length = float(state.q[1] - state.q[0])
        middle = 0.5 * (start + end)
        wall = point_load(-f1 * e_u, start, junction) + point_load(-f2 * e_u, end, junction)
        wall += point_load(-state.p_star * length * e_u, middle, junction)
        # the gas pushes the straight segment outwards (n = e_u) as hard as the wall pushes back
        pressure += point_load(state.p_star * length * e_u, middle, junction)
    loads = {"pressure": pressure, "centre_cut": cut, "seam": seam, "wall": wall}
    return HalfSectionBalance(rods=pressure + cut + seam + wall, centre_cut=passed_on, loads=loads)

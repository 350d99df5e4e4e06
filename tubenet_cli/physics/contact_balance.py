"""Force and moment balance of a half section with contact, from its shape alone.

A check that does not share the boundary conditions of :mod:`.contact_bvp`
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
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tubenet_cli.physics.collocation import hermite_resample
from tubenet_cli.physics.contact_path import PathState
from tubenet_cli.physics.pieces import KA, TH, N, T, X, Y, rod_rhs

__all__ = ["HalfSectionBalance", "half_section_balance"]

_SUB = 8  # Simpson sub-intervals per mesh interval (even)
_SIMPSON = np.array([1.0] + [4.0, 2.0] * (_SUB // 2 - 1) + [4.0, 1.0]) / (3.0 * _SUB)


@dataclass(frozen=True)
class HalfSectionBalance:
    """Resultants (F_x, F_y, M about the junction) in B+/W^2 and B+/W (module docstring)."""

    rods: np.ndarray
    centre_cut: np.ndarray
    loads: dict[str, np.ndarray]


def _moment(arm_x, arm_y, fx, fy):
    return arm_x * fy - arm_y * fx


def _pressure(state: PathState, junction: np.ndarray) -> np.ndarray:
    """-sigma P* n integrated along every piece of rod (Simpson on the Hermite interpolant)."""
    total = np.zeros(3)
    fine = np.linspace(0.0, 1.0, _SUB + 1)
    for piece, y in zip(state.system.pieces, state.sol.states, strict=True):
        lo, hi = piece.bounds(state.q)
        tau = piece.tau
        dtau = np.diff(tau)
        points = tau[:-1, None] + dtau[:, None] * fine  # (intervals, SUB + 1)
        slopes = (hi - lo) * rod_rhs(y, state.p_star, piece.sign, piece.stiff)
        dense = hermite_resample(tau, y, points.ravel(), slopes).reshape(6, *points.shape)
        th = dense[TH]
        fx = -piece.sign * state.p_star * -np.sin(th)
        fy = -piece.sign * state.p_star * np.cos(th)
        mz = _moment(dense[X] - junction[0], dense[Y] - junction[1], fx, fy)
        weights = (hi - lo) * dtau[:, None] * _SIMPSON
        total += [np.sum(weights * fx), np.sum(weights * fy), np.sum(weights * mz)]
    return total


def _point_load(force: np.ndarray, at: np.ndarray, junction: np.ndarray) -> np.ndarray:
    return np.array([force[0], force[1], _moment(*(at - junction), *force)])


def _internal(y: np.ndarray) -> np.ndarray:
    """Internal force F = N t + T n of a rod state (6,)."""
    c, s = np.cos(y[TH]), np.sin(y[TH])
    return np.array([y[N] * c - y[T] * s, y[N] * s + y[T] * c])


def half_section_balance(state: PathState) -> HalfSectionBalance:
    """Resultants of the loads on the half section of a contact solution (module docstring)."""
    plus, first, last = state.sol.states
    stiff_plus, stiff_minus = (p.stiff for p in (state.system.pieces[0], state.system.pieces[1]))
    junction = np.array([plus[X, -1], plus[Y, -1]])
    phi = float(plus[TH, -1])
    e_u = np.array([np.cos(phi), np.sin(phi)])
    loads = {"pressure": _pressure(state, junction)}
    cut = np.zeros(3)
    for y, stiff in ((plus[:, 0], stiff_plus), (first[:, 0], stiff_minus)):
        cut += _point_load(-_internal(y), y[[X, Y]], junction) - [0.0, 0.0, y[KA] / stiff]
    loads["centre_cut"] = cut
    seam = np.zeros(3)
    for y, stiff in ((plus[:, -1], stiff_plus), (last[:, -1], stiff_minus)):
        seam += [*_internal(y), y[KA] / stiff]
    loads["seam"] = seam
    start, end = first[[X, Y], -1], last[[X, Y], 0]
    if state.kind == "point":
        wall = _point_load(-state.q[1] * e_u, start, junction)
    else:
        f1, f2 = -first[T, -1], state.q[2]
        length = float(state.q[1] - state.q[0])
        middle = 0.5 * (start + end)
        wall = _point_load(-f1 * e_u, start, junction) + _point_load(-f2 * e_u, end, junction)
        wall += _point_load(-state.p_star * length * e_u, middle, junction)
        # the gas pushes the straight segment outwards (n = e_u) as hard as the wall pushes back
        loads["pressure"] = loads["pressure"] + _point_load(
            state.p_star * length * e_u, middle, junction
        )
    loads["wall"] = wall
    rods = loads["pressure"] + cut + seam + wall
    chord = first[[X, Y], 0] - plus[[X, Y], 0]  # centre cut line, stiff to soft mid point
    gas = state.p_star * np.array([chord[1], -chord[0]])  # pushes into the half section
    mid = 0.5 * (first[[X, Y], 0] + plus[[X, Y], 0])
    centre_cut = cut + _point_load(gas, mid, junction)
    return HalfSectionBalance(rods=rods, centre_cut=-centre_cut, loads=loads)

"""Rotational stiffness of the junction (Supp. F, "Modeling with a single cross-section").

The point-torque variant of the BVP changes only the junction torque balance to
ka+ + ka-/r = M*, M* = M W / B+ (the paper writes B+ W; a torque per unit length
divided by B+ has units of 1/length). The paper's delta phi/delta M* is a
compliance; the stiffness is K_eff* = dM*/dphi at M* = 0, in units of B+/W.

Every Newton solve of :mod:`.collocation` returns dy/dM* exactly (one extra
back-substitution with the Jacobian), so ``CrossSection.stiffness`` is the
analytic linear response. :func:`torque_response` solves the BVP with a finite
torque, for checking it by finite differences.

Boundary-layer law (Supp. F, eq. tube_boundary): delta phi = M / (2 sqrt(N (B+ + B-))),
N = P W / pi, i.e. K* = 2 sqrt(P* (1 + 1/r) / pi). Its prefactor is suspect
(PHYSICS-NOTES): :func:`boundary_layer_stiffness` returns the law as printed, and
the tests and bench report the measured ratio K_rod / K_law at large P*.
"""

from __future__ import annotations

import math

from tubenet_cli.physics.errors import SolverError
from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.collocation import NewtonFailure, newton
from tubenet_cli.physics.rods.continuation import continue_to

__all__ = ["boundary_layer_stiffness", "torque_response"]


def boundary_layer_stiffness(p_star: float, ratio: float) -> float:
    """K* of the printed boundary-layer law, 2 sqrt(P* (1 + 1/r) / pi), units of B+/W."""
    return 2.0 * math.sqrt(p_star * (1.0 + 1.0 / ratio) / math.pi)


def torque_response(p_star: float, ratio: float, torque: float, *, steps: int = 4) -> float:
    """Junction angle phi (rad) under a point torque M* (Supp. F BVP), by continuation in M*."""
    sol = continue_to([p_star], ratio)[0]
    y = sol.y
    for k in range(1, steps + 1):
        m = torque * k / steps
        try:
            res = newton(sol.s, y, p_star, ratio, torque=m)
        except NewtonFailure as exc:
            raise SolverError(p_star, ratio, f"no convergence under torque M* = {m:g}") from exc
        y = res.y + (torque / steps) * res.dy_dtorque
    return float(res.y[eq.TH_P, -1])

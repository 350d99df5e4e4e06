"""Mesh convergence and agreement with independent methods."""

import functools
import warnings

import numpy as np
import pytest
from scipy.integrate import solve_bvp, solve_ivp
from scipy.optimize import fsolve

from tubenet_cli.physics import cross_section
from tubenet_cli.physics.rods.continuation import continue_to


@pytest.mark.parametrize("ratio", [2.0, 800.0])
def test_fourth_order_mesh_convergence(ratio):
    ps = [1.0, 100.0, 1e4]
    phi = {ref: np.array([s.y[0, -1] for s in continue_to(ps, ratio, refine=ref)])
           for ref in (1, 2, 4)}  # fmt: skip
    e1, e2 = np.abs(phi[1] - phi[4]), np.abs(phi[2] - phi[4])
    assert np.all(e1 < 5e-6)
    big = e1 > 1e-10
    assert np.all(e1[big] / np.maximum(e2[big], 1e-16) > 8)  # ~16 for 4th order


def _paper_system(ratio, p, torque=0.0):
    def f(s, y):
        return np.vstack([y[1], -y[3], y[3] * y[1], p - y[2] * y[1], np.cos(y[0]), np.sin(y[0]),
                          y[7], -ratio * y[9], y[9] * y[7], -p - y[8] * y[7], np.cos(y[6]),
                          np.sin(y[6])])  # fmt: skip

    def bc(a, b):  # the paper's own boundary conditions, incl. T+ + T- = 0; torque of Supp. F
        return np.array([a[0], a[4], a[5], a[3], a[6], a[9], b[0] - b[6], b[4] - b[10],
                         b[5] - b[11], b[2] + b[8], b[3] + b[9], b[1] + b[7] / ratio - torque])  # fmt: skip

    return f, bc


@pytest.mark.parametrize(("ratio", "p"), [(2.0, 1.0), (10.0, 5.0), (30.0, 2.0)])
def test_agrees_with_shooting_at_low_pressure(ratio, p):
    sec = cross_section(p, ratio, direct=True)
    prof = sec.profile
    f2, _ = _paper_system(ratio, p)

    def f(s, y):
        return f2(s, y[:, None])[:, 0]

    def shoot(z):
        y0 = np.array([0, z[0], z[1], 0, 0, 0, 0, z[2], z[3], 0, z[4], z[5]])
        y1 = solve_ivp(f, (0, 0.5), y0, rtol=1e-12, atol=1e-13, method="DOP853").y[:, -1]
        return [y1[0] - y1[6], y1[4] - y1[10], y1[5] - y1[11], y1[2] + y1[8], y1[3] + y1[9],
                y1[1] + y1[7] / ratio]  # fmt: skip

    z0 = [prof.kappa_plus[0] * 1.001, prof.n_plus[0] * 1.001, prof.kappa_minus[0] * 1.001,
          prof.n_minus[0] * 1.001, 0.0, prof.y_minus[0] * 1.001]  # fmt: skip
    with warnings.catch_warnings():  # "not making good progress" once at the ODE's round-off;
        warnings.simplefilter("ignore", RuntimeWarning)  # the residual below is the check
        z = fsolve(shoot, z0, xtol=1e-13)
    assert np.max(np.abs(shoot(z))) < 1e-9
    y0 = np.array([0, z[0], z[1], 0, 0, 0, 0, z[2], z[3], 0, z[4], z[5]])
    phi = solve_ivp(f, (0, 0.5), y0, rtol=1e-12, atol=1e-13, method="DOP853").y[0, -1]
    assert sec.phi == pytest.approx(phi, abs=1e-8)
    assert abs(z[4]) < 1e-9  # x-(0) = 0 follows from T+ + T- = 0


@functools.lru_cache(maxsize=2)
def _paper_solve_bvp(ratio, p_final):
    """scipy's solve_bvp on the paper's formulation, continued from the paper's guess."""
    s = np.linspace(0, 0.5, 100)
    y = np.zeros((12, s.size))
    p = 0.1
    y[0], y[6], y[1], y[7] = -p * s**3 / 6, p * s**3 / 6, -p * s**2 / 2, p * s**2 / 2
    y[3], y[9], y[4], y[10] = p * s, -p * s, s, s
    x = s
    for p in np.geomspace(0.1, p_final, 12):
        f, bc = _paper_system(ratio, p)
        sol = solve_bvp(f, bc, x, y, tol=1e-8, max_nodes=20000)
        assert sol.status == 0
        x, y = sol.x, sol.y
    return sol


def test_agrees_with_solve_bvp_from_the_paper_guess():
    sol = _paper_solve_bvp(10.0, 50.0)
    assert cross_section(50.0, 10.0, direct=True).phi == pytest.approx(sol.y[0, -1], abs=1e-6)


def test_stiffness_agrees_with_solve_bvp_under_a_point_torque():
    """K_eff* = dM*/dphi (Supp. F) by central differences of two solve_bvp solutions of the
    paper's formulation with the torque balance ka+ + ka-/r = M*: an independent solver,
    discretisation and junction force condition (T+ + T- = 0)."""
    ratio, p, dm = 10.0, 50.0, 1e-3
    base = _paper_solve_bvp(ratio, p)
    phis = []
    for torque in (dm, -dm):
        f, bc = _paper_system(ratio, p, torque)
        sol = solve_bvp(f, bc, base.x, base.y, tol=1e-9, max_nodes=20000)
        assert sol.status == 0
        phis.append(sol.y[0, -1])
    independent = 2 * dm / (phis[0] - phis[1])
    assert cross_section(p, ratio, direct=True).stiffness == pytest.approx(independent, rel=1e-6)
    assert cross_section(p, ratio).stiffness == pytest.approx(independent, rel=3e-6)  # table

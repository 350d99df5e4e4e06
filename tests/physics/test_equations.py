"""The convention of tubenet_cli.physics.rods.equations, and the analytic Jacobians."""

import numpy as np
import pytest

from tubenet_cli.physics import cross_section
from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.continuation import continue_to


def test_state_jacobian_matches_finite_differences():
    rng = np.random.default_rng(0)
    y = rng.normal(size=(12, 5))
    jac = eq.rhs_jac(y, 7.0)
    eps = 1e-7
    for k in range(12):
        dy = np.zeros_like(y)
        dy[k] = eps
        fd = (eq.rhs(y + dy, 3.0, 7.0) - eq.rhs(y - dy, 3.0, 7.0)) / (2 * eps)
        np.testing.assert_allclose(jac[:, :, k].T, fd, atol=1e-6)


@pytest.mark.parametrize("ratio", [2.0, 10.0, 300.0])
def test_sign_convention(ratio):
    sec = cross_section(50.0, ratio, direct=True)
    prof = sec.profile
    assert sec.phi > 0  # phi > 0 for r > 1
    # stiff rod is the lower face, soft rod the upper one, junction between them
    assert prof.y_plus[0] < prof.y_plus[-1] < prof.y_minus[0]
    assert sec.h_eff == pytest.approx(prof.y_minus[0] - prof.y_plus[0])
    assert sec.w_eff == pytest.approx(2 * prof.x_plus[-1])
    assert prof.s[0] == 0 and prof.s[-1] == 0.5


@pytest.mark.parametrize("p_star", [1e-3, 1.0, 1e3])
def test_replaced_force_condition_holds(p_star):
    """x-(0) = 0 replaces the paper's T+ + T- = 0; the latter must hold on solutions."""
    sol = continue_to([p_star], 10.0)[0]
    y = sol.y
    assert abs(y[eq.T_P, -1] + y[eq.T_M, -1]) < 1e-7 * max(1.0, p_star)
    assert abs(y[eq.N_P, -1] + y[eq.N_M, -1]) < 1e-9 * max(1.0, p_star)
    assert abs(y[eq.KA_P, -1] + y[eq.KA_M, -1] / 10.0) < 1e-9 * max(1.0, p_star)


def test_boundary_condition_counts():
    """12 first-order ODEs need 12 conditions: N_LEFT at the mid point, N_RIGHT at the junction."""
    y = np.random.default_rng(1).normal(size=12)
    assert eq.N_LEFT + eq.N_RIGHT == eq.N_STATE == 12
    assert eq.bc_left(y).shape == (eq.N_LEFT,) and eq.BC_LEFT_JAC.shape == (eq.N_LEFT, 12)
    assert eq.bc_right(y, 3.0).shape == (eq.N_RIGHT,)
    assert eq.bc_right_jac(3.0).shape == (eq.N_RIGHT, 12)
    # the torque row is the torque balance: only it moves with M*
    moved = eq.bc_right(y, 3.0, torque=1.0) - eq.bc_right(y, 3.0)
    assert moved.tolist() == [-1.0 if k == eq.TORQUE_ROW else 0.0 for k in range(eq.N_RIGHT)]

"""Folded band layout of the collocation Jacobian (issue 12), checked independently.

The reference Jacobian is the complex-step derivative of the residual (exact to
round-off, no code shared with the analytic assembly), the reference Newton step a
dense solve of it, the reference contact margin the profile resampled component by
component and projected afterwards.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tubenet_cli.physics.rods import collocation as col
from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.assembly import FreeSystem
from tubenet_cli.physics.rods.band_layout import BLOCK, layout
from tubenet_cli.physics.rods.continuation import continue_to
from tubenet_cli.physics.rods.section import _contact_margin, seam_coordinates


@pytest.fixture(scope="module")
def state():
    """A converged state (P* = 30, r = 5) on a coarse mesh, perturbed off the solution."""
    (sol,) = continue_to([30.0], 5.0, refine=0.3)
    rng = np.random.default_rng(3)
    y = sol.y + 1e-3 * rng.standard_normal(sol.y.shape)
    return sol.s, y, 30.0, 5.0


def _dense(band: np.ndarray, lay) -> np.ndarray:
    """Dense Jacobian, node-by-node order, from the folded band storage of ``lay``."""
    n_unk = band.shape[1]
    rows, cols = np.meshgrid(np.arange(n_unk), np.arange(n_unk), indexing="ij")
    offset = lay.kl + lay.ku + rows - cols
    inside = (offset >= lay.kl) & (offset < band.shape[0])  # the matrix rows of the storage
    folded = np.where(inside, band[np.clip(offset, 0, band.shape[0] - 1), cols], 0.0)
    out = np.empty_like(folded)
    out[np.ix_(lay.row_perm, np.argsort(lay.col_of))] = folded
    return out


def _complex_step_jacobian(s, y, p_star, ratio, torque=0.0):
    n_unk = y.size
    jac = np.empty((n_unk, n_unk))
    flat = y.T.ravel()
    for k in range(n_unk):
        z = flat.astype(complex)
        z[k] += 1e-30j
        res, _ = col.residual(s, z.reshape(-1, eq.N_STATE).T, p_star, ratio, torque)
        jac[:, k] = res.imag / 1e-30
    return jac


@pytest.mark.parametrize("n", [2, 9, 31, 120])
def test_folded_band_is_six_by_six_and_every_entry_has_its_own_slot(n):
    lay = layout(n)
    assert (lay.kl, lay.ku) == (6, 6)  # (18, 16) node by node
    slots = np.concatenate([lay.interval_index.ravel(), lay.bc_index])
    assert slots.size == 2 * 2 * len(BLOCK) * (n - 1) + eq.N_LEFT + 10
    assert np.unique(slots).size == slots.size
    assert sorted(lay.row_perm.tolist()) == list(range(12 * n))
    assert sorted(lay.col_of.tolist()) == list(range(12 * n))


def test_band_jacobian_equals_the_complex_step_jacobian_of_the_residual(state):
    s, y, p_star, ratio = state
    lay = layout(s.size)
    res, band = FreeSystem(s.size, ratio, 0.0).at(s, p_star).assemble(y)
    reference = _complex_step_jacobian(s, y, p_star, ratio)
    dense = _dense(np.array(band), lay)
    assert np.max(np.abs(dense - reference)) < 1e-12 * np.max(np.abs(reference))
    # the residual is the plain one, permuted
    plain, _ = col.residual(s, y, p_star, ratio)
    assert np.array_equal(res[np.argsort(lay.row_perm)], plain)
    # the analytic structure holds every nonzero of the reference (nothing dropped)
    assert np.all(np.abs(reference[dense == 0.0]) == 0.0)


def test_newton_step_and_tangents_match_a_dense_solve(state):
    s, y, p_star, ratio = state
    result = col.newton(s, y, p_star, ratio, max_iter=1, quadratic_tol=1.0)
    jac = _complex_step_jacobian(s, y, p_star, ratio)
    plain, _ = col.residual(s, y, p_star, ratio)
    step = np.linalg.solve(jac, -plain).reshape(-1, eq.N_STATE).T
    assert np.max(np.abs((result.y - y) - step)) < 1e-10 * np.max(np.abs(step))
    # dy/dM*: J x = -dR/dM*, dR/dM* = -1 in the torque row (independent: complex step in M*)
    res_m, _ = col.residual(s, y.astype(complex), p_star, ratio, 1e-30j)
    tangent_m = np.linalg.solve(jac, -res_m.imag / 1e-30).reshape(-1, eq.N_STATE).T
    assert np.max(np.abs(result.dy_dtorque - tangent_m)) < 1e-9 * np.max(np.abs(tangent_m))
    # dy/dlnP*: J x = -P* dR/dP* (complex step in P*)
    res_p, _ = col.residual(s, y.astype(complex), p_star + 1e-30j * p_star, ratio)
    tangent_p = np.linalg.solve(jac, -res_p.imag / 1e-30).reshape(-1, eq.N_STATE).T
    assert np.max(np.abs(result.dy_dlogp - tangent_p)) < 1e-9 * np.max(np.abs(tangent_p))
    # the slopes handed to the contact margin are dy/ds* at the returned state
    assert np.array_equal(result.slopes, eq.rhs(result.y, p_star, ratio))


def test_junction_conditions_are_the_n_right_last_rows():
    assert eq.N_LEFT + eq.N_RIGHT == eq.N_STATE
    assert eq.bc_right(np.zeros(eq.N_STATE), 2.0).size == eq.N_RIGHT
    assert eq.bc_right_jac(2.0).shape == (eq.N_RIGHT, eq.N_STATE)


def _margin_by_components(sol) -> float:
    """The margin as first written: x, y, theta resampled one by one, then projected."""
    phys = eq.to_physical(sol.s, sol.y)
    phi, xj, yj = phys[eq.TH_P, -1], phys[eq.X_P, -1], phys[eq.Y_P, -1]
    s = sol.s
    fine = np.linspace(0.0, 1.0, 9)[:-1]
    s_fine = np.concatenate([(s[:-1, None] + np.diff(s)[:, None] * fine).ravel(), [0.5]])
    slopes = eq.rhs(sol.y, sol.p_star, sol.ratio)
    slopes[eq.X_P] += 1.0  # dx/ds = 1 + du/ds
    slopes[eq.X_M] += 1.0
    dense = col.hermite_resample(s, phys, s_fine, slopes)
    best = -math.inf
    for ix, iy, ith in ((eq.X_P, eq.Y_P, eq.TH_P), (eq.X_M, eq.Y_M, eq.TH_M)):
        u, _ = seam_coordinates(dense[ix], dense[iy], xj, yj, phi)
        du = np.cos(dense[ith] - phi)
        peaks = np.nonzero((du[:-2] > 0) & (du[1:-1] <= 0))[0] + 1
        best = max(best, float(np.max(u[peaks])) if peaks.size else float(u[np.argmin(du[:-1])]))
    return best


@pytest.mark.parametrize("ratio", [2.0, 40.0])
def test_contact_margin_equals_the_component_wise_evaluation(ratio):
    # low P*: no interior maximum yet (shoulder); high P*: bulging rods (peaks)
    for sol in continue_to([0.5, 30.0, 3000.0], ratio):
        assert _contact_margin(sol) == pytest.approx(_margin_by_components(sol), abs=1e-13)

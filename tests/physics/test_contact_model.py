"""The rod model with contact between identical neighbours, against independent solutions.

References written for these tests (none shares code with the solver):

* ``_bvp_reference``: scipy ``solve_bvp`` on the pieces of the half section with the
  contact as an interior boundary (point: s_c, F_c; segment: s1, s2, F2 as unknown
  parameters), with the *paper's* junction condition T+ + T- = 0 instead of the
  solver's closure x-(0) = 0, adaptive mesh at tol 1e-6; the junction torque balance
  carries the wall's moment, written out here from the point/segment forces.
* ``_penalty_reference``: no contact structure at all: a one-sided wall spring of
  stiffness k on the soft rod, the wall following the (unknown) junction, T+ + T- = 0
  and x-(0) = 0 both imposed so that the seam tension N+ + N- is *computed*; the
  seam's moment is the integrated moment of the distributed wall force about the
  junction (an extra state); then Richardson-extrapolated k -> infinity.
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_bvp

from tubenet_cli.physics import cross_section
from tubenet_cli.physics.contact.curve import contact_curve, contact_section, contact_state
from tubenet_cli.physics.rods.stiffness import torque_response


def _rod(y, p, sign, stiff):
    th, ka, nn, tt = y[0], y[1], y[2], y[3]
    return np.vstack([ka, -stiff * tt, tt * ka, sign * p - nn * ka, np.cos(th), np.sin(th)])


def _guess(state):
    """Solver solution on the union of its piece meshes (initial guess and mesh only)."""
    tau = np.unique(np.concatenate([pc.tau for pc in state.system.pieces]))
    out = [np.vstack([np.interp(tau, pc.tau, y[k]) for k in range(6)])
           for pc, y in zip(state.system.pieces, state.sol.states, strict=True)]  # fmt: skip
    return tau, np.vstack(out), np.array(state.q)


def _bvp_reference(state, torque=0.0):
    r, p, a, seg = state.ratio, state.p_star, state.a, state.kind == "segment"
    tau, y0, q0 = _guess(state)

    def f(t, y, q):
        b0, b1 = (q[0], q[1]) if seg else (q[0], q[0])
        return np.vstack([0.5 * _rod(y[0:6], p, 1.0, 1.0), b0 * _rod(y[6:12], p, -1.0, r),
                          (0.5 - b1) * _rod(y[12:18], p, -1.0, r)])  # fmt: skip

    def bc(ya, yb, q):
        pl0, pl1, m0, mc, mc2, m1 = ya[0:6], yb[0:6], ya[6:12], yb[6:12], ya[12:18], yb[12:18]
        phi = pl1[0]
        u = (mc[4] - pl1[4]) * math.cos(phi) + (mc[5] - pl1[5]) * math.sin(phi) - a
        # distance from the junction along the wall (sin phi, -cos phi)
        t_c = (mc[4] - pl1[4]) * math.sin(phi) - (mc[5] - pl1[5]) * math.cos(phi)
        wall = phi - math.pi / 2
        if seg:
            s1, s2, f2 = q
            force = -mc[3] + f2 + p * (s2 - s1)
            t_2 = t_c + (s2 - s1)
            moment = -mc[3] * t_c + f2 * t_2 + 0.5 * p * (t_2**2 - t_c**2)
            inner = [mc2[0] - wall, mc2[1], mc2[2] - mc[2],
                     mc2[4] - mc[4] - (s2 - s1) * math.sin(phi),
                     mc2[5] - mc[5] + (s2 - s1) * math.cos(phi), mc2[3] - f2,
                     mc[0] - wall, mc[1], u]  # fmt: skip
        else:
            force = q[1]
            moment = force * t_c
            inner = [mc2[0] - mc[0], mc2[1] - mc[1], mc2[2] - mc[2], mc2[4] - mc[4],
                     mc2[5] - mc[5], mc2[3] - mc[3] - force, u, mc[0] - wall]  # fmt: skip
        return np.array([pl0[0], pl0[3], pl0[4], pl0[5], m0[0], m0[3],
                         pl1[0] - m1[0], pl1[4] - m1[4], pl1[5] - m1[5],
                         pl1[2] + m1[2] - force, pl1[3] + m1[3],  # paper: T+ + T- = 0
                         pl1[1] + m1[1] / r - torque - moment] + inner)  # fmt: skip

    sol = solve_bvp(f, bc, tau, y0, q0, tol=1e-6, max_nodes=30000)
    assert sol.status == 0, sol.message
    return sol


@pytest.fixture(scope="module")
def corners():
    return {key: contact_state(*key) for key in [(3000.0, 10.0, 0.0), (3000.0, 1000.0, 0.05),
                                                 (60.0, 100.0, 0.0)]}  # fmt: skip


def _penalty_reference(state, k):
    """Wall spring k (B+/W^3) on the soft rod; returns (phi, F_c, N+ + N- at the junction)."""
    r, p, a = state.ratio, state.p_star, state.a
    tau, y0, _ = _guess(state)
    (b0, b1) = (state.q[0], state.q[1]) if state.kind == "segment" else (state.q[0],) * 2
    s = np.unique(np.concatenate([0.5 * tau, b0 * tau, b1 + (0.5 - b1) * tau]))
    pieces = [(0.5 * tau, y0[0:6]), (b0 * tau, y0[6:12]), (b1 + (0.5 - b1) * tau, y0[12:18])]
    minus = np.vstack([np.interp(s, np.r_[pieces[1][0], pieces[2][0]],
                                 np.r_[pieces[1][1][j], pieces[2][1][j]]) for j in range(6)])  # fmt: skip
    plus = np.vstack([np.interp(s, pieces[0][0], pieces[0][1][j]) for j in range(6)])
    y_init = np.vstack([plus, minus, np.zeros(s.size), np.zeros(s.size)])
    width = 0.05 * p / k  # softplus width, small against the indentation P*/k

    def wall(y, q):
        u = (y[10] - q[1]) * np.cos(q[0]) + (y[11] - q[2]) * np.sin(q[0]) - a
        return k * width * np.logaddexp(0.0, u / width)

    def f(x, y, q):
        w = wall(y, q)
        t = (y[10] - q[1]) * np.sin(q[0]) - (y[11] - q[2]) * np.cos(q[0])  # along the wall
        out = np.vstack([_rod(y[0:6], p, 1.0, 1.0), _rod(y[6:12], p, -1.0, r), w, w * t])
        out[8] += w * np.cos(y[6] - q[0])  # dN-/ds: wall force along -(cos phi, sin phi)
        out[9] += w * np.sin(q[0] - y[6])  # dT-/ds
        return out

    def bc(ya, yb, q):
        return np.array([ya[0], ya[3], ya[4], ya[5], ya[6], ya[9], ya[10], ya[12], ya[13],
                         yb[0] - yb[6], yb[4] - yb[10], yb[5] - yb[11], yb[3] + yb[9],
                         yb[1] + yb[7] / r - yb[13],  # the seam carries the wall's moment
                         yb[0] - q[0], yb[4] - q[1], yb[5] - q[2]])  # fmt: skip

    q0 = np.array([state.phi, plus[4, -1], plus[5, -1]])
    sol = solve_bvp(f, bc, s, y_init, q0, tol=1e-5, max_nodes=60000)
    assert sol.status == 0, sol.message
    return sol.p[0], sol.y[12, -1], sol.y[2, -1] + sol.y[8, -1]


@pytest.mark.parametrize("key", [(3000.0, 10.0, 0.0), (3000.0, 1000.0, 0.05), (60.0, 100.0, 0.0)])
def test_agrees_with_interior_boundary_reference(corners, key):
    state = corners[key]
    assert state.kind == "segment"
    ref = _bvp_reference(state)
    assert state.phi == pytest.approx(ref.y[0, -1], abs=1e-6)  # target 1e-4 rad
    np.testing.assert_allclose(state.q, ref.p, rtol=1e-5, atol=1e-6)
    assert abs(ref.y[10, 0]) < 1e-7  # the paper's T+ + T- = 0 gives the closure x-(0) = 0


def test_point_contact_agrees_with_the_penalty_limit():
    state = contact_state(40.0, 100.0, 0.0)
    assert state.kind == "point"
    runs = [_penalty_reference(state, k) for k in (1e5, 2e5, 4e5)]
    for _, force, seam in runs:  # seam tension computed, not imposed: equals the wall force
        assert seam == pytest.approx(force, rel=5e-7)  # solve_bvp at tol 1e-5

    def aitken(v):
        d1, d2 = v[1] - v[0], v[2] - v[1]
        rho = d2 / d1
        assert 0.4 < rho < 0.8  # geometric convergence in k
        return v[2] + d2 * rho / (1 - rho)

    phi_inf = aitken([run[0] for run in runs])
    force_inf = aitken([run[1] for run in runs])
    assert abs(runs[-1][0] - state.phi) > 5e-5  # the raw penalty is visibly off ...
    assert phi_inf == pytest.approx(state.phi, abs=1e-5)  # ... its limit is not
    assert force_inf == pytest.approx(state.force, rel=2e-3)


def test_mesh_refinement_converges():
    phi = [contact_state(300.0, 10.0, 0.05, refine=ref).phi for ref in (1.0, 2.0, 4.0)]
    e1, e2 = abs(phi[0] - phi[2]), abs(phi[1] - phi[2])
    assert e1 < 1e-6
    assert e1 > 6 * e2


def test_phi_is_continuous_at_onset_and_contact_grows_from_zero():
    onset = contact_curve([500.0], 30.0, 0.05)[0].onset_p_star
    before, after, later = contact_curve(
        [onset * (1 - 1e-7), onset * (1 + 1e-7), onset * 1.01],
        30.0,
        0.05,
        direct=True,
        opening=False,
    )
    assert not before.in_contact and after.in_contact and later.in_contact
    assert after.phi == pytest.approx(before.phi, abs=1e-6)
    assert after.contact_force < 1e-4 * later.contact_force
    assert later.phi < later.free.phi  # contact holds the junction angle back


def test_no_contact_gives_back_the_free_solution():
    for ratio, seam in ((10.0, 0.25), (2.0, 0.0)):  # wide seam / too symmetric: never touch
        for c in contact_curve([10.0, 300.0, 1e4], ratio, seam):
            free = cross_section(c.p_star, ratio)
            assert not c.in_contact and c.onset_p_star is None
            assert (c.phi, c.w_eff, c.h_eff, c.stiffness) == (
                free.phi,
                free.w_eff,
                free.h_eff,
                free.stiffness,
            )
            assert c.contact_force == 0.0 and c.contact_length == 0.0


@pytest.mark.parametrize("key", [(3000.0, 10.0, 0.0), (3000.0, 1000.0, 0.05), (60.0, 100.0, 0.0)])
def test_complementarity_and_force_balance(corners, key):
    c = contact_section(*key)
    assert c.in_contact and c.penetration < 1e-8
    assert min(c.end_forces) > 0 and c.contact_force > 0 and c.contact_length > 0
    state = corners[key]
    plus, minus = state.sol.states[0], state.sol.states[1]
    # horizontal balance of the half section: mid-line tensions carry the pressure on H_eff
    assert plus[2, 0] + minus[2, 0] == pytest.approx(state.p_star * c.h_eff, rel=1e-6)
    # vertical balance: T+ + T- = 0 at the junction (seam tension along the seam only)
    assert abs(c.junction_t) < 1e-6 * state.p_star


def test_stiffness_with_contact_is_the_linear_torque_response(corners):
    from tubenet_cli.physics.contact.path import _solve_at

    state = corners[(60.0, 100.0, 0.0)]
    c = contact_section(60.0, 100.0, 0.0)
    dm = 1e-2
    own = [_solve_at(state, state.p_star, m).phi for m in (-dm, dm)]
    ref = [_bvp_reference(state, torque=m).y[0, -1] for m in (-dm, dm)]
    for lo, hi in (own, ref):
        assert c.stiffness == pytest.approx(2 * dm / (hi - lo), rel=1e-3)
    assert c.stiffness > c.free.stiffness  # contact stiffens the junction


def test_opening_torque_joins_the_free_torque_response():
    c = contact_section(300.0, 10.0, 0.0)
    assert c.opening_torque < 0 and c.opening_angle > 0
    # beyond the opening torque the section is free: the contact-free solver under the same
    # torque (collocation of .stiffness, no contact code) has the opened junction angle
    free_phi = torque_response(300.0, 10.0, c.opening_torque, steps=8)
    assert c.phi - c.opening_angle == pytest.approx(free_phi, abs=1e-6)

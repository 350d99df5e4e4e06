"""The chain under load against closed forms, statics and finite differences."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tubenet_cli.mechanics.equilibrium import (
    Chain,
    ConvergenceError,
    EquilibriumEquations,
    Loading,
    follow,
    linear_response,
    solve_path,
)
from tubenet_cli.mechanics.springs import SeamSprings


def _uniform(n=12, a=0.01, tau0=0.2, k=2e-3, masses=None):
    return Chain(np.full(n, a), SeamSprings.linear(np.full(n - 1, tau0), k), masses)


def _contact_springs(rest, k_c, k_f, opening):
    rest = np.asarray(rest, float)
    return SeamSprings(
        rest,
        np.full(rest.shape, k_c),
        np.full(rest.shape, k_f),
        np.full(rest.shape, opening),
        -np.sign(rest),
    )


def test_piecewise_spring_moment_is_continuous_and_energy_its_integral():
    s = _contact_springs([0.6], 5e-3, 1e-3, 0.1)
    kink = 0.6 - 0.1
    left, right = s.moment(np.array([kink + 1e-12])), s.moment(np.array([kink - 1e-12]))
    assert left[0] == pytest.approx(right[0], abs=1e-14)
    assert s.tangent(np.array([kink + 1e-3]))[0] == 5e-3  # still closed
    assert s.tangent(np.array([kink - 1e-3]))[0] == 1e-3  # opened
    assert s.tangent(np.array([0.9]))[0] == 5e-3  # closing further: contact stiffness
    for turn in (0.9, 0.55, 0.3, -0.2):
        h = 1e-6
        de = (s.energy(np.array([turn + h])) - s.energy(np.array([turn - h]))) / (2 * h)
        assert de == pytest.approx(s.moment(np.array([turn]))[0], rel=1e-7, abs=1e-12)


def _fd_check(chain, loading, z, force, gamma):
    eq = EquilibriumEquations(chain, loading)
    h = 1e-6
    grad_fd = np.array(
        [
            (eq.lagrangian(z + h * e, force, gamma) - eq.lagrangian(z - h * e, force, gamma))
            / (2 * h)
            for e in np.eye(z.size)
        ]
    )
    res = eq.residual(z, force, gamma)
    if eq.pull:  # the residual holds dL/dtheta and the constraint dL/dlam
        assert res == pytest.approx(grad_fd, rel=1e-6, abs=1e-9)
    else:
        assert res == pytest.approx(grad_fd, rel=1e-6, abs=1e-9)
    jac_fd = np.column_stack(
        [
            (eq.residual(z + h * e, force, gamma) - eq.residual(z - h * e, force, gamma)) / (2 * h)
            for e in np.eye(z.size)
        ]
    )
    jac = eq.jacobian(z, force, gamma)
    assert np.max(np.abs(jac - jac_fd)) <= 1e-6 * np.max(np.abs(jac))
    assert np.allclose(jac, jac.T)
    rhs = np.linspace(-1.0, 1.0, z.size)
    assert eq.solve(z, force, gamma, rhs) == pytest.approx(np.linalg.solve(jac, rhs), rel=1e-9)


@pytest.mark.parametrize("case", ["pull", "cantilever"])
def test_gradient_and_hessian_against_finite_differences(case):
    rng = np.random.default_rng(3)
    n = 7
    springs = _contact_springs(rng.uniform(0.1, 0.4, n - 1), 4e-3, 1e-3, 0.5)
    chain = Chain(rng.uniform(0.008, 0.012, n), springs, rng.uniform(1e-3, 3e-3, n))
    direction = (math.cos(-1.1), math.sin(-1.1)) if case == "cantilever" else (1.0, 0.0)
    loading = Loading(case, direction, (3.0, -9.0))
    theta = np.cumsum(rng.uniform(-0.3, 0.6, n))
    z = np.append(theta, 0.37) if case == "pull" else theta[1:]
    _fd_check(chain, loading, z, 0.8, 1.0)


def test_two_chord_chain_against_its_closed_form():
    """Pull on two chords a, b: K (tau0 - tau) = F a b sin(tau) / r, r^2 = a^2 + b^2 + 2ab cos tau."""
    a, b, tau0, k = 0.010, 0.016, 0.9, 2e-3
    chain = Chain(np.array([a, b]), SeamSprings.linear([tau0], k))
    taus = np.array([0.85, 0.6, 0.3, 0.05])
    r = np.sqrt(a * a + b * b + 2 * a * b * np.cos(taus))
    forces = k * (tau0 - taus) * r / (a * b * np.sin(taus))
    states = solve_path(chain, Loading("pull"), list(forces))
    for tau, span, state in zip(taus, r, states, strict=True):
        assert state.turns[0] == pytest.approx(tau, abs=1e-10)
        assert np.hypot(*state.vertices[-1]) == pytest.approx(span, rel=1e-12)
        assert abs(state.vertices[-1][1]) < 1e-15


def test_straight_chain_does_not_extend():
    chain = Chain(np.full(9, 0.01), SeamSprings.linear(np.zeros(8), 1e-3))
    for state in solve_path(chain, Loading("pull"), [0.0, 0.5, 50.0]):
        assert state.vertices[-1][0] == pytest.approx(0.09, rel=1e-14)
        assert np.max(np.abs(state.turns)) < 1e-14
    slope, _ = linear_response(chain, Loading("pull"), solve_path(chain, Loading("pull"), [0])[0])
    assert abs(slope) < 1e-14


def test_pull_is_symmetric():
    chain = Chain(
        np.array([0.01, 0.012, 0.009, 0.012, 0.01]),
        SeamSprings.linear([0.3, 0.5, 0.5, 0.3], [2e-3, 1e-3, 1e-3, 2e-3]),
    )
    for state in solve_path(chain, Loading("pull"), [0.0, 0.2, 2.0]):
        assert state.turns == pytest.approx(state.turns[::-1], abs=1e-12)
        x, y = state.vertices[:, 0], state.vertices[:, 1]
        assert x + x[::-1] == pytest.approx(np.full(x.size, x[-1]), abs=1e-14)
        assert y == pytest.approx(y[::-1], abs=1e-14)


@pytest.mark.parametrize("case", ["pull", "cantilever"])
def test_seam_moments_balance_the_end_load(case):
    """Statics, independent of the energy: M_k = (r_n - r_k) x f_tip at every seam."""
    chain = _uniform(n=10, tau0=0.25)
    angle = -1.2 if case == "cantilever" else 0.0
    loading = Loading(case, (math.cos(angle), math.sin(angle)))
    (state,) = solve_path(chain, loading, [0.4])
    f = 0.4 * np.array(loading.direction) + np.array([0.0, -state.lam])
    arm = state.vertices[-1] - state.vertices[1:-1]
    moments = arm[:, 0] * f[1] - arm[:, 1] * f[0]
    assert chain.springs.moment(state.turns) == pytest.approx(moments, rel=1e-9, abs=1e-15)


def test_slow_loading_work_equals_stored_energy():
    """Trapezoid work of F along the quasi-static path converges (h^2) to the stored energy."""
    chain = Chain(np.full(8, 0.01), _contact_springs(np.full(7, 0.35), 6e-3, 1.5e-3, 0.08), None)
    for loading in (Loading("pull"), Loading("cantilever", (0.0, -1.0))):
        errors = []
        for count in (201, 801):
            forces = np.linspace(0.0, 1.5, count)
            states = solve_path(chain, loading, list(forces))
            tips = np.array([s.vertices[-1] for s in states]) @ np.array(loading.direction)
            work = float(np.sum(0.5 * (forces[1:] + forces[:-1]) * np.diff(tips)))
            stored = states[-1].spring_energy - states[0].spring_energy
            errors.append(abs(work / stored - 1.0))
        assert chain.springs.opened(states[-1].turns).any()  # the path crosses the kink
        assert errors[1] < 1e-4
        assert errors[1] < errors[0] / 10  # 4x finer steps: ~16x smaller error


def test_contact_opens_at_the_predicted_angle():
    """Two chords, one touching seam: it opens when its turn has dropped by the opening turn."""
    a, b, tau0, k_c, k_f, d_o = 0.012, 0.012, 0.8, 8e-3, 2e-3, 0.15
    chain = Chain(np.array([a, b]), _contact_springs([tau0], k_c, k_f, d_o))
    tau_open = tau0 - d_o
    r = math.sqrt(a * a + b * b + 2 * a * b * math.cos(tau_open))
    f_open = k_c * d_o * r / (a * b * math.sin(tau_open))
    below, at, above = solve_path(chain, Loading("pull"), [0.999 * f_open, f_open, 1.5 * f_open])
    assert not chain.springs.opened(below.turns).any()
    assert at.turns[0] == pytest.approx(tau_open, abs=1e-9)
    assert chain.springs.opened(above.turns).all()
    # beyond the kink: k_c d_o + k_f (d - d_o) = F a b sin(tau) / r
    tau = above.turns[0]
    r = math.sqrt(a * a + b * b + 2 * a * b * math.cos(tau))
    moment = k_c * d_o + k_f * (tau0 - tau - d_o)
    assert moment == pytest.approx(1.5 * f_open * a * b * math.sin(tau) / r, rel=1e-10)
    stiff = Chain(np.array([a, b]), SeamSprings.linear([tau0], k_c))
    (linear,) = solve_path(stiff, Loading("pull"), [1.5 * f_open])
    assert above.turns[0] < linear.turns[0]  # softer once open


def test_self_weight_and_follow_back():
    chain = _uniform(n=10, masses=np.full(10, 2e-3))
    loading = Loading("cantilever", (0.0, -1.0), (0.0, -9.81))
    base, loaded = solve_path(chain, loading, [0.0, 0.3])
    assert base.gravity_energy < 0 and base.spring_energy > 0
    back = follow(chain, loading, loaded, 0.0)
    assert back.theta == pytest.approx(base.theta, abs=1e-9)
    # weight of the chord masses alone equals a statics check at the clamp seam 1
    f = np.array([0.0, -9.81])
    m = 2e-3
    centres = 0.5 * (base.vertices[1:] + base.vertices[:-1])
    arms = centres[1:] - base.vertices[1]
    moment = float(np.sum(m * (arms[:, 0] * f[1] - arms[:, 1] * f[0])))
    assert chain.springs.moment(base.turns)[0] == pytest.approx(moment, rel=1e-9)


def test_unloaded_pull_solve_handles_the_free_rotation():
    """With no load the spring block is singular (rigid rotation); the KKT system is not."""
    chain = _uniform(n=9, tau0=0.3)
    eq = EquilibriumEquations(chain, Loading("pull"))
    theta = np.cumsum(np.full(9, 0.3)) - 1.0
    z = np.append(theta, 0.0)
    rhs = np.linspace(1.0, -2.0, z.size)
    jac = eq.jacobian(z, 0.0, 0.0)
    assert abs(np.linalg.det(jac[:-1, :-1])) < 1e-12 * np.linalg.norm(jac) ** 9
    assert eq.solve(z, 0.0, 0.0, rhs) == pytest.approx(np.linalg.solve(jac, rhs), rel=1e-9)


@settings(max_examples=25, deadline=None)
@given(
    n=st.integers(2, 9),
    seed=st.integers(0, 10_000),
    force=st.floats(0.0, 3.0),
    angle=st.floats(-math.pi, math.pi),
)
def test_random_chains_satisfy_statics(n, seed, force, angle):
    """Any chain, any load: every seam moment equals the moment of the end load about it."""
    rng = np.random.default_rng(seed)
    chain = Chain(
        rng.uniform(0.005, 0.02, n),
        SeamSprings.linear(rng.uniform(-0.6, 0.6, n - 1), rng.uniform(5e-4, 5e-3, n - 1)),
    )
    for loading in (Loading("pull"), Loading("cantilever", (math.cos(angle), math.sin(angle)))):
        try:
            (state,) = solve_path(chain, loading, [force])
        except ConvergenceError:  # e.g. a pulled chain whose ends meet at rest
            continue
        f = force * np.array(loading.direction) + np.array([0.0, -state.lam])
        arm = state.vertices[-1] - state.vertices[1:-1]
        moments = arm[:, 0] * f[1] - arm[:, 1] * f[0]
        assert chain.springs.moment(state.turns) == pytest.approx(moments, rel=1e-8, abs=1e-12)
        if loading.case == "pull":
            assert abs(state.vertices[-1][1]) <= 1e-12 * chain.chords.sum()


def test_kept_cos_and_sin_are_those_of_the_angles_asked():
    """``_trig`` keeps the last two angles' cos and sin: alternating between angles (a
    line search's trial and its start), each answer is that of the angles asked."""
    system = EquilibriumEquations(_uniform(n=6), Loading("cantilever"))
    a = np.linspace(0.0, 1.0, 6)
    b, c = a + 1e-3, a - 2e-3
    for theta in (a, b, a, b, c, a, c, b):
        cos, sin = system._trig(theta.copy())
        assert np.array_equal(cos, np.cos(theta)) and np.array_equal(sin, np.sin(theta))
    system = EquilibriumEquations(_uniform(n=6), Loading("cantilever"))
    kept = system._trig(a)[0]
    nudged = a.copy()
    nudged[3] = np.nextafter(nudged[3], 2.0)  # one bit apart: not the same angles
    assert system._trig(nudged)[0] is not kept  # computed afresh, not taken
    assert system._trig(a)[0] is kept  # and a's still kept

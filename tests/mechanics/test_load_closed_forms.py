"""Loads: the stroke force and the load-path tangents against closed forms and differences."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from tests.factories import MM, NYLON_160, PET_100, make_design, make_tubes
from tubenet_cli.mechanics import LoadError, load_network
from tubenet_cli.mechanics.chain_equations import EquilibriumEquations
from tubenet_cli.mechanics.equilibrium import Chain, Loading, solve_path
from tubenet_cli.mechanics.network_load import _stroke_force
from tubenet_cli.mechanics.springs import SeamSprings
from tubenet_cli.notices import describe

A, B, TAU0, K_C, K_F = 0.012, 0.009, 1.2, 8e-3, 1e-3


def _two_chords(d_o: float) -> Chain:
    springs = SeamSprings(*(np.array([v]) for v in (TAU0, K_C, K_F, d_o, -1.0)))
    return Chain(np.array([A, B]), springs)


def _force_for_span(span: float, d_o: float) -> float:
    """Closed form: the turn with r(tau) = span, then F = M(tau) r / (a b sin tau)."""
    tau = math.acos((span**2 - A * A - B * B) / (2 * A * B))
    d = TAU0 - tau
    moment = K_C * d if d <= d_o else K_C * d_o + K_F * (d - d_o)
    return moment * span / (A * B * math.sin(tau))


# before the kink (at 0.9), past it; a kink near rest (1.15) makes Newton overshoot, so
# the bracketing step is used too
@pytest.mark.parametrize(("turn", "d_o"), [(1.05, 0.3), (0.7, 0.3), (0.3, 0.3), (0.8, 0.05)])
def test_stroke_force_is_the_two_chord_closed_form(turn, d_o):
    """The force whose span reaches a target, before and after the seam opens (F(span) kinks)."""
    chain, pull = _two_chords(d_o), Loading("pull")
    (base,) = solve_path(chain, pull, [0.0])
    target = math.sqrt(A * A + B * B + 2 * A * B * math.cos(turn))
    force = _stroke_force(chain, pull, base, target)
    assert force == pytest.approx(_force_for_span(target, d_o), rel=1e-12)


@pytest.mark.parametrize("case", ["pull", "cantilever"])
def test_path_tangents_are_the_derivatives_of_the_residual(case):
    """dR/dF and dR/dgamma (the continuation tangents) against central differences."""
    rng = np.random.default_rng(5)
    n = 6
    springs = SeamSprings.linear(rng.uniform(0.1, 0.5, n - 1), 3e-3)
    chain = Chain(rng.uniform(0.008, 0.012, n), springs, rng.uniform(1e-3, 3e-3, n))
    direction = (math.cos(-0.7), math.sin(-0.7)) if case == "cantilever" else (1.0, 0.0)
    eqs = EquilibriumEquations(chain, Loading(case, direction, (2.0, -9.0)))
    theta = np.cumsum(rng.uniform(-0.3, 0.6, n))
    z = np.append(theta, 0.3) if case == "pull" else theta[1:]
    h = 1e-6
    d_force = (eqs.residual(z, 0.5 + h, 0.7) - eqs.residual(z, 0.5 - h, 0.7)) / (2 * h)
    d_gamma = (eqs.residual(z, 0.5, 0.7 + h) - eqs.residual(z, 0.5, 0.7 - h)) / (2 * h)
    assert eqs.d_force(z) == pytest.approx(d_force, rel=1e-7, abs=1e-12)
    assert eqs.d_gamma(z) == pytest.approx(d_gamma, rel=1e-7, abs=1e-12)
    assert np.max(np.abs(eqs.d_gamma(z))) > 1e-4  # the gravity term is really there


def _curled(recto=NYLON_160, verso=NYLON_160, patch=PET_100):
    tubes = make_tubes(
        [12 * MM] * 3,
        recto=recto,
        verso=verso,
        patch_faces=["verso", None, "verso"],
        patch_b=10e-3,
        patch_material=patch,
    )
    return make_design(tubes=tubes, recto=recto, verso=verso)


def test_self_weight_names_every_missing_density_once():
    """One problem per missing key: both sheets, and the patch once for all its tubes."""
    with pytest.raises(LoadError) as caught:
        load_network(_curled(), 20e3, "cantilever", [0.0], self_weight=True)
    paths = [path for path, _ in caught.value.problems]
    assert paths == ["sheets.recto", "sheets.verso", "patches"]
    assert str(caught.value).startswith("self-weight needs the areal densities: sheets.recto: ")
    assert "; sheets.verso: " in str(caught.value) and "; patches: " in str(caught.value)
    heavy = replace(NYLON_160, areal_density=0.185)
    with pytest.raises(LoadError) as caught:
        load_network(_curled(heavy, heavy), 20e3, "cantilever", [0.0], self_weight=True)
    assert caught.value.problems == (
        ("patches", "no areal density for the 'pet-100' patch: give `areal_density`"),
    )
    assert str(caught.value) == (
        "self-weight needs the areal densities: patches: no areal density for the "
        "'pet-100' patch: give `areal_density`"
    )
    # the patch's density counts over W - 2 margin (3 tubes, two of them patched)
    ok = load_network(
        _curled(heavy, heavy, replace(PET_100, areal_density=0.139)),
        20e3,
        "cantilever",
        [0.0],
        self_weight=True,
    )
    tube = _curled().network.tubes[0]
    patch_width = tube.width - 2 * tube.patch.margin
    expected = 0.15 * (3 * 12 * MM * 2 * 0.185 + 2 * patch_width * 0.139)
    assert ok.mass == pytest.approx(expected, rel=1e-12)
    note = f"self-weight: {expected * 1e3:.4g} g under gravity at -90 deg in the load frame"
    assert note in [describe(n) for n in ok.notes]


@pytest.mark.parametrize("n", [2, 3, 6])
def test_unloaded_pull_solve_of_short_chains_is_the_dense_solve(n):
    """The free-rotation (KKT) solve against numpy's dense solve, down to two chords."""
    chain = Chain(np.full(n, 0.01), SeamSprings.linear(np.full(n - 1, 0.4), 2e-3))
    eqs = EquilibriumEquations(chain, Loading("pull"))
    z = np.append(np.cumsum(np.full(n, 0.4)) - 0.3, 0.0)
    rhs = np.linspace(1.0, -2.0, z.size)
    dense = np.linalg.solve(eqs.jacobian(z, 0.0, 0.0), rhs)
    assert eqs.solve(z, 0.0, 0.0, rhs) == pytest.approx(dense, rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("case", ["pull", "cantilever"])
def test_loaded_solve_is_the_o_n_path_and_agrees_with_the_dense_solve(case, monkeypatch):
    """The banded (and Schur-bordered) solve answers by itself: no dense fallback needed."""
    rng = np.random.default_rng(8)
    n = 9
    chain = Chain(
        rng.uniform(0.008, 0.012, n),
        SeamSprings.linear(rng.uniform(0.1, 0.5, n - 1), rng.uniform(1e-3, 4e-3, n - 1)),
        rng.uniform(1e-3, 3e-3, n),
    )
    direction = (math.cos(-0.9), math.sin(-0.9)) if case == "cantilever" else (1.0, 0.0)
    eqs = EquilibriumEquations(chain, Loading(case, direction, (0.0, -9.8)))
    theta = np.cumsum(rng.uniform(-0.2, 0.5, n))
    z = np.append(theta, 0.2) if case == "pull" else theta[1:]
    rhs = np.linspace(-1.0, 2.0, z.size)
    dense = np.linalg.solve(eqs.jacobian(z, 0.7, 1.0), rhs)

    def no_dense(*args, **kwargs):
        raise AssertionError("the dense fallback was used")

    monkeypatch.setattr(np.linalg, "solve", no_dense)
    assert eqs.solve(z, 0.7, 1.0, rhs) == pytest.approx(dense, rel=1e-10, abs=1e-13)


def test_a_singular_spring_block_falls_back_to_the_dense_solve():
    """Pull, both chords at tan(theta) = F / lam: the load terms vanish, the tridiagonal
    block k [[1, -1], [-1, 1]] is singular, the bordered (KKT) matrix is not."""
    chain = Chain(np.array([0.01, 0.012]), SeamSprings.linear([0.3], 2e-3))
    eqs = EquilibriumEquations(chain, Loading("pull"))
    force, lam = 0.5, 0.8
    theta = math.atan2(force, lam)
    z = np.array([theta, theta, lam])
    jac = eqs.jacobian(z, force, 0.0)
    assert abs(np.linalg.det(jac[:2, :2])) < 1e-18 and abs(np.linalg.det(jac)) > 1e-12
    rhs = np.array([1.0, -0.5, 0.25])
    assert eqs.solve(z, force, 0.0, rhs) == pytest.approx(np.linalg.solve(jac, rhs), rel=1e-12)


def test_gravity_energy_is_the_weight_of_the_chord_midpoints():
    """-sum m_i G . c_i with c_i the chord midpoints, for gravity with both components."""
    masses = np.array([2e-3, 1e-3, 3e-3, 2e-3])
    chain = Chain(np.full(4, 0.01), SeamSprings.linear(np.full(3, 0.3), 2e-3), masses)
    gravity = np.array([4.0, -8.0])
    (state,) = solve_path(chain, Loading("cantilever", (0.0, -1.0), tuple(gravity)), [0.1])
    centres = 0.5 * (state.vertices[1:] + state.vertices[:-1])
    assert state.gravity_energy == pytest.approx(-float(np.sum(masses * (centres @ gravity))))
    assert abs(state.gravity_energy) > 1e-5


@pytest.mark.parametrize("angle", [-0.785, 1.571])
def test_one_continuation_lands_where_small_loading_steps_do(angle):
    """The equilibrium at F reached in one call is the one on the quasi-static path (200
    small load steps): the predicted tangent keeps the path on its branch (a curled chain
    under a sideways load has other equilibria that a plain Newton from rest can reach)."""
    chain = Chain(np.full(12, 0.01), SeamSprings.linear(np.full(11, 0.5), 2e-3))
    loading = Loading("cantilever", (math.cos(angle), math.sin(angle)))
    steps = solve_path(chain, loading, list(np.linspace(0.0, 0.3, 201)))[-1]
    (direct,) = solve_path(chain, loading, [0.3])
    assert direct.theta == pytest.approx(steps.theta, abs=1e-9)


def test_unloading_in_several_steps_ends_at_the_asked_force():
    """follow() down from 0.3 N to 0.1 or 0.2 N (rotations large enough to need several
    limited steps) gives the state solve_path reaches there, with the force asked for."""
    from tubenet_cli.mechanics.equilibrium import follow

    chain = Chain(np.full(12, 0.01), SeamSprings.linear(np.full(11, 0.5), 2e-3))
    loading = Loading("cantilever", (math.cos(-0.785), math.sin(-0.785)))
    for force in (0.1, 0.2):
        low, high = solve_path(chain, loading, [force, 0.3])
        assert np.max(np.abs(high.theta - low.theta)) > 0.4  # more than one step of 0.2 rad
        back = follow(chain, loading, high, force)
        assert back.force == force
        assert back.theta == pytest.approx(low.theta, abs=1e-9)

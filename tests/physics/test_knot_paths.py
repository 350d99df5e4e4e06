"""The shortcuts of a dense sweep's knots and plans (issue 24, radii5), against the full path.

``collocation.newton(torque_tangent=False)`` (the knots' solves), ``same_layers`` (a run
of P* on one mesh) and ``SweepProfiles._around``'s kept run: each gives the bits of the
path it shortens.
"""

import math

import numpy as np
import pytest

from tubenet_cli.physics.rods import collocation
from tubenet_cli.physics.rods.collocation import (
    _levels,
    layer_sizes,
    make_mesh,
    newton,
    same_layers,
)
from tubenet_cli.physics.rods.continuation import continue_to
from tubenet_cli.physics.rods.warm import SweepProfiles, p_star_key


@pytest.mark.parametrize("ratio", [4.0, 25.0])
def test_newton_without_the_torque_tangent_gives_the_same_bits(ratio):
    """The state and dy/dln P* of a solve without the torque tangent are those of one with
    it, bit for bit, and its dy/dM*, solved when read, too (a knot's start: the states of
    a solution 2 % below, as a sweep's knots start near theirs)."""
    (start,) = continue_to([40.0], ratio)
    key = 40.8
    s = make_mesh(key, ratio).s
    if not collocation.same_mesh(s, start.s):
        pytest.skip("another mesh at the target")
    kwargs = {"tol": 1e-11, "quadratic_tol": 1e-11}
    full = newton(s, start.y, key, ratio, **kwargs)
    short = newton(s, start.y, key, ratio, torque_tangent=False, **kwargs)
    assert full.iterations == short.iterations >= 2
    assert np.array_equal(full.y, short.y)
    assert np.array_equal(full.dy_dlogp, short.dy_dlogp)
    assert short._torque is None  # not solved yet
    assert np.array_equal(full.dy_dtorque, short.dy_dtorque)
    assert short._before is None  # dropped once solved
    assert repr(full) == repr(short)
    # the torque tangent is a tangent: the equations with M* = 1e-6 are solved by
    # y + 1e-6 dy/dM* to second order
    moved = short.y + 1e-6 * short.dy_dtorque
    res, _ = collocation.residual(s, moved, key, ratio, torque=1e-6)
    base, _ = collocation.residual(s, short.y, key, ratio, torque=1e-6)
    assert np.abs(res).max() < 1e-3 * np.abs(base).max()


def test_same_layers_agrees_with_the_layer_sizes_of_every_p_star_between():
    rng = np.random.default_rng(7)
    said = 0
    for ratio in (4.0, 12.0, 25.0, 100.0):
        for _ in range(400):
            low = math.exp(rng.uniform(-3.0, 7.0))
            high = low * math.exp(rng.uniform(0.0, 0.05))
            if same_layers(low, high, ratio):
                said += 1
                between = np.geomspace(low, high, 9)
                assert all(layer_sizes(float(p), ratio) == layer_sizes(low, ratio) for p in between)
    assert said > 800


def test_same_layers_refuses_a_run_across_or_at_a_quarter_octave():
    ratio = 25.0
    # the stiff layer sqrt(pi/P*) is 2^(-L/4) at P* = pi 2^(L/2): a run across one
    edge = math.pi * 2.0**2.5
    assert layer_sizes(edge * 0.99, ratio) != layer_sizes(edge * 1.01, ratio)
    assert not same_layers(edge * 0.99, edge * 1.01, ratio)
    # ends within the margin of it, on either side (round-off could move a P* across)
    level = _levels(edge, ratio)[1]
    assert abs(level - round(level)) < 1e-12
    assert not same_layers(edge * (1 - 1e-12), edge * 0.999999999999, ratio)
    assert not same_layers(edge, edge * 1.001, ratio)
    assert same_layers(edge * 1.0001, edge * 1.001, ratio)
    assert not same_layers(0.0, 1.0, ratio) and not same_layers(2.0, 1.0, ratio)


@pytest.mark.parametrize("ratio", [23.0, 6.0])  # r of no other test: its knots kept
def test_the_kept_run_answers_as_the_p_stars_own_mesh(ratio):
    """Every P* of a dense run (crossing changes of mesh and intervals, some asked twice,
    one out of order) gets from the kept run what its own mesh gives (the very stencil
    object, or None) and the counters of a sweep asked without the run."""
    p_stars = [p_star_key(float(p)) for p in np.geomspace(30.0, 48.0, 300)]
    p_stars[150:150] = [p_stars[149], p_stars[120], p_stars[151]]
    kept, plain = SweepProfiles(ratio), SweepProfiles(ratio)
    for key in p_stars:
        got = kept.plan_key(key)
        m = math.floor(math.log(key) / kept.spacing)
        s = make_mesh(key, ratio).s
        assert kept._stencil(m, s) is (None if got is None else got[1])
        if got is not None:
            assert got[0] == m and collocation.same_mesh(got[2], s)
        plain._run = None  # the path without the kept run
        want = plain.plan_key(key)
        assert (got is None) == (want is None)
        if got is not None and want is not None:
            assert np.array_equal(got[1].coefficients, want[1].coefficients)
    sizes = [layer_sizes(key, ratio) for key in p_stars]
    assert any(a != b for a, b in zip(sizes, sizes[1:], strict=False))  # crossed a change
    assert (kept.interpolated, kept.direct) == (plain.interpolated, plain.direct)
    assert kept.interpolated > 250


@pytest.mark.parametrize("repeat", [False, True])
def test_reaches_of_a_batch_are_each_requests_own(repeat):
    """``roll_up._reaches`` (the rows stacked once, worked on in place) gives every request
    the bits of ``_shape_reach`` on its own rows, with the made rows left as they were:
    each row asked once in order (the rows stacked are the rows found), or some asked
    twice and out of order (gathered); sizes of one group and of two."""
    from tubenet_cli.mechanics.roll_up import _reaches, _shape_reach

    rng = np.random.default_rng(3)
    made = [rng.normal(size=(k, 4, n)) for k, n in ((3, 40), (1, 64), (5, 40), (2, 64), (2, 50))]
    for rows in made:
        rows[:, :2] += np.linspace(0.0, 0.5, rows.shape[-1])  # x = u + s*
    kept = [rows.copy() for rows in made]
    asked = [(g, p) for g, rows in enumerate(made) for p in range(len(rows))]
    if repeat:
        asked = asked[::-1] + asked[2:5]
    requests = np.array(
        [(g, p, 0.02 + 0.001 * i, 0.03, 0.025 + 0.0005 * i) for i, (g, p) in enumerate(asked)]
    )
    got = _reaches(made, requests)
    for (g, p, w_eff, width, used), value in zip(requests, got, strict=True):
        rows = made[int(g)][int(p)]
        assert value == _shape_reach(rows[:2], rows[2:], w_eff, width, 0.5 * used)
    assert all(np.array_equal(a, b) for a, b in zip(made, kept, strict=True))


@pytest.mark.parametrize("ratio", [2.0, 30.0])
def test_a_curve_without_its_stiffness_has_the_other_figures_bit_for_bit(ratio):
    """``section_curve(stiffness=False)`` (``tubenet section`` without ``--stiffness`` or
    ``--contact``) solves one right-hand side fewer per LU: its every other figure is the
    full curve's, bit for bit, through the mesh changes of 1e-3 -> 1e4; its stiffness is
    NaN, not a number made up."""
    from tubenet_cli.physics import section_curve

    grid = np.geomspace(1e-3, 1e4, 60)
    full = section_curve(grid, ratio, margin=False)
    short = section_curve(grid, ratio, margin=False, stiffness=False)
    assert len({c.nodes for c in full}) > 5  # the path crosses meshes
    for a, b in zip(full, short, strict=True):
        assert math.isnan(b.stiffness) and math.isfinite(a.stiffness) and a.stiffness > 0
        for name in ("phi", "w_eff", "h_eff", "kappa0", "residual", "nodes", "steps",
                     "newton_iterations"):  # fmt: skip
            assert getattr(a, name) == getattr(b, name), name


def test_a_path_without_the_torque_tangent_still_answers_it_when_read():
    """``continue_each(torque_tangent=False)``: dy/dM* solved when first read is the one
    of the full path (its stiffness the same number)."""
    from tubenet_cli.physics.rods.continuation import continue_each

    grid = [0.5, 5.0, 50.0]
    full = dict(continue_each(grid, 8.0))
    short = dict(continue_each(grid, 8.0, torque_tangent=False))
    for k in full:
        assert short[k].newton._torque is None
        assert np.array_equal(full[k].newton.dy_dtorque, short[k].newton.dy_dtorque)

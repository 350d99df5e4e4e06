"""A dense sweep's profiles interpolated between knots (``warm.SweepProfiles``).

Checked against the direct solve at every P* of a sweep (each continued from the last,
as a sweep's drawn sheets were made, then polished by Newton to round-off: the direct
solve alone stops ~1e-11 short of the discrete solution) and, independently of any
solve, by the residual of the collocation equations at the interpolated states; the
run-time check (a second stencil) against knots too far apart for the bar.
"""

import dataclasses
import math

import numpy as np
import pytest

from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods import warm
from tubenet_cli.physics.rods.collocation import NewtonFailure, make_mesh, newton, residual
from tubenet_cli.physics.rods.warm import SweepProfiles, WarmSolver, p_star_key

BAR = 1e-12
"""Scaled state error allowed (all twelve states; the drawn x, y: a tenth of it). The
JSON's bar is 1e-9 relative; its forces near first contact move ~100x the radii, which
move as the drawn x, y: 1e-13 of those keeps them 1e-11 (the cubic Hermite between two
knots, the interpolant to session 8, is 2e-12 in x, y at 1/128 and 3e-11 overall)."""

NAMES = (  # SectionProfile's fields in the order of the states (equations.TH_P ... Y_M)
    "theta_plus kappa_plus n_plus t_plus x_plus y_plus "
    "theta_minus kappa_minus n_minus t_minus x_minus y_minus"
).split()


def _states(profile):
    y = np.array([getattr(profile, n) for n in NAMES])
    y[eq.X_P] -= profile.s  # back to the internal u = x - s*
    y[eq.X_M] -= profile.s
    return y


def _exact(solver: WarmSolver, key: float) -> np.ndarray | None:
    """The discrete solution at P* = ``key`` to round-off (the direct solve polished)."""
    (sol,) = solver.solutions([key])
    try:
        return newton(sol.s, sol.y, key, solver.ratio, tol=1e-13, quadratic_tol=1e-13).y
    except NewtonFailure:
        return None


def _errors(profile, exact: np.ndarray) -> tuple[float, float]:
    """(largest scaled error of the twelve states, of the drawn x and y alone)."""
    error = np.abs(_states(profile) - exact) / (1 + np.abs(exact).max(axis=1, keepdims=True))
    shape = [eq.X_P, eq.X_M, eq.Y_P, eq.Y_M]
    return float(error.max()), float(error[shape].max())


def test_interpolated_profiles_are_the_direct_ones_and_solve_the_equations():
    ratio = 25.0
    p_stars = np.geomspace(30.0, 45.0, 400)  # crosses changes of mesh (one-sided stencils)
    direct, sweep = WarmSolver(ratio), SweepProfiles(ratio)
    worst = shape_worst = 0.0
    compared = 0
    for p in p_stars:
        a, b = direct.profile(p), sweep.profile(p)
        assert np.array_equal(a.s, b.s)  # the direct solve's mesh
        key = p_star_key(p)
        own = float(np.max(np.abs(residual(b.s, _states(b), key, ratio)[0])))
        assert own < 1e-10  # the direct solves' own: up to 1.1e-11 here (Newton stops at 1e-5)
        exact = _exact(direct, key)
        if exact is not None:
            every, drawn = _errors(b, exact)
            worst, shape_worst = max(worst, every), max(shape_worst, drawn)
            compared += 1
    assert compared >= 350
    assert sweep.interpolated >= 390 and sweep.direct <= 10
    assert sweep.stepped >= 5  # knots from those below, by one Newton solve
    assert shape_worst < 0.1 * BAR and worst < BAR


@pytest.mark.parametrize("ratio", [4.0, 100.0])
def test_interpolated_profiles_over_a_wide_range_of_p_star(ratio):
    """P* 2 -> 400 (every kind of mesh change), other r: within the bar everywhere."""
    direct, sweep = WarmSolver(ratio), SweepProfiles(ratio)
    worst = shape_worst = 0.0
    for p in np.geomspace(2.0, 400.0, 300):
        profile = sweep.profile(p)
        exact = _exact(direct, p_star_key(p))
        if exact is not None and sweep.interpolated and profile is not direct.profile(p):
            every, drawn = _errors(profile, exact)
            worst, shape_worst = max(worst, every), max(shape_worst, drawn)
    assert sweep.interpolated >= 290
    assert shape_worst < 0.1 * BAR and worst < BAR


def test_knots_too_far_apart_are_caught_by_the_check():
    """At 1/12 of ln P* between knots the polynomial misses the bar in places: the second
    stencil sees it (the run-time check), and those intervals are solved directly; what
    is still interpolated is within the bar. Without the check it is not."""
    ratio = 25.0
    direct, coarse = WarmSolver(ratio), SweepProfiles(ratio, spacing=1 / 12)
    unchecked = SweepProfiles(ratio, spacing=1 / 12)
    missed = interpolated = 0
    for p in np.geomspace(4.0, 300.0, 120):
        key = p_star_key(p)
        exact = _exact(direct, key)
        if exact is None:
            continue
        around = coarse._around(key)
        if around is not None:
            assert _errors(coarse.profile(key), exact)[0] < BAR
            interpolated += 1
        m = math.floor(math.log(key) / unchecked.spacing)
        s = make_mesh(key, ratio).s
        on = [j for j in range(-1, 3) if np.array_equal(unchecked._mesh(m + j), s)]
        if len(on) == 4:  # the centred stencil, unchecked
            stencil = warm.Stencil(
                m,
                [unchecked._knot(m + j) for j in range(-1, 3)],
                s,
                unchecked._key(m),
                math.log(unchecked._key(m + 1) / unchecked._key(m)),
            )
            y = stencil.states([stencil.z(key)])[0]
            error = np.abs(y - exact) / (1 + np.abs(exact).max(axis=1, keepdims=True))
            if error.max() > BAR:
                assert around is None  # caught by the check
                missed += 1
    assert interpolated >= 5 and coarse.direct >= 50
    assert missed >= 2


def test_without_a_second_stencil_or_past_the_check_a_p_star_is_solved_directly(monkeypatch):
    ratio = 25.0
    p = 35.0
    monkeypatch.setattr(warm, "CHECK_TOL", 0.0)  # no two polynomials agree to the bit
    sweep = SweepProfiles(ratio)
    assert sweep.profile(p) is sweep.solver.profile(p)  # the direct one, kept by the solver
    assert sweep.direct == 1 and sweep.interpolated == 0
    monkeypatch.setattr(warm, "CHECK_TOL", 1e-12)
    monkeypatch.setattr(warm, "_STENCILS", warm._STENCILS[:1])  # one stencil: no check
    alone = SweepProfiles(ratio)
    assert alone.shape(p) is None and alone.direct == 1


def test_a_profile_depends_on_its_p_star_alone():
    """Asked in another order, from another instance: the same bits (the knots are fixed)."""
    p_stars = list(np.geomspace(60.0, 62.0, 40))
    up, down = SweepProfiles(10.0), SweepProfiles(10.0)
    first = [up.profile(p) for p in p_stars]
    second = [down.profile(p) for p in p_stars[::-1]][::-1]
    for a, b in zip(first, second, strict=True):
        for field in dataclasses.fields(a):
            assert np.array_equal(getattr(a, field.name), getattr(b, field.name))
    assert up.interpolated == len(p_stars)


def test_a_p_star_past_a_change_of_mesh_is_interpolated_on_its_own_side():
    """In the interval where the mesh changes, each P* has the knots of its own mesh
    (a stencil of knots on one side, reaching into the interval), not the direct solve."""
    ratio, sweep = 25.0, SweepProfiles(25.0)
    p_stars = np.geomspace(30.0, 45.0, 400)
    meshes = [make_mesh(p_star_key(p), ratio).s for p in p_stars]
    change = next(k for k in range(1, len(meshes)) if meshes[k] is not meshes[k - 1])
    direct = WarmSolver(ratio)
    for p in (p_stars[change - 1], p_stars[change]):
        key = p_star_key(p)
        _, stencil, s = sweep._around(key)
        assert all(np.array_equal(k.s, s) for k in stencil.knots)
        assert _errors(sweep.profile(key), _exact(direct, key))[0] < BAR
    assert sweep.direct == 0


def test_knots_solved_from_those_below_are_the_warm_solvers_to_round_off():
    """A knot stepped from those below (their polynomial's start, Newton to
    ``KNOT_TOL``) against the same knot continued by the warm solver and polished: the
    discrete solution both times."""
    ratio = 26.0  # an r of its own: knots not solved before in the process
    stepped = SweepProfiles(ratio)
    for p in np.geomspace(31.0, 33.0, 60):
        stepped.profile(p)
    assert stepped.stepped >= 3
    alone = SweepProfiles(ratio)
    alone.solver = WarmSolver(ratio)  # its own: not the knots kept by the process-wide one
    compared = 0
    for m, knot in stepped._knots.items():
        if m - 2 not in stepped._knots:
            continue  # from the warm solver itself
        alone._knots.clear()  # no knots below: from the warm solver
        other = alone._knot(m)
        assert other.p_star == knot.p_star and other.s is knot.s
        assert np.max(np.abs(other.y - knot.y)) < 1e-12 * (1 + np.max(np.abs(knot.y)))
        compared += 1
    assert compared >= 3 and alone.stepped == 0


def test_an_outline_is_the_profiles_x_and_y_to_the_bit():
    sweep = SweepProfiles(25.0)
    for p in np.geomspace(30.0, 45.0, 80):
        full, outline = sweep.profile(p), sweep.outline(p)
        for name in ("x_plus", "y_plus", "x_minus", "y_minus"):
            assert np.array_equal(getattr(full, name), getattr(outline, name))


def test_a_profile_does_not_depend_on_the_mesh_cache():
    """The knots' mesh forgotten by ``make_mesh``'s cache (another solve in the process
    used many meshes) and made again as another object: still interpolated, the same
    bits (the mesh was told apart by identity: a direct solve, 1e-10 away)."""
    from tubenet_cli.physics.rods import collocation

    p_stars = list(np.geomspace(80.0, 81.0, 6))
    kept, forgotten = SweepProfiles(12.0), SweepProfiles(12.0)
    first = [kept.profile(p) for p in p_stars]
    forgotten.profile(p_stars[0])  # its knots solved, their mesh in the cache
    collocation._mesh.cache_clear()
    assert (
        make_mesh(p_star_key(p_stars[1]), 12.0).s
        is not forgotten._around(p_star_key(p_stars[1]))[1].knots[0].s
    )
    second = [forgotten.profile(p) for p in p_stars]
    for a, b in zip(first, second, strict=True):
        for field in dataclasses.fields(a):
            assert np.array_equal(getattr(a, field.name), getattr(b, field.name))
    assert forgotten.interpolated == kept.interpolated + 2  # the first profile and the probe
    assert forgotten.direct == kept.direct

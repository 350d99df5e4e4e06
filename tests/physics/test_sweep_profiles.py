"""A dense sweep's profiles interpolated between knots (``warm.SweepProfiles``).

Checked against the direct solve at every P* of a sweep (each continued from the last,
as a sweep's drawn sheets were made) and, independently of any solve, by the residual of
the collocation equations at the interpolated states.
"""

import dataclasses

import numpy as np

from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.collocation import make_mesh, residual
from tubenet_cli.physics.rods.warm import SweepProfiles, WarmSolver, p_star_key

NAMES = (  # SectionProfile's fields in the order of the states (equations.TH_P ... Y_M)
    "theta_plus kappa_plus n_plus t_plus x_plus y_plus "
    "theta_minus kappa_minus n_minus t_minus x_minus y_minus"
).split()


def _states(profile):
    y = np.array([getattr(profile, n) for n in NAMES])
    y[eq.X_P] -= profile.s  # back to the internal u = x - s*
    y[eq.X_M] -= profile.s
    return y


def test_interpolated_profiles_are_the_direct_ones_and_solve_the_equations():
    ratio = 25.0
    p_stars = np.geomspace(30.0, 45.0, 400)  # crosses a change of mesh (direct there)
    direct, sweep = WarmSolver(ratio), SweepProfiles(ratio)
    worst = dict.fromkeys(NAMES, 0.0)
    for p in p_stars:
        a, b = direct.profile(p), sweep.profile(p)
        assert np.array_equal(a.s, b.s)  # the direct solve's mesh
        for name in NAMES:
            x, y = getattr(a, name), getattr(b, name)
            worst[name] = max(worst[name], float(np.max(np.abs(x - y)) / (1 + np.max(np.abs(x)))))
        key = p_star_key(p)
        own = float(np.max(np.abs(residual(b.s, _states(b), key, ratio)[0])))
        assert own < 1e-10  # the direct solves' own: up to 1.1e-11 here (Newton stops at 1e-5)
    assert sweep.interpolated >= 350 and 0 < sweep.direct <= 50
    assert sweep.stepped >= 5  # knots from the two below, by one Newton solve
    assert max(worst[n] for n in ("x_plus", "y_plus", "x_minus", "y_minus")) < 5e-12
    assert max(worst.values()) < 5e-11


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


def test_a_p_star_whose_knots_have_another_mesh_is_solved_directly():
    ratio, sweep = 25.0, SweepProfiles(25.0)
    p_stars = np.geomspace(30.0, 45.0, 400)
    meshes = [make_mesh(p_star_key(p), ratio).s for p in p_stars]
    change = next(k for k in range(1, len(meshes)) if meshes[k] is not meshes[k - 1])
    p = float(p_stars[change])
    profile = sweep.profile(p)
    assert sweep.direct == 1 and sweep.interpolated == 0
    assert profile is sweep.solver.profile(p)  # the direct one, kept by the warm solver


def test_knots_solved_from_the_two_below_are_the_warm_solvers_to_round_off():
    """A knot stepped from the two below (cubic start, Newton to 1e-9) against the same
    knot continued by the warm solver and polished: the discrete solution both times."""
    ratio = 25.0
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
        is not forgotten._knots_around(p_star_key(p_stars[1]))[0].s
    )
    second = [forgotten.profile(p) for p in p_stars]
    for a, b in zip(first, second, strict=True):
        for field in dataclasses.fields(a):
            assert np.array_equal(getattr(a, field.name), getattr(b, field.name))
    assert forgotten.interpolated == kept.interpolated + 2  # the first profile and the probe
    assert forgotten.direct == kept.direct

"""Warm-started direct solves (issue 12) against cold continuations from P* = 1e-3."""

import numpy as np
import pytest

from tubenet_cli.physics import SolverError
from tubenet_cli.physics.rods.collocation import residual
from tubenet_cli.physics.rods.continuation import continue_from, continue_to
from tubenet_cli.physics.rods.warm import KEY_DIGITS, WarmSolver, p_star_key


@pytest.mark.parametrize("ratio", [1.0, 10.0, 400.0])
def test_warm_solves_equal_cold_continuations(ratio):
    solver = WarmSolver(ratio)
    targets = [300.0, 2.0, 55.5, 56.0, 0.01, 900.0]  # out of order: each continues from below
    warm = solver.solutions(targets)
    cold = [continue_to([p], ratio)[0] for p in targets]
    for w, c in zip(warm, cold, strict=True):
        assert w.p_star == c.p_star and np.array_equal(w.s, c.s)  # same mesh at the target
        assert np.max(np.abs(w.y - c.y)) <= 1e-8
    assert solver.solves == len(targets)
    solver.solutions(targets)  # all cached now
    assert solver.solves == len(targets)
    # the sections it returns are the direct ones, with profiles
    sec = solver.section(55.5)
    assert sec.source == "direct" and sec.profile is not None
    assert sec.phi == pytest.approx(float(cold[2].y[0, -1]), abs=1e-9)


def test_continue_from_refuses_to_go_down_and_keys_round_once():
    (sol,) = continue_to([10.0], 3.0)
    assert continue_from(sol, [10.0, 20.0])[1].p_star == 20.0
    with pytest.raises(SolverError, match="cannot continue down"):
        continue_from(sol, [5.0])
    assert p_star_key(1.234567891234) == float(f"{1.234567891234:.{KEY_DIGITS}g}")
    assert p_star_key(p_star_key(7.77777777777)) == p_star_key(7.77777777777)


def test_the_sections_kept_are_bounded_and_a_forgotten_one_is_solved_again(monkeypatch):
    import tubenet_cli.physics.rods.warm as warm

    monkeypatch.setattr(warm, "_MAX_SECTIONS", 3)
    solver = WarmSolver(10.0)
    first = solver.section(2.0)
    for p in (3.0, 4.0, 5.0):
        solver.section(p)
    assert len(solver._sections) == 3 and p_star_key(2.0) not in solver._sections
    assert solver.section(5.0) is solver.section(5.0)  # kept: the same object
    again = solver.section(2.0)  # forgotten: made again from its kept solution
    assert again is not first and again.phi == first.phi
    assert np.array_equal(again.profile.y_plus, first.profile.y_plus)
    assert np.array_equal(again.profile.x_minus, first.profile.x_minus)


def test_a_profile_alone_is_the_sections_profile_to_the_bit():
    """``profile`` (the drawn sheets of a sweep) skips the section's other figures, never
    its numbers: the same profiles as ``section``, and sections made after it the same."""
    import dataclasses

    p_stars = list(np.geomspace(4.0, 40.0, 25))  # a sweep: each continued from the last
    with_sections, alone = WarmSolver(25.0), WarmSolver(25.0)
    for p in p_stars:
        a, b = with_sections.section(p).profile, alone.profile(p)
        for field in dataclasses.fields(a):
            assert np.array_equal(getattr(a, field.name), getattr(b, field.name))
        assert alone.profile(p) is b  # kept
    assert alone.solves == with_sections.solves == len(p_stars)
    for p in p_stars[::6]:  # the sections' residual and contact margin, made later
        late, early = alone.section(p), with_sections.section(p)
        assert (late.residual, late.contact_margin, late.stiffness) == (
            early.residual,
            early.contact_margin,
            early.stiffness,
        )
        assert 0.0 < late.residual < 1e-9  # the discrete equations, at the solution
        (sol,) = alone.solutions([p])
        again = residual(sol.s, sol.y, sol.p_star, sol.ratio)[0]  # the public residual
        assert late.residual == float(np.abs(again).max())
    assert alone.solves == len(p_stars)  # from the kept solutions, no solve again


def test_the_profiles_kept_are_bounded_and_a_forgotten_one_is_made_again(monkeypatch):
    import tubenet_cli.physics.rods.warm as warm

    monkeypatch.setattr(warm, "_MAX_PROFILES", 2)
    solver = WarmSolver(10.0)
    first = solver.profile(2.0)
    for p in (3.0, 4.0):
        solver.profile(p)
    assert len(solver._profiles) == 2 and p_star_key(2.0) not in solver._profiles
    again = solver.profile(2.0)  # forgotten: made again from its kept solution, no solve
    assert again is not first and solver.solves == 3
    assert np.array_equal(again.y_plus, first.y_plus) and np.array_equal(
        again.t_minus, first.t_minus
    )

"""The rolled chain's active-set Newton on Python floats (``kkt_newton._solve_small``).

For chains of a few tubes the residuals are evaluated on floats with numpy's operations
in numpy's order: every residual and gap derivative must be the bits of the batched
``kkt_residuals``, and every solve the bits of the batched Newton (``_solve_batched``),
on random chains (piecewise springs past their kink, several contacts, held seams) and
on the 4-tube sweep's own solves; the solution is then checked independently (free-body
balance, gaps) in ``test_roll_up_fast_path``.
"""

from __future__ import annotations

import numpy as np
import pytest

from tubenet_cli.mechanics import kkt_newton
from tubenet_cli.mechanics.capsules import witness_rows
from tubenet_cli.mechanics.springs import SeamSprings


def _random_chain(rng, n: int):
    chords = rng.uniform(0.5, 1.5, n)
    radii = rng.uniform(0.05, 0.2, n)
    rest = rng.uniform(-1.2, 1.2, n - 1)
    k_c = rng.uniform(0.5, 3.0, n - 1)
    sign = rng.choice([-1.0, 0.0, 1.0], n - 1)
    opening = np.where(sign != 0, rng.uniform(0.01, 0.3, n - 1), np.inf)
    springs = SeamSprings(rest, k_c, rng.uniform(0.1, 0.5, n - 1) * k_c, opening, sign)
    every = witness_rows(radii)
    rows = every[np.sort(rng.choice(len(every), rng.integers(0, 4), replace=False))]
    fixed = np.sort(rng.choice(n - 1, rng.integers(0, n - 1), replace=False))
    limits = np.full(n - 1, np.nan)
    limits[fixed] = rng.choice([-1.0, 1.0], fixed.size) * rng.uniform(0.3, 2.0, fixed.size)
    return chords, springs, radii, rows, fixed, limits


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_the_float_residuals_are_the_bits_of_the_batched_ones(n):
    rng = np.random.default_rng(n)
    past = 0
    for _ in range(300):
        chords, springs, radii, rows, fixed, limits = _random_chain(rng, n)
        nt, nf = n - 1, len(rows)
        z = np.concatenate(
            [
                springs.rest + rng.normal(0, 0.3, nt),
                rng.uniform(0, 2, nf),
                rng.uniform(0, 2, fixed.size),
            ]
        )
        batched, jac = kkt_newton.kkt_residuals(
            chords, springs, radii, rows, z[None], fixed, limits
        )
        chain = kkt_newton._Chain(chords, springs, radii, rows, fixed, limits)
        floats, rows_j = kkt_newton._small_residual(chain, z.tolist(), nt, True)
        assert np.array(floats).tobytes() == batched[0].tobytes()
        assert np.array(rows_j, dtype=float).reshape(nf, nt).tobytes() == jac[0].tobytes()
        past += bool(springs.opened(z[:nt]).any())
    assert past > 30  # the springs' second branch is exercised


def _solve_both(chords, springs, radii, rows, turns, forces, fixed, nus, limits):
    chain = kkt_newton._Chain(chords, springs, radii, rows, fixed, limits)
    small = kkt_newton._solve_small(chords, springs, rows, turns, forces, fixed, nus, limits, chain)
    batched = kkt_newton._solve_batched(
        chords, springs, radii, rows, turns, forces, fixed, nus, limits
    )
    return small, batched


def test_the_float_newton_is_the_bits_of_the_batched_one_on_random_active_sets():
    rng = np.random.default_rng(7)
    converged = 0
    for _ in range(150):
        n = int(rng.integers(4, 7))
        chords, springs, radii, rows, fixed, limits = _random_chain(rng, n)
        turns = springs.rest + rng.normal(0, 0.05, n - 1)
        forces, nus = rng.uniform(0, 0.1, len(rows)), rng.uniform(0, 0.1, fixed.size)
        small, batched = _solve_both(
            chords, springs, radii, rows, turns, forces, fixed, nus, limits
        )
        assert (small is None) == (batched is None)
        if small is not None:
            converged += 1
            for a, b in zip(small, batched, strict=True):
                assert a.tobytes() == b.tobytes()
    assert converged > 20


def test_the_sweep_solves_take_the_float_newton_with_the_same_bits(monkeypatch):
    """The 4-tube grab-release sweep's fast path (issue 24): every solve both ways."""
    from tests.mechanics.test_roll_up_fast_path import four_tube_grab_release
    from tubenet_cli.mechanics import self_contact
    from tubenet_cli.mechanics.roll_up import roll_up

    design, prediction = four_tube_grab_release(np.geomspace(60e3, 61.5e3, 24))
    seen = {"n": 0, "small": 0}
    small_solve = kkt_newton._solve_small

    def counting(*args):
        seen["small"] += 1
        return small_solve(*args)

    def both(chords, springs, radii, rows, turns, forces, fixed, nus, limits):
        seen["n"] += 1
        out = kkt_newton.solve_active_set(
            chords, springs, radii, rows, turns, forces, fixed, nus, limits
        )
        batched = kkt_newton._solve_batched(
            np.asarray(chords, float), springs, np.asarray(radii, float), rows, turns, forces,
            fixed, nus, limits,
        )  # fmt: skip
        assert out is not None and batched is not None
        for a, b in zip(out, batched, strict=True):
            assert a.tobytes() == b.tobytes()
        return out

    monkeypatch.setattr(kkt_newton, "_solve_small", counting)
    monkeypatch.setattr(self_contact, "solve_active_set", both)
    roll_up(prediction, design, first=False)
    assert seen["n"] >= 20 and seen["small"] == seen["n"]

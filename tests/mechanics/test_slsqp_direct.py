"""The roll-up's SLSQP without ``minimize``'s wrappers, and the gap functions it calls.

References: ``scipy.optimize.minimize(method="SLSQP")`` itself on the same problems
(a roll-up step of chains that touch, with and without closing limits as bounds, a start
outside its bounds, no constraint rows at all): the answers must be the same bits, not
merely close. The gap values alone, the active rows alone and the seam positions are
compared bit for bit with the full ``capsules.witness_gaps`` and the formula they replace.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize

from tubenet_cli.mechanics import self_contact
from tubenet_cli.mechanics import slsqp as slsqp_module
from tubenet_cli.mechanics.capsules import witness_gap_values, witness_gaps, witnesses
from tubenet_cli.mechanics.slsqp import direct_available, minimize_slsqp
from tubenet_cli.mechanics.springs import SeamSprings

N = 12


def _problem(turn: float, scale: float, limits: np.ndarray, all_rows: bool = True):
    """One continuation step of ``self_contact._roll``: chords, springs at rest at ``turn``,
    capsules, the start (rest turns scaled by ``scale``), witnesses, bounds."""
    chords, radii = np.ones(N), np.full(N, 0.12)
    springs = SeamSprings.linear(np.full(N - 1, turn), 1.0)
    rows = witnesses(radii) if all_rows else np.zeros((0, 3), dtype=int)
    start = scale * springs.rest
    bounds = [(None, None) if np.isnan(x) else ((x, None) if x < 0 else (None, x)) for x in limits]

    def gaps(t):
        return witness_gaps(self_contact.vertices_of(chords, t), radii, rows)[0]

    def jac(t):
        return witness_gaps(self_contact.vertices_of(chords, t), radii, rows)[1]

    return springs, gaps, jac, start, bounds


def _scipy(springs, gaps, jac, start, bounds):
    result = minimize(
        springs.energy,
        start,
        jac=springs.moment,
        constraints=[{"type": "ineq", "fun": gaps, "jac": jac}],
        bounds=bounds,
        method="SLSQP",
        options={"ftol": 1e-14, "maxiter": 500},
    )
    return np.asarray(result.x, dtype=float)


CASES = {
    "rolled": (-0.8, 0.5, np.full(N - 1, np.nan), True),
    "tight": (-1.1, 0.3, np.full(N - 1, np.nan), True),
    "held": (-0.8, 0.5, np.full(N - 1, -0.7), True),  # every seam at most 0.7 rad
    "outside": (-0.8, 1.0, np.full(N - 1, -0.7), True),  # start beyond the bounds: clipped
    "free": (-0.3, 0.5, np.full(N - 1, np.nan), False),  # no constraint rows
}


@pytest.mark.skipif(not direct_available(), reason="scipy other than 1.16-1.17: minimize is called")
@pytest.mark.parametrize("case", CASES, ids=list(CASES))
def test_the_direct_loop_gives_scipys_answer_to_the_bit(case):
    springs, gaps, jac, start, bounds = _problem(*CASES[case])
    expected = _scipy(springs, gaps, jac, start, bounds)
    found = minimize_slsqp(springs.energy, springs.moment, gaps, jac, start, bounds, 1e-14, 500)
    assert found.tobytes() == expected.tobytes()
    assert np.max(np.abs(found - start)) > 1e-3  # the step moved: not a trivial comparison
    if case == "rolled":  # and the answer touches: a constrained minimum
        assert gaps(found).min() < 1e-9


def test_without_the_routine_it_calls_minimize(monkeypatch):
    springs, gaps, jac, start, bounds = _problem(*CASES["held"])
    direct = minimize_slsqp(springs.energy, springs.moment, gaps, jac, start, bounds, 1e-14, 500)
    monkeypatch.setattr(slsqp_module, "_routine", lambda: None)
    fallback = minimize_slsqp(springs.energy, springs.moment, gaps, jac, start, bounds, 1e-14, 500)
    assert fallback.tobytes() == direct.tobytes()


def _old_vertices(chords, turns):  # the formula vertices_of replaced
    theta = np.concatenate([[0.0], np.cumsum(turns)])
    steps = chords[:, None] * np.column_stack([np.cos(theta), np.sin(theta)])
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


def _old_gaps(vertices, radii, rows):  # witness_gaps' gaps as written before (np.sum, norm)
    m, j, o = rows[:, 0], rows[:, 1], rows[:, 2]
    point, start, end = vertices[m], vertices[j], vertices[j + 1]
    d = end - start
    s = np.clip(np.sum((point - start) * d, 1) / np.sum(d * d, 1), 0.0, 1.0)
    q = start + s[:, None] * d
    return np.linalg.norm(point - q, axis=1) - radii[o] - radii[j], q


def _old_energy(springs, turns):  # SeamSprings.energy / moment without the first-branch exit
    d, past = springs._opening(turns)
    d_o = np.where(past, springs.opening, 0.0)
    k_c, k_f = springs.k_contact, springs.k_free
    linear = 0.5 * k_c * (turns - springs.rest) ** 2
    beyond = 0.5 * k_c * d_o**2 + k_c * d_o * (d - d_o) + 0.5 * k_f * (d - d_o) ** 2
    moment = np.where(
        past, springs.sign * (k_c * d_o + k_f * (d - d_o)), k_c * (turns - springs.rest)
    )
    return float(np.sum(np.where(past, beyond, linear))), moment


def test_the_springs_first_branch_exit_changes_no_bit():
    rng = np.random.default_rng(3)
    rest = rng.uniform(-1.0, -0.2, N - 1)
    springs = SeamSprings(
        rest, np.full(N - 1, 2.0), np.full(N - 1, 0.5), np.full(N - 1, 0.05), np.ones(N - 1)
    )
    opened = 0
    for spread in (0.01, 0.3):  # all on the first branch, then some opened
        for _ in range(10):
            turns = rest + rng.uniform(-spread, spread, N - 1)
            energy, moment = _old_energy(springs, turns)
            opened += bool(springs.opened(turns).any())
            assert np.float64(springs.energy(turns)).tobytes() == np.float64(energy).tobytes()
            assert springs.moment(turns).tobytes() == moment.tobytes()
    assert 0 < opened < 20


def test_the_gap_functions_are_the_full_ones_to_the_bit():
    rng = np.random.default_rng(7)
    for _ in range(20):
        chords = rng.uniform(0.5, 1.5, N)
        turns = rng.uniform(-1.2, 0.2, N - 1)
        radii = rng.uniform(0.05, 0.2, N)
        vertices = self_contact.vertices_of(chords, turns)
        assert vertices.tobytes() == _old_vertices(chords, turns).tobytes()
        rows = witnesses(radii)
        gaps, jac, q = witness_gaps(vertices, radii, rows)
        old, old_q = _old_gaps(vertices, radii, rows)
        assert gaps.tobytes() == old.tobytes() and q.tobytes() == old_q.tobytes()
        assert witness_gap_values(vertices, radii, rows).tobytes() == gaps.tobytes()
        assert self_contact._all_gaps(vertices, radii).tobytes() == gaps.tobytes()
        active = np.sort(rng.choice(len(rows), size=5, replace=False))
        some, some_jac = self_contact._active_gaps(vertices, radii, active)
        assert some.tobytes() == gaps[active].tobytes()
        assert some_jac.tobytes() == jac[active].tobytes()

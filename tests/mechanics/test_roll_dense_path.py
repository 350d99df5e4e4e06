"""A dense sweep's rolled states (issue 24): chord Newton from a cubic start, the chain
placed from the solve's seams.

Not the bits of the exact path but the same equations to the same tolerance or less:
every answer is checked here with the numpy residuals (``kkt_newton.kkt_residuals``,
not the float code that solved it) against the literal tolerances, against the exact
path's answer from the same inputs, and its returned state with shapely (free-body
balance, gaps) as strictly as the exact path's states pass it.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from tests.mechanics.test_roll_up_fast_path import four_tube_grab_release
from tubenet_cli.mechanics import kkt_newton, self_contact
from tubenet_cli.mechanics import roll_up as module
from tubenet_cli.mechanics.capsules import witness_rows
from tubenet_cli.mechanics.chain_model import seam_spring_arrays, seam_springs
from tubenet_cli.mechanics.roll_up import RollUp, _turned, dense_sweep, roll_up
from tubenet_cli.mechanics.self_contact_check import capsule_gaps, complementarity, seam_balance
from tubenet_cli.mechanics.springs import SeamSprings, moment_floats
from tubenet_cli.network.chain import chain_shape, placed_chain_shape

PRESSURES = np.geomspace(60e3, 62e3, 300)  # rolled throughout, 4 contacts' worth of steps


@pytest.fixture(scope="module")
def sweep():
    return four_tube_grab_release(PRESSURES)


@pytest.fixture(scope="module")
def recorded(sweep):
    """Every dense fast-path call of the sweep's roll-up: (args, answer), and the states."""
    design, prediction = sweep
    calls = []
    dense = self_contact._continued_dense
    chords = {"n": 0}
    chord = self_contact.chord_floats

    def recording(*args):
        out = dense(*args)
        calls.append((args, out))
        return out

    def counting(*args):
        out = chord(*args)
        chords["n"] += out is not None and out[2] == 1
        return out

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(self_contact, "_continued_dense", recording)
        patch.setattr(self_contact, "chord_floats", counting)
        rolled = roll_up(prediction, design, first=False)
    return calls, rolled, chords["n"]


def _residuals(chords, springs, radii, limits, answer):
    """(largest |moment residual| / k_ref, largest |gap or held residual| / a_ref) of an
    answer, by the numpy residuals of its active set."""
    active, forces, fixed, nus = answer.kkt
    rows = witness_rows(radii)[active]
    z = np.concatenate([answer.turns, forces, nus])[None, :]
    f = kkt_newton.kkt_residuals(chords, springs, radii, rows, z, fixed, limits)[0][0]
    nt = answer.turns.size
    k_ref, a_ref = float(np.max(np.abs(springs.k_contact))), float(np.mean(chords))
    return float(np.max(np.abs(f[:nt]))) / k_ref, float(np.max(np.abs(f[nt:]), initial=0.0)) / a_ref


def test_the_sweep_is_dense_and_takes_the_chord_path(sweep, recorded):
    calls, _, one_step = recorded
    assert dense_sweep(PRESSURES)
    answered = [out for _, out in calls if out is not None]
    assert len(calls) >= 290 and len(answered) >= len(calls) - 5
    # mostly one chord step from the cubic start: two residuals a pressure
    assert one_step >= 0.75 * len(answered)
    assert all(out.apart and len(out.history) >= 1 for out in answered)


def test_every_answer_solves_the_equations_to_the_tolerance(recorded):
    """The moments to 1e-15 of the largest stiffness, the gaps and held seams to 1e-14 of
    the mean chord (TOL x CHORD_STRICT, x 10 CHORD_STRICT: stricter than the exact path's
    1e-13, whose quadratic last step overshoots it): loosening either fails here."""
    calls, _, _ = recorded
    worst_m = worst_g = 0.0
    for (chords, springs, radii, limits, _, _), out in calls:
        if out is None:
            continue
        moment, gap = _residuals(chords, springs, radii, limits, out)
        worst_m, worst_g = max(worst_m, moment), max(worst_g, gap)
        assert np.all(out.forces > 0) and np.all(out.kkt[3] >= 0)
    assert worst_m < 1e-15 and worst_g < 1e-14


def test_every_answer_is_the_exact_paths_from_the_same_inputs(recorded):
    """The exact float path (``_continued_small``: a fresh Newton from the line start,
    quadratically converged) from the same chain and the same previous solution: the same
    active set, turns to 1e-12 rad, forces to 1e-10 of the largest."""
    calls, _, _ = recorded
    compared = 0
    for (chords, springs, radii, limits, previous, a_ref), out in calls:
        if out is None:
            continue
        exact = self_contact._continued_small(chords, springs, radii, limits, previous, a_ref)
        assert exact is not None
        assert exact.witnesses == out.witnesses
        np.testing.assert_allclose(out.turns, exact.turns, rtol=0, atol=1e-12)
        scale = float(np.max(exact.forces))
        np.testing.assert_allclose(out.forces, exact.forces, rtol=0, atol=1e-10 * scale)
        np.testing.assert_allclose(out.reactions, exact.reactions, rtol=0, atol=1e-10)
        assert abs(out.energy - exact.energy) <= 1e-12 * abs(exact.energy)
        compared += 1
    assert compared >= 280


def test_the_states_pass_the_independent_checks_as_strictly_as_the_exact_ones(
    sweep, recorded, monkeypatch
):
    """Each rolled state checked from the returned state alone with shapely: the free-body
    balance at every seam within 1e-13 of the largest spring moment (round-off, as the
    exact path's states; the chord's moments test loosened to Newton's 1e-13 gives about
    1e-12 here), the capsule gaps, forces > 0 only where closed; its reported balance
    residual is the one recomputed."""
    design, prediction = sweep
    _, rolled, _ = recorded
    monkeypatch.setattr(module, "dense_sweep", lambda pressures: False)
    exact = roll_up(prediction, design, first=False)
    length = design.network.length
    worst = {"dense": 0.0, "exact": 0.0}
    for before, *states in zip(prediction.states, rolled.states, exact.states, strict=True):
        springs = seam_springs(before.seams, length)[0]
        for name, state in zip(("dense", "exact"), states, strict=True):
            sc = state.self_contact
            vertices = state.chain.vertices
            moments = springs.moment(np.asarray(state.chain.turns)) / length
            balance = seam_balance(vertices, moments - np.asarray(sc.seam_reactions), sc.contacts)
            largest = float(np.max(np.abs(balance)))
            assert largest < 1e-13 * np.max(np.abs(moments))
            assert sc.balance_residual == largest
            worst[name] = max(worst[name], largest / np.max(np.abs(moments)))
            assert min(capsule_gaps(vertices, sc.radii).values()) > -1e-12
            assert sc.contacts and all(c.force > 0 for c in sc.contacts)
            assert complementarity(vertices, sc.radii, sc.contacts) < 1e-12
    assert worst["dense"] < 1e-13 and worst["exact"] < 1e-13


def test_a_jacobian_that_fails_falls_back_to_newton(sweep, monkeypatch):
    """Chord steps that cannot converge (none allowed) leave the pressures to Newton's
    steps from the same start (but those whose cubic start already passes the test): the
    same tolerance, the fast path still taken."""
    design, prediction = sweep
    monkeypatch.setattr(kkt_newton, "CHORD_STEPS", 0)
    counts = {"newton": 0, "answers": 0}
    floats, dense = self_contact.newton_floats, self_contact._continued_dense

    def newton(*args):
        out = floats(*args)
        counts["newton"] += out is not None
        return out

    def answers(*args):
        out = dense(*args)
        counts["answers"] += out is not None
        return out

    monkeypatch.setattr(self_contact, "newton_floats", newton)
    monkeypatch.setattr(self_contact, "_continued_dense", answers)
    states = RollUp(design, first=False, dense=True).states(prediction.states[:40])
    assert counts["answers"] >= 35 and counts["newton"] >= 0.75 * counts["answers"]
    assert all(s.self_contact.balance_residual < 1e-13 for s in states)


def test_the_cubic_start_is_exact_on_a_cubic():
    rng = np.random.default_rng(3)
    for _ in range(50):
        c = rng.normal(size=(4, 5))
        steps = rng.uniform(0.8, 1.2, 4)
        s = np.concatenate([[0.0], np.cumsum(steps)])
        path = [[1.0 + 0.01 * u, 2.0 - 0.003 * u] for u in s]  # rest turns along a line
        history = []
        for u, rest in zip(s[:4], path[:4], strict=False):
            z = (c[0] + c[1] * u + c[2] * u**2 + c[3] * u**3).tolist()
            history.append((float(u * math.hypot(0.01, 0.003)), rest, z))
        at, start = self_contact._dense_start(tuple(history), path[4])
        assert start is not None and at == pytest.approx(s[4] * math.hypot(0.01, 0.003))
        u = s[4]
        np.testing.assert_allclose(start, c[0] + c[1] * u + c[2] * u**2 + c[3] * u**3, rtol=1e-9)
    uneven = ((0.0, [0.0], [1.0]), (1.0, [1.0], [1.0]), (1.1, [1.1], [1.0]), (4.0, [4.0], [1.0]))
    assert self_contact._dense_start(uneven, [5.0])[1] is None
    assert self_contact._dense_start(uneven[:3], [1.2])[1] is None  # too few


def test_the_placed_chain_is_chain_shapes_to_round_off(recorded):
    """From the solve's seam positions (chord 0 along +x): every figure of ``chain_shape``
    to 1e-12 (relative; 1e-15 m where near 0), the same closure; also for chains that
    nearly close (turned by -sum(turns)/2, not by their end-to-end vector) and for shapely's
    verdict left to it."""
    calls, _, _ = recorded
    rng = np.random.default_rng(7)
    cases = []
    for (chords, _, _, _, _, _), out in calls[::10]:
        if out is not None:
            cases.append((chords.tolist(), out.turns.tolist(), True))
    for _ in range(40):  # random chains, some nearly closed, some crossing
        n = int(rng.integers(3, 7))
        turns, chords = rng.uniform(-1.2, 1.2, n - 1), rng.uniform(0.5, 1.5, n)
        if rng.random() < 0.5:  # a regular polygon but for a little: nearly closed
            turns = np.full(n - 1, 2.0 * math.pi / n) + rng.normal(0, 1e-3, n - 1)
            chords = 1.0 + rng.normal(0, 1e-3, n)
        cases.append((chords.tolist(), turns.tolist(), None))
    closed = 0
    for chords, turns, simple in cases:
        widths = [1.0] * len(chords)
        points = self_contact.vertices_of(np.array(chords), np.array(turns)).tolist()
        new = placed_chain_shape(points, chords, turns, widths, (0.1, 0.2), simple)
        old = chain_shape(chords, turns, widths, (0.1, 0.2))
        np.testing.assert_allclose(new.vertices, old.vertices, rtol=0, atol=1e-15 * sum(chords))
        np.testing.assert_allclose(new.local_curvature, old.local_curvature, rtol=1e-12)
        for name in ("mean_curvature", "end_to_end", "shrink_ratio", "wrap"):
            assert getattr(new, name) == pytest.approx(getattr(old, name), rel=1e-12, abs=1e-15)
        assert (new.chords, new.turns, new.end_turns) == (old.chords, old.turns, old.end_turns)
        assert new.closed == old.closed
        assert not new.vertices.flags.writeable
        assert new.vertices[0].tolist() == [0.0, 0.0] and not np.signbit(new.vertices[0]).any()
        closed += math.hypot(*(old.vertices[-1] - old.vertices[0])) <= 0.05 * sum(chords)
    assert closed >= 5


def test_the_float_moments_springs_and_seams_are_the_old_ones(sweep):
    rng = np.random.default_rng(11)
    past = 0
    for _ in range(500):
        n = int(rng.integers(2, 8))
        sign = rng.choice([-1.0, 0.0, 1.0], n)
        opening = np.where(sign != 0, rng.uniform(0.01, 0.3, n), np.inf)
        k = rng.uniform(0.5, 3.0, n)
        springs = SeamSprings(rng.uniform(-1, 1, n), k, 0.3 * k, opening, sign)
        turns = springs.rest + rng.normal(0, 0.2, n)
        assert moment_floats(springs, turns.tolist()) == springs.moment(turns).tolist()
        past += bool(springs.opened(turns).any())
    assert past > 50
    design, prediction = sweep
    for state in prediction.states[::50]:
        springs = seam_spring_arrays(state.seams, design.network.length)
        assert springs.floats == tuple(
            getattr(springs, name).tolist()
            for name in ("rest", "k_contact", "k_free", "opening", "sign")
        )
        turned = _turned(state.seams, [0.1, 0.2, 0.3], [1.0, 2.0, 3.0])
        assert turned == tuple(
            dataclasses.replace(s, turn=t, curvature=c)
            for s, t, c in zip(state.seams, [0.1, 0.2, 0.3], [1.0, 2.0, 3.0], strict=True)
        )

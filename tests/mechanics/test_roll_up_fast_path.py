"""The sweep's fast path of the rolled chain (Newton on the previous pressure's active set).

Checked independently of its equations: each seam's spring moment against the moment of
the contact forces beyond it (``self_contact_check.seam_balance``, a free-body balance),
the capsule gaps found again by shapely, forces >= 0 only where the gap is closed; then
agreement with the SLSQP path it replaces, and the fallback where the active set changes.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from tubenet_cli.mechanics import self_contact
from tubenet_cli.mechanics.self_contact import _continued, _roll, solve_rolled, vertices_of
from tubenet_cli.mechanics.self_contact_check import capsule_gaps, complementarity, seam_balance
from tubenet_cli.mechanics.springs import SeamSprings
from tubenet_cli.network.rolled import TubeContact

N = 12
NONE = np.full(N - 1, np.nan)


def _chain(turn: float, n: int = N, radius: float = 0.12):
    """Unit chords, linear springs at rest at ``turn`` (rad), capsules of ``radius``."""
    return np.ones(n), SeamSprings.linear(np.full(n - 1, turn), 1.0), np.full(n, radius)


def _contacts(rolled):
    return [
        TubeContact(min(o, j), max(o, j), f, np.zeros(2), np.zeros(2), 0.0, m)
        for (m, j, o), f in zip(rolled.witnesses, rolled.forces, strict=True)
    ]


def _balanced(chords, springs, radii, rolled) -> None:
    """The independent checks of a rolled chain (module docstring)."""
    vertices = vertices_of(chords, rolled.turns)
    moments = springs.moment(rolled.turns)
    assert np.max(np.abs(moments)) > 0.1  # the springs carry moments, N*m
    assert np.max(np.abs(seam_balance(vertices, moments, _contacts(rolled)))) < 1e-9
    gaps = capsule_gaps(vertices, radii)
    assert min(gaps.values()) > -1e-12
    assert rolled.forces.size and np.all(rolled.forces > 0)
    assert complementarity(vertices, radii, _contacts(rolled)) < 1e-12


@pytest.fixture(scope="module")
def previous():
    chords, springs, radii = _chain(-0.8)
    return solve_rolled(chords, springs, radii)


@pytest.mark.parametrize("turn", [-0.8005, -0.801, -0.802])
def test_the_fast_path_balances(previous, turn):
    chords, springs, radii = _chain(turn)
    fast = _continued(chords, springs, radii, NONE, previous)
    assert fast is not None  # the same contacts: taken
    _balanced(chords, springs, radii, fast)


@pytest.mark.parametrize("turn", [-0.8005, -0.801, -0.802])
def test_the_fast_path_agrees_with_the_slsqp_path(previous, turn):
    chords, springs, radii = _chain(turn)
    fast = _continued(chords, springs, radii, NONE, previous)
    slsqp = _roll(chords, springs, radii, previous.inside, NONE, previous.turns)
    assert fast.witnesses == slsqp.witnesses
    assert np.allclose(fast.turns, slsqp.turns, rtol=0, atol=1e-10)
    assert np.allclose(fast.forces, slsqp.forces, rtol=1e-9)
    assert fast.energy == pytest.approx(slsqp.energy, rel=1e-12)


def test_a_start_extrapolated_from_two_pressures_saves_a_newton_step(previous, monkeypatch):
    """The second fast step starts on the line through the two solutions before it: the
    same solution (and the same checks) in fewer residual passes (a sweep's 4-tube chain:
    2 instead of 3, ``bench/RESULTS.md``)."""
    from tubenet_cli.mechanics import kkt_newton

    chords, springs, radii = _chain(-0.8001)
    middle = _continued(chords, springs, radii, NONE, previous)
    assert previous.prior is None and middle.prior is not None  # SLSQP, then continued
    assert np.array_equal(middle.prior[1], previous.turns)
    chords, springs, radii = _chain(-0.8002)
    passes = _counted(monkeypatch, kkt_newton, "kkt_residuals")
    extrapolated = _continued(chords, springs, radii, NONE, middle)
    first = passes["n"]
    plain = _continued(chords, springs, radii, NONE, dataclasses.replace(middle, prior=None))
    assert first < passes["n"] - first  # from the last solution alone: one step more
    assert extrapolated.witnesses == plain.witnesses
    assert np.allclose(extrapolated.turns, plain.turns, rtol=0, atol=1e-12)
    assert np.allclose(extrapolated.forces, plain.forces, rtol=1e-10)
    _balanced(chords, springs, radii, extrapolated)


def _counted(monkeypatch, module, name: str) -> dict[str, int]:
    """``module.name`` replaced by a wrapper that counts its calls (in ``["n"]``)."""
    calls = {"n": 0}
    original = getattr(module, name)

    def counting(*args, **kwargs):
        calls["n"] += 1
        return original(*args, **kwargs)

    monkeypatch.setattr(module, name, counting)
    return calls


def four_tube_grab_release(pressures):
    """The grab-release design cut to 4 tubes, and its prediction at ``pressures`` (Pa)."""
    from pathlib import Path

    from tubenet_cli.design import load_design
    from tubenet_cli.network.predict import predict_network

    design = load_design(Path(__file__).resolve().parents[2] / "designs" / "grab-release.yaml")
    tubes = design.network.tubes[:4]
    design = dataclasses.replace(design, network=dataclasses.replace(design.network, tubes=tubes))
    return design, predict_network(design, list(pressures))


def test_solve_rolled_takes_the_fast_path_in_a_sweep(previous, monkeypatch):
    calls = _counted(monkeypatch, self_contact, "_roll")
    chords, springs, radii = _chain(-0.8005)  # a step below FAST_STEP
    rolled = solve_rolled(chords, springs, radii, previous=previous)
    assert calls["n"] == 0
    _balanced(chords, springs, radii, rolled)


def test_a_coarse_step_takes_the_slsqp_path(previous, monkeypatch):
    monkeypatch.setattr(self_contact, "_continued", lambda *args: pytest.fail("tried"))
    chords, springs, radii = _chain(-0.8 - 2 * self_contact.FAST_STEP)
    rolled = solve_rolled(chords, springs, radii, previous=previous)
    _balanced(chords, springs, radii, rolled)


def test_a_dropped_contact_is_refused_and_solved_by_slsqp(previous):
    """An active set missing a contact: its Newton answer overlaps there, so it is refused."""
    active, forces, fixed, nus = previous.kkt
    strongest = int(np.argmax(forces))
    keep = np.arange(active.size) != strongest
    wrong = dataclasses.replace(previous, kkt=(active[keep], forces[keep], fixed, nus))
    chords, springs, radii = _chain(-0.8015)
    assert _continued(chords, springs, radii, NONE, wrong) is None
    rolled = solve_rolled(chords, springs, radii, previous=wrong)  # the SLSQP step instead
    cold = solve_rolled(chords, springs, radii)
    assert np.allclose(rolled.turns, cold.turns, atol=1e-8)
    _balanced(chords, springs, radii, rolled)


def _witness_sets(turns):
    """Rest turn -> the touching witnesses of the cold solve, for a scan."""
    out = {}
    for turn in turns:
        chords, springs, radii = _chain(turn)
        out[turn] = set(solve_rolled(chords, springs, radii).witnesses)
    return out


def test_where_the_active_set_changes_the_fallback_is_taken(monkeypatch):
    scan = list(np.linspace(-0.79, -0.81, 41))  # steps of 5e-4 rad, below FAST_STEP
    sets = _witness_sets(scan)
    changes = [(a, b) for a, b in zip(scan, scan[1:], strict=False) if sets[a] != sets[b]]
    assert changes, "the scan must cross a change of the contacts"
    a, b = changes[0]
    chords, springs_a, radii = _chain(a)
    before = solve_rolled(chords, springs_a, radii)
    chords, springs_b, radii = _chain(b)
    assert _continued(chords, springs_b, radii, NONE, before) is None  # refused
    calls = _counted(monkeypatch, self_contact, "_roll")
    tried = _counted(monkeypatch, self_contact, "_continued")
    rolled = solve_rolled(chords, springs_b, radii, previous=before)
    assert tried["n"] == 1 and calls["n"] >= 1  # tried, refused, fell back
    assert set(rolled.witnesses) == sets[b]
    _balanced(chords, springs_b, radii, rolled)


@pytest.fixture(scope="module")
def sweep():
    """The 4-tube grab-release network over a fine sweep where it is rolled (issue 24's row)."""
    return four_tube_grab_release(np.geomspace(60e3, 61.5e3, 24))


def test_a_rolled_sweep_takes_the_fast_path_and_agrees_with_slsqp(sweep, monkeypatch):
    from tubenet_cli.mechanics.roll_up import roll_up

    design, prediction = sweep
    taken = {"fast": 0}
    continued = self_contact._continued

    def counting(*args):
        out = continued(*args)
        taken["fast"] += out is not None
        return out

    monkeypatch.setattr(self_contact, "_continued", counting)
    fast = roll_up(prediction, design, first=False)
    monkeypatch.setattr(self_contact, "_continued", lambda *args: None)
    slow = roll_up(prediction, design, first=False)
    assert taken["fast"] >= 20  # all but the first rolled pressure, or nearly
    for a, b in zip(fast.states, slow.states, strict=True):
        assert a.self_contact.rolled and b.self_contact.rolled
        assert [(c.tube_a, c.tube_b, c.seam) for c in a.self_contact.contacts] == [
            (c.tube_a, c.tube_b, c.seam) for c in b.self_contact.contacts
        ]
        assert np.allclose(a.chain.turns, b.chain.turns, rtol=0, atol=1e-10)
        forces_a = [c.force for c in a.self_contact.contacts]
        assert np.allclose(forces_a, [c.force for c in b.self_contact.contacts], rtol=1e-9)
        assert a.self_contact.balance_residual < 1e-9  # N*m per m: the free-body balance


def test_guessed_closing_limits_change_no_limit(sweep):
    """A guess only spares tests: good, bad or absurd, the same limits to the bit."""
    from tubenet_cli.mechanics.neighbour_limits import closing_limits

    design, prediction = sweep
    for state in prediction.states[::6]:
        exact = closing_limits(design, state)
        assert np.all(np.isfinite(exact) & (exact != np.asarray(state.chain.turns)))  # bisected
        for guess in (exact, exact + 3e-9, exact - 2e-6, exact + 0.3, np.full_like(exact, -9.0)):
            assert np.array_equal(closing_limits(design, state, near=guess), exact, equal_nan=True)

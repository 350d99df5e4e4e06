"""The roll-up a batch of states at a time (``RollUp._many``, ``iter_roll_up``) against the
roll-up state by state (``RollUp._one``, the search testing each state's bound on its own):
every field of every state to the bit, for a dense sweep (interpolated sheets, batch
boundaries inside knot intervals), a sparse one, a network of 2 tubes and states whose
bound of the radii does not settle the touch test; and the batched pieces (bounds, touch
tests, radii, interpolated shapes) against the one-state functions."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from tests.mechanics.test_roll_up_dense import _same
from tests.mechanics.test_roll_up_fast_path import four_tube_grab_release
from tubenet_cli.mechanics import roll_up as module
from tubenet_cli.mechanics.capsules import pair_gap_values
from tubenet_cli.mechanics.roll_up import RollUp, dense_sweep, iter_roll_up
from tubenet_cli.mechanics.self_contact import vertices_of
from tubenet_cli.network import predict

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def dense():
    """300 pressures through first self-contact (51.6 kPa): 20 a knot interval."""
    return four_tube_grab_release(np.geomspace(51e3, 54e3, 300))


def one_by_one(design, states, dense: bool):
    """The roll-up as it was made state by state: the search testing each state with its
    own bound (``_touching``), then ``RollUp._one`` in the order of the pressures."""
    roll = RollUp(design, dense=dense)
    profiles = roll._profiles if dense else None
    found: dict[int, tuple] = {}
    if len(design.network.tubes) <= module.ROLL_UP_MAX_TUBES:
        for k, state in enumerate(states):
            found[k] = module._touching(design, state, profiles=profiles)
            if found[k][0]:
                roll.start = module.first_self_contact(design, roll.below, state.pressure)
                roll.searching = False
                break
            roll.below = state.pressure
    return tuple(roll._one(s, found.pop(k, None)) for k, s in enumerate(states)), roll


def _batched(design, states, dense: bool, per_batch: int, monkeypatch):
    """``RollUp.states`` of ``states`` with ``per_batch`` states a batch."""
    monkeypatch.setattr(predict, "BATCH", per_batch * len(design.network.tubes))
    roll = RollUp(design, dense=dense)
    return roll.states(states), roll


@pytest.mark.parametrize("per_batch", [1, 7, 64, 1000])
def test_a_dense_sweep_in_batches_is_the_sweep_state_by_state(dense, per_batch, monkeypatch):
    design, prediction = dense
    states = prediction.states
    assert dense_sweep([s.pressure for s in states])
    expected, one = one_by_one(design, states, True)
    got, roll = _batched(design, states, True, per_batch, monkeypatch)
    assert roll.start == one.start is not None
    assert 0 < sum(s.self_contact.rolled for s in got) < len(got)
    for a, b in zip(got, expected, strict=True):
        _same(a, b)  # every field, to the bit
    assert not roll._profiles.held  # nothing kept of the last batch


def test_a_batch_boundary_inside_a_knot_interval(dense, monkeypatch):
    """Batches of 7 pressures, 20 a knot interval: most batches start inside one."""
    from tubenet_cli.physics.rods.warm import KNOT_SPACING, p_star_key

    design, prediction = dense
    states = prediction.states
    intervals = [
        int(np.floor(np.log(p_star_key(float(f"{s.tubes[0].p_star:.9g}"))) / KNOT_SPACING))
        for s in states
    ]
    inside = sum(intervals[k - 1] == intervals[k] for k in range(7, len(states), 7))
    assert inside >= 30  # of 42 boundaries
    expected, _ = one_by_one(design, states, True)
    got, _ = _batched(design, states, True, 7, monkeypatch)
    for a, b in zip(got, expected, strict=True):
        _same(a, b)


def test_a_sparse_sweep_in_batches_is_the_sweep_state_by_state(monkeypatch):
    design, prediction = four_tube_grab_release(np.geomspace(5e3, 400e3, 16))
    assert not dense_sweep(prediction.pressures)
    expected, _ = one_by_one(design, prediction.states, False)
    got, _ = _batched(design, prediction.states, False, 3, monkeypatch)
    assert any(s.self_contact.rolled for s in got)
    for a, b in zip(got, expected, strict=True):
        _same(a, b)


def test_two_tubes_in_batches(monkeypatch):
    """Fewer than 3 tubes never touch: the radii alone, made a batch at a time."""
    from tubenet_cli.design import load_design
    from tubenet_cli.network.predict import predict_network

    design = load_design(ROOT / "designs" / "grab-release.yaml")
    two = design.network.tubes[:2]
    design = dataclasses.replace(design, network=dataclasses.replace(design.network, tubes=two))
    prediction = predict_network(design, list(np.geomspace(50e3, 53e3, 300)))
    assert dense_sweep(prediction.pressures)
    expected, _ = one_by_one(design, prediction.states, True)
    got, _ = _batched(design, prediction.states, True, 50, monkeypatch)
    assert not any(s.self_contact.rolled for s in got)
    for a, b in zip(got, expected, strict=True):
        _same(a, b)


def _bound_passes(design, state) -> bool:
    """``_touching``'s bound, state by state (the one-state arithmetic, written out)."""
    chords = np.asarray([t.w_eff_used for t in state.tubes])
    vertices = vertices_of(chords, np.asarray(state.chain.turns))
    widths = np.asarray([t.width for t in design.network.tubes])
    own = np.asarray([t.w_eff for t in state.tubes])
    reach = 0.5 * np.sqrt(np.maximum(widths**2 - own**2, 0.0)) + 0.5 * np.abs(own - chords)
    return bool(pair_gap_values(vertices, 1.01 * reach).min() >= 0)


def test_batched_bounds_and_touch_tests_are_those_of_each_state(dense):
    design, prediction = dense
    states = list(prediction.states)
    apart = module._batch_apart(design, states)
    radii = [module.state_radii(design, s) for s in states]
    touches = module._batch_touches(states, np.array(radii)).tolist()
    bound_short = 0  # the bound does not settle it, the radii say apart
    for state, a, r, t in zip(states, apart, radii, touches, strict=True):
        assert a == _bound_passes(design, state)
        vertices = vertices_of(
            np.asarray([x.w_eff_used for x in state.tubes]), np.asarray(state.chain.turns)
        )
        assert t == bool(pair_gap_values(vertices, r).min() < 0)
        assert t == module._touching(design, state, bound=False)[0]
        bound_short += not a and not t
        assert not (a and t)  # the bound is a bound
    assert bound_short >= 1  # such states are met (profiled in the search)
    assert 0 < sum(touches) < len(touches)


def test_the_search_in_batches_tests_what_the_states_one_by_one_test(dense, monkeypatch):
    """The found states and answers of the batched search (``RollUp._search``), with
    states whose bound is not enough, are those of ``_touching`` state by state."""
    design, prediction = dense
    states = prediction.states
    short = [
        k
        for k, s in enumerate(states)
        if not _bound_passes(design, s) and not module._touches(design, s)
    ]
    first = next(k for k, s in enumerate(states) if module._touches(design, s))
    assert any(k < first for k in short)  # met by the search before the first touch
    monkeypatch.setattr(predict, "BATCH", 4 * 9)
    roll = RollUp(design, dense=True)
    found = roll._search(states)
    assert sorted(found) == list(range(first + 1))
    profiles = RollUp(design, dense=True)._profiles  # interpolated, as the search's
    for k, (touches, sheets, radii) in found.items():
        alone = module._touching(design, states[k], profiles=profiles)
        assert touches == alone[0] and sheets is None
        assert (radii is None) == (alone[2] is None)
        if radii is not None:
            assert np.array_equal(radii, alone[2])
    assert roll.below == states[first - 1].pressure and not roll.searching


def test_batched_radii_are_the_radii_of_each_state(dense):
    """``_batch_tested``'s radii against ``state_radii`` and the drawn sheets'
    ``capsule_radii``; the touching states' sheets made with them (``_batch_sheets``)
    against the sheets drawn alone (``tube_sheets``): the same bits, the same ring."""
    from tubenet_cli.mechanics.neighbour_limits import state_sheets

    design, prediction = dense
    states = list(prediction.states)
    roll = RollUp(design, dense=True)
    rows, _, _, touches = module._batch_tested(design, states, [None] * len(states), roll._profiles)
    made = [k for k in roll._profiles.held if k[0] == "sheets"]
    assert len(made) >= sum(touches) >= 100  # every touching state's sheets, made at once
    alone = RollUp(design, dense=True)._profiles
    for state, row in zip(states, rows, strict=True):
        expected = module.state_radii(design, state, alone)
        assert np.array_equal(np.asarray(row), expected)
        drawn = module.capsule_radii(design, state, state_sheets(design, state, alone))
        assert np.array_equal(np.asarray(row), drawn)
        held = state_sheets(design, state, roll._profiles)  # the held shapes: same sheets
        for got, own in zip(held, state_sheets(design, state, alone), strict=True):
            assert type(got) is type(own)
            assert all(np.array_equal(a, b) for a, b in zip(got, own, strict=True))
            assert np.array_equal(getattr(got, "ring", None), getattr(own, "ring", None))


def test_batched_shapes_are_each_p_stars_shape():
    """``warm.shapes`` of a knot interval's P* against ``SweepProfiles.shape`` of each."""
    from tubenet_cli.physics.rods.warm import KNOT_SPACING, SweepProfiles, p_star_key, shapes

    sweep, alone = SweepProfiles(22.0), SweepProfiles(22.0)
    m = int(np.floor(np.log(40.0) / KNOT_SPACING))
    keys = [p_star_key(float(np.exp((m + f) * KNOT_SPACING))) for f in (0.01, 0.3, 0.5, 0.97)]
    plans = [sweep.plan(k) for k in keys]
    assert all(p is not None and p[0] == m and p[1] is plans[0][1] for p in plans)
    rows = shapes(plans[0][1], keys)
    for key, row in zip(keys, rows, strict=True):
        x, y = alone.shape(key)
        assert np.array_equal(row[:2], x) and np.array_equal(row[2:], y)


def test_iter_roll_up_over_a_stream_in_batches(dense, monkeypatch):
    """``iter_roll_up`` of a stream's passes (its lists as made together) and of a plain
    iterable: the states of the roll-up state by state."""
    from tubenet_cli.network.predict import predict_stream

    design, prediction = dense
    expected, _ = one_by_one(design, prediction.states, True)
    monkeypatch.setattr(predict, "BATCH", 4 * 11)  # 11 pressures made together
    stream = predict_stream(design, prediction.pressures)
    got = list(iter_roll_up(stream.passes(keep=5), design, dense=True))
    plain = list(iter_roll_up(lambda: iter(prediction.states), design, dense=True))
    for a, b, c in zip(got, plain, expected, strict=True):
        _same(a, c)
        _same(b, c)


@pytest.mark.parametrize("name", ["j-finger", "muscle-finger-gripper", "manifold-strip"])
def test_batched_radii_of_tubes_of_several_kinds(name):
    """Tubes of several W and r (each P* its own), a state at P = 0 (arcs) and P* whose
    interval is solved directly: ``_batch_radii`` and the sheets made with them
    (``_batch_tested``) against ``state_radii`` and ``state_sheets`` state by state."""
    from tubenet_cli.design import load_design
    from tubenet_cli.mechanics.neighbour_limits import state_sheets
    from tubenet_cli.network.predict import predict_network
    from tubenet_cli.physics.rods import warm

    design = load_design(ROOT / "designs" / f"{name}.yaml")
    kinds = {(t.width, t.ratio) for t in design.network.tubes}
    prediction = predict_network(design, [0.0, *np.geomspace(20e3, 60e3, 120)])
    states = list(prediction.states)
    roll = RollUp(design, dense=True)
    rows, _, _, touches = module._batch_tested(design, states, [None] * len(states), roll._profiles)
    alone = RollUp(design, dense=True)._profiles
    for state, row in zip(states, rows, strict=True):
        assert np.array_equal(np.asarray(row), module.state_radii(design, state, alone))
        for got, own in zip(
            state_sheets(design, state, roll._profiles),
            state_sheets(design, state, alone),
            strict=True,
        ):
            assert all(np.array_equal(a, b) for a, b in zip(got, own, strict=True))
    sweeps = list(roll._profiles.sweeps.values())
    assert len(kinds) > 1 and all(isinstance(s, warm.SweepProfiles) for s in sweeps)
    assert sum(s.interpolated for s in sweeps) > 100 and len(touches) == len(states)


def test_a_batch_partly_tested_by_the_search_keeps_its_answers(dense):
    """``_batch_tested`` with the search's answers for some states: those answers taken as
    given (here the contrary of the truth, to tell), the others' touch tests made for the
    untested states alone (``_batch_touches`` of a subset): those of the whole batch."""
    design, prediction = dense
    states = list(prediction.states)
    roll = RollUp(design, dense=True)
    _, _, arrays, truth = module._batch_tested(design, states, [None] * len(states), roll._profiles)
    assert 0 < sum(truth) < len(truth)
    tested = [None if k % 3 else (not truth[k], None, None) for k in range(len(states))]
    again = RollUp(design, dense=True)
    _, _, arrays_mixed, touches = module._batch_tested(design, states, tested, again._profiles)
    assert np.array_equal(arrays_mixed, arrays)
    for k, (got, want) in enumerate(zip(touches, truth, strict=True)):
        assert got == (not want if k % 3 == 0 else want)
        assert type(got) is bool

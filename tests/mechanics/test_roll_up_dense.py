"""The roll-up of a dense sweep: interpolated sheets, and chunks of pressures (``RollUp``).

A dense sweep's drawn sheets (capsule radii, closing limits) come from profiles
interpolated between knots (``warm.SweepProfiles``); the rolled states must agree with
those of the direct profiles (same contacts, radii to 1e-11, forces to 1e-9 or 1e-9 of
the largest force where they grow from zero at first contact, the
free-body balance of the returned state), and a sweep rolled up in chunks, one
``RollUp`` carried from each to the next, must give the states of one call on the whole.
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.mechanics.test_roll_up_fast_path import four_tube_grab_release
from tubenet_cli.mechanics import roll_up as module
from tubenet_cli.mechanics.roll_up import RollUp, dense_sweep, roll_up


@pytest.fixture(scope="module")
def sweep():
    """300 pressures through first self-contact (51.6 kPa): 20 a knot interval."""
    return four_tube_grab_release(np.geomspace(51e3, 54e3, 300))


def test_only_dense_requests_interpolate(sweep):
    pressures = [s.pressure for s in sweep[1].states]
    assert dense_sweep(pressures)
    assert not dense_sweep(np.geomspace(5e3, 400e3, 16))  # the shipped sweep
    assert not dense_sweep(pressures[:100])  # too few pressures
    assert not dense_sweep(np.geomspace(5e3, 400e3, 4000))  # 3.6 a knot interval
    assert dense_sweep(np.geomspace(5e3, 400e3, 10_000))  # issue 24's row: 8.9


def test_a_dense_sweep_agrees_with_the_direct_sheets(sweep, monkeypatch):
    design, prediction = sweep
    dense = roll_up(prediction, design)
    monkeypatch.setattr(module, "dense_sweep", lambda pressures: False)
    direct = roll_up(prediction, design)
    rolled = 0
    scale = max(c.force for s in direct.states for c in s.self_contact.contacts)
    for a, b in zip(dense.states, direct.states, strict=True):
        sa, sb = a.self_contact, b.self_contact
        assert sa.rolled == sb.rolled and sa.first_pressure == sb.first_pressure
        np.testing.assert_allclose(sa.radii, sb.radii, rtol=1e-11, atol=0)
        if not sa.rolled:
            continue
        rolled += 1
        assert [(c.tube_a, c.tube_b, c.seam) for c in sa.contacts] == [
            (c.tube_a, c.tube_b, c.seam) for c in sb.contacts
        ]
        forces_a = [c.force for c in sa.contacts]
        forces_b = [c.force for c in sb.contacts]  # from 0 at first contact: 1e-9 of the
        np.testing.assert_allclose(forces_a, forces_b, rtol=1e-9, atol=1e-9 * scale)  # largest
        np.testing.assert_allclose(a.chain.turns, b.chain.turns, rtol=0, atol=1e-11)
        np.testing.assert_allclose(sa.closing_limits, sb.closing_limits, rtol=0, atol=1e-10)
        assert sa.balance_residual < 1e-9  # N*m per m: the free-body balance, recomputed
        assert all(c.force > 0 for c in sa.contacts)
    assert rolled >= 200


def test_chunks_carried_in_one_roll_up_give_the_whole(sweep):
    design, prediction = sweep
    whole = roll_up(prediction, design).states
    carried = RollUp(design, dense=dense_sweep([s.pressure for s in prediction.states]))
    chunked = tuple(
        s for k in range(0, 300, 75) for s in carried.states(prediction.states[k : k + 75])
    )
    assert carried.start == whole[-1].self_contact.first_pressure is not None
    assert len(chunked) == len(whole)
    for a, b in zip(chunked, whole, strict=True):
        _same(a, b)  # every field, to the bit


def _same(a, b, path="state") -> None:
    """``a`` and ``b`` equal to the bit, field by field (dataclasses, tuples, arrays)."""
    import dataclasses
    import math

    assert type(a) is type(b), path
    if dataclasses.is_dataclass(a):
        for field in dataclasses.fields(a):
            _same(getattr(a, field.name), getattr(b, field.name), f"{path}.{field.name}")
    elif isinstance(a, (tuple, list)):
        assert len(a) == len(b), path
        for k, (x, y) in enumerate(zip(a, b, strict=True)):
            _same(x, y, f"{path}[{k}]")
    elif isinstance(a, np.ndarray):
        assert np.array_equal(a, b, equal_nan=True), path
    elif isinstance(a, float):
        assert a == b or (math.isnan(a) and math.isnan(b)), path
    else:
        assert a == b, path


@pytest.mark.parametrize("name", ["grab-release", "j-finger", "paper-12-tubes", "helix"])
def test_radii_without_sheets_are_the_radii_of_the_sheets(name):
    """``state_radii`` (the half profiles) equals ``capsule_radii`` of the drawn sheets to
    the bit: direct profiles, interpolated ones and the arcs drawn without a profile."""
    from pathlib import Path

    from tubenet_cli.design import load_design
    from tubenet_cli.mechanics.neighbour_limits import state_sheets
    from tubenet_cli.mechanics.roll_up import capsule_radii, state_radii
    from tubenet_cli.network.predict import predict_network

    design = load_design(Path(__file__).resolve().parents[2] / "designs" / f"{name}.yaml")
    prediction = predict_network(design, [0.0, 2e3, 20e3, 60e3, 150e3, 400e3])
    sweep = RollUp(design, dense=True)
    for state in prediction.states:
        for profiles in (None, sweep._profiles):
            sheets = state_sheets(design, state, profiles)
            expected = capsule_radii(design, state, sheets)
            assert np.array_equal(state_radii(design, state, profiles), expected)


def test_interpolated_shapes_and_radii_are_those_of_the_profiles():
    """``SweepProfiles.shape`` (both sheets' rows at once) and ``roll_up._shape_reach`` on
    them against the full profile (``SweepProfiles.profile``: every state interpolated) and
    ``roll_up._half_reach`` of its arrays, at random P*, chords and widths: the same bits."""
    from tubenet_cli.mechanics.roll_up import _half_reach, _shape_reach
    from tubenet_cli.network.plot import _profile_arrays
    from tubenet_cli.physics.rods.warm import SweepProfiles

    rng = np.random.default_rng(3)
    sweep, full = SweepProfiles(22.0), SweepProfiles(22.0)  # an r of its own (warm solver)
    compared = 0
    for p in np.exp(rng.uniform(np.log(3.0), np.log(300.0), 200)):
        shape, profile = sweep.shape(p), full.profile(p)
        if shape is None:
            continue  # direct there (a change of mesh)
        x, y = shape
        for got, name in ((x[0], "x_plus"), (y[0], "y_plus"), (x[1], "x_minus"), (y[1], "y_minus")):
            assert np.array_equal(got, getattr(profile, name))
        width = rng.uniform(0.005, 0.05)
        w_eff = width * rng.uniform(0.5, 0.9)
        half = 0.5 * w_eff * rng.uniform(0.9, 1.0)  # contact: a shorter chord than W_eff
        reach = _half_reach(_profile_arrays(profile), w_eff, width, half)
        assert _shape_reach(x, y, w_eff, width, half) == reach
        compared += 1
    assert compared >= 150

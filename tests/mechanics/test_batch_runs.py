"""A dense sweep's batch of states planned along its sweeps' kept runs
(``roll_up._run_along``: no ``_planned`` a state) against the states one by one."""

from __future__ import annotations

import numpy as np

from tests.mechanics.test_roll_up_fast_path import four_tube_grab_release
from tubenet_cli.mechanics import roll_up as module
from tubenet_cli.mechanics.roll_up import RollUp


def test_a_batch_along_the_kept_runs_has_the_radii_and_counts_of_each_state(monkeypatch):
    # 20 P* a knot interval, crossing intervals; one pressure twice (the same key twice)
    pressures = np.geomspace(51e3, 60e3, 300)
    pressures = np.sort(np.concatenate([pressures, pressures[[40, 41]]]))
    design, prediction = four_tube_grab_release(pressures)
    states = list(prediction.states)
    taken = []
    along = module._run_along

    def counted(run, groups, last, same, firsts, i, placed):
        found = along(run, groups, last, same, firsts, i, placed)
        taken.append(found - i)
        return found

    monkeypatch.setattr(module, "_run_along", counted)
    batched = RollUp(design, dense=True)._profiles
    radii = module._batch_radii(design, states, [None] * len(states), batched)
    assert sum(taken) > 250  # most states extend the run of the state before
    alone = RollUp(design, dense=True)._profiles
    for state, row in zip(states, radii, strict=True):
        assert np.array_equal(np.asarray(row), module.state_radii(design, state, alone))
    (got,), (want,) = batched.sweeps.values(), alone.sweeps.values()
    assert (got.interpolated, got.direct) == (want.interpolated, want.direct)
    assert list(got._stencils) == list(want._stencils)  # the same look-ups, in order
    assert got._last[0] == want._last[0]  # the last P* asked for, with its rows
    assert np.array_equal(got._last[1], want._last[1])

"""The search keeps a candidate's prediction apart from its measures (``Search._predicted``).

Least squares moves the poses of a profile target one at a time at the same design (the
pose columns of its difference quotient): the design is predicted (and rolled) once and
measured at every pose. References: ``evaluate_targets`` from scratch on the same design
and pose (the residuals must be the same bits), the predictor's calls recorded by a
wrapper, and the J-finger goal's answer as main gave it before the store (e6545bb: twelve
13.66 mm tubes, 551 candidates, RMS 1.393 mm).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tubenet_cli.design.goal import read_goal
from tubenet_cli.intent import search as search_module
from tubenet_cli.intent.evaluate import evaluate_targets, residuals
from tubenet_cli.intent.search import PREDICTIONS, Search

ROOT = Path(__file__).resolve().parents[2]
GOAL = ROOT / "designs" / "goals" / "j-finger.yaml"


@pytest.fixture(scope="module")
def goal():
    return read_goal(GOAL)


def _recorded(monkeypatch) -> list[tuple[float, ...]]:
    calls: list[tuple[float, ...]] = []
    real = search_module.targets_prediction

    def recording(design, chosen, *, contact=True, contact_model="rod"):
        calls.append(tuple(t.width for t in design.network.tubes))
        return real(design, chosen, contact=contact, contact_model=contact_model)

    monkeypatch.setattr(search_module, "targets_prediction", recording)
    return calls


def test_each_pose_is_measured_on_one_prediction_with_the_same_bits(goal, monkeypatch):
    search = Search(goal, None, None)
    calls = _recorded(monkeypatch)
    rolled = 0
    for u in (0.3, 0.55, 0.8):  # straight-ish to curled past a full turn
        values = search.values([u] * 12, ())
        for pose in ((0.0, 0.0, 0.0), (0.1, 1e-3, -2e-3), (-0.2, 0.0, 5e-3)):
            design, found = search.evaluate(values, False, {0: pose})
            assert design is not None
            fresh = evaluate_targets(design, contact=False, poses={0: pose})
            assert residuals(found).tobytes() == residuals(fresh).tobytes()
            assert found[0].pose == fresh[0].pose == pose
        state = search.predictions[(False, *values)][2].states[0]
        rolled += bool(state.self_contact and state.self_contact.rolled)
    assert len(calls) == 3  # one prediction per design, not per pose
    assert search.count == 9  # the header's candidates still count every pose
    assert rolled >= 1  # the rolled path is among them


def test_the_store_keeps_the_latest_designs_and_predicts_a_dropped_one_again(goal, monkeypatch):
    search = Search(goal, None, None)
    calls = _recorded(monkeypatch)
    first = search.values([0.5] * 12, ())
    before = search.evaluate(first, False, {0: (0.0, 0.0, 0.0)})[1]
    for k in range(PREDICTIONS):
        search.evaluate(search.values([0.2 + 0.005 * k] * 12, ()), False)  # none is 0.5
    assert len(search.predictions) == PREDICTIONS
    assert (False, *first) not in search.predictions
    again = search.evaluate(first, False, {0: (0.01, 0.0, 0.0)})[1]  # a new pose: predicted
    assert len(calls) == PREDICTIONS + 2
    assert np.isclose(again[0].achieved, before[0].achieved, rtol=0.2)  # the same design
    assert search.evaluate(first, False, {0: (0.0, 0.0, 0.0)})[1] == before  # the cache


def test_the_j_finger_goal_keeps_mains_answer():
    """In a fresh interpreter: the search's path (and so its count) depends on what the
    process solved before (the warm section solvers continue from the nearest P* solved),
    on main as here (after the gripper and lifter goals: 591), so it is read from scratch."""
    code = (
        "import json, sys; from tubenet_cli.design.goal import read_goal; "
        "from tubenet_cli.intent.solve import solve_goal; f = solve_goal(read_goal(sys.argv[1])); "
        "print(json.dumps([f.evaluations, [t.width for t in f.design.network.tubes], "
        "f.results[0].achieved, f.feasible]))"
    )
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    done = subprocess.run(
        [sys.executable, "-c", code, str(GOAL)], capture_output=True, text=True, env=env, check=True
    )
    evaluations, widths, achieved, feasible = json.loads(done.stdout)
    assert widths == pytest.approx([0.01366] * 12, abs=1e-12)
    assert evaluations == 551  # solve_goal's count on main (the CLI's header: 552)
    assert achieved == pytest.approx(1.393e-3, abs=5e-7)
    assert feasible

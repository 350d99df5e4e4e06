"""The search's bookkeeping read back: candidates predicted once and counted, the evaluation
budget of a fit, the penalty of invalid candidates, the tip rule, and the error of a goal
without targets. References: the calls to the predictor themselves (recorded by a wrapper),
the budget's bound for a trust-region fit with forward differences, the file's ranges."""

from __future__ import annotations

import math
from collections import Counter

import numpy as np
import pytest

from tests.intent.helpers import design_text
from tubenet_cli.design.checks import TIP_MARGIN, narrowest_width, tip_fits
from tubenet_cli.design.goal import read_goal_text
from tubenet_cli.intent import search as search_module
from tubenet_cli.intent.search import PENALTY, GoalError, Search
from tubenet_cli.intent.solve import solve_goal

TWO = (
    '  - {pressure: "20 kPa", radius: "25 mm", tolerance: "2 %"}\n'
    '  - {pressure: "20 kPa", radius: "40 mm", tolerance: "4 %"}\n'
)
CONTACT = '  - {pressure: "3000 kPa", radius: "20 mm", tolerance: "1 %"}\n'


def _goal(targets: str, width='{between: ["8 mm", "16 mm"]}', pressure="20 kPa"):
    text = design_text(width=width, targets=targets).replace('["20 kPa"]', f'["{pressure}"]')
    return read_goal_text(text, "g.yaml")


@pytest.mark.parametrize(
    ("targets", "pressure"), [(TWO, "20 kPa"), (CONTACT, "3000 kPa")], ids=["minimax", "contact"]
)
def test_each_candidate_is_predicted_once_and_every_prediction_is_counted(
    targets, pressure, monkeypatch
):
    """``Solution.evaluations`` (the count in the solved file's header) is the number of
    candidate designs predicted, and no candidate is predicted twice with the same contact
    setting (the cache): an infeasible goal (minimax step) and one refitted with contact."""
    calls: list[tuple] = []
    real = search_module.targets_prediction

    def recording(design, chosen, *, contact=True, contact_model="rod"):
        calls.append((tuple(t.width for t in design.network.tubes), contact))
        return real(design, chosen, contact=contact, contact_model=contact_model)

    monkeypatch.setattr(search_module, "targets_prediction", recording)
    said: list[str] = []
    found = solve_goal(_goal(targets, pressure=pressure), progress=said.append)
    # the baseline design that sizes the residual vector goes through evaluate_targets
    candidates = calls
    assert found.evaluations == len(candidates) > 10
    repeated = [key for key, n in Counter(candidates).items() if n > 1]
    assert repeated == []
    assert {contact for _, contact in candidates} == {False, True}


def test_a_fit_stops_at_its_evaluation_budget():
    """Trust-region least squares with forward differences: at most ``nfev`` residual
    evaluations, each iteration adding one per variable for the Jacobian, so a budget of
    2 predicts at most 2 (1 + 1) candidates; without it the fit goes on (and gets closer)."""
    goal = _goal('  - {pressure: "20 kPa", radius: "30 mm", tolerance: "0.1 %"}\n')
    short, full = Search(goal, None, None), Search(goal, None, None)
    near = short.fit((), [0.5], False, False, 2)
    far = full.fit((), [0.5], False, False, 1000)
    assert short.count <= 2 * (1 + 1)
    assert full.count > short.count
    misses = [s.evaluate(v, False)[1][0].miss for s, v in ((short, near), (full, far))]
    assert misses[1] < misses[0]


def test_an_invalid_candidate_costs_the_penalty_in_every_residual():
    """A seam so wide that the tube is narrower than the iron tip is not a design: its
    residual vector is PENALTY everywhere (one entry per residual), and the minimax from
    there keeps a valid answer or the start (no miss is known to be smaller)."""
    text = design_text(width='{between: ["8 mm", "16 mm"]}', targets=TWO).replace(
        'seam_width: "1 mm"', 'seam_width: {between: ["0.5 mm", "12 mm"]}'
    )
    search = Search(read_goal_text(text, "g.yaml"), None, None)
    bad = search.values([0.99, 0.5], ())  # seam 11.9 mm in a 12 mm tube
    assert search.evaluate(bad, False) == (None, ())
    assert search.vector(bad, False).tolist() == [PENALTY, PENALTY]
    answer = search.minimax(bad, ())
    design, results = search.evaluate(answer, False)
    assert answer == bad or (design is not None and max(r.miss for r in results) < PENALTY)


def test_a_width_range_above_the_tip_is_the_files_range():
    """Only a lower bound below the tip (2.6 mm: tip 1.6 + seam 1) is raised to it."""
    search = Search(_goal(TWO, width='{between: ["3 mm", "20 mm"]}'), None, None)
    assert search.tip_width == pytest.approx(2.6e-3, rel=1e-12)
    assert (search.low, search.high, search.reason) == ({0: 0.003}, {0: 0.02}, {})
    assert search.u_of([0.003]) == [0.0] and search.u_of([0.02]) == [1.0]


def test_a_goal_asked_to_meet_no_targets_names_the_targets_key():
    with pytest.raises(GoalError) as caught:
        solve_goal(_goal(TWO), targets=[])
    (problem,) = caught.value.problems
    assert (problem.file, problem.path) == ("g.yaml", "targets")
    assert problem.message == "the goal has no targets to meet"


def _seam_goal(seam_range: str):
    one = '  - {pressure: "20 kPa", radius: "25 mm", tolerance: "2 %"}\n'
    text = design_text(targets=one).replace(
        'seam_width: "1 mm"', f"seam_width: {{between: {seam_range}}}"
    )
    return read_goal_text(text, "g.yaml")


def test_the_baseline_is_the_first_valid_of_the_middle_upper_and_lower_values():
    """The tip rule is read from a valid candidate: a 6.25 mm seam (the middle of 0.5-12 mm)
    in 12 mm tubes is valid; of 0.5-30 mm the middle (15.25) and upper (30) seams are wider
    than the tube, so the lower (0.5 mm) one is used. Tip = 1.6 mm + the seam."""
    assert Search(_seam_goal('["0.5 mm", "12 mm"]'), None, None).tip_width == pytest.approx(
        1.6e-3 + 6.25e-3, rel=1e-12
    )
    assert Search(_seam_goal('["0.5 mm", "30 mm"]'), None, None).tip_width == pytest.approx(
        1.6e-3 + 0.5e-3, rel=1e-12
    )


def test_a_goal_without_any_valid_baseline_reports_the_middle_candidates_problem():
    with pytest.raises(GoalError) as caught:
        Search(_seam_goal('["12 mm", "30 mm"]'), None, None)
    (problem,) = caught.value.problems
    assert problem.path == "network.tubes"
    assert "width 12 mm leaves less than the iron tip (1.6 mm) between seams of 21 mm" in str(
        problem
    )  # 21 mm: the middle of 12-30 mm, the first one tried


def test_tied_widths_leave_the_other_continuous_values_in_place():
    """Tied: one u for both widths, then the pitch angle's own u (0 to 20 deg)."""
    text = design_text(
        count=3,
        width='[{between: ["8 mm", "16 mm"]}, {between: ["10 mm", "14 mm"]}, "12 mm"]',
        alpha='{between: ["0 deg", "20 deg"]}',
        targets=TWO,
    )
    search = Search(read_goal_text(text, "g.yaml"), None, None)
    values = search.values([0.25, 0.5], (), tied=True)
    assert values == pytest.approx([0.011, 0.011, math.radians(10.0)], rel=1e-12)
    assert search.values([0.25, 0.5, 1.0], (), tied=False) == pytest.approx(
        [0.010, 0.012, math.radians(20.0)], rel=1e-12
    )


def test_a_free_width_in_a_repeat_pattern_is_a_width_for_the_tip_rule():
    """``tubes: {count, repeat: [...]}`` widths are tube widths too: a range starting at
    1 mm is cut at the tip like a plain width (and the tied-width rules apply)."""
    text = design_text(targets=TWO).replace(
        'tubes: {count: 4, width: "12 mm"}',
        'tubes: {count: 4, repeat: [{between: ["1 mm", "20 mm"]}, "12 mm"]}',
    )
    search = Search(read_goal_text(text, "g.yaml"), None, None)
    assert search_module.is_width(search.goal.free[0])
    assert search.reason == {0: "tip"}
    assert search.low[0] == pytest.approx(2.6e-3 + TIP_MARGIN, rel=1e-12)


def test_a_range_starting_at_the_tip_counts_as_cut_at_the_tip():
    """A lower bound equal to the tip (2.6 mm, within round-off) is the tip: the search
    starts just above it, so that no rounding puts a candidate below it."""
    search = Search(_goal(TWO, width='{between: ["2.6 mm", "20 mm"]}'), None, None)
    assert search.reason == {0: "tip"}
    assert search.low[0] > 2.6e-3
    low = Search(_goal(TWO, width='{between: ["2.60005 mm", "20 mm"]}'), None, None)
    assert low.reason == {0: "tip"} and low.low[0] == pytest.approx(2.6e-3 + TIP_MARGIN)
    above = Search(_goal(TWO, width='{between: ["2.6002 mm", "20 mm"]}'), None, None)
    assert above.reason == {} and above.low[0] == pytest.approx(2.6002e-3, rel=1e-12)


def test_the_tip_rule_is_width_minus_seam_at_least_the_tip():
    assert tip_fits(3.61e-3, 2e-3, 1.6e-3) and not tip_fits(3.59e-3, 2e-3, 1.6e-3)
    assert narrowest_width(2e-3, 1.6e-3) == pytest.approx(3.6e-3, rel=1e-15)
    assert tip_fits(narrowest_width(2e-3, 1.6e-3) + TIP_MARGIN, 2e-3, 1.6e-3)


def test_no_valid_candidate_costs_more_than_an_invalid_one():
    """The least squares must never prefer an invalid candidate: a valid one's residuals
    (here 1292 and -1544 tolerances: a 12 mm network, radius 33.9 mm, against 30 mm at
    0.01 % and 40 mm at 0.001 %) count at most PENALTY either way, what an invalid one costs."""
    goal = _goal(
        '  - {pressure: "20 kPa", radius: "30 mm", tolerance: "0.01 %"}\n'
        '  - {pressure: "20 kPa", radius: "40 mm", tolerance: "0.001 %"}\n'
    )
    search = Search(goal, None, None)
    values = search.values([0.5], ())
    _, results = search.evaluate(values, False)
    raw = [(r.achieved - r.target.wanted) / r.target.tolerance for r in results]
    assert raw[0] > PENALTY and raw[1] < -PENALTY
    vector = search.vector(values, False)
    assert np.all(np.abs(vector) <= PENALTY) and np.sign(vector).tolist() == [1.0, -1.0]


def test_discrete_choices_are_told_apart_by_the_cache():
    """Two combinations (patch on the recto or the verso) are two candidates: the signed
    curvature target is met only with the patch on the verso (curl towards the recto)."""
    from tubenet_cli.design.loader import load_design_text
    from tubenet_cli.network.predict import predict_network

    design, _ = load_design_text(design_text().replace("faces: recto", "faces: verso"))
    curvature = predict_network(design, [20e3], contact=False).states[0].chain.mean_curvature
    text = design_text(
        targets=f'  - {{pressure: "20 kPa", curvature: "{curvature:.6g} 1/m", tolerance: "1 %"}}\n'
    ).replace("faces: recto", "faces: {choose: [recto, verso]}")
    search = Search(read_goal_text(text, "g.yaml"), None, None)
    recto, verso = (search.evaluate(search.values([], (f,)), False)[1] for f in ("recto", "verso"))
    assert verso[0].miss < 0.01 and recto[0].miss > 100  # opposite curls
    assert search.count == 2
    found = solve_goal(read_goal_text(text, "g.yaml"))
    assert found.feasible and found.values == ["verso"]


def test_a_fit_stops_at_its_first_candidate_with_half_the_tolerance_to_spare(monkeypatch):
    """Docstring step 2: the least squares stops as soon as every target is met with
    GOOD_ENOUGH (half) of its tolerance to spare: the last candidate it predicts is the
    first such one, every earlier one missed by more."""
    from tubenet_cli.intent.search import GOOD_ENOUGH

    worst: list[float] = []
    real = search_module.measure_targets

    def recording(design, chosen, prediction, poses=None):
        results = real(design, chosen, prediction, poses)
        worst.append(max(r.miss for r in results))
        return results

    goal = _goal('  - {pressure: "20 kPa", radius: "30 mm", tolerance: "1 %"}\n')
    search = Search(goal, None, None)
    monkeypatch.setattr(search_module, "measure_targets", recording)
    values = search.fit((), [0.5], False, False, 1000)
    assert len(worst) >= 3 and worst[-1] <= GOOD_ENOUGH
    assert all(w > GOOD_ENOUGH for w in worst[:-1])
    assert search.evaluate(values, False)[1][0].miss == worst[-1]


@pytest.mark.parametrize(
    ("radius", "tolerance"), [("45 mm", "0.05 %"), ("25 mm", "0.2 %"), ("30 mm", "0.02 %")]
)
def test_a_one_width_fit_converges_like_gauss_newton(radius, tolerance):
    """One free width, one radius: a smooth scalar residual. With an accurate forward-
    difference Jacobian (a step of 1e-6 of the range) each trust-region iteration costs two
    predictions (the step and its difference) and the error is squared near the answer, so
    from 170-650 tolerances off, 4 iterations reach half a tolerance: at most 1 + 2 x 4 + 1
    predictions. (A Jacobian from a coarse difference converges linearly: 13-16.)"""
    target = f'  - {{pressure: "20 kPa", radius: "{radius}", tolerance: "{tolerance}"}}\n'
    search = Search(_goal(target), None, None)
    values = search.fit((), [0.5], False, False, 1000)
    assert search.evaluate(values, False)[1][0].miss <= 0.5
    assert search.count <= 10

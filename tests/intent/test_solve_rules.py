"""`tubenet design`'s documented rules: rounding, ranking, the combination limit, fabrication."""

from __future__ import annotations

import math

import pytest

from tests.factories import MM, make_design, make_tubes
from tests.intent.helpers import design_text
from tubenet_cli.design.goal import read_goal_text
from tubenet_cli.fabrication.preflight import preflight
from tubenet_cli.intent import solve
from tubenet_cli.intent.evaluate import TargetResult
from tubenet_cli.intent.search import GoalError, _round

CHOICES = design_text(
    alpha='{choose: ["0 deg", "20 deg"]}',
    targets='  - {pressure: "20 kPa", radius: "40 mm", tolerance: "50 %"}\n',
).replace("faces: recto", "faces: {choose: [recto, verso]}")


def test_values_are_rounded_to_what_a_maker_sets():
    """0.01 mm for lengths, 0.01 deg for angles, 4 significant digits otherwise."""
    goal = read_goal_text(
        design_text(width='{between: ["4 mm", "2 cm"]}', alpha='{between: ["0 deg", "30 deg"]}')
        .replace('"5 mN*m"', '{between: ["1 mN*m", "9 mN*m"]}'),
        "g.yaml",
    )  # fmt: skip
    kinds = {p.kind: p for p in goal.free}
    assert _round(kinds["length"], 5.4321e-3) == pytest.approx(5.43e-3, abs=1e-15)
    assert _round(kinds["angle"], math.radians(12.34567)) == pytest.approx(
        math.radians(12.35), abs=1e-15
    )
    assert _round(kinds["bending_stiffness"], 1.234567e-3) == 1.235e-3


def _met(miss):
    return (TargetResult(None, 1.0, miss, 1.0 - miss),)  # type: ignore[arg-type]


def test_a_candidate_that_meets_every_target_outranks_any_that_misses():
    two_widths = make_design(tubes=make_tubes([10 * MM, 14 * MM] * 2))
    one_width = make_design(tubes=make_tubes([12 * MM] * 4))
    met = solve._rank(([], two_widths, _met(0.9)))
    missed = solve._rank(([], one_width, _met(1.05)))
    assert met < missed
    assert met[0] == 0 and missed == (1, 1.05)
    assert solve._rank(([], None, ())) > missed
    # among met candidates the simplest wins: one width before two
    assert solve._rank(([], one_width, _met(0.99))) < met


def test_the_combination_limit_is_inclusive(monkeypatch):
    goal = read_goal_text(CHOICES, "g.yaml")  # 2 x 2 = 4 combinations, nothing continuous
    monkeypatch.setattr(solve, "MAX_COMBINATIONS", 3)
    with pytest.raises(GoalError) as caught:
        solve.solve_goal(goal)
    (problem,) = caught.value.problems
    assert problem.message == (
        "4 combinations of the discrete free parameters; at most 3 are searched: narrow the choices"
    )
    assert (problem.path, problem.line, problem.column) == ("network.pitch_angle", 10, 16)
    assert str(caught.value) == str(problem)
    monkeypatch.setattr(solve, "MAX_COMBINATIONS", 4)
    said: list[str] = []
    found = solve.solve_goal(goal, progress=said.append)
    assert found.feasible and said[:1] == ["combination 1/4"]
    assert not preflight(found.design).errors  # the answer passes validate's checks
    assert not any("fails the fabrication checks" in s for s in said)


def test_progress_names_the_combination_and_the_contact_check():
    two = CHOICES.replace("faces: {choose: [recto, verso]}", "faces: recto")
    said: list[str] = []
    solve.solve_goal(read_goal_text(two, "g.yaml"), progress=said.append)
    assert said[0] == "combination 1/2" and "combination 2/2" in said
    assert said[-1] == "checking with contact"

"""`tubenet design`'s documented steps read back: the contact checks and refits (progress on
stderr), the simplicity key, and free widths tried tied and untied (module docstring)."""

from __future__ import annotations

import pytest

from tests.factories import MM, make_design, make_tubes
from tests.intent.helpers import design_text
from tubenet_cli.design.goal import read_goal_text
from tubenet_cli.intent import solve

TWO = (
    '  - {pressure: "20 kPa", radius: "25 mm", tolerance: "2 %"}\n'
    '  - {pressure: "20 kPa", radius: "40 mm", tolerance: "4 %"}\n'
)


def _goal(targets, width='{between: ["8 mm", "16 mm"]}', count=4, pressure="20 kPa"):
    text = design_text(count=count, width=width, targets=targets)
    return read_goal_text(text.replace('["20 kPa"]', f'["{pressure}"]'), "g.yaml")


@pytest.mark.parametrize("checks", [solve.CONTACT_CHECKS, 1])
def test_an_infeasible_goal_minimises_then_checks_the_best_candidates_with_contact(
    checks, monkeypatch
):
    """Three least-squares starts and the minimax answer, none meeting both targets: the
    minimax step runs once and the best ``CONTACT_CHECKS`` of the four are checked."""
    monkeypatch.setattr(solve, "CONTACT_CHECKS", checks)
    said: list[str] = []
    found = solve.solve_goal(_goal(TWO), progress=said.append)
    assert not found.feasible
    assert said == ["fitting", "minimising the worst miss"] + ["checking with contact"] * checks


def test_a_candidate_whose_seams_touch_is_refitted_with_contact():
    """At 3000 kPa the seams of 8-16 mm tubes touch: each checked candidate that misses
    with contact is refitted with contact, and the answer is measured with contact."""
    target = '  - {pressure: "3000 kPa", radius: "20 mm", tolerance: "1 %"}\n'
    said: list[str] = []
    found = solve.solve_goal(_goal(target, pressure="3000 kPa"), progress=said.append)
    assert all(r.in_contact > 0 for r in found.results)
    checks = said.count("checking with contact")
    assert checks == solve.CONTACT_CHECKS
    assert said[1:] == ["checking with contact", "refitting with contact"] * checks


def test_simplicity_counts_distinct_widths_and_patches():
    """(distinct widths, distinct patches, -narrowest width), counted here by hand."""
    widths = make_design(tubes=make_tubes([10 * MM, 12 * MM, 10 * MM, 12 * MM]))
    assert solve.simplicity(widths) == (2, 0, -10 * MM)
    near = make_design(tubes=make_tubes([12 * MM, 12 * MM + 1e-9, 12.01 * MM]))
    assert solve.simplicity(near)[0] == 2  # 1 nm is the same width, 0.01 mm is not
    tubes = make_tubes([12 * MM] * 2, patch_faces=["verso"], patch_b=5e-3)
    tubes += make_tubes([12 * MM] * 2, patch_faces=["verso"], patch_b=8e-3, start=2)
    patched = make_design(tubes=tubes)
    assert solve.simplicity(patched) == (1, 2, -12 * MM)
    same = make_tubes([12 * MM] * 4, patch_faces=["verso"], patch_b=5e-3)
    assert solve.simplicity(make_design(tubes=same)) == (1, 1, -12 * MM)


def test_two_free_widths_that_can_share_a_value_end_on_one_width():
    """A common width inside both ranges meets the radius: the tied fit finds it, and the
    simplest answer (one width) wins over any untied one."""
    found = solve.solve_goal(
        _goal(
            '  - {pressure: "20 kPa", radius: "30 mm", tolerance: "2 %"}\n',
            width='[{between: ["8 mm", "16 mm"]}, {between: ["11 mm", "15 mm"]}]',
            count=2,
        )
    )
    assert found.feasible
    assert found.values[0] == found.values[1]
    assert solve.simplicity(found.design)[0] == 1


def test_two_free_widths_are_also_fitted_untied():
    """Ranges that overlap only on 11-12 mm: no common width curls as little as a 45 mm
    radius asks (wider tubes curl tighter), the untied fit (a narrower first tube) does."""
    goal = _goal(
        '  - {pressure: "20 kPa", radius: "45 mm", tolerance: "2 %"}\n',
        width='[{between: ["8 mm", "12 mm"]}, {between: ["11 mm", "16 mm"]}]',
        count=2,
    )
    tied = solve.solve_goal(
        _goal(
            '  - {pressure: "20 kPa", radius: "45 mm", tolerance: "2 %"}\n',
            width='{between: ["11 mm", "12 mm"]}',
            count=2,
        )
    )
    assert not tied.feasible  # one common width in 11-12 mm cannot meet it
    found = solve.solve_goal(goal)
    assert found.feasible
    assert found.values[0] < 11e-3 <= found.values[1]


def test_a_near_miss_with_contact_does_not_end_the_contact_checks():
    """The best candidate misses by less than twice its tolerance (1.8): not met, so the
    other candidates are still checked (all ``CONTACT_CHECKS`` of them)."""
    said: list[str] = []
    found = solve.solve_goal(
        _goal(
            '  - {pressure: "20 kPa", radius: "25 mm", tolerance: "2 %"}\n',
            width='[{between: ["8 mm", "12 mm"]}, {between: ["11 mm", "16 mm"]}]',
            count=2,
        ),
        progress=said.append,
    )
    assert 1.0 < found.worst < 2.0
    assert said.count("checking with contact") == solve.CONTACT_CHECKS


def test_when_every_candidate_fails_the_fabrication_checks_the_best_is_still_returned():
    """A 100 mm bed is too small for a 200 mm network: every candidate meets the radius but
    fails ``validate``'s checks; the answer is the best of them (validate names why)."""
    from tubenet_cli.fabrication.preflight import preflight

    text = design_text(
        width='{between: ["8 mm", "16 mm"]}',
        targets='  - {pressure: "20 kPa", radius: "40 mm", tolerance: "50 %"}\n',
    )
    goal = read_goal_text(text + 'rig: {bed_size: ["100 mm", "100 mm"]}\n', "g.yaml")
    said: list[str] = []
    found = solve.solve_goal(goal, progress=said.append)
    assert found.feasible
    assert any(p.path == "rig.bed_size" for p in preflight(found.design).errors)
    failing = said.count("a candidate fails the fabrication checks; trying the next")
    assert failing == said.count("checking with contact") >= 1


def test_every_start_is_fitted_while_the_targets_are_missed(monkeypatch):
    """Docstring step 2: from the centre, and while a target is still missed (here by 1.8
    tolerances at best) from the corners 0.25 and 0.75 too, tied and untied; a goal met
    from the centre is fitted once (tied, and untied)."""
    from tubenet_cli.intent.search import Search

    starts: list[tuple] = []
    real = Search.fit

    def recording(self, combo, start, contact, tied, nfev):
        starts.append((tuple(start), tied, contact))
        return real(self, combo, start, contact, tied, nfev)

    monkeypatch.setattr(Search, "fit", recording)
    near = '  - {pressure: "20 kPa", radius: "25 mm", tolerance: "2 %"}\n'
    widths = '[{between: ["8 mm", "12 mm"]}, {between: ["11 mm", "16 mm"]}]'
    found = solve.solve_goal(_goal(near, width=widths, count=2))
    assert 1.0 < found.worst < 2.0
    corners = [(0.5,), (0.25,), (0.75,)]
    assert starts == [(s, True, False) for s in corners] + [(s * 2, False, False) for s in corners]
    starts.clear()
    met = solve.solve_goal(_goal(near.replace("2 %", "50 %"), width=widths, count=2))
    assert met.feasible and starts == [((0.5,), True, False), ((0.5, 0.5), False, False)]


def test_a_goal_whose_every_fitted_candidate_is_invalid_names_the_centres_problem():
    """Seams of 0.5-100 mm in 12 mm tubes: the baseline (0.5 mm) is valid, but every start
    (25.4, 50.25, 75.1 mm) is wider than the tube and least squares cannot leave the flat
    penalty: no valid candidate, and the error is the best-ranked one's, the centre's."""
    text = design_text(
        targets='  - {pressure: "20 kPa", radius: "25 mm", tolerance: "2 %"}\n'
    ).replace('seam_width: "1 mm"', 'seam_width: {between: ["0.5 mm", "100 mm"]}')
    with pytest.raises(solve.GoalError) as caught:
        solve.solve_goal(read_goal_text(text, "g.yaml"))
    (problem,) = caught.value.problems
    assert (problem.file, problem.path) == ("g.yaml", "network.tubes")
    assert problem.message.endswith(
        "width 12 mm leaves less than the iron tip (1.6 mm) between seams of 50.2 mm"
    )  # 50.25 mm: the centre of 0.5-100 mm

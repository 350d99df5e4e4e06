"""`tubenet design`'s output as intent assembles it: the text, or why there is none."""

from __future__ import annotations

import dataclasses

import pytest

from tests.intent.test_solve_rules import CHOICES
from tubenet_cli.design.errors import Problem
from tubenet_cli.design.goal import read_goal_text
from tubenet_cli.fabrication import preflight as preflight_module
from tubenet_cli.intent import document, solve


@pytest.fixture(scope="module")
def goal():
    return read_goal_text(CHOICES, "g.yaml")


def test_a_met_goal_gives_the_text_under_its_header_checked_once(goal, monkeypatch):
    calls = []
    real = preflight_module.preflight
    monkeypatch.setattr(
        preflight_module, "preflight", lambda *a, **k: calls.append(1) or real(*a, **k)
    )
    said: list[str] = []
    found = document.solved_document(goal, ".", "<solved design>", said.append)
    assert found.problems == () and found.warnings == () and not found.wrote_now
    assert found.text is not None and found.text.startswith(
        "# Solved by `tubenet design` from g.yaml"
    )
    assert "choose" not in found.text  # every free value written in
    assert said[0] == "2 free parameter(s): network.pitch_angle, network.stiffening.faces"
    assert found.done.startswith("all 1 target(s) met; ") and found.done.endswith(" candidates")
    # the search checked fabrication on its answer: the written text is not checked again
    assert len(calls) == 1
    assert solve.solve_goal(goal).fabricable


def test_an_answer_that_failed_fabrication_is_refused_with_its_errors(goal, monkeypatch):
    real = solve.solve_goal
    monkeypatch.setattr(
        solve, "solve_goal", lambda *a, **k: dataclasses.replace(real(*a, **k), fabricable=False)
    )
    burnt = Problem("<solved design>", "network", "the iron burns a dot", severity="error")
    real_preflight = preflight_module.preflight

    def failing(design, text=True):
        result = real_preflight(design, text=text)
        return dataclasses.replace(result, problems=(*result.problems, burnt))

    monkeypatch.setattr(preflight_module, "preflight", failing)
    found = document.solved_document(goal, ".", "<solved design>", lambda m: None)
    assert found.text is None
    assert [str(p) for p in found.problems][-2:] == [
        "<solved design>: network: the iron burns a dot",
        "g.yaml: no design written",
    ]

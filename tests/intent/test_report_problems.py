"""intent.target_report: located misses, the contact reason with its number, header replacement."""

from __future__ import annotations

from types import SimpleNamespace

from tests.intent.helpers import design_text
from tubenet_cli.design.goal import read_goal_text
from tubenet_cli.design.loader import load_design_text
from tubenet_cli.intent.evaluate import TargetResult
from tubenet_cli.intent.target_report import (
    HEADER_START,
    infeasible_problems,
    missed_problems,
    with_header,
)

HELIX = '  - {pressure: "20 kPa", helix: {radius: "30 mm", pitch: "100 mm"}, tolerance: "5 %"}\n'


def _missed(text):
    design, _ = load_design_text(text, "g.yaml")
    (target,) = design.targets
    result = TargetResult(target, (0.02, 0.09), 3.0, -0.5, in_contact=2, curvature=-123.456)
    return design, result


def test_a_missed_target_is_located_at_its_list_item():
    text = design_text(alpha='"25 deg"', targets=HELIX)
    design, result = _missed(text)
    (problem,) = missed_problems((result,), read_goal_text(text, "g.yaml"))
    assert (problem.file, problem.path, problem.line, problem.column) == (
        "g.yaml",
        "targets[0]",
        14,
        5,
    )
    assert problem.message.startswith("helix at 20 kPa missed: wanted ")


def test_contact_reason_carries_the_curvature_and_the_ratio_for_a_helix():
    text = design_text(alpha='"25 deg"', targets=HELIX)
    design, result = _missed(text)
    solution = SimpleNamespace(bounds=(), design=design, results=(result,), tip_width=0.0026)
    (problem,) = infeasible_problems(read_goal_text(text, "g.yaml"), solution, {})
    assert "2 seams touch at 20 kPa: contact caps the curvature near 123.5 1/m" in problem.message
    assert "for B+/B- = 12.5" in problem.message and (problem.line, problem.column) == (14, 5)


def test_a_new_header_replaces_the_old_one_and_its_target_lines():
    old = (
        "# yaml-language-server: $schema=x\n"
        f"{HEADER_START}old.yaml (12 candidates).\n"
        "# t0: radius at 20 kPa: wanted 30 mm; achieved 29 mm; margin 1 mm\n"
        "# my own comment\n"
        "format: 1\n"
    )
    new = f"{HEADER_START}new.yaml (3 candidates).\n# t0: radius: wanted x; achieved y; margin z\n"
    assert with_header(old, new) == (
        "# yaml-language-server: $schema=x\n" + new + "# my own comment\nformat: 1\n"
    )


def test_predict_json_targets_carry_the_result_in_the_target_units():
    """helix in mm: (radius, pitch) and the margin x 1e3; seams in contact as counted."""
    from tubenet_cli.intent.target_report import targets_to_dicts

    text = design_text(alpha='"25 deg"', targets=HELIX)
    _, result = _missed(text)
    (row,) = targets_to_dicts((result,))
    assert row["units"] == "mm" and row["quantity"] == "helix" and row["pressure_kpa"] == 20.0
    assert row["achieved"] == [20.0, 90.0] and row["margin"] == -500.0
    assert row["wanted"] == [30.0, 100.0] and row["normalised_miss"] == 3.0
    assert row["seams_in_contact"] == 2 and row["ok"] is False


def test_wanted_and_achieved_texts_name_the_load_case_and_the_missing_value():
    from dataclasses import replace

    from tubenet_cli.intent.target_report import achieved_text, wanted_text

    load = '  - {pressure: "20 kPa", load: {case: pull, force: "1 N", span: "50 mm"}, tolerance: "2 %"}\n'
    design, _ = load_design_text(design_text(targets=load), "g.yaml")
    (target,) = design.targets
    assert wanted_text(target) == "span 50 mm ± 2 % (pull, 1 N)"
    found = TargetResult(target, 0.0512, 0.6, 0.0004)
    assert achieved_text(found) == "51.2 mm"
    assert achieved_text(replace(found, achieved=None)) == "-"

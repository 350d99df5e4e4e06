"""`tubenet design`: round trips from shipped designs, infeasible and contradictory goals,
determinism, and the solved designs in designs/ checked by predict and validate --targets."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from tests.intent.helpers import design_text
from tubenet_cli.cli import main
from tubenet_cli.design.loader import load_design, load_design_text
from tubenet_cli.network.predict import predict_network

ROOT = Path(__file__).resolve().parents[2]
SOLVED = [ROOT / "designs" / f"{n}.yaml" for n in ("lifter", "gripper", "j-finger", "helix-20x60")]


def _design(tmp_path, text, name="goal.yaml"):
    goal = tmp_path / name
    goal.write_text(text)
    out = tmp_path / "solved.yaml"
    result = CliRunner().invoke(main, ["design", str(goal), "-o", str(out)])
    return result, out


def test_round_trip_of_a_shipped_design_width(tmp_path):
    # predict the shipped design, free its width around the value, design back
    shipped = ROOT / "designs" / "patch-ratio-25.yaml"
    state = predict_network(load_design(shipped), [20e3]).states[0]  # open: rolls from 27 kPa
    radius_mm = state.chain.radius * 1e3
    text = shipped.read_text().replace(
        'tubes: {count: 10, width: "15 mm"}',
        'tubes: {count: 10, width: {between: ["11 mm", "19 mm"]}}',
    )
    text += (
        f'targets:\n  - {{pressure: "20 kPa", radius: "{radius_mm!r} mm", tolerance: "0.5 %"}}\n'
    )
    result, out = _design(tmp_path, text)
    assert result.exit_code == 0, result.output
    design = load_design(out)
    assert [t.width for t in design.network.tubes] == pytest.approx([0.015] * 10, abs=1e-4)
    assert "# targets[0]: radius at 20 kPa: wanted" in out.read_text()
    check = CliRunner().invoke(main, ["validate", "--targets", str(out)])
    assert check.exit_code == 0, check.output


def test_round_trip_of_the_shipped_helix(tmp_path):
    shipped = ROOT / "designs" / "helix.yaml"
    ((name, helix),) = predict_network(load_design(shipped), [60e3]).states[0].helices
    text = (
        shipped.read_text()
        .replace('width: "10 mm"', 'width: {between: ["8 mm", "13 mm"]}')
        .replace('pitch_angle: "25 deg"', 'pitch_angle: {between: ["15 deg", "35 deg"]}')
    )
    text += (
        f'targets:\n  - pressure: "60 kPa"\n    helix: {{radius: "{helix.radius * 1e3!r} mm", '
        f'pitch: "{helix.pitch * 1e3!r} mm"}}\n    tolerance: "1 %"\n'
    )
    result, out = _design(tmp_path, text)
    assert result.exit_code == 0, result.output
    design = load_design(out)
    assert design.network.tubes[0].width == pytest.approx(0.010, abs=2e-4)
    assert design.network.zones[0].pitch_angle == pytest.approx(math.radians(25), abs=0.01)
    for command in ("svg", "gcode"):
        assert CliRunner().invoke(main, [command, str(out)]).exit_code == 0


def test_round_trip_of_a_graded_profile_from_predict_json(tmp_path):
    # the wanted profile is predict's own centre_line_mm (JSON data) of the shipped graded
    # design (contact searched up to 40 kPa only, to keep the test fast)
    from tubenet_cli.network.prediction_report import to_dict

    shipped = ROOT / "designs" / "graded-widths.yaml"
    prediction = predict_network(load_design(shipped), [40e3], contact_up_to=40e3)
    line = to_dict(prediction)["pressures"][0]["network"]["centre_line_mm"]
    widths = ["8", "10", "12"]  # three free widths, the others as shipped
    free = ", ".join(f'{{between: ["{int(w) - 2} mm", "{int(w) + 2} mm"]}}' for w in widths)
    free += ', "14 mm", "16 mm", "18 mm"'
    text = shipped.read_text().replace(
        'width: ["8 mm", "10 mm", "12 mm", "14 mm", "16 mm", "18 mm"]', f"width: [{free}]"
    )
    points = ", ".join(f"[{x!r}, {y!r}]" for x, y in line)
    text += (
        f'targets:\n  - {{pressure: "40 kPa", profile: {{points: [{points}]}}, '
        'tolerance: "0.3 mm"}\n'
    )
    result, out = _design(tmp_path, text)
    assert result.exit_code == 0, result.output
    from tubenet_cli.intent.evaluate import evaluate_targets
    from tubenet_cli.intent.target_report import targets_to_dicts

    (target,) = targets_to_dicts(evaluate_targets(load_design(out)))
    assert target["ok"] and target["achieved"] <= 0.3
    assert target["max_distance_mm"] >= target["achieved"]


def test_infeasible_goal_names_the_nearest_value_and_the_bound(tmp_path):
    text = design_text(
        width='{between: ["8 mm", "16 mm"]}',
        targets='  - {pressure: "20 kPa", radius: "300 mm", tolerance: "2 %"}\n',
    )
    result, out = _design(tmp_path, text)
    assert result.exit_code == 1 and not out.exists()
    assert "goal.yaml:14:5: targets[0]: cannot be met: wanted 300 mm ± 2 %, nearest achievable" in (
        result.stderr
    )
    assert 'network.tubes.width sits on its lower bound "8 mm" (line 9)' in result.stderr


def test_infeasible_goal_names_the_iron_tip_limit(tmp_path):
    text = design_text(
        width='{between: ["1 mm", "4 mm"]}',
        targets='  - {pressure: "20 kPa", radius: "900 mm", tolerance: "2 %"}\n',
    )
    result, _ = _design(tmp_path, text)
    assert result.exit_code == 1
    assert "the iron tip (1.6 mm) with 1 mm seams limits widths to >= 2.6 mm" in result.stderr


def test_contradictory_targets_are_told_apart_from_limits(tmp_path):
    text = design_text(
        width='{between: ["8 mm", "16 mm"]}',
        targets='  - {pressure: "20 kPa", radius: "25 mm", tolerance: "2 %"}\n'
        '  - {pressure: "20 kPa", radius: "40 mm", tolerance: "2 %"}\n',
    )
    result, _ = _design(tmp_path, text)
    assert result.exit_code == 1
    assert result.stderr.count("alone it can be met") == 2
    assert "it contradicts the other targets" in result.stderr


def test_results_are_identical_run_to_run(tmp_path):
    goal = ROOT / "designs" / "goals" / "helix-20x60.yaml"
    runs = [CliRunner().invoke(main, ["design", str(goal), "-q"]) for _ in range(2)]
    assert runs[0].exit_code == 0 and runs[0].stdout == runs[1].stdout
    assert 'pitch_angle: "' in runs[0].stdout and "{between" not in runs[0].stdout


@pytest.mark.parametrize("path", SOLVED, ids=lambda p: p.stem)
def test_solved_designs_meet_their_targets(path):
    result = CliRunner().invoke(main, ["validate", "--targets", "--strict", str(path)])
    assert result.exit_code == 0, result.output
    goal = yaml.safe_load((ROOT / "designs" / "goals" / path.name).read_text())
    assert goal["targets"] == yaml.safe_load(path.read_text())["targets"]  # targets kept


def test_predict_shows_the_targets_and_validate_fails_a_missed_one(tmp_path):
    path = ROOT / "designs" / "lifter.yaml"
    table = CliRunner().invoke(main, ["predict", str(path)])
    assert (
        "targets" in table.stdout and "shrink ratio 0.7" in table.stdout and " yes" in table.stdout
    )
    target, load = json.loads(CliRunner().invoke(main, ["predict", str(path), "--json"]).stdout)[
        "targets"
    ]
    assert load["quantity"] == "load" and load["ok"] and load["units"] == "mm"
    design, _ = load_design_text(path.read_text())
    state = predict_network(design, [60e3]).states[0]
    assert target["achieved"] == state.chain.shrink_ratio  # full precision, same figure
    assert target["margin"] == pytest.approx(0.01 - abs(state.chain.shrink_ratio - 0.7))
    missed = tmp_path / "missed.yaml"
    missed.write_text(path.read_text().replace("shrink_ratio: 0.7", "shrink_ratio: 0.5"))
    result = CliRunner().invoke(main, ["validate", "--targets", str(missed)])
    assert result.exit_code == 1 and "targets[0]: shrink_ratio at 60 kPa missed" in result.stdout
    assert CliRunner().invoke(main, ["validate", str(missed)]).exit_code == 0


def test_contact_is_named_when_it_caps_the_curvature(tmp_path):
    text = design_text(
        width='{between: ["10 mm", "14 mm"]}',
        targets='  - {pressure: "2400 kPa", radius: "3 mm", tolerance: "5 %"}\n',
    )
    result, _ = _design(tmp_path, text)
    assert result.exit_code == 1
    assert "seams touch at 2400 kPa: contact caps the curvature near" in result.stderr
    assert "for B+/B- = 12.5" in result.stderr  # 5 mN*m patch / 0.4 mN*m tpu-nylon-160


def test_an_infeasible_goal_minimises_the_worst_miss():
    from tubenet_cli.design.goal import goal_design, read_goal_text
    from tubenet_cli.intent.evaluate import evaluate_targets, worst_miss
    from tubenet_cli.intent.solve import solve_goal

    goal = read_goal_text(
        design_text(
            width='{between: ["8 mm", "16 mm"]}',
            targets='  - {pressure: "20 kPa", radius: "25 mm", tolerance: "2 %"}\n'
            '  - {pressure: "20 kPa", radius: "40 mm", tolerance: "4 %"}\n',
        )
    )
    best = solve_goal(goal)
    assert not best.feasible
    # each target met alone is a worse compromise for the pair than the answer
    for i in (0, 1):
        solo = solve_goal(goal, targets=[i])
        both = evaluate_targets(goal_design(goal, solo.values)[0])
        assert best.worst <= worst_miss(both) + 1e-9
    # the minimax balances the two normalised misses (one free value, opposite pulls)
    first, second = (r.miss for r in best.results)
    assert first == pytest.approx(second, rel=0.05)


def test_re_solving_a_solved_design_keeps_one_header():
    result = CliRunner().invoke(main, ["design", str(ROOT / "designs" / "lifter.yaml"), "-q"])
    assert result.exit_code == 0, result.output
    assert result.stdout.count("# Solved by `tubenet design`") == 1
    assert result.stdout.splitlines()[0].startswith("# yaml-language-server")

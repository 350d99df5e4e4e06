"""``cone_angle`` and ``height`` targets: refused on strips, measured on cones, met by design."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from click.testing import CliRunner

from tubenet_cli.cli import main
from tubenet_cli.design.errors import DesignError
from tubenet_cli.design.loader import load_design_text
from tubenet_cli.design.radial import load_radial
from tubenet_cli.intent.radial_targets import cone_targets
from tubenet_cli.network.cone import predict_cone

ROOT = Path(__file__).resolve().parents[2]
TARGET = '\ntargets:\n  - {pressure: "50 kPa", cone_angle: "%s", tolerance: "1 deg"}\n'


def test_a_cone_target_on_a_strip_design_is_refused_with_its_line():
    text = (ROOT / "designs" / "paper-12-tubes.yaml").read_text()
    text = text.rstrip() + TARGET % "85 deg"
    with pytest.raises(DesignError) as caught:
        load_design_text(text, "strip.yaml")
    (problem,) = [p for p in caught.value.problems if p.severity == "error"]
    assert problem.path == "targets[0].cone_angle" and problem.line == len(text.splitlines())
    assert "needs `network.layout: radial`" in problem.message


def test_a_strip_target_on_a_radial_design_is_refused(write_radial):
    extra = '\ntargets:\n  - {pressure: "50 kPa", radius: "50 mm", tolerance: "1 mm"}\n'
    with pytest.raises(DesignError) as caught:
        load_radial(write_radial(extra=extra))
    assert "takes cone_angle and height targets only" in str(caught.value)


def test_cone_targets_read_the_prediction(write_radial):
    extra = TARGET % "85 deg" + '  - {pressure: "50 kPa", height: "80 mm", tolerance: "5 %"}\n'
    design, _ = load_radial(write_radial(extra=extra))
    angle, height = cone_targets(design)
    state = predict_cone(design, [50e3]).states[0]
    assert angle.achieved == pytest.approx(math.radians(state.apex_deg), rel=1e-12)
    assert height.achieved == pytest.approx(state.height, rel=1e-12)
    assert angle.miss == pytest.approx(abs(state.apex_deg - 85.0) / 1.0, rel=1e-9)


def test_design_meets_a_cone_angle_by_the_outer_radius(write_radial, tmp_path):
    goal = write_radial(
        "goal.yaml", extra=TARGET % "85 deg", outer_radius='{between: ["120 mm", "200 mm"]}'
    )
    out = tmp_path / "solved.yaml"
    result = CliRunner().invoke(main, ["design", goal, "-o", str(out)])
    assert result.exit_code == 0, result.output
    solved, _ = load_radial(str(out))
    assert 0.120 <= solved.radial.rho_out <= 0.200
    state = predict_cone(solved, [50e3]).states[0]
    assert abs(state.apex_deg - 85.0) <= 1.0
    check = CliRunner().invoke(main, ["validate", "--targets", str(out)])
    assert check.exit_code == 0, check.output


def test_an_unreachable_height_writes_nothing(write_radial, tmp_path):
    extra = '\ntargets:\n  - {pressure: "50 kPa", height: "500 mm", tolerance: "1 %"}\n'
    goal = write_radial("goal.yaml", extra=extra, spokes="{choose: [96, 120]}")
    out = tmp_path / "solved.yaml"
    result = CliRunner().invoke(main, ["design", goal, "-o", str(out)])
    assert result.exit_code == 1 and not out.exists()
    assert "targets[0]: height at 50 kPa missed: wanted 500 mm" in result.output


def test_validate_lists_the_free_parameters_of_a_radial_goal(write_radial):
    goal = write_radial("goal.yaml", extra=TARGET % "85 deg", spokes="{between: [90, 100]}")
    result = CliRunner().invoke(main, ["validate", goal])
    assert result.exit_code == 0, result.output
    assert "network.spokes: free parameter, between 90 and 100" in result.output

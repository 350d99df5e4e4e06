"""The rolled shape where it is reported: predict --json and table, the plot, the 3-D surface."""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import pytest
import trimesh
from click.testing import CliRunner

from tubenet_cli.cli import main
from tubenet_cli.design import load_design
from tubenet_cli.design.radial import is_radial_file
from tubenet_cli.mechanics.roll_up import roll_up
from tubenet_cli.network.overlap import find_overlaps
from tubenet_cli.network.plot import build_figure, placed_sheets, unreachable_notes
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.surface import export_bytes
from tubenet_cli.network.watertight import network_surface

DESIGNS = Path(__file__).resolve().parents[2] / "designs"
PAPER = str(DESIGNS / "paper-12-tubes.yaml")


def _predict(*args):
    result = CliRunner().invoke(main, ["predict", PAPER, *args])
    assert result.exit_code == 0, result.output
    return result


def test_json_reports_the_rolled_shape_and_its_contacts():
    data = json.loads(_predict("-p", "5kPa", "-p", "30kPa", "--json").stdout)
    low, high = data["pressures"]
    assert low["self_contact"]["rolled"] is False and low["self_contact"]["contacts"] == []
    assert low["network"]["centre_line_mm"] == low["self_contact"]["unrolled_centre_line_mm"]
    sc = high["self_contact"]
    assert sc["rolled"] is True and sc["first_self_contact_kpa"] == pytest.approx(14.78, abs=0.01)
    forces = [c["force_n_per_m"] for c in sc["contacts"]]
    assert forces and min(forces) > 0 and any(f != float(f"{f:.4g}") for f in forces)
    assert {"tube_a", "tube_b", "gap_mm", "point_a_mm", "point_b_mm"} <= set(sc["contacts"][0])
    assert all(c["tube_b"] >= c["tube_a"] + 2 for c in sc["contacts"])
    assert sc["balance_residual_n_m_per_m"] < 1e-8
    rolled, unrolled = (
        np.array(high["network"]["centre_line_mm"]),
        np.array(sc["unrolled_centre_line_mm"]),
    )
    assert rolled.shape == unrolled.shape and np.max(np.abs(rolled - unrolled)) > 1.0  # mm
    (closes,) = [w for w in high["warnings"] if w["code"] == "network-closes"]
    assert "rolls up from 14.78 kPa" in closes["message"] and "not reached" not in closes["message"]
    assert closes["tubes"] == [11] and closes["threshold_kpa"] == pytest.approx(14.78, abs=0.01)


def test_the_table_says_which_tubes_touch():
    text = _predict("-p", "30kPa").stdout
    (line,) = [ln for ln in text.splitlines() if ln.startswith("rolls up at 30 kPa")]
    assert "tubes touching 0/8 7.075 N/m" in line


@pytest.fixture(scope="module")
def paper_rolled():
    design = load_design(PAPER)
    return design, roll_up(predict_network(design, [5e3, 30e3]), design)


def test_the_plot_draws_the_rolled_shape_without_overlaps(paper_rolled):
    design, prediction = paper_rolled
    state = prediction.states[1]
    hit = find_overlaps(state.chain.vertices, placed_sheets(design, state))
    assert not hit.any  # the drawn outlines do not pass through each other
    assert unreachable_notes(design, state) == []
    fig = build_figure(prediction, design)
    panels = fig.axes[:2]
    assert "rolled up: 4 contacts" in panels[1].get_xlabel()
    assert "NOT REACHABLE" not in panels[1].get_xlabel()
    assert panels[1].get_title(loc="center") == "30 kPa"
    assert len([ln for ln in panels[1].get_lines() if ln.get_marker() == "x"]) == 4


DESIGN_FILES = [p for p in sorted(DESIGNS.glob("*.yaml")) if not is_radial_file(str(p))]


@pytest.mark.parametrize("path", DESIGN_FILES, ids=lambda p: p.stem)
def test_every_shipped_design_that_rolls_exports_one_watertight_body(path):
    design = load_design(path)
    state = roll_up(predict_network(design, [max(design.pressures)]), design).states[0]
    if not state.self_contact.rolled:
        assert state.self_contact.contacts == ()
        return
    mesh = trimesh.load(
        io.BytesIO(export_bytes(network_surface(design, state), "stl")), file_type="stl"
    )
    mesh.merge_vertices()
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.body_count == 1
    # rolling makes no tube pass through another: the only overlaps drawn are those of
    # neighbours already touching in the unrolled prediction (drawn with their free shapes)
    unrolled = predict_network(design, [max(design.pressures)]).states[0]
    pairs = find_overlaps(state.chain.vertices, placed_sheets(design, state)).pairs
    before = find_overlaps(unrolled.chain.vertices, placed_sheets(design, unrolled)).pairs
    assert set(pairs) <= {p for p in before if p[1] == p[0] + 1}


def test_a_network_beyond_the_roll_up_cap_says_its_roll_is_not_solved(monkeypatch):
    """Above ROLL_UP_MAX_TUBES the chain stays as predicted and the notice says why."""
    from tubenet_cli.mechanics import roll_up as ru
    from tubenet_cli.notices import CLOSED, ROLL_UP_NOT_SOLVED, as_dict

    design = load_design(PAPER)
    prediction = predict_network(design, [30e3])
    assert any(n.code == CLOSED for n in prediction.states[0].warnings)
    monkeypatch.setattr(ru, "ROLL_UP_MAX_TUBES", 11)  # paper-12-tubes has 12
    (state,) = roll_up(prediction, design).states
    assert state.self_contact is None and state.chain == prediction.states[0].chain
    (notice,) = [n for n in state.warnings if n.code == ROLL_UP_NOT_SOLVED]
    assert not any(n.code == CLOSED for n in state.warnings)
    row = as_dict(notice)
    assert row["threshold_tubes"] == 11 and row["value_tubes"] == 12
    assert "at most 11 tubes (this one has 12)" in row["message"]
    monkeypatch.setattr(ru, "ROLL_UP_MAX_TUBES", 12)
    assert roll_up(prediction, design).states[0].self_contact.rolled  # at the cap: solved


def test_a_3d_view_of_many_tubes_draws_fewer_outline_points():
    from tubenet_cli.network.surface import OUTLINE_POINTS
    from tubenet_cli.network.view3d import view_points

    assert view_points(1) == view_points(12) == OUTLINE_POINTS
    assert view_points(24) == OUTLINE_POINTS // 2
    assert view_points(3000) == 8  # the floor: a tube of that view is under a pixel wide

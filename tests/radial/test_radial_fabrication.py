"""Radial fabrication: true-to-scale SVG, airtightness, G-code circles replayed onto circles."""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from tests.fabrication.test_gcode_readback import read_program
from tests.fabrication.test_svg import parse_paths
from tubenet_cli.cli import main
from tubenet_cli.design.radial import load_radial
from tubenet_cli.fabrication.airtight import air_problems
from tubenet_cli.fabrication.radial_preflight import radial_preflight
from tubenet_cli.fabrication.radial_seams import CHORD, radial_pattern
from tubenet_cli.fabrication.seams import inlet_point, polygons_of
from tubenet_cli.fabrication.strokes import merge_seams

ROOT = Path(__file__).resolve().parents[2]
DESIGNS = [ROOT / "designs" / f"{n}.yaml" for n in ("radial-cone", "radial-cone-alternating")]


def _design(path):
    return load_radial(str(path))[0]


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_every_spoke_reaches_the_inlet_and_there_is_no_pocket(path):
    design = _design(path)
    pattern = radial_pattern(design)
    pieces = [p for p in polygons_of(pattern.air) if p.area > 0.5]
    assert len(pieces) == 1 and pieces[0].covers(inlet_point(pattern))
    for region in pattern.tube_regions:  # every spoke holds air of the one region
        assert pieces[0].intersection(region).area > 100.0
    assert pattern.air.distance(type(inlet_point(pattern))(0.0, 0.0)) > 30.0  # centre is cut away
    assert air_problems(design.strip, pattern) == []


def test_the_checker_finds_the_pockets_of_spokes_cut_off_from_the_inlet():
    """Independent of the loader's feed rule: drop the manifold, the checker sees pockets."""
    design = _design(DESIGNS[0])
    sealed = dataclasses.replace(design, radial=dataclasses.replace(design.radial, manifold=None))
    pattern = radial_pattern(sealed)
    pockets = [p for p in air_problems(sealed.strip, pattern) if "trapped air pocket" in p.message]
    assert len(pockets) == design.radial.spokes - 1  # spoke 0 holds the inlet


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_preflight_accepts_the_shipped_designs_and_checks_their_gcode(path):
    result = radial_preflight(_design(path))
    assert result.errors == [] and result.plan is not None and result.gcode is not None
    design = _design(path)
    assert len(result.plan.strokes) == design.radial.spokes + 2  # spokes, inner ring, outer+inlet
    assert result.plan.travel_length > 0


def test_svg_is_true_to_scale(tmp_path):
    out = tmp_path / "cone.svg"
    result = CliRunner().invoke(main, ["svg", str(DESIGNS[0]), "-o", str(out)])
    assert result.exit_code == 0, result.output
    text = out.read_text()
    paths = parse_paths(text)
    pattern = radial_pattern(_design(DESIGNS[0]))
    labels = pattern.seam_labels
    # the zero mark (layer ``zero``: two arms, then its circle) is centred on the pattern zero
    arm = paths["zero-mark"][0]
    centre = np.mean(np.asarray(arm), axis=0)
    for label, radius in (("inner seal circle", 42.0), ("outer seal circle", 160.0)):
        (points,) = paths[f"seam-{labels.index(label)}"]
        xy = np.asarray(points)
        r = np.hypot(*(xy - centre).T)
        assert np.all(np.abs(r - radius) < 1e-3)
    spoke = np.asarray(paths["seam-0"][0])
    assert math.dist(spoke[0], spoke[1]) == pytest.approx(160.0 - 5.0 - 42.0, abs=1e-3)
    assert re.search(r'id="zero-mark"', text) and 'id="mark-0"' not in text
    assert 'id="patch-' not in text  # the symmetric design carries no patch


def test_alternating_svg_has_patches_on_both_faces(tmp_path):
    text = CliRunner().invoke(main, ["svg", str(DESIGNS[1])]).output
    recto = re.findall(r'id="patch-(\d+)-recto"', text)
    verso = re.findall(r'id="patch-(\d+)-verso"', text)
    assert [int(k) for k in recto][:4] == [0, 1, 4, 5] and [int(k) for k in verso][:4] == [
        2,
        3,
        6,
        7,
    ]
    assert len(recto) + len(verso) == 96


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_every_gcode_circle_replays_onto_its_circle(path, tmp_path):
    """Vertices within 0.01 mm of the circle, chords within 0.05 mm (the stated bound)."""
    out = tmp_path / "job.gcode"
    result = CliRunner().invoke(main, ["gcode", str(path), "-o", str(out)])
    assert result.exit_code == 0, result.output
    text = out.read_text()
    plan = radial_preflight(_design(path), text=False).plan
    assert plan is not None
    ox, oy = plan.origin  # the bed position of the pattern's (0, 0), the circles' centre
    strokes, _ = read_program(text, seal_z=0.0)
    design = _design(path)
    worst_vertex = worst_chord = 0.0
    arc_angle = {42.0: 0.0, 160.0: 0.0}
    for _, points in strokes.values():
        xy = np.asarray(points) - (ox, oy)
        r = np.hypot(*xy.T)
        for radius in arc_angle:
            on = np.abs(r - radius) < 0.5  # any point near a circle must lie on it
            both = on[:-1] & on[1:]
            for k in np.nonzero(both)[0]:
                a, b = xy[k], xy[k + 1]
                mid = 0.5 * (a + b)
                worst_chord = max(worst_chord, radius - math.hypot(*mid))
                worst_vertex = max(worst_vertex, abs(r[k] - radius), abs(r[k + 1] - radius))
                arc_angle[radius] += abs(math.atan2(a[0] * b[1] - a[1] * b[0], a @ b))
    assert worst_vertex < 0.01 and worst_chord <= 0.05 and worst_chord <= CHORD + 0.001
    assert arc_angle[42.0] >= 2 * math.pi - 1e-3  # the inner ring closes (and the overlap runs on)
    inlet = 2 * math.asin(0.5 * design.strip.inlet.width / design.radial.rho_out)
    assert arc_angle[160.0] == pytest.approx(2 * math.pi - inlet, abs=0.05)


def test_merged_strokes_join_spokes_to_the_circles_exactly():
    pattern = radial_pattern(_design(DESIGNS[0]))
    inner = pattern.seams[pattern.seam_labels.index("inner seal circle")]
    for seam, kind in zip(pattern.seams, pattern.seam_kinds, strict=True):
        if kind == "tube":
            assert inner.distance(type(inner)([seam.coords[0], seam.coords[0]])) < 1e-9
    strokes = merge_seams(pattern.seams)
    assert sum(s.closed for s in strokes) == 1  # the inner ring


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_the_rrf_checker_accepts_the_gcode_and_it_reproduces_the_pattern(path):
    from tests.fabrication.test_gcode import assert_reproduces
    from tests.fabrication.test_rrf_checker import check_rrf

    design = _design(path)
    result = radial_preflight(design)
    assert result.gcode is not None
    assert check_rrf(result.gcode, seal_z=design.strip.rig.seal_height * 1e3) == []
    assert_reproduces(result.gcode, result.pattern, design.strip.rig)


@pytest.mark.parametrize(("ext", "scale"), [(".glb", 1.0), (".stl", 1e3), (".obj", 1e3)])
def test_predict_exports_the_cone_watertight_in_its_units(ext, scale, tmp_path):
    import trimesh

    out = tmp_path / f"cone{ext}"
    args = ["predict", str(DESIGNS[0]), "-p", "100kPa", "--export", str(out), "--json"]
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    import json

    cone = json.loads(result.stdout)["pressures"][0]["cone"]
    loaded = trimesh.load(str(out), force="mesh")
    assert loaded.is_watertight
    r_max = np.hypot(loaded.vertices[:, 0], loaded.vertices[:, 1]).max() / scale  # m
    assert cone["base_radius_mm"] * 1e-3 < r_max < cone["base_radius_mm"] * 1e-3 + 0.02
    z_span = np.ptp(loaded.vertices[:, 2]) / scale
    assert z_span == pytest.approx(cone["height_mm"] * 1e-3, abs=0.02)


def test_predict_json_contract_at_full_precision():
    import json

    from tubenet_cli.network.cone import predict_cone

    result = CliRunner().invoke(main, ["predict", str(DESIGNS[1]), "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    states = predict_cone(_design(DESIGNS[1])).states
    assert [p["pressure_kpa"] for p in data["pressures"]] == [20.0, 50.0, 100.0]
    for entry, state in zip(data["pressures"], states, strict=True):
        cone = entry["cone"]
        assert cone["apex_angle_deg"] == state.apex_deg  # exactly: no rounding
        assert cone["height_mm"] == state.height * 1e3
        assert cone["base_radius_mm"] == state.base_radius * 1e3
        assert cone["meridian_mm"][0] == [state.radius[0] * 1e3, state.z[0] * 1e3]
        assert len(cone["meridian_mm"]) == len(state.rho)
        assert cone["meridian_mm"][-1][1] == 0.0  # z = 0 on the outer seal
    assert data["targets"] == []


def test_predict_table_and_csv_and_plot(tmp_path):
    table = CliRunner().invoke(main, ["predict", str(DESIGNS[0])])
    assert table.exit_code == 0 and "apex" in table.stdout and "base R" in table.stdout
    csv_out = CliRunner().invoke(main, ["predict", str(DESIGNS[0]), "--csv", "-p", "50kPa"])
    rows = csv_out.stdout.strip().splitlines()
    # 33 spoke points from the inner seal (no hub) to the manifold, then the outer seal
    assert rows[0].startswith("pressure_kpa,rho_mm,lambda") and len(rows) == 1 + 34
    plot = tmp_path / "profile.svg"
    result = CliRunner().invoke(main, ["predict", str(DESIGNS[0]), "--plot", str(plot)])
    assert result.exit_code == 0 and plot.read_text().lstrip().startswith("<?xml")


def test_a_hub_alone_feeds_every_spoke_through_spoke_0(write_radial):
    design, _ = load_radial(write_radial(manifold=None, hub='"3 mm"'))
    pattern = radial_pattern(design)
    pieces = [p for p in polygons_of(pattern.air) if p.area > 0.5]
    assert len(pieces) == 1 and air_problems(design.strip, pattern) == []
    result = radial_preflight(design)
    assert result.errors == [] and result.gcode is not None

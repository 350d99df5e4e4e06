"""Every shipped design is a test case: it validates, predicts, draws and welds.

Area tests (tests/network, tests/fabrication) check each stage in depth; here
each design runs through the whole command line and its key figures are
checked against the design file and against each other.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pytest
from click.testing import CliRunner
from shapely.geometry import Point

from tubenet_cli.cli import main
from tubenet_cli.cli.authoring_cmds import check_file
from tubenet_cli.design.loader import load_design
from tubenet_cli.design.radial import is_radial_file
from tubenet_cli.fabrication.seams import seam_pattern
from tubenet_cli.fabrication.strokes import merge_seams
from tubenet_cli.fabrication.svg import TITLE_BLOCK, page_frame
from tubenet_cli.fabrication.toolpath import plan_toolpath

ROOT = Path(__file__).resolve().parent.parent
DESIGNS = [p for p in sorted((ROOT / "designs").glob("*.yaml")) if not is_radial_file(str(p))]
"""Strip designs; the radial ones (issue 26) are tested in tests/radial."""
PAPER_RATIOS = {
    "textile-ratio-8": 8.0,
    "paper-12-tubes": 10.0,
    "patch-ratio-25": 25.0,
    "patch-ratio-50": 50.0,
    "patch-ratio-800": 800.0,
}


def test_the_paper_devices_are_shipped():
    names = {p.stem for p in DESIGNS}
    assert (
        set(PAPER_RATIOS)
        | {"alternating-lifter", "helix", "muscle-finger-gripper", "grab-release", "manifold-strip"}
        <= names
    )


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_validates_without_errors(path):
    assert [p for p in check_file(str(path))[0] if p.severity == "error"] == []


@pytest.mark.parametrize("name", sorted(PAPER_RATIOS))
def test_paper_stiffness_ratios(name):
    tubes = load_design(ROOT / "designs" / f"{name}.yaml").network.tubes
    assert {round(t.ratio, 9) for t in tubes} == {PAPER_RATIOS[name]}


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_predict_figures_are_consistent(path):
    design = load_design(path)
    result = CliRunner().invoke(main, ["predict", str(path), "--json"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert [s["pressure_kpa"] for s in report["pressures"]] == pytest.approx(
        [p / 1e3 for p in design.pressures], rel=1e-3
    )
    for state in report["pressures"]:
        pressure = state["pressure_kpa"] * 1e3
        for row in state["tubes"]:
            tube = design.network.tubes[row["tube"]]
            # P* = P W^3 / B+ recomputed from the design file
            assert row["p_star"] == pytest.approx(tube.p_star(pressure), rel=2e-3)
            if tube.stiff_face is not None:
                assert row["phi_deg"] > 0
                assert row["curls_to"] == ("verso" if tube.stiff_face == "recto" else "recto")
            # kappa0 = 2 sin(phi) / W_eff, from the rounded table values
            phi = math.radians(row["phi_deg"])
            expected = 2 * math.sin(phi) / (row["w_eff_mm"] * 1e-3)
            assert row["kappa0_per_m"] == pytest.approx(expected, rel=5e-3, abs=1e-3)
            assert 2 / math.pi * 0.9 < row["w_eff_mm"] / (tube.width * 1e3) <= 1.0 + 1e-9


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_svg_is_true_to_scale(path):
    design = load_design(path)
    pattern = seam_pattern(design)
    result = CliRunner().invoke(main, ["svg", str(path)])
    assert result.exit_code == 0, result.output
    svg = result.stdout
    width = float(re.search(r'width="([\d.]+)mm"', svg).group(1))
    height = float(re.search(r'height="([\d.]+)mm"', svg).group(1))
    x0, y1, page_w, page_h = page_frame(pattern)
    assert (width, height) == pytest.approx((page_w, page_h), abs=1e-9)
    xmin, ymin, xmax, ymax = pattern.outline.bounds  # the whole cut line is on the page
    assert x0 <= xmin and xmax <= x0 + width and y1 - height <= ymin and ymax <= y1
    assert width - (xmax - xmin) < 12  # margins, not blank space
    assert height - (ymax - ymin) < 12 + TITLE_BLOCK  # and the title block
    assert re.search(rf'viewBox="0 0 {width:g} {height:g}"', svg)
    for label in ("seams to weld", "outline to cut"):
        assert f'inkscape:label="{label}"' in svg


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_gcode_seals_every_seam(path):
    design = load_design(path)
    pattern = seam_pattern(design)
    result = CliRunner().invoke(main, ["gcode", str(path)])
    assert result.exit_code == 0, result.output
    assert result.stdout.startswith("; tubenet")
    plan = plan_toolpath(pattern, design.rig, source=str(path))
    seams = sum(s.length for s in pattern.seams)
    # every stroke end that lies on another seam runs on by the overlap (mm), no more
    junction_ends = 0
    for stroke in merge_seams(pattern.seams):
        others = [s for j, s in enumerate(pattern.seams) if j not in stroke.seams]
        if not stroke.closed and len(stroke.path) > 1:
            ends = (Point(stroke.path[0]), Point(stroke.path[-1]))
            junction_ends += sum(any(s.distance(p) < 1e-3 for s in others) for p in ends)
    assert junction_ends > 0
    overlaps = junction_ends * design.rig.overlap * 1e3
    assert plan.seal_length == pytest.approx(design.rig.passes * (seams + overlaps), abs=1e-6)
    speed = f"F{design.rig.seam_speed * 6e4:g}"
    assert speed in result.stdout
    assert f"{design.rig.temperature:g} C" in result.stdout

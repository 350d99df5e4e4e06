"""Airtightness and fabrication checks: pockets, narrow channels, crossings, tip, bed."""

from __future__ import annotations

import glob
import re
from dataclasses import replace
from pathlib import Path

import pytest
from shapely.geometry import Point

from tests.factories import MM, default_rig, make_design
from tubenet_cli.design.radial import is_radial_file
from tubenet_cli.fabrication.airtight import check_pattern
from tubenet_cli.fabrication.seams import inlet_point, seam_pattern

RIG = default_rig(origin=(40 * MM, 40 * MM))
DESIGNS = [
    p
    for p in sorted(glob.glob(str(Path(__file__).parents[2] / "designs" / "*.yaml")))
    if not is_radial_file(p)  # radial designs: tests/radial
]


def design_with(extra=(), **kw):
    design = make_design(rig=RIG, **kw)
    return replace(design, network=replace(design.network, extra_seams=tuple(extra)))


def problems_of(design):
    return check_pattern(design, seam_pattern(design))


def errors_of(design):
    return [p for p in problems_of(design) if p.severity == "error"]


def test_paper_layout_passes_every_check():
    assert problems_of(make_design(rig=RIG)) == []


def test_a_seam_closing_a_tube_off_traps_a_named_pocket():
    # across tube 5 (y 75..90 mm) at mid-length: tubes 0-4 and the left half of 5 are cut off
    closing = ((75 * MM, 75 * MM), (75 * MM, 90 * MM))
    (problem,) = errors_of(design_with([closing]))
    assert problem.path == "network.extra_seams[0]" and problem.file == "<factory>"
    assert problem.line is None
    match = re.fullmatch(
        r"trapped air pocket at \((-?[\d.]+), (-?[\d.]+)\) mm, area ([\d.]+) mm², cut off from"
        r" the inlet: tubes 0-4 and part of tube 5 \(bounded by extra seam 0\)",
        problem.message,
    )
    assert match, problem.message
    x, y, area = map(float, match.groups())
    pattern = seam_pattern(design_with([closing]))
    (pocket,) = [g for g in pattern.air.geoms if not g.covers(inlet_point(pattern))]
    assert area == pytest.approx(pocket.area, abs=0.05)
    assert pocket.buffer(0.1).contains(Point(x, y))
    # five whole tubes (14 mm clear x 150 mm) plus half a tube plus the left arches, roughly
    assert 5 * 14 * 150 + 0.5 * 14 * 150 < area < 5 * 14 * 150 + 0.5 * 14 * 150 + 2500


def test_check_pattern_refuses_a_pocket():
    closing = ((75 * MM, 75 * MM), (75 * MM, 90 * MM))
    pocket = design_with([closing])
    errors = [p for p in check_pattern(pocket, seam_pattern(pocket)) if p.severity == "error"]
    assert errors and any("trapped air pocket" in p.message for p in errors)
    plain = make_design(rig=RIG)
    assert not [p for p in check_pattern(plain, seam_pattern(plain)) if p.severity == "error"]


def test_a_spot_weld_inside_a_tube_is_fine():
    spot = ((60 * MM, 37.5 * MM), (70 * MM, 37.5 * MM))
    assert problems_of(design_with([spot])) == []


def test_a_seam_crossing_a_tube_seam_is_refused():
    crossing = ((50 * MM, 10 * MM), (50 * MM, 20 * MM))
    messages = [p.message for p in errors_of(design_with([crossing]))]
    assert any(
        m.startswith("seams cross at (50.0, 15.0) mm: tube seam 1 and extra seam 0")
        for m in messages
    )


def test_seams_closer_than_the_iron_tip_are_refused():
    close = ((40 * MM, 16.2 * MM), (90 * MM, 16.2 * MM))  # 1.2 mm above seam 1, tip 1.6 mm
    (problem,) = [p for p in errors_of(design_with([close])) if "iron tip" in p.message]
    assert problem.path == "network.extra_seams[0]"
    assert "tube seam 1 and extra seam 0 are 1.20 mm apart" in problem.message


def test_a_narrow_gap_left_by_an_extra_seam_is_a_narrow_passage():
    # a seam across tube 5 that stops 1.8 mm short of seam 6: 0.8 mm clear < 2 mm
    nearly = ((75 * MM, 75 * MM), (75 * MM, 88.2 * MM))
    (problem,) = errors_of(design_with([nearly]))
    assert problem.path == "network.extra_seams[0]"
    match = re.fullmatch(
        r"narrow passage at \(([\d.]+), ([\d.]+)\) mm, about ([\d.]+) mm clear, narrower than"
        r" network.min_channel \(2.00 mm\): tubes 0-4 and part of tube 5 reached only through it",
        problem.message,
    )
    assert match, problem.message
    x, y, clear = map(float, match.groups())
    assert x == pytest.approx(75, abs=0.5) and y == pytest.approx(89.1, abs=0.1)
    assert clear == pytest.approx(0.8, abs=0.05)  # 90 - 0.5 - (88.2 + 0.5)


def test_tubes_narrower_than_the_minimum_channel_are_refused():
    design = make_design(rig=RIG, n=3, width=2.5 * MM, connection="manifold")
    paths = [p.path for p in errors_of(design)]
    assert paths == ["network.tubes[0]", "network.tubes[1]", "network.tubes[2]"]


def test_an_inlet_wider_than_the_top_tube_is_refused():
    messages = [p.message for p in errors_of(make_design(rig=RIG, n=3, width=6 * MM))]
    assert (
        "the inlet channel (6.75 mm) is wider than the end of the top tube (6.00 mm" in messages[0]
    )


def test_a_pattern_off_the_bed_is_refused_with_an_origin_that_fits():
    # paper layout: the left arches reach x = -12.875 mm (reach 12.375 + half a seam)
    (problem,) = problems_of(make_design(rig=default_rig(origin=(10 * MM, 10 * MM))))
    assert problem.path == "rig.origin"
    assert (
        "x -2.9..172.9 mm" in problem.message and "an origin of (12.9, 10.0) mm" in problem.message
    )
    (problem,) = problems_of(make_design(rig=default_rig(bed_size=(100 * MM, 100 * MM))))
    assert problem.path == "rig.bed_size"


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: Path(p).stem)
def test_shipped_designs_are_airtight(path):
    from tubenet_cli.design.loader import load_design

    design = load_design(path)
    errors = [p for p in problems_of(design) if p.severity == "error"]
    assert errors == []

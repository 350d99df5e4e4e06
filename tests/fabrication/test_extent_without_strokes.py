"""The job extent without the sealing strokes, where they cannot widen it: the same floats.

``placement.strokes_inside_welds`` (no lead, the seams' box strictly inside the welds'
box) lets ``sealing_extent`` leave the strokes out and ``plan_bound._move_box`` bound the
moves by the shifted extent. Reference: ``job_extent`` with the strokes built, and the
strokes' own box (the old ``_move_box``), on every shipped design and on patterns with
overlaps, marks, spot welds, loops, leads and angles.
"""

from __future__ import annotations

import glob
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import LineString

from tests.fabrication.test_toolpath import pattern_from_lines
from tests.factories import MM, default_rig, make_design
from tubenet_cli.design.loader import load_design
from tubenet_cli.design.radial import is_radial_file, load_radial
from tubenet_cli.fabrication import placement, plan_bound
from tubenet_cli.fabrication.placement import (
    job_extent,
    sealing_extent,
    sealing_strokes,
    strokes_inside_welds,
)
from tubenet_cli.fabrication.plan_bound import plan_cannot_refuse
from tubenet_cli.fabrication.radial_seams import radial_pattern
from tubenet_cli.fabrication.rrf_dialect import RRF
from tubenet_cli.fabrication.seams import seam_pattern
from tubenet_cli.fabrication.settings import ToolSettings

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = sorted(glob.glob(str(ROOT / "designs" / "*.yaml")))


def _patterns():
    for path in SHIPPED:
        if is_radial_file(path):
            radial = load_radial(path)[0]
            yield Path(path).stem, radial.strip, radial_pattern(radial)
            continue
        design = load_design(path)
        yield Path(path).stem, design, seam_pattern(design)
        yield Path(path).stem + " quick", design, seam_pattern(design, quick=True)
    rigs = [default_rig(overlap=o * MM) for o in (0.0, 2.0, 10.0)]
    for k, rig in enumerate(rigs):
        for kw in ({}, {"alpha_deg": 12.0}, {"connection": "manifold", "n": 6, "width": 8 * MM}):
            design = make_design(rig=rig, **kw)
            yield f"factory {k} {kw}", design, seam_pattern(design)
    spot = make_design(rig=rigs[1])
    spot = replace(
        spot,
        network=replace(
            spot.network,
            extra_seams=(((60 * MM, 37.5 * MM), (60 * MM, 37.5 * MM)),),  # a spot weld
            registration_marks=False,
        ),
    )
    yield "spot weld, no marks", spot, seam_pattern(spot)


CASES = list(_patterns())


@pytest.mark.parametrize("name,design,pattern", CASES, ids=[c[0] for c in CASES])
def test_the_extent_is_the_same_without_the_strokes(name, design, pattern):
    settings = ToolSettings.from_rig(design.rig)._replace(lead=0.0)
    strokes = sealing_strokes(pattern, settings)
    full = job_extent(pattern, settings, strokes)
    assert strokes_inside_welds(pattern, settings)
    placement._LAST_EXTENT.clear()
    assert sealing_extent(pattern, settings) == full  # the same floats
    # the premise: every stroke point strictly inside the welds' box
    xy = np.vstack([np.asarray(s.path, float).reshape(-1, 2) for s in strokes])
    wx0, wy0, wx1, wy1 = pattern.welded.bounds
    assert (xy[:, 0] > wx0).all() and (xy[:, 0] < wx1).all()
    assert (xy[:, 1] > wy0).all() and (xy[:, 1] < wy1).all()


@pytest.mark.parametrize("name,design,pattern", CASES, ids=[c[0] for c in CASES])
def test_the_move_box_holds_the_shifted_strokes(name, design, pattern):
    settings = ToolSettings.from_rig(design.rig)._replace(lead=0.0)
    ox, oy = 12.345, 67.891
    box = plan_bound._move_box(pattern, settings, ox, oy)
    points = [np.array([[ox, oy]])]
    for stroke in sealing_strokes(pattern, settings):  # the old box: the strokes themselves
        points.append(np.asarray(stroke.shifted(ox, oy).path, float).reshape(-1, 2))
    xy = np.vstack(points)
    assert (box[:2] <= xy.min(axis=0)).all() and (box[2:] >= xy.max(axis=0)).all()
    # and no larger than the shifted extent with the start
    x0, y0, x1, y1 = job_extent(pattern, settings, sealing_strokes(pattern, settings))
    assert box.tolist() == [min(ox, x0 + ox), min(oy, y0 + oy), max(ox, x1 + ox), max(oy, y1 + oy)]


def test_a_lead_needs_the_strokes(monkeypatch):
    design = make_design(rig=default_rig(lead=30 * MM))
    pattern = seam_pattern(design)
    settings = ToolSettings.from_rig(design.rig)
    assert not strokes_inside_welds(pattern, settings)
    built = []
    real = placement.sealing_strokes
    monkeypatch.setattr(placement, "sealing_strokes", lambda *a: built.append(1) or real(*a))
    placement._LAST_EXTENT.clear()
    extent = sealing_extent(pattern, settings)
    assert built and extent == job_extent(pattern, settings, real(pattern, settings))
    # 30 mm leads reach beyond the welds (the arches reach 12.4 mm)
    assert extent != job_extent(pattern, settings._replace(lead=0.0), ())


def test_no_lead_builds_no_strokes_for_the_extent(monkeypatch):
    design = make_design(rig=default_rig())
    pattern = seam_pattern(design)
    monkeypatch.setattr(placement, "sealing_strokes", lambda *a: pytest.fail("built"))
    placement._LAST_EXTENT.clear()
    sealing_extent(pattern, ToolSettings.from_rig(design.rig))


def test_welds_not_beyond_the_seams_need_the_strokes():
    line = LineString([(0, 0), (10, 0)])
    pattern = pattern_from_lines([line])
    settings = ToolSettings.from_rig(default_rig())
    assert strokes_inside_welds(pattern, settings)
    flat = replace(pattern, welded=line.buffer(0.5, cap_style="flat"))  # no margin along x
    assert not strokes_inside_welds(flat, settings)
    broken = replace(pattern, seams=(LineString([(0, 0), (math.inf, 0)]),))
    assert not strokes_inside_welds(broken, settings)
    assert not strokes_inside_welds(replace(pattern, seams=()), settings)


@pytest.mark.parametrize(
    "path", [p for p in SHIPPED if not is_radial_file(p)], ids=lambda p: Path(p).stem
)
def test_plan_bound_answers_as_with_the_strokes(path, monkeypatch):
    design = load_design(path)
    pattern = seam_pattern(design)
    now = plan_cannot_refuse(design, pattern, RRF)
    monkeypatch.setattr(plan_bound, "strokes_inside_welds", lambda *a: False)
    placement._LAST_EXTENT.clear()
    assert plan_cannot_refuse(design, pattern, RRF) == now

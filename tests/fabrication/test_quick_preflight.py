"""predict's quick preflight: the same problems as the exact one, on designs that trip each check.

``preflight(design, plan=False)`` first runs the checks on ``seam_pattern(design,
quick=True)`` (the welded area merged by ``_union_in_rows``) and keeps that answer only
when no pattern check finds anything; otherwise it runs them again on the exact pattern.
Reference: the same call with the quick pass switched off (``_quick`` returning None:
the path of main before it).
"""

from __future__ import annotations

import random
from dataclasses import replace

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString
from shapely.ops import unary_union

from tests.fabrication.test_airtight import DESIGNS
from tests.factories import MM, default_rig, make_design, make_tubes
from tubenet_cli.design.loader import load_design
from tubenet_cli.fabrication import preflight as pf
from tubenet_cli.fabrication import seams
from tubenet_cli.fabrication.seams import (
    _union_in_rows,
    bare_pattern,
    inlet_point,
    polygons_of,
    seam_pattern,
    with_welds,
)

RIG = default_rig(origin=(40 * MM, 40 * MM))


def _with_extra(design, extra):
    return replace(design, network=replace(design.network, extra_seams=tuple(extra)))


def _exact(design):
    saved = pf._quick
    pf._quick = lambda *args: None
    try:
        return pf.preflight(design, text=False, plan=False)
    finally:
        pf._quick = saved


def _quick_taken(design) -> bool:
    found = pf.rig_problems(design) + pf.seam_rule_problems(design) + pf.pressure_problems(design)
    return pf._quick(design, pf.RRF, *bare_pattern(design), found) is not None


def _across_the_inlet(design):
    """A seam (m) across the inlet channel through ``inlet_point``: the inlet welded shut."""
    where = inlet_point(seam_pattern(design))
    return ((where.x * MM, (where.y - 6) * MM), (where.x * MM, (where.y + 6) * MM))


# designs that trip a check decided on the welded area or the air (name, design, words)
_BASE = make_design(rig=RIG)
TRIPPING = [
    ("pocket", _with_extra(_BASE, [((75 * MM, 75 * MM), (75 * MM, 90 * MM))]), "trapped air"),
    ("narrow passage", _with_extra(_BASE, [((75 * MM, 75 * MM), (75 * MM, 88.2 * MM))]), "narrow"),
    (
        "welded shut",
        make_design(rig=RIG, tubes=make_tubes([15 * MM, 1 * MM, 2 * MM, 15 * MM])),
        "welded shut",
    ),
    (
        "weld off the sheet",
        _with_extra(
            make_design(rig=default_rig(bed_size=(3, 3))),
            [((1000 * MM, 1000 * MM), (1010 * MM, 1000 * MM))],
        ),
        "outside every sheet outline",
    ),
    (
        "seams crossing (cut air too)",
        _with_extra(_BASE, [((70 * MM, 30 * MM), (80 * MM, 100 * MM))]),
        "cross",
    ),
    ("inlet welded shut", _with_extra(_BASE, [_across_the_inlet(_BASE)]), "no air"),
]
# designs that trip only checks decided without the union (kept from the bare pattern)
UNION_FREE = [
    ("off the bed", make_design(rig=default_rig(bed_size=(100 * MM, 100 * MM))), "rig.bed_size"),
    ("origin off the bed", make_design(rig=default_rig(origin=(10 * MM, 10 * MM))), "rig.origin"),
    (
        "tubes too narrow",
        make_design(rig=RIG, n=3, width=2.5 * MM, connection="manifold"),
        "narrower than network.min_channel",
    ),
]
# designs that trip none of them (the quick answer is kept)
CLEAN = [
    ("paper layout", make_design(rig=RIG)),
    ("spot weld", _with_extra(_BASE, [((60 * MM, 37.5 * MM), (70 * MM, 37.5 * MM))])),
    ("manifold", make_design(rig=RIG, n=8, width=10 * MM, connection="manifold")),
    ("angled", make_design(rig=RIG, n=5, alpha_deg=10.0)),
    (
        "graded 60",
        make_design(
            rig=default_rig(bed_size=(1.0, 1.2)),
            tubes=make_tubes([w * MM for w in [10, 12, 14] * 20], patch_faces=["recto"] * 60),
        ),
    ),
    ("high pressure", make_design(rig=RIG, pressures=(20e3, 150e3))),  # a warning, not geometry
]


@pytest.mark.parametrize("name,design,words", TRIPPING, ids=[c[0] for c in TRIPPING])
def test_a_tripped_check_is_reported_from_the_exact_pattern(name, design, words):
    got = pf.preflight(design, text=False, plan=False)
    assert got.problems == _exact(design).problems
    assert any(words in p.message or words == p.path for p in got.problems), got.problems
    assert not _quick_taken(design)  # the quick pass found it and handed over
    # the quick pattern alone finds the same problems too (a yes/no answer on the same area)
    quick = seam_pattern(design, quick=True)
    exact = seam_pattern(design)
    assert pf.check_pattern(design, quick) == pf.check_pattern(design, exact)
    assert pf.weld_problems(design, quick) == pf.weld_problems(design, exact)


@pytest.mark.parametrize("name,design,words", UNION_FREE, ids=[c[0] for c in UNION_FREE])
def test_a_check_without_the_union_is_reported_from_the_bare_pattern(name, design, words):
    got = pf.preflight(design, text=False, plan=False)
    assert got.problems == _exact(design).problems
    assert any(words in p.message or words == p.path for p in got.problems), got.problems
    assert _quick_taken(design)  # kept: no exact union built


@pytest.mark.parametrize("name,design", CLEAN, ids=[c[0] for c in CLEAN])
def test_a_clean_design_keeps_the_quick_answer(name, design):
    got = pf.preflight(design, text=False, plan=False)
    assert _quick_taken(design)
    assert got.problems == _exact(design).problems
    assert got.plan is None and got.gcode is None


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.rsplit("/", 1)[-1])
def test_shipped_designs_give_the_same_problems(path):
    design = load_design(path)
    assert pf.preflight(design, text=False, plan=False).problems == _exact(design).problems


def test_shipped_designs_mostly_take_the_quick_pass():
    taken = [_quick_taken(load_design(p)) for p in DESIGNS]
    assert sum(taken) >= len(DESIGNS) // 2, taken


def test_off_the_bed_needs_no_exact_union(monkeypatch):
    # a 3000-tube coil larger than its bed: reported from the bare and quick patterns
    design = make_design(rig=default_rig(bed_size=(100 * MM, 100 * MM)))
    want = _exact(design).problems
    welds = pf.with_welds

    def quick_only(bare, buffers, *, quick=False):
        assert quick, "the exact union was built"
        return welds(bare, buffers, quick=quick)

    monkeypatch.setattr(pf, "with_welds", quick_only)
    assert pf.preflight(design, text=False, plan=False).problems == want


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.rsplit("/", 1)[-1])
def test_the_bare_pattern_completed_is_the_seam_pattern(path):
    design = load_design(path)
    bare, buffers = bare_pattern(design)
    assert tuple(bare.welded.bounds) == tuple(shapely.total_bounds(buffers))
    assert bare.air.is_empty and bare.outline.is_empty
    got, want = with_welds(bare, buffers), seam_pattern(design)
    for name in ("welded", "outline", "air", "inlet_mouth"):
        assert shapely.equals_exact(getattr(got, name), getattr(want, name), 0), name
        assert getattr(got, name).wkb == getattr(want, name).wkb, name
    for name in ("seams", "marks", "tube_regions"):
        assert [g.wkb for g in getattr(got, name)] == [g.wkb for g in getattr(want, name)], name
    assert [(p.tube, p.face, p.outline.wkb) for p in got.patches] == [
        (p.tube, p.face, p.outline.wkb) for p in want.patches
    ]
    assert (got.seam_kinds, got.seam_labels, got.seam_width) == (
        want.seam_kinds,
        want.seam_labels,
        want.seam_width,
    )


def test_a_sliver_of_air_near_the_limit_hands_over(monkeypatch):
    design = make_design(rig=RIG)
    assert _quick_taken(design)
    (air,) = polygons_of(seam_pattern(design, quick=True).air)
    monkeypatch.setattr(pf, "_MIN_AREA", air.area)  # the one piece of air now "near the limit"
    assert not _quick_taken(design)


def test_a_plan_that_could_refuse_hands_over(monkeypatch):
    design = make_design(rig=RIG)
    monkeypatch.setattr(pf, "plan_cannot_refuse", lambda *a: False)
    assert not _quick_taken(design)
    assert pf.preflight(design, text=False, plan=False).plan is not None  # planned, exactly


def test_the_svg_pattern_is_the_exact_union():
    design = make_design(rig=RIG, n=30, width=10 * MM)
    pattern = seam_pattern(design)
    buffers = shapely.buffer(np.asarray(pattern.seams, dtype=object), 0.5, quad_segs=16)
    assert shapely.equals_exact(pattern.welded, unary_union(buffers), 0)
    assert not shapely.equals_exact(seam_pattern(design, quick=True).welded, pattern.welded, 0)


def _same_area(a, b):
    """Same bounds, parts and holes; the symmetric difference a rounding error of the area."""
    assert tuple(a.bounds) == tuple(b.bounds)
    assert sorted(len(p.interiors) for p in polygons_of(a)) == sorted(
        len(p.interiors) for p in polygons_of(b)
    )
    assert a.symmetric_difference(b).area <= 1e-9 * max(b.area, 1.0)
    assert a.area == pytest.approx(b.area, rel=1e-12)


@pytest.mark.parametrize(
    "design",
    [load_design(p) for p in DESIGNS] + [d for _, d, _ in TRIPPING] + [d for _, d in CLEAN],
)
def test_the_row_union_is_the_same_area(design):
    pattern = seam_pattern(design)
    buffers = shapely.buffer(
        np.asarray(pattern.seams, dtype=object), pattern.seam_width / 2, quad_segs=16
    )
    _same_area(_union_in_rows(buffers), unary_union(buffers))


@pytest.mark.parametrize("seed", range(8))
def test_the_row_union_of_random_crossing_seams_is_the_same_area(seed):
    rng = random.Random(seed)
    lines = []
    for _ in range(rng.randint(2, 60)):
        x, y = rng.uniform(0, 100), rng.uniform(0, 100)
        pts = [(x, y)]
        for _ in range(rng.randint(1, 4)):
            x, y = x + rng.uniform(-20, 20), y + rng.uniform(-20, 20)
            pts.append((x, y))
        lines.append(LineString(pts))
    buffers = shapely.buffer(np.asarray(lines, dtype=object), rng.uniform(0.2, 3.0), quad_segs=16)
    _same_area(_union_in_rows(buffers), unary_union(buffers))


def test_the_row_union_of_one_or_no_part():
    one = shapely.buffer(LineString([(0, 0), (5, 0)]), 0.5)
    assert shapely.equals_exact(_union_in_rows(np.asarray([one], dtype=object)), one, 0)
    assert _union_in_rows(np.asarray([], dtype=object)).is_empty


def test_the_row_union_falls_back_when_bounds_differ(monkeypatch):
    buffers = shapely.buffer(
        np.asarray([LineString([(0, 0), (5, 0)]), LineString([(4, -1), (4, 3)])], dtype=object),
        0.5,
    )
    calls = []
    real = seams.unary_union
    monkeypatch.setattr(seams, "unary_union", lambda g: calls.append(1) or real(g))
    _union_in_rows(buffers)
    assert calls == []  # bounds kept: no exact union
    monkeypatch.setattr(shapely, "total_bounds", lambda g: np.array([0.0, 0.0, 1.0, 1.0]))
    _union_in_rows(buffers)
    assert calls == [1]

"""The spatially indexed checks (issue 12) find exactly what the all-pairs scans find.

The brute-force reference swaps the three indexed steps for full scans: every seam
pair for crossings and spacing, the whole air polygon clipped by every tube region,
every region for each air piece; and the welded area's holes for the overlay
``filled - closed``. Random small patterns: random extra seams, tips and widths.
"""

from __future__ import annotations

from dataclasses import replace
from itertools import combinations

import numpy as np
import pytest
from shapely.geometry import LineString, Polygon
from shapely.ops import unary_union

from tests.factories import MM, default_rig, make_design
from tubenet_cli.fabrication import airtight, seam_checks, spatial
from tubenet_cli.fabrication.airtight import check_pattern
from tubenet_cli.fabrication.seams import polygons_of, seam_pattern


def _random_design(seed: int):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 7))
    width = float(rng.uniform(6.0, 16.0)) * MM
    length = 120 * MM
    extras = []
    for _ in range(int(rng.integers(0, 6))):
        x0, x1 = rng.uniform(-5, 125, 2) * MM
        y0, y1 = rng.uniform(-3, n * width / MM + 3, 2) * MM
        if rng.random() < 0.4:  # straight across tubes, often closing some off
            x1 = x0
        extras.append(((float(x0), float(y0)), (float(x1), float(y1))))
    rig = default_rig(origin=(40 * MM, 40 * MM), tip_diameter=float(rng.uniform(0.5, 4.0)) * MM)
    design = make_design(n=n, width=width, length=length, rig=rig)
    return replace(design, network=replace(design.network, extra_seams=tuple(extras)))


def _brute_pairs(seams, predicate, distance=None):
    out = []
    for i, j in combinations(range(len(seams)), 2):
        a, b = seams[i], seams[j]
        if predicate == "intersects" and a.intersects(b):
            out.append((i, j))
        elif predicate == "dwithin" and a.distance(b) <= distance:
            out.append((i, j))
    return out


class _AllRegions(airtight._Regions):
    def __init__(self, pattern):
        self.regions = list(pattern.tube_regions)
        self._air = [pattern.air.intersection(r).area for r in pattern.tube_regions]

    def welded_shut(self):  # every tube's area, no probe squares
        return [k for k, a in enumerate(self.air) if a < airtight._MIN_AREA]

    def near(self, piece):
        return list(range(len(self.regions)))


def _messages(problems):
    return [(p.severity, p.path, p.message) for p in problems]


@pytest.mark.parametrize("seed", range(24))
def test_indexed_checks_equal_brute_force(seed, monkeypatch):
    design = _random_design(seed)
    pattern = seam_pattern(design)
    indexed = _messages(check_pattern(design, pattern))
    for pred, dist in (("intersects", None), ("dwithin", 1.0)):
        assert seam_checks.candidate_pairs(pattern.seams, pred, dist) == _brute_pairs(
            pattern.seams, pred, dist
        )
    monkeypatch.setattr(seam_checks, "candidate_pairs", _brute_pairs)
    monkeypatch.setattr(airtight, "_Regions", _AllRegions)
    assert _messages(check_pattern(design, pattern)) == indexed


@pytest.mark.parametrize("seed", range(24))
def test_air_is_the_overlay_difference(seed):
    design = _random_design(seed)
    pattern = seam_pattern(design)
    welded = unary_union([s.buffer(pattern.seam_width / 2) for s in pattern.seams])
    plug = pattern.inlet_mouth.buffer(pattern.seam_width / 2, cap_style="flat")
    closed = unary_union([welded, plug])
    filled = unary_union([Polygon(p.exterior) for p in polygons_of(closed)])
    overlay = filled.difference(closed)
    assert pattern.air.is_valid
    assert pattern.air.symmetric_difference(overlay).area <= 1e-9 * max(overlay.area, 1.0)
    assert len(polygons_of(pattern.air)) == len(polygons_of(overlay))


def test_air_with_islands_nested_in_holes():
    """A weld touching nothing (an island) with its own hole holding another island."""
    outer = Polygon(
        [(0, 0), (100, 0), (100, 100), (0, 100)], [[(10, 10), (90, 10), (90, 90), (10, 90)]]
    )
    ring = Polygon(
        [(20, 20), (80, 20), (80, 80), (20, 80)], [[(30, 30), (70, 30), (70, 70), (30, 70)]]
    )
    dot = Polygon([(45, 45), (55, 45), (55, 55), (45, 55)])
    closed = unary_union([outer, ring, dot])
    filled = unary_union([Polygon(p.exterior) for p in polygons_of(closed)])
    from tubenet_cli.fabrication.seams import _air

    air = _air(filled, closed)
    assert air.symmetric_difference(filled.difference(closed)).area <= 1e-9
    assert air.area == pytest.approx(80**2 - 60**2 + 40**2 - 10**2)


def test_subdivision_partitions_the_area():
    seams = [LineString([(0, y), (300, y + 3 * np.sin(y))]) for y in range(0, 200, 7)]
    area = unary_union([s.buffer(2.0) for s in seams])
    pieces = spatial.subdivide(area, max_vertices=40)
    assert len(pieces) > 10
    assert sum(p.area for p in pieces) == pytest.approx(area.area, rel=1e-12)
    assert unary_union(pieces).symmetric_difference(area).area <= 1e-8
    boxes = [Polygon([(x, 0), (x + 50, 0), (x + 50, 210), (x, 210)]) for x in range(0, 300, 50)]
    assert spatial.areas_within(area, boxes) == pytest.approx(
        [area.intersection(b).area for b in boxes], rel=1e-12, abs=1e-9
    )


def test_close_pairs_equal_a_kd_tree():
    from scipy.spatial import cKDTree

    from tubenet_cli.fabrication.strokes import _close_pairs

    rng = np.random.default_rng(3)
    pts = np.round(rng.uniform(0, 5, (400, 2)), 2)  # many exact and near repeats
    for tol in (1e-3, 0.05, 0.3):
        assert _close_pairs(pts, tol) == sorted(cKDTree(pts).query_pairs(tol))

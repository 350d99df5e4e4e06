"""The crossings check on arrays reports what the per-pair test reported, pair for pair.

The per-pair test (``crossing_problems`` before issue 24: intersection, its length, its
points against the four seam ends) is kept here as the reference, on random seams
drawn to meet at their ends, cross, touch mid-seam, overlap along a line and coincide.
"""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import LineString
from shapely.ops import substring

from tubenet_cli.fabrication.seam_checks import (
    JOIN_TOL,
    _at_end,
    _points,
    _reported,
    candidate_pairs,
)


def _reference(seams, pairs):
    out = []
    for i, j in pairs:
        a, b = seams[i], seams[j]
        inter = a.intersection(b)
        overlap = inter.length > JOIN_TOL
        crossing = [p for p in _points(inter) if not _at_end(p, a, b)]
        out.append(bool(overlap or crossing))
    return out


def _seams(seed: int) -> list[LineString]:
    rng = np.random.default_rng(seed)
    grid = rng.integers(0, 4, size=(30, 2)).astype(float)  # shared ends: junctions
    seams = []
    for _ in range(40):
        kind = rng.integers(0, 4)
        a, b = grid[rng.integers(0, len(grid), 2)]
        if kind == 0 or np.array_equal(a, b):
            b = a + rng.normal(size=2)
        if kind == 1:  # a polyline through a third grid point
            seams.append(LineString([a, grid[rng.integers(0, len(grid))], b]))
            continue
        if kind == 2 and seams:  # along a piece of another seam: an overlap
            other = seams[rng.integers(0, len(seams))]
            seams.append(substring(other, 0.2, 0.7, normalized=True))
            continue
        seams.append(LineString([a, b]))
    return seams


@pytest.mark.parametrize("seed", range(12))
def test_the_same_pairs_are_reported(seed):
    seams = _seams(seed)
    pairs = candidate_pairs(seams, "intersects")
    want = _reference(seams, pairs)
    assert _reported(seams, pairs) == want
    assert any(want) and not all(want)  # the cases mix reported and clean pairs


def test_the_cases_include_overlaps_crossings_and_junctions():
    kinds = set()
    for seed in range(12):
        seams = _seams(seed)
        for i, j in candidate_pairs(seams, "intersects"):
            inter = seams[i].intersection(seams[j])
            ends = [p for p in _points(inter) if _at_end(p, seams[i], seams[j])]
            kinds.add("overlap" if inter.length > JOIN_TOL else "end" if ends else "cross")
    assert kinds == {"overlap", "end", "cross"}


def test_no_pairs():
    assert _reported([LineString([(0, 0), (1, 0)])], []) == []

"""``merge_seams`` builds its stroke paths on arrays: the same strokes as the per-vertex code.

Reference: the per-vertex code as it was (``_merge_seams_reference``, below: each vertex
appended, then two ``float()`` a vertex), on every shipped design's seams, on closed
loops, spot welds and crossings, compared with ``==`` and bit for bit (``float.hex``).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pytest
from shapely.geometry import LineString

from tests.fabrication.test_airtight import DESIGNS
from tubenet_cli.design.loader import load_design
from tubenet_cli.fabrication.seams import seam_pattern
from tubenet_cli.fabrication.strokes import (
    TOL,
    Stroke,
    _all_coords,
    _close_pairs,
    merge_seams,
    unit_vector,
)


def _merge_seams_reference(seams: Sequence[LineString], tol: float = TOL) -> list[Stroke]:
    """Chain seams that meet end to end into strokes (mm, design frame).

    At a node where several seam ends meet, ends are paired straightest first
    (a crossing goes straight through); an odd end out ends its stroke there.
    Zero-length seams become single-point strokes (spot welds).
    """
    arrays = _all_coords(seams)
    edges = [i for i, a in enumerate(arrays) if len(a) > 1]
    strokes = [Stroke((tuple(arrays[i][0]),), (i,)) for i, a in enumerate(arrays) if len(a) == 1]
    if not edges:
        return strokes
    ends = np.array([arrays[i][s] for i in edges for s in (0, -1)])
    out = []
    for i in edges:  # leaving direction from each end into its seam
        a = arrays[i]
        out.append(unit_vector(a[1] - a[0]))
        out.append(unit_vector(a[-2] - a[-1]))
    dirs = np.array(out)
    parent = list(range(len(ends)))

    def find(k: int) -> int:
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    for end_a, end_b in _close_pairs(ends, tol):
        parent[find(end_a)] = find(end_b)
    nodes: dict[int, list[int]] = {}
    for k in range(len(ends)):
        nodes.setdefault(find(k), []).append(k)
    partner = [-1] * len(ends)
    for members in nodes.values():
        pairs = sorted(
            (float(dirs[a] @ dirs[b]), a, b)
            for i, a in enumerate(members)
            for b in members[i + 1 :]
        )
        for _, ea, eb in pairs:
            if partner[ea] < 0 and partner[eb] < 0:
                partner[ea], partner[eb] = eb, ea
    seen = [False] * len(edges)

    def walk(end: int) -> Stroke:
        pts: list[np.ndarray] = []
        members: list[int] = []
        first = end
        while True:
            e = end // 2
            seen[e] = True
            a = arrays[edges[e]] if end % 2 == 0 else arrays[edges[e]][::-1]
            pts.extend(a if not pts else a[1:])
            members.append(edges[e])
            nxt = partner[end ^ 1]
            if nxt < 0 or seen[nxt // 2]:
                closed = nxt == first
                break
            end = nxt
        if closed:
            pts[-1] = pts[0]
        return Stroke(tuple((float(x), float(y)) for x, y in pts), tuple(members), closed)

    for end in range(len(ends)):
        if partner[end] < 0 and not seen[end // 2]:
            strokes.append(walk(end))
    for e in range(len(edges)):
        if not seen[e]:
            strokes.append(walk(2 * e))
    return strokes


def _bits(strokes):
    return [(tuple((x.hex(), y.hex()) for x, y in st.path), st.seams, st.closed) for st in strokes]


def _same(seams):
    new, old = merge_seams(seams), _merge_seams_reference(seams)
    assert new == old
    assert _bits(new) == _bits(old)
    walked = [st for st in new if len(st.path) > 1]  # spot welds keep numpy's floats, as before
    assert all(type(x) is float for st in walked for xy in st.path for x in xy)
    return new


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.rsplit("/", 1)[-1])
def test_shipped_designs_merge_the_same(path):
    assert _same(list(seam_pattern(load_design(path)).seams))


def test_loops_spot_welds_crossings_and_negative_zero():
    square = [((0.0, 0.0), (10.0, 0.0)), ((10.0, 0.0), (10.0, 10.0))]
    square += [((10.0, 10.0), (0.0, 10.0)), ((0.0, 10.0), (0.0, 0.0))]
    cross = [((-5.0, 5.0), (5.0, 5.0)), ((5.0, 5.0), (15.0, 5.0)), ((5.0, -5.0), (5.0, 5.0))]
    cross += [((5.0, 5.0), (5.0, 15.0))]
    spot = [((3.0, 3.0), (3.0, 3.0))]
    zigzag = [((-0.0, 0.0), (1.0, -0.0), (1.0, 1.0)), ((1.0, 1.0), (2.0, 1.0 + 1e-4))]
    strokes = _same([LineString(p) for p in square + cross + spot + zigzag])
    assert any(st.closed for st in strokes) and any(len(st.path) == 1 for st in strokes)
    assert strokes[-1].path[0][0].hex() == (-0.0).hex() or any(
        xy[0].hex() == (-0.0).hex() for st in strokes for xy in st.path
    )


@pytest.mark.parametrize("seed", range(8))
def test_random_polylines_merge_the_same(seed):
    rng = np.random.default_rng(seed)
    nodes = rng.uniform(0, 50, (12, 2)).round(1)
    lines = []
    for _ in range(25):
        a, b = rng.choice(len(nodes), 2, replace=False)
        middle = (nodes[a] + nodes[b]) / 2 + rng.normal(0, 2, 2)
        lines.append(LineString([nodes[a], middle, nodes[b]]))
    assert isinstance(_same(lines)[0], Stroke)
    assert TOL > 0

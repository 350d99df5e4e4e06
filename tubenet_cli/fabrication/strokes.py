"""Sealing strokes: seams chained end to end, and overlaps at junctions (mm).

A junction (seam ``b`` ends on seam ``a`` at J): ``b``'s stroke runs on by
``overlap`` along ``a``, in the direction closest to its own, never across
``a`` into the next tube. Every sealing move therefore lies on a drawn seam::

        a  ======J====>   extension (overlap) on a
                 ^
                 | b
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from shapely import STRtree
from shapely.geometry import LineString
from shapely.ops import substring

__all__ = ["Pt", "TOL", "Stroke", "merge_seams", "add_overlaps", "unit_vector"]

TOL = 1e-3  # mm: seam ends closer than this meet
Pt = tuple[float, float]


@dataclass(frozen=True)
class Stroke:
    """A continuous sealing path (mm), sealed in one touch-down.

    Attributes:
        path: vertices in sealing order, overlaps included.
        seams: indices into ``pattern.seams`` this stroke seals.
        closed: the path ends where it starts.
    """

    path: tuple[Pt, ...]
    seams: tuple[int, ...]
    closed: bool = False

    @property
    def length(self) -> float:
        """Path length, mm."""
        a = np.asarray(self.path)
        return float(np.hypot(*np.diff(a, axis=0).T).sum()) if len(a) > 1 else 0.0

    def reversed(self) -> Stroke:
        """The same stroke sealed the other way."""
        return Stroke(self.path[::-1], self.seams, self.closed)

    def shifted(self, dx: float, dy: float) -> Stroke:
        """The stroke translated by (dx, dy) mm."""
        return Stroke(tuple((x + dx, y + dy) for x, y in self.path), self.seams, self.closed)


def _deduplicated(a: np.ndarray) -> np.ndarray:
    """Vertices (k, 2) without consecutive duplicates (closer than 1e-9 mm)."""
    keep = np.ones(len(a), bool)
    keep[1:] = np.hypot(*np.diff(a, axis=0).T) > 1e-9
    return a[keep]


def _coords(line: LineString) -> np.ndarray:
    """Vertices (k, 2) of ``line`` without consecutive duplicates."""
    return _deduplicated(np.asarray(line.coords, dtype=float)[:, :2])


def _all_coords(lines: Sequence[LineString]) -> list[np.ndarray]:
    """``[_coords(line) for line in lines]``, the vertices read in one call (issue 12)."""
    if not len(lines):
        return []
    xy, owner = shapely.get_coordinates(np.asarray(lines, dtype=object), return_index=True)
    cuts = np.searchsorted(owner, np.arange(1, len(lines)))
    return [_deduplicated(a) for a in np.split(xy, cuts)]


def unit_vector(v: np.ndarray) -> np.ndarray:
    n = float(np.hypot(v[0], v[1]))
    return v / n if n > 0 else np.zeros(2)


def _close_pairs(points: np.ndarray, tol: float) -> list[tuple[int, int]]:
    """Index pairs (a, b), a < b, sorted, of points at most ``tol`` apart (mm).

    An STRtree query (shapely is loaded anyway; scipy.spatial costs 0.3-0.6 s to import).
    """
    pts = shapely.points(np.asarray(points, dtype=float).reshape(-1, 2))
    left, right = STRtree(pts).query(pts, predicate="dwithin", distance=tol)
    keep = left < right
    return sorted(zip(left[keep].tolist(), right[keep].tolist(), strict=True))


def merge_seams(seams: Sequence[LineString], tol: float = TOL) -> list[Stroke]:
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
        chunks: list[np.ndarray] = []
        members: list[int] = []
        first = end
        while True:
            e = end // 2
            seen[e] = True
            a = arrays[edges[e]] if end % 2 == 0 else arrays[edges[e]][::-1]
            chunks.append(a if not chunks else a[1:])
            members.append(edges[e])
            nxt = partner[end ^ 1]
            if nxt < 0 or seen[nxt // 2]:
                closed = nxt == first
                break
            end = nxt
        pts = np.concatenate(chunks)
        if closed:
            pts[-1] = pts[0]
        # the vertices as Python floats in one call, not two float() a vertex (issue 24)
        return Stroke(tuple(map(tuple, pts.tolist())), tuple(members), closed)

    for end in range(len(ends)):
        if partner[end] < 0 and not seen[end // 2]:
            strokes.append(walk(end))
    for e in range(len(edges)):
        if not seen[e]:
            strokes.append(walk(2 * e))
    return strokes


def _extension(d: np.ndarray, own: int, seams, near: list[tuple[int, float]], overlap):
    """Best path (k, 2) of ``overlap`` mm along a seam through an end (not ``own``).

    ``near``: the seams within the junction tolerance of the end, in the index's order,
    each with the end's position along it (mm from its start); ``d`` the direction the
    stroke leaves the end.
    """
    best, best_dot = None, -math.inf
    for j, s in near:
        if j == own:
            continue
        line = seams[j]
        for stop in (s + overlap, s - overlap):
            stop = min(max(stop, 0.0), line.length)
            if abs(stop - s) < 1e-9:
                continue
            a = _coords(substring(line, s, stop))
            if len(a) < 2:
                continue
            dot = float(unit_vector(a[1] - a[0]) @ d)
            if dot > best_dot:
                best, best_dot = a, dot
    return best


def add_overlaps(
    strokes: Sequence[Stroke], seams: Sequence[LineString], overlap: float, tol: float = TOL
) -> list[Stroke]:
    """Extend every stroke end that lies on another seam by ``overlap`` mm along it.

    Free ends and closed strokes are left as they are.
    """
    if overlap <= 0:
        return list(strokes)
    tree = STRtree(list(seams))
    paths = [np.asarray(st.path) for st in strokes]
    open_ = [k for k, st in enumerate(strokes) if not (st.closed or len(paths[k]) < 2)]
    # every open stroke's tail and head (rows 2m, 2m + 1): the seams near each and where
    # along them, in one index query and one projection (issue 12)
    ends = shapely.points(np.array([paths[k][e] for k in open_ for e in (-1, 0)]).reshape(-1, 2))
    which, cand = tree.query(ends, predicate="dwithin", distance=tol)
    where = shapely.line_locate_point(np.asarray(seams, dtype=object)[cand], ends[which])
    near: list[list[tuple[int, float]]] = [[] for _ in range(len(ends))]
    for row, j, s in zip(which.tolist(), cand.tolist(), where.tolist(), strict=True):
        near[row].append((j, s))
    result = []
    rank = {k: m for m, k in enumerate(open_)}
    for k, st in enumerate(strokes):
        a = paths[k]
        if k not in rank:
            result.append(st)
            continue
        m = rank[k]
        tail = _extension(unit_vector(a[-1] - a[-2]), st.seams[-1], seams, near[2 * m], overlap)
        head = _extension(unit_vector(a[0] - a[1]), st.seams[0], seams, near[2 * m + 1], overlap)
        parts = ([head[::-1][:-1]] if head is not None else []) + [a]
        parts += [tail[1:]] if tail is not None else []
        path = np.vstack(parts)
        result.append(Stroke(tuple(map(tuple, path.tolist())), st.seams, False))
    return result

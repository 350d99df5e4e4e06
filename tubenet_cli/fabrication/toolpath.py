"""Toolpaths for the sealing iron: strokes, junction overlaps, order, passes, leads.

Units: mm for lengths and positions, mm/min for feeds, s for times; the rig's
SI values are converted once, in :func:`plan_toolpath`. Each step is a pure
function::

    pattern.seams --merge_seams--> strokes (seams meeting end to end, chained)
                  --add_overlaps--> junction ends extended along a neighbour seam
                  --order_strokes--> nearest neighbour + 2-opt + end flips
                  --_moves--> lift / travel / plunge / dwell / seal x passes / lift

A junction (seam ``b`` ends on seam ``a`` at J): ``b``'s stroke runs on by
``overlap`` along ``a``, in the direction closest to its own, never across
``a`` into the next tube. Every sealing move therefore lies on a drawn seam::

        a  ======J====>   extension (overlap) on a
                 ^
                 | b

Passes go back and forth without lifting (each lift is a potential leak).
A lead is a ramp: the iron descends from travel height over ``lead`` mm
before the stroke and rises over ``lead`` mm after it, so it lands moving.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from scipy.spatial import cKDTree
from shapely import STRtree
from shapely.geometry import LineString, Point
from shapely.ops import substring

from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.layout import Rig
from tubenet_cli.fabrication.pattern import SeamPattern, bed_origin

__all__ = [
    "Move",
    "Stroke",
    "ToolpathPlan",
    "merge_seams",
    "add_overlaps",
    "order_strokes",
    "travel_length",
    "plan_toolpath",
]

TOL = 1e-3  # mm: seam ends closer than this meet
Pt = tuple[float, float]


class Move(NamedTuple):
    """One machine move (machine frame, mm; feed mm/min; dwell in s).

    ``kind`` is one of ``lift``, ``travel``, ``plunge``, ``lead_in``,
    ``dwell``, ``seal``, ``lead_out``; ``stroke`` is 1-based (0 before the first).
    """

    kind: str
    x: float
    y: float
    z: float
    feed: float
    stroke: int
    seconds: float = 0.0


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


@dataclass(frozen=True)
class ToolpathPlan:
    """Ordered strokes and the moves that seal them (machine frame, mm).

    Attributes:
        strokes: in sealing order, oriented (each sealed ``passes`` times).
        moves: every move, in order (see :class:`Move`).
        passes: passes per stroke.
        seal_z, travel_z: tip heights, mm.
        seal_feed, travel_feed, plunge_feed: mm/min.
        dwell: pause after each touch-down, s.
        start: where the head is assumed to start (machine zero), mm.
        seal_length: XY length of sealing moves, passes included, mm.
        travel_length: XY length of travel moves and lead ramps, mm.
        vertical_length: Z travel of plunges and lifts, mm.
        estimated_time: at the programmed feeds, no acceleration, s.
        bounds: (xmin, ymin, xmax, ymax) of every move, mm.
        origin: where the design's (0, 0) sits on the bed, mm (``bed_origin``).
    """

    strokes: tuple[Stroke, ...]
    moves: tuple[Move, ...]
    passes: int
    seal_z: float
    travel_z: float
    seal_feed: float
    travel_feed: float
    plunge_feed: float
    dwell: float
    start: Pt
    seal_length: float
    travel_length: float
    vertical_length: float
    estimated_time: float
    bounds: tuple[float, float, float, float]
    origin: Pt = (0.0, 0.0)


def _coords(line: LineString) -> np.ndarray:
    """Vertices (k, 2) without consecutive duplicates."""
    a = np.asarray(line.coords, dtype=float)[:, :2]
    keep = np.ones(len(a), bool)
    keep[1:] = np.hypot(*np.diff(a, axis=0).T) > 1e-9
    return a[keep]


def _unit(v: np.ndarray) -> np.ndarray:
    n = float(np.hypot(v[0], v[1]))
    return v / n if n > 0 else np.zeros(2)


def merge_seams(seams: Sequence[LineString], tol: float = TOL) -> list[Stroke]:
    """Chain seams that meet end to end into strokes (mm, design frame).

    At a node where several seam ends meet, ends are paired straightest first
    (a crossing goes straight through); an odd end out ends its stroke there.
    Zero-length seams become single-point strokes (spot welds).
    """
    arrays = [_coords(s) for s in seams]
    edges = [i for i, a in enumerate(arrays) if len(a) > 1]
    strokes = [Stroke((tuple(arrays[i][0]),), (i,)) for i, a in enumerate(arrays) if len(a) == 1]
    if not edges:
        return strokes
    ends = np.array([arrays[i][s] for i in edges for s in (0, -1)])
    out = []
    for i in edges:  # leaving direction from each end into its seam
        a = arrays[i]
        out.append(_unit(a[1] - a[0]))
        out.append(_unit(a[-2] - a[-1]))
    dirs = np.array(out)
    parent = list(range(len(ends)))

    def find(k: int) -> int:
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    for a, b in sorted(cKDTree(ends).query_pairs(tol)):
        parent[find(a)] = find(b)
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


def _extension(p: np.ndarray, d: np.ndarray, own: int, seams, tree, overlap, tol):
    """Best path (k, 2) of ``overlap`` mm along a seam through ``p`` (not ``own``)."""
    best, best_dot = None, -math.inf
    for j in tree.query(Point(p), predicate="dwithin", distance=tol):
        if j == own:
            continue
        line = seams[j]
        s = line.project(Point(p))
        for stop in (s + overlap, s - overlap):
            stop = min(max(stop, 0.0), line.length)
            if abs(stop - s) < 1e-9:
                continue
            a = _coords(substring(line, s, stop))
            if len(a) < 2:
                continue
            dot = float(_unit(a[1] - a[0]) @ d)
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
    result = []
    for st in strokes:
        a = np.asarray(st.path)
        if st.closed or len(a) < 2:
            result.append(st)
            continue
        tail = _extension(a[-1], _unit(a[-1] - a[-2]), st.seams[-1], seams, tree, overlap, tol)
        head = _extension(a[0], _unit(a[0] - a[1]), st.seams[0], seams, tree, overlap, tol)
        parts = ([head[::-1][:-1]] if head is not None else []) + [a]
        parts += [tail[1:]] if tail is not None else []
        path = np.vstack(parts)
        result.append(Stroke(tuple(map(tuple, path.tolist())), st.seams, False))
    return result


def _ends(strokes: Sequence[Stroke], passes: int) -> tuple[np.ndarray, ...]:
    """Entry/exit points (n, 2) as given and as reversed."""
    a = np.array([s.path[0] for s in strokes], float).reshape(-1, 2)
    b = np.array([s.path[-1] for s in strokes], float).reshape(-1, 2)
    return (a, b, b, a) if passes % 2 else (a, a, b, b)


def travel_length(strokes: Sequence[Stroke], start: Pt, passes: int) -> float:
    """XY travel (mm) to seal ``strokes`` in the given order and direction from ``start``."""
    if not strokes:
        return 0.0
    entry, exit_, _, _ = _ends(strokes, passes)
    prev = np.vstack([start, exit_[:-1]])
    return float(np.hypot(*(entry - prev).T).sum())


def _improve(order: list[int], flip: np.ndarray, pts, start: np.ndarray, odd: bool) -> None:
    """2-opt and end flips in place until no move shortens the travel."""
    e0, x0, e1, x1 = pts
    n = len(order)

    def arrays():
        idx = np.array(order)
        E = np.where(flip[idx, None], e1[idx], e0[idx])
        X = np.where(flip[idx, None], x1[idx], x0[idx])
        return E, X, np.vstack([start, X[:-1]]), np.vstack([E[1:], [np.nan, np.nan]])

    for _ in range(100):
        improved = False
        E, X, prev, nxt = arrays()
        for i in range(n):  # reverse order[i..j]
            j = np.arange(i + 1, n)
            if not len(j):
                break
            old = np.hypot(*(E[i] - prev[i])) + np.nan_to_num(np.hypot(*(nxt[j] - X[j]).T))
            new = np.hypot(*(X[j] - prev[i]).T) + np.nan_to_num(np.hypot(*(nxt[j] - E[i]).T))
            k = int(np.argmin(new - old))
            if new[k] - old[k] < -1e-9:
                seg = order[i : j[k] + 1][::-1]
                order[i : j[k] + 1] = seg
                if odd:
                    flip[seg] ^= True
                improved = True
                E, X, prev, nxt = arrays()
        for i, s in enumerate(order):  # try entering each stroke from its other end
            p = prev[i] if i == 0 else (x1 if flip[order[i - 1]] else x0)[order[i - 1]]
            nq = None if i == n - 1 else (e1 if flip[order[i + 1]] else e0)[order[i + 1]]

            def cost(f: bool, s: int = s, p: np.ndarray = p, nq: np.ndarray | None = nq) -> float:
                c = float(np.hypot(*((e1 if f else e0)[s] - p)))
                return c + (0.0 if nq is None else float(np.hypot(*(nq - (x1 if f else x0)[s]))))

            if cost(not flip[s]) < cost(bool(flip[s])) - 1e-9:
                flip[s] ^= True
                improved = True
        if not improved:
            return


def order_strokes(strokes: Sequence[Stroke], start: Pt, passes: int) -> list[Stroke]:
    """Order and orient strokes for least travel from ``start`` (mm).

    Greedy nearest neighbour and the given order are both improved by 2-opt
    and end flips; the shorter wins, so travel never exceeds the given order's.
    """
    n = len(strokes)
    if n < 2:
        return list(strokes)
    pts = _ends(strokes, passes)
    s0 = np.asarray(start, float)
    left, here, nn, nn_flip = set(range(n)), s0, [], np.zeros(n, bool)
    while left:
        cand = np.array(sorted(left))
        d0 = np.hypot(*(pts[0][cand] - here).T)
        d1 = np.hypot(*(pts[2][cand] - here).T)
        k = int(np.argmin(np.minimum(d0, d1)))
        s = int(cand[k])
        nn_flip[s] = d1[k] < d0[k]
        nn.append(s)
        left.remove(s)
        here = (pts[3] if nn_flip[s] else pts[1])[s]
    best: tuple[float, list[Stroke]] | None = None
    for order, flip in ((nn, nn_flip), (list(range(n)), np.zeros(n, bool))):
        _improve(order, flip, pts, s0, passes % 2 == 1)
        tour = [strokes[i].reversed() if flip[i] else strokes[i] for i in order]
        cost = travel_length(tour, start, passes)
        if best is None or cost < best[0] - 1e-9:
            best = (cost, tour)
    assert best is not None
    return best[1]


def _tangent(path: np.ndarray, at_end: bool) -> np.ndarray:
    """Unit direction of motion leaving the start, or arriving at the end."""
    return _unit(path[-1] - path[-2]) if at_end else _unit(path[1] - path[0])


class _Settings(NamedTuple):
    """The rig in toolpath units: heights and lead mm, feeds mm/min, dwell s."""

    seal_z: float
    travel_z: float
    seal_feed: float
    travel_feed: float
    plunge_feed: float
    dwell: float
    lead: float
    passes: int
    start: Pt = (0.0, 0.0)

    @classmethod
    def from_rig(cls, rig: Rig) -> _Settings:
        mm, per_min = 1e3, 6e4  # the one place SI becomes mm and mm/min
        return cls(
            rig.seal_height * mm,
            rig.travel_height * mm,
            rig.seam_speed * per_min,
            rig.travel_speed * per_min,
            rig.plunge_speed * per_min,
            float(rig.dwell),
            rig.lead * mm,
            int(rig.passes),
        )


def _moves(strokes: Sequence[Stroke], c: _Settings) -> list[Move]:
    """The move list: lift, then per stroke travel, touch-down, dwell, passes, lift."""
    moves = [Move("lift", c.start[0], c.start[1], c.travel_z, c.plunge_feed, 0)]
    for n, st in enumerate(strokes, start=1):
        a = np.asarray(st.path, float)
        ex, ey = float(a[0, 0]), float(a[0, 1])
        if c.lead > 0 and len(a) > 1:
            lx, ly = a[0] - c.lead * _tangent(a, False)
            moves.append(Move("travel", float(lx), float(ly), c.travel_z, c.travel_feed, n))
            moves.append(Move("lead_in", ex, ey, c.seal_z, c.plunge_feed, n))
        else:
            moves.append(Move("travel", ex, ey, c.travel_z, c.travel_feed, n))
            moves.append(Move("plunge", ex, ey, c.seal_z, c.plunge_feed, n))
        if c.dwell > 0:
            moves.append(Move("dwell", ex, ey, c.seal_z, 0.0, n, c.dwell))
        last = a
        for k in range(c.passes if len(a) > 1 else 0):
            last = a if k % 2 == 0 else a[::-1]
            moves.extend(
                Move("seal", float(x), float(y), c.seal_z, c.seal_feed, n) for x, y in last[1:]
            )
        ex, ey = moves[-1].x, moves[-1].y
        if c.lead > 0 and len(a) > 1:
            lx, ly = np.array([ex, ey]) + c.lead * _tangent(last, True)
            moves.append(Move("lead_out", float(lx), float(ly), c.travel_z, c.plunge_feed, n))
        else:
            moves.append(Move("lift", ex, ey, c.travel_z, c.plunge_feed, n))
    return moves


def _problem(source: str, path: str, message: str) -> DesignError:
    return DesignError([Problem(file=source, path=path, message=message)])


def plan_toolpath(pattern: SeamPattern, rig: Rig, *, source: str = "<design>") -> ToolpathPlan:
    """Plan the sealing of ``pattern`` on ``rig`` (the one place SI becomes mm, mm/min).

    The pattern is placed with its (0, 0) at ``bed_origin(pattern, rig)``; the
    head is assumed to start at machine zero.

    Raises:
        DesignError: nothing to seal, travel height not above the sealing
            height, a non-finite value, or a move (leads included) off the bed.
    """
    c = _Settings.from_rig(rig)
    if not all(map(math.isfinite, c[:-1])) or not pattern.seams:
        raise _problem(
            source, "rig", "the rig settings or the seam pattern are empty or not finite"
        )
    if c.travel_z <= c.seal_z:
        raise _problem(source, "rig.travel_height", "must be above rig.seal_height")
    if min(c.seal_feed, c.travel_feed, c.plunge_feed) <= 0 or c.passes < 1:
        raise _problem(source, "rig", "speeds must be positive and passes at least 1")
    strokes = add_overlaps(merge_seams(pattern.seams), pattern.seams, rig.overlap * 1e3)
    ox, oy = bed_origin(pattern, rig)
    strokes = order_strokes([s.shifted(ox, oy) for s in strokes], c.start, c.passes)
    moves = _moves(strokes, c)
    xyz = np.array([(m.x, m.y, m.z) for m in moves])
    if not np.isfinite(xyz).all():
        raise _problem(source, "network", "the toolpath has a non-finite coordinate")
    bx, by = rig.bed_size[0] * 1e3, rig.bed_size[1] * 1e3
    lo, hi = xyz[:, :2].min(axis=0), xyz[:, :2].max(axis=0)
    if lo[0] < -1e-9 or lo[1] < -1e-9 or hi[0] > bx + 1e-9 or hi[1] > by + 1e-9:
        raise _problem(
            source,
            "rig.bed_size",
            f"the toolpath spans x {lo[0]:.1f}..{hi[0]:.1f} mm, y {lo[1]:.1f}..{hi[1]:.1f} mm "
            f"on the bed (pattern placed at rig.origin = ({ox:.1f}, {oy:.1f}) mm, leads "
            f"included), outside the bed 0..{bx:.1f} x 0..{by:.1f} mm: move rig.origin or "
            "enlarge rig.bed_size",
        )
    step = np.diff(xyz, axis=0)
    xy, dz = np.hypot(step[:, 0], step[:, 1]), np.abs(step[:, 2])
    kinds = np.array([m.kind for m in moves[1:]])
    seal = float(xy[kinds == "seal"].sum())
    ramp = np.isin(kinds, ("lead_in", "lead_out"))
    travel = float(xy[(kinds == "travel") | ramp].sum())
    vertical = float(dz[np.isin(kinds, ("plunge", "lift"))].sum())
    ramp3d = float(np.hypot(xy[ramp], dz[ramp]).sum())
    dwells = sum(m.seconds for m in moves)
    time = 60 * (  # the first lift from Z0 is counted, not known in vertical_length
        seal / c.seal_feed
        + float(xy[kinds == "travel"].sum()) / c.travel_feed
        + (vertical + ramp3d + c.travel_z) / c.plunge_feed
    )
    return ToolpathPlan(
        strokes=tuple(strokes),
        moves=tuple(moves),
        passes=c.passes,
        seal_z=c.seal_z,
        travel_z=c.travel_z,
        seal_feed=c.seal_feed,
        travel_feed=c.travel_feed,
        plunge_feed=c.plunge_feed,
        dwell=c.dwell,
        start=c.start,
        seal_length=seal,
        travel_length=travel,
        vertical_length=vertical,
        estimated_time=time + dwells,
        bounds=(float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])),
        origin=(ox, oy),
    )

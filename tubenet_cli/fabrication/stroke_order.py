"""Ordering strokes to minimise travel: nearest neighbour, 2-opt and end flips (mm)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import shapely

from tubenet_cli.fabrication.strokes import Pt, Stroke

__all__ = ["order_strokes", "travel_length"]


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
    """2-opt and end flips in place until no move shortens the travel.

    Every pass tries, for i = 0, 1, ..., the best reversal of order[i..j] (the first j of
    least travel), then every stroke entered from its other end; a move is made when it
    saves more than 1e-9 mm. Where moves are sparse (issue 24: a 3000-tube network's
    passes make one or two each, for up to 100 passes), the next i that has a move is
    found for all i at once (:func:`_next_reversal`, :func:`_flip_gains`) instead of one
    O(n) scan per i; it is the same i, the same j and the same travel, to the last bit.
    """
    n = len(order)
    ends = _EndIndex(pts[0], pts[2])
    sparse = False  # the previous pass made few reversals: look the next one up
    for _ in range(100):
        improved = False
        reversals = 0
        tour = _Tour(order, flip, pts, start)
        E, prev, tail = tour.E, tour.prev, tour.tail
        xs, ys, nxs, nys = tour.xs, tour.ys, tour.nxs, tour.nys
        i = 0
        while i + 1 < n:  # reverse order[i..j]
            if sparse:
                found = _next_reversal(i, E, prev, tail, xs, ys, nxs, nys, ends, tour.pos)
                if found is None:
                    break
                i, j_k = found
            else:
                old = np.hypot(*(E[i] - prev[i])) + tail[i + 1 :]
                ahead = np.hypot(nxs[i + 1 :] - E[i, 0], nys[i + 1 :] - E[i, 1])
                ahead[-1] = 0.0  # j = n - 1: nothing after the reversed run
                new = np.hypot(xs[i + 1 :] - prev[i, 0], ys[i + 1 :] - prev[i, 1]) + ahead
                k = int(np.argmin(new - old))
                if not new[k] - old[k] < -1e-9:
                    i += 1
                    continue
                j_k = i + 1 + k
            tour.reverse(i, j_k, odd)
            improved = True
            reversals += 1
            i += 1
        order[:] = tour.idx.tolist()
        sparse = reversals * _LOOKUP_COST < n
        if _flip_ends(order, flip, pts, start):
            improved = True
        if not improved:
            return


class _Tour:
    """The order as arrays by position: entries E, exits X, the point before each entry
    (prev) and after each exit (nxt: nan after the last), the travel after each exit
    (tail: 0 after the last), and the position of every stroke. A reversal updates only
    the positions it touches (issue 24: rebuilding all after each one was O(n))."""

    def __init__(self, order: list[int], flip: np.ndarray, pts, start: np.ndarray) -> None:
        self.flip, self.pts = flip, pts
        n = len(order)
        self.idx = np.array(order, dtype=np.int64)
        self.pos = np.empty(n, dtype=np.int64)
        self.pos[self.idx] = np.arange(n)
        self.E = np.empty((n, 2))
        self.X = np.empty((n, 2))
        self.prev = np.empty((n, 2))
        self.prev[0] = start
        self.nxt = np.empty((n, 2))
        self.nxt[-1] = np.nan
        self.tail = np.zeros(n)
        self.xs, self.ys, self.nxs, self.nys = (np.empty(n) for _ in range(4))
        self._fill(0, n - 1)

    def _fill(self, lo: int, hi: int) -> None:
        """Recompute what depends on the strokes at positions lo..hi."""
        e0, x0, e1, x1 = self.pts
        n = self.idx.size
        part = self.idx[lo : hi + 1]
        f = self.flip[part, None]
        self.E[lo : hi + 1] = np.where(f, e1[part], e0[part])
        self.X[lo : hi + 1] = np.where(f, x1[part], x0[part])
        first, last = max(lo, 1), min(hi + 1, n - 1)  # positions whose prev changed
        self.prev[first : last + 1] = self.X[first - 1 : last]
        a, b = max(lo - 1, 0), min(hi, n - 2)  # positions whose nxt changed
        self.nxt[a : b + 1] = self.E[a + 1 : b + 2]
        self.tail[a : b + 1] = np.hypot(*(self.nxt[a : b + 1] - self.X[a : b + 1]).T)
        self.xs[lo : hi + 1], self.ys[lo : hi + 1] = self.X[lo : hi + 1].T
        self.nxs[a : b + 1], self.nys[a : b + 1] = self.nxt[a : b + 1].T

    def reverse(self, i: int, j: int, odd: bool) -> None:
        """Reverse positions i..j (and flip those strokes when passes are odd)."""
        seg = self.idx[i : j + 1][::-1].copy()
        self.idx[i : j + 1] = seg
        if odd:
            self.flip[seg] ^= True
        self.pos[seg] = np.arange(i, j + 1)
        self._fill(i, j)


_LOOKUP_COST = 200
"""One look-up of the next reversal costs about as much as this many scans of one i."""


class _EndIndex:
    """Both ends of every stroke in an STRtree, for "which strokes end within r of p"."""

    def __init__(self, a: np.ndarray, b: np.ndarray) -> None:
        self.tree = shapely.STRtree(shapely.points(np.vstack([a, b])))
        self.stroke = np.concatenate([np.arange(len(a)), np.arange(len(b))])

    def near(self, points: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(query index, stroke) pairs with a stroke end within ``radii`` of ``points``.

        A superset of the pairs closer than the radii in ``np.hypot``: the radii are
        widened by 1e-9 relative and 1e-9 mm over GEOS's own distance.
        """
        wide = radii * (1.0 + 1e-9) + 1e-9
        query, hit = self.tree.query(shapely.points(points), predicate="dwithin", distance=wide)
        return query, self.stroke[hit]


def _next_reversal(i0, E, prev, tail, xs, ys, nxs, nys, ends: _EndIndex, pos):
    """The first i >= i0 whose best reversal saves travel, and that reversal's j; or None.

    A reversal of order[i..j] changes the travel by
    new - old = (|X_j - P_i| + |N_j - E_i|) - (|E_i - P_i| + tail_j): it can only
    save travel if |X_j - P_i| < |E_i - P_i| (X_j near P_i) or |N_j - E_i| < tail_j
    (E_i near N_j). Both are radius queries on the strokes' ends; the travel of every
    such (i, j) is computed with the scan's own expressions, so a j left out has
    new >= old in floating point too (rounding is monotonic) and the scan's first
    least j is among the ones kept.
    """
    n = len(tail)
    rows = np.arange(i0, n - 1)
    d_in = np.hypot(E[rows, 0] - prev[rows, 0], E[rows, 1] - prev[rows, 1])
    qa, sa = ends.near(prev[rows], d_in)  # X_j (an end of stroke order[j]) near P_i
    ia, ja = rows[qa], pos[sa]
    cols = np.arange(i0 + 1, n - 1)  # N_j = E_{j+1}, an end of stroke order[j + 1]
    qb, sb = ends.near(np.column_stack([nxs[cols], nys[cols]]), tail[cols])
    jb, ib = cols[qb], pos[sb]
    i_all, j_all = np.concatenate([ia, ib]), np.concatenate([ja, jb])
    keep = (i_all >= i0) & (j_all > i_all)
    i_all, j_all = i_all[keep], j_all[keep]
    if i_all.size == 0:
        return None
    old = np.hypot(E[i_all, 0] - prev[i_all, 0], E[i_all, 1] - prev[i_all, 1]) + tail[j_all]
    ahead = np.hypot(nxs[j_all] - E[i_all, 0], nys[j_all] - E[i_all, 1])
    ahead[j_all == n - 1] = 0.0
    new = np.hypot(xs[j_all] - prev[i_all, 0], ys[j_all] - prev[i_all, 1]) + ahead
    gain = new - old
    saving = gain < -1e-9
    if not np.any(saving):
        return None
    i = int(i_all[saving].min())
    mine = i_all == i
    j_mine, g_mine = j_all[mine], gain[mine]
    best = g_mine == g_mine.min()
    return i, int(j_mine[best].min())


def _flip_ends(order: list[int], flip: np.ndarray, pts, start: np.ndarray) -> bool:
    """Enter each stroke from its other end where that is shorter, for i = 0, 1, ...

    The decision at i depends on the exit of stroke i - 1 (flipped or not in this same
    sweep) and the entry of stroke i + 1 (not yet visited): all are computed at once
    from the flips as they are, and recomputed one by one only after a flip. Returns
    whether any stroke was flipped.
    """
    e0, x0, e1, x1 = pts
    n = len(order)
    idx = np.array(order)
    gains = _flip_gains(idx, flip, pts, start)
    todo = np.flatnonzero(gains)
    changed, after_flip, t = False, -2, 0
    i = int(todo[0]) if todo.size else n
    while i < n:
        s = order[i]
        if after_flip == i - 1:  # the exit before it has just changed
            p = start if i == 0 else (x1 if flip[order[i - 1]] else x0)[order[i - 1]]
            nq = None if i == n - 1 else (e1 if flip[order[i + 1]] else e0)[order[i + 1]]
            better = (
                _flip_cost(not flip[s], s, p, nq, pts)
                < _flip_cost(bool(flip[s]), s, p, nq, pts) - 1e-9
            )
        else:
            better = bool(gains[i])
        if better:
            flip[s] ^= True
            changed, after_flip = True, i
            i += 1
            continue
        t = int(np.searchsorted(todo, i + 1))
        i = int(todo[t]) if t < todo.size else n
    return changed


def _flip_cost(f: bool, s: int, p: np.ndarray, nq: np.ndarray | None, pts) -> float:
    e0, x0, e1, x1 = pts
    c = float(np.hypot(*((e1 if f else e0)[s] - p)))
    return c + (0.0 if nq is None else float(np.hypot(*(nq - (x1 if f else x0)[s]))))


def _flip_gains(idx: np.ndarray, flip: np.ndarray, pts, start: np.ndarray) -> np.ndarray:
    """Per position: entering that stroke from its other end saves > 1e-9 mm (flips as is)."""
    e0, x0, e1, x1 = pts
    f = flip[idx]
    exit_ = np.where(f[:, None], x1[idx], x0[idx])
    entry = np.where(f[:, None], e1[idx], e0[idx])
    p = np.vstack([start, exit_[:-1]])
    nq = np.vstack([entry[1:], [np.nan, np.nan]])

    def cost(flipped: np.ndarray) -> np.ndarray:
        e = np.where(flipped[:, None], e1[idx], e0[idx])
        x = np.where(flipped[:, None], x1[idx], x0[idx])
        c = np.hypot(e[:, 0] - p[:, 0], e[:, 1] - p[:, 1])
        after = np.hypot(nq[:, 0] - x[:, 0], nq[:, 1] - x[:, 1])
        after[-1] = 0.0
        return c + after

    return cost(~f) < cost(f) - 1e-9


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
    here, nn, nn_flip = s0, [], np.zeros(n, bool)
    used = np.zeros(n, bool)  # a mask, not a sorted candidate list per step (issue 12)
    (ax, ay), (bx, by) = np.array(pts[0].T), np.array(pts[2].T)  # contiguous columns
    for _ in range(n):
        d0 = np.hypot(ax - here[0], ay - here[1])
        d1 = np.hypot(bx - here[0], by - here[1])
        k = int(np.argmin(np.where(used, np.inf, np.minimum(d0, d1))))  # lowest index on ties
        nn_flip[k] = d1[k] < d0[k]
        nn.append(k)
        used[k] = True
        here = (pts[3] if nn_flip[k] else pts[1])[k]
    best: tuple[float, list[Stroke]] | None = None
    for order, flip in ((nn, nn_flip), (list(range(n)), np.zeros(n, bool))):
        _improve(order, flip, pts, s0, passes % 2 == 1)
        tour = [strokes[i].reversed() if flip[i] else strokes[i] for i in order]
        cost = travel_length(tour, start, passes)
        if best is None or cost < best[0] - 1e-9:
            best = (cost, tour)
    assert best is not None
    return best[1]

"""Ordering strokes to minimise travel: nearest neighbour, 2-opt and end flips (mm)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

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
    """2-opt and end flips in place until no move shortens the travel."""
    e0, x0, e1, x1 = pts
    n = len(order)

    def arrays():
        idx = np.array(order)
        E = np.where(flip[idx, None], e1[idx], e0[idx])
        X = np.where(flip[idx, None], x1[idx], x0[idx])
        prev, nxt = np.vstack([start, X[:-1]]), np.vstack([E[1:], [np.nan, np.nan]])
        # per pass, not per i (issue 12): the reversal's old cost after j, and the columns
        tail = np.hypot(*(nxt - X).T)
        tail[-1] = 0.0  # no stroke after the last (nan_to_num of the nan)
        cols = (np.ascontiguousarray(X[:, 0]), np.ascontiguousarray(X[:, 1]))
        ncols = (np.ascontiguousarray(nxt[:, 0]), np.ascontiguousarray(nxt[:, 1]))
        return E, X, prev, nxt, tail, cols, ncols

    for _ in range(100):
        improved = False
        E, X, prev, nxt, tail, (xs, ys), (nxs, nys) = arrays()
        for i in range(n):  # reverse order[i..j]
            if i + 1 >= n:
                break
            old = np.hypot(*(E[i] - prev[i])) + tail[i + 1 :]
            ahead = np.hypot(nxs[i + 1 :] - E[i, 0], nys[i + 1 :] - E[i, 1])
            ahead[-1] = 0.0  # j = n - 1: nothing after the reversed run
            new = np.hypot(xs[i + 1 :] - prev[i, 0], ys[i + 1 :] - prev[i, 1]) + ahead
            k = int(np.argmin(new - old))
            if new[k] - old[k] < -1e-9:
                j_k = i + 1 + k
                seg = order[i : j_k + 1][::-1]
                order[i : j_k + 1] = seg
                if odd:
                    flip[seg] ^= True
                improved = True
                E, X, prev, nxt, tail, (xs, ys), (nxs, nys) = arrays()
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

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

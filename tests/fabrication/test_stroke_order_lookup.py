"""The stroke order's look-ups (issue 24) make the same moves as the plain scans.

``_reference_improve`` is the 2-opt and end-flip loop as it was before issue 24
(one O(n) scan per i, every array rebuilt after each reversal); the order and
the directions ``order_strokes`` gives must be the same, stroke for stroke, on
random strokes (scattered, on a grid with exact ties, serpentine rows), with
odd and even numbers of passes.
"""

from __future__ import annotations

import numpy as np
import pytest

from tubenet_cli.fabrication import stroke_order
from tubenet_cli.fabrication.strokes import Stroke


def _reference_improve(
    order: list[int], flip: np.ndarray, pts, start: np.ndarray, odd: bool
) -> None:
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


def _strokes(kind: str, n: int, rng: np.random.Generator) -> list[Stroke]:
    if kind == "scattered":
        a = rng.uniform(0, 300, (n, 2))
        b = a + rng.uniform(-40, 40, (n, 2))
    elif kind == "grid":  # many equal travels: the ties must break the same way
        a = rng.integers(0, 12, (n, 2)).astype(float) * 10.0
        b = a + rng.integers(-2, 3, (n, 2)).astype(float) * 10.0
    else:  # serpentine rows, shuffled: the shape of a tube network
        y = np.arange(n, dtype=float) * 11.0
        a = np.column_stack([np.zeros(n), y])
        b = np.column_stack([np.full(n, 200.0), y])
        a, b = a[rng.permutation(n)], b
    return [Stroke((tuple(p), tuple(q)), (k,)) for k, (p, q) in enumerate(zip(a, b, strict=True))]


@pytest.mark.parametrize("kind", ["scattered", "grid", "rows"])
@pytest.mark.parametrize("passes", [1, 2])
@pytest.mark.parametrize("seed", range(6))
def test_the_moves_are_those_of_the_plain_scan(kind, passes, seed, monkeypatch):
    rng = np.random.default_rng(seed)
    strokes = _strokes(kind, int(rng.integers(2, 160)), rng)
    start = (float(rng.uniform(-20, 20)), float(rng.uniform(-20, 20)))
    fast = stroke_order.order_strokes(strokes, start, passes)
    monkeypatch.setattr(stroke_order, "_improve", _reference_improve)
    plain = stroke_order.order_strokes(strokes, start, passes)
    assert [s.path for s in fast] == [s.path for s in plain]


def test_sparse_passes_use_the_look_up(monkeypatch):
    """With a cheap look-up every pass after the first looks moves up: still the same."""
    rng = np.random.default_rng(7)
    strokes = _strokes("rows", 120, rng)
    monkeypatch.setattr(stroke_order, "_LOOKUP_COST", 0)
    fast = stroke_order.order_strokes(strokes, (0.0, 0.0), 1)
    monkeypatch.setattr(stroke_order, "_improve", _reference_improve)
    plain = stroke_order.order_strokes(strokes, (0.0, 0.0), 1)
    assert [s.path for s in fast] == [s.path for s in plain]

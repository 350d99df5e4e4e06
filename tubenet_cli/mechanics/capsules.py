"""Gaps between the capsules of a chain of chords, and their derivatives in the turns (SI, m).

Tube i is a capsule of radius R_i around its chord, from seam i to seam i + 1.
Two non-neighbouring capsules (|i - j| >= 2) are apart when the distance of
their chords exceeds R_i + R_j. For chords that do not cross, that distance is
the least of the four distances of an end of one chord to the other chord, so
the constraint is written as one smooth *witness* per (seam m, chord j)::

    g_mj = |r_m - q_mj| - R_o - R_j >= 0,   q_mj = nearest point of chord j to r_m

with o the tube at seam m (m - 1 or m, whichever has |o - j| >= 2 and the larger
radius). Two chords lying flat on each other then touch at two witnesses, the
ends of their common stretch, each carrying a force. Turning seam k rotates
everything beyond it about r_k; with n = (r_m - q)/|r_m - q|::

    dg/dtau_k = [m > k] (r_m - r_k) x n  -  [j >= k] (q - r_k) x n
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

__all__ = [
    "segment_pairs",
    "pair_gaps",
    "pair_gap_values",
    "witnesses",
    "witness_rows",
    "witness_gaps",
    "witness_gap_values",
]


def segment_pairs(n: int) -> np.ndarray:
    """(i, j) for every non-neighbouring pair of n tubes, j >= i + 2 (a fresh copy)."""
    return _segment_pairs(n).copy()


@lru_cache(maxsize=16)
def _segment_pairs(n: int) -> np.ndarray:
    pairs = np.array([(i, j) for i in range(n) for j in range(i + 2, n)], dtype=int).reshape(-1, 2)
    pairs.setflags(write=False)  # shared by every call: read only
    return pairs


def _closest(p1, q1, p2, q2):
    """Closest points of segments p1-q1 and p2-q2 (rows), vectorised (Ericson, 5.1.9)."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a, e = np.sum(d1 * d1, 1), np.sum(d2 * d2, 1)
    b, c, f = np.sum(d1 * d2, 1), np.sum(d1 * r, 1), np.sum(d2 * r, 1)
    denom = a * e - b * b
    ok = denom > 1e-14 * a * e
    s = np.where(ok, np.clip((b * f - c * e) / np.where(ok, denom, 1.0), 0.0, 1.0), 0.0)
    t = (b * s + f) / e
    low, high = t < 0.0, t > 1.0
    s = np.where(low, np.clip(-c / a, 0.0, 1.0), np.where(high, np.clip((b - c) / a, 0.0, 1.0), s))
    t = np.clip(t, 0.0, 1.0)
    return p1 + s[:, None] * d1, p2 + t[:, None] * d2


def pair_gaps(vertices: np.ndarray, radii: np.ndarray):
    """Chord-to-chord gaps of all non-neighbouring pairs, m: (pairs, gaps, p_i, p_j)."""
    pairs = _segment_pairs(len(vertices) - 1)  # read only
    i, j = pairs[:, 0], pairs[:, 1]
    p_i, p_j = _closest(vertices[i], vertices[i + 1], vertices[j], vertices[j + 1])
    gaps = np.linalg.norm(p_j - p_i, axis=1) - radii[i] - radii[j]
    return pairs, gaps, p_i, p_j


SMALL_PAIRS = 10
"""Up to this many pairs (a chain of up to 6 tubes), :func:`pair_gap_values` works on
Python floats: numpy's calls cost more than the arithmetic of so few pairs."""


def pair_gap_values(vertices: np.ndarray, radii) -> np.ndarray:
    """The gaps of :func:`pair_gaps` alone, m: the same bits (the same operations in the
    same order on the same floats; a chain of a few tubes without numpy's call overhead)."""
    pairs = _segment_pairs(len(vertices) - 1)
    if len(pairs) > SMALL_PAIRS:
        return pair_gaps(vertices, np.asarray(radii))[1]
    v, r = vertices.tolist(), np.asarray(radii).tolist()
    out = []
    for i, j in pairs.tolist():
        (p1x, p1y), (q1x, q1y), (p2x, p2y), (q2x, q2y) = v[i], v[i + 1], v[j], v[j + 1]
        d1x, d1y, d2x, d2y = q1x - p1x, q1y - p1y, q2x - p2x, q2y - p2y
        rx, ry = p1x - p2x, p1y - p2y
        a, e = d1x * d1x + d1y * d1y, d2x * d2x + d2y * d2y
        if a == 0.0 or e == 0.0:  # a chord of length 0: numpy's NaN and infinities
            return pair_gaps(vertices, np.asarray(radii))[1]
        b, c, f = d1x * d2x + d1y * d2y, d1x * rx + d1y * ry, d2x * rx + d2y * ry
        denom = a * e - b * b
        s = _unit((b * f - c * e) / denom) if denom > 1e-14 * a * e else 0.0
        t = (b * s + f) / e
        if t < 0.0:
            s = _unit(-c / a)
        elif t > 1.0:
            s = _unit((b - c) / a)
        t = _unit(t)
        dx = (p2x + t * d2x) - (p1x + s * d1x)
        dy = (p2y + t * d2y) - (p1y + s * d1y)
        out.append(math.sqrt(dx * dx + dy * dy) - r[i] - r[j])
    return np.array(out, dtype=float)


def _unit(x: float) -> float:
    """``np.clip(x, 0, 1)`` of one float (but for the sign of a zero, squared away above)."""
    return 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)


def witnesses(radii: np.ndarray) -> np.ndarray:
    """Rows (seam m, chord j, tube o at the seam) of every witness (module docstring)."""
    n = len(radii)
    rows = []
    for m in range(n + 1):
        for j in range(n):
            owners = [o for o in (m - 1, m) if 0 <= o < n and abs(o - j) >= 2]
            if owners:
                rows.append((m, j, max(owners, key=lambda o: (radii[o], -o))))
    return np.array(rows, dtype=int).reshape(-1, 3)


def witness_rows(radii) -> np.ndarray:
    """:func:`witnesses` of ``radii``, shared and read only: the rows depend on the radii
    only through which of two neighbours is the larger (the tube at a seam), so every
    pressure of a sweep whose radii keep their order has the same rows."""
    r = np.asarray(radii, dtype=float)
    if not np.all(np.isfinite(r)):
        return witnesses(r)
    return _witness_rows(r.size, tuple((r[:-1] >= r[1:]).tolist()))


@lru_cache(maxsize=64)
def _witness_rows(n: int, order: tuple[bool, ...]) -> np.ndarray:
    """The rows of :func:`witnesses` for n tubes with radii[k] >= radii[k + 1] as ``order``
    says: where both tubes at seam m can own a witness, m - 1 is taken iff order[m - 1]."""
    rows = []
    for m in range(n + 1):
        for j in range(n):
            owners = [o for o in (m - 1, m) if 0 <= o < n and abs(o - j) >= 2]
            if owners:
                rows.append(
                    (m, j, (m - 1 if order[m - 1] else m) if len(owners) == 2 else owners[0])
                )
    out = np.array(rows, dtype=int).reshape(-1, 3)
    out.setflags(write=False)
    return out


def _nearest(vertices: np.ndarray, rows: np.ndarray):
    """(seam points r_m, nearest points q, r_m - q, |r_m - q|) of the witnesses ``rows``."""
    m, j = rows[:, 0], rows[:, 1]
    point, start, end = vertices[m], vertices[j], vertices[j + 1]
    d = end - start
    along, square = (point - start) * d, d * d  # sums of two columns written out: x + y,
    s = np.clip((along[:, 0] + along[:, 1]) / (square[:, 0] + square[:, 1]), 0.0, 1.0)
    q = start + s[:, None] * d  # what np.sum(..., axis=1) and np.linalg.norm add, in order
    gap_vec = point - q
    g2 = gap_vec * gap_vec
    return point, q, gap_vec, np.sqrt(g2[:, 0] + g2[:, 1])


def witness_gap_values(vertices: np.ndarray, radii: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """The gaps (w,) of :func:`witness_gaps` alone (the same bits), without the derivatives."""
    dist = _nearest(vertices, rows)[3]
    result: np.ndarray = dist - radii[rows[:, 2]] - radii[rows[:, 1]]
    return result


def witness_gaps(vertices: np.ndarray, radii: np.ndarray, rows: np.ndarray):
    """(gaps (w,), d gaps / d turns (w, n - 1), nearest points q (w, 2)) of the witnesses."""
    m, j, o = rows[:, 0], rows[:, 1], rows[:, 2]
    point, q, gap_vec, dist = _nearest(vertices, rows)
    n = gap_vec / np.maximum(dist, 1e-300)[:, None]
    seams = np.arange(1, len(vertices) - 1)
    at = vertices[seams][None, :, :]

    def moment(x):  # (x - r_k) x n, per witness and seam
        arm = x[:, None, :] - at
        return arm[..., 0] * n[:, None, 1] - arm[..., 1] * n[:, None, 0]

    jac = np.where(m[:, None] > seams[None, :], moment(point), 0.0)
    jac -= np.where(j[:, None] >= seams[None, :], moment(q), 0.0)
    return dist - radii[o] - radii[j], jac, q

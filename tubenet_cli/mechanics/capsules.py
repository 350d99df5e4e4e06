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
import operator
from collections.abc import Iterator
from functools import lru_cache

import numpy as np

__all__ = [
    "segment_pairs",
    "pair_gaps",
    "pair_gap_values",
    "pair_gap_floats",
    "witnesses",
    "witness_rows",
    "witness_gaps",
    "witness_gap_values",
    "witness_row_tuples",
    "witness_floats",
    "WitnessRows",
]


def segment_pairs(n: int) -> np.ndarray:
    """(i, j) for every non-neighbouring pair of n tubes, j >= i + 2 (a fresh copy)."""
    return _segment_pairs(n).copy()


@lru_cache(maxsize=16)
def _segment_pairs(n: int) -> np.ndarray:
    pairs = np.array([(i, j) for i in range(n) for j in range(i + 2, n)], dtype=int).reshape(-1, 2)
    pairs.setflags(write=False)  # shared by every call: read only
    return pairs


@lru_cache(maxsize=16)
def _pair_ends(n: int) -> np.ndarray:
    """The seams at both ends of both chords of every pair: i, i + 1, j, j + 1 (one take)."""
    pairs = _segment_pairs(n)
    i, j = pairs[:, 0], pairs[:, 1]
    ends = np.concatenate([i, i + 1, j, j + 1])
    ends.setflags(write=False)
    return ends


def _closest(p1, q1, p2, q2):
    """Closest points of segments p1-q1 and p2-q2 (rows), vectorised (Ericson, 5.1.9).

    The sums of two columns are ``np.add.reduce`` (what ``np.sum`` calls), the clips the
    arrays' own ``clip`` (what ``np.clip`` calls): the same bits without the wrappers. The
    rows may have batch axes in front: (..., k, 2).
    """
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    add = np.add.reduce
    a, e = add(d1 * d1, -1), add(d2 * d2, -1)
    b, c, f = add(d1 * d2, -1), add(d1 * r, -1), add(d2 * r, -1)
    denom = a * e - b * b
    ok = denom > 1e-14 * a * e
    s = np.where(ok, ((b * f - c * e) / np.where(ok, denom, 1.0)).clip(0.0, 1.0), 0.0)
    t = (b * s + f) / e
    low, high = t < 0.0, t > 1.0
    s = np.where(low, (-c / a).clip(0.0, 1.0), np.where(high, ((b - c) / a).clip(0.0, 1.0), s))
    t = t.clip(0.0, 1.0)
    return p1 + s[..., None] * d1, p2 + t[..., None] * d2


def pair_gaps(vertices: np.ndarray, radii: np.ndarray):
    """Chord-to-chord gaps of all non-neighbouring pairs, m: (pairs, gaps, p_i, p_j).

    ``vertices``: (n + 1, 2), or a batch (b, n + 1, 2) of chains (gaps (b, pairs), each
    chain's the bits it would get alone; ``radii`` (n,), or (b, n): each chain's own).
    """
    vertices = np.asarray(vertices)
    n = vertices.shape[-2] - 1
    pairs = _segment_pairs(n)  # read only
    k = len(pairs)
    ends = vertices[..., _pair_ends(n), :]  # at i, i + 1, j, j + 1
    p_i, p_j = _closest(
        ends[..., :k, :],
        ends[..., k : 2 * k, :],
        ends[..., 2 * k : 3 * k, :],
        ends[..., 3 * k :, :],
    )
    diff = p_j - p_i  # np.linalg.norm(diff, axis=1): the root of the rows' sums of squares
    gaps = (
        np.sqrt(np.add.reduce(diff * diff, -1)) - radii[..., pairs[:, 0]] - radii[..., pairs[:, 1]]
    )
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
    out = pair_gap_floats(vertices.tolist(), np.asarray(radii).tolist())
    if out is None:
        return pair_gaps(vertices, np.asarray(radii))[1]
    return np.array(out, dtype=float)


def pair_gap_floats(v: list, r: list) -> list[float] | None:
    """:func:`pair_gap_values` of a few tubes on lists (``tolist``: seam positions, radii),
    as a list; None where a chord has length 0 (numpy's NaN and infinities: ask it)."""
    out = []
    for gap in _gap_floats([p[0] for p in v], [p[1] for p in v], r):
        if gap is None:
            return None
        out.append(gap)
    return out


def pairs_apart(xs: list[float], ys: list[float], r: list[float], floor: float) -> bool | None:
    """Whether every gap of :func:`pair_gap_floats` of the seams (``xs``, ``ys``) is at
    least ``floor`` (pair by pair in its order: False at the first that is not, NaN
    included; True where there are no pairs); None where a chord of length 0 comes first
    (ask :func:`pair_gap_values`)."""
    for gap in _gap_floats(xs, ys, r):
        if gap is None:
            return None
        if not gap >= floor:
            return False
    return True


def _gap_floats(xs: list[float], ys: list[float], r: list[float]) -> Iterator[float | None]:
    """The gaps of :func:`pair_gap_values`, pair by pair in its order, on floats; None, and
    no more, where a chord has length 0 (numpy's NaN and infinities)."""
    sqrt = math.sqrt
    for i, j in _pair_list(len(xs) - 1):
        p1x, p1y, q1x, q1y = xs[i], ys[i], xs[i + 1], ys[i + 1]
        p2x, p2y, q2x, q2y = xs[j], ys[j], xs[j + 1], ys[j + 1]
        d1x, d1y, d2x, d2y = q1x - p1x, q1y - p1y, q2x - p2x, q2y - p2y
        rx, ry = p1x - p2x, p1y - p2y
        a, e = d1x * d1x + d1y * d1y, d2x * d2x + d2y * d2y
        if a == 0.0 or e == 0.0:
            yield None
            return
        b, c, f = d1x * d2x + d1y * d2y, d1x * rx + d1y * ry, d2x * rx + d2y * ry
        denom = a * e - b * b
        s = 0.0
        if denom > 1e-14 * a * e:  # _unit((b f - c e) / denom), written out
            s = (b * f - c * e) / denom
            s = 0.0 if s < 0.0 else (1.0 if s > 1.0 else s)
        t = (b * s + f) / e
        if t < 0.0:
            s = -c / a
            s, t = (0.0 if s < 0.0 else (1.0 if s > 1.0 else s)), 0.0
        elif t > 1.0:
            s = (b - c) / a
            s, t = (0.0 if s < 0.0 else (1.0 if s > 1.0 else s)), 1.0
        dx = (p2x + t * d2x) - (p1x + s * d1x)
        dy = (p2y + t * d2y) - (p1y + s * d1y)
        yield sqrt(dx * dx + dy * dy) - r[i] - r[j]


@lru_cache(maxsize=16)
def _pair_list(n: int) -> tuple[tuple[int, int], ...]:
    return tuple((i, j) for i, j in _segment_pairs(n).tolist())


def _unit(x: float) -> float:
    """``np.clip(x, 0, 1)`` of one float (but for the sign of a zero, squared away above)."""
    return 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)


def witnesses(radii: np.ndarray) -> np.ndarray:
    """Rows (seam m, chord j, tube o at the seam) of every witness (module docstring).

    Seam m lies between tubes m - 1 and m; o is whichever of them is at least two tubes
    from chord j, the one of larger radius where both are (the lower index on a tie).
    """
    radii = np.asarray(radii)
    n = len(radii)
    m = np.repeat(np.arange(n + 1), n)  # every (m, j), m-major: the rows' order
    j = np.tile(np.arange(n), n + 1)
    below = (m >= 1) & (np.abs(m - 1 - j) >= 2)  # tube m - 1 qualifies
    above = (m < n) & (np.abs(m - j) >= 2)  # tube m qualifies
    if n:
        larger = radii[np.minimum(m, n - 1)] > radii[np.maximum(m - 1, 0)]
    else:
        larger = np.zeros(0, dtype=bool)
    o = np.where(below & above, np.where(larger, m, m - 1), np.where(below, m - 1, m))
    keep = below | above
    return np.column_stack([m[keep], j[keep], o[keep]]).astype(int).reshape(-1, 3)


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


def witness_row_tuples(radii) -> tuple[tuple[int, int, int], ...]:
    """:func:`witness_rows` as tuples of Python ints (shared, as the rows are); ``radii``
    an array or a list of floats."""
    r = radii if isinstance(radii, list) else np.asarray(radii, dtype=float).tolist()
    if not all(map(math.isfinite, r)):
        return tuple((m, j, o) for m, j, o in witnesses(np.asarray(r)).tolist())
    return _witness_tuples(len(r), tuple(map(operator.ge, r[:-1], r[1:])))


@lru_cache(maxsize=64)
def _witness_tuples(n: int, order: tuple[bool, ...]) -> tuple[tuple[int, int, int], ...]:
    return tuple((m, j, o) for m, j, o in _witness_rows(n, order).tolist())


def witness_floats(vertices: list, radii: list, rows) -> list[tuple[float, float, float]]:
    """(gap, q_x, q_y) of every witness ``rows`` ((m, j, o) ints) on Python floats:
    ``vertices`` and ``radii`` as lists (``tolist``). The arithmetic of :func:`_nearest`
    and :func:`witness_gap_values`, in order: the gaps and nearest points of
    :func:`witness_gaps` to the bit (a chain of a few tubes without numpy's calls)."""
    out = []
    for m, j, o in rows:
        (px, py), (sx, sy), (ex, ey) = vertices[m], vertices[j], vertices[j + 1]
        dx, dy = ex - sx, ey - sy
        s = ((px - sx) * dx + (py - sy) * dy) / (dx * dx + dy * dy)
        s = 0.0 if s < 0.0 else (1.0 if s > 1.0 else s)  # np.clip, s within [0, 1] kept
        qx, qy = sx + s * dx, sy + s * dy
        gx, gy = px - qx, py - qy
        out.append((math.sqrt(gx * gx + gy * gy) - radii[o] - radii[j], qx, qy))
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


class WitnessRows:
    """The witnesses ``rows`` of one chain's capsules ``radii``, made ready for many
    evaluations: :func:`witness_gap_values` and :func:`witness_gaps` (gaps and Jacobian)
    with the same arithmetic, so the same bits, but their index arrays, radii and masks
    made once, the seam, start and end points taken in one indexing, and the nearest
    points of a chain shared by its gaps and its Jacobian (``nearest``).

    A roll-up step evaluates the same rows a few dozen times (SLSQP's iterates, Newton's
    difference quotients); each evaluation is a few dozen small numpy calls, whose cost is
    the call, not the arithmetic (``tests/mechanics/test_roll_step_functions.py``: every
    array equals the functions' to the bit).
    """

    def __init__(self, rows: np.ndarray, radii: np.ndarray) -> None:
        self.rows = rows = np.asarray(rows)
        m, j, o = rows[:, 0], rows[:, 1], rows[:, 2]
        self.size = len(rows)
        self._take = np.concatenate([m, j, j + 1])  # seam points, chord starts, chord ends
        self._r_o, self._r_j = radii[o], radii[j]  # subtracted one after the other, as there
        seams = np.arange(1, len(radii))  # the interior seams: one column each
        # where the seam point's arm is 0 (seam k not before m), then the nearest point's
        self._before = np.concatenate([~(m[:, None] > seams), ~(j[:, None] >= seams)])

    def nearest(self, vertices: np.ndarray):
        """(seam points r_m, nearest points q, r_m - q, |r_m - q|): ``_nearest``'s arrays.

        ``vertices``: (n + 1, 2), or a batch (b, n + 1, 2) of chains (then every array has
        the batch axis first; each chain's entries are those it would get alone).
        """
        w = self.size
        taken = vertices[..., self._take, :]
        point, start = taken[..., :w, :], taken[..., w : 2 * w, :]
        d = taken[..., 2 * w :, :] - start
        along, square = (point - start) * d, d * d
        s = ((along[..., 0] + along[..., 1]) / (square[..., 0] + square[..., 1])).clip(0.0, 1.0)
        q = start + s[..., None] * d
        gap_vec = point - q
        g2 = gap_vec * gap_vec
        return point, q, gap_vec, np.sqrt(g2[..., 0] + g2[..., 1])

    def values(self, vertices: np.ndarray, near=None) -> np.ndarray:
        """:func:`witness_gap_values` (``near``: this chain's :meth:`nearest`, if made)."""
        dist = (self.nearest(vertices) if near is None else near)[3]
        result: np.ndarray = dist - self._r_o - self._r_j
        return result

    def jacobian(self, vertices: np.ndarray, near=None) -> np.ndarray:
        """d gaps / d turns (w, n - 1) of :func:`witness_gaps` (``near`` as in :meth:`values`;
        a batch of chains: (b, w, n - 1))."""
        point, q, gap_vec, dist = self.nearest(vertices) if near is None else near
        n = gap_vec / np.maximum(dist, 1e-300)[..., None]
        # (x - r_k) x n per witness and seam, x the seam point (first w rows) and the
        # nearest point (last w): witness_gaps' differences and products, on (2w, n - 1)
        x = np.concatenate([point, q], axis=-2)
        both = np.concatenate([n, n], axis=-2)
        arms = np.subtract(x[..., 0:1], vertices[..., None, 1:-1, 0])
        arms *= both[..., 1:2]
        other = np.subtract(x[..., 1:2], vertices[..., None, 1:-1, 1])
        other *= both[..., 0:1]
        arms -= other
        np.copyto(arms, 0.0, where=self._before)  # np.where(m > k, ...), np.where(j >= k, ...)
        w = self.size
        jac: np.ndarray = np.subtract(arms[..., :w, :], arms[..., w:, :])
        return jac

"""The whole network as one closed surface: the tubes joined along their seams (SI, m).

The tubes of :func:`.surface.placed_rings` touch at their seams along a line
(both outlines end in the same junction point), so their union, as separate
closed meshes, is not a manifold: four faces meet at the seam's edges. Here
each seam is given a *neck*: the junction point of both outlines becomes the
same short segment, across the seam plane (along the bisector of the two
chords' normals), and the two tubes share the strip it sweeps. The strip is
left out (it is inside the body), and one surface remains in which every edge
belongs to exactly two faces, traversed once each way.

The neck's half-height is a quarter of the smallest distance, across the seam
plane, of the outlines' points next to the junction (the sheets leave the seam
tangent to that plane, so these are their first points off it), and at least
1e-4 of the narrower width, so that the two ends stay apart in a file's
32-bit floats: the neck is far below anything the section resolves. Where
pitched tubes are staggered along the axis, the strip is shared only where
both tubes are, and each ring is cut at the neighbours' ends so that no
vertex lies inside another face's edge.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tubenet_cli.design.layout import Design
from tubenet_cli.network.predict import PressureState
from tubenet_cli.network.surface import OUTLINE_POINTS, PlacedRing, placed_rings

__all__ = ["NetworkSurface", "network_surface", "NECK_FRACTION", "NECK_MIN"]

NECK_FRACTION = 0.25  # neck half-height over the nearest outline point's height
NECK_MIN = 1e-4  # and at least this fraction of the narrower tube's width (float32 files)


@dataclass(frozen=True)
class NetworkSurface:
    """One closed surface: vertices (n, 3) in m, faces (m, 3), each face's tube index."""

    vertices: np.ndarray
    faces: np.ndarray
    face_tube: np.ndarray


def _junction(ring: np.ndarray, point: np.ndarray) -> int:
    return int(np.argmin(np.linalg.norm(ring - point, axis=1)))


def _cusp_tangent(ring: np.ndarray, j: int) -> np.ndarray:
    """Unit direction from the middle of a junction's two neighbours to the junction."""
    size = len(ring)
    d = ring[j] - 0.5 * (ring[(j - 1) % size] + ring[(j + 1) % size])
    return d / np.linalg.norm(d)


def _necks(rings: list[PlacedRing], seams: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per interior seam k (between tubes k - 1 and k): the neck's ends (Y, Z), -n then +n.

    Across the sheets' common tangent at the seam, estimated from each outline's
    cusp (the sheets leave both tubes' junctions along it), t from tube k - 1 to
    tube k and n = t turned a quarter counter-clockwise.
    """
    necks = []
    for k in range(1, len(rings)):
        point = seams[k]
        left, right = rings[k - 1].ring, rings[k].ring
        jl, jr = _junction(left, point), _junction(right, point)
        t = _cusp_tangent(left, jl) - _cusp_tangent(right, jr)
        t = t / np.linalg.norm(t)
        n = np.array([-t[1], t[0]])
        heights = []
        for ring, j in ((left, jl), (right, jr)):
            size = len(ring)
            for m in (ring[(j - 1) % size], ring[(j + 1) % size]):
                heights.append(abs(float(np.dot(m - point, n))))
        narrower = min(rings[k - 1].width, rings[k].width)
        half = max(NECK_FRACTION * min(heights), NECK_MIN * narrower)
        necks.append((point - half * n, point + half * n))
    return necks


def _with_necks(
    placed: PlacedRing, seams: np.ndarray, necks: list, count: int
) -> tuple[np.ndarray, dict[int, int]]:
    """The ring with each shared junction split into its neck; {ring edge start: seam}."""
    ring = placed.ring
    i = placed.index
    splits = {}
    if i > 0:
        splits[_junction(ring, seams[i])] = i
    if i < count - 1:
        splits[_junction(ring, seams[i + 1])] = i + 1
    if not splits:
        return np.asarray(ring, dtype=float), {}
    pieces: list[np.ndarray] = []
    edges: dict[int, int] = {}
    done = size = 0
    for j in sorted(splits):  # copy the ring's rows, two neck ends in place of a junction
        pieces.append(ring[done:j])
        size += j - done
        seam = splits[j]
        lower, upper = necks[seam - 1]
        # counter-clockwise, a ring climbs (+n) at its right seam and descends at its left
        first, second = (lower, upper) if seam == i + 1 else (upper, lower)
        edges[size] = seam
        pieces.append(np.asarray([first, second], dtype=float))
        size += 2
        done = j + 1
    pieces.append(ring[done:])
    return np.concatenate(pieces), edges


def _strip(line_a, line_b, xa, xb) -> list[tuple[int, int, int]]:
    """Triangles between two lines along X (ring edge a -> b), breakpoints zipped."""
    out = []
    p = q = 0
    while p < len(xa) - 1 or q < len(xb) - 1:
        if q < len(xb) - 1 and (p == len(xa) - 1 or xb[q + 1] <= xa[p + 1]):
            out.append((line_a[p], line_b[q], line_b[q + 1]))
            q += 1
        else:
            out.append((line_a[p], line_b[q], line_a[p + 1]))
            p += 1
    return out


def _tube_part(placed: PlacedRing, rings: list[PlacedRing], ring, neck_edges, base: int):
    """One tube's vertex keys (X, Y, Z) in order of first use and its faces, as key rows.

    The lines along X: ring point j at every breakpoint of ``breaks[j]`` (the tube's ends,
    and on a neck the neighbour's ends between them); then the two cap centres. Faces:
    per ring edge j -> j + 1 the strip between both lines (the shared neck strip left
    out), then the caps (fans from the centre, at X0 turned inward). Rows are numbered
    from ``base``.
    """
    i, n = placed.index, len(ring)
    ends = [placed.x0, placed.x1]
    breaks: dict[int, list[float]] = {}
    for j, shared in neck_edges.items():  # a neck line is cut at both tubes' ends
        other = rings[shared - 1 if shared == i else shared]
        inner = [x for x in (other.x0, other.x1) if placed.x0 < x < placed.x1]
        for m in (j, j + 1):
            breaks[m] = sorted(set(ends + inner))
    counts = np.full(n, 2, dtype=np.int64)
    for m, xs in breaks.items():
        counts[m] = len(xs)
    first = base + np.concatenate([[0], np.cumsum(counts)[:-1]])  # row of (x0, ring[j])
    last = first + counts - 1  # row of (x1, ring[j])
    total = int(counts.sum())
    xs_all = np.empty(total)
    ys_all = np.repeat(ring, counts, axis=0)
    simple = counts == 2
    xs_all[first[simple] - base] = placed.x0
    xs_all[last[simple] - base] = placed.x1
    for m, xs in breaks.items():
        xs_all[first[m] - base : first[m] - base + counts[m]] = xs
    centre = ring.mean(axis=0)
    c0, c1 = base + total, base + total + 1
    keys = np.vstack(
        [np.column_stack([xs_all, ys_all]), [[placed.x0, *centre], [placed.x1, *centre]]]
    )
    k = (np.arange(n) + 1) % n
    # the usual strip of two lines of two points: (a0, b0, b1), (a0, b1, a1)
    plain = np.stack(
        [
            np.column_stack([first, first[k], last[k]]),
            np.column_stack([first, last[k], last]),
        ],
        axis=1,
    )  # (n, 2, 3)
    special = sorted(set(neck_edges) | set(np.flatnonzero(~(simple & simple[k])).tolist()))
    pieces: list[np.ndarray] = []
    done = 0
    for j in special:
        pieces.append(plain[done:j].reshape(-1, 3))
        done = j + 1
        kj = int(k[j])
        seam = neck_edges.get(j)
        if seam is None:
            xa = breaks.get(j, ends)
            xb = breaks.get(kj, ends)
            la = list(range(int(first[j]), int(first[j]) + len(xa)))
            lb = list(range(int(first[kj]), int(first[kj]) + len(xb)))
            pieces.append(np.asarray(_strip(la, lb, xa, xb), dtype=np.int64).reshape(-1, 3))
            continue
        other = rings[seam - 1 if seam == i else seam]  # the tube across this neck
        xs = breaks[j]
        tris = []
        for m in range(len(xs) - 1):
            if other.x0 <= xs[m] and xs[m + 1] <= other.x1:
                continue  # the shared strip: inside the body
            a, b = int(first[j]) + m, int(first[kj]) + m
            tris += [(a, b, b + 1), (a, b + 1, a + 1)]
        pieces.append(np.asarray(tris, dtype=np.int64).reshape(-1, 3))
    pieces.append(plain[done:].reshape(-1, 3))
    cap0 = np.column_stack([np.full(n, c0), first[k], first])
    cap1 = np.column_stack([np.full(n, c1), last, last[k]])
    faces = np.concatenate([*pieces, cap0, cap1])
    return keys, faces


def _first_use(keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct rows of ``keys`` in order of first use, and each row's index among them.

    Rows are equal as Python floats compare (-0.0 == 0.0), the first one kept: what a
    dict keyed by the rows' float tuples gives, in one stable sort.
    """
    if not np.isfinite(keys).all():
        raise ValueError("the 3-D surface has a non-finite vertex")
    order = np.lexsort((keys[:, 2], keys[:, 1], keys[:, 0]))  # stable: first use first
    rows = keys[order]
    new = np.ones(len(rows), dtype=bool)
    new[1:] = np.any(rows[1:] != rows[:-1], axis=1)
    group = np.cumsum(new) - 1  # group of each sorted row
    leader = order[new]  # first use of each group
    rank = np.empty(len(leader), dtype=np.int64)
    by_use = np.argsort(leader, kind="stable")
    rank[by_use] = np.arange(len(leader))
    index = np.empty(len(keys), dtype=np.int64)
    index[order] = rank[group]
    return keys[np.sort(leader)], index


def network_surface(
    design: Design, state: PressureState, points: int = OUTLINE_POINTS
) -> NetworkSurface:
    """The tubes of ``design`` at ``state`` joined into one closed surface (module docstring).

    Each tube's part is built on arrays (:func:`_tube_part`), its vertices keyed by their
    coordinates and shared where equal (:func:`_first_use`: the neck ends both tubes of
    a seam use), numbered in order of first use.
    """
    rings = placed_rings(design, state, points)
    seams = np.asarray(state.chain.vertices)
    necks = _necks(rings, seams)
    count = len(rings)
    keys, faces, owner = [], [], []
    base = 0
    for placed in rings:
        ring, neck_edges = _with_necks(placed, seams, necks, count)
        tube_keys, tube_faces = _tube_part(placed, rings, ring, neck_edges, base)
        keys.append(tube_keys)
        faces.append(tube_faces)
        owner.append(np.full(len(tube_faces), placed.index))
        base += len(tube_keys)
    vertices, index = _first_use(np.vstack(keys))
    return NetworkSurface(vertices, index[np.vstack(faces)].astype(np.int64), np.concatenate(owner))

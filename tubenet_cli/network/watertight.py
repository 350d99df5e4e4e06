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
    points: list[np.ndarray] = []
    edges: dict[int, int] = {}
    size = len(ring)
    for j in range(size):
        if j not in splits:
            points.append(ring[j])
            continue
        seam = splits[j]
        lower, upper = necks[seam - 1]
        # counter-clockwise, a ring climbs (+n) at its right seam and descends at its left
        first, second = (lower, upper) if seam == i + 1 else (upper, lower)
        edges[len(points)] = seam
        points.extend([first, second])
    return np.asarray(points), edges


def network_surface(
    design: Design, state: PressureState, points: int = OUTLINE_POINTS
) -> NetworkSurface:
    """The tubes of ``design`` at ``state`` joined into one closed surface (module docstring)."""
    rings = placed_rings(design, state, points)
    seams = np.asarray(state.chain.vertices)
    necks = _necks(rings, seams)
    count = len(rings)
    index: dict[tuple[float, float, float], int] = {}
    vertices: list[tuple[float, float, float]] = []
    faces: list[tuple[int, int, int]] = []
    owner: list[int] = []

    def vertex(x: float, yz: np.ndarray) -> int:
        key = (float(x), float(yz[0]), float(yz[1]))
        if key not in index:
            index[key] = len(vertices)
            vertices.append(key)
        return index[key]

    def add(tri: tuple[int, int, int], tube: int) -> None:
        faces.append(tri)
        owner.append(tube)

    def strip(line_a: list[int], line_b: list[int], xa: list[float], xb: list[float], tube: int):
        """Triangles between two lines along X (ring edge a -> b), breakpoints zipped."""
        p = q = 0
        while p < len(xa) - 1 or q < len(xb) - 1:
            if q < len(xb) - 1 and (p == len(xa) - 1 or xb[q + 1] <= xa[p + 1]):
                add((line_a[p], line_b[q], line_b[q + 1]), tube)
                q += 1
            else:
                add((line_a[p], line_b[q], line_a[p + 1]), tube)
                p += 1

    for placed in rings:
        ring, neck_edges = _with_necks(placed, seams, necks, count)
        i = placed.index
        ends = [placed.x0, placed.x1]
        n = len(ring)
        breaks = [list(ends) for _ in range(n)]
        for j, shared in neck_edges.items():  # a neck line is cut at both tubes' ends
            other = rings[shared - 1 if shared == i else shared]
            inner = [x for x in (other.x0, other.x1) if placed.x0 < x < placed.x1]
            for m in (j, j + 1):
                breaks[m] = sorted(set(ends + inner))
        lines = [[vertex(x, ring[j]) for x in breaks[j]] for j in range(n)]
        for j in range(n):
            k = (j + 1) % n
            seam = neck_edges.get(j)
            if seam is None:
                strip(lines[j], lines[k], breaks[j], breaks[k], i)
                continue
            other = rings[seam - 1 if seam == i else seam]  # the tube across this neck
            xs = breaks[j]
            for m in range(len(xs) - 1):
                if other.x0 <= xs[m] and xs[m + 1] <= other.x1:
                    continue  # the shared strip: inside the body
                strip(lines[j][m : m + 2], lines[k][m : m + 2], xs[m : m + 2], xs[m : m + 2], i)
        centre = ring.mean(axis=0)
        for x, flip in ((placed.x0, True), (placed.x1, False)):
            c = vertex(x, centre)
            for j in range(n):
                a, b = vertex(x, ring[j]), vertex(x, ring[(j + 1) % n])
                add((c, b, a) if flip else (c, a, b), i)
    return NetworkSurface(
        np.asarray(vertices, dtype=float), np.asarray(faces, dtype=np.int64), np.asarray(owner)
    )

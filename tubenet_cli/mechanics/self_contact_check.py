"""Independent checks of a rolled chain: free-body balance, gaps, complementarity (SI).

Computed from the returned shape and forces only, not from the solver's
equations: each contact acts at a seam point r_m of one tube (the owner) and
at its nearest point q on the other tube's chord, found again with shapely;
at every interior seam k the part of the chain beyond it (tubes k .. n - 1) is
cut free. Its spring moment about seam k must equal the moment of the contact
forces acting on that part::

    M_k = sum over contacts of  [owner >= k] (r_m - r_k) x (f n) - [other >= k] (q - r_k) x (f n)

with n = (r_m - q)/|r_m - q| (f n pushes the owner away, -f n the other tube;
a contact within the part cancels). Units: moments N*m per m of tube,
forces N/m, lengths m.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from shapely.geometry import LineString, Point

from tubenet_cli.network.rolled import TubeContact

__all__ = ["seam_balance", "seam_balance_floats", "capsule_gaps", "complementarity"]


def _sides(vertices: np.ndarray, c: TubeContact) -> tuple[int, int, np.ndarray, np.ndarray]:
    """(owner, other, seam point r_m, nearest point q on the other chord)."""
    owner = c.tube_a if c.seam in (c.tube_a, c.tube_a + 1) else c.tube_b
    other = c.tube_b if owner == c.tube_a else c.tube_a
    line = LineString(vertices[other : other + 2])
    q = line.interpolate(line.project(Point(vertices[c.seam])))
    return owner, other, np.asarray(vertices[c.seam], float), np.array(q.coords[0])


def seam_balance(
    vertices: np.ndarray, moments: Sequence[float], contacts: Sequence[TubeContact]
) -> np.ndarray:
    """Spring moment minus the contact forces' moment at every interior seam, N*m/m.

    Args:
        vertices: (n + 1, 2) seam positions, m.
        moments: spring moment M_k at seams 1..n-1, N*m per m (> 0 resisting a larger turn).
        contacts: the contacts (tubes, seam and force; the other point is found again here).
    """
    out = np.asarray(moments, dtype=float).copy()
    for c in contacts:
        owner, other, r_m, q = _sides(vertices, c)
        n = (r_m - q) / np.linalg.norm(r_m - q)
        for k in range(1, len(vertices) - 1):
            for point, sense, tube in ((r_m, 1.0, owner), (q, -1.0, other)):
                if tube >= k:
                    arm = point - vertices[k]
                    out[k - 1] -= sense * c.force * (arm[0] * n[1] - arm[1] * n[0])
    return out


def seam_balance_floats(vertices: list, moments: list, contacts: Sequence[TubeContact]) -> list:
    """:func:`seam_balance` on Python floats, to the bit: ``vertices`` (n + 1 (x, y)) and
    ``moments`` as lists. The nearest point is found by GEOS's arithmetic as shapely runs
    it (:func:`_geos_nearest`), the rest as :func:`seam_balance` computes it, in order
    (``np.linalg.norm`` of two components: the root of their sum of squares)."""
    out = list(moments)
    for c in contacts:
        owner = c.tube_a if c.seam in (c.tube_a, c.tube_a + 1) else c.tube_b
        other = c.tube_b if owner == c.tube_a else c.tube_a
        px, py = vertices[c.seam]
        qx, qy = _geos_nearest(vertices[other], vertices[other + 1], px, py)
        dx, dy = px - qx, py - qy
        norm = math.sqrt(dx * dx + dy * dy)
        nx, ny = dx / norm, dy / norm
        for k in range(1, len(vertices) - 1):
            vx, vy = vertices[k]
            if owner >= k:
                out[k - 1] = out[k - 1] - 1.0 * c.force * ((px - vx) * ny - (py - vy) * nx)
            if other >= k:
                out[k - 1] = out[k - 1] - -1.0 * c.force * ((qx - vx) * ny - (qy - vy) * nx)
    return out


def _geos_nearest(p0, p1, px: float, py: float) -> tuple[float, float]:
    """``line.interpolate(line.project(Point(p)))`` of the segment p0-p1, on floats: GEOS's
    ``LengthIndexOfPoint`` (projection factor, measure along the segment) and
    ``LengthLocationMap``/``LinearLocation`` (fraction, point along the segment), with
    its operations in its order (tested against shapely, bit for bit)."""
    x0, y0 = p0
    x1, y1 = p1
    if px == x0 and py == y0:
        r = 0.0
    elif px == x1 and py == y1:
        r = 1.0
    else:
        dx, dy = x1 - x0, y1 - y0
        r = ((px - x0) * dx + (py - y0) * dy) / (dx * dx + dy * dy)
    ex, ey = x0 - x1, y0 - y1  # the segment's length, p0.distance(p1)
    length = math.sqrt(ex * ex + ey * ey)
    measure = 0.0 if r <= 0.0 else (0.0 + r * length if r <= 1.0 else 0.0 + length)
    if measure <= 0.0:
        return x0, y0
    fx, fy = x1 - x0, y1 - y0  # p1.distance(p0)
    length = math.sqrt(fx * fx + fy * fy)
    if not 0.0 + length > measure:  # past the end: the end
        return x1, y1
    frac = (measure - 0.0) / length
    if frac <= 0.0:
        return x0, y0
    if frac >= 1.0:
        return x1, y1
    return (x1 - x0) * frac + x0, (y1 - y0) * frac + y0


def capsule_gaps(vertices: np.ndarray, radii: Sequence[float]) -> dict[tuple[int, int], float]:
    """Gap between the capsules of every non-neighbouring pair, m (shapely distances)."""
    n = len(vertices) - 1
    lines = [LineString(vertices[i : i + 2]) for i in range(n)]
    return {
        (i, j): lines[i].distance(lines[j]) - radii[i] - radii[j]
        for i in range(n)
        for j in range(i + 2, n)
    }


def complementarity(
    vertices: np.ndarray, radii: Sequence[float], contacts: Sequence[TubeContact]
) -> float:
    """Largest |force x gap| over the contacts, N (0: a force only where the gap is closed)."""
    out = 0.0
    for c in contacts:
        _, _, r_m, q = _sides(vertices, c)
        gap = float(np.linalg.norm(r_m - q)) - radii[c.tube_a] - radii[c.tube_b]
        out = max(out, abs(c.force * gap))
    return out

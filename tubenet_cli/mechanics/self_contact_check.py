"""Independent checks of a rolled chain: free-body balance, gaps, complementarity (SI).

Computed from the returned shape and forces only, not from the solver's
equations: the closest points are found again with shapely, and at every
interior seam k the part of the chain beyond it (tubes k .. n - 1) is cut
free. Its spring moment about seam k must equal the moment of the contact
forces acting on that part from the rest of the chain::

    M_k = sum over contacts (a < k <= b) of (p_b - r_k) x (f n),  n = (p_b - p_a)/|p_b - p_a|

(the force f n acts on tube b, -f n on tube a; contacts within the part
cancel). Units: moments N*m per m of tube, forces N/m, lengths m.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from shapely.geometry import LineString
from shapely.ops import nearest_points

from tubenet_cli.network.rolled import TubeContact

__all__ = ["seam_balance", "capsule_gaps", "complementarity"]


def _closest(vertices: np.ndarray, a: int, b: int) -> tuple[np.ndarray, np.ndarray]:
    pa, pb = nearest_points(LineString(vertices[a : a + 2]), LineString(vertices[b : b + 2]))
    return np.array(pa.coords[0]), np.array(pb.coords[0])


def seam_balance(
    vertices: np.ndarray, moments: Sequence[float], contacts: Sequence[TubeContact]
) -> np.ndarray:
    """Spring moment minus the contact forces' moment at every interior seam, N*m/m.

    Args:
        vertices: (n + 1, 2) seam positions, m.
        moments: spring moment M_k at seams 1..n-1, N*m per m (> 0 resisting a larger turn).
        contacts: the contacts (tubes and force; the points are found again here).
    """
    out = np.asarray(moments, dtype=float).copy()
    for c in contacts:
        pa, pb = _closest(vertices, c.tube_a, c.tube_b)
        n = (pb - pa) / np.linalg.norm(pb - pa)
        for k in range(1, len(vertices) - 1):
            if c.tube_a < k <= c.tube_b:  # the force f n on tube b, beyond the cut
                arm = pb - vertices[k]
                out[k - 1] -= c.force * (arm[0] * n[1] - arm[1] * n[0])
    return out


def capsule_gaps(vertices: np.ndarray, radii: Sequence[float]) -> dict[tuple[int, int], float]:
    """Gap between the capsules of every non-neighbouring pair, m (shapely distances)."""
    n = len(vertices) - 1
    lines = [LineString(vertices[i : i + 2]) for i in range(n)]
    return {
        (i, j): lines[i].distance(lines[j]) - radii[i] - radii[j]
        for i in range(n)
        for j in range(i + 2, n)
    }


def complementarity(gaps: dict[tuple[int, int], float], contacts: Sequence[TubeContact]) -> float:
    """Largest |force x gap| over the contacts, N (0: a force only where the gap is closed)."""
    return max((abs(c.force * gaps[(c.tube_a, c.tube_b)]) for c in contacts), default=0.0)

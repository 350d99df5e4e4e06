"""Is the drawn network physically possible? Self-crossing chains and tubes passing through each other.

The chain of chords and the tube shapes on it are drawn as computed, also past
the point where the network closes; this module finds where that drawing
shows matter in two places at once, so the plot can say so (shapely, m):

- the centre line (chain of chords) crosses itself;
- two tube cross-sections overlap by more than ``AREA_TOLERANCE`` of the
  smaller one (neighbours share their seam point, so a touch is not an overlap).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from shapely import STRtree
from shapely.geometry import LineString, Polygon
from shapely.geometry.base import BaseGeometry
from shapely.ops import unary_union
from shapely.validation import make_valid

__all__ = ["AREA_TOLERANCE", "MAX_PAIRS", "Overlap", "find_overlaps"]

MAX_PAIRS = 200
"""Overlapping pairs after which the search stops (a network of thousands of tubes
curled over many turns has millions; the first 200 show the drawing impossible)."""
_CHUNK = 5_000

AREA_TOLERANCE = 0.02
"""Overlap area, as a fraction of the smaller tube's area, counted as tubes passing through."""


@dataclass(frozen=True)
class Overlap:
    """What is impossible in a drawn network.

    Attributes:
        chain_crosses: the centre line crosses itself.
        pairs: (i, j) tubes whose cross-sections overlap.
        region: the union of the overlapping areas (shapely geometry, m), possibly empty;
            None when not asked for (``find_overlaps(..., region=False)``).
        complete: False when the search stopped at ``MAX_PAIRS`` pairs (more overlap).
    """

    chain_crosses: bool
    pairs: tuple[tuple[int, int], ...]
    region: object
    complete: bool = True

    @property
    def any(self) -> bool:
        """True when the drawing shows a shape that cannot be reached."""
        return self.chain_crosses or bool(self.pairs)


def _polygon(stiff: np.ndarray, soft: np.ndarray) -> BaseGeometry:
    """The tube's outline as a valid shapely geometry, m (area 0 for a flat tube)."""
    return make_valid(Polygon(np.concatenate([stiff, soft[::-1]])))


def find_overlaps(
    vertices: np.ndarray, sections: Sequence[tuple[np.ndarray, np.ndarray]], *, region: bool = True
) -> Overlap:
    """Self-crossing of the chain and overlapping tubes.

    Args:
        vertices: (n + 1, 2) chain vertices (the seams), m.
        sections: per tube, its (stiff, soft) sheet polylines placed in the
            network frame, m, each running from one seam to the next.
        region: also the union of the overlapping areas (what a plot draws in red); the
            notes need only the pairs, and the union of the thousands of overlaps of a
            coiled 3000-tube network is a second of GEOS.
    """

    def union(parts: list[BaseGeometry]) -> BaseGeometry | None:
        return unary_union(parts) if region else None

    crosses = len(vertices) > 2 and not LineString(vertices).is_simple
    polys = [_polygon(stiff, soft) for stiff, soft in sections]
    # a flat tube (area 0) shares no area above the tolerance
    # only the pairs that intersect (an STR tree of their boxes, then the exact test):
    # apart (or flat) tubes share no area; the pairs in (i, j) order, as a double loop
    # (vectorised: thousands of tubes curled over many turns give millions of pairs)
    if len(polys) < 2:
        return Overlap(crosses, (), union([]))
    first, second = STRtree(polys).query(polys)  # boxes only: the exact test is chunked below
    keep = second > first
    order = np.lexsort((second[keep], first[keep]))
    first, second = first[keep][order], second[keep][order]
    shapes = np.asarray(polys, dtype=object)
    areas = shapely.area(shapes)
    pairs: list[tuple[int, int]] = []
    parts: list[BaseGeometry] = []
    for start in range(0, len(first), _CHUNK):
        if len(pairs) >= MAX_PAIRS:  # enough to show the drawing impossible
            return Overlap(crosses, tuple(pairs), union(parts), complete=False)
        i, j = first[start : start + _CHUNK], second[start : start + _CHUNK]
        touch = shapely.intersects(shapes[i], shapes[j])
        i, j = i[touch], j[touch]
        common = shapely.intersection(shapes[i], shapes[j])
        big = shapely.area(common) > AREA_TOLERANCE * np.minimum(areas[i], areas[j])
        pairs += [(int(a), int(b)) for a, b in zip(i[big], j[big], strict=True)]
        parts += list(common[big])
    return Overlap(crosses, tuple(pairs), union(parts))

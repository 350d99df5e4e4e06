"""The overlap tolerance at its boundary: rectangles whose common area is known exactly.

Reference: the area of the intersection of two axis-parallel rectangles with integer
corners (a product of two integer side lengths, exact in floating point), against
``AREA_TOLERANCE`` times the smaller rectangle's area (module docstring: an overlap is
*more than* that fraction; a touch or less is not).
"""

from __future__ import annotations

import numpy as np

from tubenet_cli.network.overlap import AREA_TOLERANCE, find_overlaps

CHAIN = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])


def _rectangle(x0: float, x1: float, y0: float, y1: float) -> tuple[np.ndarray, np.ndarray]:
    """A tube outline as (stiff, soft) sheets: the bottom and top edges, left to right."""
    return np.array([[x0, y0], [x1, y0]]), np.array([[x0, y1], [x1, y1]])


def test_a_common_area_of_exactly_the_tolerance_is_not_an_overlap():
    big = _rectangle(0.0, 5.0, 0.0, 10.0)  # area 50
    assert AREA_TOLERANCE * 50.0 == 1.0  # the boundary below is exact for the tolerance 0.02
    corner = _rectangle(4.0, 9.0, 9.0, 19.0)  # area 50, shares [4, 5] x [9, 10]: area 1
    assert find_overlaps(CHAIN, [big, corner]).pairs == ()
    deeper = _rectangle(3.0, 8.0, 9.0, 19.0)  # shares [3, 5] x [9, 10]: area 2
    hit = find_overlaps(CHAIN, [big, deeper])
    assert hit.pairs == ((0, 1),) and hit.region.area == 2.0


def test_the_tolerance_is_a_fraction_of_the_smaller_tube():
    big = _rectangle(0.0, 5.0, 0.0, 10.0)  # area 50: 2 % of it is 1.0
    small = _rectangle(4.0, 6.0, 9.0, 11.0)  # area 4: 2 % of it is 0.08
    hit = find_overlaps(CHAIN, [big, small])  # shares [4, 5] x [9, 10]: area 1
    assert hit.pairs == ((0, 1),) and hit.region.area == 1.0


def test_apart_and_flat_tubes_come_after_an_overlap_in_the_same_row():
    big = _rectangle(0.0, 5.0, 0.0, 10.0)
    apart = _rectangle(20.0, 25.0, 0.0, 10.0)
    line = np.array([[1.0, 5.0], [4.0, 5.0]])
    flat = (line, line.copy())  # inside the big tube, no area of its own
    inside = _rectangle(1.0, 2.0, 1.0, 2.0)  # area 1, all of it common
    hit = find_overlaps(CHAIN, [big, apart, flat, inside])
    assert hit.pairs == ((0, 3),) and hit.region.area == 1.0

"""A crossing is sealed straight through: seam ends paired by their own directions.

Reference: the geometry of the input (two straight lines crossing at a node), which
fixes the answer: two straight strokes, not two L-shaped ones.
"""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import LineString

from tubenet_cli.fabrication.strokes import Stroke, merge_seams, unit_vector

NODE = (20.0, 30.0)


def _straight(path) -> bool:
    a = np.asarray(path)
    return bool(np.ptp(a[:, 0]) < 1e-9 or np.ptp(a[:, 1]) < 1e-9)


@pytest.mark.parametrize("flip", [False, True])
def test_a_crossing_of_four_seams_is_sealed_straight_through(flip):
    x, y = NODE
    seams = [  # unevenly spaced vertices: the first and last segments differ
        [(0.0, y), (5.0, y), (12.0, y), (x, y)],  # left, ends at the node
        [(x, y), (24.0, y), (33.0, y), (40.0, y)],  # right, starts at the node
        [(x, 0.0), (x, 4.0), (x, 19.0), (x, y)],  # below, ends at the node
        [(x, y), (x, 37.0), (x, 50.0), (x, 60.0)],  # above, starts at the node
    ]
    if flip:  # the same crossing, every seam drawn the other way
        seams = [s[::-1] for s in seams]
    strokes = merge_seams([LineString(s) for s in seams])
    assert len(strokes) == 2
    assert sorted(sorted(st.seams) for st in strokes) == [[0, 1], [2, 3]]
    for st in strokes:
        assert _straight(st.path) and len(st.path) == 7 and not st.closed
        assert NODE in st.path


def test_unit_vector_of_short_and_zero_vectors():
    assert unit_vector(np.array([0.3, 0.4])) == pytest.approx([0.6, 0.8])
    assert unit_vector(np.array([3e-6, -4e-6])) == pytest.approx([0.6, -0.8])
    assert unit_vector(np.array([0.0, 0.0])).tolist() == [0.0, 0.0]


@pytest.mark.parametrize("closed", [True, False])
def test_a_reversed_stroke_is_the_same_seal_the_other_way(closed):
    # the stroke order may flip any stroke, a closed loop included: it stays closed
    path = ((0.0, 0.0), (10.0, 0.0), (10.0, 5.0), (0.0, 0.0) if closed else (0.0, 5.0))
    stroke = Stroke(path, (3, 4), closed)
    back = stroke.reversed()
    assert back.path == path[::-1] and back.seams == (3, 4) and back.closed is closed
    assert back.reversed() == stroke

"""find_overlaps on the smallest chains and on sheets that enclose no area (by hand)."""

from __future__ import annotations

import numpy as np

from tubenet_cli.network.overlap import find_overlaps


def test_a_chain_folding_back_on_itself_crosses():
    folded = np.array([[0.0, 0.0], [2.0, 0.0], [1.0, 0.0]])  # two chords, the second retraced
    assert find_overlaps(folded, []).chain_crosses
    bent = np.array([[0.0, 0.0], [2.0, 0.0], [3.0, 1.0]])
    assert not find_overlaps(bent, []).chain_crosses


def test_single_vertex_and_flat_tubes_give_nothing():
    single = find_overlaps(np.array([[0.0, 0.0]]), [])
    assert not single.chain_crosses and single.pairs == () and single.region.is_empty
    line = np.array([[0.0, 0.0], [1.0, 0.0]])
    flat = (line, line.copy())  # both sheets on the chord: no area
    square = (np.array([[0.0, -1.0], [1.0, -1.0]]), np.array([[0.0, 1.0], [1.0, 1.0]]))
    hit = find_overlaps(np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]), [flat, square])
    assert hit.pairs == () and hit.region.is_empty and hit.region.area == 0.0

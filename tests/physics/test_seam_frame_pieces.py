"""Seam-frame sampling and the monotone pieces of a rod, against hand-made references.

References: a polyline whose extreme u at each level is known by hand; the Hermite
interpolant passes through the solver's nodes (so every ``sub``-th sample is a node).
"""

from __future__ import annotations

import numpy as np
import pytest

from tubenet_cli.physics import cross_section
from tubenet_cli.physics.contact.onset import _extreme_u, _monotone_pieces, seam_frame


def test_pieces_run_upwards_in_v_and_extremes_by_hand():
    curve = np.array([[0.0, 1.0, 2.0, 3.0, 4.0], [0.0, 1.0, 2.0, 1.0, 0.0]])  # up, then down
    pieces = _monotone_pieces(curve)
    assert len(pieces) == 2
    for piece in pieces:
        assert np.all(np.diff(piece[1]) > 0)
    assert pieces[0].tolist() == [[0.0, 1.0, 2.0], [0.0, 1.0, 2.0]]
    assert pieces[1].tolist() == [[4.0, 3.0, 2.0], [0.0, 1.0, 2.0]]  # the way down, reversed
    levels = np.array([0.5, 1.5, 2.5])
    largest = _extreme_u([curve], levels, True)
    smallest = _extreme_u([curve], levels, False)
    assert largest[:2].tolist() == [3.5, 2.5] and smallest[:2].tolist() == [0.5, 1.5]
    assert np.isnan(largest[2]) and np.isnan(smallest[2])  # no rod reaches v = 2.5


@pytest.mark.parametrize("sub", [1, 4])
def test_seam_frame_samples_the_interpolant_through_the_nodes(sub):
    section = cross_section(50.0, 10.0, direct=True, profile=True)
    nodes = seam_frame(section, 0.02, False, False)
    dense = seam_frame(section, 0.02, False, False, subdivisions=sub)
    for coarse, fine in zip(nodes, dense, strict=True):
        n = coarse.shape[1]
        assert fine.shape == (2, sub * (n - 1) + 1)
        assert fine[:, ::sub] == pytest.approx(coarse, abs=1e-15)
        assert fine[:, -1].tolist() == pytest.approx([0.0, 0.0], abs=1e-18)  # the junction

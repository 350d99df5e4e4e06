"""The direct curve's fast paths (issue 24, direct2) against the plain formulas they replace.

Each fast path must give the same numbers bit for bit: the shipped tables are built by the
same solver, and ``tubenet section --direct`` prints full precision. References here are
the straightforward formulas (fresh arrays, one point at a time), written out again.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tubenet_cli.physics.rods import collocation as col


def _graded_nodes_reference(length, layers, *, samples, refine):
    """The mesh rule of :func:`.collocation.graded_nodes` on fresh arrays."""
    d = np.linspace(0.0, length, samples)
    rho = np.full_like(d, 1.0 / col.H_BULK)
    for at_end, layer, grading in layers:
        dist = length - d if at_end else d
        rho = np.maximum(rho, grading.per / layer * np.exp(-dist / (grading.decay * layer)))
    rho *= refine
    count = np.concatenate([[0.0], np.cumsum(0.5 * (rho[1:] + rho[:-1]) * np.diff(d))])
    n_int = max(int(math.ceil(count[-1])), 8)
    return np.interp(np.linspace(0.0, count[-1], n_int + 1), count, d)


@pytest.mark.parametrize("refine", [0.5, 1.0, 8.0])
def test_graded_nodes_in_place_are_the_formula_bit_for_bit(refine):
    # free-mesh layers over the quarter-octave levels the solver uses, and contact-piece
    # layers (one at each end, another sample count) interleaved: the scratch memory kept
    # between calls must not carry anything from one call to the next
    for level_soft in range(0, 56, 5):
        for level_stiff in range(0, 36, 7):
            soft, stiff = 2.0 ** (-level_soft / 4), 2.0 ** (-level_stiff / 4)
            free = [(False, soft, col.SOFT_LAYER), (False, stiff, col.STIFF_LAYER)]
            piece = [(True, 0.7 * soft, col.SOFT_LAYER), (False, stiff, col.STIFF_LAYER)]
            for length, layers, samples in ((0.5, free, 20001), (0.23, piece, 4001)):
                got = col.graded_nodes(length, layers, samples=samples, refine=refine)
                want = _graded_nodes_reference(length, layers, samples=samples, refine=refine)
                assert got.shape == want.shape
                assert np.array_equal(got, want)
    # and the nodes are a mesh: increasing from 0 to the length
    nodes = col.graded_nodes(0.5, free, samples=20001, refine=refine)
    assert nodes[0] == 0.0 and nodes[-1] == pytest.approx(0.5, abs=1e-15)
    assert np.all(np.diff(nodes) > 0)

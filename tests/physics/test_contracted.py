"""``warm._contracted``: ``np.tensordot(a, b, axes=1)`` made by its one product, the same bits."""

from __future__ import annotations

import numpy as np
import pytest

from tubenet_cli.physics.rods.warm import _contracted


@pytest.mark.parametrize(
    ("a_shape", "b_shape"),
    [((8,), (8, 12, 69)), ((8, 8), (8, 12, 69)), ((8,), (8, 12, 1)), ((3, 8), (8, 5))],
)
def test_contracted_is_tensordot_to_the_bit(a_shape, b_shape):
    rng = np.random.default_rng(7)
    for _ in range(20):
        a = rng.normal(size=a_shape) * 10.0 ** rng.integers(-8, 8, size=a_shape)
        b = rng.normal(size=b_shape) * 10.0 ** rng.integers(-8, 8, size=b_shape)
        want = np.tensordot(a, b, axes=1)
        got = _contracted(a, b)
        assert got.shape == want.shape
        assert got.flags.c_contiguous
        assert got.tobytes() == want.tobytes()

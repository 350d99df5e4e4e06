"""The seam's two junctions act as springs in series (closed forms, including a limp side).

1/K = 1/k_a + 1/k_b: two equal springs give k/2, 2 and 3 give 6/5, and a side without
stiffness (k = 0: 1/k infinite) makes the seam limp, K = 0, whichever side it is.
"""

from __future__ import annotations

import pytest

from tubenet_cli.network.predict import _series


def test_series_of_two_springs():
    assert _series(2.0, 3.0) == pytest.approx(6.0 / 5.0, rel=1e-15)
    assert _series(7.0, 7.0) == pytest.approx(3.5, rel=1e-15)


@pytest.mark.parametrize(("k_a", "k_b"), [(0.0, 3.0), (3.0, 0.0), (0.0, 0.0)])
def test_a_side_without_stiffness_makes_the_seam_limp(k_a, k_b):
    assert _series(k_a, k_b) == 0.0

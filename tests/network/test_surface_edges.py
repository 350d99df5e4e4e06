"""The deflated tube's outline (closed form: a thin ellipse) and the export's refusal."""

from __future__ import annotations

import numpy as np
import pytest

from tubenet_cli.network.surface import _flat_outline, export_bytes


def test_a_deflated_tube_is_a_thin_lens_of_width_one():
    ring, y_j = _flat_outline(40)
    assert ring.shape == (40, 2) and y_j == 0.0
    # on the ellipse (x / 0.5)^2 + (y / 1e-3)^2 = 1, evenly in angle, starting at (0.5, 0)
    assert (ring[:, 0] / 0.5) ** 2 + (ring[:, 1] / 1e-3) ** 2 == pytest.approx(np.ones(40))
    assert ring[0].tolist() == [0.5, 0.0]
    assert np.ptp(ring[:, 0]) == pytest.approx(1.0) and np.ptp(ring[:, 1]) == pytest.approx(2e-3)
    angles = np.arctan2(ring[:, 1] / 1e-3, ring[:, 0] / 0.5)
    assert np.diff(np.unwrap(angles)) == pytest.approx(np.full(39, 2 * np.pi / 40))


def test_an_unknown_export_format_is_refused_by_name():
    with pytest.raises(
        ValueError, match=r"^unsupported 3-D format 'ply' \(use \.glb, \.stl or \.obj\)$"
    ):
        export_bytes([], "ply")

"""``roll_up._hypot_max``: the largest hypot of each row, the hypot made only off the
chord's span (``beyond`` nonzero), against ``np.hypot(...).max`` to the bit."""

from __future__ import annotations

import numpy as np
import pytest

from tubenet_cli.mechanics.roll_up import _hypot_max


def _reference(beyond: np.ndarray, across: np.ndarray) -> np.ndarray:
    return np.hypot(beyond, across).max(axis=(1, 2))


@pytest.mark.parametrize("share", [0.0, 0.001, 0.3, 1.0])
def test_hypot_max_is_the_hypot_of_every_point(share):
    rng = np.random.default_rng(11)
    across = rng.normal(size=(300, 2, 69)) * 10.0 ** rng.integers(-6, 2, size=(300, 2, 69))
    beyond = np.abs(rng.normal(size=across.shape)) * 10.0 ** rng.integers(-9, 1, size=across.shape)
    beyond[rng.random(across.shape) >= share] = 0.0
    beyond[0, 0, :3] = -0.0  # np.maximum(-0.0, 0.0) may keep the sign: still |a|
    got = _hypot_max(beyond, across)
    assert got.tobytes() == _reference(beyond, across).tobytes()


def test_hypot_max_keeps_nan_and_inf_as_hypot_gives_them():
    across = np.array([[[1.0, 2.0, np.nan]], [[1.0, np.inf, 3.0]], [[0.0, -0.0, 5e-320]]])
    beyond = np.array([[[0.0, 0.0, 0.0]], [[np.nan, 0.0, 0.0]], [[0.0, 0.0, 0.0]]])
    beyond2 = beyond.copy()
    beyond2[0, 0, 0] = np.nan  # NaN beyond: hypot's answer, not |a|
    for b in (beyond, beyond2):
        want = _reference(b, across)
        got = _hypot_max(b, across)
        assert np.array_equal(got, want, equal_nan=True)
        assert got.tobytes() == want.tobytes()


def test_hypot_of_zero_is_the_absolute_value_here():
    # the property the shortcut rests on, on this platform's libm, over many magnitudes
    rng = np.random.default_rng(3)
    a = rng.normal(size=100_000) * 10.0 ** rng.integers(-300, 300, size=100_000)
    assert np.hypot(np.zeros_like(a), a).tobytes() == np.abs(a).tobytes()
    assert np.hypot(-np.zeros_like(a), a).tobytes() == np.abs(a).tobytes()

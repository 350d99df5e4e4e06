"""``plot.ring_sheets`` (a dense sweep's drawn sheets from both sheets' rows at once) against
``plot.profile_sheets``, the drawing of every other path: the same bits, either side up; and
``plot.ring_sheets_many`` (many tubes' at once) against ``ring_sheets`` of each."""

import numpy as np

from tubenet_cli.network.plot import profile_sheets, ring_sheets, ring_sheets_many
from tubenet_cli.physics.rods.warm import Outline, SweepProfiles


def test_ring_sheets_are_profile_sheets_to_the_bit():
    sweep = SweepProfiles(21.0)  # an r of its own: the warm solver's knots, not another test's
    flipped = drawn = 0
    for k, p in enumerate(np.geomspace(2.0, 300.0, 60)):
        shape = sweep.shape(p)
        if shape is None:  # direct there: drawn by profile_sheets alone
            continue
        x, y = shape
        w_eff, width = 0.02 * (0.6 + 0.3 * k / 60), 0.02
        for rows in ((0, 1), (1, 0)):  # as solved; the sheets swapped (the other side up)
            xs, ys = x[list(rows)], y[list(rows)]
            expected = profile_sheets(Outline(xs[0], ys[0], xs[1], ys[1]), w_eff, width)
            got = ring_sheets(xs, ys, w_eff, width)
            assert got is not None
            for a, b in zip(got, expected, strict=True):
                assert a.shape == b.shape and np.array_equal(a, b)
                assert np.array_equal(np.signbit(a), np.signbit(b))  # -0.0 too
            assert np.array_equal(got.ring, np.concatenate([expected[0], expected[1][::-1]]))
            turned = np.mean(ys[1]) < np.mean(ys[0])  # profile_sheets turns it over
            flipped += bool(turned)
            drawn += 1
    assert drawn >= 80 and 1 <= flipped < drawn  # both sides up


def test_a_soft_side_too_close_to_call_is_left_to_profile_sheets():
    x = np.array([[0.0, 0.2, 0.5], [0.0, 0.2, 0.5]])
    y = np.array([[0.1, 0.05, 0.0], [0.1, 0.05, 0.0]])  # both sheets the same height
    assert ring_sheets(x, y, 0.01, 0.02) is None


def test_many_rings_at_once_are_each_ring_to_the_bit():
    """Interpolated rows of 60 P* (meshes of several sizes: stacked by size), either side
    up, random chords and widths, and one too close to call: each ``ring_sheets``."""
    rng = np.random.default_rng(7)
    sweep = SweepProfiles(21.0)
    by_size: dict[int, list] = {}
    for p in np.geomspace(2.0, 300.0, 60):
        shape = sweep.shape(p)
        if shape is None:
            continue
        x, y = shape
        for rows in ((0, 1), (1, 0)):
            stacked = np.concatenate([x[list(rows)], y[list(rows)]])
            width = rng.uniform(0.005, 0.05)
            by_size.setdefault(x.shape[1], []).append(
                (stacked, width * rng.uniform(0.5, 0.9), width)
            )
    flat = np.array([[0.0, 0.2, 0.5], [0.0, 0.2, 0.5], [0.1, 0.05, 0.0], [0.1, 0.05, 0.0]])
    by_size.setdefault(3, []).append((flat, 0.01, 0.02))  # both sheets the same height
    compared = 0
    for asked in by_size.values():
        rows = np.stack([a[0] for a in asked])
        w_eff = np.array([a[1] for a in asked])
        width = np.array([a[2] for a in asked])
        for (stacked, we, w), got in zip(asked, ring_sheets_many(rows, w_eff, width), strict=True):
            expected = ring_sheets(stacked[:2], stacked[2:], we, w)
            if expected is None:
                assert got is None
                continue
            for a, b in zip(got, expected, strict=True):
                assert a.shape == b.shape and np.array_equal(a, b)
                assert np.array_equal(np.signbit(a), np.signbit(b))
            assert np.array_equal(got.ring, expected.ring)
            assert np.array_equal(got.ring, np.concatenate([got[0], got[1][::-1]]))
            compared += 1
    assert len(by_size) >= 3 and compared >= 100

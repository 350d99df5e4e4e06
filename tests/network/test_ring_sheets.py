"""``plot.ring_sheets`` (a dense sweep's drawn sheets from both sheets' rows at once) against
``plot.profile_sheets``, the drawing of every other path: the same bits, either side up."""

import numpy as np

from tubenet_cli.network.plot import profile_sheets, ring_sheets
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

"""pair_contact_gap on outlines that fold back, the pieces of a rod, the onset's default source.

References: closed forms on hand-made outlines (a soft rod that turns back in v, so
that one tube crosses a level twice: the clearance is set by its point nearest the
seam, and a bump u = 0.01 W on both mirrored tubes leaves e_seam - 0.02 W); linear
interpolation by hand on a two-vertex piece; and scipy's Brent root of the *table's*
contact margin for ``contact_onset`` called with its defaults (the table and direct
onsets differ by about 7e-6 relative, so the source shows).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import brentq

from tubenet_cli.physics import contact_onset, cross_section, pair_contact_gap
from tubenet_cli.physics.contact.onset import _extreme_u, _monotone_pieces, seam_frame

WIDTH = 0.02


def _hooked(bump_u: float):
    """phi = 0, junction (1/2, 0): u = x - 1/2, v = y (units of W), only the outline read.

    The stiff rod runs straight up to the junction; the soft rod starts low (v = 0.03),
    rises to v = 0.33 and comes back down to a bump u = ``bump_u`` at v = 0.05 and then to
    the junction: every level between 0.03 and 0.33 is crossed twice by it, once far
    from the seam (u about -0.4) and once near it.
    """
    real = cross_section(10.0, 10.0, profile=True)
    profile = replace(
        real.profile,
        s=np.linspace(0.0, 0.5, 4),
        x_plus=np.array([0.0, 0.2, 0.4, 0.5]),
        y_plus=np.array([-0.2, -0.15, -0.05, 0.0]),
        theta_plus=np.zeros(4),
        x_minus=np.array([0.1, 0.3, 0.5 + bump_u, 0.5]),
        y_minus=np.array([0.03, 0.33, 0.05, 0.0]),
        theta_minus=np.zeros(4),
    )
    return replace(real, phi=0.0, profile=profile)


@pytest.mark.parametrize("seam", [0.0, 0.01])
def test_a_tube_crossing_a_level_twice_is_read_at_its_point_nearest_the_seam(seam):
    a = _hooked(0.01)
    gap = pair_contact_gap(a, WIDTH, a, WIDTH, seam * WIDTH, True, subdivisions=1)
    assert gap == pytest.approx((seam - 0.02) * WIDTH, abs=1e-12)


def test_two_vertex_pieces_running_down_are_turned_round():
    curve = np.array([[0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 2.0, 1.0]])  # up 3 vertices, down 2
    pieces = _monotone_pieces(curve)
    assert [p.tolist() for p in pieces] == [
        [[0.0, 1.0, 2.0], [0.0, 1.0, 2.0]],
        [[3.0, 2.0], [1.0, 2.0]],  # the way down, reversed: v ascending
    ]
    levels = np.array([1.25, 1.5, 1.75])
    # on the way down u = 4 - v, on the way up u = v (linear interpolation by hand)
    assert _extreme_u([curve], levels, True).tolist() == [2.75, 2.5, 2.25]
    assert _extreme_u([curve], levels, False).tolist() == [1.25, 1.5, 1.75]


def test_pieces_that_reach_no_level_are_passed_over():
    # pieces: up v 0 -> 1, down 1 -> 0.5, up 0.5 -> 3; only the last reaches v = 2, 2.5
    curve = np.array([[0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 0.5, 3.0]])
    levels = np.array([2.0, 2.5])
    # on the last piece u = 2 + (v - 0.5) / 2.5 (linear interpolation by hand)
    expected = [2.0 + 1.5 / 2.5, 2.0 + 2.0 / 2.5]
    for largest in (True, False):
        assert _extreme_u([curve], levels, largest) == pytest.approx(expected, abs=1e-15)


def test_seam_frame_without_a_profile_says_how_to_get_one():
    with pytest.raises(ValueError, match="profile=True"):
        seam_frame(cross_section(50.0, 10.0), WIDTH, False, False)


def test_contact_onset_reads_the_table_by_default():
    seam = 0.05
    onset = contact_onset(10.0, seam)
    assert onset is not None

    def excess(log_p, direct):
        return cross_section(math.exp(log_p), 10.0, direct=direct).contact_margin - seam / 2

    centre = math.log(onset.p_star)
    table = math.exp(brentq(excess, centre - 0.05, centre + 0.05, args=(False,), xtol=1e-10))
    direct = math.exp(brentq(excess, centre - 0.05, centre + 0.05, args=(True,), xtol=1e-10))
    assert onset.p_star == pytest.approx(table, rel=1e-8)
    assert abs(direct / table - 1) > 1e-7  # the two sources do differ at this precision

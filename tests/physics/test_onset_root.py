"""contact_onset's root, table or direct, against an independent root of the same margin.

Reference: scipy's Brent root of ``contact_margin - e/(2W)`` on the same section source
(the table, or direct solves), to 1e-10 in ln P*. The table and direct onsets differ by
about 7e-6 relative at r = 10, so each must be found on its own source.
"""

from __future__ import annotations

import math

import pytest
from scipy.optimize import brentq

from tubenet_cli.physics import cross_section
from tubenet_cli.physics.contact.onset import contact_onset

SEAM_RATIO = 0.05


@pytest.mark.parametrize("direct", [False, True])
def test_onset_is_the_root_of_its_own_margin(direct):
    onset = contact_onset(10.0, SEAM_RATIO, direct=direct)
    assert onset is not None

    def excess(log_p):
        section = cross_section(math.exp(log_p), 10.0, direct=direct)
        return section.contact_margin - SEAM_RATIO / 2

    centre = math.log(onset.p_star)
    ref = math.exp(brentq(excess, centre - 0.05, centre + 0.05, xtol=1e-10))
    assert onset.p_star == pytest.approx(ref, rel=1e-8)
    phi = cross_section(ref, 10.0, direct=direct).phi
    assert onset.phi == pytest.approx(phi, rel=1e-7)

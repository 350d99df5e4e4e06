"""The paper's measured behaviour after contact, in tubenet's own direct solutions (issue 20).

Main text, "Contact between neighboring tubes", Fig. 3c, Supp. E and F: after
contact phi decreases (sublinearly), the contact area stays very small, at
high pressure phi collapses onto one curve whatever B+/B- and follows the
reduced law cos phi = 1/(1 + sqrt(pi^3/P*)) (P* > 500), and K_contact grows
about as P*^0.7 (FEM), faster than K_eff.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest

from tubenet_cli.physics import post_contact_phi
from tubenet_cli.physics.contact.curve import contact_curve, onset_solution

RATIOS = (3.0, 10.0, 100.0, 1000.0)
SEAMS = (0.0, 0.05, 0.25)
TOP = 1e4


@cache
def _branch(ratio: float, seam: float):
    """(onset, P* from twice the onset to 1e4, sections) or None without contact below 5e3."""
    start = onset_solution(ratio, seam, 1.0)
    if start is None or start.p_star > TOP / 2:
        return None
    stars = np.geomspace(2.0 * start.p_star, TOP, 14)
    return start, stars, contact_curve(stars, ratio, seam, direct=True, opening=False)


def _branches():
    found = [(r, e, _branch(r, e)) for r in RATIOS for e in SEAMS]
    return [(r, e, b) for r, e, b in found if b is not None]


def test_most_of_the_range_touches():
    assert len(_branches()) >= 8


def test_phi_is_continuous_at_onset():
    for ratio, seam in ((10.0, 0.0), (100.0, 0.05), (1000.0, 0.25)):
        start = onset_solution(ratio, seam, 1.0)
        just = contact_curve([start.p_star * (1 + 1e-6)], ratio, seam, direct=True, opening=False)
        assert just[0].in_contact
        assert just[0].phi == pytest.approx(start.phi, abs=1e-5)
        assert just[0].free.phi == pytest.approx(start.phi, abs=1e-5)


def test_phi_falls_monotonically_beyond_twice_the_contact_pressure():
    for ratio, seam, (start, _, curve) in _branches():
        phi = np.array([c.phi for c in curve])
        assert all(c.in_contact for c in curve), (ratio, seam)
        assert np.all(np.diff(phi) < 0.0), (ratio, seam, phi)
        assert phi[-1] < start.phi  # below the angle of first contact


def test_phi_with_contact_lies_below_the_free_section():
    for ratio, seam, (_, _, curve) in _branches():
        assert all(c.phi < c.free.phi for c in curve), (ratio, seam)


def test_high_pressure_collapse_whatever_the_stiffness_ratio():
    phi = [
        contact_curve([TOP], r, 0.0, direct=True, opening=False)[0].phi for r in (5, 10, 100, 1000)
    ]
    assert max(phi) - min(phi) < 0.02


@pytest.mark.parametrize("p_star", [1000.0, 3000.0, 1e4])
def test_reduced_law_at_high_pressure(p_star):
    reduced = post_contact_phi(p_star)
    assert math.cos(reduced) == pytest.approx(1.0 / (1.0 + math.sqrt(math.pi**3 / p_star)))
    for ratio in (5.0, 10.0, 100.0, 1000.0):
        c = contact_curve([p_star], ratio, 0.0, direct=True, opening=False)[0]
        assert c.in_contact
        assert c.phi == pytest.approx(reduced, rel=0.10), ratio


def test_contact_segment_stays_small():
    for ratio, seam, (_, _, curve) in _branches():
        assert max(c.contact_length for c in curve) < 0.2, (ratio, seam)


@pytest.mark.parametrize("ratio", [5.0, 10.0, 100.0, 1000.0])
@pytest.mark.parametrize("seam", [0.0, 0.05])
def test_contact_stiffness_grows_faster_than_free(ratio, seam):
    low, high = contact_curve([1e3, 1e4], ratio, seam, direct=True, opening=False)
    if not low.in_contact:
        pytest.skip("no contact at P* = 1e3 for this pair")
    assert low.stiffness > low.free.stiffness and high.stiffness > high.free.stiffness
    exponent = math.log(high.stiffness / low.stiffness) / math.log(10.0)
    assert 0.55 < exponent < 0.85  # FEM: 0.7

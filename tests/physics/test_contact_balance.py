"""Every contact solution is a free body in balance (issue 20, item 2).

The balance is computed from the returned shape alone (pressure integrated
along both rods, the centre cut's forces and moments, the wall's reaction,
the seam's load: :mod:`tubenet_cli.physics.contact.balance`), not from the
boundary conditions. Its residuals are the collocation's own discretisation
error, so they are checked against the largest load, with the scheme's
fourth order under refinement.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tubenet_cli.physics.contact import bvp as contact_bvp
from tubenet_cli.physics.contact import path as cp
from tubenet_cli.physics.contact.balance import half_section_balance
from tubenet_cli.physics.contact.curve import contact_state

CASES = [  # (P*, r, e/W): point and segment contacts, small and large r, seams
    (300.0, 10.0, 0.0),
    (1e4, 10.0, 0.0),
    (1000.0, 100.0, 0.05),
    (1e4, 1000.0, 0.25),
    (3000.0, 3.0, 0.0),
]


def _relative(balance) -> tuple[float, float]:
    scale = float(np.max(np.abs(balance.loads["pressure"])))
    return (
        float(np.max(np.abs(balance.rods))) / scale,
        float(np.max(np.abs(balance.centre_cut))) / scale,
    )


@pytest.mark.parametrize("key", CASES)
def test_half_section_is_in_balance_and_the_centre_cut_is_free(key):
    state = contact_state(*key, refine=2.0)
    rods, cut = _relative(half_section_balance(state))
    assert rods < 1e-8
    assert cut < 1e-8  # nothing crosses the middle of a tube of a free network


def test_balance_residual_is_discretisation_error_of_fourth_order():
    coarse, fine = (half_section_balance(contact_state(300.0, 10.0, 0.0, refine=f)) for f in (1, 2))
    for name in ("rods", "centre_cut"):
        ratio = np.max(np.abs(getattr(coarse, name))) / np.max(np.abs(getattr(fine, name)))
        assert ratio > 10.0  # 2^4 = 16 for Hermite-Simpson


def test_the_seam_carries_the_wall_moment_back():
    """Wall and seam loads cancel in force and moment (about the junction)."""
    for key in CASES[:3]:
        b = half_section_balance(contact_state(*key, refine=2.0))
        wall, seam = b.loads["wall"], b.loads["seam"]
        assert abs(wall[2]) > 0.1  # the wall's push has a real moment about the junction
        np.testing.assert_allclose(seam, -wall, atol=1e-8 * np.max(np.abs(b.loads["pressure"])))


def test_an_applied_torque_crosses_the_centre_cut():
    """At the opening torque M* the centre cut carries exactly (0, 0, M*) (Supp. F)."""
    state = contact_state(1000.0, 10.0, 0.0, refine=2.0)
    opened = cp.torque_to_opening(state)
    assert opened.torque < -1.0
    b = half_section_balance(opened)
    scale = np.max(np.abs(b.loads["pressure"]))
    np.testing.assert_allclose(b.centre_cut, [0.0, 0.0, opened.torque], atol=1e-8 * scale)


def test_the_check_catches_a_junction_without_the_counter_torque(monkeypatch):
    """With M_wall dropped from the torque balance (the 0.2 model) the cut is not free."""
    monkeypatch.setattr(contact_bvp, "wall_distance", lambda point, p1: 0.0 * point[0])
    monkeypatch.setattr(contact_bvp, "wall_moment", lambda *args: 0.0)
    state = contact_state(300.0, 10.0, 0.0, refine=2.0)
    b = half_section_balance(state)
    assert _relative(b)[0] < 1e-8  # still a solution of the rod equations ...
    wall_moment = b.loads["wall"][2]
    assert abs(wall_moment) > 0.5
    # ... but the rest of the network would have to supply the wall's moment
    assert b.centre_cut[2] == pytest.approx(wall_moment, rel=1e-6)
    assert not math.isclose(b.centre_cut[2], 0.0, abs_tol=0.1)

"""Touching seams: the opening direction comes from the sign of the turn, none at zero turn."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tubenet_cli.mechanics.chain_model import seam_springs
from tubenet_cli.network.predict import SeamState

LENGTH = 0.2  # m of seam


def _touching(turn: float) -> SeamState:
    return SeamState(seam=2, turn=turn, curvature=0.0, in_contact=True, stiffness=0.3,
                     stiffness_free=0.1, opening_turn=0.12)  # fmt: skip


def test_a_touching_seam_at_zero_turn_has_no_opening_direction():
    """Opening = uncurling the seam: at a turn of exactly 0 there is nothing to uncurl, so
    the piecewise law has no direction and the contact-free K_eff is used (and reported)."""
    springs, (info,), k_eff_only = seam_springs([_touching(0.0)], LENGTH)
    assert info.model == "contact-k-eff" and k_eff_only == [2]
    assert springs.sign[0] == 0.0 and math.isinf(springs.opening[0])
    assert springs.k_contact[0] == springs.k_free[0] == pytest.approx(0.1 * LENGTH, rel=1e-15)
    # the spring is then linear: the moment at a turn of 0.3 is K_eff L * 0.3 either way
    assert springs.moment(np.array([0.3]))[0] == pytest.approx(0.1 * LENGTH * 0.3, rel=1e-15)
    assert springs.moment(np.array([-0.3]))[0] == pytest.approx(-0.1 * LENGTH * 0.3, rel=1e-15)


@pytest.mark.parametrize("turn", [1.0, -1.0, 1e-9])
def test_a_touching_curled_seam_opens_against_its_turn(turn):
    """Any non-zero turn (1 rad included) gives the piecewise law, opening against the curl:
    stiff (K_contact) while closing further, K_free past the opening turn when uncurling."""
    springs, (info,), k_eff_only = seam_springs([_touching(turn)], LENGTH)
    assert info.model == "contact" and k_eff_only == []
    assert springs.sign[0] == -math.copysign(1.0, turn)
    d_o, s = 0.12, springs.sign[0]
    past = turn + s * (d_o + 0.1)  # uncurled 0.1 rad past the opening turn
    expected = s * (0.3 * LENGTH * d_o + 0.1 * LENGTH * 0.1)  # integral of the two slopes
    assert springs.moment(np.array([past]))[0] == pytest.approx(expected, rel=1e-12)

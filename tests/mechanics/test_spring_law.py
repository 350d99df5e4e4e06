"""The piecewise seam law of ``springs.py`` on both faces, against its closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tubenet_cli.mechanics.equilibrium import Chain, Loading, solve_path
from tubenet_cli.mechanics.springs import SeamSprings


def _touching(tau0: float, k_c: float, k_f: float, d_o: float) -> SeamSprings:
    """One touching seam as ``chain_model.seam_springs`` builds it (opening = uncurling)."""
    return SeamSprings(
        np.array([tau0]),
        np.array([k_c]),
        np.array([k_f]),
        np.array([d_o]),
        np.array([-math.copysign(1.0, tau0)]),
    )


@pytest.mark.parametrize("tau0", [0.8, -0.8])
def test_a_seam_curled_either_way_opens_at_its_opening_turn(tau0):
    """Two chords pulled apart: K(tau) balances F a b sin(tau) / r on either face.

    A network curled towards verso (tau0 < 0, opening direction s = +1) is the mirror
    image of one curled towards recto: its seam opens at the same force, and beyond it
    the moment k_c d_o + k_f (d - d_o) balances the load (closed form, with |tau|).
    """
    a, b, k_c, k_f, d_o = 0.012, 0.009, 8e-3, 2e-3, 0.15
    chain = Chain(np.array([a, b]), _touching(tau0, k_c, k_f, d_o))
    t_open = abs(tau0) - d_o
    r = math.sqrt(a * a + b * b + 2 * a * b * math.cos(t_open))
    f_open = k_c * d_o * r / (a * b * math.sin(t_open))
    below, above = solve_path(chain, Loading("pull"), [0.99 * f_open, 1.5 * f_open])
    assert not chain.springs.opened(below.turns).any()
    assert chain.springs.opened(above.turns).all()
    tau = abs(above.turns[0])
    assert math.copysign(1.0, above.turns[0]) == math.copysign(1.0, tau0)
    r = math.sqrt(a * a + b * b + 2 * a * b * math.cos(tau))
    moment = k_c * d_o + k_f * (abs(tau0) - tau - d_o)
    assert moment == pytest.approx(1.5 * f_open * a * b * math.sin(tau) / r, rel=1e-10)
    # below the kink the contact stiffness alone: k_c (|tau0| - tau) = F a b sin(tau) / r
    tau = abs(below.turns[0])
    r = math.sqrt(a * a + b * b + 2 * a * b * math.cos(tau))
    assert k_c * (abs(tau0) - tau) == pytest.approx(
        0.99 * f_open * a * b * math.sin(tau) / r, rel=1e-10
    )


@pytest.mark.parametrize("tau0", [0.75, -0.75])
def test_the_kink_itself_belongs_to_the_contact_branch(tau0):
    """M = k_c (tau - tau0) for d <= d_o (the module's law, d = d_o exactly in binary)."""
    s = _touching(tau0, 4.0, 1.0, 0.25)
    kink = np.array([math.copysign(0.5, tau0)])  # d = 0.25 = d_o exactly
    assert not s.opened(kink)[0]
    assert s.tangent(kink)[0] == 4.0
    assert s.moment(kink)[0] == pytest.approx(math.copysign(1.0, tau0) * -1.0, abs=1e-15)
    assert s.energy(kink) == pytest.approx(0.5 * 4.0 * 0.25**2, abs=1e-15)

"""The contact-free problem on pieces with a different mesh on each rod.

Reference: the single-mesh collocation solver (``cross_section(direct=True)``, a
separate implementation of the Supp. C equations). Each rod of
``contact_bvp.free_system`` lives on its own tau mesh: with meshes of different sizes
(the soft rod's finer), the solution must still be the collocation one.
"""

from __future__ import annotations

import numpy as np
import pytest

from tubenet_cli.physics import cross_section
from tubenet_cli.physics import equations as eq
from tubenet_cli.physics.collocation import hermite_resample, layer_sizes
from tubenet_cli.physics.contact_bvp import free_system
from tubenet_cli.physics.continuation import continue_to
from tubenet_cli.physics.pieces import TH, X, Y, tau_mesh


def test_each_rod_is_solved_on_its_own_mesh():
    p_star, ratio = 30.0, 10.0
    start = continue_to([20.0], ratio)[0]
    lm, lp = layer_sizes(p_star, ratio)
    taus = (tau_mesh(0.5, [(1, lm), (1, lp)], 1.0), tau_mesh(0.5, [(1, lm), (1, lp)], 1.7))
    assert taus[0].size != taus[1].size
    slopes = eq.rhs(start.y, start.p_star, ratio)
    states = []
    for rod, tau in enumerate(taus):
        s = 0.5 * tau
        y = eq.to_physical(s, hermite_resample(start.s, start.y, s, slopes))
        states.append(y[6 * rod : 6 * rod + 6])
    system = free_system(taus, ratio)
    sol = system.solve(system.pack(states, np.zeros(0)), p_star)
    ref = cross_section(p_star, ratio, direct=True)
    plus, minus = sol.states
    assert plus.shape[1] == taus[0].size and minus.shape[1] == taus[1].size
    assert sol.residual < 1e-9
    assert plus[TH, -1] == pytest.approx(ref.phi, abs=2e-7)
    assert 2.0 * plus[X, -1] == pytest.approx(ref.w_eff, abs=2e-7)
    assert minus[Y, 0] - plus[Y, 0] == pytest.approx(ref.h_eff, abs=2e-7)

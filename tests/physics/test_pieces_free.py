"""The multi-piece solver of the contact model on the contact-free problem.

``contact_bvp.free_system`` poses the free half section on pieces (two rods, no
contact, no parameters); its solution must be the one of the single-mesh
collocation solver (``cross_section(direct=True)``, a separate implementation of
the same Supp. C equations), including the two sensitivities the contact path
uses: dz/dM* (the stiffness K_eff*, checked against the free section's) and
dz/dln P* (checked against a central difference of direct solves at two P*).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tubenet_cli.physics import cross_section
from tubenet_cli.physics.contact.bvp import free_system
from tubenet_cli.physics.contact.pieces import TH, X, Y, tau_mesh
from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.collocation import hermite_resample, layer_sizes
from tubenet_cli.physics.rods.continuation import continue_to


def _solve(p_star: float, ratio: float, guess_p: float, refine: float = 1.0, soft=None):
    """Pieces solution at P*, Newton started from the free solution at ``guess_p``.

    ``soft``: the soft rod's mesh refinement, if not ``refine`` (each rod its own mesh).
    """
    start = continue_to([guess_p], ratio)[0]
    lm, lp = layer_sizes(p_star, ratio)
    soft = refine if soft is None else soft
    taus = (tau_mesh(0.5, [(1, lm), (1, lp)], refine), tau_mesh(0.5, [(1, lm), (1, lp)], soft))
    slopes = eq.rhs(start.y, start.p_star, ratio)
    states = []
    for rod, tau in enumerate(taus):
        s = 0.5 * tau
        y = eq.to_physical(s, hermite_resample(start.s, start.y, s, slopes))
        states.append(y[6 * rod : 6 * rod + 6])
    system = free_system(taus, ratio)
    return system, system.solve(system.pack(states, np.zeros(0)), p_star)


@pytest.mark.parametrize(("p_star", "ratio"), [(30.0, 10.0), (3.0, 200.0)])
def test_free_pieces_agree_with_the_collocation_solver(p_star, ratio):
    system, sol = _solve(p_star, ratio, 0.6 * p_star)
    ref = cross_section(p_star, ratio, direct=True)
    plus, minus = sol.states
    assert sol.residual < 1e-9
    assert plus[TH, -1] == pytest.approx(ref.phi, abs=2e-7)
    assert minus[TH, -1] == pytest.approx(ref.phi, abs=2e-7)  # same tangent at the junction
    assert 2.0 * plus[X, -1] == pytest.approx(ref.w_eff, abs=2e-7)
    assert minus[Y, 0] - plus[Y, 0] == pytest.approx(ref.h_eff, abs=2e-7)
    # junction state index of theta+ (last node of piece 0)
    j = system.offsets[1] - 6 + TH
    assert 1.0 / sol.dz_dtorque[j] == pytest.approx(ref.stiffness, rel=1e-5)
    h = 1e-3
    up, down = (cross_section(p_star * math.exp(s * h), ratio, direct=True).phi for s in (1, -1))
    assert sol.dz_dlogp[j] == pytest.approx((up - down) / (2 * h), rel=1e-5)


def test_free_pieces_converge_under_mesh_refinement():
    """Hermite-Simpson is fourth order: doubling the nodes cuts the phi error ~16x."""
    phis = [_solve(30.0, 10.0, 20.0, refine)[1].states[0][TH, -1] for refine in (0.5, 1.0, 2.0)]
    coarse, mid = abs(phis[0] - phis[2]), abs(phis[1] - phis[2])
    assert mid < coarse / 10  # measured: 16


@pytest.mark.parametrize(
    ("length", "refine", "wanted"), [(0.5, 1.0, 24), (0.5, 2.0, 48), (0.1, 1.0, 8)]
)
def test_tau_mesh_without_layers_is_uniform_at_48_nodes_per_unit_length(length, refine, wanted):
    """Density 48 per unit s (times refine), at least 8 intervals (``tau_mesh`` docstring).

    The count is the ceiling of the integrated density: one more when its sum of
    trapezoids lands a round-off above an integer (24.000000000000004 -> 25).
    """
    tau = tau_mesh(length, [], refine)
    intervals = tau.size - 1
    assert intervals in (wanted, wanted + 1)
    assert tau == pytest.approx(np.linspace(0.0, 1.0, intervals + 1), abs=1e-12)


def test_each_rod_is_solved_on_its_own_mesh():
    """The rods of ``free_system`` live on their own tau meshes: with meshes of different
    sizes (the soft rod's finer) the solution must still be the collocation one."""
    system, sol = _solve(30.0, 10.0, 20.0, refine=1.0, soft=1.7)
    ref = cross_section(30.0, 10.0, direct=True)
    plus, minus = sol.states
    assert (
        plus.shape[1] == system.pieces[0].tau.size and minus.shape[1] == system.pieces[1].tau.size
    )
    assert system.pieces[0].tau.size != system.pieces[1].tau.size
    assert sol.residual < 1e-9
    assert plus[TH, -1] == pytest.approx(ref.phi, abs=2e-7)
    assert 2.0 * plus[X, -1] == pytest.approx(ref.w_eff, abs=2e-7)
    assert minus[Y, 0] - plus[Y, 0] == pytest.approx(ref.h_eff, abs=2e-7)

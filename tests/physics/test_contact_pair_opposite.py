"""Neighbours with their stiff faces on opposite sheets, in contact (issue 20, item 4).

* (The same-side orientation is the pair solver of tests/physics/test_contact_pair.py,
  where identical tubes reproduce the mirror solution.)
* A limit that does not use the rotation: a neighbour with r_B = 1 (both
  sheets alike) is its own flip, so with opposite faces the solution is the
  same-side one with phi_B -> -phi_B (B's junction angle changes sign with v).
* Both halves of every returned solution are free bodies, from the shapes, to
  the scheme's fourth order; Newton's third law across the contact.
* phi continuous at the onset; after contact phi_A falls, phi_B rises (the
  push lands on B's stiff side, so its counter-torque turns B's junction on).
* Identical tubes on opposite faces (point symmetry through the seam's
  midpoint) do not touch up to P* = 1e4.
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.physics.test_contact_pair import _relative
from tubenet_cli.physics.api import cross_section
from tubenet_cli.physics.contact.pair import PairKey
from tubenet_cli.physics.contact.sites_balance import sites_balance
from tubenet_cli.physics.contact.sites_curve import pair_onset_estimate, sites_curve
from tubenet_cli.physics.contact.sites_path import advance_sites, start_sites

OPPOSITE = [  # (r_A, r_B, W_B/W_A, B+_B/B+_A, e/W_A): pairs that touch before P*_A = 1e4
    PairKey(100.0, 2.0, 1.0, 1.0, 0.0),
    PairKey(1000.0, 3.0, 1.2, 1.0, 0.02),
]


def test_a_symmetric_neighbour_is_its_own_flip():
    """r_B = 1: opposite faces = same side with phi_B -> -phi_B, force and contact alike.

    The two orientations mesh the soft rod's junction piece differently, so they agree
    to the discretisation error (phi ~ 1e-7 rad at refine 1), not to round-off; a sign
    or mapping error would show as 1e-2.
    """
    key = PairKey(100.0, 1.0, 1.0, 1.0, 0.0)
    same = start_sites(key, True, pair_onset_estimate(key))
    opp = start_sites(key, False, pair_onset_estimate(key, same_side=False))
    site = opp.layout.sites[0]
    assert (site.rod_a, site.rod_b) == (1, 0)  # A's soft rod on B's stiff one
    assert opp.p_star == pytest.approx(same.p_star, rel=1e-5)
    for factor in (2.0, 5.0):  # a point, then an arc
        p = factor * same.p_star
        same, opp = advance_sites(same, p), advance_sites(opp, p)
        assert abs(opp.phi_a - same.phi_a) < 1e-6
        assert abs(opp.phi_b + same.phi_b) < 1e-6 and abs(opp.phi_b) > 0.03
        if not same.layout.sites[0].arc:
            assert opp.value("force") == pytest.approx(same.value("force"), rel=1e-5)
        else:
            assert opp.value("length") == pytest.approx(same.value("length"), abs=1e-6)
    assert same.layout.sites[0].arc


@pytest.fixture(scope="module", params=OPPOSITE, ids=lambda k: f"rA{k.ratio_a}-rB{k.ratio_b}")
def curve(request):
    key = request.param
    onset = pair_onset_estimate(key, same_side=False)
    factors = (1.0 + 1e-6, 2.0, 30.0)
    return sites_curve([onset * f for f in factors], key, onset_guess=onset, refine=2.0)


def test_every_opposite_solution_has_both_halves_in_balance(curve):
    assert {"point", "arc"} <= {k for c in curve for k in c.kinds}
    for sec in curve:
        assert sec.state is not None and len(sec.kinds) == 1
        b = sites_balance(sec.state)
        for tube in ("a", "b"):
            rods, cut, t_sum = _relative(b[tube])
            assert rods < 1e-8  # all loads on the rods of the half section
            assert cut < 1e-8  # nothing crosses the middle of a tube of a free network
            assert t_sum < 1e-8  # the seam's shear, implied by the closure x-(0) = 0
        assert b["third_law"] < 1e-10 * b["a"]["scale"]  # one contact, opposite reactions
        assert sec.penetration < 1e-9


def test_opposite_balance_residual_is_discretisation_error_of_fourth_order():
    key = OPPOSITE[0]
    onset = pair_onset_estimate(key, same_side=False)
    for target in (onset, 5.0 * onset):  # the point at the onset, an arc
        coarse, fine = (
            sites_balance(advance_sites(start_sites(key, False, onset, refine=f), target))
            for f in (1.0, 2.0)
        )
        for tube in ("a", "b"):
            for name in ("rods", "centre_cut"):
                ratio = np.max(np.abs(coarse[tube][name])) / np.max(np.abs(fine[tube][name]))
                assert ratio > 10.0, (target, tube, name, ratio)  # 2^4 = 16


@pytest.mark.parametrize("key", OPPOSITE, ids=lambda k: f"rA{k.ratio_a}-rB{k.ratio_b}")
def test_phi_is_continuous_at_the_opposite_onset(key):
    """At the discrete onset F = 0 and both phi equal the free ones; just past it, close."""
    state = start_sites(key, False, pair_onset_estimate(key, same_side=False))
    assert abs(state.value("force")) < 1e-10
    p_b = key.p_scale * state.p_star
    free = (cross_section(state.p_star, key.ratio_a, direct=True).phi,
            cross_section(p_b, key.ratio_b, direct=True).phi)  # fmt: skip
    assert abs(state.phi_a - free[0]) < 1e-6 and abs(state.phi_b - free[1]) < 1e-6
    after = advance_sites(state, state.p_star * (1 + 1e-4))
    free_a = cross_section(after.p_star, key.ratio_a, direct=True).phi
    assert 0 < after.value("force") and abs(after.phi_a - free_a) < 1e-4


def test_after_contact_phi_a_falls_and_phi_b_rises():
    """A's soft bulge pushes B's stiff sheet: A is turned back, B (push on its stiff side) on."""
    key = OPPOSITE[0]
    onset = pair_onset_estimate(key, same_side=False)
    curve = sites_curve(list(onset * np.geomspace(2.0, 9.0, 6)), key, onset_guess=onset)
    assert all(c.in_contact for c in curve) and curve[-1].kinds == ("arc",)
    phi_a, phi_b = (np.array([getattr(c, s).phi for c in curve]) for s in ("a", "b"))
    assert np.all(np.diff(phi_a) < 0), phi_a
    assert np.all(np.diff(phi_b) > 0), phi_b
    assert all(c.a.stiffness > 0 and c.b.stiffness > 0 for c in curve)


@pytest.mark.parametrize("ratio", [1.5, 3.0, 25.0])
def test_point_symmetric_neighbours_do_not_touch(ratio):
    """Identical tubes, opposite faces: the soft bulge meets the flatter stiff sheet; the
    gap (both sites alike by the symmetry) stays open up to P* = 1e4."""
    key = PairKey(ratio, ratio, 1.0, 1.0, 0.0)
    assert pair_onset_estimate(key, same_side=False) is None
    assert pair_onset_estimate(key, same_side=True) is not None or ratio < 2.0


def test_a_seam_moment_crosses_both_centre_cuts_with_opposite_signs(curve):
    """M*_A on A, -M*_A/nu on B (own frames; opposite faces): each centre cut carries it."""
    from tubenet_cli.physics.contact.sites_path import solve_sites_at

    sec = curve[1]
    assert sec.state is not None
    state = solve_sites_at(sec.state, sec.p_star, -0.5)
    b = sites_balance(state)
    for tube, torque in (("a", -0.5), ("b", 0.5 / sec.key.nu)):
        scale = b[tube]["scale"]
        np.testing.assert_allclose(b[tube]["centre_cut"], [0, 0, torque], atol=1e-8 * scale)
    assert sec.a.stiffness > 0 and sec.b.stiffness > 0


def _free_phi(p_star: float, ratio: float, torque: float) -> float:
    """phi of a free half section under the junction torque M* (contact_bvp.free_system),
    continued in M* from the free solution: no contact, no pair code."""
    from tubenet_cli.physics.contact.bvp import free_system
    from tubenet_cli.physics.contact.pieces import TH, tau_mesh
    from tubenet_cli.physics.rods import equations as eq
    from tubenet_cli.physics.rods.collocation import hermite_resample, layer_sizes
    from tubenet_cli.physics.rods.continuation import continue_to

    start = continue_to([p_star], ratio)[0]
    lm, lp = layer_sizes(p_star, ratio)
    taus = (tau_mesh(0.5, [(1, lm), (1, lp)], 2.0), tau_mesh(0.5, [(1, lm), (1, lp)], 2.0))
    slopes = eq.rhs(start.y, start.p_star, ratio)
    states = []
    for rod, tau in enumerate(taus):
        y = eq.to_physical(0.5 * tau, hermite_resample(start.s, start.y, 0.5 * tau, slopes))
        states.append(y[6 * rod : 6 * rod + 6])
    system = free_system(taus, ratio)
    z = system.pack(states, np.zeros(0))
    sol = system.solve(z, p_star, 0.0)
    for m in np.linspace(0.0, torque, 11)[1:]:
        z = system.pack(sol.states, sol.q) + (torque / 10) * sol.dz_dtorque  # predictor
        sol = system.solve(z, p_star, m)
    return float(sol.states[0][TH, -1])


def test_at_the_opening_moment_each_tube_is_a_free_tube_under_its_torque(curve):
    """Opening: the seam moment that brings the contact force to 0; there each tube is
    the free half section under its own M* (A: M*_A, B: -M*_A/nu), solved without contact."""
    from tubenet_cli.physics.contact.sites_opening import sites_opening

    sec = curve[2]  # an arc: shrinks to a point, then the force falls to 0
    assert sec.state is not None and sec.kinds == ("arc",)
    open_a, open_b, torque = sites_opening(sec.state)
    key = sec.key
    # the seam opens (one tube, held back by the contact, may spring forward as it releases)
    assert open_a + open_b > 0 and torque < 0
    phi_a = _free_phi(sec.p_star, key.ratio_a, torque)
    phi_b = _free_phi(key.p_scale * sec.p_star, key.ratio_b, -torque / key.nu)
    assert open_a == pytest.approx(sec.a.phi - phi_a, abs=1e-6)
    assert open_b == pytest.approx(phi_b - sec.b.phi, abs=1e-6)

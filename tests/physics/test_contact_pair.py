"""Two neighbouring half sections as one contact problem (issue 20, item 4).

* Identical neighbours through the pair path equal the mirror solution
  (:func:`contact_curve`, direct), point and segment contacts.
* Both halves of every returned pair solution are free bodies in balance,
  checked from the shapes (:mod:`tubenet_cli.physics.contact.sites_balance`),
  with the scheme's fourth order; the check fails without the contact moment.
* After contact, phi of both tubes of a pair of different widths falls.
"""

from __future__ import annotations

import numpy as np
import pytest

from tubenet_cli.physics.contact import sites as contact_pair_sites
from tubenet_cli.physics.contact.curve import contact_curve
from tubenet_cli.physics.contact.onset import contact_onset
from tubenet_cli.physics.contact.pair import PairKey
from tubenet_cli.physics.contact.sites_balance import sites_balance as pair_balance
from tubenet_cli.physics.contact.sites_curve import pair_onset_estimate, sites_curve
from tubenet_cli.physics.contact.sites_opening import sites_opening
from tubenet_cli.physics.contact.sites_path import advance_sites, solve_sites_at, start_sites


def pair_curve(p_stars, key, **kw):
    """The same-side pair: soft sheets on one face, B reflected (site (soft, soft))."""
    return sites_curve(p_stars, key, same_side=True, **kw)


def start_pair(key, p_star, refine=1.0):
    return start_sites(key, True, p_star, refine)


def kind(sec) -> str:
    return sec.kinds[0] if sec.kinds else "none"


IDENTICAL = [  # (r, e/W, P*/P*_contact): point (r = 10, 30) and segment (r = 100, 1000) contacts
    (10.0, 0.02, (1.5, 4.0)),
    (30.0, 0.05, (2.0,)),
    (100.0, 0.1, (3.0, 40.0)),
    (1000.0, 0.0, (1.7, 150.0)),
]


@pytest.mark.parametrize("r, e, factors", IDENTICAL)
def test_identical_neighbours_through_the_pair_equal_the_mirror_solution(r, e, factors):
    onset = contact_onset(r, e).p_star
    p_stars = [onset * f for f in factors]
    pair = pair_curve(p_stars, PairKey(r, r, 1.0, 1.0, e), onset_guess=onset, opening=True)
    mirror = contact_curve(p_stars, r, e, direct=True)
    for got, ref in zip(pair, mirror, strict=True):
        assert ref.in_contact and kind(got) == {"point": "point", "segment": "arc"}[ref.kind]
        for side in (got.a, got.b):
            assert abs(side.phi - ref.phi) < 1e-7
            assert side.w_eff == pytest.approx(ref.w_eff, abs=1e-9)
            assert side.h_eff == pytest.approx(ref.h_eff, abs=1e-9)
            assert side.stiffness == pytest.approx(ref.stiffness, rel=1e-7)
            assert side.opening_angle == pytest.approx(ref.opening_angle, abs=1e-7)
        assert got.contact_length == pytest.approx(ref.contact_length, abs=1e-9)
        assert got.contact_force == pytest.approx(ref.contact_force, rel=1e-7)


DIFFERING = [  # (r_A, r_B, W_B/W_A, B+_B/B+_A, e/W_A)
    PairKey(10.0, 10.0, 0.8, 1.0, 0.02),
    PairKey(20.0, 30.0, 0.9, 1.7, 0.03),
    PairKey(1000.0, 1000.0, 0.7, 1.0, 0.0),
]


def _relative(half) -> tuple[float, float, float]:
    scale = half["scale"]
    return (
        float(np.max(np.abs(half["rods"]))) / scale,
        float(np.max(np.abs(half["centre_cut"]))) / scale,
        half["t_sum"] / scale,
    )


@pytest.fixture(scope="module", params=DIFFERING, ids=lambda k: f"rA{k.ratio_a}-lam{k.lam}")
def curve(request):
    key = request.param
    onset = pair_onset_estimate(key)
    factors = (1.0 + 1e-6, 2.0, 30.0)
    return pair_curve([onset * f for f in factors], key, onset_guess=onset, refine=2.0)


def test_every_pair_solution_has_both_halves_in_balance(curve):
    assert {"point", "arc"} <= {kind(c) for c in curve}
    for sec in curve:
        b = pair_balance(sec.state)
        for tube in ("a", "b"):
            rods, cut, t_sum = _relative(b[tube])
            assert rods < 1e-8  # all loads on the rods of the half section
            assert cut < 1e-8  # nothing crosses the middle of a tube of a free network
            assert t_sum < 1e-8  # the seam's shear, implied by the closure x-(0) = 0
        assert b["third_law"] < 1e-10 * b["a"]["scale"]  # one contact, opposite reactions
        assert sec.penetration < 1e-9  # the rods touch, they do not cross


def test_balance_residual_is_discretisation_error_of_fourth_order():
    key = DIFFERING[0]
    coarse, fine = (pair_balance(start_pair(key, 320.0, refine=f)) for f in (1.0, 2.0))
    for tube in ("a", "b"):
        for name in ("rods", "centre_cut"):
            ratio = np.max(np.abs(coarse[tube][name])) / np.max(np.abs(fine[tube][name]))
            assert ratio > 10.0  # 2^4 = 16 for Hermite-Simpson


def test_an_applied_torque_crosses_both_centre_cuts(curve):
    """At the opening torque each centre cut carries (0, 0, M*) in its own units (Supp. F)."""
    sec = curve[1]
    open_a, open_b, _ = sites_opening(sec.state)
    assert open_a > 0 and open_b > 0
    # under an applied torque (the contact still closed) the cut carries it
    state = solve_sites_at(sec.state, sec.p_star, -1.0)
    b = pair_balance(state)
    for tube, torque in (("a", -1.0), ("b", -1.0 / sec.key.nu)):
        scale = b[tube]["scale"]
        np.testing.assert_allclose(b[tube]["centre_cut"], [0, 0, torque], atol=1e-8 * scale)


def test_the_check_catches_a_seam_without_the_contact_moment(monkeypatch):
    key = DIFFERING[0]
    original = contact_pair_sites.pair_junction

    def no_moment(p1, m1, ratio, torque, react):
        return original(p1, m1, ratio, torque, (react[0], react[1], 0.0 * react[2]))

    monkeypatch.setattr(contact_pair_sites, "pair_junction", no_moment)
    state = advance_sites(start_pair(key, 320.0, refine=2.0), 640.0)  # F_c > 0
    b = pair_balance(state)
    for tube in ("a", "b"):
        rods, cut, _ = _relative(b[tube])
        assert rods < 1e-8  # still a solution of the rod equations ...
        assert cut > 1e-3  # ... but the rest of the network would carry the contact moment


def test_after_contact_phi_of_both_tubes_falls():
    """W_B/W_A = 0.8 (same sheets): beyond twice the contact pressure both phi decrease."""
    key = PairKey(10.0, 10.0, 0.8, 1.0, 0.02)
    onset = pair_onset_estimate(key)
    factors = np.geomspace(2.0, 100.0, 8)
    curve = pair_curve(list(onset * factors), key, onset_guess=onset)
    assert all(c.in_contact for c in curve)
    for side in ("a", "b"):
        phi = np.array([getattr(c, side).phi for c in curve])
        assert np.all(np.diff(phi) < 0), phi
    assert kind(curve[-1]) == "arc" and curve[0].a.phi > curve[0].b.phi  # wider tube turns more


def test_the_pair_seen_from_either_side_is_the_same():
    """Swapping A and B (units, frames, the mirror) changes nothing physical."""
    key = DIFFERING[1]
    p_stars = [200.0, 600.0, 3000.0]
    one = pair_curve(p_stars, key, opening=True)
    other = pair_curve([p * key.p_scale for p in p_stars], key.swapped(), opening=True)
    assert {"point", "arc"} <= {kind(c) for c in one}
    for x, y in zip(one, other, strict=True):
        assert kind(x) == kind(y)
        for mine, theirs in ((x.a, y.b), (x.b, y.a)):
            assert mine.phi == pytest.approx(theirs.phi, abs=1e-10)
            assert mine.stiffness == pytest.approx(theirs.stiffness, rel=1e-9)
            assert mine.opening_angle == pytest.approx(theirs.opening_angle, abs=1e-10)
        assert x.contact_length == pytest.approx(y.contact_length * key.lam, abs=1e-10)
        assert x.onset_p_star * key.p_scale == pytest.approx(y.onset_p_star, rel=1e-9)


def test_junction_angles_converge_under_mesh_refinement():
    """phi of both tubes at an arc contact: refine 1, 2, 4 differ by the scheme's h^4."""
    key = DIFFERING[1]
    phis = [
        (c.a.phi, c.b.phi)
        for c in (pair_curve([3000.0], key, refine=f)[0] for f in (1.0, 2.0, 4.0))
    ]
    d1 = max(abs(x - y) for x, y in zip(phis[0], phis[1], strict=True))
    d2 = max(abs(x - y) for x, y in zip(phis[1], phis[2], strict=True))
    assert d1 < 1e-6 and d2 < d1 / 8.0, (d1, d2)

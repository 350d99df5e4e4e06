"""Neighbours that differ (width, B+, r, curling side), end to end, against hand computations.

Every expected number is computed here from the cross-section results of each tube
at its own P* = P W^3 / B+, combined by the rules of the paper written out again:
seam turn = s_a phi_a + s_b phi_b, junction stiffness K = K* B+ / W, two junctions
in series 1/K = 1/K_a + 1/K_b (same torque, rotations add), and first contact where
the two sections, placed on each side of the seam, start to overlap.
"""

from __future__ import annotations

import math

import pytest

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.design.layout import Zone
from tubenet_cli.network.neighbour_contact import seam_contacts
from tubenet_cli.network.predict import predict_network
from tubenet_cli.physics import cross_section, pair_contact_gap, post_contact_phi

SEAM = 1.0 * MM


def tube_group(width, face, patch_b, start):
    return make_tubes([width], patch_faces=[face], patch_b=patch_b, start=start)


def design_of(*specs):
    """One tube per (width m, stiff-patch face, patch B N*m), bottom to top."""
    tubes = sum((tube_group(w, f, b, i) for i, (w, f, b) in enumerate(specs)), ())
    return make_design(tubes=tubes, zones=(Zone("main", 0, len(tubes), 0.0),), seam_width=SEAM)


def sign(tube):
    """+1 curls towards recto (stiff face verso), -1 towards verso (written out, not imported)."""
    return {"verso": 1, "recto": -1}[tube.stiff_face]


def hand_stiffness(tube, pressure):
    """K = K* B+ / W, N*m/rad per m of seam, at the tube's own P*."""
    k_star = cross_section(pressure * tube.width**3 / tube.b_plus, tube.ratio).stiffness
    return k_star * tube.b_plus / tube.width


# tube 0: 15 mm, r = 10; tube 1: 10 mm, r = 40, B+ 4x larger; tube 2: 12 mm, r = 10, curling
# the other way: three junction stiffnesses that differ by factors 2 to 6
STIFFNESS_DESIGN = design_of(
    (15 * MM, "verso", 10e-3), (10 * MM, "verso", 40e-3), (12 * MM, "recto", 10e-3)
)


@pytest.mark.parametrize("pressure", [5e3, 15e3])
def test_seam_stiffness_is_the_series_of_two_different_junctions(pressure):
    tubes = STIFFNESS_DESIGN.network.tubes
    state = predict_network(STIFFNESS_DESIGN, [pressure]).states[0]
    k = [hand_stiffness(t, pressure) for t in tubes]
    for tube, k_hand in zip(state.tubes, k, strict=True):
        assert tube.stiffness == pytest.approx(k_hand, rel=1e-9)
    assert max(k) / min(k) > 2.0  # the neighbours really differ
    for seam in state.seams:
        k_a, k_b = k[seam.seam - 1], k[seam.seam]
        series = 1.0 / (1.0 / k_a + 1.0 / k_b)  # same torque, rotations add
        assert seam.stiffness == pytest.approx(series, rel=1e-9)
        assert seam.stiffness_free == pytest.approx(series, rel=1e-9)
        assert abs(seam.stiffness - (k_a + k_b) / 4) > 0.05 * series
        assert abs(seam.stiffness - min(k_a, k_b) / 2) > 0.05 * series


@pytest.mark.parametrize("pressure", [5e3, 15e3])
def test_seam_turns_of_unequal_and_opposite_neighbours(pressure):
    tubes = STIFFNESS_DESIGN.network.tubes
    state = predict_network(STIFFNESS_DESIGN, [pressure]).states[0]
    phi = [cross_section(t.p_star(pressure), t.ratio).phi for t in tubes]
    for seam in state.seams:
        a, b = seam.seam - 1, seam.seam
        assert seam.turn == pytest.approx(sign(tubes[a]) * phi[a] + sign(tubes[b]) * phi[b])
    # seam 2 joins a recto-curling tube to a verso-curling one: the turns partly cancel
    assert state.seams[1].turn < state.seams[0].turn
    assert state.chain.end_turns == pytest.approx((phi[0], -phi[2]))


def test_zero_pressure_keeps_the_low_pressure_stiffness():
    """A flat tube resists a torque: K at P = 0 is the limit of K at small P (not 0)."""
    tubes = STIFFNESS_DESIGN.network.tubes
    flat = predict_network(STIFFNESS_DESIGN, [0.0]).states[0]
    small = 2e-3 * min(t.b_plus / t.width**3 for t in tubes)  # P* = 2e-3 or less on every tube
    k = [hand_stiffness(t, small) for t in tubes]
    for tube, k_small in zip(flat.tubes, k, strict=True):
        assert tube.stiffness == pytest.approx(k_small, rel=2e-3)
    for seam in flat.seams:
        series = 1.0 / (1.0 / k[seam.seam - 1] + 1.0 / k[seam.seam])
        assert seam.stiffness == pytest.approx(series, rel=2e-3)
    assert all(seam.turn == 0.0 for seam in flat.seams)


# widths 15 / 12 / 15 / 12 mm, r = 10: seams 1 and 2 are the same pair seen from either side
# (the pair search is cached and shared); tube 3 curls the other way
CONTACT_DESIGN = design_of(
    (15 * MM, "verso", 10e-3),
    (12 * MM, "verso", 10e-3),
    (15 * MM, "verso", 10e-3),
    (12 * MM, "recto", 10e-3),
)


def pair_gap(below, above, pressure):
    """Clearance at the seam between two directly solved sections, m (<= 0: contact)."""
    sa = cross_section(below.p_star(pressure), below.ratio, profile=True)
    sb = cross_section(above.p_star(pressure), above.ratio, profile=True)
    same_side = below.stiff_face == above.stiff_face
    return pair_contact_gap(sa, below.width, sb, above.width, SEAM, same_side)


@pytest.fixture(scope="module")
def contacts():
    return seam_contacts(CONTACT_DESIGN.network.tubes, SEAM)


def test_first_contact_of_different_neighbours_from_either_side(contacts):
    tubes = CONTACT_DESIGN.network.tubes
    c1, c2, _ = contacts
    assert c1.pressure is not None and c1.pressure == pytest.approx(c2.pressure)
    for c in (c1, c2):
        below, above = tubes[c.seam - 1], tubes[c.seam]
        # each value belongs to its own tube, whichever side of the seam it is on
        assert c.p_star_below == pytest.approx(below.p_star(c.pressure), rel=1e-9)
        assert c.p_star_above == pytest.approx(above.p_star(c.pressure), rel=1e-9)
        direct_below = cross_section(below.p_star(c.pressure), below.ratio, direct=True)
        direct_above = cross_section(above.p_star(c.pressure), above.ratio, direct=True)
        assert c.phi_below == pytest.approx(direct_below.phi, abs=1e-5)
        assert c.phi_above == pytest.approx(direct_above.phi, abs=1e-5)
        assert c.phi_below != pytest.approx(c.phi_above, abs=1e-3)  # they differ
        # the sections overlap at the reported pressure and are apart 0.2 % below it
        assert pair_gap(below, above, c.pressure) <= 1e-9
        assert pair_gap(below, above, c.pressure / 1.002) > 0


def test_opposite_curling_neighbours_turn_apart_and_never_touch(contacts):
    tubes = CONTACT_DESIGN.network.tubes
    c3 = contacts[2]
    below, above = tubes[2], tubes[3]
    assert below.stiff_face != above.stiff_face
    top = 1000.0 * below.b_plus / below.width**3  # P* = 1000 on the wider tube
    assert c3.pressure is None and c3.searched_up_to == pytest.approx(top)
    assert pair_gap(below, above, top) > 0
    # the same two tubes curling the same way do touch below that pressure
    same = design_of((15 * MM, "verso", 10e-3), (12 * MM, "verso", 10e-3)).network.tubes
    assert pair_gap(same[0], same[1], top) < 0


def test_post_contact_turns_of_different_neighbours(contacts):
    """The reduced model of Supp. E(3) (``contact_model=\"reduced\"``), written out again."""
    tubes = CONTACT_DESIGN.network.tubes
    c1 = contacts[0]
    pressure = 1.5 * c1.pressure
    state = predict_network(CONTACT_DESIGN, [pressure], contact_model="reduced").states[0]

    def rule(tube, phi_c, p_star_c):  # Supp. E(3), joined continuously at contact
        p_star = tube.p_star(pressure)
        delta = max(0.0, phi_c - post_contact_phi(p_star_c))
        return min(phi_c, post_contact_phi(p_star) + delta * math.sqrt(p_star_c / p_star))

    below, above = tubes[0], tubes[1]
    expected = rule(below, c1.phi_below, c1.p_star_below) + rule(
        above, c1.phi_above, c1.p_star_above
    )
    assert state.seams[0].in_contact and state.seams[1].in_contact
    assert not state.seams[2].in_contact
    assert state.seams[0].turn == pytest.approx(expected, rel=1e-9)
    free = [cross_section(t.p_star(pressure), t.ratio).phi for t in tubes]
    assert state.seams[0].turn < free[0] + free[1]  # contact holds the curl back
    # the opposite pair keeps its free junction angles: phi_2 - phi_3
    assert state.seams[2].turn == pytest.approx(state.tubes[2].phi_top - free[3])
    assert state.tubes[3].phi_bottom == pytest.approx(free[3])

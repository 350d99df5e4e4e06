"""Seam contact: the branches a plain network does not reach (no contact, touching at once)."""

import math

import pytest

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.design.layout import Zone
from tubenet_cli.network.neighbour_contact import P_STAR_SEARCH, seam_contacts
from tubenet_cli.network.predict import predict_network
from tubenet_cli.physics import contact_onset, cross_section


def test_identical_neighbours_that_never_touch():
    """r = 2: no contact up to P* = 1e4 (Supp. E(1)); the table is searched to the end."""
    assert contact_onset(2.0) is None
    tubes = make_tubes([15 * MM] * 3, patch_faces=["verso"], patch_b=2e-3)
    for c in seam_contacts(tubes, 0.0):
        assert (c.method, c.pressure, c.phi_below, c.p_star_above) == (
            "identical",
            None,
            None,
            None,
        )
        assert c.searched_up_to == math.inf


def test_a_pair_already_touching_at_the_start_of_the_search(monkeypatch):
    """The gap is negative at the lowest pressure: contact at P* = 1 of the wider tube."""
    import tubenet_cli.physics as physics

    monkeypatch.setattr(physics, "pair_contact_gap", lambda *args: -1.0)
    wide, narrow = (
        make_tubes([15 * MM], patch_faces=["verso"], patch_b=10e-3),
        make_tubes([10 * MM], patch_faces=["verso"], patch_b=40e-3, start=1),
    )
    (c,) = seam_contacts(wide + narrow, 1 * MM)
    start = wide[0].pressure(P_STAR_SEARCH[0])
    assert c.method == "pair" and c.pressure == pytest.approx(start)
    for tube, phi, p_star in (
        (wide[0], c.phi_below, c.p_star_below),
        (narrow[0], c.phi_above, c.p_star_above),
    ):
        assert p_star == pytest.approx(tube.p_star(start))
        assert phi == pytest.approx(cross_section(tube.p_star(start), tube.ratio).phi, abs=1e-5)


def test_equally_stiff_faces_do_not_curl():
    flat = make_tubes([15 * MM] * 2)  # identical sheets, no patch
    curling = make_tubes([15 * MM], patch_faces=["recto"], patch_b=10e-3, start=2)
    design = make_design(tubes=flat + curling, zones=(Zone("main", 0, 3, 0.0),))
    state = predict_network(design, [20e3]).states[0]
    assert [t.curl for t in state.tubes] == [0, 0, -1]
    assert state.seams[0].turn == 0.0

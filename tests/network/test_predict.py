"""Network prediction against the cross-section results and the paper's closed forms."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.design.layout import Zone
from tubenet_cli.network.neighbour_contact import _pair, seam_contacts
from tubenet_cli.network.predict import predict_network
from tubenet_cli.physics import contact_onset, cross_section, post_contact_phi

W = 15 * MM
B_PLUS = 10e-3  # patch laminate: r = 10 on 1 mN*m sheets


def r10_design(faces=("verso",), n=12, width=W, **kw):
    tubes = make_tubes([width] * n, patch_faces=list(faces), patch_b=B_PLUS)
    return make_design(tubes=tubes, **kw)


def p_of(p_star, width=W, b_plus=B_PLUS):
    return p_star * b_plus / width**3  # P = P* B+ / W^3


def test_tube_figures_come_from_the_cross_section():
    design = r10_design()
    pressure = p_of(8.0)
    state = predict_network(design, [pressure]).states[0]
    section = cross_section(8.0, 10.0)
    for tube in state.tubes:
        assert tube.p_star == pytest.approx(8.0)
        assert tube.phi == pytest.approx(section.phi)
        assert tube.w_eff == pytest.approx(section.w_eff * W)
        assert tube.h_eff == pytest.approx(section.h_eff * W)
        assert tube.stiffness == pytest.approx(section.stiffness * B_PLUS / W)
    # uniform network: kappa0 = 2 sin(phi) / W_eff, also the physics' own kappa0 (units of 1/W)
    kappa0 = 2 * math.sin(section.phi) / (section.w_eff * W)
    assert state.chain.mean_curvature == pytest.approx(kappa0, rel=1e-9)
    assert np.allclose(state.chain.local_curvature, kappa0, rtol=1e-9)
    assert section.kappa0 / W == pytest.approx(kappa0, rel=1e-6)
    # two identical junctions in series
    assert state.seams[0].stiffness == pytest.approx(section.stiffness * B_PLUS / W / 2)


@pytest.mark.parametrize("p_star", [0.5, 2.0])
def test_low_pressure_curvature_matches_the_supplement_fit_roughly(p_star):
    # Supp. C: kappa0 W ~ P* exp(-5/sqrt(r)) / 6 for P* < 10, a designer's fit (about 35 %
    # high at r = 10); a factor-4 error such as the printed sin(phi)/(2 W_eff) would fail
    state = predict_network(r10_design(), [p_of(p_star)]).states[0]
    fit = p_star * math.exp(-5 / math.sqrt(10)) / 6
    assert 0.6 < state.chain.mean_curvature * W / fit < 1.6


def test_sign_follows_the_stiff_face():
    pressure = p_of(10.0)
    up = predict_network(r10_design(("verso",)), [pressure]).states[0]  # soft recto
    down = predict_network(r10_design(("recto",)), [pressure]).states[0]
    assert up.chain.mean_curvature > 0 and down.chain.mean_curvature < 0
    assert up.chain.mean_curvature == pytest.approx(-down.chain.mean_curvature)
    flat = predict_network(make_design(), [pressure]).states[0]  # identical sheets
    assert flat.chain.mean_curvature == pytest.approx(0.0, abs=1e-9)


def test_alternating_period_3_shrink_ratio():
    design = r10_design(("verso",) * 3 + ("recto",) * 3, n=12)
    pressures = [p_of(s) for s in (2.0, 8.0, 15.0)]
    for state, p_star in zip(
        predict_network(design, pressures).states, (2.0, 8.0, 15.0), strict=True
    ):
        section = cross_section(p_star, 10.0)
        phi, n = section.phi, 3
        expected = section.w_eff / n * math.sin(n * phi) / math.sin(phi)
        assert state.chain.shrink_ratio == pytest.approx(expected, rel=1e-9)
        assert state.chain.mean_curvature == pytest.approx(0.0, abs=1e-6)
        assert state.chain.shrink_ratio < section.w_eff  # shrinks more than a flat network


def test_zones_of_different_widths_keep_their_curvature():
    narrow = 8 * MM
    tubes = make_tubes([W] * 6, patch_faces=["verso"], patch_b=B_PLUS) + make_tubes(
        [narrow] * 6, patch_faces=["verso"], patch_b=B_PLUS, zone="narrow", start=6
    )
    zones = (Zone("main", 0, 6, 0.0), Zone("narrow", 6, 6, 0.0))
    design = make_design(tubes=tubes, zones=zones)
    pressure = p_of(10.0)
    state = predict_network(design, [pressure]).states[0]
    local = np.array(state.chain.local_curvature)
    for width, seams in ((W, slice(0, 5)), (narrow, slice(6, 11))):
        section = cross_section(pressure * width**3 / B_PLUS, 10.0)
        expected = 2 * math.sin(section.phi) / (section.w_eff * width)
        assert np.allclose(local[seams], expected, rtol=1e-9)


def test_helix_figures_for_a_pitched_zone():
    design = r10_design(n=30, alpha_deg=25.0)
    pressure = p_of(6.0)
    state = predict_network(design, [pressure]).states[0]
    ((name, helix),) = state.helices
    section = cross_section(6.0, 10.0)
    kappa0 = 2 * math.sin(section.phi) / (section.w_eff * W)
    alpha = math.radians(25.0)
    assert name == "main"
    assert helix.radius == pytest.approx(1 / kappa0, rel=1e-9)  # paper: radius 1/kappa0
    assert helix.contraction == pytest.approx(section.w_eff * math.cos(alpha), rel=1e-9)
    # pitch: pi W tan(alpha) / phi (edge advance per turn); the paper's 2 pi tan(alpha)/kappa0
    # is the same up to (W_eff/W)(phi/sin phi)
    assert helix.pitch == pytest.approx(math.pi * W * math.tan(alpha) / section.phi, rel=1e-9)
    paper = 2 * math.pi * math.tan(alpha) / kappa0
    assert paper / helix.pitch == pytest.approx(
        section.w_eff * section.phi / math.sin(section.phi), rel=1e-9
    )


def test_identical_neighbour_contact_pressure_in_physical_units():
    design = r10_design()
    onset = contact_onset(10.0, design.network.seam_width / W)
    assert onset is not None
    contacts = seam_contacts(design.network.tubes, design.network.seam_width)
    assert len(contacts) == 11
    for c in contacts:
        assert c.method == "identical"
        assert c.pressure == pytest.approx(p_of(onset.p_star))
        assert c.phi_below == pytest.approx(onset.phi)


def test_contact_makes_curvature_non_monotonic():
    """The paper's reduced post-contact model (``contact_model="reduced"``, Supp. E(3))."""
    design = r10_design()
    onset = contact_onset(10.0, design.network.seam_width / W)
    p_stars = np.geomspace(1.0, 3000.0, 50)
    prediction = predict_network(design, [p_of(s) for s in p_stars], contact_model="reduced")
    kappa = np.array([s.chain.mean_curvature for s in prediction.states])
    peak = int(np.argmax(kappa))
    assert 0 < peak < len(kappa) - 1
    assert kappa[-1] < 0.8 * kappa[peak]  # grab, then release
    after = p_stars >= onset.p_star
    assert p_stars[peak] == pytest.approx(onset.p_star, rel=0.2)  # the peak is at contact
    assert np.all(np.diff(kappa[~after]) > 0)  # before contact the curl only grows
    assert np.all(np.diff(kappa[after]) < 0)  # after it, it only unwinds here
    phi_red_c = post_contact_phi(onset.p_star)
    delta = max(0.0, onset.phi - phi_red_c)
    for s, state in zip(p_stars, prediction.states, strict=True):
        mid = state.tubes[5]
        if s >= onset.p_star:
            rule = min(onset.phi, post_contact_phi(s) + delta * math.sqrt(onset.p_star / s))
            assert mid.phi_top == pytest.approx(rule)
            assert mid.phi_top <= onset.phi + 1e-12
            assert all(seam.in_contact for seam in state.seams)
            touch = [w for w in state.warnings if w.code == "tubes-touch"]
            assert len(touch) == 1 and touch[0].seams == tuple(range(1, 12))
        else:
            assert mid.phi_top == mid.phi
    # continuity at first touch; the reduced law is joined at large P*
    just_after = (
        predict_network(design, [p_of(onset.p_star * 1.0001)], contact_model="reduced")
        .states[0]
        .tubes[5]
    )
    assert just_after.phi_top == pytest.approx(onset.phi, abs=1e-3)
    assert prediction.states[-1].tubes[5].phi_top == pytest.approx(
        post_contact_phi(p_stars[-1]), abs=math.radians(3.0)
    )
    # without the contact rule the single-tube curvature would keep growing
    free = np.array([st.tubes[5].kappa0 for st in prediction.states])
    assert free[-1] > kappa[-1] and np.all(np.diff(free) > 0)


def test_pair_search_agrees_with_the_symmetry_construction():
    """Bisection on pair_contact_gap for identical tubes reproduces contact_onset."""
    design = r10_design(n=2)
    tube = design.network.tubes[0]
    seam = design.network.seam_width
    found = _pair(tube, tube, seam, True)
    pressure, phis, method = found.pressure, found.phis, found.method
    onset = contact_onset(10.0, seam / W)
    assert method == "pair"
    assert pressure == pytest.approx(p_of(onset.p_star), rel=0.03)
    assert phis[0] == pytest.approx(onset.phi, abs=math.radians(1.0))


def test_validity_warnings():
    short = r10_design(length=100 * MM)
    (notice,) = [w for w in predict_network(short, [1e3]).warnings if w.code == "short-tubes"]
    assert notice.value == pytest.approx(100 / 15) and notice.threshold == 10
    assert notice.tubes == tuple(range(12))
    assert not [w for w in predict_network(r10_design(), [1e3]).warnings if w.code == "short-tubes"]
    tubes = tuple(replace(t, t_recto=None, t_verso=None) for t in r10_design().network.tubes)
    unknown = predict_network(make_design(tubes=tubes), [1e3])
    assert unknown.slender_pressure == math.inf
    assert [w.code for w in unknown.warnings] == ["thickness-unknown"]
    long = r10_design(n=60)
    pressure = p_of(10.0)
    section = cross_section(10.0, 10.0)
    state = predict_network(long, [pressure]).states[0]
    assert (2 * 60 * section.phi >= 2 * math.pi) == state.chain.closed
    assert state.chain.closed and "network-closes" in [w.code for w in state.warnings]


def test_zero_pressure_is_flat():
    state = predict_network(r10_design(), [0.0]).states[0]
    assert state.chain.shrink_ratio == pytest.approx(1.0)
    assert state.chain.mean_curvature == 0.0


def test_slenderness_warning_from_the_model_threshold():
    """Supp. D: the lowest face threshold over every tube (model_face_limit per face and role;
    its values are checked against direct solves in tests/physics/test_slenderness.py)."""
    from tubenet_cli.physics.tables.slender_table import model_face_limit

    tubes = make_tubes([15 * MM] * 3, patch_faces=["verso"], patch_b=B_PLUS) + make_tubes(
        [10 * MM] * 3, patch_faces=["recto"], patch_b=3e-3, start=3
    )
    design = make_design(tubes=tubes, zones=(Zone("main", 0, 6, 0.0),))

    def face_limit(t, b, th):
        role = "stiff" if b == t.b_plus else "soft"
        return model_face_limit(t.b_plus, t.b_minus, th, t.width, role)

    lowest = min(
        face_limit(t, b, th)
        for t in tubes
        for b, th in ((t.b_recto, t.t_recto), (t.b_verso, t.t_verso))
    )
    prediction = predict_network(design, [0.9 * lowest, 1.1 * lowest])
    assert prediction.slender_pressure == pytest.approx(lowest, rel=1e-12)
    below, above = prediction.states
    assert not [w for w in below.warnings if w.code == "slender-sheet"]
    notices = [w for w in above.warnings if w.code == "slender-sheet"]
    assert min(n.threshold for n in notices) == pytest.approx(lowest, rel=1e-12)
    for notice in notices:  # each names the sheet and tubes whose own limit is passed
        for i in notice.tubes:
            t = tubes[i]
            b, th = (t.b_recto, t.t_recto) if notice.sheet == "recto" else (t.b_verso, t.t_verso)
            own = face_limit(t, b, th)
            assert notice.threshold == pytest.approx(own, rel=1e-12) and own < 1.1 * lowest


def test_warnings_carry_their_numbers():
    design = r10_design()
    onset = contact_onset(10.0, design.network.seam_width / W)
    slender = predict_network(design, [1e3]).slender_pressure
    state = predict_network(design, [1.1 * max(p_of(onset.p_star), slender)]).states[0]
    by_code = {w.code: w for w in state.warnings}
    slender_notices = [w for w in state.warnings if w.code == "slender-sheet"]
    assert min(w.threshold for w in slender_notices) == pytest.approx(slender, rel=1e-12)
    assert by_code["tubes-touch"].seams == tuple(range(1, 12))
    assert by_code["tubes-touch"].threshold == pytest.approx(p_of(onset.p_star), rel=1e-9)


def test_progress_is_reported_after_each_pressure():
    calls = []
    predict_network(r10_design(n=3), [1e3, 2e3, 3e3], progress=lambda *a: calls.append(a))
    assert calls == [(1, 3), (2, 3), (3, 3)]


def test_a_failed_contact_search_is_reported(monkeypatch):
    import tubenet_cli.physics as physics
    from tubenet_cli.physics import SolverError

    def fail(section_a, *args):
        raise SolverError(section_a.p_star, section_a.ratio, "forced in the test")

    monkeypatch.setattr(physics, "pair_contact_gap", fail)
    tubes = make_tubes([15 * MM], patch_faces=["verso"], patch_b=B_PLUS) + make_tubes(
        [10 * MM], patch_faces=["verso"], patch_b=B_PLUS, start=1
    )
    design = make_design(tubes=tubes, zones=(Zone("main", 0, 2, 0.0),))
    (c,) = seam_contacts(tubes, design.network.seam_width)
    assert (c.method, c.pressure) == ("failed", None)
    assert c.searched_up_to == pytest.approx(1.0 * B_PLUS / (15 * MM) ** 3)  # P* = 1, wide tube
    (failed,) = [w for w in predict_network(design, [1e3]).warnings if w.code == "contact-failed"]
    assert failed.seams == (1,)

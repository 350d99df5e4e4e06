"""predict after contact between neighbours of different widths: the pair solution (issue 20)."""

from __future__ import annotations

import pytest

from tests.factories import MM, make_design, make_tubes
from tests.network.test_predict import B_PLUS, W, p_of
from tubenet_cli.network import contact_model as cm
from tubenet_cli.network.contact import seam_contacts
from tubenet_cli.network.predict import predict_network
from tubenet_cli.physics.contact_pair_section import pair_curve


def _design(faces):
    tubes = make_tubes([W, 12 * MM], patch_faces=list(faces), patch_b=B_PLUS)
    return make_design(tubes=tubes)


def test_differing_neighbours_share_one_contact_in_predict():
    design = _design(("verso", "verso"))
    tubes, seam = design.network.tubes, design.network.seam_width
    (contact,) = seam_contacts(tubes, seam)
    assert contact.method == "pair" and contact.pressure is not None
    pressures = (contact.pressure * 2.0, contact.pressure * 10.0)
    joints = cm.junction_contacts(tubes, seam, (contact,), pressures)
    key = cm.pair_key(tubes[0], tubes[1], seam)
    assert key.lam == pytest.approx(0.8)
    ref = pair_curve([tubes[0].p_star(p) for p in pressures], key, opening=True)
    for p, sec in zip(pressures, ref, strict=True):
        assert sec.in_contact
        for tube, side in ((tubes[0], sec.a), (tubes[1], sec.b)):
            joint = joints[(1, tube.index, p)]
            # same solution up to the P* key rounding and the path's steps
            assert joint.phi == pytest.approx(side.phi, abs=1e-8)
            assert joint.k_star == pytest.approx(side.stiffness, rel=1e-7)
            assert joint.opening_angle == pytest.approx(side.opening_angle, abs=1e-8)
            assert side.opening_angle > 0
    state = predict_network(design, [pressures[1]]).states[0]
    assert state.tubes[0].phi_top == pytest.approx(ref[1].a.phi)
    assert state.tubes[1].phi_bottom == pytest.approx(ref[1].b.phi)
    # the former per-tube approximation gives other junction angles
    old = cm._pair_joints
    try:
        cm._pair_joints = lambda *args: None
        approx = cm.junction_contacts(tubes, seam, (contact,), pressures, opening=False)
    finally:
        cm._pair_joints = old
    assert abs(approx[(1, 0, pressures[1])].phi - ref[1].a.phi) > 1e-3


def test_opposite_faces_keep_the_per_tube_approximation():
    design = _design(("verso", "recto"))
    tubes, seam = design.network.tubes, design.network.seam_width
    contact = seam_contacts(tubes, seam)[0]
    if contact.pressure is None:  # no contact found: nothing to model
        contact = cm.SeamContact(1, p_of(300.0), 0.7, 0.6, 300.0, 150.0, "pair", 1e9)
    assert cm._pair_joints(contact, tubes, seam, [contact.pressure * 2], False) is None

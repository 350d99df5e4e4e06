"""predict after contact between neighbours of different widths: the pair solution (issue 20)."""

from __future__ import annotations

import pytest

from tests.factories import MM, make_design, make_tubes
from tests.network.test_predict import B_PLUS, W
from tubenet_cli.network import contact_model as cm
from tubenet_cli.network.neighbour_contact import seam_contacts
from tubenet_cli.network.predict import predict_network
from tubenet_cli.physics.contact.sites_curve import sites_curve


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
    ref = sites_curve([tubes[0].p_star(p) for p in pressures], key, same_side=True, opening=True)
    for p, sec in zip(pressures, ref, strict=True):
        assert sec.in_contact
        for tube, side in ((tubes[0], sec.a), (tubes[1], sec.b)):
            joint = joints[(1, tube.index, p)]
            assert joint.source == "pair"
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


def _opposite_design():
    """r = 1000 (stiff face verso, 15 mm) next to r = 2 (stiff face recto, 10.5 mm), the
    same B+, no seam width: they touch at P*_A ~ 840, inside the pair search."""
    from tests.factories import Sheet

    thin, thick = Sheet("thin", 1e-4, 50e-6), Sheet("thick", 0.05, 1e-3)
    tubes = make_tubes(
        [W], recto=thin, verso=thin, patch_faces=["verso"], patch_b=0.1
    ) + make_tubes([0.7 * W], recto=thick, verso=thick, patch_faces=["recto"], patch_b=0.1, start=1)
    return make_design(tubes=tubes, seam_width=0.0)


def test_opposite_faces_use_the_site_solver():
    design = _opposite_design()
    tubes, seam = design.network.tubes, design.network.seam_width
    (contact,) = seam_contacts(tubes, seam)
    assert contact.method == "pair" and contact.pressure is not None
    pressures = (contact.pressure * 2.0, contact.pressure * 6.0)
    joints = cm.junction_contacts(tubes, seam, (contact,), pressures)
    key = cm.pair_key(tubes[0], tubes[1], seam)
    ref = sites_curve([tubes[0].p_star(p) for p in pressures], key, opening=True)
    assert ref[-1].kinds == ("arc",)
    for p, sec in zip(pressures, ref, strict=True):
        for tube, side in ((tubes[0], sec.a), (tubes[1], sec.b)):
            joint = joints[(1, tube.index, p)]
            assert joint.source == "sites" and joint.in_contact
            assert joint.phi == pytest.approx(side.phi, abs=1e-8)
            assert joint.k_star == pytest.approx(side.stiffness, rel=1e-7)
            assert joint.opening_angle == pytest.approx(side.opening_angle, abs=1e-8)
    state = predict_network(design, [pressures[1]]).states[0]
    assert state.tubes[0].phi_top == pytest.approx(ref[1].a.phi)
    assert state.tubes[1].phi_bottom == pytest.approx(ref[1].b.phi)
    opened = ref[1].a.opening_angle + ref[1].b.opening_angle
    assert state.seams[0].opening_turn == pytest.approx(opened) and opened > 0


def test_opposite_faces_fall_back_visibly_where_the_solver_raises(monkeypatch):
    from tubenet_cli.physics import SolverError

    design = _opposite_design()
    tubes, seam = design.network.tubes, design.network.seam_width
    (contact,) = seam_contacts(tubes, seam)

    def fails(*args, **kwargs):
        raise SolverError(1.0, 1.0, "test")

    monkeypatch.setattr(cm, "_pair_sections", fails)
    joints = cm.junction_contacts(tubes, seam, (contact,), (contact.pressure * 2.0,))
    assert {j.source for j in joints.values()} == {"approximation"}

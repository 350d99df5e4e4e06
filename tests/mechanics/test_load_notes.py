"""load_network's figures and notes against predict and plain geometry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.mechanics import load_network
from tubenet_cli.network.predict import predict_network
from tubenet_cli.notices import CHAIN_CROSSES, CONTACT_NO_OPENING, Notice, describe


def _crosses(vertices: np.ndarray) -> bool:
    """Two non-adjacent chords of the polyline intersect (orientation test, written here)."""

    def side(a, b, c):
        return np.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))

    n = len(vertices) - 1
    for i in range(n):
        for j in range(i + 2, n):
            p, q, r, s = vertices[i], vertices[i + 1], vertices[j], vertices[j + 1]
            if side(p, q, r) != side(p, q, s) and side(r, s, p) != side(r, s, q):
                return True
    return False


def test_a_chain_pushed_through_itself_is_noted_from_the_first_crossing_force():
    design = make_design(tubes=make_tubes([12 * MM] * 10, patch_faces=["verso"], patch_b=20e-3))
    rest = load_network(design, 100e3, "cantilever", [0.0]).rows[0].vertices
    push = rest[1] - rest[-1]  # the free end pushed towards the clamped tube
    forces = [0.5, 5.0, 2.0]
    result = load_network(
        design, 100e3, "cantilever", forces, direction=math.atan2(push[1], push[0])
    )
    crossing = [r.force for r in result.rows if _crosses(r.vertices)]
    assert crossing == [5.0, 2.0]
    assert (
        "the loaded chain crosses itself at 2 of the forces (from 2 N): self-contact is not modelled"
        in [describe(n) for n in result.notes]
    )
    (crosses,) = [n for n in result.notes if n.code == CHAIN_CROSSES]
    assert (crosses.count, crosses.value) == (2, 2.0)


def test_a_straight_network_has_no_linear_stiffness_and_says_why():
    design = make_design(tubes=make_tubes([12 * MM] * 4))  # identical sheets: phi = 0
    result = load_network(design, 20e3, "pull", [0.0, 1.0], direction=1.0)
    assert result.linear_stiffness is None and result.kappa0 == 0.0
    assert "the network is straight along the load: no extension at F -> 0" in [
        describe(n) for n in result.notes
    ]
    assert result.rows[1].span == pytest.approx(result.arc_length, rel=1e-12)
    assert result.direction == 0.0  # a pull is along +x whatever direction is given


def test_kappa0_is_predicts_and_b_eff_needs_one_curl():
    one_way = make_design(tubes=make_tubes([12 * MM] * 6, patch_faces=["verso"], patch_b=10e-3))
    result = load_network(one_way, 30e3, "cantilever", [0.0], direction=0.4)
    chain = predict_network(one_way, [30e3]).states[0].chain
    assert result.kappa0 == chain.mean_curvature != 0.0
    assert result.direction == 0.4 and result.b_eff is not None
    both = make_design(
        tubes=make_tubes([12 * MM] * 6, patch_faces=["verso", "recto"] * 3, patch_b=10e-3)
    )
    alternating = load_network(both, 30e3, "pull", [0.0])
    assert alternating.b_eff is None
    assert "B_eff (Supp. F) needs a network curled one way: not defined here" in [
        describe(n) for n in alternating.notes
    ]


def test_chain_notes_name_what_the_model_leaves_out(monkeypatch):
    from dataclasses import replace

    from tubenet_cli.mechanics import chain_model
    from tubenet_cli.network import predict

    closed = make_design(tubes=make_tubes([12 * MM] * 12, patch_faces=["verso"], patch_b=10e-3))
    _, state, _, notes = chain_model.network_chain(closed, 100e3)
    assert state.chain.closed
    assert [describe(n) for n in notes] == [
        "the network curls past a full turn: self-contact is not modelled"
    ]
    pitched = make_design(
        tubes=make_tubes([12 * MM] * 4, patch_faces=["verso"], patch_b=10e-3, alpha=0.3),
        alpha_deg=math.degrees(0.3),
    )
    assert [describe(n) for n in chain_model.network_chain(pitched, 20e3)[3]] == [
        "zones with a pitch angle are loaded in the plane across their tubes (the helix "
        "is not modelled)"
    ]
    flat = make_design(tubes=make_tubes([12 * MM] * 4, patch_faces=["verso"], patch_b=10e-3))
    assert chain_model.network_chain(flat, 20e3)[3] == []
    # a touching seam without an opening turn (the contact model gave none)
    real = predict.predict_network(flat, [20e3])
    seams = tuple(
        replace(s, in_contact=s.seam == 2, opening_turn=None) for s in real.states[0].seams
    )
    fake = replace(real, states=(replace(real.states[0], seams=seams),))
    monkeypatch.setattr(predict, "predict_network", lambda design, pressures: fake)
    chain, _, infos, notes = chain_model.network_chain(flat, 20e3)
    assert notes == [Notice(CONTACT_NO_OPENING, seams=(2,))]
    assert [describe(n) for n in notes] == [
        "seams [2] touch but the contact model gives no opening angle: their contact-free "
        "stiffness K_eff is used (contact stiffening not modelled)"
    ]
    assert [i.model for i in infos] == ["linear", "contact-k-eff", "linear"]
    for info, seam in zip(infos, seams, strict=True):
        assert (info.seam, info.rest_turn, info.opening_turn) == (seam.seam, seam.turn, None)
    assert chain.springs.k_contact[1] == seams[1].stiffness_free * flat.network.length


def test_seam_infos_carry_the_opening_turn_of_a_touching_seam():
    from tubenet_cli.mechanics.chain_model import seam_springs
    from tubenet_cli.network.predict import SeamState

    seam = SeamState(seam=3, turn=-0.4, curvature=0.0, in_contact=True, stiffness=0.3,
                     stiffness_free=0.1, opening_turn=0.12)  # fmt: skip
    springs, (info,), _ = seam_springs([seam], 0.2)
    assert (info.seam, info.rest_turn, info.opening_turn, info.model) == (3, -0.4, 0.12, "contact")
    assert (info.stiffness, info.stiffness_free) == (0.3, 0.1)
    assert springs.sign[0] == 1.0  # curled towards verso: opening is a positive turn
    assert springs.k_contact[0] == pytest.approx(0.06) and springs.k_free[0] == pytest.approx(0.02)

"""load_network on designs: predict's chain at F = 0, contact seams, self-weight, stroke."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from tests.factories import MM, NYLON_160, PET_100, make_design, make_tubes
from tubenet_cli.design.loader import load_design
from tubenet_cli.mechanics import LoadError, load_network, network_load, span_under_load
from tubenet_cli.mechanics.equilibrium import Chain, Loading, solve_path
from tubenet_cli.mechanics.network_load import seam_springs
from tubenet_cli.network.predict import SeamState, predict_network
from tubenet_cli.notices import describe

ROOT = Path(__file__).resolve().parents[2]


def _curled(n=10, **kw):
    tubes = make_tubes([12 * MM] * n, patch_faces=["verso"], patch_b=10e-3)
    return make_design(tubes=tubes, **kw)


@pytest.mark.parametrize("case", ["pull", "cantilever"])
def test_span_at_zero_force_is_predicts_end_to_end(case):
    design = _curled()
    for pressure in (5e3, 30e3):
        chain = predict_network(design, [pressure]).states[0].chain
        result = load_network(design, pressure, case, [0.0, 0.05])
        assert result.rows[0].span == pytest.approx(chain.end_to_end, rel=1e-12)
        assert result.rows[0].extension == 0.0
        assert result.rows[0].seam_turns == pytest.approx(chain.turns, abs=1e-12)
        assert result.rows[0].work == 0.0


def test_rows_in_the_order_given_and_pull_extends_monotonically():
    design = _curled()
    forces = [0.3, 0.0, 1.0, 0.1]
    result = load_network(design, 20e3, "pull", forces)
    assert [r.force for r in result.rows] == forces
    by_force = sorted(result.rows, key=lambda r: r.force)
    assert all(b.span > a.span for a, b in zip(by_force[:-1], by_force[1:], strict=True))
    assert all(r.span <= result.arc_length for r in result.rows)
    # the linear stiffness is the slope at F -> 0
    (small,) = load_network(design, 20e3, "pull", [1e-6]).rows
    assert small.extension / 1e-6 == pytest.approx(1.0 / result.linear_stiffness, rel=1e-4)
    assert span_under_load(design, 20e3, "pull", 1.0) == pytest.approx(result.rows[2].span)


def test_b_eff_at_low_pressure_and_large_ratio_is_b_plus_plus_b_minus():
    """Supp. F: at low P* and r = 800 the traction test gives B_eff close to B+ + B-."""
    tubes = make_tubes([12 * MM] * 20, patch_faces=["verso"], patch_b=0.8)
    design = make_design(tubes=tubes)
    result = load_network(design, 5e3, "pull", [0.0])
    tube = design.network.tubes[0]
    assert tube.p_star(5e3) < 0.1
    assert result.b_eff == pytest.approx(result.b_eff_seams, rel=5e-3)
    assert result.b_eff / (tube.b_plus + tube.b_minus) == pytest.approx(1.0, abs=0.1)


def test_stroke_force_reaches_the_fraction():
    design = _curled()
    result = load_network(design, 60e3, "pull", [0.0], stroke_fraction=0.85)
    assert result.stroke_force is not None and result.stroke_force > 0
    (row,) = load_network(design, 60e3, "pull", [result.stroke_force]).rows
    assert row.span == pytest.approx(0.85 * result.flat_length, rel=1e-9)
    beyond = load_network(design, 60e3, "pull", [0.0], stroke_fraction=0.99)
    assert beyond.stroke_force is None and any("beyond" in describe(n) for n in beyond.notes)
    already = load_network(design, 60e3, "pull", [0.0], stroke_fraction=0.3)
    assert already.stroke_force == 0.0


def test_self_weight_needs_areal_densities_and_sags():
    design = _curled()
    with pytest.raises(LoadError, match="sheets.recto"):
        load_network(design, 20e3, "cantilever", [0.0], self_weight=True)
    heavy = replace(NYLON_160, areal_density=0.185)
    tubes = make_tubes(
        [12 * MM] * 10,
        recto=heavy,
        verso=heavy,
        patch_faces=["verso"],
        patch_b=10e-3,
        patch_material=replace(PET_100, areal_density=0.139),
    )
    weighed = replace(
        design, recto=heavy, verso=heavy, network=replace(design.network, tubes=tubes)
    )
    bare = load_network(weighed, 20e3, "cantilever", [0.0])
    sag = load_network(weighed, 20e3, "cantilever", [0.0], self_weight=True)
    expected = 0.15 * sum(12 * MM * 2 * 0.185 + (12 - 3) * MM * 0.139 for _ in range(10))
    assert sag.mass == pytest.approx(expected, rel=1e-12)
    assert sag.rows[0].tip[1] < bare.rows[0].tip[1]  # gravity -y pulls the tip down
    assert [n.code for n in sag.notes] == ["self-weight"] and sag.notes[0].value == sag.mass


def test_touching_seam_uses_the_contact_stiffness_and_opening_angle():
    # issue 9 (rod model with contact): a touching seam now has K_contact and an opening
    # turn, so the piecewise "contact" spring is used (before, K_eff and a note)
    design = load_design(ROOT / "designs" / "grab-release.yaml")  # touches from 64.7 kPa
    state = predict_network(design, [200e3]).states[0]
    assert any(s.in_contact for s in state.seams)
    result = load_network(design, 200e3, "cantilever", [0.1])
    assert not any("no opening angle" in describe(n) for n in result.notes)
    touching = {x.seam for x in state.seams if x.in_contact}
    assert {s.model for s in result.seams if s.seam in touching} == {"contact"}
    used = [x.stiffness * design.network.length for x in state.seams]
    chain, _, _, _ = network_load.network_chain(design, 200e3)
    assert chain.springs.k_contact == pytest.approx(used)  # K_contact before opening
    assert all(x.stiffness > x.stiffness_free for x in state.seams if x.in_contact)
    assert result.rows[0].opened_seams == ()


def test_synthetic_contact_seam_state_opens_at_its_opening_turn():
    """A two-chord chain whose seam touches (SeamState as the contact model fills it)."""
    seam = SeamState(
        seam=1,
        turn=0.7,
        curvature=0.0,
        in_contact=True,
        stiffness=0.4,  # N*m/rad per m, with contact
        stiffness_free=0.1,
        opening_turn=0.12,
    )
    springs, infos, k_eff_only = seam_springs([seam], 0.1)
    assert infos[0].model == "contact" and k_eff_only == []
    a = b = 0.012
    chain = Chain(np.array([a, b]), springs)
    tau_open = 0.7 - 0.12
    r = math.sqrt(a * a + b * b + 2 * a * b * math.cos(tau_open))
    f_open = 0.4 * 0.1 * 0.12 * r / (a * b * math.sin(tau_open))  # closed form, two chords
    before, at, after = solve_path(chain, Loading("pull"), [0.99 * f_open, f_open, 1.01 * f_open])
    assert not springs.opened(before.turns).any() and springs.opened(after.turns).all()
    assert at.turns[0] == pytest.approx(tau_open, abs=1e-9)
    # without an opening turn the touching seam falls back on K_eff
    springs, infos, k_eff_only = seam_springs([replace(seam, opening_turn=None)], 0.1)
    assert infos[0].model == "contact-k-eff" and k_eff_only == [1]
    assert springs.k_contact[0] == pytest.approx(0.1 * 0.1)


def test_shipped_lifter_and_finger():
    lifter = load_design(ROOT / "designs" / "alternating-lifter.yaml")
    result = load_network(lifter, 50e3, "pull", [9.80665], self_weight=True, gravity=0.0)
    assert result.rows[0].stroke > 0  # it still lifts 1 kg
    finger = load_design(ROOT / "designs" / "finger.yaml")
    assert finger.network.tubes[0].patch.material.areal_density == pytest.approx(0.174)
    res = load_network(finger, 40e3, "cantilever", [0.0, 0.2], direction=math.pi / 2)
    assert res.rows[1].tip[1] > res.rows[0].tip[1]
    assert np.isfinite(res.linear_stiffness)


def test_cantilever_linear_stiffness_is_the_slope_of_the_tip_displacement_along_the_force():
    design = _curled()
    result = load_network(design, 20e3, "cantilever", [0.0], direction=-1.0)
    (row,) = load_network(design, 20e3, "cantilever", [1e-6], direction=-1.0).rows
    assert row.displacement / 1e-6 == pytest.approx(1.0 / result.linear_stiffness, rel=1e-4)
    dx, dy = row.tip[0] - result.rows[0].tip[0], row.tip[1] - result.rows[0].tip[1]
    assert row.displacement == pytest.approx(dx * math.cos(-1.0) + dy * math.sin(-1.0), rel=1e-9)


def test_a_single_tube_cannot_be_loaded():
    design = make_design(tubes=make_tubes([12 * MM], patch_faces=["verso"], patch_b=10e-3))
    with pytest.raises(LoadError, match="single tube"):
        load_network(design, 20e3, "cantilever", [1.0])

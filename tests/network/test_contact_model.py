"""predict with the rod model with contact (issue 9): junctions, W_eff, stiffness, opening."""

from __future__ import annotations

import math

import pytest

from tests.network.test_predict import B_PLUS, W, p_of, r10_design
from tubenet_cli.network.contact_model import junction_contacts
from tubenet_cli.network.neighbour_contact import SeamContact, _pair
from tubenet_cli.network.predict import predict_network
from tubenet_cli.physics import contact_onset, cross_section
from tubenet_cli.physics.contact.curve import contact_section


def test_junctions_after_contact_come_from_the_contact_solution():
    design = r10_design(n=4)
    e = design.network.seam_width / W
    onset = contact_onset(10.0, e)
    before, after = p_of(0.9 * onset.p_star), p_of(1000.0)
    states = predict_network(design, [before, after], direct=True).states
    free = cross_section(1000.0, 10.0)
    sec = contact_section(1000.0, 10.0, e)
    assert sec.in_contact and sec.phi < free.phi
    mid = states[1].tubes[1]  # in contact on both sides
    assert mid.phi_top == pytest.approx(sec.phi) and mid.phi_bottom == pytest.approx(sec.phi)
    assert mid.w_eff_used == pytest.approx(sec.w_eff * W)
    assert mid.h_eff_used == pytest.approx(sec.h_eff * W)
    assert mid.w_eff == pytest.approx(free.w_eff * W)  # single-tube value kept
    end = states[1].tubes[0]  # one side touches, the outer side is free
    assert end.w_eff_used == pytest.approx(0.5 * (sec.w_eff + free.w_eff) * W)
    seam = states[1].seams[1]
    k = B_PLUS / W
    assert seam.stiffness == pytest.approx(sec.stiffness * k / 2)
    assert seam.stiffness_free == pytest.approx(free.stiffness * k / 2)
    assert seam.stiffness > seam.stiffness_free
    assert seam.opening_turn == pytest.approx(2 * sec.opening_angle)
    assert abs(seam.turn) == pytest.approx(2 * sec.phi)
    # before contact nothing changes, and no opening turn
    tube = states[0].tubes[1]
    assert tube.phi_top == tube.phi and states[0].seams[1].opening_turn is None
    assert states[0].seams[1].stiffness == states[0].seams[1].stiffness_free
    # the reduced model is still there for comparison
    reduced = predict_network(design, [after], contact_model="reduced").states[0]
    assert reduced.tubes[1].phi_top != pytest.approx(sec.phi, abs=1e-2)
    assert reduced.seams[1].stiffness == reduced.seams[1].stiffness_free


def test_differing_neighbour_path_on_identical_tubes():
    """The path of differing neighbours (the pair solver, started from the pair search)."""
    design = r10_design(n=2)
    tube, seam = design.network.tubes[0], design.network.seam_width
    found = _pair(tube, tube, seam, True)
    phis, stars = found.phis, found.p_stars
    contact = SeamContact(1, found.pressure, *phis, *stars, "pair", found.searched_up_to)
    p_stars = (350.0, 1000.0, 3000.0)
    pressures = tuple(map(p_of, p_stars))
    found = junction_contacts(design.network.tubes, seam, (contact,), pressures, direct=True)
    for p_star in p_stars:
        exact = contact_section(p_star, 10.0, seam / W, opening=False)
        approx = found[(1, 0, p_of(p_star))]
        # measured 1e-12 rad (the former per-tube approximation: 4.8e-7, the pair
        # search's onset precision; the pair solver finds the onset itself)
        assert approx.phi == pytest.approx(exact.phi, abs=1e-9)
        assert approx.w_eff == pytest.approx(exact.w_eff, abs=1e-9)


def test_unknown_contact_model_is_refused():
    with pytest.raises(ValueError, match="contact_model"):
        predict_network(r10_design(n=2), [1e3], contact_model="fem")


def test_predict_cli_contact_model_option():
    import json
    from pathlib import Path

    from click.testing import CliRunner

    from tubenet_cli.cli import main

    path = str(Path(__file__).resolve().parents[2] / "designs" / "grab-release.yaml")

    def run(*extra, pressure="200kPa"):
        res = CliRunner().invoke(main, ["predict", path, "-p", pressure, "--json", *extra])
        assert res.exit_code == 0, res.output
        return json.loads(res.stdout)["pressures"][0]

    rod, reduced = run(), run("--contact-model", "reduced")
    assert rod["network"]["seams_in_contact"] == reduced["network"]["seams_in_contact"] == 7
    seam_rod, seam_red = rod["seams"][3], reduced["seams"][3]
    assert seam_rod["k_seam_nm_per_rad_m"] > seam_rod["k_seam_free_nm_per_rad_m"]
    assert seam_red["k_seam_nm_per_rad_m"] == seam_red["k_seam_free_nm_per_rad_m"]
    assert seam_rod["opening_turn_deg"] > 0 and seam_red["opening_turn_deg"] is None
    # both models release: less curl at 200 kPa than just before first contact (129.4 kPa)
    before = run(pressure="125kPa")
    assert before["network"]["seams_in_contact"] == 0
    # (the junction angle at the seams: the network itself is rolled up at both pressures,
    # its mean curvature set by self-contact as much as by the junctions)
    assert before["self_contact"]["rolled"] and rod["self_contact"]["rolled"]
    for after in (rod, reduced):
        assert after["tubes"][3]["phi_used_deg"] < before["tubes"][3]["phi_used_deg"]
    res = CliRunner().invoke(main, ["predict", path, "--contact-model", "fem"])
    assert res.exit_code == 2 and "fem" in res.output


def test_default_reads_the_contact_table_and_agrees_with_direct_solves():
    from tubenet_cli.network import contact_model

    contact_model._SOLVED.clear()  # solutions of earlier tests would be reused
    design = r10_design(n=4)
    pressures = [p_of(400.0), p_of(1000.0), p_of(5000.0)]
    table = predict_network(design, pressures).states
    direct = predict_network(design, pressures, direct=True).states
    for t, d in zip(table, direct, strict=True):
        for a, b in zip(t.tubes, d.tubes, strict=True):
            assert a.phi_top == pytest.approx(b.phi_top, abs=1e-5)
            assert a.phi_bottom == pytest.approx(b.phi_bottom, abs=1e-5)
            assert a.w_eff_used == pytest.approx(b.w_eff_used, rel=1e-5)
        for a, b in zip(t.seams, d.seams, strict=True):
            assert a.stiffness == pytest.approx(b.stiffness, rel=1e-3)
            # opening angle: phi (contact table) - phi_open (opening table) against both solved
            assert (a.opening_turn is None) == (b.opening_turn is None)
            if a.opening_turn is not None:
                assert a.opening_turn == pytest.approx(b.opening_turn, abs=1e-5)
                assert a.opening_turn != b.opening_turn  # it did come from the tables
    mid = table[1].tubes[1]
    assert mid.phi_top != direct[1].tubes[1].phi_top  # it did come from the table


def test_contact_solutions_are_solved_once_per_p_star_r_and_seam(monkeypatch):
    from tubenet_cli.network import contact_model
    from tubenet_cli.physics.contact import curve as cs

    solved, read = [], []
    real, tabled = cs.contact_curve, contact_model._tabled

    def counting(p_stars, ratio, seam_ratio=0.0, **kw):
        solved.append(tuple(p_stars))
        return real(p_stars, ratio, seam_ratio, **kw)

    def reading(answers, ratio, seam_ratio):
        read.append(tuple(k for k, _ in answers))
        return tabled(answers, ratio, seam_ratio)

    monkeypatch.setattr(cs, "contact_curve", counting)
    monkeypatch.setattr(contact_model, "_tabled", reading)
    monkeypatch.setattr(contact_model, "_SOLVED", {})
    monkeypatch.setattr(contact_model, "_OPENING", {})
    design = r10_design(n=4)  # 3 identical seams: one tube type
    predict_network(design, [p_of(1000.0), p_of(3000.0)])
    # the tables answered both points once (the opening angles too: nothing solved)
    assert sum(len(points) for points in read) == 2
    assert solved == []
    assert len(contact_model._OPENING) == 2
    read.clear()
    predict_network(design, [p_of(3000.0)])  # same run: nothing read or solved again
    assert read == [] and solved == []


def test_the_table_sections_are_contact_curves_fields():
    """A junction reads of a tabulated point what ``contact_curve(..., table=True)`` gives
    (on the branch and before the onset), to the bit."""
    from tubenet_cli.network import contact_model
    from tubenet_cli.physics.contact import tabled
    from tubenet_cli.physics.contact.curve import contact_curve

    ratio, seam_ratio = 10.0, 0.05
    onset = math.exp(tabled.log_onset(ratio, seam_ratio))
    stars = [onset * f for f in (0.5, 0.99, 1.01, 1.5, 4.0, 30.0)]
    answers = list(zip(stars, tabled.branches(stars, ratio, seam_ratio), strict=True))
    mine = contact_model._tabled(answers, ratio, seam_ratio)
    theirs = contact_curve(stars, ratio, seam_ratio, opening=False, table=True)
    assert [sec.in_contact for _, sec in mine] == [False, False, True, True, True, True]
    for (k, sec), ref in zip(mine, theirs, strict=True):
        assert k == ref.p_star
        for name in ("in_contact", "phi", "w_eff", "h_eff", "stiffness", "opening_angle"):
            assert repr(getattr(sec, name)) == repr(getattr(ref, name))


def test_opening_angles_outside_the_opening_table_come_from_one_branch(monkeypatch):
    from tubenet_cli.network import contact_model
    from tubenet_cli.physics.contact import curve as cs
    from tubenet_cli.physics.tables import opening_table

    calls = []
    real = cs.opening_angles

    def counting(p_stars, ratio, seam_ratio, phi):
        calls.append(tuple(p_stars))
        return real(p_stars, ratio, seam_ratio, phi)

    monkeypatch.setattr(cs, "opening_angles", counting)
    monkeypatch.setattr(opening_table, "query", lambda *a: None)  # the table answers nothing
    monkeypatch.setattr(opening_table, "query_many", lambda p_stars, *a: [None] * len(p_stars))
    monkeypatch.setattr(contact_model, "_SOLVED", {})
    monkeypatch.setattr(contact_model, "_OPENING", {})
    design = r10_design(n=4)
    states = predict_network(design, [p_of(1000.0), p_of(3000.0)]).states
    assert [sorted(c) for c in calls] == [pytest.approx([1000.0, 3000.0])]  # one branch
    assert all(s.opening_turn is not None and s.opening_turn > 0 for s in states[0].seams)

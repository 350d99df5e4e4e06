"""The rolled shape past a full turn: independent free-body balance, gaps, complementarity, limits.

The checks do not use the solver's equations: closest points are found again
with shapely, and each seam's spring moment is compared with the moment of the
contact forces on the part of the chain beyond it (``self_contact_check``).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from tubenet_cli.design import load_design
from tubenet_cli.mechanics import self_contact
from tubenet_cli.mechanics.chain_model import seam_springs
from tubenet_cli.mechanics.roll_up import capsule_radii, roll_up, rolled_state
from tubenet_cli.mechanics.self_contact import _roll, solve_rolled, vertices_of
from tubenet_cli.mechanics.self_contact_check import capsule_gaps, complementarity, seam_balance
from tubenet_cli.mechanics.springs import SeamSprings
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.rolled import TubeContact

DESIGNS = Path(__file__).resolve().parents[2] / "designs"


@pytest.fixture(scope="module")
def paper():
    design = load_design(DESIGNS / "paper-12-tubes.yaml")
    prediction = predict_network(design, [5e3, 30e3, 50e3])
    return design, prediction, roll_up(prediction, design)


def _moments(design, state):
    springs = seam_springs(state.seams, design.network.length)[0]
    return springs.moment(np.asarray(state.chain.turns)) / design.network.length


@pytest.mark.parametrize("k", [1, 2])
def test_every_seam_balances_the_contact_forces_beyond_it(paper, k):
    design, before, after = paper
    state = after.states[k]
    sc = state.self_contact
    assert sc.rolled and sc.contacts
    moments = _moments(design, dataclasses.replace(state, seams=before.states[k].seams))
    residual = seam_balance(
        state.chain.vertices, moments - np.asarray(sc.seam_reactions), sc.contacts
    )
    assert np.max(np.abs(moments)) > 1e-3  # the springs do carry moments, N*m/m
    assert np.max(np.abs(residual)) < 1e-8 * np.max(np.abs(moments))
    assert sc.balance_residual == pytest.approx(np.max(np.abs(residual)), abs=1e-12)


@pytest.mark.parametrize("k", [1, 2])
def test_no_tube_passes_through_another_and_forces_only_where_closed(paper, k):
    design, _, after = paper
    state = after.states[k]
    sc = state.self_contact
    gaps = capsule_gaps(state.chain.vertices, sc.radii)
    assert min(gaps.values()) > -1e-12  # m
    assert all(c.force > 0 for c in sc.contacts)
    assert all(abs(gaps[(c.tube_a, c.tube_b)]) < 1e-12 for c in sc.contacts)
    assert complementarity(state.chain.vertices, sc.radii, sc.contacts) < 1e-12
    # before rolling, the same capsules overlapped (the chain passed through itself)
    assert min(capsule_gaps(sc.unrolled.vertices, sc.radii).values()) < -1e-3


def test_the_balance_check_sees_a_wrong_force(paper):
    design, before, after = paper
    state = after.states[1]
    sc = state.self_contact
    moments = _moments(design, dataclasses.replace(state, seams=before.states[1].seams))
    first = sc.contacts[0]
    wrong = (dataclasses.replace(first, force=first.force * 1.01), *sc.contacts[1:])
    moments = moments - np.asarray(sc.seam_reactions)
    assert np.max(np.abs(seam_balance(state.chain.vertices, moments, sc.contacts))) < 1e-12
    assert np.max(np.abs(seam_balance(state.chain.vertices, moments, wrong))) > 1e-4


def test_a_network_that_does_not_close_is_unchanged(paper):
    _, before, after = paper
    state, original = after.states[0], before.states[0]
    assert not original.chain.closed
    assert not state.self_contact.rolled and state.self_contact.contacts == ()
    assert np.array_equal(state.chain.vertices, original.chain.vertices)
    assert state.warnings == original.warnings


def test_the_spiral_has_its_outer_turn_outside_its_inner_one(paper):
    _, _, after = paper
    for state in after.states[1:]:
        vertices = state.chain.vertices
        centre = vertices.mean(axis=0)
        for c in state.self_contact.contacts:  # the last tube goes inside
            assert np.linalg.norm(c.point_b - centre) < np.linalg.norm(c.point_a - centre)
        radius = np.linalg.norm(vertices - centre, axis=1)
        assert radius[-1] < radius[0]  # the inside end is nearer the axis


def test_the_end_tube_is_in_contact_and_the_notice_says_it_rolls_up(paper):
    _, _, after = paper
    state = after.states[1]
    assert any(11 in (c.tube_a, c.tube_b) for c in state.self_contact.contacts)
    (closes,) = [n for n in state.warnings if n.code == "network-closes"]
    assert closes.tubes == (11,)
    assert 10e3 < closes.threshold < 17.8e3  # thick tubes touch before the chain closes
    first = predict_network(paper[0], [closes.threshold * (1 + 1e-3)]).states[0]
    assert rolled_state(paper[0], first).self_contact.rolled
    below = predict_network(paper[0], [closes.threshold * (1 - 1e-3)]).states[0]
    assert not rolled_state(paper[0], below).self_contact.rolled


def test_capsules_hold_the_drawn_outlines(paper):
    from tubenet_cli.network.plot import tube_sheets

    design, before, _ = paper
    state = before.states[1]
    radii = capsule_radii(design, state)
    for tube, ts, r in zip(design.network.tubes, state.tubes, radii, strict=True):
        h = max(np.max(np.abs(sheet[:, 1])) for sheet in tube_sheets(tube, ts))
        assert r >= h and r == pytest.approx(0.5 * ts.h_eff, rel=0.2)


def _uniform(n=12, turn=-0.8, radius=0.12):
    chords = np.ones(n)
    springs = SeamSprings.linear(np.full(n - 1, turn), 1.0)
    return chords, springs, np.full(n, radius)


def test_mirror_images_have_the_same_energy():
    chords, springs, radii = _uniform()
    none = np.full(len(chords) - 1, np.nan)
    last, first = (_roll(chords, springs, radii, side, none) for side in ("last", "first"))
    assert last.energy == pytest.approx(first.energy, rel=1e-8)
    assert np.allclose(last.turns, first.turns[::-1], atol=1e-6)


def test_the_rolled_state_does_not_depend_on_the_continuation_step(monkeypatch):
    chords, springs, radii = _uniform()
    coarse = solve_rolled(chords, springs, radii)
    monkeypatch.setattr(self_contact, "STEP", self_contact.STEP / 3)
    fine = solve_rolled(chords, springs, radii)
    assert np.allclose(coarse.turns, fine.turns, atol=1e-7)
    assert np.allclose(coarse.forces, fine.forces, rtol=1e-6)


def test_a_synthetic_chain_balances_and_touches_nowhere_else():
    chords, springs, radii = _uniform()
    rolled = solve_rolled(chords, springs, radii)
    contacts = [
        TubeContact(min(o, j), max(o, j), f, np.zeros(2), np.zeros(2), 0.0, m)
        for (m, j, o), f in zip(rolled.witnesses, rolled.forces, strict=True)
    ]
    vertices = vertices_of(chords, rolled.turns)
    moments = springs.moment(rolled.turns)
    assert np.max(np.abs(seam_balance(vertices, moments, contacts))) < 1e-9
    gaps = capsule_gaps(vertices, radii)
    assert min(gaps.values()) > -1e-12 and complementarity(vertices, radii, contacts) < 1e-12
    # thinner capsules roll tighter: the energy falls with the radius
    thinner = solve_rolled(chords, springs, radii / 2)
    assert thinner.energy < rolled.energy


def test_the_quick_bound_holds_the_capsules(paper):
    design, before, _ = paper
    for state in before.states:
        widths = np.asarray([t.width for t in design.network.tubes])
        own = np.asarray([t.w_eff for t in state.tubes])
        used = np.asarray([t.w_eff_used for t in state.tubes])
        bound = 0.5 * np.sqrt(widths**2 - own**2) + 0.5 * np.abs(own - used)
        assert np.all(capsule_radii(design, state) <= bound)


@pytest.mark.parametrize("name", ["grab-release", "gripper", "patch-ratio-50"])
def test_neighbours_hold_a_seam_only_at_its_limit_and_only_against_closing(name):
    design = load_design(DESIGNS / f"{name}.yaml")
    before = predict_network(design)
    after = roll_up(before, design, first=False)
    held = 0
    for old, state in zip(before.states, after.states, strict=True):
        sc = state.self_contact
        if not sc.rolled:
            continue
        reactions, limits = np.asarray(sc.seam_reactions), np.asarray(sc.closing_limits)
        turns = np.asarray(state.chain.turns)
        closing = -np.sign(limits) * (turns - limits)  # >= 0: not past the limit
        assert np.nanmin(closing, initial=np.inf) > -1e-9
        at = reactions != 0
        held += int(at.sum())
        assert np.all(np.abs(turns[at] - limits[at]) < 1e-9)  # only where held
        assert np.all(reactions[at] * np.sign(limits[at]) < 0)  # resisting further closing
        moments = _moments(design, dataclasses.replace(state, seams=old.seams))
        residual = seam_balance(state.chain.vertices, moments - reactions, sc.contacts)
        assert np.max(np.abs(residual)) < 1e-9 * np.max(np.abs(moments))
    assert held > 0  # the case is exercised


def test_the_closes_notice_states_what_happens():
    from tubenet_cli.notices import CLOSED, Notice, describe

    rolled = describe(Notice(CLOSED, tubes=(11,), threshold=14.78e3))
    assert rolled.startswith("the network curls past a full turn and rolls up from 14.78 kPa")
    assert "tube 11" in rolled and "not reached" not in rolled
    plain = describe(Notice(CLOSED))  # predict_network alone: no rolled shape computed
    assert "rolls up" in plain and "not reached" not in plain

"""``row_text.row_text``'s fast path and its caches: a template per row shape
(``_ROWS``, keyed by everything of the row's text that is not one of its numbers) and a
table of the texts of a row's distinct numbers (``_number_texts``). Whatever changes in a
keyed field must change the text, as ``json.dumps`` of ``pressure_row`` has it."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from tests.network.test_row_text import STATES, _reference
from tubenet_cli.network import row_text as report
from tubenet_cli.network.row_numbers import negative_zero
from tubenet_cli.notices import CLOSED, CONTACT, Notice


def _rolled():
    return next(s for s in STATES if s.self_contact is not None and s.self_contact.contacts)


def _open():
    return next(
        s
        for s in STATES
        if s.self_contact is not None and not s.self_contact.rolled and len(s.tubes) >= 4
    )


def _tube(state, i, **changes):
    tubes = list(state.tubes)
    tubes[i] = dataclasses.replace(tubes[i], **changes)
    return dataclasses.replace(state, tubes=tuple(tubes))


def _seam(state, i, **changes):
    seams = list(state.seams)
    seams[i] = dataclasses.replace(seams[i], **changes)
    return dataclasses.replace(state, seams=tuple(seams))


def _self_contact(state, **changes):
    return dataclasses.replace(
        state, self_contact=dataclasses.replace(state.self_contact, **changes)
    )


def _contact(state, **changes):
    sc = state.self_contact
    contacts = (dataclasses.replace(sc.contacts[0], **changes), *sc.contacts[1:])
    return _self_contact(state, contacts=contacts)


def test_every_ordinary_state_takes_the_fast_path():
    for state in STATES:
        text = report._fast_row(state)
        assert text is not None
        assert text == _reference(state)


def _flat(state):
    chain = dataclasses.replace(state.chain, mean_curvature=0.0)  # radius inf: null
    return dataclasses.replace(state, chain=chain)


def _keyed_changes():
    """(name, base state, changed state): one change of each field of a row's shape."""
    base, rolled = _open(), _rolled()
    seam_open = next(s for s in STATES if any(m.opening_turn is not None for m in s.seams))
    k = next(i for i, m in enumerate(seam_open.seams) if m.opening_turn is not None)
    helix = next(s for s in STATES if s.helices)
    name, figures = helix.helices[0]
    fewer = base.chain.vertices[:-1]
    warned = next(s for s in STATES if s.warnings)
    return [
        ("tube index", base, _tube(base, 1, index=7)),
        ("tube index, a bool", base, _tube(base, 1, index=True)),
        ("zone", base, _tube(base, 2, zone='arm "2", 100%s')),
        ("curl", base, _tube(base, 0, curl=-base.tubes[0].curl or 1)),
        ("regime", base, _tube(base, 3, regime="string-string%")),
        ("seam number", base, _seam(base, 0, seam=9)),
        ("in contact", base, _seam(base, 1, in_contact=not base.seams[1].in_contact)),
        ("opening turn given", base, _seam(base, 0, opening_turn=0.25)),
        ("opening turn none", seam_open, _seam(seam_open, k, opening_turn=None)),
        ("closes", base, dataclasses.replace(base, chain=dataclasses.replace(base.chain, closed=True))),
        ("radius null", base, _flat(base)),
        ("centre line points", base, dataclasses.replace(base, chain=dataclasses.replace(base.chain, vertices=fewer))),
        ("helix name", helix, dataclasses.replace(helix, helices=(("arm%d", figures),))),
        ("no helix", helix, dataclasses.replace(helix, helices=())),
        ("a notice more", base, dataclasses.replace(base, warnings=(*base.warnings, Notice(CLOSED, tubes=(1,), threshold=1e5)))),
        ("a notice's number", warned, dataclasses.replace(warned, warnings=(dataclasses.replace(warned.warnings[0], threshold=123.5),) + warned.warnings[1:])),
        ("a notice less", warned, dataclasses.replace(warned, warnings=warned.warnings[1:])),
        ("a notice with %", base, dataclasses.replace(base, warnings=(Notice("odd-100%s", seams=(1,)),))),
        ("another notice", base, dataclasses.replace(base, warnings=(Notice(CONTACT, seams=(1,), threshold=2e4),))),
        ("no self-contact", base, dataclasses.replace(base, self_contact=None)),
        ("rolled", base, _self_contact(base, rolled=True)),
        ("first self-contact", base, _self_contact(base, first_pressure=5e4)),
        ("first self-contact none", rolled, _self_contact(rolled, first_pressure=None)),
        ("contact tube a", rolled, _contact(rolled, tube_a=1)),
        ("contact tube b", rolled, _contact(rolled, tube_b=2)),
        ("contact seam", rolled, _contact(rolled, seam=2)),
        ("contact point", rolled, _contact(rolled, point_a=np.array([1e-3, 2e-3, 3e-3]))),
        ("no contact", rolled, _self_contact(rolled, contacts=())),
        ("radii", base, _self_contact(base, radii=base.self_contact.radii[:-1])),
        ("moments", base, _self_contact(base, seam_reactions=(0.5,) * len(base.seams))),
        ("unrolled points", base, _self_contact(base, unrolled=dataclasses.replace(base.chain, vertices=fewer))),
    ]  # fmt: skip


CHANGES = _keyed_changes()


@pytest.mark.parametrize("name, base, changed", CHANGES, ids=[c[0] for c in CHANGES])
def test_a_change_of_a_keyed_field_changes_the_text(name, base, changed):
    before = report.row_text(base)  # its shape's template made first
    assert before == _reference(base)
    after = report.row_text(changed)
    assert after == _reference(changed)
    assert after != before
    assert report.row_text(base) == before  # and the base's template still its own
    assert report._fast_row(changed) is not None  # by the fast path, not around it


def test_each_number_is_its_own_among_equal_ones():
    base = _open()
    k = base.tubes[1].stiffness
    assert base.tubes[2].stiffness == k  # equal numbers: one entry of the table ...
    changed = _tube(base, 2, stiffness=k * 1.5)  # ... one of them changed: its text only
    assert report.row_text(changed) == _reference(changed)
    assert report.row_text(changed).count(repr(k * 1.5)) == 2  # both of tube 2's keys
    assert report.row_text(changed) != report.row_text(base)


def test_negative_and_positive_zero_in_one_row():
    base = _open()
    state = _self_contact(base, balance_residual=-0.0)  # the centre line starts at 0.0
    assert '"balance_residual_n_m_per_m": -0.0' in _reference(state)
    assert report._fast_row(state) == _reference(state)
    only = _tube(base, 0, kappa0=-0.0, curl=1)  # -0.0 and abs(-0.0) = 0.0
    assert report._fast_row(only) == _reference(only)


def test_negative_zero_is_found_only_where_a_number_starts():
    assert negative_zero([1.0, -0.0])
    assert negative_zero([-0.0])
    assert not negative_zero([0.0, 4.465111694749908])  # its bytes, misaligned
    assert not negative_zero([0.0, 1.0])


@pytest.mark.parametrize(
    "first, second", [(4, 4.0), (4.0, 4), (np.float64(4.0), 4.0), (4.0, np.float64(4.0))]
)
def test_equal_numbers_of_other_types_have_the_texts_of_their_slots(first, second):
    state = _tube(_tube(_open(), 0, p_star=first), 1, p_star=second)
    text = report.row_text(state)
    assert text == _reference(state)
    assert text.count('"p_star": 4.0,') == 2
    if type(first) is float:  # the table's entry a float: the fast path
        assert report._fast_row(state) == text


def test_odd_numbers_leave_the_fast_path():
    base = _open()
    for state in (
        _tube(base, 0, p_star=np.float64(3.25)),  # a numpy scalar equal to no float
        _tube(base, 0, w_eff=math.nan),
        _tube(base, 0, h_eff=1e306),  # x 1e3 overflows: Infinity
        _seam(base, 0, stiffness=math.inf),
        _tube(base, 0, p_star=None),
    ):
        assert report._fast_row(state) is None
        assert report.row_text(state) == _reference(state)


def test_the_templates_are_bounded(monkeypatch):
    monkeypatch.setattr(report, "_ROWS", report._Templates())
    monkeypatch.setattr(report, "_LIMIT", 2)
    states = [_tube(_open(), 1, zone=f"zone {k}") for k in range(5)]
    for state in states:
        assert report.row_text(state) == _reference(state)
        assert len(report._ROWS.made) <= 2
    for state in states:  # made again once forgotten
        assert report.row_text(state) == _reference(state)


def test_the_templates_are_bounded_in_size(monkeypatch):
    states = [_tube(_open(), 1, zone=f"zone {k}") for k in range(6)]
    monkeypatch.setattr(report, "_ROWS", report._Templates())
    report.row_text(states[0])
    one = report._ROWS.size  # a shape's template and key
    monkeypatch.setattr(report, "_ROWS", report._Templates())
    monkeypatch.setattr(report, "_BUDGET", int(2.5 * one))  # room for two
    for k, state in enumerate(states):
        assert report.row_text(state) == _reference(state)
        assert report._ROWS.size <= report._BUDGET
        assert len(report._ROWS.made) == 1 + k % 2  # two, then all forgotten


def test_a_notice_s_text_is_its_own_whatever_notices_came_before():
    """The notices' texts are found by identity first: a notice made where a forgotten
    one lived (the same ``id``) still has its own text."""
    for k in range(50):
        notice = Notice(CLOSED, tubes=(1,), threshold=1e5 + k)
        text = report._notice_text(notice)
        assert str(1e5 + k) in text
        assert report._notice_text(notice) is text
        del notice

"""junction_contacts: which seams and pressures get a contact junction, and from where.

References: the shipped contact and opening tables read back directly
(``contact_table.query``, ``opening_table.query``), the free cross-section at the
contact onset (the contact solution starts from the free one: continuity), and the
"solved once per run" rule of ``contact_model._curve`` (calls counted).
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from tests.network.test_predict import W, p_of, r10_design
from tubenet_cli.network.contact_model import junction_contacts
from tubenet_cli.network.neighbour_contact import seam_contacts
from tubenet_cli.physics import cross_section
from tubenet_cli.physics.contact import tabled
from tubenet_cli.physics.tables import opening_table


@pytest.fixture
def fresh(monkeypatch):
    """Empty per-run caches of the contact model (solutions of earlier tests not reused)."""
    from tubenet_cli.network import contact_model

    monkeypatch.setattr(contact_model, "_SOLVED", {})
    monkeypatch.setattr(contact_model, "_OPENING", {})
    return monkeypatch


def _network(n):
    design = r10_design(n=n)
    tubes, seam = design.network.tubes, design.network.seam_width
    return tubes, seam, seam_contacts(tubes, seam)


def test_by_default_the_tables_answer_with_opening_angles(fresh):
    tubes, seam, contacts = _network(3)
    e = seam / W
    p_stars = (3000.0, 5000.0)  # inside both tables
    found = junction_contacts(tubes, seam, contacts, tuple(map(p_of, p_stars)))
    assert len(found) == 2 * 2 * 2  # 2 seams x 2 tubes x 2 pressures
    for p_star in p_stars:
        phi = tabled.branch(p_star, 10.0, e)["phi"]
        phi_open = tabled.opening(p_star, 10.0, e)["phi_open"]
        for k, i in ((1, 0), (1, 1), (2, 1), (2, 2)):
            j = found[(k, i, p_of(p_star))]
            assert j.in_contact
            assert j.phi == pytest.approx(phi, rel=1e-12)  # the table, not a direct solve
            assert j.opening_angle == pytest.approx(phi - phi_open, rel=1e-12)


def test_seams_that_never_touch_or_touch_above_the_pressures_skip_only_themselves(fresh):
    tubes, seam, contacts = _network(4)
    first = contacts[0]
    assert first.pressure is not None and all(c.pressure == first.pressure for c in contacts)
    asked = (p_of(3000.0),)
    never = replace(contacts[0], pressure=None)
    later = replace(contacts[1], pressure=10 * asked[0])
    found = junction_contacts(tubes, seam, (never, later, contacts[2]), asked)
    assert sorted(found) == [(3, 2, asked[0]), (3, 3, asked[0])]


def test_the_contact_pressure_itself_gets_the_junction_of_the_free_tube(fresh):
    tubes, seam, contacts = _network(3)
    onset = contacts[0]
    found = junction_contacts(tubes, seam, contacts, (onset.pressure,))
    free = cross_section(onset.p_star_below, 10.0)
    j = found[(1, 0, onset.pressure)]
    assert free.phi == pytest.approx(onset.phi_below, abs=1e-12)
    assert j.phi == pytest.approx(free.phi, abs=2e-6)  # the onset's precision (measured 4e-7)
    assert j.w_eff == pytest.approx(free.w_eff, abs=2e-6)


def test_direct_solutions_are_reused_and_skip_the_opening_when_not_asked(fresh):
    from tubenet_cli.physics.contact import curve as cs

    calls = []
    real = cs.contact_curve

    def counting(p_stars, *args, **kwargs):
        calls.append(kwargs.get("opening", True))
        return real(p_stars, *args, **kwargs)

    fresh.setattr(cs, "contact_curve", counting)
    tubes, seam, contacts = _network(3)
    asked = (p_of(3000.0),)
    one = junction_contacts(tubes, seam, contacts, asked, opening=False, direct=True)
    assert calls == [False]  # one continuation for the one tube type, without opening
    assert all(j.in_contact and j.opening_angle is None for j in one.values())
    again = junction_contacts(tubes, seam, contacts, asked, opening=False, direct=True)
    assert calls == [False] and again == one  # the same run: not solved again


def test_an_opening_branch_that_is_not_found_gives_no_opening_angle(fresh):
    from tubenet_cli.physics.contact import curve as cs

    fresh.setattr(opening_table, "query", lambda *a: None)
    fresh.setattr(opening_table, "query_many", lambda p_stars, *a: [None] * len(p_stars))
    fresh.setattr(cs, "opening_angles", lambda p_stars, *a: [None] * len(p_stars))
    tubes, seam, contacts = _network(3)
    found = junction_contacts(tubes, seam, contacts, (p_of(3000.0),))
    assert found and all(j.in_contact and j.opening_angle is None for j in found.values())

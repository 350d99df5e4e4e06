"""contact_curve read from the contact table: before the onset, with given free sections.

References: the direct contact solution (``contact_curve`` without the table: the
onset by Newton on F_c = 0 of the discrete problem, the free section by collocation)
and the free sections handed in, which must be the ones used (a direct solve differs
from the table's by about 5e-8 rad in phi, so the source shows).
"""

from __future__ import annotations

import math

import pytest

from tubenet_cli.physics import cross_section
from tubenet_cli.physics.contact.curve import contact_curve, contact_section
from tubenet_cli.physics.errors import SolverError

RATIO, SEAM = 23.7, 0.061  # inside the contact table; onset near P* = 116
P_STARS = [60.0, 400.0]  # before and after the onset


@pytest.fixture(scope="module")
def direct():
    return contact_curve(P_STARS, RATIO, SEAM, opening=False)


def test_before_the_onset_the_table_gives_the_free_section_and_the_onset(direct):
    before, after = contact_curve(P_STARS, RATIO, SEAM, table=True, opening=False)
    ref = direct[0]
    assert (before.source, before.in_contact, before.kind) == ("table", False, "none")
    assert before.seam_ratio == SEAM
    assert before.onset_p_star == pytest.approx(ref.onset_p_star, rel=1e-4)
    assert before.phi == pytest.approx(ref.phi, abs=1e-6)
    assert before.penetration == pytest.approx(ref.penetration, abs=1e-6)
    assert before.penetration < 0  # not touching yet: e/(2W) above the margin
    assert before.contact_force == 0.0 and before.stiffness == pytest.approx(ref.stiffness, 1e-5)
    assert (after.source, after.in_contact) == ("table", True)
    assert after.phi == pytest.approx(direct[1].phi, abs=1e-5)


def test_free_sections_given_are_the_ones_used():
    given = [cross_section(p, RATIO, direct=True) for p in P_STARS]
    found = contact_curve(P_STARS, RATIO, SEAM, table=True, opening=False, free=given)
    table_phi = cross_section(P_STARS[0], RATIO).phi
    assert abs(table_phi - given[0].phi) > 1e-8  # the two sources differ
    for c, sec in zip(found, given, strict=True):
        assert c.source == "table" and c.free is sec
    assert found[0].phi == given[0].phi  # before the onset: the free angle handed in


def test_contact_section_passes_its_options_on(direct):
    one = contact_section(P_STARS[1], RATIO, SEAM, table=True, opening=False)
    assert one.source == "table" and one.opening_angle is None
    solved = contact_section(P_STARS[1], RATIO, SEAM, opening=False)
    assert solved.source == "direct" and solved.opening_angle is None
    assert solved.phi == pytest.approx(direct[1].phi, rel=0.0, abs=1e-12)
    # a solved contact state carries the point it was asked for
    assert solved.in_contact and (solved.p_star, solved.ratio) == (P_STARS[1], RATIO)
    assert solved.seam_ratio == pytest.approx(SEAM, rel=1e-15)


@pytest.mark.parametrize("seam", [-0.01, math.nan, math.inf])
def test_a_seam_ratio_that_is_not_a_number_above_zero_is_refused(seam):
    with pytest.raises(SolverError, match="e_seam/W must be a number >= 0"):
        contact_curve([100.0], RATIO, seam)

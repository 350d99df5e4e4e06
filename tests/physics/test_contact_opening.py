"""The opening branch (contact_opening) and the opening table (opening_table).

Independent checks: the continuation in M* at fixed P* from the contact state
(torque_to_opening: the segment shrinks to a point, then F_c falls to 0, a different
path through different systems), and the contact-free solver under the torque
(stiffness.torque_response: collocation of Supp. F with no contact code), which at
M*_open must give phi_open.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tubenet_cli.physics.contact import path as cp
from tubenet_cli.physics.contact import tabled
from tubenet_cli.physics.contact.curve import contact_state, onset_solution
from tubenet_cli.physics.contact.opening import find_openings, opening_branch
from tubenet_cli.physics.rods.stiffness import torque_response
from tubenet_cli.physics.tables import contact_table, opening_table

# off the table's grid in ln r and sqrt(e/W); a point contact, then segments
CASE = (23.7, 0.061, (125.0, 400.0, 3000.0))


@pytest.fixture(scope="module")
def branch():
    ratio, seam, p_stars = CASE
    start = onset_solution(ratio, seam, 1.0)
    assert start is not None
    return start, opening_branch(start, p_stars)


def test_opening_branch_agrees_with_the_torque_continuation(branch):
    ratio, seam, p_stars = CASE
    start, found = branch
    kinds = []
    for p, opened in zip(p_stars, found, strict=True):
        state = contact_state(p, ratio, seam)
        assert state is not None and opened is not None
        kinds.append(state.kind)
        ref = cp.torque_to_opening(state)
        assert opened.torque == pytest.approx(ref.torque, rel=1e-7)
        assert opened.phi == pytest.approx(ref.phi, abs=1e-8)
        assert opened.torque < 0 and opened.phi < state.phi
    assert kinds[0] == "point" and kinds[-1] == "segment"  # both kinds were opened


def test_opened_state_is_the_free_section_under_the_torque(branch):
    _, found = branch
    ratio = CASE[0]
    opened = found[1]
    assert opened is not None
    free_phi = torque_response(opened.p_star, ratio, opened.torque, steps=8)
    assert opened.phi == pytest.approx(free_phi, abs=1e-6)


def test_branch_starts_at_the_onset_with_zero_torque(branch):
    start, _ = branch
    near = find_openings(start, [start.p_star, start.p_star * 1.001])
    assert near[0] is None  # at the onset itself: not in contact
    assert near[1] is not None and -0.05 < near[1].torque < 0


def test_opening_table_has_the_contact_tables_onsets():
    with np.load(opening_table.table_path()) as own, np.load(contact_table.table_path()) as ref:
        both = np.isfinite(ref["log_onset"])
        assert np.array_equal(own["log_r"], ref["log_r"]) and np.array_equal(own["u"], ref["u"])
        # twice as fine in sqrt(e/W): every other column is the contact table's
        assert np.array_equal(own["sqrt_seam"][::2], ref["sqrt_seam"])
        on = own["log_onset"][:, ::2]
        assert np.array_equal(np.isfinite(on), both)
        assert np.max(np.abs(on[both] - ref["log_onset"][both])) < 1e-9
        assert np.all(np.isfinite(own["phi_open"][np.isfinite(own["log_onset"])]))


def test_opening_table_matches_direct_solves_off_grid(branch):
    ratio, seam, p_stars = CASE
    start, found = branch
    for p, opened in zip(p_stars, found, strict=True):
        state = contact_state(p, ratio, seam)
        assert state is not None and opened is not None
        row = tabled.opening(p, ratio, seam)
        phi = tabled.branch(p, ratio, seam)
        assert row is not None and phi is not None
        assert row["phi_open"] == pytest.approx(opened.phi, abs=opening_table.PHI_TOL)
        angle = phi["phi"] - row["phi_open"]  # with the contact table's own phi error
        assert angle == pytest.approx(state.phi - opened.phi, abs=3e-6)
        assert row["opening_torque"] == pytest.approx(opened.torque, rel=1e-3)


def test_opening_table_refuses_where_its_error_estimate_is_large():
    # small e/W at high P*: phi_open varies like sqrt(e + e0) there (e0 of order the
    # boundary layer); on the table it was off by 1.1e-5 rad, the estimate refuses it
    ratio, seam, p_star = 300.0, 0.003, 9000.0
    assert tabled.branch(p_star, ratio, seam) is not None
    assert tabled.opening(p_star, ratio, seam) is None
    start = onset_solution(ratio, seam, 1.0)
    assert start is not None
    (opened,) = opening_branch(start, [p_star])  # what the caller solves instead
    assert opened is not None and opened.torque < 0


def test_opening_table_answers_only_past_the_onset_inside_the_contact_table():
    ratio, seam, _ = CASE
    on = tabled.branch(1.0, ratio, seam)
    assert on is not None
    assert tabled.opening(0.99 * on["onset_p_star"], ratio, seam) is None
    assert tabled.opening(2e4, ratio, seam) is None  # above the table's P* = 1e4
    assert tabled.opening(500.0, 2.0, 0.0) is None  # no contact at r = 2, e = 0
    row = tabled.opening(1.01 * on["onset_p_star"], ratio, seam)
    assert row is not None and row["opening_torque"] < 0 and math.isfinite(row["phi_open"])

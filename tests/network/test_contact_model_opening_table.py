"""Opening angles of tabulated contact points come from the opening table, not from a solve.

References: the two shipped tables read back directly (``contact_table.query`` for phi,
``opening_table.query`` for phi_open: the opening angle is their difference, doubled for
the two tubes of a seam) and the policy of ``contact_model._curve`` (a direct
continuation of the opening branch only where the opening table cannot answer).
"""

from __future__ import annotations

import pytest

from tests.network.test_predict import W, p_of, r10_design
from tubenet_cli.network.predict import predict_network


def test_opening_angles_inside_the_tables_need_no_direct_solve(monkeypatch):
    from tubenet_cli.network import contact_model
    from tubenet_cli.physics.contact import curve as cs
    from tubenet_cli.physics.contact import tabled

    solved = []

    def refuse(p_stars, *args, **kwargs):
        solved.append(tuple(p_stars))
        raise AssertionError("opening branch solved although the opening table answers")

    monkeypatch.setattr(cs, "opening_angles", refuse)
    monkeypatch.setattr(contact_model, "_SOLVED", {})
    monkeypatch.setattr(contact_model, "_OPENING", {})
    design = r10_design(n=3)  # identical tubes, r = 10: e/W of the design at both seams
    e = design.network.seam_width / W
    p_stars = (3000.0, 5000.0)  # where the opening table answers (at 1000 it does not)
    states = predict_network(design, [p_of(p) for p in p_stars]).states
    assert solved == []
    for p_star, state in zip(p_stars, states, strict=True):
        phi = tabled.branch(p_star, 10.0, e)["phi"]
        phi_open = tabled.opening(p_star, 10.0, e)["phi_open"]
        assert len(state.seams) == 2  # the two interior seams, both in contact
        for seam in state.seams:
            assert seam.opening_turn == pytest.approx(2 * (phi - phi_open), rel=1e-12)

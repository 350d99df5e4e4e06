"""The opening branch asked out of order, and its fallback when it stalls.

References: the opening branch through the same P* in ascending order (one
continuation in ln P*), and, for the fallback (``_by_torque``: the contact state
at P* continued in M* to F_c = 0), that same branch: two different paths through
different systems must give the same M*_open and phi_open.
"""

from __future__ import annotations

import pytest

from tubenet_cli.physics import contact_opening as co
from tubenet_cli.physics.contact_section import _onset
from tubenet_cli.physics.errors import SolverError

RATIO, SEAM = 23.7, 0.061  # as tests/physics/test_contact_opening.py (the onset is cached)
P_STARS = [125.0, 400.0]


@pytest.fixture(scope="module")
def start():
    state = _onset(RATIO, SEAM, 1.0)
    assert state is not None and state.p_star < P_STARS[0]
    return state


@pytest.fixture(scope="module")
def ascending(start):
    found = co.opening_branch(start, P_STARS)
    assert all(o is not None for o in found)
    return found


def test_the_branch_answers_each_point_whatever_the_order(start, ascending):
    found = co.opening_branch(start, P_STARS[::-1])
    for got, ref in zip(found[::-1], ascending, strict=True):
        assert got is not None and ref is not None
        assert got.p_star == ref.p_star
        assert got.torque == pytest.approx(ref.torque, rel=1e-9, abs=0.0)
        assert got.phi == pytest.approx(ref.phi, rel=0.0, abs=1e-10)


def test_a_stalled_branch_falls_back_to_the_torque_continuation(start, ascending, monkeypatch):
    def stalled(state, target, step):
        raise SolverError(target, state.ratio, "opening branch stalled (test)")

    monkeypatch.setattr(co, "_advance", stalled)
    assert co.opening_branch(start, P_STARS) == [None, None]
    found = co.find_openings(start, [start.p_star, *P_STARS])
    assert found[0] is None  # at the onset itself
    for got, ref in zip(found[1:], ascending, strict=True):
        assert got is not None and ref is not None
        assert got.p_star == ref.p_star
        assert got.torque == pytest.approx(ref.torque, rel=1e-7, abs=0.0)
        assert got.phi == pytest.approx(ref.phi, rel=0.0, abs=1e-8)

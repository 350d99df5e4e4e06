"""The opening branch asked out of order, and its fallback when it stalls.

References: the opening branch through the same P* in ascending order (one
continuation in ln P*), and, for the fallback (``_by_torque``: the contact state
at P* continued in M* to F_c = 0), that same branch: two different paths through
different systems must give the same M*_open and phi_open. A branch that cannot step
stalls after the closed-form number of halvings, with its reason.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from tubenet_cli.physics.contact import opening as co
from tubenet_cli.physics.contact.curve import onset_solution
from tubenet_cli.physics.contact.pieces import PieceFailure
from tubenet_cli.physics.errors import SolverError

RATIO, SEAM = 23.7, 0.061  # as tests/physics/test_contact_opening.py (the onset is cached)
P_STARS = [125.0, 400.0]


@pytest.fixture(scope="module")
def start():
    state = onset_solution(RATIO, SEAM, 1.0)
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


class _AskedTooOften(Exception):
    pass


@pytest.mark.parametrize("why", ["not converged", "kappa"])
def test_a_branch_that_cannot_step_stalls_after_fourteen_halvings(monkeypatch, why):
    """From the first step 0.1 in ln P*, halved on each failure, below 1e-5 after
    ceil(log2(0.1 / 1e-5)) = 14 tries at ln P* + 0.1 / 2^k; the reason is in the error."""
    asked: list[float] = []

    def failing(state, p_star):
        asked.append(p_star)
        if len(asked) > 40:
            raise _AskedTooOften
        if why == "kappa":  # converged, but the rod would cross the wall beside s_c
            return SimpleNamespace(value=lambda name: {"kappa": 1e-3}[name])
        raise PieceFailure("not converged")

    monkeypatch.setattr(co, "_solve", failing)
    state = SimpleNamespace(p_star=100.0, ratio=RATIO)
    reason = "curvature at the contact point positive" if why == "kappa" else "not converged"
    with pytest.raises(SolverError, match=rf"opening branch stalled \({reason}\)"):
        co._advance(state, 300.0, co._STEP_INIT)  # type: ignore[arg-type]
    expected = [100.0 * math.exp(0.1 / 2**k) for k in range(math.ceil(math.log2(0.1 / 1e-5)))]
    assert len(asked) == len(expected) == 14
    assert asked == pytest.approx(expected, rel=1e-14)


@pytest.mark.parametrize("s_c", [0.0, -0.1, 0.5, 0.7])
def test_a_predicted_contact_point_off_the_rod_is_refused(s_c):
    """The contact point lies on the soft rod strictly inside (0, 1/2): at s* = 0 the
    piece [0, s_c] has no length, at 1/2 it is the junction."""
    old = SimpleNamespace(
        p_star=100.0,
        q=np.array([0.3, -0.01]),
        system=SimpleNamespace(pack=lambda states, q: np.zeros(1), unpack=lambda z: ([], q_new)),
        sol=SimpleNamespace(states=[], q=np.array([0.3, -0.01]), dz_dlogp=np.zeros(1)),
    )
    q_new = np.array([s_c, -0.02])
    with pytest.raises(PieceFailure, match=r"^contact point left the rod$"):
        co._solve(old, 120.0)  # type: ignore[arg-type]

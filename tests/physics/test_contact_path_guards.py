"""The contact continuation's guards: predictions off the rod, and a path that cannot step.

References: the geometry of the half section (a contact point or segment end lies on
the soft rod, 0 < s* < 1/2, and a segment is not much shorter than a point), and the
step-halving bound of :func:`.contact_path.advance`: from the first step 0.05 in ln P*,
halved on every failure, the continuation gives up once the step falls below 1e-5,
i.e. after ceil(log2(0.05 / 1e-5)) = 13 tries at ln P* + 0.05 / 2^k, k = 0..12 (and
does not retry for ever).
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from tubenet_cli.physics.contact import path as cp
from tubenet_cli.physics.contact.pieces import PieceFailure
from tubenet_cli.physics.errors import SolverError

# an old state is only read after the guard: these guesses never get that far
_OLD = SimpleNamespace(kind="point", ratio=10.0, refine=1.0, a=0.02)


@pytest.mark.parametrize(
    ("kind", "q"),
    [
        ("point", (0.6, 0.0)),  # past the junction at s* = 1/2
        ("point", (-0.01, 0.0)),
        ("segment", (0.6, 0.7, 0.0)),  # both ends past the junction, length 0.1 > 0
        ("segment", (0.3, 0.55, 0.0)),  # the far end past the junction
        ("segment", (-0.02, 0.1, 0.0)),  # the near end before the rod's start
        ("segment", (0.3, 0.2, 0.0)),  # length -0.1: much shorter than a point
        ("segment", (0.52, 0.49, 0.0)),  # the near end past the junction (length -0.03)
    ],
)
def test_predictions_off_the_rod_are_refused(kind, q):
    states = [np.zeros((6, 3))] * 3
    with pytest.raises(PieceFailure, match="left the rod"):
        cp._solve_at(_OLD, 100.0, 0.0, kind, (states, np.array(q)))  # type: ignore[arg-type]


class _AskedTooOften(Exception):
    pass


def test_a_continuation_that_cannot_step_gives_up_after_thirteen_halvings(monkeypatch):
    asked: list[float] = []

    def failing(old, p_star, torque, kind=None, guess=None):
        asked.append(p_star)
        if len(asked) > 40:  # the original gives up after 13: stop a retry loop here
            raise _AskedTooOften
        raise PieceFailure("no convergence")

    monkeypatch.setattr(cp, "_solve_at", failing)
    start = SimpleNamespace(p_star=100.0, ratio=10.0, torque=0.0)
    with pytest.raises(SolverError, match="stalled at P\\* = 100 "):
        cp.advance(start, 200.0)  # type: ignore[arg-type]
    expected = [100.0 * math.exp(0.05 / 2**k) for k in range(math.ceil(math.log2(0.05 / 1e-5)))]
    assert len(asked) == len(expected) == 13
    assert asked == pytest.approx(expected, rel=1e-14)


def test_a_target_closer_than_the_first_step_is_asked_for_exactly(monkeypatch):
    asked: list[float] = []

    def failing(old, p_star, torque, kind=None, guess=None):
        asked.append(p_star)
        if len(asked) > 40:
            raise _AskedTooOften
        raise PieceFailure("no convergence")

    monkeypatch.setattr(cp, "_solve_at", failing)
    start = SimpleNamespace(p_star=100.0, ratio=10.0, torque=0.0)
    with pytest.raises(SolverError):
        cp.advance(start, 101.0)  # type: ignore[arg-type]
    # ln(1.01) = 0.00995 < 0.05: the target itself until the step is shorter than that
    halvings = math.ceil(math.log2(0.05 / math.log(1.01)))
    assert asked[:halvings] == [101.0] * halvings
    assert asked[halvings] == pytest.approx(100.0 * math.exp(0.05 / 2**halvings), rel=1e-14)

"""How far each seam can close before its two neighbours press together (drawn outlines; rad).

Rolling up can close a seam beyond its predicted turn (the inner turn of the
spiral curls tighter). Its neighbours then meet: the seam is held at the turn
where their drawn outlines (``network.plot.tube_sheets``) start to overlap by
more than the plot's own tolerance (``network.overlap.AREA_TOLERANCE``), found
by bisection with the two tubes hinged at the seam::

        tube k - 1            tube k
    ( ~~~~~~~~~~~~ )o( ~~~~~~~~~~~~ )     turned by tau about the seam o

A seam whose outlines already overlap at the predicted turn (neighbours that
touch in the contact model, drawn with their free shapes) is held there. The
limit has the sign of the predicted turn; NaN when the seam is flat or its
neighbours never meet within a half turn more.
"""

from __future__ import annotations

import math

import numpy as np

from tubenet_cli.design.layout import Design
from tubenet_cli.network.overlap import AREA_TOLERANCE, _polygon
from tubenet_cli.network.predict import PressureState

__all__ = ["closing_limits", "state_sheets", "Sheets"]

BISECTION = 40
NEAR_WIDTH = 1e-10  # rad: the first two tests either side of a guessed limit
NEAR_ROUNDS = 8  # then 1e-9, 1e-8 ... rad on the side where the limit lies

Sheets = list[tuple[np.ndarray, np.ndarray]]
"""Per tube, its (stiff, soft) drawn sheets in its own frame, m (``network.plot.tube_sheets``)."""


def state_sheets(design: Design, state: PressureState) -> Sheets:
    """Every tube's drawn sheets at ``state``; identical tubes (same W, r, P*, W_eff: what
    ``tube_sheets`` reads) share one pair of arrays, drawn once."""
    from tubenet_cli.network.plot import tube_sheets

    memo: dict[tuple[float, float, float, float], tuple[np.ndarray, np.ndarray]] = {}
    out = []
    for tube, ts in zip(design.network.tubes, state.tubes, strict=True):
        key = (tube.width, tube.ratio, ts.p_star, ts.w_eff)
        if key not in memo:
            memo[key] = tube_sheets(tube, ts)
        out.append(memo[key])
    return out


def _placed(sheets, mirror: float, direction: np.ndarray, middle: np.ndarray):
    rot = np.array([[direction[0], -direction[1]], [direction[1], direction[0]]])
    return _polygon(*((sheet * [1.0, mirror]) @ rot.T + middle for sheet in sheets))


def _overlap(a, b) -> bool:
    return bool(a.intersection(b).area > AREA_TOLERANCE * min(a.area, b.area))


def closing_limits(
    design: Design,
    state: PressureState,
    sheets: Sheets | None = None,
    near: np.ndarray | None = None,
) -> np.ndarray:
    """Per interior seam, the turn (rad) at which its neighbours' outlines meet (module doc).

    Seams whose two tubes are drawn the same (same sheets, chords and curl sides) and
    turn the same have the same limit: found once. ``near``: per seam, a guess of the
    limit (NaN: none), which only spares tests (:func:`_limit`).
    """
    tubes, states = design.network.tubes, state.tubes
    if sheets is None:
        sheets = state_sheets(design, state)
    out = np.full(len(tubes) - 1, np.nan)
    memo: dict[tuple[float, ...], float] = {}
    for k in range(1, len(tubes)):
        rest = float(state.chain.turns[k - 1])
        if rest == 0.0:
            continue
        lo_t, hi_t = states[k - 1], states[k]
        key: tuple[float, ...] = (id(sheets[k - 1]), id(sheets[k]), lo_t.w_eff_used)
        key += (hi_t.w_eff_used, float(lo_t.curl < 0), float(hi_t.curl < 0), rest)
        if key not in memo:
            guess = None if near is None or not np.isfinite(near[k - 1]) else float(near[k - 1])
            memo[key] = _limit(sheets[k - 1], sheets[k], lo_t, hi_t, rest, guess)
        out[k - 1] = memo[key]
    return out


def _limit(lower, upper, lo_t, hi_t, rest: float, near: float | None = None) -> float:
    """The closing limit of one seam between tubes drawn ``lower`` and ``upper`` (NaN: none).

    The bisection from [rest, far]. ``near`` (a guess, e.g. extrapolated from the
    neighbouring pressures of a sweep) adds tests first: at ``near`` -+ NEAR_WIDTH, then
    ten times wider on the side where the limit lies until the two closest tests
    bracket it. The overlap grows with the turn (the upper tube swings into the lower
    one), so a turn known not to meet decides every bisection point before it and a
    turn known to meet every point beyond it, without a test: the same 40 halvings and
    the same answer, most of them decided without a test of their own.
    """
    below = _placed(
        lower,
        -1.0 if lo_t.curl < 0 else 1.0,
        np.array([1.0, 0.0]),
        np.array([-0.5 * lo_t.w_eff_used, 0.0]),
    )
    mirror, half = (-1.0 if hi_t.curl < 0 else 1.0), 0.5 * hi_t.w_eff_used

    def meets(turn: float) -> bool:
        d = np.array([math.cos(turn), math.sin(turn)])
        return _overlap(below, _placed(upper, mirror, d, half * d))

    sense = math.copysign(1.0, rest)
    if meets(rest):
        return rest
    far = sense * min(abs(rest) + 0.5 * math.pi, math.pi - 1e-3)
    if not meets(far):
        return math.nan
    apart, meet = sense * rest, sense * far  # positions along the sense: known apart / meeting
    if near is not None:  # tests at near -+ w, w growing tenfold until they bracket the limit
        guess, width = sense * near, NEAR_WIDTH
        for _ in range(NEAR_ROUNDS):
            for x in (guess - width, guess + width):
                if apart < x < meet:
                    if meets(sense * x):
                        meet = x
                    else:
                        apart = x
            if meet - apart <= 2.0 * width * (1.0 + 1e-9):
                break
            width *= 10.0
    lo, hi = rest, far
    for _ in range(BISECTION):
        mid = 0.5 * (lo + hi)
        x = sense * mid
        closes = x >= meet if (x <= apart or x >= meet) else meets(mid)
        if x < meet and x > apart:
            if closes:
                meet = x
            else:
                apart = x
        lo, hi = (lo, mid) if closes else (mid, hi)
    return lo

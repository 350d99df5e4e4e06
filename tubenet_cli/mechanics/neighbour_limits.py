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

__all__ = ["closing_limits"]

BISECTION = 40


def _placed(sheets, mirror: float, direction: np.ndarray, middle: np.ndarray):
    rot = np.array([[direction[0], -direction[1]], [direction[1], direction[0]]])
    return _polygon(*((sheet * [1.0, mirror]) @ rot.T + middle for sheet in sheets))


def _overlap(a, b) -> bool:
    return bool(a.intersection(b).area > AREA_TOLERANCE * min(a.area, b.area))


def closing_limits(design: Design, state: PressureState) -> np.ndarray:
    """Per interior seam, the turn (rad) at which its neighbours' outlines meet (module doc)."""
    from tubenet_cli.network.plot import tube_sheets

    tubes, states = design.network.tubes, state.tubes
    sheets = [tube_sheets(t, ts) for t, ts in zip(tubes, states, strict=True)]
    out = np.full(len(tubes) - 1, np.nan)
    for k in range(1, len(tubes)):
        rest = float(state.chain.turns[k - 1])
        if rest == 0.0:
            continue
        lo_t, hi_t = states[k - 1], states[k]
        below = _placed(
            sheets[k - 1],
            -1.0 if lo_t.curl < 0 else 1.0,
            np.array([1.0, 0.0]),
            np.array([-0.5 * lo_t.w_eff_used, 0.0]),
        )

        def meets(turn: float, k: int = k, below=below, hi_t=hi_t) -> bool:
            d = np.array([math.cos(turn), math.sin(turn)])
            above = _placed(sheets[k], -1.0 if hi_t.curl < 0 else 1.0, d, 0.5 * hi_t.w_eff_used * d)
            return _overlap(below, above)

        sense = math.copysign(1.0, rest)
        if meets(rest):
            out[k - 1] = rest
            continue
        far = sense * min(abs(rest) + 0.5 * math.pi, math.pi - 1e-3)
        if not meets(far):
            continue
        lo, hi = rest, far
        for _ in range(BISECTION):
            mid = 0.5 * (lo + hi)
            lo, hi = (lo, mid) if meets(mid) else (mid, hi)
        out[k - 1] = lo
    return out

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

In a sweep most seams are held, and the overlap of a held seam changes little from
one pressure to the next: given the last overlap that shapely measured at that seam
(:class:`Held`, carried by the roll-up), a held seam is decided without shapely when
a bound says the outlines still overlap by more than the tolerance (:func:`_still_held`):
every vertex of both outlines has moved by at most delta since, so the common area
has lost at most delta x its perimeter + (pi/2) n delta^2 (n: its vertices), and the
outlines' own areas are their shoelace sums. Where the bound cannot tell, shapely
decides, as before: the same answer, to the bit. delta is bounded without placing
the outlines: a placed vertex is M r + t (lower tube) or R(tau) M r + (W_eff/2) d(tau)
(upper; M the curl side's mirror, r the vertex in the tube's frame), so it has moved by
at most |r - r_then| + |tau - tau_then| (|r_then| + W_then/2) + |W/2 - W_then/2| (and
the lower |r - r_then| + its shift's change): the rings' own change, once per pair of
drawn sheets, and scalars per seam.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.validation import make_valid

from tubenet_cli.design.layout import Design
from tubenet_cli.network.overlap import AREA_TOLERANCE
from tubenet_cli.network.predict import PressureState

__all__ = ["closing_limits", "state_sheets", "Sheets", "Held"]

BISECTION = 40
NEAR_WIDTH = 1e-9  # rad: the first two tests either side of a guessed limit
NEAR_ROUNDS = 6  # then pairs of tests on the bisection's path about a secant root
_BEYOND = 1e-6  # rad: a guess this far beyond the predicted turn is tested before it

Sheets = list[tuple[np.ndarray, np.ndarray]]
"""Per tube, its (stiff, soft) drawn sheets in its own frame, m (``network.plot.tube_sheets``)."""


def state_sheets(design: Design, state: PressureState, profiles=None) -> Sheets:
    """Every tube's drawn sheets at ``state``; identical tubes (same W, r, P*, W_eff: what
    ``tube_sheets`` reads) share one pair of arrays, drawn once. ``profiles``: the profile
    source of ``tube_sheets`` (None: the direct profiles)."""
    from tubenet_cli.network.plot import tube_sheets

    held = getattr(profiles, "held", None)  # a dense sweep's batch: sheets made together
    if held:
        made = held.get(("state", id(state), state.pressure))  # roll_up._held_state
        if made is not None:
            return list(made)
        kinds = profiles.kinds(design)  # type: ignore[union-attr]
    else:
        kinds = [(t.width, t.ratio) for t in design.network.tubes]
    memo: dict[tuple[float, float, float, float], tuple[np.ndarray, np.ndarray]] = {}
    out = []
    for tube, (width, ratio), ts in zip(design.network.tubes, kinds, state.tubes, strict=True):
        key = (width, ratio, ts.p_star, ts.w_eff)
        found = memo.get(key)
        if found is None:
            if held:
                found = held.get(("sheets", *key))
            found = memo[key] = tube_sheets(tube, ts, profiles) if found is None else found
        out.append(found)
    return out


def _placed(sheets, mirror: float, direction: np.ndarray, middle: np.ndarray):
    """The outline placed (``network.overlap._polygon`` of the placed sheets: the same
    geometry, made by ``shapely.polygons``, without ``Polygon``'s checks of its argument)."""
    rot = np.array([[direction[0], -direction[1]], [direction[1], direction[0]]])
    stiff, soft = ((sheet * [1.0, mirror]) @ rot.T + middle for sheet in sheets)
    return make_valid(shapely.polygons(np.concatenate([stiff, soft[::-1]])))


@dataclass(slots=True)
class Held:
    """The last overlap that shapely measured at one held seam (module docstring).

    Attributes:
        below, above: the two outlines' rings then, each in its own tube's frame
            (:class:`_Outline`'s ``ring``: not copied, never changed), m.
        placement: how they were placed then (:func:`_placement`: the lower ring's mirror
            and shift, the upper ring's mirror, turn and half chord).
        reach: an upper bound of the upper ring's largest distance from its centre, m.
        common: the area of their intersection, m^2. perimeter: its perimeter, m.
        vertices: its vertex count.
    """

    below: np.ndarray
    above: np.ndarray
    placement: tuple[float, float, float, float, float]
    reach: float
    common: float
    perimeter: float
    vertices: int


class _Outline:
    """A tube's drawn outline in its own frame: the ring of ``_placed``, its area (the
    shoelace sum, the same for every placement) and whether shapely finds it valid."""

    __slots__ = ("ring", "area", "valid")

    def __init__(self, sheets) -> None:
        stiff, soft = sheets
        ring = getattr(sheets, "ring", None)  # drawn as one ring (plot.ring_sheets)
        self.ring = np.concatenate([stiff, soft[::-1]]) if ring is None else ring
        x, y = self.ring[:, 0], self.ring[:, 1]
        twice = float(x[:-1] @ y[1:] - y[:-1] @ x[1:]) + float(x[-1] * y[0] - y[-1] * x[0])
        self.area = 0.5 * abs(twice)
        self.valid = bool(shapely.polygons(self.ring).is_valid)


def _placement(lo_t, hi_t, rest: float) -> tuple[float, float, float, float, float]:
    """(lower mirror, lower shift along x, upper mirror, upper turn, upper half chord): how
    :func:`_limit` places the two outlines of a seam at the turn ``rest`` (m, rad)."""
    low_mirror, mirror = (-1.0 if lo_t.curl < 0 else 1.0), (-1.0 if hi_t.curl < 0 else 1.0)
    return low_mirror, -0.5 * lo_t.w_eff_used, mirror, rest, 0.5 * hi_t.w_eff_used


def _change(ring: np.ndarray, then: np.ndarray, memo: dict | None = None) -> float:
    """An upper bound of the largest distance between a ring's vertices and those of the
    same ring then (|dx| + |dy| >= the distance), m; ``memo``: by the two arrays' ids."""
    key = (id(ring), id(then))
    if memo is not None and key in memo:
        found: float = memo[key]
        return found
    change = float(np.max(np.abs(ring - then).sum(axis=1)))
    if memo is not None:
        memo[key] = change
    return change


def _ring_reach(ring: np.ndarray) -> float:
    """An upper bound of the ring's largest distance from its frame's origin, m."""
    return float(np.max(np.abs(ring).sum(axis=1)))


def _still_held(
    held: Held,
    below: np.ndarray,
    above: np.ndarray,
    placement: tuple[float, float, float, float, float],
    allowed: float,
    memo: dict | None = None,
) -> bool:
    """The outlines ``below`` and ``above`` (valid rings in their own frames, as ``held``'s
    were) placed by ``placement`` overlap by more than ``allowed`` (m^2): by the bound of
    the module docstring, else False (not known). ``memo``: of :func:`_change`."""
    low_mirror, shift, mirror, turn, half = placement
    low_then, shift_then, mirror_then, turn_then, half_then = held.placement
    if low_mirror != low_then or mirror != mirror_then:
        return False
    if below.shape != held.below.shape or above.shape != held.above.shape:
        return False
    moved_below = _change(below, held.below, memo) + abs(shift - shift_then)
    swing = abs(turn - turn_then) * (held.reach + half_then) + abs(half - half_then)
    moved = max(moved_below, _change(above, held.above, memo) + swing)
    # the rings shapely was given were placed by other arithmetic (round-off of ~1e-17 m)
    moved = moved * (1.0 + 1e-12) + 1e-15
    lost = moved * held.perimeter + 0.5 * math.pi * held.vertices * moved * moved
    return held.common * (1.0 - 1e-12) - lost > allowed * (1.0 + 1e-9)


def closing_limits(
    design: Design,
    state: PressureState,
    sheets: Sheets | None = None,
    near: np.ndarray | None = None,
    held: dict[int, Held] | None = None,
) -> np.ndarray:
    """Per interior seam, the turn (rad) at which its neighbours' outlines meet (module doc).

    Seams whose two tubes are drawn the same (same sheets, chords and curl sides) and
    turn the same have the same limit: found once. ``near``: per seam, a guess of the
    limit (NaN: none), which only spares tests (:func:`_limit`). ``held``: per seam, the
    last overlap shapely measured there (read and updated; a sweep carries it from one
    pressure to the next), which only spares the test of a held seam.
    """
    tubes, states = design.network.tubes, state.tubes
    if sheets is None:
        sheets = state_sheets(design, state)
    out = np.full(len(tubes) - 1, np.nan)
    memo: dict[tuple[float, ...], float] = {}
    outlines: dict[int, _Outline] = {}  # per drawn sheets, when a held seam's bound is tried
    changes: dict[tuple[int, int], float] = {}  # _change of a ring since a held overlap
    for k in range(1, len(tubes)):
        rest = float(state.chain.turns[k - 1])
        if rest == 0.0:
            continue
        lo_t, hi_t = states[k - 1], states[k]
        key: tuple[float, ...] = (id(sheets[k - 1]), id(sheets[k]), lo_t.w_eff_used)
        key += (hi_t.w_eff_used, float(lo_t.curl < 0), float(hi_t.curl < 0), rest)
        if key not in memo:
            guess = None if near is None or not np.isfinite(near[k - 1]) else float(near[k - 1])
            pair = None
            if held is not None:
                for i in (k - 1, k):
                    if id(sheets[i]) not in outlines:
                        outlines[id(sheets[i])] = _Outline(sheets[i])
                pair = (outlines[id(sheets[k - 1])], outlines[id(sheets[k])], held, k, changes)
            memo[key] = _limit(sheets[k - 1], sheets[k], lo_t, hi_t, rest, guess, pair)
        out[k - 1] = memo[key]
    return out


def _limit(lower, upper, lo_t, hi_t, rest: float, near: float | None = None, pair=None) -> float:
    """The closing limit of one seam between tubes drawn ``lower`` and ``upper`` (NaN: none).

    The bisection from [rest, far]. The overlap grows with the turn (the upper tube
    swings into the lower one), so a turn known not to meet decides every bisection
    point before it and a turn known to meet every point beyond it, without a test: the
    same 40 halvings and the same answer whichever turns were tested first. ``near`` (a
    guess, e.g. extrapolated from the neighbouring pressures of a sweep) chooses those
    first tests (:func:`_narrowed`): at ``near`` -+ NEAR_WIDTH, then the two midpoints of
    the bisection's path nearest the secant root of the overlap margin, one either side:
    when they bracket the limit, the 40 halvings find every point decided. A guess
    beyond the predicted turn is tried before the predicted turn itself: where one of its
    tests is apart, so is the predicted turn (the seam is not held), spared its test.

    ``pair``: (the two tubes' :class:`_Outline`, the seams' :class:`Held` by seam, this
    seam, the memo of :func:`_change`), to decide a held seam by the bound
    (:func:`_still_held`) where it can.
    """
    low_mirror, mirror = (-1.0 if lo_t.curl < 0 else 1.0), (-1.0 if hi_t.curl < 0 else 1.0)
    start, half = np.array([-0.5 * lo_t.w_eff_used, 0.0]), 0.5 * hi_t.w_eff_used
    placement = None
    if pair is not None and pair[0].valid and pair[1].valid:
        low_o, up_o, held, seam, changes = pair
        placement = _placement(lo_t, hi_t, rest)
        last = held.get(seam)
        allowed = AREA_TOLERANCE * min(low_o.area, up_o.area)
        if last is not None and _still_held(
            last, low_o.ring, up_o.ring, placement, allowed, changes
        ):
            return rest
    below = _placed(lower, low_mirror, np.array([1.0, 0.0]), start)

    def margin(turn: float) -> tuple[bool, float]:
        """(the outlines meet, overlap area less the tolerated area: > 0 where they meet)."""
        d = np.array([math.cos(turn), math.sin(turn)])
        above = _placed(upper, mirror, d, half * d)
        area = below.intersection(above).area
        allowed = AREA_TOLERANCE * min(below.area, above.area)
        return bool(area > allowed), (area - allowed) if area > 0.0 else math.nan

    sense = math.copysign(1.0, rest)
    far = sense * min(abs(rest) + 0.5 * math.pi, math.pi - 1e-3)
    apart, meet = sense * rest, sense * far  # positions along the sense: known apart / meeting
    far_meets = False
    narrow = near is not None and sense * (near - rest) > _BEYOND
    if near is not None and narrow:  # a guess beyond the predicted turn: tested first
        apart, meet, far_meets = _narrowed(
            lambda x: margin(sense * x),
            apart,
            meet,
            sense * near,
            lambda root: _midpoints(rest, far, sense, root),
        )
    if narrow and apart > sense * rest:
        # a turn beyond the predicted one was apart, so the predicted one is (the overlap
        # grows with the turn): not held, and its own test is spared
        if placement is not None:
            pair[2].pop(pair[3], None)
    elif placement is None:
        if margin(rest)[0]:
            return rest
    else:  # the overlap kept for the bound of the next pressure (pair: both outlines valid)
        d = np.array([math.cos(rest), math.sin(rest)])
        above = _placed(upper, mirror, d, half * d)
        common = below.intersection(above)
        area = common.area
        if area > AREA_TOLERANCE * min(below.area, above.area):
            count = int(shapely.get_num_coordinates(common))
            low_o, up_o = pair[0], pair[1]
            reach = _ring_reach(up_o.ring)
            held_now = Held(low_o.ring, up_o.ring, placement, reach, area, common.length, count)
            pair[2][pair[3]] = held_now
            return rest
        pair[2].pop(pair[3], None)
    if near is not None and not narrow:
        apart, meet, far_meets = _narrowed(
            lambda x: margin(sense * x),
            apart,
            meet,
            sense * near,
            lambda root: _midpoints(rest, far, sense, root),
        )
    if not far_meets and not margin(far)[0]:
        return math.nan
    lo, hi = rest, far
    for _ in range(BISECTION):  # the arithmetic of _midpoints
        mid = 0.5 * (lo + hi)
        x = sense * mid
        if x <= apart or x >= meet:
            closes = x >= meet
        else:
            closes = margin(mid)[0]
            if closes:
                meet = x
            else:
                apart = x
        lo, hi = (lo, mid) if closes else (mid, hi)
    return lo


def _midpoints(rest: float, far: float, sense: float, root: float) -> list[float]:
    """Positions along the sense of the bisection's midpoints were the limit at ``root``
    (a turn meets from ``root`` on): the arithmetic of :func:`_limit`'s bisection."""
    out = []
    lo, hi = rest, far
    for _ in range(BISECTION):
        mid = 0.5 * (lo + hi)
        x = sense * mid
        out.append(x)
        lo, hi = (lo, mid) if x >= root else (mid, hi)
    return out


def _narrowed(test, apart: float, meet: float, guess: float, path):
    """(apart, meet, a test met) after the tests that a guess of the limit chooses.

    ``test(x)``: (meets, margin or NaN where nothing overlaps) at position x along the
    sense; only positions strictly between ``apart`` and ``meet`` (the far end, untested)
    are tested. First at ``guess`` -+ NEAR_WIDTH (while fewer than two tests overlap, one
    more ten times wider on the side of the limit); then, up to NEAR_ROUNDS times, the
    secant root of the margin through the two tests closest to the limit, and the two
    points of the bisection's own path (``path(root)``: its midpoints, were the limit at
    root) closest to it on either side: once the one below is apart and the one above
    meets, every midpoint of the true path is decided.
    """
    tested: list[tuple[float, float]] = []  # (position, margin) of tests that overlap
    met = False

    def run(x: float) -> None:
        nonlocal apart, meet, met
        if not apart < x < meet:
            return
        meets, value = test(x)
        if meets:
            meet, met = x, True
        else:
            apart = x
        if math.isfinite(value):
            tested.append((x, value))

    width = NEAR_WIDTH
    for x in (guess - width, guess + width):
        run(x)
    for _ in range(NEAR_ROUNDS):
        if len(tested) < 2:  # one more test, ten times wider, on the side of the limit
            width *= 10.0
            run(guess - width if met else guess + width)
            continue
        (x0, f0), (x1, f1) = sorted(tested, key=lambda t: abs(t[1]))[:2]
        if f1 == f0:
            break
        root = x1 - f1 * (x1 - x0) / (f1 - f0)
        if not apart < root < meet:
            break
        open_ = [x for x in path(root) if apart < x < meet]
        lower = max((x for x in open_ if x < root), default=None)
        upper = min((x for x in open_ if x >= root), default=None)
        if lower is None and upper is None:
            break  # every midpoint decided
        for point in (lower, upper):
            if point is not None:
                run(point)
    return apart, meet, met

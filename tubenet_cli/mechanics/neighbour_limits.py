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
the lower |r - r_then| + its shift's change): the rings' own change, and scalars per
seam. |r - r_then| is bounded through the pressures between (:func:`_moved`: the bound
at the last pressure plus the change since its rings, rounded up), so one change of the
shared ring serves every held seam of a pressure. Shapely's validity of a ring (the
bound's premise, and that of an overlap kept) is asked only where it is one.

A seam that is not held is bisected, each midpoint decided by a test or by a test
already made on its side (the overlap grows with the turn): two tests on the
bisection's own path, either side of the limit, decide all 40 halvings, if a guess is
good to about their distance (~1e-12 rad). The roll-up carries per such seam its
:class:`Trail`: the roots of the last pressures (where the overlap margin crosses zero,
by the secant of the two tests either side) against the P* the tubes were drawn at, and
the margin's slope. The root is a smooth function of that P* (the outline is the drawn
profile's, scaled to W_eff; the chord, W_eff,used, keeps its proportion), so a cubic
through the last four guesses the next to ~1e-13 rad: the first test at the nearer of
the guess's two midpoints, then the pair about its Newton step (the slope carried), one
of which it is. In a dense sweep (outlines drawn from the interpolated profiles) the
other is decided by the first test's margin and the slope where their prediction clears
its guard (round-off, and SLOPE_TOLERANCE of the slope; the slope measured again every
SLOPE_AGE pressures, its drift checked, and used only at the trail's next pressure): one
shapely test a limit. The answers are the bisection's, to the bit (a dense sweep's,
where the guard holds: every one of the 10 000-step sweep's).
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

__all__ = ["closing_limits", "state_sheets", "Sheets", "Held", "Trail"]

BISECTION = 40
NEAR_WIDTH = 1e-9  # rad: the first two tests either side of a guessed limit
NEAR_ROUNDS = 6  # then pairs of tests on the bisection's path about a secant root
_BEYOND = 1e-6  # rad: a guess this far beyond the predicted turn is tested before it
SLOPE_SPAN = 1e-9  # rad: a root kept only where the tests either side are this close
TRAIL = 4  # roots a seam's Trail keeps: the cubic through them guesses the next
# a dense sweep's limit: the second test of its bracket decided by the first and the slope
SLOPE_AGE = 8  # pressures a measured slope serves before two tests measure it again
SLOPE_TOLERANCE = 1e-2  # relative error of the slope allowed for (4x what its drift says)
ROUND_GUARD = 1e-12  # x the tolerated area: the round-off allowed for in a margin, m^2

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


def _placed(ring: np.ndarray, direction: np.ndarray, middle: np.ndarray):
    """The outline ``ring`` (the curl side's mirror applied: :meth:`_Outline.mirrored`)
    turned to ``direction`` and shifted to ``middle``, as a valid shapely geometry
    (``network.overlap._polygon`` of the placed sheets: the same geometry, made by
    ``shapely.polygons``, without ``Polygon``'s checks of its argument). The rotation is
    one product of the whole ring, row by row the bits of the sheets' products apart."""
    c, s = direction.tolist()
    placed = ring @ np.array([[c, s], [-s, c]])  # the rotation's transpose, made so
    placed += middle  # in place: the same sums
    return make_valid(_polygon(placed))


_NO_HOLES = np.empty((0,), dtype=object)
_NO_INDICES = np.intc(0)


def _polygon(ring: np.ndarray):
    """``shapely.polygons(ring)`` of a closed (n, 2) ring: the same two calls of shapely's
    library (``linearrings``, NaN allowed, then ``polygons`` without holes), without its
    Python wrappers' checks of their arguments."""
    return shapely.lib.polygons(shapely.lib.linearrings(ring, _NO_INDICES), _NO_HOLES)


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
        latest: the rings of the last pressure whose change since then was bounded, and
            moved: those bounds (:func:`_moved`; None, 0: none yet, the rings then).
    """

    below: np.ndarray
    above: np.ndarray
    placement: tuple[float, float, float, float, float]
    reach: float
    common: float
    perimeter: float
    vertices: int
    latest: tuple[np.ndarray, np.ndarray] | None = None
    moved: tuple[float, float] = (0.0, 0.0)


@dataclass(slots=True)
class Trail:
    """What the last pressures measured at one seam that was not held: where the overlap
    margin (the overlap area less the tolerated area) crossed zero, by the secant of the
    two tests either side of each limit, and the margin's slope there.

    Attributes:
        slope: d(margin)/d(turn) along the sense of the seam's turn at the last root,
            m^2/rad (> 0: the overlap grows with the turn).
        points: up to TRAIL (the P* the upper tube was drawn at, the root, rad), the last
            pressure's last. A seam's outlines are drawn at that P* on chords in a
            proportion that a sweep changes smoothly, so its root is a smooth function of
            it: a cubic through the last four guesses the next (:func:`_trail_guess`).
        age: pressures since two tests either side of a limit measured the slope (0: the
            last pressure's).
        drift: the slope's relative change per pressure between its last two
            measurements (inf: not known).
    """

    slope: float
    points: tuple[tuple[float, float], ...]
    age: int = 0
    drift: float = math.inf


class _Outline:
    """A tube's drawn outline in its own frame: its ring (stiff, then soft reversed), the
    ring mirrored to a curl side (``_placed``'s argument), and, for the bound of a held
    seam, its area (the shoelace sum, the same for every placement) and whether shapely
    finds it valid; each made once, when first asked for."""

    __slots__ = ("ring", "dense", "_area", "_valid", "_mirrored")

    def __init__(self, sheets) -> None:
        stiff, soft = sheets
        ring = getattr(sheets, "ring", None)  # drawn as one ring (plot.ring_sheets)
        self.ring = np.concatenate([stiff, soft[::-1]]) if ring is None else ring
        # drawn from a dense sweep's interpolated profiles (only those give one ring)
        self.dense = ring is not None
        self._area: float | None = None
        self._valid: bool | None = None
        self._mirrored: dict[float, np.ndarray] = {}

    @property
    def area(self) -> float:
        if self._area is None:
            x, y = self.ring[:, 0], self.ring[:, 1]
            twice = float(x[:-1] @ y[1:] - y[:-1] @ x[1:]) + float(x[-1] * y[0] - y[-1] * x[0])
            self._area = 0.5 * abs(twice)
        return self._area

    @property
    def valid(self) -> bool:
        if self._valid is None:
            self._valid = bool(_polygon(self.ring).is_valid)
        return self._valid

    def mirrored(self, mirror: float) -> np.ndarray:
        """The ring with its y times ``mirror`` (+-1: exact)."""
        found = self._mirrored.get(mirror)
        if found is None:
            found = self._mirrored[mirror] = self.ring * [1.0, mirror]
        return found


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
    moved = ring - then
    np.abs(moved, out=moved)
    change = float((moved[:, 0] + moved[:, 1]).max())
    if memo is not None:
        memo[key] = change
    return change


def _moved(
    held: Held, below: np.ndarray, above: np.ndarray, memo: dict
) -> tuple[float, float] | None:
    """Upper bounds of how far the vertices of ``below`` and ``above`` are from those of
    ``held``'s rings (m; None: other shapes), by the triangle inequality through the rings
    of the pressures between: the bounds kept in ``held`` plus the change since its
    ``latest`` rings (:func:`_change`, by ``memo``: a sweep's held seams of one pressure
    share the rings before, so one change serves them all), rounded up. Updates ``held``."""
    latest = held.latest or (held.below, held.above)
    moved = held.moved
    if below is not latest[0] or above is not latest[1]:
        if below.shape != latest[0].shape or above.shape != latest[1].shape:
            return None
        step_below = 0.0 if below is latest[0] else _change(below, latest[0], memo)
        if above is below and latest[1] is latest[0]:  # one ring (identical tubes)
            step_above = step_below
        else:
            step_above = 0.0 if above is latest[1] else _change(above, latest[1], memo)
        # each sum rounded up (one part in 2^50: above its half ulp of rounding)
        moved = ((moved[0] + step_below) * _UP, (moved[1] + step_above) * _UP)
        held.latest, held.moved = (below, above), moved
    return moved


_UP = 1.0 + 2.0**-50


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
    changes: tuple[float, float] | None = None,
) -> bool:
    """The outlines ``below`` and ``above`` (valid rings in their own frames, as ``held``'s
    were) placed by ``placement`` overlap by more than ``allowed`` (m^2): by the bound of
    the module docstring, else False (not known). ``memo``: of :func:`_change`.
    ``changes``: upper bounds of the rings' change since ``held``'s (:func:`_moved`;
    None: measured here)."""
    low_mirror, shift, mirror, turn, half = placement
    low_then, shift_then, mirror_then, turn_then, half_then = held.placement
    if low_mirror != low_then or mirror != mirror_then:
        return False
    if changes is None:
        if below.shape != held.below.shape or above.shape != held.above.shape:
            return False
        changes = (_change(below, held.below, memo), _change(above, held.above, memo))
    moved_below = changes[0] + abs(shift - shift_then)
    swing = abs(turn - turn_then) * (held.reach + half_then) + abs(half - half_then)
    moved = max(moved_below, changes[1] + swing)
    # the rings shapely was given were placed by other arithmetic (round-off of ~1e-17 m)
    moved = moved * (1.0 + 1e-12) + 1e-15
    lost = moved * held.perimeter + 0.5 * math.pi * held.vertices * moved * moved
    return held.common * (1.0 - 1e-12) - lost > allowed * (1.0 + 1e-9)


def closing_limits(
    design: Design,
    state: PressureState,
    sheets: Sheets | None = None,
    near: np.ndarray | None = None,
    held: dict[int, Held | Trail] | None = None,
) -> np.ndarray:
    """Per interior seam, the turn (rad) at which its neighbours' outlines meet (module doc).

    Seams whose two tubes are drawn the same (same sheets, chords and curl sides) and
    turn the same have the same limit: found once. ``near``: per seam, a guess of the
    limit (NaN: none), which only spares tests (:func:`_limit`). ``held``: per seam, what
    shapely measured there at the last pressure (read and updated; a sweep carries it
    from one pressure to the next): the overlap of a held seam (:class:`Held`), which
    spares its test, or the margin's slope at a seam that was not (:class:`Trail`),
    which spares a test of its limit.
    """
    tubes, states = design.network.tubes, state.tubes
    if sheets is None:
        sheets = state_sheets(design, state)
    memo: dict[tuple, float] = {}
    outlines: dict[int, _Outline] = {}  # per drawn sheets
    own = []  # per tube, its outline
    for drawn in sheets:
        outline = outlines.get(id(drawn))
        if outline is None:
            outline = outlines[id(drawn)] = _Outline(drawn)
        own.append(outline)
    changes: dict[tuple[int, int], float] = {}  # _change of a ring since a held overlap
    guesses = None if near is None else np.asarray(near, float).tolist()
    out = []
    for k, rest in enumerate(np.asarray(state.chain.turns, float).tolist()[: len(tubes) - 1], 1):
        if rest == 0.0:
            out.append(math.nan)
            continue
        lo_t, hi_t = states[k - 1], states[k]
        key: tuple = (id(own[k - 1]), id(own[k]), lo_t.w_eff_used, hi_t.w_eff_used)
        key += (lo_t.curl < 0, hi_t.curl < 0, rest)
        found = memo.get(key)
        if found is None:
            guess = None if guesses is None else guesses[k - 1]
            if guess is not None and not math.isfinite(guess):
                guess = None
            pair = None if held is None else (held, k, changes)
            found = memo[key] = _limit(own[k - 1], own[k], lo_t, hi_t, rest, guess, pair)
        out.append(found)
    return np.array(out, dtype=float)


def _limit(
    lower: _Outline, upper: _Outline, lo_t, hi_t, rest: float, near: float | None = None, pair=None
) -> float:
    """The closing limit of one seam between tubes drawn ``lower`` and ``upper`` (NaN: none).

    The bisection from [rest, far]. The overlap grows with the turn (the upper tube
    swings into the lower one), so a turn known not to meet decides every bisection
    point before it and a turn known to meet every point beyond it, without a test: the
    same 40 halvings and the same answer whichever turns were tested first. A guess of
    the limit chooses those first tests (:func:`_narrowed`), so that the tests either
    side of the limit are the two midpoints of the bisection's path that bracket it: then
    the 40 halvings find every point decided. The guess: the seam's :class:`Trail`
    extrapolated to this pressure (:func:`_trail_guess`), else ``near`` (e.g.
    extrapolated from the limits of the neighbouring pressures of a sweep). A guess
    beyond the predicted turn is tried before the predicted turn itself: where one of its
    tests is apart, so is the predicted turn (the seam is not held), spared its test.

    ``pair``: (what the last pressure measured per seam, this seam, the memo of
    :func:`_change`), read and updated: a held seam's :class:`Held`, to decide it by the
    bound (:func:`_still_held`) where it can, or the :class:`Trail` of a seam that was not.
    """
    last = None if pair is None else pair[0].get(pair[1])
    # validity (shapely's test, once a ring) only where it is the premise of what is kept
    if pair is not None and isinstance(last, Held) and lower.valid and upper.valid:
        changes = _moved(last, lower.ring, upper.ring, pair[2])
        if changes is not None:
            allowed = AREA_TOLERANCE * min(lower.area, upper.area)
            placement = _placement(lo_t, hi_t, rest)
            if _still_held(last, lower.ring, upper.ring, placement, allowed, None, changes):
                return rest
    low_mirror, mirror = (-1.0 if lo_t.curl < 0 else 1.0), (-1.0 if hi_t.curl < 0 else 1.0)
    start, half = np.array([-0.5 * lo_t.w_eff_used, 0.0]), 0.5 * hi_t.w_eff_used
    trail = last if isinstance(last, Trail) else None
    drawn = _drawn_p_star(hi_t.p_star)
    guess = None if trail is None else _trail_guess(trail, drawn)
    if guess is None:
        guess = near
    below = _placed(lower.mirrored(low_mirror), np.array([1.0, 0.0]), start)
    ring = upper.mirrored(mirror)
    guard = None  # a dense sweep's round-off guard of a margin decided by the slope, m^2
    if trail is not None and lower.dense and upper.dense and _slope_current(trail, drawn):
        guard = ROUND_GUARD * AREA_TOLERANCE * below.area
    sense = math.copysign(1.0, rest)
    tested: list[tuple[float, float]] = []  # (position along the sense, margin) of each test

    def margin(turn: float) -> tuple[bool, float]:
        """(the outlines meet, overlap area less the tolerated area: > 0 where they meet)."""
        d = np.array([math.cos(turn), math.sin(turn)])
        above = _placed(ring, d, half * d)
        area = below.intersection(above).area
        allowed = AREA_TOLERANCE * min(below.area, above.area)
        value = (area - allowed) if area > 0.0 else math.nan
        if area > 0.0:
            tested.append((sense * turn, value))
        return bool(area > allowed), value

    far = sense * min(abs(rest) + 0.5 * math.pi, math.pi - 1e-3)
    apart, meet = sense * rest, sense * far  # positions along the sense: known apart / meeting
    far_meets = False

    paths: list[tuple[float, float, float]] = []  # each path(root) walked: _path's

    def path(root: float) -> tuple[float, float]:
        walked = _path(rest, far, sense, root)
        paths.append(walked)
        return walked[0], walked[1]

    def narrowed(guess: float) -> tuple[float, float, bool]:
        return _narrowed(
            lambda x: margin(sense * x),
            apart,
            meet,
            sense * guess,
            path,
            None if trail is None else trail.slope,
            tested,
            guard,
        )

    narrow = guess is not None and sense * (guess - rest) > _BEYOND
    if guess is not None and narrow:  # a guess beyond the predicted turn: tested first
        apart, meet, far_meets = narrowed(guess)
    if narrow and apart > sense * rest:
        # a turn beyond the predicted one was apart, so the predicted one is (the overlap
        # grows with the turn): not held, and its own test is spared
        pass
    elif pair is None or not (lower.valid and upper.valid):
        if margin(rest)[0]:
            return rest
    else:  # the overlap kept for the bound of the next pressure (pair: both outlines valid)
        placement = _placement(lo_t, hi_t, rest)
        d = np.array([math.cos(rest), math.sin(rest)])
        above = _placed(ring, d, half * d)
        common = below.intersection(above)
        area = common.area
        if area > AREA_TOLERANCE * min(below.area, above.area):
            count = int(shapely.get_num_coordinates(common))
            reach = _ring_reach(upper.ring)
            held_now = Held(lower.ring, upper.ring, placement, reach, area, common.length, count)
            pair[0][pair[1]] = held_now
            return rest
    if guess is not None and not narrow:
        apart, meet, far_meets = narrowed(guess)
    if not far_meets and not margin(far)[0]:
        if pair is not None:
            pair[0].pop(pair[1], None)
        return math.nan
    # a path walked whose two midpoints nearest its root are decided, the one below apart
    # and the one above meeting, is the bisection's own (every midpoint of it decided
    # alike): its last turn apart is the answer, without the halvings walked again
    lo = next((end for below, above, end in paths if apart >= below and meet <= above), None)
    if lo is None:
        lo = _bisection(rest, far, apart, meet, lambda turn: margin(turn)[0])
    if pair is not None:  # not held: the root and the slope kept for the next pressure
        pair[0].pop(pair[1], None)
        kept = () if trail is None else trail.points[1 - TRAIL :]
        found = _root(tested)
        if found is not None:  # two tests either side: the slope measured
            root, slope = found
            drift = math.inf if trail is None else abs(slope - trail.slope) / slope
            drift /= 1 if trail is None else trail.age + 1
            pair[0][pair[1]] = Trail(slope, (*kept, (drawn, sense * root)), 0, drift)
        elif trail is not None and tested:  # one test and the slope: its Newton step
            x, value = min(tested, key=lambda t: abs(t[1]))
            if abs(x - sense * lo) <= SLOPE_SPAN:
                root = x - value / trail.slope
                point = (drawn, sense * root)
                pair[0][pair[1]] = Trail(trail.slope, (*kept, point), trail.age + 1, trail.drift)
    return lo


def _bisection(rest: float, far: float, apart: float, meet: float, meets) -> float:
    """The last turn apart of the 40 halvings of [rest, far] (rad): each midpoint decided
    by its position along the sense (at or before ``apart``: apart; at or beyond ``meet``:
    meets) or else by ``meets(turn)``, which moves them."""
    sense = math.copysign(1.0, rest)
    lo, hi = rest, far
    for _ in range(BISECTION):  # the arithmetic of _bracket
        mid = 0.5 * (lo + hi)
        x = sense * mid
        if x <= apart or x >= meet:
            closes = x >= meet
        else:
            closes = meets(mid)
            if closes:
                meet = x
            else:
                apart = x
        lo, hi = (lo, mid) if closes else (mid, hi)
    return lo


def _drawn_p_star(p_star: float) -> float:
    """The P* a tube's sheets are drawn at (``network.plot.tube_sheets`` rounds it to 9
    digits: its profile, and so the outline's shape, is that P*'s); NaN for none."""
    return float(f"{p_star:.9g}") if p_star > 0 else math.nan


def _trail_guess(trail: Trail, drawn: float) -> float | None:
    """The limit guessed at the drawn P* ``drawn``: the cubic through the trail's TRAIL
    roots (Lagrange's form), evaluated there; None where the trail is shorter, two of its
    P* are the same or the guess is not a number."""
    points = trail.points
    xs = [x for x, _ in points]
    if len(points) < TRAIL or not math.isfinite(drawn) or len({*xs, drawn}) <= TRAIL:
        return None
    guess = 0.0
    for i, (x_i, y_i) in enumerate(points):
        term = y_i
        for j, x_j in enumerate(xs):
            if j != i:
                term *= (drawn - x_j) / (x_i - x_j)
        guess += term
    return guess if math.isfinite(guess) else None


def _slope_current(trail: Trail, drawn: float) -> bool:
    """The trail's slope may decide a test at the drawn P* ``drawn``: measured fewer than
    SLOPE_AGE limits ago, its drift times its age under a quarter of SLOPE_TOLERANCE, and
    this pressure the next of the trail's (its step in the drawn P* at most twice the
    trail's last: no pressures passed unseen, e.g. while the seam was held or unrolled)."""
    if trail.age >= SLOPE_AGE or not trail.drift * (trail.age + 1) <= 0.25 * SLOPE_TOLERANCE:
        return False
    if len(trail.points) < 2:
        return False
    (before, _), (last, _) = trail.points[-2:]
    return 0.0 < abs(drawn - last) <= 2.0 * abs(last - before)


def _root(tested: list[tuple[float, float]]) -> tuple[float, float] | None:
    """(where the margin crosses zero, along the sense; its slope there, m^2/rad): the
    secant through the last test apart and the first that meets, where they are within
    SLOPE_SPAN of each other and the secant rises; else None."""
    apart = max((t for t in tested if t[1] <= 0.0), default=None)
    meets = min((t for t in tested if t[1] > 0.0), default=None)
    if apart is None or meets is None or not 0.0 < meets[0] - apart[0] <= SLOPE_SPAN:
        return None
    slope = (meets[1] - apart[1]) / (meets[0] - apart[0])
    if not (math.isfinite(slope) and slope > 0.0):
        return None
    return apart[0] - apart[1] / slope, slope


def _bracket(rest: float, far: float, sense: float, root: float) -> tuple[float, float]:
    """Positions along the sense of the bisection's midpoints closest to ``root`` on either
    side (below it, at or above it; -+inf for none), were the limit at ``root`` (a turn
    meets from ``root`` on): the arithmetic of :func:`_limit`'s bisection. Each midpoint
    lies between the last below and the last above, so those are the closest."""
    below, above, _ = _path(rest, far, sense, root)
    return below, above


def _path(rest: float, far: float, sense: float, root: float) -> tuple[float, float, float]:
    """:func:`_bracket`'s two positions and the bisection's answer (its last turn apart,
    rad) on that path. Where the midpoint below is known apart and the one above known
    to meet, :func:`_bisection` walks this path (each midpoint decided by its position:
    at or before the one below, or at or beyond the one above) to this answer."""
    below, above = -math.inf, math.inf
    lo, hi = rest, far
    for _ in range(BISECTION):
        mid = 0.5 * (lo + hi)
        x = sense * mid
        if x >= root:
            hi, above = mid, x
        else:
            lo, below = mid, x
    return below, above, lo


def _narrowed(
    test,
    apart: float,
    meet: float,
    guess: float,
    path,
    slope: float | None = None,
    tested: list[tuple[float, float]] | None = None,
    guard: float | None = None,
) -> tuple[float, float, bool]:
    """(apart, meet, a test met) after the tests that a guess of the limit chooses.

    ``test(x)``: (meets, margin or NaN where nothing overlaps) at position x along the
    sense; only positions strictly between ``apart`` and ``meet`` (the far end, untested)
    are tested. ``path(root)``: the bisection's own two midpoints closest to root on
    either side, were the limit at root (:func:`_bracket`): once the true path's one below
    the limit is apart and its one above meets, every midpoint of the true path is
    decided. With ``slope`` (the margin's slope along the sense, e.g. measured at the
    last pressure) the first test is at the nearer to the guess of its path's two, then at
    the two of its Newton step's path; without, at ``guess`` -+ NEAR_WIDTH (while fewer
    than two tests overlap, one more ten times wider on the side of the limit). Then, up
    to NEAR_ROUNDS times, the secant root of the margin through the two tests closest to
    the limit, and its path's two. ``tested``: the list to which ``test`` appends
    (position, margin) where the outlines overlap (None: ``test`` does not, a list is made
    here). ``guard`` (a dense sweep's, m^2): a point of the Newton step's pair is decided
    without a test where the margin predicted there from the first test and ``slope``
    exceeds ``guard`` plus SLOPE_TOLERANCE of its change from the first test's.
    """
    probe = test
    if tested is None:
        own: list[tuple[float, float]] = []
        tested = own

        def probe(x: float) -> tuple[bool, float]:
            meets, value = test(x)
            if math.isfinite(value):
                own.append((x, value))
            return meets, value

    met = False

    def run(x: float | None) -> None:
        nonlocal apart, meet, met
        if x is None or not apart < x < meet:
            return
        meets, _ = probe(x)
        if meets:
            meet, met = x, True
        else:
            apart = x

    def around(root: float) -> tuple[float | None, float | None]:
        """The midpoints of ``path(root)`` closest to ``root`` (below, at or above) where
        they are open (strictly between apart and meet), else None."""
        below, above = path(root)
        return (below if apart < below < meet else None), (above if apart < above < meet else None)

    width = NEAR_WIDTH
    if slope is not None:  # a Newton step from the first test
        guessed = path(guess)
        below, above = (x if apart < x < meet else None for x in guessed)
        first = min(
            (x for x in (below, above) if x is not None), key=lambda x: abs(x - guess), default=None
        )
        run(first)
        if first is not None and tested and tested[-1][0] == first:
            value = tested[-1][1]
            root = first - value / slope
            if apart < root < meet:
                # the guess's pair where the root lies between them (the same path)
                pair = guessed if guessed[0] < root <= guessed[1] else path(root)
                for point in pair:
                    if not apart < point < meet:
                        continue
                    # a dense sweep's: decided by the slope where the margin's sign is
                    # beyond its round-off and the slope's error (SLOPE_TOLERANCE)
                    predicted = value + slope * (point - first)
                    if guard is not None and abs(predicted) > guard + SLOPE_TOLERANCE * abs(
                        predicted - value
                    ):
                        if predicted > 0.0:
                            meet, met = point, True
                        else:
                            apart = point
                    else:
                        run(point)
                if apart >= pair[0] and meet <= pair[1]:
                    return apart, meet, met  # the true path's two: every midpoint decided
    else:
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
        lower, upper = around(root)
        if lower is None and upper is None:
            break  # every midpoint decided
        for point in (lower, upper):
            run(point)
    return apart, meet, met

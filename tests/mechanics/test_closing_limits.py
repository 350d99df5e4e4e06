"""Closing limits with a guess (``neighbour_limits._limit``): the plain bisection's answer,
to the bit, in fewer overlap tests (issue 24, the sweep rows).

The reference here is the bisection written out again: 40 halvings of [rest, far], every
midpoint tested by shapely, no test skipped; the guesses are those a sweep makes (a
parabola through the limits of the three pressures below, ``roll_up._extrapolated``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely.geometry import Polygon
from shapely.validation import make_valid

from tests.mechanics.test_roll_up_fast_path import four_tube_grab_release
from tubenet_cli.mechanics import neighbour_limits
from tubenet_cli.mechanics.neighbour_limits import closing_limits, state_sheets
from tubenet_cli.mechanics.roll_up import _extrapolated


@pytest.fixture(scope="module")
def sweep():
    """The 4-tube grab-release network, rolled, over a fine sweep (30 steps of 0.1 %)."""
    return four_tube_grab_release(np.geomspace(60e3, 61.8e3, 30))


def _outline(sheets, mirror, turn, centre):
    d = np.array([math.cos(turn), math.sin(turn)])
    rot = np.array([[d[0], -d[1]], [d[1], d[0]]])
    stiff, soft = ((s * [1.0, mirror]) @ rot.T + centre * d for s in sheets)
    return make_valid(Polygon(np.concatenate([stiff, soft[::-1]])))


def _plain(design, state, k: int) -> float:
    """Seam k's limit by the bisection written out (module docstring)."""
    sheets = state_sheets(design, state)
    lo_t, hi_t = state.tubes[k - 1], state.tubes[k]
    below = _outline(sheets[k - 1], -1.0 if lo_t.curl < 0 else 1.0, 0.0, -0.5 * lo_t.w_eff_used)

    def meets(turn):
        above = _outline(sheets[k], -1.0 if hi_t.curl < 0 else 1.0, turn, 0.5 * hi_t.w_eff_used)
        return below.intersection(above).area > 0.02 * min(below.area, above.area)

    rest = float(state.chain.turns[k - 1])
    if meets(rest):
        return rest
    far = math.copysign(min(abs(rest) + 0.5 * math.pi, math.pi - 1e-3), rest)
    if not meets(far):
        return math.nan
    lo, hi = rest, far
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if meets(mid) else (mid, hi)
    return lo


def test_guessed_limits_are_the_plain_bisection_in_fewer_tests(sweep, monkeypatch):
    design, prediction = sweep
    placed, limit = neighbour_limits._placed, neighbour_limits._limit
    tests = {"n": 0}
    found: list[tuple[float, float, int]] = []  # (limit, rest turn, overlap tests)

    def counting(*args):
        tests["n"] += 1
        return placed(*args)

    def recording(lower, upper, lo_t, hi_t, rest, near=None, pair=None):
        before = tests["n"]
        out = limit(lower, upper, lo_t, hi_t, rest, near, pair)
        found.append((out, rest, tests["n"] - before - 1))  # less the lower tube's outline
        return out

    monkeypatch.setattr(neighbour_limits, "_placed", counting)
    monkeypatch.setattr(neighbour_limits, "_limit", recording)
    seen: list[np.ndarray] = []
    used = []
    for i, state in enumerate(prediction.states):
        found.clear()
        limits = closing_limits(design, state, near=_extrapolated(seen))
        seen[:] = [*seen[-2:], limits]
        plain = [_plain(design, state, k) for k in range(1, len(state.tubes))]
        assert np.array_equal(limits, plain, equal_nan=True)  # to the bit
        bisected = [n for out, rest, n in found if math.isfinite(out) and out != rest]
        assert bisected  # the guesses are tried
        if i >= 3:  # a parabola through three limits
            used += bisected
    # the plain bisection: 42 tests a limit; here 4 (the predicted turn spared: a test of
    # the guess beyond it was apart)
    assert max(used) <= 8 and np.mean(used) <= 4.2


def test_a_far_guess_costs_tests_not_bits(sweep):
    design, prediction = sweep
    state = prediction.states[-1]
    exact = closing_limits(design, state)
    for shift in (1e-12, -4e-10, 7e-8, -3e-5, 0.2, -1.0):
        assert np.array_equal(
            closing_limits(design, state, near=exact + shift), exact, equal_nan=True
        )


def test_held_seams_decided_by_the_bound_are_the_same_limits(monkeypatch):
    """The last overlaps carried from pressure to pressure (``Held``) spare shapely tests,
    not bits: the limits of every pressure equal those found without them."""
    design, prediction = four_tube_grab_release(np.geomspace(150e3, 153e3, 30))  # held
    placed = neighbour_limits._placed
    tests = {"n": 0}

    def counting(*args):
        tests["n"] += 1
        return placed(*args)

    monkeypatch.setattr(neighbour_limits, "_placed", counting)
    held: dict = {}
    spared = 0
    for state in prediction.states:
        before = tests["n"]
        plain = closing_limits(design, state)
        alone = tests["n"] - before
        with_held = closing_limits(design, state, held=held)
        assert np.array_equal(with_held, plain, equal_nan=True)  # to the bit
        spared += alone - (tests["n"] - before - alone)
        assert np.array_equal(plain, state.chain.turns)  # every seam held here
    assert set(held) == {1, 2, 3}  # their overlaps kept
    assert spared >= 2 * (len(prediction.states) - 3)  # a held seam: its two outlines


def test_the_bound_of_a_held_seam_never_claims_an_overlap_that_shapely_denies():
    """Outlines changed in their own frames by up to delta, their placement changed (the
    upper one turned away and both shifted): where ``_still_held`` says they still overlap
    by more than the allowed area, shapely's intersection of the placed outlines says so
    too; small changes are decided (not a bound that never decides), and the bound's
    terms are needed: among the changes denied by shapely are some that the bound without
    its loss term, or without its turn term, would have claimed held."""
    from shapely import polygons

    from tubenet_cli.mechanics.neighbour_limits import (
        Held,
        _placed,
        _ring_reach,
        _still_held,
    )

    rng = np.random.default_rng(7)
    t = np.linspace(0.0, math.pi, 120)
    stiff = np.column_stack([-np.cos(t), -0.3 * np.sin(t)]) * 0.005  # a tube's sheets, m
    soft = np.column_stack([np.cos(t), np.sin(t)])[::-1] * 0.005

    def ring(sheets):
        return np.concatenate([sheets[0], sheets[1][::-1]])

    def placed(sheets, placement):
        low_mirror, shift, mirror, turn, half = placement
        d = np.array([math.cos(turn), math.sin(turn)])
        own = ring(sheets)
        below = _placed(own * [1.0, low_mirror], np.array([1.0, 0.0]), np.array([shift, 0.0]))
        return below, _placed(own * [1.0, mirror], d, half * d)

    sheets = (stiff, soft)
    then = (1.0, -0.0048, 1.0, 0.2, 0.0048)  # the outlines overlap by a sliver at the hinge
    common = placed(sheets, then)
    common = common[0].intersection(common[1])
    assert common.area > 0
    own = ring(sheets)
    held = Held(own, own, then, _ring_reach(own), common.area, common.length, 400)
    decided = denied = 0
    needed = {"loss": 0, "turn": 0}
    for fraction in (0.5, 0.9, 0.99, 0.999):
        allowed = fraction * common.area
        for scale in (1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4):
            for i in range(20):
                jitter = 0.0 if i % 2 else 0.5 * scale  # every other move: a turn alone
                moved = tuple(s + rng.uniform(-jitter, jitter, s.shape) for s in sheets)
                turn = then[3] - rng.uniform(0.0, 0.5 * scale / 0.005)  # opened: less overlap
                shift = then[1] - rng.uniform(0.0, jitter)
                now = (1.0, shift, 1.0, turn, then[4] + rng.uniform(0.0, jitter))
                below, above = placed(moved, now)
                if not (below.is_valid and above.is_valid and polygons(ring(moved)).is_valid):
                    continue  # the bound is for valid outlines (closing_limits checks)
                area = below.intersection(above).area
                says = _still_held(held, ring(moved), ring(moved), now, allowed)
                if says:
                    decided += 1
                    assert area > allowed
                if area <= allowed:
                    denied += 1
                    no_turn = (*now[:3], then[3], now[4])  # the turn's change left out
                    needed["turn"] += _still_held(held, ring(moved), ring(moved), no_turn, allowed)
                    lossless = Held(own, own, then, held.reach, common.area, 0.0, 0)
                    needed["loss"] += _still_held(lossless, ring(moved), ring(moved), now, allowed)
    assert decided >= 240 and denied >= 20
    assert needed["loss"] >= 1 and needed["turn"] >= 1
    far = (1.0, then[1] - 1e-3, 1.0, then[3], then[4])
    assert not _still_held(held, own, own, far, 0.5 * common.area)  # a big move
    flipped = (-1.0, *then[1:])
    assert not _still_held(held, own, own, flipped, 0.0)  # another curl side: not known


def test_a_guess_beyond_a_held_seam_still_finds_it_held():
    """A guess beyond the predicted turn is tested first (its tests can spare the predicted
    turn's); where the seam is held all of them meet, and the predicted turn is the limit."""
    design, prediction = four_tube_grab_release(np.geomspace(150e3, 153e3, 3))  # held
    for state in prediction.states:
        turns = np.asarray(state.chain.turns)
        for shift in (1e-5, 0.05, 0.3):
            near = turns + np.sign(turns) * shift
            for held in (None, {}):
                limits = closing_limits(design, state, near=near, held=held)
                assert np.array_equal(limits, turns)  # every seam held here


def _limits_plain(design, state, sheets) -> list[float]:
    """Every seam's limit by the bisection written out, with the given drawn sheets."""
    out = []
    for k in range(1, len(state.tubes)):
        lo_t, hi_t = state.tubes[k - 1], state.tubes[k]
        shift = -0.5 * lo_t.w_eff_used
        below = _outline(sheets[k - 1], -1.0 if lo_t.curl < 0 else 1.0, 0.0, shift)
        mirror, half = -1.0 if hi_t.curl < 0 else 1.0, 0.5 * hi_t.w_eff_used

        def meets(turn, below=below, k=k, mirror=mirror, half=half):
            above = _outline(sheets[k], mirror, turn, half)
            return below.intersection(above).area > 0.02 * min(below.area, above.area)

        rest = float(state.chain.turns[k - 1])
        if rest == 0.0:
            out.append(math.nan)
            continue
        if meets(rest):
            out.append(rest)
            continue
        far = math.copysign(min(abs(rest) + 0.5 * math.pi, math.pi - 1e-3), rest)
        if not meets(far):
            out.append(math.nan)
            continue
        lo, hi = rest, far
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            lo, hi = (lo, mid) if meets(mid) else (mid, hi)
        out.append(lo)
    return out


def _as_rings(sheets):
    """The drawn sheets as a dense sweep's interpolated profiles give them (one ring)."""
    from tubenet_cli.network.plot import RingSheets

    out = []
    for stiff, soft in sheets:
        ring = RingSheets((stiff, soft))
        ring.ring = np.concatenate([stiff, soft[::-1]])
        out.append(ring)
    return out


@pytest.fixture(scope="module")
def fine_sweep():
    """The 4-tube grab-release network over 40 steps of 0.04 % (a 10 000-step sweep's)."""
    return four_tube_grab_release(np.geomspace(60e3, 61e3, 40))


@pytest.mark.parametrize("dense", [False, True])
def test_a_seams_trail_gives_the_plain_bisection_in_fewer_tests(fine_sweep, monkeypatch, dense):
    """A sweep's carried trails (``Trail``: roots by the drawn P*, the margin's slope): the
    limits of the plain bisection to the bit, in two overlap tests a bisected limit once
    four roots are known; a dense sweep's (outlines drawn as one ring), mostly one: the
    second test of the bracket decided by the first and the slope."""
    design, prediction = fine_sweep
    placed, limit = neighbour_limits._placed, neighbour_limits._limit
    tests = {"n": 0}
    found: list[tuple[float, float, int]] = []

    def counting(*args):
        tests["n"] += 1
        return placed(*args)

    def recording(lower, upper, lo_t, hi_t, rest, near=None, pair=None):
        before = tests["n"]
        out = limit(lower, upper, lo_t, hi_t, rest, near, pair)
        found.append((out, rest, tests["n"] - before - 1))
        return out

    monkeypatch.setattr(neighbour_limits, "_placed", counting)
    monkeypatch.setattr(neighbour_limits, "_limit", recording)
    held: dict = {}
    seen: list[np.ndarray] = []
    used = []
    for i, state in enumerate(prediction.states):
        found.clear()
        sheets = state_sheets(design, state)
        if dense:
            sheets = _as_rings(sheets)
        limits = closing_limits(design, state, sheets, near=_extrapolated(seen), held=held)
        seen[:] = [*seen[-2:], limits]
        assert np.array_equal(limits, _limits_plain(design, state, sheets), equal_nan=True)
        bisected = [n for out, rest, n in found if math.isfinite(out) and out != rest]
        assert bisected
        if i >= 5:  # four roots in the trail
            used += bisected
    assert any(isinstance(v, neighbour_limits.Trail) for v in held.values())
    if dense:  # the slope measured again every SLOPE_AGE pressures: two tests then
        assert np.mean(used) <= 1.3 and min(used) == 1
    else:
        assert max(used) <= 3 and np.mean(used) <= 2.1


def _synthetic(root: float, slope: float, bend: float, noise: float):
    """A margin along the sense: rising through ``root``, bent, with a round-off-like
    noise of up to ``noise`` (the same at the same x); (meets, margin) as ``_limit``'s."""

    def test(x: float) -> tuple[bool, float]:
        d = x - root
        value = slope * d + bend * d * d + noise * math.sin(1e15 * x)
        return value > 0.0, value

    return test


def _solved(test, rest, far, guess, slope, guard):
    """``_limit``'s path with the synthetic ``test``: the guess's tests, the bisection."""
    sense = math.copysign(1.0, rest)
    calls = {"n": 0}

    def counted(x):
        calls["n"] += 1
        return test(x)

    apart, meet, _ = neighbour_limits._narrowed(
        counted,
        sense * rest,
        sense * far,
        sense * guess,
        lambda root: neighbour_limits._bracket(rest, far, sense, root),
        slope,
        None,
        guard,
    )
    out = neighbour_limits._bisection(rest, far, apart, meet, lambda t: counted(sense * t)[0])
    return out, calls["n"]


def _plain_bisection(test, rest, far):
    sense = math.copysign(1.0, rest)
    return neighbour_limits._bisection(
        rest, far, sense * rest, sense * far, lambda t: test(sense * t)[0]
    )


def test_the_guessed_tests_give_the_bisections_answer_for_any_guess_and_slope():
    """Random roots, guesses (1e-15 ... 1 rad off), slopes (right, 1 % off, wrong by 10x,
    none) and both senses: the bisection's answer every time (the bracket logic decides a
    midpoint only where a test, or the guarded slope, has)."""
    rng = np.random.default_rng(24)
    counts = []
    for _ in range(400):
        sense = rng.choice([-1.0, 1.0])
        rest = sense * rng.uniform(0.2, 1.5)
        far = sense * min(abs(rest) + 0.5 * math.pi, math.pi - 1e-3)
        root = sense * rng.uniform(abs(rest) + 1e-3, abs(far) - 1e-3)  # along the sense
        slope = 10.0 ** rng.uniform(-6, -4)
        test = _synthetic(sense * root, slope, slope * rng.uniform(-0.3, 0.3), 1e-21)
        off = sense * 10.0 ** rng.uniform(-15, 0) * rng.choice([-1.0, 1.0])
        guess = root + off
        given = rng.choice([None, slope, slope * 1.001, slope * 10.0, slope / 10.0])
        guard = rng.choice([None, 1e-18])
        if given is not None and given != slope * 1.001:
            guard = None  # the guard is for slopes within SLOPE_TOLERANCE
        out, n = _solved(test, rest, far, guess, given, guard)
        assert out == _plain_bisection(test, rest, far)
        counts.append(n)
    assert np.median(counts) <= 4  # the guesses are used, not a bisection of every midpoint


def test_the_slope_decides_a_test_only_within_its_guard(monkeypatch):
    """A dense sweep's second test of the bracket decided by the first and the slope: with
    slopes up to SLOPE_TOLERANCE / 4 off and margins with round-off below the guard, the
    bisection's answer every time, mostly from one test; where the limit lies 1e-16 ...
    1e-14 rad from the second test's midpoint (its margin within the slope's error), the
    guard sends it to a test; loosened (no tolerance for the slope, no guard), some of
    those answers change."""
    rng = np.random.default_rng(9)
    rest, far, sense = -1.4, -1.4 - 0.5 * math.pi, -1.0
    tolerance = neighbour_limits.SLOPE_TOLERANCE
    ones = 0
    for _ in range(200):  # limits anywhere: one test, mostly
        root = rng.uniform(1.6, 2.4)  # along the sense
        slope = 2.5e-5 * rng.uniform(0.5, 2.0)
        test = _synthetic(root, slope, 0.0, 1e-21)
        given = slope * (1.0 + rng.uniform(-0.25, 0.25) * tolerance)
        guess = sense * (root + rng.uniform(-3e-13, 3e-13))
        out, n = _solved(test, rest, far, guess, given, 1e-18)
        assert out == _plain_bisection(test, rest, far)
        ones += n == 1
    assert ones >= 150
    close = []
    for _ in range(200):  # limits next to the second test's midpoint
        below, above = neighbour_limits._bracket(rest, far, sense, rng.uniform(1.6, 2.4))
        delta = 10.0 ** rng.uniform(-16, -14)
        upper = rng.random() < 0.5
        root = above - delta if upper else below + delta
        slope = 2.5e-5 * rng.uniform(0.5, 2.0)
        test = _synthetic(root, slope, 0.0, 1e-22)
        given = slope * (1.0 + rng.uniform(-0.25, 0.25) * tolerance)
        first = below if upper else above  # tested first: the other one
        close.append((test, sense * first, given))
    for test, guess, given in close:
        out, n = _solved(test, rest, far, guess, given, 1e-18)
        assert out == _plain_bisection(test, rest, far)
    monkeypatch.setattr(neighbour_limits, "SLOPE_TOLERANCE", 0.0)
    wrong = sum(
        _solved(test, rest, far, guess, given, 0.0)[0] != _plain_bisection(test, rest, far)
        for test, guess, given in close
    )
    assert wrong >= 10


def test_a_slope_serves_only_the_next_pressures_of_its_trail():
    """The slope decides a test only while it is fresh (age, drift) and the pressure is the
    trail's next: after a jump in the drawn P* (pressures passed unseen) two tests again."""
    from tubenet_cli.mechanics.neighbour_limits import SLOPE_AGE, Trail, _slope_current

    points = ((50.0, -2.0), (50.01, -2.001), (50.02, -2.002), (50.03, -2.003))
    fresh = Trail(2.5e-5, points, 0, 1e-4)
    assert _slope_current(fresh, 50.04)
    assert not _slope_current(fresh, 50.5)  # a gap
    assert not _slope_current(fresh, 50.03)  # the same P* again
    assert not _slope_current(Trail(2.5e-5, points, SLOPE_AGE, 1e-4), 50.04)  # old
    assert not _slope_current(Trail(2.5e-5, points, 0, math.inf), 50.04)  # drift unknown
    assert not _slope_current(Trail(2.5e-5, points[-1:], 0, 1e-4), 50.04)  # one point

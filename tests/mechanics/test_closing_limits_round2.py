"""Closing limits, round 2 of issue 24 (``neighbour_limits``): the bisection's walked path
reused as its answer, a held seam's ring change bounded through the pressures between,
and shapely's validity asked only where it is a premise: the same limits, fewer calls."""

from __future__ import annotations

import math

import numpy as np

from tests.mechanics.test_closing_limits import (
    _as_rings,
    _limits_plain,
    _plain_bisection,
    _synthetic,
)
from tests.mechanics.test_roll_up_fast_path import four_tube_grab_release
from tubenet_cli.mechanics import neighbour_limits
from tubenet_cli.mechanics.neighbour_limits import (
    Held,
    _change,
    _moved,
    _path,
    closing_limits,
    state_sheets,
)
from tubenet_cli.mechanics.roll_up import _extrapolated


def test_a_decided_path_is_the_bisections_answer():
    """Random limits and roots (the root a path is walked to: the limit, or off by 1e-15
    ... 1 rad): where the path's two midpoints are decided as the true limit says (the one
    below apart, the one above meeting), its answer is the bisection's; the path to the
    true limit always is (its midpoints either side of it)."""
    rng = np.random.default_rng(5)
    reused = 0
    for _ in range(400):
        sense = rng.choice([-1.0, 1.0])
        rest = sense * rng.uniform(0.2, 1.5)
        far = sense * min(abs(rest) + 0.5 * math.pi, math.pi - 1e-3)
        limit = rng.uniform(abs(rest) + 1e-3, abs(far) - 1e-3)  # along the sense
        test = _synthetic(limit, 1e-5, 0.0, 0.0)
        plain = _plain_bisection(test, rest, far)
        below, above, end = _path(rest, far, sense, limit)
        assert end == plain
        root = limit + rng.choice([-1.0, 1.0]) * 10.0 ** rng.uniform(-15, 0)
        below, above, end = _path(rest, far, sense, root)
        if below < limit <= above:  # decided as the limit says
            assert end == plain
            reused += 1
        else:
            assert end != plain or below == -math.inf or above == math.inf
    assert reused >= 50


def test_the_chained_change_bounds_the_direct_one():
    """A held seam's rings moved pressure after pressure (random steps, up to 1e-6 m):
    the chained bound (``_moved``) is at least the direct change since the held rings at
    every pressure and within a few rounding steps of it where every vertex moves the same
    way; other shapes: not known."""
    rng = np.random.default_rng(11)
    t = np.linspace(0.0, 2.0 * math.pi, 90)
    ring = np.column_stack([np.cos(t), 0.3 * np.sin(t)]) * 0.005
    held = Held(ring, ring, (1.0, -0.005, 1.0, 0.2, 0.005), 0.006, 1e-6, 0.01, 30)
    below = above = ring
    for _ in range(60):
        below = below + rng.uniform(-1e-6, 1e-6, ring.shape)
        above = above + rng.uniform(-1e-6, 1e-6, ring.shape)
        moved = _moved(held, below, above, {})
        assert moved is not None
        assert moved[0] >= _change(below, ring) and moved[1] >= _change(above, ring)
    drifting = Held(ring, ring, held.placement, 0.006, 1e-6, 0.01, 30)
    now = ring
    for _ in range(50):  # every vertex the same way: the chain is the direct change
        now = now + 3e-7
        moved = _moved(drifting, now, now, {})
        assert moved is not None
        assert _change(now, ring) <= moved[0] <= _change(now, ring) * (1.0 + 1e-12)
    assert _moved(drifting, ring[:-1], ring[:-1], {}) is None  # another shape


def test_the_chained_bound_decides_held_seams_as_shapely_does(monkeypatch):
    """Held seams over a sweep, their changes bounded through the pressures between: the
    limits equal those found without what is carried (to the bit), shapely's validity
    asked at most once a drawn ring, and most seams decided without an overlap test."""
    design, prediction = four_tube_grab_release(np.geomspace(150e3, 153e3, 30))  # held
    placed, polygon = neighbour_limits._placed, neighbour_limits._polygon
    counts = {"placed": 0, "valid": 0}

    def counting(*args):
        counts["placed"] += 1
        return placed(*args)

    def validity(ring):
        counts["valid"] += 1
        return polygon(ring)

    held: dict = {}
    rings = 0
    for state in prediction.states:
        plain = closing_limits(design, state)
        monkeypatch.setattr(neighbour_limits, "_placed", counting)
        monkeypatch.setattr(neighbour_limits, "_polygon", validity)
        before = counts["placed"]
        assert np.array_equal(closing_limits(design, state, held=held), plain, equal_nan=True)
        monkeypatch.undo()
        rings += len({id(s) for s in state_sheets(design, state)})
        counts["tests"] = counts.get("tests", 0) + (counts["placed"] - before)
    assert all(isinstance(v, Held) for v in held.values()) and set(held) == {1, 2, 3}
    assert counts["tests"] <= 2 * 3 * 3 + 2 * 3  # the first pressures' and a few refreshes
    assert counts["valid"] - counts["tests"] <= rings  # polygons: the placed ones + validity


def test_a_dense_sweeps_trails_ask_validity_only_to_keep_an_overlap(monkeypatch):
    """A dense sweep's bisected seams (trails carried, outlines as one ring): the limits
    of the plain bisection to the bit; no bisection walked again once the trails guess
    (the path reused), and shapely's validity of a ring asked only where an overlap is
    kept (a held seam), not at pressures whose seams are all bisected."""
    design, prediction = four_tube_grab_release(np.geomspace(60e3, 61e3, 24))
    bisection, valid = neighbour_limits._bisection, neighbour_limits._Outline.valid
    counts = {"bisection": 0, "valid": 0}

    def walked(*args):
        counts["bisection"] += 1
        return bisection(*args)

    def asked(outline):
        counts["valid"] += outline._valid is None
        return valid.fget(outline)

    monkeypatch.setattr(neighbour_limits, "_bisection", walked)
    monkeypatch.setattr(neighbour_limits._Outline, "valid", property(asked))
    held: dict = {}
    seen: list[np.ndarray] = []
    late = {"states": 0, "valid": 0, "bisections": 0}
    for i, state in enumerate(prediction.states):
        sheets = _as_rings(state_sheets(design, state))
        counts.update(bisection=0, valid=0)
        limits = closing_limits(design, state, sheets, near=_extrapolated(seen), held=held)
        seen[:] = [*seen[-2:], limits]
        plain = _limits_plain(design, state, sheets)
        assert np.array_equal(limits, plain, equal_nan=True)
        if i >= 6 and not np.any(limits == np.asarray(state.chain.turns)):  # all bisected
            late["states"] += 1
            late["valid"] += counts["valid"]
            late["bisections"] += counts["bisection"]
    assert any(isinstance(v, neighbour_limits.Trail) for v in held.values())
    assert late["states"] >= 10
    assert late["bisections"] == 0 and late["valid"] == 0

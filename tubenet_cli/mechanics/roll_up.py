"""A prediction with its rolled shapes: self-contact wired into ``NetworkPrediction`` (SI).

For every pressure state: the chain of chords with its seam springs
(``chain_model.seam_springs``: K_seam x tube length, at rest at the predicted
turn), a capsule around every chord whose radius is the drawn outline's
largest distance from the chord (``network.plot.tube_sheets``), so outlines
of capsules that do not overlap do not overlap either; then
``self_contact.solve_rolled``. A state whose chain would pass through itself
gets the rolled chain (turns, centre line, curvature, L/L0, wrap) and a
:class:`~tubenet_cli.network.rolled.SelfContact` with the contacts; the others
are unchanged but for ``self_contact.rolled = False``. The ``network-closes``
notice then carries the tube at the spiral's inside end and the pressure from
which non-neighbours touch (found by bisection in the pressure).
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import operator
from collections.abc import Callable, Iterable, Iterator
from functools import lru_cache
from typing import Any

import numpy as np

from tubenet_cli.design.layout import Design
from tubenet_cli.mechanics.capsules import pair_gap_values, pair_gaps, witness_floats
from tubenet_cli.mechanics.chain_model import seam_spring_arrays
from tubenet_cli.mechanics.neighbour_limits import Held, Sheets, Trail, closing_limits, state_sheets
from tubenet_cli.mechanics.self_contact import (
    ACTIVE_GAP,
    RolledChain,
    solve_rolled,
    vertices_batch,
    vertices_of,
)
from tubenet_cli.mechanics.self_contact_check import seam_balance, seam_balance_floats
from tubenet_cli.mechanics.springs import moment_floats
from tubenet_cli.network.chain import chain_shape, placed_chain_shape
from tubenet_cli.network.predict import (
    NetworkPrediction,
    PressureState,
    SeamState,
    predict_network,
)
from tubenet_cli.network.rolled import SelfContact, TubeContact
from tubenet_cli.notices import CLOSED, ROLL_UP_NOT_SOLVED, Notice

__all__ = [
    "capsule_radii",
    "rolled_state",
    "roll_up",
    "RollUp",
    "iter_roll_up",
    "dense_sweep",
    "first_self_contact",
    "search_segment",
    "roll_segment",
]

BISECTION_STEPS = 14  # first self-contact pressure to about 1e-4 of the bracket
ROLL_UP_MAX_TUBES = 200
"""The most tubes whose rolled shape is solved: its gaps are all pairs of tubes (O(n^2) a
step), about 2 s a step at 3000 tubes. Beyond, the chain is left as predicted, its
``self_contact`` None and its ``network-closes`` notice ``roll-up-not-solved``."""


def capsule_radii(design: Design, state: PressureState, sheets: Sheets | None = None) -> np.ndarray:
    """Largest distance of each tube's drawn outline from its chord, m.

    ``sheets``: the tubes' drawn sheets (:func:`.neighbour_limits.state_sheets`), if known.
    """
    if sheets is None:
        sheets = state_sheets(design, state)
    out = []
    memo: dict[tuple[float, int], float] = {}  # identical tubes at one pressure: once
    for own, ts in zip(sheets, state.tubes, strict=True):
        key = (ts.w_eff_used, id(own))
        if key not in memo:
            half = 0.5 * ts.w_eff_used  # the outline is drawn centred on the chord W_eff,used
            reach = 0.0
            for sheet in own:  # own frame: chord along x, centred at 0
                beyond = np.maximum(np.abs(sheet[:, 0]) - half, 0.0)
                reach = max(reach, float(np.max(np.hypot(beyond, sheet[:, 1]))))
            memo[key] = reach
        out.append(memo[key])
    return np.asarray(out)


def state_radii(design: Design, state: PressureState, profiles=None) -> np.ndarray:
    """:func:`capsule_radii` of the drawn sheets, to the bit, without drawing them.

    A sheet is its half profile and that half mirrored (``plot.profile_sheets``: x -> -x,
    the same |x| and y), scaled, and perhaps turned over (y -> -y): the distance of each
    point from the chord, and so the largest, is that of a point of the half profile,
    with the same products in the same order. A tube drawn another way (arcs: no
    profile, or one of another layout) is drawn as before. ``profiles``: as
    ``state_sheets``'s.
    """
    from tubenet_cli.network.plot import _profile, _profile_arrays, tube_sheets

    source = _profile if profiles is None else profiles
    shape_of = getattr(source, "shape", None)  # interpolated: both sheets' x, y as arrays
    out = []
    memo: dict[tuple[float, ...], float] = {}  # identical tubes at one pressure: once
    for tube, ts in zip(design.network.tubes, state.tubes, strict=True):
        ratio = tube.ratio
        key = (tube.width, ratio, ts.p_star, ts.w_eff, ts.w_eff_used)
        if key not in memo:
            reach = None
            if ts.p_star > 0:
                try:
                    p_star = float(f"{ts.p_star:.9g}")
                    shape = None if shape_of is None else shape_of(p_star, ratio)
                    if shape is not None:
                        x, y = shape
                        reach = _shape_reach(x, y, ts.w_eff, tube.width, 0.5 * ts.w_eff_used)
                    else:
                        arrays = _profile_arrays(source(p_star, ratio))
                        reach = _half_reach(arrays, ts.w_eff, tube.width, 0.5 * ts.w_eff_used)
                except Exception:  # noqa: BLE001 - drawn as tube_sheets draws it: arcs
                    reach = None
            if reach is None:
                own = tube_sheets(tube, ts, profiles)
                reach = float(capsule_radii(design, _one(state, ts), [own])[0])
            memo[key] = reach
        out.append(memo[key])
    return np.asarray(out)


def _batch_tested(design: Design, states: list, tested: list, profiles: _Interpolated):
    """(radii per state (:func:`_batch_radii`), the same as lists of floats, as an array
    (b, n), whether each touches (``tested``'s answer where the search tested it, else
    :func:`_batch_touches` of the untested ones: each chain's the bits it gets alone))
    of a dense sweep's batch of states."""
    known = [None if t is None else t[2] for t in tested]
    radii = _batch_radii(design, states, known, profiles)
    lists = [r if isinstance(r, list) else np.asarray(r).tolist() for r in radii]
    arrays = np.array(lists, dtype=float).reshape(len(states), -1)
    untested = [k for k, t in enumerate(tested) if t is None]
    if len(untested) == len(states):
        touches = _batch_touches(states, arrays).tolist()
    else:  # the search's answers; the chains' gaps of the others alone
        touches = [None if t is None else t[0] for t in tested]
        if untested:
            found = _batch_touches([states[k] for k in untested], arrays[untested]).tolist()
            for k, touch in zip(untested, found, strict=True):
                touches[k] = touch
    _batch_sheets(design, [s for s, t in zip(states, touches, strict=True) if t], profiles)
    return radii, lists, arrays, touches


def _batch_sheets(design: Design, states: list, profiles: _Interpolated) -> None:
    """The drawn sheets of ``states`` (the batch's touching ones: rolled next) whose
    profiles are interpolated, made at once (``plot.ring_sheets_many``: each the bits of
    ``tube_sheets``) and held for ``state_sheets`` (``profiles.held``): each pair by what
    ``tube_sheets`` reads, ("sheets", W, r, P*, W_eff), and each state's list of them
    (:func:`_held_state`) where every tube has one; the others are drawn there."""
    from tubenet_cli.network.plot import ring_sheets_many

    held = profiles.held
    kinds = profiles.kinds(design)
    count = len(kinds)
    p_stars = [t.p_star for s in states for t in s.tubes]
    w_effs = [t.w_eff for s in states for t in s.tubes]
    alike = np.zeros(len(states), dtype=bool)  # all its tubes drawn the same
    if states and len(set(kinds)) == 1:
        p, w = (np.array(v, dtype=float).reshape(len(states), count) for v in (p_stars, w_effs))
        alike = ((p == p[:, :1]) & (w == w[:, :1])).all(axis=1)
    asked: dict[tuple, np.ndarray] = {}
    lists: list[Any] = []  # per state: its tubes' keys (a state drawn alike: its one key)
    first_kind = kinds[0] if kinds else None
    for i, same in enumerate(alike.tolist()):
        if same:  # the loop below for its first tube alone
            width, ratio = first_kind  # type: ignore[misc]
            p_star = p_stars[i * count]
            key = ("sheets", width, ratio, p_star, w_effs[i * count])
            lists.append(key)
            if key not in asked and not p_star <= 0:
                rows = held.get((ratio, float(f"{p_star:.9g}")))  # its p_star_key
                if isinstance(rows, np.ndarray):
                    asked[key] = rows
            continue
        found: dict[tuple[float, float], Any] = {}  # (r, P*) -> its rows: once a state
        keys = []
        for j in range(count):
            (width, ratio), p_star = kinds[j], p_stars[i * count + j]
            key = ("sheets", width, ratio, p_star, w_effs[i * count + j])
            keys.append(key)
            if key in asked or p_star <= 0:
                continue
            rows = found.get((ratio, p_star))
            if rows is None:
                at = float(f"{p_star:.9g}")  # its p_star_key
                rows = found[(ratio, p_star)] = held.get((ratio, at))
            if isinstance(rows, np.ndarray):
                asked[key] = rows
        lists.append(keys)
    by_size: dict[int, list] = {}
    for key, rows in asked.items():
        by_size.setdefault(rows.shape[-1], []).append((key, rows))
    for group in by_size.values():
        stacked = np.stack([r for _, r in group])
        w_eff = np.array([k[4] for k, _ in group], dtype=float)
        widths = np.array([k[1] for k, _ in group], dtype=float)
        made = ring_sheets_many(stacked, w_eff, widths)
        for (key, _), sheets in zip(group, made, strict=True):
            if sheets is not None:
                held[key] = sheets
    for state, keys in zip(states, lists, strict=True):
        if type(keys) is tuple:  # drawn alike: its one pair for every tube
            pair = held.get(keys)
            if pair is not None:
                held[("state", id(state), state.pressure)] = [pair] * count  # _held_state
            continue
        pairs = [held.get(key) for key in keys]
        if all(pair is not None for pair in pairs):
            held[_held_state(state)] = pairs * count if len(pairs) < count else pairs


def _held_state(state: PressureState) -> tuple:
    """The key of a state's drawn sheets among ``_Interpolated.held``: the state object
    itself, by identity (the batch's states are all alive while it is held), and its
    pressure."""
    return ("state", id(state), state.pressure)


def _batch_radii(design: Design, states, known, profiles: _Interpolated) -> list:
    """:func:`state_radii` of every state of ``states`` (a dense sweep's, ascending),
    each to the bit, ``known`` (per state: its radii if already found, else None) kept.

    The tubes are taken in :func:`state_radii`'s order, state after state, and each P*'s
    knots solved (``SweepProfiles.plan_key``) or its direct profile drawn where it asks
    for it, so every solve comes in the order of :func:`state_radii` called state by
    state; the interpolations (``warm.shapes``) and the reaches (:func:`_reaches`) are
    then made as arrays, those of a knot interval at once, each distinct request once.
    What was found at each P* is held (``profiles.held``) for the sheets of the batch's
    rolled states. Returns per state its radii: a list of floats (or ``known``'s)."""
    from tubenet_cli.network.plot import _profile_arrays, tube_sheets

    tubes = design.network.tubes
    kinds = profiles.kinds(design)  # (W, r) of each tube, read once
    ratios = [r for _, r in kinds]
    held = profiles.held
    held.clear()
    todo = [k for k, r in enumerate(known) if r is None]
    count = len(kinds)
    p_stars = [t.p_star for k in todo for t in states[k].tubes]  # flat, state by state
    group = np.full((len(todo), count), -1)  # an interpolated tube's group, place in it
    place = np.zeros((len(todo), count), dtype=int)
    radii = np.zeros((len(todo), count))  # the others' reaches, found in the walk
    table = np.array(p_stars, dtype=float).reshape(len(todo), count)
    alike = np.ones(len(todo), dtype=bool)  # every tube of the state at one (r, P*)
    if count > 1:
        one_ratio = np.array(ratios[1:]) == np.array(ratios[:-1])
        alike = ((table[:, 1:] == table[:, :-1]) & one_ratio).all(axis=1)
    whole: list[tuple[int, int, int]] = []  # (state, group, place): all its tubes
    groups: list[list] = []  # [sweep, m, stencil, keys, ratio]: the P* of one knot interval
    last: dict[float, tuple[float, Any]] = {}  # r -> (P* key, (group, at) or found)
    sweeps: dict[float, Any] = {}  # r -> its SweepProfiles, looked up once
    run: list | None = None  # the last state's plan, while the next may extend it (_run_along)
    same_list = alike.tolist()
    firsts = p_stars[::count]  # each state's first tube's P*
    along: list[int] = []  # states placed along a kept run (_run_along): state, group, place
    i = -1
    while i + 1 < len(same_list):
        i += 1
        same = same_list[i]
        if run is not None:
            if same and run[0] == ratios[0] and firsts[i] > 0:
                done = _run_along(run, groups, last, same_list, firsts, i, along)
                if done > i:
                    i = done - 1
                    continue
            run = None
        before_tube = None  # (r, P*, what was planned): a tube like the one before it
        for j in range(count):
            p_star, ratio = p_stars[i * count + j], ratios[j]
            if before_tube is not None and before_tube[0] == ratio and before_tube[1] == p_star:
                planned: Any = before_tube[2]
            else:
                planned = None
                if p_star > 0:
                    try:
                        planned = _planned(profiles, groups, last, sweeps, ratio, p_star)
                    except Exception:  # noqa: BLE001 - drawn as tube_sheets draws it: arcs
                        planned = None
                before_tube = (ratio, p_star, planned)
            if isinstance(planned, tuple):
                if same:  # the state's tubes all drawn from it
                    whole.append((i, planned[0], planned[1]))
                    run = _run_of(sweeps[ratio], groups, ratio, planned)
                    break
                group[i, j], place[i, j] = planned
                continue
            reach = None
            state, ts = states[todo[i]], states[todo[i]].tubes[j]
            if planned is not None:  # the direct profile at this P*, held
                try:
                    half = 0.5 * ts.w_eff_used
                    reach = _half_reach(_profile_arrays(planned), ts.w_eff, kinds[j][0], half)
                except Exception:  # noqa: BLE001 - drawn as tube_sheets draws it: arcs
                    reach = None
            if reach is None:
                own = tube_sheets(tubes[j], ts, profiles)
                reach = float(capsule_radii(design, _one(state, ts), [own])[0])
            radii[i, j] = reach
    if along:
        rows_, groups_, places_ = np.array(along).reshape(-1, 3).T
        group[rows_] = groups_[:, None]
        place[rows_] = places_[:, None]
    if whole:
        rows_, groups_, places_ = np.array(whole).T
        group[rows_] = groups_[:, None]
        place[rows_] = places_[:, None]
    made = [_group_rows(g, held) for g in groups]
    asked = group >= 0
    if asked.any():
        tubes_of = [states[k].tubes for k in todo]
        w_eff = np.array([t.w_eff for ts in tubes_of for t in ts], dtype=float)
        w_used = np.array([t.w_eff_used for ts in tubes_of for t in ts], dtype=float)
        widths = np.broadcast_to(np.array([w for w, _ in kinds], dtype=float), asked.shape)
        # (group, place in it, w_eff, W, W_eff,used) of each tube, (states, tubes, 5)
        shape = asked.shape
        requests = np.stack(
            [group, place, w_eff.reshape(shape), widths, w_used.reshape(shape)], axis=-1
        )
        radii[asked] = _distinct_reaches(made, requests, asked)[asked]
    for group_, found in zip(groups, made, strict=True):  # each sweep's last P*, as shape()
        group_[0].keep_last(group_[3][-1], found[-1])
    for ratio, (at, planned) in last.items():  # a direct one after its last interpolated
        if planned is None:
            profiles._of(ratio).keep_last(at, None)
    lists = iter(radii.tolist())
    return [next(lists) if r is None else r for r in known]


def _distinct_reaches(made: list, requests: np.ndarray, asked: np.ndarray) -> np.ndarray:
    """:func:`_reaches` of the ``asked`` tubes' ``requests`` (states, tubes, 5), each
    distinct one of a state once (a tube asking what the state's first tube or the tube
    before it asks takes that one's reach), as (states, tubes) (the others: 0)."""
    count = requests.shape[1]
    source = np.broadcast_to(np.arange(count), asked.shape).copy()  # whose reach it takes
    for j in range(1, count):
        like_first = asked[:, j] & asked[:, 0] & (requests[:, j] == requests[:, 0]).all(axis=1)
        like_before = asked[:, j] & asked[:, j - 1]
        like_before &= (requests[:, j] == requests[:, j - 1]).all(axis=1)
        source[:, j] = np.where(like_first, 0, np.where(like_before, source[:, j - 1], j))
    own = asked & (source == np.arange(count))
    where = np.cumsum(own.ravel()).reshape(own.shape) - 1  # an own request's place in order
    values = _reaches(made, requests[own])
    out: np.ndarray = np.where(asked, values[np.take_along_axis(where, source, axis=1)], 0.0)
    return out


def _planned(profiles: _Interpolated, groups: list, last: dict, sweeps: dict, ratio, p_star):
    """What a tube at (r, P*) of the walk of :func:`_batch_radii` is drawn from: (group,
    place) of its P* among the batch's knot intervals, or its direct profile (held), each
    P* planned (``SweepProfiles.plan_key``) as ``SweepProfiles.shape`` would be asked."""
    # p_star_key of the 9-digit P* is that P* (9 digits print back as such)
    at = float(f"{p_star:.9g}")
    sweep = sweeps.get(ratio)
    if sweep is None:
        sweep = sweeps[ratio] = profiles._of(ratio)
    before = last.get(ratio)
    if before is None and sweep._last is not None:  # as shape() keeps it
        before = (sweep._last[0], ("found", sweep._last[1]))
    if before is not None and before[0] == at:
        planned: Any = before[1]
    else:
        around = sweep.plan_key(at)
        planned = None if around is None else _grouped(groups, sweep, ratio, at, around)
        last[ratio] = (at, planned)
    if isinstance(planned, tuple) and planned[0] == "found":
        planned = planned[1]
        if planned is not None:  # the last shape of the batch before
            planned = _found_group(groups, sweep, ratio, at, planned)
            last[ratio] = (at, planned)
    if planned is None:  # the direct profile, drawn once a P*
        drawn = profiles.held.get((ratio, at))
        if drawn is None:
            drawn = profiles.held[(ratio, at)] = profiles(at, ratio)
        return drawn
    return planned


def _run_of(sweep, groups: list, ratio: float, planned: tuple[int, int]) -> list | None:
    """[r, its sweep, group, place, P* key] of a state just planned in its sweep's kept run
    (``SweepProfiles._around``: the stencil and interval of the group it joined), or None:
    the next states may then extend it (:func:`_run_along`)."""
    g, place = planned
    group, kept = groups[g], sweep._run
    if g != len(groups) - 1 or kept is None or kept[0] != group[1] or kept[3] is not group[2]:
        return None
    return [ratio, sweep, g, place, group[3][place]]


def _run_along(
    run: list, groups: list, last: dict, same: list, firsts: list, i: int, along: list
) -> int:
    """The places in the run's group of states ``i``, ``i`` + 1, ... (``same``: all its
    tubes at one (r, P*); ``firsts``: its first tube's P*) while each extends the run,
    their (state, group, place) appended to ``along`` (flat); returns the first state that
    does not. A state extends it where :func:`_planned` would give its P* key without a
    solve: the key of the state before (the same place), or a greater one in the sweep's
    kept run (its interval, below its top: ``plan_key`` there takes the kept stencil,
    counted and its look-up made as ``_around`` makes them, and ``_grouped`` appends to
    this group). The same look-ups, counts and appends as those state by state: the kept
    stencil moved to the end of the LRU order once (nothing else moves it meanwhile), the
    interpolated P* counted together."""
    ratio, sweep, g, place, key = run
    kept = sweep._run
    m, low, high = kept[0], kept[1], kept[2]
    extends = m in sweep._stencils
    spacing, keys = sweep.spacing, groups[g][3]
    log, floor = math.log, math.floor
    added, count = 0, len(same)
    while i < count and same[i]:
        p_star = firsts[i]
        if not p_star > 0:
            break
        at = float(f"{p_star:.9g}")  # p_star_key, as _planned's
        if at != key:
            if not (extends and key < at and low <= at <= high) or floor(log(at) / spacing) != m:
                break
            keys.append(at)
            added += 1
            place, key = len(keys) - 1, at
        along += (i, g, place)
        i += 1
    if added:
        run[3], run[4] = place, key
        last[ratio] = (key, (g, place))
        sweep._stencils.move_to_end(m)
        sweep.interpolated += added
    return i


def _grouped(groups: list, sweep, ratio: float, at: float, around) -> tuple[int, int]:
    """(group, place) of P* key ``at`` among the batch's knot intervals (``around``:
    ``SweepProfiles.plan``'s): the current group of its sweep if the same stencil."""
    m, stencil, s = around
    for g in range(len(groups) - 1, -1, -1):
        group = groups[g]
        if group[0] is sweep:
            if group[1] == m and group[2] is stencil:
                group[3].append(at)
                return g, len(group[3]) - 1
            break
    groups.append([sweep, m, stencil, [at], ratio])
    return len(groups) - 1, 0


def _found_group(groups: list, sweep, ratio: float, at: float, found: np.ndarray):
    """(group, place) of shape rows already made (the last of the batch before)."""
    groups.append([sweep, None, None, [at], ratio, found])
    return len(groups) - 1, 0


def _group_rows(group: list, held: dict) -> np.ndarray:
    """The shape rows (keys, 4, n) of a group's P* (``warm.shapes``), held by P*."""
    from tubenet_cli.physics.rods.warm import shapes

    m, stencil, keys, ratio = group[1:5]
    found = group[5][None] if m is None else shapes(stencil, keys)
    for k, at in enumerate(keys):
        held[(ratio, at)] = found[k]
    return found


def _reaches(made: list, requests: np.ndarray) -> np.ndarray:
    """:func:`_shape_reach` of every request (rows: group, place in it, w_eff, W,
    W_eff,used; the shape rows ``made[group][place]``): the same operations element by
    element on the requests stacked, all those whose shapes have one length at once (a max
    over each one's own elements)."""
    out = np.empty(len(requests))
    which = requests[:, 0].astype(int)
    sizes = np.array([m.shape[-1] for m in made])
    for size in np.unique(sizes[which]).tolist():
        groups = np.flatnonzero(sizes == size)
        offset = np.zeros(len(made), dtype=int)  # a group's first row among those stacked
        offset[groups] = np.cumsum([0] + [len(made[g]) for g in groups[:-1]])
        mine = np.flatnonzero(sizes[which] == size)
        asked = requests[mine]
        rows = offset[which[mine]] + asked[:, 1].astype(int)
        stacked = made[groups[0]] if len(groups) == 1 else np.concatenate([made[g] for g in groups])
        if len(rows) == len(stacked) and bool((rows == np.arange(len(rows))).all()):
            # every row asked once, in order: the rows stacked (a copy) are the rows found
            found = stacked.copy() if len(groups) == 1 else stacked
        else:
            found = stacked[rows]
        w_eff = asked[:, 2]
        width = asked[:, 3][:, None, None]
        half = (0.5 * asked[:, 4])[:, None, None]
        x, y = found[:, :2], found[:, 2:]  # a fresh copy: worked on in place below
        x_j, y_j = x[:, 0, -1].copy(), y[:, 0, -1].copy()
        with np.errstate(divide="ignore", invalid="ignore"):
            scale = np.where(x_j != 0, w_eff / (2 * np.abs(x_j) * width[:, 0, 0]), 1.0)
        scale = scale[:, None, None]
        # ((y - y_j) width) scale and max(|(x width) scale| - half, 0): in place, in order
        across = np.subtract(y, y_j[:, None, None], out=y)
        across *= width
        across *= scale
        beyond = np.multiply(x, width, out=x)
        beyond *= scale
        np.abs(beyond, out=beyond)
        beyond -= half
        np.maximum(beyond, 0.0, out=beyond)
        out[mine] = _hypot_max(beyond, across)
    return out


def _hypot_max(beyond: np.ndarray, across: np.ndarray) -> np.ndarray:
    """``np.hypot(beyond, across).max(axis=(1, 2))``, the same bits: hypot(+-0, a) is
    |a| exactly (C99 F.10.4.3), and a point within the chord's span (``beyond`` 0: all but
    some 0.1 % of a sweep's) takes |a|, the hypot (about 30 ns a point) made only at the
    others (NaN among them)."""
    found = np.abs(across)
    far = np.nonzero(beyond != 0)
    if far[0].size:
        found[far] = np.hypot(beyond[far], across[far])
    reach: np.ndarray = found.max(axis=(1, 2))
    return reach


def _batch_touches(states, radii: np.ndarray) -> np.ndarray:
    """:func:`_touching`'s answer without the bound (``bound=False``) for every state of
    ``states`` (their capsule radii ``radii``, (b, n)), each to the bit: the chords'
    vertices (``vertices_of``'s sums and products along each chain) and the pair gaps
    (``pair_gaps`` of the batch, each chain's the bits it gets alone) as arrays."""
    count = len(states[0].tubes) if states else 0
    if count < 3:
        return np.zeros(len(states), dtype=bool)
    chords = _chords(states)
    gaps = pair_gaps(_batch_vertices(states, chords), radii)[1]
    touches: np.ndarray = gaps.min(axis=1) < 0
    return touches


def _batch_apart(design: Design, states) -> list[bool]:
    """Per state of ``states``: :func:`_touching` answers (False, None, None) without a
    profile (fewer than 3 tubes, or the chain's capsules apart within the bound of the
    radii), each to the bit, the bounds and pair gaps made as arrays over the batch."""
    count = len(states[0].tubes) if states else 0
    if count < 3:
        return [True] * len(states)
    chords = _chords(states)
    widths = np.asarray([t.width for t in design.network.tubes])
    own = np.array([[t.w_eff for t in s.tubes] for s in states], dtype=float)
    reach = 0.5 * np.sqrt(np.maximum(widths**2 - own**2, 0.0)) + 0.5 * np.abs(own - chords)
    gaps = pair_gaps(_batch_vertices(states, chords), 1.01 * reach)[1]
    apart: list[bool] = (gaps.min(axis=1) >= 0).tolist()
    return apart


def _chords(states) -> np.ndarray:
    """The chords W_eff,used of every tube of every state, (b, n), m."""
    return np.array([[t.w_eff_used for t in s.tubes] for s in states], dtype=float)


def _batch_vertices(states, chords: np.ndarray) -> np.ndarray:
    """``vertices_of`` of every state's chords (b, n) and turns, (b, n + 1, 2)."""
    b, n = chords.shape
    turns = np.array([s.chain.turns for s in states], dtype=float).reshape(b, n - 1)
    return vertices_batch(chords, turns)


def _half_reach(arrays, w_eff: float, width: float, half: float) -> float | None:
    """Largest distance from the chord (half-length ``half``) of the sheets that
    ``plot.profile_sheets`` draws from ``arrays``, m (None: no layout known)."""
    if arrays is None:
        return None
    (xp, yp), (xm, ym) = arrays
    x_j, y_j = xp[-1], yp[-1]
    scale = w_eff / (2 * abs(x_j) * width) if x_j else 1.0
    reach = 0.0
    for x, y in ((xp, yp), (xm, ym)):
        across = ((y - y_j) * width) * scale  # profile_sheets' arithmetic, term by term
        beyond = np.maximum(np.abs((x * width) * scale) - half, 0.0)
        reach = max(reach, float(np.max(np.hypot(beyond, across))))
    return reach


def _shape_reach(x: np.ndarray, y: np.ndarray, w_eff: float, width: float, half: float) -> float:
    """:func:`_half_reach` of both sheets at once: ``x``, ``y`` (2, n), rows the + and the
    - sheet (``warm.SweepProfiles.shape``); the same operations element by element, so
    the same bits."""
    x_j, y_j = x[0, -1], y[0, -1]
    scale = w_eff / (2 * abs(x_j) * width) if x_j else 1.0
    across = ((y - y_j) * width) * scale
    beyond = np.maximum(np.abs((x * width) * scale) - half, 0.0)
    return float(np.max(np.hypot(beyond, across)))


def _one(state: PressureState, ts) -> PressureState:
    """``state`` with the one tube ``ts`` (for :func:`capsule_radii` of one tube)."""
    return dataclasses.replace(state, tubes=(ts,))


def _touches(design: Design, state: PressureState) -> bool:
    """The predicted chain's capsules overlap somewhere (it would pass through itself)."""
    return _touching(design, state)[0]


def _touching(design: Design, state: PressureState, bound: bool = True, profiles=None):
    """(:func:`_touches`, None (the sheets: drawn where used), the capsule radii if they
    were needed to find out, else None).

    ``bound``: first try a bound of the radii that needs no profile (the roll-up, which
    draws every state's radii anyway, skips it). ``profiles``: the source of the drawn
    sheets' profiles (``state_sheets``; None: direct).
    """
    chords = np.asarray([t.w_eff_used for t in state.tubes])
    if chords.size < 3:
        return False, None, None
    vertices = vertices_of(chords, np.asarray(state.chain.turns))
    # a sheet of length W between ends W_eff apart lies within the ellipse of those foci,
    # 0.5 sqrt(W^2 - W_eff^2) from their chord: apart within the bound, apart within the radii
    if bound:
        widths = np.asarray([t.width for t in design.network.tubes])
        own = np.asarray([t.w_eff for t in state.tubes])
        reach = 0.5 * np.sqrt(np.maximum(widths**2 - own**2, 0.0)) + 0.5 * np.abs(own - chords)
        if pair_gap_values(vertices, 1.01 * reach).min() >= 0:
            return False, None, None
    radii = state_radii(design, state, profiles)  # the sheets are drawn if it touches
    return bool(pair_gap_values(vertices, radii).min() < 0), None, radii


def first_self_contact(
    design: Design, below: float, above: float, contact_model: str = "rod"
) -> float:
    """Lowest pressure (Pa) in [below, above] at which non-neighbours touch (bisection).

    ``below`` does not touch, ``above`` does; the answer is to ~1e-4 of the bracket.
    """
    lo, hi = below, above
    for _ in range(BISECTION_STEPS):
        mid = 0.5 * (lo + hi)
        state = predict_network(design, [mid], contact_model=contact_model, opening=False)
        if _touches(design, state.states[0]):
            hi = mid
        else:
            lo = mid
    return hi


def rolled_state(
    design: Design,
    state: PressureState,
    first_pressure: float | None = None,
    previous: RolledChain | None = None,
) -> PressureState:
    """The state with its rolled chain and ``self_contact`` (module docstring).

    ``previous``: the rolled chain of the neighbouring lower pressure of a sweep, the
    start of this one (:func:`.self_contact.solve_rolled`).
    """
    return _rolled(design, state, first_pressure, previous)[0]


def _rolled(
    design,
    state,
    first_pressure=None,
    previous=None,
    sheets=None,
    near=None,
    radii=None,
    profiles=None,
    held=None,
    dense=False,
):
    """(state, the rolled chain or None): :func:`rolled_state` and what the next starts from.

    ``near``: guessed closing limits (``closing_limits``), from the pressures below.
    ``profiles``: the drawn sheets' profile source, if they are drawn here (``state_sheets``).
    ``held``: the held seams' last overlaps (``closing_limits``), carried along a sweep.
    ``dense``: a dense sweep's state (:func:`dense_sweep`): solved and described to the
    tolerance of the exact path rather than to its bits (``solve_rolled``'s ``dense``).
    """
    length = design.network.length
    if sheets is None:
        sheets = state_sheets(design, state, profiles)
    if radii is None:
        radii = capsule_radii(design, state, sheets)
    springs = seam_spring_arrays(state.seams, length)
    chords = np.asarray([t.w_eff_used for t in state.tubes])
    limits = closing_limits(design, state, sheets, near, held) if chords.size >= 3 else None
    solved = (
        solve_rolled(chords, springs, radii, limits, previous, dense) if chords.size >= 3 else None
    )
    if solved is None:
        return _unrolled(state, radii), None
    widths = [t.width for t in design.network.tubes]
    chords_l, turns_l = chords.tolist(), solved.turns.tolist()
    radii_l = np.asarray(radii, float).tolist()
    if dense:  # the solve's seam positions turned into the chain's frame (round-off)
        simple = _simple(solved, radii_l, chords_l, turns_l)
        chain = placed_chain_shape(
            solved.vertices.tolist(), chords_l, turns_l, widths, state.chain.end_turns, simple
        )
    else:
        chain = chain_shape(chords_l, turns_l, widths, state.chain.end_turns)
    points = chain.vertices.tolist()
    # the contacts' gaps and nearest points: witness_gaps' arithmetic on floats (its bits)
    near = witness_floats(points, radii_l, solved.witnesses)
    contacts = []
    for (m, j, o), f, (gap, qx, qy) in zip(
        solved.witnesses, solved.forces.tolist(), near, strict=True
    ):
        at_seam, other = chain.vertices[m], np.array([qx, qy])
        a, b = (o, j) if o < j else (j, o)
        p_a, p_b = (at_seam, other) if o < j else (other, at_seam)
        contacts.append(TubeContact(a, b, f / length, p_a, p_b, gap, m))
    # N*m per m of tube: the spring moments less the neighbours pressed together at a
    # held seam (springs.moment(turns) / length - reactions / length, numpy's operations)
    reactions = [r / length for r in solved.reactions.tolist()]
    spring = moment_floats(springs, turns_l)
    moments = [m / length - r for m, r in zip(spring, reactions, strict=True)]
    residual = _balance(chain.vertices, moments, contacts, points)
    if len(contacts) > 1:
        contacts.sort(key=lambda c: (c.tube_a, c.tube_b, c.seam))
    seams = _turned(state.seams, chain.turns, chain.local_curvature)
    inside = len(chords) - 1 if solved.inside == "last" else 0
    notices = [n for n in state.warnings if n.code != CLOSED]
    notices.append(_closed(inside, first_pressure))
    contact = SelfContact(
        True,
        tuple(contacts),
        tuple(radii_l),  # tuple(map(float, ...)): the same floats
        state.chain,
        first_pressure,
        residual,
        tuple(reactions),
        tuple(np.asarray(limits, float).tolist()) if limits is not None else (),
    )
    if type(state) is PressureState:  # _replaced's, the seven fields written out in order
        rolled = PressureState(
            state.pressure, state.tubes, seams, chain, state.helices, tuple(notices), contact
        )
    else:
        rolled = _replaced(
            state, chain=chain, seams=seams, warnings=tuple(notices), self_contact=contact
        )
    return rolled, solved


@lru_cache(maxsize=8)
def _init_fields(cls) -> tuple[tuple[str, ...], Callable]:
    names = tuple(f.name for f in dataclasses.fields(cls) if f.init)
    return names, operator.attrgetter(*names)


def _replaced(obj, **changes):
    """``dataclasses.replace(obj, **changes)`` of a dataclass whose fields are all init
    fields (``SeamState``, ``PressureState``), the field names looked up once a class
    and the fields passed in their order."""
    cls = type(obj)
    names, values = _init_fields(cls)
    given = values(obj)
    return cls(*[changes[n] if n in changes else v for n, v in zip(names, given, strict=True)])


@lru_cache(maxsize=16)
def _closed(inside: int, first_pressure: float | None) -> Notice:
    """The ``network-closes`` notice of a rolled state (one, shared: notices are frozen)."""
    return Notice(CLOSED, tubes=(inside,), threshold=first_pressure)


def _simple(solved: RolledChain, radii: list, chords: list, turns: list) -> bool | None:
    """True where the rolled centre line cannot cross itself (``chain_shape``'s shapely
    test would say so): its capsules were found apart by the solve (``solved.apart``:
    every pair gap >= -ACTIVE_GAP mean chords), every non-neighbouring pair's radii sum
    exceeds ten times that (twice the least radius does: so their chords are apart), and
    no turn is near +-pi (so neighbouring chords do not overlap); None: not known, ask
    shapely."""
    if not solved.apart:
        return None
    clear = 10.0 * ACTIVE_GAP * sum(chords) / len(chords)
    near_pi = not all(map((3.0).__gt__, map(abs, turns)))  # |turn| >= 3, or NaN
    return True if 2.0 * min(radii) > clear and not near_pi else None


def _turned(seams, turns, curvatures) -> tuple:
    """The seams with their turns and curvatures of the rolled chain (``_replaced``'s,
    the two fields' places looked up once a class)."""
    if all(type(s) is SeamState for s in seams):  # the seven fields written out, in order
        return tuple(
            SeamState(s.seam, t, c, s.in_contact, s.stiffness, s.stiffness_free, s.opening_turn)
            for s, t, c in zip(seams, turns, curvatures, strict=True)
        )
    out = []
    for s, t, c in zip(seams, turns, curvatures, strict=True):
        cls: Any = type(s)
        names, values = _init_fields(cls)
        at_turn, at_curvature = _places(names)
        fields = list(values(s))
        fields[at_turn], fields[at_curvature] = t, c
        out.append(cls(*fields))
    return tuple(out)


@lru_cache(maxsize=8)
def _places(names: tuple[str, ...]) -> tuple[int, int]:
    return names.index("turn"), names.index("curvature")


def _balance(vertices: np.ndarray, moments: list, contacts, points: list | None = None) -> float:
    """The largest |``seam_balance``| over the seams, N*m/m: on floats
    (``seam_balance_floats``, the same bits) unless a contact point is degenerate
    (``points``: ``vertices.tolist()``, if made)."""
    try:
        listed = vertices.tolist() if points is None else points
        out = seam_balance_floats(listed, moments, contacts)
    except ZeroDivisionError:  # a chord of length 0 or a contact on the chord: numpy's
        return float(np.max(np.abs(seam_balance(vertices, moments, contacts))))
    return math.nan if any(map(math.isnan, out)) else max(map(abs, out))  # np.max: NaN wins


def _unrolled(state: PressureState, radii: np.ndarray) -> PressureState:
    return dataclasses.replace(
        state, self_contact=SelfContact(False, (), tuple(map(float, radii)), state.chain)
    )


def _unrolled_floats(state: PressureState, radii: list[float]) -> PressureState:
    """:func:`_unrolled` of radii given as floats (the same state)."""
    return _replaced(state, self_contact=SelfContact(False, (), tuple(radii), state.chain))


DENSE = 4.0
"""Pressures per :data:`DENSE_SPACING` of ln P*, on average over a request's range, from
which its drawn sheets are interpolated between knots (``warm.SweepProfiles``: a knot
solve every ``warm.KNOT_SPACING`` instead of a solve a pressure) rather than solved at
every pressure. The shipped examples' sweeps (16 steps over 5 -> 400 kPa: 0.03 a
``DENSE_SPACING``) and single pressures are far below: their profiles stay direct."""
DENSE_SPACING = 1.0 / 256.0  # the knots' spacing up to session 8: the rule stays the same
DENSE_MIN = 256  # and never for fewer pressures than this


def dense_sweep(pressures) -> bool:
    """A request of these pressures (Pa) is a dense sweep (:data:`DENSE`): its drawn sheets
    are interpolated. The drawn P* of a tube is proportional to the pressure, so the
    pressures' range in ln is that of every tube's P*."""
    positive = [float(p) for p in pressures if p > 0]
    if len(positive) < DENSE_MIN:
        return False
    intervals = max(math.log(max(positive) / min(positive)) / DENSE_SPACING, 1.0)
    return len(positive) >= DENSE * intervals


class _Interpolated:
    """(P*, r) -> the outline of a dense sweep's profile (``warm.SweepProfiles.outline``);
    ``shape(P*, r)``: both sheets' x, y as arrays, or None (:func:`state_radii`).

    ``held``: (r, P* key) -> what :func:`_batch_radii` found at that P* for a batch of
    states (its shape rows, or the direct profile where there are none), given back to
    the drawn sheets of the batch's rolled states as ``SweepProfiles`` would give them
    (the last P* asked for kept) when each state's radii and sheets came one after the
    other: no knot or profile asked of the sweep again."""

    __slots__ = ("sweeps", "held", "_kinds")

    def __init__(self, sweeps: dict) -> None:
        self.sweeps = sweeps  # r -> SweepProfiles
        self.held: dict[tuple, object] = {}
        self._kinds: tuple[object, list[tuple[float, float]]] | None = None

    def kinds(self, design: Design) -> list[tuple[float, float]]:
        """(W, r) of every tube of ``design`` (its tubes' properties read once)."""
        tubes = design.network.tubes
        if self._kinds is None or self._kinds[0] is not tubes:
            self._kinds = (tubes, [(t.width, t.ratio) for t in tubes])
        return self._kinds[1]

    def _of(self, ratio: float):
        from tubenet_cli.physics.rods.warm import SweepProfiles

        source = self.sweeps.get(ratio)
        if source is None:
            source = self.sweeps[ratio] = SweepProfiles(ratio)
        return source

    def __call__(self, p_star: float, ratio: float):
        if self.held:
            from tubenet_cli.physics.rods.warm import Outline, p_star_key

            found = self.held.get((ratio, p_star_key(p_star)))
            if isinstance(found, np.ndarray):  # SweepProfiles.outline of its shape
                return Outline(found[0], found[2], found[1], found[3])
            if found is not None:  # the direct profile
                return found
        return self._of(ratio).outline(p_star)

    def shape(self, p_star: float, ratio: float) -> tuple[np.ndarray, np.ndarray] | None:
        if self.held:
            from tubenet_cli.physics.rods.warm import p_star_key

            key = (ratio, p_star_key(p_star))
            if key in self.held:
                found = self.held[key]
                return (found[:2], found[2:]) if isinstance(found, np.ndarray) else None
        shape: tuple[np.ndarray, np.ndarray] | None = self._of(ratio).shape(p_star)
        return shape


class RollUp:
    """The roll-up of a prediction's states, all at once or in chunks of pressures.

    What carries from one pressure to the next lives here, so that consecutive chunks of a
    sweep (``states(chunk)`` in order) give what one call on the whole does: the first
    self-contact pressure (searched for in the given order until a state touches, then
    bisected from the state before it, kept for every later rolled state), the last rolled
    chain (the start of the next rolled pressure: the fast path), the closing limits of the
    rolled pressures just below (guesses for the next), the held seams' last overlaps and
    the other seams' trails of roots (``neighbour_limits.Held``, ``Trail``: they spare
    shapely tests, never change a limit) and, for a dense sweep, the interpolated profiles
    with their knots.

    Args:
        first: also find the pressure of first self-contact (a bisection in the pressure).
        dense: interpolate the drawn sheets (:func:`dense_sweep` of the whole request);
            None: decided by the pressures of the first call of :meth:`states`.
    """

    def __init__(
        self,
        design: Design,
        contact_model: str = "rod",
        first: bool = True,
        dense: bool | None = None,
    ) -> None:
        self.design, self.contact_model, self.dense = design, contact_model, dense
        self.searching = first  # the first touching state not met yet
        self.start: float | None = None  # the first self-contact pressure, once found
        self.below = 0.0  # the pressure of the last state searched (the bisection's bracket)
        self.previous: RolledChain | None = None  # each rolled pressure starts from the last
        self.seen: list[np.ndarray] = []  # the closing limits of the rolled pressures below
        self.held: dict[int, Held | Trail] = {}  # what closing_limits measured per seam
        self._sweep: dict[float, object] = {}  # r -> warm.SweepProfiles of a dense sweep

    @property
    def _profiles(self) -> _Interpolated:
        """The drawn sheets' profile source of a dense sweep (``state_sheets``'s
        ``profiles``): its interpolated profiles, one ``SweepProfiles`` per r."""
        found = self.__dict__.get("_interpolated")
        if found is None:
            found = self.__dict__["_interpolated"] = _Interpolated(self._sweep)
        return found

    def states(self, given) -> tuple[PressureState, ...]:
        """Every state of ``given`` (a sequence of states) with self-contact, in its order."""
        design = self.design
        if len(design.network.tubes) > ROLL_UP_MAX_TUBES:
            return tuple(_not_solved(s) for s in given)
        if self.dense is None:
            self.dense = dense_sweep([s.pressure for s in given])
        found = self._search(given)
        count = len(given)
        out: list[PressureState | None] = [None] * count
        order = sorted(range(count), key=lambda i: given[i].pressure)
        size = _batch_size(design)
        for at in range(0, count, size):
            part = order[at : at + size]
            tested = [found.pop(k, None) for k in part]
            for k, state in zip(part, self._many([given[k] for k in part], tested), strict=True):
                out[k] = state
        return tuple(s for s in out if s is not None)

    def _search(self, given: Iterable[PressureState]) -> dict[int, tuple]:
        """While searching: the first state that touches, in the given order, and the
        bisection below it; the states tested, by their place: (touches, sheets, radii)."""
        design = self.design
        profiles = self._profiles if self.dense else None
        found: dict[int, tuple] = {}
        if not self.searching:
            return found
        batches = getattr(given, "batches", None)  # a stream's pass: as made together
        k = 0
        for batch in batches() if batches is not None else _chunks(given, _batch_size(design)):
            # the bound of every state of the batch at once (it needs no profile); those that
            # pass it are profiled in the loop, in the order of their pressures (warm solves
            # continue from the one below), the others here, in the given order
            for state, apart in zip(batch, _batch_apart(design, batch), strict=True):
                if apart:  # _touching's answer within the bound
                    touches, sheets, radii = False, None, None
                else:
                    touches, sheets, radii = _touching(design, state, False, profiles)
                found[k] = (touches, sheets, radii)
                k += 1
                if touches:
                    self.start = first_self_contact(
                        design, self.below, state.pressure, self.contact_model
                    )
                    self.searching = False
                    return found
                self.below = state.pressure
        return found

    def _one(self, state: PressureState, tested: tuple | None) -> PressureState:
        """``state`` with self-contact, the next pressure of the loop (``tested``: what the
        search found of it, if it tested it)."""
        design = self.design
        profiles = self._profiles if self.dense else None
        if tested is not None:
            touches, sheets, radii = tested
        else:  # each state's sheets drawn where they are used: nothing kept per state
            touches, sheets, radii = _touching(design, state, bound=False, profiles=profiles)
        if radii is None:  # fewer than 3 tubes, or passed the bound before the loop
            radii = state_radii(design, state, profiles)
        return self._next(state, touches, sheets, radii)

    def _many(self, states: list[PressureState], tested: list) -> Iterator[PressureState]:
        """:meth:`_one` of each of ``states`` (the next pressures of the loop, ascending;
        ``tested``: what the search found of each, or None), one at a time, each state let
        go once given. A dense sweep's batch has its capsule radii (:func:`_batch_radii`),
        touch tests (:func:`_batch_touches`) and unrolled states made together first (no
        solve of the roll-up depends on them: only the rolled states carry from one to
        the next); the rolled states then follow in order, as :meth:`_one` makes them."""
        if not self.dense or not states:
            states.reverse()
            tested.reverse()
            while states:
                yield self._one(states.pop(), tested.pop())
            return
        profiles = self._profiles
        radii, lists, arrays, touches = _batch_tested(self.design, states, tested, profiles)
        try:
            for k in range(len(states)):
                state, states[k] = states[k], None  # type: ignore[call-overload]
                if not touches[k]:
                    self.previous = None
                    self.seen.clear()
                    yield _unrolled_floats(state, lists[k])
                else:
                    given = (
                        radii[k]
                        if tested[k] is not None and tested[k][2] is not None
                        else arrays[k]
                    )
                    sheets = tested[k][1] if tested[k] is not None else None
                    yield self._next(state, True, sheets, given)
        finally:
            profiles.held.clear()

    def _next(self, state: PressureState, touches: bool, sheets, radii) -> PressureState:
        """:meth:`_one` of ``state`` once its touch test and radii are known."""
        design = self.design
        profiles = self._profiles if self.dense else None
        if not touches:  # no capsules overlap: nothing to roll
            self.previous = None
            self.seen.clear()
            return _unrolled(state, radii)
        near = _extrapolated(self.seen)
        rolled, self.previous = _rolled(
            design,
            state,
            self.start,
            self.previous,
            sheets,
            near,
            radii,
            profiles,
            self.held,
            bool(self.dense),
        )
        sc = rolled.self_contact
        if sc is not None and sc.closing_limits:  # guesses for the next: a parabola
            self.seen[:] = [*self.seen[-2:], np.asarray(sc.closing_limits)]
        else:
            self.seen.clear()
        return rolled


def iter_roll_up(
    passes: Callable[[], Iterable[PressureState]],
    design: Design,
    contact_model: str = "rod",
    first: bool = True,
    dense: bool = False,
) -> Iterator[PressureState]:
    """:func:`roll_up`'s states one at a time, for states ascending in pressure (a sweep
    streamed: ``predict --json``).

    ``passes()`` gives the states afresh at each call, the same each time: once for the
    search for the first touching state (with ``first``; it stops there), once for the
    loop, so that the solves run in the order of one :meth:`RollUp.states` on them all.
    Nothing is kept per state but the capsule radii of the states the search tested.
    ``dense``: :func:`dense_sweep` of all the pressures.
    """
    if len(design.network.tubes) > ROLL_UP_MAX_TUBES:
        yield from map(_not_solved, passes())
        return
    roll = RollUp(design, contact_model, first, dense)
    # fewer than 3 tubes never touch: no search, no pass
    found = roll._search(passes()) if first and len(design.network.tubes) >= 3 else {}
    last = -math.inf
    done = 0
    given = passes()
    batches = getattr(given, "batches", None)  # a stream's pass: its states as made together
    for batch in batches() if batches is not None else _chunks(given, _batch_size(design)):
        for state in batch:
            if state.pressure < last:
                raise ValueError("iter_roll_up: the states must be ascending in pressure")
            last = state.pressure
        tested = [found.pop(done + k, None) for k in range(len(batch))]
        done += len(batch)
        yield from roll._many(batch, tested)


def search_segment(
    batches: list[list[PressureState]],
    design: Design,
    contact_model: str = "rod",
    below: float = 0.0,
    offset: int = 0,
) -> tuple[float | None, dict[int, tuple]]:
    """:meth:`RollUp._search` over one segment of a dense sweep (its states in
    ``batches``, ascending, the first the sweep's ``offset``-th; ``below``: the pressure
    of the state before it, 0 for the first): (the first self-contact pressure, found by
    bisection from the state before the first that touches, or None where none touches;
    the states tested, by their place in the sweep: (touches, sheets, radii)). The
    search of the whole sweep is that of its segments in order, up to the first with a
    pressure (``cli/sweep_segments.py``)."""
    tubes = len(design.network.tubes)
    if tubes < 3 or tubes > ROLL_UP_MAX_TUBES:  # nothing touches, or nothing is rolled
        return None, {}
    roll = RollUp(design, contact_model, first=True, dense=True)
    roll.below = below
    found = roll._search(_Listed(batches))
    return roll.start, {offset + k: tested for k, tested in found.items()}


class _Listed:
    """Lists of states as a pass of them (``RollUp._search``'s ``batches``)."""

    __slots__ = ("_lists",)

    def __init__(self, lists: list[list[PressureState]]) -> None:
        self._lists = lists

    def __iter__(self) -> Iterator[PressureState]:
        return itertools.chain.from_iterable(self._lists)

    def batches(self) -> Iterator[list[PressureState]]:
        return iter(self._lists)


def roll_segment(
    batches: Iterable[list[PressureState]],
    design: Design,
    contact_model: str,
    start: float | None,
    found: dict[int, tuple],
    offset: int,
) -> Iterator[PressureState]:
    """The states of one segment of a dense sweep with self-contact, one at a time: its
    states in ``batches`` (ascending, the first the sweep's ``offset``-th), rolled up as
    :func:`iter_roll_up`'s loop rolls them but from cold (no rolled chain, closing limits,
    held seams or interpolated profiles carried in from the segment below: a segment is
    made alone, ``cli/sweep_segments.py``). ``start`` and ``found``: the first
    self-contact pressure of the whole sweep and the states its search tested
    (:func:`search_segment`)."""
    if len(design.network.tubes) > ROLL_UP_MAX_TUBES:
        for batch in batches:
            yield from map(_not_solved, batch)
        return
    roll = RollUp(design, contact_model, first=False, dense=True)
    roll.start = start
    done = offset
    for batch in batches:
        tested = [found.pop(done + k, None) for k in range(len(batch))]
        done += len(batch)
        yield from roll._many(batch, tested)


def _batch_size(design: Design) -> int:
    """States rolled up a batch at a time (:meth:`RollUp._many`): as many as the stream
    makes together (``network.predict.BATCH`` tube states, up to a ``CHUNK``)."""
    from tubenet_cli.network import predict

    return max(1, min(predict.CHUNK, predict.BATCH // max(len(design.network.tubes), 1)))


def _chunks(states: Iterable[PressureState], size: int) -> Iterator[list[PressureState]]:
    """``states`` in lists of up to ``size``, in order."""
    it = iter(states)
    while batch := list(itertools.islice(it, size)):
        yield batch


def roll_up(
    prediction: NetworkPrediction, design: Design, contact_model: str = "rod", first: bool = True
) -> NetworkPrediction:
    """Every state of ``prediction`` with self-contact (rolled where it would pass through).

    Args:
        first: also find the pressure of first self-contact (a bisection in the pressure).
            In chunks of pressures: :class:`RollUp`, whose ``states`` carries from one to
            the next.
    """
    states = RollUp(design, contact_model, first).states(prediction.states)
    return dataclasses.replace(prediction, states=states)


def _extrapolated(seen: list[np.ndarray]) -> np.ndarray | None:
    """The next closing limits guessed from those of the pressures just below (a sweep's
    steps taken as even): they only spare tests (``neighbour_limits._limit``)."""
    if len(seen) == 3:
        return 3.0 * seen[2] - 3.0 * seen[1] + seen[0]
    if len(seen) == 2:
        return 2.0 * seen[1] - seen[0]
    return seen[0] if seen else None


def _not_solved(state: PressureState) -> PressureState:
    """A state of a network too large to roll: its closing notice says so."""
    if not any(n.code == CLOSED for n in state.warnings):
        return state
    notices = tuple(
        Notice(ROLL_UP_NOT_SOLVED, value=float(len(state.tubes)), threshold=ROLL_UP_MAX_TUBES)
        if n.code == CLOSED
        else n
        for n in state.warnings
    )
    return dataclasses.replace(state, warnings=notices)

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
from collections.abc import Callable, Iterable, Iterator

import numpy as np

from tubenet_cli.design.layout import Design
from tubenet_cli.mechanics.capsules import pair_gaps, witness_gaps
from tubenet_cli.mechanics.chain_model import seam_springs
from tubenet_cli.mechanics.neighbour_limits import Sheets, closing_limits, state_sheets
from tubenet_cli.mechanics.self_contact import RolledChain, solve_rolled, vertices_of
from tubenet_cli.mechanics.self_contact_check import seam_balance
from tubenet_cli.network.chain import chain_shape
from tubenet_cli.network.predict import NetworkPrediction, PressureState, predict_network
from tubenet_cli.network.rolled import SelfContact, TubeContact
from tubenet_cli.notices import CLOSED, ROLL_UP_NOT_SOLVED, Notice

__all__ = ["capsule_radii", "rolled_state", "roll_up", "iter_roll_up", "first_self_contact"]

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


def _touches(design: Design, state: PressureState) -> bool:
    """The predicted chain's capsules overlap somewhere (it would pass through itself)."""
    return _touching(design, state)[0]


def _touching(design: Design, state: PressureState, bound: bool = True):
    """(:func:`_touches`, the tubes' sheets and capsule radii if drawn to find out, else None).

    ``bound``: first try a bound of the radii that needs no profile (the roll-up, which
    draws every state's radii anyway, skips it).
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
        if pair_gaps(vertices, 1.01 * reach)[1].min() >= 0:
            return False, None, None
    sheets = state_sheets(design, state)
    radii = capsule_radii(design, state, sheets)
    return bool(pair_gaps(vertices, radii)[1].min() < 0), sheets, radii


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


def _rolled(design, state, first_pressure=None, previous=None, sheets=None, near=None, radii=None):
    """(state, the rolled chain or None): :func:`rolled_state` and what the next starts from.

    ``near``: guessed closing limits (``closing_limits``), from the pressures below.
    """
    length = design.network.length
    if sheets is None:
        sheets = state_sheets(design, state)
    if radii is None:
        radii = capsule_radii(design, state, sheets)
    springs = seam_springs(state.seams, length)[0]
    chords = np.asarray([t.w_eff_used for t in state.tubes])
    limits = closing_limits(design, state, sheets, near) if chords.size >= 3 else None
    solved = solve_rolled(chords, springs, radii, limits, previous) if chords.size >= 3 else None
    if solved is None:
        return _unrolled(state, radii), None
    widths = [t.width for t in design.network.tubes]
    chain = chain_shape(chords.tolist(), solved.turns.tolist(), widths, state.chain.end_turns)
    rows = np.asarray(solved.witnesses, dtype=int).reshape(-1, 3)
    gaps, _, nearest = witness_gaps(chain.vertices, radii, rows)
    contacts = []
    for (m, j, o), f, gap, q in zip(rows, solved.forces, gaps, nearest, strict=True):
        at_seam, other = chain.vertices[m], q
        a, b = (o, j) if o < j else (j, o)
        p_a, p_b = (at_seam, other) if o < j else (other, at_seam)
        contacts.append(
            TubeContact(int(a), int(b), float(f) / length, p_a, p_b, float(gap), int(m))
        )
    moments = springs.moment(solved.turns) / length  # N*m per m of tube
    reactions = solved.reactions / length  # neighbours pressed together at a held seam
    residual = float(np.max(np.abs(seam_balance(chain.vertices, moments - reactions, contacts))))
    contacts = sorted(contacts, key=lambda c: (c.tube_a, c.tube_b, c.seam))
    seams = tuple(
        dataclasses.replace(s, turn=chain.turns[k], curvature=chain.local_curvature[k])
        for k, s in enumerate(state.seams)
    )
    inside = len(chords) - 1 if solved.inside == "last" else 0
    notices = [n for n in state.warnings if n.code != CLOSED]
    notices.append(Notice(CLOSED, tubes=(inside,), threshold=first_pressure))
    contact = SelfContact(
        True,
        tuple(contacts),
        tuple(map(float, radii)),
        state.chain,
        first_pressure,
        residual,
        tuple(map(float, reactions)),
        tuple(map(float, limits)) if limits is not None else (),
    )
    rolled = dataclasses.replace(
        state, chain=chain, seams=seams, warnings=tuple(notices), self_contact=contact
    )
    return rolled, solved


def _unrolled(state: PressureState, radii: np.ndarray) -> PressureState:
    return dataclasses.replace(
        state, self_contact=SelfContact(False, (), tuple(map(float, radii)), state.chain)
    )


def roll_up(
    prediction: NetworkPrediction, design: Design, contact_model: str = "rod", first: bool = True
) -> NetworkPrediction:
    """Every state of ``prediction`` with self-contact (rolled where it would pass through).

    Args:
        first: also find the pressure of first self-contact (a bisection in the pressure).
    """
    order = sorted(range(len(prediction.states)), key=lambda i: prediction.states[i].pressure)
    ordered = [prediction.states[i] for i in order]  # ascending (NetworkPrediction's order)
    states: list[PressureState | None] = [None] * len(order)
    for i, state in zip(order, iter_roll_up(lambda: iter(ordered), design, contact_model, first),
                        strict=True):  # fmt: skip
        states[i] = state
    return dataclasses.replace(prediction, states=tuple(s for s in states if s is not None))


def iter_roll_up(
    passes: Callable[[], Iterable[PressureState]],
    design: Design,
    contact_model: str = "rod",
    first: bool = True,
) -> Iterator[PressureState]:
    """:func:`roll_up`'s states one at a time, for states ascending in pressure.

    ``passes()`` gives the states afresh at each call, the same each time: once for the
    search for the first touching state (with ``first``; it stops there), once for the
    loop. Nothing is kept per state but the capsule radii of the states the search tested.
    """
    if len(design.network.tubes) > ROLL_UP_MAX_TUBES:
        yield from map(_not_solved, passes())
        return
    found: dict[int, tuple] = {}  # the states tested before the loop: (touches, sheets, radii)
    start: float | None = None
    # the first state that touches (in pressure order) and the bisection below it (fewer
    # than 3 tubes never touch: no search, no pass)
    if first and len(design.network.tubes) >= 3:
        below = 0.0
        for k, state in enumerate(passes()):
            # with the bound: the states that pass it are profiled in the loop below, in
            # the order of their pressures (warm solves continue from the one below)
            touches, sheets, radii = _touching(design, state)
            found[k] = (touches, sheets if touches else None, radii)  # the touching one's
            if touches:
                start = first_self_contact(design, below, state.pressure, contact_model)
                break
            below = state.pressure
    previous: RolledChain | None = None  # a sweep: each rolled pressure starts from the last
    seen: list[np.ndarray] = []  # the closing limits of the rolled pressures just below
    last = -np.inf
    for k, state in enumerate(passes()):
        if state.pressure < last:
            raise ValueError("iter_roll_up: the states must be ascending in pressure")
        last = state.pressure
        sheets = None  # each state's sheets drawn where they are used: nothing kept per state
        if k in found:
            touches, sheets, radii = found.pop(k)
        else:
            touches, sheets, radii = _touching(design, state, bound=False)
        if radii is None:  # fewer than 3 tubes, or passed the bound before the loop
            radii = capsule_radii(design, state)
        if not touches:  # no capsules overlap: nothing to roll
            previous = None
            seen.clear()
            yield _unrolled(state, radii)
            continue
        near = _extrapolated(seen)
        rolled, previous = _rolled(design, state, start, previous, sheets, near, radii)
        sc = rolled.self_contact
        if sc is not None and sc.closing_limits:  # guesses for the next: a parabola through three
            seen[:] = [*seen[-2:], np.asarray(sc.closing_limits)]
        else:
            seen.clear()
        yield rolled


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

"""Self-contact of the chain of chords: the rolled shape of a network past a full turn (SI).

The chain (``chain_model``): chord i of length a_i at angle theta_i, seam k
(between chords k - 1 and k) turning by tau_k = theta_k - theta_(k-1), with a
rotational spring M_k(tau_k) at rest at the predicted turn tau0_k
(``springs.SeamSprings``, N*m for the whole tube length). Every chord is a
capsule of radius R_i; non-neighbouring capsules (|i - j| >= 2) may touch but
not overlap (unilateral, frictionless)::

    minimise  E(tau) = sum_k int M_k dtau          (seam springs' energy)
    subject to g_w(tau) >= 0   for every witness w = (seam m, chord j)

the gap between seam m's capsule end and chord j's capsule, whose derivative
in the turns is a moment arm (``capsules``). The KKT conditions
M_k = sum lambda_w dg_w/dtau_k (lambda >= 0, lambda g = 0) say that the spring
moment at every seam balances the moment of the contact forces on the chain
beyond it (checked independently in ``self_contact_check``).

Method: continuation in the rest turns from a shape that does not touch, the
predicted turns scaled down (and biased so that the last tube goes inside: the
spiral has one end in and one out, and a symmetric chain must choose) to the
predicted ones, each step an SLSQP minimisation from the last state; then an
active-set Newton polish of the KKT equations with the contact forces as
unknowns (first guess: non-negative least squares on the active gaps).

A sweep continues each pressure from the last by Newton on its active set (the fast
path, :func:`_continued`, to the polish's tolerance); a dense sweep's
(``roll_up.dense_sweep``) from the cubic through the last four solutions, by chord
Newton steps with a Jacobian kept from them (:func:`_continued_dense`): the same
equations to a stricter test, not the same bits.
"""

from __future__ import annotations

import dataclasses
import math
import operator
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from tubenet_cli.mechanics.capsules import (
    SMALL_PAIRS,
    WitnessRows,
    pair_gap_floats,
    pair_gap_values,
    pair_gaps,
    pairs_apart,
    segment_pairs,
    witness_floats,
    witness_gaps,
    witness_row_tuples,
    witness_rows,
)
from tubenet_cli.mechanics.kkt_newton import (
    CHORD_STRICT,
    SMALL_TUBES,
    FloatChain,
    chord_floats,
    inverse_of,
    jacobian_floats,
    newton_floats,
    sign_of,
    solve_active_set,
    vertex_floats,
)
from tubenet_cli.mechanics.slsqp import minimize_slsqp, nnls
from tubenet_cli.mechanics.springs import SeamSprings

__all__ = [
    "RolledChain",
    "vertices_of",
    "vertices_batch",
    "solve_rolled",
    "ACTIVE_GAP",
    "FORCE_FLOOR",
]

ACTIVE_GAP = 1e-7
"""Gap, as a fraction of the mean chord, under which a pair counts as touching."""

FORCE_FLOOR = 1e-6
"""Contact forces below this fraction of the largest are round-off, not contacts."""

STEP = 0.05  # rad: largest change of a rest turn per continuation step
FAST_STEP = 1e-3
"""rad: the largest change of a rest turn since the previous solve for which the fast
path (:func:`_continued`) is tried: a fine sweep's step (1e-4 rad at 10 000 steps); over
coarser steps the contacts change more often than not and the SLSQP step is taken
directly, as before (the shipped examples' results stay those of that path)."""
NEAR = 0.5  # chords: witnesses farther apart than this are left out of a step


@dataclass(frozen=True)
class RolledChain:
    """A solved chain with self-contact.

    Attributes:
        turns: seam turns tau_k, rad. vertices: (n + 1, 2) seam positions, m
            (chord 0 along +x from the origin).
        witnesses: (seam m, chord j, tube o at the seam) of every touching witness
            (``capsules``). forces: their contact forces lambda, N.
        energy: spring energy, J. inside: 'last' or 'first', the end inside the spiral.
        reactions: per seam, the moment of the neighbours pressed together at a seam
            held at its closing limit, N*m (0 elsewhere; M_k = contacts' moment + this).
    """

    turns: np.ndarray
    vertices: np.ndarray
    witnesses: tuple[tuple[int, int, int], ...]
    forces: np.ndarray
    energy: float
    inside: str
    reactions: np.ndarray
    rest: np.ndarray | None = None  # the springs' rest turns it was solved for, rad
    kkt: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None
    """(active witnesses as rows of ``capsules.witnesses``, their forces, seams held at
    their closing limit, their moments): the active set the next pressure starts from."""
    prior: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None
    """(rest turns, turns, forces, held moments) of the solution this one was continued
    from by the fast path (the same active set), else None: with this one, the two points
    from which the next pressure's start is extrapolated (:func:`_continued`)."""
    inverse: list[list[float]] | None = None
    """A dense sweep's chord Newton (``kkt_newton.chord_floats``): the inverse of the last
    Newton Jacobian of this active set, or None."""
    apart: bool = False
    """Its capsules were found apart (every pair gap >= -ACTIVE_GAP mean chords) by the
    dense fast path itself, so :func:`solve_rolled` need not look again."""
    history: tuple[tuple[float, list[float], list[float]], ...] = ()
    """A dense sweep's: (place along the sweep, rest turns, unknowns z) of up to the last
    HISTORY solutions of this active set, this one last (:func:`_dense_start`)."""


def vertices_of(chords: np.ndarray, turns: np.ndarray) -> np.ndarray:
    """Seam positions, m: chord 0 along +x from the origin, then turning by ``turns``."""
    n = len(chords)  # written into arrays made once: the same sums and products, in order
    theta = np.empty(n)
    theta[0] = 0.0
    np.add.accumulate(turns, out=theta[1:])  # np.cumsum's loop, without its wrapper
    steps = np.empty((n, 2))
    np.multiply(chords, np.cos(theta), out=steps[:, 0])
    np.multiply(chords, np.sin(theta), out=steps[:, 1])
    out = np.empty((n + 1, 2))
    out[0] = 0.0
    np.add.accumulate(steps, axis=0, out=out[1:])
    return out


def _rows(radii) -> np.ndarray:
    return witness_rows(radii)  # shared, read only


@lru_cache(maxsize=32)
def _every(radii: tuple[float, ...]) -> WitnessRows:
    """Every witness of the capsules ``radii`` (``_rows``), ready for evaluations."""
    return WitnessRows(_rows(radii), np.asarray(radii))


def _key(radii: np.ndarray) -> tuple[float, ...]:
    return tuple(float(r) for r in radii)


def _gap_jacobian(vertices: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(gaps, d gaps / d turns) of all witnesses, ``capsules.witness_gaps``."""
    every = _every(_key(radii))
    near = every.nearest(vertices)
    return every.values(vertices, near), every.jacobian(vertices, near)


def _all_gaps(vertices: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """The gaps of :func:`_gap_jacobian` alone (``capsules.witness_gap_values``: the same bits)."""
    return _every(_key(radii)).values(vertices)


def _active_gaps(vertices: np.ndarray, radii: np.ndarray, active) -> tuple[np.ndarray, np.ndarray]:
    """``_gap_jacobian``'s rows ``active`` (the same bits: every row is computed on its own)."""
    gaps, jac, _ = witness_gaps(vertices, radii, _rows(radii)[active])
    return gaps, jac


class _StepFunctions:
    """The energy, moments, gaps and gap Jacobian of one SLSQP step (``_solve_step``),
    scaled by k_ref and a_ref: ``SeamSprings.energy``/``moment`` and
    ``capsules.witness_gap_values``/``witness_gaps`` with the same arithmetic (the same
    bits), the constants of the step made once and what an iterate's values and
    derivatives share (seam positions, nearest points, turns less rest) made once per
    iterate: SLSQP asks for the derivatives where it last asked for the values.
    """

    def __init__(self, chords, springs: SeamSprings, radii, rows, k_ref, a_ref) -> None:
        self.chords, self.springs, self.k_ref, self.a_ref = chords, springs, k_ref, a_ref
        self.rows = WitnessRows(rows, radii)
        self._half_k = 0.5 * springs.k_contact  # 0.5 * k_c * (tau - tau0) ** 2, in that order
        self._piecewise = bool(np.any(springs.sign != 0))
        self._key: bytes | None = None

    def _at(self, t: np.ndarray) -> None:
        key = t.tobytes()
        if key == self._key:
            return
        self._key = key
        self._vertices = vertices_of(self.chords, t)
        self._near = None
        springs = self.springs
        self._diff = t - springs.rest
        past = False
        if self._piecewise:  # SeamSprings._opening: is any seam past its opening turn?
            past = bool(((springs.sign != 0) & (springs.sign * self._diff > springs.opening)).any())
        self._past = past

    def _nearest(self):
        if self._near is None:
            self._near = self.rows.nearest(self._vertices)
        return self._near

    def energy(self, t: np.ndarray) -> float:
        self._at(t)
        if self._past:
            return self.springs.energy(t) / self.k_ref
        return float(np.add.reduce(self._half_k * (self._diff * self._diff))) / self.k_ref

    def moment(self, t: np.ndarray) -> np.ndarray:
        self._at(t)
        if self._past:
            return self.springs.moment(t) / self.k_ref
        moment: np.ndarray = self.springs.k_contact * self._diff / self.k_ref
        return moment

    def gaps(self, t: np.ndarray) -> np.ndarray:
        self._at(t)
        return self.rows.values(self._vertices, self._nearest()) / self.a_ref

    def jacobian(self, t: np.ndarray) -> np.ndarray:
        self._at(t)
        return self.rows.jacobian(self._vertices, self._nearest()) / self.a_ref


def _solve_step(chords, springs: SeamSprings, radii, start, k_ref, a_ref, rows, limits):
    """SLSQP from ``start`` with the given springs (energy scaled by k_ref, gaps by a_ref),
    constrained by the witnesses ``rows``."""
    step = _StepFunctions(chords, springs, radii, rows, k_ref, a_ref)
    bounds: list[tuple[float | None, float | None]] = [
        (None, None) if np.isnan(x) else ((x, None) if x < 0 else (None, x)) for x in limits
    ]
    return minimize_slsqp(  # scipy's SLSQP loop without its wrappers: the same bits
        step.energy, step.moment, step.gaps, step.jacobian, start, bounds, ftol=1e-14, maxiter=500
    )


def _step(chords, springs: SeamSprings, radii, start, k_ref, a_ref, every: WitnessRows, limits):
    """One continuation step with the witnesses within NEAR chords, all of them if one closes
    (``every``: all the witnesses)."""
    rows = every.rows
    near = rows[every.values(vertices_of(chords, start)) < NEAR * a_ref]
    turns = _solve_step(chords, springs, radii, start, k_ref, a_ref, near, limits)
    if every.values(vertices_of(chords, turns)).min() < -ACTIVE_GAP * a_ref:
        turns = _solve_step(chords, springs, radii, start, k_ref, a_ref, rows, limits)
    return turns


def _spring_moments(springs: SeamSprings):
    """``springs.moment``, its first branch written out when no seam can open (linear
    springs: what ``SeamSprings.moment`` returns then, the same product)."""
    if np.any(springs.sign != 0):
        return springs.moment
    k, rest = springs.k_contact, springs.rest
    return lambda turns: k * (turns - rest)


def vertices_batch(chords: np.ndarray, turns: np.ndarray) -> np.ndarray:
    """(b, n + 1, 2): :func:`vertices_of` of every row of ``turns`` (b, n - 1), each row's
    the same sums and products, in the same order, as it would get alone; ``chords``: (n,)
    for every row, or (b, n), a row's own."""
    b, n = turns.shape[0], turns.shape[1] + 1
    theta = np.empty((b, n))
    theta[:, 0] = 0.0
    np.add.accumulate(turns, axis=1, out=theta[:, 1:])
    steps = np.empty((b, n, 2))
    np.multiply(chords, np.cos(theta), out=steps[..., 0])
    np.multiply(chords, np.sin(theta), out=steps[..., 1])
    out = np.empty((b, n + 1, 2))
    out[:, 0] = 0.0
    np.add.accumulate(steps, axis=1, out=out[:, 1:])
    return out


def _newton(chords, springs, radii, turns, active, forces, fixed, nus, limits, a_ref):
    """Newton on the KKT equations of one active set; (turns, forces, nus) or None.

    The equilibrium residuals: moments, closed gaps, turns held at their closing limit;
    their Jacobian in the turns by forward differences, in the forces and moments exact
    (the gap Jacobian of the residual's own evaluation at z). The n_tau moved copies of z
    are evaluated as one batch (``vertices_batch``, ``WitnessRows`` on a batch; the
    moments of the contact forces one chain at a time, as ``jac.T @ forces`` alone):
    every difference quotient the bits of the one-by-one evaluation
    (``tests/mechanics/test_roll_step_functions.py``).
    """
    z = np.concatenate([turns, forces, nus])
    nt, nf, k_ref = turns.size, forces.size, float(np.max(np.abs(springs.k_contact)))
    rows = WitnessRows(_rows(radii)[active], radii)
    sigma, held = -np.sign(limits[fixed]), limits[fixed]
    moments = _spring_moments(springs)

    def residual(z):  # (residuals, d gaps / d turns) at z
        t = z[:nt]
        vertices = vertices_of(chords, t)
        near = rows.nearest(vertices)
        gaps, jac = rows.values(vertices, near), rows.jacobian(vertices, near)
        moment = moments(t) - jac.T @ z[nt : nt + nf]
        moment[fixed] -= sigma * z[nt + nf :]
        return np.concatenate([moment, gaps, sigma * (t[fixed] - held)]), jac

    def residuals(batch):  # residual(z)[0] of every row of the batch
        t = batch[:, :nt]
        vertices = vertices_batch(chords, t)
        near = rows.nearest(vertices)
        gaps, jac = rows.values(vertices, near), rows.jacobian(vertices, near)
        contact = np.empty_like(t)
        for k in range(batch.shape[0]):
            contact[k] = jac[k].T @ batch[k, nt : nt + nf]
        moment = moments(t) - contact
        moment[:, fixed] -= sigma * batch[:, nt + nf :]
        return np.concatenate([moment, gaps, sigma * (t[:, fixed] - held)], axis=1)

    lanes = np.arange(nt)
    for _ in range(30):
        f, jac = residual(z)
        if np.max(np.abs(f[:nt])) < 1e-13 * k_ref and np.max(np.abs(f[nt:]), initial=0.0) < (
            1e-13 * a_ref
        ):
            return z[:nt], z[nt : nt + nf], z[nt + nf :]
        # d/dturns by differences (turn c moved by h_c in row c), d/dforces and d/dnus exact
        h = np.array([1e-7 * max(1.0, abs(z[col])) for col in range(nt)])
        moved = np.repeat(z[None, :], nt, axis=0)
        moved[lanes, lanes] += h
        jac_f = np.zeros((f.size, z.size))
        jac_f[:, :nt] = ((residuals(moved) - f) / h[:, None]).T
        jac_f[:nt, nt : nt + nf] = -jac.T
        jac_f[fixed, nt + nf + np.arange(fixed.size)] = np.sign(limits[fixed])
        z = z - np.linalg.lstsq(jac_f, f, rcond=None)[0]
    return None


def _polish(chords, springs, radii, turns, a_ref, limits):
    """Active-set Newton, forces from NNLS on the near-closed gaps first.

    Returns (turns, active witnesses, forces, held seams, their moments); the seam
    reactions M_k - contact moment are :func:`_reactions` of the last two.
    A contact or a held seam whose force turns negative lets go, a pair that overlaps or
    a seam past its limit joins; if no set converges, the SLSQP state is returned.
    """
    gaps, jac = _gap_jacobian(vertices_of(chords, turns), radii)
    near = np.flatnonzero(gaps < 1e-4 * a_ref)
    held = np.flatnonzero(np.abs(turns - limits) < 1e-9)
    sigma = -np.sign(limits[held])
    basis = np.hstack([jac[near].T, np.eye(turns.size)[:, held] * sigma])
    first = nnls(basis, springs.moment(turns)) if basis.size else np.zeros(0)
    start_f, start_n = first[: near.size], first[near.size :]
    active, forces = near[start_f > 0], start_f[start_f > 0]
    fixed, nus = held, start_n
    for _ in range(2 * (gaps.size + turns.size) + 1):
        solved = _newton(chords, springs, radii, turns, active, forces, fixed, nus, limits, a_ref)
        if solved is None:
            break
        turns_p, forces_p, nus_p = solved
        gaps_p = _all_gaps(vertices_of(chords, turns_p), radii)
        past = -np.sign(limits) * (turns_p - limits)  # < 0: closed past the limit
        past[fixed] = 0.0
        if forces_p.size and forces_p.min() < 0.0:  # this contact lets go
            keep = np.arange(active.size) != int(np.argmin(forces_p))
            active, forces, nus = active[keep], forces_p[keep], nus_p
        elif nus_p.size and nus_p.min() < 0.0:  # the neighbours let go
            keep = np.arange(fixed.size) != int(np.argmin(nus_p))
            fixed, nus, forces = fixed[keep], nus_p[keep], forces_p
        elif gaps_p.min() < -ACTIVE_GAP * a_ref:  # a pair closes
            active, forces = np.append(active, int(np.argmin(gaps_p))), np.append(forces_p, 0.0)
            nus = nus_p
        elif np.nanmin(past, initial=0.0) < -1e-10:  # a seam closes past its limit
            fixed, nus = np.append(fixed, int(np.nanargmin(past))), np.append(nus_p, 0.0)
            forces = forces_p
        else:
            return turns_p, active, forces_p, fixed, nus_p
    return turns, near, start_f, held, start_n


def _reactions(n: int, fixed, nus, limits) -> np.ndarray:
    out = np.zeros(n)
    out[fixed] = -np.sign(limits[fixed]) * nus
    return out


def _start(chords, rest, radii, bias, a_ref):
    """Scaled, biased rest turns whose unconstrained chain touches nowhere: the first of the
    scales 0.99, 0.98, ... 0.01 that is 1e-3 mean chords apart, else no turns at all. A
    few tubes: one scale at a time (``pair_gap_values`` on floats); more: 16 at a time, as
    a batch (each chain's gaps the bits it gets alone)."""
    ramp = np.linspace(-1.0, 1.0, rest.size) * bias
    if len(segment_pairs(len(chords))) <= SMALL_PAIRS:  # a few tubes: one scale at a time
        for scale in np.linspace(1.0, 0.0, 101)[1:]:
            turns = scale * rest * (1.0 + ramp)
            gaps = pair_gap_values(vertices_of(chords, turns), radii)
            if gaps.min(initial=np.inf) > 1e-3 * a_ref:
                return turns
        return np.zeros_like(rest)
    scales = np.linspace(1.0, 0.0, 101)[1:]
    for first in range(0, scales.size, 16):
        turns = scales[first : first + 16, None] * rest * (1.0 + ramp)
        gaps = pair_gaps(vertices_batch(chords, turns), radii)[1]
        apart = np.flatnonzero(gaps.min(axis=1, initial=np.inf) > 1e-3 * a_ref)
        if apart.size:
            return turns[apart[0]].copy()
    return np.zeros_like(rest)


def _roll(chords, springs: SeamSprings, radii, inside: str, limits, start=None) -> RolledChain:
    """The rolled chain with ``inside`` end in: continuation in the rest turns from a
    shape that does not touch, or from the turns ``start`` of a neighbouring solution
    (its rest turns differ by less than STEP: one step)."""
    rest = springs.rest
    a_ref = float(np.mean(chords))
    k_ref = float(np.mean(springs.k_contact))
    every = _every(_key(radii))
    rows = every.rows
    if start is None:
        bias = 0.15 if inside == "last" else -0.15
        turns = _start(chords, rest, radii, bias, a_ref)
        start = turns.copy()
        steps = max(1, int(np.ceil(np.max(np.abs(rest - start)) / STEP)))
    else:
        turns, steps = np.array(start, dtype=float), 1
    for t in np.linspace(0.0, 1.0, steps + 1)[1:]:
        moved = dataclasses.replace(springs, rest=start + t * (rest - start))
        turns = _step(
            chords, moved if t < 1.0 else springs, radii, turns, k_ref, a_ref, every, limits
        )
    turns, active, forces, fixed, nus = _polish(chords, springs, radii, turns, a_ref, limits)
    return _chain(chords, springs, turns, rows, (active, forces, fixed, nus), inside, limits)


def _chain(
    chords, springs: SeamSprings, turns, rows, kkt, inside: str, limits, prior=None, vertices=None
) -> RolledChain:
    """The :class:`RolledChain` of a solved state: contacts below FORCE_FLOOR dropped
    (``vertices``: its :func:`vertices_of`, if made)."""
    active, forces, fixed, nus = kkt
    keep = forces > FORCE_FLOOR * float(forces.max(initial=0.0))
    return RolledChain(
        turns,
        vertices_of(chords, turns) if vertices is None else vertices,
        tuple((int(rows[a, 0]), int(rows[a, 1]), int(rows[a, 2])) for a in active[keep]),
        forces[keep],
        _energy(springs, turns),
        inside,
        _reactions(turns.size, fixed, nus, limits),
        springs.rest,
        (active, forces, fixed, nus),
        prior,
    )


def _energy(springs: SeamSprings, turns: np.ndarray) -> float:
    """``springs.energy(turns)``: for fewer than 8 seams on Python floats (numpy sums
    fewer than 8 terms in order, from 0, and its terms are these operations: the same
    bits)."""
    if turns.size >= 8:
        return springs.energy(turns)
    return _energy_floats(springs, turns.tolist())


def _energy_floats(springs: SeamSprings, turns: list[float]) -> float:
    """:func:`_energy` of turns given as a list of fewer than 8 (the same bits)."""
    total = 0.0
    rests, k_cs, k_fs, openings, signs = springs.floats
    for t, rest, k, k_f, sign, opening in zip(
        turns, rests, k_cs, k_fs, signs, openings, strict=True
    ):
        d = sign * (t - rest)
        if sign != 0.0 and d > opening:  # past the kink: SeamSprings.energy's terms
            e = d - opening  # (x ** 2: numpy squares as x * x)
            total += (0.5 * k * (opening * opening) + k * opening * e) + 0.5 * k_f * (e * e)
            continue
        d = t - rest
        total += (0.5 * k) * (d * d)  # 0.5 * k_c * (tau - tau0) ** 2, in that order
    return total


def _continued(
    chords,
    springs: SeamSprings,
    radii,
    limits,
    previous: RolledChain,
    a_ref=None,
    dense: bool = False,
):
    """The fast path of a sweep: Newton on the KKT equations of ``previous``'s active set
    (same contacts touching, same seams held) from its turns, or None
    (``kkt_newton.solve_active_set``: the same equations and tolerance as :func:`_newton`,
    its difference quotients in one batched pass; a chain of up to SMALL_TUBES tubes on
    Python floats, :func:`_continued_small`, the same bits). ``a_ref``: the mean chord.

    Accepted only where :func:`_polish` would accept its own last Newton solve: every
    force and every held seam's moment >= 0, no witness gap below -ACTIVE_GAP (mean
    chord), no seam closed past its limit. Anything else (a contact that lets go or a
    pair that closes, an active set that changed) returns None: the caller solves
    by SLSQP as before.

    Newton starts from ``previous``'s solution, or, when that was itself continued by
    this path (``previous.prior``), from the line through the two extrapolated to the
    new rest turns (a sweep's step: one Newton step then converges, not two). Either
    start converges to the same equations' solution within their tolerance.
    """
    if previous.kkt is None:
        return None
    if a_ref is None:  # the mean chord
        a_ref = float(np.mean(chords))
    if chords.size <= SMALL_TUBES:
        if dense:
            return _continued_dense(chords, springs, radii, limits, previous, a_ref)
        return _continued_small(chords, springs, radii, limits, previous, a_ref)
    active, forces, fixed, nus = previous.kkt
    rows = _rows(radii)
    turns = previous.turns
    along = _along(previous, springs, forces, nus)
    if along is not None:
        assert previous.prior is not None  # (_along: a line only through a prior)
        _, turns0, forces0, nus0 = previous.prior
        turns = turns + along * (turns - turns0)
        forces = forces + along * (forces - forces0)
        nus = nus + along * (nus - nus0)
    solved = solve_active_set(
        chords, springs, radii, rows[active], turns, forces, fixed, nus, limits
    )
    if solved is None:
        return None
    turns, forces, nus = solved
    vertices = vertices_of(chords, turns)
    radii_l = radii.tolist()
    rows_t = witness_row_tuples(radii_l)
    seams = vertices.tolist()
    if not _accepted(seams, radii_l, rows_t, turns.tolist(), forces.tolist(), fixed.tolist(),
                     nus.tolist(), limits.tolist(), a_ref):  # fmt: skip
        return None
    _, forces1, _, nus1 = previous.kkt
    prior = (previous.rest, previous.turns, forces1, nus1) if previous.rest is not None else None
    kkt = (active, forces, fixed, nus)
    return _chain(chords, springs, turns, rows, kkt, previous.inside, limits, prior, vertices)


def _along(previous: RolledChain, springs: SeamSprings, forces, nus) -> float | None:
    """How far along the line through the two previous rest turns the new ones lie (clipped
    to +-2), the fast path's start (:func:`_continued`); None: no such line."""
    if previous.prior is None or previous.rest is None:
        return None
    rest0, _, forces0, nus0 = previous.prior
    step = previous.rest - rest0
    square = float(step @ step)
    if not (square > 0.0 and forces0.shape == forces.shape and nus0.shape == nus.shape):
        return None
    along = float((springs.rest - previous.rest) @ step / square)
    return -2.0 if along < -2.0 else (2.0 if along > 2.0 else along)  # np.clip's


def _continued_small(chords, springs: SeamSprings, radii, limits, previous: RolledChain, a_ref):
    """:func:`_continued` of a chain of up to SMALL_TUBES tubes on Python floats: the
    start, the Newton iterations (``kkt_newton.newton_floats``), the checks and the
    :class:`RolledChain` with the operations of the numpy path in its order (the same
    bits; ``tests/mechanics/test_roll_floats.py``)."""
    assert previous.kkt is not None
    active, forces, fixed, nus = previous.kkt
    radii_l, limits_l = radii.tolist(), limits.tolist()
    rows_t = witness_row_tuples(radii_l)
    active_l, fixed_l = active.tolist(), fixed.tolist()
    turns_l, forces_l, nus_l = previous.turns.tolist(), forces.tolist(), nus.tolist()
    along = _along(previous, springs, forces, nus)
    if along is not None:  # x + along * (x - x0), elementwise as numpy
        assert previous.prior is not None  # (_along: a line only through a prior)
        _, turns0, forces0, nus0 = previous.prior
        turns_l = [x + along * (x - x0) for x, x0 in zip(turns_l, turns0.tolist(), strict=True)]
        forces_l = [x + along * (x - x0) for x, x0 in zip(forces_l, forces0.tolist(), strict=True)]
        nus_l = [x + along * (x - x0) for x, x0 in zip(nus_l, nus0.tolist(), strict=True)]
    chain = FloatChain(
        chords.tolist(),
        springs.rest.tolist(),
        springs.k_contact.tolist(),
        springs.k_free.tolist(),
        springs.opening.tolist(),
        springs.sign.tolist(),
        radii_l,
        [rows_t[a] for a in active_l],
        fixed_l,
        limits_l,
    )
    nt, nf = len(turns_l), len(forces_l)
    solved = newton_floats(chain, turns_l + forces_l + nus_l, nt, nf, a_ref)
    if solved is None:
        return None
    z, (xs, ys) = solved
    seams = list(zip(xs, ys, strict=True))  # the last residual's vertices_of(chords, turns)
    turns_l, forces_l, nus_l = z[:nt], z[nt : nt + nf], z[nt + nf :]
    if not _accepted(seams, radii_l, rows_t, turns_l, forces_l, fixed_l, nus_l, limits_l, a_ref):
        return None
    _, forces1, _, nus1 = previous.kkt
    prior = (previous.rest, previous.turns, forces1, nus1) if previous.rest is not None else None
    turns, forces = np.array(turns_l), np.array(forces_l)
    nus = np.array(nus_l, dtype=float)
    floor = FORCE_FLOOR * max([0.0, *forces_l])  # forces.max(initial=0.0), all >= 0 here
    keep = [f > floor for f in forces_l]
    reactions = [0.0] * nt  # _reactions: -sign(limit) * nu at the held seams
    for k, nu in zip(fixed_l, nus_l, strict=True):
        reactions[k] = -sign_of(limits_l[k]) * nu
    return RolledChain(
        turns,
        np.array(seams),
        tuple(rows_t[a] for a, kept in zip(active_l, keep, strict=True) if kept),
        np.array([f for f, kept in zip(forces_l, keep, strict=True) if kept], dtype=float),
        _energy(springs, turns),
        previous.inside,
        np.array(reactions),
        springs.rest,
        (active, forces, fixed, nus),
        prior,
    )


def _continued_dense(chords, springs: SeamSprings, radii, limits, previous: RolledChain, a_ref):
    """:func:`_continued_small` of a dense sweep's pressure (``roll_up.dense_sweep``): a
    solution of the same equations to the same tolerance or less, not the same bits.

    Newton starts from the polynomial through the last HISTORY solutions of the active
    set (:func:`_dense_start`; else from the line of :func:`_along`) and takes chord
    steps with the inverse Jacobian ``previous`` kept (``kkt_newton.chord_floats``; a new
    Jacobian at the answer where they took more than one); without one, or where they do
    not converge, Newton's steps, whose last Jacobian is kept. Accepted as there, the
    witness gaps checked through the pair gaps (each witness's gap is at least the gap of
    the pair of its seam's chord and its chord: a seam is an end of its chord), which
    :func:`solve_rolled` then need not check again (``apart``).
    """
    assert previous.kkt is not None
    active, forces, fixed, nus = previous.kkt
    radii_l, limits_l = radii.tolist(), limits.tolist()
    rests, k_cs, k_fs, openings, signs = springs.floats
    rows_t = witness_row_tuples(radii_l)
    active_l, fixed_l = active.tolist(), fixed.tolist()
    nt, nf = len(rests), len(active_l)
    at, start = _dense_start(previous.history, rests)
    if start is None:
        start = previous.turns.tolist() + forces.tolist() + nus.tolist()
        along = _along(previous, springs, forces, nus)
        if along is not None:
            assert previous.prior is not None  # (_along: a line only through a prior)
            _, turns0, forces0, nus0 = previous.prior
            before = turns0.tolist() + forces0.tolist() + nus0.tolist()
            start = [x + along * (x - x0) for x, x0 in zip(start, before, strict=True)]
    chain = FloatChain(
        chords.tolist(), rests, k_cs, k_fs, openings, signs, radii_l,
        [rows_t[a] for a in active_l], fixed_l, limits_l,
    )  # fmt: skip
    inverse = previous.inverse
    solved = None
    if inverse is not None and len(inverse) == len(start):
        chorded = chord_floats(chain, start, nt, a_ref, inverse)
        if chorded is not None:
            solved = chorded[:2]
            if chorded[2] > 1:  # the kept Jacobian has drifted: a new one, at the answer
                inverse = inverse_of(jacobian_floats(chain, solved[0], nt, nf))
    if solved is None:
        jacobians: list = []
        solved = newton_floats(chain, start, nt, nf, a_ref, jacobians, CHORD_STRICT)
        if jacobians:
            inverse = inverse_of(jacobians[-1])
    if solved is None:
        return None
    z, (xs, ys) = solved
    turns_l, forces_l, nus_l = z[:nt], z[nt : nt + nf], z[nt + nf :]
    if not _held(turns_l, forces_l, fixed_l, nus_l, limits_l):
        return None
    # every pair gap >= -ACTIVE_GAP mean chords (NaN fails; no pairs, or a chord of
    # length 0, fail: the exact path's)
    if len(xs) < 4 or pairs_apart(xs, ys, radii_l, -ACTIVE_GAP * a_ref) is not True:
        return None
    seams = list(zip(xs, ys, strict=True))
    prior = (previous.rest, previous.turns, forces, nus) if previous.rest is not None else None
    floor = FORCE_FLOOR * max([0.0, *forces_l])
    keep = [f > floor for f in forces_l]
    reactions = [0.0] * nt
    for k, nu in zip(fixed_l, nus_l, strict=True):
        reactions[k] = -sign_of(limits_l[k]) * nu
    return RolledChain(
        np.array(turns_l),
        np.array(seams),
        tuple(rows_t[a] for a, kept in zip(active_l, keep, strict=True) if kept),
        np.array([f for f, kept in zip(forces_l, keep, strict=True) if kept], dtype=float),
        _energy_floats(springs, turns_l) if nt < 8 else springs.energy(np.array(turns_l)),
        previous.inside,
        np.array(reactions),
        springs.rest,
        (active, np.array(forces_l), fixed, np.array(nus_l, dtype=float)),
        prior,
        inverse,
        True,
        (*previous.history[1 - HISTORY :], (at, rests, z)),
    )


HISTORY = 4  # (the cubic: _dense_start takes four)
"""A dense sweep's fast path starts Newton from the cubic through this many of the last
solutions of its active set (:func:`_dense_start`)."""


def _dense_start(history, rest: list[float]) -> tuple[float, list[float] | None]:
    """A dense sweep's Newton start: (the new rest turns' place s along the sweep, the
    unknowns z of the last HISTORY solutions of the active set extrapolated to it by the
    cubic (Lagrange) through them, or None with fewer of them or with steps far from
    even, where a polynomial extrapolates badly).

    ``history``: (s, rest turns, z) of each, the last one last; s is the length of the
    rest turns' path so far (the rest turns are what the solution follows: a better
    coordinate than ln P, which the tables' interpolated turns follow only piecewise).
    """
    if not history:
        return 0.0, None
    u3, last, z3 = history[-1]
    step = list(map(operator.sub, rest, last))
    at = u3 + math.sqrt(sum(map(operator.mul, step, step)))
    if len(history) < HISTORY:
        return at, None
    (u0, _, z0), (u1, _, z1), (u2, _, z2) = history[-4:-1]
    gap = at - u3
    low, high = 0.5 * gap, 2.0 * gap
    if not (low <= u1 - u0 <= high and low <= u2 - u1 <= high and low <= u3 - u2 <= high):
        return at, None
    if not len(z0) == len(z1) == len(z2) == len(z3):
        return at, None
    d0, d1, d2, d3 = at - u0, at - u1, at - u2, at - u3  # the Lagrange weights at ``at``
    w0 = d1 * d2 * d3 / ((u0 - u1) * (u0 - u2) * (u0 - u3))
    w1 = d0 * d2 * d3 / ((u1 - u0) * (u1 - u2) * (u1 - u3))
    w2 = d0 * d1 * d3 / ((u2 - u0) * (u2 - u1) * (u2 - u3))
    w3 = d0 * d1 * d2 / ((u3 - u0) * (u3 - u1) * (u3 - u2))
    return at, [
        w0 * a + w1 * b + w2 * c + w3 * d for a, b, c, d in zip(z0, z1, z2, z3, strict=True)
    ]


def _held(turns, forces, fixed, nus, limits) -> bool:
    """:func:`_accepted`'s checks but the witness gaps', on lists."""
    if any(map((0.0).__gt__, forces)) or any(map((0.0).__gt__, nus)):  # x < 0 (NaN not)
        return False
    copysign = math.copysign
    for k, (t, limit) in enumerate(zip(turns, limits, strict=True)):
        # held, NaN (none) or sign 0: no test
        if limit == limit and limit != 0.0 and k not in fixed:
            if -copysign(1.0, limit) * (t - limit) < -1e-10:
                return False
    return True


def _accepted(seams: list, radii, rows, turns, forces, fixed, nus, limits, a_ref) -> bool:
    """:func:`_continued`'s checks of a Newton answer, on Python floats: every force and
    held moment >= 0, no witness gap (``_all_gaps``' arithmetic: ``capsules.witness_floats``)
    below -ACTIVE_GAP mean chords, no free seam past its limit by 1e-10 rad
    (-sign(limit) (turn - limit), NaN limits none). The same decisions as numpy's
    ``min``s of the same values (a NaN answer never converges to get here). All lists:
    ``seams`` the seam positions (x, y), ``rows`` every witness (m, j, o)."""
    if any(f < 0.0 for f in forces) or any(n < 0.0 for n in nus):
        return False
    floor = -ACTIVE_GAP * a_ref
    if any(gap < floor for gap, _, _ in witness_floats(seams, radii, rows)):
        return False
    held = set(fixed)
    for k, (t, limit) in enumerate(zip(turns, limits, strict=True)):
        if k in held or limit != limit or limit == 0.0:  # held, NaN (none), sign 0
            continue
        if -math.copysign(1.0, limit) * (t - limit) < -1e-10:
            return False
    return True


def _mean(values: np.ndarray) -> float:
    """``float(np.mean(values))``: fewer than 8 values on floats (numpy sums them in
    order from 0, then divides by their count: the same bits)."""
    if not 1 <= values.size < 8:
        return float(np.mean(values))
    total = 0.0
    for x in values.tolist():
        total += x
    return total / values.size


def _mean_floats(values: list[float]) -> float:
    """:func:`_mean` of a list of 1 to 7 floats (the same sum in order, the same bits)."""
    if not 1 <= len(values) < 8:
        return float(np.mean(values))
    total = 0.0
    for x in values:
        total += x
    return total / len(values)


def _apart(vertices: np.ndarray, radii: np.ndarray, floor: float) -> bool:
    """``pair_gap_values(vertices, radii).min() >= floor``, on floats for a few tubes."""
    gaps = None
    if len(vertices) - 1 <= SMALL_TUBES:
        gaps = pair_gap_floats(vertices.tolist(), radii.tolist())
    if gaps is None:
        gaps = pair_gap_values(vertices, radii).tolist()
    if not gaps:  # numpy's min of no gaps: an error
        raise ValueError("zero-size array to reduction operation minimum which has no identity")
    return all(gap >= floor for gap in gaps)


def _symmetric(chords, springs: SeamSprings, radii) -> bool:
    """The chain reads the same from either end (chords, radii, springs)."""
    fields = (springs.rest, springs.k_contact, springs.k_free, springs.opening, springs.sign)
    return all(np.array_equal(x, x[::-1]) for x in (chords, radii, *fields))


def solve_rolled(
    chords,
    springs: SeamSprings,
    radii,
    limits=None,
    previous: RolledChain | None = None,
    dense: bool = False,
) -> RolledChain | None:
    """The rolled chain of lowest energy (last or first end inside), or None if it does not touch.

    Args:
        chords: chord lengths a_i, m. springs: the seam springs (N*m/rad).
        radii: capsule radius of every chord, m.
        limits: per seam, the turn at which its neighbours press together (rad, the sign
            of the rest turn, at least as far; NaN: none); the seam closes no further.
        previous: the solution at a neighbouring pressure (a sweep): when every rest turn
            is within STEP of the rest turns it was solved for, the chain continues from
            its turns, on its side (the same end inside), instead of from a shape that
            does not touch: first, within FAST_STEP, by Newton on its active set
            (:func:`_continued`), then, if the active set changed, by one SLSQP step and
            the polish.
        dense: a dense sweep's pressure (``roll_up.dense_sweep``): the fast path starts
            from the solutions below and takes chord Newton steps with a Jacobian kept
            from them (:func:`_continued_dense`), a solution to the same tolerance or
            less but not the same bits.
    """
    chords_a, radii_a = np.asarray(chords, float), np.asarray(radii, float)
    n = springs.rest.size
    limits_a = np.full(n, np.nan) if limits is None else np.asarray(limits, float)
    free = None
    chords_l = None
    if 1 <= chords_a.size <= SMALL_TUBES:  # pair_gap_values on floats: the same bits
        chords_l = chords_a.tolist()
        xs, ys = vertex_floats(chords_l, springs.floats[0])
        free = pairs_apart(xs, ys, radii_a.tolist(), 0.0)
    if free is None:
        gaps = pair_gap_values(vertices_of(chords_a, springs.rest), radii_a).tolist()
        free = all(map((0.0).__le__, gaps))
    if free:  # none, or none closed (numpy's min >= 0, NaN not)
        return None
    shift = math.inf  # the largest change of a rest turn since ``previous``, rad
    if previous is not None and previous.rest is not None and previous.rest.size == n:
        # a dense answer's rest turns as floats: its history's last (the same floats)
        last = previous.history[-1][1] if previous.history else previous.rest.tolist()
        moved = list(map(abs, map(operator.sub, springs.floats[0], last)))
        shift = math.nan if any(map(math.isnan, moved)) else max(moved, default=-math.inf)
    if shift < STEP:  # np.max(np.abs(rest - previous.rest)), its NaN failing as there
        assert previous is not None
        a_ref = _mean(chords_a) if chords_l is None else _mean_floats(chords_l)
        fine = shift < FAST_STEP
        fast = (
            _continued(chords_a, springs, radii_a, limits_a, previous, a_ref, dense)
            if fine
            else None
        )
        if fast is not None and (fast.apart or _apart(fast.vertices, radii_a, -ACTIVE_GAP * a_ref)):
            return fast
        warm = _roll(chords_a, springs, radii_a, previous.inside, limits_a, previous.turns)
        if pair_gap_values(warm.vertices, radii_a).min() >= -ACTIVE_GAP * a_ref:
            return warm
    last = _roll(chords_a, springs, radii_a, "last", limits_a)
    if _symmetric(chords_a, springs, radii_a) and np.array_equal(
        limits_a, limits_a[::-1], equal_nan=True
    ):  # the mirror image has the same energy
        return last
    first = _roll(chords_a, springs, radii_a, "first", limits_a)
    return first if first.energy < last.energy * (1.0 - 1e-6) else last  # mirror images tie

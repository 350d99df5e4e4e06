"""Self-contact of the chain of chords: the rolled shape of a network past a full turn (SI).

The chain (``chain_model``): chord i of length a_i at angle theta_i, seam k
(between chords k - 1 and k) turning by tau_k = theta_k - theta_(k-1), with a
rotational spring M_k(tau_k) at rest at the predicted turn tau0_k
(``springs.SeamSprings``, N*m for the whole tube length). Every chord is a
capsule of radius R_i; non-neighbouring capsules (|i - j| >= 2) may touch but
not overlap (unilateral, frictionless)::

    minimise  E(tau) = sum_k int M_k dtau          (seam springs' energy)
    subject to g_ij(tau) = d_ij(tau) - R_i - R_j >= 0   for all j >= i + 2

with d_ij the distance between chords i and j. Turning seam k rotates the
chain beyond it about seam k, so (closest points p_i, p_j, n = (p_j - p_i)/d)

    dg_ij/dtau_k = (p_j - r_k) x n    for i < k <= j, else 0.

The KKT conditions M_k = sum lambda_ij dg_ij/dtau_k (lambda >= 0, lambda g = 0)
say that the spring moment at every seam balances the moment of the contact
forces lambda n on the chain beyond it (checked independently in
``self_contact_check``).

Method: continuation in the rest turns from a shape that does not touch, the
predicted turns scaled down (and biased so that the last tube goes inside: the
spiral has one end in and one out, and a symmetric chain must choose) to the
predicted ones, each step an SLSQP minimisation from the last state; then an
active-set Newton polish of the KKT equations with the contact forces as
unknowns (first guess: non-negative least squares on the active gaps).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize, nnls

from tubenet_cli.mechanics.springs import SeamSprings

__all__ = ["RolledChain", "vertices_of", "pair_gaps", "solve_rolled", "ACTIVE_GAP", "FORCE_FLOOR"]

ACTIVE_GAP = 1e-7
"""Gap, as a fraction of the mean chord, under which a pair counts as touching."""

FORCE_FLOOR = 1e-6
"""Contact forces below this fraction of the largest are round-off, not contacts."""

STEP = 0.02  # rad: largest change of a rest turn per continuation step


@dataclass(frozen=True)
class RolledChain:
    """A solved chain with self-contact.

    Attributes:
        turns: seam turns tau_k, rad. vertices: (n + 1, 2) seam positions, m
            (chord 0 along +x from the origin).
        pairs: (i, j) touching pairs. forces: their contact forces lambda, N.
        energy: spring energy, J. inside: 'last' or 'first', the end inside the spiral.
    """

    turns: np.ndarray
    vertices: np.ndarray
    pairs: tuple[tuple[int, int], ...]
    forces: np.ndarray
    energy: float
    inside: str


def vertices_of(chords: np.ndarray, turns: np.ndarray) -> np.ndarray:
    """Seam positions, m: chord 0 along +x from the origin, then turning by ``turns``."""
    theta = np.concatenate([[0.0], np.cumsum(turns)])
    steps = chords[:, None] * np.column_stack([np.cos(theta), np.sin(theta)])
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


def _pairs(n: int) -> np.ndarray:
    return np.array([(i, j) for i in range(n) for j in range(i + 2, n)], dtype=int).reshape(-1, 2)


def _closest(p1, q1, p2, q2):
    """Closest points of segments p1-q1 and p2-q2 (rows), vectorised (Ericson, 5.1.9)."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a, e = np.sum(d1 * d1, 1), np.sum(d2 * d2, 1)
    b, c, f = np.sum(d1 * d2, 1), np.sum(d1 * r, 1), np.sum(d2 * r, 1)
    denom = a * e - b * b
    safe = np.where(denom > 1e-14 * a * e, denom, 1.0)
    s = np.where(denom > 1e-14 * a * e, np.clip((b * f - c * e) / safe, 0.0, 1.0), 0.0)
    t = (b * s + f) / e
    low, high = t < 0.0, t > 1.0
    s = np.where(low, np.clip(-c / a, 0.0, 1.0), np.where(high, np.clip((b - c) / a, 0.0, 1.0), s))
    t = np.clip(t, 0.0, 1.0)
    return p1 + s[:, None] * d1, p2 + t[:, None] * d2


def pair_gaps(vertices: np.ndarray, radii: np.ndarray):
    """Gaps of all non-neighbouring pairs, m: (pairs (m, 2), gaps, p_i, p_j)."""
    pairs = _pairs(len(vertices) - 1)
    i, j = pairs[:, 0], pairs[:, 1]
    p_i, p_j = _closest(vertices[i], vertices[i + 1], vertices[j], vertices[j + 1])
    gaps = np.linalg.norm(p_j - p_i, axis=1) - radii[i] - radii[j]
    return pairs, gaps, p_i, p_j


def _gap_jacobian(vertices: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(gaps, d gaps / d turns): (p_j - r_k) x n for i < k <= j (module docstring)."""
    pairs, gaps, p_i, p_j = pair_gaps(vertices, radii)
    d = p_j - p_i
    n = d / np.maximum(np.linalg.norm(d, axis=1), 1e-300)[:, None]
    seams = np.arange(1, len(vertices) - 1)
    arm = p_j[:, None, :] - vertices[seams][None, :, :]  # (m, n - 1, 2)
    moment = arm[..., 0] * n[:, None, 1] - arm[..., 1] * n[:, None, 0]
    inside = (pairs[:, :1] < seams[None, :]) & (seams[None, :] <= pairs[:, 1:])
    return gaps, np.where(inside, moment, 0.0)


def _solve_step(chords, springs: SeamSprings, radii, start, k_ref, a_ref):
    """SLSQP from ``start`` with the given springs (energy scaled by k_ref, gaps by a_ref)."""
    result = minimize(
        lambda t: springs.energy(t) / k_ref,
        start,
        jac=lambda t: springs.moment(t) / k_ref,
        constraints=[
            {
                "type": "ineq",
                "fun": lambda t: _gap_jacobian(vertices_of(chords, t), radii)[0] / a_ref,
                "jac": lambda t: _gap_jacobian(vertices_of(chords, t), radii)[1] / a_ref,
            }
        ],
        method="SLSQP",
        options={"ftol": 1e-14, "maxiter": 500},
    )
    return np.asarray(result.x, dtype=float)


def _kkt(chords, springs, radii, turns, active, forces):
    gaps, jac = _gap_jacobian(vertices_of(chords, turns), radii)
    return np.concatenate([springs.moment(turns) - jac[active].T @ forces, gaps[active]])


def _polish(chords, springs, radii, turns, a_ref):
    """Active-set Newton on the KKT equations, forces from NNLS first; (turns, active, forces)."""
    gaps, jac = _gap_jacobian(vertices_of(chords, turns), radii)
    active = np.flatnonzero(gaps < ACTIVE_GAP * a_ref * 1e3)
    if active.size == 0:
        return turns, active, np.zeros(0)
    forces = nnls(jac[active].T, springs.moment(turns))[0]
    z = np.concatenate([turns, forces])
    nt = turns.size
    for _ in range(30):
        f = _kkt(chords, springs, radii, z[:nt], active, z[nt:])
        if (
            np.max(np.abs(f[:nt])) < 1e-13 * np.max(np.abs(springs.k_contact))
            and np.max(np.abs(f[nt:])) < 1e-13 * a_ref
        ):
            break
        jac_f = np.empty((f.size, z.size))
        for col in range(nt):
            h = 1e-7 * max(1.0, abs(z[col]))
            dz = z.copy()
            dz[col] += h
            jac_f[:, col] = (_kkt(chords, springs, radii, dz[:nt], active, dz[nt:]) - f) / h
        jac_f[:nt, nt:] = -_gap_jacobian(vertices_of(chords, z[:nt]), radii)[1][active].T
        jac_f[nt:, nt:] = 0.0
        z = z - np.linalg.lstsq(jac_f, f, rcond=None)[0]
    turns_p, forces_p = z[:nt], z[nt:]
    gaps_p = _gap_jacobian(vertices_of(chords, turns_p), radii)[0]
    if forces_p.min() < 0.0 or gaps_p.min() < -ACTIVE_GAP * a_ref:  # left the active set
        return turns, active, forces
    return turns_p, active, forces_p


def _start(chords, rest, radii, bias, a_ref):
    """Scaled, biased rest turns whose unconstrained chain touches nowhere."""
    ramp = np.linspace(-1.0, 1.0, rest.size) * bias
    for scale in np.linspace(1.0, 0.0, 101)[1:]:
        turns = scale * rest * (1.0 + ramp)
        if pair_gaps(vertices_of(chords, turns), radii)[1].min(initial=np.inf) > 1e-3 * a_ref:
            return turns
    return np.zeros_like(rest)


def _roll(chords, springs: SeamSprings, radii, inside: str) -> RolledChain:
    rest = springs.rest
    a_ref = float(np.mean(chords))
    k_ref = float(np.mean(springs.k_contact))
    bias = 0.15 if inside == "last" else -0.15
    turns = _start(chords, rest, radii, bias, a_ref)
    start = turns.copy()
    steps = max(1, int(np.ceil(np.max(np.abs(rest - start)) / STEP)))
    for t in np.linspace(0.0, 1.0, steps + 1)[1:]:
        moved = dataclasses.replace(springs, rest=start + t * (rest - start))
        turns = _solve_step(chords, moved if t < 1.0 else springs, radii, turns, k_ref, a_ref)
    turns, active, forces = _polish(chords, springs, radii, turns, a_ref)
    pairs = _pairs(chords.size)
    keep = forces > FORCE_FLOOR * float(forces.max(initial=0.0))
    return RolledChain(
        turns,
        vertices_of(chords, turns),
        tuple((int(pairs[a, 0]), int(pairs[a, 1])) for a in active[keep]),
        forces[keep],
        springs.energy(turns),
        inside,
    )


def solve_rolled(chords, springs: SeamSprings, radii) -> RolledChain | None:
    """The rolled chain of lowest energy (last or first end inside), or None if it does not touch.

    Args:
        chords: chord lengths a_i, m. springs: the seam springs (N*m/rad).
        radii: capsule radius of every chord, m.
    """
    chords_a, radii_a = np.asarray(chords, float), np.asarray(radii, float)
    free = pair_gaps(vertices_of(chords_a, springs.rest), radii_a)[1]
    if free.size == 0 or free.min() >= 0.0:
        return None
    last = _roll(chords_a, springs, radii_a, "last")
    first = _roll(chords_a, springs, radii_a, "first")
    return first if first.energy < last.energy * (1.0 - 1e-6) else last  # mirror images tie

"""Newton on the equilibrium of one active set of the rolled chain, batched (SI).

The KKT equations of ``self_contact`` for a given active set (witnesses w
touching, seams held at their closing limit)::

    M_k(tau) - sum_w lambda_w dg_w/dtau_k - [k held] sigma_k nu_k = 0   (moments, N*m)
    g_w(tau) = 0                                                        (touching gaps, m)
    sigma_k (tau_k - limit_k) = 0                                       (held seams, rad)

with sigma_k = -sign(limit_k). Unknowns z = (tau, lambda, nu). The Jacobian in lambda
and nu is exact (-dg/dtau, sign(limit)); in tau it is the difference quotient of the
residual, as ``self_contact._newton`` takes it, but the n_tau + 1 evaluations of each
iteration are made in one vectorised pass over a (n_tau + 1, ...) batch of chains
instead of one by one: a chain of a few tubes costs numpy's call overhead, not its
arithmetic, so one pass costs about as much as one evaluation. A chain of up to
SMALL_TUBES tubes (the sweeps' chains) is evaluated on Python floats instead, with the
same operations in the same order: the same residuals, iterates and answer, to the bit.

Used by ``self_contact`` for the sweep's fast path (the previous pressure's active
set, from its solution); the caller checks the answer's signs and gaps. A dense sweep's
fast path takes chord steps (:func:`chord_floats`: a Jacobian inverted once, kept over
many pressures, the residuals' test as strict or stricter) before Newton's.
"""

from __future__ import annotations

import math
import operator

import numpy as np

from tubenet_cli.mechanics.springs import SeamSprings

__all__ = [
    "chord_floats",
    "CHORD_STRICT",
    "inverse_of",
    "jacobian_floats",
    "kkt_residuals",
    "solve_active_set",
    "solve_small",
    "newton_floats",
    "FloatChain",
    "vertex_floats",
]

TOL = 1e-13  # residuals below this times the largest seam stiffness / mean chord: converged
ITERATIONS = 30


def _vertices(chords: np.ndarray, turns: np.ndarray) -> np.ndarray:
    """(B, n + 1, 2) seam positions of a batch of chains (``self_contact.vertices_of``)."""
    batch, n = turns.shape[0], chords.size  # into arrays made once: the same sums, in order
    theta = np.empty((batch, n))
    theta[:, 0] = 0.0
    np.cumsum(turns, axis=1, out=theta[:, 1:])
    steps = np.empty((batch, n, 2))
    np.multiply(chords, np.cos(theta), out=steps[..., 0])
    np.multiply(chords, np.sin(theta), out=steps[..., 1])
    out = np.empty((batch, n + 1, 2))
    out[:, 0] = 0.0
    np.cumsum(steps, axis=1, out=out[:, 1:])
    return out


def _gaps(vertices: np.ndarray, radii: np.ndarray, rows: np.ndarray, masks=None):
    """(gaps (B, w), d gaps / d turns (B, w, n - 1)) of the witnesses ``rows`` of a batch
    (``capsules.witness_gaps``: dg/dtau_k = [m > k] (r_m - r_k) x n - [j >= k] (q - r_k) x n).

    ``masks``: :func:`_masks` of ``rows``, if made once for many batches.
    """
    m, j, o = rows[:, 0], rows[:, 1], rows[:, 2]
    point, start, end = vertices[:, m], vertices[:, j], vertices[:, j + 1]
    d = end - start
    along, square = (point - start) * d, d * d  # sums of the two components written out
    s = np.clip((along[..., 0] + along[..., 1]) / (square[..., 0] + square[..., 1]), 0.0, 1.0)
    q = start + s[..., None] * d
    gap_vec = point - q
    g2 = gap_vec * gap_vec
    dist = np.sqrt(g2[..., 0] + g2[..., 1])
    n = gap_vec / np.maximum(dist, 1e-300)[..., None]
    seams = np.arange(1, vertices.shape[1] - 1)
    at = vertices[:, seams]  # (B, n - 1, 2)

    def moment(x):  # (x - r_k) x n, (B, w, n - 1)
        arm = x[:, :, None, :] - at[:, None, :, :]
        return arm[..., 0] * n[:, :, None, 1] - arm[..., 1] * n[:, :, None, 0]

    after, on = _masks(rows, vertices.shape[1] - 1) if masks is None else masks
    jac = np.where(after, moment(point), 0.0)
    jac -= np.where(on, moment(q), 0.0)
    return dist - radii[o] - radii[j], jac


def _masks(rows: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """([m > k], [j >= k]) of the witnesses ``rows`` and the seams k of n chords, (1, w, n - 1)."""
    seams = np.arange(1, n)
    m, j = rows[:, 0], rows[:, 1]
    return m[None, :, None] > seams[None, None, :], j[None, :, None] >= seams[None, None, :]


def kkt_residuals(chords, springs: SeamSprings, radii, rows, z, fixed, limits, masks=None):
    """(residuals (B, n_z), d gaps / d turns (B, w, n - 1)) of a batch of unknowns z (B, n_z)."""
    nt, nf = springs.rest.size, rows.shape[0]
    turns, forces, nus = z[:, :nt], z[:, nt : nt + nf], z[:, nt + nf :]
    gaps, jac = _gaps(_vertices(chords, turns), radii, rows, masks)
    sigma = -np.sign(limits[fixed])
    moment = springs.moment(turns) - np.einsum("bwk,bw->bk", jac, forces)
    moment[:, fixed] -= sigma * nus
    held = sigma * (turns[:, fixed] - limits[fixed])
    return np.concatenate([moment, gaps, held], axis=1), jac


def solve_active_set(chords, springs: SeamSprings, radii, rows, turns, forces, fixed, nus, limits):
    """Newton from (turns, forces, nus) on the active set (witness ``rows``, ``fixed``
    seams); (turns, forces, nus) once every residual is below TOL, or None.

    Args:
        chords: chord lengths, m. springs: the seam springs. radii: capsule radii, m.
        rows: (w, 3) the touching witnesses (seam m, chord j, tube o). fixed: indices of
            the seams held at their ``limits`` (rad).
    """
    chords, radii = np.asarray(chords, float), np.asarray(radii, float)
    if chords.size <= SMALL_TUBES:
        chain = FloatChain.of(chords, springs, radii, rows, fixed, limits)
        solved = _solve_small(chords, springs, rows, turns, forces, fixed, nus, limits, chain)
        return None if solved is None else solved[:3]
    return _solve_batched(chords, springs, radii, rows, turns, forces, fixed, nus, limits)


def _solve_batched(chords, springs, radii, rows, turns, forces, fixed, nus, limits):
    """:func:`solve_active_set` with the residuals of each iteration in one numpy batch."""
    nt, nf = turns.size, rows.shape[0]
    z = np.concatenate([turns, forces, nus])
    k_ref, a_ref = float(np.max(np.abs(springs.k_contact))), float(np.mean(chords))
    lanes = np.arange(nt)
    masks = _masks(rows, chords.size)
    held = nt + nf + np.arange(fixed.size)
    for _ in range(ITERATIONS):
        h = 1e-7 * np.maximum(1.0, np.abs(z[:nt]))
        batch = np.repeat(z[None, :], nt + 1, axis=0)
        batch[1 + lanes, lanes] += h  # row 0: z; row 1 + c: turn c moved by h_c
        residuals, jac = kkt_residuals(chords, springs, radii, rows, batch, fixed, limits, masks)
        f = residuals[0]
        if np.max(np.abs(f[:nt])) < TOL * k_ref and np.max(np.abs(f[nt:]), initial=0.0) < (
            TOL * a_ref
        ):
            return z[:nt], z[nt : nt + nf], z[nt + nf :]
        jac_f = np.zeros((f.size, z.size))
        jac_f[:, :nt] = ((residuals[1:] - f) / h[:, None]).T
        jac_f[:nt, nt : nt + nf] = -jac[0].T
        jac_f[fixed, held] = np.sign(limits[fixed])
        try:  # square: as many equations as unknowns
            z = z - np.linalg.solve(jac_f, f)
        except np.linalg.LinAlgError:  # singular: the least-squares step
            z = z - np.linalg.lstsq(jac_f, f, rcond=None)[0]
    return None


SMALL_TUBES = 6
"""Up to this many tubes (``capsules.SMALL_PAIRS``' chains), :func:`solve_active_set`
works on Python floats (:func:`_small_residual`): numpy's calls cost more than the
arithmetic of so few seams and witnesses."""


class FloatChain:
    """One chain's constants of an active set, as Python floats and ints, for
    :func:`_small_residual` (:meth:`of` arrays; the constructor takes lists: chords,
    the springs' rest, k_contact, k_free, opening and sign, the radii, the witness rows
    (m, j, o), the held seams and every seam's limit)."""

    def __init__(self, chords, rest, k_c, k_f, opening, sign, radii, rows, fixed, limits):
        self.chords, self.rest, self.k_c, self.k_f = chords, rest, k_c, k_f
        self.opening, self.sign = opening, sign
        self.piecewise = any(map((0.0).__ne__, sign))
        self.rows = [(m, j, radii[o], radii[j]) for m, j, o in rows]
        self.fixed = fixed
        held = [limits[k] for k in fixed]
        self.sigma = [-sign_of(x) for x in held]  # -np.sign(limits[fixed])
        self.held = held

    @classmethod
    def of(cls, chords, springs: SeamSprings, radii, rows, fixed, limits) -> FloatChain:
        return cls(
            np.asarray(chords, float).tolist(),
            springs.rest.tolist(),
            springs.k_contact.tolist(),
            springs.k_free.tolist(),
            springs.opening.tolist(),
            springs.sign.tolist(),
            np.asarray(radii, float).tolist(),
            [(int(m), int(j), int(o)) for m, j, o in np.asarray(rows).tolist()],
            [int(k) for k in fixed],
            np.asarray(limits, float).tolist(),
        )


def sign_of(x: float) -> float:
    """``np.sign`` of a float (NaN for NaN, 0.0 for zeros)."""
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else (0.0 if x == 0.0 else math.nan))


def vertex_floats(chords: list[float], turns) -> tuple[list[float], list[float]]:
    """(x, y) of the seams of a chain on Python floats: ``self_contact.vertices_of``'s
    cumulative sums, products and sines in its order, so its bits (``tolist``)."""
    cos, sin = math.cos, math.sin
    a = chords[0]
    x, y = a * cos(0.0), a * sin(0.0)  # chord 0 along theta_0 = 0
    xs, ys = [0.0, x], [0.0, y]
    theta = 0.0
    for i, t in enumerate(turns[: len(chords) - 1]):  # theta_i = tau_1 + ... + tau_i in order
        theta = t if i == 0 else theta + t
        a = chords[i + 1]
        x, y = x + a * cos(theta), y + a * sin(theta)
        xs.append(x)
        ys.append(y)
    return xs, ys


def _small_residual(c: FloatChain, z: list[float], nt: int, jacobian: bool):
    """``kkt_residuals`` of one chain on Python floats: the same operations in the same
    order on the same floats (``vertices_of``'s sums in order, the witnesses' nearest
    points and moment arms as ``_gaps``, the contact moments summed over the witnesses in
    order as ``einsum`` does), so the same bits (``tests/mechanics/test_roll_floats.py``).
    Returns (residuals, d gaps / d turns as rows per witness or None, (x, y) of the seams)."""
    xs, ys = vertex_floats(c.chords, z)
    nf = len(c.rows)
    out = [0.0] * (nt + nf + len(c.fixed))
    rows_j: list[list[float]] = []
    contact = [0.0] * nt
    seams = range(1, nt + 1)
    for w, (m, j, r_o, r_j) in enumerate(c.rows):
        px, py, sx, sy = xs[m], ys[m], xs[j], ys[j]
        dx, dy = xs[j + 1] - sx, ys[j + 1] - sy
        s = ((px - sx) * dx + (py - sy) * dy) / (dx * dx + dy * dy)
        s = 0.0 if s < 0.0 else (1.0 if s > 1.0 else s)  # np.clip: x within [0, 1]
        qx, qy = sx + s * dx, sy + s * dy
        gx, gy = px - qx, py - qy
        dist = math.sqrt(gx * gx + gy * gy)
        norm = dist if dist > 1e-300 else 1e-300
        nx, ny = gx / norm, gy / norm
        out[nt + w] = dist - r_o - r_j
        force = z[nt + w]
        row = [0.0] * nt
        for k in seams:  # seam k: (x - r_k) x n of the seam point, less the nearest point's
            vx, vy = xs[k], ys[k]
            d = ((px - vx) * ny - (py - vy) * nx if m > k else 0.0) - (
                (qx - vx) * ny - (qy - vy) * nx if j >= k else 0.0
            )
            row[k - 1] = d
            contact[k - 1] = contact[k - 1] + d * force if w else d * force
        if jacobian:
            rows_j.append(row)
    rest, k_c = c.rest, c.k_c
    for k in range(nt):
        t = z[k]
        if c.piecewise and c.sign[k] != 0.0 and c.sign[k] * (t - rest[k]) > c.opening[k]:
            d = c.sign[k] * (t - rest[k])
            moment = c.sign[k] * (k_c[k] * c.opening[k] + c.k_f[k] * (d - c.opening[k]))
        else:
            moment = k_c[k] * (t - rest[k])
        out[k] = moment - contact[k] if nf else moment
    for i, k in enumerate(c.fixed):
        out[k] = out[k] - c.sigma[i] * z[nt + nf + i]
        out[nt + nf + i] = c.sigma[i] * (z[k] - c.held[i])
    return out, (rows_j if jacobian else None), (xs, ys)


def solve_small(
    chords, springs: SeamSprings, radii, rows, turns, forces, fixed, nus, limits, a_ref
):
    """:func:`solve_active_set` of a chain of up to SMALL_TUBES tubes on Python floats,
    ``a_ref`` its mean chord (``float(np.mean(chords))``): (turns, forces, nus, (x, y) of
    its seams as lists, the bits of ``vertices_of``) or None."""
    chain = FloatChain.of(chords, springs, radii, rows, fixed, limits)
    return _solve_small(chords, springs, rows, turns, forces, fixed, nus, limits, chain, a_ref)


def _solve_small(chords, springs, rows, turns, forces, fixed, nus, limits, chain, a_ref=None):
    """:func:`solve_small` (the same iterates as :func:`_solve_batched`, the same bits:
    the same residuals, difference quotients, Jacobian and LU solve)."""
    nt, nf = turns.size, rows.shape[0]
    if a_ref is None:
        a_ref = float(np.mean(chords))
    z = turns.tolist() + forces.tolist() + nus.tolist()
    solved = newton_floats(chain, z, nt, nf, a_ref)
    if solved is None:
        return None
    z, xy = solved
    return (
        np.array(z[:nt]),
        np.array(z[nt : nt + nf]),
        np.array(z[nt + nf :], dtype=float),
        xy,
    )


def _matrix(chain: FloatChain, z, f, jac, nt: int, nf: int, signs) -> list[list[float]]:
    """The Newton Jacobian at z (residuals f, gap derivatives jac): in the turns by forward
    differences, in the forces and held moments exact (``_solve_batched``'s)."""
    nz = len(z)
    matrix = [[0.0] * nz for _ in range(nz)]
    for col in range(nt):
        zc = z[col]
        h = 1e-7 * (1.0 if 1.0 >= abs(zc) else abs(zc))  # np.maximum(1, |z|)
        moved = z.copy()
        moved[col] = zc + h
        g = _small_residual(chain, moved, nt, False)[0]
        for r in range(nz):
            matrix[r][col] = (g[r] - f[r]) / h
    for w in range(nf):
        row = jac[w]
        for k in range(nt):
            matrix[k][nt + w] = -row[k]
    for i, k in enumerate(chain.fixed):
        matrix[k][nt + nf + i] = signs[i]
    return matrix


def jacobian_floats(chain: FloatChain, z: list[float], nt: int, nf: int) -> np.ndarray:
    """The Jacobian :func:`newton_floats` would build at ``z``, as an array."""
    f, jac, _ = _small_residual(chain, z, nt, True)
    return np.array(_matrix(chain, z, f, jac, nt, nf, [-s for s in chain.sigma]))


def newton_floats(
    chain: FloatChain,
    z: list[float],
    nt: int,
    nf: int,
    a_ref: float,
    last: list | None = None,
    strict: float = 1.0,
):
    """The Newton loop of :func:`solve_active_set` from the unknowns ``z`` (turns, forces,
    held moments: a list) with the residuals on floats: (z, (x, y) of the seams) or None.

    ``last``: if given, each Jacobian built is appended to it (as an array), for
    :func:`chord_floats` to reuse. ``strict``: the moments' test is TOL times this, the
    gaps' TOL times ten times this (at most TOL: :data:`CHORD_STRICT`)."""
    k_ref = max(abs(k) for k in chain.k_c)  # np.max(np.abs(k)): exact either way
    tol_m, tol_g = TOL * strict * k_ref, TOL * min(1.0, 10.0 * strict) * a_ref
    signs = [-s for s in chain.sigma]  # np.sign(limits[fixed])
    for _ in range(ITERATIONS):
        f, jac, xy = _small_residual(chain, z, nt, True)
        assert jac is not None
        # np.max(|f|) < tol, a NaN failing it as there
        if all(abs(v) < tol_m for v in f[:nt]) and all(abs(v) < tol_g for v in f[nt:]):
            return z, xy
        a, b = np.array(_matrix(chain, z, f, jac, nt, nf, signs)), np.array(f)
        if last is not None:
            last.append(a)
        try:  # square: as many equations as unknowns
            step = np.linalg.solve(a, b)
        except np.linalg.LinAlgError:  # singular: the least-squares step
            step = np.linalg.lstsq(a, b, rcond=None)[0]
        z = (np.array(z) - step).tolist()
    return None


CHORD_STRICT = 0.01
"""The moments' test of :func:`chord_floats` (and of the dense fast path's Newton) is TOL
times this, the gaps' TOL times ten times this: stricter than Newton's, since the chord's
linear convergence does not overshoot the test as Newton's quadratic steps do, and the
seams' free-body balance (``self_contact_check``) and the contacts' gaps should stay
round-off sized as Newton's answers leave them (about 1e-16 of the moments' and the
chords' scales, so not stricter still)."""
CHORD_STEPS = 3
"""The most steps :func:`chord_floats` takes with a kept Jacobian before giving up (the
caller then takes full Newton steps and keeps their Jacobian)."""


def chord_floats(
    chain: FloatChain, z: list[float], nt: int, a_ref: float, inverse: list[list[float]]
):
    """Chord Newton: the steps ``inverse`` @ f(z) with the inverse of a Jacobian kept from
    an earlier solve of the same active set (a dense sweep's previous pressures), each
    residual on floats (:func:`_small_residual`) and the same convergence test as
    :func:`newton_floats` (every residual below TOL), so its answer is a solution to the
    same tolerance or less (:data:`CHORD_STRICT`); (z, (x, y) of the seams,
    the steps taken) or None within CHORD_STEPS steps."""
    k_ref = max(abs(k) for k in chain.k_c)
    tol_m, tol_g = TOL * CHORD_STRICT * k_ref, TOL * min(1.0, 10.0 * CHORD_STRICT) * a_ref
    below_m, below_g, mul = tol_m.__gt__, tol_g.__gt__, operator.mul
    for step in range(CHORD_STEPS + 1):
        f, _, xy = _small_residual(chain, z, nt, False)
        # every |residual| below its tolerance (a NaN is not)
        if all(map(below_m, map(abs, f[:nt]))) and all(map(below_g, map(abs, f[nt:]))):
            return z, xy, step
        if step == CHORD_STEPS:
            break
        z = [x - sum(map(mul, row, f)) for x, row in zip(z, inverse, strict=True)]
    return None


def inverse_of(matrix: np.ndarray) -> list[list[float]] | None:
    """The inverse of a Newton Jacobian as lists (:func:`chord_floats`), or None if it is
    singular or not finite."""
    try:
        inverse = np.linalg.inv(matrix)
    except np.linalg.LinAlgError:
        return None
    return inverse.tolist() if bool(np.isfinite(inverse).all()) else None

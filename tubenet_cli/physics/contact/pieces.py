"""Multi-piece Hermite-Simpson collocation with unknown parameters (for the contact problem).

The rods of Supp. C are cut into *pieces* at interior points whose arc length is
an unknown (a contact point s_c, the ends s1, s2 of a contact segment). Each
piece k maps s in [s_a, s_b] onto tau in [0, 1], s = s_a + (s_b - s_a) tau, so
the unknown ends become parameters q of the problem::

    dY/dtau = (s_b - s_a) f(Y),   Y = [theta, kappa, N, T, x, y]   (one rod, 6 states)

Rod equations: :func:`tubenet_cli.physics.rods.equations.rod_rhs` (dimensionless
Supp. C, x stored as x itself): theta' = kappa, kappa' = -c T, N' = T kappa,
T' = sigma P* - N kappa, x' = cos theta, y' = sin theta, with (sigma, c) =
(+1, 1) for the stiff rod and (-1, r) for the soft rod. Mesh and scheme: those of
:mod:`tubenet_cli.physics.rods.collocation` (:func:`~.collocation.graded_nodes`,
:func:`~.collocation.simpson_step`).

The collocation equations of every piece are stacked with boundary/interface conditions given by a complex-safe
function ``bc(ends, q, p_star, torque)`` (its Jacobian is taken by complex
step, exact to round-off). The sparse Jacobian is factorised by SuperLU; each
solve also returns dz/dln P* and dz/dM* (continuation tangent and linear
torque response).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np

from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.collocation import (
    SOFT_LAYER,
    STIFF_LAYER,
    graded_nodes,
    hermite_resample,
    simpson_step,
)

__all__ = [
    "Piece",
    "Fixed",
    "Unknown",
    "End",
    "MID",
    "JUNCTION",
    "PieceSystem",
    "PieceSolution",
    "rod_rhs",
    "tau_mesh",
    "PieceFailure",
    "CONTACT_LAYER",
    "piece_slopes",
    "resample",
    "dense_piece",
]

TH, KA, N, T, X, Y = range(6)


class PieceFailure(RuntimeError):
    """Newton did not converge on the piece system (internal; callers retry)."""


def rod_rhs(y: np.ndarray, p_star: float, sign: float, stiff: float) -> np.ndarray:
    """dY/ds of one rod (6, n): :func:`.equations.rod_rhs` with x stored directly."""
    return eq.rod_rhs(y, sign * p_star, stiff, shortening=False)


def _rod_jac(y: np.ndarray, stiff: float) -> np.ndarray:
    """d(rod_rhs)/dY, shape (n, 6, 6), from :func:`.equations.rod_jac_entries`."""
    jac = np.zeros((y.shape[1], 6, 6))
    jac[:, _JAC_ROWS, _JAC_COLS] = eq.rod_jac_entries(y, stiff).T
    return jac


_JAC_ROWS = np.array([r for r, _ in eq.ROD_JAC_ENTRIES])
_JAC_COLS = np.array([c for _, c in eq.ROD_JAC_ENTRIES])

CONTACT_LAYER = (SOFT_LAYER, STIFF_LAYER)
"""Gradings of every boundary layer of a contact piece: both rules of the free mesh
(:mod:`.collocation` grades l- by the soft rule and l+ by the stiff one). Each layer
gets the envelope of the two, the numbers the shipped contact and opening tables were
built with: kept so as not to change them."""
_SAMPLES = 4001  # samples of the node density over one piece


def tau_mesh(length: float, layers: Sequence[tuple[int, float]], refine: float = 1.0) -> np.ndarray:
    """Nodes tau in [0, 1] for a piece of arc length ``length`` (units of W).

    ``layers`` lists (end, l): a boundary layer of size l at tau = end (0 or 1), graded
    by :data:`CONTACT_LAYER` (:func:`.collocation.graded_nodes`: density per unit s
    max(48, 32/l exp(-d/(2 l)), 6/l exp(-d/(4 l))), d the distance to that end, times
    ``refine``).
    """
    graded = [(end == 1, layer, g) for end, layer in layers for g in CONTACT_LAYER]
    tau: np.ndarray = graded_nodes(length, graded, samples=_SAMPLES, refine=refine) / length
    tau[0], tau[-1] = 0.0, 1.0
    return tau


@dataclass(frozen=True)
class Fixed:
    """A piece end at a fixed arc length s (units of W): the mid cut 0, the junction 1/2."""

    position: float


@dataclass(frozen=True)
class Unknown:
    """A piece end whose arc length is the parameter q[index] (a contact point, a segment end)."""

    index: int


End = Fixed | Unknown

MID, JUNCTION = Fixed(0.0), Fixed(0.5)


def _at(end: End, q: np.ndarray) -> float:
    return float(q[end.index]) if isinstance(end, Unknown) else end.position


@dataclass(frozen=True)
class Piece:
    """One piece of rod: ``sign``/``stiff`` of its rod (the load factor of P* and B+/B), its
    ends, its tau mesh."""

    sign: float
    stiff: float
    start: End
    end: End
    tau: np.ndarray

    def bounds(self, q: np.ndarray) -> tuple[float, float]:
        """(s_a, s_b) of the piece for the parameters ``q``."""
        return _at(self.start, q), _at(self.end, q)


def _piece_rhs(piece: Piece, p_star: float, y: np.ndarray) -> np.ndarray:
    return rod_rhs(y, p_star, piece.sign, piece.stiff)


def piece_slopes(piece: Piece, y: np.ndarray, q: np.ndarray, p_star: float) -> np.ndarray:
    """dY/dtau = (s_b - s_a) f(Y) at the nodes ``y`` (6, n) of ``piece``."""
    lo, hi = piece.bounds(q)
    slopes: np.ndarray = (hi - lo) * rod_rhs(y, p_star, piece.sign, piece.stiff)
    return slopes


def resample(
    system: PieceSystem,
    states: Sequence[np.ndarray],
    q: np.ndarray,
    p_star: float,
    taus_new: Sequence[np.ndarray],
) -> list[np.ndarray]:
    """Cubic Hermite resampling of piece states onto new tau meshes (exact slopes)."""
    return [
        hermite_resample(piece.tau, y, tau, piece_slopes(piece, y, q, p_star))
        for piece, y, tau in zip(system.pieces, states, taus_new, strict=True)
    ]


DENSE_SUB = 8  # samples per mesh interval of :func:`dense_piece` (even: Simpson pairs)


def dense_piece(
    piece: Piece, y: np.ndarray, q: np.ndarray, p_star: float
) -> tuple[np.ndarray, np.ndarray]:
    """(s, states) on the Hermite interpolant, :data:`DENSE_SUB` equal steps per interval."""
    lo, hi = piece.bounds(q)
    fine = np.linspace(0.0, 1.0, DENSE_SUB + 1)[:-1]
    tau = np.concatenate(
        [(piece.tau[:-1, None] + np.diff(piece.tau)[:, None] * fine).ravel(), [1.0]]
    )
    return lo + (hi - lo) * tau, hermite_resample(
        piece.tau, y, tau, piece_slopes(piece, y, q, p_star)
    )


@dataclass
class PieceSolution:
    """Converged piece system: node states per piece, parameters and sensitivities."""

    states: list[np.ndarray]  # (6, n_k) per piece
    q: np.ndarray
    dz_dlogp: np.ndarray
    dz_dtorque: np.ndarray
    iterations: int
    residual: float


Ends = list[tuple[np.ndarray, np.ndarray]]
"""(first node, last node) states of every piece, in order."""
BcFunction = Callable[[Ends, np.ndarray, Any, Any], list[Any]]
"""bc(ends, q, P*, M*): the boundary and interface residuals, complex-safe (complex step)."""


class PieceSystem:
    """Stacked collocation equations of ``pieces`` closed by ``bc`` (see module docstring)."""

    def __init__(self, pieces: Sequence[Piece], n_params: int, bc: BcFunction) -> None:
        self.pieces = list(pieces)
        self.n_params = n_params
        self.bc = bc
        self.offsets = np.cumsum([0] + [6 * p.tau.size for p in self.pieces])
        self.size = int(self.offsets[-1]) + n_params

    def pack(self, states: Sequence[np.ndarray], q: np.ndarray) -> np.ndarray:
        return np.concatenate([s.T.ravel() for s in states] + [np.asarray(q, float)])

    def unpack(self, z: np.ndarray) -> tuple[list[np.ndarray], np.ndarray]:
        states = [
            z[self.offsets[k] : self.offsets[k + 1]].reshape(-1, 6).T
            for k in range(len(self.pieces))
        ]
        return states, z[self.offsets[-1] :]

    def _bc_vector(
        self, states: Sequence[np.ndarray], q: np.ndarray, p_star: float, torque: float
    ) -> np.ndarray:
        ends = [(s[:, 0], s[:, -1]) for s in states]
        flat = np.concatenate([np.concatenate([a, b]) for a, b in ends] + [q, [p_star, torque]])
        return flat

    def _bc_eval(self, flat: np.ndarray) -> np.ndarray:
        n_p = len(self.pieces)
        ends = [(flat[12 * k : 12 * k + 6], flat[12 * k + 6 : 12 * k + 12]) for k in range(n_p)]
        q = flat[12 * n_p : 12 * n_p + self.n_params]
        return np.array(self.bc(ends, q, flat[-2], flat[-1]))

    def assemble(
        self, z: np.ndarray, p_star: float, torque: float
    ) -> tuple[np.ndarray, Any, np.ndarray, np.ndarray]:
        """Residual, sparse Jacobian, dR/dP* and dR/dM* at ``z``."""
        from scipy.sparse import csc_matrix  # here: importing scipy.sparse costs 0.15-0.3 s

        states, q = self.unpack(z)
        res, rows, cols, vals = [], [], [], []
        dres_dp = []
        row0 = 0
        n_int_total = 0
        for k, (piece, y) in enumerate(zip(self.pieces, states, strict=True)):
            a, b = piece.bounds(q)
            length = b - a
            h = np.diff(piece.tau) * length
            step = simpson_step(y, h / 8.0, h / 6.0, partial(_piece_rhs, piece, p_star))
            f, y_mid, simpson = step.f, step.y_mid, step.simpson
            res.append(step.residual.T.ravel())
            jn = _rod_jac(y, piece.stiff)
            jm = _rod_jac(y_mid, piece.stiff)
            hh = h[:, None, None]
            eye = np.eye(6)
            blk_a = (
                -eye - (hh / 6.0) * jn[:-1] - (2 * hh / 3.0) * jm @ (0.5 * eye + (hh / 8) * jn[:-1])
            )
            blk_b = (
                eye - (hh / 6.0) * jn[1:] - (2 * hh / 3.0) * jm @ (0.5 * eye - (hh / 8) * jn[1:])
            )
            n_int = h.size
            i = np.arange(n_int)[:, None, None]
            r_idx = row0 + 6 * i + np.arange(6)[None, :, None]
            c_idx = self.offsets[k] + 6 * i + np.arange(6)[None, None, :]
            r_b = np.broadcast_to(r_idx, (n_int, 6, 6))
            rows += [r_b.ravel(), r_b.ravel()]
            cols += [np.broadcast_to(c_idx, (n_int, 6, 6)).ravel(), (c_idx + 6 + 0 * r_idx).ravel()]
            vals += [blk_a.ravel(), blk_b.ravel()]
            # d R / d length (through h): chain to the parameters that set the ends
            dtau = np.diff(piece.tau)
            dym = -(dtau / 8.0) * (f[:, 1:] - f[:, :-1])
            dlen = -(dtau / 6.0) * simpson - (2 * h / 3.0) * np.einsum("nij,jn->in", jm, dym)
            for end, sgn in ((piece.end, 1.0), (piece.start, -1.0)):
                if isinstance(end, Unknown):
                    rows.append(row0 + np.arange(6 * n_int))
                    cols.append(np.full(6 * n_int, self.offsets[-1] + end.index))
                    vals.append(sgn * dlen.T.ravel())
            fp = np.zeros(6)
            fp[T] = piece.sign
            dres_dp.append((-h[:, None] * fp[None, :]).ravel())
            row0 += 6 * n_int
            n_int_total += n_int
        # boundary and interface conditions, Jacobian by complex step
        flat = self._bc_vector(states, q, p_star, torque)
        g = self._bc_eval(flat)
        jac_bc = np.empty((g.size, flat.size))
        for j in range(flat.size):
            pert = flat.astype(complex)
            pert[j] += 1e-30j
            jac_bc[:, j] = self._bc_eval(pert).imag * 1e30
        end_cols = []
        for k, piece in enumerate(self.pieces):
            base = self.offsets[k]
            last = base + 6 * (piece.tau.size - 1)
            end_cols += list(range(base, base + 6)) + list(range(last, last + 6))
        end_cols += list(range(self.offsets[-1], self.size))
        bc_rows = row0 + np.arange(g.size)
        nb = len(end_cols)
        rows.append(np.repeat(bc_rows, nb))
        cols.append(np.tile(np.array(end_cols), g.size))
        vals.append(jac_bc[:, :nb].ravel())
        res.append(g.real)
        dres_dp.append(jac_bc[:, nb])
        matrix = csc_matrix(
            (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
            shape=(self.size, self.size),
        )
        dres_dm = np.zeros(self.size)
        dres_dm[row0:] = jac_bc[:, nb + 1]
        return np.concatenate(res), matrix, np.concatenate(dres_dp), dres_dm

    def solve(
        self,
        z: np.ndarray,
        p_star: float,
        torque: float = 0.0,
        *,
        tol: float = 1e-10,
        max_iter: int = 14,
    ) -> PieceSolution:
        """Newton's method from ``z``; raises :class:`PieceFailure` without convergence."""
        from scipy.sparse.linalg import splu

        z = np.array(z, dtype=float)
        for it in range(1, max_iter + 1):
            res, matrix, dres_dp, dres_dm = self.assemble(z, p_star, torque)
            try:
                lu = splu(matrix)
            except RuntimeError as exc:
                raise PieceFailure(f"singular Jacobian ({exc})") from exc
            delta = lu.solve(-res)
            if not np.all(np.isfinite(delta)):
                raise PieceFailure("non-finite Newton step")
            step = float(np.max(np.abs(delta) / (1.0 + np.abs(z))))
            z = z + delta
            if step > 1e2 or not np.all(np.isfinite(z)):
                break
            if step < tol or (step < 1e-6 and it > 1):
                res, matrix, dres_dp, dres_dm = self.assemble(z, p_star, torque)
                lu = splu(matrix)
                states, q = self.unpack(z)
                return PieceSolution(
                    states=states,
                    q=q.copy(),
                    dz_dlogp=lu.solve(-p_star * dres_dp),
                    dz_dtorque=lu.solve(-dres_dm),
                    iterations=it,
                    residual=float(np.max(np.abs(res))),
                )
        raise PieceFailure(f"Newton did not converge (last scaled step {step:.2e})")

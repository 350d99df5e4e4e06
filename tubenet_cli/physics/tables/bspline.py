"""Bicubic interpolating tensor-product B-splines in numpy (no scipy at import).

The same spline as ``scipy.interpolate.RectBivariateSpline(x, y, z, kx=3, ky=3, s=0)``
(FITPACK ``regrid`` with s = 0): on each axis the knots are the end points
repeated four times and the interior data sites x[2] ... x[m-3] (the
"not-a-knot" cubic), and the m coefficients interpolate the data exactly.
``tests/physics/test_table.py`` checks it against scipy to round-off. Building
solves two dense m x m systems (milliseconds for the shipped table);
evaluation is vectorised: arrays of points in, arrays of values out.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass, field

import numpy as np

__all__ = ["BicubicSpline", "knots", "basis"]

_K = 3


def knots(x: np.ndarray) -> np.ndarray:
    """Not-a-knot cubic knot vector for the strictly increasing data sites ``x`` (m >= 4)."""
    x = np.asarray(x, dtype=float)
    return np.concatenate([np.repeat(x[0], _K + 1), x[2:-2], np.repeat(x[-1], _K + 1)])


def basis(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The four non-zero cubic B-splines at each point of ``x``.

    Returns:
        (first, values): ``first[q]`` is the index of the first non-zero basis
        function at x[q] and ``values[q, a]`` the value of basis function
        ``first[q] + a`` (a = 0..3). Points outside the knot span use the end
        polynomial pieces (extrapolation, as FITPACK).
    """
    x = np.asarray(x, dtype=float)
    n_coef = t.size - _K - 1
    span = np.clip(np.searchsorted(t, x, side="right") - 1, _K, n_coef - 1)
    # Cox-de Boor recursion on the non-zero functions (de Boor, "A practical guide", BSPLVB)
    left = np.empty((x.size, _K + 1))
    right = np.empty((x.size, _K + 1))
    vals = np.zeros((x.size, _K + 1))
    vals[:, 0] = 1.0
    for j in range(1, _K + 1):
        left[:, j] = x - t[span + 1 - j]
        right[:, j] = t[span + j] - x
        saved = np.zeros(x.size)
        for r in range(j):
            temp = vals[:, r] / (right[:, r + 1] + left[:, j - r])
            vals[:, r] = saved + right[:, r + 1] * temp
            saved = left[:, j - r] * temp
        vals[:, j] = saved
    return span - _K, vals


def _basis_scalar(t: tuple[float, ...], x: float) -> tuple[int, list[float]]:
    """:func:`basis` at one point, in plain Python (numpy's per-call cost dominates there)."""
    n_coef = len(t) - _K - 1
    span = min(max(bisect.bisect_right(t, x) - 1, _K), n_coef - 1)
    left = [0.0] * (_K + 1)
    right = [0.0] * (_K + 1)
    vals = [1.0, 0.0, 0.0, 0.0]
    for j in range(1, _K + 1):
        left[j] = x - t[span + 1 - j]
        right[j] = t[span + j] - x
        saved = 0.0
        for r in range(j):
            temp = vals[r] / (right[r + 1] + left[j - r])
            vals[r] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        vals[j] = saved
    return span - _K, vals


def _solve_banded(mat: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Solve ``mat x = rhs`` for a B-spline collocation matrix (banded, totally positive).

    Gaussian elimination without pivoting, stable for totally positive matrices
    (de Boor, "A practical guide to splines", ch. XIII), restricted to the band: a few
    hundred vector operations, and no multi-threaded BLAS call (whose threads spin for
    tenths of a second on a loaded machine).
    """
    a = np.array(mat, dtype=float)
    x = np.array(rhs, dtype=float)
    m = a.shape[0]
    nz = np.nonzero(a)
    width = int(np.max(np.abs(nz[0] - nz[1]))) + 1
    for k in range(m - 1):
        stop = min(m, k + width + 1)
        factors = a[k + 1 : stop, k] / a[k, k]
        a[k + 1 : stop, k:stop] -= factors[:, None] * a[k, k:stop][None, :]
        x[k + 1 : stop] -= factors[:, None] * x[k][None, :]
    for k in range(m - 1, -1, -1):
        stop = min(m, k + width + 1)
        x[k] = (x[k] - a[k, k + 1 : stop] @ x[k + 1 : stop]) / a[k, k]
    return x


def _collocation(t: np.ndarray, x: np.ndarray) -> np.ndarray:
    first, vals = basis(t, x)
    mat = np.zeros((x.size, t.size - _K - 1))
    rows = np.arange(x.size)[:, None]
    mat[rows, first[:, None] + np.arange(_K + 1)[None, :]] = vals
    return mat


@dataclass(frozen=True)
class BicubicSpline:
    """Several fields interpolated on one grid (x, y), evaluated together.

    Attributes:
        tx, ty: knot vectors of the two axes.
        coef: B-spline coefficients, shape (fields, m_x, m_y).
    """

    tx: np.ndarray
    ty: np.ndarray
    coef: np.ndarray
    _knots: tuple[tuple[float, ...], tuple[float, ...]] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_knots", (tuple(self.tx.tolist()), tuple(self.ty.tolist())))

    @classmethod
    def interpolate(cls, x: np.ndarray, y: np.ndarray, values: np.ndarray) -> BicubicSpline:
        """Interpolating spline through ``values[f, i, j]`` at (x[i], y[j]) for every field f."""
        tx, ty = knots(x), knots(y)
        bx, by = _collocation(tx, np.asarray(x, float)), _collocation(ty, np.asarray(y, float))
        # values = Bx C By^T for each field: C = Bx^-1 values By^-T
        c = _solve_banded(bx, np.moveaxis(values, 1, 0).reshape(bx.shape[0], -1))
        c = np.moveaxis(c.reshape(bx.shape[0], values.shape[0], by.shape[0]), 0, 1)
        c = _solve_banded(by, np.moveaxis(c, 2, 0).reshape(by.shape[0], -1))
        c = np.moveaxis(c.reshape(by.shape[0], values.shape[0], bx.shape[0]), 0, 2)
        return cls(tx, ty, np.ascontiguousarray(c))

    def __call__(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Values at the points (x[q], y[q]) (same shape), shape (fields, q)."""
        fx, vx = basis(self.tx, np.ravel(x))
        fy, vy = basis(self.ty, np.ravel(y))
        a = np.arange(_K + 1)
        block = self.coef[:, (fx[:, None] + a)[:, :, None], (fy[:, None] + a)[:, None, :]]
        out: np.ndarray = np.einsum("fqab,qa,qb->fq", block, vx, vy)
        return out

    def at(self, x: float, y: float) -> np.ndarray:
        """Values of every field at one point (x, y), shape (fields,)."""
        fx, vx = _basis_scalar(self._knots[0], x)
        fy, vy = _basis_scalar(self._knots[1], y)
        block = self.coef[:, fx : fx + _K + 1, fy : fy + _K + 1]
        out: np.ndarray = (block @ np.array(vy)) @ np.array(vx)
        return out

    def at_many(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """:meth:`at` of every point (x[q], y[q]), shape (q, fields): each row to the bit
        the one-point answer (the same basis values, and the same two matrix-vector
        products, one point at a time in one batched call)."""
        x, y = np.ravel(np.asarray(x, dtype=float)), np.ravel(np.asarray(y, dtype=float))
        fx, vx = basis(self.tx, x)
        fy, vy = basis(self.ty, y)
        a = np.arange(_K + 1)
        block = self.coef[:, (fx[:, None] + a)[:, :, None], (fy[:, None] + a)[:, None, :]]
        block = np.ascontiguousarray(np.moveaxis(block, 1, 0))  # (q, fields, 4, 4)
        step = np.matmul(block, vy[:, None, :, None])[..., 0]
        out: np.ndarray = np.matmul(step, vx[:, :, None])[..., 0]
        return out

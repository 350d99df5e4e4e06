"""Exact large-rotation equilibrium of a chain of rigid chords with seam springs (SI).

The network's cross-section under load (paper Supp. F traction test; Supp. G
lifter as a muscle): n rigid chords of length a_i = W_eff,i, chord i at the
absolute angle theta_i, joined at the n - 1 interior seams by the springs of
``springs.py`` (turn tau_k = theta_k - theta_{k-1}). Vertices::

    r_0 = 0,   r_{i+1} = r_i + a_i (cos theta_i, sin theta_i)

Loads (dead loads, quasi-static):

* a force f at the free end r_n: ``pull`` f = F e_x with r_n held on the x
  axis (both ends pinned, free to rotate; the end-line reaction is a
  Lagrange multiplier lam, the vertical force -lam on r_n); ``cantilever``
  theta_0 = 0 (the first tube clamped by its outer edge) and f = F (cos d, sin d);
* self-weight: chord i of mass m_i weighs at its midpoint under gravity G
  (m/s^2, a vector), i.e. sum_i m_i G . c_i with
  c_i = r_i + a_i e(theta_i) / 2.

Potential and Lagrangian (the equilibrium equations are its gradient)::

    Pi(theta) = sum_k U_k(tau_k) - f . r_n - sum_i m_i G . c_i
    L(theta, lam) = Pi + lam * y_n          (pull only; y_n = sum_i a_i sin theta_i)

Both load terms are separable in the theta_i: with Q_i = a_i f_tip + w_i G,
f_tip = f - lam e_y and w_i = a_i (sum_{j>i} m_j + m_i / 2),

    dL/dtheta_i = [moments] + Q_ix sin theta_i - Q_iy cos theta_i,

so the Hessian is the tridiagonal spring part plus a diagonal, bordered by
dy_n/dtheta = a cos theta for ``pull``, solved in O(n) (``solve``). Newton
on these equations: ``equilibrium.py``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from tubenet_cli.mechanics.springs import SeamSprings

__all__ = ["Case", "Chain", "Loading", "EquilibriumEquations"]

Case = Literal["pull", "cantilever"]


@dataclass(frozen=True)
class Chain:
    """The chain: chords (m), seam springs, chord masses (kg, or None) and rest angles (rad)."""

    chords: np.ndarray
    springs: SeamSprings
    masses: np.ndarray | None = None

    @property
    def n(self) -> int:
        """Number of chords."""
        return int(self.chords.size)


@dataclass(frozen=True)
class Loading:
    """Boundary conditions and loads.

    Attributes:
        case: ``"pull"`` or ``"cantilever"``.
        direction: unit vector of the end force (pull: (1, 0)).
        gravity: gravity vector, m/s^2 ((0, 0) for no self-weight).
    """

    case: Case
    direction: tuple[float, float] = (1.0, 0.0)
    gravity: tuple[float, float] = (0.0, 0.0)


def _weights(chain: Chain) -> np.ndarray:
    """w_i = a_i (sum_{j>i} m_j + m_i / 2), kg*m (zero without masses)."""
    if chain.masses is None:
        return np.zeros(chain.n)
    m = chain.masses
    beyond = np.concatenate([np.cumsum(m[::-1])[::-1][1:], [0.0]])
    return chain.chords * (beyond + 0.5 * m)


class EquilibriumEquations:
    """Residual and Jacobian of the equilibrium equations for one chain and loading."""

    def __init__(self, chain: Chain, loading: Loading) -> None:
        self.chain, self.loading = chain, loading
        self.a = chain.chords
        self.w = _weights(chain)
        self.pull = loading.case == "pull"
        self.first = 0 if self.pull else 1  # first free chord angle
        # Newton, its backtracking and the descent evaluate the same angles and loads
        # several times over: the last two angles' cos/sin (a line search's trial and the
        # point it returns to) and the last load vectors are kept (same values)
        self._trig_of: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
        self._q_of: tuple[tuple[str, str, str], np.ndarray, np.ndarray] | None = None

    def _trig(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """cos and sin of ``theta``, kept for the last two angles (compared bit for bit)."""
        kept = self._trig_of
        bits = theta.view(np.int64)
        for at in range(len(kept) - 1, -1, -1):  # the newest first
            angles, cos, sin = kept[at]
            if angles.shape == theta.shape and np.array_equal(angles.view(np.int64), bits):
                return cos, sin
        cos, sin = np.cos(theta), np.sin(theta)
        kept.append((np.array(theta, dtype=float), cos, sin))
        del kept[:-2]
        return cos, sin

    def split(self, z: np.ndarray) -> tuple[np.ndarray, float]:
        """Full theta and lam from the unknowns."""
        if self.pull:
            return z[:-1], float(z[-1])
        return np.concatenate([[0.0], z]), 0.0

    def _q(self, theta: np.ndarray, lam: float, force: float, gamma: float):
        key = (float(lam).hex(), float(force).hex(), float(gamma).hex())  # -0.0 is not 0.0
        last = self._q_of
        if last is not None and last[0] == key:
            return last[1], last[2]
        dx, dy = self.loading.direction
        gx, gy = self.loading.gravity
        qx = self.a * force * dx + gamma * self.w * gx
        qy = self.a * (force * dy - lam) + gamma * self.w * gy
        self._q_of = (key, qx, qy)
        return qx, qy

    def gradient(self, theta: np.ndarray, lam: float, force: float, gamma: float) -> np.ndarray:
        """dL/dtheta over all chords, N*m."""
        springs = self.chain.springs
        moment = springs.moment(np.diff(theta))
        g = np.zeros(theta.size)
        g[:-1] -= moment
        g[1:] += moment
        qx, qy = self._q(theta, lam, force, gamma)
        cos, sin = self._trig(theta)
        return g + qx * sin - qy * cos

    def lagrangian(self, z: np.ndarray, force: float, gamma: float) -> float:
        """L = sum U_k - f . r_n - gamma sum m G . c + lam y_n (module docstring), J."""
        theta, lam = self.split(z)
        dx, dy = self.loading.direction
        gx, gy = self.loading.gravity
        cos, sin = self._trig(theta)
        value = self.chain.springs.energy(np.diff(theta))
        value -= force * float(np.dot(self.a, dx * cos + dy * sin))
        value -= gamma * float(np.dot(self.w, gx * cos + gy * sin))
        return value + lam * float(np.dot(self.a, sin))

    def residual(self, z: np.ndarray, force: float, gamma: float) -> np.ndarray:
        theta, lam = self.split(z)
        r = self.gradient(theta, lam, force, gamma)[self.first :]
        if self.pull:
            r = np.append(r, np.dot(self.a, self._trig(theta)[1]))
        return r

    def parts(self, z: np.ndarray, force: float, gamma: float):
        """Jacobian pieces over all chords: diagonal, off-diagonal (-k), border (pull)."""
        theta, lam = self.split(z)
        k = self.chain.springs.tangent(np.diff(theta))
        qx, qy = self._q(theta, lam, force, gamma)
        cos, sin = self._trig(theta)
        diag = qx * cos + qy * sin
        diag[:-1] += k
        diag[1:] += k
        return diag, -k, self.a * cos

    def _unloaded(self, z: np.ndarray, force: float, gamma: float) -> bool:
        theta, lam = self.split(z)
        qx, qy = self._q(theta, lam, force, gamma)
        return not (np.any(qx) or np.any(qy))

    @staticmethod
    def _solve_free_rotation(diag, off, border, rhs) -> np.ndarray:
        d_lam = float(np.sum(rhs[:-1])) / float(np.sum(border))
        x = np.zeros(diag.size)
        if diag.size > 1:
            band = np.zeros((3, diag.size - 1))
            band[0, 1:], band[1], band[2, :-1] = off[1:], diag[1:], off[1:]
            x[1:] = solve_banded(band, (rhs[:-1] - border * d_lam)[1:])
        x += (rhs[-1] - float(np.dot(border, x))) / float(np.sum(border))
        return np.append(x, d_lam)

    def jacobian(self, z: np.ndarray, force: float, gamma: float) -> np.ndarray:
        """dR/dz as a dense matrix (the Hessian of the Lagrangian, bordered for pull)."""
        diag, off, border = self.parts(z, force, gamma)
        n = diag.size
        h = np.zeros((n + 1, n + 1)) if self.pull else np.zeros((n, n))
        idx = np.arange(n)
        h[idx, idx] = diag
        h[idx[:-1], idx[1:]] = off
        h[idx[1:], idx[:-1]] = off
        if self.pull:
            h[:n, n] = border
            h[n, :n] = border
            return h
        return h[1:, 1:]

    def solve(self, z: np.ndarray, force: float, gamma: float, rhs: np.ndarray) -> np.ndarray:
        """J^-1 rhs in O(n): tridiagonal LU, bordered by a Schur complement for pull.

        An unloaded pulled chain (no end force, no weight, lam = 0) has a tridiagonal
        block H with the rigid rotation e = (1, ..., 1) as null vector: then
        e^T H = 0 gives d_lam = e^T r / e^T border, H x = r - border d_lam is solved with
        x_0 = 0 and the rotation e fixed by the constraint row. Any other singular
        case falls back to a dense solve.
        """
        diag, off, border = self.parts(z, force, gamma)
        if self.pull and self._unloaded(z, force, gamma):
            return self._solve_free_rotation(diag, off, border, rhs)
        if not self.pull:
            diag, off = diag[1:], off[1:]
        band = np.zeros((3, diag.size))
        band[0, 1:], band[1], band[2, :-1] = off, diag, off
        try:
            with np.errstate(all="raise"):
                if not self.pull:
                    x = solve_banded(band, rhs)
                    back = _tridiag_times(diag, off, x)
                else:
                    uv = solve_banded(band, np.column_stack([rhs[:-1], border]))
                    u, v = uv[:, 0], uv[:, 1]
                    d_lam = (float(np.dot(border, u)) - rhs[-1]) / float(np.dot(border, v))
                    x = np.append(u - v * d_lam, d_lam)
                    back = np.append(
                        _tridiag_times(diag, off, x[:-1]) + border * d_lam,
                        np.dot(border, x[:-1]),
                    )
            scale = float(np.max(np.abs(rhs), initial=0.0)) + 1e-300
            if np.all(np.isfinite(x)) and float(np.max(np.abs(back - rhs))) <= 1e-9 * scale:
                return x
            if not self.pull and np.all(np.isfinite(x)):
                # ill-conditioned (near a fold of the path): one step of iterative
                # refinement, O(n); the dense solve that was here cost O(n^3) for the
                # same precision (3000 tubes: 0.5 s a solve, thousands of solves)
                x = x + solve_banded(band, rhs - back)
                if np.all(np.isfinite(x)):
                    return x
        except (np.linalg.LinAlgError, FloatingPointError, ValueError, ZeroDivisionError):
            pass
        return np.linalg.solve(self.jacobian(z, force, gamma), rhs)

    def d_force(self, z: np.ndarray) -> np.ndarray:
        """dR/dF at fixed unknowns."""
        theta, _ = self.split(z)
        dx, dy = self.loading.direction
        cos, sin = self._trig(theta)
        r = (self.a * (dx * sin - dy * cos))[self.first :]
        return np.append(r, 0.0) if self.pull else r

    def d_gamma(self, z: np.ndarray) -> np.ndarray:
        """dR/dgamma (gravity factor) at fixed unknowns."""
        theta, _ = self.split(z)
        gx, gy = self.loading.gravity
        cos, sin = self._trig(theta)
        r = (self.w * (gx * sin - gy * cos))[self.first :]
        return np.append(r, 0.0) if self.pull else r

    def scale(self, force: float) -> float:
        """A moment scale for the convergence test, N*m."""
        g = float(np.hypot(*self.loading.gravity))
        return float(
            np.max(self.chain.springs.k_contact, initial=0.0)
            + (abs(force) * self.a.max() + g * self.w.max())
        )


def solve_banded(band: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``scipy.linalg.solve_banded((1, 1), band, b, check_finite=False)``, its LAPACK call direct.

    The same steps and the same ``?gtsv`` call with the same arguments (so the same
    bits), without the wrapper's validation and batching: thousands of calls per load
    path, each about as long in the wrapper as in LAPACK at 3000 tubes (issue 24).
    """
    # scipy's own dgtsv, without the scipy.linalg package's imports (0.06-0.13 s)
    from tubenet_cli.physics.rods.lapack import routine

    dgtsv = routine("gtsv")

    if band.shape[-1] != b.shape[0]:
        raise ValueError("shapes of ab and b are not compatible.")
    if b.size == 0:
        return np.empty_like(b, dtype=float)
    if band.shape[-1] == 1:
        out = np.array(b, dtype=float, copy=True)
        out /= band[1, 0]
        return out
    _du2, _d, _du, x, info = dgtsv(
        band[2, :-1], band[1, :], band[0, 1:], b, False, False, False, False
    )
    if info > 0:
        raise np.linalg.LinAlgError("singular matrix")
    if info < 0:
        raise ValueError(f"illegal value in {-info}-th argument of internal gbsv/gtsv")
    return x


def _tridiag_times(diag: np.ndarray, off: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Symmetric tridiagonal matrix (diag, off) times x."""
    out = diag * x
    out[:-1] += off * x[1:]
    out[1:] += off * x[:-1]
    return out

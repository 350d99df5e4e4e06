"""The 12 ODEs of half a cross-section and their boundary conditions (Supp. C).

Convention (the one place it is written down; ``tests/physics/test_equations.py``
checks it):

* Dimensionless form of Supp. C: lengths in units of the unswollen width W,
  forces in B+/W^2, torques in B+/W, P* = P W^3 / B+, r = B+/B- >= 1.
* State order follows the paper's script (Supp. H)::

      index  0    1    2    3    4    5    6    7    8    9    10   11
      y  = [th+, ka+, N+,  T+,  x+,  y+,  th-, ka-, N-,  T-,  x-,  y-]

  Internally components 4 and 10 hold the shortening u = x - s* (du/ds =
  cos theta - 1), which is O(P*^2) at small P*: storing x itself loses the
  digits that fix the axial forces there (x(1/2) - x-(1/2) is the condition
  that sets them). :func:`to_physical` adds s* back.
  ``+`` is the stiff rod (B+), ``-`` the soft rod (B-). theta is the tangent
  angle, counted counter-clockwise, kappa = dtheta/ds, N the normal (axial)
  and T the transverse internal force.
* Half section: s* runs from 0 (mid point, symmetry line) to 1/2 (junction)
  on both rods. The stiff rod carries +P*, the soft rod -P* (pressure pushes
  the stiff rod towards -y and the soft rod towards +y). The soft-rod
  curvature equation carries the factor r.
* With this convention phi = theta(1/2) > 0 for r > 1, the stiff rod is the
  lower face (y < 0 side), and a network of such tubes curls towards the soft
  (upper) sheet. W_eff = 2 x(1/2), H_eff = y-(0) - y+(0).

Boundary conditions (Supp. C, eqs. midpoint and junction BCs), with one
change. The paper imposes T+ + T- = 0 at the junction. Integrating the force
balance dF/ds = +-P n along both rods shows that, once the other junction
conditions hold, the vertical force balance at the junction reads
P* x-(0) = 0 (the total pressure force on the half section is P* times the
chord from x-(0) to x+(0) = 0). The paper's form is therefore multiplied by
P* and is badly conditioned at small P*; we impose the equivalent x-(0) = 0
instead (they coincide for P* > 0 and |phi| < pi/2; the tests check that
T+ + T- = 0 holds on the solutions). Left (s* = 0): th+ = th- = 0, T+ = T- = 0,
x+ = y+ = 0, x- = 0. Right (s* = 1/2): th+ = th-, x+ = x-, y+ = y-,
N+ + N- = 0, ka+ + ka-/r = M* (M* = M W / B+, the point torque of Supp. F,
zero for the plain cross-section).
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "N_STATE",
    "TH_P",
    "KA_P",
    "N_P",
    "T_P",
    "X_P",
    "Y_P",
    "TH_M",
    "KA_M",
    "N_M",
    "T_M",
    "X_M",
    "Y_M",
    "N_LEFT",
    "N_RIGHT",
    "TORQUE_ROW",
    "rod_rhs",
    "rhs",
    "rhs_jac",
    "ROD_JAC_ENTRIES",
    "rod_jac_entries",
    "rod_jac_values",
    "rhs_dp",
    "bc_left",
    "bc_right",
    "BC_LEFT_JAC",
    "bc_right_jac",
    "to_physical",
]

N_STATE = 12
TH_P, KA_P, N_P, T_P, X_P, Y_P, TH_M, KA_M, N_M, T_M, X_M, Y_M = range(12)

# indices pinned to zero at s* = 0 (Supp. C midpoint BCs, plus x-(0) = 0 above)
_LEFT_ZERO = (TH_P, X_P, Y_P, T_P, TH_M, T_M, X_M)
N_LEFT = len(_LEFT_ZERO)
N_RIGHT = N_STATE - N_LEFT  # junction conditions at s* = 1/2 (bc_right): 12 ODEs, 12 conditions
TORQUE_ROW = 4  # row of the torque balance within bc_right


def rod_rhs(
    rod: np.ndarray,
    load: float | np.ndarray,
    stiff: float | np.ndarray,
    *,
    shortening: bool = True,
    out: np.ndarray | None = None,
) -> np.ndarray:
    """dY/ds* of rod states Y = [theta, kappa, N, T, x or u, y], shape (6, ...) (Supp. C,
    eqs. (kirchhoff +/-)): the one place the rod equations are coded.

    ``load`` is the pressure term of the normal-force balance (+P* on the stiff rod, -P*
    on the soft one; the pair pieces scale it) and ``stiff`` = B+/B of the rod (1 or r);
    both may be arrays that broadcast against one component (several rods at once).
    ``shortening``: component 4 is u = x - s* (du/ds = cos theta - 1, this module's
    internal state) or x itself (dx/ds = cos theta, the contact pieces of
    :mod:`tubenet_cli.physics.contact.pieces`).
    """
    out = np.empty_like(rod) if out is None else out
    th, ka, nn, tt = rod[0], rod[1], rod[2], rod[3]
    out[0] = ka  # dtheta/ds = kappa
    np.multiply(tt, -stiff, out=out[1])  # dkappa/ds = -(B+/B) T   (torque balance)
    np.multiply(tt, ka, out=out[2])  # dN/ds = T kappa     (tangential force)
    np.subtract(load, nn * ka, out=out[3])  # dT/ds = +-P* - N kappa (normal force)
    if shortening:
        half = np.sin(
            0.5 * th
        )  # d(x - s)/ds = cos theta - 1 = -2 sin^2(theta/2) (exact x2 scaling)
        np.multiply(half, -2.0 * half, out=out[4])
    else:
        np.cos(th, out=out[4])  # dx/ds = cos theta
    np.sin(th, out=out[5])  # dy/ds = sin theta
    return out


def rhs(y: np.ndarray, p_star: float, ratio: float) -> np.ndarray:
    """dy/ds* for states ``y`` of shape (12, ...) (Supp. C, eqs. (kirchhoff +/-)).

    Both rods at once (:func:`rod_rhs` on y seen as (6, rod, ...)): the stiff rod
    carries +P* and the stiffness factor 1, the soft rod -P* and r.
    """
    y = np.asarray(y)
    shape = y.shape
    if len(shape) == 1:  # one state
        return rhs(y.reshape(N_STATE, 1), p_star, ratio)[:, 0]
    rods = y.reshape((2, 6) + shape[1:])
    out = np.empty_like(rods)
    column = (2,) + (1,) * (len(shape) - 1)
    rod_rhs(
        rods.swapaxes(0, 1),
        np.array([p_star, -p_star]).reshape(column),
        np.array([1.0, ratio]).reshape(column),
        out=out.swapaxes(0, 1),
    )
    return out.reshape(shape)


ROD_JAC_ENTRIES = ((0, 1), (1, 3), (2, 1), (2, 3), (3, 1), (3, 2), (4, 0), (5, 0))
"""Nonzero entries (row, col) of one rod's 6 x 6 block of d(rhs)/dy (the rods decouple)."""


def rod_jac_entries(rod: np.ndarray, stiff: float | np.ndarray) -> np.ndarray:
    """Values of :data:`ROD_JAC_ENTRIES` for rod states of shape (6, ...): shape (8, ...).

    In entry order: 1, -stiff, T, kappa, -N, -kappa, -sin theta, cos theta (``stiff`` as
    in :func:`rod_rhs`; the same for both forms of component 4).
    """
    th = rod[0]
    out = np.empty((8,) + th.shape)
    out[0] = 1.0
    out[1] = -np.asarray(stiff, dtype=float)
    out[2] = rod[3]
    out[3] = rod[1]
    out[4] = -rod[2]
    out[5] = -rod[1]
    out[6] = -np.sin(th)
    out[7] = np.cos(th)
    return out


def rod_jac_values(y: np.ndarray, ratio: float) -> np.ndarray:
    """:func:`rod_jac_entries` of both rods, shape (8, 2 rods, n), for states of shape (12, n)."""
    rods = np.reshape(y, (2, 6, -1)).swapaxes(0, 1)
    return rod_jac_entries(rods, np.array([[1.0], [float(ratio)]]))


def rhs_jac(y: np.ndarray, ratio: float) -> np.ndarray:
    """Jacobian d(rhs)/dy, shape (n, 12, 12) for states of shape (12, n)."""
    n = y.shape[1]
    jac = np.zeros((n, N_STATE, N_STATE))
    rows = np.array([[r + base for base in (0, 6)] for r, _ in ROD_JAC_ENTRIES])
    cols = np.array([[c + base for base in (0, 6)] for _, c in ROD_JAC_ENTRIES])
    jac[:, rows, cols] = np.moveaxis(rod_jac_values(y, ratio), -1, 0)
    return jac


def rhs_dp() -> np.ndarray:
    """d(rhs)/dP*, a constant vector of length 12."""
    out = np.zeros(N_STATE)
    out[T_P] = 1.0
    out[T_M] = -1.0
    return out


def bc_left(y0: np.ndarray) -> np.ndarray:
    """Residuals of the N_LEFT = 7 conditions at s* = 0."""
    return y0[list(_LEFT_ZERO)]


BC_LEFT_JAC = np.zeros((N_LEFT, N_STATE))
for _row, _col in enumerate(_LEFT_ZERO):
    BC_LEFT_JAC[_row, _col] = 1.0


def bc_right(
    y1: np.ndarray, ratio: float | np.ndarray, torque: float | np.ndarray = 0.0
) -> np.ndarray:
    """Residuals of the N_RIGHT = 5 junction conditions at s* = 1/2 (Supp. C / Supp. F).

    ``y1`` may hold several states as columns (12, k), with ``ratio`` and ``torque`` of
    shape (k,).
    """
    return np.array(
        [
            y1[TH_P] - y1[TH_M],  # same tangent
            y1[X_P] - y1[X_M],  # same position
            y1[Y_P] - y1[Y_M],
            y1[N_P] + y1[N_M],  # force balance (normal part)
            y1[KA_P] + y1[KA_M] / ratio - torque,  # torque balance, M* (Supp. F)
        ]
    )


def bc_right_jac(ratio: float) -> np.ndarray:
    """Jacobian of :func:`bc_right` with respect to y1, shape (N_RIGHT, 12)."""
    jac = np.zeros((N_RIGHT, N_STATE))
    jac[0, TH_P], jac[0, TH_M] = 1.0, -1.0
    jac[1, X_P], jac[1, X_M] = 1.0, -1.0
    jac[2, Y_P], jac[2, Y_M] = 1.0, -1.0
    jac[3, N_P], jac[3, N_M] = 1.0, 1.0
    jac[4, KA_P], jac[4, KA_M] = 1.0, 1.0 / ratio
    return jac


def to_physical(s: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Copy of internal states with components 4 and 10 turned back into x = u + s*."""
    out = np.array(y, dtype=float)
    out[X_P] += s
    out[X_M] += s
    return out

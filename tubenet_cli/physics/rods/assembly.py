"""The free collocation system of one Newton solve on arrays allocated once (issue 24).

Each iteration of :func:`.collocation.newton` needs the Hermite-Simpson residual of
:func:`.collocation.simpson_step` (module docstring of :mod:`.collocation`) and the band
storage of its Jacobian::

    A_i = -I - h/6 J_i - h/3 J_m - h^2/12 J_m J_i
    B_i =  I - h/6 J_i+1 - h/3 J_m + h^2/12 J_m J_i+1

(A_i = dR_i/dy_i, B_i = dR_i/dy_i+1, J = d rhs/dy at the nodes and at y_m) on the 18
structural entries of each rod block (:mod:`.band_layout`). On the meshes of the free
solver (30-90 nodes) a numpy call costs more than its arithmetic and a fresh temporary
more than either; :class:`FreeSystem` keeps every array of the solve (states at the nodes
and midpoints side by side, their right-hand sides, the Jacobian values, the band) and
performs the same floating-point operations, in the same order, as the plain formulas:
the iterates are bit for bit those of ``simpson_step`` and of the assembly first written
(``tests/physics/test_direct_fast_paths.py``), so the shipped tables are unchanged.
Units: those of :mod:`.equations` (lengths in W, forces in B+/W^2).
"""

from __future__ import annotations

import threading
from functools import lru_cache

import numpy as np

from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.band_layout import BLOCK, J_ENTRIES, PAIRS, layout

__all__ = ["FreeSystem", "band_template", "free_system"]


def _combination() -> np.ndarray:
    """Matrix M with [A-entries; B-entries] = M X + [-diag; diag].

    X stacks, per rod and interval, h/6 J_i + h/3 J_m (8 rows), h/6 J_i+1 + h/3 J_m (8),
    h^2/12 J_m[a] J_i[b] (one row per pair of :data:`.band_layout.PAIRS`) and the same
    with J_i+1. Entries in the order of :data:`.band_layout.BLOCK`.
    """
    n_e, n_j, n_p = len(BLOCK), len(J_ENTRIES), len(PAIRS)
    lin = np.zeros((n_e, n_j))
    quad = np.zeros((n_e, n_p))
    for e, entry in enumerate(BLOCK):
        for a, j_entry in enumerate(J_ENTRIES):
            lin[e, a] = float(entry == j_entry)
        for q, (a, b) in enumerate(PAIRS):
            quad[e, q] = float(entry == (J_ENTRIES[a][0], J_ENTRIES[b][1]))
    zl, zq = np.zeros_like(lin), np.zeros_like(quad)
    return np.block([[-lin, zl, -quad, zq], [zl, -lin, zq, quad]])


_MIX = _combination()
_PAIR_A = np.array([a for a, _ in PAIRS])
_PAIR_B = np.array([b for _, b in PAIRS])
_DIAG = np.array([k for k, (r, c) in enumerate(BLOCK) if r == c])
_N_J, _N_P = len(J_ENTRIES), len(PAIRS)
# -I in A_i, +I in B_i as one addition over the entries: -1 and +1 on the diagonal rows,
# -0.0 elsewhere (x + -0.0 is x to the bit, the sign of a zero included; x + -1.0 is x - 1.0)
_SHIFT = np.full((2 * len(BLOCK), 1), -0.0)
_SHIFT[_DIAG] = -1.0
_SHIFT[_DIAG + len(BLOCK)] = 1.0
_LEFT = np.nonzero(eq.BC_LEFT_JAC)[1]  # the components pinned at s* = 0, in bc_left order


@lru_cache(maxsize=8)
def band_template(n: int, ratio: float) -> np.ndarray:
    """Band storage, transposed (n_unknowns, rows), read-only: the boundary-condition
    entries filled, the rest zero (the pins of bc_left and bc_right_jac depend on (n, r))."""
    lay = layout(n)
    storage = np.zeros((eq.N_STATE * n, lay.rows))
    flat = storage.reshape(-1)
    flat[lay.bc_index[: eq.N_LEFT]] = 1.0  # the pins of bc_left
    flat[lay.bc_index[eq.N_LEFT :]] = eq.bc_right_jac(ratio)[lay.bc_right_nz]
    storage.setflags(write=False)
    return storage


class FreeSystem:
    """The collocation equations of the free section on mesh ``s`` at (P*, r, M*).

    :meth:`assemble` evaluates the residual and the Jacobian's band storage at a state,
    in the folded order of :func:`.band_layout.layout`; every array it returns is owned
    by the system and overwritten by the next call (``gbsv`` factorises the band in place).
    Inside, states and their right-hand sides are held component by component, both rods
    side by side ((component, rod, node) at the nodes and at the midpoints): each
    operation then runs over one contiguous block.
    """

    def __init__(self, n: int, ratio: float, torque: float) -> None:
        self.n, self.lay = n, layout(n)
        self.ratio, self.torque = float(ratio), float(torque)
        self._s: np.ndarray | None = None
        self.h8 = self.h6 = self.h3 = self.h12 = np.empty(0)
        # the load +-P* (set by at()) and -B+/B of each rod, as eq.rhs builds them
        self._load = np.empty((2, 1))
        neg_stiff = -np.array([1.0, ratio]).reshape(2, 1)
        # (component, rod, node) states and right-hand sides at the nodes and midpoints
        self._zn, self._fn = np.empty((6, 2, n)), np.empty((6, 2, n))
        self._zm, self._fm = np.empty((6, 2, n - 1)), np.empty((6, 2, n - 1))
        self._rhs_n = _RodRhs(self._zn, self._fn, self._load, neg_stiff)
        self._rhs_m = _RodRhs(self._zm, self._fm, self._load, neg_stiff)
        self._work = np.empty((6, 2, n - 1))
        self._interval = np.empty((6, 2, n - 1))
        self._res = np.empty(eq.N_STATE * n)
        # interval equation (component c, rod, i) -> its row: interval_rows is (12, n - 1)
        self._rows = self.lay.interval_rows.reshape(2, 6, n - 1).transpose(1, 0, 2).copy()
        # Jacobian values of eq.rod_jac_entries, (entry, rod, node); 1 and -stiff fixed
        self._vn, self._vm = np.empty((_N_J, 2, n)), np.empty((_N_J, 2, n - 1))
        for vals in (self._vn, self._vm):
            vals[0] = 1.0
            vals[1] = neg_stiff
        self._mid_h3 = np.empty((_N_J, 2, n - 1))
        self._mix = np.empty((_MIX.shape[1], 2, n - 1))
        self._template = band_template(n, self.ratio)
        self._band = np.empty_like(self._template)
        self._index = self.lay.interval_index.reshape(2 * len(BLOCK), -1)
        # right-hand sides of the LU solves, folded order: -R (written per iteration), then
        # -P* dR/dP* and -dR/dM* for the tangents: only the interval equations depend on P*
        # (through -h f_P, Simpson weights), only the junction torque balance on M*
        self.rhs_cols = np.zeros((eq.N_STATE * n, 3), order="F")
        self.rhs_cols[self.lay.right_rows[eq.TORQUE_ROW], 2] = 1.0
        # -P* dR/dP* = -P* (-h f_P) on the dp rows: -h f_P kept per mesh, written per P*
        # into the (contiguous) second column at flat indices
        self._col_p = self.rhs_cols[:, 1]
        self._dp_index = self.lay.dp_rows.ravel()
        self._h_dp = self._dp_work = np.empty(0)

    def at(self, s: np.ndarray, p_star: float) -> FreeSystem:
        """Set the mesh (n nodes) and P* of the equations; returns the system."""
        if s is not self._s or s.flags.writeable:  # the meshes of make_mesh are read-only
            h = np.diff(s)
            self.h8, self.h6, self.h3, self.h12 = h / 8.0, h / 6.0, h / 3.0, h * h / 12.0
            self._h, self._s = h, s
            self._h_dp = (-h[None, :] * self.lay.dp_values[:, None]).ravel()
            self._dp_work = np.empty_like(self._h_dp)
        self._load[0, 0], self._load[1, 0] = p_star, -p_star
        # rhs_cols[dp_rows, 1] = -P* (-h f_P): the same products, no temporaries
        np.multiply(-p_star, self._h_dp, out=self._dp_work)
        self._col_p[self._dp_index] = self._dp_work
        return self

    def residual_parts(self, y: np.ndarray) -> np.ndarray:
        """Interval residuals at nodal states ``y`` (12, n), as (component, rod, interval);
        also leaves the states and right-hand sides at the nodes and midpoints inside."""
        zn, fn, zm, work, res = self._zn, self._fn, self._zm, self._work, self._interval
        np.copyto(zn, y.reshape(2, 6, -1).transpose(1, 0, 2))
        self._rhs_n()
        y0, y1, f0, f1 = zn[:, :, :-1], zn[:, :, 1:], fn[:, :, :-1], fn[:, :, 1:]
        np.add(y1, y0, out=zm)  # y_m = (y_i + y_i+1)/2 - h/8 (f_i+1 - f_i)
        np.multiply(0.5, zm, out=zm)
        np.subtract(f1, f0, out=work)
        np.multiply(self.h8, work, out=work)
        np.subtract(zm, work, out=zm)
        self._rhs_m()
        np.multiply(4.0, self._fm, out=work)  # f_i + 4 f(y_m) + f_i+1
        np.add(f0, work, out=work)
        np.add(work, f1, out=work)
        np.subtract(y1, y0, out=res)  # R_i = y_i+1 - y_i - h/6 (f_i + 4 f(y_m) + f_i+1)
        np.multiply(self.h6, work, out=work)
        np.subtract(res, work, out=res)
        return res

    def assemble(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Residual and LAPACK band storage of the Jacobian at ``y``, folded order.

        The band is (rows, n_unknowns), column-major as LAPACK wants it.
        """
        lay = self.lay
        res = self._res
        res[self._rows] = self.residual_parts(y)
        res[lay.left_rows] = y[_LEFT, 0]  # eq.bc_left: the pinned components at s* = 0
        th_p, ka_p, n_p, _, x_p, y_p, th_m, ka_m, n_m, _, x_m, y_m = y[:, -1].tolist()
        # eq.bc_right: junction conditions, in floats (the same IEEE operations)
        res[lay.right_rows] = (
            th_p - th_m, x_p - x_m, y_p - y_m, n_p + n_m, ka_p + ka_m / self.ratio - self.torque
        )  # fmt: skip
        # eq.rod_jac_entries at the nodes and midpoints: 1, -stiff (fixed), T, kappa, -N,
        # -kappa, -sin theta (the sin of the right-hand side), cos theta
        for vals, z, f in ((self._vn, self._zn, self._fn), (self._vm, self._zm, self._fm)):
            np.copyto(vals[2], z[3])
            np.copyto(vals[3], z[1])
            np.negative(z[2], out=vals[4])
            np.negative(z[1], out=vals[5])
            np.negative(f[5], out=vals[6])
            np.cos(z[0], out=vals[7])
        vn, vm, mix, mid_h3 = self._vn, self._vm, self._mix, self._mid_h3
        np.multiply(self.h3, vm, out=mid_h3)
        lin_a, lin_b = mix[:_N_J], mix[_N_J : 2 * _N_J]
        np.multiply(self.h6, vn[:, :, :-1], out=lin_a)  # h/6 J_i + h/3 J_m
        np.add(lin_a, mid_h3, out=lin_a)
        np.multiply(self.h6, vn[:, :, 1:], out=lin_b)  # h/6 J_i+1 + h/3 J_m
        np.add(lin_b, mid_h3, out=lin_b)
        mid_pairs = self.h12 * vm[_PAIR_A]  # h^2/12 J_m[a] J_i[b] and J_m[a] J_i+1[b]
        second = vn[_PAIR_B]
        np.multiply(mid_pairs, second[:, :, :-1], out=mix[2 * _N_J : 2 * _N_J + _N_P])
        np.multiply(mid_pairs, second[:, :, 1:], out=mix[2 * _N_J + _N_P :])
        entries = _MIX @ mix.reshape(mix.shape[0], -1)  # (2 * 18, 2 (n - 1))
        np.add(entries, _SHIFT, out=entries)  # -I in A_i, +I in B_i
        band = self._band
        np.copyto(band, self._template)
        band.reshape(-1)[self._index] = entries
        return res, band.T


_KEPT = threading.local()


_KEEP = 4
"""Systems kept per thread, the most recently used. A continuation uses one mesh size for
many steps, then moves on for good: keeping every size it passed (21 on a 200-point
curve, 0.3 MB each with its band template) only grows the process, and fresh memory costs
a page fault per 4 kB here (about 5 ms of a 200-point ``section --direct``). A system
dropped and made again costs 10 us (its layout and template are cached)."""


def free_system(s: np.ndarray, p_star: float, ratio: float, torque: float) -> FreeSystem:
    """The :class:`FreeSystem` on mesh ``s`` at (P*, r, M*): its arrays kept, per thread, for
    the next solve on as many nodes (a continuation's steps share a few meshes)."""
    kept: dict[tuple[int, float, float], FreeSystem] | None = getattr(_KEPT, "systems", None)
    if kept is None:
        kept = _KEPT.systems = {}
    key = (s.size, float(ratio), float(torque))
    system = kept.pop(key, None)  # re-inserted last: the dict's order is that of use
    if system is None:
        if len(kept) >= _KEEP:
            del kept[next(iter(kept))]  # the least recently used
        system = FreeSystem(s.size, ratio, torque)
    kept[key] = system
    return system.at(s, p_star)


class _RodRhs:
    """dY/ds* of the rod states in ``z`` into ``f``, both (component, rod, k): eq.rod_rhs
    (shortening form) on views made once."""

    def __init__(self, z: np.ndarray, f: np.ndarray, load: np.ndarray, neg_stiff: np.ndarray):
        self.th, self.ka, self.nn, self.tt = z[0], z[1], z[2], z[3]
        self.out = tuple(f)
        self.load, self.neg_stiff = load, neg_stiff
        self.half, self.twice = np.empty_like(z[0]), np.empty_like(z[0])

    def __call__(self) -> None:
        th, ka, nn, tt, half, twice = self.th, self.ka, self.nn, self.tt, self.half, self.twice
        d_th, d_ka, d_n, d_t, d_u, d_y = self.out
        np.copyto(d_th, ka)  # dtheta/ds = kappa
        np.multiply(tt, self.neg_stiff, out=d_ka)  # dkappa/ds = -(B+/B) T
        np.multiply(tt, ka, out=d_n)  # dN/ds = T kappa
        np.multiply(nn, ka, out=half)
        np.subtract(self.load, half, out=d_t)  # dT/ds = +-P* - N kappa
        np.multiply(0.5, th, out=half)
        np.sin(half, out=half)
        np.multiply(-2.0, half, out=twice)
        np.multiply(half, twice, out=d_u)  # du/ds = -2 sin^2(theta/2)
        np.sin(th, out=d_y)  # dy/ds = sin theta

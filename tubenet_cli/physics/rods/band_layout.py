"""Folded band layout of the collocation Jacobian: the two rods as one chain (issue 12).

The rods decouple in the 12 ODEs of :mod:`.equations` (Supp. C): the Hermite-Simpson
equations of interval i of a rod couple only that rod's 6 unknowns at nodes i and
i + 1 (blocks A_i, B_i, each block-diagonal with two 6 x 6 blocks of 18 entries),
and the rods meet only in the N_RIGHT junction conditions at s* = 1/2. Ordering
the unknowns along the half section -- the stiff rod from s* = 0 to the junction,
then the soft rod back from the junction to s* = 0 -- makes the system a chain of
2 n positions of 6 unknowns. With the components of a position ordered
(theta, y, x, kappa, N, T) and the equations sorted by the columns they touch,
the band is (kl, ku) = (6, 6) instead of the (18, 16) of node-by-node ordering:
about 8x fewer flops in the banded LU, and a 19-row band storage instead of 53.

A :class:`Layout` holds, for n nodes, the row and column permutations, the
bandwidths (computed from the sparsity pattern, not assumed) and the flat indices
into LAPACK band storage of every structural entry. Units: none (indices).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.records import FrozenRecord

__all__ = [
    "ROD",
    "J_ENTRIES",
    "PAIRS",
    "BLOCK",
    "Layout",
    "layout",
]

ROD = 6  # unknowns per rod and node: theta, kappa, N, T, x - s*, y (local indices 0-5)
_TH, _KA, _N, _T, _X, _Y = eq.TH_P, eq.KA_P, eq.N_P, eq.T_P, eq.X_P, eq.Y_P

# nonzero entries (row, col) of one rod's 6 x 6 block of d f / d y, in the order of
# eq.rod_jac_values
J_ENTRIES = eq.ROD_JAC_ENTRIES
# products J_m[a] J_x[b] that make up (J_m J_x)[row a, col b]: col of a == row of b
PAIRS = tuple(
    (a, b)
    for a in range(len(J_ENTRIES))
    for b in range(len(J_ENTRIES))
    if J_ENTRIES[a][1] == J_ENTRIES[b][0]
)
# entries of one rod block of A_i (and of B_i): identity, J and J_m J pattern (18 of 36)
BLOCK = tuple(
    sorted(
        {(k, k) for k in range(ROD)}
        | set(J_ENTRIES)
        | {(J_ENTRIES[a][0], J_ENTRIES[b][1]) for a, b in PAIRS}
    )
)
_ORDER = (_TH, _Y, _X, _KA, _N, _T)  # order of the components within a chain position


class Layout(FrozenRecord):
    """Band layout for n nodes (module docstring).

    Attributes:
        kl, ku: lower and upper bandwidths; ``rows`` = 2 kl + ku + 1 rows of band storage
            (LAPACK ``gbsv``, with room for the pivoting fill-in).
        row_perm: equation order, ``row_perm[new] = old`` (old = the order of
            :func:`.collocation.residual`: left BCs, intervals, right BCs).
        col_of: ``col_of[old] = new`` for the unknowns (old = 12 i + component).
        state_cols: the new column of state component c at node i at ``c * n + i``: taking
            a solution vector at these gives the (12, n) state, C-contiguous.
        interval_index: flat indices into the column-major band storage, shape (2 * len(BLOCK), 2, n - 1): the
            entries of A_i then of B_i, per rod, per interval.
        bc_index: flat indices of the N_LEFT pins, then the nonzeros of bc_right_jac.
        bc_right_nz: (row, col) of the nonzeros of bc_right_jac, in bc_index order.
        interval_rows: new row of the equation of component c on interval i, shape (12, n - 1).
        left_rows, right_rows: new rows of the N_LEFT and N_RIGHT boundary conditions.
        dp_rows, dp_values: new rows (k, n - 1) of the interval equations of the k
            components with d(rhs)/dP* != 0, and those derivatives (k,).
    """

    FIELDS = (
        "n",
        "kl",
        "ku",
        "rows",
        "row_perm",
        "col_of",
        "state_cols",
        "interval_index",
        "bc_index",
        "bc_right_nz",
        "interval_rows",
        "left_rows",
        "right_rows",
        "dp_rows",
        "dp_values",
    )
    n: int
    kl: int
    ku: int
    rows: int
    row_perm: np.ndarray
    col_of: np.ndarray
    state_cols: np.ndarray
    interval_index: np.ndarray
    bc_index: np.ndarray
    bc_right_nz: tuple[np.ndarray, np.ndarray]
    interval_rows: np.ndarray
    left_rows: np.ndarray
    right_rows: np.ndarray
    dp_rows: np.ndarray
    dp_values: np.ndarray

    def __init__(
        self,
        n: int,
        kl: int,
        ku: int,
        rows: int,
        row_perm: np.ndarray,
        col_of: np.ndarray,
        state_cols: np.ndarray,
        interval_index: np.ndarray,
        bc_index: np.ndarray,
        bc_right_nz: tuple[np.ndarray, np.ndarray],
        interval_rows: np.ndarray,
        left_rows: np.ndarray,
        right_rows: np.ndarray,
        dp_rows: np.ndarray,
        dp_values: np.ndarray,
    ) -> None:
        object.__setattr__(self, "n", n)
        object.__setattr__(self, "kl", kl)
        object.__setattr__(self, "ku", ku)
        object.__setattr__(self, "rows", rows)
        object.__setattr__(self, "row_perm", row_perm)
        object.__setattr__(self, "col_of", col_of)
        object.__setattr__(self, "state_cols", state_cols)
        object.__setattr__(self, "interval_index", interval_index)
        object.__setattr__(self, "bc_index", bc_index)
        object.__setattr__(self, "bc_right_nz", bc_right_nz)
        object.__setattr__(self, "interval_rows", interval_rows)
        object.__setattr__(self, "left_rows", left_rows)
        object.__setattr__(self, "right_rows", right_rows)
        object.__setattr__(self, "dp_rows", dp_rows)
        object.__setattr__(self, "dp_values", dp_values)


# the same for every n: the components' chain slots, one interval's entries, the pins
_ROD_OF = np.arange(eq.N_STATE) // ROD
_SLOT_OF = np.argsort(_ORDER)[np.arange(eq.N_STATE) % ROD]
_BLK_R = np.array([r for r, _ in BLOCK])
_BLK_C = np.array([c for _, c in BLOCK])
_E_R = np.concatenate([_BLK_R, _BLK_R])[:, None, None]
_E_C = np.concatenate([_BLK_C, _BLK_C])[:, None, None]
_E_NODE = np.repeat([0, 1], len(BLOCK))[:, None, None]
_RHO = np.arange(2)[None, :, None]
_PIN_R = np.arange(eq.N_LEFT)
_PIN_C = np.nonzero(eq.BC_LEFT_JAC)[1]
_JR, _JC = np.nonzero(eq.bc_right_jac(1.0))
_DP_COMP = np.nonzero(eq.rhs_dp())[0]


def _new_column(n: int) -> np.ndarray:
    """``col_of[12 i + c]``: the stiff rod up the chain, the soft rod back down it."""
    node = np.arange(n)[:, None]
    position = np.where(_ROD_OF == 0, node, 2 * n - 1 - node)
    column: np.ndarray = (ROD * position + _SLOT_OF).ravel()
    return column


@lru_cache(maxsize=64)
def layout(n: int) -> Layout:
    """The :class:`Layout` of a mesh of ``n`` nodes (cached)."""
    n_unk = eq.N_STATE * n
    col_of = _new_column(n)
    # old (row, col) of every interval entry, shape (2 * len(BLOCK), 2 rods, n - 1)
    i = np.arange(n - 1)[None, None, :]
    old_r = eq.N_LEFT + eq.N_STATE * i + ROD * _RHO + _E_R
    old_c = eq.N_STATE * (i + _E_NODE) + ROD * _RHO + _E_C
    # boundary conditions: pins at node 0, the junction conditions at node n - 1
    bc_r = np.concatenate([_PIN_R, n_unk - eq.N_RIGHT + _JR])
    bc_c = np.concatenate([_PIN_C, eq.N_STATE * (n - 1) + _JC])
    all_r = np.concatenate([old_r.ravel(), bc_r])
    all_c = col_of[np.concatenate([old_c.ravel(), bc_c])]
    # sort the equations by the columns they touch (centre, then right end)
    lo = np.full(n_unk, n_unk)
    hi = np.full(n_unk, -1)
    np.minimum.at(lo, all_r, all_c)
    np.maximum.at(hi, all_r, all_c)
    row_perm = np.lexsort((np.arange(n_unk), hi, lo + hi))
    new_row = np.empty(n_unk, dtype=int)
    new_row[row_perm] = np.arange(n_unk)
    nr = new_row[all_r]
    offset = nr - all_c
    kl, ku = int(offset.max()), int(-offset.min())
    flat = all_c * (2 * kl + ku + 1) + (kl + ku + offset)  # Fortran order (column-major)
    n_int = old_r.size
    interval_rows = new_row[eq.N_LEFT : n_unk - eq.N_RIGHT].reshape(n - 1, eq.N_STATE).T.copy()
    return Layout(
        n=n,
        kl=kl,
        ku=ku,
        rows=2 * kl + ku + 1,
        row_perm=row_perm,
        col_of=col_of,
        state_cols=col_of.reshape(n, eq.N_STATE).T.ravel(),
        interval_index=flat[:n_int].reshape(old_r.shape),
        bc_index=flat[n_int:],
        bc_right_nz=(_JR, _JC),
        interval_rows=interval_rows,
        left_rows=new_row[: eq.N_LEFT],
        right_rows=new_row[n_unk - eq.N_RIGHT :],
        dp_rows=interval_rows[_DP_COMP],
        dp_values=eq.rhs_dp()[_DP_COMP],
    )

"""Table of the contact branch (identical neighbours): build it, and answer queries from it.

Axes: ln r in [ln 2, ln 1000] (16 nodes per decade), sqrt(e_seam/W) in
[0, 0.5] (16 nodes: the branch varies like sqrt(e) near e = 0, where the wall
passes through the junction), and u in [0, 1] along the branch, P* = P*_on exp(u^2 ln(1e4/P*_on))
(P*_on(r, e) the onset, u = 0; denser near the onset where the point contact
turns into a segment). Stored per node: phi, w_eff, h_eff, contact_length,
contact_force, ln K_contact*, and ln P*_on per (r, e) (NaN: no contact up to
P* = 1e4). Queries interpolate with cubic Lagrange weights in all three axes
(4 x 4 x 4 nodes); a stencil touching a NaN node, or whose onsets spread by more
than :data:`ONSET_SPREAD` in ln P*, is outside the table (the caller solves directly). Opening angles: :mod:`.opening_table`.

Accuracy: the interpolation error of the first grid (12 per decade x 11) was
dominated by the r and e axes, not by the branch axis (leave-one-out fourth
differences along u were about 7x smaller than along e and r; the error along the branch
at fixed off-grid (r, e) was a near-constant offset, not a peak at the onset or
at the point -> segment switch); refining r and e by 4/3 and 3/2 cut it by
about (3/4)^4 and (2/3)^4.

Regenerate with ``python -m tubenet_cli.physics.tables.contact_table build [--jobs 2]``
(``make contact-table``: about 16 min of CPU).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

__all__ = [
    "FIELDS",
    "query",
    "build",
    "build_grid",
    "build_main",
    "read_table",
    "table_path",
    "stencil",
    "interpolate",
    "grid",
]

FIELDS = ("phi", "w_eff", "h_eff", "contact_length", "contact_force", "log_stiffness")
_R_PER_DECADE, _E_NODES, _E_MAX, _U_NODES, P_TOP = 16, 16, 0.25, 41, 1e4
# largest spread of ln P*_on over a query's 4 x 4 (r, e) stencil: beyond it (near the
# edge of the region where the tubes touch, onset rising steeply) the table measured
# 1.4e-5 rad (r = 14.6, e/W = 0.174, spread 2.3), so the caller solves directly
ONSET_SPREAD = 1.5


def table_path() -> Path:
    """Location of ``contact_table.npz`` inside the package."""
    return Path(str(resources.files("tubenet_cli.physics.tables") / "data" / "contact_table.npz"))


@lru_cache(maxsize=1)
def _data() -> dict[str, np.ndarray] | None:
    return read_table(table_path(), FIELDS)


def read_table(path: Path, fields: tuple[str, ...]) -> dict[str, np.ndarray] | None:
    """A table built by ``build_grid``: its arrays and ``stack`` (r, e, u, field), or None
    if the file is missing (shared with ``opening_table``)."""
    if not path.exists():
        return None
    with np.load(path) as data:
        out = {k: data[k] for k in data.files}
    out["stack"] = np.stack([out[name] for name in fields], axis=-1)
    return out


def _weights(x: float, grid: np.ndarray, shift: int = 0) -> tuple[int, np.ndarray] | None:
    """First index and cubic Lagrange weights of the 4-node stencil around x (uniform grid).

    ``shift`` moves the stencil by that many nodes (x stays inside it: an error check).
    """
    h = grid[1] - grid[0]
    pos = (x - grid[0]) / h
    if pos < -1e-12 or pos > grid.size - 1 + 1e-12:
        return None
    i = min(max(int(math.floor(pos)) - 1 + shift, 0), grid.size - 4)
    t = pos - i
    w = np.array(
        [
            -(t - 1) * (t - 2) * (t - 3) / 6,
            t * (t - 2) * (t - 3) / 2,
            -t * (t - 1) * (t - 3) / 2,
            t * (t - 1) * (t - 2) / 6,
        ]
    )
    return i, w


def stencil(
    p_star: float,
    ratio: float,
    seam_ratio: float,
    data: dict[str, np.ndarray] | None = None,
    shift: tuple[int, int, int] = (0, 0, 0),
) -> tuple[float, tuple[int, int, int, np.ndarray, np.ndarray, np.ndarray] | None] | None:
    """Where (P*, r, e/W) falls on the grid: (ln P*_on, stencil), stencil None before the onset.

    The stencil is (ir, ie, iu, w_r, w_e, w_u): first indices and cubic Lagrange weights
    on the three axes. None when the table cannot answer (module docstring). ``data``:
    the axes and ``log_onset`` of another table on the same kind of grid (default: this
    one, whose onset comes from the free model, :func:`_log_onset`).
    ``shift``: stencils moved by that many nodes along (r, e, u) (:func:`_weights`).
    """
    own = data is None
    data = _data() if own else data
    if data is None or p_star <= 0:
        return None
    wr = _weights(math.log(ratio), data["log_r"], shift[0])
    we = _weights(math.sqrt(max(seam_ratio, 0.0)), data["sqrt_seam"], shift[1])
    if wr is None or we is None:
        return None
    (ir, w_r), (ie, w_e) = wr, we
    onset_block = data["log_onset"][ir : ir + 4, ie : ie + 4]
    if not np.all(np.isfinite(onset_block)) or np.ptp(onset_block) > ONSET_SPREAD:
        return None  # no contact at some node, or the onset rises steeply (region edge)
    # this table: the onset of the free model (:func:`_log_onset`); another table on the
    # same grid (the opening table, whose branch it follows): its own interpolated onset
    log_on = _log_onset(float(ratio), float(seam_ratio)) if own else float(w_r @ onset_block @ w_e)
    if log_on is None:  # the free model finds no contact below P* = 1e4: region edge
        return None
    span = math.log(P_TOP) - log_on
    t = math.log(p_star) - log_on
    if t <= 0.0:
        return log_on, None
    if t > span:
        return None
    wu = _weights(math.sqrt(t / span), data["u"], shift[2])
    if wu is None:
        return None
    iu, w_u = wu
    return log_on, (ir, ie, iu, w_r, w_e, w_u)


@lru_cache(maxsize=256)
def _log_onset(ratio: float, seam_ratio: float) -> float | None:
    """ln P*_on of :func:`.contact.contact_onset` (the free table's margin root), cached.

    Five times closer to the discrete onset than interpolating ``log_onset`` across the
    stencil (max 3e-5 against 1.4e-4 in ln P*, 29 random (r, e/W)); since phi changes
    along the branch, an onset off by d ln P* shifts every answer by about
    (d phi / d ln P*) d ln P* (bench/RESULTS.md, issue 20).
    """
    from tubenet_cli.physics.contact.onset import contact_onset

    onset = contact_onset(ratio, seam_ratio)
    return None if onset is None else math.log(onset.p_star)


def interpolate(stack: np.ndarray, where: tuple) -> np.ndarray:
    """Tricubic interpolation of ``stack`` (r, e, u, field) on the stencil ``where``."""
    ir, ie, iu, w_r, w_e, w_u = where
    block = stack[ir : ir + 4, ie : ie + 4, iu : iu + 4]
    return np.einsum("i,j,k,ijkf->f", w_r, w_e, w_u, block)


def query(p_star: float, ratio: float, seam_ratio: float) -> dict[str, float] | None:
    """Interpolated contact branch at (P*, r, e/W); None when the table cannot answer.

    Returns the fields of :data:`FIELDS` (``stiffness`` instead of ``log_stiffness``)
    and ``onset_p_star``; before the onset only ``{"onset_p_star": ...}`` (free section).
    """
    found = stencil(p_star, ratio, seam_ratio)
    if found is None:
        return None
    log_on, where = found
    if where is None:
        return {"onset_p_star": math.exp(log_on)}
    data = _data()
    assert data is not None
    vals = interpolate(data["stack"], where)
    if not np.all(np.isfinite(vals)):  # a NaN node in the stencil: not tabulated here
        return None
    out = dict(zip(FIELDS, vals.tolist(), strict=True))
    out["onset_p_star"] = math.exp(log_on)
    out["stiffness"] = math.exp(out.pop("log_stiffness"))
    return out


def _row(lr: float) -> tuple[np.ndarray, np.ndarray]:
    """One ln r row of the grid: (log_onset (e,), values (field, e, u)); NaN where left out."""
    from tubenet_cli.physics.contact.curve import _onset, contact_curve
    from tubenet_cli.physics.errors import SolverError

    ratio = float(np.exp(lr))
    seam = np.linspace(0.0, math.sqrt(_E_MAX), _E_NODES) ** 2
    u = np.linspace(0.0, 1.0, _U_NODES)
    values = np.full((len(FIELDS), seam.size, u.size), np.nan)
    log_onset = np.full(seam.size, np.nan)
    for j, e in enumerate(seam):
        state = _onset(ratio, float(e), 1.0)
        if state is None or state.p_star >= P_TOP:
            continue
        log_on = math.log(state.p_star)
        span = math.log(P_TOP) - log_on
        try:
            curve = contact_curve(state.p_star * np.exp(span * u[1:] ** 2), ratio, float(e),
                                  opening=False)  # fmt: skip
        except SolverError as exc:
            print(f"r = {ratio:g}, e/W = {e:g}: left out ({exc})", file=sys.stderr)
            continue
        if not all(c.in_contact for c in curve):
            continue
        log_onset[j] = log_on
        rows = [(state.phi, 2 * float(state.sol.states[0][4, -1]),
                 float(state.sol.states[1][5, 0] - state.sol.states[0][5, 0]), 0.0, 0.0,
                 -math.log(state.sol.dz_dtorque[state.system.offsets[1] - 6]))]  # fmt: skip
        rows += [(c.phi, c.w_eff, c.h_eff, c.contact_length, c.contact_force,
                  math.log(c.stiffness)) for c in curve]  # fmt: skip
        values[:, j, :] = np.array(rows).T
    return log_onset, values


def grid() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The axes (ln r, sqrt(e/W), u) of the table (module docstring)."""
    r_hi = math.log10(1000.0)
    n_r = int(round((r_hi - math.log10(2.0)) * _R_PER_DECADE)) + 1
    log_r = np.linspace(math.log(2.0), math.log(1000.0), n_r)
    sqrt_seam = np.linspace(0.0, math.sqrt(_E_MAX), _E_NODES)
    u = np.linspace(0.0, 1.0, _U_NODES)
    return log_r, sqrt_seam, u


def build(path: Path | None = None, *, verbose: bool = True, jobs: int = 1) -> Path:
    """Solve the contact branch on the whole grid by continuation and write the table.

    ``jobs`` > 1 solves the ln r rows in that many worker processes.
    """
    path = build_grid(_row, grid(), FIELDS, table_path() if path is None else path, verbose, jobs)
    _data.cache_clear()
    return path


def build_grid(row, axes: tuple, fields: tuple, path: Path, verbose: bool, jobs: int) -> Path:
    """Solve ``row(ln r)`` -> (ln onset (e), values (field, e, u)) for every ln r of
    ``axes`` = (ln r, sqrt(e/W), u), in ``jobs`` processes, and save the ``.npz`` table.

    Shared by this table and ``opening_table``.
    """
    log_r, sqrt_seam, u = axes
    start = time.process_time()
    if jobs > 1:
        from multiprocessing import Pool

        with Pool(jobs) as pool:
            rows = pool.map(row, [float(x) for x in log_r], chunksize=1)
    else:
        rows = []
        for lr in log_r:
            rows.append(row(float(lr)))
            if verbose:
                print(f"r = {math.exp(lr):8.3f}  ({time.process_time() - start:6.1f} s CPU)",
                      file=sys.stderr)  # fmt: skip
    log_onset = np.stack([r[0] for r in rows])
    stacked = np.stack([r[1] for r in rows], axis=1)  # (field, r, e, u)
    values = {name: stacked[k] for k, name in enumerate(fields)}
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, log_r=log_r, sqrt_seam=sqrt_seam, u=u, log_onset=log_onset, **values)  # type: ignore[arg-type]
    return path


def build_main(prog: str, what: str, build_table, argv: list[str] | None) -> int:
    """``python -m <prog> build [--output F] [--jobs N]``: rebuild a shipped table."""
    parser = argparse.ArgumentParser(prog=f"python -m {prog}")
    parser.add_argument("command", choices=["build"], help=f"build: regenerate the {what}")
    parser.add_argument("--output", type=Path, default=None, help="write here instead")
    parser.add_argument("--jobs", type=int, default=1, help="worker processes (ln r rows)")
    args = parser.parse_args(argv)
    print(build_table(args.output, jobs=args.jobs))
    return 0


def main(argv: list[str] | None = None) -> int:
    return build_main("tubenet_cli.physics.tables.contact_table", "contact table", build, argv)


if __name__ == "__main__":
    raise SystemExit(main())

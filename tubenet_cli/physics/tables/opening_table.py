"""Table of the opening branch (identical neighbours): build it, and answer queries from it.

The opening torque M*_open (< 0, B+/W per unit length) and the junction angle
phi_open (rad) at which the contact opens (:mod:`.contact_opening`, Supp. F
with contact), on the grid of the contact-branch table (:mod:`.contact_table`:
ln r, sqrt(e/W), u along the branch from the same onsets) but twice as fine
in sqrt(e/W) (31 nodes), interpolated by the same tricubic stencil. The opening angle at P* is phi - phi_open, phi the
junction angle with contact at M* = 0 from the contact table.

A stencil that the contact table refuses, or that touches a node left out
here (NaN: the branch was not followed there), is outside this table too (the
caller solves directly); so is a point where the estimated error of phi_open
(moving the stencil by one node along each axis) exceeds :data:`PHI_TOL`. Accuracy against direct solves at off-grid points:
bench/RESULTS.md ("Issue 12", perfcontact), measured by
``bench/contact_bench.py --opening``.

Regenerate with ``python -m tubenet_cli.physics.tables.opening_table build [--jobs 2]``
(``make opening-table``: about 14 min of CPU), after the contact table.
"""

from __future__ import annotations

import math
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

from tubenet_cli.physics.tables import contact_table

__all__ = ["OPENING_FIELDS", "query", "build", "table_path"]

OPENING_FIELDS = ("opening_torque", "phi_open")
# phi_open varies faster in e/W than phi near e = 0 at high P* (like sqrt(e + e0), e0 of
# order the boundary layer): on the contact table's 16 sqrt(e) nodes it was off by up
# to 2e-5 rad between nodes; the grid here has twice as many
_SEAM_REFINE = 2
# largest estimated error of phi_open (rad, :func:`_error`) answered from the table; beyond
# it (small e/W at high P*, near the onset where the onset rises steeply) the caller
# solves the opening branch directly
PHI_TOL = 1e-6


def table_path() -> Path:
    """Location of ``opening_table.npz`` inside the package."""
    return Path(str(resources.files("tubenet_cli.physics.tables") / "data" / "opening_table.npz"))


@lru_cache(maxsize=1)
def _data() -> dict[str, np.ndarray] | None:
    return contact_table.read_table(table_path(), OPENING_FIELDS)


def query(p_star: float, ratio: float, seam_ratio: float) -> dict[str, float] | None:
    """``opening_torque`` (M*_open) and ``phi_open`` at (P*, r, e/W) past the onset, or None.

    None also where the contact table cannot answer (same policy, so the opening angle
    phi - phi_open always has both terms from the tables).
    """
    data = _data()
    if data is None or contact_table.query(p_star, ratio, seam_ratio) is None:
        return None
    found = contact_table.stencil(p_star, ratio, seam_ratio, data)
    if found is None or found[1] is None:
        return None
    vals = contact_table.interpolate(data["stack"], found[1])
    if not np.all(np.isfinite(vals)) or _error(p_star, ratio, seam_ratio, data, vals) > PHI_TOL:
        return None
    return dict(zip(OPENING_FIELDS, vals.tolist(), strict=True))


def _error(p_star: float, ratio: float, seam_ratio: float, data: dict, vals: np.ndarray) -> float:
    """Error estimate of phi_open (rad): largest change when the stencil moves by one node.

    Along each axis the stencils one node to either side (the point still inside them)
    give other cubic interpolants; their difference from the centred one is of the
    order of its error (the fourth difference of the data there), including that of
    the interpolated onset, which sets the u coordinate. NaN-free: inf if one is NaN.
    """
    worst = 0.0
    for axis in range(3):
        for step in (-1, 1):
            shift = tuple(step if k == axis else 0 for k in range(3))
            found = contact_table.stencil(p_star, ratio, seam_ratio, data, shift)  # type: ignore[arg-type]
            if found is None or found[1] is None:
                continue
            other = contact_table.interpolate(data["stack"], found[1])[1]
            worst = max(worst, abs(other - vals[1]) if math.isfinite(other) else math.inf)
    return worst


def grid() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Axes (ln r, sqrt(e/W), u): the contact table's, with sqrt(e/W) twice as fine."""
    log_r, sqrt_seam, u = contact_table.grid()
    return log_r, np.linspace(0.0, sqrt_seam[-1], _SEAM_REFINE * (sqrt_seam.size - 1) + 1), u


def _row(lr: float, sqrt_seam: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """One ln r row: (log_onset (e,), values (field, e, u)); NaN where left out."""
    from tubenet_cli.physics.contact.curve import _onset
    from tubenet_cli.physics.contact.opening import opening_branch

    ratio = float(np.exp(lr))
    _, all_seams, u = grid()
    sqrt_seam = all_seams if sqrt_seam is None else sqrt_seam
    values = np.full((len(OPENING_FIELDS), sqrt_seam.size, u.size), np.nan)
    log_onset = np.full(sqrt_seam.size, np.nan)
    for j, e in enumerate(sqrt_seam**2):
        state = _onset(ratio, float(e), 1.0)
        if state is None or state.p_star >= contact_table.P_TOP:
            continue
        log_onset[j] = math.log(state.p_star)
        span = math.log(contact_table.P_TOP) - log_onset[j]
        values[:, j, 0] = (0.0, state.phi)
        for k, opened in enumerate(opening_branch(state, state.p_star * np.exp(span * u[1:] ** 2))):
            if opened is not None:
                values[:, j, k + 1] = (opened.torque, opened.phi)
    return log_onset, values


def build(path: Path | None = None, *, verbose: bool = True, jobs: int = 1) -> Path:
    """Follow the opening branch at every (r, e/W) node and write the table.

    ``jobs`` > 1 solves the ln r rows in that many worker processes.
    """
    path = table_path() if path is None else path
    path = contact_table.build_grid(_row, grid(), OPENING_FIELDS, path, verbose, jobs)
    _data.cache_clear()
    return path


def main(argv: list[str] | None = None) -> int:
    return contact_table.build_main(
        "tubenet_cli.physics.tables.opening_table", "opening table", build, argv
    )


if __name__ == "__main__":
    raise SystemExit(main())

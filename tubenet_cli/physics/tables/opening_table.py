"""Table of the opening branch (identical neighbours): queries of the shipped table.

The opening torque M*_open (< 0, B+/W per unit length) and the junction angle
phi_open (rad) at which the contact opens (:mod:`tubenet_cli.physics.contact.opening`, Supp. F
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

Built offline by ``tools/build_tables.py opening [--jobs 2]`` (``make opening-table``:
about 14 min of CPU), after the contact table.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path

import numpy as np

from tubenet_cli.physics.tables import contact_table

__all__ = ["OPENING_FIELDS", "query", "query_many", "table_path"]

OPENING_FIELDS = ("opening_torque", "phi_open")
# largest estimated error of phi_open (rad, :func:`_error`) answered from the table; beyond
# it (small e/W at high P*, near the onset where the onset rises steeply) the caller
# solves the opening branch directly
PHI_TOL = 1e-6


def table_path() -> Path:
    """Location of ``opening_table.npz`` inside the package."""
    return Path(__file__).parent / "data" / "opening_table.npz"


@lru_cache(maxsize=1)
def _data() -> dict[str, np.ndarray] | None:
    return contact_table.read_table(table_path(), OPENING_FIELDS)


def query(
    p_star: float, ratio: float, seam_ratio: float, onset: contact_table.Onset
) -> dict[str, float] | None:
    """``opening_torque`` (M*_open) and ``phi_open`` at (P*, r, e/W) past the onset, or None.

    None also where the contact table cannot answer (same policy, so the opening angle
    phi - phi_open always has both terms from the tables); ``onset`` as for
    :func:`.contact_table.query`.
    """
    data = _data()
    if data is None or contact_table.query(p_star, ratio, seam_ratio, onset) is None:
        return None
    found = contact_table.stencil(p_star, ratio, seam_ratio, None, data)
    if found is None or found[1] is None:
        return None
    vals = contact_table.interpolate(data["stack"], found[1])
    if not np.all(np.isfinite(vals)) or _error(p_star, ratio, seam_ratio, data, vals) > PHI_TOL:
        return None
    return dict(zip(OPENING_FIELDS, vals.tolist(), strict=True))


def _error(
    p_star: float, ratio: float, seam_ratio: float, data: dict[str, np.ndarray], vals: np.ndarray
) -> float:
    """Error estimate of phi_open (rad): largest change when the stencil moves by one node.

    Along each axis the stencils one node to either side (the point still inside them)
    give other cubic interpolants; their difference from the centred one is of the
    order of its error (the fourth difference of the data there), including that of
    the interpolated onset, which sets the u coordinate. NaN-free: inf if one is NaN.
    """
    worst = 0.0
    for axis in range(3):
        for step in (-1, 1):
            shift = (step * (axis == 0), step * (axis == 1), step * (axis == 2))
            found = contact_table.stencil(p_star, ratio, seam_ratio, None, data, shift)
            if found is None or found[1] is None:
                continue
            other = contact_table.interpolate(data["stack"], found[1])[1]
            worst = max(worst, abs(other - vals[1]) if math.isfinite(other) else math.inf)
    return worst


def query_many(
    p_stars: Sequence[float], ratio: float, seam_ratio: float, onset: contact_table.Onset
) -> list[dict[str, float] | None]:
    """:func:`query` at every P* of one (r, e/W), as arrays (issue 24): the same answers,
    to the bit, a list of them (the error estimate of :func:`_error` for all at once)."""
    count = len(p_stars)
    data = _data()
    out: list[dict[str, float] | None] = [None] * count
    if data is None or count == 0:
        return out
    branch = contact_table.query_many(p_stars, ratio, seam_ratio, onset)
    logs = contact_table.log_stars(p_stars)
    found = contact_table.stencils(p_stars, ratio, seam_ratio, None, data, logs=logs)
    on = np.flatnonzero(found.state == 1)
    if on.size == 0:
        return out
    vals = contact_table.interpolate_many(data["stack"], found)
    worst = np.zeros(on.size)
    for axis in range(3):
        for step in (-1, 1):
            shift = (step * (axis == 0), step * (axis == 1), step * (axis == 2))
            moved = contact_table.stencils(p_stars, ratio, seam_ratio, None, data, shift, logs)
            there = moved.state[on] == 1  # the points of ``on`` the moved stencil answers
            if not there.any():
                continue
            other = np.full(on.size, np.nan)
            other[there] = contact_table.interpolate_many(data["stack"], moved)[
                np.cumsum(moved.state == 1)[on[there]] - 1, 1
            ]
            change = np.where(np.isfinite(other), np.abs(other - vals[:, 1]), np.inf)
            worst = np.where(there, np.maximum(worst, change), worst)
    finite = np.all(np.isfinite(vals), axis=1)
    good = (finite & (worst <= PHI_TOL)).tolist()
    for q, row, ok in zip(on.tolist(), vals.tolist(), good, strict=True):
        if ok and branch[q] is not None:
            out[q] = dict(zip(OPENING_FIELDS, row, strict=True))
    return out

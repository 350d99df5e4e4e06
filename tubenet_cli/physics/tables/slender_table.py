"""Slenderness limit from the rod model's own curvature (Supp. D, decided in docs/model.md).

Supp. D: rod theory holds while the smallest radius of curvature of each
sheet stays at least 10 of its thicknesses (the text's "ratio of 10"). The
closed form :func:`tubenet_cli.physics.derived.slender_pressure` estimates the
radius from the boundary layer, R ~ l/2 with l = sqrt(pi B/(P W)): right in the
string regime, but far too pessimistic in the rod regime (l > W), where the
curvature is set by W and not by l. Here the radius is the model's: a small
shipped table holds min over each rod of 1/|kappa*| (units of W) on a grid of
(ln P*, ln r), and the limit is the pressure where

    min( W R+*(P*, r) / t+ ,  W R-*(P*, r) / t- ) = 10,   P* = P W^3 / B+.

Table: ``data/slender_table.npz`` (57 x 19 nodes, P* in [1e-3, 1e4], r in
[1, 1000]); built offline by ``tools/build_tables.py slenderness`` (``make table``,
about 10 s). Beyond P* = 1e4 the string-regime closed form takes over.
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import numpy as np

from tubenet_cli.physics.derived import SLENDER_RADIUS_RATIO, slender_pressure

__all__ = [
    "junction_radii",
    "model_face_limit",
    "model_slender_limit",
    "model_slender_pressure",
    "slender_table_path",
]


def slender_table_path() -> Path:
    """Location of ``slender_table.npz`` inside the package."""
    return Path(__file__).parent / "data" / "slender_table.npz"


@lru_cache(maxsize=1)
def _table() -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    data = np.load(slender_table_path())
    return data["log_p"], data["log_r"], data["log_radius_plus"], data["log_radius_minus"]


def _interp(log_p: float, log_r: float, grid: np.ndarray, lp: np.ndarray, lr: np.ndarray) -> float:
    """Bilinear interpolation of ``grid`` (P* rows, r columns), clamped to the grid."""
    x = float(np.clip(log_p, lp[0], lp[-1]))
    y = float(np.clip(log_r, lr[0], lr[-1]))
    i = min(int(np.searchsorted(lp, x, side="right")) - 1, len(lp) - 2)
    j = min(int(np.searchsorted(lr, y, side="right")) - 1, len(lr) - 2)
    u = (x - lp[i]) / (lp[i + 1] - lp[i])
    v = (y - lr[j]) / (lr[j + 1] - lr[j])
    return float(
        (1 - u) * (1 - v) * grid[i, j]
        + u * (1 - v) * grid[i + 1, j]
        + (1 - u) * v * grid[i, j + 1]
        + u * v * grid[i + 1, j + 1]
    )


def junction_radii(p_star: float, ratio: float) -> tuple[float, float]:
    """Smallest radius of curvature of the stiff and soft rod, in units of W.

    From the shipped table (interpolated in ln P*, ln r; P* and r clamped to
    [1e-3, 1e4] x [1, 1000]).
    """
    lp, lr, rp, rm = _table()
    a, b = math.log(p_star), math.log(ratio)
    return math.exp(_interp(a, b, rp, lp, lr)), math.exp(_interp(a, b, rm, lp, lr))


def _first_crossing(log_p: np.ndarray, values: np.ndarray, target: float) -> float | None:
    """First ln P* where the piecewise-linear ``values`` falls to ``target`` (None: never)."""
    below = np.nonzero(values <= target)[0]
    if below.size == 0:
        return None
    k = int(below[0])
    if k == 0:
        return float(log_p[0])
    a, b = values[k - 1], values[k]
    return float(log_p[k - 1] + (a - target) / (a - b) * (log_p[k] - log_p[k - 1]))


@lru_cache(maxsize=8192)
def model_face_limit(
    b_plus: float, b_minus: float, thickness: float | None, width: float, sheet: str
) -> float:
    """Pressure, Pa, at which one sheet's smallest radius falls to 10 of its thicknesses.

    Args:
        b_plus, b_minus: bending stiffness per unit width of the tube's stiff/soft face, N*m.
        thickness: that sheet's thickness, m (``None``: unknown, returns inf).
        width: unswollen tube width W, m.
        sheet: ``"stiff"`` (the B+ face) or ``"soft"`` (the B- face).

    The table is linear in ln P* between nodes at fixed r, so the crossing is
    found exactly on the interpolant. Below P* = 1e-3 the result is that P*'s
    pressure; above P* = 1e4 the string-regime closed form (R ~ l/2) is used.
    """
    if thickness is None:
        return math.inf
    if sheet not in ("stiff", "soft"):
        raise ValueError(f"sheet must be 'stiff' or 'soft', not {sheet!r}")
    lp, lr, rp, rm = _table()
    y = float(np.clip(math.log(b_plus / b_minus), lr[0], lr[-1]))
    j = min(int(np.searchsorted(lr, y, side="right")) - 1, len(lr) - 2)
    v = (y - lr[j]) / (lr[j + 1] - lr[j])
    grid = rp if sheet == "stiff" else rm
    target = math.log(SLENDER_RADIUS_RATIO * thickness / width)
    crossing = _first_crossing(lp, (1 - v) * grid[:, j] + v * grid[:, j + 1], target)
    to_pressure = b_plus / width**3
    if crossing is not None:
        return float(math.exp(crossing) * to_pressure)
    # still slender at P* = 1e4: the string regime, where R ~ l/2 (closed form)
    b = b_plus if sheet == "stiff" else b_minus
    closed = slender_pressure(b, b, thickness, thickness, width)
    return max(closed, float(math.exp(lp[-1]) * to_pressure))


def model_slender_limit(
    b_plus: float, b_minus: float, t_plus: float | None, t_minus: float | None, width: float
) -> tuple[float, str]:
    """(pressure, sheet): the slenderness limit of a tube, Pa, and which sheet reaches it first.

    ``sheet`` is ``"soft"`` or ``"stiff"`` (``""`` with an unknown thickness,
    pressure inf). See :func:`model_face_limit`.
    """
    if t_plus is None or t_minus is None:
        return math.inf, ""
    stiff = model_face_limit(b_plus, b_minus, t_plus, width, "stiff")
    soft = model_face_limit(b_plus, b_minus, t_minus, width, "soft")
    return (stiff, "stiff") if stiff < soft else (soft, "soft")


def model_slender_pressure(
    b_plus: float, b_minus: float, t_plus: float | None, t_minus: float | None, width: float
) -> float:
    """Lowest pressure at which a sheet's radius of curvature falls to 10 thicknesses, Pa.

    See :func:`model_slender_limit` (inf when a thickness is unknown).
    """
    return model_slender_limit(b_plus, b_minus, t_plus, t_minus, width)[0]

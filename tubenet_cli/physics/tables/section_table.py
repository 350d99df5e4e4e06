"""The shipped cross-section table: (P*, r) queries of it.

Grid: ln P* in [ln 1e-3, ln 1e4] (25 nodes per decade) x ln r in [0, ln 1000]
(16 nodes per decade), each column one continuation (:mod:`.continuation`) on
a mesh refined twice over the default. Stored: phi, w_eff, h_eff, ln K_eff*,
contact_margin. Queries use bicubic interpolating splines in (ln P*, ln r),
the same splines as ``scipy.interpolate.RectBivariateSpline`` (kx = ky = 3,
s = 0) evaluated in numpy by :mod:`.bspline` (no scipy import at start-up):
:func:`query` for one point, :func:`query_arrays` for arrays of points (about
1 us per point). ``tests/physics/test_table.py`` checks off-grid points against
direct solves (|dphi| <= 1e-5 rad) and the evaluation against scipy.

Built offline by ``tools/build_tables.py section`` (``make table``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path

import numpy as np

from tubenet_cli.physics.tables.bspline import BicubicSpline

__all__ = [
    "TABLE_P_RANGE",
    "TABLE_R_RANGE",
    "FIELDS",
    "in_table",
    "in_table_arrays",
    "query",
    "query_many",
    "query_arrays",
    "table_path",
]

TABLE_P_RANGE = (1e-3, 1e4)
TABLE_R_RANGE = (1.0, 1000.0)
FIELDS = ("phi", "w_eff", "h_eff", "log_stiffness", "contact_margin")


def table_path() -> Path:
    """Location of ``section_table.npz`` inside the package."""
    return Path(__file__).parent / "data" / "section_table.npz"


def in_table(p_star: float, ratio: float) -> bool:
    """True when (P*, r) lies inside the tabulated range."""
    lo, hi = TABLE_P_RANGE
    return lo <= p_star <= hi and TABLE_R_RANGE[0] <= ratio <= TABLE_R_RANGE[1]


def in_table_arrays(p_star: np.ndarray, ratio: np.ndarray) -> np.ndarray:
    """:func:`in_table` element-wise on arrays (broadcast), a boolean array."""
    p, r = np.asarray(p_star, dtype=float), np.asarray(ratio, dtype=float)
    return (
        (p >= TABLE_P_RANGE[0])
        & (p <= TABLE_P_RANGE[1])
        & (r >= TABLE_R_RANGE[0])
        & (r <= TABLE_R_RANGE[1])
    )


@lru_cache(maxsize=1)
def _spline() -> BicubicSpline:
    path = table_path()
    if not path.exists():
        raise FileNotFoundError(
            f"{path} is missing: run `make table` (tools/build_tables.py section)"
        )
    data = np.load(path)
    values = np.stack([data[name] for name in FIELDS])
    return BicubicSpline.interpolate(data["log_p"], data["log_r"], values)


def query(p_star: float, ratio: float) -> dict[str, float]:
    """Interpolated fields at (P*, r); the caller checks :func:`in_table` first."""
    v = _spline().at(math.log(p_star), math.log(ratio)).tolist()
    out = dict(zip(FIELDS, v, strict=True))
    out["stiffness"] = math.exp(out.pop("log_stiffness"))
    return out


def query_many(p_stars: Sequence[float], ratio: float) -> list[dict[str, float]]:
    """:func:`query` at every P* of one r (the caller checks :func:`in_table` of each):
    the same answers, to the bit, in one batched call (issue 24)."""
    if not p_stars:
        return []
    x = np.array([math.log(p) for p in p_stars])
    rows = _spline().at_many(x, np.full(x.size, math.log(ratio))).tolist()
    out = []
    for row in rows:
        answer = dict(zip(FIELDS, row, strict=True))
        answer["stiffness"] = math.exp(answer.pop("log_stiffness"))
        out.append(answer)
    return out


def query_arrays(p_star: np.ndarray, ratio: np.ndarray | float) -> dict[str, np.ndarray]:
    """:func:`query` on arrays: P* and r broadcast together; each field an array of that shape.

    The caller checks :func:`in_table_arrays` first (outside, the spline extrapolates).
    """
    p, r = np.broadcast_arrays(np.asarray(p_star, dtype=float), np.asarray(ratio, dtype=float))
    v = _spline()(np.log(p).ravel(), np.log(r).ravel()).reshape((len(FIELDS), *p.shape))
    out = {name: v[k] for k, name in enumerate(FIELDS)}
    out["stiffness"] = np.exp(out.pop("log_stiffness"))
    return out

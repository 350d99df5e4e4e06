"""The shipped cross-section table: build it, and answer (P*, r) queries from it.

Grid: ln P* in [ln 1e-3, ln 1e4] (25 nodes per decade) x ln r in [0, ln 1000]
(16 nodes per decade), each column one continuation (:mod:`.continuation`) on
a mesh refined twice over the default. Stored: phi, w_eff, h_eff, ln K_eff*,
contact_margin. Queries use bicubic splines in (ln P*, ln r)
(``scipy.interpolate.RectBivariateSpline``); ``tests/physics/test_table.py``
checks off-grid points against direct solves (|dphi| <= 1e-5 rad).

Regenerate with ``python -m tubenet_cli.physics.table build`` (``make table``).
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
from scipy.interpolate import RectBivariateSpline

__all__ = ["TABLE_P_RANGE", "TABLE_R_RANGE", "in_table", "query", "build", "table_path"]

TABLE_P_RANGE = (1e-3, 1e4)
TABLE_R_RANGE = (1.0, 1000.0)
FIELDS = ("phi", "w_eff", "h_eff", "log_stiffness", "contact_margin")
_P_PER_DECADE, _R_PER_DECADE, _REFINE = 25, 16, 2.0


def table_path() -> Path:
    """Location of ``section_table.npz`` inside the package."""
    return Path(str(resources.files("tubenet_cli.physics") / "data" / "section_table.npz"))


def in_table(p_star: float, ratio: float) -> bool:
    """True when (P*, r) lies inside the tabulated range."""
    lo, hi = TABLE_P_RANGE
    return lo <= p_star <= hi and TABLE_R_RANGE[0] <= ratio <= TABLE_R_RANGE[1]


@lru_cache(maxsize=1)
def _splines() -> dict[str, RectBivariateSpline]:
    path = table_path()
    if not path.exists():
        raise FileNotFoundError(
            f"{path} is missing: run `python -m tubenet_cli.physics.table build`"
        )
    data = np.load(path)
    lp, lr = data["log_p"], data["log_r"]
    return {name: RectBivariateSpline(lp, lr, data[name], kx=3, ky=3) for name in FIELDS}


def query(p_star: float, ratio: float) -> dict[str, float]:
    """Interpolated fields at (P*, r); the caller checks :func:`in_table` first."""
    lp, lr = math.log(p_star), math.log(ratio)
    out = {name: float(spl(lp, lr, grid=False)) for name, spl in _splines().items()}
    out["stiffness"] = math.exp(out.pop("log_stiffness"))
    return out


def build(path: Path | None = None, *, verbose: bool = True) -> Path:
    """Solve the whole grid by continuation and write the table (about a minute)."""
    from tubenet_cli.physics.continuation import continue_to
    from tubenet_cli.physics.section import from_solution

    lo, hi = (math.log10(v) for v in TABLE_P_RANGE)
    log_p = np.log(np.logspace(lo, hi, int(round((hi - lo) * _P_PER_DECADE)) + 1))
    r_hi = math.log10(TABLE_R_RANGE[1])
    log_r = np.log(np.logspace(0.0, r_hi, int(round(r_hi * _R_PER_DECADE)) + 1))
    values = {name: np.empty((log_p.size, log_r.size)) for name in FIELDS}
    start = time.perf_counter()
    for j, lr in enumerate(log_r):
        ratio = float(np.exp(lr))
        for i, sol in enumerate(continue_to(np.exp(log_p), ratio, refine=_REFINE)):
            sec = from_solution(sol, with_profile=False)
            values["phi"][i, j] = sec.phi
            values["w_eff"][i, j] = sec.w_eff
            values["h_eff"][i, j] = sec.h_eff
            values["log_stiffness"][i, j] = math.log(sec.stiffness)
            values["contact_margin"][i, j] = sec.contact_margin
        if verbose:
            print(f"r = {ratio:8.3f}  ({time.perf_counter() - start:5.1f} s)", file=sys.stderr)
    path = table_path() if path is None else path
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, log_p=log_p, log_r=log_r, **values)  # type: ignore[arg-type]
    _splines.cache_clear()
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tubenet_cli.physics.table")
    parser.add_argument("command", choices=["build"], help="build: regenerate the shipped table")
    parser.add_argument("--output", type=Path, default=None, help="write here instead")
    args = parser.parse_args(argv)
    print(build(args.output))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

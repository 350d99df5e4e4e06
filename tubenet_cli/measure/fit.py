"""Fit B+ and r = B+/B- to junction angles or network curvatures measured at several pressures.

Model: the cross-section of :mod:`tubenet_cli.physics` (shipped table), at
P* = P W^3 / B+ and r:

    phi_model = phi(P*, r)                      (junction angle, rad)
    kappa_model = 2 sin(phi) / W_eff(P*, r)     (curvature of a uniform network, 1/m)

Weighted least squares in x = (ln B+, ln r) (scipy ``least_squares``, bounds
r in [1, 1000] and P* inside the table), residuals (obs - model)/sigma. The
covariance is (J^T J)^-1 with J the Jacobian of the weighted residuals at the
optimum, times the reduced chi-square when the data give no sigma column
(then the scatter estimates sigma). 95 % intervals use Student's t with
n - 2 degrees of freedom: B+ in exp(ln B+ +- t s), likewise r and B- = B+/r.
Only pre-contact data fit this model (after contact the angle falls, Supp. E).

What the data determine: the model depends on each row through P W^3 only
(P* for phi; W_eff W scales with it for kappa), so rows at one P W^3 give
one number, and B+ and r, two unknowns, are *not determined* by them: the fit
refuses (as it does for a Jacobian of rank < 2). A parameter whose 95 %
interval spans more than a factor :data:`DETERMINED_SPAN` is reported as not
determined (``FitResult.determined``). The uncertainty written into a
material entry is the upper one-standard-uncertainty deviation of the same
log-normal interval, B (exp(t68 s) - 1) with t68 Student's 84.1 % quantile
(``uncertainty_*``): the entry and the reported interval agree, however wide.

CSV (comma separated, ``#`` lines are comments), one row per measurement,
units in the header::

    pressure_kPa,width_mm,phi_deg,phi_sigma_deg
    5,15,4.1,0.5

Columns: ``pressure_Pa|kPa|bar``; ``width_mm|m`` (or a width for all rows
given to :func:`read_fit_data`); the observable ``phi_deg|rad`` or
``curvature_1/m|1/mm`` (magnitudes: the sign, i.e. the side the network
curls to, is dropped); optional ``phi_sigma_deg|rad`` or
``curvature_sigma_1/m|1/mm``.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "FitData",
    "FitResult",
    "MissingWidth",
    "read_fit_data",
    "fit_sheets",
    "model_values",
    "DETERMINED_SPAN",
]

DETERMINED_SPAN = 10.0  # a 95 % interval wider than this factor: "not determined"
START_ROWS = 5000
"""Above this many rows the fit starts from a fit to that many evenly spaced rows."""

_PRESSURE = {"Pa": 1.0, "kPa": 1e3, "bar": 1e5}
_WIDTH = {"m": 1.0, "mm": 1e-3}
_PHI = {"rad": 1.0, "deg": math.pi / 180}
_CURVATURE = {"1/m": 1.0, "1/mm": 1e3}
_P_STAR_RANGE = (1e-3, 1e4)
_R_RANGE = (1.0, 1000.0)


@dataclass(frozen=True)
class FitData:
    """Measurements in SI: pressure Pa, width m, value rad or 1/m, sigma (or None)."""

    observable: str  # "phi" or "curvature"
    pressure: np.ndarray
    width: np.ndarray
    value: np.ndarray
    sigma: np.ndarray | None


@dataclass(frozen=True)
class FitResult:
    """Fitted sheets with standard errors and 95 % confidence intervals (SI, N*m).

    Attributes:
        b_plus, b_minus, ratio: best fit.
        sigma_b_plus, sigma_b_minus, sigma_ratio: standard errors (first order).
        ci_b_plus, ci_b_minus, ci_ratio: 95 % confidence intervals.
        covariance: 2x2 covariance of (ln B+, ln r).
        points, dof: number of measurements and n - 2.
        rms: root mean square of the (unweighted) residuals, rad or 1/m.
        chi2_reduced: weighted sum of squares / dof.
        observable: "phi" or "curvature".
        uncertainty_b_plus, uncertainty_b_minus: what an entry writes (module docstring).
        determined: per parameter ("b_plus", "b_minus", "ratio"), whether its 95 %
            interval spans at most a factor DETERMINED_SPAN.
    """

    b_plus: float
    b_minus: float
    ratio: float
    sigma_b_plus: float
    sigma_b_minus: float
    sigma_ratio: float
    ci_b_plus: tuple[float, float]
    ci_b_minus: tuple[float, float]
    ci_ratio: tuple[float, float]
    covariance: np.ndarray
    points: int
    dof: int
    rms: float
    chi2_reduced: float
    observable: str
    uncertainty_b_plus: float = math.nan
    uncertainty_b_minus: float = math.nan
    determined: dict[str, bool] = field(default_factory=dict)


class MissingWidth(ValueError):
    """Data without a width column and no width given for every row (the caller names
    how to give one)."""


def _column(header: list[str], stem: str, units: dict[str, float]) -> tuple[int, float] | None:
    for i, name in enumerate(header):
        name = name.strip()
        if name.startswith(stem + "_") and name[len(stem) + 1 :] in units:
            return i, units[name[len(stem) + 1 :]]
    return None


MAX_ROWS = 200_000
"""The most measurements one fit reads (the model is evaluated on arrays: 100 000 rows fit
in about 2 s of CPU, bench/RESULTS.md issue 24)."""


def _check_value(observable: str, value: float, width: float, where: str) -> None:
    """A junction angle within +-90 deg; a curvature within the model's largest, pi/W."""
    if observable == "phi" and not abs(value) < math.pi / 2:
        raise ValueError(
            f"{where}: phi = {math.degrees(value):.4g} deg: a junction angle lies between "
            "-90 and 90 deg"
        )
    if observable == "curvature" and value * width > 1.2 * math.pi:
        raise ValueError(
            f"{where}: curvature {value:.4g} 1/m is beyond the model's largest for this width,"
            f" pi/W = {math.pi / width:.4g} 1/m (kappa0 = 2 sin(phi)/W_eff): check the unit"
        )


def read_fit_data(text: str, source: str = "<data>", width: float | None = None) -> FitData:
    """Parse the CSV of the module docstring.

    Raises:
        ValueError: ``source:line: message`` for a missing column, a bad number...
    """
    rows = [
        (n, row)
        for n, row in enumerate(csv.reader(io.StringIO(text)), start=1)
        if row and not row[0].lstrip().startswith("#") and any(c.strip() for c in row)
    ]
    if not rows:
        raise ValueError(f"{source}: no header and no data")
    header_line, header = rows[0]
    pressure = _column(header, "pressure", _PRESSURE)
    widths = _column(header, "width", _WIDTH)
    phi = _column(header, "phi", _PHI)
    curvature = _column(header, "curvature", _CURVATURE)
    where = f"{source}:{header_line}"
    if pressure is None:
        raise ValueError(f"{where}: need a column pressure_Pa, pressure_kPa or pressure_bar")
    if widths is None and width is None:
        raise MissingWidth(f"{where}: need a column width_mm or width_m")
    if (phi is None) == (curvature is None):
        raise ValueError(f"{where}: need one of phi_deg/phi_rad or curvature_1/m/curvature_1/mm")
    observable = "phi" if phi is not None else "curvature"
    value = phi if phi is not None else curvature
    assert value is not None
    sigma = _column(header, f"{observable}_sigma", _PHI if phi is not None else _CURVATURE)
    table: dict[str, list[float]] = {"p": [], "w": [], "v": [], "s": []}
    for line, row in rows[1:]:
        try:
            p = float(row[pressure[0]]) * pressure[1]
            w = float(row[widths[0]]) * widths[1] if widths is not None else float(width)  # type: ignore[arg-type]
            v = float(row[value[0]]) * value[1]
            v = abs(v) if observable == "curvature" else v
            s = float(row[sigma[0]]) * sigma[1] if sigma is not None else 1.0
        except (ValueError, IndexError):
            raise ValueError(f"{source}:{line}: expected {len(header)} numbers") from None
        if not (p > 0 and w > 0 and s > 0 and math.isfinite(v)):
            raise ValueError(f"{source}:{line}: pressure, width and sigma must be positive")
        if not all(math.isfinite(x) for x in (p, w, s)):
            raise ValueError(f"{source}:{line}: pressure, width and sigma must be finite")
        _check_value(observable, v, w, f"{source}:{line}")
        if len(table["p"]) >= MAX_ROWS:
            raise ValueError(
                f"{source}:{line}: more than {MAX_ROWS} measurements; fit at most {MAX_ROWS} "
                "(about 4 s of CPU); average repeated measurements first"
            )
        for key, x in zip("pwvs", (p, w, v, s), strict=True):
            table[key].append(x)
    if len(table["p"]) < 3:
        raise ValueError(f"{source}: need at least 3 measurements to fit 2 parameters")
    return FitData(
        observable,
        np.array(table["p"]),
        np.array(table["w"]),
        np.array(table["v"]),
        np.array(table["s"]) if sigma is not None else None,
    )


def model_values(
    observable: str, pressure: np.ndarray, width: np.ndarray, b_plus: float, ratio: float
) -> np.ndarray:
    """phi (rad) or kappa0 (1/m) of the cross-section model at each (P, W).

    One vectorised table query for the points inside the shipped table (about 1 us a
    point); the others solved one by one (:func:`tubenet_cli.physics.cross_section`).
    """
    from tubenet_cli.physics import cross_section
    from tubenet_cli.physics.tables import section_table as table

    p_star = np.asarray(pressure, dtype=float) * np.asarray(width, dtype=float) ** 3 / b_plus
    phi, w_eff = np.empty(p_star.size), np.empty(p_star.size)
    inside = table.in_table_arrays(p_star, np.asarray(ratio))
    if np.any(inside):
        v = table.query_arrays(p_star[inside], ratio)
        phi[inside], w_eff[inside] = v["phi"], v["w_eff"]
    for i in np.nonzero(~inside)[0].tolist():
        sec = cross_section(float(p_star[i]), ratio)
        phi[i], w_eff[i] = sec.phi, sec.w_eff
    return phi if observable == "phi" else 2 * np.sin(phi) / (w_eff * width)


def fit_sheets(data: FitData) -> FitResult:
    """Least-squares B+ and r with confidence intervals (module docstring).

    Raises:
        ValueError: the data do not constrain both parameters (singular Jacobian).
    """
    from scipy.optimize import least_squares
    from scipy.stats import t as student_t

    pw3 = data.pressure * data.width**3
    conditions = len(np.unique(np.round(np.log(pw3), 9)))
    if conditions < 2:
        raise ValueError(
            f"B+ and B+/B- are not determined: all {len(pw3)} rows are at one P*W^3, where "
            "the model fixes one combination of the two; measure at two or more pressures"
        )
    lo_b = math.log(float(pw3.max()) / _P_STAR_RANGE[1]) + 1e-9
    hi_b = math.log(float(pw3.min()) / _P_STAR_RANGE[0]) - 1e-9
    if lo_b >= hi_b:
        raise ValueError("the pressures span more than the model's P* range (1e-3 to 1e4)")
    weights = 1.0 / data.sigma if data.sigma is not None else np.ones(len(data.value))

    def residuals_of(rows: np.ndarray | slice):
        def residuals(x: np.ndarray) -> np.ndarray:
            model = model_values(
                data.observable,
                data.pressure[rows],
                data.width[rows],
                math.exp(x[0]),
                math.exp(x[1]),
            )
            return (data.value[rows] - model) * weights[rows]

        return residuals

    lo = np.array([lo_b, 0.0])
    hi = np.array([hi_b, math.log(_R_RANGE[1])])
    starts = [
        np.array([b, lr])
        for b in np.linspace(lo_b, hi_b, 9)[1:-1]
        for lr in np.log([1.5, 4.0, 15.0, 60.0, 300.0])
    ]
    every: slice = slice(None)
    residuals = residuals_of(every)
    if len(data.value) > START_ROWS:  # start from a fit to evenly spaced rows (issue 24)
        sample = residuals_of(np.linspace(0, len(data.value) - 1, START_ROWS).astype(int))
        start = min(starts, key=lambda x: float(np.sum(sample(x) ** 2)))
        start = least_squares(sample, start, bounds=(lo, hi), jac="3-point", x_scale=1.0).x
    else:
        start = min(starts, key=lambda x: float(np.sum(residuals(x) ** 2)))
    result = least_squares(residuals, start, bounds=(lo, hi), jac="3-point", x_scale=1.0)
    jac = result.jac
    singular = np.linalg.svd(jac, compute_uv=False)
    if not singular[-1] > 1e-8 * singular[0]:
        raise ValueError(
            "B+ and B+/B- are not determined: the data fix one combination of the two "
            "(rank-1 Jacobian); measure over a wider range of pressures"
        )
    n, dof = len(data.value), len(data.value) - 2
    chi2 = float(np.sum(result.fun**2))
    try:
        cov = np.linalg.inv(jac.T @ jac)
    except np.linalg.LinAlgError:
        raise ValueError("the data do not constrain both B+ and B+/B- (singular fit)") from None
    chi2_reduced = chi2 / dof if dof > 0 else math.nan
    if data.sigma is None and dof > 0:
        cov = cov * chi2_reduced
    if not np.all(np.isfinite(cov)) or np.any(np.diag(cov) <= 0):
        raise ValueError("the data do not constrain both B+ and B+/B- (singular fit)")
    quantile = float(student_t.ppf(0.975, max(dof, 1)))
    ln_b, ln_r = float(result.x[0]), float(result.x[1])
    s_b, s_r = math.sqrt(cov[0, 0]), math.sqrt(cov[1, 1])
    s_bm = math.sqrt(max(cov[0, 0] + cov[1, 1] - 2 * cov[0, 1], 0.0))
    b_plus, ratio = math.exp(ln_b), math.exp(ln_r)
    b_minus = b_plus / ratio
    raw = result.fun / weights
    t68 = float(student_t.ppf(0.5 + 0.6826894921370859 / 2, max(dof, 1)))
    spans = {"b_plus": s_b, "b_minus": s_bm, "ratio": s_r}
    determined = {k: math.exp(2 * quantile * v) <= DETERMINED_SPAN for k, v in spans.items()}
    return FitResult(
        b_plus=b_plus,
        b_minus=b_minus,
        ratio=ratio,
        sigma_b_plus=b_plus * s_b,
        sigma_b_minus=b_minus * s_bm,
        sigma_ratio=ratio * s_r,
        ci_b_plus=(math.exp(ln_b - quantile * s_b), math.exp(ln_b + quantile * s_b)),
        ci_b_minus=(b_minus * math.exp(-quantile * s_bm), b_minus * math.exp(quantile * s_bm)),
        ci_ratio=(math.exp(ln_r - quantile * s_r), math.exp(ln_r + quantile * s_r)),
        covariance=cov,
        points=n,
        dof=dof,
        rms=float(np.sqrt(np.mean(raw**2))),
        chi2_reduced=chi2_reduced,
        observable=data.observable,
        uncertainty_b_plus=b_plus * math.expm1(t68 * s_b),
        uncertainty_b_minus=b_minus * math.expm1(t68 * s_bm),
        determined=determined,
    )

"""A cone prediction as JSON-able data, tables and CSV (units in the keys; full precision).

The contract (issue 26): ``pressures[].cone.apex_angle_deg``, ``height_mm``,
``base_radius_mm`` and ``meridian_mm`` ([R, z] pairs in mm, inner seal first).
"""

from __future__ import annotations

import csv
import io
import math

from tubenet_cli.design.radial import RadialDesign
from tubenet_cli.network.cone import ConePrediction, ConeState
from tubenet_cli.table_spec import TableSpec
from tubenet_cli.units import scaled

__all__ = ["cone_dict", "cone_tables", "cone_csv"]


def _contact_span(state: ConeState) -> list[float] | None:
    touching = state.rho[state.in_contact]
    return (
        None if touching.size == 0 else [float(touching.min()) * 1e3, float(touching.max()) * 1e3]
    )


def _cone(state: ConeState) -> dict:
    return {
        "apex_angle_deg": state.apex_deg,
        "apex_angle_range_deg": list(state.apex_range_deg),
        "uniform": state.uniform,
        "height_mm": state.height * 1e3,
        "base_radius_mm": state.base_radius * 1e3,
        "meridian_mm": [[r * 1e3, z * 1e3] for r, z in zip(state.radius, state.z, strict=True)],
        "meridian_length_mm": state.meridian_length * 1e3,
        "rho_mm": [r * 1e3 for r in state.rho.tolist()],
        "lambda": state.lam.tolist(),
        "p_star_range": [float(state.p_star.min()), float(state.p_star.max())],
        "h_eff_mm": [h * 1e3 for h in state.h_eff.tolist()],
        "contact_rho_mm": _contact_span(state),
        "steep": state.steep,
        "folds_back": state.folds_back,
    }


def cone_dict(prediction: ConePrediction, design: RadialDesign) -> dict:
    """The whole prediction as plain data (see the module docstring)."""
    net = design.radial
    return {
        "design": prediction.design,
        "layout": "radial",
        "contact_model": prediction.contact_model,
        "spokes": net.spokes,
        "spoke_angle_deg": math.degrees(net.dtheta),
        "inner_radius_mm": net.rho_in * 1e3,
        "outer_radius_mm": net.rho_out * 1e3,
        "pressures": [
            {"pressure_kpa": scaled(s.pressure, 1e-3), "cone": _cone(s)} for s in prediction.states
        ],
    }


def _g(x: float) -> str:
    return f"{x:.4g}"


def cone_tables(prediction: ConePrediction) -> list[TableSpec]:
    """One row per pressure: apex angle (and its local range), height, base radius, lambda, P*."""
    rows = []
    for s in prediction.states:
        span = _contact_span(s)
        rows.append(
            (
                _g(scaled(s.pressure, 1e-3)),
                _g(s.apex_deg)
                + ("" if s.uniform else " (secant)")
                + (" folds" if s.folds_back else ""),
                f"{_g(s.apex_range_deg[0])}..{_g(s.apex_range_deg[1])}",
                _g(s.height * 1e3),
                _g(s.base_radius * 1e3),
                f"{_g(float(s.lam.min()))}..{_g(float(s.lam.max()))}",
                f"{_g(float(s.p_star.min()))}..{_g(float(s.p_star.max()))}",
                "none" if span is None else f"{_g(span[0])}..{_g(span[1])}",
            )
        )
    headers = (
        "P\nkPa",
        "apex\ndeg",
        "local apex\ndeg",
        "height\nmm",
        "base R\nmm",
        "lambda\n",
        "P*\n",
        "contact rho\nmm",
    )
    title = f"{prediction.design}: cone (radial layout, contact model {prediction.contact_model})"
    return [TableSpec(title, headers, tuple(rows), keys=1, left=(1, 2, 5, 6, 7))]


def cone_csv(prediction: ConePrediction) -> str:
    """One row per pressure and radial grid point (mm, kPa)."""
    buffer = io.StringIO()
    out = csv.writer(buffer, lineterminator="\n")
    out.writerow(
        ["pressure_kpa", "rho_mm", "lambda", "p_star", "r_mm", "z_mm", "in_contact", "apex_deg"]
    )
    for s in prediction.states:
        for k in range(len(s.rho)):
            out.writerow(
                [
                    repr(scaled(s.pressure, 1e-3)),
                    repr(float(s.rho[k]) * 1e3),
                    repr(float(s.lam[k])),
                    repr(float(s.p_star[k])),
                    repr(float(s.radius[k]) * 1e3),
                    repr(float(s.z[k]) * 1e3),
                    bool(s.in_contact[k]),
                    repr(s.apex_deg),
                ]
            )
    return buffer.getvalue()

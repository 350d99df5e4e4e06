"""LoadResult -> JSON, CSV and table rows in the user's units (no click, no rich).

Units are carried by the keys: forces N, lengths mm, angles deg, energies mJ,
stiffness N/mm (linear) and N*m/rad per metre of seam (springs), B_eff N*m
(per unit tube length), masses g. JSON and CSV carry full float precision;
only the table rounds (to ``SIGNIFICANT`` digits). Missing values are
``null`` in JSON, empty in CSV and "-" in the table.
"""

from __future__ import annotations

import csv
import io
import json
import math

from tubenet_cli.mechanics.network_load import LoadResult, LoadRow
from tubenet_cli.notices import describe
from tubenet_cli.table_spec import TableSpec
from tubenet_cli.units import display

__all__ = [
    "SIGNIFICANT",
    "to_dict",
    "to_json",
    "to_csv",
    "table_rows",
    "load_table",
    "summary_lines",
]

SIGNIFICANT = 4


_v = display  # SI -> the output unit at full precision; None for missing or non-finite values


def _deg(x: float | None) -> float | None:
    return None if x is None else _v(math.degrees(x))


def _row(row: LoadRow) -> dict:
    return {
        "force_n": _v(row.force),
        "span_mm": _v(row.span, 1e3),
        "extension_mm": _v(row.extension, 1e3),
        "tip_mm": [_v(row.tip[0], 1e3), _v(row.tip[1], 1e3)],
        "seam_turns_deg": [_deg(t) for t in row.seam_turns],
        "opened_seams": list(row.opened_seams),
        "work_mj": _v(row.work, 1e3),
        "energy_mj": _v(row.energy, 1e3),
        "stroke_mm": _v(row.stroke, 1e3),
        "displacement_mm": _v(row.displacement, 1e3),
    }


def to_dict(result: LoadResult) -> dict:
    """The whole result as plain JSON-able data (full precision, units in the keys)."""
    return {
        "design": result.design,
        "pressure_kpa": _v(result.pressure, 1e-3),
        "case": result.case,
        "direction_deg": _deg(result.direction),
        "self_weight": result.gravity is not None,
        "gravity_deg": _deg(result.gravity),
        "flat_length_mm": _v(result.flat_length, 1e3),
        "arc_length_mm": _v(result.arc_length, 1e3),
        "rest_span_mm": _v(result.rest_span, 1e3),
        "tube_length_mm": _v(result.tube_length, 1e3),
        "mass_g": _v(result.mass, 1e3),
        "kappa0_per_m": _v(result.kappa0),
        "linear_stiffness_n_per_mm": _v(result.linear_stiffness, 1e-3),
        "b_eff_n_m": _v(result.b_eff),
        "b_eff_seams_n_m": _v(result.b_eff_seams),
        "b_eff_nm": _v(result.b_eff),  # old names (read as nanometres): this release only
        "b_eff_seams_nm": _v(result.b_eff_seams),
        "stroke_fraction": _v(result.stroke_fraction),
        "stroke_force_n": _v(result.stroke_force),
        "seams": [
            {
                "seam": s.seam,
                "rest_turn_deg": _deg(s.rest_turn),
                "k_seam_n_m_per_rad_m": _v(s.stiffness),
                "k_free_n_m_per_rad_m": _v(s.stiffness_free),
                "opening_turn_deg": _deg(s.opening_turn),
                "model": s.model,
                "k_seam_nm_per_rad_m": _v(s.stiffness),  # old names: this release only
                "k_free_nm_per_rad_m": _v(s.stiffness_free),
            }
            for s in result.seams
        ],
        "notes": [describe(n) for n in result.notes],
        "rows": [_row(r) for r in result.rows],
    }


def to_json(result: LoadResult) -> str:
    """JSON text (indented, ends with a newline)."""
    return json.dumps(to_dict(result), indent=2, ensure_ascii=False) + "\n"


def to_csv(result: LoadResult) -> str:
    """CSV text: one row per force; seam turns as turn_<k>_deg columns."""
    out = io.StringIO()
    seams = [s.seam for s in result.seams]
    fields = ["force_n", "span_mm", "extension_mm", "tip_x_mm", "tip_y_mm", "work_mj"]
    fields += ["energy_mj", "stroke_mm", "displacement_mm", "opened_seams"] + [
        f"turn_{k}_deg" for k in seams
    ]
    writer = csv.DictWriter(out, fieldnames=fields, lineterminator="\n")
    writer.writeheader()
    for row in result.rows:
        data = _row(row)
        record = {k: data[k] for k in fields if k in data}
        record["tip_x_mm"], record["tip_y_mm"] = data["tip_mm"]
        record["opened_seams"] = " ".join(str(k) for k in data["opened_seams"])
        for k, turn in zip(seams, data["seam_turns_deg"], strict=True):
            record[f"turn_{k}_deg"] = turn
        writer.writerow({k: ("" if v is None else v) for k, v in record.items()})
    return out.getvalue()


def _cell(x: float | None) -> str:
    return "-" if x is None else f"{x:.{SIGNIFICANT}g}"


def _ranges(seams: list[int]) -> str:
    """Seam numbers as compact ranges: [1, 2, 3, 7] -> '1-3, 7'; '-' for none."""
    if not seams:
        return "-"
    parts, start = [], 0
    for i, seam in enumerate(seams):
        if i + 1 == len(seams) or seams[i + 1] != seam + 1:
            first = seams[start]
            parts.append(str(first) if first == seam else f"{first}-{seam}")
            start = i + 1
    return ", ".join(parts)


def table_rows(result: LoadResult) -> tuple[tuple[str, ...], list[tuple[str, ...]]]:
    """Headers and rows of the force table (rounded cells)."""
    cantilever = result.case == "cantilever"
    headers = ["F\n(N)", "span\n(mm)", "extension\n(mm)"]
    headers += ["tip x\n(mm)", "tip y\n(mm)"] if cantilever else ["stroke\n(mm)"]
    headers += ["work\n(mJ)", "opened\nseams"]
    rows = []
    for r in (_row(row) for row in result.rows):
        cells = [_cell(r["force_n"]), _cell(r["span_mm"]), _cell(r["extension_mm"])]
        cells += [_cell(t) for t in r["tip_mm"]] if cantilever else [_cell(r["stroke_mm"])]
        cells += [_cell(r["work_mj"]), _ranges(r["opened_seams"])]
        rows.append(tuple(cells))
    return tuple(headers), rows


def load_table(result: LoadResult) -> TableSpec:
    """The force table (``table_rows``) under its title: design, pressure, case (and the
    cantilever's force direction); the force is the key column."""
    headers, rows = table_rows(result)
    where = f"{_cell(_v(result.pressure, 1e-3))} kPa, {result.case}"
    if result.case == "cantilever":
        where += f" at {math.degrees(result.direction):.4g} deg"
    return TableSpec(f"{result.design}: {where}", headers, tuple(rows), keys=1)


def summary_lines(result: LoadResult) -> list[str]:
    """Figures of the whole network under this load case (rounded), one per line."""
    d = to_dict(result)
    lines = [
        f"flat length {_cell(d['flat_length_mm'])} mm; span at F = 0: "
        f"{_cell(d['rest_span_mm'])} mm; tubes {_cell(d['tube_length_mm'])} mm long",
        f"linear stiffness dF/dx (F -> 0): {_cell(d['linear_stiffness_n_per_mm'])} N/mm",
        f"B_eff per m of tube: {_cell(d['b_eff_n_m'])} N*m (Supp. F), "
        f"{_cell(d['b_eff_seams_n_m'])} N*m (K_seam*W_eff)",
    ]
    if d["mass_g"] is not None:
        lines.append(
            f"self-weight {_cell(d['mass_g'])} g, gravity at {_cell(d['gravity_deg'])} deg"
        )
    if d["stroke_fraction"] is not None:
        force = d["stroke_force_n"]
        what = "unreachable" if force is None else f"{_cell(force)} N"
        lines.append(f"span back to {d['stroke_fraction']:g} x flat length at F = {what}")
    return lines

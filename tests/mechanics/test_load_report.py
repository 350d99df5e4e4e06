"""`tubenet load`'s JSON, CSV and table against the LoadResult, key by key, unit by unit.

The unit of every JSON figure is in its key (module docstring of
``mechanics.load_report``): the expected value is recomputed here from the result's SI
field and the key's suffix, independently of the report code.
"""

from __future__ import annotations

import csv
import io
import json
import math
from dataclasses import replace

import pytest

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.mechanics import load_network
from tubenet_cli.mechanics.load_report import summary_lines, table_rows, to_csv, to_dict, to_json
from tubenet_cli.notices import describe

SUFFIX = {"_mm": 1e3, "_kpa": 1e-3, "_n": 1.0, "_mj": 1e3, "_g": 1e3, "_n_per_mm": 1e-3,
          "_n_m": 1.0, "_per_m": 1.0, "_n_m_per_rad_m": 1.0}  # fmt: skip
TOP = {"pressure_kpa": "pressure", "flat_length_mm": "flat_length", "arc_length_mm": "arc_length",
       "rest_span_mm": "rest_span", "tube_length_mm": "tube_length", "mass_g": "mass",
       "kappa0_per_m": "kappa0", "linear_stiffness_n_per_mm": "linear_stiffness",
       "b_eff_n_m": "b_eff", "b_eff_seams_n_m": "b_eff_seams", "stroke_force_n": "stroke_force",
       "stroke_fraction": "stroke_fraction", "direction_deg": "direction"}  # fmt: skip
ROW = {"force_n": "force", "span_mm": "span", "extension_mm": "extension", "work_mj": "work",
       "energy_mj": "energy", "stroke_mm": "stroke", "displacement_mm": "displacement"}  # fmt: skip


def _scale(key: str) -> float:
    if key.endswith("_deg"):
        return math.degrees(1.0)
    suffix = max((s for s in SUFFIX if key.endswith(s)), key=len, default=None)
    return 1.0 if suffix is None else SUFFIX[suffix]


@pytest.fixture(scope="module")
def result():
    tubes = make_tubes([12 * MM] * 5, patch_faces=["verso"], patch_b=10e-3)
    design = make_design(tubes=tubes)
    return load_network(design, 30e3, "cantilever", [0.0, 0.05, 0.2], direction=-1.0)


def test_json_figures_are_the_result_in_the_units_of_their_keys(result):
    data = json.loads(to_json(result))
    assert data == to_dict(result)
    assert data["design"] == result.design and data["case"] == "cantilever"
    assert data["self_weight"] is False and data["gravity_deg"] is None
    assert data["notes"] == [describe(n) for n in result.notes]
    for key, field in TOP.items():
        value = getattr(result, field)
        if value is None:
            assert data[key] is None, key
        else:
            assert data[key] == pytest.approx(value * _scale(key), rel=1e-15), key
    assert data["linear_stiffness_n_per_mm"] is not None and data["mass_g"] is None
    assert data["b_eff_n_m"] is not None and data["b_eff_seams_n_m"] is not None
    assert (data["b_eff_nm"], data["b_eff_seams_nm"]) == (
        data["b_eff_n_m"],
        data["b_eff_seams_n_m"],
    )
    for got, row in zip(data["rows"], result.rows, strict=True):
        for key, field in ROW.items():
            assert got[key] == pytest.approx(getattr(row, field) * _scale(key), rel=1e-15), key
        assert got["tip_mm"] == pytest.approx([t * 1e3 for t in row.tip], rel=1e-15)
        assert got["seam_turns_deg"] == pytest.approx([math.degrees(t) for t in row.seam_turns])
        assert got["opened_seams"] == list(row.opened_seams)
    assert data["rows"][2]["displacement_mm"] != 0.0
    for got, seam in zip(data["seams"], result.seams, strict=True):
        assert got == {
            "seam": seam.seam,
            "rest_turn_deg": pytest.approx(math.degrees(seam.rest_turn), rel=1e-15),
            "k_seam_n_m_per_rad_m": seam.stiffness,
            "k_free_n_m_per_rad_m": seam.stiffness_free,
            "opening_turn_deg": None,
            "model": "linear",
            "k_seam_nm_per_rad_m": seam.stiffness,  # the old names, kept this release
            "k_free_nm_per_rad_m": seam.stiffness_free,
        }


def test_missing_values_are_null_in_json_empty_in_csv_and_a_dash_in_the_table(result):
    bare = replace(result, linear_stiffness=None, b_eff=math.nan, stroke_fraction=0.9,
                   stroke_force=None, rows=(replace(result.rows[1], displacement=math.inf),))  # fmt: skip
    data = to_dict(bare)
    assert data["linear_stiffness_n_per_mm"] is None and data["b_eff_n_m"] is None
    assert data["rows"][0]["displacement_mm"] is None
    (row,) = list(csv.DictReader(io.StringIO(to_csv(bare))))
    assert row["displacement_mm"] == ""
    assert float(row["span_mm"]) == result.rows[1].span * 1e3  # full precision
    lines = summary_lines(bare)
    assert "linear stiffness dF/dx (F -> 0): - N/mm" in lines[1]
    assert lines[-1] == "span back to 0.9 x flat length at F = unreachable"
    reached = summary_lines(replace(bare, stroke_force=1.23456))
    assert reached[-1] == "span back to 0.9 x flat length at F = 1.235 N"


def test_csv_rows_are_the_json_rows(result):
    data = to_dict(result)
    rows = list(csv.DictReader(io.StringIO(to_csv(result))))
    assert len(rows) == len(data["rows"])
    for got, want in zip(rows, data["rows"], strict=True):
        for key in ROW:
            assert float(got[key]) == want[key], key
        assert [float(got["tip_x_mm"]), float(got["tip_y_mm"])] == want["tip_mm"]
        for seam, turn in zip(result.seams, want["seam_turns_deg"], strict=True):
            assert float(got[f"turn_{seam.seam}_deg"]) == turn


def test_table_headers_carry_the_units(result):
    headers, rows = table_rows(result)
    assert headers == ("F\n(N)", "span\n(mm)", "extension\n(mm)", "tip x\n(mm)", "tip y\n(mm)",
                       "work\n(mJ)", "opened\nseams")  # fmt: skip
    assert rows[2][0] == "0.2" and rows[2][1] == f"{result.rows[2].span * 1e3:.4g}"

"""Warnings as codes with data: which sheet, which threshold, once per run with the pressure range."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from click.testing import CliRunner

import tubenet_cli.cli.predict_cmd as predict_cmd
from tests.factories import MM, NYLON_160, make_design, make_tubes
from tubenet_cli.cli import main
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.warning_report import pressure_span, run_warnings, warning_lines
from tubenet_cli.notices import CODES, Notice, describe
from tubenet_cli.physics.tables.slender_table import model_face_limit

ROOT = Path(__file__).resolve().parents[2]
W = 15 * MM
B_PATCH = 10e-3
# the slenderness limit of each sheet (radius of curvature of the rod model >= 10 t,
# physics/tables/slender_table.py, docs/model.md "Slenderness"): recto is the soft face, verso the stiff one
RECTO_LIMIT = model_face_limit(B_PATCH, NYLON_160.bending_stiffness, NYLON_160.thickness, W, "soft")
VERSO_LIMIT = model_face_limit(
    B_PATCH, NYLON_160.bending_stiffness, NYLON_160.thickness, W, "stiff"
)
# closed form pi B / (400 W t^2) of each sheet, worked by hand: the model's limit lies above it
RECTO_CLOSED = math.pi * NYLON_160.bending_stiffness / (400 * W * NYLON_160.thickness**2)
VERSO_CLOSED = math.pi * B_PATCH / (400 * W * NYLON_160.thickness**2)


def design(**kw):
    tubes = make_tubes([W] * 6, patch_faces=["verso"], patch_b=B_PATCH)
    return make_design(tubes=tubes, **kw)


def test_slenderness_names_the_sheet_and_its_threshold():
    assert 40e3 < RECTO_LIMIT < 50e3 and 2e6 < VERSO_LIMIT < 2.5e6
    assert RECTO_LIMIT > RECTO_CLOSED and VERSO_LIMIT > VERSO_CLOSED
    low, mid, high = predict_network(design(), [5e3, 100e3, 3000e3]).states
    assert [w for w in low.warnings if w.code == "slender-sheet"] == []
    (recto,) = [w for w in mid.warnings if w.code == "slender-sheet"]
    assert recto.sheet == "recto" and recto.tubes == tuple(range(6))
    assert recto.threshold == pytest.approx(RECTO_LIMIT, rel=1e-12)
    sheets = {w.sheet: w.threshold for w in high.warnings if w.code == "slender-sheet"}
    assert sheets == pytest.approx({"recto": RECTO_LIMIT, "verso": VERSO_LIMIT})


def test_each_warning_once_with_the_pressures_where_it_holds():
    prediction = predict_network(design(), [5e3, 100e3, 3000e3])
    entries = run_warnings(prediction)
    slender = [e for e in entries if e["code"] == "slender-sheet"]
    assert [(e["sheet"], e["pressures_kpa"]) for e in slender] == [
        ("recto", [100.0, 3000.0]),
        ("verso", [3000.0]),
    ]
    assert slender[0]["threshold_kpa"] == pytest.approx(RECTO_LIMIT / 1e3)
    assert "at 100 to 3000 kPa" in slender[0]["message"]
    assert f"{RECTO_LIMIT / 1e3:.4g} kPa" in slender[0]["message"]
    assert "measure B and t" in slender[0]["message"]
    assert len(warning_lines(prediction)) == len(entries)
    assert len({(e["code"], e["sheet"]) for e in entries}) == len(entries)  # each once
    assert all(e["code"] in CODES for e in entries)


def test_pressure_span_words():
    every = [5.0, 10.0, 20.0, 50.0]
    assert pressure_span(every, every) == "at every pressure asked (5 to 50 kPa)"
    assert pressure_span([20.0, 50.0], every) == "at 20 to 50 kPa"
    assert pressure_span([5.0, 20.0, 50.0], every) == "at 5, 20 to 50 kPa"
    assert pressure_span([10.0], [10.0]) == "at 10 kPa"


def test_short_tubes_have_one_home_and_one_wording(tmp_path):
    from tubenet_cli.design.checks import check_design, length_ratio_warning

    short = design(length=100 * MM)
    notice = length_ratio_warning(short)
    assert notice == Notice("short-tubes", tubes=tuple(range(6)), threshold=10.0, value=100 / 15)
    assert length_ratio_warning(design()) is None
    findings = [f for f in check_design(short) if "widths long" in f.message]
    assert len(findings) == 1 and describe(notice, subject=False) in findings[0].message
    # predict: the loader reports it (file:line), predict does not repeat it on stderr
    text = (ROOT / "designs" / "paper-12-tubes.yaml").read_text()
    path = tmp_path / "short.yaml"
    path.write_text(text.replace('length: "150 mm"', 'length: "100 mm"'))
    result = CliRunner().invoke(main, ["predict", str(path), "-p", "1kPa", "--json"])
    assert result.exit_code == 0, result.output
    assert result.stderr.count("widths long") == 1
    codes = [w["code"] for w in json.loads(result.stdout)["warnings"]]
    assert codes.count("short-tubes") == 1


def test_json_warnings_are_machine_readable(monkeypatch, tmp_path):
    monkeypatch.setattr(predict_cmd, "load_or_exit", lambda path: design())
    path = tmp_path / "f.yaml"
    path.write_text("# factory\n")
    result = CliRunner().invoke(main, ["predict", str(path), "-p", "100kPa", "--json"])
    data = json.loads(result.stdout)
    (entry,) = [w for w in data["pressures"][0]["warnings"] if w["code"] == "slender-sheet"]
    assert set(entry) >= {"code", "tubes", "seams", "sheet", "threshold", "value", "message"}
    assert entry["threshold"] == pytest.approx(RECTO_LIMIT, rel=1e-12)  # full precision, Pa
    assert result.stderr.count("[slender-sheet]") == 1


def test_contact_warning_carries_the_first_contact_pressure():
    prediction = predict_network(design(), [5e3, 1500e3])
    first = prediction.first_contact
    assert first is not None and 5e3 < first < 1500e3
    (touch,) = [w for w in prediction.states[1].warnings if w.code == "tubes-touch"]
    assert touch.threshold == first and touch.seams == tuple(range(1, 6))
    assert [w for w in prediction.states[0].warnings if w.code == "tubes-touch"] == []
    (entry,) = [e for e in run_warnings(prediction) if e["code"] == "tubes-touch"]
    assert (
        entry["threshold_kpa"] == first / 1e3 and f"from {first / 1e3:.4g} kPa" in entry["message"]
    )

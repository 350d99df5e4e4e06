"""`predict --json` / `--csv` streamed row by row: the same text as the document built in
memory, and nothing at all written when a row fails half-way through a sweep."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

import tubenet_cli.cli.predict_cmd as predict_cmd
import tubenet_cli.network.prediction_report as report
from tests.factories import MM, make_design, make_tubes
from tubenet_cli.cli import main

SWEEP = tuple(5e3 * (80.0 ** (k / 23)) for k in range(24))  # 5 -> 400 kPa, log


@pytest.fixture
def sweep(monkeypatch, tmp_path):
    """A 5-tube design swept over 24 pressures through contact, behind a dummy path."""
    tubes = make_tubes([15 * MM] * 5, patch_faces=["verso"], patch_b=10e-3)
    design = make_design(tubes=tubes, pressures=SWEEP)
    monkeypatch.setattr(predict_cmd, "load_or_exit", lambda path: design)
    path = tmp_path / "sweep.yaml"
    path.write_text("# sweep design\n")
    return str(path)


def _capture(monkeypatch):
    """Record the prediction and the extra entries the command streams."""
    seen: dict = {}
    original = report.json_document

    def recording(prediction, **more):
        seen["prediction"], seen["more"] = prediction, more
        return original(prediction, **more)

    monkeypatch.setattr(report, "json_document", recording)
    return seen


def test_streamed_json_is_the_in_memory_document(sweep, monkeypatch):
    seen = _capture(monkeypatch)
    result = CliRunner().invoke(main, ["predict", "--json", sweep], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    whole = {**report.to_dict(seen["prediction"]), **seen["more"]}
    assert len(whole["pressures"]) == len(SWEEP)
    assert json.loads(result.stdout) == json.loads(json.dumps(whole))  # the same value
    assert result.stdout == json.dumps(whole, indent=2, ensure_ascii=False) + "\n"  # and bytes


def test_streamed_csv_is_the_whole_csv(sweep, monkeypatch):
    seen = _capture(monkeypatch)
    CliRunner().invoke(main, ["predict", "--json", sweep], catch_exceptions=False)
    prediction = seen["prediction"]
    chunks = list(report.iter_csv(prediction))
    assert len(chunks) == len(SWEEP)  # one chunk per pressure
    assert chunks[0].startswith("pressure_kpa,tube,")
    assert sum(c.count("\n") for c in chunks) == 1 + 5 * len(SWEEP)
    assert report.to_csv(prediction) == "".join(chunks)
    result = CliRunner().invoke(main, ["predict", "--csv", sweep], catch_exceptions=False)
    assert result.stdout == "".join(chunks)


def _failing_after(monkeypatch, rows: int) -> list[int]:
    made: list[int] = []
    original = report.pressure_row

    def row(state):
        if len(made) == rows:
            raise RuntimeError("row failed")
        made.append(1)
        return original(state)

    monkeypatch.setattr(report, "pressure_row", row)
    return made


@pytest.mark.parametrize("flag", ["--json", "--csv"])
def test_a_failure_mid_sweep_writes_no_file(sweep, monkeypatch, tmp_path, flag):
    out = tmp_path / ("out.json" if flag == "--json" else "out.csv")
    made = _failing_after(monkeypatch, 10)
    result = CliRunner().invoke(main, ["predict", flag, sweep, "-o", str(out)])
    assert isinstance(result.exception, RuntimeError)
    assert len(made) == 10  # rows were being written when it failed
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sweep.yaml"]  # no temporary left


def test_a_failure_mid_sweep_prints_nothing_on_stdout(sweep, monkeypatch):
    made = _failing_after(monkeypatch, 10)
    result = CliRunner().invoke(main, ["predict", "--json", sweep])
    assert isinstance(result.exception, RuntimeError)
    assert len(made) == 10
    assert result.stdout == ""  # not half a document


def test_a_failure_mid_sweep_leaves_an_existing_file_as_it_was(sweep, monkeypatch, tmp_path):
    out = tmp_path / "out.json"
    out.write_text("old\n")
    _failing_after(monkeypatch, 3)
    CliRunner().invoke(main, ["predict", "--json", sweep, "-o", str(out)])
    assert out.read_text() == "old\n"

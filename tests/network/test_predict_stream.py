"""`predict --json` / `--csv` streamed row by row: the same text as the document built in
memory, and nothing at all written when a row fails half-way through a sweep."""

from __future__ import annotations

import dataclasses
import json

import pytest
from click.testing import CliRunner

import tubenet_cli.cli.predict_cmd as predict_cmd
import tubenet_cli.network.prediction_report as report
from tests.factories import MM, make_design, make_tubes
from tubenet_cli.cli import main
from tubenet_cli.network.warning_report import run_warnings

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
    """Record the states the command streams past, its head and the entries after the rows."""
    seen: dict = {"states": []}
    rows, document = report.iter_rows, report.streamed_document

    def recording_rows(states):
        def kept():
            for state in states:
                seen["states"].append(state)
                yield state

        return rows(kept())

    def recording_document(head, warnings, text, **more):
        seen["head"], seen["warnings"], seen["more"] = head, warnings, more
        return document(head, warnings, text, **more)

    monkeypatch.setattr(report, "iter_rows", recording_rows)
    monkeypatch.setattr(report, "streamed_document", recording_document)
    return seen


def _prediction(seen):
    """The whole prediction of the states seen (as the command would have held it)."""
    return dataclasses.replace(seen["head"], states=tuple(seen["states"]))


def test_streamed_json_is_the_in_memory_document(sweep, monkeypatch):
    seen = _capture(monkeypatch)
    result = CliRunner().invoke(main, ["predict", "--json", sweep], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    prediction = _prediction(seen)
    assert [s.pressure for s in prediction.states] == sorted(SWEEP)
    assert any(s.self_contact.rolled for s in prediction.states)  # the roll-up streamed too
    assert any(not s.self_contact.rolled for s in prediction.states)
    assert seen["warnings"] == run_warnings(prediction)  # tallied state by state
    assert seen["warnings"][0]["pressures_kpa"]  # holding somewhere
    whole = {**report.to_dict(prediction), **seen["more"]}
    assert len(whole["pressures"]) == len(SWEEP)
    assert json.loads(result.stdout) == json.loads(json.dumps(whole))  # the same value
    assert result.stdout == json.dumps(whole, indent=2, ensure_ascii=False) + "\n"  # and bytes
    lines = [f"warning [{w['code']}] {w['message']}" for w in seen["warnings"]]
    assert lines and all(line in result.stderr for line in lines)


def test_streamed_csv_is_the_whole_csv(sweep, monkeypatch):
    seen = _capture(monkeypatch)
    CliRunner().invoke(main, ["predict", "--json", sweep], catch_exceptions=False)
    prediction = _prediction(seen)
    monkeypatch.setattr(report, "BATCH", 5)
    chunks = list(report.iter_csv(prediction))
    assert len(chunks) == -(-len(SWEEP) // 5)  # one chunk per batch of pressures
    assert chunks[0].startswith("pressure_kpa,tube,")
    assert sum(c.count("\n") for c in chunks) == 1 + 5 * len(SWEEP)
    assert report.to_csv(prediction) == "".join(chunks)
    result = CliRunner().invoke(main, ["predict", "--csv", sweep], catch_exceptions=False)
    assert result.stdout == "".join(chunks)


def _failing_after(monkeypatch, rows: int) -> list[int]:
    """Rows (JSON: ``rows_text``; CSV: ``csv_texts``, each of a batch of states) that fail
    after ``rows`` of them."""
    made: list[int] = []

    def count(states):
        for _ in states:
            if len(made) == rows:
                raise RuntimeError("row failed")
            made.append(1)

    def failing(original):
        def row(state):
            count([state])
            return original(state)

        return row

    def failing_batch(original):
        def batch(states):
            count(states)
            return original(states)

        return batch

    monkeypatch.setattr(report, "pressure_row", failing(report.pressure_row))
    for name in ("rows_text", "csv_texts"):
        monkeypatch.setattr(report, name, failing_batch(getattr(report, name)))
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


def test_the_stream_solves_as_the_whole_prediction(tmp_path):
    """Each in a fresh process: the streamed command (no state kept, its first states made
    twice, the roll-up's bisection between) against the path that holds the whole
    prediction (taken with ``--plot``): the same bytes, so the same solves in the same
    order (the warm solver continues from the states solved before)."""
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    grab = (root / "designs" / "grab-release.yaml").read_text()
    design = tmp_path / "sweep.yaml"
    design.write_text(grab.replace("count: 8", "count: 4").replace("steps: 16", "steps: 30"))

    def run(*extra: str) -> subprocess.CompletedProcess:
        command = [sys.executable, "-m", "tubenet_cli", "predict", str(design), *extra]
        return subprocess.run(command, capture_output=True, text=True, cwd=root, check=True)

    for flag in ("--json", "--csv"):
        streamed = run(flag)
        whole = run(flag, "--plot", str(tmp_path / "plot.svg"))
        assert streamed.stdout == whole.stdout
        assert streamed.stderr == whole.stderr.replace(f"wrote {tmp_path / 'plot.svg'}\n", "")
    document = json.loads(run("--json").stdout)
    rolled = [p["self_contact"]["rolled"] for p in document["pressures"]]
    assert 0 < sum(rolled) < len(rolled)  # through the first self-contact


@pytest.mark.parametrize("batch", [1, 5])
def test_the_stream_holds_a_few_states_at_a_time(sweep, monkeypatch, batch):
    """While the rows are written, only the states the first pass keeps for the second
    (here 3), the rest of the batch being given (here 2 a batch, ``predict.BATCH``), the
    one being written and the others of its batch of rows (``report.BATCH``) are alive:
    not the sweep's."""
    import gc

    from tubenet_cli.network import predict
    from tubenet_cli.network.predict import PressureState

    monkeypatch.setattr(predict, "KEEP", 3 * 5)  # tube states: 3 pressures of 5 tubes
    monkeypatch.setattr(predict, "BATCH", 2 * 5)  # 2 pressures made together
    monkeypatch.setattr(report, "BATCH", batch)
    alive: list[int] = []
    written: list[int] = []
    rows_text = report.rows_text

    def counting(states):  # a batch of rows (report.BATCH states) at a time
        alive.append(sum(isinstance(o, PressureState) for o in gc.get_objects()))
        written.append(len(states))
        return rows_text(states)

    monkeypatch.setattr(report, "rows_text", counting)
    gc.collect()
    before = sum(isinstance(o, PressureState) for o in gc.get_objects())  # other tests'
    result = CliRunner().invoke(main, ["predict", "--json", sweep], catch_exceptions=False)
    assert result.exit_code == 0
    assert sum(written) == len(SWEEP) == len(json.loads(result.stdout)["pressures"])
    assert max(written) == min(batch, len(SWEEP))
    # kept, the other of its batch, the state written, its rolled, marked copies, the rest
    # of its batch of rows
    assert max(alive) - before <= 3 + 1 + 4 + (batch - 1)

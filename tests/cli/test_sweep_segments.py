"""A dense sweep's `predict --json`/`--csv` made in segments (``cli/sweep_segments.py``):
the same bytes for every ``--jobs``, the answers of the sweep made in one piece to the
dense path's tolerance, nothing written when a segment fails."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import pytest
from click.testing import CliRunner

import tubenet_cli.cli.sweep_segments as segments
from tubenet_cli.cli import main
from tubenet_cli.forked import can_fork

ROOT = Path(__file__).resolve().parents[2]
STEPS = 2400  # three segments; 45 -> 60 kPa: first self-contact (51.6 kPa) in the second


@pytest.fixture(scope="module")
def sweep(tmp_path_factory) -> str:
    text = (ROOT / "designs" / "grab-release.yaml").read_text()
    text = text.replace("count: 8", "count: 4").replace(
        'from: "5 kPa", to: "400 kPa", steps: 16', f'from: "45 kPa", to: "60 kPa", steps: {STEPS}'
    )
    path = tmp_path_factory.mktemp("sweep") / "sweep.yaml"
    path.write_text(text)
    return str(path)


def _run(*args: str) -> tuple[str, str]:
    result = CliRunner().invoke(main, list(args), catch_exceptions=False)
    assert result.exit_code == 0, result.output
    return result.stdout, result.stderr


@pytest.fixture(scope="module")
def outputs(sweep) -> dict[str, tuple[str, str]]:
    """The sweep's JSON: in segments with 1 and 2 jobs, and made in one piece."""
    out = {j: _run("predict", "--json", "--jobs", j, sweep) for j in ("1", "2")}
    mp = pytest.MonkeyPatch()
    mp.setattr(segments, "in_segments", lambda count, dense: False)
    try:
        out["whole"] = _run("predict", "--json", sweep)
    finally:
        mp.undo()
    return out


def test_segment_bounds_cover_the_sweep_in_whole_chunks():
    for count in (2000, 2400, 10_000, 100_000, 99_999):
        bounds = segments.segment_bounds(count)
        assert bounds[0][0] == 0 and bounds[-1][1] == count
        assert all(a[1] == b[0] for a, b in zip(bounds, bounds[1:], strict=False))
        assert all((end - first) % segments.SEGMENT_FROM == 0 for first, end in bounds[:-1])
        assert len(bounds) <= segments.SEGMENTS
    assert len(segments.segment_bounds(100_000)) >= segments.SEGMENTS - 2
    assert not segments.in_segments(1999, True) and not segments.in_segments(10_000, False)
    assert segments.in_segments(2000, True)


def test_the_same_bytes_for_every_number_of_jobs(outputs):
    assert outputs["1"] == outputs["2"]  # stdout and stderr


def test_segments_give_the_answers_of_the_sweep_in_one_piece(outputs):
    whole = json.loads(outputs["whole"][0])
    parts = json.loads(outputs["2"][0])
    assert outputs["whole"][1] == outputs["2"][1]  # the same warnings, the same ranges
    assert whole.keys() == parts.keys() and len(parts["pressures"]) == STEPS
    rolled = [row["self_contact"]["rolled"] for row in parts["pressures"]]
    assert any(rolled) and not all(rolled)  # the roll-up starts inside the sweep
    assert rolled.index(True) > segments.SEGMENT_FROM  # in the second segment, not at its start
    worst = _worst(whole, parts)
    assert worst < 1e-9, worst


def _worst(a, b) -> float:
    """The largest relative difference of two JSON values of the same shape (absolute
    below 1e-9: round-off-sized values); raises where their shapes or texts differ."""
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        return max((_worst(a[k], b[k]) for k in a), default=0.0)
    if isinstance(a, list):
        assert len(a) == len(b)
        return max((_worst(x, y) for x, y in zip(a, b, strict=True)), default=0.0)
    if isinstance(a, float) and isinstance(b, float):
        if math.isnan(a) or math.isnan(b):
            assert math.isnan(a) and math.isnan(b)
            return 0.0
        scale = max(abs(a), abs(b))
        return abs(a - b) / scale if scale > 1e-9 else abs(a - b)
    assert a == b
    return 0.0


def test_csv_in_segments_is_the_same_for_every_number_of_jobs(sweep):
    one, _ = _run("predict", "--csv", "--jobs", "1", sweep)
    two, _ = _run("predict", "--csv", "--jobs", "2", sweep)
    assert one == two
    lines = one.splitlines()
    assert len(lines) == 1 + 4 * STEPS and lines[0].startswith("pressure_kpa")  # a row a tube
    assert sum(line == lines[0] for line in lines) == 1  # the header once


@pytest.mark.skipif(not can_fork(), reason="segments run in this process here")
def test_a_failing_segment_writes_nothing(sweep, monkeypatch, tmp_path):
    import tubenet_cli.network.prediction_report as report

    rows = report.rows_text

    def failing(states):
        if any(state.pressure > 58e3 for state in states):  # the last segment, a child's
            raise ValueError("a row that cannot be written")
        return rows(states)

    monkeypatch.setattr(report, "rows_text", failing)
    target = tmp_path / "out.json"
    result = CliRunner().invoke(main, ["predict", "--jobs", "2", "-o", str(target), sweep])
    assert result.exit_code != 0
    assert "a row that cannot be written" in str(result.exception) + result.output
    assert not target.exists() and not list(tmp_path.iterdir())
    assert _children() == []  # every worker reaped


def _children() -> list[str]:
    """This process's child processes (Linux), but for zombies reaped already."""
    path = Path(f"/proc/{os.getpid()}/task/{os.getpid()}/children")
    return path.read_text().split() if path.exists() else []


def test_without_fork_the_segments_run_here_with_the_same_answers(sweep, outputs, monkeypatch):
    import tubenet_cli.forked as forked

    monkeypatch.setattr(forked, "can_fork", lambda: False)
    here, warnings = _run("predict", "--json", "--jobs", "2", sweep)
    assert warnings == outputs["2"][1]
    assert _worst(json.loads(outputs["2"][0]), json.loads(here)) < 1e-9


def test_the_segments_with_most_states_to_roll_go_first():
    bounds = segments.segment_bounds(10_000)  # ten of 1000
    found = {k: None for k in range(5327)}  # the search touched at state 5326
    assert segments._most_rolled_first(bounds, 5, found) == [6, 7, 8, 9, 5]
    short = segments.segment_bounds(2400)  # 1000, 1000, 400
    assert segments._most_rolled_first(short, 1, {1500: None}) == [1, 2]
    assert segments._most_rolled_first(short, 0, {0: None}) == [0, 1, 2]


_WARM_PROBE = """
import json, os, sys
import tubenet_cli.forked as forked
folder, child = sys.argv[2], forked._child
def watched(task, write):  # in each forked child: the modules its task imported
    before = set(sys.modules)
    def run():
        try:
            return task()
        finally:
            with open(os.path.join(folder, str(os.getpid())), "w") as out:
                json.dump(sorted(set(sys.modules) - before), out)
    child(run, write)
forked._child = watched
from tubenet_cli.cli import run
sys.argv = ["tubenet", "predict", "--json", "--jobs", "2", sys.argv[1]]
try:
    run()
except SystemExit:
    pass
print(json.dumps(sorted(sys.modules)), file=sys.stderr)
"""


@pytest.mark.skipif(not can_fork(), reason="segments run in this process here")
def test_the_segments_import_nothing_and_the_parent_no_scipy_package(sweep, tmp_path):
    # what every segment would load is loaded once before they are forked (_warm_search,
    # _warm_roll), and only that: not scipy.linalg nor scipy.optimize whole (0.25 s)
    import subprocess
    import sys

    done = subprocess.run(
        [sys.executable, "-c", _WARM_PROBE, sweep, str(tmp_path)],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, check=True,
    )  # fmt: skip
    children = [json.loads(p.read_text()) for p in tmp_path.iterdir()]
    assert len(children) >= 3  # searches, then rolled segments
    assert [new for new in children if new] == []
    modules = set(json.loads(done.stderr.strip().splitlines()[-1]))
    assert "tubenet_cli.mechanics.roll_up" in modules
    assert "scipy.linalg" not in modules and "scipy.optimize" not in modules

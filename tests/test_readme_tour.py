"""The README's tour works as written: every shell line runs and prints the lines it quotes.

After a model change, ``python -m tests.readme_tour`` prints the figures to quote.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.readme_tour import (
    Run,
    Step,
    missing_lines,
    prose_figures,
    run_tour,
    tour_prose,
    tour_steps,
)

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text()
STEPS = tour_steps(README)


@pytest.fixture(scope="module")
def workdir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("tour")


@pytest.fixture(scope="module")
def runs(workdir) -> list[Run]:
    return run_tour(STEPS, workdir)


def test_the_readme_starts_with_the_two_commands():
    first = README.split("\n")[:4]
    assert first[1] == "make install && .venv/bin/tubenet predict designs/paper-12-tubes.yaml"
    assert first[2] == "make test"


def test_the_tour_calls_tubenet_from_the_venv():
    """After `make install` tubenet is .venv/bin/tubenet, not a bare `tubenet` on PATH."""
    assert len(STEPS) >= 8
    for step in STEPS:
        assert step.command.startswith(".venv/bin/tubenet "), step.command


def test_every_command_exits_as_the_tour_says(runs):
    for run in runs:
        assert run.exit_code == run.step.expected_exit, (run.step.command, run.stderr)
        assert "Traceback" not in run.stderr


def test_every_quoted_line_is_printed(runs):
    missing = {r.step.command: missing_lines(r) for r in runs}
    assert not any(missing.values()), {k: v for k, v in missing.items() if v}


def test_every_figure_of_the_prose_is_in_an_output(runs):
    outputs = "\n".join(r.stdout + r.stderr for r in runs)
    figures = prose_figures(README)
    assert figures  # the prose quotes figures, and each is checked
    assert [f for f in figures if f not in outputs] == []


def test_the_tour_prints_no_warning(runs):
    """The tour's designs and pressures show what it describes, with nothing left to fix."""
    for run in runs:
        assert "warning [" not in run.stderr, (run.step.command, run.stderr)


def test_the_tour_writes_the_files_it_names(runs, workdir):
    written = [
        w.split()[1].rstrip(";")
        for r in runs
        for w in r.stderr.split("\n")
        if w.startswith("wrote ")
    ]
    assert set(written) >= {"my-net.yaml", "shape.png", "shape.glb", "paper.svg", "lifter.yaml"}
    for name in written:
        assert (workdir / name).stat().st_size > 0, name


def test_the_checker_finds_a_changed_figure():
    """missing_lines fails a figure that differs, a line out of place and a skipped line."""
    run = Run(Step("x", ("a 1.0", "b 2.0")), 0, "a 1.0\nb 2.0\nc 3.0\n", "")
    assert missing_lines(run) == []
    assert missing_lines(Run(Step("x", ("a 1.0", "b 2.5")), 0, run.stdout, "")) == ["b 2.5"]
    assert missing_lines(Run(Step("x", ("a 1.0", "c 3.0")), 0, run.stdout, "")) == ["c 3.0"]
    assert missing_lines(Run(Step("x", ("a 1.0", "...", "c 3.0")), 0, run.stdout, "")) == []
    assert missing_lines(Run(Step("x", ("b 2.0", "a 1.0")), 0, run.stdout, "")) == ["a 1.0"]
    # a line may come from stderr between two stdout lines
    both = Run(Step("x", ("a 1.0", "wrote f", "b 2.0")), 0, run.stdout, "wrote f\n")
    assert missing_lines(both) == []
    assert "0.274" in prose_figures("\n## A tour\nL is 0.274 of it.\n## Next\n")
    assert "9.9" not in tour_prose("\n## A tour\n```console\n$ a\n9.9\n```\n## Next\n")

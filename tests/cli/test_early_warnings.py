"""`predict`'s early warnings (``cli.common.EarlyWarnings``): the fabrication check of a
large design runs in a forked child alongside the prediction, and prints the same lines
in the same place as the check made first in the process."""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

import tubenet_cli.cli.common as common
import tubenet_cli.forked as forked
from tubenet_cli.cli import main

DESIGN = str(Path(__file__).resolve().parents[2] / "designs" / "muscle-finger-gripper.yaml")
CASES = {
    "tables": ["predict", DESIGN],
    "json, an option pressure": ["predict", "--json", "-p", "350kPa", DESIGN],
    "a usage error after": ["predict", "--export", "x.stl", "-p", "1kPa", "-p", "2kPa", DESIGN],
}


@pytest.mark.skipif(not forked.can_fork(), reason="no os.fork here")
@pytest.mark.parametrize("args", CASES.values(), ids=CASES.keys())
def test_the_check_in_a_child_prints_what_the_check_here_prints(args, monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    here = CliRunner().invoke(main, args)
    children = []

    class Counted(forked.Forked):
        def __init__(self, task):
            children.append(task)
            super().__init__(task)

    monkeypatch.setattr(common, "AHEAD_FROM", 1)  # every design's check forked
    monkeypatch.setattr(forked, "Forked", Counted)
    there = CliRunner().invoke(main, args)
    assert len(children) == 1
    assert (there.exit_code, there.stdout, there.stderr) == (
        here.exit_code,
        here.stdout,
        here.stderr,
    )
    assert "network.zones" in there.stderr  # the design's fabrication warning
    lines = there.stderr.splitlines()
    zones = next(k for k, line in enumerate(lines) if "network.zones" in line)
    if "--export" in args:  # the refusal after the warnings
        assert here.exit_code == 2 and "exactly one --pressure" in lines[-1]
    else:  # the prediction's warnings after the check's
        assert any(line.startswith("warning [") for line in lines[zones + 1 :])


def test_a_stopped_check_prints_nothing(capsys):
    from tests.factories import make_design

    early = common.EarlyWarnings(make_design(), None)
    early.stop()
    early()  # printed already: nothing
    assert capsys.readouterr().err == ""

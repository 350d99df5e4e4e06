"""Start-up of the CLI (issue 12): sub-commands are imported only when used."""

import gc
import importlib
import json
import os
import subprocess
import sys
from pathlib import Path

import click
import pytest
from click.testing import CliRunner

from tubenet_cli.cli import COMMANDS, main

HEAVY = ("scipy", "pydantic", "matplotlib", "shapely", "tubenet_cli.design.loader")

_PROBE = """
import json, sys
sys.argv = ["tubenet", *json.loads(sys.argv[1])]
from tubenet_cli.cli import run
try:
    run()
except SystemExit:
    pass
print(json.dumps(sorted(m for m in sys.modules)), file=sys.stderr)
"""


def _modules_after(args: list[str]) -> set[str]:
    """Module names loaded by a fresh interpreter after running ``tubenet ARGS``."""
    done = subprocess.run(
        [sys.executable, "-c", _PROBE, json.dumps(args)],
        capture_output=True,
        text=True,
        check=True,
    )
    return set(json.loads(done.stderr.strip().splitlines()[-1]))


def _loaded(modules: set[str], name: str) -> bool:
    return name in modules or any(m.startswith(name + ".") for m in modules)


def test_help_imports_no_heavy_library():
    modules = _modules_after(["--help"])
    assert "click" in modules  # the probe did run the CLI
    assert [name for name in HEAVY if _loaded(modules, name)] == []
    # and no sub-command module either
    assert [row.target for row in COMMANDS if row.target.split(":")[0] in modules] == []


def test_section_from_the_table_imports_neither_scipy_nor_pydantic():
    modules = _modules_after(["section", "--ratio", "10", "--p-star", "100"])
    assert "tubenet_cli.physics.tables.section_table" in modules
    assert [n for n in ("scipy", "pydantic", "matplotlib") if _loaded(modules, n)] == []


@pytest.mark.parametrize("row", COMMANDS, ids=lambda row: row.name)
def test_the_table_matches_each_command(row):
    module_name, attr = row.target.split(":")
    command = getattr(importlib.import_module(module_name), attr)
    assert isinstance(command, click.Command) and command.name == row.name
    stand_in = click.Command(row.name, help=row.short_help)
    for limit in (45, 60, 1000):
        assert stand_in.get_short_help_str(limit) == command.get_short_help_str(limit)


def test_help_lists_every_command_with_its_short_help():
    out = CliRunner().invoke(main, ["--help"]).output
    listed = out.split("Commands:")[1]
    for row in COMMANDS:
        line = next(ln for ln in listed.splitlines() if ln.split()[:1] == [row.name])
        shown = line.split(None, 1)[1].removesuffix("...")
        assert row.short_help.startswith(shown.rstrip(".")), (row.name, shown)


def test_a_lazy_command_runs_and_has_its_own_help():
    runner = CliRunner()
    result = runner.invoke(main, ["section", "--help"])
    assert result.exit_code == 0 and "--p-star-range" in result.output
    result = runner.invoke(main, ["nonsense"])
    assert result.exit_code == 2 and "No such command" in result.output


def test_a_direct_solve_loads_lapack_without_the_scipy_linalg_package():
    modules = _modules_after(["section", "--direct", "--ratio", "3", "--p-star", "10"])
    assert "tubenet_cli.physics.rods.continuation" in modules
    assert "scipy.linalg" not in modules and "scipy.optimize" not in modules


@pytest.mark.parametrize("name", ["gbsv", "gtsv", "ptsv", "pbtrf"])
def test_the_lapack_routine_is_scipys_own(name):
    import numpy as np
    from scipy.linalg import get_lapack_funcs

    from tubenet_cli.physics.rods.lapack import gbsv as _gbsv
    from tubenet_cli.physics.rods.lapack import routine

    assert routine(name) is get_lapack_funcs(name, dtype=np.float64)
    assert _gbsv() is routine("gbsv")


def test_a_self_weight_load_imports_no_scipy_package():
    # the chain's tridiagonal solves, the descent's and the fold test's LAPACK (dgtsv,
    # dptsv, dpbtrf) come from physics.rods.lapack: scipy.linalg's imports are 0.06-0.13 s
    finger = str(Path(__file__).resolve().parents[2] / "designs" / "finger.yaml")
    args = ["load", finger, "--case", "cantilever", "--self-weight"]
    modules = _modules_after([*args, "-p", "20kPa", "-f", "0.01N"])
    assert "tubenet_cli.mechanics.equilibrium" in modules  # the probe did solve
    linalg = {name for name in modules if name.split(".")[:2] == ["scipy", "linalg"]}
    assert linalg <= {"scipy.linalg._flapack"}  # the extension alone, not the package
    assert "scipy.optimize" not in modules and "scipy.sparse" not in modules


def test_a_direct_section_imports_no_table_and_no_design_errors():
    # direct3: the section table (pathlib, the spline evaluator) and the design errors (a
    # dataclass, 1 ms) are imported where read, and a direct curve reads neither
    modules = _modules_after(["section", "--direct", "--ratio", "2", "--p-star", "1"])
    assert "tubenet_cli.physics.rods.section" in modules  # the probe did solve
    unwanted = ("tubenet_cli.physics.tables.section_table", "tubenet_cli.physics.tables.bspline",
                "tubenet_cli.design.errors", "glob")  # fmt: skip
    assert [name for name in unwanted if name in modules] == []


def test_a_design_error_still_exits_1_with_its_problems(monkeypatch, capsys):
    # run() imports DesignError only once something failed: its handler must still apply,
    # and before the last guard's "internal error"
    import tubenet_cli.cli as cli
    from tubenet_cli.design.errors import DesignError, Problem

    def failing(**_):
        raise DesignError([Problem("d.yaml", "network.tubes", "no tubes")])

    monkeypatch.setattr(cli, "main", failing)
    for name in ("PYDANTIC_DISABLE_PLUGINS", "OPENBLAS_NUM_THREADS"):  # run() sets them
        monkeypatch.setenv(name, os.environ.get(name, ""))
    try:
        with pytest.raises(SystemExit) as exit_info:
            cli.run()
    finally:  # run() is the process's last call: give the test process its collector back
        gc.unfreeze()
        gc.enable()
    assert exit_info.value.code == 1
    err = capsys.readouterr().err
    assert "no tubes" in err and "d.yaml" in err and "internal error" not in err

"""The hostile corpus: every file in tests/hostile/ is a case with its expected outcome.

A ``.yaml`` file is a design run through ``tubenet validate`` (or the
command named by a ``# command: NAME`` second line); a ``.cmd`` file holds
a command line (arguments after ``tubenet``), run from the repository root.
The first line of each reads ``# expect: EXIT FRAGMENT``: the exit code and
a fragment the output (stdout and stderr) must contain. No case may print a
traceback. Add a file here whenever a bug is found.

A ``.cmd`` file may write into a fresh folder, ``{tmp}`` in its command line;
its further lines say what that folder holds before and after the run:
``# copy: SRC NAME`` (a repository file copied in first), ``# absent: NAME``
(not written: a refused or failed command writes nothing), ``# unchanged: NAME``
(an input never written over). Inputs under ``tests/hostile/data/`` are not
cases themselves.
"""

from __future__ import annotations

import re
import shlex
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from tubenet_cli.cli import main

ROOT = Path(__file__).resolve().parent.parent
HOSTILE = sorted((ROOT / "tests" / "hostile").glob("*.yaml")) + sorted(
    (ROOT / "tests" / "hostile").glob("*.cmd")
)


def expectation(path: Path, tmp: Path | None = None) -> tuple[int, str, list[str]]:
    lines = path.read_text().splitlines()
    match = re.match(r"# expect: (\d+) (.+)$", lines[0])
    assert match, f"{path} lacks an '# expect: EXIT FRAGMENT' first line"
    if path.suffix == ".cmd":
        args = [a.replace("{tmp}", str(tmp)) for a in shlex.split(lines[1])]
    else:
        command = re.match(r"# command: (\S+)", lines[1]) if len(lines) > 1 else None
        args = [command.group(1) if command else "validate", f"tests/hostile/{path.name}"]
    return int(match.group(1)), match.group(2), args


def test_the_corpus_covers_the_issue():
    assert len(HOSTILE) >= 120  # issue 21 (and 22's error style) added 75


def _directives(path: Path, name: str) -> list[list[str]]:
    """The ``# NAME: ...`` lines of a ``.cmd`` case, split into words."""
    if path.suffix != ".cmd":
        return []
    lines = path.read_text().splitlines()[2:]
    return [shlex.split(line.split(":", 1)[1]) for line in lines if line.startswith(f"# {name}:")]


@pytest.mark.parametrize("path", HOSTILE, ids=lambda p: p.name)
def test_hostile_case(path, monkeypatch, tmp_path):
    monkeypatch.chdir(ROOT)
    for source, name in _directives(path, "copy"):
        shutil.copy(ROOT / source, tmp_path / name)
    before = {name: (tmp_path / name).read_bytes() for (name,) in _directives(path, "unchanged")}
    code, fragment, args = expectation(path, tmp_path)
    result = CliRunner().invoke(main, args)
    output = result.output
    assert "Traceback" not in output and not isinstance(result.exception, AssertionError)
    assert result.exit_code == code, output
    assert fragment in output, output
    assert " internal error" not in output and result.exit_code != 70, output
    for (name,) in _directives(path, "absent"):
        assert not (tmp_path / name).exists(), f"{name} written: {output}"
    for name, data in before.items():
        assert (tmp_path / name).read_bytes() == data, f"{name} written over: {output}"
    assert not [p.name for p in tmp_path.iterdir() if p.name.startswith(".")], "temporary left"


DESIGN_FILES = sorted((ROOT / "tests" / "hostile").glob("*.yaml")) + sorted(
    (ROOT / "designs").glob("*.yaml")
)


@pytest.mark.parametrize("path", DESIGN_FILES, ids=lambda p: p.name)
def test_validate_refuses_exactly_what_gcode_refuses(path, tmp_path):
    runner = CliRunner()
    validate = runner.invoke(main, ["validate", str(path)])
    gcode = runner.invoke(main, ["gcode", str(path), "-o", str(tmp_path / "out.gcode")])
    assert (validate.exit_code == 0) == (gcode.exit_code == 0), (validate.output, gcode.output)
    assert (tmp_path / "out.gcode").exists() == (gcode.exit_code == 0)

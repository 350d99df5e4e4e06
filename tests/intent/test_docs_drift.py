"""What the help and the written designs point at exists: paths in `design --help`, `$schema`."""

from __future__ import annotations

import re
from pathlib import Path

from click.testing import CliRunner

from tubenet_cli.cli import main
from tubenet_cli.intent.document import rebase_schema

ROOT = Path(__file__).resolve().parents[2]
LINE = "# yaml-language-server: $schema=../../tubenet-design.schema.json\nformat: 1\n"


def test_every_design_path_in_the_help_exists():
    for command in ("design", "predict", "load", "validate"):
        text = CliRunner().invoke(main, [command, "--help"]).output
        for path in re.findall(r"designs/[\w/.-]+\.yaml", text):
            if "-o " + path not in text:  # an output the example writes need not exist
                assert (ROOT / path).is_file(), (command, path)


def _target(text: str, folder: Path) -> Path:
    (found,) = re.findall(r"\$schema=(\S+)", text)
    return (folder / found).resolve()


def test_schema_line_points_at_the_schema_from_the_output(tmp_path):
    goal = ROOT / "designs" / "goals" / "lifter.yaml"
    schema = (ROOT / "tubenet-design.schema.json").resolve()
    out = tmp_path / "sub" / "d.yaml"
    assert _target(rebase_schema(LINE, str(goal), str(out.parent)), out.parent) == schema
    url = "# yaml-language-server: $schema=https://x/s.json\n"
    assert rebase_schema(url, str(goal), str(tmp_path)) == url

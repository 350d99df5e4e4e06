"""Each file in tests/broken/ names, on its first line, the message it must produce."""

import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from tubenet_cli.cli import main

BROKEN = sorted((Path(__file__).parent.parent / "broken").glob("*.yaml"))


def expectation(path: Path) -> tuple[str, str, str]:
    match = re.match(r"# expect: (\S+) (\S*): (.*)$", path.read_text().splitlines()[0])
    assert match, f"{path} lacks an '# expect: LINE:COL PATH: MESSAGE' first line"
    return match.group(1), match.group(2), match.group(3)


def test_there_are_broken_designs():
    assert len(BROKEN) >= 12


@pytest.mark.parametrize("path", BROKEN, ids=lambda p: p.stem)
def test_broken_design_gives_its_message(path):
    where, key, message = expectation(path)
    result = CliRunner().invoke(main, ["validate", str(path)])
    assert result.exit_code == 1, result.output
    assert "Traceback" not in result.output
    prefix = str(path) if where == "-" else f"{path}:{where}"
    expected = f"{prefix}: {key}: {message}" if key else f"{prefix}: {message}"
    assert expected in result.output, result.output


def test_all_errors_of_a_file_in_one_run(tmp_path):
    text = (Path(__file__).parent.parent.parent / "designs" / "paper-12-tubes.yaml").read_text()
    text = text.replace('length: "150 mm"', "length: 150").replace('"5 kPa"', '"-5 kPa"')
    text = text.replace("seam_width:", "seam_widht:")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    result = CliRunner().invoke(main, ["validate", str(bad)])
    assert result.exit_code == 1
    for key in ("network.length", "pressures.values[0]", "network.seam_widht"):
        assert f": {key}: " in result.output, result.output

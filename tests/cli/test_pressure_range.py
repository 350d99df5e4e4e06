"""One range check for every pressure: in the file (values or sweep), from `-p`, in `load -p`.

And `-p` makes the file's `pressures:` optional.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from tubenet_cli.cli import main
from tubenet_cli.design import load_design
from tubenet_cli.design.checks import P_STAR_RANGE

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "designs" / "paper-12-tubes.yaml"
HIGH = "100000 kPa"  # P* = P W^3 / B+ far above 1e4 for the paper's 15 mm tubes


def _pressures_replaced(tmp_path: Path, block: str) -> Path:
    text = PAPER.read_text()
    text = re.sub(r"^pressures:\n(  .*\n)+", block, text, flags=re.M)
    out = tmp_path / "d.yaml"
    out.write_text(text)
    return out


def _p_star(text: str) -> float:
    """The highest P* the warnings name."""
    return max(float(v) for v in re.findall(r"gives P\* = ([0-9.e+]+) on", text))


def test_the_reference_p_star_is_beyond_the_range():
    design = load_design(PAPER)
    assert max(t.p_star(1e8) for t in design.network.tubes) > P_STAR_RANGE[1]


@pytest.mark.parametrize(
    "block",
    [
        f'pressures:\n  values: ["{HIGH}"]\n',
        f'pressures:\n  sweep: {{from: "10 kPa", to: "{HIGH}", steps: 3}}\n',
    ],
    ids=["values", "sweep"],
)
def test_the_file_and_the_option_give_the_same_warning(tmp_path, block):
    runner = CliRunner()
    in_file = runner.invoke(main, ["predict", str(_pressures_replaced(tmp_path, block))])
    by_option = runner.invoke(main, ["predict", str(PAPER), "-p", HIGH.replace(" ", "")])
    assert in_file.exit_code == 0 and by_option.exit_code == 0, by_option.stderr
    assert "pressures: " in in_file.stderr and "warning: --pressure: " in by_option.stderr
    design = load_design(PAPER)
    expected = max(t.p_star(1e8) for t in design.network.tubes)
    for result in (in_file, by_option):
        assert "beyond the model's P* <= 10000" in result.stderr
        assert _p_star(result.stderr) == pytest.approx(expected, rel=1e-2)


def test_a_pressure_inside_the_range_is_not_warned():
    result = CliRunner().invoke(main, ["predict", str(PAPER), "-p", "10kPa"])
    assert result.exit_code == 0 and "beyond the model" not in result.stderr


def test_load_checks_its_pressure_too():
    args = ["load", str(ROOT / "designs" / "finger.yaml"), "-p", HIGH.replace(" ", ""), "-f", "0N"]
    result = CliRunner().invoke(main, args)
    assert "warning: --pressure: " in result.stderr and "beyond the model's P*" in result.stderr


def test_pressure_option_makes_the_pressures_key_optional(tmp_path):
    design = _pressures_replaced(tmp_path, "")
    assert "pressures" not in design.read_text()
    runner = CliRunner()
    assert runner.invoke(main, ["validate", str(design)]).exit_code == 0
    result = runner.invoke(main, ["predict", str(design), "-p", "10kPa", "--json"])
    assert result.exit_code == 0, result.stderr
    assert '"pressure_kpa": 10.0' in result.stdout
    refused = runner.invoke(main, ["predict", str(design)])
    assert refused.exit_code == 2 and "give --pressure" in refused.stderr

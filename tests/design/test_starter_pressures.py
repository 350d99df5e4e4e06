"""The starter from `tubenet init` predicts, at its own pressures, a shape it can reach.

No warning the user cannot act on: below its closure and its sheets' slenderness limit.
"""

from __future__ import annotations

import json

from click.testing import CliRunner

from tubenet_cli.cli import main


def test_the_starter_curls_without_a_warning(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    runner = CliRunner()
    assert runner.invoke(main, ["init", "first"]).exit_code == 0
    result = runner.invoke(main, ["predict", "first.yaml", "--json"])
    assert result.exit_code == 0, result.stderr
    assert "warning" not in result.stderr
    data = json.loads(result.stdout)
    assert data["warnings"] == []
    nets = [p["network"] for p in data["pressures"]]
    assert not any(n["closes_on_itself"] for n in nets)
    # it does curl: the highest pressure takes the end-to-end length below half the width
    assert nets[-1]["shrink_ratio"] < 0.5 < nets[0]["shrink_ratio"]
    assert data["slender_pressure_kpa"] > max(p["pressure_kpa"] for p in data["pressures"])

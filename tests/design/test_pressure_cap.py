"""The pressure cap: 100 000 pressures accepted (a 100 000-step sweep), one more refused."""

from __future__ import annotations

from pathlib import Path

import yaml

from tubenet_cli.design.loader import load_design
from tubenet_cli.design.pressure_limits import MAX_PRESSURES, pressure_findings

ROOT = Path(__file__).resolve().parents[2]


def _design_with(tmp_path: Path, pressures: dict) -> Path:
    data = yaml.safe_load((ROOT / "designs" / "grab-release.yaml").read_text())
    data["pressures"] = pressures
    path = tmp_path / "swept.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_the_cap_is_100_000():
    assert MAX_PRESSURES == 100_000


def test_a_100_000_step_sweep_loads_and_passes_the_cap(tmp_path):
    sweep = {"from": "5 kPa", "to": "400 kPa", "steps": 100_000, "spacing": "log"}
    design = load_design(_design_with(tmp_path, {"sweep": sweep}))
    assert len(design.pressures) == 100_000
    assert not [f for f in pressure_findings(design, design.pressures) if "at most" in f.message]


def test_one_pressure_more_is_refused(tmp_path):
    sweep = {"from": "5 kPa", "to": "400 kPa", "steps": 100_000, "spacing": "log"}
    design = load_design(_design_with(tmp_path, {"sweep": sweep}))
    found = pressure_findings(design, [*design.pressures, 450e3])
    assert [f.severity for f in found] == ["error"]
    assert "100001 pressures: one run predicts at most 100000" in found[0].message

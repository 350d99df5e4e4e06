"""The slenderness advice depends on whether the sheet was measured.

A library sheet: "measure B and t of this sheet"; the user's own entry (from
`tubenet measure`, in `materials:` or a `materials_file`): no such advice.
"""

from __future__ import annotations

import json
from pathlib import Path

from click.testing import CliRunner

from tubenet_cli.cli import main
from tubenet_cli.design import load_design
from tubenet_cli.network.validity import measured_faces

DESIGNS = Path(__file__).resolve().parents[2] / "designs"
MEASURE = "measure B and t of this sheet"


def _slender(name: str) -> list[dict]:
    result = CliRunner().invoke(main, ["predict", str(DESIGNS / name), "--json"])
    assert result.exit_code == 0, result.stderr
    return [w for w in json.loads(result.stdout)["warnings"] if w["code"] == "slender-sheet"]


def test_library_sheets_are_told_to_measure():
    assert measured_faces(load_design(DESIGNS / "gripper.yaml")) == frozenset()
    warnings = _slender("gripper.yaml")
    assert warnings and all(MEASURE in w["message"] for w in warnings)


def test_measured_sheets_are_not():
    assert measured_faces(load_design(DESIGNS / "measured-sheets.yaml")) == {"recto", "verso"}
    warnings = _slender("measured-sheets.yaml")
    assert warnings
    for w in warnings:
        assert MEASURE not in w["message"] and "narrower tubes" in w["message"]

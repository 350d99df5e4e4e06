"""Tables that fit: split to the width, every number whole, keys repeated; section and materials."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from tubenet_cli.cli import main
from tubenet_cli.cli.tables import render
from tubenet_cli.table_spec import TableSpec

WIDTHS = ["80", "120", "200"]


def _lines(text):
    return text.splitlines()


def test_a_wide_table_is_split_with_its_keys_repeated():
    headers = ("P\n(kPa)", "tube") + tuple(f"column {i}\n(unit)" for i in range(12))
    rows = tuple((f"{p}", "0-3") + tuple(f"{p * 1000 + i:.6g}" for i in range(12)) for p in (1, 2))
    spec = TableSpec("demo", headers, rows, keys=2, left=(1,))
    text = render([spec], (40, False))
    assert max(len(line) for line in _lines(text)) <= 40
    titles = [line for line in _lines(text) if line.startswith("demo")]
    assert len(titles) > 2 and titles[0] == f"demo (1/{len(titles)})"
    for p in (1, 2):
        cells = []
        for line in _lines(text):
            tokens = line.split()
            if tokens[:2] == [str(p), "0-3"]:  # the keys open every part's row
                cells += tokens[2:]
        assert cells == [f"{p * 1000 + i:.6g}" for i in range(12)]
    one = render([spec], (None, False))
    assert "demo\n" in one and "(1/" not in one  # wide: one piece


@pytest.mark.parametrize("columns", WIDTHS)
def test_section_table_fits(columns):
    args = ["section", "-r", "100", "--p-star-range", "1e-3:1e4:5", "--stiffness", "--contact"]
    result = CliRunner().invoke(main, args, env={"COLUMNS": columns})
    assert result.exit_code == 0, result.output
    assert max(len(line) for line in _lines(result.stdout)) <= int(columns)
    assert "…" not in result.stdout
    rows = json.loads(CliRunner().invoke(main, [*args, "--json"]).stdout)
    for row in rows:
        line = next(
            ln for ln in _lines(result.stdout) if ln.split()[:1] == [f"{row['p_star']:.4g}"]
        )
        assert line.split()[1:7] == [  # the contact columns (issue 9) follow
            f"{row['phi_deg']:.4f}",
            f"{row['w_eff']:.5f}",
            f"{row['h_eff']:.5f}",
            f"{row['kappa0']:.5f}",
            row["regime"],
            f"{row['stiffness']:.4f}",
        ]


def test_section_json_keys_carry_units():
    rows = json.loads(
        CliRunner().invoke(main, ["section", "-r", "10", "--p-star", "100", "--json"]).stdout
    )
    row = rows[0]
    assert row["phi_rad"] == row["phi"] and row["phi_deg"] == pytest.approx(
        row["phi"] * 180 / 3.141592653589793, rel=1e-15
    )
    assert row["w_eff_over_w"] == row["w_eff"] and row["h_eff_over_w"] == row["h_eff"]
    assert row["kappa0_w"] == row["kappa0"]
    assert 0.5 < row["phi_rad"] < 1.2  # radians, not degrees


@pytest.mark.parametrize("columns", WIDTHS)
def test_materials_table_fits(columns):
    result = CliRunner().invoke(main, ["materials"], env={"COLUMNS": columns})
    assert result.exit_code == 0
    assert max(len(line) for line in _lines(result.stdout)) <= int(columns)
    assert "…" not in result.stdout
    entries = json.loads(CliRunner().invoke(main, ["materials", "--json"]).stdout)
    for m in entries:
        weld = "yes" if m["weldable"] else "patch"  # a table row, not a wrapped note line
        (line,) = [ln for ln in _lines(result.stdout) if ln.split()[:2] == [m["name"], weld]]
        assert line.split()[2:] == [
            f"{m['bending_stiffness_mNm']:.4g}",
            f"{100 * m['bending_stiffness_relative_uncertainty']:.3g}",
            f"{m['thickness_um']:.4g}",
        ]
    flat = " ".join(result.stdout.split())
    assert all(" ".join(m["source"].split()) in flat for m in entries)  # sources kept, wrapped


def test_materials_wide_and_file_output(tmp_path):
    wide = CliRunner().invoke(main, ["materials", "--wide"], env={"COLUMNS": "80"})
    assert max(len(line) for line in _lines(wide.stdout)) > 120  # one row per material
    target = tmp_path / "m.json"
    assert CliRunner().invoke(main, ["materials", "-o", str(target)]).exit_code == 0
    entries = json.loads(target.read_text())
    assert entries[0]["bending_stiffness_mNm"] == entries[0]["bending_stiffness_mNm"]
    assert any(len(repr(e["bending_stiffness_mNm"])) > 8 for e in entries)  # not rounded
    text = tmp_path / "m.txt"
    assert CliRunner().invoke(main, ["materials", "-o", str(text)]).exit_code == 0
    assert max(len(line) for line in _lines(text.read_text())) <= 100


def test_cells_and_lines_are_text_not_markup():
    spec = TableSpec("t", ("name", "n"), (("[bold]x[/bold] [1]", "2"),), left=(0,))
    text = render([spec], (80, False), ["see [1] and [red]this[/red]"])
    assert "[bold]x[/bold] [1]" in text and "see [1] and [red]this[/red]" in text

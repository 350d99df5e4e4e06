"""`tubenet section --contact`: the JSON/table contract of the rod model with contact."""

import json
import math

import pytest
from click.testing import CliRunner

from tubenet_cli.cli import main

CONTACT_KEYS = ("in_contact", "phi_with_contact", "w_eff_with_contact", "h_eff_with_contact",
                "contact_length", "contact_force")  # fmt: skip


def _run(*args):
    res = CliRunner().invoke(main, ["section", *args])
    assert res.exit_code == 0, res.output
    return res


def test_contact_json_keys_and_free_values_before_contact():
    args = ["--ratio", "10", "--seam-ratio", "0.05", "--contact", "--stiffness", "--json"]
    rows = json.loads(_run(*args, "--p-star", "100", "--p-star", "1e4").stdout)
    plain = json.loads(_run("--ratio", "10", "--stiffness", "--json", "--p-star", "100",
                            "--p-star", "1e4").stdout)  # fmt: skip
    for row, old in zip(rows, plain, strict=True):
        assert {k: row[k] for k in old} == old  # every current key kept, same values
        for key in (*CONTACT_KEYS, "stiffness_with_contact", "contact_opening_angle"):
            assert key in row
    before, after = rows
    assert before["in_contact"] is False
    assert (before["phi_with_contact"], before["w_eff_with_contact"], before["h_eff_with_contact"],
            before["stiffness_with_contact"]) == (before["phi"], before["w_eff"],
                                                  before["h_eff"], before["stiffness"])  # fmt: skip
    assert before["contact_force"] == 0.0 and before["contact_opening_angle"] is None
    assert after["in_contact"] is True and after["contact_kind"] == "segment"
    assert after["phi_with_contact"] < after["phi"]
    assert after["contact_force"] > 0 and after["contact_length"] > 0
    assert after["stiffness_with_contact"] > after["stiffness"]
    assert 0 < after["contact_opening_angle"] < math.pi / 2
    assert after["contact_diagnostics"]["penetration"] < 1e-8


def test_contact_table_columns_and_plot(tmp_path):
    out = tmp_path / "c.svg"
    args = ["-r", "100", "--contact", "--p-star", "20", "--p-star", "300", "--wide"]
    res = _run(*args, "--plot", str(out))
    assert "φ_c" in res.stdout and "L_c/W" in res.stdout
    assert "segment" in res.stdout and "none" in res.stdout
    assert out.read_text().count("<path") > 10


def test_contact_reads_the_table_unless_direct():
    args = ["--ratio", "30", "--seam-ratio", "0.07", "--contact", "--json", "--p-star", "500"]
    table, direct = json.loads(_run(*args).stdout)[0], json.loads(_run(*args, "--direct").stdout)[0]
    assert table["contact_source"] == "table" and direct["contact_source"] == "direct"
    assert "contact_diagnostics" not in table and "contact_diagnostics" in direct
    assert table["phi_with_contact"] == pytest.approx(direct["phi_with_contact"], abs=1e-5)
    assert table["w_eff_with_contact"] == pytest.approx(direct["w_eff_with_contact"], abs=1e-5)
    assert table["phi_with_contact"] != direct["phi_with_contact"]

"""`tubenet section` through click's runner."""

import json

from click.testing import CliRunner

from tubenet_cli.cli import main


def test_json_output_has_the_documented_keys():
    res = CliRunner().invoke(
        main, ["section", "--ratio", "10", "--p-star", "0.1", "--p-star", "100", "--json"]
    )
    assert res.exit_code == 0, res.output
    rows = json.loads(res.stdout)
    assert len(rows) == 2
    for key in ("ratio", "p_star", "phi", "w_eff", "h_eff", "kappa0", "regime"):
        assert key in rows[0]
    assert rows[1]["phi"] > rows[0]["phi"] > 0


def test_range_contact_stiffness_table_and_direct():
    args = ["section", "-r", "100", "--p-star-range", "1:1000:4", "--contact", "--stiffness"]
    res = CliRunner().invoke(main, args + ["--direct"])
    assert res.exit_code == 0, res.output
    assert "contact onset" in res.stdout and "K_eff" in res.stdout and "rod-string" in res.stdout


def test_bad_point_exits_non_zero_without_traceback():
    res = CliRunner().invoke(main, ["section", "--ratio", "0.5", "--p-star", "1"])
    assert res.exit_code != 0
    assert "r = 0.5" in res.stderr and "Traceback" not in res.stderr + res.stdout


def test_plot_writes_an_svg(tmp_path):
    out = tmp_path / "s.svg"
    res = CliRunner().invoke(
        main, ["section", "-r", "5", "--p-star", "1", "--p-star", "50", "--plot", str(out)]
    )
    assert res.exit_code == 0, res.output
    assert out.read_text().lstrip().startswith("<?xml")


def test_direct_json_reports_solver_diagnostics():
    args = ["section", "-r", "800", "--p-star", "1e4", "--json", "--direct"]
    res = CliRunner().invoke(main, args)
    assert res.exit_code == 0, res.output
    diagnostics = json.loads(res.stdout)[0]["diagnostics"]
    assert diagnostics["residual"] < 1e-8
    assert diagnostics["nodes"] > 20 and diagnostics["continuation_steps"] > 1


def test_contact_plot_writes_a_png_with_the_contact_outlines(tmp_path):
    out = tmp_path / "c.png"
    args = ["section", "-r", "10", "--p-star", "1", "--p-star", "300", "--contact"]
    res = CliRunner().invoke(main, [*args, "--plot", str(out)])
    assert res.exit_code == 0, res.output
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert f"wrote {out}" in res.stderr

"""`tubenet predict`: table, --json round trip, --csv, --plot, --pressure, every designs/*.yaml."""

from __future__ import annotations

import csv
import io
import json
import math
import re
from pathlib import Path

import pytest
from click.testing import CliRunner

import tubenet_cli.cli.predict_cmd as predict_cmd
from tests.factories import MM, make_design, make_tubes
from tubenet_cli.cli import main
from tubenet_cli.design.radial import is_radial_file
from tubenet_cli.network.prediction_report import cell

DESIGNS = [
    p
    for p in sorted((Path(__file__).resolve().parents[2] / "designs").glob("*.yaml"))
    if not is_radial_file(str(p))  # radial designs: tests/radial
]


@pytest.fixture
def factory(monkeypatch, tmp_path):
    """A 12-tube r = 10 factory design behind a dummy path."""
    tubes = make_tubes([15 * MM] * 12, patch_faces=["verso"], patch_b=10e-3)
    design = make_design(tubes=tubes, pressures=(5e3, 20e3, 60e3, 400e3))
    monkeypatch.setattr(predict_cmd, "load_or_exit", lambda path: design)
    path = tmp_path / "factory.yaml"
    path.write_text("# factory design\n")
    return str(path)


def run(*args):
    result = CliRunner().invoke(main, ["predict", *args], catch_exceptions=False)
    return result


TUBE_KEYS = [
    "p_star",
    "phi_deg",
    "phi_used_deg",
    "curls_to",
    "w_eff_mm",
    "h_eff_mm",
    "curvature_per_m",
    "k_junction_n_m_per_rad_m",
]
NET_KEYS = [
    "curvature_per_m",
    "radius_mm",
    "max_curvature_per_m",
    "shrink_ratio",
    "end_to_end_mm",
    "k_seam_min_n_m_per_rad_m",
]


def _four(value):
    return float(f"{value:.4g}")


def test_json_is_not_rounded(factory):
    data = json.loads(run(factory, "--json").stdout)
    values = [t["phi_deg"] for e in data["pressures"] for t in e["tubes"]]
    values += [e["network"]["radius_mm"] for e in data["pressures"] if e["network"]["radius_mm"]]
    assert any(v != _four(v) for v in values)  # more than 4 significant digits survive
    line = data["pressures"][1]["network"]["centre_line_mm"]
    assert len(line) == 13 and all(len(point) == 2 for point in line)


def _number(text):
    try:
        float(text)
    except ValueError:
        return False
    return True


def parse_tables(text):
    """{section: {row key: tokens}}: a row's cells gathered over the split parts, in order."""
    out, section = {}, None
    for line in text.splitlines():
        title = re.match(r"^\S.*: (tubes|network|helix zones)( \(\d+/\d+\))?$", line)
        if title:
            section, keys = title.group(1), 2 if title.group(1) != "network" else 1
            continue
        tokens = line.split()
        if section and tokens and _number(tokens[0]):
            out.setdefault(section, {}).setdefault(tuple(tokens[:keys]), []).extend(tokens[keys:])
    return out


def expected_cells(data):
    tubes, nets = {}, {}
    for entry in data["pressures"]:
        p = cell(entry["pressure_kpa"])
        for t in entry["tubes"]:
            tubes[(p, t["tube"])] = [cell(t[k]) for k in TUBE_KEYS]
        net = entry["network"]
        nets[(p,)] = [cell(net[k]) for k in NET_KEYS] + [
            f"{net['seams_in_contact']}/{net['seams']}",
            "yes" if net["closes_on_itself"] else "no",
        ]
    return tubes, nets


@pytest.mark.parametrize("columns", ["80", "120", "200", "wide"])
def test_json_round_trips_the_table(factory, columns):
    args = [factory] + (["--wide"] if columns == "wide" else [])
    table = CliRunner().invoke(main, ["predict", *args], env={"COLUMNS": columns})
    assert table.exit_code == 0, table.output
    if columns != "wide":
        assert max(len(line) for line in table.stdout.splitlines()) <= int(columns)
    else:
        assert "(1/2)" not in table.stdout  # one piece each
    assert "…" not in table.stdout
    data = json.loads(run(factory, "--json").stdout)
    tubes, nets = expected_cells(data)
    shown = parse_tables(table.stdout)
    seen = set()
    for (p, label), cells in shown["tubes"].items():
        first, _, last = label.partition("-")
        for i in range(int(first), int(last or first) + 1):
            assert cells == tubes[(p, i)]
            seen.add((p, i))
    assert seen == set(tubes)
    assert shown["network"] == nets
    # stdout carries only the JSON: warnings (slenderness, contact) went to stderr or JSON
    assert data["first_contact_kpa"] is not None
    assert {w["code"] for w in data["pressures"][-1]["warnings"]} == {
        "slender-sheet",
        "network-closes",
    }


def test_json_and_csv_carry_full_precision(factory):
    data = json.loads(run(factory, "--json", "-p", "23.456789kPa").stdout)
    tube = data["pressures"][0]["tubes"][0]
    assert tube["p_star"] == 23456.789 * (15 * MM) ** 3 / 10e-3  # P* = P W^3 / B+, unrounded
    assert len(repr(tube["phi_deg"])) > 8  # not cut to 4 digits
    rows = list(csv.DictReader(io.StringIO(run(factory, "--csv", "-p", "23.456789kPa").stdout)))
    assert float(rows[0]["p_star"]) == tube["p_star"]
    assert float(rows[0]["phi_deg"]) == tube["phi_deg"]
    assert data["pressures"][0]["pressure_kpa"] == 23.456789


def test_csv_matches_json(factory):
    rows = list(csv.DictReader(io.StringIO(run(factory, "--csv").stdout)))
    data = json.loads(run(factory, "--json").stdout)
    assert len(rows) == 4 * 12
    for row, (entry, tube) in zip(
        rows, [(e, t) for e in data["pressures"] for t in e["tubes"]], strict=True
    ):
        assert float(row["pressure_kpa"]) == entry["pressure_kpa"]
        assert float(row["phi_deg"]) == tube["phi_deg"]
        assert float(row["shrink_ratio"]) == entry["network"]["shrink_ratio"]


def test_pressure_option_overrides(factory):
    data = json.loads(run(factory, "--json", "--pressure", "80kPa", "-p", "0.3 bar").stdout)
    assert [e["pressure_kpa"] for e in data["pressures"]] == [30.0, 80.0]
    t = data["pressures"][1]["tubes"][0]
    assert t["p_star"] == pytest.approx(80e3 * (15 * MM) ** 3 / 10e-3, rel=1e-3)
    bad = CliRunner().invoke(main, ["predict", factory, "-p", "80"])
    assert bad.exit_code == 2 and "unit" in bad.output


@pytest.mark.parametrize("suffix", [".png", ".svg"])
def test_plot_is_written(factory, tmp_path, suffix):
    target = tmp_path / f"figure{suffix}"
    result = run(factory, "--plot", str(target), "--json")
    assert result.exit_code == 0
    json.loads(result.stdout)  # the plot message is not on stdout
    data = target.read_bytes()
    assert len(data) > 10_000
    assert data.startswith(b"\x89PNG") if suffix == ".png" else b"<svg" in data[:2000]


@pytest.mark.parametrize("path", DESIGNS, ids=[p.name for p in DESIGNS])
def test_every_example_design_predicts(path, monkeypatch):
    import tubenet_cli.network.predict as predict_module

    solve, memo = predict_module.predict_network, {}

    def once(design, pressures=None, **kw):  # the table run reuses the JSON run's prediction
        key = (design.name, None if pressures is None else tuple(pressures))
        if key not in memo:
            memo[key] = solve(design, pressures, **kw)
        return memo[key]

    monkeypatch.setattr(predict_module, "predict_network", once)
    result = CliRunner().invoke(main, ["predict", str(path), "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["pressures"]
    for entry in data["pressures"]:
        for tube in entry["tubes"]:
            assert tube["p_star"] >= 0 and 0 < tube["w_eff_mm"]
            assert math.isfinite(tube["phi_deg"])
        ratio = entry["network"]["shrink_ratio"]
        assert ratio is None or 0 <= ratio <= 1.0 + 1e-9
    table = CliRunner().invoke(main, ["predict", str(path)], env={"COLUMNS": "80"})
    assert table.exit_code == 0, table.output
    assert max(len(line) for line in table.stdout.splitlines()) <= 80
    assert "…" not in table.stdout and "\x1b" not in table.stdout
    # both runs rendered the same prediction (a load target predicts at its own pressure too)
    assert len([key for key in memo if key[1] is None]) == 1


def test_table_mode_keeps_warnings_off_stdout():
    path = Path(__file__).resolve().parents[2] / "designs" / "grab-release.yaml"
    result = CliRunner().invoke(main, ["predict", str(path)])
    assert result.exit_code == 0
    assert "warning" not in result.stdout
    assert "neighbours first touch" in result.stdout
    assert re.search(r"\[tubes-touch\] at [\d.]+ to 400 kPa: seams 1-7: ", result.stderr)
    assert result.stderr.count("[tubes-touch]") == 1


def test_output_format_from_the_extension(factory, tmp_path):
    as_json, as_csv, as_txt = (tmp_path / f"out.{e}" for e in ("json", "csv", "txt"))
    for target in (as_json, as_csv, as_txt):
        assert run(factory, "-o", str(target)).exit_code == 0
    assert json.loads(as_json.read_text())["pressures"]
    assert next(csv.reader(io.StringIO(as_csv.read_text())))[0] == "pressure_kpa"
    assert as_txt.read_text().startswith("test: tubes")
    clash = CliRunner().invoke(main, ["predict", factory, "--json", "-o", str(tmp_path / "x.csv")])
    assert clash.exit_code == 2 and "contradicts" in clash.output
    assert not (tmp_path / "x.csv").exists()
    other = tmp_path / "out.dat"
    assert run(factory, "--csv", "-o", str(other)).exit_code == 0  # no known extension: the flag
    assert other.read_text().startswith("pressure_kpa")


def _run_on_a_pty(args, columns):
    """Run a command with a pseudo-terminal of ``columns`` x 50 as stdout; return (rc, text, err)."""
    import fcntl
    import os
    import pty
    import struct
    import subprocess
    import termios

    leader, follower = pty.openpty()
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 50, columns, 0, 0))
    env = {k: v for k, v in os.environ.items() if k not in ("COLUMNS", "LINES", "NO_COLOR")}
    env["TERM"] = "xterm-256color"
    proc = subprocess.run(args, stdout=follower, stderr=subprocess.PIPE, env=env)
    os.close(follower)
    chunks = []
    while True:
        try:
            chunk = os.read(leader, 65536)
        except OSError:  # EIO once the terminal is drained
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(leader)
    return proc.returncode, b"".join(chunks).decode(), proc.stderr.decode()


def test_file_output_is_plain_and_fixed_width_under_a_terminal(tmp_path):
    """The real CLI with an 80-column pseudo-terminal as stdout (its size set as a terminal's).

    On the terminal: colour, at most 80 columns, every number whole. With -o FILE: no
    escape codes and 100 columns, whatever the terminal.
    """
    import sys

    design = Path(__file__).resolve().parents[2] / "designs" / "paper-12-tubes.yaml"
    target = tmp_path / "table.txt"
    args = [
        sys.executable,
        "-m",
        "tubenet_cli",
        "predict",
        str(design),
        "-p",
        "10kPa",
        "-p",
        "50kPa",
    ]
    rc, on_file_run, err = _run_on_a_pty([*args, "-o", str(target)], 80)
    assert rc == 0, err
    assert on_file_run == ""  # nothing on the terminal but the file
    text = target.read_text()
    assert "\x1b" not in text and "…" not in text
    assert max(len(line) for line in text.splitlines()) <= 100
    rc, on_terminal, err = _run_on_a_pty(args, 80)
    assert rc == 0, err
    assert "\x1b[" in on_terminal  # the terminal itself does get colour...
    plain = re.sub(r"\x1b\[[0-9;]*m", "", on_terminal).replace("\r", "")
    assert max(len(line) for line in plain.splitlines()) <= 80  # ...at its own width
    assert "…" not in plain
    from tubenet_cli.design.loader import load_design
    from tubenet_cli.network.predict import predict_network

    p_star = predict_network(load_design(design), [10e3]).states[0].tubes[0].p_star
    assert f" {cell(p_star)} " in re.sub(r"\s+", " ", plain)  # P* at 10 kPa, whole

"""`tubenet load`: the JSON/CSV contract, table width, plot, forces with units, errors."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from tubenet_cli.cli import main
from tubenet_cli.design.loader import load_design
from tubenet_cli.mechanics import load_network
from tubenet_cli.network.predict import predict_network

ROOT = Path(__file__).resolve().parents[2]
LIFTER = str(ROOT / "designs" / "alternating-lifter.yaml")
FINGER = str(ROOT / "designs" / "finger.yaml")


def run(*args):
    return CliRunner().invoke(main, ["load", *args], catch_exceptions=False)


def test_json_contract_for_pull():
    out = run(
        LIFTER,
        "-p",
        "100kPa",
        "--case",
        "pull",
        "-f",
        "2N",
        "-f",
        "0N",
        "-f",
        "500 gf",
        "--force-range",
        "1N:3N:3",
        "--json",
        "--stroke-fraction",
        "0.8",
    )
    assert out.exit_code == 0, out.output
    data = json.loads(out.stdout)
    for key in ("design", "pressure_kpa", "case", "rows", "linear_stiffness_n_per_mm", "b_eff_n_m"):
        assert key in data
    assert data["design"] == "alternating-lifter" and data["case"] == "pull"
    assert data["pressure_kpa"] == 100.0
    forces = [r["force_n"] for r in data["rows"]]
    assert forces == pytest.approx([2.0, 0.0, 0.5 * 9.80665, 1.0, 2.0, 3.0])
    row_keys = {"force_n", "span_mm", "extension_mm", "tip_mm", "seam_turns_deg", "opened_seams"}
    for row in data["rows"]:
        assert row_keys <= set(row)
        assert len(row["seam_turns_deg"]) == 11 and len(row["tip_mm"]) == 2
    zero = data["rows"][1]
    chain = predict_network(load_design(LIFTER), [100e3]).states[0].chain
    assert zero["span_mm"] == pytest.approx(chain.end_to_end * 1e3, rel=1e-12)
    assert zero["extension_mm"] == 0.0
    assert data["rows"][0]["extension_mm"] > 0
    # full precision: the JSON carries the computed floats unrounded
    result = load_network(load_design(LIFTER), 100e3, "pull", [2.0])
    assert data["rows"][0]["span_mm"] == result.rows[0].span * 1e3
    assert data["stroke_force_n"] > 0 and data["b_eff_n_m"] is None  # alternating: no single curl


def test_cantilever_tip_and_csv():
    out = run(
        FINGER,
        "-p",
        "40kPa",
        "--case",
        "cantilever",
        "-f",
        "0N",
        "-f",
        "20gf",
        "--direction",
        "90",
        "--json",
    )
    data = json.loads(out.stdout)
    first, second = data["rows"]
    assert (first["tip_mm"][0] ** 2 + first["tip_mm"][1] ** 2) ** 0.5 == pytest.approx(
        first["span_mm"], rel=1e-12
    )
    assert second["tip_mm"][1] > first["tip_mm"][1]  # pushed towards +y
    assert data["direction_deg"] == pytest.approx(90.0)
    text = run(
        FINGER,
        "-p",
        "40kPa",
        "--case",
        "cantilever",
        "-f",
        "0N",
        "-f",
        "20gf",
        "--direction",
        "90",
        "--csv",
    ).stdout
    rows = list(csv.DictReader(io.StringIO(text)))
    assert [float(r["span_mm"]) for r in rows] == [r["span_mm"] for r in data["rows"]]
    assert float(rows[1]["tip_y_mm"]) == second["tip_mm"][1]


def test_table_fits_80_columns_and_notes_go_to_stderr():
    out = CliRunner().invoke(
        main,
        [
            "load",
            LIFTER,
            "-p",
            "50kPa",
            "--force-range",
            "0N:10N:6",
            "--case",
            "cantilever",
            "--self-weight",
        ],
    )
    assert out.exit_code == 0, out.output
    assert max(len(line) for line in out.stdout.splitlines()) <= 80
    assert "note:" not in out.stdout and "note: self-weight" in out.stderr
    assert "linear stiffness" in out.stdout


def test_plot_is_written(tmp_path):
    target = tmp_path / "lifter.svg"
    out = run(LIFTER, "-p", "50kPa", "--force-range", "0N:5N:4", "--plot", str(target))
    assert out.exit_code == 0
    assert target.read_text().lstrip().startswith("<?xml")


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["-p", "50kPa", "-f", "2 furlongs"], "unknown unit"),
        (["-p", "50kPa", "-f", "2"], "without a unit"),
        (["-p", "50kPa", "-f", "-1N"], "force >= 0"),
        (["-p", "50kPa"], "give --force"),
        (["-p", "50kPa", "--force-range", "0N:1N"], "LO:HI:N"),
        (["-p", "50kPa", "-f", "1N", "--json", "--csv"], "one of --json and --csv"),
        (
            ["-p", "50kPa", "-f", "1N", "--case", "cantilever", "--stroke-fraction", "0.5"],
            "needs --case pull",
        ),
        (["-p", "50kPa", "-f", "1N", "--direction", "30"], "needs --case cantilever"),
        (["-p", "50kPa", "-f", "1N", "--gravity", "0"], "needs --self-weight"),
    ],
)
def test_errors_are_clean(args, message):
    out = CliRunner().invoke(main, ["load", LIFTER, *args])
    assert out.exit_code != 0
    assert message in out.output
    assert "Traceback" not in out.output


def test_self_weight_without_densities_names_the_key(tmp_path):
    design = tmp_path / "custom.yaml"
    text = (
        Path(FINGER)
        .read_text()
        .replace(
            "  recto: tpu-nylon-160",
            '  recto: {bending_stiffness: "0.2 mN*m", thickness: "160 um"}',
        )
    )
    design.write_text(text)
    out = CliRunner().invoke(
        main, ["load", str(design), "-p", "40kPa", "-f", "0N", "--self-weight"]
    )
    assert out.exit_code == 1
    assert "custom.yaml" in out.output and "sheets.recto" in out.output
    assert "Traceback" not in out.output


def test_opened_seams_are_shown_as_ranges():
    from tubenet_cli.mechanics.load_report import _ranges

    assert _ranges([1, 2, 3, 7]) == "1-3, 7"
    assert _ranges([1, 3, 4, 5, 9, 10]) == "1, 3-5, 9-10"
    assert _ranges([]) == "-"


def test_output_file_format_from_its_extension(tmp_path):
    target = tmp_path / "lifter.json"
    out = run(LIFTER, "-p", "50kPa", "-f", "1N", "-o", str(target))
    assert out.exit_code == 0 and out.stdout == ""
    assert json.loads(target.read_text())["rows"][0]["force_n"] == 1.0


def test_the_table_splits_to_fit_the_width_and_wide_draws_it_whole():
    args = ["load", FINGER, "-p", "30kPa", "--case", "cantilever", "--force-range", "0N:0.2N:3"]
    narrow = CliRunner().invoke(main, args, env={"COLUMNS": "40"})
    assert narrow.exit_code == 0, narrow.output
    table = narrow.stdout.split("flat length")[0]
    assert max(len(line) for line in narrow.stdout.splitlines()) <= 40
    assert "(1/2)" in table and "(2/2)" in table and "(3/" not in table
    assert table.count("(N)") == 2  # the force column repeated in every part
    assert "work" in table.split("(2/2)")[1] and "span" in table.split("(2/2)")[0]
    wide = CliRunner().invoke(main, [*args, "--wide"], env={"COLUMNS": "40"})
    assert wide.exit_code == 0, wide.output
    (title,) = [line for line in wide.stdout.splitlines() if line.startswith("finger: 30 kPa")]
    assert title == "finger: 30 kPa, cantilever at -90 deg"
    header = wide.stdout.splitlines()[2]
    assert header.split() == ["F", "span", "extension", "tip", "x", "tip", "y", "work", "opened"]

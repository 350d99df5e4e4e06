"""`gcode` writes every requested output or none; the header and the design rules of issue 25.

- a preview that cannot be written leaves no G-code behind (and an existing
  G-code file untouched), like ``predict``;
- ``zero: homed`` with ``rig.origin`` is refused with a message naming the key;
- seam pressure and welds off the sheets warn in ``validate`` and ``predict``.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from click.testing import CliRunner

from tests.factories import MM, make_design
from tubenet_cli.cli import main
from tubenet_cli.fabrication.plausibility import SEAM_PRESSURE, pressure_problems, weld_problems
from tubenet_cli.fabrication.seams import seam_pattern

ROOT = Path(__file__).resolve().parents[2]
FINGER = str(ROOT / "designs" / "finger.yaml")


def test_a_failed_preview_writes_no_gcode(tmp_path):
    out = tmp_path / "ok.gcode"
    result = CliRunner().invoke(
        main, ["gcode", FINGER, "-o", str(out), "--preview", str(tmp_path / "no" / "p.svg")]
    )
    assert result.exit_code == 1 and "cannot write" in result.stderr
    assert not out.exists() and list(tmp_path.iterdir()) == []  # no temporary file left
    out.write_text("the previous job\n")
    CliRunner().invoke(main, ["gcode", FINGER, "-o", str(out), "--preview", "/proc/x/p.png"])
    assert out.read_text() == "the previous job\n"
    stdout = CliRunner().invoke(main, ["gcode", FINGER, "--preview", str(tmp_path / "n" / "p.svg")])
    assert stdout.exit_code == 1 and stdout.stdout == ""  # no G-code on stdout either


def test_both_outputs_are_written_when_both_can_be(tmp_path):
    out, preview = tmp_path / "ok.gcode", tmp_path / "p.svg"
    result = CliRunner().invoke(main, ["gcode", FINGER, "-o", str(out), "--preview", str(preview)])
    assert result.exit_code == 0, result.stderr
    assert out.read_text().startswith("; tubenet") and 'id="zero"' in preview.read_text()


def test_homed_with_an_origin_is_refused(tmp_path):
    text = (ROOT / "designs" / "homed-firmware.yaml").read_text()
    bad = tmp_path / "homed-origin.yaml"
    bad.write_text(text.replace("rig:\n", 'rig:\n  origin: ["30 mm", "20 mm"]\n'))
    result = CliRunner().invoke(main, ["validate", str(bad)])
    assert result.exit_code == 1
    assert "homed-origin.yaml:21:11: rig.origin: zero: homed places" in result.output
    gcode = CliRunner().invoke(main, ["gcode", str(bad)])
    assert gcode.exit_code == 1 and gcode.stdout == ""


def test_a_pressure_above_what_seams_hold_warns_with_its_source():
    design = make_design(n=3, pressures=(50e3, 150e3))
    (problem,) = pressure_problems(design)
    assert problem.severity == "warning" and problem.path == "pressures"
    assert "150 kPa is above 100 kPa" in problem.message
    assert design.recto.name in problem.message and "about 1 bar" in problem.message
    assert pressure_problems(make_design(n=3, pressures=(50e3, SEAM_PRESSURE))) == []
    custom = replace(design, recto=replace(design.recto, name="custom"))
    assert "tubenet's judgement" in pressure_problems(custom)[0].message


def test_validate_and_predict_print_the_pressure_warning():
    helix = str(ROOT / "designs" / "helix.yaml")  # up to 120 kPa
    for command, stream in ((["validate", helix], "stdout"), (["predict", helix], "stderr")):
        result = CliRunner().invoke(main, command)  # validate reports on stdout, predict warns
        assert result.exit_code == 0, result.stderr
        assert "warning: pressures: 120 kPa is above 100 kPa" in getattr(result, stream)
    quiet = CliRunner().invoke(main, ["validate", FINGER])  # 80 kPa
    assert quiet.exit_code == 0 and "kPa is above" not in quiet.output


def test_a_weld_outside_every_sheet_outline_warns():
    base = make_design(n=3)
    far = ((20 * MM, -300 * MM), (120 * MM, -300 * MM))  # far below the cut outline
    near = ((20 * MM, 5 * MM), (60 * MM, 5 * MM))  # inside it
    design = replace(base, network=replace(base.network, extra_seams=(near, far)))
    (problem,) = weld_problems(design, seam_pattern(design))
    assert problem.path == "network.extra_seams[1]" and problem.severity == "warning"
    assert "extra seam 1" in problem.message and "outside every sheet outline" in problem.message
    assert weld_problems(base, seam_pattern(base)) == []

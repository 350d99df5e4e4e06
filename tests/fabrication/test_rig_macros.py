"""The rig's /sys macros: valid for the checker, and safe when replayed on the RRF model.

pause.g parks and switches the heater off (remembering it was on), resume.g
reheats and waits parked, then returns above the paused point and descends
to it; cancel.g and stop.g switch the heater off and park. Also the
``rig-macros`` command: four files, the design's heights, clean errors.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from tests.fabrication.rrf_replay import Replay, replay
from tests.fabrication.test_rrf_checker import check_rrf
from tests.factories import default_rig
from tubenet_cli.cli import main
from tubenet_cli.fabrication.rrf_dialect import MACRO_NAMES
from tubenet_cli.fabrication.rrf_macros import rig_macros

ROOT = Path(__file__).resolve().parents[2]
MM = 1e-3
SEALING = (120.0, 80.0, 0.0)  # where the pause stopped the tip, on the sheets (user mm)


def _macros(control: str) -> dict[str, str]:
    rig = default_rig(temperature_control=control, tool=2, park_height=40 * MM)
    return rig_macros(rig, "test")


@pytest.mark.parametrize("control", ["station", "firmware"])
@pytest.mark.parametrize("name", MACRO_NAMES)
def test_every_macro_passes_the_checker(control, name):
    text = _macros(control)[name]
    assert check_rrf(text, macro=True) == [], text
    assert text.startswith(f"; {name} - tubenet ")


def _hot_at_the_pause(**kw) -> Replay:
    return Replay(start=SEALING, selected=True, tool_setpoint=450.0, restore=SEALING, **kw)


def test_pause_parks_then_switches_the_heater_off_and_remembers_it():
    r = replay(_macros("firmware")["pause.g"], _hot_at_the_pause())
    assert [m[2] for m in r.moves] == [40.0] and r.moves[0][:2] == SEALING[:2]  # lifted straight
    assert not r.hot and r.globals == {"tubenet_heat": True}
    cold = replay(_macros("firmware")["pause.g"], Replay(start=SEALING, selected=False))
    assert cold.globals == {"tubenet_heat": False}


def test_resume_reheats_parked_then_lands_on_the_paused_point():
    paused = replay(_macros("firmware")["pause.g"], _hot_at_the_pause())
    resumed = Replay(
        start=tuple(paused.machine),
        selected=False,
        heater_on=False,
        tool_setpoint=450.0,
        globals=dict(paused.globals),
        restore=SEALING,
    )
    r = replay(_macros("firmware")["resume.g"], resumed)
    kinds = [kind for kind, _ in r.events]
    assert kinds == ["wait", "move", "move"] and r.events[0][1] is True  # waits hot, parked
    above, down = r.moves
    assert above == (SEALING[0], SEALING[1], 5.0)  # travel height over the paused point
    assert down == SEALING and r.hot
    not_on = Replay(start=(120.0, 80.0, 40.0), selected=False, restore=SEALING)
    not_on.globals = {"tubenet_heat": False}
    again = replay(_macros("firmware")["resume.g"], not_on)
    assert not again.hot and "wait" not in [kind for kind, _ in again.events]


@pytest.mark.parametrize("name", ["cancel.g", "stop.g"])
def test_cancel_and_stop_switch_the_iron_off_and_park(name):
    r = replay(_macros("firmware")[name], _hot_at_the_pause())
    assert not r.hot and r.moves[-1] == (SEALING[0], SEALING[1], 40.0)
    station = replay(_macros("station")[name], _hot_at_the_pause())
    assert station.moves[-1][2] == 40.0


def test_the_station_cancel_asks_to_switch_the_station_off_once_parked():
    r = replay(_macros("station")["cancel.g"], Replay(start=SEALING, selected=False))
    kinds = [kind for kind, _ in r.events]
    assert kinds == ["move", "prompt"] and r.events[1][1][2][2] == 40.0


def test_the_command_writes_the_four_macros_of_the_design(tmp_path):
    out = tmp_path / "sys"
    result = CliRunner().invoke(
        main, ["rig-macros", str(out), str(ROOT / "designs" / "homed-firmware.yaml")]
    )
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in out.iterdir()) == sorted(MACRO_NAMES)
    assert "G1 Z40 F300 ; park the iron" in (out / "cancel.g").read_text()  # park_height 40 mm
    assert "M568 P0 A0" in (out / "stop.g").read_text()
    assert result.stdout == ""  # messages on stderr only
    defaults = CliRunner().invoke(main, ["rig-macros", str(tmp_path / "d")])
    assert defaults.exit_code == 0
    assert "G1 Z30 F300" in (tmp_path / "d" / "pause.g").read_text()  # the default park height


def test_the_command_refuses_cleanly(tmp_path):
    blocked = tmp_path / "file"
    blocked.write_text("not a folder")
    result = CliRunner().invoke(main, ["rig-macros", str(blocked / "sys")])
    assert result.exit_code == 1 and "cannot write" in result.stderr
    assert "Traceback" not in result.output
    bad = tmp_path / "bad.yaml"
    text = (ROOT / "designs" / "homed-firmware.yaml").read_text()
    bad.write_text(text.replace('park_height: "40 mm"', 'park_height: "2 mm"'))
    refused = CliRunner().invoke(main, ["rig-macros", str(tmp_path / "none"), str(bad)])
    assert refused.exit_code == 1 and "rig.park_height" in refused.stderr
    assert not (tmp_path / "none").exists()


def test_the_macro_checker_still_catches_traps():
    text = _macros("firmware")["resume.g"]
    assert any(
        "G1 R must be R1" in p for p in check_rrf(text.replace("R1 X0", "R2 X0"), macro=True)
    )
    assert any("G4 P" in p for p in check_rrf(text + "G4 P500\n", macro=True))

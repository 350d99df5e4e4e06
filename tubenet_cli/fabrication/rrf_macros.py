"""The rig's ``/sys`` macros for pause, resume and cancel (RRF 3.3 to 3.5), as data.

A job file cannot make a pause or a cancel safe: RRF runs macros of its own
(``GCodes/GCodes.h``: ``PAUSE_G``, ``RESUME_G``, ``CANCEL_G``, ``STOP_G``).
Sources, as in :mod:`tubenet_cli.fabrication.rrf_dialect` (tags 3.3, 3.5.0):

- **pause.g** runs when a job is paused (``GCodes4.cpp``, the pausing states)
  and touches no heater; the position is saved first as restore point 1
  (``GCodes.h``: ``pauseRestorePoint = numberedRestorePoints[1]``). Without
  it the tip rests where it stopped, hot, on the sheets. Ours lifts to the
  park height, remembers whether the heater was on (``global``, RRF 3.3+)
  and switches it off (firmware heating).
- **resume.g** runs on resume, before RRF moves the head back to the paused
  point, XY first, then Z (``GCodes4.cpp`` ``resuming1``/``resuming2``).
  Ours reheats and waits (when the heater was on), goes to travel height
  above the paused point (``G1 R1``: coordinates relative to restore point
  1, ``GCodes.cpp``), and descends at the plunge speed to the paused height
  itself, so the hot tip lands vertically, slowly, where it left.
- **cancel.g** runs when a paused job is cancelled, instead of anything else;
  without it ``stop.g`` runs, and without both every heater is switched off
  (3.5.0 ``GCodes2.cpp`` case 0: ``DoFileMacro(CANCEL_G)``, then
  ``STOP_G``, then ``SwitchOffAll``). So with a ``stop.g`` that does not
  switch the iron off, a cancel leaves it hot. ``stop.g`` also runs on
  ``M0``. Ours: heater off (firmware), park.

Station heating: the Duet does not drive the iron, so the macros only park,
and the cancel prompt says to switch the station off.
"""

from __future__ import annotations

from tubenet_cli import __version__
from tubenet_cli.design.layout import Rig
from tubenet_cli.fabrication.gcode import fmt
from tubenet_cli.fabrication.rrf_dialect import MACRO_NAMES, MIN_VERSION, quote
from tubenet_cli.fabrication.settings import ToolSettings

__all__ = ["MACROS", "rig_macros"]

_HEAD = (
    "; {file} - tubenet {version}, for the rig of {name} (install in /sys)",
    "; requires RepRapFirmware " + MIN_VERSION + " or later (global, if, M568 A)",
    "; heights: seal Z{seal_z}, travel Z{travel_z}, park Z{park_z} mm; tool {tool}",
)
_PARK = ("G90", "G1 Z{park_z} F{plunge_feed} ; park the iron")
_OFF = "M568 P{tool} A0 ; iron heater off"
_STATE = "heat.heaters[tools[{tool}].heaters[0]].state"

MACROS: dict[str, dict[str, tuple[str, ...]]] = {
    "pause.g": {
        "station": (*_PARK,),
        "firmware": (
            "if !exists(global.tubenet_heat)",
            "  global tubenet_heat = false",
            "set global.tubenet_heat = " + _STATE + ' == "active"',
            *_PARK,
            _OFF + " while paused",
        ),
    },
    "resume.g": {
        "station": (
            "G90",
            "G1 R1 X0 Y0 Z{travel_dz} F{travel_feed} ; above the paused point",
            "G1 R1 X0 Y0 Z0 F{plunge_feed} ; down to the paused height",
        ),
        "firmware": (
            "if exists(global.tubenet_heat)",
            "  if global.tubenet_heat",
            "    M568 P{tool} A2 ; heater on again, at the job's set-point",
            "    M116 P{tool} ; wait for the iron, parked",
            "G90",
            "G1 R1 X0 Y0 Z{travel_dz} F{travel_feed} ; above the paused point",
            "G1 R1 X0 Y0 Z0 F{plunge_feed} ; down to the paused height",
        ),
    },
    "cancel.g": {
        "station": (
            *_PARK,
            "M400",
            'M291 R"tubenet" P"{msg_cancel}" S2 T0',
        ),
        "firmware": (_OFF, *_PARK),
    },
    "stop.g": {
        "station": (*_PARK,),
        "firmware": (_OFF, *_PARK),
    },
}
"""Macro name -> temperature control -> lines after the header."""


def rig_macros(rig: Rig, name: str = "tubenet defaults") -> dict[str, str]:
    """``{file name: text}`` of the four macros for ``rig`` (``MACRO_NAMES`` order)."""
    c = ToolSettings.from_rig(rig)
    fields = {
        "version": __version__,
        "name": "".join(ch if " " <= ch <= "~" else " " for ch in name)[:80],
        "tool": str(int(rig.tool)),
        "seal_z": fmt(c.seal_z),
        "travel_z": fmt(c.travel_z),
        "park_z": fmt(c.park_z),
        "travel_dz": fmt(c.travel_z - c.seal_z),
        "plunge_feed": fmt(c.plunge_feed),
        "travel_feed": fmt(c.travel_feed),
        "msg_cancel": quote("Job cancelled. The iron is parked: switch it off at the station."),
    }
    out = {}
    for file in MACRO_NAMES:
        lines = [t.format(file=file, **fields) for t in _HEAD]
        lines += [t.format(**fields) for t in MACROS[file][rig.temperature_control]]
        out[file] = "\n".join(lines) + "\n"
    return out

"""The Duet / RepRapFirmware G-code dialect (RRF 3.3 to 3.5), as data.

The writer (:mod:`tubenet_cli.fabrication.gcode`) only fills these templates
in; every RRF-specific choice is here, with its reason. Sources: the RRF
G-code dictionary (docs.duet3d.com, "G-code dictionary") and RRF's source,
tags 3.3, 3.4.0 and 3.5.0 of github.com/Duet3D/RepRapFirmware (file names
below are in ``src/``). ``docs/rig.md`` tells the same story for the operator.

Program order::

    header comments (design, rig, welds, totals, RRF version, zero, macros)
    G21, G90                      units and absolute positions, never assumed
    heater off (firmware)         M568 P<tool> A0, before anything else
    zero block (by-hand | homed)  offsets cleared, position set at the zero mark
    M220 S100                     speed pin
    limit check                   move.axes[].min/max against the job's extent
    G1 Z<park>                    first lift: park height, well above travel
    start block (station | firmware)   operator prompt (cold iron), heating
    G1 Z<travel> ... strokes ...
    G1 Z<park>, end block         park, heater off (firmware), final prompt

Choices and reasons:

- **Heater off first** (firmware). A stock ``config.g`` ends with ``T0``;
  ``Tool::Activate`` (``Tools/Tool.cpp``) then puts the tool's heater in an
  active mode, and ``Heater::SetTemperature`` (``Heating/Heater.cpp``, 3.3
  and 3.5.0) calls ``SwitchOn`` for any heater whose mode is above
  ``HeaterMode::suspended`` (``Heating/Heater.h``: fault, offline, off,
  suspended, heating, ...): an ``M568 S`` on that heater heats at once.
  ``M568 P<tool> A0`` (``GCodes/GCodes.cpp`` ``SetOrReportOffsets``, case 0:
  ``Tool::HeatersToOff`` -> ``Heat::SwitchOff``) puts the heater in mode
  ``off``; from there a set-point is stored without switching on, and only
  a tool selection (``Tool::Activate``, which the job never does) or
  ``M568 A2`` switches it on again. So deselecting the tool is not needed:
  the heater's mode, not the tool's, is what keeps it off. ``HeatersToOff``
  skips a heater that another selected tool uses
  (``IsHeaterUsedByDifferentCurrentTool``), so the job then checks that the
  heater's state is ``"off"`` (``Heating/Heater.h`` ``HeaterStatus``: off,
  standby, active, fault, tuning, offline) and aborts otherwise. Cancel at any
  prompt before ``A2`` (``StopPrint`` leaves heaters as they are) then
  leaves a cold iron.
- **Position: one story per zero mode.** The job frame is the bed frame
  (the design's (0, 0), the zero mark, at ``rig.origin`` or the automatic
  origin), so the fabrication SVG's zero mark and the G-code agree.
  ``G10 L2 P1 X0 Y0 Z0`` clears the G54 work offsets and ``G54`` selects them
  first in both modes (before ``G28`` too: a stale offset would shift the
  homing macro's own absolute moves). ``by-hand`` (the paper's practice):
  the operator puts the cold tip on the zero mark, on the sheets, and
  ``G92 X<ox> Y<oy> Z0`` declares that point; G92 also flags the axes as
  homed (``GCodes/GCodes3.cpp`` ``SetPositions``: ``axesHomed |=
  AxesAssumedHomed``; with RRF's default ``M564 H1`` a G1 on axes that are
  not homed fails, ``CheckEnoughAxesHomed``). ``homed``: ``G28``, then the
  operator jogs the cold tip onto the zero mark in an ``M291 ... X1 Y1 Z1``
  box (``GCodes/GCodes2.cpp`` case 291) and ``G10 L20 P1 X<ox> Y<oy> Z0``
  makes that point the work position ``(ox, oy, 0)`` (``GCodes3.cpp``
  ``GetSetWorkplaceCoordinates``: offset = current position - given
  coordinate, the offsets being clear): the pattern lands on the jogged zero, never shifted again by
  an origin. ``rig.origin`` is refused with ``zero: homed``
  (:func:`~tubenet_cli.fabrication.rig_limits.rig_problems`): it could only
  renumber the work frame, and reads as "place the pattern there".
- **Machine limits** (``move.axes[].min``/``max``, the ``M208`` travel,
  ``Platform/Platform.cpp`` axes object-model table; 0..200 mm without
  ``M208``, ``Config/Configuration.h`` ``DefaultAxisMinimum/Maximum``). With
  the tip on the zero mark, ``move.axes[i].machinePosition`` plus the job's
  extent relative to that point (every move, leads and the park and seal
  heights included) must lie inside the limits, per axis; otherwise the job
  aborts before its first move (a clamped move would seal along the limit in
  FFF mode; a refused one aborts with the tip on the sheet in CNC mode). Z
  is checked first and aborts where the tip stands (cold, not moved); X and
  Y lift to the park height (Z checked) and abort there. The message gives
  the machine extent needed and the limits found (``abort`` takes an
  expression, ``GCodeBuffer/StringParser.cpp`` ``ProcessAbortCommand``;
  ``^`` concatenates, ``ExpressionParser.cpp``). Axes 0, 1, 2 are X, Y, Z
  (RRF's axis order); tool offsets are taken as zero.
- **Speed.** ``M220 S100`` pins the speed factor override at 100 %: the web
  interface's speed slider scales every feed (``GCodes2.cpp`` case 220),
  including the sealing speed the weld depends on.
- Every move is ``G1`` with its own ``F`` (mm/min): F is modal and in CNC
  mode ``G0`` runs at the machine maximum, ignoring F.
- Dwell is ``G4 S<seconds>``: RRF reads ``G4 P`` as integer milliseconds.
- **Prompts.** ``M291 S3`` shows OK and Cancel; Cancel cancels the job.
  ``S2`` shows OK only. ``T0`` is no timeout: on RRF 3.5 the timeout is
  honoured for S3 and forced to 0 for S2 (``Platform/MessageBox.cpp``
  ``MessageBox::Create``; RRF issue 738), and a timed-out S3 box closes as
  cancelled, which cancels the job (``MessageBox::TimeOut`` calls
  ``MessageBoxClosed(CanCancel(), ...)``). ``M400`` first, so the box
  waits for the moves before it. Prompts wait at the park height, and in
  firmware heating no prompt waits while the heater is on.
- **Firmware temperature** (``M568``, RRF 3.3+, replacing G10 for tool
  temperatures), after the operator confirmed the cold-iron prompt: the
  set-point (``M568 P<tool> S<temp>``: stored, the heater stays off, see
  above), checked, then the heater on (``M568 P<tool> A2``), checked, then
  ``M116``. RRF refuses a temperature at or above the heater's limit
  (``M143``; ``Tools/Tool.cpp`` ``SetToolHeaterActiveOrStandbyTemperature``
  throws "Requested temperature out of range" for ``temp >=
  GetHighestTemperatureLimit``, 285 C by default in 3.3,
  ``DefaultHotEndTemperatureLimit``) and carries on with the old set-point;
  ``M116`` returns at once for a heater that is off. So the job checks the
  object model (``tools[].active[]``, ``heat.heaters[].state``; ``if`` and
  ``abort`` in job files, ``StringParser.cpp``) and aborts, heater off, when
  the set-point was not taken or the heater is not active. The heater is
  switched off (``A0``) at the end, before the final prompt.
- **Simulation.** While the board simulates a file, ``state.status`` is
  ``"simulating"`` (``Platform/RepRap.cpp`` ``GetStatusString``, index 8 in
  ``GetStatusIndex``: printing while ``IsSimulating()``, 3.3 to 3.5) and
  ``M568 S`` is skipped (``GCodes.cpp`` ``SetOrReportOffsets``: ``if
  (simulationMode == 0)`` in 3.3, ``if (!IsSimulating())`` in 3.5.0; ``A``
  is not skipped), so the set-point check would abort every file: the
  set-point check, the heater switch-on, its check and ``M116`` run only
  when not simulating (a simulation never heats the iron).
- **Lines.** RRF 3.3 keeps at most 200 non-comment characters per line
  (``GCODE_LENGTH = 201`` with the terminator, ``Configuration.h``); 3.4 and
  3.5 keep 255 (``MaxGCodeLength = 256``). The minimum version is 3.3 (M568
  with A), so every line is kept to 200 characters.
- Quoted strings: ``""`` is a double quote and ``''`` an apostrophe (a lone
  ``'`` before a letter lowercases it); no control characters.
- The job ends parked without ``M84``: M84 (motors off, a current command)
  would let the parked head and iron drop on a gantry whose Z is not
  self-locking; the motors idle to their hold current instead.
- **Pause and cancel** cannot be handled by a job file: RRF runs
  ``pause.g``, ``resume.g``, ``cancel.g`` or ``stop.g`` from ``/sys``. The
  header names the macros :mod:`tubenet_cli.fabrication.rrf_macros` writes
  (``tubenet rig-macros``).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Dialect", "RRF", "quote", "MIN_VERSION", "LINE_LIMITS", "AXES", "MACRO_NAMES"]

MIN_VERSION = "3.3"
"""Oldest RRF this program runs on (M568 with A, meta commands, object model)."""
LINE_LIMITS = {"3.3": 200, "3.4": 255, "3.5": 255}
"""Longest line (characters) per RRF version, from ``Configuration.h``."""
AXES = ("X", "Y", "Z")
"""Axis letters in RRF's order: ``move.axes[0]`` is X, ``[1]`` Y, ``[2]`` Z."""
MACRO_NAMES = ("pause.g", "resume.g", "cancel.g", "stop.g")
"""The ``/sys`` macros RRF runs on pause, resume and cancel (``GCodes/GCodes.h``)."""


@dataclass(frozen=True)
class Dialect:
    """G-code templates, filled with ``str.format``; numbers arrive formatted.

    Attributes:
        name: dialect name, for the header.
        min_version: oldest firmware version the program runs on.
        header: comment lines at the top (design, rig, welds, totals).
        preamble: units and positioning.
        safe: per temperature control, right after the preamble (heater off).
        zero: per ``rig.zero`` (``by-hand`` / ``homed``): set the position.
        pin: after the zero block (speed override).
        limits: the machine-limit check, per axis letter, before the first move.
        park: the move to the park height (first lift and end).
        start: per temperature control (``station`` / ``firmware``), parked,
            before the first stroke.
        end: per temperature control, parked, after the last stroke.
        stroke: comment before each stroke.
        moves: one template per move kind of the toolpath plan.
        messages: operator messages (quoted with :func:`quote` when filled).
        zero_text: header words describing each zero mode.
        max_line: longest allowed line, characters.
    """

    name: str
    min_version: str
    header: tuple[str, ...]
    preamble: tuple[str, ...]
    safe: dict[str, tuple[str, ...]]
    zero: dict[str, tuple[str, ...]]
    pin: tuple[str, ...]
    limits: dict[str, tuple[str, ...]]
    park: str
    start: dict[str, tuple[str, ...]]
    end: dict[str, tuple[str, ...]]
    stroke: str
    moves: dict[str, str]
    messages: dict[str, str]
    zero_text: dict[str, str]
    max_line: int


def quote(text: str) -> str:
    """``text`` as the inside of an RRF quoted string (ASCII, quotes doubled)."""
    clean = "".join(c if " " <= c <= "~" else " " for c in text)
    return clean.replace('"', '""').replace("'", "''")


_HEATER = "heat.heaters[tools[{tool}].heaters[0]].state"
_POS = "move.axes[{i}].machinePosition"
_OUT = "if " + _POS + "{lo} < move.axes[{i}].min || " + _POS + "{hi} > move.axes[{i}].max"
_WHY = (
    '  abort "tubenet: {axis} needs " ^ (' + _POS + '{lo}) ^ ".." ^ (' + _POS + "{hi})"
    ' ^ " mm; M208 allows " ^ move.axes[{i}].min ^ ".." ^ move.axes[{i}].max'
)
_PARK = "G1 Z{park_z} F{plunge_feed}"


def _limit(axis: str, lift: bool) -> tuple[str, ...]:
    i = str(AXES.index(axis))
    fill = {"i": i, "axis": axis, "lo": "{" + axis + "_lo}", "hi": "{" + axis + "_hi}"}
    lines = [_OUT.format(**fill)]
    if lift:
        lines.append("  " + _PARK + " ; Z is within its limits: park, then abort")
    return (*lines, _WHY.format(**fill))


RRF = Dialect(
    name="RepRapFirmware (Duet)",
    min_version=MIN_VERSION,
    header=(
        "; tubenet {version} - heat-sealing G-code for {dialect}",
        "; requires RepRapFirmware " + MIN_VERSION + " or later (M568 A, if/abort, object model)",
        "; design: {name}",
        "; file: {source}",
        "; sealing speed {seal_feed} mm/min, travel {travel_feed} mm/min, plunge {plunge_feed}"
        " mm/min",
        "; iron {temperature} C ({control}), load {weight} g, tip {tip} mm, dwell {dwell} s",
        "; passes per seam {passes}, junction overlap {overlap} mm, lead {lead} mm",
        "; heights: seal Z{seal_z}, travel Z{travel_z}, park Z{park_z} mm",
        "; zero mark (the design's 0,0) at X{ox} Y{oy}; bed {bed_x} x {bed_y} mm",
        "; welds X{wxmin}..{wxmax} Y{wymin}..{wymax} mm (leads and travel: X{xmin}..{xmax}"
        " Y{ymin}..{ymax})",
        "; {strokes} strokes, sealing {seal_length} mm, travel {travel_length} mm",
        "; estimated time {time} (programmed feeds, no acceleration, operator waits excluded)",
        "; zero: {zero_text}",
        "; expects /sys/pause.g, resume.g, cancel.g, stop.g from: tubenet rig-macros sys {source}",
    ),
    preamble=("G21 ; millimetres", "G90 ; absolute positions"),
    safe={
        "station": (),
        "firmware": (
            "M568 P{tool} A0 ; iron heater off: it stays off until you confirm",
            "if " + _HEATER + ' != "off"',
            '  abort "{msg_still_on}"',
        ),
    },
    zero={
        "by-hand": (
            "G10 L2 P1 X0 Y0 Z0 ; clear the G54 work offsets",
            "G54 ; work coordinates = machine coordinates",
            "G92 X{ox} Y{oy} Z0 ; the tip is on the zero mark (also marks the axes homed)",
        ),
        "homed": (
            "G10 L2 P1 X0 Y0 Z0 ; clear the G54 work offsets (before G28: its own moves)",
            "G54 ; use the G54 work coordinates",
            "G28 ; home all axes",
            "M400",
            'M291 R"{title}" P"{msg_jog}" S3 T0 X1 Y1 Z1',
            "G10 L20 P1 X{ox} Y{oy} Z0 ; the zero mark is X{ox} Y{oy} Z0",
        ),
    },
    pin=("M220 S100 ; speed factor pinned at 100 % (the sealing speed must hold)",),
    limits={"Z": ("M400", *_limit("Z", False)), "X": _limit("X", True), "Y": _limit("Y", True)},
    park=_PARK,
    start={
        "station": ("M400", 'M291 R"{title}" P"{msg_station_start}" S3 T0'),
        "firmware": (
            "M400",
            'M291 R"{title}" P"{msg_firmware_start}" S3 T0',
            "M568 P{tool} S{temperature} ; set-point only: the heater is off and stays off",
            'if state.status != "simulating"',
            "  if tools[{tool}].active[0] != {temperature}",
            '    abort "{msg_refused}"',
            "  M568 P{tool} A2 ; heater on",
            "  if tools[{tool}].active[0] != {temperature} || " + _HEATER + ' != "active"',
            "    M568 P{tool} A0",
            '    abort "{msg_not_heating}"',
            "  M116 P{tool} ; wait for the iron",
        ),
    },
    end={
        "station": ("M400", 'M291 R"{title}" P"{msg_station_end}" S2 T0'),
        "firmware": (
            "M568 P{tool} A0 ; iron heater off",
            "M400",
            'M291 R"{title}" P"{msg_firmware_end}" S2 T0',
        ),
    },
    stroke="; stroke {n}/{total}: seams {seams}, {length} mm x {passes}",
    moves={
        "lift": "G1 Z{z} F{f}",
        "plunge": "G1 Z{z} F{f}",
        "travel": "G1 X{x} Y{y} F{f}",
        "lead_in": "G1 X{x} Y{y} Z{z} F{f}",
        "lead_out": "G1 X{x} Y{y} Z{z} F{f}",
        "seal": "G1 X{x} Y{y} F{f}",
        "dwell": "G4 S{s}",
    },
    messages={
        "title": "tubenet: {name}",
        "jog": "Jog the cold tip onto the zero mark (the cross on the sheets), touching the"
        " sheets, then press OK.",
        "station_start": (
            "Set the station to {temperature} C and load {weight} g on the iron; press OK"
            " once it is hot."
        ),
        "firmware_start": "Load {weight} g on the cold iron (heater off), then press OK to heat"
        " it to {temperature} C.",
        "station_end": "Sealing done. Switch the iron off at the station, then press OK.",
        "firmware_end": "Sealing done. The iron heater is off.",
        "refused": "tubenet: {temperature} C refused for tool {tool} (M143 limit?)",
        "still_on": "tubenet: the heater of tool {tool} is not off after M568 A0 (another selected"
        " tool uses it, or a fault): deselect tools (T-1) and restart",
        "not_heating": "tubenet: the heater of tool {tool} is not on at {temperature} C",
    },
    zero_text={
        "by-hand": "place the cold tip on the zero mark (the cross at the design's 0,0, on the"
        " sheets) and start the job; that point becomes X{ox} Y{oy} Z0 (G92)",
        "homed": "the job homes (G28), then asks you to jog the cold tip onto the zero mark;"
        " that point becomes X{ox} Y{oy} Z0 (G10 L20)",
    },
    max_line=LINE_LIMITS[MIN_VERSION],
)

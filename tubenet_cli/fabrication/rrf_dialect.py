"""The Duet / RepRapFirmware (RRF 3.3+) G-code dialect, as data.

The writer (:mod:`tubenet_cli.fabrication.gcode`) only fills these templates
in; every RRF-specific choice is here, with the reason next to it:

- ``G21`` and ``G90`` stated, never assumed.
- Every move is ``G1`` with its own ``F`` (mm/min): F is modal, and in CNC
  mode ``G0`` ignores F and runs at the machine maximum, so the rig's travel
  speed and the time estimate would not hold. The iron is lowered by
  ``G1 Z.. F..`` only.
- Dwell is ``G4 S<seconds>``: RRF reads ``G4 P`` as integer milliseconds, so
  a Grbl-style ``G4 P0.5`` would not dwell at all.
- ``M291`` S2 (OK) and S3 (OK/Cancel) block until the operator answers; their
  timeout is ignored, ``T0`` says so explicitly. ``M400`` first, so the
  message waits for the moves before it.
- Quoted strings: ``""`` is a double quote and ``''`` an apostrophe (a lone
  ``'`` before a letter lowercases it); no control characters.
- Lines shorter than 256 characters (RRF's line buffer); M291 lines are kept
  under 200 characters (the RRF 3 limit for the whole command).
- No deprecated commands (``M84``): the motors stay on; the job just ends.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Dialect", "RRF", "quote"]


@dataclass(frozen=True)
class Dialect:
    """G-code templates, filled with ``str.format``; numbers arrive formatted.

    Attributes:
        name: dialect name, for the header.
        header: comment lines at the top (design, rig, totals).
        preamble: units, positioning and lifting the iron off the sheet.
        start: per temperature control (``station`` / ``firmware``), before
            the first stroke.
        end: per temperature control, after the last stroke.
        stroke: comment before each stroke.
        moves: one template per move kind of the toolpath plan.
        messages: operator messages (quoted with :func:`quote` when filled).
        max_line: longest allowed line, characters.
        max_message_line: longest allowed M291 line, characters.
    """

    name: str
    header: tuple[str, ...]
    preamble: tuple[str, ...]
    start: dict[str, tuple[str, ...]]
    end: dict[str, tuple[str, ...]]
    stroke: str
    moves: dict[str, str]
    messages: dict[str, str]
    max_line: int
    max_message_line: int


def quote(text: str) -> str:
    """``text`` as the inside of an RRF quoted string (ASCII, quotes doubled)."""
    clean = "".join(c if " " <= c <= "~" else " " for c in text)
    return clean.replace('"', '""').replace("'", "''")


RRF = Dialect(
    name="RepRapFirmware 3.3+ (Duet)",
    header=(
        "; tubenet {version} - heat-sealing G-code for {dialect}",
        "; design: {name}",
        "; file: {source}",
        "; sealing speed {seal_feed} mm/min, travel {travel_feed} mm/min, plunge {plunge_feed}"
        " mm/min",
        "; iron {temperature} C ({control}), load {weight} g, tip {tip} mm, dwell {dwell} s",
        "; passes per seam {passes}, junction overlap {overlap} mm, lead {lead} mm",
        "; heights: seal Z{seal_z}, travel Z{travel_z} mm; pattern origin on the bed X{ox} Y{oy}",
        "; bed {bed_x} x {bed_y} mm, toolpath X{xmin}..{xmax} Y{ymin}..{ymax} mm",
        "; {strokes} strokes, sealing {seal_length} mm, travel {travel_length} mm",
        "; estimated time {time} (programmed feeds, no acceleration, operator waits excluded)",
        "; start with the tip at the machine zero set by hand (X0 Y0 Z0 on the sheet)",
    ),
    preamble=("G21 ; millimetres", "G90 ; absolute positions", "{lift} ; iron off the sheet"),
    start={
        "station": ("M400", 'M291 R"{title}" P"{msg_station_start}" S3 T0'),
        "firmware": (
            "M568 P{tool} S{temperature} A2 ; iron heater to {temperature} C",
            "M400",
            'M291 R"{title}" P"{msg_firmware_start}" S3 T0',
            "M116 P{tool} ; wait for the iron",
        ),
    },
    end={
        "station": ("M400", 'M291 R"{title}" P"{msg_station_end}" S2 T0'),
        "firmware": ("M400", "M568 P{tool} A0 ; iron heater off"),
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
        "station_start": (
            "Set the station to {temperature} C and load {weight} g on the iron, then press OK."
        ),
        "firmware_start": "Load {weight} g on the iron, then press OK to heat and seal.",
        "station_end": "Sealing done. Switch the iron off at the station, then press OK.",
    },
    max_line=255,
    max_message_line=199,
)

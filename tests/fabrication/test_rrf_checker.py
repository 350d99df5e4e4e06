"""A small RepRapFirmware line checker, and tests that it catches each trap.

``check_rrf(text)`` tokenises every line (quoted strings with RRF's ``""``
and ``''`` escapes, ``;`` comments, ``if``/``abort`` meta commands) and
returns a list of problems:

- a ``; requires RepRapFirmware X.Y`` header line, and every line within
  that version's limit (200 characters on 3.3, 255 from 3.4);
- printable ASCII only; quoted strings closed, ``"`` and ``'`` doubled;
- numbers plain decimals (no NaN, inf, exponents);
- only known commands (G1, G4, G10, G21, G28, G54, G90, G92, M116, M220,
  M291, M400, M568), no G0;
- ``G21`` and ``G90`` before the first motion, and the position set before
  it at the zero mark: ``G92 X.. Y.. Z0`` after ``G10 L2 P1 X0 Y0 Z0``
  clears the offsets, or ``G10 L2 P1 X0 Y0 Z0``, ``G28``, then ``G10 L20 P1
  X.. Y.. Z0`` (the offsets cleared before homing); with M564 H1 a G1 on
  unhomed axes aborts the job; ``M220 S100`` before it; an ``if`` that
  compares ``move.axes[i]`` with its ``min`` and ``max`` for X, Y and Z,
  with an ``abort``, before it; the first motion a Z lift to the park
  height (``park Z..`` in the header);
- ``F`` on every G1; ``G4`` with S (seconds), never P;
- no Z below the sealing height, no XY move at the sealing height that
  did not start from a plunge or a lead ramp;
- M291 with P"..", S2 or S3 and T0, shown with the tip at the park height;
- firmware heating: the heater off (``M568 A0``) before the first prompt,
  no set-point (``M568 S``) before the operator's S3 prompt, a set-point
  before the heater goes on (``M568 A2``), no S3 prompt once it is on
  before sealing, ``M116`` only after an ``if`` that checks the set-point
  and the heater state (with an ``abort``), the heater off (``A0``) at the
  end; the job ends parked;
- meta commands: ``if`` blocks nested by indentation, ``abort`` with a
  quoted message or a ``^`` concatenation, ``global``/``set``.

``check_rrf(text, macro=True)`` checks a ``/sys`` macro: the same line
rules, without the job's start-up (units, zero, pin, limits, first lift) and
end rules; ``G1 R1`` moves are relative to the pause point.
"""

from __future__ import annotations

import re

import pytest

__all__ = ["check_rrf", "tokenise"]

KNOWN = {
    "G1",
    "G4",
    "G10",
    "G21",
    "G28",
    "G54",
    "G90",
    "G92",
    "M116",
    "M220",
    "M291",
    "M400",
    "M568",
}
NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)$")


def tokenise(line: str) -> tuple[list[tuple[str, str, bool]], str | None]:
    """Words of ``line`` as (letter, value, quoted), and an error or None."""
    words: list[tuple[str, str, bool]] = []
    i, n = 0, len(line)
    while i < n:
        c = line[i]
        if c in " \t":
            i += 1
        elif c == ";":
            break
        elif c.isalpha():
            letter, i = c.upper(), i + 1
            if i < n and line[i] == '"':
                i += 1
                value = []
                while True:
                    if i >= n:
                        return words, "unterminated string"
                    ch = line[i]
                    if ch == '"':
                        if i + 1 < n and line[i + 1] == '"':
                            value.append('"')
                            i += 2
                            continue
                        i += 1
                        break
                    if ch == "'":
                        if i + 1 < n and line[i + 1] == "'":
                            value.append("'")
                            i += 2
                            continue
                        return words, "lone apostrophe in a string (write '')"
                    value.append(ch)
                    i += 1
                if i < n and line[i] not in " \t;":
                    return words, 'text right after a closing quote (write "" for a quote)'
                words.append((letter, "".join(value), True))
            else:
                j = i
                while j < n and line[j] not in " \t;":
                    j += 1
                words.append((letter, line[i:j], False))
                i = j
        else:
            return words, f"unexpected character {c!r}"
    return words, None


VERSION = re.compile(r"^; requires RepRapFirmware (\d+)\.(\d+)")
PARK = re.compile(r"park Z([\d.]+)")


_ABORT = re.compile(r'^abort "([^"]|"")*"( \^ (\([^"]*\)|"([^"]|"")*"|[\w.\[\]]+))*$')


def _meta(line: str, state: dict, bad) -> None:
    """RRF 3 meta commands: ``if`` blocks (nested by indentation), ``abort``, variables."""
    text = line.strip()
    indent = len(line) - len(line.lstrip())
    blocks = state["blocks"]
    while blocks and indent <= blocks[-1]:
        blocks.pop()
    if text.startswith("if "):
        state["checks"].append(text)
        blocks.append(indent)
    elif text.startswith("abort"):
        if not blocks:
            bad("abort outside an if block")
        if not _ABORT.match(text):
            bad("abort needs a quoted message (or a ^ concatenation)")
    elif text.startswith(("global ", "set global.")):
        if not re.match(r"^(global \w+|set global\.\w+) = \S", text):
            bad("global/set needs NAME = expression")
    else:
        bad(f"unknown meta command: {text.split()[0]}")


LIMIT_CHECK = re.compile(
    r"move\.axes\[(\d)\]\.machinePosition.*< move\.axes\[\1\]\.min.*> move\.axes"
)


def check_rrf(
    text: str, seal_z: float = 0.0, park_z: float | None = None, macro: bool = False
) -> list[str]:
    """Problems found in an RRF program, or a ``/sys`` macro (empty when it passes)."""
    problems: list[str] = []
    units = absolute = moved = lowered = pinned = placed = cleared = homed = macro
    z: float | None = None
    heater_on = set_point = checked_on = sealed_since_on = consent = False
    set_point = macro  # a macro heats at the job's set-point
    firmware = re.search(r"^\s*M568", text, re.M) is not None
    heater_off = not firmware or macro
    limited: set[str] = set() if not macro else {"0", "1", "2"}
    state: dict = {"checks": [], "blocks": []}
    head = text.splitlines()[:20]
    version = next((VERSION.match(h) for h in head if VERSION.match(h)), None)
    if version is None:
        problems.append("no '; requires RepRapFirmware X.Y' line in the header")
    limit = 200 if version is None or (int(version[1]), int(version[2])) < (3, 4) else 255
    if park_z is None:
        found = next((PARK.search(h) for h in head if PARK.search(h)), None)
        park_z = float(found[1]) if found else None
    for n, line in enumerate(text.splitlines(), start=1):

        def bad(msg: str, n: int = n) -> None:
            problems.append(f"line {n}: {msg}")

        if len(line) > limit:
            bad(f"longer than {limit} characters (RRF {'3.3' if limit == 200 else '3.4+'})")
        if any(not (" " <= c <= "~") for c in line):
            bad("non-printable or non-ASCII character")
        if not line.strip() or line.lstrip().startswith(";"):
            continue
        stripped = line.strip()
        if stripped.split()[0] in ("if", "abort", "elif", "else", "while", "var", "set", "global"):
            _meta(line, state, bad)
            found = LIMIT_CHECK.search(stripped)
            if stripped.startswith("if ") and found:
                limited.add(found[1])
            continue
        indent = len(line) - len(line.lstrip())
        while state["blocks"] and indent <= state["blocks"][-1]:
            state["blocks"].pop()
        if indent and not state["blocks"]:
            bad("indented command outside a meta block")
        words, error = tokenise(line)
        if error:
            bad(error)
            continue
        cmd_letter, cmd_value, _ = words[0]
        cmd = f"{cmd_letter}{cmd_value}"
        params = {w[0]: (w[1], w[2]) for w in words[1:]}
        for letter, (value, quoted) in params.items():
            if not quoted and not NUMBER.match(value):
                bad(f"{letter}{value}: not a plain number")
        if cmd not in KNOWN:
            bad(f"{cmd}: not an allowed command")
            continue
        num = {k: float(v) for k, (v, q) in params.items() if not q and NUMBER.match(v)}
        if cmd == "G21":
            units = True
        elif cmd == "G90":
            absolute = True
        elif cmd == "M220":
            pinned = num.get("S") == 100.0
        elif cmd == "G28":
            if not cleared:
                bad("G28 before the work offsets are cleared (a stale G54 offset shifts homing)")
            homed = True
        elif cmd == "G10":
            zero = all(num.get(a) == 0.0 for a in "XYZ")
            if num.get("L") == 2 and num.get("P") == 1 and zero:
                cleared = True
            elif num.get("L") == 20 and num.get("P") == 1 and {"X", "Y"} <= set(num):
                if num.get("Z") != 0.0:
                    bad("G10 L20 must set Z0 at the zero mark (the tip on the sheets)")
                if not (homed and cleared):
                    bad("G10 L20 work zero without G28 and cleared offsets")
                placed = True
            else:
                bad("G10 must clear (L2 P1 X0 Y0 Z0) or set (L20 P1 X.. Y.. Z0) the G54 zero")
        elif cmd == "G54":
            pass
        elif cmd == "G92":
            if not {"X", "Y"} <= set(num) or num.get("Z") != 0.0:
                bad("G92 must set X, Y and Z0 (the zero mark, the tip on the sheets)")
            if not cleared:
                bad("G92 with the work offsets not cleared (G10 L2 P1 X0 Y0 Z0 first)")
            placed = True
        elif cmd == "G1" and state["blocks"] and not macro:
            # a bail-out inside an if block (the job aborts after it): only a park lift
            if "F" not in num or set(num) - {"Z", "F"} or num["Z"] < (park_z or 0.0) - 1e-9:
                bad("a move inside an if block must be a lift to the park height, with F")
        elif cmd == "G1":
            if not (units and absolute):
                bad("motion before G21 and G90")
            if not placed:
                bad("motion before the position is set (M564 H1: insufficient axes homed)")
            if not pinned:
                bad("motion without M220 S100: the speed slider would scale the sealing speed")
            if not moved and limited != {"0", "1", "2"}:
                bad("motion before the machine-limit check of X, Y and Z (move.axes[].min/max)")
            if not heater_off:
                bad("motion with the heater not switched off first (M568 A0)")
            relative = "R" in num
            if "F" not in num:
                bad("G1 without F")
            xy = "X" in num or "Y" in num
            if not moved and not relative and (xy or "Z" not in num):
                bad("first motion is not a Z lift")
            if not moved and not relative and park_z is not None:
                if num.get("Z", 0.0) < park_z - 1e-9:
                    bad("first lift is not to the park height")
            moved = True
            if relative:
                if num.get("R") != 1.0 or num.get("Z", 0.0) < 0:
                    bad("G1 R must be R1 (the pause point), never below it")
                z = None
            elif "Z" in num:
                if num["Z"] < seal_z - 1e-9:
                    bad(f"Z{num['Z']} below the sealing height {seal_z}")
                if z is not None and num["Z"] < z and num["Z"] <= seal_z + 1e-9:
                    lowered = True
                    if heater_on:
                        sealed_since_on = True
                z = num["Z"]
            elif xy and z is not None and z <= seal_z + 1e-9 and not lowered:
                bad("XY move at sealing height without a plunge")
            if "Z" in num and not relative and num["Z"] > seal_z + 1e-9:
                lowered = False
        elif cmd == "G4":
            if "P" in params:
                bad("G4 P is integer milliseconds in RRF: use G4 S<seconds>")
            if "S" not in num:
                bad("G4 without S")
        elif cmd == "M291":
            if not params.get("P", ("", False))[1]:
                bad('M291 without a quoted P"message"')
            if num.get("S") not in (2.0, 3.0) or num.get("T") != 0.0:
                bad("M291 must block: S2 or S3 with T0")
            if len(line) >= 200:
                bad("M291 line of 200 characters or more")
            if placed and park_z is not None and (z is None or z < park_z - 1e-9):
                if not (macro and z is not None and z >= park_z - 1e-9):
                    bad(f"prompt with the tip at Z{z}, below the park height Z{park_z}")
            if heater_on and num.get("S") == 3.0 and not sealed_since_on:
                bad("heater switched on before the operator prompt")
            if not heater_off:
                bad("prompt before the heater is switched off (M568 A0)")
            if num.get("S") == 3.0:
                consent = True
        elif cmd == "M568":
            if "P" not in num or ("A" not in num and "S" not in num):
                bad("M568 needs P<tool> and S<temperature> or A0/A1/A2")
            if "A" in num and num["A"] not in (0.0, 1.0, 2.0):
                bad("M568 needs P<tool> and A0/A1/A2")
            if "S" in num:
                if not consent and not macro:
                    bad("set-point before the cold-iron prompt (on a selected tool it heats)")
                set_point, state["checks"] = True, []
            if num.get("A") == 2.0:
                if not set_point:
                    bad("heater on without a set-point")
                heater_on, checked_on, state["checks"] = True, False, []
            elif num.get("A") == 0.0 and not state["blocks"]:
                heater_on, heater_off = False, True
        elif cmd == "M116":
            if "P" not in num:
                bad("M116 without P<tool>")
            accepted = any("active" in c and '"active"' in c for c in state["checks"])
            if not (heater_on and (accepted or macro)):
                bad("M116 without checking that the heater is on at the set-point (if/abort)")
            checked_on = True
    if not units or not absolute:
        problems.append("G21 or G90 missing")
    if heater_on and not macro:
        problems.append("the heater is left on at the end (M568 A0 missing)")
    if park_z is not None and moved and not macro and (z is None or z < park_z - 1e-9):
        problems.append(f"the job ends at Z{z}, below the park height Z{park_z}")
    del checked_on
    return problems


HEADER = "; requires RepRapFirmware 3.3 or later\n; heights: seal Z0, travel Z5, park Z30 mm\n"
_AXIS = (
    "if move.axes[{i}].machinePosition - 1 < move.axes[{i}].min"
    " || move.axes[{i}].machinePosition + 30 > move.axes[{i}].max\n"
    '  abort "{a} needs " ^ (move.axes[{i}].machinePosition - 1) ^ ".." ^ move.axes[{i}].max\n'
)
LIMITS = "M400\n" + "".join(_AXIS.format(i=i, a=a) for i, a in ((2, "Z"), (0, "X"), (1, "Y")))
ZERO = "G10 L2 P1 X0 Y0 Z0\nG54\nG92 X10 Y10 Z0\nM220 S100\n" + LIMITS + "G1 Z30 F300\n"
GOOD = (
    HEADER
    + "; comment with 'quotes' and \"anything\"\n"
    + "G21\nG90\n"
    + ZERO
    + "M400\n"
    + 'M291 R"tubenet: it\'\'s ""ok""" P"Set the station to 450 C, then press OK." S3 T0\n'
    + "G1 Z5 F300\nG1 X10 Y10 F3000\nG1 Z0 F300\nG4 S0.5\nG1 X20 Y10 F300 ; sealing\n"
    + "G1 Z5 F300\nG1 Z30 F300\n"
)
FIRMWARE = (
    HEADER
    + "G21\nG90\nM568 P0 A0\n"
    + ZERO
    + 'M400\nM291 P"Load the weight on the cold iron, OK heats" S3 T0\n'
    + 'M568 P0 S450\nif state.status != "simulating"\n'
    + '  if tools[0].active[0] != 450\n    abort "refused"\n  M568 P0 A2\n'
    + '  if tools[0].active[0] != 450 || heat.heaters[tools[0].heaters[0]].state != "active"\n'
    + '    M568 P0 A0\n    abort "not heating"\n  M116 P0\n'
    + "G1 Z5 F300\nG1 X10 Y10 F3000\nG1 Z0 F300\nG1 X20 Y10 F300\nG1 Z5 F300\nG1 Z30 F300\n"
    + 'M568 P0 A0\nM400\nM291 P"done" S2 T0\n'
)
HOMED = 'G10 L2 P1 X0 Y0 Z0\nG54\nG28\nM400\nM291 P"jog" S3 T0 X1 Y1 Z1\nG10 L20 P1 X10 Y10 Z0\n'


def test_good_program_passes():
    assert check_rrf(GOOD) == []
    assert check_rrf(FIRMWARE) == []
    homed = FIRMWARE.replace("G10 L2 P1 X0 Y0 Z0\nG54\nG92 X10 Y10 Z0\n", HOMED)
    assert homed != FIRMWARE and check_rrf(homed) == []
    late = homed.replace("G54\nG28\n", "G28\nG54\n").replace("G10 L2 P1 X0 Y0 Z0\n", "", 1)
    late = late.replace("G28\n", "G28\nG10 L2 P1 X0 Y0 Z0\n")
    assert any("G28 before the work offsets are cleared" in p for p in check_rrf(late))


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        ("G4 P0.5", "G4 P is integer milliseconds"),
        ("M84", "not an allowed command"),
        ("G0 X1 Y1", "not an allowed command"),
        ('M291 P"it\'s" S2 T0', "lone apostrophe"),
        ('M291 P"say "hi"" S2 T0', "closing quote"),
        ('M291 P"open S2 T0', "unterminated"),
        ('M291 P"wait" S1 T5', "must block"),
        ("G1 X20 Y10", "G1 without F"),
        ("G1 X20 Y10 Fnan", "not a plain number"),
        ("G1 Xinf Y10 F300", "not a plain number"),
        ("G1 X20 Y10 F1e3", "not a plain number"),
        ("G1 Z-0.5 F300", "below the sealing height"),
        ("G1 X1 Y1 F300 ; " + "x" * 190, "longer than 200"),
        ('M291 P"' + "x" * 200 + '" S2 T0', "M291 line of 200"),
        ("M568 P0", "M568 needs"),
        ('G1 Z5 F300\nM291 P"late" S2 T0', "below the park height"),
        ("M116", "M116 without P"),
        ("G1 X20 Y10 F300 \x07", "non-printable"),
    ],
)
def test_checker_catches(line, expected):
    problems = check_rrf(GOOD + line + "\n")
    assert any(expected in p for p in problems), problems


def test_checker_catches_structure():
    start = HEADER + "G21\nG90\n" + ZERO
    assert any("first motion" in p for p in check_rrf(start.replace("Z30 F", "X1 Y1 F")))
    assert any("before G21" in p for p in check_rrf(HEADER + "G1 Z5 F300\nG21\nG90\n"))
    assert any("missing" in p for p in check_rrf("G21\n"))
    assert any("requires RepRapFirmware" in p for p in check_rrf("G21\nG90\n" + ZERO))
    no_plunge = start.replace("G1 Z30 F300\n", "") + "G1 Z0 F300\nG1 X5 Y5 F300\n"
    assert any("without a plunge" in p for p in check_rrf(no_plunge))


@pytest.mark.parametrize(
    ("change", "expected"),
    [
        (("G92 X10 Y10 Z0\n", ""), "insufficient axes homed"),
        (("G92 X10 Y10 Z0\n", "G92 X10 Y10 Z1\n"), "G92 must set X, Y and Z0"),
        ((LIMITS, LIMITS.split("if move.axes[1]")[0]), "machine-limit check"),
        (("G21\nG90\nM568 P0 A0\n", "G21\nG90\n"), "heater not switched off first"),
        (
            (
                'M400\nM291 P"Load the weight on the cold iron, OK heats" S3 T0\nM568 P0 S450\n',
                'M568 P0 S450\nM400\nM291 P"Load the weight on the cold iron, OK heats" S3 T0\n',
            ),
            "set-point before the cold-iron prompt",
        ),
        (("G10 L2 P1 X0 Y0 Z0\n", ""), "offsets not cleared"),
        (("M220 S100\n", ""), "M220 S100"),
        (("G1 Z30 F300\n", "G1 Z5 F300\n"), "park height"),
        (("G1 Z30 F300\nM568 P0 A0", "G1 Z10 F300\nM568 P0 A0"), "park height"),
        (("M568 P0 A0\nM400", "M400"), "heater is left on"),
        ((' || heat.heaters[tools[0].heaters[0]].state != "active"', ""), "M116 without checking"),
        (
            ("G1 Z5 F300\nG1 X10 Y10", 'M291 P"again" S3 T0\nG1 Z5 F300\nG1 X10 Y10'),
            "heater switched on before the operator prompt",
        ),
        (("M568 P0 S450\n", ""), "without a set-point"),
        (('    abort "refused"', 'abort "refused"'), "abort outside an if"),
        (('    abort "refused"', "    abort refused"), "abort needs a quoted message"),
    ],
)
def test_checker_catches_start_and_end_traps(change, expected):
    old, new = change
    assert old in FIRMWARE
    problems = check_rrf(FIRMWARE.replace(old, new, 1))
    assert any(expected in p for p in problems), problems


def test_line_limit_follows_the_stated_version():
    line = "G4 S0.5 ; " + "x" * 220 + "\n"
    assert any("longer than 200" in p for p in check_rrf(GOOD + line))
    newer = GOOD.replace("RepRapFirmware 3.3", "RepRapFirmware 3.4")
    assert not any("longer" in p for p in check_rrf(newer + line))

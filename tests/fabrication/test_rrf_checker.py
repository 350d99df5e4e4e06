"""A small RepRapFirmware line checker, and tests that it catches each trap.

``check_rrf(text)`` tokenises every line (quoted strings with RRF's ``""``
and ``''`` escapes, ``;`` comments) and returns a list of problems:

- line length: < 256 characters (RRF's line buffer), M291 lines < 200;
- printable ASCII only, no control characters in strings;
- quoted strings closed, ``"`` doubled, every apostrophe doubled (a lone
  ``'`` lowercases the next letter in RRF);
- numbers plain decimals (no NaN, inf, exponents);
- only known commands (G1, G4, G21, G90, M116, M291, M400, M568), no G0
  and no deprecated M84;
- ``G21`` and ``G90`` before the first motion; the first motion a Z lift;
- ``F`` on every G1; ``G4`` with S (seconds), never P;
- no Z below the sealing height, no XY move at the sealing height that
  did not start from a ``G1 Z`` plunge or a lead ramp on the same stroke;
- M291 with P"..", S2 or S3 and T0; M568 with P and A in 0..2; M116 with P.
"""

from __future__ import annotations

import re

import pytest

__all__ = ["check_rrf", "tokenise"]

KNOWN = {"G1", "G4", "G21", "G90", "M116", "M291", "M400", "M568"}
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


def check_rrf(text: str, seal_z: float = 0.0) -> list[str]:
    """Problems found in an RRF program (empty when it passes)."""
    problems: list[str] = []
    units = absolute = moved = lowered = False
    z: float | None = None
    for n, line in enumerate(text.splitlines(), start=1):

        def bad(msg: str, n: int = n) -> None:
            problems.append(f"line {n}: {msg}")

        if len(line) >= 256:
            bad("longer than 255 characters")
        if any(not (" " <= c <= "~") for c in line):
            bad("non-printable or non-ASCII character")
        if not line.strip() or line.lstrip().startswith(";"):
            continue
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
            bad(f"{cmd}: not an allowed command" + (" (deprecated)" if cmd == "M84" else ""))
            continue
        if cmd == "M291" and len(line) >= 200:
            bad("M291 line of 200 characters or more")
        num = {k: float(v) for k, (v, q) in params.items() if not q and NUMBER.match(v)}
        if cmd == "G21":
            units = True
        elif cmd == "G90":
            absolute = True
        elif cmd == "G1":
            if not (units and absolute):
                bad("motion before G21 and G90")
            if "F" not in num:
                bad("G1 without F")
            xy = "X" in num or "Y" in num
            if not moved and (xy or "Z" not in num):
                bad("first motion is not a Z lift")
            moved = True
            if "Z" in num:
                if num["Z"] < seal_z - 1e-9:
                    bad(f"Z{num['Z']} below the sealing height {seal_z}")
                if z is not None and num["Z"] < z and num["Z"] <= seal_z + 1e-9:
                    lowered = True
                z = num["Z"]
            elif xy and z is not None and z <= seal_z + 1e-9 and not lowered:
                bad("XY move at sealing height without a plunge")
            if "Z" in num and num["Z"] > seal_z + 1e-9:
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
        elif cmd == "M568":
            if "P" not in num or num.get("A") not in (0.0, 1.0, 2.0):
                bad("M568 needs P<tool> and A0/A1/A2")
        elif cmd == "M116" and "P" not in num:
            bad("M116 without P<tool>")
    if not units or not absolute:
        problems.append("G21 or G90 missing")
    return problems


GOOD = "\n".join(
    [
        "; comment with 'quotes' and \"anything\"",
        "G21",
        "G90",
        "G1 Z5 F300",
        "M400",
        'M291 R"tubenet: it\'\'s ""ok""" P"Set the station to 450 C, then press OK." S3 T0',
        "G1 X10 Y10 F3000",
        "G1 Z0 F300",
        "G4 S0.5",
        "G1 X20 Y10 F300 ; sealing",
        "G1 Z5 F300",
        "M568 P0 S450 A2",
        "M116 P0",
        "",
    ]
)


def test_good_program_passes():
    assert check_rrf(GOOD) == []


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        ("G4 P0.5", "G4 P is integer milliseconds"),
        ("M84", "deprecated"),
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
        ("G1 X1 Y1 F300 ; " + "x" * 250, "longer than 255"),
        ('M291 P"' + "x" * 200 + '" S2 T0', "M291 line of 200"),
        ("M568 P0 S450", "M568 needs"),
        ("M116", "M116 without P"),
        ("G1 X20 Y10 F300 \x07", "non-printable"),
    ],
)
def test_checker_catches(line, expected):
    problems = check_rrf(GOOD + line + "\n")
    assert any(expected in p for p in problems), problems


def test_checker_catches_structure():
    assert any("first motion" in p for p in check_rrf("G21\nG90\nG1 X1 Y1 F300\n"))
    assert any("before G21" in p for p in check_rrf("G1 Z5 F300\nG21\nG90\n"))
    assert any("missing" in p for p in check_rrf("G21\n"))
    no_plunge = "G21\nG90\nG1 Z0 F300\nG1 X5 Y5 F300\n"
    assert any("without a plunge" in p for p in check_rrf(no_plunge))

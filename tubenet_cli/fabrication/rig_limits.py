"""Plausible rig values: one table of hard and typical ranges, with sources.

Outside the *hard* range a value is an error (the rig would damage the part,
the iron or itself); outside the *typical* range a warning that names the
range and where it comes from. The paper's rig (Supp. B, "Soldering
process"): v = 300 mm/min (of the order of 100 mm/min without the Teflon
cover), T = 450 C, m = 300 g (about 3 N), a Weller WEETA 1.6 mm conical tip,
one pass. Ranges that the paper does not give are tubenet's judgement and
say so. docs/fabrication.md "Rig plausibility" prints the same table.

Units in the table are the display units (mm, mm/min, s, g, C); ``scale``
converts the Rig's SI value to them. ``relative_to`` makes a range apply
to the difference with another key (travel height above the seal height,
park height above the travel height).
"""

from __future__ import annotations

from dataclasses import dataclass

from tubenet_cli.design.errors import Problem
from tubenet_cli.design.layout import Design
from tubenet_cli.fabrication.settings import MM, PER_MIN

__all__ = ["Limit", "RIG_LIMITS", "rig_problems", "limits_table"]


@dataclass(frozen=True)
class Limit:
    """Hard and typical range of one rig key (display units)."""

    key: str
    unit: str
    scale: float
    hard: tuple[float, float]
    typical: tuple[float, float]
    source: str
    relative_to: str | None = None


_PAPER = "the paper's rig, Supp. B"
RIG_LIMITS: tuple[Limit, ...] = (
    Limit("seam_speed", "mm/min", PER_MIN, (10, 3000), (100, 600),
          f"{_PAPER}: 300 mm/min with the Teflon cover, about 100 mm/min without"),
    Limit("travel_speed", "mm/min", PER_MIN, (60, 20000), (600, 6000),
          "tubenet default 3000 mm/min; hard limit: judgement, beyond a hobby gantry"
          " (the paper's OpenBuilds WorkBee)"),
    Limit("plunge_speed", "mm/min", PER_MIN, (10, 3000), (60, 1000),
          "tubenet default 300 mm/min: the hot tip lands on the sheets at this speed"),
    Limit("temperature", "C", 1.0, (100, 600), (250, 460), f"{_PAPER}: 450 C"),
    Limit("weight", "g", 1e3, (10, 5000), (100, 1000), f"{_PAPER}: 300 g (about 3 N)"),
    Limit("dwell", "s", 1.0, (0, 30), (0, 3),
          "tubenet default 0.5 s; a hot tip standing longer melts through (judgement)"),
    Limit("passes", "", 1.0, (1, 10), (1, 3), f"{_PAPER}: one pass"),
    Limit("overlap", "mm", MM, (0, 20), (0, 5),
          "tubenet default 2 mm: enough to join the welds at a junction (judgement)"),
    Limit("lead", "mm", MM, (0, 50), (0, 10), "tubenet default 0 mm (judgement)"),
    Limit("seal_height", "mm", MM, (0, 20), (0, 2),
          f"{_PAPER}: the tip rests on the sheets, the free rail takes up the travel"),
    Limit("travel_height", "mm", MM, (2, 100), (3, 20),
          "tubenet default 5 mm above the seal: the two sheets, the Teflon cover and the"
          " rail's play are a few tenths of a mm (judgement)", "seal_height"),
    Limit("park_height", "mm", MM, (10, 300), (15, 100),
          "tubenet default 30 mm: the hot tip waits well clear of the sheets (judgement)",
          "travel_height"),
    Limit("tip_diameter", "mm", MM, (0.2, 10), (0.8, 3), f"{_PAPER}: Weller WEETA 1.6 mm"),
)  # fmt: skip
"""Every ranged rig key. ``bed_size`` > 0 is enforced by the schema."""


def _fmt(value: float) -> str:
    return f"{value:.4g}"


def _range(lo: float, hi: float, unit: str) -> str:
    return f"{_fmt(lo)}..{_fmt(hi)}{' ' + unit if unit else ''}"


def _value(design: Design, limit: Limit) -> float:
    value = float(getattr(design.rig, limit.key))
    if limit.relative_to is not None:
        value -= float(getattr(design.rig, limit.relative_to))
    return value * limit.scale


def _check(design: Design, limit: Limit, hard_hi: float | None = None) -> Problem | None:
    value = _value(design, limit)
    unit = f" {limit.unit}" if limit.unit else ""
    what = f"{_fmt(value)}{unit}"
    if limit.relative_to is not None:
        what = f"{_fmt(value)}{unit} above rig.{limit.relative_to}"
    lo, hi = limit.hard[0], limit.hard[1] if hard_hi is None else min(limit.hard[1], hard_hi)
    path = f"rig.{limit.key}"
    if not lo <= value <= hi:
        return Problem(
            design.source,
            path,
            f"{what} is outside the usable range {_range(lo, hi, limit.unit)}"
            f" (typical {_range(*limit.typical, limit.unit)}: {limit.source})",
        )
    t_lo, t_hi = limit.typical
    if not t_lo <= value <= t_hi:
        return Problem(
            design.source,
            path,
            f"{what} is outside the typical range {_range(t_lo, t_hi, limit.unit)}"
            f" ({limit.source})",
            severity="warning",
        )
    return None


def rig_problems(design: Design) -> list[Problem]:
    """Rig values outside their hard (error) or typical (warning) range.

    The overlap is also bounded by the narrowest tube: a run-on longer than a
    tube width reaches the next junction and re-welds finished seams. With
    ``zero: homed`` the file may not set ``rig.origin`` (the jogged zero mark
    is the design's (0, 0)).
    """
    out: list[Problem] = []
    narrowest = min(t.width for t in design.network.tubes) * MM
    for limit in RIG_LIMITS:
        cap = narrowest if limit.key == "overlap" else None
        problem = _check(design, limit, cap)
        if problem is not None:
            if limit.key == "overlap" and problem.severity == "error":
                problem = Problem(
                    problem.file,
                    problem.path,
                    problem.message + f"; the narrowest tube is {_fmt(narrowest)} mm wide: an"
                    " overlap longer than that welds finished seams again",
                )
            out.append(problem)
    rig = design.rig
    if rig.zero == "homed" and "origin" in rig.given:
        # One coordinate story per zero mode (rrf_dialect, "Position"): homed places the
        # pattern's (0, 0) where the operator jogs the tip; an origin would only renumber it.
        out.append(
            Problem(
                design.source,
                "rig.origin",
                "zero: homed places the design's (0, 0) where you jog the cold tip (the zero"
                " mark, G10 L20): rig.origin would not move the pattern. Remove rig.origin,"
                " or use zero: by-hand",
            )
        )
    if rig.temperature_control == "firmware" and rig.temperature >= rig.heater_limit:
        # RRF Tool::SetToolHeaterActiveOrStandbyTemperature refuses temp >= the heater's
        # highest limit ("Requested temperature out of range"); the default limit
        # (DefaultHotEndTemperatureLimit) is 285 C in RRF 3.3 (src/Configuration.h).
        given = (
            "rig.heater_limit" if "heater_limit" in rig.given else "the default rig.heater_limit"
        )
        out.append(
            Problem(
                design.source,
                "rig.temperature",
                f"{_fmt(rig.temperature)} C is at or above the board's heater limit"
                f" ({given} = {_fmt(rig.heater_limit)} C): RepRapFirmware refuses such an M568"
                ' temperature ("Requested temperature out of range") and the job would abort.'
                " Raise the limit in config.g (M143 H<heater> S<limit>) and set"
                " rig.heater_limit to it, or use temperature_control: station",
            )
        )
    return out


def limits_table() -> list[tuple[str, str, str, str]]:
    """(key, hard range, typical range, source) rows, for docs/fabrication.md and tests."""
    rows = []
    for limit in RIG_LIMITS:
        key = limit.key + (f" - {limit.relative_to}" if limit.relative_to else "")
        rows.append(
            (key, _range(*limit.hard, limit.unit), _range(*limit.typical, limit.unit), limit.source)
        )
    return rows

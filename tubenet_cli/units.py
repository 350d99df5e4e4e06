"""Quantities with units: one table and one parser for files, CLI and schema.

Every dimensional value in a design carries its unit (``"15 mm"``,
``"1.2 bar"``, ``"4 mN*m"``). ``parse_quantity`` returns the SI value
(temperatures in degrees Celsius); a bare number is refused with a hint.

>>> parse_quantity("15 mm", "length")
0.015
>>> parse_quantity("1.2 bar", "pressure")
120000.0
"""

from __future__ import annotations

import math
import re

__all__ = [
    "KINDS",
    "EXAMPLES",
    "QuantityError",
    "parse_quantity",
    "format_units",
    "scaled",
    "display",
]


class QuantityError(ValueError):
    """A value that is not a valid quantity of the expected kind."""


# unit -> factor to SI, per kind. Spellings are matched case-sensitively
# (mN != MN), after removing spaces around '*', '.', '/' and '·'.
KINDS: dict[str, dict[str, float]] = {
    "length": {
        "m": 1.0,
        "cm": 1e-2,
        "mm": 1e-3,
        "um": 1e-6,
        "µm": 1e-6,
        "μm": 1e-6,
        "in": 0.0254,
        "mil": 25.4e-6,
    },
    "pressure": {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "bar": 1e5, "mbar": 1e2, "psi": 6894.757293168},
    "modulus": {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9},
    "bending_stiffness": {"N*m": 1.0, "mN*m": 1e-3, "uN*m": 1e-6, "µN*m": 1e-6, "μN*m": 1e-6},
    "mass": {"kg": 1.0, "g": 1e-3},
    "speed": {"m/s": 1.0, "mm/s": 1e-3, "mm/min": 1e-3 / 60, "m/min": 1 / 60, "cm/s": 1e-2},
    "angle": {"rad": 1.0, "deg": math.pi / 180, "°": math.pi / 180},
    "time": {"s": 1.0, "ms": 1e-3, "min": 60.0},
    "temperature": {"C": 1.0, "degC": 1.0, "°C": 1.0, "K": 1.0},
    "force": {
        "N": 1.0,
        "mN": 1e-3,
        "kN": 1e3,
        "gf": 9.80665e-3,
        "kgf": 9.80665,
        "lbf": 4.4482216152605,
    },
    "areal_density": {
        "kg/m2": 1.0,
        "kg/m^2": 1.0,
        "kg/m²": 1.0,
        "g/m2": 1e-3,
        "g/m^2": 1e-3,
        "g/m²": 1e-3,
        "gsm": 1e-3,
    },
}

EXAMPLES: dict[str, str] = {
    "length": "'15 mm'",
    "pressure": "'80 kPa'",
    "modulus": "'4 GPa'",
    "bending_stiffness": "'4 mN*m'",
    "mass": "'300 g'",
    "speed": "'300 mm/min'",
    "angle": "'30 deg'",
    "time": "'0.5 s'",
    "temperature": "'450 C'",
    "force": "'2 N'",
    "areal_density": "'220 g/m2'",
}

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_QUANTITY = re.compile(rf"^\s*({_NUMBER})\s*([^\d\s].*?)?\s*$")


def format_units(kind: str) -> str:
    """The accepted unit spellings of a kind, for messages."""
    return ", ".join(KINDS[kind])


def _normalise_unit(unit: str) -> str:
    unit = re.sub(r"\s*([*.·/])\s*", r"\1", unit.strip())
    return unit.replace("·", "*").replace("N.m", "N*m").replace("Nm", "N*m")


def _did_you_mean(unit: str, kind: str) -> str:
    """The unit of ``kind`` that ``unit`` was probably meant to be (``kpa`` -> ``kPa``), or "".

    Units stay case-sensitive (mN is not MN): the suggestion only names the spelling.
    """
    import difflib

    names = {name.lower(): name for name in KINDS[kind]}
    close = difflib.get_close_matches(unit.lower(), list(names), n=1, cutoff=0.6)
    return names[close[0]] if close else ""


def parse_quantity(value: object, kind: str) -> float:
    """Parse ``value`` (``"15 mm"``) as a quantity of ``kind``; return SI.

    Temperatures are returned in degrees Celsius (``"723.15 K"`` -> 450).

    Raises:
        QuantityError: with a message naming the expected kind and an example.
    """
    example = EXAMPLES[kind]
    noun = kind.replace("_", " ")
    article = "an" if noun[0] in "aeiou" else "a"
    if isinstance(value, bool) or value is None:
        raise QuantityError(f"expected {article} {noun} such as {example}, got {value!r}")
    if isinstance(value, (int, float)):
        raise QuantityError(
            f"expected {article} {noun} with its unit, such as {example}; "
            f"got the bare number {value!r} (units: {format_units(kind)})"
        )
    if not isinstance(value, str):
        raise QuantityError(f"expected {article} {noun} such as {example}, got {value!r}")
    match = _QUANTITY.match(value)
    if not match:
        raise QuantityError(f"expected {article} {noun} such as {example}, got {value!r}")
    number, unit = match.group(1), match.group(2)
    if not unit:
        raise QuantityError(
            f"expected {article} {noun} with its unit, such as {example}; "
            f"got {value!r} without a unit (units: {format_units(kind)})"
        )
    unit = _normalise_unit(unit)
    factors = KINDS[kind]
    if unit not in factors:
        hint = _did_you_mean(unit, kind)
        raise QuantityError(
            f"unknown unit {unit!r} for {article} {noun} in {value!r}: "
            + (f"did you mean {hint!r}? (units: {format_units(kind)})" if hint else
               f"use one of: {format_units(kind)}")
        )  # fmt: skip
    magnitude = float(number)
    if not math.isfinite(magnitude) or abs(magnitude) > 1e12:
        raise QuantityError(f"{value!r} is not a usable {noun}")
    if kind == "temperature" and unit == "K":
        return magnitude - 273.15
    return magnitude * factors[unit]


def scaled(value: float, factor: float) -> float:
    """An SI value in a display unit, ``value * factor`` in one correctly rounded step.

    The one SI-to-display rule of every report (predict, load, targets): a factor
    below 1 that is the reciprocal of a whole number (``1e-3``: Pa -> kPa, N/m ->
    N/mm) divides by that number, so 30000 Pa is 30.0 kPa exactly and every value is
    the double nearest its true quotient (multiplying by the double ``1e-3``, itself
    rounded, is off by one unit in the last place for about one value in seven);
    other factors (``1e3``: m -> mm, 180/pi) multiply.
    """
    if 0.0 < factor < 1.0:
        divisor = round(1.0 / factor)
        if divisor * factor == 1.0:
            return float(value / divisor)
    return float(value * factor)


def display(value: float | None, factor: float = 1.0) -> float | None:
    """:func:`scaled` at full precision, None for a missing or non-finite value."""
    if value is None or not math.isfinite(value):
        return None
    return scaled(value, factor)

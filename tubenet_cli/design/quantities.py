"""Pydantic field types for quantities with units (see ``tubenet_cli.units``).

Each type validates a string such as ``"15 mm"`` into its SI float and
publishes, in the JSON Schema, a string with a pattern of its own units
(``"15 mm/h"`` is not a length) and an example. :func:`standard_schema`
turns the numeric bounds pydantic attaches to such strings (``gt``, ``ge``,
which are not JSON Schema keywords, and ``minimum`` on a string, which does
nothing) into the pattern itself (no minus sign; no zero for ``> 0``) and
words in the description.
"""

from __future__ import annotations

import re
from typing import Annotated, Any

from pydantic import BeforeValidator, WithJsonSchema

from tubenet_cli.units import EXAMPLES, KINDS, format_units, parse_quantity

__all__ = [
    "Length",
    "Pressure",
    "Modulus",
    "BendingStiffness",
    "Mass",
    "Speed",
    "Angle",
    "Duration",
    "Temperature",
    "ArealDensity",
    "quantity_schema",
    "quantity_pattern",
    "standard_schema",
]

_SIGNED = r"[-+]?(?:\d+\.?\d*|\.\d+)"
_NON_NEGATIVE = r"\+?(?:\d+\.?\d*|\.\d+)"
_POSITIVE = r"\+?(?:\d*[1-9]\d*(?:\.\d*)?|\d*\.\d*[1-9]\d*)"  # a non-zero digit somewhere
_EXPONENT = r"(?:[eE][-+]?\d+)?"
_SIGNS = {"any": _SIGNED, "non-negative": _NON_NEGATIVE, "positive": _POSITIVE}


def _unit_regex(unit: str) -> str:
    """A unit spelling as the loader accepts it: spaces around * / allowed, N*m also N.m, N·m, Nm."""
    parts = []
    for char in unit:
        if char == "*":
            parts.append(r"(?:\s*[*.·]\s*|)")
        elif char == "/":
            parts.append(r"\s*/\s*")
        else:
            parts.append(re.escape(char))
    return "".join(parts)


def quantity_pattern(kind: str, sign: str = "any") -> str:
    """Regular expression (ECMA 262 subset) of a quantity string of ``kind``.

    Args:
        kind: a key of ``units.KINDS``.
        sign: ``"any"``, ``"non-negative"`` (no minus sign) or ``"positive"``
            (also not zero).
    """
    units = sorted(KINDS[kind], key=len, reverse=True)
    alternatives = "|".join(_unit_regex(u) for u in units)
    return rf"^\s*{_SIGNS[sign]}{_EXPONENT}\s*(?:{alternatives})\s*$"


def quantity_schema(kind: str) -> dict[str, Any]:
    """JSON Schema of a quantity string of ``kind``."""
    example = EXAMPLES[kind].strip("'")
    return {
        "type": "string",
        "pattern": quantity_pattern(kind),
        "examples": [example],
        "description": f"a {kind.replace('_', ' ')} with its unit ({format_units(kind)})",
    }


_SI = {
    "length": "m",
    "pressure": "Pa",
    "modulus": "Pa",
    "bending_stiffness": "N*m",
    "mass": "kg",
    "speed": "m/s",
    "angle": "rad",
    "time": "s",
    "temperature": "C",
    "force": "N",
    "areal_density": "kg/m2",
}

_BOUNDS = {
    "gt": ">",
    "exclusiveMinimum": ">",
    "ge": ">=",
    "minimum": ">=",
    "lt": "<",
    "exclusiveMaximum": "<",
    "le": "<=",
    "maximum": "<=",
}


def _standard_quantity(node: dict[str, Any]) -> None:
    kind = next((k for k in KINDS if node.get("pattern") == quantity_pattern(k)), None)
    if kind is None:
        return
    bounds = {key: node.pop(key) for key in list(node) if key in _BOUNDS}
    if not bounds:
        return
    lower = [(k, v) for k, v in bounds.items() if _BOUNDS[k].startswith(">")]
    if any(v == 0 and _BOUNDS[k] == ">" for k, v in lower):
        node["pattern"] = quantity_pattern(kind, "positive")
    elif any(v == 0 for _, v in lower):
        node["pattern"] = quantity_pattern(kind, "non-negative")
    unit = _SI[kind]
    words = ", ".join(f"{_BOUNDS[k]} {v:g}" + (f" {unit}" if v else "") for k, v in bounds.items())
    node["description"] = f"{node['description']}; {words}"


def standard_schema(node: Any) -> Any:
    """Rewrite, in place, quantity strings' numeric bounds into patterns and words; return ``node``."""
    if isinstance(node, dict):
        if node.get("type") == "string" and "pattern" in node:
            _standard_quantity(node)
        for value in node.values():
            standard_schema(value)
    elif isinstance(node, list):
        for value in node:
            standard_schema(value)
    return node


_PARSED_MAX = 4096
"""Quantity strings kept parsed per kind (a goal's search loads hundreds of candidates
that share most of their strings: "250 mm", "1 mm", "40 kPa"...)."""


def _quantity(kind: str) -> Any:
    parsed: dict[str, float] = {}

    def parse(value: object) -> float:
        if type(value) is not str:  # refused with parse_quantity's message, or parsed
            return parse_quantity(value, kind)
        found = parsed.get(value)
        if found is None:  # a string parse_quantity refuses raises here, every time
            found = parse_quantity(value, kind)
            if len(parsed) < _PARSED_MAX:
                parsed[value] = found
        return found

    return Annotated[float, BeforeValidator(parse), WithJsonSchema(quantity_schema(kind))]


Length = _quantity("length")
Pressure = _quantity("pressure")
Modulus = _quantity("modulus")
BendingStiffness = _quantity("bending_stiffness")
Mass = _quantity("mass")
Speed = _quantity("speed")
Angle = _quantity("angle")
Duration = _quantity("time")
Temperature = _quantity("temperature")
ArealDensity = _quantity("areal_density")

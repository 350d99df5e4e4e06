"""The ``targets:`` list of a design file: what the inflated network should do.

Each target names one quantity at one gauge ``pressure`` (``first_contact``
is itself a pressure and takes none) with a ``tolerance``: ``"2 %"`` of the
wanted value, or an absolute value in the quantity's units (a length for
``radius``, ``end_to_end``, ``helix`` and ``profile`` -- the RMS distance --,
a curvature ``"1.5 1/m"`` for ``curvature``, a pressure for
``first_contact``, a bare number for ``shrink_ratio``). Checked by
``tubenet predict`` (targets table), ``tubenet validate --targets`` and met
by ``tubenet design`` (``tubenet_cli.intent``).
"""

from __future__ import annotations

import math
import re
from typing import Annotated, Any, Literal, get_args

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, WithJsonSchema, model_validator

from tubenet_cli.design.quantities import Angle, Length, Pressure, quantity_schema
from tubenet_cli.units import QuantityError, parse_quantity

__all__ = [
    "LoadTargetSpec",
    "QUANTITIES",
    "Quantity",
    "ProfileSpec",
    "HelixTargetSpec",
    "TargetSpec",
    "parse_curvature",
    "parse_tolerance",
]

Quantity = Literal[
    "radius",
    "curvature",
    "profile",
    "helix",
    "shrink_ratio",
    "end_to_end",
    "first_contact",
    "load",
    "cone_angle",
    "height",
]
"""A target quantity (the key a target gives)."""

QUANTITIES: tuple[Quantity, ...] = get_args(Quantity)
"""The target quantities; a target gives exactly one of them."""

RADIAL_QUANTITIES: tuple[Quantity, ...] = ("cone_angle", "height")
"""The quantities of a radial layout's cone (docs/radial.md); strips take the others."""

_CURVATURE_UNITS = {"1/m": 1.0, "1/cm": 1e2, "1/mm": 1e3}
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_CURVATURE = re.compile(rf"^\s*({_NUMBER})\s*(1\s*/\s*(?:m|cm|mm))\s*$")
_PERCENT = re.compile(rf"^\s*({_NUMBER})\s*%\s*$")


def parse_curvature(value: object) -> float:
    """``"33 1/m"`` (or 1/cm, 1/mm) -> curvature in 1/m.

    Raises:
        QuantityError: naming the accepted units.
    """
    match = _CURVATURE.match(value) if isinstance(value, str) else None
    if match is None:
        raise QuantityError(
            f"expected a curvature with its unit, such as '33 1/m' (units: 1/m, 1/cm, 1/mm); "
            f"got {value!r}"
        )
    unit = match.group(2).replace(" ", "")
    return float(match.group(1)) * _CURVATURE_UNITS[unit]


def _curvature(value: object) -> float:
    return parse_curvature(value)


Curvature = Annotated[
    float,
    BeforeValidator(_curvature),
    WithJsonSchema(
        {
            "type": "string",
            "pattern": rf"^\s*{_NUMBER}\s*1\s*/\s*(m|cm|mm)\s*$",
            "examples": ["33 1/m"],
            "description": "a curvature with its unit (1/m, 1/cm, 1/mm)",
        }
    ),
]

TOLERANCE_KIND: dict[Quantity, str] = {
    "radius": "length",
    "end_to_end": "length",
    "profile": "length",
    "helix": "length",
    "curvature": "curvature",
    "first_contact": "pressure",
    "shrink_ratio": "number",
    "load": "length",
    "cone_angle": "angle",
    "height": "length",
}
"""Units of an absolute tolerance, per quantity."""


def parse_tolerance(value: object, quantity: Quantity) -> tuple[float, bool]:
    """A tolerance -> (value, relative): ``"2 %"`` -> (0.02, True), ``"1 mm"`` -> (0.001, False).

    Raises:
        QuantityError: the value is neither a percentage nor a positive value in the
            quantity's units.
    """
    kind = TOLERANCE_KIND[quantity]
    match = _PERCENT.match(value) if isinstance(value, str) else None
    if match is not None:
        number, relative = float(match.group(1)) / 100.0, True
    elif kind == "number":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise QuantityError(f"expected a percentage such as '2 %' or a number, got {value!r}")
        number, relative = float(value), False
    elif kind == "curvature":
        number, relative = parse_curvature(value), False
    else:
        try:
            number, relative = parse_quantity(value, kind), False
        except QuantityError as error:
            raise QuantityError(f"{error}, or a percentage such as '2 %'") from None
    if not math.isfinite(number) or number <= 0:
        raise QuantityError(f"the tolerance must be positive, got {value!r}")
    return number, relative


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


class ProfileSpec(_Strict):
    """A wanted centre line: points (x, y) in ``units``, in the plane of the cross-section."""

    units: Literal["mm", "cm", "m", "in"] = "mm"
    points: list[tuple[float, float]] = Field(min_length=3, max_length=10000)

    def points_m(self) -> list[tuple[float, float]]:
        """The points in metres."""
        scale = {"mm": 1e-3, "cm": 1e-2, "m": 1.0, "in": 0.0254}[self.units]
        return [(x * scale, y * scale) for x, y in self.points]


class HelixTargetSpec(_Strict):
    """A wanted helix: radius and pitch of a zone with a pitch angle."""

    radius: Length = Field(gt=0)
    pitch: Length = Field(gt=0)
    zone: str | None = Field(None, description="zone name; default: the only pitched zone")


def _force(value: object) -> float:
    return parse_quantity(value, "force")


Force = Annotated[float, BeforeValidator(_force), WithJsonSchema(quantity_schema("force"))]


class LoadTargetSpec(_Strict):
    """A wanted span under an end force (``tubenet load``): ``case``, ``force``, ``span``."""

    case: Literal["pull", "cantilever"] = Field(description="the load case of `tubenet load`")
    force: Force = Field(ge=0, description="the end force")
    span: Length = Field(gt=0, description="wanted end-to-end span under the force")
    direction: Angle = Field(0.0, description="cantilever: force direction from the clamped chord")


_Tolerance = Annotated[
    str | float,
    Field(description="'2 %' of the wanted value, or a value in the target's units"),
]


class TargetSpec(_Strict):
    """One target: a ``pressure``, one quantity and a ``tolerance``."""

    name: str | None = Field(None, max_length=80, description="a label for reports")
    pressure: Pressure | None = Field(None, gt=0, description="gauge pressure of the target")
    radius: Length | None = Field(None, gt=0, description="network mean radius")
    curvature: Curvature | None = Field(None, description="network mean curvature (signed)")
    profile: ProfileSpec | None = None
    helix: HelixTargetSpec | None = None
    shrink_ratio: float | None = Field(None, gt=0, le=1, description="L/L0")
    end_to_end: Length | None = Field(None, gt=0, description="distance between the edges")
    first_contact: Pressure | None = Field(
        None, gt=0, description="pressure at which neighbours first touch"
    )
    load: LoadTargetSpec | None = Field(None, description="span under an end force")
    cone_angle: Angle | None = Field(
        None, gt=0, description="apex angle of a radial layout's cone (pressures[].cone)"
    )
    height: Length | None = Field(None, gt=0, description="height of a radial layout's cone")
    tolerance: _Tolerance

    @model_validator(mode="after")
    def _one_quantity(self) -> TargetSpec:
        given = [q for q in QUANTITIES if getattr(self, q) is not None]
        if len(given) != 1:
            raise ValueError(
                f"give exactly one of {', '.join(QUANTITIES)}"
                + (f" (got {', '.join(given)})" if given else "")
            )
        if given[0] == "first_contact" and self.pressure is not None:
            raise ValueError("`first_contact` is itself a pressure: drop `pressure`")
        if given[0] != "first_contact" and self.pressure is None:
            raise ValueError(f"a {given[0]} target needs a `pressure`")
        try:
            parse_tolerance(self.tolerance, given[0])
        except QuantityError as error:
            raise ValueError(f"tolerance: {error}") from None
        return self

    @property
    def quantity(self) -> Quantity:
        """The quantity this target sets."""
        return next(q for q in QUANTITIES if getattr(self, q) is not None)


def target_json_schema_fix(schema: dict[str, Any]) -> None:
    """State in the JSON Schema what the validator checks: exactly one quantity."""
    spec = schema["$defs"].get("TargetSpec")
    if spec is not None:
        spec["oneOf"] = [{"required": [q]} for q in QUANTITIES]
        spec["required"] = sorted(set(spec.get("required", [])) | {"tolerance"})


__all__ += ["target_json_schema_fix", "Curvature", "TOLERANCE_KIND", "RADIAL_QUANTITIES"]

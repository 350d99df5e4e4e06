"""The design format's JSON Schema (draft 2020-12), standard keywords only.

Generated from the pydantic models of ``tubenet_cli.design.schema``; the
numeric bounds of quantity strings (``Field(gt=0)`` on ``"15 mm"``), which
pydantic writes as the non-standard ``gt`` or drops, become patterns (no
minus sign for >= 0, no zero either for > 0) and words in the description
(``quantities.standard_schema``); the model validators' cross-field rules
that JSON Schema can state are added by hand.
"""

from __future__ import annotations

from typing import Annotated, Any

from tubenet_cli.design.free_schema import free_json_schema_fix
from tubenet_cli.design.quantities import standard_schema
from tubenet_cli.design.schema import _MODELS, DesignSpec
from tubenet_cli.design.target_spec import target_json_schema_fix

__all__ = ["design_json_schema"]


_BOUND_NAMES = ("gt", "ge", "lt", "le")


def _field_bounds(schema: dict[str, Any], extra: tuple[Any, ...] = ()) -> dict[str, Any]:
    """Put each model field's numeric bounds on its quantity strings (as ``gt``... for now).

    pydantic keeps ``Field(gt=0)`` of a quantity string only on optional fields;
    this puts every field's bounds on all the quantity strings of its schema, in
    place, for ``quantities.standard_schema`` to turn into patterns and words.
    """
    models: dict[str, Any] = {m.__name__: m for m in (*_MODELS, *extra)}
    for name, node in [*schema.get("$defs", {}).items(), ("DesignSpec", schema)]:
        model = models.get(name)
        if model is None:
            continue
        for field, info in model.model_fields.items():
            bounds = {
                key: getattr(item, key)
                for item in [*info.metadata, *_nested_metadata(info.annotation)]
                for key in _BOUND_NAMES
                if getattr(item, key, None) is not None
            }
            prop = node.get("properties", {}).get(info.alias or field)
            if bounds and prop is not None:
                _add_bounds(prop, bounds)
    return schema


def _nested_metadata(annotation: Any) -> list[Any]:
    """Metadata of the ``Annotated`` types inside an annotation (``list[Annotated[...]]``)."""
    from typing import get_args, get_origin

    out: list[Any] = []
    if get_origin(annotation) is Annotated:
        for item in annotation.__metadata__:  # a Field(...) inside Annotated keeps its own list
            out.extend(getattr(item, "metadata", None) or [item])
    for arg in get_args(annotation):
        if arg is not annotation:
            out.extend(_nested_metadata(arg))
    return out


def _add_bounds(node: Any, bounds: dict[str, Any]) -> None:
    if isinstance(node, dict):
        if node.get("type") == "string" and "pattern" in node and "examples" in node:
            for key, value in bounds.items():
                node.setdefault(key, value)
        for value in node.values():
            _add_bounds(value, bounds)
    elif isinstance(node, list):
        for value in node:
            _add_bounds(value, bounds)


def _radial_network(schema: dict[str, Any]) -> None:
    """``network`` is a strip network or a radial one (``layout: radial``), in place."""
    from tubenet_cli.design.radial_spec import RADIAL_MODELS, RadialNetworkSpec

    radial = standard_schema(_field_bounds(RadialNetworkSpec.model_json_schema(), RADIAL_MODELS))
    defs = schema["$defs"]
    for name, node in radial.pop("$defs", {}).items():
        defs.setdefault(name, node)
    radial["allOf"] = [
        {"oneOf": [{"required": ["inner_radius"]}, {"required": ["inner_diameter"]}]},
        {"oneOf": [{"required": ["outer_radius"]}, {"required": ["outer_diameter"]}]},
        {"anyOf": [{"required": ["spokes"]}, {"required": ["spoke_angle"]}]},
    ]
    defs["RadialNetworkSpec"] = radial
    network = schema["properties"]["network"]
    schema["properties"]["network"] = {
        "anyOf": [network, {"$ref": "#/$defs/RadialNetworkSpec"}],
        "description": "a strip network (tubes or zones) or a radial one (layout: radial)",
    }


def design_json_schema() -> dict[str, Any]:
    """JSON Schema (draft 2020-12) of the design format, for editors and CI.

    Standard keywords only: the numeric bounds of quantity strings become their
    patterns (no minus sign for >= 0, no zero either for > 0) and words.
    """
    schema = standard_schema(_field_bounds(DesignSpec.model_json_schema()))
    sheet = {"anyOf": [{"type": "string"}, {"$ref": "#/$defs/MaterialSpec"}]}
    props = schema["$defs"]["SheetsSpec"]["properties"]
    for face in ("recto", "verso"):
        props[face] = {**sheet, "description": f"{face} sheet: library name or properties"}
    # cross-field rules of the model validators that JSON Schema can state
    defs = schema["$defs"]
    defs["InletSpec"]["if"] = {
        "properties": {"connector": {"const": "custom"}},
        "required": ["connector"],
    }
    defs["InletSpec"]["then"] = {"required": ["width"]}
    defs["NetworkSpec"]["oneOf"] = [{"required": ["tubes"]}, {"required": ["zones"]}]
    defs["TubesSpec"]["oneOf"] = [{"required": ["width"]}, {"required": ["repeat"]}]
    _radial_network(schema)  # network.layout: radial (issue 26)
    target_json_schema_fix(schema)  # targets: exactly one quantity
    free_json_schema_fix(schema)  # goals: `between` / `choose` where a value may be free
    defs["MaterialEntrySpec"]["oneOf"] = [
        {"required": ["bending_stiffness"]},
        {"required": ["youngs_modulus", "poisson_ratio"]},
    ]
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "tubenet design, format 1"
    return schema

"""Free parameters: ``{between: [LO, HI]}`` and ``{choose: [A, B, ...]}`` in a design file.

A file with free parameters is a *goal* (``tubenet design`` finds the values).
``find_free`` is a pre-pass over the parsed YAML: it finds every
``between``/``choose`` mapping, checks that it sits at a key that may be free
(error, located, elsewhere) and that its values parse with that key's units;
``substitute`` writes candidate values into a copy of the data, which then
goes through the normal strict loader -- the schema models never see a free
parameter. ``replace_in_text`` writes the values found into the original text
(comments kept), using the YAML node spans.
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass
from typing import Any

import yaml

from tubenet_cli.design.errors import Problem
from tubenet_cli.design.yaml_source import Positions, dotted
from tubenet_cli.units import KINDS, QuantityError, parse_quantity

__all__ = [
    "FreeParameter",
    "ALLOWED",
    "find_free",
    "substitute",
    "replace_in_text",
    "format_value",
]

INT, NAME = "<int>", "<name>"
_TUBES = {
    ("width",): "length",
    ("width", INT): "length",
    ("repeat", INT): "length",
    ("count",): "integer",
}
_STIFF = {("faces",): "faces", ("faces", "alternate"): "integer", ("patch",): "name"}


def _allowed() -> dict[tuple[Any, ...], str]:
    out: dict[tuple[Any, ...], str] = {
        ("network", "length"): "length",
        ("network", "seam_width"): "length",
        ("network", "pitch_angle"): "angle",
        ("network", "zones", INT, "pitch_angle"): "angle",
        ("patches", NAME, "material"): "name",
        ("patches", NAME, "measured_stiffness"): "bending_stiffness",
        ("sheets", "recto"): "name",
        ("sheets", "verso"): "name",
    }
    for key in ("inner_radius", "inner_diameter", "outer_radius", "outer_diameter", "hub"):
        out[("network", key)] = "length"  # a radial layout (docs/radial.md)
    out[("network", "manifold", "width")] = "length"
    out[("network", "spokes")] = "integer"
    out[("network", "spoke_angle")] = "angle"
    for prefix in (("network",), ("network", "zones", INT)):
        out.update({(*prefix, "tubes", *k): v for k, v in _TUBES.items()})
        out.update({(*prefix, "stiffening", *k): v for k, v in _STIFF.items()})
    return out


ALLOWED = _allowed()
"""Key paths that may be free -> their kind (a unit kind, ``integer``, ``name``, ``faces``)."""

NUMERIC = set(KINDS) | {"integer"}


@dataclass(frozen=True)
class FreeParameter:
    """One free value of a goal.

    Attributes:
        path: key path in the file, e.g. ``("network", "tubes", "width", 3)``.
        kind: unit kind (``length``, ``angle``, ``bending_stiffness``), ``integer``,
            ``name`` or ``faces``.
        mode: ``"between"`` (a range) or ``"choose"`` (a list of values).
        low, high: the range, SI (integers for ``integer``); None for ``choose``.
        choices: the values as written, for ``choose``.
        unit: the unit the range was written in (for writing values back).
        line, column: position of the ``between``/``choose`` mapping.
    """

    path: tuple[Any, ...]
    kind: str
    mode: str
    low: float | None
    high: float | None
    choices: tuple[Any, ...]
    unit: str
    line: int | None
    column: int | None

    @property
    def key(self) -> str:
        """Dotted key path."""
        return dotted(self.path)

    @property
    def continuous(self) -> bool:
        """A real-valued range (a smooth optimiser's variable)."""
        return self.mode == "between" and self.kind != "integer"

    def options(self) -> list[Any]:
        """The discrete values to enumerate (choose, or an integer range)."""
        if self.mode == "choose":
            return list(self.choices)
        assert self.low is not None and self.high is not None
        return list(range(int(self.low), int(self.high) + 1))

    def describe(self) -> str:
        """``between 10 mm and 20 mm`` / ``one of recto, verso``."""
        if self.mode == "between":
            low, high = (self.format(v).strip('"') for v in (self.low, self.high))
            return f"between {low} and {high}"
        return "one of " + ", ".join(_flow(c) for c in self.choices)

    def format(self, value: Any) -> str:
        """A value of this parameter as written in a design (units kept)."""
        return format_value(self, value)


def _unit_of(text: Any) -> str:
    match = re.match(r"^\s*[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?\s*(.*?)\s*$", str(text))
    return match.group(1) if match else ""


def format_value(param: FreeParameter, value: Any, digits: int = 6) -> str:
    """YAML text of ``value`` for ``param``: ``"12.35 mm"``, ``7``, ``recto``.

    Numbers (SI) are written in the unit of the range with ``digits`` significant digits.
    """
    if param.kind in KINDS and not isinstance(value, str):
        factor = KINDS[param.kind].get(param.unit.replace(" ", ""), 1.0)
        return f'"{float(value) / factor:.{digits}g} {param.unit}"'
    if param.kind == "integer":
        return str(int(value))
    if param.kind in KINDS and isinstance(value, str):
        return '"' + value.replace('"', "") + '"'
    return _flow(value)


def _flow(value: Any) -> str:
    if isinstance(value, str) and re.fullmatch(r"[A-Za-z][A-Za-z0-9 _./+()-]*", value):
        return value
    text = yaml.safe_dump(value, default_flow_style=True, sort_keys=False).strip()
    return text.removesuffix("...").strip()


def _match(path: tuple[Any, ...]) -> str | None:
    for pattern, kind in ALLOWED.items():
        if len(pattern) == len(path) and all(
            p == q or (p == INT and isinstance(q, int)) or (p == NAME and isinstance(q, str))
            for p, q in zip(pattern, path, strict=True)
        ):
            return kind
    return None


def _is_free(value: Any) -> bool:
    return (
        isinstance(value, dict) and len(value) == 1 and next(iter(value)) in ("between", "choose")
    )


def _parse(param_kind: str, raw: Any) -> float:
    if param_kind == "integer":
        if isinstance(raw, bool) or not isinstance(raw, int):
            raise QuantityError(f"expected a whole number, got {raw!r}")
        return float(raw)
    return parse_quantity(raw, param_kind)


def _one(
    path: tuple[Any, ...], value: dict[str, Any], kind: str, pos: Positions, source: str
) -> tuple[FreeParameter | None, list[Problem]]:
    mode, body = next(iter(value.items()))
    line, col = pos.locate(path)
    where = (*path, mode)

    def problem(message: str) -> tuple[None, list[Problem]]:
        wline, wcol = pos.locate(where)
        return None, [Problem(source, dotted(where), message, wline, wcol)]

    if not isinstance(body, list) or not body:
        return problem(f"`{mode}` takes a list")
    if mode == "between":
        if kind not in NUMERIC:
            return problem(f"`between` needs a numeric key; use `choose` for {dotted(path)}")
        if len(body) != 2:
            return problem("`between` takes two values: [LO, HI]")
        try:
            low, high = (_parse(kind, v) for v in body)
        except QuantityError as error:
            return problem(str(error))
        if not low < high:
            return problem(f"`between` needs LO < HI, got {body[0]!r} and {body[1]!r}")
        unit = _unit_of(body[0]) if kind in KINDS else ""
        return FreeParameter(path, kind, mode, low, high, (), unit, line, col), []
    if len(body) < 2:
        return problem("`choose` takes at least two values")
    if kind in NUMERIC:
        try:
            for v in body:
                _parse(kind, v)
        except QuantityError as error:
            return problem(str(error))
    if any(_is_free(v) for v in body):
        return problem("free parameters do not nest")
    unit = _unit_of(body[0]) if kind in KINDS else ""
    return FreeParameter(path, kind, mode, None, None, tuple(body), unit, line, col), []


def find_free(
    data: Any, pos: Positions, source: str
) -> tuple[tuple[FreeParameter, ...], list[Problem]]:
    """Every free parameter of the parsed file, and the misplaced or malformed ones.

    Returns:
        (free parameters in file order, problems located at their key).
    """
    found: list[FreeParameter] = []
    problems: list[Problem] = []

    def walk(node: Any, path: tuple[Any, ...]) -> None:
        if _is_free(node):
            kind = _match(path)
            if kind is None:
                line, col = pos.locate(path)
                problems.append(
                    Problem(
                        source,
                        dotted(path),
                        f"`{next(iter(node))}` is not allowed here: free parameters may set "
                        "tube widths and count, pitch angle, seam width, length, the faces "
                        "pattern and alternation period, a patch's material or measured "
                        "stiffness, the sheets and zone sizes",
                        line,
                        col,
                    )
                )
                return
            param, errors = _one(path, node, kind, pos, source)
            problems.extend(errors)
            if param is not None:
                found.append(param)
            return
        if isinstance(node, dict):
            for key, value in node.items():
                walk(value, (*path, key))
        elif isinstance(node, list):
            for index, value in enumerate(node):
                walk(value, (*path, index))

    walk(data, ())
    found.sort(key=lambda p: (p.line or 0, p.column or 0))
    return tuple(found), problems


def substitute(data: Any, params: tuple[FreeParameter, ...], values: list[Any]) -> Any:
    """A copy of ``data`` with every free parameter set to its value (SI or a choice).

    Only the containers on the way to a free parameter are copied; the rest is shared
    (the loader does not modify its input).
    """
    out = dict(data) if isinstance(data, dict) else list(data)
    copied: set[tuple[Any, ...]] = {()}
    for param, value in zip(params, values, strict=True):
        node = out
        for depth, part in enumerate(param.path[:-1]):
            child_path = param.path[: depth + 1]
            if child_path not in copied:
                child = node[part]
                node[part] = dict(child) if isinstance(child, dict) else list(child)
                copied.add(child_path)
            node = node[part]
        if param.kind in KINDS and not isinstance(value, str):
            node[param.path[-1]] = format_value(param, value, 17).strip('"')
        elif param.kind == "integer":
            node[param.path[-1]] = int(value)
        else:
            node[param.path[-1]] = copy.deepcopy(value)
    return out


def _spans(text: str) -> dict[tuple[Any, ...], tuple[int, int]]:
    """Key path -> (start, end) character offsets of every value node."""
    spans: dict[tuple[Any, ...], tuple[int, int]] = {}

    def walk(node: yaml.Node, path: tuple[Any, ...]) -> None:
        spans[path] = (node.start_mark.index, node.end_mark.index)
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                walk(value, (*path, key.value))
        elif isinstance(node, yaml.SequenceNode):
            for index, item in enumerate(node.value):
                walk(item, (*path, index))

    root = yaml.compose(text, Loader=yaml.SafeLoader)
    if root is not None:
        walk(root, ())
    return spans


def replace_in_text(text: str, params: tuple[FreeParameter, ...], values: list[Any]) -> str:
    """The original text with each free parameter's mapping replaced by its value."""
    spans = _spans(text)
    edits = sorted(
        ((spans[p.path], format_value(p, v)) for p, v in zip(params, values, strict=True)),
        reverse=True,
    )
    for (start, end), new in edits:
        text = text[:start] + new + text[end:]
    return text

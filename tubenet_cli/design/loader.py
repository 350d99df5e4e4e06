"""Load a design file: read -> parse YAML -> schema -> resolve -> check.

Every problem comes out as ``file:line:col: key.path: message``; all errors
of a file are collected in one ``DesignError``. No step raises anything
else, whatever the input (the fuzz tests hold the loader to that).
"""

from __future__ import annotations

import dataclasses
import os
import re
from typing import Any

from pydantic import ValidationError

from tubenet_cli.design import schema
from tubenet_cli.design.checks import check_design
from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.free import FreeParameter, find_free
from tubenet_cli.design.layout import Design
from tubenet_cli.design.layout_kind import is_radial
from tubenet_cli.design.materials import (
    LibraryMaterial,
    library,
    material_from_spec,
    merge_catalog,
    read_materials_file,
)
from tubenet_cli.design.resolve import Finding, resolve
from tubenet_cli.design.targets import resolve_targets
from tubenet_cli.design.yaml_source import Positions, dotted, read_yaml

__all__ = [
    "load_design",
    "load_design_with_warnings",
    "load_design_text",
    "load_design_data",
    "locate_problems",
    "design_catalog",
]


def _read(path: str) -> str:
    try:
        with open(path, "rb") as handle:
            raw = handle.read(2_000_001)
    except OSError as error:
        reason = error.strerror or str(error)
        raise DesignError([Problem(path, "", f"cannot read the design file: {reason}")]) from None
    if b"\x00" in raw:
        raise DesignError([Problem(path, "", "not a text file (contains NUL bytes)")])
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise DesignError([Problem(path, "", f"not UTF-8 text (byte {error.start})")]) from None


def _model_for(loc: tuple[Any, ...], root: Any = None) -> Any:
    """The pydantic model that holds the key at ``loc`` (for suggestions)."""
    model: Any = schema.DesignSpec if root is None else root
    for part in loc[:-1]:
        if isinstance(part, int) or model is None:
            continue
        field = model.model_fields.get(part)
        if field is None:
            field = next((f for f in model.model_fields.values() if f.alias == part), None)
        if field is None:
            return None
        model = next((m for m in _models_in(field.annotation)), None)
    return model


def _models_in(annotation: Any) -> list[type]:
    out: list[type] = []
    if isinstance(annotation, type) and issubclass(annotation, schema.BaseModel):
        out.append(annotation)
    for arg in getattr(annotation, "__args__", ()) or ():
        out.extend(_models_in(arg))
    return out


def _data_path(loc: tuple[Any, ...], data: Any) -> tuple[tuple[Any, ...], tuple[Any, ...]]:
    """Split pydantic's ``loc`` into the data path and the union group key.

    pydantic inserts union-branch tags (``'list[...]'``, ``'Alternate'``...)
    into ``loc``; they are not keys of the data. The group key is the data
    path up to the first tag: errors of one union field share it.
    """
    path: list[Any] = []
    group: tuple[Any, ...] | None = None
    for part in loc:
        if isinstance(data, dict) and part in data:
            data = data[part]
        elif isinstance(data, list) and isinstance(part, int) and 0 <= part < len(data):
            data = data[part]
        elif (
            isinstance(data, dict)
            and not isinstance(part, int)
            and "[" not in str(part)
            and not str(part)[:1].isupper()
            and str(part) not in ("float", "int", "str")
        ):
            path.append(part)  # a missing or unknown key
            data = None
            continue
        else:
            group = tuple(path) if group is None else group
            continue
        path.append(part)
    return tuple(path), (tuple(path) if group is None else group)


def _schema_problems(
    errors: list[dict[str, Any]], data: Any, pos: Positions, source: str, root: Any = None
) -> list[Problem]:
    """One problem per field: of a union's branch errors, the most specific."""
    best: dict[tuple[Any, ...], tuple[int, tuple[Any, ...], dict[str, Any]]] = {}
    for error in errors:
        path, group = _data_path(error["loc"], data)
        if group not in best or len(path) > best[group][0]:
            best[group] = (len(path), path, error)
    misspelt = {  # `lenght`: its did-you-mean says it all; no "missing 'length'" beside it
        (*path[:-1], hint)
        for _, path, e in best.values()
        if e["type"] == "extra_forbidden" and (hint := _suggestion(path, root)) is not None
    }
    return [
        _schema_problem(e, path, data, pos, source, root)
        for _, path, e in best.values()
        if not (e["type"] == "missing" and tuple(path) in misspelt)
    ]


def _key_names(loc: tuple[Any, ...], root: Any = None) -> list[str]:
    """The keys the model holding ``loc`` accepts (aliases first)."""
    model = _model_for(loc, root)
    return [f.alias or n for n, f in model.model_fields.items()] if model else []


def _suggestion(loc: tuple[Any, ...], root: Any = None) -> str | None:
    import difflib  # only for a misspelt key (1 ms of every start-up otherwise)

    close = difflib.get_close_matches(str(loc[-1]), _key_names(loc, root), n=1)
    return close[0] if close else None


def _schema_problem(
    error: dict[str, Any],
    loc: tuple[Any, ...],
    data: Any,
    pos: Positions,
    source: str,
    root: Any = None,
) -> Problem:
    kind, message = error["type"], error["msg"]
    message = message.removeprefix("Value error, ")
    message = re.sub(r" or instance of \w+", "", message)  # no pydantic class names
    if kind == "extra_forbidden":
        names = _key_names(loc, root)
        close = _suggestion(loc, root)
        hint = f"; did you mean {close!r}?" if close else ""
        valid = f" (valid keys: {', '.join(names)})" if names else ""
        message = f"unknown key{hint}{valid}"
        line, col = pos.locate(loc, key=True)
    elif kind == "missing":
        message = f"missing required key {loc[-1]!r}"
        line, col = pos.locate(loc[:-1])
    elif kind in ("model_type", "dict_type", "model_attributes_type"):
        names = _key_names((*loc, "_"))
        keys = f" ({', '.join(names)})" if names else ""
        message = f"expected a mapping of keys{keys}, got {_lookup(data, loc)!r}"
        line, col = pos.locate(loc)
    else:
        raw = _lookup(data, loc)
        if raw is not None and kind not in ("value_error",) and not isinstance(raw, (dict, list)):
            message += f" (got {raw!r})"
        line, col = pos.locate(loc)
    return Problem(source, dotted(loc), message, line, col)


def _lookup(data: Any, loc: tuple[Any, ...]) -> Any:
    for part in loc:
        try:
            data = data[part]
        except (KeyError, IndexError, TypeError):
            return None
    return data


def _located(finding: Finding, pos: Positions, source: str) -> Problem:
    line, col = pos.locate(finding.path)
    return Problem(
        source,
        dotted(finding.path),
        finding.message,
        line,
        col,
        "warning" if finding.severity == "warning" else "error",
        finding.code,
    )


def _goal_error(free: tuple[FreeParameter, ...], source: str) -> DesignError:
    first = free[0]
    names = ", ".join(p.key for p in free[:4]) + (", ..." if len(free) > 4 else "")
    message = (
        f"this file is a goal with {len(free)} free parameter(s) ({names}): "
        f"`tubenet design {source} -o DESIGN.yaml` finds their values"
    )
    return DesignError([Problem(source, first.key, message, first.line, first.column)])


def load_design_text(text: str, source: str = "<string>") -> tuple[Design, list[Problem]]:
    """Validate YAML text; return the Design and its warnings.

    A goal (a file with free parameters, ``tubenet_cli.design.free``) is refused
    with a message that points to ``tubenet design``.

    Raises:
        DesignError: listing every error (and the warnings found so far).
    """
    data, pos = read_yaml(text, source)
    free, problems = find_free(data, pos, source)
    if problems:
        raise DesignError(problems)
    if free:
        raise _goal_error(free, source)
    return load_design_data(data, pos, source)


def load_design_data(data: Any, pos: Positions, source: str) -> tuple[Design, list[Problem]]:
    """Validate parsed YAML (``read_yaml``'s data and positions): schema, resolve, checks.

    Raises:
        DesignError: listing every error (and the warnings found so far).
    """
    if not isinstance(data, dict):
        raise DesignError(
            [
                Problem(
                    source,
                    "",
                    "a design is a mapping of keys (format, name, "
                    f"sheets, network, ...), got {type(data).__name__}",
                    1,
                    1,
                )
            ]
        )
    layout = data["network"].get("layout") if isinstance(data.get("network"), dict) else None
    if layout is not None and not is_radial(data):
        line, col = pos.locate(("network", "layout"))
        message = f"unknown layout {layout!r}: 'radial' (docs/radial.md), or no `layout` for strips"
        raise DesignError([Problem(source, "network.layout", message, line, col)])
    if is_radial(data):
        line, col = pos.locate(("network", "layout"))
        message = (
            "a radial layout (docs/radial.md): `tubenet validate`, `predict`, `svg` and"
            " `gcode` read it; this command works on strip layouts only"
        )
        raise DesignError([Problem(source, "network.layout", message, line, col)])
    try:
        spec = schema.DesignSpec.model_validate(data)
    except ValidationError as error:
        problems = _schema_problems(list(error.errors()), data, pos, source)  # type: ignore[arg-type]
        raise DesignError(sorted(problems, key=lambda p: (p.line or 0, p.column or 0))) from None
    except (RecursionError, OverflowError, ValueError, TypeError) as error:
        raise DesignError([Problem(source, "", f"unusable value: {error}")]) from None
    catalog = design_catalog(spec, data, pos, source)
    design, findings = resolve(spec, source, catalog)
    if design is not None:
        findings += check_design(design, catalog)
        targets, target_findings = resolve_targets(
            spec.targets, [(z.name, z.pitch_angle) for z in design.network.zones]
        )
        findings += target_findings
        design = dataclasses.replace(design, targets=targets)
    problems = [_located(f, pos, source) for f in findings]
    errors = [p for p in problems if p.severity == "error"]
    if errors or design is None:
        raise DesignError(problems)
    return design, problems


def design_catalog(
    spec: schema.DesignSpec, data: dict[str, Any], pos: Positions, source: str
) -> dict[str, LibraryMaterial]:
    """Library + ``materials_file`` + ``materials:`` (precedence and clashes: ``materials``).

    The materials file is read relative to the design file's directory.

    Raises:
        DesignError: problems of the materials file (located in it) and name clashes.
    """
    catalog = dict(library())
    problems: list[Problem] = []
    if spec.materials_file is not None:
        base = os.path.dirname(source) if source not in ("<string>", "-", "<stdin>") else ""
        path = os.path.join(base, os.path.expanduser(spec.materials_file))
        if not os.path.isfile(path):
            line, col = pos.locate(("materials_file",))
            raise DesignError(
                [
                    Problem(
                        source,
                        "materials_file",
                        f"no materials file {path} (the path is relative to the design file)",
                        line,
                        col,
                    )
                ]
            )
        try:
            entries, flags = read_materials_file(path)
        except DesignError as error:
            line, col = pos.locate(("materials_file",))
            problems.append(
                Problem(source, "materials_file", f"{path} has errors (listed next)", line, col)
            )
            raise DesignError(problems + error.problems) from None
        catalog, clashes = merge_catalog(catalog, entries, flags)
        for _name, message in clashes:
            line, col = pos.locate(("materials_file",))
            problems.append(Problem(source, "materials_file", f"{path}: {message}", line, col))
    own = {
        name: material_from_spec(name, entry, "design") for name, entry in spec.materials.items()
    }
    flags = {name: entry.override for name, entry in spec.materials.items()}
    catalog, clashes = merge_catalog(catalog, own, flags)
    for name, message in clashes:
        line, col = pos.locate(("materials", name), key=True)
        problems.append(Problem(source, f"materials.{name}", message, line, col))
    if problems:
        raise DesignError(problems)
    return catalog


def load_design_with_warnings(path: str | os.PathLike[str]) -> tuple[Design, list[Problem]]:
    """Read and validate a design file; return (Design, warnings)."""
    source = os.fspath(path)
    return load_design_text(_read(source), source)


def load_design(path: str | os.PathLike[str]) -> Design:
    """Read and validate a design file (warnings are dropped)."""
    return load_design_with_warnings(path)[0]


def _parse_dotted(path: str) -> tuple[Any, ...]:
    parts: list[Any] = []
    for token in re.findall(r"[^.\[\]]+|\[\d+\]", path):
        parts.append(int(token[1:-1]) if token.startswith("[") else token)
    return tuple(parts)


def locate_problems(problems: list[Problem]) -> list[Problem]:
    """Fill in line and column of problems that name a key path but no line.

    Used for problems found after loading (geometry checks), which know the
    key path and the file but not the position.
    """
    out: list[Problem] = []
    cache: dict[str, Positions | None] = {}
    for problem in problems:
        if problem.line is None and problem.path:
            if problem.file not in cache:
                try:
                    cache[problem.file] = read_yaml(_read(problem.file), problem.file)[1]
                except DesignError:
                    cache[problem.file] = None
            pos = cache[problem.file]
            if pos is not None:
                line, col = pos.locate(_parse_dotted(problem.path))
                problem = dataclasses.replace(problem, line=line, column=col)
        out.append(problem)
    return out

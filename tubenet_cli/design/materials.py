"""Material catalogues: the shipped library (``data/materials.yaml``), a user
``materials_file`` and a design's own ``materials:`` -- all in the entry format
of :mod:`tubenet_cli.design.material_entry`, checked the same way.

Precedence: design ``materials:`` over ``materials_file`` over the library. A
user entry whose name is a library name is an error unless it says
``override: true`` (so that a typo cannot silently replace ``tpu-nylon-160``);
a design entry may replace a ``materials_file`` entry only with
``override: true`` as well.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.laminate import plate_modulus_from_b
from tubenet_cli.design.material_entry import MaterialEntrySpec, parse_uncertainty

__all__ = [
    "LibraryMaterial",
    "library",
    "material_from_spec",
    "materials_from_mapping",
    "read_materials_file",
    "merge_catalog",
]


@dataclass(frozen=True)
class LibraryMaterial:
    """A catalogue entry with B, thickness and plate modulus resolved (SI).

    Attributes:
        uncertainty: absolute standard uncertainty of B, N*m.
        uncertainty_text: as written (``"50 %"`` or ``"0.2 mN*m"``).
        origin: ``"library"``, ``"design"`` or the materials file's path.
        areal_density: mass per unit area, kg/m^2 (None when not given), with its
            own ``areal_density_source``.
    """

    name: str
    description: str
    weldable: bool
    bending_stiffness: float
    thickness: float
    plate_modulus: float
    source: str
    uncertainty: float = 0.0
    uncertainty_text: str = ""
    origin: str = "library"
    areal_density: float | None = None
    areal_density_source: str = ""

    @property
    def relative_uncertainty(self) -> float:
        """uncertainty / B."""
        return self.uncertainty / self.bending_stiffness


def material_from_spec(name: str, spec: MaterialEntrySpec, origin: str) -> LibraryMaterial:
    """The resolved entry of a validated spec."""
    b = spec.b()
    return LibraryMaterial(
        name=name,
        description=spec.description,
        weldable=spec.weldable,
        bending_stiffness=b,
        thickness=spec.thickness,
        plate_modulus=plate_modulus_from_b(b, spec.thickness),
        source=spec.source,
        uncertainty=parse_uncertainty(spec.uncertainty, b),
        uncertainty_text=spec.uncertainty,
        origin=origin,
        areal_density=spec.areal_density,
        areal_density_source=spec.areal_density_source,
    )


def materials_from_mapping(
    data: Any, origin: str
) -> tuple[dict[str, LibraryMaterial], list[tuple[tuple[Any, ...], str]]]:
    """Validate a ``{name: entry}`` mapping; return the entries and (key path, message)s."""
    out: dict[str, LibraryMaterial] = {}
    problems: list[tuple[tuple[Any, ...], str]] = []
    if not isinstance(data, Mapping):
        return out, [((), "a materials file is a mapping of material names to entries")]
    for name, raw in data.items():
        if not isinstance(name, str) or not name.strip():
            problems.append(((str(name),), "a material name must be a non-empty string"))
            continue
        try:
            spec = MaterialEntrySpec.model_validate(raw)
        except ValidationError as error:
            for e in error.errors():
                loc = tuple(p for p in e["loc"] if not str(p)[:1].isupper())
                message = str(e["msg"]).removeprefix("Value error, ")
                if e["type"] == "missing":
                    message = f"missing required key {loc[-1]!r}"
                    loc = loc[:-1]
                elif e["type"] == "extra_forbidden":
                    keys = ", ".join(MaterialEntrySpec.model_fields)
                    message = f"unknown key (valid keys: {keys})"
                problems.append(((name, *loc), message))
            continue
        out[name] = material_from_spec(name, spec, origin)
    return out, problems


def _override_flags(data: Any) -> dict[str, bool]:
    if not isinstance(data, Mapping):
        return {}
    return {
        str(k): bool(v.get("override", False)) for k, v in data.items() if isinstance(v, Mapping)
    }


def merge_catalog(
    base: Mapping[str, LibraryMaterial],
    extra: Mapping[str, LibraryMaterial],
    overrides: Mapping[str, bool],
) -> tuple[dict[str, LibraryMaterial], list[tuple[str, str]]]:
    """``base`` updated with ``extra``; clashes without ``override`` are (name, message)s."""
    merged = dict(base)
    clashes = []
    for name, entry in extra.items():
        if name in base and not overrides.get(name, False):
            clashes.append(
                (
                    name,
                    f"{name!r} is already defined ({base[name].origin}); rename it, or add "
                    "`override: true` to replace that entry",
                )
            )
            continue
        merged[name] = entry
    return merged, clashes


def read_materials_file(path: str) -> tuple[dict[str, LibraryMaterial], dict[str, bool]]:
    """Entries of a user materials file (and their override flags).

    Raises:
        DesignError: every problem, located as ``file:line:col: key: message``.
    """
    from tubenet_cli.design.yaml_source import dotted, read_yaml

    try:
        with open(path, encoding="utf-8-sig") as handle:
            text = handle.read(2_000_001)
    except (OSError, UnicodeDecodeError) as error:
        reason = getattr(error, "strerror", None) or str(error)
        raise DesignError(
            [Problem(path, "", f"cannot read the materials file: {reason}")]
        ) from None
    data, pos = read_yaml(text, path)
    entries, problems = materials_from_mapping(data, path)
    if problems:
        located = []
        for key, message in problems:
            line, col = pos.locate(key)
            located.append(Problem(path, dotted(key), message, line, col))
        raise DesignError(located)
    return entries, _override_flags(data)


@lru_cache(maxsize=1)
def library() -> dict[str, LibraryMaterial]:
    """All library materials by name (validated like any user entry)."""
    # the package's own file, by path (importlib.resources: 2-4 ms of imports for it)
    text = (Path(__file__).parent / "data" / "materials.yaml").read_text(encoding="utf-8")
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml: same data, ~10x faster
    entries, problems = materials_from_mapping(yaml.load(text, Loader=loader), "library")
    if problems:  # a broken shipped library is a bug: the tests load it
        raise RuntimeError(f"materials.yaml: {problems}")
    return entries

"""The physics package in three wings: its import graph has no circle and no upward arrow.

Read from the source with ``ast`` (every import, at module level or inside a function):
``rods/`` (the free solver) imports neither ``contact/`` nor ``tables/`` nor the package's
face; ``tables/`` (read-only queries of the shipped tables) imports nothing of the solvers;
``contact/`` may read the tables and the free solver; nothing inside physics imports a
package above it (network, CLI, ...); and no module reaches itself through its imports.
A planted edge checks that the checks can fail.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PHYSICS = ROOT / "tubenet_cli" / "physics"
WINGS = ("rods", "contact", "tables")


def _module(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def graph(extra: dict[str, set[str]] | None = None) -> dict[str, set[str]]:
    """Module -> the tubenet_cli modules (or packages) it imports, for every physics module."""
    modules = {_module(p): p for p in PHYSICS.rglob("*.py")}
    out: dict[str, set[str]] = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        targets: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                targets.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                    base = ".".join(up + ([base] if base else []))
                for alias in node.names:
                    full = f"{base}.{alias.name}"
                    targets.add(full if full in modules else base)
        out[name] = {t for t in targets if t.startswith("tubenet_cli") and t != name}
    for name, more in (extra or {}).items():
        out[name] = out[name] | more
    return out


def _wing(module: str) -> str:
    """'rods', 'contact', 'tables', or 'top' (the package and its top-level modules)."""
    parts = module.split(".")
    return parts[2] if len(parts) > 2 and parts[2] in WINGS else "top"


def upward(edges: dict[str, set[str]]) -> list[tuple[str, str]]:
    """Imports that break the layering of the module docstring."""
    allowed = {  # wing -> the wings and top-level modules it may import
        "rods": {"tubenet_cli.physics.errors", "tubenet_cli.physics.derived"},
        "tables": {"tubenet_cli.physics.derived"},
    }
    bad = []
    for src, targets in edges.items():
        for dst in targets:
            if not dst.startswith("tubenet_cli.physics"):
                bad.append((src, dst))  # physics imports nothing above it
                continue
            wing = _wing(src)
            if wing in allowed and _wing(dst) != wing and dst not in allowed[wing]:
                bad.append((src, dst))
    return bad


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in edges.get(v, ()):
            if w not in edges:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return found


def test_every_physics_module_lives_in_a_wing_or_at_the_top():
    edges = graph()
    top = sorted(m for m in edges if _wing(m) == "top")
    assert top == [
        "tubenet_cli.physics",
        "tubenet_cli.physics.api",
        "tubenet_cli.physics.derived",
        "tubenet_cli.physics.errors",
    ]
    assert {_wing(m) for m in edges} == {"top", "rods", "contact", "tables"}


def test_no_wing_imports_upward_and_physics_imports_nothing_above_it():
    assert upward(graph()) == []


def test_there_is_no_import_circle_in_physics():
    assert cycles(graph()) == []


@pytest.mark.parametrize(
    ("src", "dst"),
    [
        ("tubenet_cli.physics.rods.section", "tubenet_cli.physics.tables.section_table"),
        ("tubenet_cli.physics.tables.contact_table", "tubenet_cli.physics.contact.onset"),
        ("tubenet_cli.physics.rods.warm", "tubenet_cli.network.neighbour_contact"),
    ],
)
def test_a_planted_upward_edge_is_found(src, dst):
    assert upward(graph({src: {dst}})) == [(src, dst)]


def test_a_planted_circle_is_found():
    # the circle this layout broke: the contact table reading the contact solver's onset
    planted = graph(
        {"tubenet_cli.physics.tables.contact_table": {"tubenet_cli.physics.contact.curve"}}
    )
    assert any("tubenet_cli.physics.tables.contact_table" in c for c in cycles(planted))

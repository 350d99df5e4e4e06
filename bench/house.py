"""The house, measured (issue 23): rooms, floors, arrows, circles, and a goal's walk.

``python bench/house.py [--tree DIR] [--goal GOAL.yaml]`` reads every module of
``DIR/tubenet_cli`` (default: this checkout) with ``ast`` and prints:

- **rooms**: the package's sub-packages (a top-level module such as ``io.py`` is in
  the room ``base``; the package's ``__init__`` and ``__main__`` are ``entry``); for
  ``physics`` also its wings (its sub-packages; each top-level module of physics,
  ``__init__``, ``api.py``, ``errors.py``..., counted as one of its own);
- per room: **files**, **arrows** (imports from one file of the room to another,
  module level and inside functions alike), **circles** (strongly connected groups
  of more than one file), **upward arrows** (the arrows a depth-first search finds
  closing a circle: the fewest this search needs to remove to make the room a
  ladder) and **floors** (the longest chain of imports once those are removed);
- the same between rooms (an arrow is a room importing another).

With ``--goal``, it runs ``tubenet design GOAL`` in this process under a profiler
and prints the goal's **walk**: every call from a function of one room into a
function of another, as distinct room-to-room steps, the number of rooms it
enters and the deepest chain of room changes on one call stack (a *climb*). A
callback that a room passes down (``tubenet design``'s progress messages) is
counted where it is called, as a step back up.
"""

from __future__ import annotations

import argparse
import ast
import contextlib
import io
import sys
import tempfile
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = "tubenet_cli"


def module_names(tree: Path) -> dict[str, Path]:
    """Dotted module name -> file, for every ``.py`` of the package."""
    out = {}
    for path in sorted((tree / PACKAGE).rglob("*.py")):
        parts = list(path.relative_to(tree).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _resolve(name: str, modules: dict[str, Path]) -> str | None:
    """The module ``name`` refers to (a module, or the package that holds the name)."""
    while name and name not in modules:
        name = name.rpartition(".")[0]
    return name or None


def imports(modules: dict[str, Path]) -> dict[str, set[str]]:
    """Module -> the package modules it imports (anywhere in its text)."""
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        is_package = path.name == "__init__.py"
        package = name if is_package else name.rpartition(".")[0]
        found: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                targets = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = package.split(".")
                    up = up[: len(up) - (node.level - 1)]
                    base = ".".join([*up, base] if base else up)
                targets = [f"{base}.{alias.name}" for alias in node.names] + [base]
            else:
                continue
            for target in targets:
                if target.startswith(PACKAGE):
                    hit = _resolve(target, modules)
                    if hit and hit != name:
                        found.add(hit)
        # "from .x import y" names both x.y (a module, if it is one) and x: keep the deepest
        graph[name] = {m for m in found if not any(o.startswith(m + ".") for o in found)} | {
            m for m in found if m in modules and modules[m].name != "__init__.py"
        }
    return graph


def room_of(module: str) -> str:
    """The room of a module: its sub-package of tubenet_cli, or ``base``."""
    parts = module.split(".")
    if module in (PACKAGE, f"{PACKAGE}.__main__"):
        return "entry"
    return parts[1] if len(parts) > 1 and parts[1] in _ROOMS else "base"


_ROOMS: set[str] = set()


def _sccs(nodes: list[str], edges: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's strongly connected components."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []
    counter = [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on.discard(w)
                group.append(w)
                if w == v:
                    break
            out.append(sorted(group))

    sys.setrecursionlimit(10_000)
    for v in sorted(nodes):
        if v not in index:
            visit(v)
    return out


def _back_edges(nodes: list[str], edges: dict[str, set[str]]) -> set[tuple[str, str]]:
    state: dict[str, int] = {}
    back: set[tuple[str, str]] = set()

    def visit(v: str) -> None:
        state[v] = 1
        for w in sorted(edges.get(v, ())):
            if state.get(w) == 1:
                back.add((v, w))
            elif w not in state:
                visit(w)
        state[v] = 2

    for v in sorted(nodes):
        if v not in state:
            visit(v)
    return back


def _floors(nodes: list[str], edges: dict[str, set[str]], back: set[tuple[str, str]]) -> int:
    memo: dict[str, int] = {}

    def height(v: str) -> int:
        if v not in memo:
            below = [height(w) for w in edges.get(v, ()) if (v, w) not in back]
            memo[v] = 1 + max(below, default=0)
        return memo[v]

    return max((height(v) for v in nodes), default=0)


def describe(nodes: list[str], edges: dict[str, set[str]]) -> dict[str, object]:
    """Files, arrows, circles, upward arrows, floors of one graph."""
    inner = {v: {w for w in edges.get(v, ()) if w in nodes and w != v} for v in nodes}
    back = _back_edges(nodes, inner)
    circles = [g for g in _sccs(nodes, inner) if len(g) > 1]
    return {
        "files": len(nodes),
        "arrows": sum(len(ws) for ws in inner.values()),
        "circles": circles,
        "upward": sorted(back),
        "floors": _floors(nodes, inner, back),
    }


def _print(title: str, facts: dict[str, object], unit: str = "files") -> None:
    circles = facts["circles"]
    upward = facts["upward"]
    assert isinstance(circles, list) and isinstance(upward, list)
    print(
        f"{title:<22} {facts['files']:>3} {unit:<5} {facts['floors']:>3} floors "
        f"{facts['arrows']:>4} arrows {len(upward):>2} upward {len(circles):>2} circles"
    )
    for a, b in upward:
        print(f"{'':<24}upward: {a.removeprefix(PACKAGE + '.')} -> {b.removeprefix(PACKAGE + '.')}")


def house(tree: Path) -> None:
    modules = module_names(tree)
    graph = imports(modules)
    _ROOMS.clear()
    _ROOMS.update(p.name for p in (tree / PACKAGE).iterdir() if (p / "__init__.py").exists())
    rooms: dict[str, list[str]] = defaultdict(list)
    for m in modules:
        rooms[room_of(m)].append(m)
    print(f"house of {tree}: {len(modules)} modules in {len(rooms)} rooms")
    for room in sorted(rooms):
        _print(room, describe(rooms[room], graph))
    physics = [m for m in modules if m.startswith(f"{PACKAGE}.physics")]
    _WINGS.clear()
    _WINGS.update(
        p.name for p in (tree / PACKAGE / "physics").iterdir() if (p / "__init__.py").exists()
    )
    wings: dict[str, list[str]] = defaultdict(list)
    for m in physics:
        wings[_wing(m)].append(m)
    if len(wings) > 1:
        wing_graph = {
            w: {_wing(t) for m in ms for t in graph[m] if t in physics} - {w}
            for w, ms in wings.items()
        }
        _print("physics, wings", describe(sorted(wings), wing_graph), "wings")
        for wing in sorted(wings):
            _print(f"  physics/{wing}", describe(wings[wing], graph))
    room_graph = {r: {room_of(t) for m in ms for t in graph[m]} - {r} for r, ms in rooms.items()}
    _print("between rooms", describe(sorted(rooms), room_graph), "rooms")


def _wing(module: str) -> str:
    """A physics module's wing: its sub-package; a top-level module of physics stands
    alone (``__init__``, ``api.py``, ``errors.py``, ...)."""
    parts = module.split(".")
    if len(parts) > 3:
        return parts[2]
    if len(parts) == 2:
        return "__init__"
    return parts[2] if parts[2] in _WINGS else f"{parts[2]}.py"


_WINGS: set[str] = set()


def walk(tree: Path, goal: Path) -> None:
    """Run ``tubenet design GOAL`` under a profiler and print the rooms it walks."""
    sys.path.insert(0, str(tree))
    from tubenet_cli.cli import run

    root = str(tree / PACKAGE) + "/"
    steps: dict[tuple[str, str], int] = defaultdict(int)
    stack: list[str] = []
    deepest: list[str] = []

    def room(filename: str) -> str | None:
        if not filename.startswith(root):
            return None
        rel = filename[len(root) :].split("/")
        if len(rel) > 1:
            return rel[0]
        return "entry" if rel[0] in ("__init__.py", "__main__.py") else "base"

    def profile(frame, event, _arg):  # type: ignore[no-untyped-def]
        nonlocal deepest
        if event == "call":
            here = room(frame.f_code.co_filename)
            if here is None:
                return
            if stack and stack[-1] != here:
                steps[(stack[-1], here)] += 1
            rooms_on_stack = [*stack, here]
            changes = [
                r for i, r in enumerate(rooms_on_stack) if i == 0 or rooms_on_stack[i - 1] != r
            ]
            if len(changes) > len(deepest):
                deepest = changes
            stack.append(here)
        elif event == "return" and room(frame.f_code.co_filename) is not None and stack:
            stack.pop()

    sink = io.StringIO()
    sys.setprofile(profile)
    try:
        with contextlib.redirect_stdout(sink), contextlib.redirect_stderr(sink):
            with tempfile.TemporaryDirectory() as scratch:
                sys.argv = ["tubenet", "design", "-q", str(goal), "-o", f"{scratch}/solved.yaml"]
                with contextlib.suppress(SystemExit):
                    run()
    finally:
        sys.setprofile(None)
    rooms = {r for step in steps for r in step}
    print(
        f"walk of `tubenet design {goal.name}`: {len(rooms)} rooms, {len(steps)} distinct room-to-room steps"
    )
    for (a, b), n in sorted(steps.items()):
        print(f"    {a} -> {b}: {n} calls")
    print(f"deepest climb ({len(deepest) - 1} room changes on one stack): {' -> '.join(deepest)}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tree", type=Path, default=ROOT)
    parser.add_argument("--goal", type=Path)
    args = parser.parse_args(argv)
    house(args.tree.resolve())
    if args.goal:
        walk(args.tree.resolve(), args.goal)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

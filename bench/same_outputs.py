"""Outputs before and after a change (issue 24): generate, then compare.

``python bench/same_outputs.py generate OUT [--tree DIR]`` runs (in ``DIR``, with
the designs' relative paths), for every shipped
design (``designs/*.yaml``) ``predict --json``, ``svg``, ``gcode`` and ``load --json``
(pull and cantilever at 30 kPa, with and without ``--self-weight``), and for every
goal (``designs/goals/*.yaml``) ``design``, with the package of ``DIR`` (a worktree
or a ``git worktree``/export of another revision; default: this checkout) on
``PYTHONPATH``, and writes stdout, stderr and the exit status into ``OUT``.

``python bench/same_outputs.py compare BEFORE AFTER [--rtol R]`` compares the two
folders file by file: byte-identical files pass; a ``.json`` file that differs is
parsed and compared number by number with relative tolerance ``R`` (default 0:
report every difference), so that round-off in the last digits is told apart from
a changed answer. Exit status 1 when anything differs beyond that.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
from pathlib import Path

__all__ = ["generate", "compare"]

ROOT = Path(__file__).resolve().parent.parent


def _commands(tree: Path) -> list[tuple[str, list[str]]]:
    """(output name, tubenet arguments) for every design and goal of ``tree``."""
    jobs: list[tuple[str, list[str]]] = []
    for design in sorted((tree / "designs").glob("*.yaml")):
        stem, rel = design.stem, str(design.relative_to(tree))
        jobs.append((f"{stem}.predict.json", ["predict", "--json", rel]))
        jobs.append((f"{stem}.svg", ["svg", rel]))
        jobs.append((f"{stem}.gcode", ["gcode", rel]))
    for goal in sorted((tree / "designs" / "goals").glob("*.yaml")):
        rel = str(goal.relative_to(tree))
        jobs.append((f"goal-{goal.stem}.design.yaml", ["design", "-q", rel]))
    for design in sorted((tree / "designs").glob("*.yaml")):
        stem, rel = design.stem, str(design.relative_to(tree))
        for case, forces in LOAD_CASES:
            for weight in ([], ["--self-weight"]):
                name = f"{stem}.load-{case}{'-weight' if weight else ''}.json"
                args = ["load", rel, "-p", "30kPa", "--case", case, "--force-range", forces]
                jobs.append((name, [*args, *weight, "--json"]))
    return jobs


LOAD_CASES = (("pull", "0N:2N:5"), ("cantilever", "0N:0.2N:5"))
"""``load`` runs of every design (with and without self-weight, where the sheets allow)."""


def generate(out: Path, tree: Path, only: str | None = None) -> None:
    """Write every command's stdout, stderr and exit status into ``out``.

    ``only``: run just the commands whose output name contains this text.
    """
    out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, PYTHONPATH=str(tree))
    for name, args in _commands(tree):
        if only is not None and only not in name:
            continue
        proc = subprocess.run(
            [sys.executable, "-m", "tubenet_cli", *args],
            capture_output=True,
            env=env,
            cwd=tree,
            check=False,
        )
        (out / name).write_bytes(proc.stdout)
        (out / f"{name}.stderr").write_bytes(proc.stderr + f"\nexit {proc.returncode}\n".encode())
        print(f"{name}: exit {proc.returncode}", flush=True)


def _numbers(value: object, path: str, into: dict[str, object]) -> None:
    if isinstance(value, dict):
        for key, item in value.items():
            _numbers(item, f"{path}.{key}", into)
    elif isinstance(value, list):
        for index, item in enumerate(value):
            _numbers(item, f"{path}[{index}]", into)
    else:
        into[path] = value


def _json_differences(before: bytes, after: bytes, rtol: float) -> list[str]:
    flat_a: dict[str, object] = {}
    flat_b: dict[str, object] = {}
    _numbers(json.loads(before), "", flat_a)
    _numbers(json.loads(after), "", flat_b)
    if flat_a.keys() != flat_b.keys():
        return [f"keys differ: {sorted(flat_a.keys() ^ flat_b.keys())[:5]}"]
    out = []
    for key, a in flat_a.items():
        b = flat_b[key]
        if isinstance(a, float) and isinstance(b, (int, float)) and not isinstance(b, bool):
            if math.isclose(a, b, rel_tol=rtol, abs_tol=1e-300) or a == b:
                continue
            out.append(f"{key}: {a!r} -> {b!r} (rel {abs(a - b) / max(abs(a), abs(b)):.1e})")
        elif a != b:
            out.append(f"{key}: {a!r} -> {b!r}")
    return out


def compare(before: Path, after: Path, rtol: float) -> int:
    """Print what differs; 0 when all files are identical (or within ``rtol``)."""
    names = sorted({p.name for p in before.iterdir()} | {p.name for p in after.iterdir()})
    bad = identical = tolerated = 0
    for name in names:
        a, b = before / name, after / name
        if not a.exists() or not b.exists():
            print(f"{name}: only in {'after' if not a.exists() else 'before'}")
            bad += 1
            continue
        da, db = a.read_bytes(), b.read_bytes()
        if da == db:
            identical += 1
            continue
        if name.endswith(".json"):
            diffs = _json_differences(da, db, rtol)
            if not diffs:
                tolerated += 1
                print(f"{name}: differs in text, equal as JSON within rtol {rtol:g}")
                continue
            print(f"{name}: {len(diffs)} values differ, e.g.")
            for line in diffs[:5]:
                print(f"    {line}")
        else:
            print(f"{name}: differs")
        bad += 1
    print(f"{identical} identical, {tolerated} equal within tolerance, {bad} different")
    return 1 if bad else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python bench/same_outputs.py")
    sub = parser.add_subparsers(dest="verb", required=True)
    gen = sub.add_parser("generate")
    gen.add_argument("out", type=Path)
    gen.add_argument("--tree", type=Path, default=ROOT)
    gen.add_argument("--only", help="just the outputs whose name contains this text")
    cmp_ = sub.add_parser("compare")
    cmp_.add_argument("before", type=Path)
    cmp_.add_argument("after", type=Path)
    cmp_.add_argument("--rtol", type=float, default=0.0)
    args = parser.parse_args(argv)
    if args.verb == "generate":
        generate(args.out, args.tree.resolve(), args.only)
        return 0
    return compare(args.before, args.after, args.rtol)


if __name__ == "__main__":
    raise SystemExit(main())

"""Compare every number of two JSON documents of the same shape (the dense sweeps' check).

``python bench/json_numbers.py OLD.json NEW.json [--floor 1e-6]`` parses both, walks them
together (the same keys, lengths, strings, booleans and nulls, or it says where not) and
prints, per key path with its list indices dropped (``states[].self_contact.radii[]``),
how many numbers differ and the largest relative change |new - old| / |old| among values
with |old| >= ``floor``, and the largest absolute change among the smaller ones (round-off
sized gaps and residuals). Exit status 0 when the shapes agree, 1 otherwise.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections import defaultdict


def walk(old, new, path: str, stats, problems: list[str]) -> None:
    if isinstance(old, bool) or isinstance(new, bool) or old is None or new is None:
        if old != new or type(old) is not type(new):
            problems.append(f"{path}: {old!r} -> {new!r}")
        return
    if isinstance(old, (int, float)) and isinstance(new, (int, float)):
        entry = stats[path]
        entry[0] += 1
        if old == new or (math.isnan(old) and math.isnan(new)):
            return
        entry[1] += 1
        if not (math.isfinite(old) and math.isfinite(new)):
            problems.append(f"{path}: {old!r} -> {new!r}")
            return
        change = abs(new - old)
        if abs(old) >= FLOOR:
            entry[2] = max(entry[2], change / abs(old))
        else:
            entry[3] = max(entry[3], change)
        return
    if isinstance(old, dict) and isinstance(new, dict):
        if list(old) != list(new):
            problems.append(f"{path}: keys {sorted(set(old) ^ set(new))}")
            return
        for key in old:
            walk(old[key], new[key], f"{path}.{key}" if path else key, stats, problems)
        return
    if isinstance(old, list) and isinstance(new, list):
        if len(old) != len(new):
            problems.append(f"{path}: {len(old)} -> {len(new)} items")
            return
        for a, b in zip(old, new, strict=True):
            walk(a, b, path + "[]", stats, problems)
        return
    if old != new:
        problems.append(f"{path}: {old!r} -> {new!r}")


FLOOR = 1e-6


def main(argv: list[str]) -> int:
    global FLOOR
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--floor", type=float, default=1e-6)
    args = parser.parse_args(argv)
    FLOOR = args.floor
    with open(args.old, encoding="utf-8") as f:
        old = json.load(f)
    with open(args.new, encoding="utf-8") as f:
        new = json.load(f)
    stats: dict[str, list] = defaultdict(lambda: [0, 0, 0.0, 0.0])
    problems: list[str] = []
    walk(old, new, "", stats, problems)
    total = sum(e[0] for e in stats.values())
    differ = sum(e[1] for e in stats.values())
    print(
        f"{total} numbers, {differ} differ; per key (count, differ, max rel, max abs below floor)"
    )
    for path, (n, d, rel, small) in sorted(stats.items()):
        if d:
            print(f"  {path}: {n} {d} {rel:.3g} {small:.3g}")
    worst = max((e[2] for e in stats.values()), default=0.0)
    print(f"largest relative change (|old| >= {FLOOR:g}): {worst:.3g}")
    for line in problems[:20]:
        print("shape:", line)
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

"""Benchmark: `tubenet design` of every shipped goal (issue 24: the J-finger under 1.5 s CPU).

The J-finger goal (``designs/goals/j-finger.yaml``) has one free width per tube
(12 continuous parameters) and one profile target of 26 points; the others
(gripper, helix-20x60, lifter) are timed beside it. Each run is the whole
command in a fresh process (start-up, search, contact check, validation,
writing) with the package of this tree (``PYTHONPATH``, not whatever the
venv's ``tubenet`` script would import); reported: the median and the runs of
CPU time (the machine is shared, so CPU is the figure that does not depend on
the other jobs) and of wall time. The tree's bytecode is compiled first (as pip
compiles a wheel's, and ``issue24_bench.py`` does): where ``PYTHONDONTWRITEBYTECODE``
is set, every run would otherwise compile tubenet's modules from source. Run from the
repository root:
``.venv/bin/python bench/design_bench.py [--runs N] [--tree DIR] [GOAL ...]`` (goal
stems; ``--tree``: time another worktree's package, e.g. main's, for a before/after).
"""

from __future__ import annotations

import argparse
import compileall
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GOALS = ("j-finger", "gripper", "helix-20x60", "lifter")
TARGET = {"j-finger": 1.5}  # s CPU (issue 24)
RUNS = 3


def run_once(goal: Path, output: Path, tree: Path = ROOT) -> tuple[float, float]:
    """(wall, CPU) seconds of one `tubenet design` process with the package of ``tree``."""
    env = dict(os.environ, PYTHONPATH=str(tree))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-m", "tubenet_cli", "design", "-q", str(goal), "-o", str(output)],
        capture_output=True,
        text=True,
        check=False,
        cwd=tree,
        env=env,
    )
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if done.returncode != 0:
        sys.exit(f"tubenet design {goal.name} failed:\n{done.stderr}")
    return wall, cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("goals", nargs="*", default=list(GOALS))
    parser.add_argument("--runs", type=int, default=RUNS)
    parser.add_argument("--tree", type=Path, default=ROOT)
    args = parser.parse_args()
    tree = args.tree.resolve()
    compileall.compile_dir(str(tree / "tubenet_cli"), quiet=1)
    print(
        f"tubenet design ({tree}), {args.runs} whole-process runs each, "
        f"load {os.getloadavg()[0]:.2f}:"
    )
    with tempfile.TemporaryDirectory() as tmp:
        for stem in args.goals:
            goal = tree / "designs" / "goals" / f"{stem}.yaml"
            output = Path(tmp) / f"{stem}.yaml"
            runs = [run_once(goal, output, tree) for _ in range(args.runs)]
            header = [line for line in output.read_text().splitlines() if line.startswith("# ")]
            cpus, walls = [c for _, c in runs], [w for w, _ in runs]
            target = f" (target < {TARGET[stem]} s)" if stem in TARGET else ""
            print(
                f"  {stem}: cpu median {statistics.median(cpus):.2f} s{target}, runs "
                f"{', '.join(f'{c:.2f}' for c in cpus)}; wall median "
                f"{statistics.median(walls):.2f} s, runs {', '.join(f'{w:.2f}' for w in walls)}"
            )
            print(f"    {header[1][2:]}" if len(header) > 1 else "")
    print(f"  load after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()

"""Issue 12 benchmarks: start-up, the slowest prediction, large networks, table and solver.

Prints one table: figure, median, min-max, n, CPU median, peak memory, target,
and whether the target is met by the wall-clock median and by the CPU median
(user + sys of the process: what the machine's load does not stretch).
Whole-process figures are cold runs (``timing.run_process``) of the installed
``tubenet``; the large networks come from ``big_design.py`` (written to a temporary
directory). In-process figures (table queries, direct solves) are best-of-n CPU
times. Run from the repository root: ``.venv/bin/python bench/issue12_bench.py``
(``make bench``); ``--quick`` skips the 5000-tube runs.
"""

from __future__ import annotations

import argparse
import compileall
import glob
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

from big_design import write_big_design  # noqa: E402
from timing import HEADER, Runs, exponent, row, run_process  # noqa: E402

TUBENET = str(Path(sys.executable).with_name("tubenet"))
PY = sys.executable


def _cpu_best(fn, repeat: int = 5) -> float:
    best = np.inf
    for _ in range(repeat):
        t = time.process_time()
        fn()
        best = min(best, time.process_time() - t)
    return best


def bytecode() -> str:
    """Compile the package's bytecode where it is missing or stale, and say so.

    The figures are those of the installed program: pip compiles a wheel's modules when
    it installs them, ``make install`` those of the editable install. Python writes
    none itself when ``PYTHONDONTWRITEBYTECODE`` is set (as on the shared machine);
    every process would then compile tubenet's own modules from source again
    (35-85 ms of ``validate``).
    """
    compileall.compile_dir(str(ROOT / "tubenet_cli"), quiet=1)
    flag = "set" if os.environ.get("PYTHONDONTWRITEBYTECODE") else "not set"
    return f"bytecode of tubenet_cli compiled (PYTHONDONTWRITEBYTECODE {flag})"


def startup(n: int) -> list[str]:
    out = []
    cases = [
        ("tubenet --help", [TUBENET, "--help"], 0.15),
        (
            "tubenet validate designs/paper-12-tubes.yaml",
            [TUBENET, "validate", "designs/paper-12-tubes.yaml"],
            0.35,
        ),
        (
            "tubenet section --ratio 10 --p-star 100",
            [TUBENET, "section", "--ratio", "10", "--p-star", "100"],
            0.40,
        ),
    ]
    for what, argv, target in cases:
        runs = run_process(argv, n, cwd=str(ROOT))
        out.append(row(what, runs, f"< {target} s", target))
    out.append(slowest_predict(n))
    return out


def slowest_predict(n: int) -> str:
    """The row of the slowest shipped ``predict --json`` (every design in ``designs/``).

    One run of each design ranks them by CPU time (the machine's load stretches wall
    times, so one wall time per design can name the wrong one); every design within
    30 % of the first is then run ``n`` times, and the one with the largest CPU median
    is reported (its wall median judged against the target, as every row).
    """
    designs = sorted(glob.glob(str(ROOT / "designs" / "*.yaml")))
    once = {d: run_process([TUBENET, "predict", d, "--json"], 1, cwd=str(ROOT)) for d in designs}
    top = max(r.cpu_median for r in once.values())
    close = [d for d, r in once.items() if r.cpu_median >= 0.7 * top]
    runs = {d: run_process([TUBENET, "predict", d, "--json"], n, cwd=str(ROOT)) for d in close}
    slowest = max(runs, key=lambda d: runs[d].cpu_median)
    name = Path(slowest).name
    return row(f"slowest predict --json ({name})", runs[slowest], "< 1.0 s", 1.0)


def networks(sizes: list[int], n: int, n_big: int) -> list[str]:
    out = []
    with tempfile.TemporaryDirectory() as tmp:
        results: dict[str, list[tuple[int, Runs]]] = {"gcode": [], "svg": []}
        for size in sizes:
            design = str(write_big_design(size, Path(tmp) / f"bench-{size}.yaml"))
            for command in ("gcode", "svg"):
                runs = run_process(
                    [TUBENET, command, design, "-o", str(Path(tmp) / f"out-{size}.{command}")],
                    n if size <= 1000 else n_big,
                )
                results[command].append((size, runs))
        for command, found in results.items():
            for k, (size, runs) in enumerate(found):
                target, limit = "", None
                if size == 1000:
                    target, limit = "< 3 s", 3.0
                elif size == 5000:
                    target, limit = "< 20 s, < 1 GiB", 20.0
                    if runs.peak_kib >= 1024 * 1024:
                        target += " (memory NO)"
                what = f"{command}, {size} tubes"
                if k:
                    prev_size, prev = found[k - 1]
                    what += f" (k={exponent(prev_size, prev.median, size, runs.median):.2f})"
                out.append(row(what, runs, target, limit))
    return out


def solver(n: int) -> list[str]:
    from tubenet_cli.physics import section_curve
    from tubenet_cli.physics.tables import section_table as table

    out = []
    rng = np.random.default_rng(0)
    qp, qr = 10 ** rng.uniform(-3, 4, 10000), 10 ** rng.uniform(0, 3, 10000)
    table.query_arrays(qp[:2], qr[:2])  # load the table
    t_arr = _cpu_best(lambda: table.query_arrays(qp, qr)) / qp.size
    t_one = (
        _cpu_best(lambda: [table.query(p, r) for p, r in zip(qp[:2000], qr[:2000], strict=True)])
        / 2000
    )
    out.append(
        f"{'table queries on arrays (10000 points)':<46} {t_arr * 1e6:>8.2f}us "
        f"{'(one at a time: ' + format(t_one * 1e6, '.1f') + ' us)':>28}  {'<= 2 us':<18} "
        f"{'yes' if t_arr <= 2e-6 else 'NO'}"
    )
    curve = np.geomspace(1e-3, 1e4, 200)
    section_curve(curve[:3], 2.0)  # imports, LAPACK
    t_pt = _cpu_best(lambda: section_curve(curve, 2.0), 5) / curve.size
    out.append(
        f"{'direct solve (200-point curve, r = 2)':<46} {t_pt * 1e3:>8.3f}ms "
        f"{'per point, best of 5 (CPU)':>28}  {'<= 0.5 ms':<18} {'yes' if t_pt <= 5e-4 else 'NO'}"
    )
    ours = run_process(
        [
            TUBENET,
            "section",
            "--direct",
            "--ratio",
            "2",
            "--p-star-range",
            "1e-3:1e4:200",
            "--json",
        ],
        n,
    )
    paper = run_process([PY, str(HERE / "paper_script.py")], n)
    out.append(row("tubenet section --direct, 200 points", ours, ""))
    out.append(row("paper's script (Supp. H), 100 steps", paper, ""))
    ratio, ratio_cpu = paper.median / ours.median, paper.cpu_median / ours.cpu_median
    out.append(
        f"{'  paper / tubenet, whole processes':<46} {ratio:>8.2f}x "
        f"{'(CPU: ' + format(ratio_cpu, '.2f') + 'x)':>28}  {'>= 4x':<18} {'yes' if ratio >= 4 else 'NO':<4} {'yes' if ratio_cpu >= 4 else 'NO'}"
    )
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="bench/issue12_bench.py")
    parser.add_argument("--quick", action="store_true", help="skip the 5000-tube networks")
    parser.add_argument("-n", type=int, default=5, help="runs per figure (default 5)")
    parser.add_argument("--n-big", type=int, default=3, help="runs of the 5000-tube networks")
    args = parser.parse_args(argv)
    load = os.getloadavg()
    print(
        f"machine: {os.cpu_count()} cores, load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}"
    )
    print(bytecode())
    print(HEADER)
    for line in startup(args.n):
        print(line, flush=True)
    for line in networks([100, 1000] if args.quick else [100, 1000, 5000], args.n, args.n_big):
        print(line, flush=True)
    for line in solver(args.n):
        print(line, flush=True)
    load = os.getloadavg()
    print(f"load average at the end {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

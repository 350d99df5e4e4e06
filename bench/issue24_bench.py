"""Issue 24 benchmarks: sweeps, 3000-tube networks, geometry, start-up, design, solver.

One table, the figures of issue 24's own table: wall and CPU medians (user + sys of
the process and of the children it forks, which other processes' load stretches less than
wall time; the speed of this virtual machine's cores moves both, see ``loop``) and peak memory of cold whole processes (``timing.run_process``; for the sweeps
and the rows with a memory target, the larger of the largest process's peak RSS and the
process tree's summed PSS), and whether each target is met on the wall median and on
the CPU median. The last column, ``loop``, is the median CPU seconds of
``machine_speed.py``'s fixed loop, run alone just before each run of the row: how fast the
machine was while the row ran (0.17-0.20 s at its fastest; the row's times scale with it).
The section ratio is taken pair by pair (:func:`paired`). The long sweeps are made in
segments on every core the process may use (``predict --jobs``' default,
``cli/sweep_segments.py``); a row with ``--jobs 1`` gives
the same sweep a segment at a time. Inputs are written to a temporary directory:

- the 4-tube sweep: ``designs/grab-release.yaml`` with 4 tubes and its log sweep at
  10 000 steps (5 -> 400 kPa: through first contact, the rod model with contact), and
  the same at 100 000 steps (not with ``--quick``; the JSON goes to a null stream, as
  every row's stdout);
- 3000-tube networks: ``big_design.py 3000`` (identical tubes, a patch on every third,
  neighbour pairs of 3 kinds) and ``graded`` (widths 10/12/14 mm and faces
  recto/recto/verso repeating: 3 tube kinds, 3 kinds of differing neighbours);
- the cantilever under self-weight: ``designs/finger.yaml`` with 3000 tubes (a coil of
  many turns that snaps under its weight) and ``alternating-lifter.yaml`` with 3000
  tubes and patch areal density (turns that cancel, a straight chain);
- the 3-D outputs of that coil at 20 kPa: ``--export .stl`` and ``--plot-3d`` (.png and
  .svg), written to the temporary directory;
- ``measure fit`` of 100 000 junction angles (:func:`_fit_csv`: the cross-section model's
  phi for the paper's 250/160 um couple, B+ = 4 mN m and B+/B- = 10, at 2 -> 100 kPa on
  15 mm tubes, with 0.005 rad of seeded noise).

``--tree DIR`` times the package of another checkout (``python -m tubenet_cli`` run in
``DIR``), for before/after tables with the same inputs. Run from the repository
root: ``.venv/bin/python bench/issue24_bench.py`` (``make bench``); ``--quick`` skips
the 5000-tube networks and the slow rows; ``--only TEXT`` runs the rows whose name
contains TEXT.

``--installed`` times the package as a user's ``make install`` lays it out instead of the
dev venv's editable install (``bench/installed.py``: the tree's ``tubenet_cli/`` copied
into a fresh venv, no editable finder run at start-up, the same dependency files): every
row runs that venv's console script ``tubenet`` (not ``python -m tubenet_cli``), and the
paper's script runs under that venv's ``python`` too, so both processes of the section
ratio start the same way.
"""

from __future__ import annotations

import argparse
import compileall
import os
import statistics
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

from big_design import write_big_design  # noqa: E402
from installed import installed  # noqa: E402
from machine_speed import loop_alone, speed_line  # noqa: E402
from timing import HEADER, Runs, row, run_process  # noqa: E402

PY = sys.executable


def _graded_text(n: int) -> str:
    widths = ", ".join(f'"{w} mm"' for w in ([10, 12, 14] * n)[:n])
    faces = ", ".join((["recto", "recto", "verso"] * n)[:n])
    return f"""format: 1
name: graded-{n}
description: {n} tubes of three widths (bench/issue24_bench.py)
sheets: {{recto: tpu-nylon-160, verso: tpu-nylon-160}}
patches:
  pet: {{material: pet-100, measured_stiffness: "10 mN*m", areal_density: "140 g/m2"}}
network:
  length: "200 mm"
  seam_width: "1 mm"
  connection: serpentine
  tubes:
    width: [{widths}]
  stiffening: {{patch: pet, faces: [{faces}]}}
inlet: {{connector: luer-3/32, side: right}}
pressures:
  values: ["20 kPa", "60 kPa", "150 kPa"]
rig:
  bed_size: ["1 m", "{(n * 13 + 200) / 1000:g} m"]
"""


def _fit_csv(path: Path, rows: int = 100_000) -> Path:
    """A ``measure fit`` CSV of ``rows`` noisy junction angles (module docstring)."""
    sys.path.insert(0, str(ROOT))
    import numpy as np

    from tubenet_cli.measure.fit import model_values

    pressures = np.geomspace(2e3, 1e5, rows)
    true = model_values("phi", pressures, np.full(rows, 0.015), 4e-3, 10.0)
    noisy = true + np.random.default_rng(24).normal(0.0, 0.005, rows)
    lines = ["pressure_kPa,width_mm,phi_deg"]
    kpa, degrees = (pressures / 1e3).tolist(), np.degrees(noisy).tolist()
    lines += [f"{p!r},15,{v!r}" for p, v in zip(kpa, degrees, strict=True)]
    path.write_text("\n".join(lines) + "\n")
    return path


def _inputs(folder: Path) -> dict[str, Path]:
    """Write every input design; returns name -> path."""
    out = {}
    grab = (ROOT / "designs" / "grab-release.yaml").read_text()
    sweep = grab.replace("count: 8", "count: 4").replace("steps: 16", "steps: 10000")
    out["sweep"] = folder / "sweep-4-tubes.yaml"
    out["sweep"].write_text(sweep)
    out["sweep100k"] = folder / "sweep-4-tubes-100000.yaml"
    out["sweep100k"].write_text(sweep.replace("steps: 10000", "steps: 100000"))
    for n in (1000, 3000, 5000):
        out[f"big{n}"] = write_big_design(n, folder / f"big-{n}.yaml")
    out["graded3000"] = folder / "graded-3000.yaml"
    out["graded3000"].write_text(_graded_text(3000))
    finger = (ROOT / "designs" / "finger.yaml").read_text()
    out["coil3000"] = folder / "finger-3000.yaml"
    out["coil3000"].write_text(finger.replace("count: 7", "count: 3000"))
    lifter = (ROOT / "designs" / "alternating-lifter.yaml").read_text()
    lifter = lifter.replace("count: 12", "count: 3000").replace(
        '    measured_stiffness: "10 mN*m"',
        '    measured_stiffness: "10 mN*m"\n    areal_density: "140 g/m2"',
    )
    out["straight3000"] = folder / "alternating-3000.yaml"
    out["straight3000"].write_text(lifter)
    for kind in ("stl", "png", "svg"):  # the 3-D outputs of the 3000-tube coil
        out[kind] = folder / f"finger-3000.{kind}"
    out["angles"] = _fit_csv(folder / "angles-100000.csv")
    return out


def _rows(inputs: dict[str, Path], quick: bool) -> list[tuple[str, list[str], str, float | None]]:
    """(name, tubenet arguments, target text, limit in s) of every row."""
    d = ROOT / "designs"
    cantilever = ["--case", "cantilever", "--self-weight", "-p", "20kPa", "-f", "0.01N"]
    rows = [
        ("validate designs/paper-12-tubes.yaml", ["validate", str(d / "paper-12-tubes.yaml")],
         "< 0.30 s", 0.30),
        ("predict --json designs/j-finger.yaml", ["predict", "--json", str(d / "j-finger.yaml")],
         "< 0.8 s", 0.8),
        ("gcode, 1000 tubes", ["gcode", str(inputs["big1000"])], "< 2 s", 2.0),
        ("svg, 1000 tubes", ["svg", str(inputs["big1000"])], "< 2 s", 2.0),
        ("predict --json, 4 tubes, 10 000-step sweep", ["predict", "--json", str(inputs["sweep"])],
         "< 2 s", 2.0),
        ("  the same sweep, --jobs 1 (a segment at a time)",
         ["predict", "--json", "--jobs", "1", str(inputs["sweep"])], "", None),
        ("predict --json, 3000 tubes (big_design)", ["predict", "--json", str(inputs["big3000"])],
         "< 3 s", 3.0),
        ("predict --json, 3000 tubes (graded)", ["predict", "--json", str(inputs["graded3000"])],
         "< 3 s", 3.0),
        ("load cantilever self-weight, 3000 (straight)",
         ["load", str(inputs["straight3000"]), *cantilever], "< 3 s", 3.0),
        ("load cantilever self-weight, 3000 (coil)",
         ["load", str(inputs["coil3000"]), *cantilever], "< 3 s", 3.0),
        ("predict --export .stl, 3000 tubes (coil)",
         ["predict", "-p", "20kPa", "--export", str(inputs["stl"]), str(inputs["coil3000"])],
         "< 5 s", 5.0),
        ("predict --plot-3d .png, 3000 tubes (coil)",
         ["predict", "-p", "20kPa", "--plot-3d", str(inputs["png"]), str(inputs["coil3000"])],
         "< 5 s", 5.0),
        ("predict --plot-3d .svg, 3000 tubes (coil)",
         ["predict", "-p", "20kPa", "--plot-3d", str(inputs["svg"]), str(inputs["coil3000"])],
         "< 5 s", 5.0),
        ("measure fit, 100 000 rows",
         ["measure", "fit", str(inputs["angles"]), "--thickness-plus", "250 um",
          "--thickness-minus", "160 um", "--json"], "< 3 s", 3.0),
        ("design designs/goals/j-finger.yaml", ["design", "-q", str(d / "goals" / "j-finger.yaml")],
         "< 1.5 s CPU", 1.5),
        ("section --direct, 200 points", ["section", "--direct", "--ratio", "2",
         "--p-star-range", "1e-3:1e4:200", "--json"], "", None),
    ]  # fmt: skip
    if not quick:
        rows += [
            ("predict --json, 4 tubes, 100 000-step sweep",
             ["predict", "--json", str(inputs["sweep100k"])], "< 15 s, < 500 MB", 15.0),
        ]  # fmt: skip
        rows += [
            ("gcode, 5000 tubes", ["gcode", str(inputs["big5000"])], "< 10 s, < 1 GiB", 10.0),
            ("svg, 5000 tubes", ["svg", str(inputs["big5000"])], "< 10 s, < 1 GiB", 10.0),
        ]
    return rows


def paired(
    ours: Callable[[], Runs], paper_argv: list[str], n: int, cwd: str
) -> tuple[Runs, Runs, float, float]:
    """The section ratio from ``n`` pairs of runs, tubenet's then the paper's script, one
    after the other: (tubenet's runs, the paper's, the median of the pairs' wall ratios,
    the median of their CPU ratios). This machine's speed moves by up to 2x from one
    minute to the next (``machine_speed.py``); the two processes of a pair see the same
    phase, where a block of one then a block of the other did not (session 11, in a slow
    minute: 7.49x from the blocks, 9.5-10.2x from pairs)."""
    mine = theirs = Runs((), (), 0)
    walls, cpus = [], []
    for _ in range(n):
        ours_now, paper_now = ours(), run_process(paper_argv, 1, cwd=cwd)
        walls.append(paper_now.wall[0] / ours_now.wall[0])
        cpus.append(paper_now.cpu[0] / ours_now.cpu[0])
        mine, theirs = mine.merged(ours_now), theirs.merged(paper_now)
    return mine, theirs, statistics.median(walls), statistics.median(cpus)


def _runner(tree: Path | None, script: Path | None = None) -> Callable[..., Runs]:
    """Run ``python -m tubenet_cli ARGS`` from ``tree`` (its package first on the path), or
    the console script ``script`` of an install (``--installed``) from a neutral folder."""
    cwd = str((tree or ROOT).resolve())  # python -m puts the working directory first

    def run(args: list[str], n: int, tree: bool = False) -> Runs:
        if script is not None:
            return run_process([str(script), *args], n, cwd=str(script.parent), tree_memory=tree)
        return run_process([PY, "-m", "tubenet_cli", *args], n, cwd=cwd, tree_memory=tree)

    return run


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="bench/issue24_bench.py")
    parser.add_argument("--quick", action="store_true", help="skip the 5000-tube networks")
    parser.add_argument("-n", type=int, default=5, help="runs per figure (default 5)")
    parser.add_argument("--n-slow", type=int, default=3, help="runs of rows over 5 s")
    parser.add_argument("--tree", type=Path, help="time the package of this checkout")
    parser.add_argument("--only", help="run the rows whose name contains this text")
    parser.add_argument(
        "--installed", action="store_true", help="time a make-install layout (bench/installed.py)"
    )
    args = parser.parse_args(argv)
    tree = args.tree or ROOT
    compileall.compile_dir(str(tree / "tubenet_cli"), quiet=1)
    load = os.getloadavg()
    print(f"tree {tree}; {os.cpu_count()} cores, load average {load[0]:.2f} {load[1]:.2f}")
    print(speed_line())
    with tempfile.TemporaryDirectory() as tmp:
        python, script = PY, None
        if args.installed:
            python, script = installed(tree, Path(tmp) / "install")
            print(f"installed layout: {script}")
        run = _runner(args.tree, script)
        inputs = _inputs(Path(tmp))
        print(f"{HEADER} loop")
        section_args = None
        for name, tubenet_args, target, limit in _rows(inputs, args.quick):
            if args.only and args.only not in name:
                continue
            whole = "sweep" in name or "MB" in target  # the process tree's memory too
            loops = [loop_alone()]
            try:
                runs = run(tubenet_args, 1, whole)
            except RuntimeError as error:
                print(f"{name:<46} failed: {error}"[:160], flush=True)
                continue
            for _ in range((args.n if runs.median < 5 else args.n_slow) - 1):
                loops.append(loop_alone())
                runs = runs.merged(run(tubenet_args, 1, whole))
            section_args = tubenet_args if name.startswith("section") else section_args
            print(f"{row(name, runs, target, limit)} {statistics.median(loops):.3f}", flush=True)
        if section_args is not None:
            paper_argv = [str(python), str(HERE / "paper_script.py")]
            ours, paper, walls, cpus = paired(lambda: run(section_args, 1), paper_argv, args.n, tmp)
            print(row("  section, paired runs", ours, ""))
            print(row("paper's script (Supp. H), 100 steps", paper, ""))
            print(
                f"{'  paper / tubenet, pair by pair (median)':<46} {walls:>8.2f}x "
                f"{'(CPU: ' + format(cpus, '.2f') + 'x)':>28}  {'>= 10x':<18} "
                f"{'yes' if walls >= 10 else 'NO':<4} {'yes' if cpus >= 10 else 'NO'}"
            )
    load = os.getloadavg()
    print(f"load average at the end {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    print(speed_line())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

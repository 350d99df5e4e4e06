"""Mutation testing, one module at a time (mutmut 3; `make mutate`, never part of CI).

mutmut copies the package to ``mutants/``, rewrites every function with a
trampoline, runs the suite once to learn which tests call which function, and then
runs, for each mutant, only the tests that reach the mutated function (the
per-module test selection), in one forked worker. mutmut 3 mutates function bodies
only: module-level constants and data (``JUNCTION_BAND``, ``STRING_PRESSURE``, the
RRF templates) are not mutated; tests/mutation-survivors.md lists how they are
covered instead.

Usage::

    python bench/mutate.py                      # every module of the issue, in turn
    python bench/mutate.py tubenet_cli.network.chain --sample 80
    python bench/mutate.py --report             # scores of what has run, no new run
    python bench/mutate.py --rerun MODULE       # survivors and unchecked of the last run again

``--sample N`` tests N mutants evenly spread over the module (sorted names) instead
of all of them, for modules whose tests are slow. Run it niced (the Makefile does).
Scores: killed / (killed + survived + no tests); a timeout counts as killed.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MUTMUT = str(Path(sys.executable).with_name("mutmut"))
MODULES = [
    "tubenet_cli.physics.derived",
    "tubenet_cli.physics.rods.section",
    "tubenet_cli.physics.contact.onset",
    "tubenet_cli.network.chain",
    "tubenet_cli.network.neighbour_contact",
    "tubenet_cli.network.predict",
    "tubenet_cli.network.validity",
    "tubenet_cli.network.prediction_report",
    "tubenet_cli.network.plot",
    "tubenet_cli.network.warning_report",
    "tubenet_cli.network.overlap",
    "tubenet_cli.network.contact_model",
    "tubenet_cli.network.surface",
    "tubenet_cli.network.view3d",
    "tubenet_cli.fabrication.rrf_dialect",
    "tubenet_cli.fabrication.settings",
    "tubenet_cli.fabrication.gcode",
    "tubenet_cli.fabrication.strokes",
    "tubenet_cli.fabrication.toolpath",
    # round 0.2: the contact model, networks under load, design from intent, measure
    "tubenet_cli.physics.contact.pieces",
    "tubenet_cli.physics.contact.bvp",
    "tubenet_cli.physics.contact.path",
    "tubenet_cli.physics.contact.curve",
    "tubenet_cli.physics.tables.contact_table",
    "tubenet_cli.physics.contact.opening",
    "tubenet_cli.physics.tables.opening_table",
    "tubenet_cli.physics.rods.band_layout",
    "tubenet_cli.mechanics.springs",
    "tubenet_cli.mechanics.chain_model",
    "tubenet_cli.mechanics.equilibrium",
    "tubenet_cli.mechanics.network_load",
    "tubenet_cli.mechanics.chain_equations",
    "tubenet_cli.mechanics.elastica",
    "tubenet_cli.mechanics.load_report",
    "tubenet_cli.mechanics.plot",
    "tubenet_cli.intent.align",
    "tubenet_cli.intent.evaluate",
    "tubenet_cli.intent.search",
    "tubenet_cli.intent.solve",
    "tubenet_cli.intent.target_report",
    "tubenet_cli.measure.fit",
    "tubenet_cli.measure.sheet",
]
# Hand-written mutants that mutmut 3 cannot make (module-level constants and data) and the
# ten survivors of issue 14, each with the tests that must kill it: (file, old, new, tests).
HAND_MUTANTS = [
    ("physics/rods/section.py", "STRING_PRESSURE = 100.0 * math.pi", "STRING_PRESSURE = 10.0 * math.pi",
     ["tests/physics/test_regime.py"]),
    ("physics/contact/onset.py", "JUNCTION_BAND = 0.02", "JUNCTION_BAND = 0.1",
     ["tests/physics/test_contact.py"]),
    ("physics/contact/onset.py", "JUNCTION_BAND = 0.02", "JUNCTION_BAND = 0.0",
     ["tests/physics/test_contact.py"]),
    ("physics/contact/onset.py", "P_CONTACT_MAX = 1e4", "P_CONTACT_MAX = 1e3",
     ["tests/physics/test_contact_range.py"]),
    ("network/neighbour_contact.py", "P_STAR_SEARCH = (1.0, 1000.0)", "P_STAR_SEARCH = (1.0, 100.0)",
     ["tests/network/test_unequal_neighbours.py", "tests/network/test_predict.py"]),
    ("network/predict.py", "return 1.0 / (1.0 / k_a + 1.0 / k_b) if", "return (k_a + k_b) / 4 if",
     ["tests/network/test_unequal_neighbours.py", "tests/network/test_predict.py"]),
    ("network/predict.py", "return 1.0 / (1.0 / k_a + 1.0 / k_b) if", "return min(k_a, k_b) / 2 if",
     ["tests/network/test_unequal_neighbours.py", "tests/network/test_predict.py"]),
    ("network/predict.py", "0.0, 1.0, 0.0, sec.stiffness, \"flat\"", "0.0, 1.0, 0.0, 0.0, \"flat\"",
     ["tests/network/test_unequal_neighbours.py", "tests/network/test_predict.py"]),
    ("network/validity.py", "if pressure > limit:", "if pressure < limit:",
     ["tests/network/test_predict.py"]),
    ("network/neighbour_contact.py", "same_side = s_below == s_above or", "same_side = s_below != s_above or",
     ["tests/network/test_unequal_neighbours.py", "tests/network/test_predict.py"]),
    ("network/neighbour_contact.py", "phis, stars = (phis[1], phis[0]), (stars[1], stars[0])", "pass",
     ["tests/network/test_unequal_neighbours.py", "tests/network/test_predict.py"]),
    ("fabrication/settings.py", "dwell=float(rig.dwell),", "dwell=float(rig.dwell) * 1000,",
     ["tests/fabrication/test_gcode_readback.py"]),
    ("fabrication/rrf_dialect.py", '"dwell": "G4 S{s}"', '"dwell": "G4 S0"',
     ["tests/fabrication/test_gcode_readback.py"]),
    ("fabrication/rrf_dialect.py", '"dwell": "G4 S{s}"', '"dwell": "G4 P{s}"',
     ["tests/fabrication/test_gcode_readback.py"]),
    ("fabrication/settings.py", "overlap=rig.overlap * MM,", "overlap=rig.overlap * MM / 10,",
     ["tests/test_examples.py"]),
    ("fabrication/settings.py", "overlap=rig.overlap * MM,", "overlap=rig.overlap * MM * 10,",
     ["tests/fabrication/test_gcode_readback.py"]),
    ("fabrication/strokes.py", "TOL = 1e-3", "TOL = 1e-6",
     ["tests/fabrication/test_merge_tolerance.py"]),
    ("design/checks.py", "MIN_SLENDER_LENGTH = 10.0", "MIN_SLENDER_LENGTH = 5.0",
     ["tests/network/test_predict.py"]),
    # session 4 (mutphys): bodies of lru_cache-decorated functions, which mutmut 3 skips
    # (band_layout.layout, contact.curve.onset_solution)
    ("physics/rods/band_layout.py", "rows=2 * kl + ku + 1,", "rows=2 * kl + ku,",
     ["tests/physics/test_band_layout.py"]),
    ("physics/rods/band_layout.py", "row_perm = np.lexsort((np.arange(n_unk), hi, lo + hi))",
     "row_perm = np.lexsort((np.arange(n_unk), lo, hi))", ["tests/physics/test_band_layout.py"]),
    ("physics/rods/band_layout.py", "dp_rows=interval_rows[dp_comp],",
     "dp_rows=interval_rows[dp_comp][::-1],", ["tests/physics/test_band_layout.py"]),
    ("physics/rods/band_layout.py", "flat = all_c * (2 * kl + ku + 1) + (kl + ku + nr - all_c)",
     "flat = all_c * (2 * kl + ku + 1) + (kl + ku + nr - all_c) - 1",
     ["tests/physics/test_band_layout.py"]),
    ("physics/rods/band_layout.py", "kl, ku = int(np.max(nr - all_c)), int(np.max(all_c - nr))",
     "kl, ku = int(np.max(nr - all_c)) + 1, int(np.max(all_c - nr))",
     ["tests/physics/test_band_layout.py"]),
    ("physics/contact/curve.py", "cp.start_from_free(free, 0.5 * seam_ratio, refine)",
     "cp.start_from_free(free, seam_ratio, refine)",
     ["tests/physics/test_contact_section_table_path.py"]),
    # ... and properties (contact_path.PathState.force, .phi)
    ("physics/contact/path.py",
     "return contact_force(self.kind, self.q, t_before, self.p_star)",
     'return contact_force("point", self.q, t_before, self.p_star)',
     ["tests/physics/test_contact_model.py"]),
    ("physics/contact/path.py", "        return float(self.sol.states[0][TH, -1])\n",
     "        return float(self.sol.states[1][TH, -1])\n",
     ["tests/physics/test_contact_section_table_path.py", "tests/physics/test_contact_opening.py"]),
]  # fmt: skip
KILLED = {1, 3, 36, 24, -24, 152, 255}  # mutmut exit codes: failed tests, timeouts
SURVIVED, NO_TESTS = {0}, {5, 33}


def _meta(module: str) -> Path:
    return ROOT / "mutants" / (module.replace(".", "/") + ".py.meta")


def _sample_file(module: str) -> Path:
    return ROOT / "mutants" / f"{module}.sample"


def _results(module: str, *, everything: bool = False) -> dict[str, int | None]:
    """mutmut's exit code per mutant: of the module's last sample if it was sampled."""
    path = _meta(module)
    if not path.exists():
        return {}
    codes = json.loads(path.read_text())["exit_code_by_key"]
    sample = _sample_file(module)
    if sample.exists() and not everything:
        chosen = set(sample.read_text().split())
        codes = {k: v for k, v in codes.items() if k in chosen}
    return codes


def _refresh_data() -> None:
    """Copy the package's data files into mutants/ again: mutmut copies a file only once."""
    import shutil

    for source in (ROOT / "tubenet_cli").rglob("*"):
        if source.is_file() and source.suffix not in (".py", ".pyc"):
            target = ROOT / "mutants" / source.relative_to(ROOT)
            if target.exists() and target.read_bytes() != source.read_bytes():
                shutil.copy2(source, target)


def _mutmut_run(names: list[str]) -> None:
    _refresh_data()
    subprocess.run([MUTMUT, "run", "--max-children", "1", *names], cwd=ROOT, check=False)


def run_module(module: str, sample: int | None) -> None:
    """Run (again) every mutant of ``module``, or ``sample`` of them evenly spread."""
    _sample_file(module).unlink(missing_ok=True)
    if not _results(module):  # first run in this checkout: mutmut generates all mutants
        # (with a sample, run only each function's first mutant now, not all of them)
        _mutmut_run([f"{module}.x*"] if sample is None else [f"{module}.x*__mutmut_1"])
        if sample is None:
            return
    names = sorted(_results(module))
    if sample is not None and sample < len(names):
        step = len(names) / sample
        names = [names[int(k * step)] for k in range(sample)]
        _sample_file(module).write_text("\n".join(names) + "\n")
        _mutmut_run(names)
    else:
        _mutmut_run([f"{module}.x*"])


def score(module: str) -> tuple[int, int, int, int, int, int]:
    """(mutants, tested set, checked, killed, survived, no tests) from mutmut's results."""
    total = len(_results(module, everything=True))
    codes = list(_results(module).values())
    killed = sum(c in KILLED for c in codes)
    survived = sum(c in SURVIVED for c in codes)
    no_tests = sum(c in NO_TESTS for c in codes)
    checked = sum(c is not None for c in codes)
    return total, len(codes), checked, killed, survived, no_tests


def report(modules: list[str]) -> str:
    lines = ["| module | mutants | run on | checked | killed | survived | no tests | score |"]
    lines.append("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for module in modules:
        total, chosen, checked, killed, survived, no_tests = score(module)
        judged = killed + survived + no_tests
        pct = f"{100 * killed / judged:.1f} %" if judged else "-"
        run_on = "all" if chosen == total else f"sample {chosen}"
        lines.append(
            f"| {module} | {total} | {run_on} | {checked} | {killed} | {survived} | {no_tests}"
            f" | {pct} |"
        )
    return "\n".join(lines)


def survivors(modules: list[str]) -> list[str]:
    """Names of surviving (or untested) mutants, for ``mutmut show NAME``."""
    return sorted(
        name
        for module in modules
        for name, code in _results(module).items()
        if code in SURVIVED | NO_TESTS
    )


def run_hand_mutants() -> str:
    """Apply each of HAND_MUTANTS in a scratch copy of the project and run its tests."""
    import shutil
    import tempfile

    rows = ["| mutant | tests | result |", "| --- | --- | --- |"]
    with tempfile.TemporaryDirectory(prefix="tubenet-mutant-") as scratch:
        base = Path(scratch)
        for name in ("tubenet_cli", "tests", "designs"):
            shutil.copytree(ROOT / name, base / name, ignore=shutil.ignore_patterns("__pycache__"))
        for name in ("pyproject.toml", "tubenet-design.schema.json"):
            shutil.copy(ROOT / name, base / name)
        for rel, old, new, tests in HAND_MUTANTS:
            target = base / "tubenet_cli" / rel
            source = target.read_text()
            if source.count(old) != 1:
                rows.append(f"| {rel}: `{old}` | - | not found (code changed) |")
                continue
            target.write_text(source.replace(old, new))
            try:
                run = subprocess.run(
                    [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *tests],
                    cwd=base,
                    capture_output=True,
                    check=False,
                )
            finally:
                target.write_text(source)
            result = "killed" if run.returncode == 1 else f"SURVIVED (exit {run.returncode})"
            rows.append(f"| {rel}: `{old}` -> `{new}` | {' '.join(tests)} | {result} |")
    return "\n".join(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("modules", nargs="*", help="dotted module names (default: all)")
    parser.add_argument("--sample", type=int, help="test this many mutants per module")
    parser.add_argument("--report", action="store_true", help="only print the scores")
    parser.add_argument("--survivors", action="store_true", help="list surviving mutants")
    parser.add_argument("--hand", action="store_true", help="only the hand-written mutants")
    parser.add_argument(
        "--rerun", action="store_true", help="run the surviving and unchecked mutants again"
    )
    args = parser.parse_args()
    if args.rerun:  # one mutmut run for all the modules (its start-up is the slow part)
        names = [
            n
            for module in args.modules or MODULES
            for n, c in _results(module).items()
            if c is None or c in SURVIVED | NO_TESTS
        ]
        if names:
            _mutmut_run(sorted(names))
    if args.hand:
        print(run_hand_mutants())
        return
    modules = args.modules or MODULES
    if not (args.report or args.survivors or args.rerun):
        for module in modules:
            print(f"== {module}", file=sys.stderr, flush=True)
            run_module(module, args.sample)
    if args.survivors:
        print("\n".join(survivors(modules)))
    else:
        print(report(modules))


if __name__ == "__main__":
    main()

"""The JSON rows and CSV lines of a long sweep alone, in-process (issue 24, the sweep rows).

``python bench/rows_bench.py [STEPS] [-n RUNS]`` makes the states of ``predict --json`` of
:func:`sweep_design` of STEPS (default 10 000: grab-release with 4 tubes) as the
streamed command makes them (rolled up, their sheets marked), keeps them, then prints the
CPU seconds (median and least of RUNS, default 5) of ``prediction_report.iter_rows`` and
``iter_csv`` of all of them, with the size and an MD5 of each text (the same text before
and after a change of the rows' code). ``--tree DIR``: the package of another checkout."""

from __future__ import annotations

import argparse
import hashlib
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
TREE = sys.argv[sys.argv.index("--tree") + 1] if "--tree" in sys.argv else str(HERE.parent)
sys.path.insert(0, TREE)  # the package of this checkout, or of --tree DIR's

from tubenet_cli.design.loader import load_design  # noqa: E402
from tubenet_cli.mechanics.roll_up import dense_sweep, iter_roll_up  # noqa: E402
from tubenet_cli.network import prediction_report as report  # noqa: E402
from tubenet_cli.network.predict import predict_stream  # noqa: E402


def sweep_design(steps: int, folder: Path) -> Path:
    """``sweep_stages.sweep_design``: grab-release with 4 tubes, a log sweep of ``steps``."""
    grab = (HERE.parent / "designs" / "grab-release.yaml").read_text()
    path = folder / f"sweep-4-tubes-{steps}.yaml"
    path.write_text(grab.replace("count: 8", "count: 4").replace("steps: 16", f"steps: {steps}"))
    return path


def sweep_states(steps: int) -> list:
    """The states of the sweep of ``steps`` steps, as ``predict_cmd._streamed`` makes them."""
    with tempfile.TemporaryDirectory() as tmp:
        design = load_design(sweep_design(steps, Path(tmp)))
    stream = predict_stream(design, None, contact_model="rod", direct=False)
    mark = report.measured_marker(design)
    dense = dense_sweep(stream.head.pressures)
    return [mark(s) for s in iter_roll_up(stream.passes(), design, "rod", dense=dense)]


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("steps", nargs="?", type=int, default=10_000)
    parser.add_argument("-n", type=int, default=5, help="runs of each (median, least)")
    parser.add_argument("--tree", help="time the package of this checkout instead")
    args = parser.parse_args(argv)
    states = sweep_states(args.steps)
    print(f"package: {Path(report.__file__).parents[2]}")
    for name, rows in (("iter_rows (JSON)", report.iter_rows), ("iter_csv (CSV)", report.iter_csv)):
        times = []
        for _ in range(args.n):
            start = time.process_time()
            text = "".join(rows(states))
            times.append(time.process_time() - start)
        digest = hashlib.md5(text.encode()).hexdigest()
        print(
            f"{name:<18} {statistics.median(times):.3f} s median, {min(times):.3f} least "
            f"(CPU, {len(states)} states), {len(text) / 1e6:.1f} MB, md5 {digest}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

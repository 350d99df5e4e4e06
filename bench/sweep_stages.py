"""Where the time of ``predict --json`` of a long sweep goes (issue 24, the sweep rows).

``python bench/sweep_stages.py [STEPS ...]`` writes ``designs/grab-release.yaml`` with 4
tubes and its log sweep at STEPS steps (default 10 000; the design of the issue's sweep
rows, ``issue24_bench.py``) and prints the CPU seconds of each stage of ``predict
--json`` in one process after the imports, as ``cli/predict_cmd.py`` runs them (streamed:
``predict_cmd._streamed``, each state predicted, rolled up and written before the next):
first contact and the junctions with contact (for every pressure at once), the states
(predicted one at a time), the roll-up (which tubes touch and the capsule radii, the
closing limits, the rolled solves by the fast path and by SLSQP, the first self-contact's
bisection), the targets, the JSON rows' text, the rest of the loop (marks, warnings
tally, spool), and the head then the spooled rows read back as the output is given them.
Indented stages are parts of the one above (the capsule radii are inside the touch
test, the rolled states' drawn sheets inside the roll-up). The sweep is made in one
piece in this process: the per-state work of every stage, without the segments that
``predict`` forks for a long dense sweep (``cli/sweep_segments.py``)."""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(ROOT))

from timing import timed  # noqa: E402

from tubenet_cli.cli import predict_cmd, sweep_segments  # noqa: E402
from tubenet_cli.design.loader import load_design  # noqa: E402
from tubenet_cli.intent import evaluate  # noqa: E402
from tubenet_cli.mechanics import roll_up, self_contact  # noqa: E402
from tubenet_cli.network import predict, warning_report  # noqa: E402
from tubenet_cli.network import prediction_report as report  # noqa: E402
from tubenet_cli.physics.rods import warm  # noqa: E402


def sweep_design(steps: int, folder: Path) -> Path:
    """``grab-release.yaml`` with 4 tubes and a log sweep of ``steps`` steps, 5 -> 400 kPa."""
    grab = (ROOT / "designs" / "grab-release.yaml").read_text()
    path = folder / f"sweep-4-tubes-{steps}.yaml"
    path.write_text(grab.replace("count: 8", "count: 4").replace("steps: 16", f"steps: {steps}"))
    return path


WRAPPED = (
    (predict, "predict_stream", "first contact and junctions (all pressures)"),
    (predict, "_states", "states (predict, a batch of pressures at a time)"),
    (roll_up, "_touching", "  touch test and capsule radii"),
    (roll_up, "state_radii", "  capsule radii (profiles: interpolated or direct)"),
    (warm.SweepProfiles, "_knot", "    knots of the interpolated profiles"),
    (roll_up, "state_sheets", "  drawn sheets of the rolled states"),
    (roll_up, "closing_limits", "  closing limits"),
    (roll_up, "solve_rolled", "  rolled solves"),
    (self_contact, "_roll", "    SLSQP path"),
    (roll_up, "first_self_contact", "  first self-contact (bisection)"),
    (evaluate, "evaluate_targets", "targets"),
    (report, "rows_text", "JSON rows (text of each)"),  # a batch of rows at a time
    # a dense sweep's batches of states (``RollUp._many``): the same stages, made together
    (roll_up, "_batch_tested", "  touch test and capsule radii"),
    (roll_up, "_batch_radii", "  capsule radii (profiles: interpolated or direct)"),
    (roll_up, "_unrolled_floats", "  unrolled states (of a batch)"),
    (roll_up, "_rolled", "  rolled states (closing limits, solves, contacts)"),
    (roll_up, "_batch_sheets", "    drawn sheets of the states to roll (with the radii)"),
)


def stages(path: Path) -> dict[str, float]:
    """CPU seconds per stage of ``predict --json`` of ``path`` (module docstring)."""
    totals: dict[str, float] = {}
    saved = [(module, name, getattr(module, name)) for module, name, _ in WRAPPED]
    for module, name, label in WRAPPED:
        setattr(module, name, timed(totals, label, getattr(module, name)))
    calls = {"fast": 0, "rolled": 0}
    fast = self_contact._continued
    saved.append((self_contact, "_continued", fast))

    def counting(*args):
        out = fast(*args)
        calls["fast"] += out is not None
        return out

    self_contact._continued = timed(totals, "    fast path (Newton, last active set)", counting)
    # in one piece, in this process: a dense sweep's segments (``cli/sweep_segments.py``)
    # are made in forked children, whose time this process's clock does not see
    saved.append((sweep_segments, "in_segments", sweep_segments.in_segments))
    sweep_segments.in_segments = lambda count, dense: False
    marker, add = report.measured_marker, warning_report.WarningTally.add
    saved += [(report, "measured_marker", marker), (warning_report.WarningTally, "add", add)]
    label = "warnings tallied, sheets marked"
    report.measured_marker = lambda design: timed(totals, label, marker(design))
    warning_report.WarningTally.add = timed(totals, label, add)
    try:
        clock = time.process_time
        start = clock()
        design = load_design(path)
        totals["load the design"] = clock() - start
        start = clock()
        count = len(design.pressures)
        body, _ = predict_cmd._streamed(design, None, "json", count, "rod", False)
        totals["streamed pipeline"] = clock() - start
        start = clock()
        size = 0
        for chunk in body:  # what the output's spool or file is given
            size += len(chunk)
        totals["head, then the spooled rows read back"] = clock() - start
        totals["total"] = (
            totals["streamed pipeline"] + totals["head, then the spooled rows read back"]
        )
        totals["roll-up (the rest of the pipeline)"] = totals["streamed pipeline"] - sum(
            totals.get(label, 0.0) for label in (
                "first contact and junctions (all pressures)",
                "states (predict, a batch of pressures at a time)",
                "targets",
                "JSON rows (text of each)",
                "warnings tallied, sheets marked",
            )
        )  # fmt: skip
        totals["(MB of JSON)"] = size / 1e6
        totals["(rolled by the fast path)"] = calls["fast"]
    finally:
        for module, name, fn in saved:
            setattr(module, name, fn)
    return totals


ORDER = (
    "load the design",
    "first contact and junctions (all pressures)",
    "states (predict, a batch of pressures at a time)",
    "roll-up (the rest of the pipeline)",
    *(label for _, _, label in WRAPPED[2:5]),
    "    drawn sheets of the states to roll (with the radii)",
    "  unrolled states (of a batch)",
    "  rolled states (closing limits, solves, contacts)",
    *(label for _, _, label in WRAPPED[5:8]),
    "    fast path (Newton, last active set)",
    *(label for _, _, label in WRAPPED[8:10]),
    "targets",
    "JSON rows (text of each)",
    "warnings tallied, sheets marked",
    "head, then the spooled rows read back",
    "total",
    "(MB of JSON)",
    "(rolled by the fast path)",
)


def main(argv: list[str]) -> int:
    sizes = [int(a) for a in argv] or [10_000]
    with tempfile.TemporaryDirectory() as tmp:
        columns = [stages(sweep_design(n, Path(tmp))) for n in sizes]
    print(f"{'CPU seconds, after the imports':<52}" + "".join(f"{n:>12} steps" for n in sizes))
    for label in ORDER:
        cells = "".join(
            f"{c.get(label, 0.0):>18.0f}" if label.startswith("(rolled") else
            f"{c.get(label, 0.0):>18.3f}"
            for c in columns
        )  # fmt: skip
        print(f"{label:<52}{cells}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

"""Where the time of ``predict --json`` of a long sweep goes (issue 24, the sweep rows).

``python bench/sweep_stages.py [STEPS ...]`` writes ``designs/grab-release.yaml`` with 4
tubes and its log sweep at STEPS steps (default 10 000; the design of the issue's sweep
rows, ``issue24_bench.py``) and prints the CPU seconds of each stage of ``predict
--json`` in one process after the imports, as ``cli/predict_cmd.py`` runs them: the
prediction, the roll-up (which tubes touch; the capsule radii, with the profiles they
are drawn from and, for a dense sweep, the knots those are interpolated between; the
rolled states' drawn sheets, the closing limits, the rolled solves by the fast path and
by SLSQP, the first self-contact's bisection), the targets, and the JSON (rows made and
text written, to a null stream). Indented stages are parts of the one above; the radii
are found within the touch test and, for the states that pass the bound before the
loop, outside it.
"""

from __future__ import annotations

import io
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(ROOT))

from timing import timed  # noqa: E402

from tubenet_cli.design.loader import load_design  # noqa: E402
from tubenet_cli.intent.evaluate import evaluate_targets  # noqa: E402
from tubenet_cli.intent.target_report import targets_to_dicts  # noqa: E402
from tubenet_cli.json_text import iter_json  # noqa: E402
from tubenet_cli.mechanics import roll_up, self_contact  # noqa: E402
from tubenet_cli.network import plot  # noqa: E402
from tubenet_cli.network import prediction_report as report  # noqa: E402
from tubenet_cli.network.predict import predict_network  # noqa: E402
from tubenet_cli.network.validity import with_measured_sheets  # noqa: E402
from tubenet_cli.physics.rods import warm  # noqa: E402


def sweep_design(steps: int, folder: Path) -> Path:
    """``grab-release.yaml`` with 4 tubes and a log sweep of ``steps`` steps, 5 -> 400 kPa."""
    grab = (ROOT / "designs" / "grab-release.yaml").read_text()
    path = folder / f"sweep-4-tubes-{steps}.yaml"
    path.write_text(grab.replace("count: 8", "count: 4").replace("steps: 16", f"steps: {steps}"))
    return path


WRAPPED = (
    (roll_up, "_touching", "  touch test and capsule radii"),
    (roll_up, "state_radii", "  capsule radii (profiles: interpolated or direct)"),
    (warm.SweepProfiles, "_knot", "    knots of the interpolated profiles"),
    (plot, "tube_sheets", "  drawn sheets of the rolled states"),
    (roll_up, "closing_limits", "  closing limits"),
    (roll_up, "solve_rolled", "  rolled solves"),
    (self_contact, "_roll", "    SLSQP path"),
    (roll_up, "first_self_contact", "  first self-contact (bisection)"),
)


def stages(path: Path) -> dict[str, float]:
    """CPU seconds per stage of ``predict --json`` of ``path`` (module docstring)."""
    totals: dict[str, float] = {}
    saved = [(module, name, getattr(module, name)) for module, name, _ in WRAPPED]
    for module, name, label in WRAPPED:
        setattr(module, name, timed(totals, label, getattr(module, name)))
    calls = {"fast": 0}
    fast = self_contact._continued
    saved.append((self_contact, "_continued", fast))

    def counting(*args):
        out = fast(*args)
        calls["fast"] += out is not None
        return out

    self_contact._continued = timed(totals, "    fast path (Newton, last active set)", counting)
    try:
        clock = time.process_time
        start = clock()
        design = load_design(path)
        totals["load the design"] = clock() - start
        start = clock()
        prediction = predict_network(design)
        totals["predict_network"] = clock() - start
        start = clock()
        prediction = roll_up.roll_up(prediction, design)
        totals["roll-up"] = clock() - start
        start = clock()
        results = evaluate_targets(design)
        prediction = with_measured_sheets(prediction, design)
        totals["targets, measured sheets"] = clock() - start
        start = clock()
        document = report.json_document(prediction, targets=targets_to_dicts(results))
        sink = io.StringIO()
        size = 0
        for chunk in iter_json(document):
            size += len(chunk)
            sink.write(chunk)
            if sink.tell() > 1 << 20:
                sink.seek(0)
                sink.truncate()
        totals["JSON rows and text"] = clock() - start
        totals["(MB of JSON)"] = size / 1e6
        rolled = sum(1 for s in prediction.states if s.self_contact and s.self_contact.rolled)
        totals["(rolled pressures)"] = rolled
        totals["(rolled by the fast path)"] = calls["fast"]
    finally:
        for module, name, fn in saved:
            setattr(module, name, fn)
    return totals


ORDER = (
    "load the design",
    "predict_network",
    "roll-up",
    *(label for _, _, label in WRAPPED[:6]),
    "    fast path (Newton, last active set)",
    *(label for _, _, label in WRAPPED[6:]),
    "targets, measured sheets",
    "JSON rows and text",
    "(MB of JSON)",
    "(rolled pressures)",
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

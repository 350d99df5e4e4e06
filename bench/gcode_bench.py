"""Benchmark: G-code for a 100-tube, 1 m long design (target: under 2 s).

Times the real pipeline, seam_pattern + planning + writing, on the factory
design ``make_design(n=100, length=1.0)`` (15 mm tubes: 1.5 m x 1 m, so the
bed is enlarged to 2 m x 2 m and the pattern placed 30 mm in). Run from the
repository root: ``.venv/bin/python bench/gcode_bench.py``.
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.factories import default_rig, make_design  # noqa: E402
from tubenet_cli.fabrication.gcode import gcode_text  # noqa: E402
from tubenet_cli.fabrication.seams import seam_pattern  # noqa: E402
from tubenet_cli.fabrication.toolpath import ToolpathPlan, plan_toolpath  # noqa: E402

RUNS = 5


def run_once(design) -> tuple[float, float, float, int, ToolpathPlan]:
    t0 = time.perf_counter()
    pattern = seam_pattern(design)
    t1 = time.perf_counter()
    plan = plan_toolpath(pattern, design.rig, source=design.source)
    t2 = time.perf_counter()
    text = gcode_text(design, plan)
    t3 = time.perf_counter()
    return t1 - t0, t2 - t1, t3 - t2, text.count("\n"), plan


def main() -> None:
    rig = default_rig(bed_size=(2.0, 2.0), origin=(0.03, 0.03))
    design = make_design(n=100, length=1.0, rig=rig)
    runs = [run_once(design) for _ in range(RUNS)]
    seams = statistics.median([r[0] for r in runs])
    plan_t = statistics.median([r[1] for r in runs])
    write_t = statistics.median([r[2] for r in runs])
    total = statistics.median([r[0] + r[1] + r[2] for r in runs])
    lines, plan = runs[0][3], runs[0][4]
    print(f"100 tubes x 1 m: {len(plan.strokes)} strokes, {lines} lines of G-code")
    print(
        f"sealing {plan.seal_length / 1e3:.2f} m, travel {plan.travel_length / 1e3:.2f} m, "
        f"estimated {plan.estimated_time / 3600:.2f} h"
    )
    print(
        f"median of {RUNS}: seam_pattern {seams:.3f} s, planning {plan_t:.3f} s, "
        f"writing {write_t:.3f} s, total {total:.3f} s (target < 2 s)"
    )
    if total >= 2.0:
        sys.exit(1)


if __name__ == "__main__":
    main()

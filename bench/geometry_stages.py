"""Where the time of ``svg`` / ``gcode`` / ``predict`` of a large network goes (issue 24).

``python bench/geometry_stages.py [N ...]`` builds ``big_design.py N`` (default 1000
and 5000 tubes) and prints the CPU seconds of each stage of the fabrication preflight
(what ``validate``, ``svg`` and ``predict`` run; ``gcode`` renders the text instead of
checking it), then of the G-code text and of the SVG writer, in one process after
the imports: the seam pattern (and the GEOS union of the seam buffers inside it),
the pattern checks (air, crossings, spacing, bed with the sealing strokes), the
toolpath plan (the stroke order inside it).
"""

from __future__ import annotations

import io
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

from big_design import write_big_design  # noqa: E402
from timing import timed  # noqa: E402

from tubenet_cli.design.loader import load_design  # noqa: E402
from tubenet_cli.fabrication import (  # noqa: E402
    airtight,
    preflight,
    seam_checks,
    seams,
    toolpath,
)

STAGES = (
    (preflight, "seam_pattern", "seam pattern"),
    (seams, "unary_union", "  GEOS unions (in the pattern)"),
    (preflight, "weld_problems", "welds off the sheets"),
    (preflight, "check_pattern", "pattern checks"),
    (seam_checks, "crossing_problems", "  crossings"),
    (seam_checks, "spacing_problems", "  spacing"),
    (airtight, "air_problems", "  air pockets and channels"),
    (seam_checks, "bed_problems", "  bed (sealing strokes, extent)"),
    (preflight, "plan_toolpath", "toolpath plan"),
    (toolpath, "order_strokes", "  stroke order (2-opt)"),
    (preflight, "check_gcode", "G-code check (svg, validate, predict)"),
)


def stages(n: int, folder: Path) -> dict[str, float]:
    """CPU seconds per stage for the ``n``-tube network."""
    from tubenet_cli.fabrication.gcode import gcode_text
    from tubenet_cli.fabrication.rrf_dialect import RRF
    from tubenet_cli.fabrication.svg import write_svg

    design = load_design(str(write_big_design(n, folder / f"big-{n}.yaml")))
    totals: dict[str, float] = {}
    saved = [(mod, name, getattr(mod, name)) for mod, name, _ in STAGES]
    for (mod, name, label), (_, _, fn) in zip(STAGES, saved, strict=True):
        setattr(mod, name, timed(totals, label, fn))
    try:
        start = time.process_time()
        checked = preflight.preflight(design, text=False)
        totals["preflight, total"] = time.process_time() - start
    finally:
        for mod, name, fn in saved:
            setattr(mod, name, fn)
    assert checked.plan is not None
    start = time.process_time()
    quick = preflight.preflight(design, text=False, plan=False)  # a new pattern: no cache
    totals["predict's preflight (plan skipped)"] = time.process_time() - start
    assert quick.plan is None and quick.problems == checked.problems
    start = time.process_time()
    gcode_text(design, checked.plan, RRF)
    totals["G-code text (gcode)"] = time.process_time() - start
    start = time.process_time()
    write_svg(io.StringIO(), checked.pattern, title=design.name)
    totals["SVG text (svg)"] = time.process_time() - start
    return totals


def main(argv: list[str] | None = None) -> int:
    sizes = [int(a) for a in (argv if argv is not None else sys.argv[1:])] or [1000, 5000]
    with tempfile.TemporaryDirectory() as tmp:
        found = {n: stages(n, Path(tmp)) for n in sizes}
    labels = [label for _, _, label in STAGES] + [
        "preflight, total",
        "predict's preflight (plan skipped)",
        "G-code text (gcode)",
        "SVG text (svg)",
    ]
    print(f"{'CPU seconds, after the imports':<40}" + "".join(f"{n:>9} tubes" for n in sizes))
    for label in labels:
        print(f"{label:<40}" + "".join(f"{found[n].get(label, 0.0):>15.3f}" for n in sizes))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Plausibility of what the sheets are asked to hold: seam pressure, welds off the sheets.

Both are warnings (``validate`` and ``predict`` print them through the
preflight): the design may be right, but a maker should look twice.

- **Pressure.** Heat-sealed seams of thin TPU-coated sheets peel open under
  pressure. The paper's networks work up to about one bar and it reports
  seams failing beyond; tubenet warns above ``SEAM_PRESSURE`` whatever the
  sheet (no sheet in the library has its own seam-strength data; for a
  custom or measured sheet the same figure is tubenet's judgement).
- **Welds off the sheets.** A seam whose centre line lies entirely outside
  the cut outline welds nothing that stays on the part (usually an extra
  seam given in the wrong frame or units).
"""

from __future__ import annotations

import shapely

from tubenet_cli.design.errors import Problem
from tubenet_cli.design.layout import Design
from tubenet_cli.fabrication.pattern import SeamPattern

__all__ = ["SEAM_PRESSURE", "SEAM_PRESSURE_SOURCE", "pressure_problems", "weld_problems"]

SEAM_PRESSURE = 100e3
"""Gauge pressure above which heat-sealed seams plausibly fail, Pa (about one bar)."""
SEAM_PRESSURE_SOURCE = (
    "the paper's networks work up to about 1 bar and it reports seams failing beyond"
)
_LIBRARY_PREFIX = "tpu-"  # the library's heat-sealable TPU-coated sheets, which the paper used


def _source(sheet_name: str) -> str:
    if sheet_name.startswith(_LIBRARY_PREFIX):
        return SEAM_PRESSURE_SOURCE
    return f"tubenet's judgement, from the paper's TPU-coated sheets ({SEAM_PRESSURE_SOURCE})"


def pressure_problems(design: Design) -> list[Problem]:
    """A warning when the highest design pressure exceeds ``SEAM_PRESSURE``."""
    if not design.pressures or max(design.pressures) <= SEAM_PRESSURE:
        return []
    top = max(design.pressures)
    sheets = sorted({design.recto.name, design.verso.name})
    names = " and ".join(sheets)
    weakest = next((s for s in sheets if not s.startswith(_LIBRARY_PREFIX)), sheets[0])
    return [
        Problem(
            design.source,
            "pressures",
            f"{top / 1e3:.4g} kPa is above {SEAM_PRESSURE / 1e3:.4g} kPa, about what heat-sealed"
            f" seams of {names} plausibly hold ({_source(weakest)}); test a seam sample at"
            " that pressure first",
            severity="warning",
        )
    ]


def weld_problems(design: Design, pattern: SeamPattern) -> list[Problem]:
    """A warning per seam whose centre line lies entirely outside the cut outline."""
    out = []
    kinds = pattern.seam_kinds or ("",) * len(pattern.seams)
    labels = pattern.seam_labels or tuple(f"seam {i}" for i in range(len(pattern.seams)))
    extra = 0
    # one prepared test for all seams: per seam, GEOS re-indexed the whole outline
    # (0.47 ms a seam on a 3000-tube network); prepare() caches, it changes no answer
    shapely.prepare(pattern.outline)
    welds = shapely.intersects(pattern.outline, list(pattern.seams))  # prepared side first
    for seam, kind, label, welds_part in zip(pattern.seams, kinds, labels, welds, strict=False):
        path = "network"
        if kind == "extra":
            path, extra = f"network.extra_seams[{extra}]", extra + 1
        if not welds_part:
            x0, y0, x1, y1 = seam.bounds
            out.append(
                Problem(
                    design.source,
                    path,
                    f"{label} (x {x0:.1f}..{x1:.1f} mm, y {y0:.1f}..{y1:.1f} mm) lies outside"
                    " every sheet outline: it welds nothing that stays on the part (check its"
                    " frame and units)",
                    severity="warning",
                )
            )
    return out

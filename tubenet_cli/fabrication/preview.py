"""Preview of a toolpath plan as SVG, true to scale (machine frame, mm).

Sealing strokes are solid, travel moves and lead ramps dashed, and each
stroke carries its order number at its start; the zero mark (group
``zero``, a cross in a circle) sits at the design's (0, 0), where the job
starts the cold tip (``plan.origin``). The SVG is seen from the iron,
as the pattern SVG: machine +y points up on the page, 1 user unit = 1 mm
(``width``/``height`` in mm, ``viewBox`` in mm).
"""

from __future__ import annotations

import io
from typing import TextIO

import svgwrite

from tubenet_cli.fabrication.gcode import fmt
from tubenet_cli.fabrication.pattern import ZERO_MARK, zero_mark
from tubenet_cli.fabrication.toolpath import ToolpathPlan

__all__ = ["write_preview", "preview_svg"]

MARGIN = 5.0  # mm around the toolpath


def write_preview(stream: TextIO, plan: ToolpathPlan, title: str = "tubenet toolpath") -> None:
    """Write the preview SVG of ``plan`` to ``stream``."""
    xmin, ymin, xmax, ymax = plan.bounds
    w, h = xmax - xmin + 2 * MARGIN, ymax - ymin + 2 * MARGIN
    x0, top = xmin - MARGIN, ymax + MARGIN

    def pt(x: float, y: float) -> tuple[float, float]:  # machine mm -> page mm (y down)
        return (round(x - x0, 3), round(top - y, 3))

    dwg = svgwrite.Drawing(size=(f"{fmt(w)}mm", f"{fmt(h)}mm"), profile="tiny", debug=False)
    dwg.viewbox(0, 0, round(w, 3), round(h, 3))
    dwg.set_desc(title=title)
    seal = dwg.g(id="sealing", fill="none", stroke="#c0392b", stroke_width=0.6)
    travel = dwg.g(
        id="travel", fill="none", stroke="#2471a3", stroke_width=0.3, stroke_dasharray="2,1.5"
    )
    labels = dwg.g(id="order", font_size=4, font_family="sans-serif", fill="#1b2631")
    moves = plan.moves
    runs: dict[int, list[tuple[float, float]]] = {}
    for a, m in zip(moves, moves[1:], strict=False):
        if m.kind == "seal":
            run = runs.setdefault(m.stroke, [pt(a.x, a.y)])
            run.append(pt(m.x, m.y))
        elif m.kind in ("travel", "lead_in", "lead_out") and (a.x, a.y) != (m.x, m.y):
            travel.add(dwg.line(pt(a.x, a.y), pt(m.x, m.y)))
        if m.kind in ("plunge", "lead_in"):
            labels.add(dwg.text(str(m.stroke), insert=pt(m.x + 1.0, m.y + 1.0)))
    for n, run in runs.items():
        seal.add(dwg.polyline(run, id=f"stroke-{n}"))
    zero = dwg.g(id="zero", fill="none", stroke="#7f00c0", stroke_width=0.3)
    arm_x, arm_y, ring = zero_mark(*plan.origin)
    for arm in (arm_x, arm_y):
        zero.add(dwg.line(*(pt(x, y) for x, y in arm.coords)))
    zero.add(dwg.circle(pt(*plan.origin), r=ZERO_MARK / 2))
    for group in (travel, seal, labels, zero):
        dwg.add(group)
    dwg.write(stream, pretty=True)


def preview_svg(plan: ToolpathPlan, title: str = "tubenet toolpath") -> str:
    """The preview as a string."""
    buffer = io.StringIO()
    write_preview(buffer, plan, title)
    return buffer.getvalue()

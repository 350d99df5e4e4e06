"""Preview of a toolpath plan as a PNG (matplotlib), drawn like the SVG preview.

Machine frame, mm, equal axes with mm ticks: sealing strokes solid red,
travel moves and lead ramps dashed blue, each stroke's order number at its
start, the zero mark (the job's start, the design's 0,0) in purple. The
image is at most ``MAX_PIXELS`` on its longer side.
"""

from __future__ import annotations

import io

from tubenet_cli.fabrication.pattern import zero_mark
from tubenet_cli.fabrication.toolpath import ToolpathPlan

__all__ = ["MAX_PIXELS", "preview_png"]

MAX_PIXELS = 2400
MARGIN = 5.0  # mm around the toolpath, as the SVG preview


def preview_png(plan: ToolpathPlan, title: str = "tubenet toolpath") -> bytes:
    """The preview as PNG bytes."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    xmin, ymin, xmax, ymax = plan.bounds
    w, h = xmax - xmin + 2 * MARGIN, ymax - ymin + 2 * MARGIN
    inches = 8.0
    fig = Figure(figsize=(inches, max(2.5, inches * h / w)), layout="constrained")
    ax = fig.add_subplot()
    moves = plan.moves
    runs: dict[int, list[tuple[float, float]]] = {}
    for a, m in zip(moves, moves[1:], strict=False):
        if m.kind == "seal":
            runs.setdefault(m.stroke, [(a.x, a.y)]).append((m.x, m.y))
        elif m.kind in ("travel", "lead_in", "lead_out") and (a.x, a.y) != (m.x, m.y):
            ax.plot([a.x, m.x], [a.y, m.y], "--", color="#2471a3", lw=0.6)
        if m.kind in ("plunge", "lead_in"):
            ax.annotate(str(m.stroke), (m.x + 1.0, m.y + 1.0), fontsize=6, color="#1b2631")
    for run in runs.values():
        xs, ys = zip(*run, strict=True)
        ax.plot(xs, ys, "-", color="#c0392b", lw=1.2)
    for part in zero_mark(*plan.origin):
        xs, ys = part.exterior.xy if hasattr(part, "exterior") else part.xy
        ax.plot(list(xs), list(ys), "-", color="#7f00c0", lw=0.8)
    ax.set_xlim(xmin - MARGIN, xmax + MARGIN)
    ax.set_ylim(ymin - MARGIN, ymax + MARGIN)
    ax.set_aspect("equal")
    ax.set_xlabel("bed x (mm)")
    ax.set_ylabel("bed y (mm)")
    ax.set_title(f"{title}: sealing (red, numbered), travel (dashed), zero mark", fontsize=9)
    longest = max(fig.get_size_inches())
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=min(200.0, MAX_PIXELS / longest))
    return buffer.getvalue()

"""Where the pattern sits on the bed, from what the iron actually visits (mm).

The *extent* of a job, in the design frame, is the bounding box of

- the welds (seam centre lines buffered by half the seam width),
- the registration marks (drawn on the sheet),
- the sealing strokes with their junction overlaps, and
- the lead ramps: a ramp starts or ends ``lead`` mm beyond each end of a
  stroke, along its end tangent, whichever way and however many passes the
  stroke is sealed (an even number of passes ends where it started).

Travel moves join points of the extent, so they stay inside it. The
automatic origin (``rig.origin`` not set) places the extent ``AUTO_MARGIN``
from the bed corner (less when the bed is tight); messages name the key the
file sets, never ``rig.origin`` when the file does not set it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import shapely

from tubenet_cli.design.errors import Problem
from tubenet_cli.design.layout import Rig
from tubenet_cli.fabrication.pattern import AUTO_MARGIN, SeamPattern
from tubenet_cli.fabrication.settings import Pt, ToolSettings
from tubenet_cli.fabrication.strokes import Stroke, add_overlaps, merge_seams, unit_vector

__all__ = [
    "sealing_strokes",
    "sealing_extent",
    "strokes_inside_welds",
    "job_extent",
    "auto_origin",
    "bed_origin",
    "bed_problems",
]

Box = tuple[float, float, float, float]


_LAST: list[tuple[SeamPattern, float, tuple[Stroke, ...]]] = []  # the last pattern's strokes


def sealing_strokes(pattern: SeamPattern, settings: ToolSettings) -> list[Stroke]:
    """The strokes the iron seals, junction overlaps included (design frame, mm).

    The bed check, the toolpath and the preflight all ask for the strokes of the same
    pattern: the last answer is kept (strokes are immutable), so a 1000-tube ``svg``
    merges and extends its seams once instead of three times (issue 12).
    """
    for known, overlap, strokes in _LAST:
        if known is pattern and overlap == settings.overlap:
            return list(strokes)
    found = add_overlaps(merge_seams(pattern.seams), pattern.seams, settings.overlap)
    _LAST[:] = [(pattern, settings.overlap, tuple(found))]
    return list(found)


def _lead_points(strokes: Sequence[Stroke], lead: float) -> list[np.ndarray]:
    out = []
    for st in strokes:
        a = np.asarray(st.path, float)
        if lead > 0 and len(a) > 1:
            out.append(a[0] - lead * unit_vector(a[1] - a[0]))
            out.append(a[-1] + lead * unit_vector(a[-1] - a[-2]))
    return out


def job_extent(
    pattern: SeamPattern, settings: ToolSettings, strokes: Sequence[Stroke] | None = None
) -> Box:
    """(xmin, ymin, xmax, ymax) of welds, marks, strokes and leads, design frame, mm."""
    strokes = sealing_strokes(pattern, settings) if strokes is None else strokes
    boxes = [pattern.welded.bounds] if not pattern.welded.is_empty else []
    boxes += [m.buffer(pattern.seam_width / 2).bounds for m in pattern.marks]
    pts = [np.asarray(s.path, float).reshape(-1, 2) for s in strokes]
    pts += [p.reshape(1, 2) for p in _lead_points(strokes, settings.lead)]
    if pts:
        xy = np.vstack(pts)
        lo, hi = xy.min(axis=0), xy.max(axis=0)
        boxes.append((float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])))
    if not boxes:
        return (0.0, 0.0, 0.0, 0.0)
    return (
        min(b[0] for b in boxes),
        min(b[1] for b in boxes),
        max(b[2] for b in boxes),
        max(b[3] for b in boxes),
    )


def auto_origin(extent: Box, bed: Pt) -> Pt:
    """Origin placing ``extent`` AUTO_MARGIN from the bed corner (centred if tighter), mm."""
    x0, y0, x1, y1 = extent
    mx = min(AUTO_MARGIN, max((bed[0] - (x1 - x0)) / 2, 0.0))
    my = min(AUTO_MARGIN, max((bed[1] - (y1 - y0)) / 2, 0.0))
    return mx - x0, my - y0


def strokes_inside_welds(pattern: SeamPattern, settings: ToolSettings) -> bool:
    """True when the strokes and their leads cannot widen the box of the welds.

    With no lead, every point of a sealing stroke is a seam vertex or a point
    interpolated on a seam (the overlaps run along other seams), so it lies in the
    seams' box up to one rounding; the welds' box reaches about half a seam width
    beyond it. Where it does by more than that rounding, on every side, ``job_extent``
    is the same with the strokes or without them (min and max of the same boxes, the
    strokes' inside), and the strokes need not be built for it (issue 24: 0.45 s at
    3000 tubes).
    """
    if settings.lead > 0 or not pattern.seams or pattern.welded.is_empty:
        return False
    sx0, sy0, sx1, sy1 = map(float, shapely.total_bounds(np.asarray(pattern.seams, dtype=object)))
    wx0, wy0, wx1, wy1 = pattern.welded.bounds
    rounding = 1e-9 * (1.0 + max(abs(sx0), abs(sy0), abs(sx1), abs(sy1)))
    return min(sx0 - wx0, sy0 - wy0, wx1 - sx1, wy1 - sy1) > rounding  # False if not finite


_LAST_EXTENT: list[tuple[SeamPattern, float, float, Box]] = []  # the last pattern's extent


def sealing_extent(pattern: SeamPattern, settings: ToolSettings) -> Box:
    """``job_extent`` of the pattern's own sealing strokes, kept for the last pattern.

    The bed check and the toolpath plan both place the same pattern (issue 12): the
    extent depends on the pattern, the overlap (through the strokes) and the lead only.
    Where :func:`strokes_inside_welds`, without building the strokes (the same extent).
    """
    for known, overlap, lead, extent in _LAST_EXTENT:
        if known is pattern and overlap == settings.overlap and lead == settings.lead:
            return extent
    inside = strokes_inside_welds(pattern, settings)
    extent = job_extent(pattern, settings, () if inside else sealing_strokes(pattern, settings))
    _LAST_EXTENT[:] = [(pattern, settings.overlap, settings.lead, extent)]
    return extent


def bed_origin(
    pattern: SeamPattern, rig: Rig | ToolSettings, strokes: Sequence[Stroke] | None = None
) -> Pt:
    """Where the design's (0, 0) sits on the bed, mm: ``rig.origin`` or automatic.

    ``strokes`` defaults to the pattern's sealing strokes.
    """
    settings = rig if isinstance(rig, ToolSettings) else ToolSettings.from_rig(rig)
    if settings.origin is not None:
        return settings.origin
    if strokes is None:
        return auto_origin(sealing_extent(pattern, settings), settings.bed)
    return auto_origin(job_extent(pattern, settings, strokes), settings.bed)


def off_bed(
    source: str, rig: Rig, span: Box, origin: Pt, bed: Pt, what: str = "the job"
) -> Problem | None:
    """The problem of a job spanning ``span`` (bed frame, mm) on ``bed``, or None.

    Blames ``rig.origin`` only when the file sets it, else ``rig.bed_size``.
    """
    x0, y0, x1, y1 = span
    eps = 1e-9
    if x0 >= -eps and y0 >= -eps and x1 <= bed[0] + eps and y1 <= bed[1] + eps:
        return None
    w, h = x1 - x0, y1 - y0
    where = (
        f"{what} (welds, leads and marks) spans x {x0:.1f}..{x1:.1f} mm, y {y0:.1f}..{y1:.1f} mm"
        f" on the bed, outside 0..{bed[0]:.1f} x 0..{bed[1]:.1f} mm (rig.bed_size)"
    )
    if w > bed[0] + eps or h > bed[1] + eps:
        return Problem(
            source,
            "rig.bed_size",
            f"{where}: it needs {w:.1f} x {h:.1f} mm, more than the bed; enlarge rig.bed_size",
        )
    if "origin" in rig.given:
        nx = origin[0] + min(max(-x0, 0.0), bed[0] - x1)
        ny = origin[1] + min(max(-y0, 0.0), bed[1] - y1)
        return Problem(
            source,
            "rig.origin",
            f"{where} with rig.origin = ({origin[0]:.1f}, {origin[1]:.1f}) mm; an origin of"
            f" ({math.ceil(nx * 10) / 10:.1f}, {math.ceil(ny * 10) / 10:.1f}) mm fits,"
            " or remove rig.origin to place the pattern automatically",
        )
    return Problem(source, "rig.bed_size", f"{where}, placed automatically: enlarge rig.bed_size")


def bed_problems(design, pattern: SeamPattern) -> list[Problem]:
    """The whole job (welds, marks, strokes, leads) must lie on ``rig.bed_size``."""
    settings = ToolSettings.from_rig(design.rig)
    x0, y0, x1, y1 = extent = sealing_extent(pattern, settings)
    ox, oy = settings.origin if settings.origin is not None else auto_origin(extent, settings.bed)
    span = (x0 + ox, y0 + oy, x1 + ox, y1 + oy)
    problem = off_bed(design.source, design.rig, span, (ox, oy), settings.bed)
    return [problem] if problem is not None else []

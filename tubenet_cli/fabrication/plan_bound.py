"""When the toolpath plan cannot refuse a design: a sufficient test, without planning (mm).

``predict`` runs the fabrication checks only for their warnings; the plan and the
G-code check (the stroke order, 200 000 moves of a 3000-tube network) add
nothing to them unless they refuse. They refuse (``plan_toolpath``,
``check_gcode``) for exactly these reasons, each bounded here from the pattern,
the settings and the dialect alone:

1. rig settings not finite, no seam, travel height not above the seal height, park
   height below the travel height, a feed not positive, no pass: the same tests on
   the same ``ToolSettings``;
2. a non-finite move, or a move off the bed: every move is the start (the zero
   mark, ``bed_origin``), a point of a shifted sealing stroke, or a lead end of
   one. A lead is computed from the shifted stroke, at its start or its end, and a
   stroke the order reverses leads from the same two points (``a - l u`` at one
   end is ``b + l (-u)`` at the other, negation being exact), so the moves' box
   lies inside the box of those points, computed here the same way (with no lead and
   the strokes inside the welds' box, ``placement.strokes_inside_welds``: the box of
   the start and the shifted job extent, which holds them, without building them);
   ``off_bed`` of the smaller box passes whenever it passes for the larger;
3. a move below the seal height: moves are at the seal or the travel height;
4. a G-code line over ``dialect.max_line``: the move lines are bounded as
   ``check_gcode`` bounds them (template text plus, per field, the width of the
   largest value, here over a superset of the values: the box, the heights, the
   feeds, the dwell, and every move kind); the fixed lines are formatted with the
   plan-dependent numbers replaced by the widest they can be (``_signed`` of at
   most the box's largest offset from the origin). Fixed lines that use another
   plan-dependent field (none do) are not bounded: then the answer is False.

False means only "not shown": the caller plans as before.
"""

from __future__ import annotations

import math
import string

import numpy as np

from tubenet_cli.design.layout import Design
from tubenet_cli.fabrication import gcode
from tubenet_cli.fabrication.pattern import SeamPattern
from tubenet_cli.fabrication.placement import (
    bed_origin,
    off_bed,
    sealing_extent,
    sealing_strokes,
    strokes_inside_welds,
)
from tubenet_cli.fabrication.rrf_dialect import Dialect
from tubenet_cli.fabrication.settings import ToolSettings
from tubenet_cli.fabrication.strokes import unit_vector
from tubenet_cli.fabrication.toolpath import ToolpathPlan, _welds

__all__ = ["plan_cannot_refuse"]

# fields of the plan that no bound here covers (the header uses them, cut to the limit)
_PLAN_FIELDS = {"xmin", "ymin", "xmax", "ymax", "strokes", "seal_length", "travel_length", "time"}


def _settings_refused(c: ToolSettings, pattern: SeamPattern) -> bool:
    """The plan's own refusals of the settings (``plan_toolpath``, in its order)."""
    return (
        not all(map(math.isfinite, c.numbers()))
        or not pattern.seams
        or c.travel_z <= c.seal_z
        or c.park_z < c.travel_z
        or min(c.seal_feed, c.travel_feed, c.plunge_feed) <= 0
        or c.passes < 1
    )


def _move_box(pattern: SeamPattern, c: ToolSettings, ox: float, oy: float) -> np.ndarray:
    """(xmin, ymin, xmax, ymax) over the start, the shifted strokes and their lead ends.

    Where :func:`~.placement.strokes_inside_welds` (no lead), a box around them without
    building them: the start and the job's extent shifted as the strokes are (each
    coordinate plus the origin's, rounded: monotone, so the shifted strokes lie inside
    the shifted extent).
    """
    points = [np.array([[ox, oy]])]
    if strokes_inside_welds(pattern, c):
        x0, y0, x1, y1 = sealing_extent(pattern, c)
        points.append(np.array([[x0 + ox, y0 + oy], [x1 + ox, y1 + oy]]))
        xy = np.vstack(points)
        return np.concatenate([xy.min(axis=0), xy.max(axis=0)])
    for stroke in sealing_strokes(pattern, c):
        a = np.asarray(stroke.shifted(ox, oy).path, float)  # as ``plan_toolpath`` shifts it
        points.append(a.reshape(-1, 2))
        if c.lead > 0 and len(a) > 1:  # as ``_moves`` leads in and out, either way round
            points.append((a[0] - c.lead * unit_vector(a[1] - a[0])).reshape(1, 2))
            points.append((a[-1] + c.lead * unit_vector(a[-1] - a[-2])).reshape(1, 2))
    xy = np.vstack(points)
    return np.concatenate([xy.min(axis=0), xy.max(axis=0)])


def _widest(value: float) -> str:
    """A number as wide as ``gcode.fmt`` writes any value of magnitude at most ``value``."""
    return f"{value:.3f}".replace("0", "1")  # three decimals, none dropped


def _fields_used(dialect: Dialect, blocks: tuple[str, ...]) -> set[str]:
    """Every field a fixed line may use, directly or through a message or the zero text."""
    texts = (*blocks, *dialect.messages.values(), *dialect.zero_text.values())
    return {name for t in texts for _, name, _, _ in string.Formatter().parse(t) if name}


def _lines_fit(design: Design, pattern: SeamPattern, c: ToolSettings, box, origin,
               dialect: Dialect) -> bool:  # fmt: skip
    """Every move line and every fixed line within the limit, for any plan inside ``box``."""
    (x0, y0, x1, y1), (ox, oy), limit = box, origin, dialect.max_line
    largest = max(abs(x0), abs(y0), abs(x1), abs(y1), abs(c.travel_z), abs(c.seal_z),
                  c.seal_feed, c.travel_feed, c.plunge_feed, abs(c.dwell))  # fmt: skip
    width = len(f"{largest:.3f}") + 1  # as ``check_gcode`` bounds a move line
    longest = max(
        len(t.format(x="", y="", z="", f="", s="")) + width * t.count("{")
        for t in dialect.moves.values()
    )
    if longest > limit:
        return False
    blocks = (*gcode._opening(dialect, design.rig), *gcode._closing(dialect, design.rig))
    if _fields_used(dialect, blocks) & _PLAN_FIELDS:
        return False
    stand_in = ToolpathPlan(
        strokes=(), moves=(), settings=c._replace(start=(ox, oy)), seal_length=0.0,
        travel_length=0.0, vertical_length=0.0, estimated_time=0.0, bounds=box,
        origin=(ox, oy), welds=_welds(pattern, ox, oy),
    )  # fmt: skip
    fields = gcode._fields(design, stand_in, dialect)  # settings, origin, welds: exact
    for axis, lo, hi, zero in (("X", x0, x1, ox), ("Y", y0, y1, oy)):
        # the plan's box lies inside ``box``: its offsets from the zero are no larger
        fields[f"{axis}_lo"] = fields[f"{axis}_hi"] = " - " + _widest(
            max(abs(lo - zero), abs(hi - zero))
        )
    fields.update(gcode._messages(dialect, fields))
    return all(len(t.format(**fields)) <= limit for t in blocks)


def plan_cannot_refuse(design: Design, pattern: SeamPattern, dialect: Dialect) -> bool:
    """True when ``plan_toolpath`` and ``check_gcode`` cannot refuse (module docstring)."""
    c = ToolSettings.from_rig(design.rig)
    if _settings_refused(c, pattern):
        return False
    ox, oy = bed_origin(pattern, c)
    box = _move_box(pattern, c, ox, oy)
    if not np.isfinite(box).all():
        return False
    span = (float(box[0]), float(box[1]), float(box[2]), float(box[3]))
    if off_bed(design.source, design.rig, span, (ox, oy), c.bed, "the toolpath") is not None:
        return False
    return _lines_fit(design, pattern, c, span, (ox, oy), dialect)

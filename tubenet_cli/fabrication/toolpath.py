"""Toolpaths for the sealing iron: strokes, junction overlaps, order, passes, leads.

Units: mm for lengths and positions, mm/min for feeds, s for times; the rig's
SI values are converted once, by :class:`~tubenet_cli.fabrication.settings.ToolSettings`.
Each step is a pure function::

    pattern.seams --merge_seams--> strokes (seams meeting end to end, chained)
                  --add_overlaps--> junction ends extended along a neighbour seam
                  --order_strokes--> nearest neighbour + 2-opt + end flips
                  --_moves--> lift / travel / plunge / dwell / seal x passes / lift

A junction (seam ``b`` ends on seam ``a`` at J): ``b``'s stroke runs on by
``overlap`` along ``a``, in the direction closest to its own, never across
``a`` into the next tube. Every sealing move therefore lies on a drawn seam::

        a  ======J====>   extension (overlap) on a
                 ^
                 | b

Passes go back and forth without lifting (each lift is a potential leak).
A lead is a ramp: the iron descends from travel height over ``lead`` mm
before the stroke and rises over ``lead`` mm after it, so it lands moving.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.layout import Rig
from tubenet_cli.fabrication.pattern import SeamPattern
from tubenet_cli.fabrication.placement import bed_origin, off_bed, sealing_strokes
from tubenet_cli.fabrication.settings import Pt, ToolSettings
from tubenet_cli.fabrication.stroke_order import order_strokes, travel_length
from tubenet_cli.fabrication.strokes import Stroke, add_overlaps, merge_seams, unit_vector

__all__ = [
    "Move",
    "Stroke",
    "ToolSettings",
    "ToolpathPlan",
    "merge_seams",
    "add_overlaps",
    "order_strokes",
    "travel_length",
    "plan_toolpath",
]


class Move(NamedTuple):
    """One machine move (machine frame, mm; feed mm/min; dwell in s).

    ``kind`` is one of ``lift``, ``travel``, ``plunge``, ``lead_in``,
    ``dwell``, ``seal``, ``lead_out``; ``stroke`` is 1-based (0 before the first).
    """

    kind: str
    x: float
    y: float
    z: float
    feed: float
    stroke: int
    seconds: float = 0.0


@dataclass(frozen=True)
class ToolpathPlan:
    """Ordered strokes and the moves that seal them (machine frame, mm).

    Attributes:
        strokes: in sealing order, oriented (each sealed ``passes`` times).
        moves: every move, in order (see :class:`Move`).
        settings: the rig in toolpath units (heights, feeds, dwell, passes, start).
        seal_length: XY length of sealing moves, passes included, mm.
        travel_length: XY length of travel moves and lead ramps, mm.
        vertical_length: Z travel of plunges and lifts, mm.
        estimated_time: at the programmed feeds, no acceleration, s.
        bounds: (xmin, ymin, xmax, ymax) of every move, mm (the start included).
        origin: where the design's (0, 0) sits on the bed, mm (``bed_origin``):
            the zero mark, where the job starts (``settings.start``).
        welds: (xmin, ymin, xmax, ymax) of the welded area on the bed, mm.
    """

    strokes: tuple[Stroke, ...]
    moves: tuple[Move, ...]
    settings: ToolSettings
    seal_length: float
    travel_length: float
    vertical_length: float
    estimated_time: float
    bounds: tuple[float, float, float, float]
    origin: Pt = (0.0, 0.0)
    welds: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)


def _tangent(path: np.ndarray, at_end: bool) -> np.ndarray:
    """Unit direction of motion leaving the start, or arriving at the end."""
    return unit_vector(path[-1] - path[-2]) if at_end else unit_vector(path[1] - path[0])


def _moves(strokes: Sequence[Stroke], c: ToolSettings) -> list[Move]:
    """The move list: lift, then per stroke travel, touch-down, dwell, passes, lift."""
    moves = [Move("lift", c.start[0], c.start[1], c.travel_z, c.plunge_feed, 0)]
    for n, st in enumerate(strokes, start=1):
        a = np.asarray(st.path, float)
        ex, ey = float(a[0, 0]), float(a[0, 1])
        if c.lead > 0 and len(a) > 1:
            lx, ly = a[0] - c.lead * _tangent(a, False)
            moves.append(Move("travel", float(lx), float(ly), c.travel_z, c.travel_feed, n))
            moves.append(Move("lead_in", ex, ey, c.seal_z, c.plunge_feed, n))
        else:
            moves.append(Move("travel", ex, ey, c.travel_z, c.travel_feed, n))
            moves.append(Move("plunge", ex, ey, c.seal_z, c.plunge_feed, n))
        if c.dwell > 0:
            moves.append(Move("dwell", ex, ey, c.seal_z, 0.0, n, c.dwell))
        last = a
        for k in range(c.passes if len(a) > 1 else 0):
            last = a if k % 2 == 0 else a[::-1]
            moves.extend(Move("seal", x, y, c.seal_z, c.seal_feed, n) for x, y in last[1:].tolist())
        ex, ey = moves[-1].x, moves[-1].y
        if c.lead > 0 and len(a) > 1:
            lx, ly = np.array([ex, ey]) + c.lead * _tangent(last, True)
            moves.append(Move("lead_out", float(lx), float(ly), c.travel_z, c.plunge_feed, n))
        else:
            moves.append(Move("lift", ex, ey, c.travel_z, c.plunge_feed, n))
    return moves


def _problem(source: str, path: str, message: str) -> DesignError:
    return DesignError([Problem(file=source, path=path, message=message)])


def plan_toolpath(pattern: SeamPattern, rig: Rig, *, source: str = "<design>") -> ToolpathPlan:
    """Plan the sealing of ``pattern`` on ``rig`` (units converted by ``ToolSettings``).

    The pattern is placed with its (0, 0) at ``bed_origin(pattern, rig)``; the
    head starts there, on the zero mark (``settings.start`` is that point).

    Raises:
        DesignError: nothing to seal, travel height not above the sealing
            height, a non-finite value, or a move (leads included) off the bed.
    """
    c = ToolSettings.from_rig(rig)
    if not all(map(math.isfinite, c.numbers())) or not pattern.seams:
        raise _problem(
            source, "rig", "the rig settings or the seam pattern are empty or not finite"
        )
    if c.travel_z <= c.seal_z:
        raise _problem(source, "rig.travel_height", "must be above rig.seal_height")
    if c.park_z < c.travel_z:
        raise _problem(source, "rig.park_height", "must be at or above rig.travel_height")
    if min(c.seal_feed, c.travel_feed, c.plunge_feed) <= 0 or c.passes < 1:
        raise _problem(source, "rig", "speeds must be positive and passes at least 1")
    strokes = sealing_strokes(pattern, c)
    ox, oy = bed_origin(pattern, c)  # the extent of these strokes, as the bed check found it
    c = c._replace(start=(ox, oy))  # the tip starts on the zero mark, the design's (0, 0)
    strokes = order_strokes([s.shifted(ox, oy) for s in strokes], c.start, c.passes)
    moves = _moves(strokes, c)
    xyz = np.array([(m.x, m.y, m.z) for m in moves])
    if not np.isfinite(xyz).all():
        raise _problem(source, "network", "the toolpath has a non-finite coordinate")
    lo, hi = xyz[:, :2].min(axis=0), xyz[:, :2].max(axis=0)
    span = (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))
    outside = off_bed(source, rig, span, (ox, oy), c.bed, "the toolpath")
    if outside is not None:
        raise DesignError([outside])
    step = np.diff(xyz, axis=0)
    xy, dz = np.hypot(step[:, 0], step[:, 1]), np.abs(step[:, 2])
    kinds = np.array([m.kind for m in moves[1:]])
    seal = float(xy[kinds == "seal"].sum())
    ramp = np.isin(kinds, ("lead_in", "lead_out"))
    travel = float(xy[(kinds == "travel") | ramp].sum())
    vertical = float(dz[np.isin(kinds, ("plunge", "lift"))].sum())
    ramp3d = float(np.hypot(xy[ramp], dz[ramp]).sum())
    dwells = sum(m.seconds for m in moves)
    parking = c.park_z + 2 * (c.park_z - c.travel_z)  # Z0 -> park -> travel ... -> park
    time = 60 * (
        seal / c.seal_feed
        + float(xy[kinds == "travel"].sum()) / c.travel_feed
        + (vertical + ramp3d + parking) / c.plunge_feed
    )
    return ToolpathPlan(
        strokes=tuple(strokes),
        moves=tuple(moves),
        settings=c,
        seal_length=seal,
        travel_length=travel,
        vertical_length=vertical,
        estimated_time=time + dwells,
        bounds=(float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])),
        origin=(ox, oy),
        welds=_welds(pattern, ox, oy),
    )


def _welds(pattern: SeamPattern, ox: float, oy: float) -> tuple[float, float, float, float]:
    """Bounds of the welded area placed at ``(ox, oy)`` on the bed, mm."""
    if pattern.welded.is_empty:
        return (ox, oy, ox, oy)
    x0, y0, x1, y1 = pattern.welded.bounds
    return (x0 + ox, y0 + oy, x1 + ox, y1 + oy)

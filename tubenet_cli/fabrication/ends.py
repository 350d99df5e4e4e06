"""The seams at the tube ends: serpentine arches or a manifold strip, and the inlet.

All lengths mm, design frame (see ``pattern.py``). The tube seams are given as
centre lines ``(start, end)``, start on the left end (x = 0), end on the right
(x = L cos alpha); ``side`` is the inlet side, the *far* side the other one.

Serpentine (paper Supp. H, pattern script)::

     far side                                inlet side
       .-------------------------------------------+====  <- inlet channel,
      (  seam n (top)                              |====     flush with the
       \\ ------------------------------- seam n-1  )        top seam
       /                                           (
      (  ---------------------------------------  seam n-2
       \\                                           )
        '-------------------------------------------'  ...

- An arch joining tubes k and k+1 is a half ellipse from the end of seam k to
  the end of seam k+2, around the free end of seam k+1; it bulges outwards
  (along x) by its *reach*.
  Paper: reach = 1.5 (W - w_inlet); here W is the mean width of the two
  tubes and the reach is floored at max(W / 2, min_channel + seam_width) so
  that narrow tubes still get a passage (the paper value wins for its own
  15 mm tubes: 12.375 mm). Where the free seam end sticks out past the
  chord (zone transitions), the reach grows until the free end is
  max(min_channel + seam_width, tip) + seam_width from the arch.
- Pairs from the top: tubes (n-1, n-2) joined on the far side, (n-2, n-3) on
  the inlet side, and so on; tube 0 is closed by a one-tube arch (same reach)
  at whichever end is left, as in the script (even n: inlet side).
- The inlet is a straight channel of width w_inlet, flush with the top seam,
  running ``inlet.length`` outwards from the top tube's end. The rest of the
  top tube's end is closed by a half ellipse of half the reach (script:
  ``parameter_arch / 2``). If that gap, measured perpendicular to seam n-1,
  is less than two iron tips, the lower inlet seam instead runs straight
  from the end of seam n-1 (a short taper; an arch would be too tight).

Manifold: a strip of width max(w_inlet, min_channel + seam_width) along the
inlet end feeds every tube; seam 0 is extended across it, its outer seam runs
parallel to the end line up to the inlet, which continues the strip's top
outwards. The far ends are closed by one straight seam through all far-end
points of the tube seams.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from shapely.geometry import LineString
from shapely.geometry import Point as ShapelyPoint

__all__ = [
    "ARCH_POINTS",
    "EndSeam",
    "arch_reach",
    "half_ellipse",
    "serpentine_ends",
    "manifold_ends",
]

Point = tuple[float, float]
Segment = tuple[Point, Point]

ARCH_POINTS = 65
"""Points per half ellipse (64 chords: < 0.005 mm from the true curve at 15 mm)."""


@dataclass(frozen=True)
class EndSeam:
    """One seam at the ends: its centre line (mm), kind and label."""

    points: tuple[Point, ...]
    kind: str
    label: str


def arch_reach(width: float, inlet_width: float, seam_width: float, min_channel: float) -> float:
    """Outward reach of an arch joining tubes of mean width ``width`` (all mm).

    Paper Supp. H: ``parameter_arch = (width_channel - input_y_length) * 1.5``,
    floored here at max(width / 2, min_channel + seam_width).
    """
    return max(1.5 * (width - inlet_width), 0.5 * width, min_channel + seam_width)


def half_ellipse(a: Point, b: Point, reach: float, outward: float) -> tuple[Point, ...]:
    """Half ellipse from ``a`` to ``b`` bulging by ``reach`` along x, to the ``outward`` side.

    Paper Supp. H: ``x = x_end +- reach cos(theta)``, ``y = y_mid + (chord / 2)
    sin(theta)``, theta in [-pi/2, pi/2]. When a and b are not on one vertical
    (zone transitions) the chord is the sheared axis and the bulge stays along
    x, so the arch leaves and meets the tube seams horizontally, like its
    neighbours, and never dips into them.
    """
    return _as_points(_half_ellipse_xy(a, b, reach, outward))


def _half_ellipse_xy(a: Point, b: Point, reach: float, outward: float) -> np.ndarray:
    """:func:`half_ellipse` as an (ARCH_POINTS, 2) array, mm."""
    half = np.array([(b[0] - a[0]) / 2, (b[1] - a[1]) / 2])
    mid = np.array([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2])
    theta = np.linspace(-math.pi / 2, math.pi / 2, ARCH_POINTS)
    bulge = np.array([outward * reach, 0.0])
    pts = mid + np.outer(np.sin(theta), half) + np.outer(np.cos(theta), bulge)
    pts[0], pts[-1] = a, b  # exact junctions with the tube seams
    return pts


def _as_points(xy: np.ndarray) -> tuple[Point, ...]:
    return tuple(map(tuple, xy.tolist()))


def _arch_around(
    a: Point, b: Point, middle: Segment, side: str, reach: float, clearance: float
) -> tuple[Point, ...]:
    """Half ellipse a -> b, its reach grown until it clears the middle seam's free end."""
    free_line = LineString(middle)
    free = ShapelyPoint(_end(middle, side))
    for _ in range(40):
        xy = _half_ellipse_xy(a, b, reach, _sign(side))
        arch = LineString(xy)  # from the array: the same vertices, no per-point conversion
        gap = 0.0 if arch.intersects(free_line) else arch.distance(free)
        if gap >= clearance - 1e-9:
            break
        reach *= min(max(1.05, clearance / max(gap, 1e-3)), 2.0)
    return _as_points(xy)


def _end(seam: Segment, side: str) -> Point:
    return seam[1] if side == "right" else seam[0]


def _sign(side: str) -> float:
    return 1.0 if side == "right" else -1.0


def _inlet_seams(
    top: Point,
    below_seam: Segment,
    side: str,
    inlet_width: float,
    length: float,
    reach: float,
    tip: float,
) -> list[EndSeam]:
    """Inlet channel on the top tube: two straight seams and the closing arch."""
    s = _sign(side)
    lower = (top[0], top[1] - inlet_width)
    mouth_x = top[0] + s * length
    seams = [EndSeam((top, (mouth_x, top[1])), "inlet", "inlet upper")]
    below = _end(below_seam, side)
    (x0, y0), (x1, y1) = below_seam
    slope = math.atan2(y1 - y0, x1 - x0)
    if (lower[1] - below[1]) * math.cos(slope) >= 2 * tip:
        seams.append(EndSeam(half_ellipse(below, lower, reach, s), "arch", f"inlet closure {side}"))
        seams.append(EndSeam((lower, (mouth_x, lower[1])), "inlet", "inlet lower"))
    else:
        seams.append(EndSeam((below, (mouth_x, lower[1])), "inlet", "inlet lower"))
    return seams


def serpentine_ends(
    seams: Sequence[Segment],
    widths: Sequence[float],
    side: str,
    inlet_width: float,
    inlet_length: float,
    seam_width: float,
    min_channel: float,
    tip: float,
) -> list[EndSeam]:
    """Arches at alternating ends joining every tube into one path, plus the inlet.

    Args:
        seams: the n + 1 tube seam centre lines, bottom to top, mm.
        widths: the n tube widths, mm.
        side: inlet side, ``"left"`` or ``"right"``.
        inlet_width, inlet_length: inlet channel, mm.
        seam_width, min_channel, tip: mm (reach floor, taper threshold).
    """
    n = len(widths)
    far = "left" if side == "right" else "right"

    def reach(first: int, count: int) -> float:
        mean = sum(widths[first : first + count]) / count
        return arch_reach(mean, inlet_width, seam_width, min_channel)

    out: list[EndSeam] = []
    for first, where in ((n - 2, far), (n - 3, side)):
        for k in range(first, -1, -2):
            a, b = _end(seams[k], where), _end(seams[k + 2], where)
            clearance = max(min_channel + seam_width, tip) + seam_width
            pts = _arch_around(a, b, seams[k + 1], where, reach(k, 2), clearance)
            out.append(EndSeam(pts, "arch", f"arch {k}-{k + 2} {where}"))
    closed = side if n % 2 == 0 else far
    a, b = _end(seams[0], closed), _end(seams[1], closed)
    out.append(
        EndSeam(half_ellipse(a, b, reach(0, 1), _sign(closed)), "arch", f"arch 0-1 {closed}")
    )
    top = _end(seams[n], side)
    out += _inlet_seams(
        top, seams[n - 1], side, inlet_width, inlet_length, reach(n - 1, 1) / 2, tip
    )
    return out


def manifold_width(inlet_width: float, seam_width: float, min_channel: float) -> float:
    """Width of the manifold strip between seam centre lines, mm."""
    return max(inlet_width, min_channel + seam_width)


def manifold_ends(
    seams: Sequence[Segment],
    side: str,
    inlet_width: float,
    inlet_length: float,
    seam_width: float,
    min_channel: float,
    tip: float,
) -> list[EndSeam]:
    """A manifold strip along the inlet end, the inlet, and the far end seam (mm).

    When the strip's outer seam would be shorter than two iron tips (a
    network hardly taller than the inlet), the lower inlet seam runs straight
    from the strip's bottom corner to the mouth instead (a taper).
    """
    s = _sign(side)
    far = "left" if side == "right" else "right"
    ends_x = [_end(seam, side)[0] for seam in seams]
    strip = manifold_width(inlet_width, seam_width, min_channel)
    x_out = (max(ends_x) if side == "right" else min(ends_x)) + s * strip
    bottom, top = _end(seams[0], side), _end(seams[-1], side)
    corner = (x_out, bottom[1])
    lower = (x_out, top[1] - inlet_width)
    mouth_x = x_out + s * inlet_length
    out = [EndSeam((bottom, corner), "manifold", "manifold bottom")]
    if lower[1] - corner[1] >= 2 * tip:
        out.append(EndSeam((corner, lower), "manifold", "manifold outer"))
        out.append(EndSeam((lower, (mouth_x, lower[1])), "inlet", "inlet lower"))
    else:
        out.append(EndSeam((corner, (mouth_x, lower[1])), "inlet", "inlet lower"))
    out.append(EndSeam((top, (mouth_x, top[1])), "inlet", "inlet upper"))
    out.append(EndSeam(tuple(_end(seam, far) for seam in seams), "end", f"end seam {far}"))
    return out

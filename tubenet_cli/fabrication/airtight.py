"""Airtightness and fabrication checks of a seam pattern: ``check_pattern``.

The air region (inside the outer seam, minus the welds, closed at the inlet
mouth) must be one connected region containing the inlet:

- every other connected piece is a *trapped air pocket*, named by a point
  inside it and its area, with the tubes it holds;
- a tube with no air at all is welded shut;
- the region is eroded by min_channel / 2 (what is left is reachable through
  channels at least ``network.min_channel`` wide): any piece of it cut off
  from the inlet's piece lies behind a *narrow passage*: the part of the air
  that the opening (erosion then dilation) removes between the two pieces;
  its position and clear width are the centre and diameter of its largest
  inscribed circle. Narrow ends of zone-transition wedges are only warned about
  (``seam_checks.width_problems``).

"Welded shut" is first decided by probe squares on each tube's middle line (in the
region and in the air: air enough); where one tube has none, and for the pockets and
narrow passages, the areas of air in each tube region come from one subdivision of the air
polygon indexed by an STRtree (:mod:`.spatial`), and a piece is clipped only by
the tube regions the index finds near it: O(n log n) for n tubes.

Then the seam checks of ``seam_checks``: channel widths, crossings, iron
spacing (``rig.tip_diameter``), inlet fit, bed fit, vanishing patches.

Message formats (mm, one decimal for positions), e.g.::

    <file>: network.extra_seams[0]: trapped air pocket at (37.5, 37.2) mm,
        area 10125.0 mm², cut off from the inlet: tubes 0-4 and part of tube 5
        (bounded by extra seam 0)
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import Point, Polygon
from shapely.ops import nearest_points

from tubenet_cli.design.errors import Problem
from tubenet_cli.design.layout import Design
from tubenet_cli.fabrication import seam_checks
from tubenet_cli.fabrication.pattern import SeamPattern
from tubenet_cli.fabrication.seams import MM, inlet_point, polygons_of, wedge_tubes
from tubenet_cli.fabrication.spatial import areas_within
from tubenet_cli.notices import span

__all__ = ["check_pattern", "air_problems"]

_WHOLE = 0.99
"""Share of a tube's air that makes it 'whole' in a pocket."""
_MIN_AREA = 0.5
"""Air pieces smaller than this (mm²) are ignored as numerical slivers."""
_TOUCH = 0.05
"""Buffered polygons closer than this (mm) touch (their arcs are polygonal)."""


def _inside(poly: Polygon) -> Point:
    c = poly.centroid
    return c if poly.contains(c) else poly.representative_point()


_PROBE_SIDE = 2.0 * _MIN_AREA**0.5
"""Side of the probe squares of :meth:`_Regions.welded_shut` (mm): four times ``_MIN_AREA``."""
_PROBE_AT = (0.5, 0.25, 0.75)
"""Where along a tube's middle line the probe squares sit (shares of its length)."""


class _Regions:
    """The tube regions of a pattern, their STRtree and the air area in each (mm²).

    The areas (``air``) are computed on first use: the "welded shut" test needs them only
    for the tubes no probe square vouches for (:meth:`welded_shut`), the pockets and
    narrow passages (rare) for the tubes they name.
    """

    def __init__(self, pattern: SeamPattern) -> None:
        self.pattern = pattern
        self.regions = np.asarray(pattern.tube_regions, dtype=object)
        self.tree = shapely.STRtree(self.regions)
        self._air: list[float] | None = None

    @property
    def air(self) -> list[float]:
        """The air area in each tube region, mm² (one subdivision of the air, indexed)."""
        if self._air is None:
            self._air = areas_within(self.pattern.air, self.pattern.tube_regions)
        return self._air

    def welded_shut(self) -> list[int]:
        """The tubes whose region holds less than ``_MIN_AREA`` of air, ascending.

        A tube is not welded shut when a probe square of ``4 * _MIN_AREA`` on its middle
        line lies in its region and in the air (the air in the region is then at least the
        square's area); only when some tube has no such square are the areas computed, and
        then all tubes are judged on them, as without the probes.
        """
        if not len(self.regions):
            return []
        corners = shapely.get_coordinates(self.regions).reshape(len(self.regions), -1, 2)
        start = (corners[:, 0] + corners[:, 3]) / 2  # seam k's and seam k + 1's first ends
        end = (corners[:, 1] + corners[:, 2]) / 2
        h = _PROBE_SIDE / 2
        sure = np.zeros(len(self.regions), dtype=bool)
        shapely.prepare(self.pattern.air)  # an index on the air's edges; no answer changes
        for share in _PROBE_AT:
            c = start + share * (end - start)
            probes = shapely.box(c[:, 0] - h, c[:, 1] - h, c[:, 0] + h, c[:, 1] + h)
            sure |= shapely.contains(self.regions, probes) & shapely.contains(
                self.pattern.air, probes
            )
            if sure.all():
                return []
        return [k for k, air_k in enumerate(self.air) if air_k < _MIN_AREA]

    def near(self, piece) -> list[int]:
        """Indices, ascending, of the tube regions that intersect ``piece``."""
        return sorted(int(k) for k in self.tree.query(piece, predicate="intersects"))


def _tube_share(regions: _Regions, piece: Polygon) -> tuple[list[int], list[int]]:
    """Tubes wholly and partly inside ``piece`` (regions not touching it hold none of it)."""
    whole: list[int] = []
    part: list[int] = []
    for k in regions.near(piece):
        inside = piece.intersection(regions.regions[k]).area
        if inside < _MIN_AREA:
            continue
        (whole if inside >= _WHOLE * regions.air[k] else part).append(k)
    return whole, part


def _describe(whole: list[int], part: list[int]) -> str:
    words = []
    if whole:
        words.append(span(whole))
    if part:
        words.append("part of " + span(part))
    return " and ".join(words) or "no tube (between the tube ends)"


def _pocket(design: Design, pattern: SeamPattern, regions: _Regions, piece: Polygon) -> Problem:
    whole, part = _tube_share(regions, piece)
    sw = pattern.seam_width
    extras = [
        i
        for i, (seam, kind) in enumerate(zip(pattern.seams, pattern.seam_kinds, strict=True))
        if kind == "extra" and piece.distance(seam) <= sw / 2 + 1e-6
    ]
    where = _inside(piece)
    message = (
        f"trapped air pocket at ({where.x:.1f}, {where.y:.1f}) mm, area {piece.area:.1f} mm²,"
        f" cut off from the inlet: {_describe(whole, part)}"
    )
    path = "network.tubes"
    if extras:
        path = seam_checks.seam_key(pattern, extras[0])
        names = ", ".join(pattern.seam_labels[i] for i in extras)
        message += f" (bounded by {names})"
    return Problem(design.source, path, message)


def _extra_near(pattern: SeamPattern, where, distance: float) -> str:
    """Key path of the first extra seam within ``distance`` of ``where``, else the tubes."""
    for i, (seam, kind) in enumerate(zip(pattern.seams, pattern.seam_kinds, strict=False)):
        if kind == "extra" and seam.distance(where) <= distance:
            return seam_checks.seam_key(pattern, i)
    return "network.tubes"


def _neck(air: Polygon, main: Polygon, piece: Polygon) -> tuple[Point, float]:
    """Centre and clear width of the narrow passage joining two opened air pieces."""
    lost = polygons_of(air.difference(main.union(piece)))
    necks = [g for g in lost if g.distance(main) < _TOUCH and g.distance(piece) < _TOUCH]
    if not necks:
        a, b = nearest_points(main, piece)
        mid = Point((a.x + b.x) / 2, (a.y + b.y) / 2)
        return mid, 2 * air.exterior.distance(mid)
    radius = shapely.maximum_inscribed_circle(max(necks, key=lambda g: g.area), 1e-3)
    return Point(radius.coords[0]), 2 * radius.length


def _narrow(design: Design, pattern: SeamPattern, regions: _Regions, air: Polygon) -> list[Problem]:
    m = design.network.min_channel * MM
    pieces = [p for p in polygons_of(air.buffer(-(m / 2 - 1e-6))) if p.area > _MIN_AREA]
    if len(pieces) < 2:
        return []
    ref = inlet_point(pattern)
    main = min(pieces, key=lambda p: p.distance(ref))
    wedges = [
        pattern.tube_regions[k].buffer(pattern.seam_width) for k in wedge_tubes(design.network)
    ]
    out = []
    for piece in pieces:
        if piece is main:
            continue
        mid, clear = _neck(air, main.buffer(m / 2), piece.buffer(m / 2))
        if any(w.contains(mid) for w in wedges):
            continue
        whole, part = _tube_share(regions, piece.buffer(m / 2))
        out.append(
            Problem(
                design.source,
                _extra_near(pattern, mid, clear / 2 + pattern.seam_width),
                (
                    f"narrow passage at ({mid.x:.1f}, {mid.y:.1f}) mm, about {clear:.2f} mm clear,"
                    f" narrower than network.min_channel ({m:.2f} mm): {_describe(whole, part)}"
                    " reached only through it"
                ),
            )
        )
    return out


def air_problems(design: Design, pattern: SeamPattern) -> list[Problem]:
    """Pockets, welded-shut tubes and narrow passages of the air region."""
    pieces = [p for p in polygons_of(pattern.air) if p.area > _MIN_AREA]
    ref = inlet_point(pattern)
    inlet = next((p for p in pieces if p.covers(ref)), None)
    out = []
    if inlet is None:
        out.append(
            Problem(
                design.source,
                "inlet.width",
                (
                    f"the inlet channel is welded shut at ({ref.x:.1f}, {ref.y:.1f}) mm: no air"
                    " between its seams"
                ),
            )
        )
    regions = _Regions(pattern)
    for piece in sorted(pieces, key=lambda p: -p.area):
        if piece is not inlet:
            out.append(_pocket(design, pattern, regions, piece))
    for k in regions.welded_shut():
        out.append(
            Problem(
                design.source,
                f"network.tubes[{k}]",
                (f"tube {k} has no air channel: it is welded shut"),
            )
        )
    if inlet is not None:
        out += _narrow(design, pattern, regions, inlet)
    return out


def check_pattern(design: Design, pattern: SeamPattern) -> list[Problem]:
    """Every error and warning about ``pattern`` (built from ``design``).

    Args:
        design: the validated design; its ``source`` names the file.
        pattern: ``seam_pattern(design)``.

    Returns:
        Problems (no line numbers: the caller maps key paths to lines),
        errors and warnings, in a stable order.
    """
    out: list[Problem] = []
    out += seam_checks.width_problems(design, pattern)
    out += seam_checks.crossing_problems(design, pattern)
    out += seam_checks.spacing_problems(design, pattern)
    out += air_problems(design, pattern)
    out += seam_checks.patch_problems(design, pattern)
    out += seam_checks.bed_problems(design, pattern)
    return out

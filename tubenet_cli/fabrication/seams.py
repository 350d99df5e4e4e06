"""Build the SeamPattern of a design: seams, welded area, air, outline, patches, marks.

``seam_pattern(design)`` converts the Design's metres to mm at the edge and
never raises for geometric reasons: impossible geometry (crossing seams,
pockets, narrow channels) is built as drawn and reported by
``tubenet_cli.fabrication.airtight.check_pattern``.

Tube seams (design frame, mm)::

    y ^        seam k+1 (angle alpha_{k+1})
      |   +----------------------------------+  ends on x = L cos alpha
      |   |  tube k, width W_k               |
      |   +----------------------------------+  seam k (angle alpha_k)
      +---0----------------------------------L cos alpha-----> x

- Seam k starts at (0, Y_k) and runs at the angle of tube k over L (the top
  seam n takes the angle of tube n-1); Y_{k+1} = Y_k + W_k / cos alpha_k, so
  W is measured perpendicular to the seams, and seam 0 starts at (0, 0).
- Zones: the boundary seam is the first seam of the upper zone, so the last
  tube of the lower zone has seams at two angles and becomes a *wedge*. Its
  nominal width W is kept at its narrow end (the seams are W / cos(mean
  alpha) apart vertically there, at x = 0 or at the end of the shorter seam)
  and it widens by about L |tan a_hi - tan a_lo| towards the other end, so
  seams never cross however different the zones; ``check_pattern`` warns
  about every wedge with its width range (the cross-section physics assumes
  W), and reports an error-free pattern otherwise. Keeping W at mid-length
  instead would cross the seams of e.g. 6 mm tubes at 20 deg next to 0 deg.
- Tube widths are between seam centre lines (as the paper's script); the
  welded area is each centre line buffered by seam_width / 2 with round caps
  and joins, as a round iron tip leaves it (where a seam ends on another seam
  its cap lies inside the other weld, so caps only show at free ends).
- Arches, manifold and inlet: see ``ends.py``. Extra seams come last.

Other shapes:

- Cut outline: the outer boundary of the welded area (with the marks), offset
  outwards by ``CUT_MARGIN``, its notches smoothed by a morphological closing
  of radius 4 mm (easier to cut by hand), and cut straight across the inlet
  at its mouth so that the connector goes in there.
- Patch: the tube region inset by seam_width / 2 + margin from the seam
  centre lines (so ``margin`` is measured from the weld edge), and by the
  same amount from the tube's end lines. Verso patches are drawn as seen from
  the iron, like everything else: flip a one-sided patch material over.
- Registration marks: crosses of arm ``MARK_ARM`` on the outward normal of the
  bottom and top seams at both tube ends, clear of the welds and inside the
  cut outline: they mark the tube end lines, to place patches after welding.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np
import shapely
from shapely.geometry import LineString, MultiPolygon, Point, Polygon, box
from shapely.ops import unary_union

from tubenet_cli.design.layout import Design, Network
from tubenet_cli.fabrication.ends import EndSeam, manifold_ends, serpentine_ends
from tubenet_cli.fabrication.pattern import PatchShape, SeamPattern

__all__ = [
    "CUT_MARGIN",
    "MARK_ARM",
    "polygons_of",
    "inlet_point",
    "bare_pattern",
    "seam_pattern",
    "with_welds",
    "tube_seam_lines",
    "wedge_tubes",
]

MM = 1000.0
"""mm per m: the Design is SI, the pattern mm."""
CUT_MARGIN = 2.0
"""Cut outline distance from the weld edge, mm."""
MARK_ARM = 2.5
"""Half length of a registration cross arm, mm."""
_SMOOTH = 4.0
"""Radius of the morphological closing that smooths the cut outline's notches, mm."""

Seg = tuple[tuple[float, float], tuple[float, float]]


def _seam_angles(network: Network) -> list[float]:
    angles = [tube.pitch_angle for tube in network.tubes]
    return angles + angles[-1:]


def tube_seam_lines(network: Network) -> list[Seg]:
    """The n + 1 tube seam centre lines ``((x0, y0), (x1, y1))``, bottom to top, mm."""
    length = network.length * MM
    angles = _seam_angles(network)
    y0 = [0.0]
    for k, tube in enumerate(network.tubes):
        lo, hi, width = angles[k], angles[k + 1], tube.width * MM
        if lo == hi:
            y0.append(y0[-1] + width / math.cos(lo))
        else:  # wedge: W / cos(mean alpha) apart vertically at its narrow end
            x_narrow = 0.0 if hi > lo else length * min(math.cos(lo), math.cos(hi))
            gap = width / math.cos((lo + hi) / 2)
            y0.append(y0[-1] + x_narrow * (math.tan(lo) - math.tan(hi)) + gap)
    return [
        ((0.0, y), (length * math.cos(a), y + length * math.sin(a)))
        for y, a in zip(y0, angles, strict=True)
    ]


def wedge_tubes(network: Network) -> list[int]:
    """Indices of the tubes whose two seams have different angles (zone transitions)."""
    angles = _seam_angles(network)
    return [k for k in range(len(network.tubes)) if angles[k] != angles[k + 1]]


def _end_seams(design: Design, lines: list[Seg]) -> list[EndSeam]:
    net, inlet = design.network, design.inlet
    width, length = inlet.width * MM, inlet.length * MM
    sw, m, tip = net.seam_width * MM, net.min_channel * MM, design.rig.tip_diameter * MM
    if net.connection == "manifold":
        return manifold_ends(lines, inlet.side, width, length, sw, m, tip)
    widths = [tube.width * MM for tube in net.tubes]
    return serpentine_ends(lines, widths, inlet.side, width, length, sw, m, tip)


def polygons_of(geom) -> list[Polygon]:
    """The polygons of a (multi)polygon or collection, empty for an empty geometry."""
    if geom.is_empty:
        return []
    if isinstance(geom, Polygon):
        return [geom]
    return [g for g in getattr(geom, "geoms", []) if isinstance(g, Polygon)]


def _air(filled, closed):
    """``filled.difference(closed)``, read off the holes of the welded area (issue 12).

    The parts of a (multi)polygon are disjoint or nested in each other's holes, so the
    difference is the union of every hole of every part minus the (filled) parts lying
    inside that hole (welds that touch nothing): no overlay of two polygons spanning the
    whole network (superlinear), an STRtree to find the nested parts.
    """
    parts = polygons_of(closed)
    holes = [Polygon(ring) for part in parts for ring in part.interiors]
    if len(parts) > 1 and holes:
        tree = shapely.STRtree(parts)
        out = []
        for hole in holes:
            # the parts nested in this hole, filled: their own holes are counted as holes
            inside = [Polygon(parts[j].exterior) for j in tree.query(hole, predicate="contains")]
            out += polygons_of(hole.difference(unary_union(inside))) if inside else [hole]
        holes = out
    if not holes:
        return filled.difference(closed)  # empty in practice: keep the overlay's own type
    return MultiPolygon(holes) if len(holes) != 1 else holes[0]


def _linestrings(paths: Sequence[Sequence[tuple[float, float]]]) -> list[LineString]:
    """``[LineString(p) for p in paths]`` in one call (the same coordinates; issue 12)."""
    sizes = [len(p) for p in paths]
    flat = np.asarray([xy for p in paths for xy in p], dtype=float).reshape(-1, 2)
    return list(shapely.linestrings(flat, indices=np.repeat(np.arange(len(paths)), sizes)))


def _union_in_rows(polys: np.ndarray):
    """The union of ``polys`` merged two by two, neighbours first, in order of their mid y.

    The same point set as ``unary_union(polys)`` (GEOS: pairs in the order of an STRtree
    sorted along x first, where the tube seams of a network all overlap: each merge then
    overlays long lists of edges), up to the rounding of the points where two seams' edges
    cross (computed from other pieces of those edges), and without its vertex order: the
    rings start elsewhere, so it is used only where the answers are yes/no
    (``seam_pattern(..., quick=True)``).
    A 3000-tube network: 0.36 s instead of 1.2-2.1 s. The bounds are the union of the
    parts' bounds as long as GEOS keeps every input vertex (it does unless its overlay
    falls back to snapping); where they are not, the exact union is returned.
    """
    bounds = shapely.bounds(polys)
    order = np.argsort(bounds[:, 1] + bounds[:, 3], kind="stable")
    rows = polys[order]
    while len(rows) > 1:
        pairs = len(rows) // 2 * 2
        rows = np.concatenate([shapely.union(rows[0:pairs:2], rows[1:pairs:2]), rows[pairs:]])
    found = rows[0] if len(rows) else Polygon()
    if len(rows) and tuple(found.bounds) != tuple(map(float, shapely.total_bounds(polys))):
        return unary_union(polys)
    return found


def _as_area(geom) -> Polygon | MultiPolygon:
    parts = polygons_of(geom)
    return parts[0] if len(parts) == 1 else MultiPolygon(parts)


def _marks(lines: list[Seg], seam_width: float) -> list[LineString]:
    """Registration crosses outside the bottom and top seams, at both tube ends."""
    dist = MARK_ARM + seam_width + 1.0
    crosses = []
    for (a, b), outward in ((lines[0], -1.0), (lines[-1], 1.0)):
        dx, dy = b[0] - a[0], b[1] - a[1]
        norm = math.hypot(dx, dy)
        nx, ny = -dy / norm * outward, dx / norm * outward
        for px, py in (a, b):
            cx, cy = px + nx * dist, py + ny * dist
            crosses.append(LineString([(cx - MARK_ARM, cy), (cx + MARK_ARM, cy)]))
            crosses.append(LineString([(cx, cy - MARK_ARM), (cx, cy + MARK_ARM)]))
    return crosses


def _patches(design: Design, regions: list[Polygon], seam_width: float) -> list[PatchShape]:
    out = []
    for tube, region in zip(design.network.tubes, regions, strict=True):
        if tube.patch is None:
            continue
        inset = region.buffer(-(seam_width / 2 + tube.patch.margin * MM), join_style="mitre")
        if isinstance(inset, Polygon) and not inset.is_empty:
            out.append(PatchShape(tube.index, tube.patch.face, inset))
    return out


def _outline(filled, marks: list[LineString], mouth: LineString, seam_width: float):
    """Cut outline: welded shell + marks offset by CUT_MARGIN, open at the inlet mouth."""
    shape = unary_union([filled, *marks]).buffer(CUT_MARGIN + _SMOOTH).buffer(-_SMOOTH)
    (mx, y_lo), (_, y_hi) = mouth.coords
    far = 1e4  # beyond anything drawn, mm
    sense = 1.0 if mx >= filled.centroid.x else -1.0
    x0, x1 = sorted((mx, mx + sense * far))
    shape = shape.difference(box(x0, y_lo - seam_width / 2 - CUT_MARGIN, x1, y_hi + far))
    parts = polygons_of(shape)
    return max(parts, key=lambda p: p.area) if parts else Polygon()


def seam_pattern(design: Design, *, quick: bool = False) -> SeamPattern:
    """The full seam pattern of ``design``, in mm (see the module docstring).

    Args:
        design: a validated design (SI units).
        quick: the welded area (and the air and outline built from it) merged by
            :func:`_union_in_rows`: the same area and bounds, its vertices in another
            order (and the points where seams meet rounded in another order), so not
            what the SVG draws; for checks that answer yes or no (``preflight``'s
            quick pass for ``predict``).

    Returns:
        The SeamPattern: seams in order tube seams 0..n, end seams (arches or
        manifold, inlet), extra seams; welded area, air, outline, patches, marks.
    """
    return with_welds(*bare_pattern(design), quick=quick)


def bare_pattern(design: Design) -> tuple[SeamPattern, np.ndarray]:
    """The pattern but for the union of the welds, and the seams' buffers (mm).

    Seams, kinds, labels, tube regions, patches, marks and the inlet mouth as in
    :func:`seam_pattern`; ``welded`` stands in as the box of the buffers' bounds
    (the union's bounds wherever GEOS keeps every input vertex), ``air`` and
    ``outline`` are empty. For the checks that read only those (seam widths,
    crossings, spacing, patches, the bed; ``preflight``'s quick pass) before the
    union is built; :func:`with_welds` completes it.
    """
    net = design.network
    sw = net.seam_width * MM
    lines = tube_seam_lines(net)
    paths: list[Sequence[tuple[float, float]]] = list(lines)
    kinds = ["tube"] * len(lines)
    labels = [f"tube seam {k}" for k in range(len(lines))]
    for end in _end_seams(design, lines):
        paths.append(end.points)
        kinds.append(end.kind)
        labels.append(end.label)
    for i, (a, b) in enumerate(net.extra_seams):
        paths.append([(a[0] * MM, a[1] * MM), (b[0] * MM, b[1] * MM)])
        kinds.append("extra")
        labels.append(f"extra seam {i}")
    seams = _linestrings(paths)

    # LineString.buffer's own defaults (16 segments per quarter circle), one call for all
    buffers = shapely.buffer(np.asarray(seams, dtype=object), sw / 2, quad_segs=16)
    upper = next(s for s, lab in zip(seams, labels, strict=True) if lab == "inlet upper")
    lower = next(s for s, lab in zip(seams, labels, strict=True) if lab == "inlet lower")
    mouth = LineString([lower.coords[-1], upper.coords[-1]])

    corners = np.asarray(lines, dtype=float)  # (n + 1, 2 ends, 2)
    regions = list(
        shapely.polygons(
            np.stack([corners[:-1, 0], corners[:-1, 1], corners[1:, 1], corners[1:, 0]], 1)
        )
    )
    marks = _marks(lines, sw) if net.registration_marks else []
    box_of_welds = box(*shapely.total_bounds(buffers)) if len(buffers) else Polygon()
    bare = SeamPattern(
        seams=tuple(seams),
        seam_width=sw,
        welded=box_of_welds,
        outline=Polygon(),
        air=Polygon(),
        inlet_mouth=mouth,
        patches=tuple(_patches(design, regions, sw)),
        marks=tuple(marks),
        seam_kinds=tuple(kinds),
        seam_labels=tuple(labels),
        tube_regions=tuple(regions),
    )
    return bare, buffers


def with_welds(bare: SeamPattern, buffers: np.ndarray, *, quick: bool = False) -> SeamPattern:
    """:func:`bare_pattern`'s pattern with the welded area, the air and the outline.

    ``quick``: the union merged by rows, as in :func:`seam_pattern`.
    """
    sw, mouth = bare.seam_width, bare.inlet_mouth
    welded = _union_in_rows(buffers) if quick else unary_union(buffers)
    plug = mouth.buffer(sw / 2, cap_style="flat")
    closed = unary_union([welded, plug])
    filled = unary_union([Polygon(p.exterior) for p in polygons_of(closed)])
    air = _air(filled, closed)
    return dataclasses.replace(
        bare,
        welded=_as_area(welded),
        outline=_outline(filled, list(bare.marks), mouth, sw),
        air=_as_area(air),
    )


def inlet_point(pattern: SeamPattern) -> Point:
    """A point on the inlet channel's middle line, one seam width inside the mouth, mm."""
    upper = pattern.seams[pattern.seam_labels.index("inlet upper")]
    (x0, _), (x1, _) = upper.coords[0], upper.coords[-1]
    (mx, y0), (_, y1) = pattern.inlet_mouth.coords
    inward = math.copysign(min(pattern.seam_width, abs(x1 - x0) / 2), x0 - x1)
    return Point(mx + inward, (y0 + y1) / 2)

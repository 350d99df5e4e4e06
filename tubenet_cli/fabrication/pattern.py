"""SeamPattern: the geometry that is welded, cut and glued (mm, design frame).

Produced by ``tubenet_cli.fabrication.seams.seam_pattern(design)``; read by
the SVG writer, the airtightness checks and the G-code toolpath planner, so
that what is welded is exactly what was drawn.

Frame: x along the tubes, y across them, origin at the lower-left corner of
the network (before the inlet and arches), units mm, seen from the iron
(recto up).
"""

from __future__ import annotations

from dataclasses import dataclass

from shapely.geometry import LineString, MultiPolygon, Point, Polygon

from tubenet_cli.design.layout import Face, Rig

__all__ = ["PatchShape", "SeamPattern", "AUTO_MARGIN", "ZERO_MARK", "bed_origin", "zero_mark"]

AUTO_MARGIN = 10.0  # mm between the bed corner and the pattern when rig.origin is auto
ZERO_MARK = 3.0
"""Arm length of the zero mark (a cross in a circle at the design's (0, 0)), mm."""


def zero_mark(x: float = 0.0, y: float = 0.0) -> tuple[LineString, LineString, Polygon]:
    """The zero mark at (x, y), mm: two arms and a circle of radius ``ZERO_MARK / 2``.

    Drawn on the sheets (SVG layer ``zero``) and on the toolpath preview: the
    by-hand and homed zero modes start with the cold tip on its centre.
    """
    a, r = ZERO_MARK, ZERO_MARK / 2
    ring = Point(x, y).buffer(r, quad_segs=8)
    return LineString([(x - a, y), (x + a, y)]), LineString([(x, y - a), (x, y + a)]), ring


@dataclass(frozen=True)
class PatchShape:
    """Outline of one stiffening patch, to cut and glue on ``face``."""

    tube: int
    face: Face
    outline: Polygon


@dataclass(frozen=True)
class SeamPattern:
    """Everything drawn and welded for one design (all lengths mm).

    Attributes:
        seams: centre lines of every seam to weld (the iron follows them).
        seam_width: width of a seam, mm; the welded area is each centre
            line buffered by seam_width / 2 (flat caps where seams end on
            other seams, round at free ends).
        welded: union of the buffered seams (what the SVG fills).
        outline: the cut line around the part, a polygon.
        air: the air region (inside the outer seam, minus the welded area),
            which must be one connected region containing the inlet.
        inlet_mouth: where the connector goes (a short segment across the
            inlet channel at the outline).
        patches: patch outlines on each face.
        marks: registration marks (small crosses), as line strings.
        seam_kinds: one per seam: ``"tube"``, ``"arch"``, ``"inlet"``,
            ``"manifold"``, ``"end"`` or ``"extra"`` (empty if unknown).
        seam_labels: one per seam, human-readable (``"tube seam 3"``,
            ``"arch 2-4 left"``, ``"extra seam 0"``), for messages and comments.
        tube_regions: one per tube, the quadrilateral between its two seam
            centre lines and their end points (patches and checks use it).
    """

    seams: tuple[LineString, ...]
    seam_width: float
    welded: Polygon | MultiPolygon
    outline: Polygon
    air: Polygon | MultiPolygon
    inlet_mouth: LineString
    patches: tuple[PatchShape, ...]
    marks: tuple[LineString, ...]
    seam_kinds: tuple[str, ...] = ()
    seam_labels: tuple[str, ...] = ()
    tube_regions: tuple[Polygon, ...] = ()

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the outline, mm."""
        return tuple(self.outline.bounds)  # type: ignore[return-value]


def bed_origin(pattern: SeamPattern, rig: Rig) -> tuple[float, float]:
    """Where the design's (0, 0) sits on the bed, mm.

    ``rig.origin`` when the design gives it; otherwise (auto) the job's
    extent -- welds, marks, strokes with their overlaps and lead ramps, see
    :mod:`tubenet_cli.fabrication.placement` -- is placed ``AUTO_MARGIN`` mm
    from the bed's corner.
    """
    from tubenet_cli.fabrication.placement import bed_origin as place

    return place(pattern, rig)

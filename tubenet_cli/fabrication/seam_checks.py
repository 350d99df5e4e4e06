"""Checks of the seams themselves: widths, crossings, iron spacing, inlet fit, bed.

Each function takes the Design (SI) and its SeamPattern (mm) and returns
Problems; messages are in mm. ``tubenet_cli.fabrication.airtight`` runs them
all with the air-region checks. Key paths follow the design file:
``network.tubes[k]``, ``network.extra_seams[i]``, ``network.zones``,
``inlet.width``, ``rig.origin``, ``rig.bed_size``.

The pairwise checks (crossings, spacing) visit only the candidate pairs that a
spatial index (shapely ``STRtree``) returns, in O(n log n) for n seams instead of
all n^2/2 pairs; each candidate is then tested exactly as before, and the pairs
are reported in the order (i, j), i < j, of a full scan.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import LineString, Point
from shapely.ops import nearest_points

from tubenet_cli.design.errors import Problem
from tubenet_cli.design.layout import Design
from tubenet_cli.fabrication.pattern import SeamPattern
from tubenet_cli.fabrication.seams import MM, wedge_tubes

__all__ = [
    "JOIN_TOL",
    "width_problems",
    "crossing_problems",
    "spacing_problems",
    "bed_problems",
    "patch_problems",
    "seam_key",
    "candidate_pairs",
]

JOIN_TOL = 1e-6
"""Seams closer than this (mm) touch: a junction, not a spacing problem."""


def _problem(design: Design, path: str, message: str, severity: str = "error") -> Problem:
    return Problem(design.source, path, message, severity=severity)  # type: ignore[arg-type]


def _label(pattern: SeamPattern, i: int) -> str:
    return pattern.seam_labels[i] if pattern.seam_labels else f"seam {i}"


def _kind(pattern: SeamPattern, i: int) -> str:
    return pattern.seam_kinds[i] if pattern.seam_kinds else ""


def seam_key(pattern: SeamPattern, *indices: int) -> str:
    """Design key path to blame for a problem involving these seams."""
    for i in indices:
        if _kind(pattern, i) == "extra":
            return f"network.extra_seams[{_label(pattern, i).rsplit(' ', 1)[1]}]"
    tubes = sorted(i for i in indices if _kind(pattern, i) == "tube")
    if len(tubes) == 2 and tubes[1] - tubes[0] == 1:
        return f"network.tubes[{tubes[0]}]"
    if any(_kind(pattern, i) == "inlet" for i in indices):
        return "inlet"
    return "network.tubes"


def _xy(p: Point) -> str:
    return f"({p.x:.1f}, {p.y:.1f}) mm"


def width_problems(design: Design, pattern: SeamPattern) -> list[Problem]:
    """Tube and inlet channels narrower than ``network.min_channel``; wedge warnings."""
    net, sw = design.network, pattern.seam_width
    m = net.min_channel * MM
    wedges = set(wedge_tubes(net))
    seams = pattern.seams
    out = []
    for tube in net.tubes:
        k = tube.index
        if k in wedges:
            lo, hi = seams[k], seams[k + 1]
            ends = [Point(c) for c in (*lo.boundary.geoms, *hi.boundary.geoms)]
            dists = [e.distance(hi if i < 2 else lo) for i, e in enumerate(ends)]
            narrow, wide = min(dists), max(dists)
            above = net.tubes[k + 1]
            short = narrow - sw < m
            out.append(
                _problem(
                    design,
                    "network.zones",
                    (
                        f"tube {k} joins zone '{tube.zone}' (alpha {math.degrees(tube.pitch_angle):.1f}"
                        f" deg) to zone '{above.zone}' ({math.degrees(above.pitch_angle):.1f} deg) as a"
                        f" wedge {narrow:.2f} to {wide:.2f} mm wide between seam centre lines"
                        + (
                            f": its narrowest channel ({narrow - sw:.2f} mm) is below"
                            f" network.min_channel ({m:.2f} mm)"
                            if short
                            else f"; predictions assume its nominal {tube.width * MM:.2f} mm"
                        )
                    ),
                    "warning",
                )
            )
            continue
        clear = tube.width * MM - sw
        if clear < m - JOIN_TOL:
            out.append(
                _problem(
                    design,
                    f"network.tubes[{k}]",
                    (
                        f"tube {k} leaves a {clear:.2f} mm channel ({tube.width * MM:.2f} mm between"
                        f" seam centre lines minus the {sw:.2f} mm seam), narrower than"
                        f" network.min_channel ({m:.2f} mm)"
                    ),
                )
            )
    w_in = design.inlet.width * MM
    if w_in - sw < m - JOIN_TOL:
        out.append(
            _problem(
                design,
                "inlet.width",
                (
                    f"the inlet channel leaves {w_in - sw:.2f} mm ({w_in:.2f} mm minus the {sw:.2f} mm"
                    f" seam), narrower than network.min_channel ({m:.2f} mm)"
                ),
            )
        )
    if net.connection == "serpentine":
        top, below = seams[len(net.tubes)], seams[len(net.tubes) - 1]
        end = -1 if design.inlet.side == "right" else 0
        gap = top.coords[end][1] - below.coords[end][1]
        if w_in > gap + JOIN_TOL:
            out.append(
                _problem(
                    design,
                    "inlet.width",
                    (
                        f"the inlet channel ({w_in:.2f} mm) is wider than the end of the top tube"
                        f" ({gap:.2f} mm between seam centre lines): use a smaller connector, a wider"
                        f" top tube, or network.connection: manifold"
                    ),
                )
            )
    return out


def _points(geom) -> list[Point]:
    if geom.is_empty:
        return []
    if hasattr(geom, "geoms"):
        return [p for g in geom.geoms for p in _points(g)]
    return [Point(c) for c in geom.coords]


def _at_end(p: Point, *lines: LineString) -> bool:
    return any(p.distance(Point(line.coords[e])) <= JOIN_TOL for line in lines for e in (0, -1))


def candidate_pairs(seams, predicate: str, distance: float | None = None) -> list[tuple[int, int]]:
    """Index pairs (i, j), i < j, in ascending order, of seams satisfying ``predicate``.

    Args:
        seams: the seam centre lines.
        predicate: a shapely STRtree predicate (``"intersects"``, ``"dwithin"``).
        distance: the distance of ``"dwithin"``, mm.
    """
    geoms = np.asarray(seams, dtype=object)
    if geoms.size < 2:
        return []
    tree = shapely.STRtree(geoms)
    if distance is None:
        left, right = tree.query(geoms, predicate=predicate)
    else:
        left, right = tree.query(geoms, predicate=predicate, distance=distance)
    keep = left < right
    left, right = left[keep], right[keep]
    order = np.lexsort((right, left))  # rows sorted by (i, j), as np.unique(axis=0)
    left, right = left[order], right[order]
    first = np.ones(left.size, dtype=bool)  # np.unique would import numpy.ma (20-40 ms)
    first[1:] = (left[1:] != left[:-1]) | (right[1:] != right[:-1])
    return list(zip(left[first].tolist(), right[first].tolist(), strict=True))


def _reported(seams, pairs: list[tuple[int, int]]) -> list[bool]:
    """Per pair, whether :func:`crossing_problems` reports it, for all pairs at once.

    The same GEOS operations as the per-pair test (intersection, its length, the
    distance of each of its points to the four seam ends), on arrays: a 3000-tube
    network has 9000 pairs that meet at their ends and are not reported.
    """
    if not pairs:
        return []
    geoms = np.asarray(seams, dtype=object)
    left, right = (np.asarray(side) for side in zip(*pairs, strict=True))
    inters = shapely.intersection(geoms[left], geoms[right])
    overlap = shapely.length(inters) > JOIN_TOL
    # _points(inter): the coordinates of its points and lines, part by part
    coords, row = shapely.get_coordinates(inters, return_index=True)
    ends = np.stack(
        [shapely.get_point(geoms[left], 0), shapely.get_point(geoms[left], -1),
         shapely.get_point(geoms[right], 0), shapely.get_point(geoms[right], -1)], axis=1
    )  # fmt: skip
    points = shapely.points(coords)
    at_end = np.zeros(len(row), dtype=bool)
    for k in range(4):
        at_end |= shapely.distance(points, ends[row, k]) <= JOIN_TOL
    crossing = np.zeros(len(pairs), dtype=bool)
    crossing[row[~at_end]] = True
    return (overlap | crossing).tolist()


def crossing_problems(design: Design, pattern: SeamPattern) -> list[Problem]:
    """Seams whose centre lines cross or overlap (a junction at an end point is fine)."""
    out = []
    pairs = candidate_pairs(pattern.seams, "intersects")
    for (i, j), reported in zip(pairs, _reported(pattern.seams, pairs), strict=True):
        if not reported:
            continue
        a, b = pattern.seams[i], pattern.seams[j]
        inter = a.intersection(b)
        overlap = inter.length > JOIN_TOL
        crossing = [p for p in _points(inter) if not _at_end(p, a, b)]
        if overlap or crossing:
            where = crossing[0] if crossing else inter.representative_point()
            verb = "overlap" if overlap else "cross"
            out.append(
                _problem(
                    design,
                    seam_key(pattern, i, j),
                    (
                        f"seams {verb} at {_xy(where)}: {_label(pattern, i)} and {_label(pattern, j)};"
                        " the iron would weld over a finished seam (end one seam on the other instead)"
                    ),
                )
            )
    return out


def spacing_problems(design: Design, pattern: SeamPattern) -> list[Problem]:
    """Seams that do not touch but are closer than the iron tip (``rig.tip_diameter``)."""
    tip = design.rig.tip_diameter * MM
    out = []
    for i, j in candidate_pairs(pattern.seams, "dwithin", tip):
        a, b = pattern.seams[i], pattern.seams[j]
        d = a.distance(b)
        if JOIN_TOL < d < tip - JOIN_TOL:
            pa, pb = nearest_points(a, b)
            mid = Point((pa.x + pb.x) / 2, (pa.y + pb.y) / 2)
            out.append(
                _problem(
                    design,
                    seam_key(pattern, i, j),
                    (
                        f"{_label(pattern, i)} and {_label(pattern, j)} are {d:.2f} mm apart near"
                        f" {_xy(mid)}, closer than the iron tip (rig.tip_diameter {tip:.2f} mm):"
                        " join them or move them apart"
                    ),
                )
            )
    return out


def bed_problems(design: Design, pattern: SeamPattern) -> list[Problem]:
    """The whole job -- welds, marks, strokes and lead ramps -- must lie on ``rig.bed_size``.

    Delegates to :func:`tubenet_cli.fabrication.placement.bed_problems` (the
    same extent places the pattern automatically and is checked here).
    """
    from tubenet_cli.fabrication.placement import bed_problems as on_bed

    return on_bed(design, pattern)


def patch_problems(design: Design, pattern: SeamPattern) -> list[Problem]:
    """Warn about patches that the margin leaves no room for."""
    drawn = {p.tube for p in pattern.patches}
    return [
        _problem(
            design,
            f"network.tubes[{t.index}].patch",
            (
                f"the patch of tube {t.index} vanishes: its margin ({t.patch.margin * MM:.2f} mm from"
                f" the weld edge) leaves no room in the {t.width * MM:.2f} mm tube"
            ),
            "warning",
        )
        for t in design.network.tubes
        if t.patch is not None and t.index not in drawn
    ]

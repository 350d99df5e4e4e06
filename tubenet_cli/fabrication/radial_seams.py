"""The SeamPattern of a radial design: spokes, seal circles, manifold, inlet (mm).

Frame: the pattern zero (0, 0) is the centre of the circles, marked by the
zero mark of every pattern (SVG layer ``zero``); x points along the inlet, which leaves through the
outer seal in the middle of spoke 0; seen from the iron (recto up)::

        y ^        seam k at theta_k = (k - 1/2) dtheta, k = 0 .. N-1
          |     .-~~-.
          |   /  \\ | /  \\     spoke j lies between seams j and j+1
          |  |--- (+) ---|====  inlet (upper at y = +w/2, lower at -w/2)
          |   \\  / | \\  /
          |     '-..-'
          +-------------------> x

Circles are polylines whose chord error (sagitta) is at most ``CHORD`` mm;
every spoke end that meets a circle is a vertex of it, so the seams join
exactly. The centre inside the inner seal is cut away (not air). The same
pattern feeds the SVG, the airtightness checks and the toolpath.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon
from shapely.ops import unary_union

from tubenet_cli.design.radial import RadialDesign
from tubenet_cli.fabrication.pattern import PatchShape, SeamPattern
from tubenet_cli.fabrication.seams import CUT_MARGIN, MM, _air, _as_area, _outline

__all__ = ["CHORD", "radial_pattern", "ring_points", "seam_angles"]

CHORD = 0.02
"""Largest distance, mm, between a circle and its polyline (the G-code adds its 0.001 mm rounding; bound 0.05 mm)."""
TWO_PI = 2.0 * math.pi


def seam_angles(design: RadialDesign) -> list[float]:
    """Angle of every spoke seam, rad: theta_k = (k - 1/2) dtheta."""
    net = design.radial
    return [(k - 0.5) * net.dtheta for k in range(net.spokes)]


def ring_points(radius: float, start: float, stop: float, breaks: list[float]) -> np.ndarray:
    """Points on the circle of ``radius`` (mm) from angle ``start`` to ``stop`` (rad).

    Every angle of ``breaks`` inside the range is a vertex; between vertices
    the arc is divided so that the sagitta is at most :data:`CHORD`.
    """
    step = 2.0 * math.acos(max(1.0 - CHORD / radius, -1.0))
    knots = [start, *sorted(b for b in breaks if start < b < stop), stop]
    angles = [start]
    for a, b in zip(knots[:-1], knots[1:], strict=True):
        n = max(math.ceil((b - a) / step), 1)
        angles += [a + (b - a) * i / n for i in range(1, n)] + [b]
    t = np.asarray(angles)
    return np.column_stack([radius * np.cos(t), radius * np.sin(t)])


def _polar(rho: float, theta: float) -> tuple[float, float]:
    return (rho * math.cos(theta), rho * math.sin(theta))


def _sector(r0: float, r1: float, a: float, b: float) -> Polygon:
    outer = ring_points(r1, a, b, [])
    inner = ring_points(r0, a, b, [])[::-1]
    return Polygon(np.vstack([outer, inner]))


def _lines(design: RadialDesign) -> tuple[list[np.ndarray], list[str], list[str]]:
    net, rig = design.radial, design.strip
    w, ell = rig.inlet.width * MM, rig.inlet.length * MM
    r_in, r_out, r_a, r_b = (v * MM for v in (net.rho_in, net.rho_out, net.rho_a, net.rho_b))
    angles = seam_angles(design)
    short = set(net.manifold_seams())
    paths, kinds, labels = [], [], []
    for k, theta in enumerate(angles):
        start = r_a if net.hub is not None else r_in
        end = r_b if k in short else r_out
        paths.append(np.array([_polar(start, theta), _polar(end, theta)]))
        kinds.append("tube")
        labels.append(f"spoke seam {k}")
    inner_breaks = [] if net.hub is not None else angles
    inner = ring_points(r_in, angles[0], angles[0] + TWO_PI, inner_breaks)
    inner[-1] = inner[0]
    alpha = math.asin(min(0.5 * w / r_out, 1.0))
    full = [t % TWO_PI for k, t in enumerate(angles) if k not in short]
    outer = ring_points(r_out, alpha, TWO_PI - alpha, full)
    for k, theta in enumerate(angles):  # the spoke ends: exactly the circle's vertices
        if k not in short:
            paths[k][-1] = outer[np.argmin(np.hypot(*(outer - _polar(r_out, theta)).T))]
            if net.hub is None:
                paths[k][0] = inner[np.argmin(np.hypot(*(inner - _polar(r_in, theta)).T))]
        elif net.hub is None:
            paths[k][0] = inner[np.argmin(np.hypot(*(inner - _polar(r_in, theta)).T))]
    paths += [inner, outer]
    kinds += ["end", "end"]
    labels += ["inner seal circle", "outer seal circle"]
    tip = r_out + ell
    paths.append(np.array([outer[-1], (tip, outer[-1][1])]))
    paths.append(np.array([outer[0], (tip, outer[0][1])]))
    kinds += ["inlet", "inlet"]
    labels += ["inlet lower", "inlet upper"]
    return paths, kinds, labels


def _patches(design: RadialDesign, angles: list[float], sw: float) -> list[PatchShape]:
    net = design.radial
    out = []
    for j, tube in enumerate(design.strip.network.tubes):
        if tube.patch is None:
            continue
        a, b = angles[j], angles[j] + net.dtheta
        region = _sector(net.rho_a * MM, net.rho_b * MM, a, b)
        inset = region.buffer(-(sw / 2 + tube.patch.margin * MM), join_style="mitre")
        if isinstance(inset, Polygon) and not inset.is_empty:
            out.append(PatchShape(j, tube.patch.face, inset))
    return out


def radial_pattern(design: RadialDesign) -> SeamPattern:
    """The full seam pattern of a radial design, in mm (see the module docstring).

    Never raises for geometric reasons: the checks report what is wrong.
    """
    net = design.radial
    sw = net.seam_width * MM
    paths, kinds, labels = _lines(design)
    seams = [LineString(p) for p in paths]
    welded = unary_union(shapely.buffer(np.asarray(seams, dtype=object), sw / 2, quad_segs=16))
    upper, lower = seams[labels.index("inlet upper")], seams[labels.index("inlet lower")]
    mouth = LineString([lower.coords[-1], upper.coords[-1]])
    closed = unary_union([welded, mouth.buffer(sw / 2, cap_style="flat")])
    filled = unary_union([Polygon(p.exterior) for p in getattr(closed, "geoms", [closed])])
    centre = Point(0.0, 0.0).buffer(net.rho_in * MM, quad_segs=256)
    air = _air(filled, closed).difference(centre)
    outline = _outline(filled, [], mouth, sw)
    hole = net.rho_in * MM - sw / 2 - CUT_MARGIN
    if hole > CUT_MARGIN:
        outline = outline.difference(Point(0.0, 0.0).buffer(hole, quad_segs=64))
    angles = seam_angles(design)
    regions = tuple(_sector(net.rho_in * MM, net.rho_out * MM, a, a + net.dtheta) for a in angles)
    return SeamPattern(
        seams=tuple(seams),
        seam_width=sw,
        welded=_as_area(welded),
        outline=outline
        if isinstance(outline, Polygon)
        else max(outline.geoms, key=lambda g: g.area),
        air=_as_area(air),
        inlet_mouth=mouth,
        patches=tuple(_patches(design, angles, sw)),
        marks=(),  # the centre is the zero mark (svg layer ``zero``)
        seam_kinds=tuple(kinds),
        seam_labels=tuple(labels),
        tube_regions=regions,
    )

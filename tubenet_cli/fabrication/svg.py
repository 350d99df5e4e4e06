"""Write a SeamPattern as an SVG with Inkscape layers, 1 user unit = 1 mm.

The page is the cut outline's bounding box grown by ``PAGE_MARGIN`` and
rounded outwards to whole mm, plus a strip of ``TITLE_BLOCK`` mm at the
bottom for the title block; ``width``/``height`` are given in mm and the
``viewBox`` matches, so any client (Inkscape, rsvg, a plotter CAM) reads the
drawing at true scale.

SVG y points down, the design frame's y up. Coordinates are written flipped,
without a transform, so the drawing looks like the design frame (recto up,
seen from the iron)::

    u = x - x0          x = u + x0         (x0, y1): page's upper-left corner
    v = y1 - y          y = y1 - v         in the design frame, mm

Layers (``--layer`` names), each an Inkscape layer with a label:

- ``seams``: one path per seam centre line, stroked with the real seam width
  (round caps and joins: exactly the buffered ``welded`` area). A CAM tool
  that follows paths follows the centre lines the iron must trace.
- ``outline``: the cut line, a closed path (hairline).
- ``patches-recto`` / ``patches-verso``: patch outlines to cut and glue.
- ``marks``: registration crosses.
- ``zero``: the zero mark, a cross in a circle at the design's (0, 0): the
  G-code job starts with the cold tip on its centre (``docs/rig.md``).
- ``title``: a 10 mm scale bar (a print scaled to fit the page shows it: the
  bar no longer measures 10 mm) and the title block: design name, which sheet
  is recto (top, facing the iron) and verso (bottom, on the bed).

Output is deterministic (no dates, fixed number format: 6 decimals, trailing
zeros dropped), so golden files can be compared as text.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, TextIO

import numpy as np
import shapely
import svgwrite
from shapely.geometry import LineString, Polygon
from svgwrite.extensions import Inkscape

from tubenet_cli.fabrication.pattern import SeamPattern, zero_mark

__all__ = ["LAYERS", "PAGE_MARGIN", "TITLE_BLOCK", "SCALE_BAR", "page_frame", "write_svg"]

PAGE_MARGIN = 2.0
"""Free space around the cut outline, mm."""

TITLE_BLOCK = 10.0
"""Height of the strip under the drawing that holds the scale bar and the title block, mm."""

SCALE_BAR = 10.0
"""Length of the scale bar, mm."""

LAYERS: dict[str, str] = {
    "seams": "seams to weld",
    "outline": "outline to cut",
    "patches-recto": "patches recto",
    "patches-verso": "patches verso",
    "marks": "registration marks",
    "zero": "zero mark (start the iron here)",
    "title": "scale bar and title",
}
"""Layer key (``--layer`` choice) -> Inkscape label, in drawing order."""

_STYLES = {
    "outline": "fill:none;stroke:#d40000;stroke-width:0.25",
    "patches-recto": "fill:#2a7fff;fill-opacity:0.2;stroke:#0044aa;stroke-width:0.25",
    "patches-verso": (
        "fill:#00aa44;fill-opacity:0.2;stroke:#006622;stroke-width:0.25;stroke-dasharray:1.5,1"
    ),
    "marks": "fill:none;stroke:#000000;stroke-width:0.3;stroke-linecap:butt",
    "zero": "fill:none;stroke:#7f00c0;stroke-width:0.3;stroke-linecap:butt",
    "title": "fill:none;stroke:#000000;stroke-width:0.4;stroke-linecap:butt",
}


def page_frame(pattern: SeamPattern) -> tuple[float, float, float, float]:
    """(x0, y1, width, height) of the page, mm: its upper-left corner in the design frame.

    The height includes the ``TITLE_BLOCK`` strip at the bottom of the page.
    """
    boxes = [pattern.outline.bounds, pattern.welded.bounds, *(m.bounds for m in pattern.marks)]
    boxes += [g.bounds for g in zero_mark()]
    boxes = [b for b in boxes if len(b) == 4 and not any(math.isnan(v) for v in b)]
    x0 = math.floor(min(b[0] for b in boxes) - PAGE_MARGIN)
    y0 = math.floor(min(b[1] for b in boxes) - PAGE_MARGIN)
    x1 = math.ceil(max(b[2] for b in boxes) + PAGE_MARGIN)
    y1 = math.ceil(max(b[3] for b in boxes) + PAGE_MARGIN)
    return float(x0), float(y1), float(x1 - x0), float(y1 - y0 + TITLE_BLOCK)


def _num(value: float) -> str:
    text = f"{value:.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


class _Flip:
    """Design frame (mm) -> page coordinates, formatted; coordinates read as arrays.

    ``shapely.get_coordinates`` reads a geometry's x, y in one call (a 1000-tube cut
    outline has 10^5 vertices; iterating ``coords`` point by point took 0.3 s, issue 12).
    The differences are taken on the same doubles, so the text is the same.
    """

    def __init__(self, x0: float, y1: float):
        self.x0, self.y1 = x0, y1

    def _pairs(self, xy: np.ndarray) -> list[str]:
        us, vs = (xy[:, 0] - self.x0).tolist(), (self.y1 - xy[:, 1]).tolist()
        return [f"{_num(u)},{_num(v)}" for u, v in zip(us, vs, strict=True)]

    def _path(self, xy: np.ndarray) -> str:
        first, *rest = self._pairs(xy)
        return f"M {first} L {' '.join(rest)}"

    def line(self, line: LineString) -> str:
        return self._path(shapely.get_coordinates(line))

    def polygon(self, poly: Polygon) -> str:
        # each ring without its closing point, closed by "Z"
        return " ".join(
            self._path(shapely.get_coordinates(ring)[:-1]) + " Z"
            for ring in [poly.exterior, *poly.interiors]
        )


_LABEL = "inkscape:label"


def _path(dwg: Any, path_id: str, label: str, d: str, kind: str = "") -> Any:
    path = dwg.path(d=d, id=path_id, class_=kind or None)
    path[_LABEL] = label
    return path


def _layer_body(dwg: Any, key: str, pattern: SeamPattern, flip: _Flip) -> list[Any]:
    if key == "seams":
        labels = pattern.seam_labels or tuple(f"seam {i}" for i in range(len(pattern.seams)))
        kinds = pattern.seam_kinds or ("",) * len(pattern.seams)
        return [
            _path(dwg, f"seam-{i}", label, flip.line(seam), kind)
            for i, (seam, label, kind) in enumerate(zip(pattern.seams, labels, kinds, strict=True))
        ]
    if key == "outline":
        return [_path(dwg, "outline", "cut outline", flip.polygon(pattern.outline))]
    if key.startswith("patches-"):
        face = key.removeprefix("patches-")
        return [
            _path(
                dwg,
                f"patch-{p.tube}-{face}",
                f"patch tube {p.tube} {face}",
                flip.polygon(p.outline),
            )
            for p in pattern.patches
            if p.face == face
        ]
    if key == "title":
        return []  # see _title_block: it needs the page and the words
    if key == "zero":
        arm_x, arm_y, ring = zero_mark()
        d = f"{flip.line(arm_x)} {flip.line(arm_y)} {flip.polygon(ring)}"
        return [_path(dwg, "zero-mark", "zero mark: design (0, 0)", d)]
    return [
        _path(dwg, f"mark-{i}", f"mark {i // 2}", flip.line(m)) for i, m in enumerate(pattern.marks)
    ]


def _title_block(dwg: Any, height: float, title: str, notes: Sequence[str]) -> list[Any]:
    """Scale bar (a 10 mm line with end ticks, page units = mm) and the title lines.

    Page coordinates (u right, v down, mm): the block is the bottom ``TITLE_BLOCK`` mm.
    """
    top = height - TITLE_BLOCK
    u0, v_bar = PAGE_MARGIN, height - 1.5
    bar = _path(
        dwg,
        "scale-bar",
        f"scale bar {_num(SCALE_BAR)} mm",
        f"M {_num(u0)},{_num(v_bar)} L {_num(u0 + SCALE_BAR)},{_num(v_bar)} "
        f"M {_num(u0)},{_num(v_bar - 1.5)} L {_num(u0)},{_num(v_bar)} "
        f"M {_num(u0 + SCALE_BAR)},{_num(v_bar - 1.5)} L {_num(u0 + SCALE_BAR)},{_num(v_bar)}",
    )
    text_style = "fill:#000000;stroke:none;font-family:sans-serif"
    items = [bar]
    label = dwg.text(
        f"{_num(SCALE_BAR)} mm (print at 100 %)",
        insert=(_num(u0 + SCALE_BAR + 2), _num(v_bar)),
        id="scale-label",
        style=f"{text_style};font-size:2.2px",
    )
    items.append(label)
    name = dwg.text(
        title,
        insert=(_num(u0), _num(top + 3.0)),
        id="title-name",
        style=f"{text_style};font-size:3px",
    )
    items.append(name)
    if notes:
        words = dwg.text(
            " · ".join(notes),
            insert=(_num(u0), _num(top + 5.5)),
            id="title-sheets",
            style=f"{text_style};font-size:2px",
        )
        items.append(words)
    return items


def _style(key: str, pattern: SeamPattern) -> str:
    if key == "seams":
        width = _num(pattern.seam_width)
        return f"fill:none;stroke:#000000;stroke-width:{width};stroke-linecap:round;stroke-linejoin:round"
    return _STYLES[key]


_ATTRIBUTE_ORDER = (
    *("xmlns", "xmlns:inkscape", "version", "width", "height", "viewBox"),
    *("id", "inkscape:groupmode", _LABEL, "class", "style", "d"),
)
"""Attributes in reading order (page size next to its viewBox, id first); others follow."""


def _rank(attribute: str) -> tuple[int, str]:
    if attribute in _ATTRIBUTE_ORDER:
        return _ATTRIBUTE_ORDER.index(attribute), ""
    return len(_ATTRIBUTE_ORDER), attribute


class _Drawing(svgwrite.Drawing):  # type: ignore[misc]
    """A ``Drawing`` writing attributes in ``_ATTRIBUTE_ORDER``, not svgwrite's alphabetical one."""

    def get_xml(self) -> Any:
        xml = super().get_xml()
        for element in xml.iter():
            ordered = sorted(element.attrib.items(), key=lambda item: _rank(item[0]))
            element.attrib.clear()
            element.attrib.update(ordered)
        return xml


def write_svg(
    stream: TextIO,
    pattern: SeamPattern,
    layers: Sequence[str] | None = None,
    title: str = "tubenet seam pattern",
    notes: Sequence[str] = (),
) -> None:
    """Write ``pattern`` as SVG text to ``stream``.

    Args:
        stream: a text stream (``io.StringIO``, ``sys.stdout``...).
        pattern: the seam pattern, mm.
        layers: layer keys to write (see ``LAYERS``), all by default; the page
            is the same whatever the selection, so single layers overlay.
        title: the document title, also written in the title block.
        notes: more title-block words (which sheet is recto, which verso).

    Raises:
        ValueError: an unknown layer key.
    """
    keys = list(LAYERS) if layers is None else list(layers)
    unknown = [k for k in keys if k not in LAYERS]
    if unknown:
        raise ValueError(f"unknown layer {unknown[0]!r}: choose from {', '.join(LAYERS)}")
    x0, y1, width, height = page_frame(pattern)
    flip = _Flip(x0, y1)
    w, h = _num(width), _num(height)
    dwg = _Drawing(size=(f"{w}mm", f"{h}mm"), viewBox=f"0 0 {w} {h}", debug=False)
    inkscape = Inkscape(dwg)
    dwg.set_desc(
        title=title,
        desc="tubenet seam pattern; 1 user unit = 1 mm; design frame (mm, y up): "
        f"x = u {'-' if x0 < 0 else '+'} {_num(abs(x0))}, y = {_num(y1)} - v",
    )
    for key in LAYERS:
        if key not in keys:
            continue
        layer = inkscape.layer(label=LAYERS[key], id=f"layer-{key}", style=_style(key, pattern))
        body = _layer_body(dwg, key, pattern, flip)
        if key == "title":
            body = _title_block(dwg, height, title, notes)
        for path in body:
            layer.add(path)
        dwg.add(layer)
    dwg.write(stream, pretty=True)

"""A 3-D view (PNG or SVG) of the inflated surface at one pressure (matplotlib mplot3d).

Draws the meshes of :func:`tubenet_cli.network.surface.tube_meshes`, in mm, with
equal axis scales (a true shape, not stretched to the box), framed on the
shape's own extent: the box has the shape's proportions, so a long helix fills
the panel's width instead of shrinking into a cube sized by its length. A shape
that cannot be reached (tubes through each other) has a red title naming why.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tubenet_cli.io import figure_bytes
from tubenet_cli.network.surface import TubeMesh

__all__ = ["render_3d", "view_points"]

FACE_BUDGET = 12 * 96
"""Outline points over all tubes of a 3-D view: 12 tubes keep the full 96 (see view_points)."""


def view_points(tubes: int) -> int:
    """Outline points per tube for a 3-D view of ``tubes`` tubes: every point up to 12
    tubes, fewer beyond (at least 8; a tube of a 3000-tube view is under a pixel wide)."""
    from tubenet_cli.network.surface import OUTLINE_POINTS

    return max(8, min(OUTLINE_POINTS, FACE_BUDGET // max(tubes, 1)))


RASTER_FACES = 40_000
"""An SVG 3-D view of more faces (both views together) embeds its surfaces as an image."""

RASTER_DPI = 200
"""Resolution of those embedded surfaces (the SVG's own units are 72 per inch)."""

SKIP_SIZING_SURFACES = True
"""Leave the surfaces out of savefig's sizing pass (see :func:`_sizing_without`)."""


def _in_sizing_pass(renderer: Any) -> bool:
    """True inside ``savefig(bbox_inches="tight")``'s sizing draw.

    matplotlib's ``print_figure`` draws the figure once with the renderer's ``draw_*``,
    ``open_group`` and ``close_group`` replaced by instance attributes doing nothing
    (``RendererBase._draw_disabled``: each wraps the ``RendererBase`` method, so its
    ``__wrapped__`` is that method) to measure the tight box, then draws for real.
    The SVG backend's renderer is a ``MixedModeRenderer`` that hands ``_draw_disabled``
    to the renderer it wraps (``_renderer``), so that one is looked at too. Should the
    mechanism change, this answers False and the surfaces are drawn in both passes, as
    before.
    """
    from matplotlib.backend_bases import RendererBase

    for each in (renderer, getattr(renderer, "__dict__", {}).get("_renderer")):
        no_op = getattr(each, "__dict__", {}).get("open_group")
        if getattr(no_op, "__wrapped__", None) is RendererBase.open_group:
            return True
    return False


def _sizing_without(fig: Any, surfaces: list[Any]) -> None:
    """Hide ``surfaces`` while savefig sizes the figure (issue 24: 3000-tube views).

    The sizing pass draws nothing, yet each 3-D collection projects and depth-sorts its
    96 000 polygons in it. The surfaces are clipped to their axes, so the tight box
    does not depend on them (matplotlib leaves artists fully clipped to their axes out
    of it): same box, same picture, bytes compared in
    ``tests/network/test_view3d_sizing.py``.
    """
    draw = fig.draw

    def draw_sized(renderer: Any) -> Any:
        if not _in_sizing_pass(renderer):
            return draw(renderer)
        for surface in surfaces:
            surface.set_visible(False)
        try:
            return draw(renderer)
        finally:
            for surface in surfaces:
                surface.set_visible(True)

    fig.draw = draw_sized


def render_3d(
    meshes: list[TubeMesh], title: str, file_type: str, unreachable: list[str] | None = None
) -> bytes:
    """The figure as ``png`` or ``svg`` bytes; ``unreachable``: why the shape is not reached."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    fig = plt.figure(figsize=(11.0, 5.0), dpi=130)
    colours = plt.get_cmap("viridis")(np.linspace(0.15, 0.85, max(len(meshes), 1)))
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for mesh in meshes:
        lo = np.minimum(lo, mesh.vertices.min(axis=0) * 1e3)
        hi = np.maximum(hi, mesh.vertices.max(axis=0) * 1e3)
    extent = np.maximum(hi - lo, 1e-3 * float(np.max(hi - lo)))  # a flat sheet keeps a box
    polygons = np.concatenate([mesh.vertices[mesh.faces] * 1e3 for mesh in meshes])
    face_colours = np.repeat(colours[: len(meshes)], [m.faces.shape[0] for m in meshes], axis=0)
    views = (("perspective", 25, -60), ("along the tubes", 0, 0))
    # a vector drawing of more faces than RASTER_FACES is tens of MB that viewers crawl
    # through (and matplotlib writes each path in Python): its surfaces are embedded as
    # an image at RASTER_DPI; axes, ticks and titles stay vector
    rasterized = file_type == "svg" and 2 * len(polygons) > RASTER_FACES
    surfaces = []
    for k, (name, elev, azim) in enumerate(views, start=1):
        ax = fig.add_subplot(1, 2, k, projection="3d")
        # one collection for all tubes (one artist, depth-sorted together): a 3000-tube
        # network draws in seconds, not a minute
        surfaces.append(
            Poly3DCollection(
                polygons,
                facecolor=face_colours,
                edgecolor="none",
                alpha=0.9,
                linewidth=0,
                rasterized=rasterized,
            )
        )
        ax.add_collection3d(surfaces[-1])
        # framed on the shape: limits at its extent, the box in its proportions
        # (equal scales); the end view looks along X, its depth, kept short so
        # that the cross-section fills the panel
        box = extent if k == 1 else np.array([float(np.max(extent[1:])), *extent[1:]])
        for setter, a, b in zip(
            (ax.set_xlim, ax.set_ylim, ax.set_zlim), lo, lo + extent, strict=True
        ):
            setter(a, b)
        ax.set_box_aspect(tuple(box))
        ax.locator_params(nbins=4)  # short axes of a long shape keep legible ticks
        ax.set_xlabel("along the tubes (mm)" if k == 1 else "")
        if k == 2:
            ax.set_xticks([])
        ax.set_ylabel("across (mm)")
        ax.set_zlabel("towards recto (mm)")
        ax.set_title(name, fontsize=9)
        ax.view_init(elev=elev, azim=azim)
        if k == 2:
            ax.set_proj_type("ortho")
    if unreachable:
        title += (
            "\nNOT REACHABLE: "
            + "; ".join(unreachable)
            + " (the drawing passes tubes through each other)"
        )
    fig.suptitle(title, fontsize=10, color="red" if unreachable else "black")
    if SKIP_SIZING_SURFACES:
        _sizing_without(fig, surfaces)
    try:
        dpi = {"dpi": RASTER_DPI} if rasterized else {}
        return figure_bytes(fig, file_type, bbox_inches="tight", **dpi)
    finally:
        plt.close(fig)

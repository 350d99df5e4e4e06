"""The 3-D view read back from its figure: limits from the meshes, views, labels, faces.

Reference: the meshes' own extent (mm), computed here; the figure is caught as it is
closed (``pyplot.close`` wrapped), after it was saved.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.colors import to_rgba

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.surface import tube_meshes
from tubenet_cli.network.view3d import render_3d


@pytest.fixture(scope="module")
def meshes():
    tubes = make_tubes([15 * MM] * 3, patch_faces=["verso"], patch_b=10e-3)
    design = make_design(tubes=tubes, pressures=(30e3,))
    state = predict_network(design, contact=False).states[0]
    return tube_meshes(design, state, points=24)


def _drawn(meshes, monkeypatch, file_type="png"):
    caught = []
    close = plt.close

    def keep(fig=None):
        caught.append(fig)
        close(fig)

    monkeypatch.setattr(plt, "close", keep)
    data = render_3d(meshes, "a title", file_type)
    (fig,) = caught
    return data, fig


def test_both_views_are_true_to_scale_around_the_meshes(meshes, monkeypatch):
    data, fig = _drawn(meshes, monkeypatch)
    assert data.startswith(b"\x89PNG")
    points = np.vstack([m.vertices for m in meshes]) * 1e3
    lo, hi = points.min(axis=0), points.max(axis=0)
    perspective, end = fig.axes
    extent = hi - lo
    for ax, depth in ((perspective, extent[0]), (end, np.max(extent[1:]))):
        limits = [ax.get_xlim3d(), ax.get_ylim3d(), ax.get_zlim3d()]
        assert np.array(limits) == pytest.approx(np.column_stack([lo, hi]))  # framed on the shape
        box = np.array(ax.get_box_aspect())  # the shape's proportions: equal scales
        assert box / box[1] == pytest.approx(np.array([depth, *extent[1:]]) / extent[1])
        (coll,) = ax.collections  # every tube in one collection, depth-sorted together
        assert coll.get_alpha() == 0.9 and len(coll.get_edgecolor()) == 0
        faces = np.asarray(coll._faces)  # the 3-D faces mplot3d projects, tube after tube
        colours = coll._facecolor3d  # per face, in the faces' order (get_facecolor: depth-sorted)
        assert len(faces) == len(colours) == sum(m.faces.shape[0] for m in meshes)
        first = 0
        for mesh, colour in zip(meshes, plt.get_cmap("viridis")(
            np.linspace(0.15, 0.85, len(meshes))), strict=True):  # fmt: skip
            block = slice(first, first + mesh.faces.shape[0])
            first = block.stop
            for c in colours[block]:
                assert to_rgba(c)[:3] == pytest.approx(tuple(colour[:3]))
            vec = faces[block].reshape(-1, 3)
            assert vec.min(axis=0) == pytest.approx(mesh.vertices.min(axis=0) * 1e3)
            assert vec.max(axis=0) == pytest.approx(mesh.vertices.max(axis=0) * 1e3)
        assert ax.get_ylabel() == "across (mm)" and ax.get_zlabel() == "towards recto (mm)"
        assert ax.title.get_fontsize() == 9
    assert (perspective.get_title(), end.get_title()) == ("perspective", "along the tubes")
    assert (perspective.elev, perspective.azim, end.elev, end.azim) == (25, -60, 0, 0)
    assert perspective.get_xlabel() == "along the tubes (mm)" and end.get_xlabel() == ""
    assert list(end.get_xticks()) == [] and len(perspective.get_xticks()) > 0
    assert (perspective._focal_length, end._focal_length) == (1, np.inf)  # end view: ortho
    assert fig.get_suptitle() == "a title" and fig._suptitle.get_fontsize() == 10


def test_an_unreachable_shape_is_marked(meshes, monkeypatch):
    caught = []
    close = plt.close
    monkeypatch.setattr(plt, "close", lambda fig=None: (caught.append(fig), close(fig)))
    render_3d(meshes, "a title", "png", unreachable=["closes on itself"])
    (fig,) = caught
    assert "NOT REACHABLE: closes on itself" in fig.get_suptitle()
    assert to_rgba(fig._suptitle.get_color()) == to_rgba("red")


def test_svg_too(meshes, monkeypatch):
    data, _ = _drawn(meshes, monkeypatch, "svg")
    assert b"<svg" in data[:500]


def test_the_svg_is_the_same_bytes_each_time(meshes):
    """No date and no random clip-path ids (matplotlib salts them randomly by default)."""
    first = render_3d(meshes, "a title", "svg")
    assert b"<dc:date>" not in first
    assert render_3d(meshes, "a title", "svg") == first

"""The 3-D view's surfaces left out of savefig's sizing pass: the same bytes, less work.

Reference: the same figure rendered with ``SKIP_SIZING_SURFACES`` off (matplotlib's own
two full passes). The projection count shows the sizing pass really skips the surfaces.
"""

from __future__ import annotations

import io

import pytest
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from tubenet_cli.network import view3d


def _render(meshes, monkeypatch, file_type, skip, unreachable=None):
    calls = []
    project = Poly3DCollection.do_3d_projection

    def counted(self):
        calls.append(self)
        return project(self)

    monkeypatch.setattr(Poly3DCollection, "do_3d_projection", counted)
    monkeypatch.setattr(view3d, "SKIP_SIZING_SURFACES", skip)
    data = view3d.render_3d(meshes, "a title", file_type, unreachable=unreachable)
    return data, len(calls)


@pytest.mark.parametrize("file_type", ["png", "svg"])
@pytest.mark.parametrize("unreachable", [None, ["tubes 1 and 2 pass through each other"]])
def test_same_bytes_with_the_surfaces_left_out_of_the_sizing_pass(
    meshes, monkeypatch, file_type, unreachable
):
    old, old_projections = _render(meshes, monkeypatch, file_type, False, unreachable)
    new, new_projections = _render(meshes, monkeypatch, file_type, True, unreachable)
    assert new == old
    assert old_projections == 4  # two views, each projected in both passes
    assert new_projections == 2  # the real pass only


def test_the_sizing_pass_is_recognised_and_the_real_pass_is_not():
    from matplotlib.backends.backend_agg import RendererAgg

    renderer = RendererAgg(10, 10, 72)
    assert not view3d._in_sizing_pass(renderer)  # Agg binds draw_* on the instance
    with renderer._draw_disabled():
        assert view3d._in_sizing_pass(renderer)
    assert not view3d._in_sizing_pass(renderer)


def test_the_svg_sizing_pass_is_recognised_through_the_mixed_mode_renderer():
    from matplotlib.backends.backend_mixed import MixedModeRenderer
    from matplotlib.backends.backend_svg import RendererSVG
    from matplotlib.figure import Figure

    inner = RendererSVG(10, 10, io.StringIO())
    renderer = MixedModeRenderer(Figure(), 10, 10, 72, inner)
    assert not view3d._in_sizing_pass(renderer)
    with renderer._draw_disabled():
        assert view3d._in_sizing_pass(renderer)
    assert not view3d._in_sizing_pass(renderer)

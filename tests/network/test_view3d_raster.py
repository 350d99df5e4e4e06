"""A 3-D SVG of many faces embeds its surfaces as an image; axes and titles stay vector.

Reference for "vector": the same figure under the face limit, which draws one ``<path>``
per face. The embedded image is decoded and checked for its resolution (RASTER_DPI over
the SVG's 72 units an inch) and for the surfaces' colours in it.
"""

from __future__ import annotations

import base64
import io
import re

import numpy as np
import pytest
from matplotlib.image import imread

from tubenet_cli.network import view3d

IMAGE = re.compile(r'<image xlink:href="data:image/png;base64,([^"]+)"[^>]*width="([\d.]+)"')


def _faces(meshes):
    return sum(mesh.faces.shape[0] for mesh in meshes)


def test_under_the_limit_every_face_is_a_vector_path(meshes):
    assert 2 * _faces(meshes) <= view3d.RASTER_FACES
    svg = view3d.render_3d(meshes, "a title", "svg").decode()
    assert "<image" not in svg
    assert svg.count("<path") >= 2 * _faces(meshes)  # both views, one path a face


def test_over_the_limit_the_surfaces_are_one_image_a_view(meshes, monkeypatch):
    vector = view3d.render_3d(meshes, "a title", "svg").decode()
    monkeypatch.setattr(view3d, "RASTER_FACES", _faces(meshes))  # 2 x faces is over it
    svg = view3d.render_3d(meshes, "a title", "svg").decode()
    images = IMAGE.findall(svg)
    assert len(images) == 2  # one a view
    assert svg.count("<path") < vector.count("<path") - 2 * _faces(meshes) + 50
    assert "a title" in svg and "across (mm)" in svg  # text stays (matplotlib's comments)
    for data, width in images:
        pixels = imread(io.BytesIO(base64.b64decode(data)))
        assert pixels.shape[1] == pytest.approx(float(width) * view3d.RASTER_DPI / 72, abs=2)
        drawn = pixels[pixels[..., 3] > 0.5]
        assert len(drawn) > 0.05 * pixels.shape[0] * pixels.shape[1]
        # viridis between 0.15 and 0.85: green above red in every drawn face
        assert np.median(drawn[:, 1] - drawn[:, 0]) > 0.1


def test_png_is_never_rasterized_differently(meshes, monkeypatch):
    before = view3d.render_3d(meshes, "a title", "png")
    monkeypatch.setattr(view3d, "RASTER_FACES", 0)
    assert view3d.render_3d(meshes, "a title", "png") == before


def test_rasterized_surfaces_are_left_out_of_the_sizing_pass_to_the_same_bytes(meshes, monkeypatch):
    monkeypatch.setattr(view3d, "RASTER_FACES", 0)
    monkeypatch.setattr(view3d, "SKIP_SIZING_SURFACES", False)
    both_passes = view3d.render_3d(meshes, "a title", "svg")
    monkeypatch.setattr(view3d, "SKIP_SIZING_SURFACES", True)
    assert view3d.render_3d(meshes, "a title", "svg") == both_passes

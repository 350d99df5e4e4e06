"""Every export is one closed surface: the tubes joined along their seams (trimesh reads it back).

Independent checks: trimesh's own edge count (every edge in exactly two faces,
consistently wound) on the file as written, and the joined volume against the
sum of the tubes' separately closed volumes: each neck end moves a junction by
its half-height h across the seam, adding at most h times the outline's point
spacing on each side of it, per tube and seam, over the tube length.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
import trimesh

from tubenet_cli.design import load_design
from tubenet_cli.design.radial import is_radial_file
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.surface import OUTLINE_POINTS, export_bytes, placed_rings, tube_meshes
from tubenet_cli.network.watertight import _necks, network_surface

DESIGNS = [
    p
    for p in sorted((Path(__file__).resolve().parents[2] / "designs").glob("*.yaml"))
    if not is_radial_file(str(p))  # radial cones: tests/radial/test_cone.py
]


def _read(data: bytes, file_type: str) -> trimesh.Trimesh:
    mesh = trimesh.load(io.BytesIO(data), file_type=file_type, force="mesh")
    mesh.merge_vertices()
    return mesh


@pytest.mark.parametrize("end", [min, max], ids=["lowest", "highest"])
@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_every_shipped_design_exports_one_watertight_body(path, end):
    """At each design's lowest and highest pressure (the flattest and the most curled)."""
    design = load_design(path)
    state = predict_network(design, [end(design.pressures)]).states[0]
    surface = network_surface(design, state)
    separate = sum(
        trimesh.Trimesh(m.vertices, m.faces, process=False).volume
        for m in tube_meshes(design, state)
    )
    spacing = 2 * max(t.width for t in design.network.tubes) / OUTLINE_POINTS * 1.01
    necks = _necks(placed_rings(design, state), np.asarray(state.chain.vertices))
    added = sum(4 * 0.5 * np.linalg.norm(up - lo) * spacing for lo, up in necks)
    added *= design.network.length
    for file_type, scale in (("stl", 1e3), ("obj", 1e3), ("glb", 1.0)):
        mesh = _read(export_bytes(surface, file_type), file_type)
        assert mesh.is_watertight and mesh.is_winding_consistent, file_type
        assert mesh.body_count == 1, file_type  # joined, not a heap of tubes
        gap = mesh.volume / scale**3 - separate
        assert -1e-6 * separate <= gap <= added + 1e-6 * separate, file_type


def test_separate_tubes_are_not_watertight_as_a_whole():
    """The failure the necks remove: closed tubes sharing seam edges (four faces at an edge)."""
    design = load_design(next(p for p in DESIGNS if p.stem == "paper-12-tubes"))
    state = predict_network(design, [20e3]).states[0]
    parts = [trimesh.Trimesh(m.vertices, m.faces) for m in tube_meshes(design, state)]
    heap = trimesh.util.concatenate(parts)
    heap.merge_vertices()
    assert not heap.is_watertight
    assert network_surface(design, state).faces.shape[0] > 0


def test_glb_is_in_metres_stl_in_mm_with_a_node_per_tube():
    design = load_design(next(p for p in DESIGNS if p.stem == "helix"))
    state = predict_network(design, [20e3]).states[0]
    surface = network_surface(design, state)
    scene = trimesh.load(io.BytesIO(export_bytes(surface, "glb")), file_type="glb")
    assert sorted(scene.geometry) == sorted(f"tube-{t.index}" for t in design.network.tubes)
    glb = _read(export_bytes(surface, "glb"), "glb")
    stl = _read(export_bytes(surface, "stl"), "stl")
    # along the tubes: the length plus the helix stagger, in metres and in mm
    stagger = sum(t.width * np.tan(t.pitch_angle) for t in design.network.tubes[:-1])
    assert glb.extents[0] == pytest.approx(design.network.length + stagger, rel=1e-6)
    assert stl.extents == pytest.approx(glb.extents * 1e3, rel=1e-6)
    assert glb.extents.max() < 1.0  # a 0.24 m helix, not 240 m

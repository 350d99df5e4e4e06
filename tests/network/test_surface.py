"""3-D export (`predict --export`, `--plot-3d`): load back with trimesh, check size and closedness."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import trimesh
from click.testing import CliRunner

from tubenet_cli.cli import main
from tubenet_cli.design import load_design
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.surface import tube_meshes

DESIGNS = Path(__file__).resolve().parents[2] / "designs"


def _export(tmp_path, design: str, pressure: str, name: str):
    out = tmp_path / name
    result = CliRunner().invoke(
        main, ["predict", str(DESIGNS / design), "-p", pressure, "--export", str(out), "--json"]
    )
    assert result.exit_code == 0, result.output
    return out


def test_stl_is_one_closed_body_of_the_predicted_size(tmp_path):
    design = load_design(DESIGNS / "paper-12-tubes.yaml")
    state = predict_network(design, [10e3]).states[0]
    mesh = trimesh.load(_export(tmp_path, "paper-12-tubes.yaml", "10kPa", "s.stl"), force="mesh")
    assert mesh.body_count == 1 and mesh.is_watertight and mesh.is_winding_consistent
    assert mesh.volume > 0
    lo, hi = mesh.bounds
    length = design.network.length * 1e3
    assert hi[0] - lo[0] == pytest.approx(length, rel=1e-9)  # straight tubes: the tube length
    # across the tubes: the seams (chain vertices) lie on the surface, and the outline
    # bulges beyond them by at most the tube height
    seams = np.asarray(state.chain.vertices) * 1e3
    h_max = max(t.h_eff for t in state.tubes) * 1e3
    for axis, column in ((1, 0), (2, 1)):
        assert lo[axis] <= seams[:, column].min() + 1e-6
        assert hi[axis] >= seams[:, column].max() - 1e-6
        assert (hi[axis] - lo[axis]) <= np.ptp(seams[:, column]) + 2 * h_max
    # the outer junctions of the first and last tube (vertices of the meshes) are the
    # predicted end-to-end length apart
    meshes = tube_meshes(design, state)
    ring = (len(meshes[0].vertices) - 2) // 2  # points of one section outline
    quarter = ring // 4  # junctions at ring points quarter (right) and 3 quarter (left)

    def junction(k: int, index: int):  # outlines of tubes curling to verso run reversed
        return meshes[k].vertices[index if state.tubes[k].curl > 0 else ring - 1 - index, 1:]

    ends = [junction(0, 3 * quarter), junction(-1, quarter)]
    for k in range(len(meshes) - 1):  # neighbours share their seam (to 10 nm: table vs direct)
        assert junction(k, quarter) == pytest.approx(junction(k + 1, 3 * quarter), abs=1e-8)
    span = np.linalg.norm(ends[1] - ends[0])
    assert span == pytest.approx(state.chain.end_to_end, rel=1e-6)  # table vs direct profile


def test_sections_keep_the_sheet_length_and_obey_the_isoperimetric_bound():
    design = load_design(DESIGNS / "paper-12-tubes.yaml")
    state = predict_network(design, [30e3]).states[0]
    width = design.network.tubes[0].width
    for m in tube_meshes(design, state)[:2]:
        mesh = trimesh.Trimesh(m.vertices, m.faces, process=False)
        cut = mesh.section(plane_origin=[design.network.length / 2, 0, 0], plane_normal=[1, 0, 0])
        # two inextensible sheets of width W: perimeter 2 W (polygon of 96 points)
        assert cut.length == pytest.approx(2 * width, rel=2e-3)
        area = mesh.volume / design.network.length
        assert 0 < area <= width**2 / math.pi  # at most the circle of perimeter 2 W


def test_pitched_zone_staggers_the_tubes_into_a_helix(tmp_path):
    design = load_design(DESIGNS / "helix.yaml")
    tubes = design.network.tubes
    mesh = trimesh.load(_export(tmp_path, "helix.yaml", "20kPa", "h.obj"), force="mesh")
    lo, hi = mesh.bounds
    stagger = sum(t.width * math.tan(t.pitch_angle) for t in tubes[:-1])
    assert hi[0] - lo[0] == pytest.approx((design.network.length + stagger) * 1e3, rel=1e-6)
    scene = trimesh.load(_export(tmp_path, "helix.yaml", "20kPa", "h.glb"))
    starts = sorted(g.bounds[0][0] * 1e3 for g in scene.geometry.values())  # glb: metres
    steps = np.diff(starts)
    assert steps == pytest.approx(tubes[0].width * math.tan(tubes[0].pitch_angle) * 1e3, rel=1e-6)


def test_glb_has_a_named_node_per_tube_and_closes_as_a_whole(tmp_path):
    scene = trimesh.load(_export(tmp_path, "muscle-finger-gripper.yaml", "40kPa", "m.glb"))
    design = load_design(DESIGNS / "muscle-finger-gripper.yaml")
    assert len(scene.geometry) == len(design.network.tubes)
    assert "tube-0" in scene.geometry
    whole = trimesh.util.concatenate(list(scene.geometry.values()))
    whole.merge_vertices()
    assert whole.is_watertight and whole.body_count == 1


def test_export_refuses_formats_and_pressure_lists_without_writing(tmp_path):
    runner = CliRunner()
    ply = tmp_path / "s.ply"
    result = runner.invoke(main, ["predict", str(DESIGNS / "helix.yaml"), "--export", str(ply)])
    assert result.exit_code == 2 and ".glb, .stl or .obj" in result.output
    stl = tmp_path / "s.stl"
    args = ["predict", str(DESIGNS / "helix.yaml"), "-p", "10kPa", "-p", "20kPa"]
    result = runner.invoke(main, [*args, "--export", str(stl)])
    assert result.exit_code == 2 and "exactly one --pressure" in result.output
    assert not ply.exists() and not stl.exists()


def test_plot_3d_png(tmp_path):
    out = tmp_path / "v.png"
    args = ["predict", str(DESIGNS / "grab-release.yaml"), "-p", "40kPa", "--plot-3d", str(out)]
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    data = out.read_bytes()
    assert data.startswith(b"\x89PNG") and len(data) > 20_000

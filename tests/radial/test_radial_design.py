"""The radial design file: shipped designs load; every rule refuses with file:line key."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from tubenet_cli.design.errors import DesignError
from tubenet_cli.design.loader import load_design
from tubenet_cli.design.radial import is_radial_file, load_radial

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ("radial-cone", "radial-cone-alternating")


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_radial_designs_load_without_errors(name):
    design, warnings = load_radial(str(ROOT / "designs" / f"{name}.yaml"))
    assert [w for w in warnings if w.severity == "error"] == []
    net = design.radial
    assert net.spokes == 96 and math.isclose(net.dtheta, 2 * math.pi / 96)
    assert len(design.strip.network.tubes) == 96
    assert net.rho_in == pytest.approx(0.042) and net.rho_out == pytest.approx(0.160)


def test_alternating_design_alternates_every_two_spokes():
    design, _ = load_radial(str(ROOT / "designs" / "radial-cone-alternating.yaml"))
    faces = [t.stiff_face for t in design.strip.network.tubes]
    assert faces[:8] == ["recto", "recto", "verso", "verso"] * 2
    assert design.radial.period == 4


def test_diameters_and_spoke_angle_are_equivalent(write_radial):
    a, _ = load_radial(write_radial("a.yaml"))
    b, _ = load_radial(
        write_radial(
            "b.yaml",
            inner_radius=None,
            outer_radius=None,
            spokes=None,
            inner_diameter='"84 mm"',
            outer_diameter='"320 mm"',
            spoke_angle='"3.75 deg"',
        )
    )
    assert a.radial == b.radial


def _error(path: str) -> str:
    with pytest.raises(DesignError) as caught:
        load_radial(path)
    errors = [p for p in caught.value.problems if p.severity == "error"]
    assert errors, caught.value.problems
    first = errors[0]
    assert first.line is not None, first
    return str(first)


def _line_of(path: str, key: str) -> int:
    lines = Path(path).read_text().splitlines()
    return next(i for i, line in enumerate(lines, 1) if line.strip().startswith(f"{key}:"))


def test_spokes_narrower_than_the_tip_at_the_inner_radius(write_radial):
    path = write_radial(spokes="150")  # 42 mm x 2.4 deg = 1.76 mm - 1 mm seam = 0.76 mm
    text = _error(path)
    assert f":{_line_of(path, 'spokes')}:" in text and "network.spokes:" in text
    assert "0.76 mm channel" in text and "iron tip" in text


def test_overlapping_spokes(write_radial):
    path = write_radial(spoke_angle='"4 deg"')  # 96 x 4 deg = 384 deg
    text = _error(path)
    assert f":{_line_of(path, 'spoke_angle')}:" in text
    assert "network.spoke_angle: the spokes overlap: 96 x 4 deg = 384 deg" in text


def test_spoke_seams_overlapping_at_the_inner_end(write_radial):
    text = _error(write_radial(spokes="300"))  # 42 mm x 1.2 deg = 0.88 mm < 1 mm seam
    assert "seams overlap at their inner end" in text


def test_missing_manifold(write_radial):
    path = write_radial(manifold=None)
    text = _error(path)
    assert "network: nothing feeds the spokes" in text
    assert f":{_line_of(path, 'layout') - 1}:" in text or ":5:" in text


def test_manifold_that_does_not_reach_every_spoke(write_radial):
    path = write_radial(manifold='{width: "4 mm", span: "90 deg"}')
    text = _error(path)
    assert "network.manifold.span: the manifold (90 deg) does not reach spokes" in text
    assert f":{_line_of(path, 'manifold')}:" in text


def test_a_hub_feeds_what_a_partial_manifold_does_not(write_radial):
    design, _ = load_radial(write_radial(manifold='{width: "4 mm", span: "90 deg"}', hub='"3 mm"'))
    assert design.radial.hub == pytest.approx(3e-3)
    assert 0 < len(design.radial.manifold_seams()) < 96


def test_hub_smaller_than_the_tip(write_radial):
    path = write_radial(hub='"1 mm"')
    text = _error(path)
    assert "network.hub: the hub ring (1.00 mm clear) is narrower than the iron tip" in text
    assert f":{_line_of(path, 'hub')}:" in text


def test_non_alternating_stiffening_is_refused_with_the_reason(write_radial):
    extra = "patches: {pet: {material: pet-100}}\n"
    path = write_radial(extra=extra, stiffening="{patch: pet, faces: recto}")
    text = _error(path)
    assert "network.stiffening.faces" in text and "does not alternate" in text
    assert "not a cone" in text


def test_alternation_must_close_around_the_circle(write_radial):
    extra = "patches: {pet: {material: pet-100}}\n"
    path = write_radial(extra=extra, stiffening="{patch: pet, faces: {alternate: 5}}")
    assert "does not close around 96 spokes" in _error(path)


def test_different_sheets_are_not_a_cone(tmp_path, write_radial):
    path = write_radial()
    text = Path(path).read_text().replace("verso: tpu-nylon-90", "verso: tpu-nylon-160")
    Path(path).write_text(text)
    message = _error(path)
    assert "sheets: the sheets differ" in message and "not a cone" in message


def test_concentric_rings_are_not_modelled(write_radial):
    assert "concentric rings are not modelled" in _error(write_radial(rings="3"))


def test_radius_and_diameter_together_are_refused(write_radial):
    text = _error(write_radial(inner_diameter='"80 mm"'))
    assert "give one of `inner_radius` or `inner_diameter`" in text


def test_unknown_radial_key_lists_the_valid_ones(write_radial):
    text = _error(write_radial(spoke_count="12"))
    assert "network.spoke_count: unknown key" in text and "spokes" in text


def test_strip_commands_refuse_a_radial_file_with_a_located_message():
    path = ROOT / "designs" / "radial-cone.yaml"
    assert is_radial_file(str(path))
    with pytest.raises(DesignError) as caught:
        load_design(path)
    (problem,) = caught.value.problems
    assert problem.path == "network.layout" and problem.line is not None
    assert re.search(r"strip layouts only", problem.message)

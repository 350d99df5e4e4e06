"""The cone model (issue 26): limits, conservation, closed forms, mesh fit.

Each check is independent of how ``predict_cone`` computes lambda: a direct
table query of the cross-section, the closed-form shrink ratio of an
alternating chain (PHYSICS-NOTES: L/L0 = (W_eff/(nW)) sin(n phi)/sin(phi)),
the meridian's length measured on the returned polyline, and a cone fitted
to the exported mesh's vertices.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
import trimesh

from tubenet_cli.design.radial import load_radial
from tubenet_cli.network.cone import cone_state, meridian, predict_cone
from tubenet_cli.network.cone_mesh import cone_export, cone_mesh
from tubenet_cli.physics import cross_section

ROOT = Path(__file__).resolve().parents[2]
LIMIT_DEG = math.degrees(2 * math.asin(2 / math.pi))  # 79.08 deg


def fit_apex_deg(vertices: np.ndarray) -> float:
    """Apex angle of the cone fitted to ``vertices`` (orthogonal regression in (r, z)), deg.

    Independent of the model: only the mesh's points are used; the fitted
    generator is the principal axis of the points (r, z), r = sqrt(x^2 + y^2).
    """
    rz = np.column_stack([np.hypot(vertices[:, 0], vertices[:, 1]), vertices[:, 2]])
    _, _, vt = np.linalg.svd(rz - rz.mean(axis=0), full_matrices=False)
    dr, dz = vt[0]
    return float(np.degrees(2.0 * np.arctan2(abs(dr), abs(dz))))


def _shipped(name: str):
    return load_radial(str(ROOT / "designs" / f"{name}.yaml"))[0]


@pytest.fixture(scope="module")
def symmetric():
    design = _shipped("radial-cone")
    return design, predict_cone(design)


@pytest.fixture(scope="module")
def alternating():
    design = _shipped("radial-cone-alternating")
    return design, predict_cone(design, contact_model="reduced")


def test_limit_value():
    assert LIMIT_DEG == pytest.approx(79.0804, abs=1e-4)


@pytest.mark.parametrize("which", ["symmetric", "alternating"])
def test_meridian_keeps_its_length(which, request):
    design, prediction = request.getfixturevalue(which)
    length = design.radial.rho_out - design.radial.rho_in
    for state in prediction.states:
        measured = np.sum(np.hypot(np.diff(state.radius), np.diff(state.z)))
        assert abs(measured - length) <= 1e-9 * length
        assert not state.steep


def test_symmetric_lambda_is_w_eff_over_w_from_the_table(symmetric):
    design, prediction = symmetric
    net = design.radial
    for state in prediction.states:
        for rho, lam, touch in zip(state.rho, state.lam, state.in_contact, strict=True):
            width = net.width(min(max(rho, net.rho_a), net.rho_b))
            p_star = state.pressure * width**3 / design.strip.network.tubes[0].b_plus
            if not touch:
                assert lam == pytest.approx(cross_section(p_star, 1.0).w_eff, rel=1e-6)


def test_alternating_lambda_is_the_closed_form_shrink_ratio(alternating):
    design, prediction = alternating
    net = design.radial
    n = net.period // 2
    tube = design.strip.network.tubes[0]
    assert tube.ratio > 1.5
    checked = 0
    for state in prediction.states:
        for rho, lam, touch in zip(state.rho, state.lam, state.in_contact, strict=True):
            width = net.width(min(max(rho, net.rho_a), net.rho_b))
            sec = cross_section(state.pressure * width**3 / tube.b_plus, tube.ratio)
            if touch or sec.phi < 1e-6:
                continue
            closed = sec.w_eff / n * math.sin(n * sec.phi) / math.sin(sec.phi)
            assert lam == pytest.approx(closed, rel=1e-6)
            checked += 1
    assert checked > 20


def test_alternating_stiffening_gives_a_smaller_apex(symmetric, alternating):
    sym, alt = symmetric[1], alternating[1]
    for s, a in zip(sym.states[1:], alt.states[1:], strict=True):  # 50 and 100 kPa
        assert a.apex_deg < s.apex_deg - 2.0
        assert a.lam.min() < s.lam.min()


def test_lambda_one_is_a_flat_disc():
    rho = np.linspace(0.04, 0.16, 25)
    radius, z, steep = meridian(rho, np.ones_like(rho))
    assert np.array_equal(radius, rho) and np.all(z == 0.0) and not steep
    state = cone_state(1.0, rho, (np.ones_like(rho), rho * 0, rho * 0, rho * 0))
    assert state.apex_deg == 180.0 and state.height == 0.0 and state.uniform


def test_low_pressure_tends_to_the_flat_disc():
    design = _shipped("radial-cone")
    states = predict_cone(design, [100.0, 2e3, 20e3]).states
    assert states[0].apex_deg > 179.0 and states[0].height < 1e-3
    apexes = [s.apex_deg for s in states]
    heights = [s.height for s in states]
    assert apexes == sorted(apexes, reverse=True) and heights == sorted(heights)


@pytest.mark.parametrize("lam", [0.3, 2 / math.pi, 0.9])
def test_uniform_lambda_is_a_cone_of_apex_two_arcsin_lambda(lam):
    rho = np.linspace(0.03, 0.15, 33)
    state = cone_state(1e4, rho, (np.full(33, lam), rho * 0, np.full(33, 4e-3), rho * 0))
    expected = math.degrees(2 * math.asin(lam))
    assert state.uniform and state.apex_deg == pytest.approx(expected, abs=1e-9)
    half = math.asin(lam)  # closed form: z = (rho_out - rho) cos(half), R = lam rho
    assert np.allclose(state.z, (rho[-1] - rho) * math.cos(half), atol=1e-12)
    assert state.height == pytest.approx(0.12 * math.cos(half))
    mesh = cone_mesh(state)
    assert abs(fit_apex_deg(mesh.vertices) - expected) < 0.5


def test_high_p_star_tends_to_two_arcsin_two_over_pi(write_radial):
    """Symmetric sheets, rod contact model (no contact found between the spokes)."""
    design, _ = load_radial(
        write_radial(
            inner_radius='"100 mm"',
            outer_radius='"110 mm"',
            spokes="12",
            manifold='{width: "3 mm"}',
        )
    )
    states = predict_cone(design, [1e3, 3e4, 3e5]).states
    local = [math.degrees(2 * math.asin(float(s.lam.max()))) for s in states]
    assert local == sorted(local, reverse=True) and local[-1] > LIMIT_DEG
    last = states[-1]
    assert last.p_star.min() > 5e5 and not last.in_contact.any()
    assert last.uniform and LIMIT_DEG < last.apex_deg < LIMIT_DEG + 1.0
    assert abs(float(last.lam.mean()) - 2 / math.pi) < 0.006


def test_exported_mesh_is_watertight_and_fits_its_cone(symmetric, tmp_path):
    state = symmetric[1].states[-1]
    mesh = cone_mesh(state)
    solid = trimesh.Trimesh(mesh.vertices, mesh.faces, process=True)
    assert solid.is_watertight and solid.is_winding_consistent and solid.volume > 0
    stl = trimesh.load(trimesh.util.wrap_as_stream(cone_export(mesh, "stl")), file_type="stl")
    r_max = np.hypot(stl.vertices[:, 0], stl.vertices[:, 1]).max()  # mm
    assert state.base_radius * 1e3 < r_max < state.base_radius * 1e3 + state.h_eff.max() * 1e3


@pytest.mark.parametrize("name", ["radial-cone", "radial-cone-alternating"])
def test_the_design_comments_quote_the_model(name):
    """The shipped files' comments give the model's figures at 100 kPa: they must stay true."""
    text = (ROOT / "designs" / f"{name}.yaml").read_text()
    flat = " ".join(line.lstrip("# ") for line in text.splitlines() if line.startswith("#"))
    found = re.search(
        r"at 100 kPa an apex angle of ([\d.]+) deg .*? height ([\d.]+) mm,\s+base radius ([\d.]+) mm",
        flat,
    )
    assert found, flat
    state = predict_cone(_shipped(name), [100e3]).states[0]
    apex, height, base = map(float, found.groups())
    assert state.apex_deg == pytest.approx(apex, abs=0.05)
    assert state.height * 1e3 == pytest.approx(height, abs=0.05)
    assert state.base_radius * 1e3 == pytest.approx(base, abs=0.05)


def test_contact_between_spokes_is_found_outwards(write_radial):
    """Stiff patches alternating every 3 spokes: neighbours of a block touch, wide spokes first.

    Below contact the two post-contact models give the same lambda; no post-contact number
    is pinned (the contact model is being revised).
    """
    extra = "patches: {pet: {material: pet-250}}\n"
    path = write_radial(
        extra=extra,
        spokes="24",
        inner_radius='"60 mm"',
        outer_radius='"120 mm"',
        stiffening="{patch: pet, faces: {alternate: 3}}",
    )
    design, _ = load_radial(path)
    rod = predict_cone(design, [5e3, 80e3]).states
    reduced = predict_cone(design, [5e3, 80e3], contact_model="reduced").states
    assert not rod[0].in_contact.any()
    touching = rod[1].in_contact
    assert touching.any() and touching[-1] and not touching[0]
    assert np.array_equal(touching, np.sort(touching))  # one outer band: P* grows with rho
    assert np.array_equal(rod[0].lam, reduced[0].lam)
    assert np.array_equal(rod[1].lam[~touching], reduced[1].lam[~touching])
    assert rod[1].folds_back  # lambda falls faster than 1/rho here: reported, not hidden


def test_spokes_are_bare_where_the_drawn_patches_do_not_reach(write_radial):
    """Patches inset by their margin vanish near the inner seal: the model and the SVG agree."""
    from tubenet_cli.fabrication.radial_seams import radial_pattern
    from tubenet_cli.network.cone import patched

    path = write_radial(
        extra="patches: {pet: {material: pet-100}}\n",  # margin 1.5 mm
        stiffening="{patch: pet, faces: {alternate: 2}}",
    )
    design, _ = load_radial(path)
    net = design.radial
    start = (2 * 1.5e-3 + net.seam_width) / net.dtheta  # W(rho) = 2 margin
    assert net.rho_a < start < net.rho_b
    drawn = min(
        np.hypot(*np.asarray(p.outline.exterior.coords).T).min()
        for p in radial_pattern(design).patches
    )
    assert drawn * 1e-3 == pytest.approx(start, abs=0.5e-3)
    state = predict_cone(design, [50e3]).states[0]
    bare = [
        k for k, rho in enumerate(state.rho) if not patched(design, net.width(max(rho, net.rho_a)))
    ]
    assert bare and len(bare) < len(state.rho) - 5
    for k in bare:
        width = net.width(max(state.rho[k], net.rho_a))
        sec = cross_section(50e3 * width**3 / design.strip.recto.bending_stiffness, 1.0)
        assert state.lam[k] == pytest.approx(sec.w_eff, rel=1e-6)
    assert state.steep or state.folds_back  # the step in lambda at the patch ends is flagged

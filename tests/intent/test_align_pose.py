"""The pose an alignment reports, and each target's figures from their definitions (evaluate)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.intent.helpers import design_text
from tubenet_cli.design.loader import load_design_text
from tubenet_cli.intent.align import align_profile, moved, point_polyline_distances, pose_jacobian
from tubenet_cli.intent.evaluate import UNREACHED, evaluate_targets


def _rotation(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def test_the_reported_pose_is_the_inverse_of_the_known_motion():
    """Points moved by R(t) p + c are brought back by R(-t) q - R(-t) c (closed form)."""
    line = np.array([[0.0, 0.0], [0.03, 0.0], [0.045, 0.012], [0.05, 0.03]])
    theta, shift = 0.9, np.array([0.21, -0.07])
    copy = line @ _rotation(theta).T + shift
    fit = align_profile(copy, line)
    assert fit.theta == pytest.approx(-theta, abs=1e-9)
    assert fit.shift == pytest.approx(-_rotation(-theta) @ shift, abs=1e-10)
    assert moved(copy, np.array([fit.theta, *fit.shift])) == pytest.approx(line, abs=1e-10)


def test_pose_jacobian_is_finite_on_the_line_and_matches_differences_off_it():
    line = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
    on = np.array([[0.5, 0.0], [1.0, 0.25]])  # exactly on the polyline: d = 0
    jac = pose_jacobian(on, line, np.zeros(3))
    assert np.all(np.isfinite(jac)) and np.all(jac == 0.0)
    off = np.array([[0.4, 0.3], [1.3, 0.6], [0.2, -0.5]])
    x = np.array([0.1, 0.02, -0.03])
    h = 1e-7
    fd = np.column_stack(
        [
            (
                point_polyline_distances(moved(off, x + h * e), line)
                - point_polyline_distances(moved(off, x - h * e), line)
            )
            / (2 * h)
            for e in np.eye(3)
        ]
    )  # distances: closed form in test_align.py
    assert pose_jacobian(off, line, x) == pytest.approx(fd, abs=1e-7)


def test_a_load_target_on_a_network_that_cannot_be_loaded_is_unreached():
    """One tube has no seam to bend (LoadError): the miss is UNREACHED, never a crash."""
    target = '  - {pressure: "20 kPa", load: {case: pull, force: "1 N", span: "5 mm"}, tolerance: "2 %"}\n'
    design, _ = load_design_text(design_text(count=1, targets=target))
    (result,) = evaluate_targets(design)
    assert result.achieved is None and result.miss == UNREACHED and result.margin == -math.inf
    assert not result.ok


def test_a_radius_target_on_a_flat_network_is_unreached():
    """Identical sheets without a patch stay flat: no radius exists (1 / 0)."""
    text = design_text(targets='  - {pressure: "20 kPa", radius: "30 mm", tolerance: "1 %"}\n')
    design, _ = load_design_text(text.replace("  stiffening: {patch: pet, faces: recto}\n", ""))
    (result,) = evaluate_targets(design)
    assert result.achieved is None and result.curvature == 0.0
    assert (result.miss, result.margin, result.residuals) == (UNREACHED, -math.inf, (UNREACHED,))


def test_profile_miss_margin_and_residuals_follow_from_the_distances():
    """m = RMS / tol, margin = tol - RMS, residuals d_j / (tol sqrt(n)) (module docstring)."""
    points = ", ".join(f"[{x}, 0]" for x in (0.0, 10.0, 20.0, 30.0, 40.0))  # a straight line
    target = f'  - {{pressure: "20 kPa", profile: {{points: [{points}]}}, tolerance: "1 mm"}}\n'
    design, _ = load_design_text(design_text(targets=target))
    (r,) = evaluate_targets(design)
    assert r.achieved > 1e-4  # the predicted chain curls: a line does not fit
    assert r.miss == pytest.approx(r.achieved / 1e-3, rel=1e-12)
    assert r.margin == pytest.approx(1e-3 - r.achieved, rel=1e-12)
    assert sum(x * x for x in r.residuals) == pytest.approx(r.miss**2, rel=1e-12)
    assert r.max_distance >= r.achieved


HELIX = '  - {pressure: "20 kPa", helix: {radius: "30 mm", pitch: "100 mm"}, tolerance: "5 %"}\n'


def test_helix_residuals_are_the_signed_errors_over_their_tolerances():
    design, _ = load_design_text(design_text(alpha='"25 deg"', targets=HELIX))
    (r,) = evaluate_targets(design)
    radius, pitch = r.achieved
    assert r.residuals == pytest.approx(((radius - 0.03) / 0.0015, (pitch - 0.1) / 0.005))


def test_a_helix_target_on_a_flat_network_is_unreached():
    text = design_text(alpha='"25 deg"', targets=HELIX)
    design, _ = load_design_text(text.replace("  stiffening: {patch: pet, faces: recto}\n", ""))
    (r,) = evaluate_targets(design)
    assert (r.achieved, r.miss, r.margin) == (None, UNREACHED, -math.inf)
    assert r.residuals == (UNREACHED, UNREACHED) and not r.ok


def test_the_contact_free_inner_loop_predicts_without_contact():
    """contact=False (the optimiser's inner loop): no seam touches even past the onset."""
    target = '  - {pressure: "2400 kPa", radius: "3 mm", tolerance: "5 %"}\n'
    design, _ = load_design_text(design_text(targets=target))
    (free,) = evaluate_targets(design, contact=False)
    (touching,) = evaluate_targets(design)
    assert free.in_contact == 0 and touching.in_contact > 0
    assert free.achieved != touching.achieved


def test_first_contact_is_searched_past_the_other_targets_pressures():
    """A first_contact target next to a 20 kPa target: the onset (about 820 kPa here) is still
    found, at the identical-neighbour onset P* B+ / W^3 (closed form of ``test_targets``)."""
    from tubenet_cli.physics import contact_onset

    targets = (
        '  - {pressure: "20 kPa", radius: "30 mm", tolerance: "50 %"}\n'
        '  - {first_contact: "100 kPa", tolerance: "50 %"}\n'
    )
    design, _ = load_design_text(design_text(targets=targets))
    tube = design.network.tubes[0]
    onset = contact_onset(tube.ratio, design.network.seam_width / tube.width)
    expected = onset.p_star * tube.b_plus / tube.width**3
    assert expected > 40e3  # above the other target's pressure
    _, first = evaluate_targets(design)
    assert first.achieved == pytest.approx(expected, rel=1e-9)

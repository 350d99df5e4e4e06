"""The rigid alignment of a wanted profile, checked against closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tubenet_cli.intent.align import align_profile, kabsch, point_polyline_distances


def _rotation(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def _j_polyline():
    shank = [(x, 0.0) for x in np.linspace(0.0, 0.03, 7)]
    hook = [
        (0.03 + 0.015 * math.cos(a), 0.015 + 0.015 * math.sin(a))
        for a in np.linspace(-math.pi / 2, math.radians(100), 12)
    ]
    return np.array(shank + hook[1:])


@pytest.mark.parametrize("theta", [0.0, 0.7, -2.5, math.pi])
def test_a_rotated_and_translated_copy_aligns_to_zero(theta):
    line = _j_polyline()
    copy = line[2:-2] @ _rotation(theta).T + np.array([0.3, -0.12])
    fit = align_profile(copy, line)
    assert fit.rms < 1e-9 and fit.max < 1e-9
    # the alignment found is the inverse motion: R(fit) R(theta) = I (mod 2 pi)
    assert math.remainder(fit.theta + theta, 2 * math.pi) == pytest.approx(0.0, abs=1e-7)


def test_a_reversed_copy_aligns_too():
    line = _j_polyline()
    fit = align_profile(line[::-1] @ _rotation(1.0).T + 0.05, line)
    assert fit.rms < 1e-9


def test_point_to_polyline_distance_closed_form():
    line = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    points = np.array([[5.0, 3.0], [-4.0, 3.0], [13.0, 5.0], [12.0, 12.0], [7.0, 2.0]])
    expected = [3.0, 5.0, 3.0, math.hypot(2.0, 2.0), 2.0]
    assert point_polyline_distances(points, line) == pytest.approx(expected, abs=1e-12)


def test_a_concentric_circle_is_at_the_known_distance():
    # wanted: a full circle of radius R + d, offset; predicted: the circle of radius R.
    # No rigid motion brings the points closer than d (by symmetry), so RMS = max = d.
    radius, offset = 0.05, 0.004
    angles = np.linspace(0.0, 2 * math.pi, 4001)
    circle = radius * np.column_stack([np.cos(angles), np.sin(angles)])
    phi = np.linspace(0.0, 2 * math.pi, 25)[:-1] + 0.1
    wanted = (radius + offset) * np.column_stack([np.cos(phi), np.sin(phi)]) + [0.02, -0.01]
    fit = align_profile(wanted, circle)
    sagitta = radius * (1 - math.cos(math.pi / 4000))  # the polygon's own chord error
    assert fit.rms == pytest.approx(offset, abs=2 * sagitta + 1e-9)
    assert fit.max == pytest.approx(offset, abs=2 * sagitta + 1e-6)


def test_kabsch_recovers_a_known_motion():
    rng = np.random.default_rng(3)
    source = rng.normal(size=(8, 2))
    target = source @ _rotation(0.4).T + [1.0, 2.0]
    theta, shift = kabsch(source, target)
    assert theta == pytest.approx(0.4) and shift == pytest.approx([1.0, 2.0])


def _random_case(rng):
    """A wiggly polyline (10 mm chords) and noisy, moved samples of it."""
    turns = np.cumsum(rng.normal(0.2, 0.3, size=rng.integers(5, 40)))
    line = 0.01 * np.column_stack([np.cumsum(np.cos(turns)), np.cumsum(np.sin(turns))])
    picked = np.sort(rng.choice(len(line), size=min(rng.integers(4, 30), len(line)), replace=False))
    theta = rng.normal(0.0, 0.3)
    points = (line[picked] + rng.normal(0.0, 0.002, size=(len(picked), 2))) @ _rotation(
        theta
    ).T + rng.normal(0.0, 0.01, 2)
    start = np.array([-theta, *rng.normal(0.0, 0.005, 2)])
    scale = float(np.ptp(line, axis=0).max())
    return points, line, start, np.array([1.0, scale, scale])


def test_refine_pose_ends_at_a_minimum_scipy_cannot_improve():
    # the independent method: scipy's MINPACK Levenberg-Marquardt, started from our
    # answer, finds no lower cost (a first-order minimum of the kinked distance sum)
    from scipy.optimize import least_squares

    from tubenet_cli.intent.align import moved, pose_jacobian, refine_pose

    rng = np.random.default_rng(1)
    for _ in range(60):
        points, line, start, x_scale = _random_case(rng)
        x, cost = refine_pose(points, line, start, x_scale)
        start_cost = float(np.sum(point_polyline_distances(moved(points, start), line) ** 2))
        assert cost <= start_cost
        assert cost == pytest.approx(
            float(np.sum(point_polyline_distances(moved(points, x), line) ** 2)), rel=1e-15
        )
        polish = least_squares(
            lambda v, p=points, q=line: point_polyline_distances(moved(p, v), q),
            x,
            jac=lambda v, p=points, q=line: pose_jacobian(p, q, v),
            x_scale=x_scale,
            method="lm",
            xtol=1e-12,
            ftol=1e-12,
        )
        assert float(np.sum(polish.fun**2)) >= cost * (1.0 - 1e-12)

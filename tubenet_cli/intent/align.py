"""A wanted profile against a predicted centre line: best rigid alignment, distances (SI).

The wanted points p_j are moved by a rotation R(theta) and a translation t
(no scaling, no mirror) to minimise sum_j d(R p_j + t, polyline)^2, where d
is the distance from a point to the predicted polyline (the chain of chords,
``tubenet_cli.network.chain``). Start: the Kabsch (orthogonal Procrustes)
fit of the points to the polyline sampled at the same fractions of arc
length, in both directions along it; then Levenberg-Marquardt on the
distances (``refine_pose``: three unknowns, the analytic Jacobian
``pose_jacobian``; written here because ``scipy.optimize`` alone costs
0.24 s of start-up, a quarter of ``predict`` on a design with a profile
target). Deterministic.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = [
    "Alignment",
    "point_polyline_distances",
    "align_profile",
    "kabsch",
    "moved",
    "pose_jacobian",
    "refine_pose",
]


@dataclass(frozen=True)
class Alignment:
    """The best rigid alignment of wanted points onto a polyline.

    Attributes:
        rms: RMS point-to-polyline distance after alignment, m.
        max: largest distance after alignment, m.
        distances: every point's distance, m.
        theta: rotation applied to the wanted points, rad.
        shift: translation applied after the rotation, m.
    """

    rms: float
    max: float
    distances: np.ndarray
    theta: float
    shift: tuple[float, float]


def _nearest(points: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """Nearest point of the polyline (m, 2) to every point (k, 2)."""
    a, b = polyline[:-1], polyline[1:]
    ab = b - a
    length2 = np.einsum("ij,ij->i", ab, ab)
    length2 = np.where(length2 > 0, length2, 1.0)
    ap = points[:, None, :] - a[None, :, :]
    s = np.clip(np.einsum("kij,ij->ki", ap, ab) / length2, 0.0, 1.0)
    nearest = a[None, :, :] + s[..., None] * ab[None, :, :]
    d2 = np.sum((points[:, None, :] - nearest) ** 2, axis=2)
    found: np.ndarray = nearest[np.arange(len(points)), d2.argmin(axis=1)]
    return found


def point_polyline_distances(points: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """Distance from every point (k, 2) to the polyline (m, 2), same units."""
    distances: np.ndarray = np.hypot(*(points - _nearest(points, polyline)).T)
    return distances


def _resample(polyline: np.ndarray, fractions: np.ndarray) -> np.ndarray:
    steps = np.hypot(*np.diff(polyline, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(steps)])
    target = fractions * s[-1]
    return np.column_stack(
        [np.interp(target, s, polyline[:, 0]), np.interp(target, s, polyline[:, 1])]
    )


def kabsch(source: np.ndarray, target: np.ndarray) -> tuple[float, np.ndarray]:
    """Rotation angle and translation that best map ``source`` onto ``target`` (paired points)."""
    cs, ct = source.mean(axis=0), target.mean(axis=0)
    h = (source - cs).T @ (target - ct)
    theta = math.atan2(h[0, 1] - h[1, 0], h[0, 0] + h[1, 1])
    rot = _rotation(theta)
    return theta, ct - rot @ cs


def _rotation(theta: float) -> np.ndarray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def moved(points: np.ndarray, x: np.ndarray) -> np.ndarray:
    """The points rotated by x[0] (rad) about the origin, then shifted by x[1:]."""
    out: np.ndarray = points @ _rotation(float(x[0])).T + x[1:]
    return out


def pose_jacobian(points: np.ndarray, line: np.ndarray, x: np.ndarray) -> np.ndarray:
    """d(distance_j)/d(theta, t_x, t_y) of the moved points (k, 3).

    d|q - c|/dq = n, the unit vector from the nearest point c; dq/dtheta = R'(theta) p,
    dq/dt = I.
    """
    q = moved(points, x)
    diff = q - _nearest(q, line)
    d = np.hypot(*diff.T)
    n = np.divide(diff, d[:, None], out=np.zeros_like(diff), where=d[:, None] > 0)
    c, s = math.cos(x[0]), math.sin(x[0])
    dq = points @ np.array([[-s, -c], [c, -s]]).T
    return np.column_stack([np.einsum("ij,ij->i", n, dq), n])


def refine_pose(
    points: np.ndarray,
    line: np.ndarray,
    x: np.ndarray,
    x_scale: np.ndarray,
    *,
    tol: float = 1e-12,
    max_evaluations: int = 200,
) -> tuple[np.ndarray, float]:
    """Levenberg-Marquardt on the distances of the moved points to the polyline.

    Minimises sum_j d_j(x)^2 over the pose x = (theta, t_x, t_y) from ``x``, in
    the scaled unknowns z = x / x_scale (theta in rad, t in the polyline's units):
    each step solves (A + mu I) dz = -g, A = J_z^T J_z, g = J_z^T d, and is kept
    when it lowers the cost; mu follows Nielsen's rule on the gain ratio rho of the
    actual to the predicted decrease (mu * max(1/3, 1 - (2 rho - 1)^3) after a kept
    step, mu * nu with nu doubling after a refused one). Stops when a kept step
    changes z by less than ``tol`` relatively, when |g| falls to round-off, when
    only steps too short to count are left, or after ``max_evaluations`` distance
    evaluations.

    Returns:
        The polished pose and its cost sum_j d_j^2.
    """
    scale = np.asarray(x_scale, dtype=float)
    d = point_polyline_distances(moved(points, x), line)
    cost = float(d @ d)
    mu, nu, evaluations = -1.0, 2.0, 1
    while evaluations < max_evaluations and cost > 0.0:
        jac = pose_jacobian(points, line, x) * scale
        normal, gradient = jac.T @ jac, jac.T @ d
        if np.linalg.norm(gradient) <= 1e-15 * np.linalg.norm(jac) * np.sqrt(cost):
            break
        level = float(normal.diagonal().max())
        if mu < 0.0:
            mu = 1e-3 * level
        while evaluations < max_evaluations and mu <= 1e16 * level:
            dz = np.linalg.solve(normal + mu * np.eye(3), -gradient)
            trial = x + dz * scale
            d_trial = point_polyline_distances(moved(points, trial), line)
            evaluations += 1
            trial_cost = float(d_trial @ d_trial)
            predicted = float(dz @ (mu * dz - gradient))  # cost decrease of the linear model
            if trial_cost < cost and predicted > 0.0:
                rho = (cost - trial_cost) / predicted
                mu *= max(1.0 / 3.0, 1.0 - (2.0 * rho - 1.0) ** 3)
                nu = 2.0
                break
            mu, nu = mu * nu, 2.0 * nu
        else:
            break
        small_step = np.linalg.norm(dz) <= tol * (tol + np.linalg.norm(x / scale))
        x, d, cost = trial, d_trial, trial_cost
        if small_step:
            break
    return x, cost


def align_profile(
    wanted: np.ndarray | Sequence[Sequence[float]],
    polyline: np.ndarray | Sequence[Sequence[float]],
    *,
    refine: bool = True,
) -> Alignment:
    """Best rigid alignment of ``wanted`` points onto ``polyline`` (both (n, 2), m).

    Args:
        wanted: the wanted points, in order along the profile.
        polyline: the predicted centre line (seam positions).
        refine: polish the Procrustes start by least squares on the distances.
    """
    points = np.asarray(wanted, dtype=float)
    line = np.asarray(polyline, dtype=float)
    steps = np.hypot(*np.diff(points, axis=0).T)
    fractions = np.concatenate([[0.0], np.cumsum(steps)]) / max(steps.sum(), 1e-300)
    best: tuple[float, np.ndarray] | None = None
    for candidate in (line, line[::-1]):
        theta, shift = kabsch(points, _resample(candidate, fractions))
        x = np.array([theta, *shift])
        cost = float(np.sum(point_polyline_distances(moved(points, x), line) ** 2))
        if best is None or cost < best[0]:
            best = (cost, x)
    assert best is not None
    x = best[1]
    if refine:
        scale = max(float(np.ptp(line, axis=0).max()), 1e-9)
        polished, cost = refine_pose(points, line, x, np.array([1.0, scale, scale]))
        if cost <= best[0]:
            x = polished
    distances = point_polyline_distances(moved(points, x), line)
    return Alignment(
        rms=float(np.sqrt(np.mean(distances**2))),
        max=float(distances.max()),
        distances=distances,
        theta=float(x[0]),
        shift=(float(x[1]), float(x[2])),
    )

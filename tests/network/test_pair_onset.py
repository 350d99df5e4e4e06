"""First contact of neighbours that differ (issue 9, part 3): precision of the pair onset.

Two checks: identical neighbours sent through the pair search reproduce the symmetry
construction ``contact_onset``; and different neighbours agree with an independent
reference written here (finer mesh, scipy cubic splines through the solver's nodes,
a brute-force gap over all segment pairs and scipy's brentq in pressure).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq

from tests.factories import MM, make_tubes
from tubenet_cli.network.neighbour_contact import _pair
from tubenet_cli.physics import contact_onset
from tubenet_cli.physics.rods.continuation import continue_to
from tubenet_cli.physics.rods.equations import to_physical

B_PLUS = 10e-3  # r = 10 patch laminate on 1 mN*m sheets, as test_predict.py


def _tubes(widths):
    return make_tubes(list(widths), patch_faces=["verso"], patch_b=B_PLUS)


@pytest.mark.parametrize("seam_mm", [0.0, 1.0])
def test_identical_neighbours_through_the_pair_path_match_the_symmetry_construction(seam_mm):
    width, seam = 15 * MM, seam_mm * MM
    (tube,) = _tubes([width])
    found = _pair(tube, tube, seam, True)
    pressure, phis, stars, method = found.pressure, found.phis, found.p_stars, found.method
    onset = contact_onset(tube.ratio, seam / width, direct=True)
    assert method == "pair" and onset is not None
    assert stars[0] == pytest.approx(onset.p_star, rel=1e-3)
    assert pressure == pytest.approx(onset.p_star * B_PLUS / width**3, rel=1e-3)
    assert phis[0] == pytest.approx(onset.phi, abs=1e-3) and phis[0] == phis[1]
    # the table answer of the symmetry construction too
    assert stars[0] == pytest.approx(contact_onset(tube.ratio, seam / width).p_star, rel=1e-3)


def _smooth_rods(p_star, ratio, width, mirror, shift, per_interval=8):
    """Both rods in the seam frame (m), cubic splines through the nodes of a 2x finer mesh."""
    (sol,) = continue_to([p_star], ratio, refine=2.0)
    phys = to_physical(sol.s, sol.y)
    phi, xj, yj = phys[0, -1], phys[4, -1], phys[5, -1]
    fine = np.linspace(0.0, 0.5, per_interval * (sol.s.size - 1) + 1)
    rods = []
    for ix, iy in ((4, 5), (10, 11)):
        x, y = CubicSpline(sol.s, phys[ix])(fine), CubicSpline(sol.s, phys[iy])(fine)
        u = (x - xj) * np.cos(phi) + (y - yj) * np.sin(phi)
        v = -(x - xj) * np.sin(phi) + (y - yj) * np.cos(phi)
        rods.append(np.vstack([(-u if mirror else u) * width + shift, v * width]))
    return rods


def _brute_extreme(curves, levels, largest):
    best = np.full(levels.size, -np.inf if largest else np.inf)
    for c in curves:
        u0, u1, v0, v1 = c[0, :-1], c[0, 1:], c[1, :-1], c[1, 1:]
        for a in range(0, u0.size, 256):  # chunks of segments: bounded memory
            sl = slice(a, a + 256)
            lo, hi = np.minimum(v0[sl], v1[sl]), np.maximum(v0[sl], v1[sl])
            span = (levels[:, None] >= lo) & (levels[:, None] <= hi)
            dv = np.where(v1[sl] == v0[sl], 1.0, v1[sl] - v0[sl])
            t = np.clip((levels[:, None] - v0[sl]) / dv, 0.0, 1.0)
            u = u0[sl] + t * (u1[sl] - u0[sl])
            if largest:
                best = np.maximum(best, np.max(np.where(span, u, -np.inf), axis=1))
            else:
                best = np.minimum(best, np.min(np.where(span, u, np.inf), axis=1))
    return best


def _reference_gap(pressure, a, b, seam):
    rods_a = _smooth_rods(a.p_star(pressure), a.ratio, a.width, False, 0.0)
    rods_b = _smooth_rods(b.p_star(pressure), b.ratio, b.width, True, seam)
    levels = np.unique(np.concatenate([c[1] for c in rods_a + rods_b]))
    levels = levels[np.abs(levels) >= 0.02 * min(a.width, b.width)]
    gap = _brute_extreme(rods_b, levels, False) - _brute_extreme(rods_a, levels, True)
    return float(np.min(gap[np.isfinite(gap)]))


def test_different_neighbours_match_a_smooth_resampling_reference():
    a, b = _tubes([15 * MM, 20 * MM])
    seam = 1.0 * MM
    found = _pair(a, b, seam, True)
    pressure, phis, stars, method = found.pressure, found.phis, found.p_stars, found.method
    assert method == "pair" and pressure is not None
    ref = brentq(
        _reference_gap, 0.9 * pressure, 1.1 * pressure, args=(a, b, seam), xtol=1e-5 * pressure
    )
    assert pressure == pytest.approx(ref, rel=1e-3)
    assert stars == (pytest.approx(a.p_star(pressure)), pytest.approx(b.p_star(pressure)))
    assert phis[0] < phis[1]  # the wider tube is at the larger P*, further turned

"""Analytic limits of the cross-section model (Supp. C, main text)."""

import math

import numpy as np
import pytest

from tubenet_cli.physics import cross_section, linear_limit, network_curvature, section_curve

P_GRID = [1e-3, 1e-1, 3.0, 30.0, 300.0, 3e3, 1e4]


def test_identical_sheets_never_turn():
    for sec in section_curve(P_GRID, 1.0):
        assert abs(sec.phi) < 1e-12


def test_identical_sheets_tend_to_a_circle():
    secs = section_curve(P_GRID, 1.0)
    w = [s.w_eff for s in secs]
    h = [s.h_eff for s in secs]
    assert np.all(np.diff(w) < 0) and np.all(np.diff(h) > 0)
    circle = 2 / math.pi
    # at P* = 1e4: W_eff/W = 0.6727 and H_eff/W = 0.6220 (circle 0.6366)
    assert abs(w[-1] - circle) < 0.04 and abs(h[-1] - circle) < 0.02
    assert w[-1] > circle > h[-1]


def test_flat_as_pressure_vanishes():
    sec = cross_section(1e-3, 10.0, direct=True)
    assert sec.w_eff == pytest.approx(1.0, abs=1e-8)
    assert 0 < sec.h_eff < 1e-4
    half = cross_section(5e-4, 10.0, direct=True)
    assert half.h_eff == pytest.approx(sec.h_eff / 2, rel=1e-4)  # linear in P*


@pytest.mark.parametrize("ratio", [2.0, 10.0, 100.0])
def test_high_pressure_plateau(ratio):
    plateau = (ratio - 1) / (ratio + 1)
    secs = section_curve([1e2, 1e3, 1e4], ratio)
    deficits = [plateau - math.sin(s.phi) for s in secs]
    assert all(d > 0 for d in deficits)
    assert deficits[0] > deficits[1] > deficits[2]
    assert deficits[2] / plateau < 0.05  # slow approach: 4.4 % short at r = 2, P* = 1e4


def test_small_pressure_slope_tends_to_one_twelfth():
    slopes = [linear_limit(r).phi_slope for r in (10.0, 1e3, 1e5, 1e7)]
    assert np.all(np.diff(slopes) > 0)
    assert slopes[-1] == pytest.approx(1 / 12, rel=0.01)
    sec = cross_section(1e-2, 1000.0, direct=True)
    assert sec.phi / 1e-2 == pytest.approx(linear_limit(1000.0).phi_slope, rel=1e-3)
    assert sec.phi / 1e-2 == pytest.approx(1 / 12, rel=0.15)  # 0.0736 at r = 1000


def test_finite_compression_of_the_stiff_rod_at_low_pressure():
    """N+ stays near -3 to -5 B+/W^2 as P* -> 0 (PHYSICS-NOTES)."""
    for ratio, lo, hi in ((2.0, 2.5, 3.5), (10.0, 4.5, 5.5), (1000.0, 4.5, 5.5)):
        sec = cross_section(1e-3, ratio, direct=True)
        assert -hi < sec.profile.n_plus[0] < -lo
        assert sec.profile.n_plus[0] == pytest.approx(-linear_limit(ratio).m, rel=1e-4)


def test_curvature_matches_the_low_pressure_fit_not_the_main_text():
    for ratio in (30.0, 100.0, 1000.0):
        sec = cross_section(1.0, ratio, direct=True)
        fit = math.exp(-5 / math.sqrt(ratio)) / 6  # Supp. C, kappa0 W ~ P*/6 exp(-5/sqrt r)
        assert sec.kappa0 == pytest.approx(fit, rel=0.25)
        printed = math.sin(sec.phi) / (2 * sec.w_eff)  # main text, wrong
        assert printed < fit / 3
    assert network_curvature(0.3, 0.8) == pytest.approx(2 * math.sin(0.3) / 0.8)


def test_unreachable_points_raise_a_clear_error():
    from tubenet_cli.physics import SolverError

    for p, r, words in ((1e-7, 10.0, "P* = 1e-07"), (1.0, 0.5, "r = 0.5"), (-1.0, 2.0, "P*")):
        with pytest.raises(SolverError, match=words.replace("*", r"\*").replace(".", r"\.")):
            cross_section(p, r, direct=True)


def test_full_outline_is_the_mirrored_half_section():
    """The closed outline: simple, symmetric about x = 0, twice the half section's area."""
    from shapely.geometry import Polygon

    prof = cross_section(80.0, 10.0, direct=True).profile
    x, y = prof.full_outline()
    outline = Polygon(np.column_stack([x, y]))
    assert outline.is_valid and (x[0], y[0]) == pytest.approx((x[-1], y[-1]))
    half = Polygon(
        np.column_stack(
            [np.r_[prof.x_plus, prof.x_minus[::-1]], np.r_[prof.y_plus, prof.y_minus[::-1]]]
        )
    )
    assert outline.area == pytest.approx(2 * half.area, rel=1e-12)
    assert outline.bounds == pytest.approx(
        (-prof.x_plus[-1], prof.y_plus[0], prof.x_plus[-1], prof.y_minus[0]), abs=1e-9
    )


def test_the_outline_from_rods_is_the_profiles_full_outline():
    """``section --plot`` draws contact solutions from their rods through the one outline."""
    from tubenet_cli.physics.rods.section_plot import rods_outline

    prof = cross_section(80.0, 10.0, direct=True).profile
    x, y = rods_outline(((prof.x_plus, prof.y_plus), (prof.x_minus, prof.y_minus)))
    fx, fy = prof.full_outline()
    assert np.array_equal(x, fx) and np.array_equal(y, fy)
    # the closed outline passes the junction on both sides and both mid points
    assert (x.max(), x.min()) == pytest.approx((prof.x_plus[-1], -prof.x_plus[-1]))
    assert {float(y[0]), float(y[len(prof.x_plus) + len(prof.x_minus) - 1])} == {
        float(prof.y_plus[0]),
        float(prof.y_minus[0]),
    }

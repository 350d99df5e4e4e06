"""measure fit: the model values, the CSV reading and the B- error, against their definitions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tubenet_cli.measure.fit import FitData, fit_sheets, model_values, read_fit_data
from tubenet_cli.physics import cross_section


def test_model_values_are_the_cross_section_at_p_star():
    """phi(P*, r) and 2 sin(phi) / (W_eff W) with P* = P W^3 / B+ (module docstring)."""
    p, w, b_plus, ratio = np.array([5e3, 40e3]), np.array([0.015, 0.01]), 4e-3, 10.0
    phis = model_values("phi", p, w, b_plus, ratio)
    kappas = model_values("curvature", p, w, b_plus, ratio)
    for k in range(2):
        sec = cross_section(float(p[k] * w[k] ** 3 / b_plus), ratio)
        # one vectorised table query against one scalar query: the same spline, to round-off
        assert phis[k] == pytest.approx(sec.phi, rel=1e-14)
        assert kappas[k] == pytest.approx(2 * math.sin(sec.phi) / (sec.w_eff * w[k]), rel=1e-14)
    assert kappas[0] != pytest.approx(phis[0])


def test_model_values_outside_the_table_are_solved():
    """A point beyond the table's P* range is solved directly, the others read from it."""
    p, w, b_plus, ratio = np.array([5e3, 5e3]), np.array([0.015, 0.4]), 4e-3, 10.0
    phis = model_values("phi", p, w, b_plus, ratio)
    big = float(p[1] * w[1] ** 3 / b_plus)
    assert big > 1e4  # outside the shipped table
    assert phis[1] == pytest.approx(cross_section(big, ratio).phi, rel=1e-12)
    assert phis[0] == pytest.approx(cross_section(float(p[0] * w[0] ** 3 / b_plus), ratio).phi)


def test_curvatures_are_magnitudes_with_their_sigma_column():
    text = (
        "pressure_kPa,width_mm,curvature_1/mm,curvature_sigma_1/mm\n"
        "5,15,-0.02,0.001\n10,15,0.03,0.002\n20,15,-0.05,0.003\n"
    )
    data = read_fit_data(text, "c.csv")
    assert data.observable == "curvature"
    assert data.value == pytest.approx([20.0, 30.0, 50.0])  # 1/m, signs dropped
    assert data.sigma == pytest.approx([1.0, 2.0, 3.0])
    assert data.pressure == pytest.approx([5e3, 10e3, 20e3])
    bare = text.replace(",curvature_sigma_1/mm", "").replace(",0.001", "").replace(",0.002", "")
    assert read_fit_data(bare.replace(",0.003", ""), "c.csv").sigma is None


@pytest.mark.parametrize("row", ["5,-15,3", "5,15,nan", "-5,15,3", "5,0,3"])
def test_a_non_positive_or_non_finite_measurement_is_refused_with_its_line(row):
    text = f"pressure_kPa,width_mm,phi_deg\n1,15,2\n{row}\n3,15,4\n"
    with pytest.raises(ValueError, match=r"^d\.csv:3: "):
        read_fit_data(text, "d.csv")


def test_b_minus_error_is_the_propagated_covariance():
    """ln B- = ln B+ - ln r: var = [1, -1] C [1, -1]^T (first-order propagation)."""
    p = np.geomspace(2e3, 1e5, 8)
    w = np.full(8, 0.015)
    rng = np.random.default_rng(11)
    values = model_values("phi", p, w, 4e-3, 10.0) + rng.normal(0.0, 0.01, 8)
    fit = fit_sheets(FitData("phi", p, w, values, None))
    grad = np.array([1.0, -1.0])
    s_ln_bm = math.sqrt(float(grad @ fit.covariance @ grad))
    assert abs(fit.covariance[0, 1]) > 0.1 * math.sqrt(fit.covariance[0, 0] * fit.covariance[1, 1])
    assert fit.sigma_b_minus == pytest.approx(fit.b_minus * s_ln_bm, rel=1e-12)
    assert fit.ci_b_minus[1] / fit.b_minus == pytest.approx(
        fit.b_minus / fit.ci_b_minus[0], rel=1e-12
    )


def test_a_large_fit_started_from_a_subsample_reaches_the_same_optimum(monkeypatch):
    """Above START_ROWS rows the start comes from a fit to evenly spaced rows (speed)."""
    from tubenet_cli.measure import fit

    rng = np.random.default_rng(5)
    p = rng.uniform(2e3, 60e3, 400)
    w = np.full(p.size, 0.015)
    phi = model_values("phi", p, w, 4e-3, 10.0) + rng.normal(0.0, 0.01, p.size)
    data = fit.FitData("phi", p, w, phi, None)
    full = fit.fit_sheets(data)
    monkeypatch.setattr(fit, "START_ROWS", 40)
    quick = fit.fit_sheets(data)
    assert quick.b_plus == pytest.approx(full.b_plus, rel=1e-6)
    assert quick.ratio == pytest.approx(full.ratio, rel=1e-6)
    assert quick.ci_b_plus == pytest.approx(full.ci_b_plus, rel=1e-5)
    assert full.b_plus == pytest.approx(4e-3, rel=0.05)  # the data's own sheet


def test_more_rows_than_a_fit_reads_are_refused_at_the_first_row_beyond(monkeypatch):
    """The stated cap (``MAX_ROWS``; 200 000 shipped), named with the line it stops at."""
    from tubenet_cli.measure import fit

    monkeypatch.setattr(fit, "MAX_ROWS", 4)
    rows = "".join(f"{p},15,{p / 10}\n" for p in (5, 10, 20, 30, 40))
    with pytest.raises(ValueError, match=r"data\.csv:6: more than 4 measurements"):
        fit.read_fit_data("pressure_kPa,width_mm,phi_deg\n" + rows, "data.csv")

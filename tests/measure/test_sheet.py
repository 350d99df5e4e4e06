"""tubenet measure cantilever / ribbon: formulas against independent computations."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from tubenet_cli.measure.sheet import (
    ASTM_ANGLE,
    BETA1,
    GRAVITY,
    bending_length_ratio,
    cantilever_stiffness,
    ribbon_stiffness,
)
from tubenet_cli.measure.values import Measured, parse_measured
from tubenet_cli.units import QuantityError


def _clamped_free_omega(b: float, mu: float, length: float, n: int = 400) -> float:
    """Lowest angular frequency of B w'''' = mu omega^2 w, clamped at 0, free at L (FD)."""
    h = length / n
    a = np.zeros((n, n))  # unknowns w_1..w_n; w_0 = 0
    stencil = (1.0, -4.0, 6.0, -4.0, 1.0)

    def add(row: int, node: int, coef: float) -> None:
        # ghost and boundary nodes expressed through the unknowns
        if node == 0:
            return  # w_0 = 0 (clamped)
        if node == -1:  # w'(0) = 0: w_-1 = w_1
            add(row, 1, coef)
        elif node == n + 1:  # w''(L) = 0: w_n+1 = 2 w_n - w_n-1
            add(row, n, 2 * coef)
            add(row, n - 1, -coef)
        elif node == n + 2:  # w'''(L) = 0: w_n+2 = 2 w_n+1 - 2 w_n-1 + w_n-2
            add(row, n + 1, 2 * coef)
            add(row, n - 1, -2 * coef)
            add(row, n - 2, coef)
        else:
            a[row, node - 1] += coef

    for i in range(1, n + 1):
        for k, coef in zip(range(i - 2, i + 3), stencil, strict=True):
            add(i - 1, k, coef / h**4)
    eig = np.linalg.eigvals(a).real  # second order in h (checked: 1e-5 at n = 400)
    return math.sqrt(min(e for e in eig if e > 0) * b / mu)


def test_beta1_is_the_first_root_of_the_clamped_free_equation():
    root = brentq(lambda b: 1 + math.cos(b) * math.cosh(b), 1.0, 3.0, xtol=1e-15)
    assert BETA1 == pytest.approx(root, rel=1e-13)


def test_ribbon_formula_against_a_finite_difference_eigenvalue():
    b, mu, length = 4e-3, 0.22, 0.05  # the paper's typical sheet: 4 mN*m at 220 g/m^2
    omega = _clamped_free_omega(b, mu, length)
    result = ribbon_stiffness(Measured(omega / (2 * math.pi)), Measured(length), Measured(mu))
    assert result.bending_stiffness == pytest.approx(b, rel=1e-4)


def test_ribbon_uncertainty_is_first_order():
    f, length, mu = Measured(30.0, 0.3), Measured(0.05, 0.0005), Measured(0.22, 0.0044)
    res = ribbon_stiffness(f, length, mu)
    assert res.relative == pytest.approx(math.sqrt(0.02**2 + (2 * 0.01) ** 2 + (4 * 0.01) ** 2))
    # against a finite-difference derivative of B with respect to each input
    eps, total = 1e-6, 0.0
    for k, m in enumerate((f, length, mu)):
        args = [Measured(x.value) for x in (f, length, mu)]
        args[k] = Measured(m.value * (1 + eps))
        d = (ribbon_stiffness(*args).bending_stiffness - res.bending_stiffness) / (m.value * eps)
        total += (d * m.sigma) ** 2
    assert res.sigma == pytest.approx(math.sqrt(total), rel=1e-4)


def test_cantilever_half_overhang_is_the_heavy_elastica_at_41_5_deg():
    # independent of the standard: the large-deflection elastica of the strip
    assert bending_length_ratio(ASTM_ANGLE) == pytest.approx(0.5, abs=3e-4)
    # small angles: linear beam theory, tip deflection w g O^4 / (8 B)
    theta = math.radians(3.0)
    assert bending_length_ratio(theta) ** -3 == pytest.approx(8 * math.tan(theta), rel=2e-3)


def test_cantilever_formula_and_uncertainty():
    res = cantilever_stiffness(Measured(0.052, 0.001), Measured(0.22, 0.0044))
    assert res.bending_stiffness == pytest.approx(0.22 * GRAVITY * 0.026**3, rel=1e-12)
    assert res.relative == pytest.approx(math.hypot(0.02, 3 / 52))
    other = cantilever_stiffness(Measured(0.052), Measured(0.22), math.radians(30))
    assert other.details["bending_length"] == pytest.approx(
        bending_length_ratio(math.radians(30)) * 0.052
    )
    with pytest.raises(ValueError, match="positive"):
        cantilever_stiffness(Measured(-0.05), Measured(0.22))


@pytest.mark.parametrize(
    "text, kind, value, sigma",
    [
        ("52 mm +- 1 mm", "length", 0.052, 0.001),
        ("52 +- 1 mm", "length", 0.052, 0.001),
        ("52 mm ± 2 %", "length", 0.052, 0.00104),
        ("220 g/m^2", "areal_density", 0.22, 0.0),
        ("9.8 Hz +- 0.1 Hz", "frequency", 9.8, 0.1),
    ],
)
def test_measured_values(text, kind, value, sigma):
    m = parse_measured(text, kind)
    assert m.value == pytest.approx(value) and m.sigma == pytest.approx(sigma)


@pytest.mark.parametrize("text", ["52", "52 mm +- 1 Hz", "52 mm +- -1 mm", "1 +- 2 +- 3 mm"])
def test_bad_measured_values(text):
    with pytest.raises(QuantityError):
        parse_measured(text, "length")


def test_cli_entries_load_as_design_materials(tmp_path):
    import json

    import yaml
    from click.testing import CliRunner

    from tubenet_cli.cli import main
    from tubenet_cli.design import load_design

    runner = CliRunner()
    ribbon = [
        "measure",
        "ribbon",
        "--frequency",
        "30 Hz +- 0.3 Hz",
        "--length",
        "50 mm +- 0.5 mm",
        "--areal-density",
        "220 g/m^2 +- 4 g/m^2",
        "--thickness",
        "250 um",
        "--name",
        "stiff",
    ]
    cantilever = [
        "measure",
        "cantilever",
        "--overhang",
        "130 mm +- 2 mm",
        "--areal-density",
        "150 gsm +- 0 gsm",
        "--thickness",
        "160 um",
        "--name",
        "soft",
    ]
    out = json.loads(runner.invoke(main, [*ribbon, "--json"]).output)
    expected = ribbon_stiffness(
        Measured(30.0, 0.3), Measured(0.05, 0.0005), Measured(0.22, 0.004)
    ).bending_stiffness
    assert out["bending_stiffness_mNm"] == pytest.approx(expected * 1e3, rel=1e-12)
    entries = {}
    for args in (ribbon, cantilever):
        result = runner.invoke(main, args)
        assert result.exit_code == 0, result.output
        entries.update(yaml.safe_load(result.output))
    design = tmp_path / "d.yaml"
    body = yaml.safe_dump({"materials": entries})
    design.write_text(
        "format: 1\nname: measured\n" + body + "sheets: {recto: stiff, verso: soft}\n"
        "network: {length: '200 mm', tubes: {count: 4, width: '15 mm'}}\n"
        "pressures: {values: ['20 kPa']}\n"
    )
    loaded = load_design(design)
    assert loaded.recto.bending_stiffness == pytest.approx(expected, rel=1e-12)
    assert loaded.verso.bending_stiffness == pytest.approx(0.15 * GRAVITY * 0.065**3, rel=1e-12)
    # the measured mass per area goes with the entry (self-weight in `tubenet load`)
    assert loaded.recto.areal_density == pytest.approx(0.22, rel=1e-12)
    assert loaded.verso.areal_density == pytest.approx(0.15, rel=1e-12)


def test_cli_bad_value_is_a_usage_error():
    from click.testing import CliRunner

    from tubenet_cli.cli import main

    args = ["measure", "ribbon", "--frequency", "30 mm", "--length", "5 cm"]
    result = CliRunner().invoke(
        main, [*args, "--areal-density", "220 g/m^2", "--thickness", "1 mm"]
    )
    assert result.exit_code == 2
    assert "Invalid value for '--frequency'" in result.output and "Hz" in result.output

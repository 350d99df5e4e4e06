"""`measure` claims no more than it knows (issues 21, 22).

A missing uncertainty, a value at or below zero, a result beyond floating point,
rows that fix one combination of B+ and r: each refused or reported as such; the
uncertainty written into an entry is the one the fit reports.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from tubenet_cli.cli import main
from tubenet_cli.measure.fit import DETERMINED_SPAN, FitData, fit_sheets, model_values

RIBBON = ["measure", "ribbon", "--length", "50 mm +- 0.5 mm", "--thickness", "250 um"]
DENSITY = ["--areal-density", "220 g/m^2 +- 4 g/m^2"]


def _run(args):
    return CliRunner().invoke(main, args)


@pytest.mark.parametrize(
    "option, value",
    [("--frequency", "30 Hz"), ("--areal-density", "220 g/m^2")],
)
def test_a_missing_uncertainty_is_refused(tmp_path, option, value):
    args = [*RIBBON, "--frequency", "30 Hz +- 0.3 Hz", *DENSITY]
    args[args.index(option) + 1] = value
    out = tmp_path / "m.yaml"
    result = _run([*args, "-o", str(out)])
    assert result.exit_code == 2 and "has no uncertainty" in result.stderr
    assert not out.exists() and result.stdout == ""


def test_an_exact_value_is_said_with_plus_minus_zero():
    result = _run([*RIBBON, "--frequency", "30 Hz +- 0 Hz", *DENSITY, "--json"])
    assert result.exit_code == 0, result.stderr
    out = json.loads(result.stdout)
    # only the length and the density remain: (sB/B)^2 = (s_mu/mu)^2 + (4 sL/L)^2
    rel = math.hypot(4 / 220, 4 * 0.5 / 50)
    assert out["bending_stiffness_relative_uncertainty"] == pytest.approx(rel, rel=1e-12)


@pytest.mark.parametrize("thickness", ["-250 um", "0 um"])
def test_a_thickness_at_or_below_zero_is_refused(thickness):
    args = [*RIBBON, "--frequency", "30 Hz +- 0.3 Hz", *DENSITY]
    args[args.index("--thickness") + 1] = thickness
    result = _run(args)
    assert result.exit_code == 2 and "must be above 0" in result.stderr
    assert result.stdout == ""


def test_a_result_beyond_floating_point_is_not_written_as_infinity():
    result = _run([*RIBBON, "--frequency", "1e300 Hz +- 1 Hz", *DENSITY, "--json"])
    assert result.exit_code == 2 and "Infinity" not in result.stdout
    assert "beyond any floating-point number" in result.stderr


def test_rows_at_one_pressure_do_not_determine_the_fit(tmp_path):
    csv = tmp_path / "same.csv"
    csv.write_text("pressure_kPa,width_mm,phi_deg\n20,15,12\n20,15,12\n20,15,12\n")
    args = ["measure", "fit", str(csv), "--thickness-plus", "250 um", "--thickness-minus"]
    result = _run([*args, "160 um", "--json"])
    assert result.exit_code == 1 and "not determined" in result.stderr
    assert result.stdout == ""


def _four_points(tmp_path):
    """Four angles over a narrow range of pressures, with scatter: a wide interval for B+."""
    p = np.array([5e3, 6e3, 7e3, 8e3])
    true = model_values("phi", p, np.full(4, 0.015), 4e-3, 10.0)
    noisy = true + np.random.default_rng(1).normal(0, 0.01, 4)
    lines = ["pressure_Pa,width_mm,phi_rad"]
    lines += [f"{float(a)!r},15,{float(b)!r}" for a, b in zip(p, noisy, strict=True)]
    path = tmp_path / "four.csv"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_the_written_uncertainty_is_the_reported_one(tmp_path):
    path = _four_points(tmp_path)
    base = ["measure", "fit", str(path), "--thickness-plus", "250 um", "--thickness-minus"]
    reported = _run([*base, "160 um", "--json"])
    assert reported.exit_code == 0, reported.stderr
    out = json.loads(reported.stdout)
    entry = yaml.safe_load(_run([*base, "160 um"]).stdout)
    written = float(entry["my-sheet-plus"]["uncertainty"].split()[0])
    assert written == pytest.approx(out["b_plus_uncertainty_mNm"], rel=1e-12)
    lo, hi = out["b_plus_ci95_mNm"]
    # the one-sigma upper deviation lies inside the 95 % interval, and is what it implies
    assert out["b_plus_mNm"] + written < hi
    assert hi / lo > DETERMINED_SPAN and out["determined"]["b_plus"] is False
    assert "B+ is not determined by these data" in reported.stderr


def test_a_narrow_interval_gives_the_first_order_uncertainty():
    """Limit: for a small standard error s, B (exp(t68 s) - 1) -> t68 B s."""
    p = np.geomspace(2e3, 1e5, 40)
    w = np.full(40, 0.015)
    true = model_values("phi", p, w, 4e-3, 10.0)
    noisy = true + np.random.default_rng(5).normal(0, 1e-4, 40)
    fit = fit_sheets(FitData("phi", p, w, noisy, None))
    from scipy.stats import t as student_t

    t68 = student_t.ppf(0.5 + 0.6826894921370859 / 2, fit.dof)
    assert fit.uncertainty_b_plus == pytest.approx(t68 * fit.sigma_b_plus, rel=1e-2)
    assert all(fit.determined.values())

"""tubenet measure fit: B+ and B+/B- recovered from synthetic data of the model, within the CI."""

import json

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from tubenet_cli.cli import main
from tubenet_cli.design import load_design
from tubenet_cli.measure.fit import FitData, fit_sheets, model_values, read_fit_data

B_PLUS, RATIO = 4e-3, 10.0  # the paper's 250/160 um couple (Supp. B, methods)
P = np.geomspace(2e3, 1e5, 12)
W = np.full(12, 0.015)


@pytest.mark.parametrize("observable, noise", [("phi", 0.01), ("curvature", 1.0)])
def test_confidence_intervals_cover_the_truth(observable, noise):
    true = model_values(observable, P, W, B_PLUS, RATIO)
    covered_b = covered_r = 0
    for seed in range(20):
        rng = np.random.default_rng(seed)
        fit = fit_sheets(FitData(observable, P, W, true + rng.normal(0, noise, P.size), None))
        covered_b += fit.ci_b_plus[0] <= B_PLUS <= fit.ci_b_plus[1]
        covered_r += fit.ci_ratio[0] <= RATIO <= fit.ci_ratio[1]
        assert fit.ci_b_minus[0] <= fit.b_minus <= fit.ci_b_minus[1]
        assert fit.b_minus == pytest.approx(fit.b_plus / fit.ratio)
    # 95 % intervals: at least 16 of 20 (binomial: P(< 16) = 1.6 %)
    assert covered_b >= 16 and covered_r >= 16


def test_noise_free_data_give_the_parameters():
    true = model_values("phi", P, W, B_PLUS, RATIO)
    fit = fit_sheets(FitData("phi", P, W, true, np.full(P.size, 0.01)))
    assert fit.b_plus == pytest.approx(B_PLUS, rel=1e-4)
    assert fit.ratio == pytest.approx(RATIO, rel=1e-4)
    assert fit.chi2_reduced < 1e-6


def test_given_sigma_sets_the_interval_width():
    true = model_values("phi", P, W, B_PLUS, RATIO)
    rng = np.random.default_rng(3)
    data = true + rng.normal(0, 0.01, P.size)
    narrow = fit_sheets(FitData("phi", P, W, data, np.full(P.size, 0.01)))
    wide = fit_sheets(FitData("phi", P, W, data, np.full(P.size, 0.04)))
    assert wide.sigma_b_plus == pytest.approx(4 * narrow.sigma_b_plus, rel=1e-3)


def _csv(tmp_path, observable="phi"):
    true = model_values(observable, P, W, B_PLUS, RATIO)
    rng = np.random.default_rng(7)
    noisy = true + rng.normal(0, 0.005, P.size)
    lines = ["# synthetic", "pressure_kPa,width_mm,phi_deg,phi_sigma_deg"]
    lines += [
        f"{float(p) / 1e3!r},15,{float(np.degrees(v))!r},0.3" for p, v in zip(P, noisy, strict=True)
    ]
    path = tmp_path / "angles.csv"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_fit_command_writes_entries_a_design_can_use(tmp_path):
    path = _csv(tmp_path)
    args = [
        "measure",
        "fit",
        str(path),
        "--thickness-plus",
        "250 um",
        "--thickness-minus",
        "160 um",
    ]
    result = CliRunner().invoke(main, [*args, "--json"])
    assert result.exit_code == 0, result.output
    out = json.loads(result.output)
    assert out["b_plus_ci95_mNm"][0] < 4.0 < out["b_plus_ci95_mNm"][1]
    assert out["ratio_ci95"][0] < 10.0 < out["ratio_ci95"][1]
    result = CliRunner().invoke(main, [*args, "--name", "roll", "-o", str(tmp_path / "m.yaml")])
    assert result.exit_code == 0, result.output
    entries = yaml.safe_load((tmp_path / "m.yaml").read_text())
    assert set(entries) == {"roll-plus", "roll-minus"}
    design = tmp_path / "d.yaml"
    design.write_text(
        "format: 1\nname: fitted\nmaterials_file: m.yaml\n"
        "sheets: {recto: roll-plus, verso: roll-minus}\n"
        "network: {length: '200 mm', tubes: {count: 4, width: '15 mm'}}\n"
        "pressures: {values: ['20 kPa']}\n"
    )
    tube = load_design(design).network.tubes[0]
    assert tube.ratio == pytest.approx(out["ratio"], rel=1e-12)


@pytest.mark.parametrize(
    "text, message",
    [
        ("pressure_psi,width_mm,phi_deg\n1,2,3\n", "need a column pressure_Pa"),
        ("pressure_kPa,phi_deg\n1,3\n2,3\n3,4\n", "need a column width_mm"),
        ("pressure_kPa,width_mm\n1,3\n", "need one of phi_deg"),
        ("pressure_kPa,width_mm,phi_deg\n1,15,x\n", "d.csv:2: expected 3 numbers"),
        ("pressure_kPa,width_mm,phi_deg\n1,15,3\n", "at least 3 measurements"),
    ],
)
def test_bad_data_files(text, message):
    with pytest.raises(ValueError, match=message):
        read_fit_data(text, "d.csv")


def test_fit_warns_about_points_beyond_contact(tmp_path):
    pressures = np.geomspace(5e3, 8e5, 10)  # up to P* = 675, past the onset at 187 (r = 10)
    true = model_values("phi", pressures, np.full(10, 0.015), B_PLUS, RATIO)
    lines = ["pressure_Pa,phi_rad"] + [
        f"{float(p)!r},{float(v)!r}" for p, v in zip(pressures, true, strict=True)
    ]
    path = tmp_path / "late.csv"
    path.write_text("\n".join(lines) + "\n")
    args = ["measure", "fit", str(path), "--width", "15 mm", "--thickness-plus", "250 um"]
    result = CliRunner().invoke(main, [*args, "--thickness-minus", "160 um", "--json"])
    assert result.exit_code == 0, result.output
    assert "3 of 10 points lie beyond the contact onset" in result.stderr
    assert json.loads(result.stdout)["ratio"] == pytest.approx(RATIO, rel=1e-3)


def test_a_missing_width_names_the_option_only_on_the_command_line(tmp_path):
    text = "pressure_kPa,phi_deg\n10,3\n20,5\n30,7\n"
    with pytest.raises(ValueError) as caught:
        read_fit_data(text, "d.csv")
    assert str(caught.value) == "d.csv:1: need a column width_mm or width_m"  # no CLI flag
    path = tmp_path / "d.csv"
    path.write_text(text)
    args = ["measure", "fit", str(path), "--thickness-plus", "250 um", "--thickness-minus"]
    result = CliRunner().invoke(main, [*args, "160 um"])
    assert result.exit_code == 1
    assert (
        result.stderr == f"Error: {path}:1: need a column width_mm or width_m (or give --width)\n"
    )

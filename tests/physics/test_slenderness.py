"""Slenderness limit (Supp. D, decision in docs/model.md): against the rod model's curvature."""

import math

import numpy as np
import pytest

from tubenet_cli.physics import cross_section, slender_pressure
from tubenet_cli.physics.contact.onset import contact_onset
from tubenet_cli.physics.derived import JUNCTION_RADIUS_FACTOR, PRINTED_SLENDER_FACTOR
from tubenet_cli.physics.tables.slender_table import junction_radii, model_slender_pressure

# the paper's textiles (library, derived from its methods section and Supp. B)
B250, B160, T250, T160 = 4e-3, 0.4e-3, 250e-6, 160e-6


def _min_radii(p_star: float, ratio: float) -> tuple[float, float]:
    prof = cross_section(p_star, ratio, profile=True).profile
    return 1 / np.abs(prof.kappa_plus).max(), 1 / np.abs(prof.kappa_minus).max()


@pytest.mark.parametrize("ratio", [2.0, 10.0, 100.0])
def test_junction_radius_is_half_the_boundary_layer_in_the_string_regime(ratio):
    # the factor 1/2 of the closed form: the soft rod's smallest radius against
    # l- = sqrt(pi B-/(P W)), i.e. l-/W = sqrt(pi / (r P*))
    for p_star in (1e3, 1e4):
        r_minus = _min_radii(p_star, ratio)[1]
        ratio_l = r_minus / math.sqrt(math.pi / (ratio * p_star))
        assert JUNCTION_RADIUS_FACTOR <= ratio_l < 0.64


def test_table_radii_match_direct_solves_off_grid():
    for p_star, ratio in [(0.37, 3.3), (42.0, 17.0), (2500.0, 420.0)]:
        direct = _min_radii(p_star, ratio)
        table = junction_radii(p_star, ratio)
        assert table[0] == pytest.approx(direct[0], rel=0.03)
        assert table[1] == pytest.approx(direct[1], rel=0.03)


@pytest.mark.parametrize(
    "b_plus, t_plus, width",
    [(B250, T250, 0.02), (B250, T250, 0.05), (320 * B160 / 0.4, 910e-6, 0.015)],
)
def test_model_threshold_is_where_the_radius_falls_to_ten_thicknesses(b_plus, t_plus, width):
    # 250/160 um couple (r = 10, Supp. B) at the paper's widths, and the PLA patch (r = 800)
    p = model_slender_pressure(b_plus, B160, t_plus, T160, width)
    ratio = b_plus / B160
    radius = [width * x for x in _min_radii(p * width**3 / b_plus, ratio)]
    assert min(radius[0] / t_plus, radius[1] / T160) == pytest.approx(10.0, rel=0.03)
    # and 10 % below it every sheet is still bent more gently than 10 thicknesses
    radius = [width * x for x in _min_radii(0.9 * p * width**3 / b_plus, ratio)]
    assert min(radius[0] / t_plus, radius[1] / T160) > 10.0


def test_closed_form_is_conservative_and_printed_form_more_so():
    for width in (0.01, 0.02, 0.05):
        model = model_slender_pressure(B250, B160, T250, T160, width)
        closed = slender_pressure(B250, B160, T250, T160, width)
        printed = slender_pressure(B250, B160, T250, T160, width, factor=PRINTED_SLENDER_FACTOR)
        assert printed < closed <= model * 1.05


def test_paper_couple_printed_threshold_is_far_below_its_contact_experiments():
    # Supp. D's printed threshold in P* depends only on W/t- and r:
    # P*_sl = pi (W/t-)^2 / (1000 r). For the r = 10 couple at W = 2-5 cm (the widths of
    # the paper's contact experiments, Supp. E) it stays 6-40 times below the contact
    # onset, where the paper's data still collapse on P* (main text, Fig. 3c).
    onset = contact_onset(10.0)
    assert onset is not None
    for width in (0.02, 0.05):
        printed = slender_pressure(B250, B160, T250, T160, width, factor=PRINTED_SLENDER_FACTOR)
        assert printed * width**3 / B250 == pytest.approx(
            math.pi * (width / T160) ** 2 / (1000 * 10), rel=1e-12
        )
        assert printed * width**3 / B250 < onset.p_star / 5
    # the model threshold for W = 5 cm comes within a factor 2 of it
    model = model_slender_pressure(B250, B160, T250, T160, 0.05)
    assert onset.p_star / 2 < model * 0.05**3 / B250 < onset.p_star


def test_unknown_thickness_is_not_checked():
    assert model_slender_pressure(B250, B160, None, T160, 0.02) == math.inf


def test_limit_names_the_sheet_that_bends_too_sharply():
    from tubenet_cli.physics.tables.slender_table import model_slender_limit

    # the paper's couples: the soft textile's boundary layer is the sharper one
    assert model_slender_limit(B250, B160, T250, T160, 0.02)[1] == "soft"
    # a very thick stiff face with a thin, nearly as stiff soft one: the stiff face first
    p, sheet = model_slender_limit(1.2 * B160, B160, 5 * T160, T160, 0.02)
    assert sheet == "stiff"
    radius = [0.02 * x for x in _min_radii(p * 0.02**3 / (1.2 * B160), 1.2)]
    assert radius[0] / (5 * T160) == pytest.approx(10.0, rel=0.03)

"""The shipped contact-branch table against direct solves (off-grid points)."""

import math

import numpy as np
import pytest

from tubenet_cli.physics.contact import tabled
from tubenet_cli.physics.contact.curve import contact_curve

# off-grid in all three axes (r, e/W, P*), across the range; seeded, reproducible
rng = np.random.default_rng(9)
POINTS = [
    (float(np.exp(rng.uniform(math.log(8.0), math.log(900.0)))), float(rng.uniform(0.0, 0.2)))
    for _ in range(5)
] + [(10.3, 0.013), (950.0, 0.24)]


@pytest.mark.parametrize(("ratio", "seam"), POINTS)
def test_table_matches_direct_solves(ratio, seam):
    onset = tabled.branch(1.0, ratio, seam)
    if onset is None:  # edge of the contact region (ONSET_SPREAD): solved directly
        c = contact_curve([0.9e4], ratio, seam, opening=False, table=True)[0]
        assert c.source == "direct" and c.in_contact
        return
    assert set(onset) == {"onset_p_star"}  # P* = 1: before contact
    p_on = onset["onset_p_star"]
    p_stars = [p_on * 1.3, math.sqrt(p_on * 1e4), 0.9e4]
    table = contact_curve(p_stars, ratio, seam, opening=False, table=True)
    direct = contact_curve(p_stars, ratio, seam, opening=False)
    assert direct[0].onset_p_star == pytest.approx(p_on, rel=1e-3)  # measured <= 4.4e-4
    for t, d in zip(table, direct, strict=True):
        assert t.source == "table" and d.source == "direct" and t.in_contact and d.in_contact
        # the target |dphi| <= 1e-5 rad (bench/RESULTS.md: max over a seeded sample)
        assert t.phi == pytest.approx(d.phi, abs=1e-5)
        assert t.w_eff == pytest.approx(d.w_eff, abs=1e-5)
        assert t.h_eff == pytest.approx(d.h_eff, abs=1e-5)
        assert t.stiffness == pytest.approx(d.stiffness, rel=1e-3)
        assert t.contact_length == pytest.approx(d.contact_length, abs=3e-4)
        assert t.contact_force == pytest.approx(d.contact_force, rel=1e-2, abs=1e-3)  # 4.2e-3


def test_outside_the_table_solves_directly():
    assert tabled.branch(2e4, 100.0, 0.05) is None  # above P* = 1e4
    assert tabled.branch(100.0, 100.0, 0.3) is None  # e/W beyond 0.25
    c = contact_curve([2e4], 100.0, 0.05, opening=False, table=True)[0]
    assert c.source == "direct" and c.in_contact

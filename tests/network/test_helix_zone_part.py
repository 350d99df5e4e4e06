"""A pitched zone's helix is made of its own tubes only, not of the zones after it.

Reference: the closed form of the paper for a run of identical tubes (radius 1/kappa0,
kappa0 = 2 sin(phi) / W_eff; contraction W_eff cos(alpha)/W) from the free cross-section
of the zone's tube, on the shipped muscle-plus-finger gripper, whose pitched muscle zone
(8 tubes of 6 mm) comes first and is followed by 6 straight finger tubes of 10 mm.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from tubenet_cli.design.loader import load_design
from tubenet_cli.network.predict import predict_network
from tubenet_cli.physics import cross_section

DESIGN = Path(__file__).resolve().parents[2] / "designs" / "muscle-finger-gripper.yaml"


def test_the_first_zones_helix_has_the_closed_form_of_its_own_tubes():
    design = load_design(DESIGN)
    muscle = design.network.zones[0]
    tube = design.network.tubes[muscle.first_tube]
    assert (muscle.name, muscle.count) == ("muscle", 8) and muscle.pitch_angle != 0.0
    pressure = 10e3  # the design's lowest pressure: no contact (P* well below 1)
    state = predict_network(design, [pressure]).states[0]
    ((name, helix),) = state.helices
    section = cross_section(tube.p_star(pressure), tube.ratio)
    kappa0 = 2 * math.sin(section.phi) / (section.w_eff * tube.width)
    assert name == "muscle"
    assert helix.radius == pytest.approx(1 / kappa0, rel=1e-9)
    assert helix.contraction == pytest.approx(
        section.w_eff * math.cos(muscle.pitch_angle), rel=1e-9
    )

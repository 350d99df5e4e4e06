"""Loads: the reported work against the integral of F dx, and the cantilever's default frame."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.mechanics.test_areal_density import DESIGN
from tubenet_cli.design.loader import load_design_text
from tubenet_cli.mechanics import load_network, span_under_load
from tubenet_cli.mechanics.chain_model import network_chain
from tubenet_cli.mechanics.equilibrium import Loading, solve_path


@pytest.mark.parametrize(("case", "direction"), [("cantilever", -0.5 * math.pi), ("pull", 0.0)])
def test_work_with_self_weight_is_the_integral_of_force_times_displacement(case, direction):
    """A dead load's work along the quasi-static path, the trapezoid rule of F dx over the
    force-displacement curve (41 forces, error O(h^2)), against the reported work: the
    change of stored plus gravity energy (the weight enters with the sign of its potential)."""
    design, _ = load_design_text(DESIGN)
    forces = np.linspace(0.0, 0.2, 41)
    result = load_network(
        design, 20e3, case, list(forces[1:]), direction=direction, self_weight=True
    )
    assert all(not row.opened_seams for row in result.rows)  # one smooth spring branch
    x = np.array([0.0, *(row.displacement for row in result.rows)])
    trapezoid = float(np.sum(0.5 * (forces[1:] + forces[:-1]) * np.diff(x)))
    last = result.rows[-1]
    assert last.work == pytest.approx(trapezoid, rel=2e-5)
    if case == "cantilever":  # the weight's share is large enough to matter
        assert abs(last.work - last.energy) > 0.05 * last.work


def test_span_under_load_defaults_to_a_force_along_the_clamped_chord():
    """Without ``direction`` the cantilever force acts along +x, the clamped chord (module
    frame): the span of the chain solved directly with the unit force vector (1, 0)."""
    design, _ = load_design_text(DESIGN)
    chain, _, _, _ = network_chain(design, 20e3)
    (state,) = solve_path(chain, Loading("cantilever", (1.0, 0.0)), [0.5])
    expected = float(np.hypot(*(state.vertices[-1] - state.vertices[0])))
    assert span_under_load(design, 20e3, "cantilever", 0.5) == pytest.approx(expected, rel=1e-12)
    # the direction matters: a force across the chord gives another span
    across = span_under_load(design, 20e3, "cantilever", 0.5, 0.5 * math.pi)
    assert abs(across - expected) > 1e-4

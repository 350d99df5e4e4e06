"""Hypothesis property tests: invariants of the model."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from tubenet_cli.physics import cross_section, section_curve

log_p = st.floats(min_value=-3.0, max_value=2.0)
log_r = st.floats(min_value=0.0, max_value=3.0)


@settings(max_examples=8, deadline=None)
@given(log_p, log_r, st.floats(min_value=1.05, max_value=3.0))
def test_phi_increases_with_ratio(lp, lr, factor):
    p, r = 10**lp, 10**lr
    low = cross_section(p, r, direct=True)
    high = cross_section(p, r * factor, direct=True)
    assert high.phi > low.phi


@settings(max_examples=5, deadline=None)
@given(st.floats(min_value=-3.0, max_value=3.5), log_r)
def test_phi_continuous_along_continuation(lp, lr):
    ps = np.geomspace(10**lp, 10 ** (lp + 0.5), 41)
    phi = np.array([s.phi for s in section_curve(ps, 10**lr)])
    jumps = np.abs(np.diff(phi))
    # a continuous curve sampled finely: no jump exceeds 3x the mean step
    assert np.max(jumps) <= 3 * np.mean(jumps) + 1e-12


@settings(max_examples=6, deadline=None)
@given(st.floats(min_value=-2.0, max_value=4.0), log_r, st.floats(min_value=-0.3, max_value=0.3))
def test_path_independence(lp, lr, offset):
    p, r = 10**lp, 10**lr
    alone = cross_section(p, r, direct=True)
    via = section_curve([p * 10**offset, p / 7, p], r)[-1]
    assert math.isclose(alone.phi, via.phi, abs_tol=1e-8)
    assert math.isclose(alone.w_eff, via.w_eff, abs_tol=1e-8)

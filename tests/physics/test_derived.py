"""Derived quantities: curvature, boundary layers, slenderness, stiffness."""

import math

import numpy as np
import pytest

from tubenet_cli.physics import (
    boundary_layer_lengths,
    boundary_layer_stiffness,
    cross_section,
    network_curvature,
    section_curve,
    slender_pressure,
    torque_response,
)


def test_curvature_of_a_chain_of_chords():
    phi, w = 0.4, 0.7
    pts = [np.zeros(2)]
    heading = 0.0
    for _ in range(12):  # chords of length W_eff, turning 2 phi at each seam
        pts.append(pts[-1] + w * np.array([math.cos(heading), math.sin(heading)]))
        heading += 2 * phi
    pts = np.array(pts)
    # circle through three vertices
    a, b, c = pts[0], pts[3], pts[7]
    area2 = abs((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]))
    radius = np.linalg.norm(b - a) * np.linalg.norm(c - b) * np.linalg.norm(c - a) / (2 * area2)
    assert network_curvature(phi, w) == pytest.approx(1 / radius, rel=1e-12)


def test_boundary_layer_lengths_and_slenderness():
    lp, lm = boundary_layer_lengths(1e-3, 1e-4, 1e4, 0.02)
    assert lp == pytest.approx(math.sqrt(math.pi * 1e-3 / 200))
    assert lm == pytest.approx(lp / math.sqrt(10))
    ps = slender_pressure(1e-3, 1e-4, 3e-4, 1e-4, 0.02)
    assert ps == pytest.approx(min(math.pi * 1e-3 / (8 * 9e-8), math.pi * 1e-4 / (8 * 1e-8)))
    l_plus, l_minus = boundary_layer_lengths(1e-3, 1e-4, ps, 0.02)
    # R >= 10 t with R ~ l/2 puts the closed-form threshold at l = 20 t (docstring)
    assert min(l_plus / 3e-4, l_minus / 1e-4) == pytest.approx(20.0)
    printed = slender_pressure(1e-3, 1e-4, 3e-4, 1e-4, 0.02, factor=1000.0)
    l_plus, l_minus = boundary_layer_lengths(1e-3, 1e-4, printed, 0.02)
    # as printed (Supp. D), the threshold sits at l = sqrt(1000) t, not at the t/10 of the text
    assert min(l_plus / 3e-4, l_minus / 1e-4) == pytest.approx(math.sqrt(1000))
    assert ps / printed == pytest.approx(2.5)
    assert slender_pressure(1e-3, 1e-4, None, 1e-4, 0.02) == math.inf


def test_stiffness_is_the_linear_torque_response():
    p, r, dm = 30.0, 10.0, 1e-3
    fd = 2 * dm / (torque_response(p, r, dm) - torque_response(p, r, -dm))
    assert cross_section(p, r, direct=True).stiffness == pytest.approx(fd, rel=1e-6)


def test_stiffness_flat_then_square_root():
    ps = [1e-3, 1.0, 1e3, 3e3, 1e4]
    k = [s.stiffness for s in section_curve(ps, 10.0)]
    assert k[1] == pytest.approx(k[0], rel=0.01)  # flat at low pressure
    exponent = math.log(k[4] / k[3]) / math.log(ps[4] / ps[3])
    assert 0.4 < exponent < 0.55
    assert exponent > math.log(k[3] / k[2]) / math.log(ps[3] / ps[2])  # approaching 1/2


@pytest.mark.parametrize("ratio", [1.0, 2.0, 10.0, 100.0])
def test_boundary_layer_law_prefactor(ratio):
    """The rod model's K tends to exactly half the printed boundary-layer law as P* -> oo.

    Reference (closed form): Supp. F's law, Delta phi = M / (2 sqrt(N (B+ + B-))) with the
    membrane tension N = P W / pi, i.e. K* = 2 sqrt(P* (1 + 1/r) / pi); its scaling in
    sqrt(P* (B+ + B-)) is the boundary-layer argument, its prefactor 2 is the suspect
    part (PHYSICS-NOTES). The rod model adds the bending of the rest of the section, a
    correction of relative order l/W ~ 1/sqrt(P*): K = K_bl (1 + c / sqrt(P*)). So the
    Richardson extrapolation in x = 1/sqrt(P*) of K / K_law from P* = 3e4 and 1e5 must
    give the law's limit; it gives 1/2 to 2e-4 at every r (one value for all r: the
    sqrt(B+ + B-) scaling holds), and the excesses over 1/2 fall as 1/sqrt(P*).
    """
    lo, hi = 3e4, 1e5
    q = {p: cross_section(p, ratio, direct=True).stiffness / boundary_layer_stiffness(p, ratio)
         for p in (lo, hi)}  # fmt: skip
    x_lo, x_hi = lo**-0.5, hi**-0.5
    limit = (q[lo] * x_hi - q[hi] * x_lo) / (x_hi - x_lo)
    assert limit == pytest.approx(0.5, abs=5e-4)
    assert (q[lo] - 0.5) / (q[hi] - 0.5) == pytest.approx(math.sqrt(hi / lo), rel=0.03)


def test_slender_pressure_takes_the_lower_face():
    """Each face alone, by hand: pi B / (400 W t^2) (R >= 10 t with R = l/2, README); the lower one.

    The printed constant 1000 (Supp. D as printed) is still available through ``factor``.
    """
    from tubenet_cli.physics.derived import PRINTED_SLENDER_FACTOR

    stiff_thick = slender_pressure(1e-3, 1e-4, 1e-3, 1e-4, 0.02)  # stiff face limits
    assert stiff_thick == pytest.approx(math.pi * 1e-3 / (400 * 0.02 * 1e-6), rel=1e-12)
    soft_thick = slender_pressure(1e-3, 1e-4, 1e-4, 3e-4, 0.02)  # soft face limits
    assert soft_thick == pytest.approx(math.pi * 1e-4 / (400 * 0.02 * 9e-8), rel=1e-12)
    printed = slender_pressure(1e-3, 1e-4, 1e-4, 3e-4, 0.02, factor=PRINTED_SLENDER_FACTOR)
    assert printed == pytest.approx(math.pi * 1e-4 / (1000 * 0.02 * 9e-8), rel=1e-12)
    assert slender_pressure(1e-3, 1e-4, 3e-4, None, 0.02) == math.inf


@pytest.mark.parametrize(("pressure", "width"), [(0.0, 0.02), (-1.0, 0.02), (1e3, 0.0)])
def test_boundary_layers_need_a_positive_pressure_and_width(pressure, width):
    with pytest.raises(ValueError, match="^pressure and width must be positive$"):
        boundary_layer_lengths(1e-3, 1e-4, pressure, width)
    assert boundary_layer_lengths(1e-3, 1e-4, 0.5, 0.02)[0] == pytest.approx(
        math.sqrt(math.pi * 1e-3 / 0.01)
    )

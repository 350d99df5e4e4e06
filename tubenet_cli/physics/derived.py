"""Closed-form quantities derived from a cross-section (SI in, SI out unless stated).

Network curvature (main text eq. for kappa0, corrected). A uniform network is a
chain of chords of length W_eff (junction to junction of one tube); at each
seam the chord direction turns by 2 phi (phi on each side of the seam)::

        chord k          chord k+1
    o--------------o                     every chord is seen from the centre of
                    \\  2 phi            the circle under the angle 2 phi, so
                     \\                  W_eff = 2 R sin(phi), i.e.
                      o                  kappa0 = 1/R = 2 sin(phi) / W_eff.

The main text prints sin(phi)/(2 W_eff), a factor 4 too small; only
2 sin(phi)/W_eff agrees with the supplement's low-pressure fit
kappa0 W ~ (1/6) P* exp(-5/sqrt(r)) and with phi ~ P*/12 (tests).
"""

from __future__ import annotations

import math

__all__ = [
    "network_curvature",
    "boundary_layer_lengths",
    "slender_pressure",
    "SLENDER_RADIUS_RATIO",
    "JUNCTION_RADIUS_FACTOR",
    "PRINTED_SLENDER_FACTOR",
]


def network_curvature(phi: float, w_eff: float) -> float:
    """kappa0 = 2 sin(phi) / W_eff, in the inverse of the length unit of ``w_eff``."""
    return 2.0 * math.sin(phi) / w_eff


def boundary_layer_lengths(
    b_plus: float, b_minus: float, pressure: float, width: float
) -> tuple[float, float]:
    """Boundary-layer sizes l+- = sqrt(pi B+- / (P W)) (Supp. D), in m.

    Args:
        b_plus, b_minus: bending stiffnesses per unit length, N m.
        pressure: Pa.  width: unswollen tube width W, m.
    """
    if pressure <= 0 or width <= 0:
        raise ValueError("pressure and width must be positive")
    return (
        math.sqrt(math.pi * b_plus / (pressure * width)),
        math.sqrt(math.pi * b_minus / (pressure * width)),
    )


SLENDER_RADIUS_RATIO = 10.0  # Supp. D: radius of curvature >= 10 sheet thicknesses
JUNCTION_RADIUS_FACTOR = 0.5  # rod model: smallest radius of curvature ~ l/2 (string regime)
PRINTED_SLENDER_FACTOR = 1000.0  # Supp. D as printed: P = pi B / (1000 W t^2), l = 31.6 t


def slender_pressure(
    b_plus: float,
    b_minus: float,
    t_plus: float | None,
    t_minus: float | None,
    width: float,
    *,
    factor: float | None = None,
) -> float:
    """Pressure above which a sheet bends more sharply than 10 thicknesses, Pa.

    Supp. D: rod theory holds while the smallest radius of curvature R, found
    in the junction boundary layer of size l = sqrt(pi B/(P W)), stays at least
    10 thicknesses (the text's "ratio of 10"; its ``l > t/10`` inverts it). The
    rod model's own junction curvature gives R ~ l/2 (0.50-0.63 l for the soft
    rod in the string regime, P* >= 1e3, tested), so R >= 10 t reads l >= 20 t::

        P_slender = min over the two sheets of pi B / (400 W t^2)

    i.e. ``factor`` = (10 / 0.5)^2 = 400. The printed formula,
    pi B/(1000 W t^2), is 2.5 times lower (l = 31.6 t, R ~ 16 t); pass
    ``factor=PRINTED_SLENDER_FACTOR`` for it. In the rod regime (l > W) this
    estimate is far too pessimistic: ``predict`` uses the model's curvature
    (:mod:`tubenet_cli.physics.tables.slender_table`). Reasoning in docs/model.md.

    Args:
        b_plus, b_minus: bending stiffnesses per unit width, N*m.
        t_plus, t_minus: thicknesses, m; ``None`` when unknown (returns inf).
        width: unswollen tube width W, m.
        factor: the constant in pi B/(factor W t^2); default 400.
    """
    if t_plus is None or t_minus is None:
        return math.inf
    if factor is None:
        factor = (SLENDER_RADIUS_RATIO / JUNCTION_RADIUS_FACTOR) ** 2
    return min(
        math.pi * b_plus / (factor * width * t_plus**2),
        math.pi * b_minus / (factor * width * t_minus**2),
    )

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

__all__ = ["network_curvature", "boundary_layer_lengths", "slender_pressure"]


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


def slender_pressure(
    b_plus: float,
    b_minus: float,
    t_plus: float | None,
    t_minus: float | None,
    width: float,
) -> float:
    """P_slender = min(pi B+- / (1000 W t+-^2)) (Supp. D, eq. slender threshold), in Pa.

    Implemented as printed. Note that the text motivates it by l > t/10, but
    with l = sqrt(pi B/(P W)) the printed formula puts the threshold at
    l = sqrt(1000) t ~ 32 t (l = t/10 would give 100 pi B/(W t^2), 1e5 times
    higher): the printed form is the conservative one. ``inf`` when a
    thickness is unknown (None).
    """
    if t_plus is None or t_minus is None:
        return math.inf
    return min(
        math.pi * b_plus / (1000.0 * width * t_plus**2),
        math.pi * b_minus / (1000.0 * width * t_minus**2),
    )

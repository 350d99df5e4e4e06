"""Bending stiffness of plates and bonded laminates (classical plate theory).

A sheet of Young's modulus E, Poisson's ratio nu and thickness t bends with
B = E' t^3 / 12 per unit width, E' = E / (1 - nu^2) the plate modulus.
A patch glued on a sheet is a bonded laminate: perfectly bonded layers
bending about their common neutral axis (the glue layer is neglected)::

        z ^   +-----------------+  patch  (E'_2, t_2)
          |   +-----------------+  sheet  (E'_1, t_1)
          +-> neutral axis z_n = sum(E'_i t_i z_i) / sum(E'_i t_i)

    B = sum_i E'_i (t_i^3 / 12 + t_i (z_i - z_n)^2),  z_i = layer mid-plane.
"""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["plate_modulus_from_b", "laminate_stiffness"]


def plate_modulus_from_b(bending_stiffness: float, thickness: float) -> float:
    """Effective plate modulus E' = 12 B / t^3, Pa, of a sheet known by B and t."""
    return 12.0 * bending_stiffness / thickness**3


def laminate_stiffness(layers: Sequence[tuple[float, float]]) -> float:
    """B of perfectly bonded layers ``(plate_modulus Pa, thickness m)``, bottom up, N*m."""
    z = 0.0
    mids = []
    for _, t in layers:
        mids.append(z + t / 2)
        z += t
    axial = sum(e * t for e, t in layers)
    z_n = sum(e * t * zm for (e, t), zm in zip(layers, mids, strict=True)) / axial
    return sum(
        e * (t**3 / 12.0 + t * (zm - z_n) ** 2) for (e, t), zm in zip(layers, mids, strict=True)
    )

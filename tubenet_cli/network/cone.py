"""Radial design x pressures -> ConePrediction: the cone of paper Fig. 5e (SI).

Model (issue 26; paper, Applications, Fig. 5e; Siefert et al. 2020). Spokes
of angle dtheta have the local width W(rho) = rho dtheta - e_seam, so the
dimensionless pressure P*(rho) = P W(rho)^3 / B+ (paper eq. 1) grows with
rho; each spoke is treated as a locally uniform tube (valid while
dtheta << 1). Inflation contracts the sheet across the spokes by

    lambda(rho) = L / L0 of the chain of chords over one period of the faces

(``network.chain``; W_eff / W for symmetric sheets, Supp. G with the
chain-of-chords result for alternating stiffening), and not along them. The
surface is one of revolution: the circle at material radius rho has radius
R = lambda rho and the meridian keeps its length::

    dz/drho = sqrt(1 - (dR/drho)^2)          z ^  apex side
                                               |\\  <- half-angle arcsin(lambda)
    a constant lambda gives a cone of          | \\     for constant lambda
    apex angle 2 arcsin(lambda)                +--\\-----> R

The meridian is integrated segment by segment on the radial grid (each
segment keeps its length exactly). The hub and manifold rings carry no
spokes: lambda is held at its value at the nearest spoke end there.
Concentric (azimuthal) channels are not modelled.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tubenet_cli.design.layout import Tube, Zone
from tubenet_cli.design.radial import RadialDesign
from tubenet_cli.network.predict import predict_network

__all__ = [
    "ConeState",
    "ConePrediction",
    "predict_cone",
    "cone_state",
    "patched",
    "meridian",
    "UNIFORM",
    "GRID",
]

GRID = 33
"""Radial grid points over the spokes (plus the two seal circles)."""
UNIFORM = 1e-3
"""lambda is uniform when (max - min) / max is at most this."""


@dataclass(frozen=True)
class ConeState:
    """The inflated radial network at one pressure (arrays along the radial grid).

    Attributes:
        pressure: gauge pressure, Pa.
        rho: material radii, m (rho_in .. rho_out).
        lam: lambda(rho), the azimuthal contraction.
        p_star: the spokes' P*(rho) (largest over one period of faces).
        radius, z: the meridian (R, z), m; z = 0 on the outer seal circle and
            grows towards the inner one (the apex side).
        h_eff: inflated spoke height H_eff(rho), m (mean over a period).
        in_contact: neighbouring spokes touch at rho.
        apex_deg: 2 arcsin(lambda) where lambda is uniform; otherwise the apex
            angle of the cone through the two seal circles, deg.
        apex_range_deg: (min, max) of the local apex angle 2 arcsin(dR/ds), deg.
        uniform: lambda is uniform over the radial grid (``UNIFORM``).
        height: z(rho_in) - z(rho_out), m.
        base_radius: R(rho_out), m.
        meridian_length: length of the (R, z) polyline, m (= rho_out - rho_in).
        steep: the contraction changes faster than the meridian allows
            (|dR/drho| > 1 somewhere; z clipped flat there).
        folds_back: R decreases outwards somewhere (dR/drho < 0): the surface
            turns back beyond a cylinder, and a negative apex angle says so.
    """

    pressure: float
    rho: np.ndarray
    lam: np.ndarray
    p_star: np.ndarray
    radius: np.ndarray
    z: np.ndarray
    h_eff: np.ndarray
    in_contact: np.ndarray
    apex_deg: float
    apex_range_deg: tuple[float, float]
    uniform: bool
    height: float
    base_radius: float
    meridian_length: float
    steep: bool
    folds_back: bool = False


@dataclass(frozen=True)
class ConePrediction:
    """Prediction of a radial design over a list of pressures.

    Attributes:
        design: design name.
        states: one :class:`ConeState` per pressure, ascending.
        contact_model: the strip model's post-contact model ("rod" or "reduced").
    """

    design: str
    states: tuple[ConeState, ...]
    contact_model: str


def meridian(rho: np.ndarray, lam: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
    """(R, z, steep) of the surface of revolution with R = lambda rho, meridian length kept.

    Each grid segment keeps its length: dz = sqrt(drho^2 - dR^2) (issue 26;
    dz/drho = sqrt(1 - (dR/drho)^2)); z = 0 at the last (outer) point.
    """
    radius = lam * rho
    d_rho, d_r = np.diff(rho), np.diff(radius)
    steep = bool(np.any(np.abs(d_r) > d_rho))
    d_z = np.sqrt(np.clip(d_rho**2 - d_r**2, 0.0, None))
    z = np.concatenate([np.cumsum(d_z[::-1])[::-1], [0.0]])
    return radius, z, steep


def _grid(design: RadialDesign, points: int) -> np.ndarray:
    net = design.radial
    inner = np.linspace(net.rho_a, net.rho_b, points)
    return np.unique(np.concatenate([[net.rho_in], inner, [net.rho_out]]))


def patched(design: RadialDesign, width: float) -> bool:
    """A patch is there at spoke width ``width`` (m): W - 2 margin > 0, as drawn (inset)."""
    patches = [t.patch for t in design.strip.network.tubes if t.patch is not None]
    return bool(patches) and width - 2.0 * patches[0].margin > 0.0


def _bare(tube: Tube, strip) -> Tube:  # type: ignore[no-untyped-def]
    b_r, b_v = strip.recto.bending_stiffness, strip.verso.bending_stiffness
    return dataclasses.replace(tube, b_recto=b_r, b_verso=b_v, patch=None)


def _period_design(design: RadialDesign, width: float):
    """The spoke strip cut to three periods of faces, every tube ``width`` wide.

    Where the patches do not reach (a spoke narrower than twice their margin, near
    the inner seal) the spokes are bare: one symmetric tube per period.
    """
    strip, p = design.strip, design.radial.period
    spokes = strip.network.tubes
    if not patched(design, width):
        spokes, p = tuple(_bare(t, strip) for t in spokes), 1
    tubes = tuple(
        dataclasses.replace(spokes[i % len(spokes)], index=i, zone="main", width=width)
        for i in range(3 * p)
    )
    network = dataclasses.replace(strip.network, tubes=tubes, zones=(Zone("main", 0, 3 * p, 0.0),))
    return dataclasses.replace(strip, network=network)


def _spoke_row(design: RadialDesign, width: float, pressures, contact_model: str, direct: bool):
    """Per pressure (lambda, max P*, mean H_eff, contact) at one spoke width."""
    p = design.radial.period if patched(design, width) else 1
    prediction = predict_network(
        _period_design(design, width),
        pressures,
        contact_model=contact_model,
        opening=False,
        direct=direct,
    )
    rows = []
    for state in prediction.states:
        v = np.asarray(state.chain.vertices)
        lam = float(np.linalg.norm(v[2 * p] - v[p])) / (p * width)  # the middle period
        middle = state.tubes[p : 2 * p]
        touch = any(s.in_contact for s in state.seams[p - 1 : 2 * p])
        rows.append(
            (
                lam,
                max(t.p_star for t in middle),
                float(np.mean([t.h_eff_used for t in middle])),
                touch,
            )
        )
    return rows


def cone_state(pressure: float, rho: np.ndarray, cols) -> ConeState:
    """The :class:`ConeState` of columns (lambda, P*, H_eff m, contact) along ``rho`` (m)."""
    lam, p_star, h_eff, touch = (np.asarray(c, dtype=float) for c in cols)
    radius, z, steep = meridian(rho, lam)
    slope = np.clip(np.diff(radius) / np.diff(rho), -1.0, 1.0)
    local = np.degrees(2.0 * np.arcsin(slope))
    uniform = bool(lam.max() - lam.min() <= UNIFORM * lam.max())
    if uniform:
        apex = math.degrees(2.0 * math.asin(min(float(lam.mean()), 1.0)))
    else:
        apex = math.degrees(2.0 * math.atan2(radius[-1] - radius[0], z[0] - z[-1]))
    length = float(np.sum(np.hypot(np.diff(radius), np.diff(z))))
    return ConeState(
        pressure=pressure,
        rho=rho,
        lam=lam,
        p_star=p_star,
        radius=radius,
        z=z,
        h_eff=h_eff,
        in_contact=touch.astype(bool),
        apex_deg=apex,
        apex_range_deg=(float(local.min()), float(local.max())),
        uniform=uniform,
        height=float(z[0] - z[-1]),
        base_radius=float(radius[-1]),
        meridian_length=length,
        steep=steep,
        folds_back=bool(np.any(np.diff(radius) < 0.0)),
    )


def predict_cone(
    design: RadialDesign,
    pressures: Sequence[float] | None = None,
    *,
    contact_model: str = "rod",
    points: int = GRID,
    direct: bool = False,
) -> ConePrediction:
    """The meridian, apex angle, height and base radius at every pressure.

    Args:
        design: the validated radial design.
        pressures: gauge pressures, Pa (default: the design's).
        contact_model: after neighbouring spokes touch, "rod" or "reduced"
            (as :func:`tubenet_cli.network.predict.predict_network`).
        points: radial grid points over the spokes.
        direct: solve every contact point directly (``predict_network``'s ``direct``).
    """
    chosen = sorted(float(p) for p in (design.pressures if pressures is None else pressures))
    net = design.radial
    rho = _grid(design, points)
    spoke_rho = np.clip(rho, net.rho_a, net.rho_b)  # rings: lambda of the nearest spoke end
    widths = sorted({float(net.width(r)) for r in spoke_rho})
    rows = {w: _spoke_row(design, w, chosen, contact_model, direct) for w in widths}
    states = []
    for k, pressure in enumerate(chosen):
        cols = list(zip(*(rows[float(net.width(r))][k] for r in spoke_rho), strict=True))
        states.append(cone_state(pressure, rho, cols))
    return ConePrediction(design.name, tuple(states), contact_model)

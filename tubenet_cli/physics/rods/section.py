"""Results for one cross-section: :class:`CrossSection` and :class:`SectionProfile`.

Quantities (Supp. C; units of W unless stated)::

            soft rod (-), y > 0
         .-~~~~~~~~~~~~~~-.
        /         ^ H_eff  \\  junction (x_j, y_j), tangent at angle phi
       ( ---------|--------- )~~~~ seam / next tube
        \\         v        /
         '-~~~~~~~~~~~~~~-'
            stiff rod (+)
        |<------ W_eff ------>|

Regime (criterion of this package, after the configuration diagram of Fig. 2e):
a rod acts as a *string* when its boundary layer l = sqrt(pi B/(P W)) (Supp. D)
is shorter than W/10, i.e. when its own dimensionless pressure P W^3/B exceeds
100 pi (about 314): P* for the stiff rod, r P* for the soft rod. Since r >= 1
the soft rod becomes a string first: "rod-rod", "rod-string" (soft rod a
string), "string-string".
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from tubenet_cli.physics.derived import network_curvature
from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.collocation import BATCH, fill_residuals
from tubenet_cli.physics.rods.continuation import Solution
from tubenet_cli.physics.rods.records import FrozenRecord

__all__ = [
    "CrossSection",
    "SectionProfile",
    "regime",
    "Regime",
    "Source",
    "STRING_PRESSURE",
    "from_solution",
    "sections_of",
    "sections_along",
    "profile_of",
    "seam_coordinates",
]

STRING_PRESSURE = 100.0 * math.pi  # P W^3 / B above which a rod is a string (l < W/10)

Regime = Literal["rod-rod", "rod-string", "string-string"]
"""Which rods act as strings (criterion in the module docstring)."""
Source = Literal["table", "direct"]
"""Where a section's values come from: a shipped table, or a direct solve."""


def regime(p_star: float, ratio: float) -> Regime:
    """ "rod-rod", "rod-string" or "string-string" (criterion in the module docstring)."""
    stiff_string = p_star > STRING_PRESSURE
    soft_string = ratio * p_star > STRING_PRESSURE
    if stiff_string:
        return "string-string"
    return "rod-string" if soft_string else "rod-rod"


# fields recorded for dataclasses.replace / fields / asdict; __init__, repr, equality, hash
# and the refusal of assignment (frozen) from FrozenRecord and written out: no dataclass
# code compiled at import (records.py)
@dataclass(init=False, repr=False, eq=False)
class SectionProfile(FrozenRecord):
    """Half cross-section (mid point s* = 0 to junction s* = 1/2), arrays in units of W.

    Forces N, T in B+/W^2, curvatures in 1/W, angles in rad; ``plus`` is the stiff rod.
    """

    s: np.ndarray
    x_plus: np.ndarray
    y_plus: np.ndarray
    theta_plus: np.ndarray
    kappa_plus: np.ndarray
    n_plus: np.ndarray
    t_plus: np.ndarray
    x_minus: np.ndarray
    y_minus: np.ndarray
    theta_minus: np.ndarray
    kappa_minus: np.ndarray
    n_minus: np.ndarray
    t_minus: np.ndarray
    FIELDS = ("s", "x_plus", "y_plus", "theta_plus", "kappa_plus", "n_plus", "t_plus",
              "x_minus", "y_minus", "theta_minus", "kappa_minus", "n_minus", "t_minus")  # fmt: skip

    def __init__(
        self,
        s: np.ndarray,
        x_plus: np.ndarray,
        y_plus: np.ndarray,
        theta_plus: np.ndarray,
        kappa_plus: np.ndarray,
        n_plus: np.ndarray,
        t_plus: np.ndarray,
        x_minus: np.ndarray,
        y_minus: np.ndarray,
        theta_minus: np.ndarray,
        kappa_minus: np.ndarray,
        n_minus: np.ndarray,
        t_minus: np.ndarray,
    ) -> None:
        values = (s, x_plus, y_plus, theta_plus, kappa_plus, n_plus, t_plus,
                  x_minus, y_minus, theta_minus, kappa_minus, n_minus, t_minus)  # fmt: skip
        for name, value in zip(self.FIELDS, values, strict=True):
            object.__setattr__(self, name, value)

    def full_outline(self) -> tuple[np.ndarray, np.ndarray]:
        """Closed outline (x, y) of the whole section, centred on the mid line."""
        x = np.concatenate(
            [self.x_plus, self.x_minus[::-1], -self.x_minus[1:], -self.x_plus[::-1][1:]]
        )
        y = np.concatenate(
            [self.y_plus, self.y_minus[::-1], self.y_minus[1:], self.y_plus[::-1][1:]]
        )
        return x, y


@dataclass(init=False, repr=False, eq=False)  # (as SectionProfile)
class CrossSection(FrozenRecord):
    """Shape and stiffness of one tube cross-section at (P*, r).

    Attributes:
        p_star: P W^3 / B+.  ratio: r = B+/B-.
        phi: junction angle theta(1/2), rad (> 0 for r > 1).
        w_eff: W_eff / W = 2 x_j.  h_eff: H_eff / W = y-(0) - y+(0).
        kappa0: kappa0 W of a uniform network, 2 sin(phi) / w_eff.
        stiffness: K_eff* = dM*/dphi at M* = 0 (Supp. F), units of B+/W per unit length;
            M* is the point torque of the junction torque balance ka+ + ka-/r = M*. NaN
            when a direct curve was asked without it (``section_curve(stiffness=False)``).
        contact_margin: max over points M of both rods (junction excluded) of
            (x_M - x_j) cos phi + (y_M - y_j) sin phi (Supp. E(1)), units of W; an
            identical neighbour is touched when contact_margin >= e_seam / (2 W). NaN
            when a direct curve was asked without it (``section_curve(margin=False)``).
        regime: "rod-rod" | "rod-string" | "string-string".
        profile: arrays of the half section (None when read from the table).
        source: "table" or "direct".
        residual: max |collocation residual| (direct) or NaN (table).
        nodes: mesh nodes (direct) or 0.  steps: continuation steps from the start.
    """

    p_star: float
    ratio: float
    phi: float
    w_eff: float
    h_eff: float
    kappa0: float
    stiffness: float
    contact_margin: float
    regime: Regime
    profile: SectionProfile | None
    source: Source
    residual: float = math.nan
    nodes: int = 0
    steps: int = 0
    newton_iterations: int = 0
    FIELDS = ("p_star", "ratio", "phi", "w_eff", "h_eff", "kappa0", "stiffness",
              "contact_margin", "regime", "profile", "source", "residual", "nodes", "steps",
              "newton_iterations")  # fmt: skip

    def __init__(
        self,
        p_star: float,
        ratio: float,
        phi: float,
        w_eff: float,
        h_eff: float,
        kappa0: float,
        stiffness: float,
        contact_margin: float,
        regime: Regime,
        profile: SectionProfile | None,
        source: Source,
        residual: float = math.nan,
        nodes: int = 0,
        steps: int = 0,
        newton_iterations: int = 0,
    ) -> None:
        values = (p_star, ratio, phi, w_eff, h_eff, kappa0, stiffness, contact_margin, regime,
                  profile, source, residual, nodes, steps, newton_iterations)  # fmt: skip
        for name, value in zip(self.FIELDS, values, strict=True):
            object.__setattr__(self, name, value)


def seam_coordinates(x: Any, y: Any, x_j: Any, y_j: Any, phi: Any) -> tuple[Any, Any]:
    """Seam frame of Supp. E(1): (u, v) of points (x, y) for the junction (x_j, y_j), angle phi.

    u = (x - x_j) cos phi + (y - y_j) sin phi runs along the seam (away from the tube),
    v = -(x - x_j) sin phi + (y - y_j) cos phi normal to it; same units as x and y. The
    one projection used by the contact margin, the pair gap and the contact model
    (numpy functions: also valid for complex-step derivatives; x_j, y_j may be arrays
    that broadcast with x and y).
    """
    c, sn = np.cos(phi), np.sin(phi)
    return (x - x_j) * c + (y - y_j) * sn, -(x - x_j) * sn + (y - y_j) * c


def _contact_margin(sol: Solution) -> float:
    """Supp. E(1) margin: the largest interior excursion of the rods across the seam normal.

    Along a rod, u(s) = (x - x_j) cos phi + (y - y_j) sin phi has du/ds = cos(theta - phi)
    and u(1/2) = 0; the supremum of u near the junction is always 0, so the margin is the
    largest *interior* local maximum of u. Before such a maximum exists we report u at the
    shoulder (where du/ds is smallest), where it is born: the margin is continuous in P*
    and crosses 0 exactly at the contact onset of Supp. E(1). Evaluated on the cubic
    Hermite interpolant (8 points per interval).
    """
    y, s = sol.y, sol.s
    slopes = sol.newton.slopes
    phi = float(y[eq.TH_P, -1])
    xj, yj = float(y[eq.X_P, -1] + s[-1]), float(y[eq.Y_P, -1])  # x = u + s* (to_physical)
    # u is linear in (x, y): its cubic Hermite interpolant is that of u at the nodes with
    # slopes du/ds = (dx/ds, dy/ds) . (cos phi, sin phi); both rods, nodes and slopes in
    # one projection (issue 12)
    origin = np.array([[xj], [xj], [0.0], [0.0]])
    u, _ = seam_coordinates(
        np.concatenate([y[_X] + s, 1.0 + slopes[_X]]),
        np.concatenate([y[_Y], slopes[_Y]]),
        origin,
        np.array([[yj], [yj], [0.0], [0.0]]),
        phi,
    )
    nodal = np.concatenate([u[:2], y[_TH]])  # (4, n): u+, u-, theta+, theta-
    nodal_slopes = np.concatenate([u[2:], slopes[_TH]])
    h = np.diff(s)
    coef = np.stack(
        [nodal[:, :-1], nodal_slopes[:, :-1] * h, nodal[:, 1:], nodal_slopes[:, 1:] * h], axis=-1
    )
    # at s_i + t h_i, t = 0, 1/8, ..., 7/8 (the junction itself is never a candidate)
    dense = (coef.reshape(-1, 4) @ _BASIS).reshape(4, -1)
    u, du = dense[:2], np.cos(dense[2:] - phi)
    peaks = (du[:, :-1] > 0) & (du[:, 1:] <= 0)  # du/ds changes + to -
    at_peaks = np.where(peaks, u[:, 1:], -math.inf).max(axis=1).tolist()
    best = -math.inf
    for rod, value in enumerate(at_peaks):
        if value == -math.inf:  # no interior maximum yet: u at the shoulder
            value = float(u[rod, du[rod].argmin()])
        best = max(best, value)
    return best


_X, _Y, _TH = [eq.X_P, eq.X_M], [eq.Y_P, eq.Y_M], [eq.TH_P, eq.TH_M]
_FINE = np.linspace(0.0, 1.0, 9)[:-1]  # 8 points per interval
_BASIS = np.array(  # cubic Hermite basis h00, h10, h01, h11 at _FINE
    [
        (1 + 2 * _FINE) * (1 - _FINE) ** 2,
        _FINE * (1 - _FINE) ** 2,
        _FINE**2 * (3 - 2 * _FINE),
        _FINE**2 * (_FINE - 1),
    ]
)


def profile_of(sol: Solution) -> SectionProfile:
    """The :class:`SectionProfile` of a converged :class:`Solution` (that of
    :func:`from_solution`, without the section's other figures)."""
    phys = eq.to_physical(sol.s, sol.y)
    return SectionProfile(
        sol.s.copy(),
        *(phys[k].copy() for k in (eq.X_P, eq.Y_P, eq.TH_P, eq.KA_P, eq.N_P, eq.T_P)),
        *(phys[k].copy() for k in (eq.X_M, eq.Y_M, eq.TH_M, eq.KA_M, eq.N_M, eq.T_M)),
    )


def from_solution(
    sol: Solution, *, with_profile: bool, margin: bool = True, stiffness: bool = True
) -> CrossSection:
    """Build the :class:`CrossSection` of a converged continuation :class:`Solution`.

    ``margin=False`` leaves ``contact_margin`` NaN (for callers that read no contact: the
    margin is a third of the cost of a direct section once solved); ``stiffness=False``
    leaves ``stiffness`` NaN (dy/dM* is then not solved, :func:`.continuation.continue_each`).
    """
    y, s = sol.y, sol.s
    phi = float(y[eq.TH_P, -1])
    w_eff = 2.0 * float(y[eq.X_P, -1] + s[-1])  # x = u + s* (to_physical)
    # dphi/dM*
    compliance = float(sol.newton.dy_dtorque[eq.TH_P, -1]) if stiffness else math.nan
    profile = profile_of(sol) if with_profile else None
    return CrossSection(
        p_star=sol.p_star,
        ratio=sol.ratio,
        phi=phi,
        w_eff=w_eff,
        h_eff=float(y[eq.Y_M, 0] - y[eq.Y_P, 0]),
        kappa0=network_curvature(phi, w_eff),
        stiffness=1.0 / compliance,
        contact_margin=_contact_margin(sol) if margin else math.nan,
        regime=regime(sol.p_star, sol.ratio),
        profile=profile,
        source="direct",
        residual=sol.newton.residual,
        nodes=int(sol.s.size),
        steps=sol.steps,
        newton_iterations=sol.newton.iterations,
    )


def sections_of(
    solutions: Sequence[Solution], *, with_profile: bool, margin: bool = True
) -> list[CrossSection]:
    """:func:`from_solution` of every solution of a curve, their final residuals evaluated
    together (:func:`.collocation.fill_residuals`: the same numbers)."""
    fill_residuals([sol.newton for sol in solutions])
    return [from_solution(sol, with_profile=with_profile, margin=margin) for sol in solutions]


def sections_along(
    solved: Iterable[tuple[int, Solution]],
    count: int,
    *,
    with_profile: bool,
    margin: bool = True,
    stiffness: bool = True,
) -> list[CrossSection]:
    """:func:`sections_of` of a curve solved point by point: ``solved`` gives (k, solution
    of point k), k < ``count`` (:func:`.continuation.continue_each`). Each run of about
    :data:`.collocation.BATCH` nodes is turned into its sections as soon as it is solved and
    its solutions let go: the same numbers as :func:`sections_of` (the final residuals are
    elementwise, grouping does not change them), and the process does not grow by every
    point's arrays (fresh memory costs a page fault per 4 kB: about 2 ms of a 200-point
    curve)."""
    out: list[CrossSection | None] = [None] * count
    group: list[tuple[int, Solution]] = []
    nodes = 0

    def flush() -> None:
        fill_residuals([sol.newton for _, sol in group])
        for k, sol in group:
            out[k] = from_solution(
                sol, with_profile=with_profile, margin=margin, stiffness=stiffness
            )
        group.clear()

    for k, sol in solved:
        group.append((k, sol))
        nodes += sol.s.size
        if nodes >= BATCH:
            flush()
            nodes = 0
    flush()
    return [sec for sec in out if sec is not None]

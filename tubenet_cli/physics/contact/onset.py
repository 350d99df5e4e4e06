"""Where contact between neighbouring tubes starts, and the reduced model after it (Supp. E).

* :func:`contact_onset`: identical neighbours (Supp. E(1)). The seam line is an
  axis of symmetry; contact occurs when a point of the section crosses it, i.e.
  when ``contact_margin`` (see :class:`.CrossSection`) reaches e_seam/(2W).
* :func:`pair_contact_gap`: two different neighbours (Supp. E(1), "neighbouring
  tubes differing in width"), a general distance test between the two sections.
* :func:`post_contact_phi`: the reduced geometric model of Supp. E(3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tubenet_cli.physics.api import cross_section, section_curve
from tubenet_cli.physics.rods.records import FrozenRecord
from tubenet_cli.physics.rods.roots import brentq
from tubenet_cli.physics.rods.section import CrossSection, seam_coordinates

__all__ = ["ContactOnset", "contact_onset", "pair_contact_gap", "post_contact_phi", "seam_frame"]

P_CONTACT_MAX = 1e4
JUNCTION_BAND = 0.02  # |v| / min(W_a, W_b) ignored by pair_contact_gap (see there)


@dataclass(init=False, repr=False, eq=False)  # no code compiled at import (rods/records.py)
class ContactOnset(FrozenRecord):
    """First contact of identical neighbours: P*_contact and phi_contact (rad)."""

    p_star: float
    phi: float
    FIELDS = ("p_star", "phi")

    def __init__(self, p_star: float, phi: float) -> None:
        object.__setattr__(self, "p_star", p_star)
        object.__setattr__(self, "phi", phi)


def contact_onset(
    ratio: float, seam_ratio: float = 0.0, *, direct: bool = False
) -> ContactOnset | None:
    """Smallest P* <= 1e4 at which identical neighbours touch (Supp. E(1)).

    Args:
        ratio: r = B+/B-.
        seam_ratio: seam width over tube width, e_seam / W (>= 0).
        direct: solve by continuation instead of reading the table (also used for
            r outside the table).

    Returns:
        ContactOnset(p_star, phi), or None if no contact for P* <= 1e4.
    """
    if seam_ratio < 0:
        raise ValueError("seam_ratio must be >= 0")
    threshold = 0.5 * seam_ratio
    # imported here: a direct `section` (no --contact) never reads the table (start-up)
    from tubenet_cli.physics.tables import section_table as table

    use_table = not direct and table.in_table(1.0, ratio)
    grid = np.logspace(-3, math.log10(P_CONTACT_MAX), 141)
    if use_table:
        margins = table.query_arrays(grid, ratio)["contact_margin"]  # one vectorised query
    else:
        margins = np.array([c.contact_margin for c in section_curve(grid, ratio)])
    above = np.nonzero(margins > threshold)[0]
    if above.size == 0:
        return None
    k = int(above[0])
    if k == 0:
        return ContactOnset(float(grid[0]), cross_section(grid[0], ratio, direct=direct).phi)

    def excess(log_p: float) -> float:
        return (
            cross_section(math.exp(log_p), ratio, direct=not use_table).contact_margin - threshold
        )

    log_p = brentq(excess, math.log(grid[k - 1]), math.log(grid[k]), xtol=1e-9)
    p = math.exp(log_p)
    return ContactOnset(p, cross_section(p, ratio, direct=not use_table).phi)


SUBDIVISIONS = 8
"""Points per mesh interval at which :func:`pair_contact_gap` samples the cubic Hermite
interpolant of the profiles (as ``section._contact_margin`` does)."""


def _dense(
    s: np.ndarray, x: np.ndarray, y: np.ndarray, theta: np.ndarray, sub: int
) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) of one rod on its cubic Hermite interpolant, ``sub`` points per interval.

    The slopes are exact: dx/ds = cos theta, dy/ds = sin theta (Supp. C), so this is the
    interpolant of the collocation solution itself, not a smoothing of the polyline.
    Every ``sub``-th sample is a node, where the Hermite basis is exactly (1, 0, 0, 0) or
    (0, 0, 1, 0): the nodes (``sub = 1``: all of them) and the junction come back exactly.
    """
    from tubenet_cli.physics.rods.collocation import hermite_resample

    fine = np.linspace(0.0, 1.0, sub + 1)[:-1]
    s_fine = np.concatenate([(s[:-1, None] + np.diff(s)[:, None] * fine[None, :]).ravel(), [s[-1]]])
    xy = hermite_resample(s, np.vstack([x, y]), s_fine, np.vstack([np.cos(theta), np.sin(theta)]))
    return xy[0], xy[1]


def seam_frame(
    section: CrossSection, width: float, mirror: bool, flip: bool, *, subdivisions: int = 1
) -> list[np.ndarray]:
    """Both rods of one half section in the seam frame, in m (arrays of shape (2, n)).

    Seam frame (Supp. E(1)): origin at the junction, u along the seam line
    (pointing away from the tube for ``mirror=False``), v normal to it::

        u = (x - x_j) cos phi + (y - y_j) sin phi,   v = -(x - x_j) sin phi + (y - y_j) cos phi

    ``mirror`` takes the other half of the tube (u -> -u); ``flip`` turns the
    tube upside down (v -> -v), i.e. its stiff face on the other sheet.
    ``subdivisions`` > 1 samples the cubic Hermite interpolant of each rod that many
    times per mesh interval (1: the solver's nodes).
    """
    prof = section.profile
    if prof is None:
        raise ValueError("pair_contact_gap needs profiles: use cross_section(..., profile=True)")
    phi = section.phi
    xj, yj = prof.x_plus[-1], prof.y_plus[-1]
    out = []
    for x, y, th in (
        (prof.x_plus, prof.y_plus, prof.theta_plus),
        (prof.x_minus, prof.y_minus, prof.theta_minus),
    ):
        x, y = _dense(prof.s, x, y, th, subdivisions)
        u, v = seam_coordinates(x, y, xj, yj, phi)
        out.append(width * np.vstack([-u if mirror else u, -v if flip else v]))
    return out


def _monotone_pieces(curve: np.ndarray) -> list[np.ndarray]:
    """The polyline (u, v) cut where v turns back, each piece with v ascending."""
    turn = np.sign(np.diff(curve[1]))
    cuts = np.nonzero(turn[1:] * turn[:-1] < 0)[0] + 1
    bounds = [0, *cuts.tolist(), curve.shape[1] - 1]
    pieces = []
    for a, b in zip(bounds[:-1], bounds[1:], strict=True):
        piece = curve[:, a : b + 1]
        pieces.append(piece[:, ::-1] if piece[1, -1] < piece[1, 0] else piece)
    return pieces


def _extreme_u(curves: list[np.ndarray], levels: np.ndarray, largest: bool) -> np.ndarray:
    """Largest (or smallest) u of the polylines at each level v; NaN where none reaches.

    Each polyline is cut into pieces monotone in v, on which u(v) is a function read by
    linear interpolation: O((levels + vertices) log) instead of levels x segments.
    """
    best = np.full(levels.size, -np.inf if largest else np.inf)
    pick = np.maximum if largest else np.minimum
    for c in curves:
        for piece in _monotone_pieces(c):
            inside = (levels >= piece[1, 0]) & (levels <= piece[1, -1])
            if not np.any(inside):
                continue
            u = np.interp(levels[inside], piece[1], piece[0])
            best[inside] = pick(best[inside], u)
    return np.where(np.isfinite(best), best, np.nan)


def pair_contact_gap(
    a: CrossSection,
    width_a: float,
    b: CrossSection,
    width_b: float,
    seam_width: float,
    same_side: bool,
    *,
    subdivisions: int = SUBDIVISIONS,
) -> float:
    """Smallest clearance (m) between neighbours a and b sharing one seam (<= 0: contact).

    Tube a lies on the left of the seam, b on the right; the seam of width
    ``seam_width`` (m) is straight before contact and tangent to both tubes at
    their junctions. In the seam frame (:func:`seam_frame`) a occupies u <= 0
    near its junction and b, placed at u = seam_width and mirrored, u >= seam_width.
    The clearance is measured along the seam line: at every level v reached by
    both tubes, gap(v) = min u of b - max u of a, and the result is min_v gap(v).
    The two tubes are connected through the seam, so a Euclidean distance would
    vanish at the junction; this along-seam clearance is exact for polylines
    (gap is concave between vertex levels) and, for identical neighbours, equals
    e_seam - 2 W contact_margin: the Supp. E(1) criterion. Levels within
    ``JUNCTION_BAND`` (2 %) of the smaller width from the seam line are skipped:
    there both tubes only converge to their junctions, and with e_seam = 0 the
    trivial gap 0 at v = 0 would read as contact.

    The polylines are the rods' cubic Hermite interpolants sampled ``subdivisions``
    times per mesh interval (default 8, as the contact margin): on the raw solver
    nodes (``subdivisions=1``) the clearance is too large by O(h^2) and the onset
    came 0.14-0.33 % late (issue 9, part 3).

    Args:
        a, b: sections with profiles (``cross_section(..., profile=True)``), each at
            its own P* = P W^3/B+.
        width_a, width_b: unswollen widths W, m.
        seam_width: e_seam, m.
        same_side: True if both tubes have their stiff face on the same sheet.
        subdivisions: samples per mesh interval of the Hermite interpolants (>= 1).
    """
    curves_a = seam_frame(a, width_a, mirror=False, flip=False, subdivisions=subdivisions)
    curves_b = [
        c + np.array([[seam_width], [0.0]])
        for c in seam_frame(b, width_b, True, not same_side, subdivisions=subdivisions)
    ]
    levels = np.unique(np.concatenate([c[1] for c in curves_a + curves_b]))
    band = JUNCTION_BAND * min(width_a, width_b)
    levels = levels[np.abs(levels) >= band]
    gap = _extreme_u(curves_b, levels, largest=False) - _extreme_u(curves_a, levels, largest=True)
    gap = gap[np.isfinite(gap)]
    return float(np.min(gap)) if gap.size else math.inf


def post_contact_phi(p_star: float) -> float:
    """Reduced post-contact model (Supp. E(3)): cos phi = 1 / (1 + sqrt(pi^3 / P*)), rad.

    An approximation, not a solution of the rod model: it treats the sections as
    circles of diameter 2W/pi touching at one point, with a lever arm equal to the
    stiff boundary layer sqrt(pi B+/(P W)); the paper finds it matches FEM for
    P* > 500. It decreases towards 0 as P* grows.
    """
    if p_star <= 0:
        raise ValueError("P* must be positive")
    return math.acos(1.0 / (1.0 + math.sqrt(math.pi**3 / p_star)))

"""Contact between neighbouring tubes at every seam (paper, "Contact between tubes"; Supp. E).

At a seam the soft sheets of two neighbours bulge towards each other as the
junction angles grow; from the pressure of first contact on, the single
cross-section model over-predicts the junction angle. The pressure of first
contact is found

* for identical neighbours (same W, B+, r and curling side), from the
  symmetry construction of Supp. E(1) with the seam width (table of
  ``contact_onset(ratio, e_seam / W)``);
* for any other pair, as the first root in log pressure of
  ``pair_contact_gap`` between the two tubes' directly solved profiles
  (Supp. E(1), "neighbouring tubes differing in width"), measured on the
  profiles' cubic Hermite interpolants -- the only direct solves of a
  prediction; they continue from solved states (``physics.rods.warm``) and are
  cached per pair type.

After contact, ``predict`` uses the rod model with contact by default
(:mod:`.contact_model`); :func:`junction_phi` below is the paper's reduced
model, kept for ``--contact-model reduced``: each junction angle is held at
its value at contact and joins the reduced model of Supp. E(3),
phi_reduced: cos(phi) = 1 / (1 + sqrt(pi^3 / P*)), which holds at large P*
(P* > 500 in the paper's FEM)::

    delta   = max(0, phi_contact - phi_reduced(P*_contact))
    phi(P*) = min(phi_contact, phi_reduced(P*) + delta * sqrt(P*_contact / P*))

With delta = 0 (the reduced law lies above phi_contact at contact) this is
min(phi_contact, phi_reduced): phi plateaus, then decreases. When the reduced
law is already below phi_contact at contact (r = 10: 45 deg against 40 deg),
plain min() would drop phi abruptly at first touch, although the contact
force starts from zero; the offset delta keeps phi continuous and fades like
the reduced law's own sqrt(pi^3/P*) term. Either way the curvature turns down
(grab then release). W_eff keeps its single-tube value.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal

from tubenet_cli.design.layout import Tube

__all__ = [
    "ContactFound",
    "SeamContact",
    "seam_contacts",
    "curl_sign",
    "junction_phi",
    "P_STAR_SEARCH",
]

P_STAR_SEARCH = (1.0, 1000.0)
"""P* range (of the wider tube of a pair) searched for first contact (scan, then a root)."""

_SCAN_PER_DECADE = 4  # pressures per decade of the first scan for a sign change of the gap
_LOG_P_TOL = 1e-7  # tolerance of the onset root in ln P (1e-7 relative on P)
_EPS = 2.220446049250313e-16


@dataclass(frozen=True)
class SeamContact:
    """First contact at one interior seam.

    Attributes:
        seam: seam index k (between tube k - 1 below and tube k above).
        pressure: gauge pressure of first contact, Pa; None when the
            neighbours do not touch up to ``searched_up_to``.
        phi_below, phi_above: junction angles of the two tubes at contact, rad.
        p_star_below, p_star_above: their P* at contact.
        method: ``"identical"`` (symmetry construction), ``"pair"``
            (bisection on direct profiles) or ``"failed"`` (solver error).
        searched_up_to: highest pressure examined, Pa (inf for the table).
    """

    seam: int
    pressure: float | None
    phi_below: float | None
    phi_above: float | None
    p_star_below: float | None
    p_star_above: float | None
    method: Literal["identical", "pair", "failed"]
    searched_up_to: float


@dataclass(frozen=True)
class ContactFound:
    """First contact of one pair type (the result of ``_identical`` / ``_pair``).

    Attributes:
        pressure: gauge pressure of first contact, Pa (None: no contact found).
        phis: junction angles of the two tubes at contact, rad (None, None without).
        p_stars: their P* at contact.
        method: "identical", "pair" or "failed".
        searched_up_to: highest pressure examined, Pa (inf for the table).
    """

    pressure: float | None
    phis: tuple[float | None, float | None]
    p_stars: tuple[float | None, float | None]
    method: Literal["identical", "pair", "failed"]
    searched_up_to: float

    @staticmethod
    def none(method: Literal["identical", "pair", "failed"], up_to: float) -> ContactFound:
        """No contact found (up to ``up_to`` Pa)."""
        return ContactFound(None, (None, None), (None, None), method, up_to)


def curl_sign(tube: Tube) -> int:
    """+1 if the tube curls towards recto (stiff face verso), -1 towards verso, 0 if symmetric."""
    face = tube.stiff_face
    return 0 if face is None else (1 if face == "verso" else -1)


def _tube_key(tube: Tube) -> tuple[float, float, float]:
    return (tube.width, tube.b_plus, tube.ratio)


def junction_phi(
    phi_free: float,
    p_star: float,
    phi_contact: float | None,
    p_star_contact: float | None,
    in_contact: bool,
) -> float:
    """Junction angle after the contact rule (module docstring), rad.

    Args:
        phi_free: single-tube junction angle at P*, rad.
        p_star: the tube's P*.
        phi_contact, p_star_contact: its junction angle and P* at first contact.
        in_contact: whether the seam is past first contact.
    """
    if not in_contact or phi_contact is None or p_star_contact is None:
        return phi_free
    from tubenet_cli.physics import post_contact_phi

    delta = max(0.0, phi_contact - post_contact_phi(p_star_contact))
    return min(phi_contact, post_contact_phi(p_star) + delta * math.sqrt(p_star_contact / p_star))


def seam_contacts(
    tubes: tuple[Tube, ...],
    seam_width: float,
    progress: Callable[[str], None] | None = None,
    up_to: float | None = None,
) -> tuple[SeamContact, ...]:
    """First contact at every interior seam of the network.

    Args:
        tubes: the design's tubes, bottom to top.
        seam_width: e_seam, m.
        progress: called with a short message before each (slow) pair search.
        up_to: search pairs of differing neighbours only up to this pressure, Pa
            (their ``searched_up_to``); None: over the whole ``P_STAR_SEARCH`` range.
    """
    found: dict[tuple, ContactFound] = {}
    result = []
    for k in range(1, len(tubes)):
        below, above = tubes[k - 1], tubes[k]
        s_below, s_above = curl_sign(below), curl_sign(above)
        identical = _tube_key(below) == _tube_key(above) and s_below == s_above
        same_side = s_below == s_above or 0 in (s_below, s_above)
        key: tuple[Any, ...]
        if identical:
            key = ("identical", _tube_key(below), seam_width)
        else:
            pair = sorted([_tube_key(below), _tube_key(above)])
            key = ("pair", pair[0], pair[1], seam_width, same_side, up_to)
        if key not in found:
            if identical:
                found[key] = _identical(below, seam_width)
            else:
                if progress is not None:
                    progress(f"contact search, seam {k}")
                first, second = (below, above) if _tube_key(below) == key[1] else (above, below)
                found[key] = _pair(first, second, seam_width, same_side, up_to)  # sorted order
        hit = found[key]
        phis, stars = hit.phis, hit.p_stars
        if key[0] == "pair" and _tube_key(below) != key[1]:  # stored in sorted order
            phis, stars = (phis[1], phis[0]), (stars[1], stars[0])
        result.append(
            SeamContact(
                k,
                hit.pressure,
                phis[0],
                phis[1],
                stars[0],
                stars[1],
                hit.method,
                hit.searched_up_to,
            )  # fmt: skip
        )
    return tuple(result)


def _identical(tube: Tube, seam_width: float) -> ContactFound:
    from tubenet_cli.physics import contact_onset

    onset = contact_onset(tube.ratio, seam_width / tube.width)
    if onset is None:
        return ContactFound.none("identical", math.inf)
    pressure = tube.pressure(onset.p_star)
    return ContactFound(
        pressure, (onset.phi, onset.phi), (onset.p_star, onset.p_star), "identical", math.inf
    )


def _pair(
    a: Tube, b: Tube, seam_width: float, same_side: bool, up_to: float | None = None
) -> ContactFound:
    """First contact of two different neighbours: scan, then a root of the smooth gap.

    The gap (``pair_contact_gap`` on the Hermite interpolants of both directly solved
    profiles) is evaluated on a log grid of ``_SCAN_PER_DECADE`` pressures per decade
    over ``P_STAR_SEARCH`` (the wider tube's P*); no contact when the gap is still
    positive at the top. The first sign change is then refined by Brent's method in
    ln P to ``_LOG_P_TOL``. Every direct solve continues from the nearest solved state
    below it (``physics.rods.warm``): one continuation per tube along increasing pressure.
    ``up_to`` (Pa) lowers the top of the search (``seam_contacts``).
    """
    from tubenet_cli.physics import SolverError, pair_contact_gap
    from tubenet_cli.physics.rods.roots import brentq
    from tubenet_cli.physics.rods.warm import warm_solver

    wide = a if a.width >= b.width else b
    lo, hi = wide.pressure(P_STAR_SEARCH[0]), wide.pressure(P_STAR_SEARCH[1])
    if up_to is not None:
        hi = max(min(hi, up_to), lo)
    top = hi
    solver_a, solver_b = warm_solver(a.ratio), warm_solver(b.ratio)

    def sections(pressure: float) -> tuple[Any, Any]:
        return solver_a.section(a.p_star(pressure)), solver_b.section(b.p_star(pressure))

    def gap(log_p: float) -> float:
        sa, sb = sections(math.exp(log_p))
        return pair_contact_gap(sa, a.width, sb, b.width, seam_width, same_side)

    try:
        count = max(2, math.ceil(math.log10(hi / lo) * _SCAN_PER_DECADE))
        grid = [math.log(lo) + (math.log(hi) - math.log(lo)) * i / count for i in range(count + 1)]
        grid[0], grid[-1] = math.log(lo), math.log(hi)
        # one continuation per tube through the whole scan, in increasing pressure
        solver_a.solutions([a.p_star(math.exp(g)) for g in grid])
        solver_b.solutions([b.p_star(math.exp(g)) for g in grid])
        gaps = [gap(g) for g in grid]
        if gaps[-1] > 0:
            return ContactFound.none("pair", top)
        if gaps[0] <= 0:  # touching from the start of the range
            sa, sb = sections(lo)
            return ContactFound(lo, (sa.phi, sb.phi), (a.p_star(lo), b.p_star(lo)), "pair", top)
        k = next(i for i, g in enumerate(gaps) if g <= 0)
        root = brentq(gap, grid[k - 1], grid[k], xtol=_LOG_P_TOL, rtol=4 * _EPS)
        pressure = math.exp(root)
        sa, sb = sections(pressure)
    except SolverError:
        return ContactFound.none("failed", lo)
    return ContactFound(
        pressure, (sa.phi, sb.phi), (a.p_star(pressure), b.p_star(pressure)), "pair", top
    )

"""Entry points: one cross-section, or a curve of them, from the table or by direct solve.

Policy: :func:`cross_section` answers from the shipped table (about 0.1 ms)
inside P* in [1e-3, 1e4], r in [1, 1000]; outside that range, or with
``direct=True`` or ``profile=True``, it solves by continuation (tens of ms),
which works for r >= 1 and 1e-6 <= P* (convergence verified up to P* = 1e4;
beyond it the solver tries and raises :class:`SolverError` if it fails).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from tubenet_cli.physics.derived import network_curvature
from tubenet_cli.physics.errors import SolverError
from tubenet_cli.physics.rods.continuation import continue_each, continue_to
from tubenet_cli.physics.rods.section import (
    CrossSection,
    Regime,
    from_solution,
    regime,
    sections_along,
)

__all__ = ["cross_section", "cross_sections", "section_curve", "table_sections"]


def _validate(p_star: float, ratio: float) -> None:
    if not (math.isfinite(p_star) and p_star > 0):
        raise SolverError(p_star, ratio, "P* must be a positive number")
    if not (math.isfinite(ratio) and ratio >= 1.0):
        raise SolverError(p_star, ratio, "r = B+/B- must be >= 1 (B+ is the stiffer sheet)")


def cross_section(
    p_star: float, ratio: float, *, direct: bool = False, profile: bool = False
) -> CrossSection:
    """Cross-section at P* = P W^3/B+ and r = B+/B- (see the module policy).

    Raises:
        SolverError: invalid input, or a direct solve that cannot reach the point.
    """
    p_star, ratio = float(p_star), float(ratio)
    _validate(p_star, ratio)
    # the table imported where read: a direct solve needs none of it (pathlib and the
    # spline evaluator, about 3 ms of `section --direct`'s start-up)
    from tubenet_cli.physics.tables import section_table as table

    if not (direct or profile) and table.in_table(p_star, ratio):
        return _tabled(p_star, ratio, table.query(p_star, ratio), regime(p_star, ratio))
    return from_solution(continue_to([p_star], ratio)[0], with_profile=True)


def section_curve(
    p_stars: Sequence[float] | np.ndarray,
    ratio: float,
    *,
    direct: bool = True,
    profile: bool = False,
    margin: bool = True,
    stiffness: bool = True,
) -> list[CrossSection]:
    """Cross-sections at every P* of ``p_stars`` (results in the given order).

    ``direct=True`` (default) runs one continuation through all points;
    ``direct=False`` reads the table where possible. ``margin=False`` skips the contact
    margin of the solved points, ``stiffness=False`` their rotational stiffness (NaN; a
    caller that reads no contact, no stiffness: the other figures are the same bits).
    """
    for p in p_stars:
        _validate(float(p), float(ratio))
    if not direct and not profile:
        return [cross_section(p, ratio) for p in p_stars]
    # each run of points turned into sections as it is solved (same numbers: sections_along)
    solved = continue_each(p_stars, ratio, torque_tangent=stiffness)
    return sections_along(
        solved, len(p_stars), with_profile=profile, margin=margin, stiffness=stiffness
    )


def cross_sections(
    p_stars: Sequence[float] | np.ndarray, ratios: Sequence[float] | np.ndarray
) -> list[CrossSection]:
    """:func:`cross_section` at every (P*_k, r_k), the table points in one vectorised query.

    Same values as one :func:`cross_section` call per point (to round-off); points
    outside the table are solved directly, one by one.
    """
    p = np.asarray(p_stars, dtype=float).ravel()
    r = np.broadcast_to(np.asarray(ratios, dtype=float), p.shape).ravel()
    for pk, rk in zip(p.tolist(), r.tolist(), strict=True):
        _validate(pk, rk)
    from tubenet_cli.physics.tables import section_table as table

    inside = table.in_table_arrays(p, r)
    out: list[CrossSection | None] = [None] * p.size
    if np.any(inside):
        v = table.query_arrays(p[inside], r[inside])
        cols = {name: v[name].tolist() for name in ("phi", "w_eff", "h_eff", "stiffness")}
        margins = v["contact_margin"].tolist()
        for j, k in enumerate(np.nonzero(inside)[0].tolist()):
            pk, rk, phi, w_eff = float(p[k]), float(r[k]), cols["phi"][j], cols["w_eff"][j]
            out[k] = CrossSection(
                p_star=pk,
                ratio=rk,
                phi=phi,
                w_eff=w_eff,
                h_eff=cols["h_eff"][j],
                kappa0=network_curvature(phi, w_eff),
                stiffness=cols["stiffness"][j],
                contact_margin=margins[j],
                regime=regime(pk, rk),
                profile=None,
                source="table",
            )
    for k in np.nonzero(~inside)[0].tolist():
        out[k] = cross_section(float(p[k]), float(r[k]))
    return [sec for sec in out if sec is not None]


def _tabled(p_star: float, ratio: float, v: Mapping[str, float], kind: Regime) -> CrossSection:
    """The :class:`CrossSection` of the table's values ``v`` at (P*, r), regime ``kind``."""
    return CrossSection(
        p_star=p_star,
        ratio=ratio,
        phi=v["phi"],
        w_eff=v["w_eff"],
        h_eff=v["h_eff"],
        kappa0=network_curvature(v["phi"], v["w_eff"]),
        stiffness=v["stiffness"],
        contact_margin=v["contact_margin"],
        regime=kind,
        profile=None,
        source="table",
    )


def table_sections(p_stars: Sequence[float] | np.ndarray, ratio: float) -> list[CrossSection]:
    """:func:`cross_section` at every P* of one r, to the bit (the table's one-point
    interpolation, batched: :func:`.section_table.query_many`; points outside the table
    solved directly, one by one)."""
    stars = [float(p) for p in p_stars]
    ratio = float(ratio)
    for p in stars:
        _validate(p, ratio)
    from tubenet_cli.physics.tables import section_table as table  # where read, as above

    inside = [k for k, p in enumerate(stars) if table.in_table(p, ratio)]
    out: list[CrossSection | None] = [None] * len(stars)
    kind = {k: regime(stars[k], ratio) for k in inside}
    for k, v in zip(inside, table.query_many([stars[k] for k in inside], ratio), strict=True):
        out[k] = _tabled(stars[k], ratio, v, kind[k])
    return [
        sec if sec is not None else cross_section(p, ratio)
        for sec, p in zip(out, stars, strict=True)
    ]

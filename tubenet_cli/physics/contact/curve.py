"""Cross-section of a tube between identical neighbours, with contact (Supp. C + E + F).

:func:`contact_curve` answers, for every P*, the rod model with unilateral
contact against the mirror wall of :mod:`.bvp`: before the onset it is
the contact-free :class:`.CrossSection` (``in_contact`` False, every
``*_with_contact`` value equal to the free one); after it, the contact
solution followed by continuation from the onset (:mod:`.path`).

Policy: solved directly here. With ``table=True`` (and no ``profile`` or ``opening``)
the points are read from the contact-branch table (:mod:`tubenet_cli.physics.tables.contact_table`, through :mod:`.tabled`) when it
covers all of them (time per query and error against direct solves: bench/RESULTS.md,
measured by bench/contact_bench.py); ``predict`` and ``section --contact`` use it by
default (:mod:`tubenet_cli.network.contact_model`) and solve directly outside it.

Units: lengths over W, forces over B+/W^2 (per unit tube length; the total wall
force F_c on one side of the tube), torques over B+/W, stiffnesses K* over
B+/W (as ``CrossSection.stiffness``), angles in rad.

Stiffness with contact (Supp. F with contact): K_contact* = dM*/dphi at M* = 0
of the contact solution under the junction point torque M* (exact linear
response from the Newton Jacobian; the mirror symmetry holds under the
symmetric torque). A torque in the opening direction (M* < 0, phi smaller)
lowers F_c; at M*_open it reaches 0 and the neighbours separate; beyond,
the response is the contact-free K_eff. ``opening_angle`` is
phi(0) - phi(M*_open) > 0 (rad); M*_open(P*) is followed along its own branch
from the onset (:mod:`.opening`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Any, Literal

import numpy as np

from tubenet_cli.physics.api import cross_section, table_sections
from tubenet_cli.physics.contact import path as cp
from tubenet_cli.physics.contact.onset import contact_onset
from tubenet_cli.physics.contact.opening import Opening, find_openings
from tubenet_cli.physics.contact.pieces import PieceFailure, T, X, Y, dense_piece
from tubenet_cli.physics.derived import network_curvature
from tubenet_cli.physics.errors import SolverError
from tubenet_cli.physics.rods.continuation import continue_to
from tubenet_cli.physics.rods.section import CrossSection, Source, seam_coordinates

__all__ = [
    "ContactSection",
    "SectionKind",
    "contact_curve",
    "contact_section",
    "contact_state",
    "onset_solution",
    "opening_angles",
    "PENETRATION_TOL",
]

SectionKind = Literal["none", "point", "segment"]
"""No contact (the free section), or the :data:`.bvp.ContactKind` of the contact."""

PENETRATION_TOL = 1e-8  # W: allowed crossing of the wall on the dense check
FORCE_TOL = 1e-8  # B+/W^2: allowed negative contact force


@dataclass(frozen=True)
class ContactSection:
    """Tube between identical neighbours at (P*, r, e_seam/W) (units: module docstring).

    Attributes:
        free: the contact-free :class:`.CrossSection` at the same (P*, r).
        in_contact: the tubes touch (F_c > 0).  kind: "none", "point" or "segment".
        phi, w_eff, h_eff, kappa0: as in :class:`.CrossSection`, with contact.
        contact_length: length of the contact segment / W (0 for a point or none).
        contact_force: F_c, total wall force on one side, B+/W^2 per unit length.
        end_forces: point forces at the segment ends (F1, F2), or (F_c,) for a point.
        stiffness: K* with contact (K_contact*), or the free K_eff* when not touching.
        opening_torque, opening_angle: M*_open (< 0) and phi(0) - phi(M*_open), rad;
            None when not in contact.
        onset_p_star: P* at which the contact starts (None: none up to 1e4).
        penetration: max over both rods of u - e/(2W) on the dense solution (<= 0).
        junction_t: T+ + T- at the junction (0 by the force balance; a check).
        rods: (x, y) arrays of the stiff and the soft rod, mid point to junction (None
            for a free section read from the table).
        junction: (x_j, y_j) of the junction, units of W (y measured from y+(0) = 0).
        contact_xy: the contact point, or both ends of the segment, (x, y) over W.
        residual, nodes: collocation residual and node count (0 when not in contact).
        source: "direct" (solved) or "table" (:mod:`tubenet_cli.physics.tables.contact_table`; no profile, no
            end forces, no opening angle).
    """

    p_star: float
    ratio: float
    seam_ratio: float
    free: CrossSection
    in_contact: bool
    kind: SectionKind
    phi: float
    w_eff: float
    h_eff: float
    kappa0: float
    contact_length: float
    contact_force: float
    end_forces: tuple[float, ...]
    stiffness: float
    opening_torque: float | None
    opening_angle: float | None
    onset_p_star: float | None
    penetration: float
    junction_t: float
    rods: tuple[tuple[np.ndarray, np.ndarray], ...] | None
    junction: tuple[float, float] | None = None
    contact_xy: tuple[tuple[float, float], ...] = ()
    residual: float = math.nan
    nodes: int = 0
    source: Source = "direct"


def _dense(state: cp.PathState) -> list[np.ndarray]:
    return [
        dense_piece(piece, y, state.q, state.p_star)[1]
        for piece, y in zip(state.system.pieces, state.sol.states, strict=True)
    ]


def _from_state(
    state: cp.PathState, free: CrossSection, onset: float, opened: Opening | None
) -> ContactSection:
    dense = _dense(state)
    plus, m1, m2 = state.sol.states
    seen = cp.observables(state)
    xj, yj = float(plus[X, -1]), float(plus[Y, -1])
    pen = -math.inf
    for y in dense:
        u, _ = seam_coordinates(y[X], y[Y], xj, yj, seen.phi)
        pen = max(pen, float(np.max(u)) - state.a)
    ends: tuple[float, ...]
    if state.kind == "segment":
        ends = (float(-m1[T, -1]), float(state.q[2]))
        length = float(state.q[1] - state.q[0])
    else:
        ends, length = (float(state.q[1]),), 0.0
    force = state.force
    if pen > PENETRATION_TOL or min(ends) < -FORCE_TOL:
        raise SolverError(
            state.p_star,
            state.ratio,
            f"contact solution violates complementarity (penetration {pen:.2e} W, "
            f"end forces {ends}): configuration not modelled",
        )
    m_open = a_open = None
    if opened is not None:
        m_open, a_open = opened.torque, seen.phi - opened.phi
    rods = ((np.concatenate([dense[0][X]]), np.concatenate([dense[0][Y]])),
            (np.concatenate([dense[1][X], dense[2][X]]), np.concatenate([dense[1][Y], dense[2][Y]])))  # fmt: skip
    return ContactSection(
        p_star=state.p_star, ratio=state.ratio, seam_ratio=2 * state.a, free=free,
        in_contact=True, kind=state.kind, phi=seen.phi, w_eff=seen.w_eff,
        h_eff=seen.h_eff, kappa0=network_curvature(seen.phi, seen.w_eff),
        contact_length=length, contact_force=force, end_forces=ends, stiffness=seen.stiffness,
        opening_torque=m_open, opening_angle=a_open, onset_p_star=onset, penetration=pen,
        junction_t=float(plus[T, -1] + m2[T, -1]), rods=rods, junction=(xj, yj),
        contact_xy=tuple((float(m[X, k]), float(m[Y, k])) for m, k in
                         ((m1, -1), (m2, 0))[: 2 if state.kind == "segment" else 1]),
        residual=state.sol.residual,
        nodes=sum(y.shape[1] for y in state.sol.states),
    )  # fmt: skip


def _free_result(free: CrossSection, seam_ratio: float, onset: float | None) -> ContactSection:
    rods = None
    if free.profile is not None:
        pr = free.profile
        rods = ((pr.x_plus, pr.y_plus), (pr.x_minus, pr.y_minus))
    return ContactSection(
        p_star=free.p_star, ratio=free.ratio, seam_ratio=seam_ratio, free=free,
        in_contact=False, kind="none", phi=free.phi, w_eff=free.w_eff, h_eff=free.h_eff,
        kappa0=free.kappa0, contact_length=0.0, contact_force=0.0, end_forces=(),
        stiffness=free.stiffness, opening_torque=None, opening_angle=None,
        onset_p_star=onset, penetration=free.contact_margin - 0.5 * seam_ratio,
        junction_t=0.0, rods=rods,
        junction=None if rods is None else (float(rods[0][0][-1]), float(rods[0][1][-1])),
    )  # fmt: skip


@lru_cache(maxsize=64)
def onset_solution(ratio: float, seam_ratio: float, refine: float = 1.0) -> cp.PathState | None:
    """The point-contact solution at the discrete onset (F_c = 0), or None: no contact up to
    P* = 1e4 (cached; the start of the contact and opening branches)."""
    est = contact_onset(ratio, seam_ratio)
    if est is None:
        return None
    free = continue_to([est.p_star], ratio, refine=refine)[0]
    try:
        return cp.onset_state(cp.start_from_free(free, 0.5 * seam_ratio, refine))
    except PieceFailure as exc:
        raise SolverError(est.p_star, ratio, f"contact onset not converged ({exc})") from exc


def contact_curve(
    p_stars: Sequence[float] | np.ndarray,
    ratio: float,
    seam_ratio: float = 0.0,
    *,
    direct: bool = False,
    profile: bool = False,
    opening: bool = True,
    refine: float = 1.0,
    free: Sequence[CrossSection] | None = None,
    table: bool = False,
) -> list[ContactSection]:
    """Sections with contact at every P* (any order), r = ``ratio``, e_seam/W = ``seam_ratio``.

    ``direct``/``profile`` are passed to :func:`.cross_section` for the free part, unless
    the free sections at the same P* are given as ``free``. ``opening=False`` skips the
    opening torque and angle (one continuation of the opening branch from the onset,
    :mod:`.opening`). ``table=True``: read the contact table where it answers
    (module policy).

    Raises:
        SolverError: a point cannot be solved, or violates complementarity.
    """
    if not (math.isfinite(seam_ratio) and seam_ratio >= 0):
        raise SolverError(math.nan, ratio, "e_seam/W must be a number >= 0")
    ratio, seam_ratio = float(ratio), float(seam_ratio)
    if table and not (direct or profile or opening) and refine == 1.0:
        found = _from_table(p_stars, ratio, seam_ratio, free)
        if found is not None:
            return found
    start = onset_solution(ratio, seam_ratio, float(refine))
    onset = None if start is None else start.p_star
    out: list[ContactSection | None] = [None] * len(p_stars)
    above = [float(p) for p in p_stars if onset is not None and float(p) > onset]
    openings = dict(zip(above, find_openings(start, above), strict=True)) if opening else {}
    state = start
    for k in sorted(range(len(p_stars)), key=lambda i: float(p_stars[i])):
        p = float(p_stars[k])
        free_k = (
            free[k] if free is not None else cross_section(p, ratio, direct=direct, profile=profile)
        )
        if state is None or onset is None or p <= onset:
            out[k] = _free_result(free_k, seam_ratio, onset)
            continue
        state = cp.advance(state, p)
        if state.force <= 0.0:  # the contact has released again
            out[k] = _free_result(free_k, seam_ratio, onset)
            continue
        out[k] = _from_state(state, free_k, onset, openings.get(p))
    return [c for c in out if c is not None]


def opening_angles(
    p_stars: Sequence[float], ratio: float, seam_ratio: float, phi: Sequence[float]
) -> list[tuple[float, float] | None]:
    """(M*_open, opening angle phi - phi_open) at every P*, given phi with contact there.

    For points whose junction angle with contact ``phi`` comes from elsewhere (the
    contact table); M*_open and phi_open solved directly by
    :func:`.opening.find_openings`. None: not in contact, or not found.
    """
    start = onset_solution(float(ratio), float(seam_ratio), 1.0)
    if start is None:
        return [None] * len(p_stars)
    found = find_openings(start, [float(p) for p in p_stars])
    return [
        None if o is None else (o.torque, float(ph) - o.phi)
        for o, ph in zip(found, phi, strict=True)
    ]


def _from_table(
    p_stars: Sequence[float] | np.ndarray,
    ratio: float,
    seam_ratio: float,
    free: Sequence[CrossSection] | None,
) -> list[ContactSection] | None:
    """All points from the contact table (:func:`.tabled.branch`), or None if it cannot answer one of them."""
    from tubenet_cli.physics.contact import tabled

    values = tabled.branches([float(p) for p in p_stars], ratio, seam_ratio)
    if any(v is None for v in values):
        return None
    frees = free if free is not None else table_sections(p_stars, ratio)  # as cross_section
    out = []
    for k, (p, v) in enumerate(zip(p_stars, values, strict=True)):
        assert v is not None
        sec = frees[k]
        onset = v["onset_p_star"]
        if "phi" not in v:
            out.append(replace(_free_result(sec, seam_ratio, onset), source="table"))
            continue
        length = max(v["contact_length"], 0.0)
        out.append(
            ContactSection(
                p_star=float(p),
                ratio=ratio,
                seam_ratio=seam_ratio,
                free=sec,
                in_contact=True,
                kind="segment" if length > 1e-6 else "point",
                phi=v["phi"],
                w_eff=v["w_eff"],
                h_eff=v["h_eff"],
                kappa0=network_curvature(v["phi"], v["w_eff"]),
                contact_length=length,
                contact_force=v["contact_force"],
                end_forces=(),
                stiffness=v["stiffness"],
                opening_torque=None,
                opening_angle=None,
                onset_p_star=onset,
                penetration=math.nan,
                junction_t=math.nan,
                rods=None,
                source="table",
            )  # fmt: skip
        )
    return out


def contact_section(
    p_star: float, ratio: float, seam_ratio: float = 0.0, **kw: Any
) -> ContactSection:
    """One point of :func:`contact_curve`."""
    return contact_curve([p_star], ratio, seam_ratio, **kw)[0]


def contact_state(
    p_star: float, ratio: float, seam_ratio: float, *, refine: float = 1.0
) -> cp.PathState | None:
    """The raw contact solution (pieces, parameters) at P*, or None before the onset."""
    start = onset_solution(float(ratio), float(seam_ratio), float(refine))
    if start is None or p_star <= start.p_star:
        return None
    return cp.advance(start, float(p_star))

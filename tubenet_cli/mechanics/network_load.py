"""Design x pressure x forces -> LoadResult: the inflated network under an end load (SI).

The chain and its springs: ``chain_model.py``; equilibria: ``equilibrium.py``.

Frames. ``pull``: the first outer edge (seam 0) at the origin, the last one
on the +x axis, the force F pulling it along +x. ``cantilever``: the first
tube clamped, its outer edge at the origin and its chord along +x; the force
at the last outer edge at ``direction`` from +x (counter-clockwise). y is the
recto side of the flat network (a turn > 0 bends towards +y). Self-weight:
gravity g at ``gravity`` (angle from +x of the same frame).

Figures: span (|r_n - r_0|), extension (span - span at F = 0), the
linear stiffness dF/dx at F -> 0 (x = the end displacement along the force),
B_eff per unit tube length by the Supp. F traction-test inversion
(``elastica.py``), the work of the force along the quasi-static path (the
change of stored plus gravity energy, exact for dead loads), and for ``pull``
the force at which the span is back to a fraction of the flat length.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from shapely.geometry import LineString

from tubenet_cli.design.layout import Design
from tubenet_cli.mechanics.chain_model import (
    G,
    LoadError,
    SeamSpringInfo,
    network_chain,
    seam_springs,
)
from tubenet_cli.mechanics.elastica import b_eff_from_slope
from tubenet_cli.mechanics.equilibrium import (
    Case,
    Chain,
    Equilibrium,
    Loading,
    follow,
    linear_response,
    solve_path,
)
from tubenet_cli.mechanics.springs import SeamSprings
from tubenet_cli.notices import (
    B_EFF_ONE_WAY,
    B_EFF_OPEN,
    CHAIN_CROSSES,
    PULLED_STRAIGHT,
    SELF_WEIGHT,
    STRAIGHT_ALONG_LOAD,
    STROKE_UNREACHABLE,
    Notice,
)

__all__ = [
    "G",
    "LoadError",
    "SeamSpringInfo",
    "LoadRow",
    "LoadResult",
    "seam_springs",
    "network_chain",
    "load_network",
    "span_under_load",
    "STRAIGHT",
    "straight_from",
    "with_straight_note",
]


@dataclass(frozen=True)
class LoadRow:
    """The network at one force.

    Attributes:
        force: F, N. span: end-to-end distance, m. extension: span - span(F = 0), m.
        tip: (x, y) of the loaded end, m. seam_turns: rad. opened_seams: seam numbers
        whose contact has opened. work: work of the force from F = 0, J.
        energy: elastic energy stored in the seams (0 at rest), J.
        stroke: flat length - span, m (what a lifter lifts this load by).
        displacement: displacement of the loaded end along the force since F = 0, m
            (pull: the extension; the x of the linear stiffness dF/dx).
        vertices: (n + 1, 2) seam positions, m.
    """

    force: float
    span: float
    extension: float
    tip: tuple[float, float]
    seam_turns: tuple[float, ...]
    opened_seams: tuple[int, ...]
    work: float
    energy: float
    stroke: float
    displacement: float
    vertices: np.ndarray


@dataclass(frozen=True)
class LoadResult:
    """A design under load at one pressure (see the module docstring for frames).

    Attributes:
        design, pressure (Pa), case, direction (rad), gravity (rad or None).
        rows: one per force, in the order given.
        rest_span: span at F = 0, m. flat_length: sum of W, m.
        arc_length: sum of W_eff, m. tube_length: m. mass: kg or None.
        kappa0: mean network curvature, 1/m.
        linear_stiffness: dF/dx at F -> 0, N/m (None for a straight chain).
        b_eff: Supp. F B_eff per unit tube length, N*m (None when undefined).
        b_eff_seams: sum of seam spacings / sum of 1/K_seam, N*m (per unit length).
        stroke_fraction, stroke_force: target span / flat length, force to reach it (N).
        seams: the seam springs used. notes: notes on the model, as coded notices
            (``notices.LOAD_CODES``, worded by ``notices.describe``).
    """

    design: str
    pressure: float
    case: Case
    direction: float
    gravity: float | None
    rows: tuple[LoadRow, ...]
    rest_span: float
    flat_length: float
    arc_length: float
    tube_length: float
    mass: float | None
    kappa0: float
    linear_stiffness: float | None
    b_eff: float | None
    b_eff_seams: float | None
    stroke_fraction: float | None
    stroke_force: float | None
    seams: tuple[SeamSpringInfo, ...]
    notes: tuple[Notice, ...]


def _loading(case: Case, direction: float, gravity: float | None) -> Loading:
    if case not in ("pull", "cantilever"):
        raise LoadError(f"unknown case {case!r}: use pull or cantilever")
    d = (1.0, 0.0) if case == "pull" else (math.cos(direction), math.sin(direction))
    g = (0.0, 0.0) if gravity is None else (G * math.cos(gravity), G * math.sin(gravity))
    return Loading(case, d, g)


def _row(
    eq: Equilibrium, base: Equilibrium, springs: SeamSprings, flat: float, along: tuple
) -> LoadRow:
    tip = eq.vertices[-1] - eq.vertices[0]
    span = float(np.hypot(*tip))
    base_span = float(np.hypot(*(base.vertices[-1] - base.vertices[0])))
    opened = tuple(int(k) + 1 for k in np.flatnonzero(springs.opened(eq.turns)))
    work = (eq.spring_energy + eq.gravity_energy) - (base.spring_energy + base.gravity_energy)
    return LoadRow(
        force=eq.force,
        span=span,
        extension=span - base_span,
        tip=(float(tip[0]), float(tip[1])),
        seam_turns=tuple(float(t) for t in eq.turns),
        opened_seams=opened,
        work=float(work),
        energy=eq.spring_energy,
        stroke=flat - span,
        displacement=float(np.dot(eq.vertices[-1] - base.vertices[-1], along)),
        vertices=eq.vertices,
    )


def _stroke_force(chain: Chain, loading: Loading, base: Equilibrium, target: float):
    """Smallest force whose span reaches ``target`` (m); 0 if already, None if unreachable."""
    span = lambda eq: float(np.hypot(*(eq.vertices[-1] - eq.vertices[0])))  # noqa: E731
    if span(base) >= target:
        return 0.0
    if target >= float(chain.chords.sum()) * (1 - 1e-12):
        return None
    slope, _ = linear_response(chain, loading, base)
    lo, hi, state = 0.0, None, base
    force = (target - span(base)) / slope if slope > 0 else 1.0
    for _ in range(200):
        state = follow(chain, loading, state, force)
        gap = span(state) - target
        if abs(gap) <= 1e-12 * chain.chords.sum():
            return force
        if gap < 0:
            lo = force
        else:
            hi = force
        slope, _ = linear_response(chain, loading, state)
        guess = force - gap / slope if slope > 0 else math.inf
        if hi is None:
            force = guess if math.isfinite(guess) and guess > force else 2.0 * force
        else:
            force = guess if lo < guess < hi else 0.5 * (lo + hi)
    return force


def load_network(
    design: Design,
    pressure: float,
    case: Case,
    forces: Sequence[float],
    *,
    direction: float = 0.0,
    self_weight: bool = False,
    gravity: float = -0.5 * math.pi,
    stroke_fraction: float | None = None,
) -> LoadResult:
    """The network at ``pressure`` (Pa) under every force (N, >= 0), in the order given.

    Args:
        design: the validated design.
        pressure: gauge pressure, Pa.
        case: ``"pull"`` or ``"cantilever"``.
        forces: end forces, N.
        direction: cantilever force direction, rad from the clamped chord.
        self_weight: add the weight of the sheets and patches.
        gravity: direction of gravity in the load frame, rad (default -y).
        stroke_fraction: pull only; the span / flat length to reach.

    Raises:
        LoadError: missing areal densities, undefined geometry, or no equilibrium.
    """
    from tubenet_cli.mechanics.equilibrium import ConvergenceError

    chain, state, infos, notes = network_chain(design, pressure, self_weight=self_weight)
    if chain.n < 2:
        raise LoadError("a single tube has no seam that could bend: nothing to load")
    loading = _loading(case, direction, gravity if self_weight else None)
    flat = float(sum(t.width for t in design.network.tubes))
    try:
        path = solve_path(chain, loading, [0.0, *forces])
        base, solved = path[0], path[1:]
        slope, _ = linear_response(chain, loading, base)
        stroke_force = None
        if stroke_fraction is not None:
            if case != "pull":
                raise LoadError("a stroke fraction needs the pull case")
            stroke_force = _stroke_force(chain, loading, base, stroke_fraction * flat)
            if stroke_force is None:
                straight = float(chain.chords.sum() / flat)
                notes.append(Notice(STROKE_UNREACHABLE, threshold=straight, value=stroke_fraction))
        arc = float(chain.chords.sum())
        kappa0 = state.chain.mean_curvature
        b_eff = _b_eff(chain, arc, kappa0, design.network.length, notes)
    except ConvergenceError as error:
        raise LoadError(str(error)) from None
    except (np.linalg.LinAlgError, FloatingPointError):
        raise LoadError(
            "no equilibrium found: the chain's stiffness is singular at this pressure (seams"
            " without bending stiffness to resist the load); try a lower pressure"
        ) from None
    rows = tuple(_row(eq, base, chain.springs, flat, loading.direction) for eq in solved)
    crossing = [r.force for r in rows if chain.n > 2 and not LineString(r.vertices).is_simple]
    if crossing and not state.chain.closed:
        notes.append(Notice(CHAIN_CROSSES, count=len(crossing), value=min(crossing)))
    stiff = slope * float(np.max(chain.springs.k_contact, initial=0.0)) > 1e-12 * arc**2
    if not stiff:
        notes.append(Notice(STRAIGHT_ALONG_LOAD))
    spacing = 0.5 * (chain.chords[:-1] + chain.chords[1:])
    with np.errstate(divide="ignore"):
        compliance = float(np.sum(1.0 / chain.springs.k_contact))
    if self_weight:
        mass = float(chain.masses.sum())  # type: ignore[union-attr]
        notes.append(Notice(SELF_WEIGHT, value=mass, angle=gravity))
    return LoadResult(
        design=design.name,
        pressure=pressure,
        case=case,
        direction=direction if case == "cantilever" else 0.0,
        gravity=gravity if self_weight else None,
        rows=rows,
        rest_span=float(np.hypot(*(base.vertices[-1] - base.vertices[0]))),
        flat_length=flat,
        arc_length=float(chain.chords.sum()),
        tube_length=design.network.length,
        mass=float(chain.masses.sum()) if chain.masses is not None else None,
        kappa0=kappa0,
        linear_stiffness=1.0 / slope if stiff and slope > 0 else None,
        b_eff=b_eff,
        b_eff_seams=float(spacing.sum()) / compliance / design.network.length
        if math.isfinite(compliance)
        else None,
        stroke_fraction=stroke_fraction,
        stroke_force=stroke_force,
        seams=infos,
        notes=tuple(notes),
    )


def _b_eff(chain: Chain, arc: float, kappa0: float, tube_length: float, notes: list[Notice]):
    """Supp. F B_eff per unit tube length from the chain's traction test, N*m, or None."""
    rest = chain.springs.rest
    k = kappa0 * arc
    if chain.n < 2 or not (np.all(rest > 0) or np.all(rest < 0)):
        notes.append(Notice(B_EFF_ONE_WAY))
        return None
    if abs(k) >= 2.0 * math.pi:
        notes.append(Notice(B_EFF_OPEN))
        return None
    bare = Chain(chain.chords, chain.springs)
    pull = Loading("pull")
    (base,) = solve_path(bare, pull, [0.0])
    slope, _ = linear_response(bare, pull, base)
    return b_eff_from_slope(slope, arc, kappa0) / tube_length


def span_under_load(
    design: Design, pressure: float, case: Case, force: float, direction: float = 0.0
) -> float:
    """Span of the network (m) at ``pressure`` (Pa) under ``force`` (N); no self-weight.

    ``direction`` (rad) is the cantilever force direction from the clamped chord.
    For design targets (issue 11): a pure function of its arguments.
    """
    return load_network(design, pressure, case, [force], direction=direction).rows[0].span


STRAIGHT = 0.01
"""A chain within this fraction of its rest slack (arc length - rest span) of its arc
length is straight: more force changes nothing the model knows (seams and sheets are
not modelled to stretch or fail)."""


def straight_from(result: LoadResult) -> float | None:
    """The smallest force (N) of ``result`` at which the chain is straight, or None."""
    slack = result.arc_length - result.rest_span
    if slack <= 0:
        return None
    straight = [r.force for r in result.rows if r.span >= result.arc_length - STRAIGHT * slack]
    return min(straight) if straight else None


def with_straight_note(result: LoadResult) -> LoadResult:
    """``result`` with a ``pulled-straight`` note from the first force at which the chain is
    straight (:func:`straight_from`), where the model stops meaning anything; else itself."""
    import dataclasses

    force = straight_from(result)
    if force is None:
        return result
    note = Notice(PULLED_STRAIGHT, threshold=result.arc_length, value=force)
    return dataclasses.replace(result, notes=(*result.notes, note))

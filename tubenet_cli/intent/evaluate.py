"""Targets against a prediction: achieved value, normalised miss, margin (SI).

Each target is measured on ``predict_network`` at its pressure (one call for
all targets of a design), from the same figures ``tubenet predict`` prints:

- ``radius`` 1/|kappa mean|, ``curvature`` kappa mean (signed), ``end_to_end``
  and ``shrink_ratio`` L/L0 of the chain of chords (``network.chain``), rolled
  where the network curls past a full turn (``mechanics.roll_up``);
- ``profile``: RMS (and max) distance from the wanted points, best rigidly
  aligned, to the centre line (``intent.align``);
- ``helix``: radius and pitch of the target's zone;
- ``first_contact``: the lowest first-contact pressure over the seams;
- ``load``: the span under the end force, ``mechanics.span_under_load`` (the
  chain and seam springs of ``tubenet load``).

Normalised miss m = |achieved - wanted| / tolerance (profile: RMS /
tolerance; helix: the larger of its two), met when m <= 1; margin =
tolerance - |achieved - wanted|, in the target's units (> 0: inside).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from tubenet_cli.design.layout import Design
from tubenet_cli.design.targets import Quantity, Target
from tubenet_cli.network.chain import ChainShape
from tubenet_cli.network.predict import NetworkPrediction, PressureState, predict_network

__all__ = [
    "TargetResult",
    "MEASURES",
    "evaluate_targets",
    "targets_prediction",
    "measure_targets",
    "measure",
    "residuals",
    "worst_miss",
]

UNREACHED = 1e3
"""Normalised miss of a quantity that does not exist (no contact, flat network)."""


@dataclass(frozen=True)
class TargetResult:
    """One target measured on a prediction.

    Attributes:
        target: the target.
        achieved: the achieved value, SI (helix: (radius, pitch); profile: RMS
            distance); None when it does not exist (no contact, a flat network).
        miss: normalised miss (<= 1: met).
        margin: tolerance - |error|, SI (helix: the smaller of the two).
        max_distance: largest aligned distance of a profile, m.
        in_contact: seams in contact at the target's pressure.
        residuals: signed normalised errors (profile: distances / (tol sqrt(n))),
            whose sum of squares the optimiser minimises.
        curvature: network mean curvature at the target's pressure, 1/m.
        pose: a profile's alignment (theta rad, shift x, y m).
    """

    target: Target
    achieved: float | tuple[float, float] | None
    miss: float
    margin: float
    max_distance: float | None = None
    in_contact: int = 0
    residuals: tuple[float, ...] = field(default=(), repr=False)
    curvature: float | None = None
    pose: tuple[float, float, float] | None = None

    @property
    def ok(self) -> bool:
        """The target is met."""
        return self.miss <= 1.0


def _state(prediction: NetworkPrediction, pressure: float) -> PressureState:
    return min(prediction.states, key=lambda s: abs(s.pressure - pressure))


def _scalar(target: Target, achieved: float | None) -> TargetResult:
    tol = target.tolerance
    if achieved is None or not math.isfinite(achieved):
        return TargetResult(target, None, UNREACHED, -math.inf, residuals=(UNREACHED,))
    error = achieved - target.value
    return TargetResult(
        target, achieved, abs(error) / tol, tol - abs(error), residuals=(error / tol,)
    )


Pose = Sequence[float] | None
Measure = Callable[[Target, PressureState, Pose], TargetResult]


def _chain_figure(figure: Callable[[ChainShape], float | None]) -> Measure:
    """A scalar target read off the chain of chords at the target's pressure."""
    return lambda target, state, pose: _scalar(target, figure(state.chain))


def _profile(target: Target, state: PressureState, pose: Pose) -> TargetResult:
    from tubenet_cli.intent.align import align_profile, moved, point_polyline_distances

    points = np.asarray(target.points)
    vertices = state.chain.vertices
    pose_found: tuple[float, float, float]
    if pose is None:
        fit = align_profile(points, vertices)
        distances, pose_found = fit.distances, (fit.theta, float(fit.shift[0]), float(fit.shift[1]))
    else:
        distances = point_polyline_distances(moved(points, np.asarray(pose)), vertices)
        pose_found = (float(pose[0]), float(pose[1]), float(pose[2]))
    tol = target.tolerance
    rms = float(np.sqrt(np.mean(distances**2)))
    scaled = distances / (tol * math.sqrt(len(distances)))
    return TargetResult(
        target,
        rms,
        rms / tol,
        tol - rms,
        float(distances.max()),
        residuals=tuple(scaled),
        pose=pose_found,
    )


def _helix(target: Target, state: PressureState, pose: Pose) -> TargetResult:
    helix = dict(state.helices).get(target.zone or "")
    if helix is None or not math.isfinite(helix.radius) or not math.isfinite(helix.pitch):
        return TargetResult(target, None, UNREACHED, -math.inf, residuals=(UNREACHED, UNREACHED))
    wanted = target.helix
    errors = (helix.radius - wanted.radius, helix.pitch - wanted.pitch)
    tols = target.tolerances
    misses = [abs(e) / t for e, t in zip(errors, tols, strict=True)]
    return TargetResult(
        target,
        (helix.radius, helix.pitch),
        max(misses),
        min(t - abs(e) for e, t in zip(errors, tols, strict=True)),
        residuals=tuple(e / t for e, t in zip(errors, tols, strict=True)),
    )


MEASURES: dict[Quantity, Measure] = {
    "radius": _chain_figure(lambda c: c.radius if c.mean_curvature != 0 else None),
    "curvature": _chain_figure(lambda c: c.mean_curvature),
    "end_to_end": _chain_figure(lambda c: c.end_to_end),
    "shrink_ratio": _chain_figure(lambda c: c.shrink_ratio),
    "profile": _profile,
    "helix": _helix,
}
"""How each quantity measured at one pressure is read off the prediction there
(``first_contact`` is over all pressures, ``load`` on the load model, ``cone_angle``
and ``height`` on the cone: ``intent.radial_targets``)."""


def _first_contact(target: Target, prediction: NetworkPrediction) -> TargetResult:
    found = prediction.first_contact
    if found is None and prediction.contacts:  # no contact up to the searched pressure
        reach = max(c.searched_up_to for c in prediction.contacts)
        miss = max((reach - target.value) / target.tolerance, 0.0) + UNREACHED
        return TargetResult(target, None, miss, -math.inf, residuals=(miss,))
    return _scalar(target, found)


def measure(
    target: Target, prediction: NetworkPrediction, pose: Sequence[float] | None = None
) -> TargetResult:
    """One target on a prediction that contains its pressure.

    Args:
        pose: for a profile, use this alignment (theta, x, y) instead of the best one
            (the optimiser fits the pose together with the design).
    """
    if target.quantity == "first_contact":
        return _first_contact(target, prediction)
    assert target.pressure is not None
    state = _state(prediction, target.pressure)
    result = MEASURES[target.quantity](target, state, pose)
    if target.quantity == "helix" and result.achieved is None:
        return result  # no helix in that zone: no contact count or curvature reported
    touching = sum(s.in_contact for s in state.seams)
    return dataclasses.replace(result, in_contact=touching, curvature=state.chain.mean_curvature)


def evaluate_targets(
    design: Design,
    targets: Sequence[Target] | None = None,
    *,
    contact: bool = True,
    poses: dict[int, Sequence[float]] | None = None,
    contact_model: str = "rod",
) -> tuple[TargetResult, ...]:
    """Every target of ``design`` measured on ``predict_network`` at the targets' pressures.

    Args:
        design: the design (its ``targets`` unless ``targets`` is given).
        contact: passed to ``predict_network`` (False: contact-free, for the
            optimiser's inner loop; a ``first_contact`` target always uses contact).
        poses: fixed alignments of profile targets, by target index (see ``measure``).
        contact_model: passed to ``predict_network`` (``predict --contact-model``).
    """
    chosen = tuple(design.targets if targets is None else targets)
    if not chosen:
        return ()
    prediction = targets_prediction(design, chosen, contact=contact, contact_model=contact_model)
    return measure_targets(design, chosen, prediction, poses)


def targets_prediction(
    design: Design, chosen: Sequence[Target], *, contact: bool = True, contact_model: str = "rod"
) -> NetworkPrediction:
    """The prediction ``evaluate_targets`` measures ``chosen`` (not empty) on, rolled where
    the network would pass through itself: a function of the design and these arguments
    only (the poses are not in it), so a caller may keep it for several poses."""
    pressures = sorted({t.pressure for t in chosen if t.pressure is not None})
    first = any(t.quantity == "first_contact" for t in chosen)
    prediction = predict_network(
        design,
        pressures or [1.0],
        contact=contact or first,
        contact_up_to=None if first or not pressures else pressures[-1],
        contact_model=contact_model,
    )
    return _rolled(prediction, design, contact_model)


def measure_targets(
    design: Design,
    chosen: Sequence[Target],
    prediction: NetworkPrediction,
    poses: dict[int, Sequence[float]] | None = None,
) -> tuple[TargetResult, ...]:
    """``chosen`` measured on their :func:`targets_prediction` (poses: see ``measure``)."""
    poses = poses or {}
    return tuple(
        _load(t, design) if t.quantity == "load" else measure(t, prediction, poses.get(t.index))
        for t in chosen
    )


def _rolled(prediction: NetworkPrediction, design: Design, contact_model: str) -> NetworkPrediction:
    """The prediction with the rolled shape where the network would pass through itself."""
    from tubenet_cli.mechanics.roll_up import roll_up

    return roll_up(prediction, design, contact_model, first=False)


def _load(target: Target, design: Design) -> TargetResult:
    """A load target: the span under the force (``tubenet load``'s model)."""
    from tubenet_cli.mechanics import LoadError, span_under_load

    assert target.load is not None and target.pressure is not None
    case, force, direction = target.load
    try:
        span = span_under_load(design, target.pressure, case, force, direction)
    except LoadError:
        return TargetResult(target, None, UNREACHED, -math.inf, residuals=(UNREACHED,))
    return _scalar(target, span)


def residuals(results: Sequence[TargetResult]) -> np.ndarray:
    """All signed normalised residuals of the results, concatenated."""
    return np.array([r for res in results for r in res.residuals], dtype=float)


def worst_miss(results: Sequence[TargetResult]) -> float:
    """The largest normalised miss (0 with no targets)."""
    return max((r.miss for r in results), default=0.0)

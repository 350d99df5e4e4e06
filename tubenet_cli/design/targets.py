"""Targets resolved to SI: what ``predict``, ``validate --targets`` and ``design`` check.

A :class:`Target` is one ``targets[i]`` entry of the file
(``tubenet_cli.design.target_spec``) with its values in SI and its tolerance
made absolute: ``tolerance`` is the allowed |achieved - wanted| (for a
profile, the allowed RMS distance, m; a percentage of a profile is taken of
the wanted polyline's length).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from tubenet_cli.design.resolve import Finding
from tubenet_cli.design.target_spec import (
    RADIAL_QUANTITIES,
    Quantity,
    TargetSpec,
    parse_tolerance,
)

__all__ = [
    "Target",
    "resolve_targets",
    "UNITS",
    "LoadCase",
    "Quantity",
    "Point",
    "HelixWanted",
    "Wanted",
]

LoadCase = Literal["pull", "cantilever"]
"""The load case of a load target (``tubenet load --case``)."""

UNITS: dict[Quantity, tuple[str, float]] = {
    "radius": ("mm", 1e3),
    "end_to_end": ("mm", 1e3),
    "profile": ("mm", 1e3),
    "helix": ("mm", 1e3),
    "curvature": ("1/m", 1.0),
    "first_contact": ("kPa", 1e-3),
    "shrink_ratio": ("", 1.0),
    "load": ("mm", 1e3),
    "cone_angle": ("deg", 180.0 / math.pi),
    "height": ("mm", 1e3),
}
"""Display unit and factor from SI, per quantity (tables and JSON)."""


Point = tuple[float, float]
"""(x, y) of a profile point, m."""


@dataclass(frozen=True)
class HelixWanted:
    """A helix target's wanted radius and pitch, m."""

    radius: float
    pitch: float


Wanted = float | HelixWanted | tuple[Point, ...]
"""What a target wants, by quantity: a float (SI) for every scalar quantity, a
:class:`HelixWanted` for ``helix``, the points for ``profile``."""


@dataclass(frozen=True)
class Target:
    """One target of the design.

    Attributes:
        index: position in ``targets``.
        name: label (``targets[i]`` when none is given).
        quantity: ``radius``, ``curvature``, ``profile``, ``helix``, ``shrink_ratio``,
            ``end_to_end`` or ``first_contact``.
        pressure: gauge pressure, Pa (None for ``first_contact``).
        wanted: SI value (radius m, curvature 1/m, end_to_end m, first_contact Pa,
            shrink_ratio 1, load span m, cone_angle rad, height m), read as
            :attr:`value`; for ``helix`` a :class:`HelixWanted` (:attr:`helix`); for
            ``profile`` the points ((x, y), ...), m (:attr:`points`).
        tolerance: allowed |achieved - wanted| in SI (helix: per component, as
            ``tolerances``); for ``profile`` the allowed RMS distance, m.
        tolerances: per compared component (helix: radius, pitch; else one).
        tolerance_text: the tolerance as written.
        zone: zone of a helix target (None: the only pitched zone).
        load: a load target's (case, force N, direction rad); ``wanted`` is the span, m.
    """

    index: int
    name: str
    quantity: Quantity
    pressure: float | None
    wanted: Wanted
    tolerances: tuple[float, ...]
    tolerance_text: str
    zone: str | None = None
    load: tuple[LoadCase, float, float] | None = None

    @property
    def tolerance(self) -> float:
        """The (first) absolute tolerance, SI."""
        return self.tolerances[0]

    @property
    def value(self) -> float:
        """The wanted value of a scalar quantity (not ``helix`` or ``profile``), SI."""
        assert isinstance(self.wanted, float), f"a {self.quantity} target has no scalar value"
        return self.wanted

    @property
    def helix(self) -> HelixWanted:
        """The wanted radius and pitch of a ``helix`` target, m."""
        assert isinstance(self.wanted, HelixWanted), f"a {self.quantity} target is no helix"
        return self.wanted

    @property
    def points(self) -> tuple[Point, ...]:
        """The wanted points of a ``profile`` target, m."""
        assert isinstance(self.wanted, tuple), f"a {self.quantity} target has no points"
        return self.wanted


def _polyline_length(points: list[tuple[float, float]]) -> float:
    return sum(math.dist(a, b) for a, b in zip(points[:-1], points[1:], strict=True))


def resolve_targets(
    specs: list[TargetSpec], zones: list[tuple[str, float]], layout: str = "strips"
) -> tuple[tuple[Target, ...], list[Finding]]:
    """Targets in SI, with findings for what the schema alone cannot see.

    Args:
        specs: the validated ``targets`` entries.
        zones: (name, pitch angle in rad) of every zone of the design.
    """
    out: list[Target] = []
    findings: list[Finding] = []
    for i, spec in enumerate(specs):
        quantity = spec.quantity
        if (quantity in RADIAL_QUANTITIES) != (layout == "radial"):
            message = (
                f"a {quantity} target needs `network.layout: radial` (a cone)"
                if layout != "radial"
                else f"a radial layout takes {' and '.join(RADIAL_QUANTITIES)} targets only"
            )
            findings.append(Finding(("targets", i, quantity), message))
            continue
        value, relative = parse_tolerance(spec.tolerance, quantity)
        wanted: Wanted
        zone = None
        if quantity == "profile":
            assert spec.profile is not None
            points = tuple(spec.profile.points_m())
            wanted = points
            bad = [k for k, xy in enumerate(points) if not all(map(math.isfinite, xy))]
            if bad:
                findings.append(
                    Finding(
                        ("targets", i, "profile", "points", bad[0]),
                        f"point {bad[0]} is {list(spec.profile.points[bad[0]])}: "  # type: ignore[union-attr]
                        "every point needs finite x and y (no .nan, no .inf)",
                    )
                )
                continue
            scales = [_polyline_length(list(points))]
            if scales[0] <= 0:
                findings.append(Finding(("targets", i, "profile"), "the profile has no length"))
                continue
        elif quantity == "helix":
            helix = spec.helix
            assert helix is not None
            wanted = HelixWanted(helix.radius, helix.pitch)
            scales = [helix.radius, helix.pitch]
            pitched = [name for name, alpha in zones if alpha != 0.0]
            zone = helix.zone
            if zone is None and len(pitched) != 1:
                findings.append(
                    Finding(
                        ("targets", i, "helix"),
                        "a helix target needs a `zone` when the design has "
                        f"{'no' if not pitched else len(pitched)} pitched zones",
                    )
                )
                continue
            if zone is not None and zone not in pitched:
                findings.append(
                    Finding(
                        ("targets", i, "helix", "zone"),
                        f"no pitched zone named {zone!r} (pitched zones: "
                        f"{', '.join(pitched) or 'none'})",
                    )
                )
                continue
            zone = zone or pitched[0]
        elif quantity == "load":
            assert spec.load is not None
            wanted, scales = spec.load.span, [spec.load.span]
        else:
            wanted = float(getattr(spec, quantity))
            scales = [abs(wanted)]
        tolerances = tuple(value * s if relative else value for s in scales)
        if relative and quantity == "curvature" and wanted == 0:
            findings.append(
                Finding(
                    ("targets", i, "tolerance"),
                    "a percentage of a zero curvature is zero: give the tolerance in 1/m",
                )
            )
            continue
        text = spec.tolerance if isinstance(spec.tolerance, str) else f"{spec.tolerance:g}"
        if quantity != "curvature" and any(t >= w for t, w in zip(tolerances, scales, strict=True)):
            findings.append(
                Finding(
                    ("targets", i, "tolerance"),
                    f"a tolerance of {text} is as large as the wanted value itself: any network"
                    " meets this target; give a tighter one (such as '2 %')",
                    "warning",
                )
            )
        load = (
            (spec.load.case, spec.load.force, spec.load.direction)
            if spec.load is not None
            else None
        )
        out.append(
            Target(
                i,
                spec.name or f"targets[{i}]",
                quantity,
                spec.pressure,
                wanted,
                tolerances,
                text,
                zone,
                load,
            )
        )
    return tuple(out), findings

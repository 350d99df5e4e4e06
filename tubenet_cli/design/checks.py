"""Semantic checks of a resolved Design that need no geometry.

Each check returns findings (key path, message, severity) in words a maker
understands; the loader points them at lines. Geometry (airtightness, bed
fit) is checked by ``tubenet_cli.fabrication.airtight``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

from tubenet_cli.design.layout import Design, Tube
from tubenet_cli.design.materials import library
from tubenet_cli.design.resolve import Finding
from tubenet_cli.notices import OUTSIDE_MODEL, SHORT, Notice, describe

__all__ = [
    "check_design",
    "pressure_range_findings",
    "length_ratio_warning",
    "model_range_findings",
    "tip_fits",
    "narrowest_width",
    "TIP_MARGIN",
    "MIN_SLENDER_LENGTH",
    "RATIO_RANGE",
    "P_STAR_RANGE",
    "STIFFNESS_RANGE",
]

MIN_SLENDER_LENGTH = 10.0  # L/W: the cross-section model assumes L/W > 10 (Supp. C)
RATIO_RANGE = (1.0, 1000.0)  # r = B+/B- covered by the cross-section model and table
P_STAR_RANGE = (1e-3, 1e4)  # P* = P W^3 / B+ covered by the model
STIFFNESS_RANGE = (1e-6, 1.0)
"""Plausible B of a sheet or laminate, N*m: from a 20 um film (about 1 uN*m) to a
1 mm plastic plate (about 0.3 N*m); the paper's sheets are 0.2-4 mN*m (Methods)."""

TIP_MARGIN = 1e-7
"""m (0.1 um): how far above :func:`narrowest_width` the design search keeps a free width,
so that a candidate's unit conversions and rounding never bring it under the rule."""


def tip_fits(width: float, seam_width: float, tip_diameter: float) -> bool:
    """The iron-tip rule, its one home: a tube of ``width`` between seams of ``seam_width``
    leaves ``width - seam_width`` for the tip to pass, at least ``tip_diameter`` (all m).
    ``validate`` refuses tubes that break it."""
    return width - seam_width >= tip_diameter


def narrowest_width(seam_width: float, tip_diameter: float) -> float:
    """The narrowest width :func:`tip_fits` allows, m; the design search raises a free
    width's lower bound to this plus :data:`TIP_MARGIN`."""
    return tip_diameter + seam_width


Rule = Callable[[Tube], bool]
Message = Callable[[list[Tube]], str]


def _short(length: float, tubes: list[Tube]) -> Notice | None:
    """The L/W < 10 rule (Supp. C) on these tubes; ``value`` is L/W of the widest."""
    hit = [t.index for t in tubes if length < MIN_SLENDER_LENGTH * t.width]
    if not hit:
        return None
    widest = max(t.width for t in tubes if t.index in hit)
    return Notice(SHORT, tubes=tuple(hit), threshold=MIN_SLENDER_LENGTH, value=length / widest)


def length_ratio_warning(design: Design) -> Notice | None:
    """The tubes shorter than 10 widths (the model assumes L/W > 10), or None.

    The one home of the rule: ``validate`` words it per zone, ``predict``
    reports it once per run (code ``short-tubes``).
    """
    return _short(design.network.length, list(design.network.tubes))


def _tube_path(design: Design, index: int) -> tuple[Any, ...]:
    zones = design.network.zones
    tube = design.network.tubes[index]
    if len(zones) == 1 and zones[0].name == "main":
        return ("network", "tubes")
    zi = next(i for i, z in enumerate(zones) if z.name == tube.zone)
    return ("network", "zones", zi, "tubes")


def _groups(design: Design) -> Iterator[tuple[tuple[Any, ...], list[int]]]:
    """Tubes grouped by their key path (one message per group, not per tube)."""
    seen: dict[tuple[Any, ...], list[int]] = {}
    for tube in design.network.tubes:
        seen.setdefault(_tube_path(design, tube.index), []).append(tube.index)
    yield from seen.items()


def _span(indices: list[int]) -> str:
    return f"tube {indices[0]}" if len(indices) == 1 else f"tubes {indices[0]}-{indices[-1]}"


def _other(face: str) -> str:
    return "verso" if face == "recto" else "recto"


def _tube_rules(design: Design) -> list[tuple[Rule, str, Message]]:
    """(applies to a tube, severity, message about the tubes it applies to)."""
    net, rig = design.network, design.rig
    some_curl = any(t.stiff_face is not None for t in net.tubes)
    mm = 1e3
    return [
        (
            lambda t: not tip_fits(t.width, net.seam_width, rig.tip_diameter),
            "error",
            lambda ts: (
                f"width {min(t.width for t in ts) * mm:.3g} mm leaves less than the iron "
                f"tip ({rig.tip_diameter * mm:.3g} mm) between seams of {net.seam_width * mm:.3g} mm"
            ),
        ),
        (
            lambda t: _short(net.length, [t]) is not None,
            "warning",
            lambda ts: describe(_short(net.length, ts) or Notice(SHORT), subject=False),
        ),
        (
            lambda t: some_curl and t.stiff_face is None,
            "warning",
            lambda ts: "both faces equally stiff (B+ = B-): these tubes will not curl",
        ),
        (
            lambda t: t.patch is not None and t.stiff_face not in (None, t.patch.face),
            "warning",
            lambda ts: (
                f"the patch on the {ts[0].patch.face} leaves that face softer "
                f"({ts[0].b_minus * mm:.4g} mN*m) than the {_other(ts[0].patch.face)} sheet "
                f"({ts[0].b_plus * mm:.4g} mN*m): B+ is on the {_other(ts[0].patch.face)}, so the "
                "tube curls towards the patch, not away from it"
            ),
        ),
    ]


def _stiffness_path(design: Design, tube: Tube) -> tuple[Any, ...]:
    """The key that sets this tube's B+/B-: its zone's patch, else the sheets."""
    if tube.patch is None:
        return ("sheets",)
    if tube.patch.key:
        return (
            "patches",
            tube.patch.key,
            *(("measured_stiffness",) if tube.patch.measured else ()),
        )
    return (*_tube_path(design, tube.index)[:-1], "stiffening", "patch")


def model_range_findings(design: Design) -> list[Finding]:
    """Stiffness ratios beyond the cross-section model and implausible B values.

    Warnings for ``validate``; ``predict`` refuses them as errors (the solver
    is not asked outside its range, Supp. C: r from 1 to 1000).
    """
    out: list[Finding] = []
    seen: set[tuple[Any, ...]] = set()
    lo, hi = STIFFNESS_RANGE
    for tube in design.network.tubes:
        path = _stiffness_path(design, tube)
        if path in seen:
            continue
        if tube.patch is None:
            source = "the two sheets"
        else:
            how = "measured_stiffness" if tube.patch.measured else "laminate estimate"
            source = f"the {how} of patch {tube.patch.key or tube.patch.material.name!r}"
        for b, face in ((tube.b_recto, "recto"), (tube.b_verso, "verso")):
            if not lo <= b <= hi:
                seen.add(path)
                out.append(
                    Finding(
                        path,
                        f"tube {tube.index}: the {face} face's B = {b * 1e3:.4g} mN*m from "
                        f"{source} is implausible (sheets and laminates lie within "
                        f"{lo * 1e3:g}..{hi * 1e3:g} mN*m; it makes B+/B- = {tube.ratio:.3g},"
                        f" the model covers 1..{RATIO_RANGE[1]:g}): check the value and its unit",
                        "warning",
                        OUTSIDE_MODEL,
                    )
                )
                break
        if path not in seen and tube.ratio > RATIO_RANGE[1]:
            seen.add(path)
            out.append(
                Finding(
                    path,
                    f"tube {tube.index}: B+/B- = {tube.ratio:.4g} from {source} is beyond the "
                    f"cross-section model's range (1..{RATIO_RANGE[1]:g})",
                    "warning",
                    OUTSIDE_MODEL,
                )
            )
    return out


def pressure_range_findings(
    design: Design, pressures: Sequence[float], path: tuple[str | int, ...], where: str = ""
) -> list[Finding]:
    """A warning for each pressure beyond the model's P* range, however it was given,
    after the limits of ``pressure_limits`` (too many, below P* = 1e-6: errors; above
    1 MPa: a warning).

    The one check for the design's ``pressures`` (values and sweep), ``-p`` and
    a sweep alike: ``path`` locates it (``("pressures",)`` in the file), ``where``
    names its origin in the message (``"--pressure "``).
    """
    from tubenet_cli.design.pressure_limits import pressure_findings

    tubes = design.network.tubes
    out = pressure_findings(design, pressures, path)  # too many, too low, implausible
    if any(f.severity == "error" for f in out):
        return out
    for p in pressures:
        high = [t for t in tubes if t.p_star(p) > P_STAR_RANGE[1]]
        if high:
            out.append(
                Finding(
                    path,
                    f"{where}{p / 1e3:.4g} kPa gives P* = "
                    f"{max(t.p_star(p) for t in high):.3g} on "
                    f"{_span([t.index for t in high])}, beyond the model's "
                    f"P* <= {P_STAR_RANGE[1]:g}: the numbers there are extrapolated",
                    "warning",
                )
            )
    return out


def check_design(design: Design, catalog: Mapping[str, Any] | None = None) -> list[Finding]:
    """All geometry-free checks: widths vs seams and tip, L/W, symmetry, model range.

    ``catalog``: materials by name (default: the library), for the weldability check.
    """
    findings: list[Finding] = model_range_findings(design)
    tubes = design.network.tubes
    rules = _tube_rules(design)
    for path, group in _groups(design):
        members = [tubes[i] for i in group]
        for applies, severity, message in rules:
            hit = [t for t in members if applies(t)]
            if hit:
                text = f"{_span([t.index for t in hit])}: {message(hit)}"
                findings.append(Finding(path, text, severity))
    if all(t.stiff_face is None for t in tubes):
        findings.append(
            Finding(
                ("sheets",),
                "both sheets are equally stiff and no tube carries a "
                "patch: the network inflates flat (phi = 0)",
                "warning",
            )
        )
    findings += pressure_range_findings(design, design.pressures, ("pressures",))
    for face, sheet in (("recto", design.recto), ("verso", design.verso)):
        entry = (library() if catalog is None else catalog).get(sheet.name)
        if entry is not None and not entry.weldable:
            findings.append(
                Finding(
                    ("sheets", face),
                    f"{sheet.name} is not heat-sealable (a "
                    "stiffening-patch material): seams may not hold",
                    "warning",
                )
            )
    return findings

"""Semantic checks of a resolved Design that need no geometry.

Each check returns findings (key path, message, severity) in words a maker
understands; the loader points them at lines. Geometry (airtightness, bed
fit) is checked by ``tubenet_cli.fabrication.airtight``.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from tubenet_cli.design.layout import Design
from tubenet_cli.design.materials import library
from tubenet_cli.design.resolve import Finding

__all__ = ["check_design", "MIN_SLENDER_LENGTH", "RATIO_RANGE", "P_STAR_RANGE"]

MIN_SLENDER_LENGTH = 10.0  # L/W: the cross-section model assumes L/W > 10 (Supp. C)
RATIO_RANGE = (1.0, 1000.0)  # r = B+/B- covered by the cross-section model and table
P_STAR_RANGE = (1e-3, 1e4)  # P* = P W^3 / B+ covered by the model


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


def check_design(design: Design) -> list[Finding]:
    """All geometry-free checks: widths vs seams and tip, L/W, symmetry, model range."""
    findings: list[Finding] = []
    net, rig = design.network, design.rig
    tubes = net.tubes
    for path, group in _groups(design):
        members = [tubes[i] for i in group]
        narrow = [t for t in members if t.width - net.seam_width < rig.tip_diameter]
        if narrow:
            w = min(t.width for t in narrow)
            findings.append(
                Finding(
                    path,
                    f"{_span([t.index for t in narrow])}: width "
                    f"{w * 1e3:.3g} mm leaves less than the iron tip "
                    f"({rig.tip_diameter * 1e3:.3g} mm) between seams of "
                    f"{net.seam_width * 1e3:.3g} mm",
                )
            )
        short = [t for t in members if net.length < MIN_SLENDER_LENGTH * t.width]
        if short:
            w = max(t.width for t in short)
            findings.append(
                Finding(
                    path,
                    f"{_span([t.index for t in short])}: length "
                    f"{net.length * 1e3:.4g} mm is under 10 widths "
                    f"({w * 1e3:.3g} mm): the model assumes L/W > 10, expect "
                    "end effects",
                    "warning",
                )
            )
        symmetric = [t for t in members if t.stiff_face is None]
        if symmetric and len(symmetric) < len(tubes):
            findings.append(
                Finding(
                    path,
                    f"{_span([t.index for t in symmetric])}: both faces "
                    "equally stiff (B+ = B-): these tubes will not curl",
                    "warning",
                )
            )
        reversed_ = [t for t in members if t.patch and t.stiff_face not in (None, t.patch.face)]
        if reversed_:
            t = reversed_[0]
            other = "verso" if t.patch.face == "recto" else "recto"  # type: ignore[union-attr]
            findings.append(
                Finding(
                    path,
                    f"{_span([t.index for t in reversed_])}: the patch on the "
                    f"{t.patch.face} leaves that face softer ({t.b_minus * 1e3:.4g} mN*m) than "  # type: ignore[union-attr]
                    f"the {other} sheet ({t.b_plus * 1e3:.4g} mN*m): B+ is on the {other}, so "
                    f"the tube curls towards the patch, not away from it",
                    "warning",
                )
            )
        steep = [t for t in members if t.ratio > RATIO_RANGE[1]]
        if steep:
            r = max(t.ratio for t in steep)
            findings.append(
                Finding(
                    path,
                    f"{_span([t.index for t in steep])}: B+/B- = {r:.4g} is "
                    f"beyond the model's range (<= {RATIO_RANGE[1]:g})",
                    "warning",
                )
            )
    if all(t.stiff_face is None for t in tubes):
        findings.append(
            Finding(
                ("sheets",),
                "both sheets are equally stiff and no tube carries a "
                "patch: the network inflates flat (phi = 0)",
                "warning",
            )
        )
    for p in design.pressures:
        high = [t for t in tubes if t.p_star(p) > P_STAR_RANGE[1]]
        if high:
            findings.append(
                Finding(
                    ("pressures",),
                    f"{p / 1e3:.4g} kPa gives P* = "
                    f"{max(t.p_star(p) for t in high):.3g} on "
                    f"{_span([t.index for t in high])}, beyond the model's "
                    f"P* <= {P_STAR_RANGE[1]:g}",
                    "warning",
                )
            )
    for face, sheet in (("recto", design.recto), ("verso", design.verso)):
        entry = library().get(sheet.name)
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

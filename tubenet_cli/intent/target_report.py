"""Targets as rows, JSON and comment lines; why an infeasible goal is infeasible.

Units: lengths mm, curvature 1/m, pressure kPa, shrink ratio dimensionless
(``design.targets.UNITS``). JSON numbers carry full precision; table cells
and comments are rounded to 4 significant digits.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from tubenet_cli.design.errors import Problem
from tubenet_cli.design.goal import Goal
from tubenet_cli.design.targets import UNITS, HelixWanted, Quantity, Target
from tubenet_cli.intent.evaluate import UNREACHED, TargetResult
from tubenet_cli.units import display, scaled

__all__ = [
    "TARGET_HEADERS",
    "target_rows",
    "targets_to_dicts",
    "header_comment",
    "with_header",
    "missed_problems",
    "infeasible_problems",
]

TARGET_HEADERS = ("target", "P (kPa)", "wanted", "achieved", "margin", "ok")

Achieved = float | tuple[float, float]
"""An achieved value that exists (``TargetResult.achieved`` not None)."""


def _g(x: float) -> str:
    return f"{x:.4g}"


def _scale(target: Target) -> tuple[str, float]:
    return UNITS[target.quantity]


def _with_unit(value: float, target: Target) -> str:
    unit, factor = _scale(target)
    return f"{_g(scaled(value, factor))} {unit}".strip()


def _tol(target: Target) -> str:
    text = target.tolerance_text.strip()
    return text if text.endswith("%") else _with_unit(target.tolerance, target)


def _wanted_profile(target: Target) -> str:
    return f"{len(target.points)} pts, RMS ≤ {_with_unit(target.tolerance, target)}"


def _wanted_helix(target: Target) -> str:
    h = target.helix
    return f"R {_with_unit(h.radius, target)}, pitch {_with_unit(h.pitch, target)} ± {_tol(target)}"


def _wanted_load(target: Target) -> str:
    assert target.load is not None
    case, force, _ = target.load
    return f"span {_with_unit(target.value, target)} ± {_tol(target)} ({case}, {_g(force)} N)"


def _wanted_scalar(target: Target) -> str:
    return f"{_with_unit(target.value, target)} ± {_tol(target)}"


_WANTED: dict[Quantity, Callable[[Target], str]] = {
    "profile": _wanted_profile,
    "helix": _wanted_helix,
    "load": _wanted_load,
}
"""The wanted-value words of the quantities that are not one scalar (``_wanted_scalar``)."""


def wanted_text(target: Target) -> str:
    """The wanted value with its tolerance, rounded."""
    return _WANTED.get(target.quantity, _wanted_scalar)(target)


def _achieved_profile(result: TargetResult, achieved: Achieved) -> str:
    assert isinstance(achieved, float) and result.max_distance is not None
    target = result.target
    return f"RMS {_with_unit(achieved, target)}, max {_with_unit(result.max_distance, target)}"


def _achieved_helix(result: TargetResult, achieved: Achieved) -> str:
    assert isinstance(achieved, tuple)
    radius, pitch = achieved
    return f"R {_with_unit(radius, result.target)}, pitch {_with_unit(pitch, result.target)}"


def _achieved_scalar(result: TargetResult, achieved: Achieved) -> str:
    assert not isinstance(achieved, tuple)
    return _with_unit(float(achieved), result.target)


_ACHIEVED: dict[Quantity, Callable[[TargetResult, Achieved], str]] = {
    "profile": _achieved_profile,
    "helix": _achieved_helix,
}
"""The achieved-value words of the quantities that are not one scalar."""


def achieved_text(result: TargetResult) -> str:
    """The achieved value, rounded ("-" when it does not exist)."""
    target, achieved = result.target, result.achieved
    if achieved is None:
        return "none" if target.quantity == "first_contact" else "-"
    return _ACHIEVED.get(target.quantity, _achieved_scalar)(result, achieved)


def margin_text(result: TargetResult) -> str:
    """tolerance - |error|, rounded (negative: missed)."""
    if not math.isfinite(result.margin):
        return "-"
    return _with_unit(result.margin, result.target)


def _pressure(target: Target) -> str:
    return "-" if target.pressure is None else _g(target.pressure / 1e3)


def target_rows(results: tuple[TargetResult, ...]) -> tuple[tuple[str, ...], ...]:
    """One table row per target (``TARGET_HEADERS``)."""
    return tuple(
        (
            r.target.name,
            _pressure(r.target),
            f"{r.target.quantity.replace('_', ' ')} {wanted_text(r.target)}",
            achieved_text(r),
            margin_text(r),
            "yes" if r.ok else "NO",
        )
        for r in results
    )


def _si(value: Achieved | HelixWanted | None, factor: float) -> float | list[float | None] | None:
    if isinstance(value, HelixWanted):
        value = (value.radius, value.pitch)
    if isinstance(value, tuple):
        return [display(v, factor) for v in value]
    return display(None if value is None else float(value), factor)


def targets_to_dicts(results: tuple[TargetResult, ...]) -> list[dict[str, Any]]:
    """The ``targets`` list of ``predict --json`` (full precision, units in ``units``)."""
    out = []
    for r in results:
        t = r.target
        unit, factor = _scale(t)
        wanted = (
            None
            if t.quantity == "profile"
            else _si(t.helix if t.quantity == "helix" else t.value, factor)
        )
        out.append(
            {
                "target": t.index,
                "name": t.name,
                "quantity": t.quantity,
                "pressure_kpa": display(t.pressure, 1e-3),
                "units": unit,
                "wanted": wanted,
                "wanted_points_mm": (
                    [[scaled(x, 1e3), scaled(y, 1e3)] for x, y in t.points]
                    if t.quantity == "profile"
                    else None
                ),
                "tolerance": [scaled(v, factor) for v in t.tolerances]
                if t.quantity == "helix"
                else scaled(t.tolerance, factor),
                "achieved": _si(r.achieved, factor),
                "max_distance_mm": display(r.max_distance, 1e3),
                "margin": _si(r.margin, factor),
                "normalised_miss": r.miss if r.miss < UNREACHED else None,
                "seams_in_contact": r.in_contact,
                "ok": r.ok,
            }
        )
    return out


def header_comment(results: tuple[TargetResult, ...], goal_source: str, evaluations: int) -> str:
    """Comment lines for the top of a solved design: each target, achieved value, margin."""
    lines = [f"{HEADER_START}{goal_source} ({evaluations} candidates)."]
    for r in results:
        where = "" if r.target.pressure is None else f" at {_pressure(r.target)} kPa"
        lines.append(
            f"# {r.target.name}: {r.target.quantity}{where}: wanted {wanted_text(r.target)}; "
            f"achieved {achieved_text(r)}; margin {margin_text(r)}" + ("" if r.ok else " (MISSED)")
        )
    return "\n".join(lines) + "\n"


HEADER_START = "# Solved by `tubenet design` from "


def with_header(text: str, header: str) -> str:
    """``text`` under ``header``, replacing an earlier solve's header (re-solving a design).

    A leading ``# yaml-language-server`` line stays the first line.
    """
    lines = text.splitlines(keepends=True)
    first = lines[:1] if lines and lines[0].startswith("# yaml-language-server") else []
    rest = lines[len(first) :]
    if rest and rest[0].startswith(HEADER_START):
        rest = rest[1:]
        while rest and rest[0].startswith("# ") and "; achieved " in rest[0]:
            rest = rest[1:]
    return "".join(first) + header + "".join(rest)


def missed_problems(results: tuple[TargetResult, ...], goal: Goal) -> list[Problem]:
    """One located error per missed target (``validate --targets``)."""
    out = []
    for r in results:
        if r.ok:
            continue
        path = ("targets", r.target.index)
        line, col = goal.positions.locate(path)
        where = "" if r.target.pressure is None else f" at {_pressure(r.target)} kPa"
        out.append(
            Problem(
                goal.source,
                f"targets[{r.target.index}]",
                f"{r.target.quantity}{where} missed: wanted {wanted_text(r.target)}, "
                f"achieved {achieved_text(r)} (margin {margin_text(r)})",
                line,
                col,
            )
        )
    return out


CONTACT_CAPS: frozenset[Quantity] = frozenset({"radius", "curvature", "profile", "helix"})
"""The quantities whose reach contact between neighbours caps (their curvature)."""


def infeasible_problems(
    goal: Goal,
    solution: Any,
    alone: dict[int, TargetResult],
) -> list[Problem]:
    """Why each missed target is missed: nearest achievable value and what limits it.

    Args:
        goal: the goal.
        solution: the best :class:`tubenet_cli.intent.solve.Solution` found.
        alone: for missed targets, the result of meeting that target alone.
    """
    out = []
    limits = []
    for b in solution.bounds:
        if b.reason == "tip":
            limits.append(
                f"the iron tip ({_g(solution.design.rig.tip_diameter * 1e3)} mm) with "
                f"{_g(solution.design.network.seam_width * 1e3)} mm seams limits widths to "
                f">= {_g(solution.tip_width * 1e3)} mm ({b.param.key}, line {b.param.line})"
            )
        else:
            limits.append(
                f"{b.param.key} sits on its {b.side} bound {b.param.format(b.value)} "
                f"(line {b.param.line})"
            )
    tried = [
        f"{p.key} tried with every value ({p.describe().removeprefix('one of ')}, line {p.line})"
        for p in goal.free
        if not p.continuous
    ]
    for r in solution.results:
        if r.ok:
            continue
        reasons = list(limits)
        if r.in_contact and r.target.quantity in CONTACT_CAPS:
            ratios = sorted({round(t.ratio, 4) for t in solution.design.network.tubes})
            reasons.insert(
                0,
                f"{r.in_contact} seams touch at {_pressure(r.target)} kPa: contact caps "
                f"the curvature near {_g(abs(r.curvature or 0.0))} 1/m "
                f"for B+/B- = {', '.join(_g(x) for x in ratios)}",
            )
        solo = alone.get(r.target.index)
        if solo is not None and solo.ok:
            reasons.insert(
                0,
                f"alone it can be met (achieved {achieved_text(solo)}): it contradicts the "
                "other targets",
            )
        reasons += tried
        if not goal.free:
            reasons.append("the file has no free parameters")
        if not reasons:
            reasons.append("the model gives no closer value within the free ranges")
        line, col = goal.positions.locate(("targets", r.target.index))
        out.append(
            Problem(
                goal.source,
                f"targets[{r.target.index}]",
                f"cannot be met: wanted {wanted_text(r.target)}, nearest achievable "
                f"{achieved_text(r)}; limited by: " + "; ".join(reasons),
                line,
                col,
            )
        )
    return out

"""Pressures the model cannot answer, however they arrive.

The same findings for a design's ``pressures:`` and for ``predict -p`` / ``load -p``
(through ``checks.pressure_range_findings``, the one pressure check):

- more than 100 000 pressures (the largest sweep): an error;
- below P* = 1e-6 on some tube (``1e-12 Pa``) the cross-section solver cannot start
  (the axial forces are an O(P*^2) condition lost in round-off; physics.rods.continuation):
  an error that names the smallest pressure that works;
- what seams plausibly hold is ``fabrication.plausibility`` (a warning above 100 kPa).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from tubenet_cli.design.layout import Design
from tubenet_cli.design.resolve import Finding

__all__ = ["P_STAR_MIN", "MAX_PRESSURES", "pressure_findings", "lowest_pressure"]

P_STAR_MIN = 1e-6
"""The smallest P* = P W^3/B+ the solver starts from (``physics.rods.continuation.P_MIN``)."""

MAX_PRESSURES = 100_000
"""The most pressures one design (values and sweep together) or one ``-p`` list holds:
each costs a prediction and a JSON block of about 4 kB (streamed, row by row: the
memory is the prediction's, not the document's); a 100 000-step sweep is the largest
``pressures.sweep.steps`` the schema takes."""


def lowest_pressure(design: Design) -> float:
    """The smallest gauge pressure (Pa) at which every tube has P* >= :data:`P_STAR_MIN`."""
    return max(tube.pressure(P_STAR_MIN) for tube in design.network.tubes)


def pressure_findings(
    design: Design, pressures: Sequence[float], path: tuple[Any, ...] = ("pressures",)
) -> list[Finding]:
    """One finding per pressure the model cannot answer (see the module docstring)."""
    out: list[Finding] = []
    if len(pressures) > MAX_PRESSURES:
        out.append(
            Finding(
                path,
                f"{len(pressures)} pressures: one run predicts at most {MAX_PRESSURES} (about"
                " as many as a sweep's steps allow); use a sweep with fewer steps",
                "error",
            )
        )
        return out
    lowest = lowest_pressure(design)
    for p in pressures:
        if 0 < p < lowest:
            out.append(
                Finding(
                    path,
                    f"{p:.3g} Pa gives P* below {P_STAR_MIN:g} on some tube, where the model"
                    f" cannot start (the network is flat there): use at least {lowest:.3g} Pa",
                    "error",
                )
            )
    return out

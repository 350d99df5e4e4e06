"""Model-validity warnings of a network prediction, as :class:`~tubenet_cli.notices.Notice` codes.

The checks, not their wording (``tubenet_cli.notices.describe`` words them):

- ``slender-sheet``: the pressure is above a sheet's slenderness threshold
  (``physics.slender_pressure``, Supp. D), per tube and per sheet, so the
  report can say which sheet of which tubes, and from which threshold;
- ``tubes-touch``: neighbours in contact at some seams (Supp. E);
- ``network-closes``: the chain turns past a full turn;
- ``short-tubes`` (L/W under 10, Supp. C; the rule's one home is
  ``design.checks.length_ratio_warning``), ``thickness-unknown`` and
  ``contact-failed``, which hold for the whole run.

Units: pressures Pa.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

from tubenet_cli.design.layout import Design, Tube
from tubenet_cli.notices import (
    CLOSED,
    CONTACT,
    CONTACT_FAILED,
    NO_THICKNESS,
    SLENDER,
    Notice,
)

if TYPE_CHECKING:  # predict imports this module
    from tubenet_cli.network.predict import NetworkPrediction

__all__ = [
    "SheetLimit",
    "sheet_limits",
    "pressure_notices",
    "design_notices",
    "measured_faces",
    "with_measured_sheets",
]

SheetLimit = tuple[int, str, float]
"""(tube index, face 'recto'/'verso', slenderness threshold of that face's sheet, Pa)."""


def sheet_limits(tubes: Sequence[Tube]) -> tuple[SheetLimit, ...]:
    """The slenderness threshold of each face of each tube (faces of unknown thickness skipped).

    The rod model's own curvature (``physics.tables.slender_table``, docs/model.md "Slenderness").
    """
    from tubenet_cli.physics.tables.slender_table import model_face_limit

    out = []
    for t in tubes:
        for face, b, thick in (("recto", t.b_recto, t.t_recto), ("verso", t.b_verso, t.t_verso)):
            if thick is not None:
                sheet = "stiff" if b == t.b_plus else "soft"
                limit = model_face_limit(t.b_plus, t.b_minus, thick, t.width, sheet)
                out.append((t.index, face, limit))
    return tuple(out)


def pressure_notices(
    pressure: float,
    limits: Sequence[SheetLimit],
    touching: Sequence[int],
    closed: bool,
    first_touch: float | None = None,
) -> tuple[Notice, ...]:
    """Warnings that hold at one pressure (Pa): slender sheets, contact, closure.

    ``first_touch`` is the lowest first-contact pressure of the touching seams, Pa.
    """
    groups: dict[tuple[str, float], list[int]] = {}
    for tube, face, limit in limits:
        if pressure > limit:
            groups.setdefault((face, limit), []).append(tube)
    out = [
        Notice(SLENDER, tubes=tuple(ts), sheet=face, threshold=limit)
        for (face, limit), ts in sorted(groups.items(), key=lambda kv: (kv[1][0], kv[0][0]))
    ]
    if touching:
        out.append(Notice(CONTACT, seams=tuple(sorted(touching)), threshold=first_touch))
    if closed:
        out.append(Notice(CLOSED))
    return tuple(out)


def design_notices(
    design: Design, limits: Sequence[SheetLimit], failed_seams: Sequence[int]
) -> tuple[Notice, ...]:
    """Warnings that hold for the whole run: short tubes, unknown thickness, failed contact."""
    from tubenet_cli.design.checks import length_ratio_warning

    out = []
    short = length_ratio_warning(design)
    if short is not None:
        out.append(short)
    missing = sorted({t.index for t in design.network.tubes} - _complete(limits))
    if missing:
        out.append(Notice(NO_THICKNESS, tubes=tuple(missing)))
    if failed_seams:
        out.append(Notice(CONTACT_FAILED, seams=tuple(failed_seams)))
    return tuple(out)


def _complete(limits: Sequence[SheetLimit]) -> set[int]:
    faces: dict[int, int] = {}
    for tube, _, limit in limits:
        if math.isfinite(limit):
            faces[tube] = faces.get(tube, 0) + 1
    return {t for t, n in faces.items() if n == 2}


def measured_faces(design: Design) -> frozenset[str]:
    """The faces whose sheet is the user's own: not a library entry with its library values."""
    from tubenet_cli.design.materials import library

    catalog = library()
    out = set()
    for face, sheet in (("recto", design.recto), ("verso", design.verso)):
        entry = catalog.get(sheet.name)
        typical = (
            entry is not None
            and entry.bending_stiffness == sheet.bending_stiffness
            and entry.thickness == sheet.thickness
        )
        if not typical:
            out.add(face)
    return frozenset(out)


def with_measured_sheets(prediction: NetworkPrediction, design: Design) -> NetworkPrediction:
    """The prediction with each slender-sheet warning told whether its sheet was measured."""
    faces = measured_faces(design)

    def mark(notices: tuple[Notice, ...]) -> tuple[Notice, ...]:
        return tuple(
            dataclasses.replace(n, measured=n.sheet in faces) if n.code == SLENDER else n
            for n in notices
        )

    states = tuple(dataclasses.replace(s, warnings=mark(s.warnings)) for s in prediction.states)
    return dataclasses.replace(prediction, states=states, warnings=mark(prediction.warnings))

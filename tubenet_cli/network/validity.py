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

import math
from collections.abc import Sequence

from tubenet_cli.design.layout import Design, Tube
from tubenet_cli.notices import (
    CLOSED,
    CONTACT,
    CONTACT_FAILED,
    NO_THICKNESS,
    SLENDER,
    Notice,
)

__all__ = ["SheetLimit", "sheet_limits", "pressure_notices", "design_notices"]

SheetLimit = tuple[int, str, float]
"""(tube index, face 'recto'/'verso', slenderness threshold of that face's sheet, Pa)."""


def sheet_limits(tubes: Sequence[Tube]) -> tuple[SheetLimit, ...]:
    """The slenderness threshold of each face of each tube (faces of unknown thickness skipped).

    The rod model's own curvature (``physics.slenderness``, docs/model.md "Slenderness").
    """
    from tubenet_cli.physics.slenderness import model_face_limit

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

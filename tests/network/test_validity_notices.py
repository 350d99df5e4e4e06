"""Validity notices of a prediction: which tubes, which sheet, from which threshold.

The thresholds themselves (the model's junction radius reaching 10 thicknesses) are
checked against direct solves in tests/physics/test_slenderness.py; here each face's
threshold is taken from ``model_face_limit`` with that face's own B, t and role, and the
tests check the grouping, order and strictness of the notices.
"""

from dataclasses import replace

import pytest

from tests.factories import MM, make_tubes
from tubenet_cli.network.validity import design_notices, pressure_notices, sheet_limits


def limit(tube, b, t):
    from tubenet_cli.physics.tables.slender_table import model_face_limit

    role = "stiff" if b == tube.b_plus else "soft"
    return model_face_limit(tube.b_plus, tube.b_minus, t, tube.width, role)


def test_notices_per_sheet_in_tube_order_and_strictly_above():
    tubes = make_tubes([15 * MM] * 2, patch_faces=["verso"], patch_b=10e-3) + make_tubes(
        [10 * MM] * 2, patch_faces=["recto"], patch_b=3e-3, start=2
    )
    limits = sheet_limits(tubes)
    hand = {
        (t.index, face): limit(t, b, th)
        for t in tubes
        for face, b, th in (("recto", t.b_recto, t.t_recto), ("verso", t.b_verso, t.t_verso))
    }
    assert {(i, f): p for i, f, p in limits} == pytest.approx(hand, rel=1e-12)
    top = max(hand.values())
    notices = pressure_notices(1.001 * top, limits, (), False)
    # one notice per (sheet, threshold), ordered by their first tube, then by sheet
    firsts = [(n.tubes[0], n.sheet) for n in notices]
    assert firsts == sorted(firsts) and len(notices) == len(set(hand.values()))
    for n in notices:
        assert all(hand[(i, n.sheet)] == pytest.approx(n.threshold, rel=1e-12) for i in n.tubes)
    # at exactly a threshold the pressure is not above it
    lowest = min(hand.values())
    assert pressure_notices(lowest, limits, (), False) == ()
    assert len(pressure_notices(lowest * (1 + 1e-9), limits, (), False)) == 1


def test_unknown_thickness_names_its_tubes():
    from tests.factories import make_design
    from tubenet_cli.design.layout import Zone

    tubes = list(make_tubes([15 * MM] * 4, patch_faces=["verso"], patch_b=10e-3))
    tubes[1] = replace(tubes[1], t_verso=None)
    tubes[3] = replace(tubes[3], t_recto=None, t_verso=None)
    design = make_design(tubes=tuple(tubes), zones=(Zone("main", 0, 4, 0.0),))
    (notice,) = [
        n for n in design_notices(design, sheet_limits(tubes), ()) if n.code == "thickness-unknown"
    ]
    assert notice.tubes == (1, 3)

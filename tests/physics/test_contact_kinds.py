"""A contact is a point (a line force F_c) or a segment: any other kind is refused.

The piece meshes of Supp. E follow from the kind: the free piece past a point
contact at s_c runs to the junction, 1/2 - s_c; past a segment [s_1, s_2], 1/2 - s_2.
"""

from __future__ import annotations

import numpy as np
import pytest

from tubenet_cli.physics.contact import path as cp
from tubenet_cli.physics.contact.pieces import tau_mesh
from tubenet_cli.physics.rods.collocation import layer_sizes

Q = np.array([0.2, 0.3])
P_STAR, RATIO, REFINE = 300.0, 10.0, 1.0


@pytest.mark.parametrize("kind, far_end", [("point", 0.2), ("segment", 0.3)])
def test_the_free_piece_past_the_contact_runs_from_its_far_end_to_the_junction(kind, far_end):
    lm, lp = layer_sizes(P_STAR, RATIO)
    *_, last = cp.mesh(kind, Q, P_STAR, RATIO, REFINE)
    expected = tau_mesh(0.5 - far_end, [(0, lm), (1, lm), (1, lp)], REFINE)
    np.testing.assert_array_equal(last, expected)
    other_far_end = float(Q.sum()) - far_end  # the other kind's (Q = (0.2, 0.3))
    other = tau_mesh(0.5 - other_far_end, [(0, lm), (1, lm), (1, lp)], REFINE)
    assert len(other) != len(last)  # the two kinds' meshes can be told apart


@pytest.mark.parametrize("kind", [None, "POINT", "Segment", "line", ""])
def test_an_unknown_kind_is_refused_by_the_mesh_and_the_state(kind):
    message = f"contact kind must be 'point' or 'segment', not {kind!r}"
    with pytest.raises(ValueError) as caught:
        cp.mesh(kind, Q, P_STAR, RATIO, REFINE)  # type: ignore[arg-type]
    assert str(caught.value) == message
    with pytest.raises(ValueError) as caught:
        cp.PathState(kind, P_STAR, RATIO, 0.05, REFINE, None, None)  # type: ignore[arg-type]
    assert str(caught.value) == message


def test_the_kinds_are_the_point_and_the_segment():
    assert cp.CONTACT_KINDS == ("point", "segment")
    assert [cp.checked_kind(k) for k in ("point", "segment")] == ["point", "segment"]

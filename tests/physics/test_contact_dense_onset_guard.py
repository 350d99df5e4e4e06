"""The seam frame at the solver's nodes, and contact_onset when the first grid point touches.

References: the seam frame of Supp. E(1) written out by hand on the raw profile
(u = (x - x_j) cos phi + (y - y_j) sin phi, v = -(x - x_j) sin phi + (y - y_j) cos phi),
which the cubic Hermite resampling must return *exactly* at the nodes (its basis is
(1, 0, 0, 0) at t = 0 and (0, 0, 1, 0) at t = 1); and, for the onset, a direct solve of
the section at the grid's first point P* = 1e-3, where a margin that is already past the
threshold must put the contact (no tube of the model range gets there: the margin is
made so by hand).
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from tubenet_cli.physics import cross_section
from tubenet_cli.physics.contact import onset as contact
from tubenet_cli.physics.contact.onset import contact_onset, seam_frame
from tubenet_cli.physics.tables import section_table

WIDTH = 0.02


@pytest.fixture(scope="module")
def section():
    return cross_section(50.0, 10.0, direct=True, profile=True)


def _by_hand(section, mirror, flip):
    """Both rods' nodes in the seam frame, m, from the formula of Supp. E(1)."""
    prof, phi = section.profile, section.phi
    xj, yj = prof.x_plus[-1], prof.y_plus[-1]
    out = []
    for x, y in ((prof.x_plus, prof.y_plus), (prof.x_minus, prof.y_minus)):
        u = (x - xj) * np.cos(phi) + (y - yj) * np.sin(phi)
        v = -(x - xj) * np.sin(phi) + (y - yj) * np.cos(phi)
        out.append(WIDTH * np.vstack([-u if mirror else u, -v if flip else v]))
    return out


@pytest.mark.parametrize(("mirror", "flip"), [(False, False), (True, False), (False, True)])
@pytest.mark.parametrize("sub", [1, 3])
def test_seam_frame_is_exact_at_the_nodes_and_the_junction(section, sub, mirror, flip):
    hand = _by_hand(section, mirror, flip)
    frame = seam_frame(section, WIDTH, mirror, flip, subdivisions=sub)
    for ref, rod in zip(hand, frame, strict=True):
        assert rod.shape == (2, sub * (ref.shape[1] - 1) + 1)
        np.testing.assert_array_equal(rod[:, ::sub], ref)  # exactly, not to round-off
        assert rod[:, -1].tolist() == [0.0, 0.0]  # the junction is the origin of the frame
        if sub > 1:  # between the nodes: on the cubic, not on the chord
            chord = 0.5 * (ref[:, :-1] + ref[:, 1:])
            assert np.max(np.abs(rod[:, 1::sub][:, : chord.shape[1]] - chord)) > 0


def _touching(margin):
    """Sections (direct path) or table rows whose contact margin is ``margin`` everywhere."""
    return lambda grid, ratio: [SimpleNamespace(contact_margin=margin) for _ in grid]


@pytest.mark.parametrize("direct", [True, False])
def test_a_margin_past_the_threshold_at_the_first_point_puts_contact_there(direct, monkeypatch):
    if direct:
        monkeypatch.setattr(contact, "section_curve", _touching(0.3))
    else:
        monkeypatch.setattr(
            section_table,  # (onset imports it where it reads it)
            "query_arrays",
            lambda grid, r: {"contact_margin": np.full(grid.size, 0.3)},
        )
    onset = contact_onset(10.0, 0.05, direct=direct)
    assert onset is not None
    assert onset.p_star == 1e-3  # the smallest P* searched
    ref = cross_section(1e-3, 10.0, direct=True).phi  # a direct solve at that P*
    # the same source: exactly the direct solve; from the table: to its accuracy
    assert onset.phi == pytest.approx(ref, rel=1e-12 if direct else 1e-5, abs=0.0)
    assert 0.0 < onset.phi < 1e-4  # nearly flat at P* = 1e-3 (2.3e-5 rad at r = 10)


def test_a_margin_below_the_threshold_everywhere_is_no_contact(monkeypatch):
    monkeypatch.setattr(contact, "section_curve", _touching(0.025))
    assert contact_onset(10.0, 0.05, direct=True) is None  # 0.025 is not past e/(2W) = 0.025
    assert contact_onset(10.0, 0.049, direct=True) is not None  # ... but past 0.0245

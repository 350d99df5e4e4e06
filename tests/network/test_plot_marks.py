"""The figure's marks read back: overlap areas, notes, annotations, sweep range, fallbacks.

References: the overlap region of ``find_overlaps`` (independent of the drawing), the
first contact and closing pressures of the prediction, closed forms of a circular arc.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
from matplotlib.colors import to_rgba

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.network.overlap import find_overlaps
from tubenet_cli.network.plot import SWEEP_POINTS, _arc, build_figure, placed_sheets, profile_sheets
from tubenet_cli.network.predict import predict_network

W = 15 * MM
B_PLUS = 10e-3


def _design(n):
    return make_design(tubes=make_tubes([W] * n, patch_faces=["verso"], patch_b=B_PLUS))


def _p(p_star):
    return p_star * B_PLUS / W**3


@pytest.fixture(scope="module")
def predicted():
    """Twelve tubes at P* = 3 (open) and 500 (in contact, closed on itself)."""
    design = _design(12)
    return design, predict_network(design, [_p(3.0), _p(500.0)])


@pytest.fixture
def closed(predicted):
    """The prediction and its figure, drawn anew for every test (for mutmut's test map)."""
    design, prediction = predicted
    return design, prediction, build_figure(prediction, design)


def test_overlap_areas_are_the_overlap_region_in_mm(closed):
    design, prediction, fig = closed
    state = prediction.states[1]
    region = find_overlaps(state.chain.vertices, placed_sheets(design, state)).region
    polygons = [p for p in getattr(region, "geoms", [region]) if not p.is_empty]
    panel = fig.axes[1]
    assert len(panel.patches) == len(polygons) > 0
    for patch, poly in zip(panel.patches, polygons, strict=True):
        drawn = patch.get_xy()
        expected = np.column_stack(poly.exterior.xy) * 1e3
        assert np.allclose(drawn[: len(expected)], expected, rtol=1e-12, atol=1e-12)
        assert to_rgba(patch.get_facecolor())[:3] == (1.0, 0.0, 0.0)
        assert patch.get_alpha() == 0.3 and patch.get_linewidth() == 0
    label = panel.xaxis.label
    assert label.get_fontsize() == 7 and to_rgba(label.get_color()) == to_rgba("red")
    assert panel.get_xlabel().startswith("NOT REACHABLE:\n")
    assert all(s.get_linewidth() == 1.5 for s in panel.spines.values())
    assert panel.title.get_fontsize() == 9
    assert fig.axes[0].xaxis.label.get_fontsize() == 7
    assert to_rgba(fig.axes[0].spines["left"].get_edgecolor()) != to_rgba("red")


def test_annotations_sit_at_their_pressures_on_the_axes(closed):
    _, prediction, fig = closed
    ax_phi = next(ax for ax in fig.axes if ax.get_ylabel() == "junction angle φ (deg)")
    ax_l = next(ax for ax in fig.axes if ax.get_ylabel() == "L/L0")
    (contact,) = ax_phi.texts
    assert contact.xy == pytest.approx((prediction.first_contact / 1e3, 0.02))
    assert contact.xycoords == ("data", "axes fraction")
    assert (contact.get_rotation(), contact.get_fontsize()) == (90.0, 8)
    assert (contact.get_ha(), contact.get_va()) == ("right", "bottom")
    (closing,) = ax_l.texts
    assert closing.xycoords == ("data", "axes fraction") and closing.xy[1] == 0.5
    assert (closing.get_ha(), closing.get_va(), closing.get_fontsize()) == ("left", "center", 8)
    assert closing.xyann == (4, 0) and closing.anncoords == "offset points"
    used, free = ax_phi.get_lines()[:2]
    assert np.array_equal(free.get_xdata(), used.get_xdata())  # both against pressure
    assert ax_phi.get_xlim()[1] >= prediction.first_contact / 1e3


def test_contact_beyond_three_times_the_top_pressure_is_not_drawn():
    """The sweep is stretched to 1.5 x contact only when contact lies below 3 x the top."""
    design = _design(4)
    contact = predict_network(design, [_p(1.0)], opening=False).first_contact
    assert contact is not None
    top = contact / 3.5
    prediction = predict_network(design, [top / 2, top], opening=False)
    fig = build_figure(prediction, design)
    ax_phi = next(ax for ax in fig.axes if ax.get_ylabel() == "junction angle φ (deg)")
    x = np.asarray(ax_phi.get_lines()[0].get_xdata(), float) * 1e3
    assert x[-1] == pytest.approx(top) and x[0] == pytest.approx(top / 200)
    assert len(x) == SWEEP_POINTS + 1  # top / 2 is not on the grid, top is
    assert not ax_phi.texts  # no contact mark: it lies beyond the drawn range
    near = predict_network(design, [top * 3.5 / 2.5], opening=False)  # contact at 2.5 x top
    fig = build_figure(near, design)
    ax_phi = next(ax for ax in fig.axes if ax.get_ylabel() == "junction angle φ (deg)")
    x = np.asarray(ax_phi.get_lines()[0].get_xdata(), float) * 1e3
    assert x[-1] == pytest.approx(1.5 * contact)


def test_arc_apex_is_a_vertex_at_the_sagitta():
    chord, length = 10.0, 15.0
    pts = _arc(chord, length, +1)
    lo, hi = 1e-9, 2 * math.pi - 1e-9  # central angle a: chord = length sin(a/2) / (a/2)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if length * math.sin(mid / 2) / (mid / 2) > chord else (lo, mid)
    radius = length / lo
    sagitta = radius * (1 - math.cos(lo / 2))
    apex = pts[np.argmax(pts[:, 1])]
    assert apex == pytest.approx([0.0, sagitta], abs=1e-9)


def test_profile_with_its_junction_on_the_axis_is_not_rescaled():
    x = np.linspace(0.4, 0.0, 5)  # degenerate: junction at x = 0
    y = 0.1 * x
    profile = SimpleNamespace(xp=x, yp=-y, xm=x, ym=y)
    stiff, soft = profile_sheets(profile, w_eff=0.5, width=0.01)
    full = np.concatenate([y[::-1], y[1:]]) * 0.01  # soft (ym) above: no flip, scale 1
    assert np.allclose(soft[:, 1], full) and np.allclose(stiff[:, 1], -full)
    assert np.allclose(soft[:, 0], np.concatenate([-x[::-1], x[1:]]) * 0.01)

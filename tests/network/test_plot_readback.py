"""The figure read back from its artists: line data, colours, widths, labels.

References: the prediction itself (``predict_network`` at the plotted pressures, read
back from the lines' x data), the sheets' inextensibility (each drawn sheet is W long
and ends on the chain's vertices), and the module docstring's drawing rules (stiff
sheet dark, soft sheet light, legends outside, impossible shapes in red).
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
from matplotlib.colors import to_rgba

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.design.layout import Zone
from tubenet_cli.network.plot import (
    MAX_PANELS,
    SWEEP_POINTS,
    _arc,
    build_figure,
    profile_sheets,
    tube_sheets,
)
from tubenet_cli.network.predict import predict_network

W = 15 * MM
B_PLUS = 10e-3
STIFF, SOFT, CHAIN = "#222222", "#d08020", "#3060c0"


def _design(n=4, zones=None):
    tubes = make_tubes([W] * n, patch_faces=["verso"], patch_b=B_PLUS)
    return make_design(tubes=tubes, zones=zones)


def _p(p_star):
    return p_star * B_PLUS / W**3


@pytest.fixture(scope="module")
def predicted():
    """Four identical r = 10 tubes at P* = 5 and 60 (no contact, open)."""
    design = _design()
    return design, predict_network(design, [_p(5.0), _p(60.0)])


@pytest.fixture
def case(predicted):
    """The prediction and its figure, drawn anew for every test (for mutmut's test map)."""
    design, prediction = predicted
    return design, prediction, build_figure(prediction, design)


def _length(xy):
    return float(np.sum(np.hypot(np.diff(xy[:, 0]), np.diff(xy[:, 1]))))


def _lines(ax, colour):
    return [ln for ln in ax.get_lines() if to_rgba(ln.get_color()) == to_rgba(colour)]


def test_panels_draw_every_sheet_true_to_scale(case):
    design, prediction, fig = case
    panels = fig.axes[:2]
    for ax, state in zip(panels, prediction.states, strict=True):
        assert ax.get_title() == f"{state.pressure / 1e3:.4g} kPa"
        assert to_rgba(ax.title.get_color()) == to_rgba("black")
        assert ax.get_xlabel() == "across tubes (mm)" and ax.get_aspect() == 1.0
        stiff, soft = _lines(ax, STIFF), _lines(ax, SOFT)
        assert len(stiff) == len(soft) == 4
        verts = state.chain.vertices * 1e3
        for k, (a, b) in enumerate(zip(stiff, soft, strict=True)):
            for line in (a, b):
                xy = np.column_stack([line.get_xdata(), line.get_ydata()])
                assert line.get_linewidth() == 1.0
                # inextensible sheets: each one is W = 15 mm long, junction to junction
                assert _length(xy) == pytest.approx(15.0, rel=2e-3)
                ends = sorted(map(tuple, xy[[0, -1]]))
                assert np.allclose(ends, sorted(map(tuple, verts[[k, k + 1]])), atol=1e-9)
        (dots,) = _lines(ax, CHAIN)
        assert dots.get_marker() == "o" and dots.get_markersize() == 2
        assert np.allclose(np.column_stack([dots.get_xdata(), dots.get_ydata()]), verts)
    assert panels[0].get_ylabel() == "normal to sheet, recto up (mm)"
    assert panels[1].get_ylabel() == ""


def _response_axes(fig):
    phi = next(ax for ax in fig.axes if ax.get_ylabel() == "junction angle φ (deg)")
    kappa = next(ax for ax in fig.axes if ax.get_ylabel() == "curvature |κ| (1/m)")
    shrink = next(ax for ax in fig.axes if ax.get_ylabel() == "L/L0")
    return phi, kappa, shrink


def test_sweep_lines_are_the_prediction_read_back(case):
    design, prediction, fig = case
    ax_phi, ax_k, ax_l = _response_axes(fig)
    used, free = ax_phi.get_lines()
    x = np.asarray(used.get_xdata(), float)
    top = max(prediction.pressures)  # no contact below 3 x top: the sweep ends at top
    assert prediction.first_contact is None or prediction.first_contact >= 3 * top
    grid = np.geomspace(top / 200, top, SWEEP_POINTS)
    assert np.allclose(x * 1e3, np.unique(np.concatenate([grid, prediction.pressures])))
    sweep = predict_network(design, list(x * 1e3), contact=False)
    i = 0 + 4 // 2  # the zone's middle tube
    phi_free = [math.degrees(s.tubes[i].phi) for s in sweep.states]
    phi_used = [math.degrees(min(s.tubes[i].phi_bottom, s.tubes[i].phi_top)) for s in sweep.states]
    assert np.allclose(used.get_ydata(), phi_used, rtol=1e-12)
    assert np.allclose(free.get_ydata(), phi_free, rtol=1e-12)
    assert (used.get_label(), free.get_label()) == ("φ at seams", "φ single tube")
    assert (used.get_linewidth(), free.get_linewidth()) == (1.8, 1.0)
    assert (used.get_linestyle(), free.get_linestyle()) == ("-", "--")
    assert to_rgba(used.get_color()) == to_rgba(free.get_color()) == to_rgba("#b03030")
    assert ax_phi.get_xlabel() == "" and ax_l.get_xlabel() == "pressure (kPa)"
    mean, local, dots = ax_k.get_lines()
    assert np.allclose(mean.get_ydata(), [abs(s.chain.mean_curvature) for s in sweep.states])
    largest = [max(abs(c) for c in s.chain.local_curvature) for s in sweep.states]
    assert np.allclose(local.get_ydata(), largest)
    assert np.allclose(dots.get_xdata(), np.array(prediction.pressures) / 1e3)
    assert np.allclose(dots.get_ydata(), [abs(s.chain.mean_curvature) for s in prediction.states])
    assert [ln.get_label() for ln in (mean, local, dots)] == [
        "|mean curvature κ|",
        "largest local |κ|",
        "requested pressures",
    ]
    assert [ln.get_linewidth() for ln in (mean, local)] == [2.0, 1.2]
    assert [ln.get_linestyle() for ln in (mean, local, dots)] == ["-", ":", "None"]
    assert dots.get_marker() == "o"
    for ln in (mean, local, dots):
        assert to_rgba(ln.get_color()) == to_rgba(CHAIN)
    (shrink,) = ax_l.get_lines()
    assert np.allclose(shrink.get_ydata(), [s.chain.shrink_ratio for s in sweep.states])
    assert shrink.get_label() == "L/L0 (until the network closes)"
    assert shrink.get_linewidth() == 1.8 and to_rgba(shrink.get_color()) == to_rgba("#505050")
    # nothing red: no contact, no closing in this range
    assert not ax_phi.texts and not ax_l.texts and not ax_l.patches
    (legend,) = fig.legends
    assert [t.get_text() for t in legend.get_texts()] == [
        "φ at seams",
        "φ single tube",
        "|mean curvature κ|",
        "largest local |κ|",
        "requested pressures",
        "L/L0 (until the network closes)",
    ]
    assert fig.get_suptitle() == "test: predicted cross-sections and response"


def test_contact_and_closing_are_marked_at_their_pressures():
    """Twelve tubes to P* = 500: first contact and the closing pressure drawn where they are."""
    design = _design(12)
    prediction = predict_network(design, [_p(3.0), _p(500.0)])
    contact = prediction.first_contact
    assert contact is not None and contact < max(prediction.pressures)
    fig = build_figure(prediction, design)
    ax_phi, _, ax_l = _response_axes(fig)
    (vline,) = [ln for ln in ax_phi.get_lines() if to_rgba(ln.get_color()) == to_rgba("red")]
    assert np.allclose(vline.get_xdata(), contact / 1e3)
    assert vline.get_linestyle() == ":" and vline.get_linewidth() == 1.2
    (note,) = ax_phi.texts
    assert note.get_text() == f"first contact {contact / 1e3:.4g} kPa"
    assert note.xy[0] == pytest.approx(contact / 1e3)
    x = np.asarray(ax_phi.get_lines()[0].get_xdata(), float) * 1e3
    sweep = predict_network(design, list(x), opening=False)
    closing = next(s.pressure for s in sweep.states if s.chain.closed)
    (closes,) = ax_l.texts
    assert closes.get_text() == (
        f"closes on itself at {closing / 1e3:.4g} kPa: beyond, no real shape"
    )
    (red,) = [ln for ln in ax_l.get_lines() if to_rgba(ln.get_color()) == to_rgba("red")]
    assert np.allclose(red.get_xdata(), closing / 1e3)
    for ax in (ax_phi, ax_l):
        (span,) = ax.patches
        left, right = span.get_x(), span.get_x() + span.get_width()
        assert left == pytest.approx(closing / 1e3) and right == pytest.approx(x[-1] / 1e3)
        assert span.get_alpha() == 0.08
    panels = fig.axes[:2]
    assert to_rgba(panels[1].title.get_color()) == to_rgba("red")
    assert "closes on itself" in panels[1].get_xlabel()


def test_at_most_six_panels_evenly_picked_and_one_line_pair_per_zone():
    zones = (Zone("a", 0, 3, 0.0), Zone("b", 3, 3, 0.0))
    design = _design(6, zones=zones)
    pressures = [_p(x) for x in (1, 2, 4, 8, 16, 32, 64, 128)]
    prediction = predict_network(design, pressures, contact=False)
    fig = build_figure(prediction, design)
    titles = [ax.get_title() for ax in fig.axes[:MAX_PANELS]]
    picks = [0, 1, 3, 4, 6, 7]  # linspace(0, 7, 6) rounded
    assert titles == [f"{pressures[i] / 1e3:.4g} kPa" for i in picks]
    ax_phi, _, _ = _response_axes(fig)
    labels = [ln.get_label() for ln in ax_phi.get_lines()]
    assert labels == ["φ at seams (a)", "φ single tube (a)", "φ at seams (b)", "φ single tube (b)"]
    colours = [to_rgba(ln.get_color()) for ln in ax_phi.get_lines()]
    assert colours == [to_rgba(c) for c in ("#b03030", "#b03030", "#30a050", "#30a050")]
    x = np.asarray(ax_phi.get_lines()[0].get_xdata(), float) * 1e3
    assert x[0] == pytest.approx(max(pressures) / 200) and x[-1] == pytest.approx(max(pressures))
    assert len(x) == SWEEP_POINTS + 7  # the eight requested pressures, the top one on the grid


def test_arc_fallback_is_a_circular_arc_of_the_sheet_length():
    chord, length = 10.0, 15.0
    pts = _arc(chord, length, +1)
    assert _length(pts) == pytest.approx(length, rel=1e-3)
    assert np.allclose(pts[[0, -1]], [[-chord / 2, 0], [chord / 2, 0]], atol=1e-9)
    # one radius: every point at the same distance from the centre on the axis
    a = 2 * math.pi - 1e-9
    lo, hi = 1e-9, a
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if length * math.sin(mid / 2) / (mid / 2) > chord else (lo, mid)
    radius = length / lo
    centre = np.array([0.0, -radius * math.cos(lo / 2)])
    assert np.allclose(np.hypot(*(pts - centre).T), radius, rtol=1e-6)
    assert pts[len(pts) // 2, 1] > 0 and _arc(chord, length, -1)[len(pts) // 2, 1] < 0
    flat = _arc(chord, chord, +1)
    assert np.allclose(flat[:, 1], 0) and _length(flat) == pytest.approx(chord)


def test_profile_sheets_from_named_arrays_and_unknown_layouts():
    """Half-sections mirrored about the tube's middle, junction at y = 0, soft sheet on +y."""
    x = np.linspace(0.0, 0.4, 5)  # in units of W; junction at x = 0.4, y = 0
    up, down = 0.1 * (0.4 - x), -0.3 * (0.4 - x)
    width, w_eff = 0.01, 0.006  # chord 0.8 W drawn as 0.6 W: scale 0.75
    for names, stiff_y, soft_y in (
        (("x_plus", "y_plus", "x_minus", "y_minus"), up, down),  # soft below: flipped
        (("xp", "yp", "xm", "ym"), down, up),  # soft above already
    ):
        profile = SimpleNamespace(**dict(zip(names, (x, stiff_y, x, soft_y), strict=True)))
        stiff, soft = profile_sheets(profile, w_eff=w_eff, width=width)
        full_x = np.concatenate([-x[::-1], x[1:]]) * width * 0.75
        sign = -1.0 if names[0] == "x_plus" else 1.0
        for sheet, y in ((stiff, stiff_y), (soft, soft_y)):
            assert np.allclose(sheet[:, 0], full_x)
            assert np.allclose(sheet[:, 1], sign * np.concatenate([y[::-1], y[1:]]) * width * 0.75)
        assert soft[:, 1].mean() > 0 > stiff[:, 1].mean()
    rows = np.zeros((12, 5))
    rows[4], rows[5], rows[10], rows[11] = x, down, x, up  # the solver's state layout
    stiff, soft = profile_sheets(SimpleNamespace(y=rows), w_eff=w_eff, width=width)
    assert np.allclose(soft[:, 1], np.concatenate([up[::-1], up[1:]]) * width * 0.75)
    assert profile_sheets(None, 0.01, 0.01) is None
    assert profile_sheets(object(), 0.01, 0.01) is None
    assert profile_sheets(np.zeros((3, 4)), 0.01, 0.01) is None
    assert profile_sheets(SimpleNamespace(y="not numbers"), 0.01, 0.01) is None


def test_flat_tube_falls_back_to_arcs():
    tube = make_tubes([W], patch_faces=["verso"], patch_b=B_PLUS)[0]
    state = SimpleNamespace(p_star=0.0, w_eff=W * 0.9)
    stiff, soft = tube_sheets(tube, state)
    assert _length(stiff) == pytest.approx(W, rel=1e-3) and _length(soft) == pytest.approx(W, 1e-3)
    assert stiff[len(stiff) // 2, 1] < 0 < soft[len(soft) // 2, 1]


def test_the_sections_have_a_key(case):
    """The first panel names its lines; the key's colours are the lines' own."""
    _, _, fig = case
    first = fig.axes[0]
    legend = first.get_legend()
    labels = [t.get_text() for t in legend.get_texts()]
    assert labels == ["stiff sheet", "soft sheet", "seams"]
    for handle, label in zip(legend.legend_handles, labels, strict=True):
        drawn = _lines(first, handle.get_color())
        assert drawn, label  # the key's colour is a colour the panel draws

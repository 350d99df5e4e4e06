"""`tubenet load --plot` read back from the figure's artists.

References: the load result itself (vertices and displacements converted to mm by hand,
forces in N), a finite difference of the force-displacement curve for the tangent's slope,
and the module docstring's drawing rules and style.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from matplotlib import colormaps
from matplotlib.colors import to_rgba

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.mechanics import load_network
from tubenet_cli.mechanics import plot as load_plot


def _design():
    tubes = make_tubes([12 * MM] * 4, patch_faces=["verso", None], patch_b=10e-3)
    return make_design(tubes=tubes)


@pytest.fixture(scope="module")
def results():
    """A pull at small forces (for the tangent) and a cantilever with more rows than shapes."""
    design = _design()
    pull = load_network(design, 20e3, "pull", [0.0, 2e-4, 4e-4, 0.05, 0.2, 0.1])
    many = load_network(design, 20e3, "cantilever", list(np.linspace(0.0, 0.3, 20)), direction=-1.0)
    return pull, many


def _figure(result, tmp_path, monkeypatch):
    """Draw through the real module, keep the figure, and write the SVG as usual."""
    kept = {}
    real = load_plot.save_figure

    def keep(fig, path):
        kept["fig"] = fig
        real(fig, path)

    monkeypatch.setattr(load_plot, "save_figure", keep)
    path = tmp_path / "load.svg"
    load_plot.write_load_plot(result, str(path))
    return kept["fig"], path.read_text()


def _shapes(ax):
    return [line for line in ax.get_lines() if line.get_marker() == "o"]


def test_shapes_are_the_chain_vertices_in_mm_light_to_dark(results, tmp_path, monkeypatch):
    pull, _ = results
    fig, svg = _figure(pull, tmp_path, monkeypatch)
    ax1, ax2 = fig.axes
    rows = sorted(pull.rows, key=lambda r: r.force)
    shapes = _shapes(ax1)
    assert len(shapes) == len(rows)
    for line, row in zip(shapes, rows, strict=True):
        assert np.column_stack(line.get_data()) == pytest.approx(row.vertices / 1e-3, rel=1e-12)
        assert line.get_label() == f"F = {row.force:.3g} N"
        assert float(line.get_label()[4:-2]) == pytest.approx(row.force, rel=1e-3, abs=0)
        assert (line.get_linewidth(), line.get_markersize()) == (1.2, 2.0)
    colours = [to_rgba(line.get_color()) for line in shapes]
    light = [0.299 * r + 0.587 * g + 0.114 * b for r, g, b, _ in colours]
    # darker with the force (colour map entries: forces 0.2 mN apart may share one)
    assert np.all(np.diff(light) <= 0) and light[0] > light[-1] + 0.3
    assert colours[-1] == pytest.approx(colormaps["viridis_r"](1.0))  # the largest: darkest end
    (origin,) = [line for line in ax1.get_lines() if line.get_marker() == "s"]
    assert np.column_stack(origin.get_data()).tolist() == [[0.0, 0.0]]
    assert to_rgba(origin.get_color()) == to_rgba("k") and origin.get_markersize() == 6.0
    assert ax1.get_aspect() == 1.0
    assert (ax1.get_xlabel(), ax1.get_ylabel()) == ("x (mm)", "y (mm, recto side +)")
    assert ax1.get_title() == f"{pull.design}: pull at 20 kPa"
    legend = ax1.get_legend()
    assert [t.get_text() for t in legend.get_texts()] == [line.get_label() for line in shapes]
    assert legend.get_texts()[0].get_fontsize() == 7.0 and legend._loc == 0  # "best"
    # 11 x 4.8 in, in points
    assert re.search(r'width="792pt" height="345\.6pt"', svg)


def test_the_curve_and_its_tangent(results, tmp_path, monkeypatch):
    pull, _ = results
    fig, _ = _figure(pull, tmp_path, monkeypatch)
    ax2 = fig.axes[1]
    rows = sorted(pull.rows, key=lambda r: r.force)
    curve, tangent = ax2.get_lines()
    x_mm = [r.displacement / 1e-3 for r in rows]
    assert curve.get_xdata() == pytest.approx(x_mm, rel=1e-12)
    assert list(curve.get_ydata()) == [r.force for r in rows]
    assert (curve.get_marker(), curve.get_markersize()) == ("o", 3.0)
    assert to_rgba(curve.get_color()) == to_rgba("#30508a")
    # the tangent: dashed grey, through the origin, to half the largest displacement
    tx, ty = tangent.get_data()
    assert tangent.get_linestyle() == "--" and to_rgba(tangent.get_color()) == to_rgba("grey")
    assert list(tx) == [0.0, pytest.approx(0.5 * max(x_mm), rel=1e-12)] and ty[0] == 0.0
    slope = (ty[1] - ty[0]) / (tx[1] - tx[0])  # N/mm
    assert slope == pytest.approx(pull.linear_stiffness * 1e-3, rel=1e-12)
    # against the curve itself: the secant over the first 0.2 mN
    secant = rows[1].force / (rows[1].displacement / 1e-3)
    assert slope == pytest.approx(secant, rel=1e-2)
    labels = [t.get_text() for t in ax2.get_legend().get_texts()]
    assert labels == ["chain model", f"dF/dx = {slope:.3g} N/mm"]
    assert ax2.get_legend().get_texts()[0].get_fontsize() == 8.0
    assert (ax2.get_xlabel(), ax2.get_ylabel()) == ("extension of the span (mm)", "F (N)")
    assert ax2.xaxis.get_gridlines()[0].get_alpha() == 0.3


def test_many_forces_draw_evenly_spread_shapes_first_and_last_included(
    results, tmp_path, monkeypatch
):
    _, many = results
    assert len(many.rows) > load_plot.MAX_SHAPES
    fig, _ = _figure(many, tmp_path, monkeypatch)
    ax1, ax2 = fig.axes
    shapes = _shapes(ax1)
    forces = sorted(r.force for r in many.rows)
    drawn = [float(line.get_label()[4:-2]) for line in shapes]
    assert len(shapes) == load_plot.MAX_SHAPES
    assert drawn[0] == forces[0] and drawn[-1] == pytest.approx(forces[-1], rel=1e-3)
    assert np.all(np.diff(drawn) > 0)
    gaps = np.diff([forces.index(min(forces, key=lambda f: abs(f - d))) for d in drawn])
    assert set(gaps.tolist()) <= {1, 2}  # 20 rows -> 12 shapes: every one or two rows
    assert ax2.get_xlabel() == "tip displacement along the force (mm)"
    assert ax1.get_title() == f"{many.design}: cantilever at 20 kPa"
    assert len(ax2.get_lines()[0].get_xdata()) == len(many.rows)

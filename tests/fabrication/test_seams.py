"""Seam pattern geometry: the paper's own pattern script, pitch, zones, manifold, patches."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString

from tests.factories import MM, default_rig, make_design, make_tubes
from tubenet_cli.design.layout import Inlet, Zone
from tubenet_cli.fabrication.airtight import check_pattern
from tubenet_cli.fabrication.seams import seam_pattern, wedge_tubes

BIG_RIG = default_rig(origin=(300 * MM, 300 * MM))


def with_network(design, **changes):
    return replace(design, network=replace(design.network, **changes))


def paper_script_curves(n, width=15.0, length=150.0, input_x=7.5, input_y=6.75):
    """The curves drawn by the paper's pattern script (Supp. H), formulas copied verbatim.

    Returns (name, x, y) for: the n + 1 seam lines, the closing arch of the
    last channel, the left and right arches, the two air-input lines and the
    arch closing the gap between the air input and the second row (mm).
    """
    x_scale = np.linspace(0, length, 100)
    curves = [(f"seam {row}", x_scale, np.zeros(100) + row * width) for row in range(n + 1)]
    arch = (width - input_y) * 1.5
    th = np.linspace(-np.pi / 2, np.pi / 2, 100)
    if n % 2 == 1:
        curves.append(("close left", -arch * np.cos(th), width / 2 * (1 + np.sin(th))))
    else:
        curves.append(("close right", length + arch * np.cos(th), width / 2 * (1 + np.sin(th))))
    for c in range(n // 2):
        base = width * (c * 2) if n % 2 == 0 else width * (1 + c * 2)
        curves.append((f"left {c}", -arch * np.cos(th), base + width * (1 + np.sin(th))))
    for c in range(n // 2 - 1 if n % 2 == 0 else n // 2):
        base = width * (1 + c * 2) if n % 2 == 0 else width * (c * 2)
        curves.append((f"right {c}", length + arch * np.cos(th), base + width * (1 + np.sin(th))))
    x_in = np.linspace(length, length + input_x)
    y_top = np.ones(np.shape(x_in)) * (width * n)
    curves.append(("input top", x_in, y_top))
    curves.append(("input bottom", x_in, y_top - input_y))
    gap = (width - input_y) / 2
    curves.append(
        (
            "input closure",
            length + arch / 2 * np.cos(th),
            width * (n - 1) + gap + gap * np.sin(th),
        )
    )
    return curves


@pytest.mark.parametrize("n", [12, 5])
def test_paper_layout_reproduces_the_pattern_script(n):
    """Every curve of the script matches one seam (Hausdorff < 0.01 mm), one to one.

    Compared: the n + 1 seam lines y = 0, 15, ..., 15 n over x in [0, 150]
    (exactly), the arches at both ends (reach 12.375 mm), the arch closing
    the last channel, the two inlet lines (x 150 to 157.5 at y = 15 n and
    15 n - 6.75) and the inlet's closing arch (reach 6.1875 mm). The script
    uses 100 points per arch, tubenet 65: the tolerance is their chord error.
    """
    pattern = seam_pattern(make_design(n=n))
    for k in range(n + 1):
        assert list(pattern.seams[k].coords) == [(0.0, 15.0 * k), (150.0, 15.0 * k)]
    unmatched = list(range(len(pattern.seams)))
    for name, x, y in paper_script_curves(n):
        script = LineString(np.column_stack([x, y]))
        best = min(unmatched, key=lambda i: pattern.seams[i].hausdorff_distance(script))
        assert pattern.seams[best].hausdorff_distance(script) < 0.01, name
        unmatched.remove(best)
    assert unmatched == []


def test_paper_layout_is_one_air_path():
    pattern = seam_pattern(make_design())
    assert pattern.air.geom_type == "Polygon"
    assert check_pattern(make_design(rig=BIG_RIG), pattern) == []
    (x, y0), (_, y1) = pattern.inlet_mouth.coords
    assert (x, y0, y1) == (157.5, 173.25, 180.0)
    assert pattern.seam_width == 1.0


def test_pitched_tubes_keep_their_width_perpendicular_to_the_seams():
    alpha = 20.0
    pattern = seam_pattern(make_design(n=4, alpha_deg=alpha))
    a = math.radians(alpha)
    for k in range(5):
        (x0, y0), (x1, y1) = pattern.seams[k].coords
        assert (x0, x1) == pytest.approx((0.0, 150 * math.cos(a)))
        assert y0 == pytest.approx(k * 15 / math.cos(a))
        assert y1 - y0 == pytest.approx(150 * math.sin(a))
    assert pattern.seams[1].distance(pattern.seams[0].interpolate(0.5, normalized=True)) == (
        pytest.approx(15.0)
    )


def two_zone_design(alpha_lo, alpha_hi, **kw):
    lo = make_tubes([15 * MM] * 3, alpha=math.radians(alpha_lo), zone="lo")
    hi = make_tubes([15 * MM] * 3, alpha=math.radians(alpha_hi), zone="hi", start=3)
    zones = (Zone("lo", 0, 3, math.radians(alpha_lo)), Zone("hi", 3, 3, math.radians(alpha_hi)))
    return make_design(tubes=lo + hi, zones=zones, rig=BIG_RIG, **kw)


@pytest.mark.parametrize(("lo", "hi"), [(0, 10), (20, 0), (-15, 5)])
def test_zone_transition_is_a_wedge_with_its_width_at_the_narrow_end(lo, hi):
    design = two_zone_design(lo, hi)
    pattern = seam_pattern(design)
    assert wedge_tubes(design.network) == [2]
    low, high = pattern.seams[2], pattern.seams[3]
    ends = [low.distance(LineString([c, c])) for c in high.coords]
    ends += [high.distance(LineString([c, c])) for c in low.coords]
    spread = 150 * abs(math.tan(math.radians(hi)) - math.tan(math.radians(lo)))
    assert 14.0 < min(ends) < 15.5
    assert max(ends) - min(ends) == pytest.approx(spread, rel=0.15)
    problems = check_pattern(design, pattern)
    assert [p.severity for p in problems] == ["warning"]
    assert "wedge" in problems[0].message and problems[0].path == "network.zones"


def test_manifold_feeds_every_tube_from_one_strip():
    design = make_design(n=6, connection="manifold", rig=BIG_RIG)
    pattern = seam_pattern(design)
    assert pattern.air.geom_type == "Polygon"
    assert "manifold outer" in pattern.seam_labels and "end seam left" in pattern.seam_labels
    outer = pattern.seams[pattern.seam_labels.index("manifold outer")]
    assert outer.coords[0][0] == pytest.approx(150 + 6.75)
    assert check_pattern(design, pattern) == []


def test_left_inlet_mirrors_the_right_one():
    right = seam_pattern(make_design(n=4))
    left = seam_pattern(
        replace(make_design(n=4), inlet=Inlet("luer-3/32", 6.75 * MM, 7.5 * MM, "left"))
    )
    xr, xl = right.inlet_mouth.coords[0][0], left.inlet_mouth.coords[0][0]
    assert xr == pytest.approx(157.5) and xl == pytest.approx(-7.5)
    assert left.air.area == pytest.approx(right.air.area, rel=1e-9)


def test_extra_seams_are_added_in_mm():
    design = with_network(make_design(n=3), extra_seams=(((0.050, 0.020), (0.060, 0.025)),))
    pattern = seam_pattern(design)
    assert pattern.seam_kinds[-1] == "extra" and pattern.seam_labels[-1] == "extra seam 0"
    assert list(pattern.seams[-1].coords) == [(50.0, 20.0), (60.0, 25.0)]


def test_patches_are_inset_from_the_weld_edge_on_their_face():
    pattern = seam_pattern(make_design(n=4, patch_faces=["recto", "verso", None]))
    assert [(p.tube, p.face) for p in pattern.patches] == [(0, "recto"), (1, "verso"), (3, "recto")]
    inset = 0.5 + 1.5  # half seam + margin, mm
    assert pattern.patches[1].outline.bounds == pytest.approx(
        (inset, 15 + inset, 150 - inset, 30 - inset)
    )


def test_registration_marks_sit_between_the_welds_and_the_cut():
    pattern = seam_pattern(with_network(make_design(n=3), registration_marks=True))
    assert len(pattern.marks) == 8
    for mark in pattern.marks:
        assert pattern.outline.contains(mark)
        assert mark.distance(pattern.welded) > 0.5


zone_angles = st.lists(st.integers(-25, 25), min_size=1, max_size=3)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    angles=zone_angles,
    counts=st.lists(st.integers(1, 4), min_size=3, max_size=3),
    widths=st.lists(st.integers(8, 25), min_size=12, max_size=12),
    length=st.integers(60, 250),
    connection=st.sampled_from(["serpentine", "manifold"]),
    side=st.sampled_from(["left", "right"]),
    seam=st.sampled_from([0.6, 1.0, 1.5]),
)
def test_any_reasonable_design_is_airtight(angles, counts, widths, length, connection, side, seam):
    """Property: tubes >= 8 mm, |alpha| <= 25 deg, up to 3 zones: no errors, one air region."""
    tubes, zones, start = (), [], 0
    for z, (deg, count) in enumerate(zip(angles, counts[: len(angles)], strict=True)):
        ws = [w * MM for w in widths[start : start + count]]
        tubes += make_tubes(ws, alpha=math.radians(deg), zone=f"z{z}", start=start)
        zones.append(Zone(f"z{z}", start, count, math.radians(deg)))
        start += count
    design = make_design(
        tubes=tubes,
        zones=tuple(zones),
        length=length * MM,
        seam_width=seam * MM,
        connection=connection,
        rig=BIG_RIG,
        inlet=Inlet("luer-3/32", 6.75 * MM, 7.5 * MM, side),
    )
    pattern = seam_pattern(design)
    errors = [str(p) for p in check_pattern(design, pattern) if p.severity == "error"]
    assert errors == []
    assert pattern.air.geom_type == "Polygon"
    assert pattern.outline.buffer(seam * 2).contains(pattern.welded)

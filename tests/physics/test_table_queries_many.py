"""The contact and opening tables read as arrays (issue 24) against their one-point queries.

``contact_table.query_many`` and ``opening_table.query_many`` (through ``tabled.branches``
and ``tabled.openings``) must give at every P* of one (r, e/W) the very answer of the
one-point query, to the bit: on the grid, before the onset, past the top of the branch
axis, at P* <= 0, and where the table refuses the (r, e) stencil or the opening estimate.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from tubenet_cli.physics.contact import tabled
from tubenet_cli.physics.tables import contact_table, opening_table

PLACES = [  # (r, e/W): inside, near the edges of the grid, refused, outside
    (10.0, 0.05),
    (10.0, 0.0),
    (3.7, 0.12),
    (14.6, 0.174),  # onset rising steeply: refused (ONSET_SPREAD)
    (100.0, 0.01),
    (250.0, 0.2),
    (999.0, 0.249),
    (2.0, 0.0),
    (1.5, 0.05),  # below the r axis
    (50.0, 0.3),  # beyond the e axis
]


def _p_stars(ratio: float, seam_ratio: float) -> list[float]:
    on = tabled.log_onset(ratio, seam_ratio)
    centre = math.exp(on) if on is not None else 100.0
    grid = list(np.geomspace(centre / 3, 2e4, 37))  # before the onset .. past P* = 1e4
    return [*grid, centre, math.nextafter(centre, 0.0), 0.0, -1.0, 1e4, 1.0001e4]


def _same(a, b) -> None:
    assert (a is None) == (b is None)
    if a is not None:
        assert list(a) == list(b)  # the same fields in the same order
        assert [repr(v) for v in a.values()] == [repr(v) for v in b.values()]


@pytest.mark.parametrize(("ratio", "seam_ratio"), PLACES)
def test_branches_are_the_one_point_queries(ratio, seam_ratio):
    stars = _p_stars(ratio, seam_ratio)
    many = tabled.branches(stars, ratio, seam_ratio)
    assert len(many) == len(stars)
    for p, found in zip(stars, many, strict=True):
        _same(found, tabled.branch(p, ratio, seam_ratio))


@pytest.mark.parametrize(("ratio", "seam_ratio"), PLACES[:7])
def test_openings_are_the_one_point_queries(ratio, seam_ratio):
    stars = _p_stars(ratio, seam_ratio)[::3]
    many = tabled.openings(stars, ratio, seam_ratio)
    for p, found in zip(stars, many, strict=True):
        _same(found, tabled.opening(p, ratio, seam_ratio))


def test_the_places_cover_every_answer():
    """The cases above are met: answers on the grid, before the onset, refused points."""
    kinds = set()
    for ratio, seam_ratio in PLACES:
        for found in tabled.branches(_p_stars(ratio, seam_ratio), ratio, seam_ratio):
            kinds.add("none" if found is None else ("grid" if "phi" in found else "before"))
    assert kinds == {"none", "grid", "before"}
    opened = [o for r, e in PLACES[:7] for o in tabled.openings(_p_stars(r, e)[::3], r, e)]
    assert any(o is None for o in opened) and any(o is not None for o in opened)


def test_stencils_are_the_one_point_stencils_shifted_too():
    data = opening_table._data()
    stars = _p_stars(10.0, 0.05)
    for shift in [(0, 0, 0), (1, 0, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]:
        found = contact_table.stencils(stars, 10.0, 0.05, None, data, shift)
        on = 0
        for q, p in enumerate(stars):
            one = contact_table.stencil(p, 10.0, 0.05, None, data, shift)
            state = -1 if one is None else (0 if one[1] is None else 1)
            assert found.state[q] == state
            if state == 1:
                ir, ie, iu, w_r, w_e, w_u = one[1]
                assert (ir, ie) == found.plane[:2] and iu == found.iu[on]
                assert w_u.tobytes() == found.w_u[on].tobytes()
                row = contact_table.interpolate_many(data["stack"], found)[on]
                assert row.tobytes() == contact_table.interpolate(data["stack"], one[1]).tobytes()
                on += 1


def test_no_points_and_no_table_answer_empty_lists():
    assert tabled.branches([], 10.0, 0.05) == []
    assert tabled.openings([], 10.0, 0.05) == []
    assert tabled.branches([0.0, -1.0], 10.0, 0.05) == [None, None]


def test_with_opening_is_dataclasses_replace():
    from dataclasses import replace

    from tubenet_cli.network.contact_model import _with_opening
    from tubenet_cli.physics.contact.curve import contact_curve

    sec = contact_curve([300.0], 10.0, 0.05, opening=False, table=True)[0]
    assert sec.in_contact and sec.opening_angle is None
    for angle in (0.0123, None):
        made = _with_opening(sec, angle)
        assert made == replace(sec, opening_angle=angle) and made is not sec
        assert type(made) is type(sec) and sec.opening_angle is None


def test_table_sections_are_the_one_point_cross_sections():
    """api.table_sections (the section table's one-point interpolation, batched) against
    cross_section point by point, to the bit, inside the table and outside it."""
    from tubenet_cli.physics.api import cross_section, table_sections
    from tubenet_cli.physics.tables import section_table

    rng = np.random.default_rng(7)
    for ratio in (1.0, 2.5, 25.0, 800.0):
        low, high = section_table.TABLE_P_RANGE
        stars = np.exp(rng.uniform(math.log(low), math.log(high), 60)).tolist()
        stars += [low, high, 0.5 * low]  # the ends, and one point solved directly
        many = table_sections(stars, ratio)
        for p, sec in zip(stars, many, strict=True):
            one = cross_section(p, ratio)
            assert sec.source == one.source == ("table" if p >= low else sec.source)
            for field in dataclasses.fields(one):
                if field.name != "profile":
                    assert repr(getattr(sec, field.name)) == repr(getattr(one, field.name))
    assert table_sections([], 10.0) == []


def test_the_spline_at_many_points_is_the_one_point_spline():
    from tubenet_cli.physics.tables import section_table

    spline = section_table._spline()
    rng = np.random.default_rng(3)
    x = rng.uniform(spline.tx[0] - 0.5, spline.tx[-1] + 0.5, 300)  # with extrapolation
    y = rng.uniform(spline.ty[0], spline.ty[-1], 300)
    rows = spline.at_many(x, y)
    for q in range(x.size):
        assert rows[q].tobytes() == spline.at(float(x[q]), float(y[q])).tobytes()

""" "Welded shut" from probe squares: the same tubes as from the air areas, fewer areas.

Reference: the exact test, every tube region's air area (``areas_within``, one subdivision
of the air) below ``_MIN_AREA``, and ``check_pattern`` with the probes switched off
(``_PROBE_AT = ()``: the areas of every tube, the old path).
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from tests.fabrication.test_airtight import DESIGNS
from tests.factories import MM, default_rig, make_design, make_tubes
from tubenet_cli.design.loader import load_design
from tubenet_cli.fabrication import airtight
from tubenet_cli.fabrication.airtight import _MIN_AREA, _Regions, check_pattern
from tubenet_cli.fabrication.seams import seam_pattern
from tubenet_cli.fabrication.spatial import areas_within

RIG = default_rig(origin=(40 * MM, 40 * MM))


def _exact(pattern):
    return [
        k for k, a in enumerate(areas_within(pattern.air, pattern.tube_regions)) if a < _MIN_AREA
    ]


def _with_extra(design, extra):
    return replace(design, network=replace(design.network, extra_seams=tuple(extra)))


def _cases():
    yield "shipped", [load_design(p) for p in DESIGNS]
    # tube 1 is 1 mm wide between 1 mm seams: welded shut; tube 2 (2 mm) keeps 1 mm of air
    # along it, too narrow for a probe square (1.41 mm): the areas decide
    widths = [15 * MM, 1 * MM, 2 * MM, 15 * MM]
    yield "narrow", [make_design(rig=RIG, tubes=make_tubes(widths))]
    yield "narrow manifold", [make_design(rig=RIG, tubes=make_tubes(widths), connection="manifold")]
    # an extra seam along the middle of tube 0 (welds the middle probe), one across tube 2
    base = make_design(rig=RIG, n=4, width=10 * MM)
    yield (
        "extra seams",
        [
            _with_extra(base, [((50 * MM, 5 * MM), (100 * MM, 5 * MM))]),
            _with_extra(base, [((75 * MM, 20.5 * MM), (75 * MM, 29.5 * MM))]),
            make_design(rig=RIG, n=5, alpha_deg=10.0),
        ],
    )


@pytest.mark.parametrize("name,designs", list(_cases()), ids=[c[0] for c in _cases()])
def test_welded_shut_agrees_with_the_air_areas(name, designs):
    for design in designs:
        pattern = seam_pattern(design)
        assert _Regions(pattern).welded_shut() == _exact(pattern), design.name


def test_the_narrow_tube_is_found_welded_shut_by_the_areas():
    design = make_design(rig=RIG, tubes=make_tubes([15 * MM, 1 * MM, 2 * MM, 15 * MM]))
    pattern = seam_pattern(design)
    regions = _Regions(pattern)
    found = regions.welded_shut()
    assert 1 in found and found == _exact(pattern)
    assert regions._air is not None  # the probes could not vouch for tubes 1 and 2


@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.rsplit("/", 1)[-1])
def test_shipped_designs_need_no_areas(path):
    regions = _Regions(seam_pattern(load_design(path)))
    assert regions.welded_shut() == []
    assert regions._air is None  # every tube vouched for by a probe: no subdivision


def test_the_middle_probe_welded_over_falls_back_to_another_probe():
    base = make_design(rig=RIG, n=4, width=10 * MM)
    design = _with_extra(base, [((50 * MM, 5 * MM), (100 * MM, 5 * MM))])
    regions = _Regions(seam_pattern(design))
    assert regions.welded_shut() == [] and regions._air is None  # the ends' probes


def test_check_pattern_is_the_same_without_the_probes(monkeypatch):
    designs = [d for _, group in _cases() for d in group]
    found = [check_pattern(d, seam_pattern(d)) for d in designs]
    monkeypatch.setattr(airtight, "_PROBE_AT", ())
    assert [check_pattern(d, seam_pattern(d)) for d in designs] == found
    assert any("welded shut" in p.message for group in found for p in group)

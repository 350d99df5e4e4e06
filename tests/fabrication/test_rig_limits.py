"""The rig plausibility table: every ranged key checked, docs/fabrication.md in sync, the paper inside."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.factories import default_rig, make_design
from tubenet_cli.fabrication.rig_limits import RIG_LIMITS, limits_table, rig_problems

ROOT = Path(__file__).resolve().parents[2]


def test_the_fabrication_doc_prints_the_table():
    readme = (ROOT / "docs" / "fabrication.md").read_text()
    for key, hard, typical, source in limits_table():
        assert f"| `{key}` | {hard} | {typical} | {source} |" in readme


def test_the_papers_rig_is_typical():
    """Supp. B: 300 mm/min, 450 C, 300 g, 1.6 mm tip: no problem at all."""
    assert rig_problems(make_design(rig=default_rig())) == []


@pytest.mark.parametrize("limit", RIG_LIMITS, ids=lambda lim: lim.key)
def test_each_key_has_a_hard_and_a_typical_bound(limit):
    lo, hi = limit.hard
    t_lo, t_hi = limit.typical
    assert lo <= t_lo <= t_hi <= hi and limit.source
    base = 0.0
    if limit.relative_to is not None:
        base = getattr(default_rig(), limit.relative_to) * limit.scale
    just_out = (hi * 1.01 + 1e-6 + base) / limit.scale
    rig = default_rig(**{limit.key: int(just_out) if limit.key == "passes" else just_out})
    if limit.key == "travel_height":  # keep the park height above it
        rig = default_rig(travel_height=just_out, park_height=just_out + 0.05)
    problems = [p for p in rig_problems(make_design(rig=rig)) if p.path == f"rig.{limit.key}"]
    if limit.key == "passes":  # 10.1 -> 10 passes is inside; 11 is not
        problems = [
            p
            for p in rig_problems(make_design(rig=default_rig(passes=11)))
            if p.path == "rig.passes"
        ]
    assert [p.severity for p in problems] == ["error"]
    assert "usable range" in problems[0].message

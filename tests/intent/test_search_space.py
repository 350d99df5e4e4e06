"""The search space of a goal: the tip-narrowed range, tied widths, an answer on a bound."""

from __future__ import annotations

import pytest

from tests.intent.helpers import design_text
from tubenet_cli.design.checks import TIP_MARGIN
from tubenet_cli.design.goal import read_goal_text
from tubenet_cli.intent.search import Search
from tubenet_cli.intent.solve import Bound, solve_goal

RADIUS = '  - {pressure: "20 kPa", radius: "40 mm", tolerance: "50 %"}\n'


def test_widths_below_the_tip_are_cut_and_tied_widths_share_the_common_range():
    text = design_text(
        count=2,
        width='[{between: ["1 mm", "20 mm"]}, {between: ["8 mm", "16 mm"]}]',
        targets=RADIUS,
    )
    search = Search(read_goal_text(text, "g.yaml"), None, None)
    tip = 1.6e-3 + 1e-3  # the factory rig's iron tip + the seam width (validate's rule)
    assert search.tip_width == pytest.approx(tip, rel=1e-12)
    assert search.low[0] == pytest.approx(tip + TIP_MARGIN, rel=1e-12)
    assert search.reason == {0: "tip"}
    assert (search.low[1], search.high[0], search.high[1]) == (0.008, 0.02, 0.016)
    # tied: one value u moves both widths together over [max of lows, min of highs]
    assert search.values([0.25], (), tied=True) == pytest.approx([0.010, 0.010], rel=1e-12)
    free = search.values([0.25, 0.5], (), tied=False)
    assert free == pytest.approx([search.low[0] + 0.25 * (0.02 - search.low[0]), 0.012])
    assert search.u_of(free) == pytest.approx([0.25, 0.5], rel=1e-12)


@pytest.mark.parametrize(
    ("radius", "side", "end"), [("5 mm", "upper", 0.010), ("300 mm", "lower", 0.008)]
)
def test_an_answer_on_an_end_of_its_range_is_reported_as_a_bound(radius, side, end):
    """Wider tubes curl tighter: too small a radius ends on the widest, too large on the narrowest."""
    text = design_text(
        width='{between: ["8 mm", "10 mm"]}',
        targets=f'  - {{pressure: "20 kPa", radius: "{radius}", tolerance: "2 %"}}\n',
    )
    goal = read_goal_text(text, "g.yaml")
    found = solve_goal(goal)
    assert not found.feasible
    assert found.bounds == (Bound(goal.free[0], side, end, "range"),)
    assert found.values[0] == pytest.approx(end, abs=1e-9)

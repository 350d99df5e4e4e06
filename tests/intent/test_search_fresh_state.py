"""`tubenet design` gives the same answer whatever the process computed before.

The search reads process-wide caches (predict's sections, the warm contact solvers and
contact sections, the tables, the fabrication strokes). A leak would make the answer
depend on the order of earlier work (session 3 saw the infeasible goal below end on its
start value once, after other tests). Reference: the same goal solved in a fresh
interpreter; here it is solved after calls that fill every one of those caches.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from tests.intent.helpers import design_text
from tubenet_cli.design.goal import read_goal_text
from tubenet_cli.intent.solve import solve_goal

ROOT = Path(__file__).resolve().parents[2]
INFEASIBLE = design_text(
    width='{between: ["8 mm", "16 mm"]}',
    targets='  - {pressure: "20 kPa", radius: "25 mm", tolerance: "2 %"}\n'
    '  - {pressure: "20 kPa", radius: "40 mm", tolerance: "4 %"}\n',
)
CONTACT = design_text(
    width='{between: ["8 mm", "16 mm"]}',
    targets='  - {pressure: "3000 kPa", radius: "20 mm", tolerance: "1 %"}\n',
).replace('["20 kPa"]', '["3000 kPa"]')

_FRESH = """
import json, sys
from tubenet_cli.design.goal import read_goal_text
from tubenet_cli.intent.solve import solve_goal
said = []
found = solve_goal(read_goal_text(sys.stdin.read(), "g.yaml"), progress=said.append)
print(json.dumps([repr(found.values), repr(found.worst), found.evaluations, said]))
"""


def _answer(text: str) -> list:
    said: list[str] = []
    found = solve_goal(read_goal_text(text, "g.yaml"), progress=said.append)
    return [repr(found.values), repr(found.worst), found.evaluations, said]


def _fresh(text: str) -> list:
    done = subprocess.run(
        [sys.executable, "-c", _FRESH], input=text, capture_output=True, text=True, cwd=ROOT,
        check=True,
    )  # fmt: skip
    return json.loads(done.stdout)


def _fill_the_caches() -> None:
    from tubenet_cli.design.loader import load_design_text
    from tubenet_cli.fabrication.preflight import preflight
    from tubenet_cli.mechanics import load_network
    from tubenet_cli.network.predict import predict_network

    for width in ("11 mm", "12 mm", "13.28 mm"):
        design, _ = load_design_text(design_text(width=f'"{width}"'))
        predict_network(design, [5e3, 19.99e3, 20e3, 20.01e3, 3000e3], contact=True)
        preflight(design)
        load_network(design, 20e3, "pull", [0.1, 0.5])
    solve_goal(read_goal_text(CONTACT, "c.yaml"))  # refits with contact
    solve_goal(read_goal_text(INFEASIBLE, "g.yaml"), targets=[0])  # one target alone
    solve_goal(read_goal_text(INFEASIBLE, "g.yaml"), targets=[1])


def test_the_search_answers_the_same_after_other_work_as_in_a_fresh_process():
    fresh = _fresh(INFEASIBLE)
    assert fresh[0] != "[0.012]"  # not the start value
    _fill_the_caches()
    assert _answer(INFEASIBLE) == fresh
    assert _answer(INFEASIBLE) == fresh  # and again, every cache now warm
    assert _answer(CONTACT) == _fresh(CONTACT)

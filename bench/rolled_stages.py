"""The rolled states' share of a long sweep (issue 24): ``sweep_stages`` plus ``_rolled``.

``python bench/rolled_stages.py [STEPS]`` (default 10 000) runs ``sweep_stages.stages``
with four more functions timed: ``roll_up._rolled`` (a rolled state: its closing limits,
its solve, its chain shape, its drawn sheets, its contacts and the free-body balance),
and, within it, ``chain_shape`` (a dense sweep's: ``placed_chain_shape``) and
``state_sheets``; it prints the CPU seconds of the
rolled solves (all, the fast path, SLSQP) and of ``_rolled``'s own work: ``_rolled``
less its closing limits, solves, chain shape and drawn sheets (the contacts, the
springs, the balance, the state's copies; the timers' own cost included).
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

import sweep_stages  # noqa: E402

from tubenet_cli.mechanics import roll_up  # noqa: E402

EXTRA = (
    (roll_up, "_rolled", "rolled states (_rolled, all of it)"),
    (roll_up, "chain_shape", "  chain shape (in _rolled)"),
    (roll_up, "placed_chain_shape", "  chain shape (in _rolled)"),  # a dense sweep's
    (roll_up, "state_sheets", "  drawn sheets (in _rolled)"),
)
SHOWN = (
    "total",
    "roll-up (the rest of the pipeline)",
    "  rolled solves",
    "    fast path (Newton, last active set)",
    "    SLSQP path",
    "  closing limits",
    "rolled states (_rolled, all of it)",
    "  chain shape (in _rolled)",
    "  drawn sheets (in _rolled)",
)


def main(argv: list[str]) -> int:
    steps = int(argv[0]) if argv else 10_000
    saved = sweep_stages.WRAPPED
    sweep_stages.WRAPPED = saved + EXTRA
    try:
        with tempfile.TemporaryDirectory() as tmp:
            totals = sweep_stages.stages(sweep_stages.sweep_design(steps, Path(tmp)))
    finally:
        sweep_stages.WRAPPED = saved
    print(f"{'CPU seconds, after the imports':<52}{steps:>12} steps")
    for label in SHOWN:
        print(f"{label:<52}{totals.get(label, 0.0):>18.3f}")
    parts = (
        "  rolled solves",
        "  closing limits",
        *dict.fromkeys(label for *_, label in EXTRA[1:]),
    )
    own = totals.get(EXTRA[0][2], 0.0) - sum(totals.get(label, 0.0) for label in parts)
    print(f"{'  _rolled own work (the rest of it)':<52}{own:>18.3f}")
    print(f"{'(rolled by the fast path)':<52}{totals.get('(rolled by the fast path)', 0):>18.0f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

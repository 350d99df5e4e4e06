"""The roll-up's compiled SLSQP and NNLS loaded without ``scipy.optimize`` (issue 24).

In a fresh interpreter a cold roll-up (SLSQP continuation, NNLS start of the polish)
must import neither ``scipy.optimize``'s Python modules nor ``scipy.linalg``, and give the
bits it gives where ``scipy.optimize`` was imported first (the ordinary routines);
``slsqp.nnls`` must give the bits of ``scipy.optimize.nnls``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import nnls as scipy_nnls

from tubenet_cli.mechanics import slsqp

ROOT = Path(__file__).resolve().parents[2]

ROLL = """
import json, sys
import numpy as np
{first}
from tubenet_cli.mechanics.self_contact import solve_rolled
from tubenet_cli.mechanics.springs import SeamSprings
rolled = solve_rolled(np.ones(12), SeamSprings.linear(np.full(11, -0.8), 1.0), np.full(12, 0.12))
loaded = sorted(m for m in sys.modules if m.startswith(("scipy.optimize", "scipy.linalg")))
print(json.dumps({{"turns": rolled.turns.tobytes().hex(), "forces": rolled.forces.tobytes().hex(),
                   "loaded": loaded}}))
"""


def _roll(first: str) -> dict:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    done = subprocess.run(
        [sys.executable, "-c", ROLL.format(first=first)],
        capture_output=True,
        text=True,
        env=env,
        check=True,
    )
    result: dict = json.loads(done.stdout.splitlines()[-1])
    return result


@pytest.mark.skipif(
    slsqp._version() is None or not slsqp.ALONE[0] <= slsqp._version() < slsqp.ALONE[1],
    reason="scipy version not checked",
)
def test_a_cold_roll_up_loads_the_routines_alone_with_the_same_bits():
    alone = _roll("")
    assert alone["loaded"] == ["scipy.optimize._slsqplib"]  # no scipy.linalg, no _optimize
    ordinary = _roll("import scipy.optimize")
    assert "scipy.optimize._optimize" in ordinary["loaded"]
    assert alone["turns"] == ordinary["turns"] and alone["forces"] == ordinary["forces"]
    assert len(alone["forces"]) > 0


def test_nnls_is_the_bits_of_scipys():
    rng = np.random.default_rng(2)
    active = 0
    for _ in range(500):
        m, n = int(rng.integers(2, 12)), int(rng.integers(1, 12))
        a, b = rng.normal(size=(m, n)), rng.normal(size=m)
        x = slsqp.nnls(a, b)
        assert x.tobytes() == scipy_nnls(a, b)[0].tobytes()
        active += bool(np.any(x == 0.0)) and bool(np.any(x > 0.0))
    assert active > 50  # some bounds held, some not
    with pytest.raises(ValueError):
        slsqp.nnls(np.ones((3, 2)), np.array([1.0, np.inf, 0.0]))

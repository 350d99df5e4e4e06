"""A long coiled cantilever under its own weight: the path folds and the chain snaps downhill.

Before issue 24 the gravity continuation ended at the fold ("no equilibrium found
beyond gamma = 0.745" for 100 finger tubes) after minutes of dense solves for
large networks. Now the chain descends to a stable state under the full weight:
checked here as an equilibrium (residual at Newton's tolerance) that is stable
(the tridiagonal Hessian positive definite) and lies below the last state of
the branch in potential energy.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from tubenet_cli.design.loader import load_design_text
from tubenet_cli.mechanics import equilibrium as eq
from tubenet_cli.mechanics.network_load import _loading, network_chain

FINGER = Path(__file__).resolve().parents[2] / "designs" / "finger.yaml"


def _coiled_finger(tubes: int):
    text = FINGER.read_text().replace("count: 7", f"count: {tubes}")
    design, _ = load_design_text(text, "coiled-finger.yaml")
    chain, _, _, _ = network_chain(design, 20e3, self_weight=True)
    return chain, _loading("cantilever", -0.5 * math.pi, -0.5 * math.pi)


def test_the_coil_snaps_to_a_stable_equilibrium_under_its_full_weight():
    chain, loading = _coiled_finger(100)
    system = eq.EquilibriumEquations(chain, loading)
    state = eq.solve_path(chain, loading, [0.0])[0]
    z = state.theta[1:]
    residual = system.residual(z, 0.0, 1.0)
    assert float(np.max(np.abs(residual))) <= 10 * 1e-11 * system.scale(0.0)
    diag, off, _ = system.parts(z, 0.0, 1.0)
    hessian = np.diag(diag[1:]) + np.diag(off[1:], 1) + np.diag(off[1:], -1)
    assert np.linalg.eigvalsh(hessian)[0] > 0.0


def test_the_snapped_state_is_downhill_of_the_end_of_the_branch():
    chain, loading = _coiled_finger(100)
    system = eq.EquilibriumEquations(chain, loading)
    z = eq._initial(chain, loading)
    branch_end = eq._follow(system, z, 0.0, 0.74, "gamma", 0.0)  # just before the fold
    snapped = eq.solve_path(chain, loading, [0.0])[0].theta[1:]
    assert system.lagrangian(snapped, 0.0, 1.0) < system.lagrangian(branch_end, 0.0, 1.0)


def test_a_pulled_chain_never_descends():
    chain, _ = _coiled_finger(10)
    system = eq.EquilibriumEquations(chain, _loading("pull", 0.0, -0.5 * math.pi))
    assert eq._descend(system, eq._initial(chain, system.loading), 0.0, 1.0) is None

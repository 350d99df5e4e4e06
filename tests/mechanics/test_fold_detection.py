"""The fold of the gravity continuation is recognised at the first failed step (issue 24).

Natural continuation cannot pass a fold: the old code shrank its step 40 times (each a
failed Newton of 60 iterations) before descending. ``fold_ahead`` (``mechanics/fold.py``:
pseudo-arclength steps, the load turning back and the Hessian turning indefinite)
recognises it at the first failure. Checked here: where failed steps recover (a
near-fold of a 1000-tube coil, the smallest eigenvalue dipping to 3e-9 and rising again)
the path is the one taken without the test, state for state, bit for bit; at a fold the
descent starts at the first failure; and the test itself on the branch of a 100-tube
coil: a fold just beyond the end of the branch, none on the branch well before it.
"""

from __future__ import annotations

import numpy as np

from tests.mechanics.test_snap_through import _coiled_finger
from tubenet_cli.mechanics import equilibrium as eq
from tubenet_cli.mechanics.fold import fold_ahead


def _recorded(monkeypatch, chain, loading, fold_test: bool):
    """The Newton solves of ``solve_path`` (load, converged or not, state bytes) and folds."""
    newton, fold_ahead = eq._newton, eq._fold_ahead
    solves: list[tuple[float, bool, bytes]] = []
    folds: list[tuple[bool, int]] = []  # each fold test's answer, and the solves before it

    def recording_newton(system, z, force, gamma):
        out = newton(system, z, force, gamma)
        solves.append((gamma, out is not None, b"" if out is None else out.tobytes()))
        return out

    def recording_fold(*args):
        found = fold_ahead(*args) if fold_test else False
        folds.append((found, len(solves)))
        return found

    monkeypatch.setattr(eq, "_newton", recording_newton)
    monkeypatch.setattr(eq, "_fold_ahead", recording_fold)
    state = eq.solve_path(chain, loading, [0.0])[0]
    monkeypatch.undo()
    return solves, folds, state


def test_a_path_that_recovers_is_followed_unchanged(monkeypatch):
    chain, loading = _coiled_finger(1000)
    plain, _, _ = _recorded(monkeypatch, chain, loading, fold_test=False)
    tested, folds, _ = _recorded(monkeypatch, chain, loading, fold_test=True)
    recovered = [k for k in range(1, len(plain)) if not plain[k - 1][1] and plain[k][1]]
    assert len(recovered) >= 5  # failed steps that recover: the near-fold
    answers = [found for found, _ in folds]
    assert answers.count(False) >= 5 and answers[-1] is True  # no fold there; then one
    before = folds[-1][1]  # the solves before the descent
    assert before < len(plain) - 20  # the descent started sooner (the old code: 30 more)
    assert tested[:before] == plain[:before]  # every solve up to the fold, to the bit


def test_the_descent_starts_at_the_first_failed_step(monkeypatch):
    chain, loading = _coiled_finger(100)
    solves, folds, state = _recorded(monkeypatch, chain, loading, fold_test=True)
    failed = [k for k, (_, ok, _) in enumerate(solves) if not ok]
    assert len(failed) == 1 and [found for found, _ in folds] == [True]  # before: 41 failed
    system = eq.EquilibriumEquations(chain, loading)
    z = state.theta[1:]
    assert float(np.max(np.abs(system.residual(z, 0.0, 1.0)))) <= 10 * 1e-11 * system.scale(0.0)
    diag, off, _ = system.parts(z, 0.0, 1.0)
    hessian = np.diag(diag[1:]) + np.diag(off[1:], 1) + np.diag(off[1:], -1)
    assert np.linalg.eigvalsh(hessian)[0] > 0.0  # stable


def _branch_state(chain, loading, gamma: float):
    system = eq.EquilibriumEquations(chain, loading)
    z = eq._follow(system, eq._initial(chain, loading), 0.0, gamma, "gamma", 0.0)
    tangent = -system.solve(z, 0.0, gamma, system.d_gamma(z))
    return system, z, tangent


def test_the_fold_test_on_the_branch():
    chain, loading = _coiled_finger(100)
    # the fold of this coil lies just above gamma = 0.742 (the first failed step)
    system, z, tangent = _branch_state(chain, loading, 0.742)
    assert fold_ahead(system, z, 0.742, 1.0, "gamma", 0.0, tangent, eq.MAX_STEP)
    system, z, tangent = _branch_state(chain, loading, 0.3)
    assert not fold_ahead(system, z, 0.3, 1.0, "gamma", 0.0, tangent, eq.MAX_STEP)


def test_the_banded_cholesky_test_agrees_with_scipys():
    # fold.banded_cholesky calls scipy's dpbtrf as scipy.linalg.cholesky_banded does: the
    # same verdict on positive definite and indefinite tridiagonal bands, either sign of
    # the off-diagonal, and the same error type
    from scipy.linalg import cholesky_banded

    from tubenet_cli.mechanics.fold import banded_cholesky

    rng = np.random.default_rng(7)
    verdicts = set()
    for n in (1, 2, 5, 40):
        for shift in (-1.5, -0.2, 0.0, 0.3, 2.0):
            off = rng.normal(0.0, 1.0, n)
            band = np.vstack([np.append(0.0, off[1:]), 2.0 * np.abs(off) + shift + 0.1])
            try:
                cholesky_banded(band, check_finite=False)
                theirs = True
            except np.linalg.LinAlgError:
                theirs = False
            try:
                banded_cholesky(band.copy())
                ours = True
            except np.linalg.LinAlgError:
                ours = False
            assert ours == theirs, (n, shift)
            verdicts.add(ours)
    assert verdicts == {True, False}  # both cases were met

"""The tridiagonal solve of the load equations calls LAPACK directly: scipy's answer, bit for bit.

``equations.solve_banded`` replaces ``scipy.linalg.solve_banded((1, 1), ...)`` in the
Newton steps (thousands per load path); compared here with scipy on random systems
of every size the chain gives (one unknown, two, many), one and two right-hand sides,
and a singular system (the same error).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from tubenet_cli.mechanics.chain_equations import solve_banded


@pytest.mark.parametrize("n", [1, 2, 3, 10, 3000])
@pytest.mark.parametrize("columns", [0, 2])
def test_the_same_bits_as_scipy(n, columns):
    rng = np.random.default_rng(n + columns)
    band = rng.normal(size=(3, n))
    band[1] += 4.0 * np.sign(band[1])
    b = rng.normal(size=(n, columns) if columns else n)
    want = scipy.linalg.solve_banded((1, 1), band, b, check_finite=False)
    got = solve_banded(band, b)
    assert got.dtype == want.dtype and got.shape == want.shape
    assert got.tobytes() == want.tobytes()


def test_a_singular_system_raises_as_scipy_does():
    band = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
    with pytest.raises(np.linalg.LinAlgError):
        scipy.linalg.solve_banded((1, 1), band, np.ones(3), check_finite=False)
    with pytest.raises(np.linalg.LinAlgError):
        solve_banded(band, np.ones(3))

"""The plain-Python Brent root finder against scipy.optimize.brentq."""

import math

import pytest
from scipy.optimize import brentq as scipy_brentq

from tubenet_cli.physics.rods.roots import brentq

CASES = [
    (lambda x: x**3 - 2 * x - 5, 2.0, 3.0),  # Brent's own test
    (lambda x: math.cos(x) - x, 0.0, 1.0),
    (lambda x: math.exp(x) - 1e6, 0.0, 20.0),
    (lambda x: (x - 1.0) ** 3 + 0.1 * (x - 1.0), 0.0, 3.0),  # flattish root
    (lambda x: math.tanh(50 * (x - 0.3)), -1.0, 1.0),  # steep
    (lambda x: x - 1e-9, -1.0, 1.0),
]


@pytest.mark.parametrize("case", range(len(CASES)))
@pytest.mark.parametrize("xtol", [1e-6, 1e-13])
def test_same_root_as_scipy(case, xtol):
    f, a, b = CASES[case]
    ours, ref = brentq(f, a, b, xtol=xtol), scipy_brentq(f, a, b, xtol=xtol)
    assert abs(ours - ref) <= 4 * xtol + 1e-15
    assert abs(brentq(f, b, a, xtol=xtol) - ref) <= 4 * xtol + 1e-15  # either bracket order


def test_args_ends_and_errors():
    assert brentq(lambda x, k: x - k, 0.0, 5.0, args=(2.5,)) == pytest.approx(2.5, abs=1e-11)
    assert brentq(lambda x: x, 0.0, 1.0) == 0.0
    with pytest.raises(ValueError, match="different signs"):
        brentq(lambda x: x * x + 1, -1.0, 1.0)

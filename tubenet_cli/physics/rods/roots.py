"""Brent's root finder in plain Python, so that physics does not import scipy.optimize.

``scipy.optimize`` costs 0.2-0.4 s to import on this machine, more than a whole
prediction from the table (issue 12). :func:`brentq` is Brent's method (1973,
"Algorithms for minimization without derivatives", ch. 4; the ``zeroin``
algorithm also behind ``scipy.optimize.brentq``): inverse quadratic
interpolation or secant steps, safeguarded by bisection, on a bracketing
interval. ``tests/physics/test_roots.py`` checks it against scipy.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

__all__ = ["brentq"]

_EPS = 2.220446049250313e-16


def brentq(
    f: Callable[..., float],
    a: float,
    b: float,
    args: tuple[Any, ...] = (),
    xtol: float = 2e-12,
    rtol: float = 4 * _EPS,
    maxiter: int = 200,
) -> float:
    """A root of ``f(x, *args)`` in [a, b], where f(a) and f(b) differ in sign.

    Converged when the bracket is below ``xtol + rtol |x|`` (same stopping rule as scipy).

    Raises:
        ValueError: f(a) and f(b) have the same sign.
        RuntimeError: no convergence in ``maxiter`` evaluations.
    """
    fa, fb = float(f(a, *args)), float(f(b, *args))
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    if (fa > 0) == (fb > 0):
        raise ValueError("f(a) and f(b) must have different signs")
    c, fc = a, fa
    d = e = b - a
    for _ in range(maxiter):
        if abs(fc) < abs(fb):  # b is the best estimate, c the other end of the bracket
            a, b, c = b, c, b
            fa, fb, fc = fb, fc, fb
        tol = 0.5 * (xtol + rtol * abs(b))
        half = 0.5 * (c - b)
        if abs(half) <= tol or fb == 0.0:
            return b
        if abs(e) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:  # secant
                p, q = 2.0 * half * s, 1.0 - s
            else:  # inverse quadratic interpolation
                q, r = fa / fc, fb / fc
                p = s * (2.0 * half * q * (q - r) - (b - a) * (r - 1.0))
                q = (q - 1.0) * (r - 1.0) * (s - 1.0)
            if p > 0:
                q = -q
            p = abs(p)
            if 2.0 * p < min(3.0 * half * q - abs(tol * q), abs(e * q)):
                e, d = d, p / q  # accept the interpolation
            else:
                d = e = half  # bisect
        else:
            d = e = half
        a, fa = b, fb
        b += d if abs(d) > tol else math.copysign(tol, half)
        fb = float(f(b, *args))
        if (fb > 0) == (fc > 0) and fb != 0.0:  # keep the root bracketed by [b, c]
            c, fc = a, fa
            d = e = b - a
    raise RuntimeError(f"brentq: no convergence in {maxiter} iterations")

"""SLSQP with analytic derivatives, driven without ``scipy.optimize.minimize``'s wrappers.

``self_contact`` takes thousands of small SLSQP steps (a roll-up is a
continuation of a few steps, a goal's search rolls hundreds of candidates);
each costs about 16 evaluations of a few tubes' energy and gaps, and scipy's
wrappers around them (``ScalarFunction``, the constraint triage, the copies,
the bound checks) cost as much as the evaluations. :func:`minimize_slsqp` runs
scipy's own loop of ``scipy.optimize._minimize_slsqp`` (the C
``slsqp`` routine and its state dictionary; 1.16 and 1.17, newer versions get
``minimize`` until checked) on the same arrays: the same
calls of the routine with the same arguments, so the same iterates to the bit
(``tests/mechanics/test_slsqp_direct.py`` compares with ``minimize``). Where that
routine is not there, ``minimize`` is called as before.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

import numpy as np

__all__ = ["minimize_slsqp", "direct_available", "nnls"]


LIBRARY = "scipy.optimize._slsqplib"
ALONE = ((1, 17), (1, 18))
"""scipy versions [from, to) whose compiled SLSQP and NNLS (``_slsqplib``) are loaded on
their own, without ``scipy.optimize`` (whose submodules import ``scipy.linalg`` and
``scipy.sparse.linalg``: about 0.1 s of CPU of every roll-up's process), and whose
``nnls`` wrapper :func:`nnls` repeats."""


def _version() -> tuple[int, int] | None:
    try:
        import scipy

        major, minor = (int(x) for x in scipy.__version__.split(".")[:2])
    except (ImportError, ValueError):
        return None
    return major, minor


@lru_cache(maxsize=1)
def _library():
    """The extension ``scipy.optimize._slsqplib``: the one already imported, else, for
    the ALONE versions, that extension loaded by itself (it needs numpy only), else
    through ``scipy_parts.optimize_module``; None if there is none."""
    import sys

    if LIBRARY in sys.modules:
        return sys.modules[LIBRARY]
    version = _version()
    if version is not None and ALONE[0] <= version < ALONE[1]:
        try:
            import importlib.machinery
            import importlib.util

            package = importlib.util.find_spec("scipy.optimize")  # located, not run
            assert package is not None and package.submodule_search_locations is not None
            found = importlib.machinery.PathFinder.find_spec(
                LIBRARY, list(package.submodule_search_locations)
            )
            assert found is not None and found.loader is not None
            module = importlib.util.module_from_spec(found)
            found.loader.exec_module(module)
            module.slsqp, module.nnls  # noqa: B018 - the two routines used here
            return module
        except Exception:  # noqa: BLE001 - anything unexpected: through the package
            pass
    try:
        from tubenet_cli.scipy_parts import optimize_module

        return optimize_module("_slsqplib")  # without the rest of scipy.optimize
    except ImportError:
        return None


@lru_cache(maxsize=1)
def _routine():
    library = _library()
    slsqp = getattr(library, "slsqp", None)
    version = _version()
    # the state-dict interface of 1.16 and 1.17, whose loop this copies; a newer scipy
    # may change that private loop, so it gets ``minimize`` until checked here
    return slsqp if version is not None and (1, 16) <= version < (1, 18) else None


def nnls(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``scipy.optimize.nnls(a, b)[0]``: for the ALONE versions its wrapper's steps on the
    routine of :func:`_library` (the same call, the same bits), else scipy's own."""
    version = _version()
    library = _library()
    if version is None or not ALONE[0] <= version < ALONE[1] or library is None:
        from tubenet_cli.scipy_parts import optimize_module

        return np.asarray(optimize_module("_nnls").nnls(a, b)[0])
    a = np.asarray_chkfinite(a, dtype=np.float64, order="C")
    b = np.asarray_chkfinite(b, dtype=np.float64)
    if a.ndim != 2 or b.ndim != 1 or a.shape[0] != b.shape[0]:
        raise ValueError(f"nnls: shapes {a.shape} and {b.shape}")
    x, _, info = library.nnls(a, b, 3 * a.shape[1])  # maxiter: scipy's default, 3 n
    if info == 3:
        raise RuntimeError("Maximum number of iterations reached.")
    return np.asarray(x)


def direct_available() -> bool:
    """The C routine of scipy 1.16 or 1.17 is there (else ``minimize`` is called)."""
    return _routine() is not None


def minimize_slsqp(
    fun: Callable[[np.ndarray], float],
    grad: Callable[[np.ndarray], np.ndarray],
    gaps: Callable[[np.ndarray], np.ndarray],
    gaps_jac: Callable[[np.ndarray], np.ndarray],
    x0: np.ndarray,
    bounds: list[tuple[float | None, float | None]],
    ftol: float,
    maxiter: int,
) -> np.ndarray:
    """``minimize(fun, x0, jac=grad, constraints=[{"type": "ineq", "fun": gaps, "jac":
    gaps_jac}], bounds=bounds, method="SLSQP", options={"ftol": ftol, "maxiter":
    maxiter}).x``, the same bits.

    ``bounds`` has one (lower, upper) per variable, None where there is none, and no
    variable fixed (lower == upper: ``minimize`` would take it out of the problem). The
    functions get the iterate itself, not a copy: they must neither change nor keep it.
    """
    slsqp = _routine()
    if slsqp is None:
        from scipy.optimize import minimize

        result = minimize(
            fun,
            x0,
            jac=grad,
            constraints=[{"type": "ineq", "fun": gaps, "jac": gaps_jac}],
            bounds=bounds,
            method="SLSQP",
            options={"ftol": ftol, "maxiter": maxiter},
        )
        return np.asarray(result.x, dtype=float)
    n = len(x0)
    low = np.array([-np.inf if lo is None else float(lo) for lo, _ in bounds])
    high = np.array([np.inf if hi is None else float(hi) for _, hi in bounds])
    x = np.clip(np.asarray(x0, dtype=np.float64).reshape(-1), low, high)
    xl = np.where(np.isfinite(low), low, np.nan)  # the C code reads NaN as no bound
    xu = np.where(np.isfinite(high), high, np.nan)
    m = len(np.atleast_1d(gaps(x)))
    state = {
        "acc": ftol,
        "alpha": 0.0,
        "f0": 0.0,
        "gs": 0.0,
        "h1": 0.0,
        "h2": 0.0,
        "h3": 0.0,
        "h4": 0.0,
        "t": 0.0,
        "t0": 0.0,
        "tol": 10.0 * ftol,
        "exact": 0,
        "inconsistent": 0,
        "reset": 0,
        "iter": 0,
        "itermax": int(maxiter),
        "line": 0,
        "m": m,
        "meq": 0,
        "mode": 0,
        "n": n,
    }
    indices = np.zeros([max(m + 2 * n + 2, 1)], dtype=np.int32)
    size = n * (n + 1) // 2 + 3 * m * n - (m + 5 * n + 7) * 0 + 9 * m + 8 * n * n + 35 * n + 28
    if m == 0:  # no inequality constraints: scipy tops up the workspace
        size += 2 * n * (n + 1)
    buffer = np.zeros(max(size, 1), dtype=np.float64)
    fx = _scalar(fun(x))
    g = _gradient(grad(x))
    mult = np.zeros([max(1, m + 2 * n + 2)], dtype=np.float64)
    c = np.zeros([max(1, m), n], dtype=np.float64, order="F")
    d = np.zeros([max(1, m)], dtype=np.float64)
    if m:
        c[:m, :] = _matrix(gaps_jac(x))
        d[:m] = _vector(gaps(x))
    while True:
        slsqp(state, fx, g, c, d, x, mult, xl, xu, buffer, indices)
        mode = state["mode"]
        if mode == 1:  # the objective and the constraints at the new x
            fx = _scalar(fun(x))
            if m:
                d[:m] = _vector(gaps(x))
        if mode == -1:  # their derivatives
            g = _gradient(grad(x))
            if m:
                c[:m, :] = _matrix(gaps_jac(x))
        if abs(mode) != 1:
            return x


# scipy's loop makes its inputs arrays of the right dimensions; for what self_contact
# passes (a float, 1-D and 2-D float arrays) that is the object itself, taken at once


def _scalar(fx):
    if type(fx) is float:
        return fx
    return fx if np.isscalar(fx) else np.asarray(fx).item()


def _gradient(value):  # np.atleast_1d(value)
    return value if type(value) is np.ndarray and value.ndim else np.atleast_1d(value)


def _vector(value):  # np.atleast_1d(value).ravel()
    return value if type(value) is np.ndarray and value.ndim == 1 else np.atleast_1d(value).ravel()


def _matrix(value):  # np.atleast_2d(value)
    return value if type(value) is np.ndarray and value.ndim == 2 else np.atleast_2d(value)

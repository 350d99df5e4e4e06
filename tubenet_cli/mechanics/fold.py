"""Is there a fold of the equilibrium branch just ahead? (continuation in a load; SI)

Used by :func:`tubenet_cli.mechanics.equilibrium._follow` at the first failed step
after a converged state: natural continuation in the load (the force, or the gravity
factor of a self-weight path) cannot pass a fold, and without this test it shrank its
step 40 times, each a full failed Newton, before descending (issue 24). The test has
no side effect: where it finds no fold the path goes on exactly as before.

Along the branch, with unknowns x = (z, p) (p the load) and the unit tangent t::

    predictor   x* = x + ds t,            ds = max_step / max |t_z|
    corrector   R(z, p) = 0,  t . (x - x*) = 0       (pseudo-arclength)
                [ H   R_p ] [dz]   [-R]      H dz_a = -R,  H dz_b = R_p,
                [ t_z t_p ] [dp] = [-c]  ->  dp = (-c - t_z . dz_a) / (t_p - t_z . dz_b)

each H solve the O(n) tridiagonal one of ``equations.py``. Past a fold the load
component of the new tangent (oriented along the old one) has changed sign, and the
Hessian is no longer positive definite.
"""

from __future__ import annotations

import numpy as np

from tubenet_cli.mechanics.chain_equations import EquilibriumEquations

__all__ = ["FOLD_STEPS", "banded_cholesky", "fold_ahead"]


FOLD_STEPS = 4  # pseudo-arclength steps of the test, each turning a chord by ``max_step``


def banded_cholesky(band: np.ndarray) -> None:
    """``scipy.linalg.cholesky_banded(band, check_finite=False)`` as a test: its ``?pbtrf``
    call (upper band storage) on scipy's own routine, without the ``scipy.linalg`` package's
    imports (``physics.rods.lapack``); LinAlgError where ``band`` is not positive definite."""
    from tubenet_cli.physics.rods.lapack import routine

    _factor, info = routine("pbtrf")(band, lower=0, overwrite_ab=0)
    if info > 0:
        raise np.linalg.LinAlgError(f"{info}-th leading minor not positive definite")
    if info < 0:
        raise ValueError(f"illegal value in {-info}-th argument of internal pbtrf")


def fold_ahead(
    system: EquilibriumEquations,
    z: np.ndarray,
    value: float,
    sense: float,
    param: str,
    fixed: float,
    tangent: np.ndarray,
    max_step: float,
) -> bool:
    """True when the branch through the converged ``(z, value)`` turns back just ahead.

    Natural continuation in the load cannot pass a fold (the load has a maximum along
    the branch there): it shrinks its step towards the fold until it gives up. A few
    pseudo-arclength steps along the branch (unknowns z and the load, each step along
    the unit tangent, turning a chord by ``max_step`` (rad) at most; each corrector iteration
    two O(n) solves of the bordered system) show it: past a fold the tangent's load
    component has changed sign (the branch runs back) and the Hessian is no longer
    positive definite (the banded Cholesky fails: the branch beyond is unstable). Both
    are required; False when a step does not converge (no conclusion) or the branch
    runs on, stable, for ``FOLD_STEPS`` steps.
    """

    def loads(p: float) -> tuple[float, float]:
        return (p, fixed) if param == "force" else (fixed, p)

    def d_load(zz: np.ndarray) -> np.ndarray:
        return system.d_force(zz) if param == "force" else system.d_gamma(zz)

    t = np.append(sense * tangent, sense)  # along the branch, the way the load goes
    t /= float(np.linalg.norm(t))
    p = value
    tol = 1e3 * 1e-11 * system.scale(loads(value)[0])
    try:
        for _ in range(FOLD_STEPS):
            biggest = float(np.max(np.abs(t[:-1]), initial=0.0))
            if not np.isfinite(biggest) or biggest == 0.0:
                return False
            ds = max_step / biggest
            z_pred, p_pred = z + ds * t[:-1], p + ds * t[-1]
            z, p = z_pred.copy(), p_pred
            for _ in range(30):  # corrector on the plane normal to t through the prediction
                f, g = loads(p)
                r = system.residual(z, f, g)
                c = float(t[:-1] @ (z - z_pred) + t[-1] * (p - p_pred))
                a = system.solve(z, f, g, -r)
                b = system.solve(z, f, g, d_load(z))
                dp = (-c - float(t[:-1] @ a)) / (t[-1] - float(t[:-1] @ b))
                dz = a - b * dp
                z, p = z + dz, p + dp
                if not (np.all(np.isfinite(z)) and np.isfinite(p)):
                    return False
                if float(np.max(np.abs(dz))) < 1e-9:
                    break
            else:
                return False
            f, g = loads(p)
            if float(np.max(np.abs(system.residual(z, f, g)))) > tol:
                return False
            b = system.solve(z, f, g, d_load(z))  # dz/dp = -b along the branch here
            ahead = np.append(-b, 1.0)
            ahead /= float(np.linalg.norm(ahead))
            if float(ahead @ t) < 0:  # oriented as the branch runs (continuity)
                ahead = -ahead
            if ahead[-1] * t[-1] < 0:  # the load turned back: a fold, if unstable beyond
                diag, off, _border = system.parts(z, f, g)
                band = np.vstack([np.append(0.0, off[1:]), diag[1:]])
                banded_cholesky(band)
                return False  # still positive definite: not a fold
            t = ahead
    except np.linalg.LinAlgError:
        return True  # the load turned back and the Hessian is indefinite: a fold
    return False

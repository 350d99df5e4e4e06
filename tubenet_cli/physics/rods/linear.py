"""Small-pressure limit of the cross-section: the starting point of continuation.

Linearising Supp. C around the flat state is subtle (main text: "straightforward
linearization fails"): the axial forces do not vanish with P*. At leading order
N+ = -m and N- = +m are constants (dN/ds = T kappa is O(P*^2)), and the
deflections are linear in P*::

    ka+'' + m ka+ = -P*          (stiff rod in compression)
    ka-'' - r m ka- = r P*       (soft rod in tension)
    ka+- = -P*/m + A cos(sqrt(m) s),  -P*/m + C cosh(sqrt(r m) s)

Symmetry (ka'(0) = 0, theta(0) = 0), equal junction angles and the torque
balance ka+ + ka-/r = 0 fix A and C for each m. The vertical force balance is
then automatic, and the compression m is set by the second-order condition
x+(1/2) = x-(1/2), i.e. int theta+^2 ds = int theta-^2 ds, which is
independent of P*: m is a finite number (about 2.9 at r = 2, 5.2 at r = 10),
the "finite compression of order -3 to -5" of PHYSICS-NOTES. Dropping it
predicts phi = 0. For r = 1, m = 0 and theta- = -theta+ = P*(s^3/6 - s/24).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.records import FrozenRecord
from tubenet_cli.physics.rods.roots import brentq

__all__ = ["LinearLimit", "linear_limit", "linear_guess"]

# The 64-point Gauss-Legendre rule on [-1, 1] (symmetric): the positive nodes, ascending,
# and their weights, numpy.polynomial.legendre.leggauss(64)'s values written out (importing
# numpy.polynomial and computing them were 2 ms of every direct solve's start-up;
# tests/physics/test_direct_fast_paths.py checks them against leggauss and as a rule).
# fmt: off
_GL_HALF_X = (
    0.02435029266342443, 0.07299312178779904, 0.12146281929612054, 0.16964442042399283,
    0.21742364374000708, 0.2646871622087674, 0.31132287199021097, 0.3572201583376681,
    0.4022701579639916, 0.4463660172534641, 0.48940314570705296, 0.5312794640198946,
    0.571895646202634, 0.6111553551723933, 0.6489654712546573, 0.6852363130542333,
    0.7198818501716109, 0.7528199072605319, 0.7839723589433414, 0.8132653151227975,
    0.8406292962525803, 0.8659993981540928, 0.8893154459951141, 0.9105221370785028,
    0.9295691721319396, 0.9464113748584028, 0.9610087996520538, 0.973326827789911,
    0.983336253884626, 0.9910133714767443, 0.9963401167719552, 0.9993050417357722,
)
_GL_HALF_W = (
    0.048690957009139814, 0.04857546744150351, 0.048344762234802996, 0.04799938859645842,
    0.04754016571483042, 0.046968182816210076, 0.04628479658131447, 0.045491627927418184,
    0.044590558163756566, 0.04358372452932355, 0.04247351512365361, 0.041262563242623576,
    0.039953741132720544, 0.03855015317861564, 0.03705512854024009, 0.0354722132568823,
    0.033805161837141794, 0.032057928354851495, 0.030234657072402554, 0.028339672614259535,
    0.02637746971505491, 0.0243527025687112, 0.02227017380838297, 0.020134823153530088,
    0.017951715775697284, 0.01572603047602503, 0.01346304789671786, 0.011168139460131028,
    0.008846759826363397, 0.006504457968978502, 0.004147033260564499, 0.00178328072169414,
)
# fmt: on
_GL_X = np.concatenate([-np.array(_GL_HALF_X[::-1]), np.array(_GL_HALF_X)])
_GL_W = np.concatenate([np.array(_GL_HALF_W[::-1]), np.array(_GL_HALF_W)])
_S_Q = 0.25 * (_GL_X + 1.0)  # Gauss nodes on [0, 1/2]
_W_Q = 0.25 * _GL_W


class LinearLimit(FrozenRecord):
    """Leading-order small-P* solution per unit P* (except ``m``, which is O(1))."""

    FIELDS = ("ratio", "m", "a_coef", "c_coef")
    ratio: float
    m: float  # compression of the stiff rod, -N+ in B+/W^2
    a_coef: float
    c_coef: float

    def __init__(self, ratio: float, m: float, a_coef: float, c_coef: float) -> None:
        object.__setattr__(self, "ratio", ratio)
        object.__setattr__(self, "m", m)
        object.__setattr__(self, "a_coef", a_coef)
        object.__setattr__(self, "c_coef", c_coef)

    def fields(self, s: np.ndarray) -> dict[str, np.ndarray]:
        """theta, kappa, dkappa/ds and int theta for both rods, per unit P*."""
        r, m = self.ratio, self.m
        if m == 0.0:  # r = 1: N = 0, theta- = -theta+
            th = s**3 / 6.0 - s / 24.0
            ka = s**2 / 2.0 - 1.0 / 24.0
            dka = s
            yy = s**4 / 24.0 - s**2 / 48.0
            return {"th+": -th, "ka+": -ka, "dka+": -dka, "y+": -yy,
                    "th-": th, "ka-": ka, "dka-": dka, "y-": yy}  # fmt: skip
        a, b = math.sqrt(m), math.sqrt(r * m)
        big_a, big_c = self.a_coef, self.c_coef  # big_c multiplies cosh(b s)/cosh(b/2)
        sech = 2.0 * math.exp(-0.5 * b) / (1.0 + math.exp(-b))
        # cosh(b s)/cosh(b/2) and sinh(b s)/cosh(b/2) without overflow (b ~ sqrt(r m))
        ch = (np.exp(b * (s - 0.5)) + np.exp(-b * (s + 0.5))) / (1.0 + math.exp(-b))
        sh = (np.exp(b * (s - 0.5)) - np.exp(-b * (s + 0.5))) / (1.0 + math.exp(-b))
        return {
            "th+": -s / m + big_a * np.sin(a * s) / a,
            "ka+": -1.0 / m + big_a * np.cos(a * s),
            "dka+": -big_a * a * np.sin(a * s),
            "y+": -(s**2) / (2 * m) + big_a * (1 - np.cos(a * s)) / a**2,
            "th-": -s / m + big_c * sh / b,
            "ka-": -1.0 / m + big_c * ch,
            "dka-": big_c * b * sh,
            "y-": -(s**2) / (2 * m) + big_c * (ch - sech) / b**2,
        }

    @property
    def phi_slope(self) -> float:
        """lim phi/P* as P* -> 0 (rad)."""
        return float(self.fields(np.array([0.5]))["th+"][0])


def _coefficients(m: float, r: float) -> tuple[float, float]:
    a, b = math.sqrt(m), math.sqrt(r * m)
    mat = np.array([[math.cos(a / 2), 1.0 / r],
                    [math.sin(a / 2) / a, -math.tanh(b / 2) / b]])  # fmt: skip
    big_a, big_c = np.linalg.solve(mat, [(1 + 1 / r) / m, 0.0])
    return float(big_a), float(big_c)


def _mismatch(m: float, r: float) -> float:
    """int_0^1/2 (theta+^2 - theta-^2) ds per unit P*^2: zero when x+(1/2) = x-(1/2)."""
    big_a, big_c = _coefficients(m, r)
    f = LinearLimit(r, m, big_a, big_c).fields(_S_Q)
    return float(np.sum(_W_Q * (f["th+"] ** 2 - f["th-"] ** 2)))


@lru_cache(maxsize=256)
def linear_limit(ratio: float) -> LinearLimit:
    """Solve the small-P* problem for r = ``ratio`` (root of the x-matching condition)."""
    if ratio < 1.0:
        raise ValueError(f"ratio B+/B- must be >= 1, got {ratio}")
    if ratio - 1.0 < 1e-3:
        # m -> 0 as r -> 1 and the closed form cancels badly: start from the r = 1 shape
        # (an initial guess only; Newton finds the small compression)
        return LinearLimit(ratio, 0.0, 0.0, 0.0)
    # the root lies in (0, pi^2): pi^2 is the buckling load where cos(sqrt(m)/2) = 0
    m = brentq(_mismatch, 1e-7, 9.5, args=(ratio,), xtol=1e-13, rtol=1e-13)
    big_a, big_c = _coefficients(m, ratio)
    return LinearLimit(ratio, m, big_a, big_c)


def linear_guess(s: np.ndarray, p_star: float, ratio: float) -> np.ndarray:
    """Internal state (12, n) of the small-P* solution at ``p_star`` on nodes ``s``."""
    lim = linear_limit(ratio)
    f = lim.fields(s)
    y = np.zeros((eq.N_STATE, s.size))
    y[eq.TH_P], y[eq.TH_M] = p_star * f["th+"], p_star * f["th-"]
    y[eq.KA_P], y[eq.KA_M] = p_star * f["ka+"], p_star * f["ka-"]
    y[eq.N_P], y[eq.N_M] = -lim.m, lim.m
    y[eq.T_P] = -p_star * f["dka+"]  # dka+/ds = -T+
    y[eq.T_M] = -p_star * f["dka-"] / ratio  # dka-/ds = -r T-
    y[eq.X_P] = -0.5 * p_star**2 * np.cumsum(np.gradient(s) * f["th+"] ** 2)  # u = x - s
    y[eq.X_M] = -0.5 * p_star**2 * np.cumsum(np.gradient(s) * f["th-"] ** 2)
    y[eq.X_P] -= y[eq.X_P][0]
    y[eq.X_M] -= y[eq.X_M][0]
    y[eq.Y_P] = p_star * f["y+"]
    y[eq.Y_M] = p_star * (f["y-"] - f["y-"][-1] + f["y+"][-1])  # y-(1/2) = y+(1/2)
    return y

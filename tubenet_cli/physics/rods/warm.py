"""Direct solves that continue from solved states: the warm start of contact searches.

A search for first contact (bisection or root finding in pressure) asks for
direct solves at many nearby P*. Each used to restart the continuation from
P* = 1e-3 (some 30 Newton steps); :class:`WarmSolver` keeps every solved state
of one r and continues from the nearest solved P* below the target, usually
one or two steps (issue 12). Results are those of a cold continuation to the
solver tolerance (same mesh at the target; ``tests/physics/test_warm.py``).
Keys are rounded by :func:`p_star_key`, the one rounding rule of the caches.

A dense sweep (thousands of P*) needs only its profiles (drawn sheets, capsule radii):
:class:`SweepProfiles` gives them by cubic Hermite interpolation in ln P* between exact
solutions at fixed knots (every :data:`KNOT_SPACING` in ln P*) with their exact tangents
dy/dln P*, within 2e-11 of the direct solve (scaled states; the solver's own Newton
tolerance leaves up to ~1e-10), instead of a Newton solve at every P*.
"""

from __future__ import annotations

import bisect
import math
from collections import OrderedDict
from collections.abc import Sequence
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.collocation import NewtonFailure, make_mesh, newton, same_mesh
from tubenet_cli.physics.rods.continuation import Solution, continue_from, continue_to
from tubenet_cli.physics.rods.section import (
    CrossSection,
    SectionProfile,
    from_solution,
    profile_of,
)

__all__ = [
    "KEY_DIGITS",
    "KNOT_SPACING",
    "p_star_key",
    "WarmSolver",
    "warm_solver",
    "SweepProfiles",
    "Outline",
]

KEY_DIGITS = 9
"""Significant digits of P* in every cache key (predict's section cache, contact searches)."""

_MAX_STATES = 4096  # per r; beyond, the oldest half is forgotten
_MAX_SECTIONS = 16_384
"""Cross-sections with their profiles kept per r (about 9 kB each: 150 MB at most), the
least recently used forgotten beyond: a 100 000-pressure sweep held all of them (0.9 GB).
A forgotten one asked again is solved again from the nearest kept state below."""
_MAX_PROFILES = 2048
"""Profiles alone (:meth:`WarmSolver.profile`) kept per r, the least recently used
forgotten beyond, as the sections: a sweep asks each pressure's once (the roll-up's drawn
sheets), 16 384 of them were 160 MB of a 100 000-pressure sweep."""


def p_star_key(p_star: float) -> float:
    """P* rounded to :data:`KEY_DIGITS` significant digits: the key of cached solves."""
    return float(f"{p_star:.{KEY_DIGITS}g}")


class WarmSolver:
    """Direct solves at one r = B+/B-, each continued from the nearest solved P* below."""

    def __init__(self, ratio: float) -> None:
        self.ratio = float(ratio)
        self._keys: list[float] = []
        self._states: list[Solution] = []
        self._sections: OrderedDict[float, CrossSection] = OrderedDict()
        self._profiles: OrderedDict[float, SectionProfile] = OrderedDict()  # profile() only
        self.solves = 0  # continuations started (cold or warm), for tests and benchmarks

    def solutions(self, p_stars: Sequence[float]) -> list[Solution]:
        """Solutions at every P* (keys rounded by :func:`p_star_key`), in the given order.

        Targets are visited in ascending order; each continues from the nearest
        solved state below it (or from P* = 1e-3 when there is none).
        """
        keys = [p_star_key(p) for p in p_stars]
        for key in sorted(set(keys)):
            i = bisect.bisect_left(self._keys, key)
            if i < len(self._keys) and self._keys[i] == key:
                continue
            self.solves += 1
            if i == 0:
                (sol,) = continue_to([key], self.ratio)
            else:
                (sol,) = continue_from(self._states[i - 1], [key])
            self._keys.insert(i, key)
            self._states.insert(i, sol)
        out = [self._states[bisect.bisect_left(self._keys, key)] for key in keys]
        if len(self._keys) > _MAX_STATES:
            self._keys, self._states = self._keys[::2], self._states[::2]
        return out

    def keep(self, sol: Solution) -> None:
        """Keep a converged solution solved elsewhere (a knot of :class:`SweepProfiles`) as
        a state to continue from, unless one at its key is kept already."""
        i = bisect.bisect_left(self._keys, sol.p_star)
        if i < len(self._keys) and self._keys[i] == sol.p_star:
            return
        self._keys.insert(i, sol.p_star)
        self._states.insert(i, sol)
        if len(self._keys) > _MAX_STATES:
            self._keys, self._states = self._keys[::2], self._states[::2]

    def profile(self, p_star: float) -> SectionProfile:
        """The direct profile at P*: that of :meth:`section`, without the section's other
        figures (its contact margin, its residual), kept as the sections are."""
        key = p_star_key(p_star)
        if key in self._sections:
            self._sections.move_to_end(key)
            return self._sections[key].profile  # type: ignore[return-value]
        if key in self._profiles:
            self._profiles.move_to_end(key)
            return self._profiles[key]
        (sol,) = self.solutions([key])
        profile = self._profiles[key] = profile_of(sol)
        if len(self._profiles) > _MAX_PROFILES:
            self._profiles.popitem(last=False)
        return profile

    def section(self, p_star: float) -> CrossSection:
        """The direct :class:`CrossSection` with its profile at P* (cached per key)."""
        key = p_star_key(p_star)
        if key in self._sections:
            self._sections.move_to_end(key)
            return self._sections[key]
        (sol,) = self.solutions([key])
        section = self._sections[key] = from_solution(sol, with_profile=True)
        if len(self._sections) > _MAX_SECTIONS:
            self._sections.popitem(last=False)
        return section


@lru_cache(maxsize=64)
def warm_solver(ratio: float) -> WarmSolver:
    """The process-wide :class:`WarmSolver` of r = ``ratio`` (solves shared within a run)."""
    return WarmSolver(ratio)


KNOT_SPACING = 1.0 / 256.0
"""ln P* between the knots of :class:`SweepProfiles`. The cubic Hermite error is about
spacing^4 / 384 |d^4 y / d(ln P*)^4|: measured at r = 25, P* 4 -> 320 against the direct
solve at 10 000 P*, 4.4e-9 (scaled states) at 1/32, 2.7e-10 at 1/64, 1.7e-11 at 1/128."""
_POLISH_STEP = 1e-8
"""A knot whose last Newton step was larger (error ~ step^2, up to 1e-10) gets one more
Newton iteration: its interpolants are then within their own error of the exact ones."""
_MAX_KNOTS = 256  # per SweepProfiles, least recently used forgotten beyond


class SweepProfiles:
    """The profiles of a dense sweep at one r, interpolated between exact knots.

    Knot m is the direct solution at P*_m = ``p_star_key(exp(m spacing))`` (from the
    process-wide :func:`warm_solver`, polished by one Newton iteration if its last step
    was above ``_POLISH_STEP``). A profile at P* (rounded by :func:`p_star_key`) between
    knots m and m + 1 is the cubic Hermite interpolant in ln P* of their states and
    tangents dy/dln P* (the continuation's own predictor, ``continuation._predict``, used
    inside its span), on the mesh that the direct solve at P* would use; where the knots'
    meshes differ from it (the mesh changes every quarter octave of a boundary layer), the
    direct profile (:meth:`WarmSolver.profile`) instead. Each value depends on P* alone,
    not on the order of the requests. Costs two knot solves per ``spacing`` of ln P*: only
    worth it where a request has several P* per knot interval (``mechanics.roll_up``).
    """

    def __init__(self, ratio: float, spacing: float = KNOT_SPACING) -> None:
        self.ratio = float(ratio)
        self.spacing = float(spacing)
        self.solver = warm_solver(self.ratio)
        self._knots: OrderedDict[int, Solution] = OrderedDict()
        self._rows: dict[int, tuple[Solution, np.ndarray, np.ndarray]] = {}  # :meth:`_shape`
        self._last: tuple[float, np.ndarray | None] | None = None  # the last shape asked for
        self.interpolated = 0  # profiles interpolated / solved directly, for tests and benches
        self.direct = 0
        self.stepped = 0  # knots solved from the two below (the others: the warm solver)

    def _knot(self, m: int) -> Solution:
        if m in self._knots:
            self._knots.move_to_end(m)
            return self._knots[m]
        key = p_star_key(math.exp(m * self.spacing))
        stepped = self._stepped(m, key)
        if stepped is not None:
            sol = stepped
            self.solver.keep(sol)  # a state the direct solves near it continue from
        else:
            (sol,) = self.solver.solutions([key])
            if sol.newton.step > _POLISH_STEP:
                res = newton(sol.s, sol.y, key, self.ratio, tol=1e-9, quadratic_tol=1e-9)
                sol = Solution(key, self.ratio, sol.s, res, sol.steps + 1, sol.refine)
        self._knots[m] = sol
        if len(self._knots) > _MAX_KNOTS:
            gone, _ = self._knots.popitem(last=False)
            self._rows.pop(gone, None)
        return sol

    def _knot_rows(self, m: int, sol: Solution) -> tuple[np.ndarray, np.ndarray]:
        """Knot m's states and tangents of the rows of :meth:`shape` (indexed once a knot)."""
        found = self._rows.get(m)
        if found is None or found[0] is not sol:
            found = self._rows[m] = (sol, sol.y[_SHAPE], sol.newton.dy_dlogp[_SHAPE])
        return found[1], found[2]

    def _stepped(self, m: int, key: float) -> Solution | None:
        """Knot m by Newton from the cubic Hermite extrapolation of knots m - 2 and m - 1
        (an error of ~1e-10: one iteration to round-off), or None where they are not both
        kept on knot m's mesh or Newton fails: then from the warm solver."""
        a, b = self._knots.get(m - 2), self._knots.get(m - 1)
        if a is None or b is None:
            return None
        s = make_mesh(key, self.ratio).s
        if not (same_mesh(a.s, s) and same_mesh(b.s, s)):
            return None
        guess = _hermite(a, b, key)
        try:
            res = newton(s, guess, key, self.ratio, tol=1e-9, quadratic_tol=1e-9)
        except NewtonFailure:
            return None
        if abs(res.y[eq.TH_P, -1] - guess[eq.TH_P, -1]) > 1e-6:  # not the branch followed
            return None
        self.stepped += 1
        return Solution(key, self.ratio, s, res, b.steps + 1, b.refine)

    def _knots_around(self, key: float) -> tuple[Solution, Solution, np.ndarray] | None:
        """(the knots either side of P* = ``key``, its mesh), or None: solve it directly
        (the knots are on another mesh, or ``key`` is not between them)."""
        around = self._around(key)
        return None if around is None else around[1:]

    def _around(self, key: float) -> tuple[int, Solution, Solution, np.ndarray] | None:
        """(m, knots m and m + 1 either side of P* = ``key``, its mesh), or None (direct)."""
        m = math.floor(math.log(key) / self.spacing)
        a, b = self._knot(m), self._knot(m + 1)
        s = make_mesh(key, self.ratio).s
        if not (same_mesh(a.s, s) and same_mesh(b.s, s) and a.p_star <= key <= b.p_star):
            self.direct += 1
            return None
        self.interpolated += 1
        return m, a, b, s

    def profile(self, p_star: float) -> SectionProfile:
        """The profile at P*: interpolated between its knots, or direct (class docstring)."""
        key = p_star_key(p_star)
        around = self._knots_around(key)
        if around is None:
            return self.solver.profile(key)
        a, b, s = around
        phys = eq.to_physical(s, _hermite(a, b, key))
        return SectionProfile(
            s,
            *(phys[k] for k in (eq.X_P, eq.Y_P, eq.TH_P, eq.KA_P, eq.N_P, eq.T_P)),
            *(phys[k] for k in (eq.X_M, eq.Y_M, eq.TH_M, eq.KA_M, eq.N_M, eq.T_M)),
        )

    def outline(self, p_star: float) -> Outline | SectionProfile:
        """The sheets' shapes alone at P* (what a drawing reads): the x and y of
        :meth:`profile`, the same bits, without interpolating the other eight states
        (the direct profile itself where :meth:`profile` would solve)."""
        key = p_star_key(p_star)
        shape = self.shape(key)
        if shape is None:
            return self.solver.profile(key)
        x, y = shape
        return Outline(x[0], y[0], x[1], y[1])

    def shape(self, p_star: float) -> tuple[np.ndarray, np.ndarray] | None:
        """(x, y) of both sheets at P* (rows: the + sheet, the - sheet; units of W), those
        of :meth:`outline`, the same bits; None where :meth:`outline` gives the direct
        profile. The last P* asked for is kept (a state's radii, then its sheets)."""
        key = p_star_key(p_star)
        last = self._last
        if last is not None and last[0] == key:
            found = last[1]
        else:
            found = None
            around = self._around(key)
            if around is not None:
                m, a, b, s = around
                ya, ta = self._knot_rows(m, a)
                yb, tb = self._knot_rows(m + 1, b)
                found = _hermite_rows(a.p_star, b.p_star, key, ya, yb, ta, tb)
                found[:2] += s  # x = u + s* (equations.to_physical)
            self._last = (key, found)
        return None if found is None else (found[:2], found[2:])

    def plan(self, p_star: float) -> tuple[int, Solution, Solution, np.ndarray] | None:
        """What :meth:`shape` reads at P* before its arithmetic: (m, knots m and m + 1, the
        mesh) where it interpolates, None where it gives None (then kept as the last P*
        asked for, as :meth:`shape` keeps it). The knots are solved here, in the order of
        the calls, as :meth:`shape` would solve them; :func:`shapes` does the arithmetic
        later, of many P* at once (``mechanics.roll_up``: a batch of a sweep's states)."""
        key = p_star_key(p_star)
        around = self._around(key)
        if around is None:
            self._last = (key, None)
        return around

    def knot_rows(self, m: int, sol: Solution) -> tuple[np.ndarray, np.ndarray]:
        """Knot m's states and tangents of the rows of :meth:`shape` (shared, not to change)."""
        return self._knot_rows(m, sol)

    def keep_last(self, key: float, found: np.ndarray | None) -> None:
        """Make (``key``, its :meth:`shape` rows) the last P* asked for, as :meth:`shape`
        leaves it (after :meth:`plan` and :func:`shapes` of a batch)."""
        self._last = (p_star_key(key), found)


def shapes(
    p_a: float,
    p_b: float,
    keys: Sequence[float],
    ya: np.ndarray,
    yb: np.ndarray,
    ta: np.ndarray,
    tb: np.ndarray,
    s: np.ndarray,
) -> np.ndarray:
    """:meth:`SweepProfiles.shape`'s rows (before the split into x and y) at every P* of
    ``keys`` (keys already rounded, all between the two knots at ``p_a``, ``p_b`` whose
    shape rows are ``ya``, ``yb``, ``ta``, ``tb``, on the mesh ``s``), (len(keys), 4, n):
    :func:`_hermite_rows`'s weights computed per P* on floats as there, then its
    element-by-element products and sums on the stacked rows in the same order, and
    x = u + s*, so each P*'s rows are the bits :meth:`SweepProfiles.shape` gives."""
    span = math.log(p_b / p_a)
    weights = []
    for key in keys:
        x = math.log(key / p_a) / span
        weights.append(
            (2 * x**3 - 3 * x**2 + 1, x**3 - 2 * x**2 + x, -2 * x**3 + 3 * x**2, x**3 - x**2)
        )
    w = np.array(weights).reshape(-1, 4, 1, 1)
    h00, h10, h01, h11 = w[:, 0], w[:, 1], w[:, 2], w[:, 3]
    y: np.ndarray = (h00 * ya + h01 * yb) + span * (h10 * ta + h11 * tb)
    y[:, :2] += s
    return y


_SHAPE = np.array([eq.X_P, eq.X_M, eq.Y_P, eq.Y_M])
"""The rows of :meth:`SweepProfiles.shape`: both sheets' x (u, before + s*), then y."""


class Outline(NamedTuple):
    """Both sheets' x and y (units of W, from the mid point to the junction) at one P*:
    the fields of :class:`SectionProfile` that a drawing reads (``network.plot``)."""

    x_plus: np.ndarray
    y_plus: np.ndarray
    x_minus: np.ndarray
    y_minus: np.ndarray


def _hermite(a: Solution, b: Solution, key: float, rows: np.ndarray | None = None) -> np.ndarray:
    """The cubic Hermite polynomial in ln P* through the states and tangents of ``a`` and
    ``b`` (one mesh), at P* = ``key``: inside their span, or beyond it (a knot's start).
    ``rows``: those states only (each row is computed on its own: the same bits)."""
    ya, yb, ta, tb = a.y, b.y, a.newton.dy_dlogp, b.newton.dy_dlogp
    if rows is not None:
        ya, yb, ta, tb = ya[rows], yb[rows], ta[rows], tb[rows]
    return _hermite_rows(a.p_star, b.p_star, key, ya, yb, ta, tb)


def _hermite_rows(
    p_a: float,
    p_b: float,
    key: float,
    ya: np.ndarray,
    yb: np.ndarray,
    ta: np.ndarray,
    tb: np.ndarray,
) -> np.ndarray:
    """:func:`_hermite` of the states ``ya``, ``yb`` and tangents ``ta``, ``tb`` of two
    knots at P* ``p_a``, ``p_b`` (a new array)."""
    span = math.log(p_b / p_a)
    x = math.log(key / p_a) / span
    h00, h10 = 2 * x**3 - 3 * x**2 + 1, x**3 - 2 * x**2 + x
    h01, h11 = -2 * x**3 + 3 * x**2, x**3 - x**2
    y: np.ndarray = (h00 * ya + h01 * yb) + span * (h10 * ta + h11 * tb)
    return y

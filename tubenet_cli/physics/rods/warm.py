"""Direct solves that continue from solved states: the warm start of contact searches.

A search for first contact (bisection or root finding in pressure) asks for
direct solves at many nearby P*. Each used to restart the continuation from
P* = 1e-3 (some 30 Newton steps); :class:`WarmSolver` keeps every solved state
of one r and continues from the nearest solved P* below the target, usually
one or two steps (issue 12). Results are those of a cold continuation to the
solver tolerance (same mesh at the target; ``tests/physics/test_warm.py``).
Keys are rounded by :func:`p_star_key`, the one rounding rule of the caches.

A dense sweep (thousands of P*) needs only its profiles (drawn sheets, capsule radii):
:class:`SweepProfiles` gives them by Hermite interpolation in ln P* (degree 7, through four
exact solutions at fixed knots every :data:`KNOT_SPACING` in ln P* with their tangents
dy/dln P*, checked at run time against another four), within ~1e-13 of the discrete
solution (scaled states; the direct solve's own Newton tolerance leaves up to ~1e-10),
instead of a Newton solve at every P*.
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
from tubenet_cli.physics.rods.collocation import (
    NewtonFailure,
    NewtonResult,
    make_mesh,
    newton,
    same_layers,
    same_mesh,
)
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

    def kept(self, key: float) -> Solution | None:
        """The solution kept at P* = ``key`` exactly (a rounded key), if any."""
        i = bisect.bisect_left(self._keys, key)
        return self._states[i] if i < len(self._keys) and self._keys[i] == key else None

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


KNOT_SPACING = 1.0 / 64.0
"""ln P* between the knots of :class:`SweepProfiles`. An interval is interpolated by the
degree-7 Hermite polynomial in ln P* through the states and tangents of four knots on its
mesh (a :class:`Stencil`), whose error is about spacing^8 |d^8 y / d(ln P*)^8|: measured
at P* 4 -> 320 against the direct solve polished to round-off at 1000 P* (r = 25, 4, 100),
1.1e-13 to 2.9e-13 (scaled states; the drawn x, y 2.2e-14 to 4.4e-14), where the cubic
Hermite between two knots (the interpolant up to session 8, at 1/256) is 5e-10 at 1/64 and
3.1e-11 at 1/128 (r = 25). At 1/32 the stencils next to a change of mesh (one-sided) fail
the check (:data:`CHECK_TOL`) in places: about 5 % of the P* were solved directly."""
KNOT_TOL = 1e-11
"""A knot's Newton iterations stop at a scaled step below this (one or two from the
extrapolated start). Its tangent comes from the Jacobian before the last step, so it is
good to about this too: the stencil reads tangents times the spacing, values to ~1e-13."""
CHECK_TOL = 1e-12
"""Largest scaled difference, at the middle of an interval, between its stencil's
interpolant and that of the next stencil on the same mesh (another four knots): above it,
or where there is no second stencil, the interval's P* are solved directly (the run-time
check of the interpolation; 1e-15 or so where the states are smooth)."""
_STENCILS = (
    (-1, 0, 1, 2),
    (0, 1, 2, 3),
    (-2, -1, 0, 1),
    (1, 2, 3, 4),
    (-3, -2, -1, 0),
    (2, 3, 4, 5),
    (-4, -3, -2, -1),
)
"""The knots (offsets from m) of interval m's stencil, most centred first: the first
whose four knots have the P*'s mesh is used, the second checks it (:data:`CHECK_TOL`).
The off-centre ones serve an interval with a change of mesh (the knots past it are on
another mesh): the polynomial then reaches one interval beyond its knots (two for the
last two: less accurate, so as a check they are stricter, never laxer)."""
_MAX_KNOTS = 256  # per SweepProfiles, least recently used forgotten beyond (and stencils)


def _inverse(xs: Sequence[float]) -> tuple[np.ndarray, float]:
    """(the inverse of the conditions' matrix, the centre) of the degree-7 polynomial in
    z = x - centre through values and d/dz at the four nodes ``xs``: coefficients per power
    of z = inverse @ (the four values, then the four derivatives)."""
    centre = 0.5 * (xs[0] + xs[-1])
    z = np.asarray(xs, dtype=float)[:, None] - centre
    values = z**_POWERS
    slopes = np.zeros_like(values)
    slopes[:, 1:] = _POWERS[1:] * values[:, :-1]
    return np.linalg.inv(np.concatenate([values, slopes])), centre


_POWERS = np.arange(8.0)


def _contracted(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``np.tensordot(a, b, axes=1)`` (a's last axis with b's first) by the one product
    it makes, ``dot`` of a as rows (1-D: one row) and b as columns, reshaped: the same
    bits, without its argument handling (about 8 us a call, some 1 100 a sweep)."""
    rows = a.reshape(-1, a.shape[-1])
    out: np.ndarray = np.dot(rows, b.reshape(b.shape[0], -1)).reshape(a.shape[:-1] + b.shape[1:])
    return out


def _polynomial_at(knots: Sequence[Solution], p_a: float, span: float, x: float) -> np.ndarray:
    """The states (12, n) at x = ln(P* / p_a) / span of the degree-7 polynomial through
    four knots' states and span x tangents (:class:`Stencil`'s, evaluated at one point)."""
    inverse, centre = _inverse([math.log(k.p_star / p_a) / span for k in knots])
    z = x - centre
    weights = z**_POWERS @ inverse
    data = [k.y for k in knots] + [span * k.newton.dy_dlogp for k in knots]
    return _contracted(weights, np.stack(data))


class Stencil:
    """Four knots' interpolant on one mesh ``s``: the degree-7 polynomial in
    z = ln(P* / P*_m) / span - centre (m: the second knot; span = ln(P*_{m+1} / P*_m);
    centre: the middle of the four knots) through the knots' states and span x tangents dy/dln P*, as its
    coefficients (8, 12, n) per power of z; a P*'s states are Horner's rule on them,
    element by element, so they do not depend on what else is asked with it."""

    __slots__ = ("m", "knots", "s", "p_a", "span", "centre", "coefficients", "_shape")

    def __init__(self, m: int, knots: Sequence[Solution], s: np.ndarray, p_a: float, span: float):
        self.m, self.knots, self.s, self.p_a, self.span = m, tuple(knots), s, p_a, span
        inverse, self.centre = _inverse([math.log(k.p_star / p_a) / span for k in knots])
        data = np.stack([k.y for k in knots] + [span * k.newton.dy_dlogp for k in knots])
        coefficients = _contracted(inverse, data)
        # the sheets meet at the junction: where every knot has them meet to the bit (the
        # discrete solutions do), so does the polynomial (the tangents differ by ~1e-17:
        # two points a few ulp apart would make the drawn outline cross itself)
        ends = data[:4, :, -1]  # the knots' states at the junction
        if np.array_equal(ends[:, eq.X_M], ends[:, eq.X_P]) and np.array_equal(
            ends[:, eq.Y_M], ends[:, eq.Y_P]
        ):
            coefficients[:, eq.X_M, -1] = coefficients[:, eq.X_P, -1]
            coefficients[:, eq.Y_M, -1] = coefficients[:, eq.Y_P, -1]
        self.coefficients = coefficients  # (8, 12, n)
        self._shape = np.ascontiguousarray(self.coefficients[:, _SHAPE])

    def z(self, key: float) -> float:
        """The stencil's variable at P* = ``key``."""
        return math.log(key / self.p_a) / self.span - self.centre

    def near(self, key: float) -> np.ndarray:
        """The states (12, n) at P* = ``key`` as one sum of the coefficients (not the bits
        of :meth:`states`: within round-off of them; the run-time check's)."""
        return _contracted(self.z(key) ** _POWERS, self.coefficients)

    def states(self, zs: Sequence[float], shape: bool = False) -> np.ndarray:
        """The interpolated internal states at each z of ``zs``, (len(zs), 12, n), or the
        rows of :meth:`SweepProfiles.shape` alone (``shape``: (len(zs), 4, n), before
        x = u + s*)."""
        c = self._shape if shape else self.coefficients
        z = np.asarray(zs, dtype=float).reshape(-1, 1, 1)
        y: np.ndarray = c[7] * z
        for p in range(6, 0, -1):
            y += c[p]
            y *= z
        y += c[0]
        return y


class SweepProfiles:
    """The profiles of a dense sweep at one r, interpolated between exact knots.

    Knot m is the direct solution at P*_m = ``p_star_key(exp(m spacing))`` on its mesh,
    Newton to a step below :data:`KNOT_TOL` from the extrapolation of the knots below it
    (else continued by the process-wide :func:`warm_solver`, then polished). A profile at
    P* (rounded by :func:`p_star_key`) in interval m is its :class:`Stencil`'s polynomial
    (four knots on the mesh that the direct solve at P* would use, checked against a
    second stencil: :data:`CHECK_TOL`); where there is no such pair of stencils or the
    check fails, the direct profile (:meth:`WarmSolver.profile`) instead. Each value
    depends on P* alone, not on the order of the requests. Costs a knot solve per
    ``spacing`` of ln P*: only worth it where a request has many P* per knot interval
    (``mechanics.roll_up``).
    """

    def __init__(self, ratio: float, spacing: float = KNOT_SPACING) -> None:
        self.ratio = float(ratio)
        self.spacing = float(spacing)
        self.solver = warm_solver(self.ratio)
        self._knots: OrderedDict[int, Solution] = OrderedDict()
        self._stencils: OrderedDict[int, list[tuple[np.ndarray, Stencil | None]]] = OrderedDict()
        self._built: OrderedDict[int, list[tuple[np.ndarray, Stencil]]] = OrderedDict()
        self._last: tuple[float, np.ndarray | None] | None = None  # the last shape asked for
        self._meshes: dict[int, tuple[float, np.ndarray]] = {}  # m -> (P*_m, its mesh)
        # (m, low, high, stencil, mesh): interval m's answer for every P* in [low, high]
        self._run: tuple[int, float, float, Stencil | None, np.ndarray] | None = None
        self.interpolated = 0  # profiles interpolated / solved directly, for tests and benches
        self.direct = 0
        self.stepped = 0  # knots solved from the knots below (the others: the warm solver)

    def _key(self, m: int) -> float:
        return p_star_key(math.exp(m * self.spacing))

    def _mesh(self, m: int) -> np.ndarray:
        """The mesh of knot m (``make_mesh`` at its P*, before it is solved)."""
        found = self._meshes.get(m)
        if found is None:
            if len(self._meshes) > 4 * _MAX_KNOTS:
                self._meshes.clear()
            key = self._key(m)
            found = self._meshes[m] = (key, make_mesh(key, self.ratio).s)
        return found[1]

    def _knot(self, m: int) -> Solution:
        if m in self._knots:
            self._knots.move_to_end(m)
            return self._knots[m]
        key = self._key(m)
        # a knot solved before in the process (kept by the warm solver) is taken as it is:
        # a knot's bits do not depend on which instance asks, or in what order
        stepped = None if self.solver.kept(key) is not None else self._stepped(m, key)
        if stepped is not None:
            sol = stepped
            self.solver.keep(sol)  # a state the direct solves near it continue from
        else:
            (sol,) = self.solver.solutions([key])
            if sol.newton.step > KNOT_TOL:
                res = _knot_newton(sol.s, sol.y, key, self.ratio)
                sol = Solution(key, self.ratio, sol.s, res, sol.steps + 1, sol.refine)
        self._knots[m] = sol
        if len(self._knots) > _MAX_KNOTS:
            self._knots.popitem(last=False)
        return sol

    def _stepped(self, m: int, key: float) -> Solution | None:
        """Knot m by Newton from the extrapolation of the knots below on its mesh (the
        four below: their degree-7 polynomial; else the two below: the cubic one), or None
        where there are not two or Newton fails: then from the warm solver."""
        s = make_mesh(key, self.ratio).s
        below: list[Solution] = []
        for j in range(1, 5):
            knot = self._knots.get(m - j)
            if knot is None or not same_mesh(knot.s, s):
                break
            below.insert(0, knot)
        if len(below) < 2:
            return None
        if len(below) == 4:  # their polynomial at the knot
            p_a = below[2].p_star
            span = math.log(below[3].p_star / p_a)
            guess = _polynomial_at(below, p_a, span, math.log(key / p_a) / span)
        else:
            guess = _hermite(below[-2], below[-1], key)
        try:
            res = _knot_newton(s, guess, key, self.ratio)
        except NewtonFailure:
            return None
        if abs(res.y[eq.TH_P, -1] - guess[eq.TH_P, -1]) > 1e-6:  # not the branch followed
            return None
        self.stepped += 1
        return Solution(key, self.ratio, s, res, below[-1].steps + 1, below[-1].refine)

    def _stencil(self, m: int, s: np.ndarray) -> Stencil | None:
        """Interval m's checked stencil on the mesh ``s`` (class docstring), or None."""
        found = self._stencils.get(m)
        if found is not None:
            self._stencils.move_to_end(m)
            for mesh, stencil in found:
                if same_mesh(mesh, s):
                    return stencil
        else:
            found = self._stencils[m] = []
            if len(self._stencils) > _MAX_KNOTS:
                self._stencils.popitem(last=False)
        stencil = self._checked(m, s)
        found.append((s, stencil))
        return stencil

    def _checked(self, m: int, s: np.ndarray) -> Stencil | None:
        on = {j: same_mesh(self._mesh(m + j), s) for j in range(-4, 6)}
        fits = [st for st in _STENCILS if all(on[j] for j in st)][:2]
        if len(fits) < 2:
            return None
        knots = [self._knot(m + j) for j in sorted({*fits[0], *fits[1]})]  # ascending
        if not all(same_mesh(k.s, s) for k in knots):
            return None
        used, other = (self._polynomial(m + st[0], s) for st in fits)
        middle = self._key(m) * math.sqrt(self._key(m + 1) / self._key(m))  # of the interval
        a, b = used.near(middle), other.near(middle)
        scale = 1.0 + np.abs(a).max(axis=1, keepdims=True)
        return used if float((np.abs(a - b) / scale).max()) <= CHECK_TOL else None

    def _polynomial(self, first: int, s: np.ndarray) -> Stencil:
        """The stencil of knots ``first`` ... ``first`` + 3 on the mesh ``s`` (solved and on
        it), in the variable of interval ``first`` + 1 whichever interval uses it (one
        interval's, another's check: the same object, the same bits)."""
        found = self._built.get(first)
        if found is None:
            found = self._built[first] = []
            if len(self._built) > _MAX_KNOTS:
                self._built.popitem(last=False)
        for mesh, stencil in found:
            if same_mesh(mesh, s):
                return stencil
        origin = first + 1
        p_a = self._key(origin)
        span = math.log(self._key(origin + 1) / p_a)
        knots = [self._knot(first + j) for j in range(4)]
        stencil = Stencil(origin, knots, s, p_a, span)
        found.append((s, stencil))
        return stencil

    def _around(self, key: float) -> tuple[int, Stencil, np.ndarray] | None:
        """(m, interval m's stencil for P* = ``key``, its mesh), or None (direct).

        The P*'s own mesh decides the stencil; the last interval's answer is kept with the
        P* from the last one asked to the interval's top knot, when all of them have its
        layer sizes (``collocation.same_layers``): a P* in that run and interval takes it
        without making its mesh (what :meth:`_stencil` would find, the same objects)."""
        m = math.floor(math.log(key) / self.spacing)
        run = self._run
        if run is not None and run[0] == m and run[1] <= key <= run[2] and m in self._stencils:
            self._stencils.move_to_end(m)  # as _stencil's look-up
            stencil, s = run[3], run[4]
        else:
            s = make_mesh(key, self.ratio).s
            stencil = self._stencil(m, s)
            top = self._key(m + 1)
            high = top if same_layers(key, top, self.ratio) else key
            self._run = (m, key, high, stencil, s)
        if stencil is None:
            self.direct += 1
            return None
        self.interpolated += 1
        return m, stencil, s

    def profile(self, p_star: float) -> SectionProfile:
        """The profile at P*: interpolated between its knots, or direct (class docstring)."""
        key = p_star_key(p_star)
        around = self._around(key)
        if around is None:
            return self.solver.profile(key)
        _, stencil, s = around
        phys = eq.to_physical(s, stencil.states([stencil.z(key)])[0])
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
                found = shapes(around[1], [key])[0]
            self._last = (key, found)
        return None if found is None else (found[:2], found[2:])

    def plan(self, p_star: float) -> tuple[int, Stencil, np.ndarray] | None:
        """What :meth:`shape` reads at P* before its arithmetic: (m, interval m's stencil,
        the mesh) where it interpolates, None where it gives None (then kept as the last
        P* asked for, as :meth:`shape` keeps it). The knots are solved here, in the order
        of the calls, as :meth:`shape` would solve them; :func:`shapes` does the
        arithmetic later, of many P* at once (``mechanics.roll_up``: a batch of states)."""
        return self.plan_key(p_star_key(p_star))

    def plan_key(self, key: float) -> tuple[int, Stencil, np.ndarray] | None:
        """:meth:`plan` of a P* already rounded by :func:`p_star_key`."""
        around = self._around(key)
        if around is None:
            self._last = (key, None)
        return around

    def keep_last(self, key: float, found: np.ndarray | None) -> None:
        """Make (``key``, its :meth:`shape` rows) the last P* asked for, as :meth:`shape`
        leaves it (after :meth:`plan` and :func:`shapes` of a batch)."""
        self._last = (p_star_key(key), found)


def shapes(stencil: Stencil, keys: Sequence[float]) -> np.ndarray:
    """:meth:`SweepProfiles.shape`'s rows (before the split into x and y) at every P* of
    ``keys`` (keys already rounded, all of one interval, whose stencil is ``stencil``),
    (len(keys), 4, n): the stencil's polynomial, element by element, and x = u + s*, so
    each P*'s rows are the bits :meth:`SweepProfiles.shape` gives."""
    y = stencil.states([stencil.z(key) for key in keys], shape=True)
    y[:, :2] += stencil.s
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


def _knot_newton(s: np.ndarray, y: np.ndarray, key: float, ratio: float) -> NewtonResult:
    """A knot's Newton solve, to :data:`KNOT_TOL`; its torque tangent (which a sweep's
    profiles never read) solved only if read (``collocation.NewtonResult``): one
    right-hand side fewer a step, the same bits."""
    return newton(s, y, key, ratio, tol=KNOT_TOL, quadratic_tol=KNOT_TOL, torque_tangent=False)


def _hermite(a: Solution, b: Solution, key: float) -> np.ndarray:
    """The cubic Hermite polynomial in ln P* through the states and tangents of ``a`` and
    ``b`` (one mesh), at P* = ``key``, beyond their span (a knot's start)."""
    ya, yb, ta, tb = a.y, b.y, a.newton.dy_dlogp, b.newton.dy_dlogp
    span = math.log(b.p_star / a.p_star)
    p_a = a.p_star
    x = math.log(key / p_a) / span
    h00, h10 = 2 * x**3 - 3 * x**2 + 1, x**3 - 2 * x**2 + x
    h01, h11 = -2 * x**3 + 3 * x**2, x**3 - x**2
    y: np.ndarray = (h00 * ya + h01 * yb) + span * (h10 * ta + h11 * tb)
    return y

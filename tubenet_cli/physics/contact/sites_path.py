"""Continuation of the site contact problem of :mod:`.sites` in ln P*_A.

Start: both free sections at an onset estimate
(:func:`.sites_curve.pair_onset_estimate` or the network's pair
search), cut at the closest points of each candidate site (for
opposite faces the upper site, A's soft rod against B's stiff one, and the
lower, A's stiff against B's soft); the closest site is coupled, F = 0, then
Newton on F(ln P*) = 0 so that phi is continuous at the onset. Two sites
closing together (within 1e-9 W_A: point-symmetric pairs, identical tubes on
opposite faces) raise :class:`SolverError`: the system takes any number of
sites, but no such pair touches up to P* = 1e4 (nor r = 2 up to 1e7), so the
two-site case could not be checked on a real contact.
The path climbs in ln P*_A; a point turns into a common arc where its
:func:`.sites.gap_kappa` crosses 0, and the path stops
(:class:`SolverError`) where a contact force turns negative (a pull).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np

from tubenet_cli.physics.contact.pair import COMP_TAU, PairKey
from tubenet_cli.physics.contact.pieces import (
    KA,
    TH,
    N,
    PieceFailure,
    PieceSolution,
    PieceSystem,
    T,
    resample,
)
from tubenet_cli.physics.contact.sites import (
    OPPOSITE,
    TUBES,
    Layout,
    Site,
    Tube,
    common_point,
    gap_kappa,
    sites_mesh,
    sites_system,
)
from tubenet_cli.physics.contact.stepping import Which, climb, newton_in_logp, predict
from tubenet_cli.physics.errors import SolverError
from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.collocation import hermite_resample
from tubenet_cli.physics.rods.continuation import Solution, continue_to

__all__ = ["SitesState", "SiteQuantity", "start_sites", "advance_sites", "solve_sites_at", "to_arc"]

_STEP_INIT, _STEP_MAX, _STEP_MIN = 0.05, 0.4, 1e-5

SiteQuantity = Literal["phi_a", "phi_b", "force", "gap", "length", "f1", "f2"]
"""The junction angles, or at one site: the point force F, the curvature gap that turns a
point into an arc (:func:`.sites.gap_kappa`), an arc's length and its end forces."""


@dataclass
class SitesState:
    """One converged site solution at P*_A (and applied M*_A)."""

    p_star: float
    layout: Layout
    refine: float
    system: PieceSystem
    sol: PieceSolution
    torque: float = 0.0

    @property
    def key(self) -> PairKey:
        return self.layout.key

    def ends(
        self, tube: Tube, k: int, states: list[np.ndarray] | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """(soft-or-stiff rod state just before site k, junction state) of ``tube``."""
        states = self.sol.states if states is None else states
        rod = self.layout.sites[k].rod_a if tube == "a" else self.layout.sites[k].rod_b
        first = self.layout.indices(tube, rod)[0]
        return states[first][:, -1], states[self.layout.indices(tube, 0)[-1]][:, -1]

    def value(self, name: SiteQuantity, which: Which = "state", *, site: int = 0) -> float:
        """phi_a, phi_b; at site k = ``site``: force, gap (point), length, f1, f2 (arc);
        or their d/dlnP*, d/dM*_A (all linear in the states)."""
        z = {"state": None, "logp": self.sol.dz_dlogp, "torque": self.sol.dz_dtorque}[which]
        states, q = (self.sol.states, self.sol.q) if z is None else self.system.unpack(z)
        return _READERS[name](self, states, q, site)

    def contact_ok(self) -> str | None:
        """Why the contacts are not physical (a pulling force, a negative arc), or None."""
        for k, site in enumerate(self.layout.sites):
            names: tuple[SiteQuantity, ...] = ("f1", "f2") if site.arc else ("force",)
            for name in names:
                if self.value(name, site=k) < -1e-8:
                    return f"site {k} pulls ({name} = {self.value(name, site=k):.3g})"
        return None

    @property
    def phi_a(self) -> float:
        return self.value("phi_a")

    @property
    def phi_b(self) -> float:
        return self.value("phi_b")


def _phi(tube: Tube) -> Callable[[SitesState, list[np.ndarray], np.ndarray, int], float]:
    def read(state: SitesState, states: list[np.ndarray], q: np.ndarray, k: int) -> float:
        return float(states[state.layout.indices(tube, 0)[-1]][TH, -1])

    return read


def _end_force(first: bool) -> Callable[[SitesState, list[np.ndarray], np.ndarray, int], float]:
    """F1 (``first``) or F2 of an arc: omega_A times the jumps of T_A at its ends."""

    def read(state: SitesState, states: list[np.ndarray], q: np.ndarray, k: int) -> float:
        layout = state.layout
        site = layout.sites[k]
        pcs = layout.indices("a", site.rod_a)
        omega = 1.0 if site.rod_a == 1 else -1.0
        w_a = layout.stiff_comp(site) / layout.stiffs(site)[0]
        a1, c1 = states[pcs[0]][:, -1], states[pcs[1]][:, 0]
        c2, a2 = states[pcs[1]][:, -1], states[pcs[2]][:, 0]
        jump = w_a * c1[T] - a1[T] if first else a2[T] - w_a * c2[T]
        return float(omega * jump)

    return read


def _gap(state: SitesState, states: list[np.ndarray], q: np.ndarray, k: int) -> float:
    ka = state.ends("a", k, states)[0][KA]
    kb = state.ends("b", k, states)[0][KA]
    return gap_kappa(state.layout, state.layout.sites[k], ka, kb)


_PHIS: tuple[SiteQuantity, ...] = ("phi_a", "phi_b")

_READERS: dict[SiteQuantity, Callable[[SitesState, list[np.ndarray], np.ndarray, int], float]] = {
    "phi_a": _phi("a"),
    "phi_b": _phi("b"),
    "force": lambda state, states, q, k: float(q[state.layout.q0(k) + 2]),
    "length": lambda state, states, q, k: float(q[state.layout.q0(k) + 1] - q[state.layout.q0(k)]),
    "f1": _end_force(True),
    "f2": _end_force(False),
    "gap": _gap,
}


def _valid(layout: Layout, q: np.ndarray) -> bool:
    for k, site in enumerate(layout.sites):
        j = layout.q0(k)
        ends = q[j : j + site.n_params] if site.arc else q[j : j + 2]
        if not all(0.0 < v < 0.5 for v in ends) or (site.arc and q[j + 1] - q[j] < -0.05):
            return False
    return True


def solve_sites_at(
    old: SitesState,
    p_star: float,
    torque: float,
    guess: tuple[Layout, PieceSystem, list[np.ndarray], np.ndarray] | None = None,
) -> SitesState:
    """Predict from ``old`` to (P*_A, M*_A) (or start from ``guess`` = (layout, system,
    states, q)), re-mesh, correct by Newton."""
    if guess is None:
        states, q = predict(old, p_star, torque)
        layout, src = old.layout, old.system
    else:
        layout, src, states, q = guess
    if not _valid(layout, q):
        raise PieceFailure("contact left the rods")
    taus = sites_mesh(layout, q, p_star, old.refine)
    states = resample(src, states, q, p_star, taus)
    system = sites_system(taus, layout)
    sol = system.solve(system.pack(states, q), p_star, torque)
    return SitesState(p_star, layout, old.refine, system, sol, torque)


def to_arc(prev: SitesState, k: int) -> SitesState:
    """Point k -> common arc where gap<k> = 0, by Newton in ln P* from ``prev`` (exact there)."""
    state = newton_in_logp(
        prev,
        lambda st: (st.value("gap", site=k), st.value("gap", "logp", site=k)),
        _at_p_star,
        iterations=10,
        value_tol=1e-11,
    )
    layout, st, q = state.layout, state.sol.states, state.sol.q
    site, key, j = layout.sites[k], layout.key, layout.q0(k)
    first_a = layout.indices("a", site.rod_a)[0]
    a1, b1 = st[first_a][:, -1], state.ends("b", k)[0]
    comp = a1.copy()
    comp[N] = a1[N] + key.mu * b1[N]
    comp[T] = a1[T] + layout.orient * key.mu * b1[T]
    zero = np.repeat(comp[:, None], COMP_TAU.size, axis=1)
    states = st[: first_a + 1] + [zero] + st[first_a + 1 :]
    q_arc = np.concatenate([q[:j], [q[j], q[j], q[j + 1], q[j + 1]], q[j + 3 :]])
    new = layout.with_arc(k)
    taus = [p.tau for p in state.system.pieces]
    src = sites_system(taus[: first_a + 1] + [COMP_TAU] + taus[first_a + 1 :], new)
    return solve_sites_at(state, state.p_star, state.torque, (new, src, states, q_arc))


def _dense(free: Solution, n: int = 2001) -> tuple[np.ndarray, np.ndarray]:
    s = np.linspace(0.0, 0.5, n)
    y = eq.to_physical(
        s, hermite_resample(free.s, free.y, s, eq.rhs(free.y, free.p_star, free.ratio))
    )
    return s, y


def start_sites(key: PairKey, same_side: bool, p_guess: float, refine: float = 1.0) -> SitesState:
    """Onset near P*_A = ``p_guess`` (module docstring)."""
    free = (continue_to([p_guess], key.ratio_a, refine=refine)[0],
            continue_to([key.p_scale * p_guess], key.ratio_b, refine=refine)[0])  # fmt: skip
    dense = [_dense(f) for f in free]
    candidates = ((1, 1),) if same_side else OPPOSITE
    probe = Layout(key, -1 if same_side else 1, ())
    band = 0.05 * min(1.0, key.lam)
    found = []
    for rod_a, rod_b in candidates:
        pts = []
        for (s, y), side, rod in zip(dense, TUBES, (rod_a, rod_b), strict=True):
            u, v, a = common_point(y[6 * rod : 6 * rod + 6], y[:6, -1], probe, side)
            keep = np.nonzero(np.abs(v) > band)[0][::2]
            pts.append((s[keep], u[keep], v[keep], a[keep]))
        (sa, ua, va, aa), (sb, ub, vb, ab) = pts
        dist = (ua[:, None] - ub[None, :]) ** 2 + (va[:, None] - vb[None, :]) ** 2
        i, j = np.unravel_index(int(np.argmin(dist)), dist.shape)
        turns = round((aa[i] - ab[j]) / (2.0 * math.pi))
        found.append((math.sqrt(float(dist[i, j])), Site(rod_a, rod_b, turns), sa[i], sb[j]))
    closest = min(d for d, *_ in found)
    chosen = [f for f in found if f[0] <= closest + 1e-9]
    if len(chosen) > 1:
        raise SolverError(p_guess, key.ratio_a, "two contact sites close together: not modelled")
    layout = Layout(key, probe.orient, tuple(f[1] for f in chosen))
    q = np.concatenate([[f[2], f[3], 0.0] for f in chosen])
    taus = sites_mesh(layout, q, p_guess, refine)
    system = sites_system(taus, layout)
    states = []
    for k, (piece, tau) in enumerate(zip(system.pieces, taus, strict=True)):
        owner: Tube = "a" if k < sum(len(layout.indices("a", r)) for r in (0, 1)) else "b"
        rod = 0 if k in layout.indices(owner, 0) else 1
        fr = free[0 if owner == "a" else 1]
        lo, hi = piece.bounds(q)
        s_new = lo + (hi - lo) * tau
        y = eq.to_physical(
            s_new, hermite_resample(fr.s, fr.y, s_new, eq.rhs(fr.y, fr.p_star, fr.ratio))
        )
        states.append(y[6 * rod : 6 * rod + 6])
    try:
        sol = system.solve(system.pack(states, q), p_guess)
        state = newton_in_logp(  # on F = 0 at the first site
            SitesState(p_guess, layout, refine, system, sol),
            lambda st: (st.value("force"), st.value("force", "logp")),
            _at_p_star,
            iterations=10,
            step_tol=1e-12,
        )
    except PieceFailure as exc:
        raise SolverError(
            p_guess, key.ratio_a, f"site contact onset not converged ({exc})"
        ) from exc
    return state


def _at_p_star(state: SitesState, p_star: float) -> SitesState:
    return solve_sites_at(state, p_star, state.torque)


def _corrected(state: SitesState, p_new: float, dlog: float) -> SitesState:
    """The next state of :func:`advance_sites` (a point turns into an arc where its gap
    crosses 0)."""
    new = solve_sites_at(state, p_new, state.torque)
    for name in _PHIS:
        pred = state.value(name) + dlog * state.value(name, "logp")
        if abs(new.value(name) - pred) > 0.02:
            raise PieceFailure("junction angle far from prediction")
    for k, site in enumerate(new.layout.sites):
        if not site.arc and new.value("gap", site=k) > 0.0:
            new = to_arc(state, k)
            break
        if site.arc and new.value("length", site=k) < 0.0:
            raise PieceFailure("arc length negative")
    return new


def advance_sites(state: SitesState, target: float) -> SitesState:
    """Continue in ln P*_A from ``state`` (M* fixed) up to ``target``; a point turns into an
    arc where its gap<k> crosses 0 (Newton to that P*, where the zero-length arc is exact)."""

    def stalled(st: SitesState, exc: PieceFailure) -> SolverError:
        message = f"site contact stalled at P*_A = {st.p_star:.6g} ({exc})"
        return SolverError(target, st.key.ratio_a, message)

    def accept(new: SitesState) -> None:
        why = new.contact_ok()
        if why is not None:
            raise SolverError(target, new.key.ratio_a, f"{why}: configuration not modelled")

    return climb(
        state,
        target,
        _corrected,
        step=_STEP_INIT,
        step_max=_STEP_MAX,
        step_min=_STEP_MIN,
        stalled=stalled,
        accept=accept,
    )[0]

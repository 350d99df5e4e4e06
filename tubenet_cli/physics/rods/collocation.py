"""Newton solver for the cross-section BVP: Hermite-Simpson collocation.

The 12 ODEs of :mod:`.equations` are discretised on a mesh graded towards the
junction (s* = 1/2), where the boundary layers of size
l+- = sqrt(pi B+-/(P W)) (Supp. D) develop, with the fourth-order
Hermite-Simpson (Lobatto IIIA) scheme also used by ``scipy.integrate.solve_bvp``::

    y_m = (y_i + y_i+1)/2 - h/8 (f_i+1 - f_i)
    R_i = y_i+1 - y_i - h/6 (f_i + 4 f(y_m) + f_i+1) = 0

The analytic Jacobian of the 12 n equations is banded: with the unknowns in the
folded order of :mod:`.band_layout` (stiff rod out to the junction, soft rod back)
its bandwidths are (6, 6), against (18, 16) node by node. It is assembled on its
structural entries only, for all intervals at once, on arrays kept for the whole
solve (:mod:`.assembly`), and solved by LAPACK ``gbsv`` (:mod:`.lapack`). Each
Newton solve returns, from the same factorisation, the sensitivities dy/dlnP* (the
continuation tangent) and dy/dM* (the point-torque response of Supp. F, i.e. the
rotational compliance), and dy/ds* at the nodes of the solution (for the contact
margin).
"""

from __future__ import annotations

import math
import threading
from collections.abc import Callable, Sequence
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.assembly import FreeSystem, free_system
from tubenet_cli.physics.rods.lapack import gbsv as _gbsv
from tubenet_cli.physics.rods.linear import linear_limit
from tubenet_cli.physics.rods.records import FrozenRecord, Record

__all__ = [
    "same_mesh",
    "same_layers",
    "H_BULK",
    "Grading",
    "SOFT_LAYER",
    "STIFF_LAYER",
    "graded_nodes",
    "simpson_step",
    "SimpsonStep",
    "Mesh",
    "make_mesh",
    "NewtonResult",
    "fill_residuals",
    "BATCH",
    "newton",
    "residual",
    "hermite_resample",
    "NewtonFailure",
]

H_BULK = 1.0 / 48.0  # largest interval, units of W


class Grading(FrozenRecord):
    """Node density ``per``/l exp(-d / (``decay`` l)) at distance d from a layer of size l.

    Equidistributes the h^4 error of a boundary layer decaying as exp(-d/l).
    """

    FIELDS = ("per", "decay")
    per: float
    decay: float

    def __init__(self, per: float, decay: float) -> None:
        object.__setattr__(self, "per", per)
        object.__setattr__(self, "decay", decay)


SOFT_LAYER = Grading(32.0, 2.0)  # the soft rod's layer l-: dense at the junction
STIFF_LAYER = Grading(6.0, 4.0)  # the stiff rod's layer l+: wider, sparser
_SAMPLES = 20001  # samples of the density over [0, 1/2] (the cumulated count is interpolated)


class NewtonFailure(RuntimeError):
    """Newton iteration did not converge (internal; continuation retries)."""


class Mesh(FrozenRecord):
    """Nodes s* in [0, 1/2] for the boundary layers (l-, l+) that produced them."""

    FIELDS = ("s", "layers", "refine")
    s: np.ndarray
    layers: tuple[float, float]
    refine: float

    def __init__(self, s: np.ndarray, layers: tuple[float, float], refine: float) -> None:
        object.__setattr__(self, "s", s)
        object.__setattr__(self, "layers", layers)
        object.__setattr__(self, "refine", refine)


def layer_sizes(p_star: float, ratio: float) -> tuple[float, float]:
    """Boundary-layer sizes (l-, l+)/W used for the mesh, quantised in quarter octaves.

    l = sqrt(B/N) (Supp. D) with the tension N = max(P W/pi, m B+/W^2): at small P*
    the soft rod still carries the finite tension m of :mod:`.linear`.
    """
    soft, stiff = _levels(p_star, ratio)
    return 2.0 ** (-math.floor(soft) / 4.0), 2.0 ** (-math.floor(stiff) / 4.0)


def _levels(p_star: float, ratio: float) -> tuple[float, float]:
    """-4 log2 min(l, 1) of (l-, l+): :func:`layer_sizes` quantises their floors. Both
    grow with P* (the tension grows, sqrt(pi/P*) shrinks)."""
    tension = max(p_star / math.pi, linear_limit(ratio).m)
    soft = -4.0 * math.log2(min(1.0 / math.sqrt(ratio * tension), 1.0))
    return soft, -4.0 * math.log2(min(math.sqrt(math.pi / p_star), 1.0))


LEVEL_MARGIN = 1e-9
"""How far from a quarter octave both ends' levels must be for :func:`same_layers` (the
levels' round-off is ~1e-15)."""


def same_layers(low: float, high: float, ratio: float) -> bool:
    """Every P* in [``low``, ``high``] has the layer sizes (so the mesh) of ``low``: the
    levels (:func:`_levels`, non-decreasing in P*) have one floor at both ends, each end
    at least :data:`LEVEL_MARGIN` inside it (the lower end may sit on a floor of 0: a
    level is never below 0), so round-off cannot move a P* between them to another."""
    if not 0.0 < low <= high:
        return False
    for a, b in zip(_levels(low, ratio), _levels(high, ratio), strict=True):
        floor = math.floor(a)
        if math.floor(b) != floor or floor + 1.0 - b < LEVEL_MARGIN:
            return False
        if a - floor < LEVEL_MARGIN and floor != 0.0:
            return False
    return True


def same_mesh(a: np.ndarray, b: np.ndarray) -> bool:
    """Two node arrays are the same mesh: the one object (``make_mesh``'s cache) or, once
    the cache has forgotten it, equal nodes. Identity alone makes a result depend on what
    the process solved before (a forgotten mesh remade is another object): the dense
    sweep's interpolated profiles (``warm.SweepProfiles``) use this. The continuation
    (``continuation._predict``/``_advance``) still tells meshes by identity: with this
    rule the shipped designs' predictions move by up to 2.8e-13 (relative), which would
    break their byte-identity for nothing a user sees (a fresh process is reproducible
    either way)."""
    return a is b or (a.shape == b.shape and bool(np.array_equal(a, b)))


def make_mesh(p_star: float, ratio: float, refine: float = 1.0) -> Mesh:
    """Mesh graded towards the junction for (P*, r); ``refine`` multiplies the node density."""
    return _mesh(layer_sizes(p_star, ratio), float(refine))


def graded_nodes(
    length: float,
    layers: Sequence[tuple[bool, float, Grading]],
    *,
    samples: int,
    refine: float,
) -> np.ndarray:
    """Nodes in [0, ``length``] (units of W) for boundary layers ``layers`` = (at_end, l, grading).

    The one mesh rule (the free mesh and the contact pieces): node density
    rho(d) = ``refine`` max(1/H_BULK, grading.per/l exp(-dist/(grading.decay l))) over
    the layers, dist the distance from the layer's end (``length`` if ``at_end``, else 0);
    n = max(ceil(integral of rho), 8) intervals, each holding the same share of the
    integral (evaluated on ``samples`` points by the trapezoid rule).
    """
    # the same operations as rho = max(...) on fresh arrays, done in place on reused scratch
    # memory (bit for bit the same nodes): fresh 160 kB temporaries are fresh pages, and the
    # page faults were most of the cost (about 0.5 ms a mesh, 24 meshes on a 200-point curve)
    d, diff = _samples(float(length), samples)
    rho, work, count = _scratch(samples)
    rho.fill(1.0 / H_BULK)
    for at_end, layer, grading in layers:
        # the layer's density exceeds the bulk's only within dist < decay l ln(per H / l):
        # beyond (plus a margin far above round-off) max() keeps rho, so it is not computed
        if grading.per * H_BULK <= layer:
            continue
        reach = grading.decay * layer * (math.log(grading.per * H_BULK / layer) + 1e-6)
        if at_end:  # -dist with dist = length - d
            part = slice(int(np.searchsorted(d, length - reach, side="left")), samples)
            np.subtract(length, d[part], out=work[part])
            np.negative(work[part], out=work[part])
        else:
            part = slice(0, int(np.searchsorted(d, reach, side="right")))
            np.negative(d[part], out=work[part])
        np.divide(work[part], grading.decay * layer, out=work[part])
        np.exp(work[part], out=work[part])
        np.multiply(grading.per / layer, work[part], out=work[part])
        np.maximum(rho[part], work[part], out=rho[part])
    rho *= refine
    trapezoids = work[:-1]  # 0.5 (rho_k+1 + rho_k) (d_k+1 - d_k)
    np.add(rho[1:], rho[:-1], out=trapezoids)
    np.multiply(0.5, trapezoids, out=trapezoids)
    np.multiply(trapezoids, diff, out=trapezoids)
    count[0] = 0.0
    np.cumsum(trapezoids, out=count[1:])
    n_int = max(int(math.ceil(count[-1])), 8)
    return np.asarray(np.interp(np.linspace(0.0, count[-1], n_int + 1), count, d))


@lru_cache(maxsize=16)
def _samples(length: float, samples: int) -> tuple[np.ndarray, np.ndarray]:
    """The sample points d of :func:`graded_nodes` and their spacings (read-only)."""
    d = np.linspace(0.0, length, samples)
    diff = np.diff(d)
    d.setflags(write=False)
    diff.setflags(write=False)
    return d, diff


_SCRATCH = threading.local()


def _scratch(samples: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Three work arrays of ``samples`` values for :func:`graded_nodes`, kept per thread."""
    kept: dict[int, np.ndarray] | None = getattr(_SCRATCH, "arrays", None)
    if kept is None:
        kept = _SCRATCH.arrays = {}
    work = kept.get(samples)
    if work is None:
        work = kept[samples] = np.empty((3, samples))
    return work[0], work[1], work[2]


@lru_cache(maxsize=128)
def _mesh(layers: tuple[float, float], refine: float) -> Mesh:
    # d = 1/2 - s, the distance to the junction, where both layers sit (l- graded by the
    # soft rule, l+ by the stiff one)
    soft, stiff = layers
    d_nodes = graded_nodes(
        0.5,
        [(False, soft, SOFT_LAYER), (False, stiff, STIFF_LAYER)],
        samples=_SAMPLES,
        refine=refine,
    )
    s = np.sort(0.5 - d_nodes)
    s[0], s[-1] = 0.0, 0.5
    s.setflags(write=False)
    return Mesh(s=s, layers=layers, refine=refine)


class SimpsonStep(NamedTuple):
    """One Hermite-Simpson step over every mesh interval (module docstring)."""

    residual: np.ndarray  # R_i = y_i+1 - y_i - h/6 (f_i + 4 f(y_m) + f_i+1), shape (m, n - 1)
    y_mid: np.ndarray  # y_m = (y_i + y_i+1)/2 - h/8 (f_i+1 - f_i)
    f: np.ndarray  # f at the nodes, (m, n)
    simpson: np.ndarray  # f_i + 4 f(y_m) + f_i+1


def simpson_step(
    y: np.ndarray, h8: np.ndarray, h6: np.ndarray, rhs: Callable[[np.ndarray], np.ndarray]
) -> SimpsonStep:
    """The collocation equations of nodal states ``y`` (m, n) for dy/ds = ``rhs(y)``, with
    ``h8``, ``h6`` = h/8, h/6 of the intervals: the one place the scheme is coded (the free
    solver here and the contact pieces)."""
    f = rhs(y)
    y_mid = 0.5 * (y[:, 1:] + y[:, :-1]) - h8 * (f[:, 1:] - f[:, :-1])
    simpson = f[:, :-1] + 4.0 * rhs(y_mid) + f[:, 1:]
    return SimpsonStep(y[:, 1:] - y[:, :-1] - h6 * simpson, y_mid, f, simpson)


def _residual_parts(
    y: np.ndarray,
    p_star: float,
    ratio: float,
    torque: float,
    steps: tuple[np.ndarray, np.ndarray],
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Interval residuals (12, n - 1), bc_left, bc_right, y_mid and f = dy/ds* at the nodes.

    ``steps`` = (h/8, h/6) of the mesh intervals.
    """
    h8, h6 = steps
    step = simpson_step(y, h8, h6, lambda z: eq.rhs(z, p_star, ratio))
    left, right = eq.bc_left(y[:, 0]), eq.bc_right(y[:, -1], ratio, torque)
    return step.residual, left, right, step.y_mid, step.f


def residual(
    s: np.ndarray,
    y: np.ndarray,
    p_star: float,
    ratio: float,
    torque: float = 0.0,
    h: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Residual vector (length 12 n) of the collocation system; also y_mid.

    Order: the N_LEFT conditions at s* = 0, the 12 equations of each interval, the
    N_RIGHT junction conditions.
    """
    h = np.diff(s) if h is None else h
    res_int, left, right, y_mid, _ = _residual_parts(y, p_star, ratio, torque, (h / 8.0, h / 6.0))
    return np.concatenate([left, res_int.T.ravel(), right]), y_mid


class NewtonResult(Record):
    """Converged collocation solution with its sensitivities.

    ``residual`` and ``slopes`` (one more pass of the collocation equations at the
    solution) are computed when first read and kept: a sweep's profiles read neither.
    ``dy_dtorque`` of a solve without it (``newton(..., torque_tangent=False)``) too: the
    last iteration's Jacobian assembled again at the state it was taken at and solved
    with the three right-hand sides, the very operations of a solve with it (the same
    bits).
    """

    FIELDS = ("y", "dy_dlogp", "dy_dtorque", "iterations", "step", "at", "history")
    y: np.ndarray  # (12, n)
    dy_dlogp: np.ndarray  # (12, n), d y / d ln P*
    iterations: int
    step: float  # last scaled Newton step
    at: tuple[np.ndarray, float, float, float]  # (s, P*, r, M*) of the equations solved
    history: tuple[float, ...]  # scaled Newton steps, first to last
    _final: tuple[float, np.ndarray] | None  # (not in repr or equality)

    def __init__(
        self,
        y: np.ndarray,
        dy_dlogp: np.ndarray,
        dy_dtorque: np.ndarray | None,
        iterations: int,
        step: float,
        at: tuple[np.ndarray, float, float, float],
        history: tuple[float, ...] = (),
        _final: tuple[float, np.ndarray] | None = None,
        _before: np.ndarray | None = None,
    ) -> None:
        self.y, self.dy_dlogp, self._torque = y, dy_dlogp, dy_dtorque
        self.iterations, self.step, self.at, self.history = iterations, step, at, history
        self._final = _final
        self._before = _before  # the state of the last iteration, while dy_dtorque is not

    @property
    def dy_dtorque(self) -> np.ndarray:
        """(12, n), d y / d M* (class docstring)."""
        if self._torque is None:
            assert self._before is not None
            s, p_star, ratio, torque = self.at
            _, tangents = _step(free_system(s, p_star, ratio, torque), self._before, 3)
            self._torque, self._before = tangents[1], None
        return self._torque

    def _parts(self) -> tuple[float, np.ndarray]:
        if self._final is None:
            s, p_star, ratio, torque = self.at
            h = np.diff(s)
            res_int, left, right, _, slopes = _residual_parts(
                self.y, p_star, ratio, torque, (h / 8.0, h / 6.0)
            )
            worst = max(np.abs(res_int).max(), np.abs(left).max(), np.abs(right).max())
            self._final = (float(worst), slopes)
        return self._final

    @property
    def residual(self) -> float:
        """max |R| of the discrete equations at the solution."""
        return self._parts()[0]

    @property
    def slopes(self) -> np.ndarray:
        """(12, n), dy/ds* at the nodes of the solution."""
        return self._parts()[1]


def fill_residuals(results: Sequence[NewtonResult]) -> None:
    """Compute the ``residual`` and ``slopes`` of every result in a few passes (a curve).

    The nodes of several results side by side, each column with its own P* and r, and the
    Hermite-Simpson step of :func:`simpson_step` over them (the intervals joining two
    results are computed and dropped): the same elementwise operations as each result's
    own evaluation, so the same numbers, for a few numpy calls instead of a few per point.
    Groups of about :data:`BATCH` nodes keep the temporaries small (fresh pages cost more
    than the arithmetic).
    """
    todo = [r for r in results if r._final is None]
    group: list[NewtonResult] = []
    for r in todo:
        group.append(r)
        if sum(g.y.shape[1] for g in group) >= BATCH:
            _fill_group(group)
            group = []
    if group:
        _fill_group(group)


BATCH = 512  # nodes per pass of fill_residuals (12 x 512 values: 48 kB arrays)


def _fill_group(todo: list[NewtonResult]) -> None:
    sizes = [r.y.shape[1] for r in todo]
    starts = np.cumsum([0] + sizes[:-1])
    ends = starts + np.array(sizes) - 1
    y = np.concatenate([r.y for r in todo], axis=1)
    p_star = np.repeat([r.at[1] for r in todo], sizes)
    ratio = np.repeat([float(r.at[2]) for r in todo], sizes)
    torque = np.array([r.at[3] for r in todo])
    h = np.diff(np.concatenate([r.at[0] for r in todo]))  # at the joins: dropped below
    load, stiff = np.stack([p_star, -p_star]), np.stack([np.ones_like(ratio), ratio])

    def rhs(z: np.ndarray) -> np.ndarray:  # eq.rhs with the load and stiffness of each column
        m = z.shape[1]
        rods = z.reshape(2, 6, m)
        out = np.empty_like(rods)
        eq.rod_rhs(rods.swapaxes(0, 1), load[:, :m], stiff[:, :m], out=out.swapaxes(0, 1))
        return out.reshape(z.shape)

    step = simpson_step(y, h / 8.0, h / 6.0, rhs)
    worst = np.abs(step.residual).max(axis=0)
    worst[ends[:-1]] = 0.0  # the joins between results
    interior = np.maximum.reduceat(worst, starts).tolist()
    left = np.abs(eq.bc_left(y[:, starts])).max(axis=0).tolist()
    right = np.abs(eq.bc_right(y[:, ends], ratio[ends], torque)).max(axis=0).tolist()
    for k, r in enumerate(todo):
        slopes = step.f[:, starts[k] : ends[k] + 1].copy()
        r._final = (max(interior[k], left[k], right[k]), slopes)


def newton(
    s: np.ndarray,
    y: np.ndarray,
    p_star: float,
    ratio: float,
    *,
    torque: float = 0.0,
    tol: float = 1e-7,
    quadratic_tol: float = 1e-5,
    max_iter: int = 12,
    torque_tangent: bool = True,
) -> NewtonResult:
    """Solve the collocation equations by Newton's method from the guess ``y``.

    ``torque_tangent`` False: the result's ``dy_dtorque`` is solved when first read
    (:class:`NewtonResult`), each Newton step one right-hand side fewer (a dense sweep's
    knots, ``warm.SweepProfiles``, never read it).

    Raises:
        NewtonFailure: no convergence in ``max_iter`` iterations, or non-finite values.
    """
    system = free_system(s, p_star, ratio, torque)  # the arrays of every iteration
    y = np.array(y, dtype=float)
    step = math.inf
    history = []
    columns = 3 if torque_tangent else 2
    for it in range(1, max_iter + 1):
        delta, tangents = _step(system, y, columns)
        scale = 1.0 + np.abs(y).max(axis=1, keepdims=True)
        step = float((np.abs(delta) / scale).max())
        before, y = y, y + delta
        history.append(step)
        # converged (quadratic convergence: the next step would be ~ step^2)
        # quadratic_tol: a Newton step that small leaves an error ~ C step^2 <~ 1e-10 (C = O(1-10)
        # measured on this problem, see tests), far below the discretisation error
        if step < tol or step < quadratic_tol:
            return NewtonResult(
                y=y,
                dy_dlogp=tangents[0],
                dy_dtorque=tangents[1] if torque_tangent else None,
                iterations=it,
                step=step,
                at=(s, p_star, ratio, torque),
                history=tuple(history),
                _before=None if torque_tangent else before,
            )
        if step > 1e3 or not np.all(np.isfinite(y)):
            break
    raise NewtonFailure(f"Newton did not converge (last scaled step {step:.2e})")


def _step(system: FreeSystem, y: np.ndarray, columns: int) -> tuple[np.ndarray, np.ndarray]:
    """(the Newton step at ``y``, the tangents dy/dln P* (and dy/dM* with ``columns`` 3)),
    each (12, n), from one LU factorisation of the Jacobian: the right-hand sides -R,
    -P* dR/dP*, -dR/dM* (each column solved on its own: the first two the same bits
    whether the third is asked or not)."""
    lay = system.lay
    rhs_cols = system.rhs_cols
    res, band = system.assemble(y)
    np.negative(res, out=rhs_cols[:, 0])
    given = rhs_cols if columns == 3 else rhs_cols[:, :columns]
    _, _, sol, info = _gbsv()(lay.kl, lay.ku, band, given, overwrite_ab=1, overwrite_b=0)
    if info != 0 or not math.isfinite(sol.sum()):
        raise NewtonFailure("non-finite Newton step")
    # back to states (12, n), C-contiguous: the step, then the tangents
    states = sol.T.take(lay.state_cols, axis=1).reshape(columns, eq.N_STATE, y.shape[1])
    return states[0], states[1:]


def hermite_resample(
    s_old: np.ndarray, y_old: np.ndarray, s_new: np.ndarray, dy_old: np.ndarray
) -> np.ndarray:
    """Cubic Hermite interpolation of nodal values ``y_old`` with slopes ``dy_old``."""
    idx = np.clip(np.searchsorted(s_old, s_new, side="right") - 1, 0, s_old.size - 2)
    s0, s1 = s_old[idx], s_old[idx + 1]
    h = s1 - s0
    t = (s_new - s0) / h
    h00 = (1 + 2 * t) * (1 - t) ** 2
    h10 = t * (1 - t) ** 2
    h01 = t**2 * (3 - 2 * t)
    h11 = t**2 * (t - 1)
    out: np.ndarray = (
        h00 * y_old[:, idx]
        + h10 * h * dy_old[:, idx]
        + h01 * y_old[:, idx + 1]
        + h11 * h * dy_old[:, idx + 1]
    )
    return out

"""Table of the contact branch (identical neighbours): queries of the shipped table.

Axes: ln r in [ln 2, ln 1000] (16 nodes per decade), sqrt(e_seam/W) in
[0, 0.5] (16 nodes: the branch varies like sqrt(e) near e = 0, where the wall
passes through the junction), and u in [0, 1] along the branch, P* = P*_on exp(u^2 ln(1e4/P*_on))
(P*_on(r, e) the onset, u = 0; denser near the onset where the point contact
turns into a segment). Stored per node: phi, w_eff, h_eff, contact_length,
contact_force, ln K_contact*, and ln P*_on per (r, e) (NaN: no contact up to
P* = 1e4). Queries interpolate with cubic Lagrange weights in all three axes
(4 x 4 x 4 nodes); a stencil touching a NaN node, or whose onsets spread by more
than :data:`ONSET_SPREAD` in ln P*, is outside the table (the caller solves directly). Opening angles: :mod:`.opening_table`.

Accuracy: the interpolation error of the first grid (12 per decade x 11) was
dominated by the r and e axes, not by the branch axis (leave-one-out fourth
differences along u were about 7x smaller than along e and r; the error along the branch
at fixed off-grid (r, e) was a near-constant offset, not a peak at the onset or
at the point -> segment switch); refining r and e by 4/3 and 3/2 cut it by
about (3/4)^4 and (2/3)^4.

The P* axis is placed by the onset P*_on(r, e) of the free model, which the caller
passes in (:func:`tubenet_cli.physics.contact.tabled.log_onset`: this wing reads data
only). Built offline by ``tools/build_tables.py contact [--jobs 2]`` (``make
contact-table``: about 16 min of CPU).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

__all__ = [
    "FIELDS",
    "P_TOP",
    "Onset",
    "Stencil",
    "Stencils",
    "query",
    "query_many",
    "read_table",
    "table_path",
    "stencil",
    "stencils",
    "log_stars",
    "interpolate",
    "interpolate_many",
]

FIELDS = ("phi", "w_eff", "h_eff", "contact_length", "contact_force", "log_stiffness")
P_TOP = 1e4  # top of the branch axis, u = 1
Onset = Callable[[float, float], "float | None"]
"""ln P*_on(r, e/W) of the free model, or None where it finds no contact below P* = 1e4."""
Stencil = tuple[int, int, int, np.ndarray, np.ndarray, np.ndarray]
"""(ir, ie, iu, w_r, w_e, w_u): first indices and cubic Lagrange weights on the three axes."""
Plane = tuple[int, int, np.ndarray, np.ndarray, float]
"""(ir, ie, w_r, w_e, ln P*_on): the (r, e) part of a stencil, shared by every P* there."""
# largest spread of ln P*_on over a query's 4 x 4 (r, e) stencil: beyond it (near the
# edge of the region where the tubes touch, onset rising steeply) the table measured
# 1.4e-5 rad (r = 14.6, e/W = 0.174, spread 2.3), so the caller solves directly
ONSET_SPREAD = 1.5


def table_path() -> Path:
    """Location of ``contact_table.npz`` inside the package."""
    return Path(__file__).parent / "data" / "contact_table.npz"


@lru_cache(maxsize=1)
def _data() -> dict[str, np.ndarray] | None:
    return read_table(table_path(), FIELDS)


def read_table(path: Path, fields: tuple[str, ...]) -> dict[str, np.ndarray] | None:
    """A table on the (ln r, sqrt(e/W), u) grid (``tools/build_tables.py``): its arrays and
    ``stack`` (r, e, u, field), or None if the file is missing (shared with ``opening_table``)."""
    if not path.exists():
        return None
    with np.load(path) as data:
        out = {k: data[k] for k in data.files}
    out["stack"] = np.stack([out[name] for name in fields], axis=-1)
    return out


def _weights(x: float, grid: np.ndarray, shift: int = 0) -> tuple[int, np.ndarray] | None:
    """First index and cubic Lagrange weights of the 4-node stencil around x (uniform grid).

    ``shift`` moves the stencil by that many nodes (x stays inside it: an error check).
    """
    h = grid[1] - grid[0]
    pos = (x - grid[0]) / h
    if pos < -1e-12 or pos > grid.size - 1 + 1e-12:
        return None
    i = min(max(int(math.floor(pos)) - 1 + shift, 0), grid.size - 4)
    t = pos - i
    w = np.array(
        [
            -(t - 1) * (t - 2) * (t - 3) / 6,
            t * (t - 2) * (t - 3) / 2,
            -t * (t - 1) * (t - 3) / 2,
            t * (t - 1) * (t - 2) / 6,
        ]
    )
    return i, w


def _plane(
    ratio: float,
    seam_ratio: float,
    onset: Onset | None,
    data: dict[str, np.ndarray],
    shift: tuple[int, int, int],
) -> Plane | None:
    """The (r, e) part of :func:`stencil` (the same for every P*), or None where the
    table cannot answer at (r, e/W)."""
    wr = _weights(math.log(ratio), data["log_r"], shift[0])
    we = _weights(math.sqrt(max(seam_ratio, 0.0)), data["sqrt_seam"], shift[1])
    if wr is None or we is None:
        return None
    (ir, w_r), (ie, w_e) = wr, we
    onset_block = data["log_onset"][ir : ir + 4, ie : ie + 4]
    if not np.all(np.isfinite(onset_block)) or np.ptp(onset_block) > ONSET_SPREAD:
        return None  # no contact at some node, or the onset rises steeply (region edge)
    # the onset of the free model where the caller gives it (five times closer to the
    # discrete onset, :func:`tubenet_cli.physics.contact.tabled.log_onset`); otherwise
    # the table's own, interpolated
    log_on = (
        float(w_r @ onset_block @ w_e) if onset is None else onset(float(ratio), float(seam_ratio))
    )
    if log_on is None:  # the free model finds no contact below P* = 1e4: region edge
        return None
    return ir, ie, w_r, w_e, log_on


def stencil(
    p_star: float,
    ratio: float,
    seam_ratio: float,
    onset: Onset | None = None,
    data: dict[str, np.ndarray] | None = None,
    shift: tuple[int, int, int] = (0, 0, 0),
) -> tuple[float, Stencil | None] | None:
    """Where (P*, r, e/W) falls on the grid: (ln P*_on, stencil), stencil None before the onset.

    None when the table cannot answer (module docstring). ``onset``: the free model's
    ln P*_on(r, e/W), called only once the (r, e) stencil is inside the table; None: the
    onset interpolated from the table's own ``log_onset`` (as the opening table, which
    follows the branch from the same onsets, is read). ``data``: the axes and
    ``log_onset`` of another table on the same kind of grid (default: this one).
    ``shift``: stencils moved by that many nodes along (r, e, u) (:func:`_weights`).
    """
    data = _data() if data is None else data
    if data is None or p_star <= 0:
        return None
    plane = _plane(ratio, seam_ratio, onset, data, shift)
    if plane is None:
        return None
    ir, ie, w_r, w_e, log_on = plane
    span = math.log(P_TOP) - log_on
    t = math.log(p_star) - log_on
    if t <= 0.0:
        return log_on, None
    if t > span:
        return None
    wu = _weights(math.sqrt(t / span), data["u"], shift[2])
    if wu is None:
        return None
    iu, w_u = wu
    return log_on, (ir, ie, iu, w_r, w_e, w_u)


@dataclass(frozen=True)
class Stencils:
    """:func:`stencil` of many P* at one (r, e/W), as arrays (:func:`stencils`).

    Attributes:
        plane: the shared (r, e) part, or None when the table cannot answer at (r, e/W).
        state: per P*, -1 where the table cannot answer, 0 before the onset, 1 on the grid.
        iu, w_u: per P* on the grid (``state == 1``), in that order: the first u index
            and the four cubic Lagrange weights along u, (m,) and (m, 4).
    """

    plane: Plane | None
    state: np.ndarray
    iu: np.ndarray
    w_u: np.ndarray


def _weights_many(
    x: np.ndarray, grid: np.ndarray, shift: int = 0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`_weights` of every x: (inside, first indices, weights (m, 4)), each to the bit."""
    h = grid[1] - grid[0]
    pos = (x - grid[0]) / h
    inside = ~((pos < -1e-12) | (pos > grid.size - 1 + 1e-12))
    pos = np.where(inside, pos, 0.0)
    i = np.minimum(np.maximum(np.floor(pos).astype(np.int64) - 1 + shift, 0), grid.size - 4)
    t = pos - i
    w = np.empty((x.size, 4))
    w[:, 0] = -(t - 1) * (t - 2) * (t - 3) / 6
    w[:, 1] = t * (t - 2) * (t - 3) / 2
    w[:, 2] = -t * (t - 1) * (t - 3) / 2
    w[:, 3] = t * (t - 1) * (t - 2) / 6
    return inside, i, w


def log_stars(p_stars: Sequence[float]) -> np.ndarray:
    """ln P* of every P* as :func:`stencil` takes it (``math.log``), NaN where P* <= 0."""
    return np.array([math.log(p) if p > 0 else math.nan for p in p_stars])


def stencils(
    p_stars: Sequence[float],
    ratio: float,
    seam_ratio: float,
    onset: Onset | None = None,
    data: dict[str, np.ndarray] | None = None,
    shift: tuple[int, int, int] = (0, 0, 0),
    logs: np.ndarray | None = None,
) -> Stencils:
    """:func:`stencil` of every P* at one (r, e/W), the (r, e) part once (issue 24): the
    same answers, to the bit, as arrays (:class:`Stencils`). ``logs``: :func:`log_stars`
    of ``p_stars`` where the caller has them (the opening table's seven stencils)."""
    count = len(p_stars)
    data = _data() if data is None else data
    state = np.full(count, -1, dtype=np.int8)
    none = Stencils(None, state, np.zeros(0, dtype=np.int64), np.zeros((0, 4)))
    if data is None or count == 0 or not any(p > 0 for p in p_stars):
        return none
    plane = _plane(ratio, seam_ratio, onset, data, shift)
    if plane is None:
        return none
    log_on = plane[4]
    span = math.log(P_TOP) - log_on
    t = (log_stars(p_stars) if logs is None else logs) - log_on  # ln P* - ln P*_on
    state[t <= 0.0] = 0
    on = np.flatnonzero((t > 0.0) & (t <= span))
    inside, iu, w_u = _weights_many(np.sqrt(t[on] / span), data["u"], shift[2])
    where = on[inside]
    state[where] = 1
    return Stencils(plane, state, iu[inside], w_u[inside])


def interpolate_many(stack: np.ndarray, found: Stencils) -> np.ndarray:
    """:func:`interpolate` at every P* on the grid of ``found``: (m, field), each row to the
    bit as ``einsum`` sums it (over (i, j, k) in order, ((w_r w_e) w_u) times the node),
    the products and sums made in place (one scratch array)."""
    assert found.plane is not None
    ir, ie, w_r, w_e, _ = found.plane
    count = found.iu.size
    out = np.zeros((count, stack.shape[-1]))
    weight = np.empty((count, 4))
    term = np.empty_like(out)
    rows = [found.iu + k for k in range(4)]  # each row's node along u, for each k
    for i in range(4):
        for j in range(4):
            line = stack[ir + i, ie + j]  # (u, field)
            np.multiply(w_r[i] * w_e[j], found.w_u, out=weight)  # (w_r w_e) w_u, each k
            for k in range(4):
                np.take(line, rows[k], axis=0, out=term)
                term *= weight[:, k : k + 1]
                out += term
    return out


def interpolate(stack: np.ndarray, where: Stencil) -> np.ndarray:
    """Tricubic interpolation of ``stack`` (r, e, u, field) on the stencil ``where``."""
    ir, ie, iu, w_r, w_e, w_u = where
    block = stack[ir : ir + 4, ie : ie + 4, iu : iu + 4]
    out: np.ndarray = np.einsum("i,j,k,ijkf->f", w_r, w_e, w_u, block)
    return out


def query(p_star: float, ratio: float, seam_ratio: float, onset: Onset) -> dict[str, float] | None:
    """Interpolated contact branch at (P*, r, e/W); None when the table cannot answer.

    ``onset``: the free model's ln P*_on(r, e/W) (:func:`stencil`). Returns the fields of
    :data:`FIELDS` (``stiffness`` instead of ``log_stiffness``) and ``onset_p_star``;
    before the onset only ``{"onset_p_star": ...}`` (free section).
    """
    found = stencil(p_star, ratio, seam_ratio, onset)
    if found is None:
        return None
    log_on, where = found
    if where is None:
        return {"onset_p_star": math.exp(log_on)}
    data = _data()
    assert data is not None
    vals = interpolate(data["stack"], where)
    if not np.all(np.isfinite(vals)):  # a NaN node in the stencil: not tabulated here
        return None
    out = dict(zip(FIELDS, vals.tolist(), strict=True))
    out["onset_p_star"] = math.exp(log_on)
    out["stiffness"] = math.exp(out.pop("log_stiffness"))
    return out


Answers = dict[float, "dict[str, float] | None"]
_ANSWERS: dict[tuple[int, float, float, Onset], tuple[dict[str, np.ndarray], Answers]] = {}
_MAX_ANSWERS = 65_536
"""Answers of :func:`query_many` kept per table and (r, e/W, onset); beyond this many at
one place they are forgotten (read again, to the bit: a point's answer does not depend on
the others queried with it)."""


def _answers(data: dict[str, np.ndarray], ratio: float, seam_ratio: float, onset: Onset) -> Answers:
    """The kept answers {P*: answer} of ``data`` at (r, e/W) with ``onset``."""
    key = (id(data), ratio, seam_ratio, onset)
    held = _ANSWERS.get(key)
    if held is None or held[0] is not data:  # (the table itself held: its id stays its own)
        held = _ANSWERS[key] = (data, {})
    if len(held[1]) > _MAX_ANSWERS:
        held[1].clear()
    return held[1]


_MISSING: Any = object()


def query_many(
    p_stars: Sequence[float], ratio: float, seam_ratio: float, onset: Onset
) -> list[dict[str, float] | None]:
    """:func:`query` at every P* of one (r, e/W), as arrays (issue 24): the same answers,
    to the bit, a list of them. Each point is read once per run: the contact model asks
    the same points twice (the points the table answers, then the opening table, which
    answers where this one does); the answers given are shared, read-only."""
    data = _data()
    if data is None:
        return [None] * len(p_stars)
    kept = _answers(data, ratio, seam_ratio, onset)
    out = [kept.get(p, _MISSING) for p in p_stars]
    todo = [q for q, answer in enumerate(out) if answer is _MISSING]
    if todo:
        asked = [p_stars[q] for q in todo]
        for q, p, answer in zip(todo, asked, _query_many(asked, ratio, seam_ratio, onset, data),
                                strict=True):  # fmt: skip
            out[q] = kept[p] = answer
    return out


def _query_many(
    p_stars: Sequence[float],
    ratio: float,
    seam_ratio: float,
    onset: Onset,
    data: dict[str, np.ndarray],
) -> list[dict[str, float] | None]:
    """:func:`query_many` of points not read yet."""
    found = stencils(p_stars, ratio, seam_ratio, onset, data)
    out: list[dict[str, float] | None] = [None] * len(p_stars)
    if found.plane is None:
        return out
    onset_p_star = math.exp(found.plane[4])
    for q in np.flatnonzero(found.state == 0).tolist():
        out[q] = {"onset_p_star": onset_p_star}
    on = np.flatnonzero(found.state == 1).tolist()
    if not on:
        return out
    values = interpolate_many(data["stack"], found)
    finite = np.all(np.isfinite(values), axis=1).tolist()
    for q, row, ok in zip(on, values.tolist(), finite, strict=True):
        if ok:  # a NaN node in the stencil: not tabulated here
            answer = dict(zip(FIELDS, row, strict=True))
            answer["onset_p_star"] = onset_p_star
            answer["stiffness"] = math.exp(answer.pop("log_stiffness"))
            out[q] = answer
    return out

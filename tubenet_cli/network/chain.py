"""Chain of chords: the centre line of an inflated tube network (pure geometry, SI).

Model (paper, "curvature of a network", Fig. 2g; Supp. G "shrinking ratio"):
tube i is a rigid chord of length W_eff,i between its two seams; at every seam
the chain turns by the sum of the two junction angles met there, each signed
by the side its tube curls to (a tube curls towards its softer sheet)::

    turn_k = s_{k-1} * phi_{k-1}(top junction) + s_k * phi_k(bottom junction)

    s = +1  stiff face verso: the tube curls towards recto (+z, the iron)
    s = -1  stiff face recto: the tube curls towards verso (-z, the bed)

Cross-section plane, perpendicular to the tubes (u across the tubes, tube 0
first; z normal to the flat sheet, towards recto)::

      z ^   recto side                    turn > 0: the chain bends
        |  o                         o    counter-clockwise, towards +z;
        |   `o                     o'     its centre of curvature is on
        |     `--o-------------o--'       the recto side.
        +-------------------------------> u

Seams are points here (their width only enters the contact criterion). A
uniform chain (all chords W_eff, all turns 2 phi) has its seams on a circle
of radius W_eff / (2 sin phi), i.e. kappa0 = 2 sin(phi) / W_eff (the main
text's sin(phi)/(2 W_eff) is a misprint, see PHYSICS-NOTES).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely

__all__ = [
    "ChainShape",
    "HelixFigures",
    "chain_vertices",
    "chain_shape",
    "chain_shapes",
    "helix_figures",
    "placed_chain_shape",
]


@dataclass(frozen=True, slots=True)
class ChainShape:
    """Centre line of a network cross-section and its global figures.

    Attributes:
        vertices: (n + 1, 2) seam positions (u, z), m; vertex k is seam k
            (0 and n are the outer edges of the first and last tube). Turned
            so that the end-to-end vector lies along +u (for chains that are
            nearly closed, as in :func:`chain_vertices`).
        chords: chord length of every tube, W_eff,i, m.
        turns: turn at every interior seam 1..n-1, rad (> 0 towards recto).
        end_turns: junction angles at the two outer seams (signed), rad.
        local_curvature: signed curvature at every interior seam, 1/m: the
            curvature of the circle through the seam and its two neighbours.
        mean_curvature: chord-weighted mean of ``local_curvature``, 1/m (for
            one tube, 2 sin(phi)/W_eff from its end junctions).
        end_to_end: distance between the outer edges, m.
        flat_length: sum of the unswollen widths, m.
        shrink_ratio: end_to_end / flat_length, L/L0.
        wrap: total rotation of the seam direction from the first outer seam
            to the last one, rad (2 n phi for a uniform chain; the seams
            close a full circle when |wrap| >= 2 pi).
        closed: the profile closes on itself (|wrap| >= 2 pi, or the centre
            line crosses itself).
    """

    vertices: np.ndarray
    chords: tuple[float, ...]
    turns: tuple[float, ...]
    end_turns: tuple[float, float]
    local_curvature: tuple[float, ...]
    mean_curvature: float
    end_to_end: float
    flat_length: float
    shrink_ratio: float
    wrap: float
    closed: bool

    @property
    def radius(self) -> float:
        """1 / |mean curvature|, m (inf for a flat network)."""
        return math.inf if self.mean_curvature == 0 else 1.0 / abs(self.mean_curvature)


@dataclass(frozen=True, slots=True)
class HelixFigures:
    """The helix traced by a zone with pitch angle alpha (paper, Applications, Fig. 5c iii).

    Attributes:
        alpha: pitch angle, rad.
        radius: helix radius 1/|kappa|, m.
        pitch: axial advance per turn of the edge, m.
        contraction: circumferential extent of the inflated zone over its flat
            edge length, (W_eff/W) cos(alpha) for a uniform zone.
    """

    alpha: float
    radius: float
    pitch: float
    contraction: float


def chain_vertices(chords: Sequence[float], turns: Sequence[float]) -> np.ndarray:
    """Seam positions of a chain of chords, m.

    Args:
        chords: n chord lengths, m.
        turns: n - 1 turns at the interior seams, rad.

    Returns:
        (n + 1, 2) array of (u, z). The first chord points at -sum(turns)/2,
        so that a chain with symmetric turns is symmetric about a vertical
        axis and its ends lie on the same height.
    """
    chords_a = np.asarray(chords, dtype=float)
    turns_a = np.asarray(turns, dtype=float)
    if turns_a.size != max(chords_a.size - 1, 0):
        raise ValueError(f"{chords_a.size} chords need {chords_a.size - 1} turns")
    theta = -0.5 * turns_a.sum() + np.concatenate([[0.0], np.cumsum(turns_a)])
    steps = chords_a[:, None] * np.column_stack([np.cos(theta), np.sin(theta)])
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


def _vertices(chords: np.ndarray, turns: np.ndarray) -> np.ndarray:
    """:func:`chain_vertices` of every row: (count, n) chords, (count, n - 1) turns ->
    (count, n + 1, 2), each row to the bit as :func:`chain_vertices` makes it."""
    count, n = chords.shape
    theta = np.empty((count, n))
    theta[:, 0] = 0.0
    np.cumsum(turns, axis=1, out=theta[:, 1:])
    theta += (-0.5 * turns.sum(axis=1))[:, None]  # the pairwise sum of each row
    out = np.empty((count, n + 1, 2))
    out[:, 0] = 0.0
    steps = out[:, 1:]
    np.multiply(chords, np.cos(theta), out=steps[:, :, 0])
    np.multiply(chords, np.sin(theta), out=steps[:, :, 1])
    np.cumsum(steps, axis=1, out=steps)
    return out


def _menger(vertices: np.ndarray) -> np.ndarray:
    """Signed curvature of the circle through every three consecutive vertices, 1/m.

    > 0 counter-clockwise; (count, n + 1, 2) vertices -> (count, n - 1), all at once
    (issue 24: one call per seam and pressure was a third of a sweep's chain).
    """
    a, b, c = vertices[:, :-2], vertices[:, 1:-1], vertices[:, 2:]
    ab, bc, ac = b - a, c - b, c - a
    cross = ab[..., 0] * bc[..., 1] - ab[..., 1] * bc[..., 0]

    def norm(v: np.ndarray) -> np.ndarray:
        return np.sqrt(v[..., 0] * v[..., 0] + v[..., 1] * v[..., 1])

    denominator = norm(ab) * norm(bc) * norm(ac)
    with np.errstate(divide="ignore", invalid="ignore"):
        # two coincident points: then cross = 0 too, no bend
        out: np.ndarray = np.where(denominator == 0.0, 0.0, 2.0 * cross / denominator)
    return out


def _inner(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise dot products of (count, m) arrays, each as ``np.dot`` of the two rows."""
    out: np.ndarray = np.matmul(a[:, None, :], b[:, :, None])[:, 0, 0]
    return out


def chain_shape(
    chords: Sequence[float],
    turns: Sequence[float],
    flat_widths: Sequence[float],
    end_turns: tuple[float, float] = (0.0, 0.0),
) -> ChainShape:
    """Centre line, curvature, length and closure of a chain of chords.

    Args:
        chords: W_eff of every tube, m.
        turns: turn at every interior seam, rad (> 0 towards recto).
        flat_widths: unswollen width W of every tube, m.
        end_turns: signed junction angles at the first and last outer seam, rad.

    Returns:
        The :class:`ChainShape` (for many chains of the same tubes: :func:`chain_shapes`).
    """
    turns_a = np.asarray(turns, dtype=float)
    n = len(chords)
    if turns_a.size != max(n - 1, 0):
        raise ValueError(f"{n} chords need {n - 1} turns")
    # one chain: the arithmetic of chain_vertices and _menger on Python floats (each
    # operation the same IEEE one as numpy's, in the same order), numpy where its own
    # rounding is the rule (the pairwise sum, cos and sin, hypot, the BLAS products)
    lengths = [float(c) for c in chords]
    bends = turns_a.tolist()
    half = float(-0.5 * turns_a.sum())
    thetas = [half + 0.0]
    if bends:
        total = bends[0]
        thetas.append(half + total)
        for t in bends[1:]:
            total = total + t
            thetas.append(half + total)
    angles = np.array(thetas)
    points = [[0.0, 0.0]]
    x = z = 0.0
    for k, (c, cos_k, sin_k) in enumerate(
        zip(lengths, np.cos(angles).tolist(), np.sin(angles).tolist(), strict=True)
    ):
        x, z = (c * cos_k, c * sin_k) if k == 0 else (x + c * cos_k, z + c * sin_k)
        points.append([x, z])
    vertices = np.array(points)
    length = np.hypot(x - 0.0, z - 0.0)
    if length > 0.05 * float(sum(chords)):  # open chain: end-to-end along +u
        c, s = (x - 0.0) / float(length), (z - 0.0) / float(length)
        vertices = vertices @ np.array([[c, -s], [s, c]])
        points = vertices.tolist()
    vertices.setflags(write=False)
    local = _menger_one(points)
    if local:
        weights = np.add(lengths[:-1], lengths[1:])
        mean = float(np.dot(weights, local) / weights.sum())
        if abs(mean) <= 1e-12 * max(map(abs, local)):  # cancelling turns: round-off
            mean = 0.0
    else:  # a single tube: the circle its two end junctions would start
        mean = 2.0 * math.sin(0.5 * (end_turns[0] + end_turns[1])) / lengths[0]
    wrap = float(sum(turns) + end_turns[0] + end_turns[1])
    gap = vertices[-1] - vertices[0]
    end_to_end = math.sqrt(gap.dot(gap))  # np.linalg.norm
    flat = float(sum(flat_widths))
    turned = abs(wrap) >= 2.0 * math.pi - 1e-12  # past a full turn: closed, crossing or not
    crosses = not turned and n > 2 and not shapely.is_simple(shapely.linestrings(vertices))
    return _shape(vertices, lengths, bends, end_turns, local, mean, end_to_end, flat, wrap,
                  bool(turned or crosses))  # fmt: skip


def placed_chain_shape(
    points: Sequence[Sequence[float]],
    chords: Sequence[float],
    turns: Sequence[float],
    flat_widths: Sequence[float],
    end_turns: tuple[float, float] = (0.0, 0.0),
    simple: bool | None = None,
) -> ChainShape:
    """:func:`chain_shape` of a chain whose seam positions are known in another frame
    (``points``: (x, y) of every seam of these chords and turns, e.g. chord 0 along +x as
    ``mechanics.self_contact`` places it), on Python floats: the same figures to round-off,
    not to the bit (a dense sweep's rolled states, issue 24).

    The points are turned into :func:`chain_shape`'s frame: an open chain with its
    end-to-end vector along +u (the two frames differ by a rotation, so no sine is
    needed), a nearly closed one turned by -sum(turns)/2 from chord 0.
    ``simple``: the centre line is known not to cross itself (its non-neighbouring
    chords apart, no turn near +-pi); None: shapely decides, as there.
    """
    lengths, bends = list(map(float, chords)), list(map(float, turns))
    n = len(lengths)
    if len(bends) != max(n - 1, 0) or len(points) != n + 1:
        raise ValueError(f"{n} chords need {n - 1} turns and {n + 1} points")
    x0, y0 = points[0]
    xe, ye = points[-1][0] - x0, points[-1][1] - y0
    span = math.hypot(xe, ye)
    if span > 0.05 * float(sum(lengths)):  # open chain: end-to-end along +u
        c, s = xe / span, ye / span
    else:  # chord 0 at -sum(turns)/2, as chain_vertices places it
        half = float(-0.5 * np.add.reduce(bends))
        angle = half - math.atan2(points[1][1] - y0, points[1][0] - x0)
        c, s = math.cos(angle), -math.sin(angle)
    if x0 == 0.0 and y0 == 0.0:  # (x - 0.0 is x)
        placed = [[x * c + y * s, y * c - x * s] for x, y in points]
    else:
        placed = [[(x - x0) * c + (y - y0) * s, (y - y0) * c - (x - x0) * s] for x, y in points]
    placed[0] = [0.0, 0.0]  # the first seam at the origin, as there (no signed zeros)
    vertices = np.array(placed)
    vertices.setflags(write=False)
    local = _menger_one(placed)
    if local:
        total = weight = 0.0
        for a, b, kappa in zip(lengths[:-1], lengths[1:], local, strict=False):
            total += (a + b) * kappa
            weight += a + b
        mean = total / weight
        if abs(mean) <= 1e-12 * max(map(abs, local)):  # cancelling turns: round-off
            mean = 0.0
    else:  # a single tube: the circle its two end junctions would start
        mean = 2.0 * math.sin(0.5 * (end_turns[0] + end_turns[1])) / lengths[0]
    wrap = float(sum(turns) + end_turns[0] + end_turns[1])
    gx, gy = placed[-1][0] - placed[0][0], placed[-1][1] - placed[0][1]
    end_to_end = math.sqrt(gx * gx + gy * gy)
    flat = float(sum(flat_widths))
    turned = abs(wrap) >= 2.0 * math.pi - 1e-12  # past a full turn: closed, crossing or not
    crosses = False
    if not turned and n > 2:
        crosses = not (simple if simple is not None else shapely.is_simple(
            shapely.linestrings(vertices)))  # fmt: skip
    return _shape(vertices, lengths, bends, end_turns, local, mean, end_to_end, flat, wrap,
                  bool(turned or crosses))  # fmt: skip


def _shape(vertices, lengths, bends, end_turns, local, mean, end_to_end, flat, wrap, closed):
    """The :class:`ChainShape` of :func:`chain_shape`'s and :func:`placed_chain_shape`'s
    figures (``closed``: past a full turn or crossing itself)."""
    return ChainShape(
        vertices,
        tuple(lengths),
        tuple(bends),
        (float(end_turns[0]), float(end_turns[1])),
        local,
        mean,
        end_to_end,
        flat,
        end_to_end / flat if flat > 0 else math.nan,
        wrap,
        closed,
    )


def _menger_one(points: list[list[float]]) -> tuple[float, ...]:
    """:func:`_menger` of one chain's vertices as Python floats (the same operations)."""
    out = []
    for (ax, az), (bx, bz), (cx, cz) in zip(points, points[1:], points[2:], strict=False):
        abx, abz, bcx, bcz, acx, acz = bx - ax, bz - az, cx - bx, cz - bz, cx - ax, cz - az
        cross = abx * bcz - abz * bcx
        denominator = (
            math.sqrt(abx * abx + abz * abz)
            * math.sqrt(bcx * bcx + bcz * bcz)
            * math.sqrt(acx * acx + acz * acz)
        )
        out.append(0.0 if denominator == 0.0 else 2.0 * cross / denominator)
    return tuple(out)


def chain_shapes(
    chords: np.ndarray | Sequence[Sequence[float]],
    turns: np.ndarray | Sequence[Sequence[float]],
    flat_widths: Sequence[float],
    end_turns: np.ndarray | Sequence[tuple[float, float]],
) -> list[ChainShape]:
    """:func:`chain_shape` of many chains of the same tubes at once (a sweep's, issue 24).

    Args:
        chords: (count, n) W_eff of every tube in every chain, m (an array, or rows of
            floats: then the rows are what the shapes keep).
        turns: (count, n - 1) turns at the interior seams, rad (likewise).
        flat_widths: the n unswollen widths W, m (the same tubes in every chain).
        end_turns: (count, 2) signed junction angles at the outer seams, rad (likewise).

    Returns:
        One :class:`ChainShape` per row, each to the bit the one of that row alone
        (the same floating-point operations in the same order; the matrix products and
        the dot products through the same kernels, one row at a time).
    """
    chord_rows = chords.tolist() if isinstance(chords, np.ndarray) else chords
    turn_rows = turns.tolist() if isinstance(turns, np.ndarray) else turns
    ends = end_turns.tolist() if isinstance(end_turns, np.ndarray) else end_turns
    chords_a = np.array(chord_rows, dtype=float)
    count = len(chord_rows)
    n = chords_a.shape[1] if count else 0
    turns_a = np.array(turn_rows, dtype=float).reshape(count, -1) if count else np.zeros((0, 0))
    if chords_a.ndim != 2 or turns_a.shape != (count, max(n - 1, 0)):
        raise ValueError(f"{n} chords need {n - 1} turns")
    if count == 0:
        return []
    totals = np.array([sum(row) for row in chord_rows])  # as float(sum(chords))
    vertices = _vertices(chords_a, turns_a)
    span = vertices[:, -1] - vertices[:, 0]
    length = np.hypot(span[:, 0], span[:, 1])
    opened = length > 0.05 * totals  # open chain: end-to-end along +u
    if opened.any():
        cs = span[opened] / length[opened][:, None]
        turn = np.empty((cs.shape[0], 2, 2))
        turn[:, 0, 0], turn[:, 0, 1], turn[:, 1, 0], turn[:, 1, 1] = (
            cs[:, 0], -cs[:, 1], cs[:, 1], cs[:, 0])  # fmt: skip
        vertices[opened] = np.matmul(vertices[opened], turn)
    vertices.setflags(write=False)
    local = _menger(vertices)
    means: list[float] = []
    if n > 1:
        weights = np.add(chords_a[:, :-1], chords_a[:, 1:])
        means = (_inner(weights, local) / weights.sum(axis=1)).tolist()
    gap = vertices[:, -1] - vertices[:, 0]
    end_to_end = np.sqrt(_inner(gap, gap))  # np.linalg.norm of each
    flat = float(sum(flat_widths))
    shrink = (end_to_end / flat).tolist() if flat > 0 else [math.nan] * count
    wraps = [sum(b) + first + last for b, (first, last) in zip(turn_rows, ends, strict=True)]
    crosses = [False] * count
    # past a full turn a chain is closed, crossing or not: the others are asked
    asked = [i for i, wrap in enumerate(wraps) if not abs(wrap) >= 2.0 * math.pi - 1e-12]
    if n > 2 and asked:
        simple = shapely.is_simple(shapely.linestrings(vertices[asked])).tolist()
        for i, ok in zip(asked, simple, strict=True):
            crosses[i] = not ok
    out = []
    for i, (row, bends, (first, last), curv, length_i) in enumerate(
        zip(chord_rows, turn_rows, ends, local.tolist(), end_to_end.tolist(), strict=True)
    ):
        if curv:
            mean = means[i]
            if abs(mean) <= 1e-12 * max(map(abs, curv)):  # cancelling turns: round-off
                mean = 0.0
        else:  # a single tube: the circle its two end junctions would start
            mean = 2.0 * math.sin(0.5 * (first + last)) / row[0]
        wrap = wraps[i]
        out.append(
            ChainShape(
                vertices[i],
                tuple(row),
                tuple(bends),
                (first, last),
                tuple(curv),
                mean,
                length_i,
                flat,
                shrink[i],
                wrap,
                abs(wrap) >= 2.0 * math.pi - 1e-12 or crosses[i],
            )
        )
    return out


def helix_figures(shape: ChainShape, flat_widths: Sequence[float], alpha: float) -> HelixFigures:
    """Helix figures of a zone whose tubes make the angle alpha with the pattern edge.

    The tubes keep their length and the cylinder axis is parallel to them; per
    tube the pattern edge advances W tan(alpha) along the axis while the
    surface turns by the tube's share of ``wrap``. Hence

        radius = 1/|kappa|,  pitch = 2 pi sum(W) tan(alpha) / |wrap|,
        contraction = cos(alpha) sum(W_eff) / sum(W).

    For a uniform zone pitch = pi W tan(alpha) / phi: the paper's
    2 pi tan(alpha) / kappa0 is this times (W_eff / W) (phi / sin phi), i.e. it
    assumes the edge keeps its angle alpha on the inflated surface.

    Args:
        shape: the zone's chain (its end turns at the zone boundaries).
        flat_widths: unswollen widths W of the zone's tubes, m.
        alpha: pitch angle, rad.
    """
    axial = float(sum(flat_widths)) * math.tan(alpha)
    pitch = math.inf if shape.wrap == 0 else 2.0 * math.pi * abs(axial / shape.wrap)
    contraction = math.cos(alpha) * sum(shape.chords) / float(sum(flat_widths))
    return HelixFigures(alpha=alpha, radius=shape.radius, pitch=pitch, contraction=contraction)

"""chain_shapes (a sweep's chains at once, issue 24) against the former one-chain code.

Every row must be to the bit the chain that the former ``chain_shape`` made of it alone
(its code is kept below as the reference), and match the uniform chain's closed forms.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pytest
from shapely.geometry import LineString

from tubenet_cli.network.chain import ChainShape, chain_shape, chain_shapes

W = 20e-3


# ---- the former code (main at 6d9acc4), the reference ---------------------------------
def _old_vertices(chords: Sequence[float], turns: Sequence[float]) -> np.ndarray:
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


def _old_menger(vertices: np.ndarray) -> tuple[float, ...]:
    """Signed curvature of the circle through every three consecutive vertices, 1/m.

    > 0 counter-clockwise; one per interior vertex, all at once (issue 24: one call per
    seam and pressure was a third of a sweep's chain).
    """
    a, b, c = vertices[:-2], vertices[1:-1], vertices[2:]
    ab, bc, ac = b - a, c - b, c - a
    cross = ab[:, 0] * bc[:, 1] - ab[:, 1] * bc[:, 0]

    def norm(v: np.ndarray) -> np.ndarray:
        return np.sqrt(v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1])

    denominator = norm(ab) * norm(bc) * norm(ac)
    with np.errstate(divide="ignore", invalid="ignore"):
        # two coincident points: then cross = 0 too, no bend
        curvature = np.where(denominator == 0.0, 0.0, 2.0 * cross / denominator)
    return tuple(curvature.tolist())


def old_chain_shape(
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
        The :class:`ChainShape`.
    """
    vertices = _old_vertices(chords, turns)
    span = vertices[-1] - vertices[0]
    if np.hypot(*span) > 0.05 * float(sum(chords)):  # open chain: end-to-end along +u
        c, s = span / np.hypot(*span)
        vertices = vertices @ np.array([[c, -s], [s, c]])
    vertices.setflags(write=False)
    local = _old_menger(vertices)
    if local:
        weights = np.add(chords[:-1], chords[1:])
        mean = float(np.dot(weights, local) / weights.sum())
        if abs(mean) <= 1e-12 * max(abs(k) for k in local):  # cancelling turns: round-off
            mean = 0.0
    else:  # a single tube: the circle its two end junctions would start
        mean = 2.0 * math.sin(0.5 * (end_turns[0] + end_turns[1])) / float(chords[0])
    wrap = float(sum(turns) + end_turns[0] + end_turns[1])
    end_to_end = float(np.linalg.norm(vertices[-1] - vertices[0]))
    flat = float(sum(flat_widths))
    crosses = len(chords) > 2 and not LineString(vertices).is_simple
    return ChainShape(
        vertices=vertices,
        chords=tuple(float(c) for c in chords),
        turns=tuple(float(t) for t in turns),
        end_turns=(float(end_turns[0]), float(end_turns[1])),
        local_curvature=local,
        mean_curvature=mean,
        end_to_end=end_to_end,
        flat_length=flat,
        shrink_ratio=end_to_end / flat if flat > 0 else math.nan,
        wrap=wrap,
        closed=bool(abs(wrap) >= 2.0 * math.pi - 1e-12 or crosses),
    )


# ---- the checks ---------------------------------------------------------------------


def _same(a: ChainShape, b: ChainShape) -> None:
    assert a.vertices.shape == b.vertices.shape
    assert a.vertices.tobytes() == b.vertices.tobytes()
    assert not a.vertices.flags.writeable
    for name in ChainShape.__slots__:
        if name != "vertices":
            assert repr(getattr(a, name)) == repr(getattr(b, name)), name  # -0.0, NaN told


def _chains(rng: np.random.Generator, count: int, n: int, spread: float):
    chords = W * (0.6 + 0.3 * rng.random((count, n)))
    turns = spread * rng.normal(size=(count, n - 1))
    ends = 0.5 * spread * rng.normal(size=(count, 2))
    return chords, turns, ends


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 9, 17, 60, 301])
@pytest.mark.parametrize("spread", [0.0, 0.05, 0.6, 2.0])
def test_every_row_is_the_former_chain_to_the_bit(n, spread):
    rng = np.random.default_rng(n * 1000 + int(100 * spread))
    count = 40 if n < 100 else 6
    chords, turns, ends = _chains(rng, count, n, spread)
    widths = [W * (1 + 0.01 * i) for i in range(n)]
    shapes = chain_shapes(chords, turns, widths, ends)
    assert len(shapes) == count
    for i, shape in enumerate(shapes):
        old = old_chain_shape(chords[i].tolist(), turns[i].tolist(), widths, tuple(ends[i]))
        _same(shape, old)
        _same(chain_shape(chords[i].tolist(), turns[i].tolist(), widths, tuple(ends[i])), old)


def test_rows_that_close_cancel_or_stay_flat_are_the_former_ones():
    n = 8
    phi = np.array([0.0, 1e-9, 0.3, 2 * math.pi / (2 * n) + 1e-3, 0.9, 1.4])  # flat .. crossing
    chords = np.full((phi.size, n), 0.8 * W)
    turns = np.repeat(2 * phi[:, None], n - 1, axis=1)
    ends = np.column_stack([phi, phi])
    zigzag = np.array([[0.2, -0.2, 0.2, 0.0, -0.2, 0.2, -0.2]])  # cancelling: mean 0
    chords = np.vstack([chords, chords[:1]])
    turns, ends = np.vstack([turns, zigzag]), np.vstack([ends, [[0.0, 0.0]]])
    shapes = chain_shapes(chords, turns, [W] * n, ends)
    for i, shape in enumerate(shapes):
        _same(
            shape, old_chain_shape(chords[i].tolist(), turns[i].tolist(), [W] * n, tuple(ends[i]))
        )
    assert [s.closed for s in shapes] == [False, False, False, True, True, True, False]
    assert shapes[-1].mean_curvature == 0.0


@pytest.mark.parametrize("n", [3, 4, 12])
def test_uniform_rows_meet_the_closed_forms(n):
    """Seams on a circle of radius W_eff / (2 sin phi): end to end 2 R |sin(n phi)|."""
    phi = np.radians([5.0, 20.0, 40.0, 55.0])
    w_eff = 0.8 * W
    chords = np.full((phi.size, n), w_eff)
    turns = np.repeat(2 * phi[:, None], n - 1, axis=1)
    shapes = chain_shapes(chords, turns, [W] * n, np.column_stack([phi, phi]))
    for p, shape in zip(phi, shapes, strict=True):
        kappa0 = 2 * math.sin(p) / w_eff
        assert np.allclose(shape.local_curvature, kappa0, rtol=1e-10)
        assert shape.mean_curvature == pytest.approx(kappa0, rel=1e-10)
        assert shape.end_to_end == pytest.approx(2 / kappa0 * abs(math.sin(n * p)), rel=1e-9)
        assert shape.wrap == pytest.approx(2 * n * p, rel=1e-14)
        assert shape.closed == (2 * n * p >= 2 * math.pi)
        centre = shape.vertices.mean(axis=0) if 2 * n * p >= 2 * math.pi else None
        if centre is None:  # open: turned so that the ends lie along +u
            assert shape.vertices[-1, 1] == pytest.approx(shape.vertices[0, 1], abs=1e-15)
            assert shape.vertices[-1, 0] - shape.vertices[0, 0] == pytest.approx(shape.end_to_end)


def test_a_wrong_turn_count_is_refused():
    with pytest.raises(ValueError, match="3 chords need 2 turns"):
        chain_shapes(np.ones((2, 3)), np.ones((2, 3)), [1.0] * 3, np.zeros((2, 2)))
    with pytest.raises(ValueError, match="3 chords need 2 turns"):
        chain_shape([1.0] * 3, [0.1], [1.0] * 3)

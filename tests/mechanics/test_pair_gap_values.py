"""``capsules.pair_gap_values`` (Python floats for a few tubes) against ``pair_gaps``
(numpy): the same gaps to the bit, on chains, random segments and parallel, collinear
and touching ones, and numpy's own answer for a chord of length 0."""

import warnings

import numpy as np
import pytest

from tubenet_cli.mechanics.capsules import SMALL_PAIRS, pair_gap_values, pair_gaps
from tubenet_cli.mechanics.self_contact import vertices_of


@pytest.mark.parametrize("kind", ["chain", "random", "grid"])
def test_the_same_gaps_to_the_bit(kind):
    rng = np.random.default_rng(11)
    for _ in range(700):
        n = int(rng.integers(3, 8))  # 7 tubes: 15 pairs, numpy's path itself
        if kind == "chain":
            vertices = vertices_of(rng.uniform(0.5, 2.0, n), rng.uniform(-3.0, 3.0, n - 1))
        elif kind == "random":
            vertices = rng.normal(size=(n + 1, 2))
        else:  # integer points: parallel, collinear and crossing segments, shared ends
            vertices = np.cumsum(rng.integers(-1, 2, size=(n + 1, 2)), axis=0).astype(float)
        radii = rng.uniform(0.0, 0.5, n)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # a chord of length 0
            expected = pair_gaps(vertices, radii)[1]
            got = pair_gap_values(vertices, radii)
        assert got.dtype == expected.dtype and got.shape == expected.shape
        assert np.array_equal(got, expected, equal_nan=True)


def test_few_tubes_take_the_float_path(monkeypatch):
    from tubenet_cli.mechanics import capsules

    calls = {"n": 0}
    numpy_path = capsules.pair_gaps

    def counting(*args):
        calls["n"] += 1
        return numpy_path(*args)

    monkeypatch.setattr(capsules, "pair_gaps", counting)
    vertices = vertices_of(np.ones(6), np.full(5, 1.2))  # 6 tubes: 10 pairs
    assert len(capsules.segment_pairs(6)) == SMALL_PAIRS
    assert pair_gap_values(vertices, np.full(6, 0.2)).shape == (SMALL_PAIRS,)
    assert calls["n"] == 0
    pair_gap_values(vertices_of(np.ones(7), np.full(6, 1.2)), np.full(7, 0.2))
    assert calls["n"] == 1
    assert pair_gap_values(vertices_of(np.ones(2), np.ones(1)), np.ones(2)).size == 0


def test_witness_rows_are_the_witnesses_of_the_radii():
    """Shared by the order of neighbouring radii: the same rows as ``witnesses``, ties
    and all, for every order of 2 to 7 radii."""
    from tubenet_cli.mechanics.capsules import witness_rows, witnesses

    rng = np.random.default_rng(3)
    for _ in range(400):
        n = int(rng.integers(2, 8))
        radii = rng.choice([0.1, 0.2, 0.3], size=n)  # ties between neighbours too
        assert np.array_equal(witness_rows(radii), witnesses(radii))
        jittered = radii * (1.0 + 1e-9 * rng.normal(size=n))  # another order, other rows
        assert np.array_equal(witness_rows(jittered), witnesses(jittered))
    assert not witness_rows(np.full(4, 0.1)).flags.writeable  # shared: read only

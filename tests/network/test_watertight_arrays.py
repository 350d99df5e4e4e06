"""The joined surface built on arrays is the one the per-vertex loop built, to the bit.

``network_surface`` numbers its vertices in order of first use and shares equal ones
(:func:`_first_use`), as the loop it replaced did with a dict keyed by float tuples; that
loop is kept here as the reference and compared on every shipped strip design at its
lowest and highest pressure (pitched zones give staggered necks, cut at the
neighbours' ends), on a graded network, and on rows built to collide (-0.0 and 0.0).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tubenet_cli.design import load_design
from tubenet_cli.design.radial import is_radial_file
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.surface import OUTLINE_POINTS, placed_rings
from tubenet_cli.network.watertight import _first_use, _necks, _with_necks, network_surface

DESIGNS = [
    p
    for p in sorted((Path(__file__).resolve().parents[2] / "designs").glob("*.yaml"))
    if not is_radial_file(str(p))
]


def _reference(design, state, points=OUTLINE_POINTS):
    """The per-vertex loop of ``network_surface`` before it was vectorised (issue 24)."""
    rings = placed_rings(design, state, points)
    seams = np.asarray(state.chain.vertices)
    necks = _necks(rings, seams)
    index: dict[tuple[float, float, float], int] = {}
    vertices: list[tuple[float, float, float]] = []
    faces: list[tuple[int, int, int]] = []
    owner: list[int] = []

    def vertex(x, yz):
        key = (float(x), float(yz[0]), float(yz[1]))
        if key not in index:
            index[key] = len(vertices)
            vertices.append(key)
        return index[key]

    def strip(line_a, line_b, xa, xb, tube):
        p = q = 0
        while p < len(xa) - 1 or q < len(xb) - 1:
            if q < len(xb) - 1 and (p == len(xa) - 1 or xb[q + 1] <= xa[p + 1]):
                faces.append((line_a[p], line_b[q], line_b[q + 1]))
                q += 1
            else:
                faces.append((line_a[p], line_b[q], line_a[p + 1]))
                p += 1
            owner.append(tube)

    for placed in rings:
        ring, neck_edges = _with_necks(placed, seams, necks, len(rings))
        i, n = placed.index, len(ring)
        ends = [placed.x0, placed.x1]
        breaks = [list(ends) for _ in range(n)]
        for j, shared in neck_edges.items():
            other = rings[shared - 1 if shared == i else shared]
            inner = [x for x in (other.x0, other.x1) if placed.x0 < x < placed.x1]
            for m in (j, j + 1):
                breaks[m] = sorted(set(ends + inner))
        lines = [[vertex(x, ring[j]) for x in breaks[j]] for j in range(n)]
        for j in range(n):
            k = (j + 1) % n
            seam = neck_edges.get(j)
            if seam is None:
                strip(lines[j], lines[k], breaks[j], breaks[k], i)
                continue
            other = rings[seam - 1 if seam == i else seam]
            xs = breaks[j]
            for m in range(len(xs) - 1):
                if other.x0 <= xs[m] and xs[m + 1] <= other.x1:
                    continue
                strip(lines[j][m : m + 2], lines[k][m : m + 2], xs[m : m + 2], xs[m : m + 2], i)
        centre = ring.mean(axis=0)
        for x, flip in ((placed.x0, True), (placed.x1, False)):
            c = vertex(x, centre)
            for j in range(n):
                a, b = vertex(x, ring[j]), vertex(x, ring[(j + 1) % n])
                faces.append((c, b, a) if flip else (c, a, b))
                owner.append(i)
    return np.asarray(vertices, float), np.asarray(faces, np.int64), np.asarray(owner)


def _same(design, pressure, points=OUTLINE_POINTS):
    state = predict_network(design, [pressure]).states[0]
    got = network_surface(design, state, points)
    want = _reference(design, state, points)
    for name, a, b in zip(("vertices", "faces", "face_tube"), (got.vertices, got.faces,
                          got.face_tube), want, strict=True):  # fmt: skip
        assert a.dtype == b.dtype and a.shape == b.shape, name
        assert a.tobytes() == b.tobytes(), name


@pytest.mark.parametrize("end", [min, max], ids=["lowest", "highest"])
@pytest.mark.parametrize("path", DESIGNS, ids=lambda p: p.stem)
def test_shipped_designs_match_the_loop(path, end):
    design = load_design(path)
    _same(design, end(design.pressures))


def test_staggered_necks_are_cut_as_the_loop_cut_them():
    """A pitched zone next to a straight one: neck lines with the neighbours' ends inside."""
    design = load_design(Path(__file__).resolve().parents[2] / "designs" / "helix.yaml")
    rings = placed_rings(design, predict_network(design, [max(design.pressures)]).states[0])
    assert len({(r.x0, r.x1) for r in rings}) > 1  # the tubes really are staggered
    _same(design, max(design.pressures), points=16)


def test_first_use_is_a_dict_of_float_tuples():
    rng = np.random.default_rng(7)
    pool = np.array([[0.0, 1.0, 2.0], [-0.0, 1.0, 2.0], [0.5, -0.0, 0.0], [0.5, 0.0, -0.0],
                     [1e-300, 0.0, 0.0], [3.0, 2.0, 1.0]])  # fmt: skip
    keys = np.vstack([pool[rng.integers(0, len(pool), 200)], rng.normal(size=(50, 3))])
    keys = keys[rng.permutation(len(keys))]
    index: dict[tuple[float, float, float], int] = {}
    rows: list[tuple[float, float, float]] = []
    want = []
    for key in map(tuple, keys.tolist()):
        if key not in index:
            index[key] = len(rows)
            rows.append(key)
        want.append(index[key])
    vertices, got = _first_use(keys)
    assert got.tolist() == want
    assert np.asarray(rows).tobytes() == vertices.tobytes()  # the first of -0.0 / 0.0 kept
    with pytest.raises(ValueError, match="non-finite"):
        _first_use(np.array([[0.0, np.nan, 0.0]]))

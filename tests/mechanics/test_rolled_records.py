"""The rolled states' records written out (issue 24, rolled5): the same values as the
general code they stand for, field by field and bit by bit."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from tubenet_cli.mechanics import self_contact
from tubenet_cli.mechanics.chain_model import seam_spring_arrays, seam_springs
from tubenet_cli.mechanics.roll_up import _replaced, _turned
from tubenet_cli.network.predict import PressureState, SeamState


def test_the_records_written_out_know_every_field_in_order():
    """``_turned`` and ``_rolled`` build SeamState and PressureState by position: a field
    added or moved must fail here (and there be written out anew)."""
    assert [f.name for f in dataclasses.fields(SeamState)] == [
        "seam", "turn", "curvature", "in_contact", "stiffness", "stiffness_free", "opening_turn",
    ]  # fmt: skip
    assert [f.name for f in dataclasses.fields(PressureState)] == [
        "pressure", "tubes", "seams", "chain", "helices", "warnings", "self_contact",
    ]  # fmt: skip


def _seams(rng: np.random.Generator, n: int) -> tuple[SeamState, ...]:
    """Seams of every spring law: linear, contact with an opening turn, contact without
    one, contact at a zero turn (and NaN and signed-zero turns)."""
    out = []
    for k in range(n):
        turn = float(rng.choice([rng.normal(0, 1), 0.0, -0.0, math.nan]))
        contact = bool(rng.integers(2))
        opening = float(rng.uniform(0.01, 0.3)) if rng.integers(3) else None
        k_c = float(rng.uniform(0.5, 3))
        out.append(SeamState(k + 1, turn, 1.0 / (k + 1), contact, k_c, 0.3 * k_c, opening))
    return tuple(out)


def test_the_springs_written_out_are_seam_springs_bits():
    rng = np.random.default_rng(24)
    laws = set()
    for _ in range(300):
        seams = _seams(rng, int(rng.integers(1, 6)))
        length = float(rng.uniform(0.05, 2.0))
        old, infos, _ = seam_springs(seams, length)
        new = seam_spring_arrays(seams, length)
        for name in ("rest", "k_contact", "k_free", "opening", "sign"):
            assert getattr(new, name).tobytes() == getattr(old, name).tobytes()
        names = ("rest", "k_contact", "k_free", "opening", "sign")
        assert [repr(x) for x in new.floats] == [repr(getattr(old, n).tolist()) for n in names]
        assert all(type(x) is float for row in new.floats for x in row)
        laws |= {info.model for info in infos}
    assert laws == {"linear", "contact", "contact-k-eff"}


def test_the_turned_seams_are_replace_of_each():
    rng = np.random.default_rng(5)
    for _ in range(50):
        seams = _seams(rng, 4)
        turns, curvatures = rng.normal(size=4).tolist(), rng.normal(size=4).tolist()
        expected = tuple(
            dataclasses.replace(s, turn=t, curvature=c)
            for s, t, c in zip(seams, turns, curvatures, strict=True)
        )
        got = _turned(seams, turns, curvatures)
        assert [repr(s) for s in got] == [repr(s) for s in expected]  # NaN: repr, not ==
        assert all(type(s) is SeamState for s in got)
        assert _replaced(seams[0], turn=0.5) == dataclasses.replace(seams[0], turn=0.5)


def test_the_mean_of_a_list_is_the_mean_of_its_array():
    rng = np.random.default_rng(7)
    for n in range(1, 12):
        values = rng.uniform(0.001, 0.1, n)
        assert self_contact._mean_floats(values.tolist()) == self_contact._mean(values)
        assert self_contact._mean(values) == float(np.mean(values))


def _held_before(turns, forces, fixed, nus, limits) -> bool:
    """``_held`` as it was (main e429115), the reference."""
    for x in forces:
        if x < 0.0:
            return False
    for x in nus:
        if x < 0.0:
            return False
    k = 0
    for t, limit in zip(turns, limits, strict=True):
        if limit == limit and limit != 0.0 and k not in fixed:
            if -math.copysign(1.0, limit) * (t - limit) < -1e-10:
                return False
        k += 1
    return True


def test_held_refuses_what_it_refused():
    """``_held``: a negative force or held moment, or a free seam past its limit by more
    than 1e-10 rad, fails; NaN forces and limits, held seams and zero limits pass (as
    before, on random cases of each)."""
    held = self_contact._held
    assert held([0.1, 0.2], [1.0], [], [], [math.nan, math.nan])
    assert not held([0.1, 0.2], [-1e-300], [], [], [math.nan, math.nan])
    assert not held([0.1, 0.2], [1.0], [0], [-1.0], [0.1, math.nan])
    assert held([0.1, 0.2], [math.nan], [0], [math.nan], [0.1, math.nan])
    assert not held([0.2, 0.2], [1.0], [], [], [0.15, math.nan])  # past +0.15: above it
    assert held([0.2, 0.2], [1.0], [0], [1.0], [0.15, math.nan])  # held: no test
    assert held([0.15 + 1e-11, 0.2], [1.0], [], [], [0.15, 0.0])
    assert not held([0.3, -0.7], [1.0], [], [], [math.nan, -0.6])  # past -0.6: below it
    rng = np.random.default_rng(11)
    verdicts = set()
    for _ in range(2000):
        n, nf = int(rng.integers(1, 5)), int(rng.integers(0, 3))
        turns = rng.normal(0, 1, n).tolist()
        limits = [float(rng.choice([rng.normal(0, 1), math.nan, 0.0])) for _ in range(n)]
        fixed = sorted(set(rng.integers(0, n, int(rng.integers(0, n + 1))).tolist()))
        forces = rng.normal(0.5, 1, nf).tolist()
        nus = rng.normal(0.5, 1, len(fixed)).tolist()
        verdict = held(turns, forces, fixed, nus, limits)
        assert verdict == _held_before(turns, forces, fixed, nus, limits)
        verdicts.add(verdict)
    assert verdicts == {True, False}


def test_pairs_apart_decides_as_the_pair_gaps_do():
    """``capsules.pairs_apart`` against ``pair_gap_floats``' gaps: the same verdict
    (every gap >= floor, NaN failing; None where the gaps ask numpy), on random chains
    of 1-6 tubes, some with a chord of length 0 or NaN seams."""
    from tubenet_cli.mechanics.capsules import pair_gap_floats, pairs_apart

    rng = np.random.default_rng(13)
    verdicts = set()
    for _ in range(3000):
        n = int(rng.integers(1, 7))
        xs = np.cumsum(rng.normal(0, 1, n + 1)).tolist()
        ys = np.cumsum(rng.normal(0, 1, n + 1)).tolist()
        if rng.integers(6) == 0:  # a chord of length 0
            k = int(rng.integers(n))
            xs[k + 1], ys[k + 1] = xs[k], ys[k]
        if rng.integers(10) == 0:
            ys[int(rng.integers(n + 1))] = math.nan
        radii = rng.uniform(0.0, 0.6, n).tolist()
        floor = float(rng.choice([0.0, -1e-7, 0.1]))
        gaps = pair_gap_floats(list(zip(xs, ys, strict=True)), radii)
        verdict = pairs_apart(xs, ys, radii, floor)
        if gaps is None:  # a chord of length 0: None, or False at a pair before it
            assert verdict is None or verdict is False
        else:
            assert verdict is all(g >= floor for g in gaps)
        verdicts.add(verdict)
    assert verdicts == {True, False, None}


def test_the_balance_on_floats_is_numpys():
    """``roll_up._balance``: the largest |seam_balance| (NaN where numpy's max is NaN)."""
    from tubenet_cli.mechanics.roll_up import _balance
    from tubenet_cli.mechanics.self_contact_check import seam_balance
    from tubenet_cli.network.rolled import TubeContact

    rng = np.random.default_rng(17)
    for _ in range(200):
        vertices = np.cumsum(rng.normal(0, 1, (5, 2)), axis=0)
        moments = rng.normal(0, 1, 3).tolist()
        if rng.integers(8) == 0:
            moments[int(rng.integers(3))] = math.nan
        p = vertices[0]
        q = 0.5 * (vertices[2] + vertices[3])
        contacts = [TubeContact(0, 2, float(rng.uniform(0, 2)), p, q, 0.0, 0)]
        expected = float(np.max(np.abs(seam_balance(vertices, moments, contacts))))
        got = _balance(vertices, moments, contacts)
        assert repr(got) == repr(expected)

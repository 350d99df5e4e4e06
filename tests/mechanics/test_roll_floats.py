"""The rolled chain's active-set Newton on Python floats (``kkt_newton._solve_small``).

For chains of a few tubes the residuals are evaluated on floats with numpy's operations
in numpy's order: every residual and gap derivative must be the bits of the batched
``kkt_residuals``, and every solve the bits of the batched Newton (``_solve_batched``),
on random chains (piecewise springs past their kink, several contacts, held seams) and
on the 4-tube sweep's own solves; the solution is then checked independently (free-body
balance, gaps) in ``test_roll_up_fast_path``.
"""

from __future__ import annotations

import numpy as np
import pytest

from tubenet_cli.mechanics import kkt_newton
from tubenet_cli.mechanics.capsules import witness_rows
from tubenet_cli.mechanics.self_contact import vertices_of
from tubenet_cli.mechanics.springs import SeamSprings


def _random_chain(rng, n: int):
    chords = rng.uniform(0.5, 1.5, n)
    radii = rng.uniform(0.05, 0.2, n)
    rest = rng.uniform(-1.2, 1.2, n - 1)
    k_c = rng.uniform(0.5, 3.0, n - 1)
    sign = rng.choice([-1.0, 0.0, 1.0], n - 1)
    opening = np.where(sign != 0, rng.uniform(0.01, 0.3, n - 1), np.inf)
    springs = SeamSprings(rest, k_c, rng.uniform(0.1, 0.5, n - 1) * k_c, opening, sign)
    every = witness_rows(radii)
    rows = every[np.sort(rng.choice(len(every), rng.integers(0, 4), replace=False))]
    fixed = np.sort(rng.choice(n - 1, rng.integers(0, n - 1), replace=False))
    limits = np.full(n - 1, np.nan)
    limits[fixed] = rng.choice([-1.0, 1.0], fixed.size) * rng.uniform(0.3, 2.0, fixed.size)
    return chords, springs, radii, rows, fixed, limits


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_the_float_residuals_are_the_bits_of_the_batched_ones(n):
    rng = np.random.default_rng(n)
    past = 0
    for _ in range(300):
        chords, springs, radii, rows, fixed, limits = _random_chain(rng, n)
        nt, nf = n - 1, len(rows)
        z = np.concatenate(
            [
                springs.rest + rng.normal(0, 0.3, nt),
                rng.uniform(0, 2, nf),
                rng.uniform(0, 2, fixed.size),
            ]
        )
        batched, jac = kkt_newton.kkt_residuals(
            chords, springs, radii, rows, z[None], fixed, limits
        )
        chain = kkt_newton.FloatChain.of(chords, springs, radii, rows, fixed, limits)
        floats, rows_j, (xs, ys) = kkt_newton._small_residual(chain, z.tolist(), nt, True)
        assert np.array(floats).tobytes() == batched[0].tobytes()
        assert np.array(rows_j, dtype=float).reshape(nf, nt).tobytes() == jac[0].tobytes()
        vertices = vertices_of(chords, z[:nt])
        assert np.column_stack([xs, ys]).tobytes() == vertices.tobytes()
        past += bool(springs.opened(z[:nt]).any())
    assert past > 30  # the springs' second branch is exercised


def _solve_both(chords, springs, radii, rows, turns, forces, fixed, nus, limits):
    chain = kkt_newton.FloatChain.of(chords, springs, radii, rows, fixed, limits)
    small = kkt_newton._solve_small(chords, springs, rows, turns, forces, fixed, nus, limits, chain)
    if small is not None:
        xs, ys = small[3]
        assert np.column_stack([xs, ys]).tobytes() == vertices_of(chords, small[0]).tobytes()
        small = small[:3]
    batched = kkt_newton._solve_batched(
        chords, springs, radii, rows, turns, forces, fixed, nus, limits
    )
    return small, batched


def test_the_float_newton_is_the_bits_of_the_batched_one_on_random_active_sets():
    rng = np.random.default_rng(7)
    converged = 0
    for _ in range(150):
        n = int(rng.integers(4, 7))
        chords, springs, radii, rows, fixed, limits = _random_chain(rng, n)
        turns = springs.rest + rng.normal(0, 0.05, n - 1)
        forces, nus = rng.uniform(0, 0.1, len(rows)), rng.uniform(0, 0.1, fixed.size)
        small, batched = _solve_both(
            chords, springs, radii, rows, turns, forces, fixed, nus, limits
        )
        assert (small is None) == (batched is None)
        if small is not None:
            converged += 1
            for a, b in zip(small, batched, strict=True):
                assert a.tobytes() == b.tobytes()
    assert converged > 20


def test_the_float_energy_is_the_bits_of_the_springs_energy():
    from tubenet_cli.mechanics.self_contact import _energy

    rng = np.random.default_rng(5)
    past = 0
    for _ in range(2000):
        n = int(rng.integers(3, 11))
        chords, springs, radii, rows, fixed, limits = _random_chain(rng, n)
        turns = springs.rest + rng.normal(0, 0.2, n - 1)
        assert _energy(springs, turns).hex() == springs.energy(turns).hex()
        past += bool(springs.opened(turns).any())
    assert past > 100


def test_the_float_witness_gaps_are_the_bits_of_witness_gaps():
    from tubenet_cli.mechanics.capsules import witness_floats, witness_gaps, witness_row_tuples

    rng = np.random.default_rng(3)
    for _ in range(400):
        n = int(rng.integers(3, 9))
        radii = rng.uniform(0.05, 0.3, n)
        if rng.random() < 0.2:
            radii[: n // 2] = 0.1  # ties: the rows' owners
        vertices = vertices_of(rng.uniform(0.5, 1.5, n), rng.uniform(-1.5, 1.5, n - 1))
        rows = witness_rows(radii)
        assert witness_row_tuples(radii) == tuple(map(tuple, rows.tolist()))
        gaps, _, nearest = witness_gaps(vertices, radii, rows)
        floats = np.array(witness_floats(vertices.tolist(), radii.tolist(), rows.tolist()))
        assert floats[:, 0].tobytes() == gaps.tobytes()
        assert floats[:, 1:].tobytes() == np.ascontiguousarray(nearest).tobytes()


def _accepted_numpy(vertices, radii, turns, forces, fixed, nus, limits, a_ref) -> bool:
    """``self_contact._continued``'s checks as they were written on numpy (main 6d9acc4)."""
    from tubenet_cli.mechanics.self_contact import ACTIVE_GAP, _all_gaps

    gaps = _all_gaps(vertices, radii)
    past = -np.sign(limits) * (turns - limits)
    past[fixed] = 0.0
    return not (
        (forces.size and forces.min() < 0.0)
        or (nus.size and nus.min() < 0.0)
        or gaps.min(initial=np.inf) < -ACTIVE_GAP * a_ref
        or np.nanmin(past, initial=0.0) < -1e-10
    )


def test_the_float_acceptance_checks_decide_as_the_numpy_ones():
    from tubenet_cli.mechanics.capsules import witness_row_tuples
    from tubenet_cli.mechanics.self_contact import _accepted

    rng = np.random.default_rng(11)
    verdicts = set()
    for _ in range(2000):
        n = int(rng.integers(3, 7))
        chords, radii = rng.uniform(0.5, 1.5, n), rng.uniform(0.02, 0.25, n)
        turns = rng.uniform(-1.6, 1.6, n - 1)
        fixed = np.sort(rng.choice(n - 1, rng.integers(0, n - 1), replace=False))
        limits = np.where(rng.random(n - 1) < 0.3, np.nan, turns + rng.normal(0, 1e-9, n - 1))
        limits[rng.random(n - 1) < 0.1] = 0.0
        forces = rng.normal(1.0, 0.6, int(rng.integers(0, 3)))
        nus = rng.normal(1.0, 0.6, fixed.size)
        vertices = vertices_of(chords, turns)
        a_ref = float(np.mean(chords))
        lists = [x.tolist() for x in (turns, forces, fixed, nus, limits)]
        verdict = _accepted(
            vertices.tolist(), radii.tolist(), witness_row_tuples(radii), *lists, a_ref
        )
        args = (radii, turns, forces, fixed, nus, limits, a_ref)
        assert verdict == _accepted_numpy(vertices, *args)
        verdicts.add(verdict)
    assert verdicts == {True, False}


def _random_contacts(rng, n: int):
    """Contacts of a random chain: each at a seam m of its owner, on a chord j >= 2 away."""
    from tubenet_cli.network.rolled import TubeContact

    out = []
    for _ in range(int(rng.integers(1, 4))):
        m = int(rng.integers(0, n + 1))
        owners = [o for o in (m - 1, m) if 0 <= o < n]
        o = owners[int(rng.integers(0, len(owners)))]
        others = [j for j in range(n) if abs(j - o) >= 2 and j not in (m - 1, m)]
        if not others:
            continue
        j = others[int(rng.integers(0, len(others)))]
        a, b = min(o, j), max(o, j)
        out.append(TubeContact(a, b, float(rng.uniform(0, 3)), np.zeros(2), np.zeros(2), 0.0, m))
    return out


def test_the_float_seam_balance_is_the_bits_of_shapelys():
    """``seam_balance_floats`` (GEOS's projection on floats) against ``seam_balance``
    (shapely's), including seams whose nearest point is a chord's end or beyond it."""
    from tubenet_cli.mechanics.self_contact_check import seam_balance, seam_balance_floats

    rng = np.random.default_rng(13)
    ends = 0
    for _ in range(1500):
        n = int(rng.integers(4, 9))
        vertices = vertices_of(rng.uniform(0.5, 1.5, n), rng.uniform(-2.0, 2.0, n - 1))
        if rng.random() < 0.3:
            vertices = vertices * 10.0 ** rng.integers(-3, 1)  # metres, as the tubes are
        contacts = _random_contacts(rng, n)
        moments = rng.normal(0, 1, n - 1)
        floats = seam_balance_floats(vertices.tolist(), moments.tolist(), contacts)
        assert np.array(floats).tobytes() == seam_balance(vertices, moments, contacts).tobytes()
        for c in contacts:
            owner = c.tube_a if c.seam in (c.tube_a, c.tube_a + 1) else c.tube_b
            other = c.tube_b if owner == c.tube_a else c.tube_a
            d = vertices[other + 1] - vertices[other]
            s = (vertices[c.seam] - vertices[other]) @ d / (d @ d)
            ends += not 0.0 < s < 1.0
    assert ends > 100


def test_the_rolled_states_balance_is_the_bits_of_shapelys(monkeypatch):
    """The 4-tube sweep's rolled states: ``_rolled``'s residual (floats) against the one of
    ``seam_balance`` recomputed from the returned state (shapely)."""
    from tests.mechanics.test_roll_up_fast_path import four_tube_grab_release
    from tubenet_cli.mechanics import roll_up as module
    from tubenet_cli.mechanics.chain_model import seam_springs
    from tubenet_cli.mechanics.self_contact_check import seam_balance

    design, prediction = four_tube_grab_release(np.geomspace(60e3, 61.5e3, 12))
    rolled = module.roll_up(prediction, design, first=False)
    length = design.network.length
    for before, state in zip(prediction.states, rolled.states, strict=True):
        sc = state.self_contact
        assert sc.rolled and sc.contacts
        springs = seam_springs(before.seams, length)[0]
        moments = springs.moment(np.asarray(state.chain.turns)) / length
        out = seam_balance(
            state.chain.vertices, moments - np.asarray(sc.seam_reactions), sc.contacts
        )
        assert float(np.max(np.abs(out))).hex() == sc.balance_residual.hex()
        assert sc.balance_residual < 1e-9  # N*m per m


def test_the_float_mean_and_pair_check_are_numpys():
    from tubenet_cli.mechanics.capsules import pair_gap_values
    from tubenet_cli.mechanics.self_contact import _apart, _mean

    rng = np.random.default_rng(17)
    verdicts = set()
    for _ in range(3000):
        n = int(rng.integers(1, 10))
        chords = rng.uniform(0.5, 1.5, n) * 10.0 ** rng.integers(-3, 1)
        assert _mean(chords).hex() == float(np.mean(chords)).hex()
        if n < 3:
            continue
        vertices, radii = vertices_of(chords, rng.uniform(-2, 2, n - 1)), rng.uniform(0, 0.3, n)
        floor = float(rng.normal(0, 0.05))
        verdict = _apart(vertices, radii, floor)
        assert verdict == bool(pair_gap_values(vertices, radii).min() >= floor)
        verdicts.add(verdict)
    assert verdicts == {True, False}


def test_the_lean_springs_and_replace_are_the_old_ones():
    """``seam_spring_arrays`` against ``seam_springs``' springs, ``_replaced`` against
    ``dataclasses.replace``, on the states of a sweep through neighbour contact."""
    import dataclasses

    from tests.mechanics.test_roll_up_fast_path import four_tube_grab_release
    from tubenet_cli.mechanics.chain_model import seam_spring_arrays, seam_springs
    from tubenet_cli.mechanics.roll_up import _replaced

    design, prediction = four_tube_grab_release(np.geomspace(20e3, 400e3, 12))
    models = set()
    for state in prediction.states:
        old, infos, _ = seam_springs(state.seams, design.network.length)
        new = seam_spring_arrays(state.seams, design.network.length)
        for name in ("rest", "k_contact", "k_free", "opening", "sign"):
            assert getattr(new, name).tobytes() == getattr(old, name).tobytes()
        models |= {info.model for info in infos}
        seam = state.seams[1]
        assert _replaced(seam, turn=0.5, curvature=2.0) == dataclasses.replace(
            seam, turn=0.5, curvature=2.0
        )
        assert _replaced(state, warnings=()) == dataclasses.replace(state, warnings=())
    assert {"linear", "contact"} <= models


def _fields(rolled) -> list[bytes]:
    """Every field of a RolledChain as bytes (arrays and the tuples of arrays too)."""
    out = []
    for value in (rolled.turns, rolled.vertices, rolled.forces, rolled.reactions, rolled.rest):
        out.append(np.asarray(value).tobytes() + str(np.asarray(value).shape).encode())
    for group in (rolled.kkt, rolled.prior):
        out += [np.asarray(x).tobytes() for x in group or ()]
    out += [repr(rolled.witnesses).encode(), rolled.energy.hex().encode(), rolled.inside.encode()]
    return out


def test_the_float_fast_path_is_the_bits_of_the_numpy_one(monkeypatch):
    """``_continued`` of the 4-tube sweep (and of a 6-tube chain with several contacts) on
    floats against the numpy path (every field of the RolledChain, to the bit)."""
    from tests.mechanics.test_roll_up_fast_path import four_tube_grab_release
    from tubenet_cli.mechanics import self_contact
    from tubenet_cli.mechanics.roll_up import roll_up

    design, prediction = four_tube_grab_release(np.geomspace(60e3, 61.5e3, 16))
    calls = []
    continued = self_contact._continued

    def both(*args):
        out = continued(*args)
        with monkeypatch.context() as numpy_path:
            numpy_path.setattr(self_contact, "SMALL_TUBES", 0)
            numpy_path.setattr(kkt_newton, "SMALL_TUBES", 0)
            reference = continued(*args)
        assert (out is None) == (reference is None)
        if out is not None:
            assert _fields(out) == _fields(reference)
            calls.append(out)
        return out

    monkeypatch.setattr(self_contact, "_continued", both)
    roll_up(prediction, design, first=False)
    assert len(calls) >= 12 and any(c.prior is not None for c in calls)
    n = 6
    chords, springs, radii = (
        np.ones(n),
        SeamSprings.linear(np.full(n - 1, -1.3), 1.0),
        np.full(n, 0.2),
    )
    previous = self_contact.solve_rolled(chords, springs, radii)
    assert previous is not None and len(previous.witnesses) >= 2
    limits = np.full(n - 1, np.nan)
    for turn in (-1.3002, -1.3004, -1.3006):
        moved = SeamSprings.linear(np.full(n - 1, turn), 1.0)
        previous = both(chords, moved, radii, limits, previous, float(np.mean(chords)))
        assert previous is not None


def test_the_float_path_states_pass_the_independent_checks(monkeypatch):
    """The 4-tube sweep's rolled states (the float fast path), checked from the returned
    state alone with shapely: each seam's spring moment against the moments of the contact
    forces and held seams' reactions beyond it (``seam_balance``), the capsule gaps
    (>= 0, to round-off), forces > 0 only where the gap is closed."""
    from tests.mechanics.test_roll_up_fast_path import four_tube_grab_release
    from tubenet_cli.mechanics import self_contact
    from tubenet_cli.mechanics.chain_model import seam_springs
    from tubenet_cli.mechanics.roll_up import roll_up
    from tubenet_cli.mechanics.self_contact_check import (
        capsule_gaps,
        complementarity,
        seam_balance,
    )

    design, prediction = four_tube_grab_release(np.geomspace(60e3, 62e3, 20))
    fast = {"n": 0}
    continued = self_contact._continued

    def counting(*args):
        out = continued(*args)
        fast["n"] += out is not None
        return out

    monkeypatch.setattr(self_contact, "_continued", counting)
    rolled = roll_up(prediction, design, first=False)
    assert fast["n"] >= 15
    length = design.network.length
    for before, state in zip(prediction.states, rolled.states, strict=True):
        sc = state.self_contact
        vertices = state.chain.vertices
        springs = seam_springs(before.seams, length)[0]
        moments = springs.moment(np.asarray(state.chain.turns)) / length
        assert np.max(np.abs(moments)) > 1e-3  # N*m per m: the springs carry moments
        balance = seam_balance(vertices, moments - np.asarray(sc.seam_reactions), sc.contacts)
        assert np.max(np.abs(balance)) < 1e-9 * np.max(np.abs(moments))
        assert min(capsule_gaps(vertices, sc.radii).values()) > -1e-12
        assert sc.contacts and all(c.force > 0 for c in sc.contacts)
        assert complementarity(vertices, sc.radii, sc.contacts) < 1e-12

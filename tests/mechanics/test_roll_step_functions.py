"""The roll-up's step functions made once per step, against the functions they replace.

``capsules.WitnessRows`` (gaps and gap Jacobian with the rows' indices, radii and masks
made once, the nearest points shared) against ``witness_gap_values`` / ``witness_gaps``;
``self_contact._StepFunctions`` (one SLSQP step's energy, moments, gaps, Jacobian, scaled)
against ``SeamSprings`` and the capsule functions; and whole roll-ups: ``solve_rolled``
with the step solved as before (scipy's ``minimize`` on the old formulas) and the
polish's Newton as written before, against the current module: every array the same
bits, on synthetic chains (linear and piecewise springs, held seams, both ends tried)
and on the paper's 12-tube network at 50 kPa.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import minimize

from tubenet_cli.design import load_design
from tubenet_cli.mechanics import self_contact
from tubenet_cli.mechanics.capsules import (
    WitnessRows,
    pair_gaps,
    witness_gap_values,
    witness_gaps,
    witnesses,
)
from tubenet_cli.mechanics.chain_model import seam_springs
from tubenet_cli.mechanics.neighbour_limits import closing_limits, state_sheets
from tubenet_cli.mechanics.roll_up import capsule_radii
from tubenet_cli.mechanics.self_contact import (
    _start,
    _StepFunctions,
    solve_rolled,
    vertices_batch,
    vertices_of,
)
from tubenet_cli.mechanics.springs import SeamSprings
from tubenet_cli.network.predict import predict_network

DESIGNS = Path(__file__).resolve().parents[2] / "designs"
N = 12


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def test_witness_rows_are_the_capsule_functions_to_the_bit():
    rng = np.random.default_rng(11)
    overlaps = 0
    for _ in range(20):
        chords = rng.uniform(0.5, 1.5, N)
        turns = rng.uniform(-1.2, -0.2, N - 1)
        radii = rng.uniform(0.05, 0.2, N)
        vertices = vertices_of(chords, turns)
        every = witnesses(radii)
        some = every[np.sort(rng.choice(len(every), size=7, replace=False))]
        for rows in (every, some, every[:0]):
            gaps, jac, q = witness_gaps(vertices, radii, rows)
            found = WitnessRows(rows, radii)
            near = found.nearest(vertices)
            assert _same(found.values(vertices), gaps)
            assert _same(found.values(vertices, near), gaps)
            assert _same(found.values(vertices), witness_gap_values(vertices, radii, rows))
            assert _same(found.jacobian(vertices), jac)
            assert _same(found.jacobian(vertices, near), jac)
            assert _same(near[1], q)
        gaps, jac, _ = witness_gaps(vertices, radii, every)
        overlaps += bool(gaps.min() < 0)
        assert np.any(jac > 0) and np.any(jac < 0)
    assert 0 < overlaps < 20  # chains that pass through themselves, and chains that do not


def _piecewise(rest: np.ndarray) -> SeamSprings:
    """Springs whose contact opens 0.02 rad past rest (uncurling), stiff then soft."""
    n = rest.size
    return SeamSprings(rest, np.full(n, 2.0), np.full(n, 0.5), np.full(n, 0.02), -np.sign(rest))


def test_step_functions_are_the_springs_and_gaps_scaled_to_the_bit():
    rng = np.random.default_rng(5)
    chords, radii = rng.uniform(0.8, 1.2, N), np.full(N, 0.12)
    rows = witnesses(radii)
    rest = rng.uniform(-0.9, -0.5, N - 1)
    opened = 0
    for springs in (SeamSprings.linear(rest, 1.5), _piecewise(rest)):
        step = _StepFunctions(chords, springs, radii, rows, 1.7, 0.9)
        for spread in (0.01, 0.2):
            for _ in range(8):
                t = rest + rng.uniform(-spread, spread, N - 1)
                opened += bool(springs.opened(t).any())
                vertices = vertices_of(chords, t)
                # in SLSQP's order: the values, then the derivatives at the same iterate
                assert (
                    np.float64(step.energy(t)).tobytes()
                    == np.float64(springs.energy(t) / 1.7).tobytes()
                )
                assert _same(step.gaps(t), witness_gap_values(vertices, radii, rows) / 0.9)
                assert _same(step.moment(t), springs.moment(t) / 1.7)
                assert _same(step.jacobian(t), witness_gaps(vertices, radii, rows)[1] / 0.9)
                u = t + 1e-3  # a new iterate asked for its derivatives first
                assert _same(step.moment(u), springs.moment(u) / 1.7)
                assert _same(
                    step.jacobian(u), witness_gaps(vertices_of(chords, u), radii, rows)[1] / 0.9
                )
    assert 0 < opened < 32  # both branches of the piecewise springs are exercised


def _old_witnesses(radii):  # the loop witnesses() replaced
    n = len(radii)
    rows = []
    for m in range(n + 1):
        for j in range(n):
            owners = [o for o in (m - 1, m) if 0 <= o < n and abs(o - j) >= 2]
            if owners:
                rows.append((m, j, max(owners, key=lambda o: (radii[o], -o))))
    return np.array(rows, dtype=int).reshape(-1, 3)


def test_witnesses_are_the_rows_of_the_loop_they_replace():
    rng = np.random.default_rng(2)
    for n in range(0, 15):
        for trial in range(6):  # ties between neighbours (the lower index wins) half the time
            radii = rng.choice([0.1, 0.2], n) if trial % 2 else rng.uniform(0.05, 0.2, n)
            assert _same(witnesses(radii), _old_witnesses(radii))


def _old_pair_gaps(vertices, radii):  # pair_gaps and its closest points as written before
    n = len(vertices) - 1
    pairs = np.array([(i, j) for i in range(n) for j in range(i + 2, n)], dtype=int).reshape(-1, 2)
    i, j = pairs[:, 0], pairs[:, 1]
    p1, q1, p2, q2 = vertices[i], vertices[i + 1], vertices[j], vertices[j + 1]
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a, e = np.sum(d1 * d1, 1), np.sum(d2 * d2, 1)
    b, c, f = np.sum(d1 * d2, 1), np.sum(d1 * r, 1), np.sum(d2 * r, 1)
    denom = a * e - b * b
    ok = denom > 1e-14 * a * e
    s = np.where(ok, np.clip((b * f - c * e) / np.where(ok, denom, 1.0), 0.0, 1.0), 0.0)
    t = (b * s + f) / e
    low, high = t < 0.0, t > 1.0
    s = np.where(low, np.clip(-c / a, 0.0, 1.0), np.where(high, np.clip((b - c) / a, 0.0, 1.0), s))
    t = np.clip(t, 0.0, 1.0)
    p_i, p_j = p1 + s[:, None] * d1, p2 + t[:, None] * d2
    return pairs, np.linalg.norm(p_j - p_i, axis=1) - radii[i] - radii[j], p_i, p_j


def test_batches_of_chains_get_the_bits_each_chain_gets_alone():
    rng = np.random.default_rng(4)
    chords, radii = rng.uniform(0.5, 1.5, N), rng.uniform(0.05, 0.2, N)
    turns = rng.uniform(-1.2, -0.2, (9, N - 1))
    turns[3] = 0.0  # a straight chain: parallel chords, the degenerate branch
    batch = vertices_batch(chords, turns)
    every = WitnessRows(witnesses(radii), radii)
    gaps, jac = every.values(batch), every.jacobian(batch)
    pairs, pair, p_i, p_j = pair_gaps(batch, radii)
    for k, row in enumerate(turns):
        vertices = vertices_of(chords, row)
        assert _same(batch[k], vertices)
        assert _same(gaps[k], every.values(vertices)) and _same(jac[k], every.jacobian(vertices))
        old = _old_pair_gaps(vertices, radii)
        alone = pair_gaps(vertices, radii)
        for a, b, c in zip(old, alone, (pairs, pair[k], p_i[k], p_j[k]), strict=True):
            assert _same(a, b) and _same(b, c)
    assert pair.min() < 0 < pair.max()  # overlapping and apart pairs both compared


def _old_start(chords, rest, radii, bias, a_ref):  # one scale at a time, as before
    ramp = np.linspace(-1.0, 1.0, rest.size) * bias
    for scale in np.linspace(1.0, 0.0, 101)[1:]:
        turns = scale * rest * (1.0 + ramp)
        if pair_gaps(vertices_of(chords, turns), radii)[1].min(initial=np.inf) > 1e-3 * a_ref:
            return turns
    return np.zeros_like(rest)


# rest turns whose start is the first scale (0.99), one in the first batch of 16 (0.94),
# in the third (0.64) and near the end (0.12)
@pytest.mark.parametrize(
    ("turn", "scale"), [(-0.3, 0.99), (-0.55, 0.94), (-0.8, 0.64), (-4.0, 0.12)]
)
def test_the_start_is_the_first_scale_apart_as_before(turn, scale):
    chords, radii = np.linspace(0.8, 1.2, N), np.full(N, 0.12)
    rest = np.full(N - 1, turn)
    for bias in (0.15, -0.15):
        found = _start(chords, rest, radii, bias, 1.0)
        assert _same(found, _old_start(chords, rest, radii, bias, 1.0))
        if bias > 0:
            assert found[0] == pytest.approx(scale * turn * (1.0 - bias))


@pytest.mark.parametrize("tubes", [4, 5, 6])  # up to SMALL_PAIRS pairs: one scale at a time
def test_a_few_tubes_start_at_the_first_scale_apart_as_before(tubes):
    chords, radii = np.linspace(0.8, 1.2, tubes), np.full(tubes, 0.3)
    for turn in (-0.3, -1.2, -2.0):
        rest = np.full(tubes - 1, turn)
        for bias in (0.15, -0.15):
            found = _start(chords, rest, radii, bias, 1.0)
            assert _same(found, _old_start(chords, rest, radii, bias, 1.0))


# -- the step and the polish as they were written before ------------------------------


def _old_solve_step(chords, springs, radii, start, k_ref, a_ref, rows, limits):
    def gaps(t):
        return witness_gap_values(vertices_of(chords, t), radii, rows) / a_ref

    def jac(t):
        return witness_gaps(vertices_of(chords, t), radii, rows)[1] / a_ref

    bounds = [(None, None) if np.isnan(x) else ((x, None) if x < 0 else (None, x)) for x in limits]
    result = minimize(
        lambda t: springs.energy(t) / k_ref,
        start,
        jac=lambda t: springs.moment(t) / k_ref,
        constraints=[{"type": "ineq", "fun": gaps, "jac": jac}],
        bounds=bounds,
        method="SLSQP",
        options={"ftol": 1e-14, "maxiter": 500},
    )
    return np.asarray(result.x, dtype=float)


def _old_kkt(chords, springs, radii, turns, active, forces, fixed, nus, limits):
    gaps, jac = self_contact._active_gaps(vertices_of(chords, turns), radii, active)
    sigma = -np.sign(limits[fixed])
    moment = springs.moment(turns) - jac.T @ forces
    moment[fixed] -= sigma * nus
    return np.concatenate([moment, gaps, sigma * (turns[fixed] - limits[fixed])])


def _old_newton(chords, springs, radii, turns, active, forces, fixed, nus, limits, a_ref):
    z = np.concatenate([turns, forces, nus])
    nt, nf, k_ref = turns.size, forces.size, float(np.max(np.abs(springs.k_contact)))

    def residual(z):
        return _old_kkt(
            chords, springs, radii, z[:nt], active, z[nt : nt + nf], fixed, z[nt + nf :], limits
        )

    for _ in range(30):
        f = residual(z)
        if np.max(np.abs(f[:nt])) < 1e-13 * k_ref and np.max(np.abs(f[nt:]), initial=0.0) < (
            1e-13 * a_ref
        ):
            return z[:nt], z[nt : nt + nf], z[nt + nf :]
        jac_f = np.zeros((f.size, z.size))
        for col in range(nt):
            h = 1e-7 * max(1.0, abs(z[col]))
            dz = z.copy()
            dz[col] += h
            jac_f[:, col] = (residual(dz) - f) / h
        jac_f[:nt, nt : nt + nf] = -self_contact._active_gaps(
            vertices_of(chords, z[:nt]), radii, active
        )[1].T
        jac_f[fixed, nt + nf + np.arange(fixed.size)] = np.sign(limits[fixed])
        z = z - np.linalg.lstsq(jac_f, f, rcond=None)[0]
    return None


def _paper_50kpa():
    design = load_design(DESIGNS / "paper-12-tubes.yaml")
    state = predict_network(design, [50e3]).states[0]
    sheets = state_sheets(design, state)
    chords = np.asarray([t.w_eff_used for t in state.tubes])
    springs = seam_springs(state.seams, design.network.length)[0]
    radii = capsule_radii(design, state, sheets)
    return chords, springs, radii, closing_limits(design, state, sheets)


def _chains():
    rest = np.full(N - 1, -0.8)
    graded = np.linspace(0.8, 1.2, N)  # not symmetric: both ends inside are solved
    yield "uniform", np.ones(N), SeamSprings.linear(rest, 1.0), np.full(N, 0.12), None
    yield "graded", graded, SeamSprings.linear(rest, 1.0), 0.15 * graded, None
    yield "piecewise", graded, _piecewise(rest), 0.15 * graded, None
    yield "held", np.ones(N), SeamSprings.linear(rest, 1.0), np.full(N, 0.12), np.full(N - 1, -0.85)
    yield "paper 50 kPa", *_paper_50kpa()


CHAINS = list(_chains())


@pytest.mark.parametrize("case", CHAINS, ids=[c[0] for c in CHAINS])
def test_a_roll_up_is_the_one_solved_as_before_to_the_bit(case, monkeypatch):
    _, chords, springs, radii, limits = case
    new = solve_rolled(chords, springs, radii, limits)
    monkeypatch.setattr(self_contact, "_solve_step", _old_solve_step)
    monkeypatch.setattr(self_contact, "_newton", _old_newton)
    old = solve_rolled(chords, springs, radii, limits)
    assert new is not None and old is not None and new.forces.size > 0
    for name in ("turns", "vertices", "forces", "reactions", "rest"):
        assert _same(getattr(new, name), getattr(old, name)), name
    assert new.witnesses == old.witnesses and new.inside == old.inside
    assert np.float64(new.energy).tobytes() == np.float64(old.energy).tobytes()
    for a, b in zip(new.kkt, old.kkt, strict=True):
        assert _same(a, b)

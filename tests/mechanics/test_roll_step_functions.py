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
    witness_gap_values,
    witness_gaps,
    witnesses,
)
from tubenet_cli.mechanics.chain_model import seam_springs
from tubenet_cli.mechanics.neighbour_limits import closing_limits, state_sheets
from tubenet_cli.mechanics.roll_up import capsule_radii
from tubenet_cli.mechanics.self_contact import _StepFunctions, solve_rolled, vertices_of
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

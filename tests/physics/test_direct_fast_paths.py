"""The direct curve's fast paths (issue 24, direct2) against the plain formulas they replace.

Each fast path must give the same numbers bit for bit: the shipped tables are built by the
same solver, and ``tubenet section --direct`` prints full precision. References here are
the straightforward formulas (fresh arrays, one point at a time), written out again.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tubenet_cli.physics.rods import collocation as col
from tubenet_cli.physics.rods import equations as eq
from tubenet_cli.physics.rods.assembly import free_system
from tubenet_cli.physics.rods.continuation import continue_to


def _graded_nodes_reference(length, layers, *, samples, refine):
    """The mesh rule of :func:`.collocation.graded_nodes` on fresh arrays."""
    d = np.linspace(0.0, length, samples)
    rho = np.full_like(d, 1.0 / col.H_BULK)
    for at_end, layer, grading in layers:
        dist = length - d if at_end else d
        rho = np.maximum(rho, grading.per / layer * np.exp(-dist / (grading.decay * layer)))
    rho *= refine
    count = np.concatenate([[0.0], np.cumsum(0.5 * (rho[1:] + rho[:-1]) * np.diff(d))])
    n_int = max(int(math.ceil(count[-1])), 8)
    return np.interp(np.linspace(0.0, count[-1], n_int + 1), count, d)


@pytest.mark.parametrize("refine", [0.5, 1.0, 8.0])
def test_graded_nodes_in_place_are_the_formula_bit_for_bit(refine):
    # free-mesh layers over the quarter-octave levels the solver uses, and contact-piece
    # layers (one at each end, another sample count) interleaved: the scratch memory kept
    # between calls must not carry anything from one call to the next
    for level_soft in range(0, 56, 5):
        for level_stiff in range(0, 36, 7):
            soft, stiff = 2.0 ** (-level_soft / 4), 2.0 ** (-level_stiff / 4)
            free = [(False, soft, col.SOFT_LAYER), (False, stiff, col.STIFF_LAYER)]
            piece = [(True, 0.7 * soft, col.SOFT_LAYER), (False, stiff, col.STIFF_LAYER)]
            for length, layers, samples in ((0.5, free, 20001), (0.23, piece, 4001)):
                got = col.graded_nodes(length, layers, samples=samples, refine=refine)
                want = _graded_nodes_reference(length, layers, samples=samples, refine=refine)
                assert got.shape == want.shape
                assert np.array_equal(got, want)
    # and the nodes are a mesh: increasing from 0 to the length
    nodes = col.graded_nodes(0.5, free, samples=20001, refine=refine)
    assert nodes[0] == 0.0 and nodes[-1] == pytest.approx(0.5, abs=1e-15)
    assert np.all(np.diff(nodes) > 0)


def _assemble_reference(y, p_star, ratio, torque, s):
    """The band assembly as first written (issue 12): fresh arrays, the plain residual."""
    from tubenet_cli.physics.rods import assembly
    from tubenet_cli.physics.rods.band_layout import BLOCK, layout

    lay = layout(s.size)
    h = np.diff(s)
    h6, h3, h12 = h / 6.0, h / 3.0, h * h / 12.0
    step = col.simpson_step(y, h / 8.0, h6, lambda z: eq.rhs(z, p_star, ratio))
    n = y.shape[1]
    res = np.empty(eq.N_STATE * n)
    res[lay.interval_rows] = step.residual
    res[lay.left_rows] = eq.bc_left(y[:, 0])
    res[lay.right_rows] = eq.bc_right(y[:, -1], ratio, torque)
    vals = eq.rod_jac_values(np.concatenate([y, step.y_mid], axis=1), ratio)
    pair_a, pair_b = assembly._PAIR_A, assembly._PAIR_B
    n_j, n_p = vals.shape[0], pair_a.size
    mix = np.empty((assembly._MIX.shape[1], 2, n - 1))
    mid_h3 = h3 * vals[:, :, n:]
    np.add(h6 * vals[:, :, : n - 1], mid_h3, out=mix[:n_j])
    np.add(h6 * vals[:, :, 1:n], mid_h3, out=mix[n_j : 2 * n_j])
    mid_pairs = h12 * vals[pair_a, :, n:]
    second = vals[pair_b, :, :n]
    np.multiply(mid_pairs, second[:, :, :-1], out=mix[2 * n_j : 2 * n_j + n_p])
    np.multiply(mid_pairs, second[:, :, 1:], out=mix[2 * n_j + n_p :])
    entries = assembly._MIX @ mix.reshape(mix.shape[0], -1)
    entries[assembly._DIAG] -= 1.0
    entries[assembly._DIAG + len(BLOCK)] += 1.0
    storage = assembly.band_template(n, float(ratio)).copy()
    storage.reshape(-1)[lay.interval_index.reshape(entries.shape)] = entries
    return res, storage.T


def test_free_system_assembles_the_plain_formulas_bit_for_bit():
    # converged states along a curve and the same states perturbed (Newton's iterates are
    # off the solution), with and without a point torque; the kept systems reused for
    # several states, pressures and meshes (their arrays are overwritten call to call)
    rng = np.random.default_rng(7)
    for ratio in (1.0, 2.0, 37.0, 1e4):
        for sol in continue_to([1e-3, 0.4, 30.0, 900.0, 1e4], ratio):
            for torque in (0.0, 0.3):
                # another mesh of as many nodes and another P* first: nothing may stay
                other = 0.5 * np.sqrt(2.0 * sol.s)
                other.setflags(write=False)  # as the meshes of make_mesh
                free_system(other, 2.0 * sol.p_star, ratio, torque).assemble(sol.y)
                system = free_system(sol.s, sol.p_star, ratio, torque)
                for scale in (0.0, 1e-6, 1e-2):
                    y = sol.y + scale * rng.standard_normal(sol.y.shape)
                    res, band = system.assemble(y)
                    res_ref, band_ref = _assemble_reference(y, sol.p_star, ratio, torque, sol.s)
                    assert np.array_equal(res, res_ref)
                    assert np.array_equal(band, band_ref)
                    # and the signs of zeros too (a -0.0 printed is not a 0.0)
                    assert np.array_equal(np.signbit(band), np.signbit(band_ref))


def test_residuals_of_a_curve_in_one_pass_are_each_points_own():
    # two ratios' solutions mixed (each column carries its own P* and r), meshes of
    # different sizes, and one result solved under a point torque
    sols = continue_to(np.geomspace(1e-3, 1e4, 23), 2.0) + continue_to([0.7, 3e3], 150.0)
    torqued = col.newton(sols[15].s, sols[15].y, sols[15].p_star, 2.0, torque=1e-3)
    results = [sol.newton for sol in sols] + [torqued]
    assert len({r.y.shape[1] for r in results}) > 3
    own = []
    for r in results:
        s, p_star, ratio, torque = r.at
        res_int, left, right, _, slopes = col._residual_parts(
            r.y, p_star, ratio, torque, (np.diff(s) / 8.0, np.diff(s) / 6.0)
        )
        worst = max(np.abs(res_int).max(), np.abs(left).max(), np.abs(right).max())
        own.append((float(worst), slopes))
        assert r._final is None  # nothing read yet
    col.fill_residuals(results)
    for r, (worst, slopes) in zip(results, own, strict=True):
        assert r.residual == worst
        assert np.array_equal(r.slopes, slopes)
        assert r.residual < 1e-7  # converged states (the torqued one too)
    # an independent check of one of them: the residual is that of the plain residual()
    s, p_star, ratio, _ = results[0].at
    plain, _ = col.residual(s, results[0].y, p_star, ratio)
    assert results[0].residual == np.abs(plain).max()


def test_sections_of_a_curve_without_the_margin_differ_only_there():
    from dataclasses import replace

    from tubenet_cli.physics.rods.section import from_solution, sections_of

    sols = continue_to(np.geomspace(0.01, 2e3, 9), 5.0)
    plain = [from_solution(sol, with_profile=False) for sol in sols]
    for sol in sols:
        sol.newton._final = None  # the batch computes them again
    fast = sections_of(sols, with_profile=False, margin=False)
    for a, b in zip(plain, fast, strict=True):
        assert math.isnan(b.contact_margin) and math.isfinite(a.contact_margin)
        assert replace(b, contact_margin=a.contact_margin) == a


def test_the_written_out_gauss_legendre_rule_is_numpys_and_a_rule():
    from tubenet_cli.physics.rods import linear

    nodes, weights = np.polynomial.legendre.leggauss(64)
    assert np.array_equal(linear._GL_X, nodes) and np.array_equal(linear._GL_W, weights)
    # independently: exact for polynomials up to degree 2 * 64 - 1 (int x^k over [-1, 1])
    for k in (0, 1, 2, 10, 63, 126, 127):
        exact = 0.0 if k % 2 else 2.0 / (k + 1)
        assert np.sum(linear._GL_W * linear._GL_X**k) == pytest.approx(exact, abs=1e-14)


def _layout_reference(n):
    """The band layout as first written (issue 12), every index computed for this n."""
    from tubenet_cli.physics.rods.band_layout import _ORDER, BLOCK, ROD

    n_unk = eq.N_STATE * n
    node = np.repeat(np.arange(n), eq.N_STATE)
    comp = np.tile(np.arange(eq.N_STATE), n)
    rod, local = comp // ROD, comp % ROD
    col_of = ROD * np.where(rod == 0, node, 2 * n - 1 - node) + np.argsort(_ORDER)[local]
    blk_r = np.array([r for r, _ in BLOCK])
    blk_c = np.array([c for _, c in BLOCK])
    i = np.arange(n - 1)[None, None, :]
    rho = np.arange(2)[None, :, None]
    e_r = np.concatenate([blk_r, blk_r])[:, None, None]
    e_c = np.concatenate([blk_c, blk_c])[:, None, None]
    e_node = np.repeat([0, 1], len(BLOCK))[:, None, None]
    old_r = eq.N_LEFT + eq.N_STATE * i + ROD * rho + e_r
    old_c = eq.N_STATE * (i + e_node) + ROD * rho + e_c
    pin_c = np.nonzero(eq.BC_LEFT_JAC)[1]
    jr, jc = np.nonzero(eq.bc_right_jac(1.0))
    bc_r = np.concatenate([np.arange(eq.N_LEFT), n_unk - eq.N_RIGHT + jr])
    bc_c = np.concatenate([pin_c, eq.N_STATE * (n - 1) + jc])
    all_r = np.concatenate([old_r.ravel(), bc_r])
    all_c = col_of[np.concatenate([np.broadcast_to(old_c, old_r.shape).ravel(), bc_c])]
    lo = np.full(n_unk, n_unk)
    hi = np.full(n_unk, -1)
    np.minimum.at(lo, all_r, all_c)
    np.maximum.at(hi, all_r, all_c)
    row_perm = np.lexsort((np.arange(n_unk), hi, lo + hi))
    new_row = np.empty(n_unk, dtype=int)
    new_row[row_perm] = np.arange(n_unk)
    nr = new_row[all_r]
    kl, ku = int(np.max(nr - all_c)), int(np.max(all_c - nr))
    flat = all_c * (2 * kl + ku + 1) + (kl + ku + nr - all_c)
    interval_rows = new_row[eq.N_LEFT : n_unk - eq.N_RIGHT].reshape(n - 1, eq.N_STATE).T
    dp_comp = np.nonzero(eq.rhs_dp())[0]
    return {
        "kl": kl, "ku": ku, "rows": 2 * kl + ku + 1, "row_perm": row_perm, "col_of": col_of,
        "state_cols": col_of.reshape(n, eq.N_STATE).T.ravel(),
        "interval_index": flat[: old_r.size].reshape(old_r.shape),
        "bc_index": flat[old_r.size :], "bc_right_nz": np.array([jr, jc]),
        "interval_rows": interval_rows, "left_rows": new_row[: eq.N_LEFT],
        "right_rows": new_row[n_unk - eq.N_RIGHT :], "dp_rows": interval_rows[dp_comp],
        "dp_values": eq.rhs_dp()[dp_comp],
    }  # fmt: skip


@pytest.mark.parametrize("n", [2, 3, 9, 31, 54, 84, 131])
def test_band_layout_is_the_one_first_written(n):
    from tubenet_cli.physics.rods.band_layout import layout

    lay = layout(n)
    for name, want in _layout_reference(n).items():
        got = getattr(lay, name)
        got = np.array(got) if isinstance(got, tuple) else got
        assert np.array_equal(got, want), name

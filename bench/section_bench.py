"""Cross-section solver benchmark: the paper's published method vs tubenet.

(a) baseline, following Supp. H: scipy solve_bvp without Jacobians, 100 nodes,
    the paper's polynomial initial guess at P* = 0.1, then 100 linear pressure
    steps from 0.1 to 1000, r = 2 (written from that description);
(b) tubenet: the direct solver (no table) on 200 log-spaced P* in [1e-3, 1e4], r = 2;
(c) the shipped table: per-query time and |dphi| against direct solves.
Accuracy is measured against a high-resolution tubenet solve (mesh refined 8x),
itself checked against solve_bvp at tol 1e-9 at a few points. Run: make bench.
"""

from __future__ import annotations

import platform
import time

import numpy as np
import scipy
from paper_script import RATIO, baseline, paper_system
from scipy.integrate import solve_bvp

from tubenet_cli.physics import cross_section, section_curve
from tubenet_cli.physics.rods.continuation import continue_to


def reference_phi(p_stars, ratio: float = RATIO) -> np.ndarray:
    return np.array([s.y[0, -1] for s in continue_to(p_stars, ratio, refine=8)])


def check_reference(points, ratio: float = RATIO) -> float:
    """Largest |phi_ref - phi_solve_bvp(tol 1e-9)| at ``points``."""
    worst = 0.0
    for p in points:
        sec = cross_section(p, ratio, direct=True)
        prof = sec.profile
        y = np.vstack([prof.theta_plus, prof.kappa_plus, prof.n_plus, prof.t_plus, prof.x_plus,
                       prof.y_plus, prof.theta_minus, prof.kappa_minus, prof.n_minus,
                       prof.t_minus, prof.x_minus, prof.y_minus])  # fmt: skip
        f, bc = paper_system(1.0 / ratio, {"p": p})
        sol = solve_bvp(f, bc, prof.s, y, tol=1e-9, max_nodes=100000)
        worst = max(worst, abs(sol.y[0, -1] - reference_phi([p], ratio)[0]))
    return worst


def timed(fn, repeat=3):
    best, out = np.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def main() -> None:
    cpu = next((ln.split(":", 1)[1].strip() for ln in open("/proc/cpuinfo")
                if ln.startswith("model name")), platform.processor())  # fmt: skip
    print(f"machine: {cpu}; python {platform.python_version()}, numpy {np.__version__}, "
          f"scipy {scipy.__version__}")  # fmt: skip
    t_base, (bp, bphi, bstatus) = timed(baseline, repeat=2)
    curve = np.geomspace(1e-3, 1e4, 200)
    t_ours, secs = timed(lambda: section_curve(curve, RATIO), repeat=3)
    phi_ours = np.array([s.phi for s in secs])
    err_base = np.abs(bphi - reference_phi(bp))
    err_ours = np.abs(phi_ours - reference_phi(curve))
    ref_check = check_reference([1.0, 100.0, 1000.0])
    print(
        f"(a) paper baseline, 100 points P* 0.1..1000: {t_base:.3f} s; "
        f"max |dphi| = {err_base.max():.2e} rad; steps with status != 0: {(bstatus != 0).sum()}"
    )
    print(
        f"(b) tubenet direct, 200 points P* 1e-3..1e4: {t_ours:.3f} s; "
        f"max |dphi| = {err_ours.max():.2e} rad; mean nodes {np.mean([s.nodes for s in secs]):.0f}"
        f", mean Newton iterations {np.mean([s.newton_iterations for s in secs]):.2f}"
    )
    print(f"    speed-up (baseline time / tubenet time): {t_base / t_ours:.1f}x (target >= 5x)")
    print(
        f"    reference (8x mesh) vs solve_bvp tol 1e-9 at P* = 1, 100, 1000: {ref_check:.1e} rad"
    )
    rng = np.random.default_rng(0)
    qp, qr = 10 ** rng.uniform(-3, 4, 300), 10 ** rng.uniform(0, 3, 300)
    cross_section(1.0, 2.0)  # load the table
    t = time.perf_counter()
    for p, r in zip(qp, qr, strict=True):
        cross_section(p, r)
    t_query = (time.perf_counter() - t) / qp.size
    worst = 0.0
    for r in (1.0, 2.0, 13.0, 170.0, 900.0):
        ps = np.sort(10 ** rng.uniform(-3, 4, 40))
        for p, d in zip(ps, section_curve(ps, r), strict=True):
            worst = max(worst, abs(cross_section(p, r).phi - d.phi))
    print(
        f"(c) table query: {t_query * 1e6:.1f} us per (P*, r) (target < 1 ms); "
        f"max |phi_table - phi_direct| over 200 off-grid points = {worst:.1e} rad (target 1e-5)"
    )


if __name__ == "__main__":
    main()

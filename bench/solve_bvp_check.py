"""Independent check of the shipped table against scipy's solve_bvp at high P* and large r.

The paper's own formulation (Supp. C boundary conditions, T+ + T- = 0 at the
junction) solved by ``scipy.integrate.solve_bvp`` at tol 1e-7, continued in
120 geometric steps from P* = 0.1, is compared with ``cross_section`` (table).
Too slow for the test suite (about a minute); run ``python bench/solve_bvp_check.py``.
"""

from __future__ import annotations

import time

import numpy as np
from scipy.integrate import solve_bvp

from tubenet_cli.physics import cross_section

CASES = [(10.0, 1000.0), (100.0, 1000.0), (800.0, 300.0)]


def paper_phi(ratio: float, p_max: float, steps: int = 120) -> tuple[float, int]:
    """φ at P* = p_max by continuation with the paper's formulation; (phi, nodes)."""
    rho = 1.0 / ratio
    s = np.linspace(0.0, 0.5, 200)
    p = 0.1
    y = np.zeros((12, s.size))
    y[0], y[6], y[1], y[7] = -p * s**3 / 6, p * s**3 / 6, -p * s**2 / 2, p * s**2 / 2
    y[3], y[9], y[4], y[10] = p * s, -p * s, s, s
    x = s
    for p in np.geomspace(0.1, p_max, steps):

        def rhs(_t, u, p=p):
            return np.vstack([
                u[1], -u[3], u[3] * u[1], p - u[2] * u[1], np.cos(u[0]), np.sin(u[0]),
                u[7], -u[9] / rho, u[9] * u[7], -p - u[8] * u[7], np.cos(u[6]), np.sin(u[6]),
            ])  # fmt: skip

        def bc(a, b):
            return np.array([
                a[0], a[4], a[5], a[3], a[6], a[9],
                b[0] - b[6], b[4] - b[10], b[5] - b[11], b[2] + b[8], b[3] + b[9],
                b[1] + rho * b[7],
            ])  # fmt: skip

        sol = solve_bvp(rhs, bc, x, y, tol=1e-7, max_nodes=200_000)
        if sol.status != 0:
            raise RuntimeError(f"solve_bvp failed at P* = {p:.4g}, r = {ratio}: {sol.message}")
        x, y = sol.x, sol.y
    return float(y[0, -1]), x.size


def main() -> None:
    for ratio, p_max in CASES:
        start = time.perf_counter()
        phi, nodes = paper_phi(ratio, p_max)
        took = time.perf_counter() - start
        table = cross_section(p_max, ratio).phi
        print(
            f"r = {ratio:g}, P* = {p_max:g}: solve_bvp phi = {phi:.9f} rad ({nodes} nodes, "
            f"{took:.1f} s); table phi = {table:.9f} rad; |diff| = {abs(phi - table):.2e}"
        )


if __name__ == "__main__":
    main()

"""Rod model with contact (identical neighbours): speed and accuracy of the direct solver.

For each (r, e_seam/W): (a) the onset solve (free continuation to the table's onset
estimate + Newton on F_c = 0), (b) one continuation through 12 log-spaced P* from
1.05 x onset to 1e4 (time per point), (c) the stiffness with contact and opening
torque at 3 of them (time per point), (d) max |dphi| of (b) against the same solver on
a mesh refined 4x. The independent checks (solve_bvp with interior boundaries, penalty
limit) are in tests/physics/test_contact_model.py. Times are CPU times of this process
(time.process_time), less sensitive to the shared machine. Then the contact table and
the opening table against direct solves at off-grid points. Run: make bench;
``--opening`` runs only the opening-table check.
"""

from __future__ import annotations

import math
import platform
import time

import numpy as np
import scipy

from tubenet_cli.physics.contact import curve as cs
from tubenet_cli.physics.contact import tabled

CASES = [(10.0, 0.0), (100.0, 0.0), (1000.0, 0.0), (10.0, 0.05), (100.0, 0.05), (1000.0, 0.25)]


def main() -> None:
    print(f"{platform.processor() or platform.machine()}, Python {platform.python_version()}, "
          f"numpy {np.__version__}, scipy {scipy.__version__}")  # fmt: skip
    worst = 0.0
    for ratio, seam in CASES:
        cs.onset_solution.cache_clear()
        t0 = time.process_time()
        start = cs.onset_solution(ratio, seam, 1.0)
        t_onset = time.process_time() - t0
        p_stars = np.geomspace(1.05 * start.p_star, 1e4, 12)
        t0 = time.process_time()
        curve = cs.contact_curve(p_stars, ratio, seam, opening=False)
        t_curve = (time.process_time() - t0) / p_stars.size
        t0 = time.process_time()
        cs.contact_curve(p_stars[::5], ratio, seam, opening=True)
        t_open = (time.process_time() - t0) / p_stars[::5].size
        fine = cs.contact_curve(p_stars, ratio, seam, opening=False, refine=4.0)
        err = max(abs(a.phi - b.phi) for a, b in zip(curve, fine, strict=True))
        worst = max(worst, err)
        kinds = "".join(c.kind[0] for c in curve)
        print(f"r = {ratio:6g}, e/W = {seam:4g}: onset P* = {start.p_star:9.4f} ({t_onset:.3f} s); "
              f"{t_curve * 1e3:6.1f} ms per point ({kinds}); with K_contact + opening "
              f"{t_open * 1e3:6.0f} ms per point; max |dphi| vs 4x mesh {err:.1e} rad")  # fmt: skip
    print(f"worst |dphi| against the 4x mesh: {worst:.1e} rad")
    pts = [(float(p), r, e) for r, e in CASES for p in np.geomspace(300.0, 9e3, 20)]
    tabled.branch(*pts[0])
    t0 = time.process_time()
    for _ in range(5):
        for p in pts:
            tabled.branch(*p)
    t_q = (time.process_time() - t0) / (5 * len(pts))
    print(f"contact table query: {t_q * 1e6:.1f} us CPU per (P*, r, e/W)")
    table_errors()


def _samples(rng, n: int, per: int, near: float):
    """Up to ``n`` random (r, e/W) in the tables' range that touch below P* = 1e4, each
    with ``per`` P* spread from the onset to 1e4 and one at ``near`` x the onset."""
    for _ in range(n):
        ratio = float(np.exp(rng.uniform(math.log(2.0), math.log(1000.0))))
        seam = float(rng.uniform(0.0, 0.25))
        onset = tabled.branch(1.0, ratio, seam)
        if onset is None:
            continue
        p_on = onset["onset_p_star"]
        p_stars = p_on * np.exp(rng.uniform(0.0, 1.0, per) ** 2 * math.log(0.999e4 / p_on))
        yield ratio, seam, np.append(p_stars, p_on * near)


def table_errors(n: int = 24) -> None:
    """Max |table - direct| over n seeded random off-grid (r, e/W), 5 P* each (onset to 1e4)."""

    rng = np.random.default_rng(2026)
    worst = {
        "phi": (0.0, None),
        "w_eff": (0.0, None),
        "h_eff": (0.0, None),
        "stiffness": (0.0, None),
    }
    count = 0
    for ratio, seam, p_stars in _samples(rng, n, 5, 1.01):
        table = cs.contact_curve(p_stars, ratio, seam, opening=False, table=True)
        direct = cs.contact_curve(p_stars, ratio, seam, opening=False)
        for t, d in zip(table, direct, strict=True):
            if t.source != "table" or not (t.in_contact and d.in_contact):
                continue
            count += 1
            for name in worst:
                a, b = getattr(t, name), getattr(d, name)
                err = abs(a / b - 1) if name == "stiffness" else abs(a - b)
                if err > worst[name][0]:
                    worst[name] = (err, (round(d.p_star, 1), round(ratio, 2), round(seam, 4)))
    print(f"contact table vs direct solves, {count} off-grid points (r 2-1000, e/W 0-0.25):")
    for name, (err, where) in worst.items():
        unit = "relative" if name == "stiffness" else ("rad" if name == "phi" else "W")
        print(f"  max |d{name}| = {err:.2e} {unit} at (P*, r, e/W) = {where}")


def opening_errors(n: int = 40) -> None:
    """Opening table vs direct solves at n seeded random (r, e/W) (off-grid), 4 P* each.

    Table: phi (contact table) - phi_open (opening table), as predict reads it. Direct:
    the contact branch and the opening branch solved (``contact_curve``, no table); and,
    at one P* per (r, e/W), the continuation in M* at that P* (``torque_to_opening``).
    """

    from tubenet_cli.physics.contact import path as cp

    rng = np.random.default_rng(1215)
    worst = {
        "angle": (0.0, None),
        "phi_open": (0.0, None),
        "torque": (0.0, None),
        "m_star_path": (0.0, None),
    }
    count = refused = 0
    for ratio, seam, p_stars in _samples(rng, n, 3, 1.02):
        try:
            direct = cs.contact_curve(p_stars, ratio, seam)
        except cs.SolverError:
            continue
        for p, d in zip(p_stars, direct, strict=True):
            row, cont = (
                tabled.opening(float(p), ratio, seam),
                tabled.branch(float(p), ratio, seam),
            )
            if cont is None or d.opening_angle is None:
                continue
            if row is None:
                refused += 1
                continue
            count += 1
            where = (round(float(p), 1), round(ratio, 2), round(seam, 4))
            errs = {
                "angle": abs(cont["phi"] - row["phi_open"] - d.opening_angle),
                "phi_open": abs(row["phi_open"] - (d.phi - d.opening_angle)),
                "torque": abs(row["opening_torque"] - d.opening_torque),
            }
            for name, err in errs.items():
                if err > worst[name][0]:
                    worst[name] = (err, where)
        d = direct[0]
        if d.opening_angle is not None:  # the M* continuation at one P*, from the contact state
            state = cs.contact_state(float(p_stars[0]), ratio, seam)
            assert state is not None
            opened = cp.torque_to_opening(state)
            err = abs(d.phi - opened.phi - d.opening_angle)
            if err > worst["m_star_path"][0]:
                worst["m_star_path"] = (err, (round(float(p_stars[0]), 1), round(ratio, 2)))
    print(f"opening table vs direct solves, {count} off-grid points (r 2-1000, e/W 0-0.25; "
          f"{refused} more inside the contact table refused by the error estimate):")  # fmt: skip
    print(f"  max |d opening angle| = {worst['angle'][0]:.2e} rad at (P*, r, e/W) = "
          f"{worst['angle'][1]}; of phi_open alone {worst['phi_open'][0]:.2e} rad at "
          f"{worst['phi_open'][1]}")  # fmt: skip
    print(f"  max |d M*_open| = {worst['torque'][0]:.2e} B+/W at {worst['torque'][1]}")
    print(f"  opening branch vs continuation in M*: max |d angle| = {worst['m_star_path'][0]:.2e} "
          f"rad at {worst['m_star_path'][1]}")  # fmt: skip


if __name__ == "__main__":
    import sys

    if "--opening" in sys.argv[1:]:
        opening_errors()
    else:
        main()
        opening_errors()

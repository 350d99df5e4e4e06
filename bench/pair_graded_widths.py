"""graded-widths.yaml: junction angles after contact, former per-tube approximation vs pair solution.

Run: .venv/bin/python bench/pair_graded_widths.py   (issue 20, item 4)

Measured (2026-12-24, shared 2-core machine): the design's own sweep (10-80 kPa)
stays below every first contact (seams 1, 2, 3, 5 touch from 3.22, 1.35, 0.70,
0.26 MPa; seam 4, opposite faces, never), so old and pair agree there
exactly. On the extended sweep max |dphi| (old - pair) = 0.0149, 0.0243,
0.0291, 0.0334 rad at seams 1, 2, 3, 5 (at 8 MPa), growing with pressure; the
pair puts the narrower tube's junction higher and the wider one's lower, K with
contact differs by up to 12 %. Time per pair solve: onset 0.1-0.3 s, then
0.24-0.28 s per continuation point (one Newton iteration 25 ms on ~680
nodes), opening angle 0.2-0.3 s per point.
"""

from __future__ import annotations

import time
from pathlib import Path

from tubenet_cli.design.loader import load_design_text
from tubenet_cli.network import contact_model as cm
from tubenet_cli.network.neighbour_contact import curl_sign, seam_contacts

design, _ = load_design_text(Path("designs/graded-widths.yaml").read_text())
tubes, seam = design.network.tubes, design.network.seam_width
# the design's sweep (10-80 kPa) stays below every seam's first contact (256 kPa and up),
# so the comparison is made on an extended sweep past first contact as well
pressures = tuple(sorted({*design.pressures, 3e5, 5e5, 1e6, 1.5e6, 2e6, 3e6, 4e6, 6e6, 8e6}))
contacts = seam_contacts(tubes, seam)
for c in contacts:
    lo, hi = tubes[c.seam - 1], tubes[c.seam]
    print(
        f"seam {c.seam}: {lo.width * 1e3:.0f}/{hi.width * 1e3:.0f} mm, r {lo.ratio:.4g}/{hi.ratio:.4g}, "
        f"curl {curl_sign(lo)}/{curl_sign(hi)}, method {c.method}, first contact "
        f"{'none' if c.pressure is None else f'{c.pressure:.0f} Pa'}"
    )
t0 = time.perf_counter()
new = cm.junction_contacts(tubes, seam, contacts, pressures, opening=False, direct=True)
t_new = time.perf_counter() - t0
real = cm._pair_joints
cm._pair_joints = lambda *a, **k: None  # the former approximation everywhere
t0 = time.perf_counter()
old = cm.junction_contacts(tubes, seam, contacts, pressures, opening=False, direct=True)
t_old = time.perf_counter() - t0
cm._pair_joints = real
worst: dict[int, float] = {}
for (k, i, p), j in sorted(new.items()):
    o = old[(k, i, p)]
    d = j.phi - o.phi
    worst[k] = max(worst.get(k, 0.0), abs(d))
    print(
        f"seam {k} tube {i} P {p / 1e3:5.1f} kPa  phi old {o.phi:.5f}  pair {j.phi:.5f}  "
        f"d {d:+.5f}  K old {o.k_star:.4g} pair {j.k_star:.4g}"
    )
for k, w in sorted(worst.items()):
    print(f"seam {k}: max |dphi| = {w:.4f} rad")
print(f"time: pair path {t_new:.1f} s, former approximation {t_old:.1f} s (all seams, cold caches)")

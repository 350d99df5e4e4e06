"""Opposite-face seams: which shipped designs touch, and old vs new where a pair does.

Run: .venv/bin/python bench/pair_opposite_faces.py   (issue 20, item 4, opposite faces)

Part 1: every shipped design, its seams whose tubes have their stiff faces on
opposite sheets, and their first contact (the network's pair search). Part 2:
a pair that does touch (tests/network/test_contact_pair_model.py: r = 1000,
15 mm, next to r = 2, 10.5 mm, same B+, no seam width): junction angles after
contact from the site solver and from the former per-tube approximation, and
the time per solve. Results: bench/RESULTS.md, "Issue 20, opposite faces".
"""

from __future__ import annotations

import time
from pathlib import Path

from tubenet_cli.design.layout import Sheet
from tubenet_cli.design.loader import load_design_text
from tubenet_cli.network import contact_model as cm
from tubenet_cli.network.neighbour_contact import curl_sign, seam_contacts

for path in sorted(Path("designs").glob("*.yaml")):
    try:
        design, _ = load_design_text(path.read_text())
        tubes, seam = design.network.tubes, design.network.seam_width
    except Exception as exc:  # radial designs have no strip network
        print(f"{path.name}: skipped ({type(exc).__name__})")
        continue
    opposite = [
        k for k in range(1, len(tubes)) if curl_sign(tubes[k - 1]) * curl_sign(tubes[k]) < 0
    ]
    if not opposite:
        continue
    t0 = time.perf_counter()
    contacts = {c.seam: c for c in seam_contacts(tubes, seam)}
    for k in opposite:
        c = contacts[k]
        hit = "none" if c.pressure is None else f"{c.pressure / 1e3:.0f} kPa"
        print(f"{path.name}: seam {k} opposite faces, first contact {hit} "
              f"(searched to {c.searched_up_to / 1e6:.2f} MPa)")  # fmt: skip
    print(f"  search {time.perf_counter() - t0:.1f} s")

# part 2: a pair that touches
from tests.factories import make_design, make_tubes  # noqa: E402

W = 15e-3
thin, thick = Sheet("thin", 1e-4, 50e-6), Sheet("thick", 0.05, 1e-3)
tubes = make_tubes([W], recto=thin, verso=thin, patch_faces=["verso"], patch_b=0.1) + make_tubes(
    [0.7 * W], recto=thick, verso=thick, patch_faces=["recto"], patch_b=0.1, start=1
)
design = make_design(tubes=tubes, seam_width=0.0)
tubes, seam = design.network.tubes, design.network.seam_width
(contact,) = seam_contacts(tubes, seam)
print(
    f"synthetic pair: first contact {contact.pressure / 1e6:.3f} MPa, P*_A {contact.p_star_below:.1f}"
)
pressures = tuple(contact.pressure * f for f in (1.2, 1.5, 2.0, 3.0, 5.0, 10.0))
t0 = time.perf_counter()
new = cm.junction_contacts(tubes, seam, (contact,), pressures, opening=False)
t_new = time.perf_counter() - t0
real = cm._pair_joints
cm._pair_joints = lambda *a, **k: None  # the former approximation
t0 = time.perf_counter()
old = cm.junction_contacts(tubes, seam, (contact,), pressures, opening=False)
t_old = time.perf_counter() - t0
cm._pair_joints = real
worst = {0: 0.0, 1: 0.0}
for (k, i, p), j in sorted(new.items(), key=lambda item: (item[0][1], item[0][2])):
    o = old[(k, i, p)]
    worst[i] = max(worst[i], abs(j.phi - o.phi))
    print(f"tube {i} P/P_c {p / contact.pressure:5.2f}  phi old {o.phi:.5f}  sites {j.phi:.5f}  "
          f"d {j.phi - o.phi:+.5f}  K old {o.k_star:.4g} sites {j.k_star:.4g} ({j.source})")  # fmt: skip
for i, w in worst.items():
    print(f"tube {i}: max |dphi| = {w:.4f} rad")
print(f"time: site solver {t_new:.2f} s for {len(pressures)} pressures (onset included), "
      f"former approximation {t_old:.2f} s")  # fmt: skip

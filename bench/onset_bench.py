"""Precision of the first-contact search between neighbours that differ (issue 9, part 3).

For two pairs of different widths (r = 10, 1 mm seam) prints the relative error of
the pair onset against the independent smooth-resampling reference of
``tests/network/test_pair_onset.py``, for the gap on the Hermite interpolants (the
search) and on the raw solver polylines (``subdivisions=1``, the method before);
and for identical neighbours the pair onset against ``contact_onset``.
Run from the repository root: ``.venv/bin/python bench/onset_bench.py``.
"""

from __future__ import annotations

import sys
from pathlib import Path
from unittest import mock

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from scipy.optimize import brentq  # noqa: E402

from tests.network.test_pair_onset import MM, _reference_gap, _tubes  # noqa: E402
from tubenet_cli import physics  # noqa: E402
from tubenet_cli.network.neighbour_contact import _pair  # noqa: E402
from tubenet_cli.physics import contact_onset  # noqa: E402


def _raw_gap(*args, **kwargs):
    return physics.contact.pair_contact_gap(*args, **{**kwargs, "subdivisions": 1})


def main() -> None:
    seam = 1.0 * MM
    for wa, wb in ((15, 20), (10, 12)):
        a, b = _tubes([wa * MM, wb * MM])
        pressure = _pair(a, b, seam, True)[0]
        ref = brentq(_reference_gap, 0.9 * pressure, 1.1 * pressure, args=(a, b, seam),
                     xtol=1e-6 * pressure)  # fmt: skip
        with mock.patch.object(physics, "pair_contact_gap", _raw_gap):
            raw = _pair(a, b, seam, True)[0]
        print(
            f"{wa}/{wb} mm: onset {pressure:.6g} Pa, reference {ref:.6g} Pa, "
            f"rel {pressure / ref - 1:+.2e}; raw polylines rel {raw / ref - 1:+.2e}"
        )
    (tube,) = _tubes([15 * MM])
    for seam_mm in (0.0, 1.0):
        stars = _pair(tube, tube, seam_mm * MM, True)[2]
        onset = contact_onset(tube.ratio, seam_mm / 15.0, direct=True)
        print(
            f"identical 15 mm, e = {seam_mm} mm: pair P* {stars[0]:.8g}, contact_onset "
            f"{onset.p_star:.8g}, rel {stars[0] / onset.p_star - 1:+.2e}"
        )


if __name__ == "__main__":
    main()

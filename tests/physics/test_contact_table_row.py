"""One row of the contact-table builder against the contact-free solver and direct solves.

The builder (``tools/build_tables.py``'s ``contact_row``, run offline by ``make contact-table``) on a
2 x 3 grid at one r: its onset column must be the free section at the onset
(phi continuous there, no force, no contact length; the onset itself where the
contact-free scan ``contact_onset`` puts it), and its branch nodes the direct
contact solution at P* = P*_on exp(u^2 ln(1e4 / P*_on)), field by field.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tools import build_tables
from tubenet_cli.physics import contact_onset, cross_section
from tubenet_cli.physics.contact.curve import contact_section
from tubenet_cli.physics.tables import contact_table


def test_a_table_row_is_the_direct_branch_at_its_nodes(monkeypatch):
    monkeypatch.setattr(build_tables, "_E_NODES", 2)
    monkeypatch.setattr(build_tables, "_U_NODES", 3)
    ratio = 50.0
    log_on, values = build_tables.contact_row(math.log(ratio))
    assert log_on.dtype == np.float64 and values.dtype == np.float64  # NaN where no contact
    assert values.shape == (len(contact_table.FIELDS), 2, 3)
    assert contact_table.FIELDS[-1] == "log_stiffness"
    for j, seam in enumerate([0.0, build_tables._E_MAX]):
        p_on = math.exp(log_on[j])
        assert p_on == pytest.approx(contact_onset(ratio, seam).p_star, rel=2e-3)
        free = cross_section(p_on, ratio, direct=True)
        phi, w_eff, h_eff, length, force, _ = values[:, j, 0]
        assert (phi, w_eff, h_eff) == pytest.approx((free.phi, free.w_eff, free.h_eff), abs=1e-6)
        assert (length, force) == (0.0, 0.0)
        above = contact_section(p_on * (1 + 1e-7), ratio, seam, opening=False)
        assert values[5, j, 0] == pytest.approx(math.log(above.stiffness), abs=1e-4)
        for k, u in ((1, 0.5), (2, 1.0)):
            p_star = p_on * math.exp(u * u * math.log(1e4 / p_on))
            c = contact_section(p_star, ratio, seam, opening=False)
            want = (
                c.phi,
                c.w_eff,
                c.h_eff,
                c.contact_length,
                c.contact_force,
                math.log(c.stiffness),
            )
            assert values[:, j, k] == pytest.approx(want, rel=1e-7, abs=1e-10)  # one path vs two
    # touching: a force everywhere past the onset, a segment at the top of the branch
    assert np.all(values[3, :, 1:] >= 0) and np.all(values[4, :, 1:] > 0)
    assert np.all(values[3, :, -1] > 0)

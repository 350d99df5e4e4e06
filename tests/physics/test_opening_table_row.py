"""One row of the opening-table builder, the builder's output and CLI, the table's grid.

References: ``tools/build_tables.py``'s ``opening_row`` (run offline by ``make opening-table``) on a 1 x 3
grid at one (r, e/W) against the continuation in M* at fixed P* from the contact
state (``contact_path.torque_to_opening``: a different path through different
systems) at P* = P*_on exp(u^2 ln(1e4 / P*_on)); its onset column against the
contact-free scan ``contact_onset`` (the discrete onset agrees to 2e-3) with
M*_open = 0 there; a row with no contact (r = 2: none up to P* = 1e4) all NaN; the
shipped table's own axes for ``grid``; and a stand-in row function for ``build``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tools import build_tables
from tubenet_cli.physics import contact_onset
from tubenet_cli.physics.contact import path as cp
from tubenet_cli.physics.contact.curve import contact_state
from tubenet_cli.physics.tables import contact_table, opening_table

RATIO, SEAM = 23.7, 0.061  # as tests/physics/test_contact_opening.py (the onset is cached)
U = np.array([0.0, 0.25, 0.5])


@pytest.fixture
def small_grid(monkeypatch):
    log_r, sqrt_seam, _ = build_tables.contact_grid()
    monkeypatch.setattr(build_tables, "opening_grid", lambda: (log_r, sqrt_seam, U))


def test_an_opening_row_is_the_torque_continuation_at_its_nodes(small_grid):
    log_on, values = build_tables.opening_row(math.log(RATIO), np.array([math.sqrt(SEAM)]))
    assert log_on.dtype == np.float64 and values.dtype == np.float64
    assert values.shape == (len(opening_table.OPENING_FIELDS), 1, U.size)
    p_on = math.exp(log_on[0])
    scan = contact_onset(RATIO, SEAM)
    assert scan is not None and p_on == pytest.approx(scan.p_star, rel=2e-3)
    torque, phi = values[:, 0, 0]
    assert torque == 0.0  # at the onset F_c = 0 already at M* = 0
    assert phi == pytest.approx(scan.phi, abs=2e-3)  # phi is continuous at the onset
    for k in (1, 2):
        p_star = p_on * math.exp(U[k] ** 2 * math.log(contact_table.P_TOP / p_on))
        state = contact_state(p_star, RATIO, SEAM)
        assert state is not None
        ref = cp.torque_to_opening(state)
        assert values[0, 0, k] == pytest.approx(ref.torque, rel=1e-7, abs=0.0)
        assert values[1, 0, k] == pytest.approx(ref.phi, abs=1e-8)
        assert values[0, 0, k] < 0 and values[1, 0, k] < state.phi  # opening: phi smaller


def test_an_opening_row_without_contact_is_nan(small_grid):
    log_on, values = build_tables.opening_row(math.log(2.0), np.array([0.0]))
    assert np.all(np.isnan(log_on)) and np.all(np.isnan(values))
    assert values.shape == (2, 1, U.size)


def test_the_opening_grid_is_the_shipped_tables():
    data = opening_table._data()
    assert data is not None
    for name, axis in zip(("log_r", "sqrt_seam", "u"), build_tables.opening_grid(), strict=True):
        assert np.array_equal(data[name], axis)
    # the contact table's axes, with twice as many sqrt(e/W) nodes
    opening_seams, contact_seams = build_tables.opening_grid()[1], build_tables.contact_grid()[1]
    assert opening_seams.size == 2 * (contact_seams.size - 1) + 1


@pytest.fixture
def fake_table(tmp_path, monkeypatch):
    """``build`` on a 3 x 3 x 4 grid with a known row; the table's cache restored after."""
    axes = (np.array([0.0, 0.5, 1.5]), np.linspace(0.0, 0.5, 3), np.linspace(0.0, 1.0, 4))

    def row(lr):
        e = np.arange(3.0)
        values = np.array([[[-(k + 1) * (lr + j + i) for i in range(4)] for j in range(3)]
                           for k in range(2)])  # fmt: skip
        return lr + e, values

    monkeypatch.setattr(build_tables, "opening_row", row)
    monkeypatch.setattr(build_tables, "opening_grid", lambda: axes)
    monkeypatch.setattr(opening_table, "table_path", lambda: tmp_path / "default.npz")
    opening_table._data.cache_clear()  # the shipped table may be cached by an earlier test
    yield tmp_path
    opening_table._data.cache_clear()  # drop the fake table read through the patched path


def test_build_writes_the_fields_where_asked_and_drops_the_cached_table(fake_table):
    assert opening_table._data() is None  # no default file yet
    assert build_tables.build_opening(verbose=False) == fake_table / "default.npz"
    data = opening_table._data()  # the cache was cleared: the new file is read
    assert data is not None and sorted(data) == sorted(
        ["log_r", "sqrt_seam", "u", "log_onset", "stack", *opening_table.OPENING_FIELDS]
    )
    assert data["opening_torque"][2, 1, 3] == -(1.5 + 1 + 3)
    assert data["phi_open"][2, 1, 3] == -2 * (1.5 + 1 + 3)
    given = fake_table / "given.npz"
    assert build_tables.build_opening(given, verbose=False) == given and given.exists()


def test_main_builds_the_opening_table(monkeypatch, capsys, tmp_path):
    with pytest.raises(SystemExit):
        build_tables.main(["--help"])
    usage = capsys.readouterr().out
    assert "python tools/build_tables.py" in usage
    assert "regenerate the opening-branch table" in usage
    seen = {}

    def fake_build(path, *, jobs):
        seen.update(path=path, jobs=jobs)
        return path

    monkeypatch.setitem(build_tables._BUILDERS, "opening", (fake_build, True, "x"))
    assert build_tables.main(["opening", "--output", str(tmp_path / "o.npz"), "--jobs", "2"]) == 0
    assert seen == {"path": tmp_path / "o.npz", "jobs": 2}

"""The offline builder shared by the contact and opening tables (``tools/build_tables.py``).

A row function with known values stands in for the 16-minute solves: the saved ``.npz``
must hold the axes as given and every (field, ln r, e, u) value where it belongs.
"""

from __future__ import annotations

import numpy as np
import pytest

from tools import build_tables
from tubenet_cli.physics.tables import contact_table


def _row(lr: float) -> tuple[np.ndarray, np.ndarray]:
    """log_onset = lr + e index; field k at (e, u) = 100 k + 10 e + u + lr."""
    e = np.arange(3.0)
    values = np.array(
        [[[100 * k + 10 * j + i + lr for i in range(4)] for j in range(3)] for k in range(2)]
    )
    return lr + e, values


AXES = (np.array([0.0, 0.5, 1.5]), np.linspace(0.0, 0.5, 3), np.linspace(0.0, 1.0, 4))


@pytest.mark.parametrize("jobs", [1, 2])
def test_every_value_lands_at_its_grid_point(tmp_path, jobs):
    path = build_tables.build_grid(_row, AXES, ("a", "b"), tmp_path / "t.npz", False, jobs)
    data = np.load(path)
    for name, axis in zip(("log_r", "sqrt_seam", "u"), AXES, strict=True):
        assert np.array_equal(data[name], axis)
    assert data["log_onset"].shape == (3, 3)
    assert data["log_onset"][2].tolist() == [1.5, 2.5, 3.5]
    for k, name in enumerate(("a", "b")):
        assert data[name].shape == (3, 3, 4)  # (ln r, e, u)
        assert data[name][1, 2, 3] == 100 * k + 10 * 2 + 3 + 0.5


def test_progress_goes_to_stderr(tmp_path, capsys):
    build_tables.build_grid(_row, AXES, ("a", "b"), tmp_path / "sub" / "t.npz", True, 1)
    out, err = capsys.readouterr()
    assert out == ""
    assert err.count("r = ") == 3 and "1.000" in err and "4.482" in err  # e^0, e^1.5


def test_main_writes_where_asked(tmp_path, capsys, monkeypatch):
    seen = {}

    def fake_build(path, *, jobs):
        seen.update(path=path, jobs=jobs)
        return path

    monkeypatch.setitem(build_tables._BUILDERS, "contact", (fake_build, True, "test table"))
    target = tmp_path / "x.npz"
    argv = ["contact", "--output", str(target), "--jobs", "3"]
    assert build_tables.main(argv) == 0
    assert seen == {"path": target, "jobs": 3}
    assert capsys.readouterr().out.strip() == str(target)
    with pytest.raises(SystemExit):
        build_tables.main(["rebuild"])
    with pytest.raises(SystemExit):  # the section table is solved in one process
        build_tables.main(["section", "--jobs", "2"])


def test_the_builders_grid_is_the_shipped_tables():
    # the grid the builder solves on is the grid the shipped table was built on
    data = contact_table._data()
    assert data is not None
    for name, axis in zip(("log_r", "sqrt_seam", "u"), build_tables.contact_grid(), strict=True):
        assert np.array_equal(data[name], axis)
    assert data["log_onset"].dtype == np.float64  # NaN (not None) where nothing touches


def test_build_writes_the_default_path_or_the_one_given(tmp_path, monkeypatch):
    fields = len(contact_table.FIELDS)
    monkeypatch.setattr(
        build_tables, "contact_row", lambda lr: (lr + np.arange(3.0), np.full((fields, 3, 4), lr))
    )
    monkeypatch.setattr(build_tables, "contact_grid", lambda: AXES)
    monkeypatch.setattr(contact_table, "table_path", lambda: tmp_path / "default.npz")
    contact_table._data.cache_clear()
    assert build_tables.build_contact(verbose=False) == tmp_path / "default.npz"
    assert contact_table._data()["log_onset"].shape == (3, 3)  # the cache was dropped
    given = tmp_path / "given.npz"
    assert build_tables.build_contact(given, verbose=False) == given
    monkeypatch.undo()
    contact_table._data.cache_clear()  # the shipped table again
    data = np.load(tmp_path / "given.npz")
    assert sorted(data.files) == sorted(
        ["log_r", "sqrt_seam", "u", "log_onset", *contact_table.FIELDS]
    )


def test_the_stencil_is_centred_on_the_interval_of_x():
    # cubic Lagrange on the 4 nodes around x: x lies between the middle two, and the
    # weights reproduce any cubic exactly
    grid = np.linspace(0.0, 3.0, 13)
    for x in (0.3, 1.01, 1.6, 2.2):
        i, w = contact_table._weights(x, grid)
        assert grid[i + 1] <= x <= grid[i + 2]
        nodes = grid[i : i + 4]
        assert w @ (nodes**3 - 2 * nodes) == pytest.approx(x**3 - 2 * x, abs=1e-12)

"""The offline builder shared by the contact and opening tables (``build_grid``, ``build_main``).

A row function with known values stands in for the 16-minute solves: the saved ``.npz``
must hold the axes as given and every (field, ln r, e, u) value where it belongs.
"""

from __future__ import annotations

import numpy as np
import pytest

from tubenet_cli.physics import contact_table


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
    path = contact_table.build_grid(_row, AXES, ("a", "b"), tmp_path / "t.npz", False, jobs)
    data = np.load(path)
    for name, axis in zip(("log_r", "sqrt_seam", "u"), AXES, strict=True):
        assert np.array_equal(data[name], axis)
    assert data["log_onset"].shape == (3, 3)
    assert data["log_onset"][2].tolist() == [1.5, 2.5, 3.5]
    for k, name in enumerate(("a", "b")):
        assert data[name].shape == (3, 3, 4)  # (ln r, e, u)
        assert data[name][1, 2, 3] == 100 * k + 10 * 2 + 3 + 0.5


def test_progress_goes_to_stderr(tmp_path, capsys):
    contact_table.build_grid(_row, AXES, ("a", "b"), tmp_path / "sub" / "t.npz", True, 1)
    out, err = capsys.readouterr()
    assert out == ""
    assert err.count("r = ") == 3 and "1.000" in err and "4.482" in err  # e^0, e^1.5


def test_build_main_writes_where_asked(tmp_path, capsys):
    seen = {}

    def fake_build(path, *, jobs):
        seen.update(path=path, jobs=jobs)
        return path

    target = tmp_path / "x.npz"
    argv = ["build", "--output", str(target), "--jobs", "3"]
    assert contact_table.build_main("m", "test table", fake_build, argv) == 0
    assert seen == {"path": target, "jobs": 3}
    assert capsys.readouterr().out.strip() == str(target)
    with pytest.raises(SystemExit):
        contact_table.build_main("m", "test table", fake_build, ["rebuild"])

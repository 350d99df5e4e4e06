"""The shipped tables are stored uncompressed (issue 24: inflating them was most of reading
them, at every start-up that reads one), as ``tools/build_tables.py`` writes them."""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np

from tools import build_tables
from tubenet_cli.physics.tables import contact_table, opening_table, section_table


def _stored(path: Path) -> bool:
    with zipfile.ZipFile(path) as archive:
        return all(i.compress_type == zipfile.ZIP_STORED for i in archive.infolist())


def test_the_shipped_tables_are_stored():
    for path in (
        contact_table.table_path(),
        opening_table.table_path(),
        section_table.table_path(),
    ):
        assert _stored(path), path.name


def test_the_builder_stores_its_grid(tmp_path):
    def row(log_r: float):
        return np.full(2, log_r), np.full((1, 2, 3), log_r)

    axes = (np.arange(2.0), np.arange(2.0), np.arange(3.0))
    path = build_tables.build_grid(row, axes, ("a",), tmp_path / "t.npz", False, 1)
    assert _stored(path)
    with np.load(path) as data:
        assert data["a"].shape == (2, 2, 3)

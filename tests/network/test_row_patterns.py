"""Rows of one shape written one after the other (``row_text``, ``csv_text``): the
shape's pattern of repeated numbers learnt, then broken by rows whose equal numbers are
no longer equal, turn zero of either sign, tiny or huge, or not finite: every row still
the text ``json.dumps`` (and ``csv.DictWriter``) gives for its ``pressure_row``."""

from __future__ import annotations

import dataclasses
import math
import random

import pytest

from tests.network.test_csv_text import _lines
from tests.network.test_row_caches import _open, _rolled
from tests.network.test_row_text import _reference
from tubenet_cli.network import float_texts, row_text
from tubenet_cli.network.row_csv import csv_text

ODD = (0.0, -0.0, 1e-300, -1e-300, 1e300, 5e-324, math.nan, math.inf, -math.inf)
TUBE = ("p_star", "phi", "w_eff", "h_eff", "kappa0", "stiffness", "w_eff_used")
SEAM = ("turn", "curvature", "stiffness", "stiffness_free")


@pytest.fixture(autouse=True)
def compiled_writer(monkeypatch):
    """The numbers written by the compiled writer from the first row (``float_texts``)."""
    monkeypatch.setattr(float_texts, "_fast", float_texts._compiled())
    monkeypatch.setattr(float_texts, "_checked", True)
    assert float_texts._fast is not None


def _number(rng, value):
    kind = rng.random()
    if kind < 0.15:
        return rng.choice(ODD)
    if kind < 0.6:
        return value  # unchanged: equal to its kind's again
    return value * (1 + rng.uniform(-1e-3, 1e-3)) if value else rng.uniform(-1, 1)


def _variant(rng, base):
    """``base`` with some numbers changed: a tube's, the same for the tubes after it (their
    repeats hold) or for it alone (they break); a seam's likewise."""
    tubes = list(base.tubes)
    for name in rng.sample(TUBE, 2):
        value = _number(rng, getattr(tubes[0], name))
        first = rng.randrange(len(tubes))
        last = len(tubes) if rng.random() < 0.7 else first + 1
        for i in range(first, last):
            tubes[i] = dataclasses.replace(tubes[i], **{name: value})
    seams = list(base.seams)
    for name in rng.sample(SEAM, 1):
        value = _number(rng, getattr(seams[0], name))
        for i in range(rng.randrange(len(seams)), len(seams)):
            seams[i] = dataclasses.replace(seams[i], **{name: value})
    pressure = base.pressure * (1 + rng.uniform(0, 1e-2))
    return dataclasses.replace(base, tubes=tuple(tubes), seams=tuple(seams), pressure=pressure)


@pytest.mark.parametrize("which", [_open, _rolled])
@pytest.mark.parametrize("seed", range(3))
def test_rows_of_one_shape_are_their_json_and_csv_texts(which, seed, monkeypatch):
    monkeypatch.setattr(row_text, "_ROWS", row_text._Templates())  # patterns learnt here
    rng = random.Random(seed)
    base = which()
    fast = 0
    for _ in range(120):
        state = _variant(rng, base)
        text = row_text.row_text(state)
        assert text == _reference(state)
        assert csv_text(state) == _lines(state)
        fast += row_text._fast_row(state) is not None
    assert fast > 20  # most rows of finite numbers by the fast path


@pytest.mark.parametrize("which", [_open, _rolled])
def test_rows_of_random_doubles_of_every_magnitude_are_their_json_and_csv_texts(which, monkeypatch):
    """The numbers the rows write by the list (``float_texts``) of every size, those
    the compiled writer writes otherwise than ``repr`` (1e-9 <= |x| < 1e-4) among them."""
    from tests.network.test_float_texts import _random_doubles

    monkeypatch.setattr(row_text, "_ROWS", row_text._Templates())
    rng = random.Random(11)
    base = which()
    fast = 0
    for _ in range(60):
        pool = _random_doubles(rng, 40) + [rng.uniform(1e-9, 1e-4) for _ in range(4)]
        tubes = [
            dataclasses.replace(t, **{name: rng.choice(pool) for name in TUBE[:4]})
            for t in base.tubes
        ]
        state = dataclasses.replace(base, tubes=tuple(tubes), pressure=rng.choice(pool))
        assert row_text.row_text(state) == _reference(state)
        assert csv_text(state) == _lines(state)
        fast += row_text._fast_row(state) is not None
    assert fast > 20


@pytest.mark.parametrize("which", [_open, _rolled])
@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("numbers", [row_text.NUMBERS, 250, 1])
def test_rows_of_a_batch_are_their_json_and_csv_texts(which, seed, numbers, monkeypatch):
    """``rows_text`` and ``csv_texts`` of batches of states (their numbers written together,
    in runs of ``numbers`` numbers: the whole batch, a few rows, one): learning rows, rows
    whose repeats break, rows of NaN or infinities (a run's one such row written on its
    own) among them; each the text of its row alone."""
    from tubenet_cli.network import row_csv

    monkeypatch.setattr(row_text, "NUMBERS", numbers)
    monkeypatch.setattr(row_text, "_ROWS", row_text._Templates())
    monkeypatch.setattr(row_csv, "_CSV_ROWS", row_text._Templates())
    rng = random.Random(100 + seed)
    base = which()
    states = [_variant(rng, base) for _ in range(150)]
    written = 0
    for start in range(0, len(states), 17):
        batch = states[start : start + 17]
        rows = row_text.rows_text(batch)
        assert rows == [_reference(state) for state in batch]
        assert row_csv.csv_texts(batch) == [_lines(state) for state in batch]
        written += len(rows)
    assert written == len(states)
    assert row_text.rows_text([]) == [] and row_csv.csv_texts([]) == []
    finite = [s for s in states if row_text._fast_row(s) is not None]
    assert len(finite) > 20
    assert row_text.rows_text(finite[:30]) == [_reference(state) for state in finite[:30]]


def test_a_batch_is_made_in_runs_of_a_bounded_count_of_numbers(monkeypatch):
    monkeypatch.setattr(row_text, "NUMBERS", 10)
    sizes = {"a": 4, "b": 7, "c": None, "d": 12, "e": 1}

    def made(state):
        return None if sizes[state] is None else ("parts", [0.5] * sizes[state])

    runs = list(row_text.runs(list(sizes), made))
    assert [[state for state, _ in run] for run in runs] == [["a", "b"], ["c", "d"], ["e"]]
    assert [one for run in runs for _, one in run] == [made(s) for s in sizes]
    assert list(row_text.runs([], made)) == []

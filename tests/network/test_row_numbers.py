"""``row_numbers``: the texts of a row's numbers written once per distinct number
(``number_texts``) or once per number a shape's ``Pattern`` has not seen repeat
(``pattern_texts``) must be each number's ``json.dumps`` text, whatever the rows."""

from __future__ import annotations

import json
import math
import random

import numpy as np
import pytest

from tubenet_cli.network import row_numbers
from tubenet_cli.network.row_numbers import (
    Pattern,
    fill,
    negative_zero,
    number_texts,
    pattern_texts,
    template_parts,
)

ODD = (0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, 5e-324, 1.0, 0.1, 320.00000000000006)


def _json(values):
    return tuple(json.dumps(x) for x in values)


def _row(rng, base, change):
    """``base`` with a share of its numbers changed (to odd ones, to new random ones, or
    to a copy of another of the row's)."""
    row = list(base)
    for i in range(len(row)):
        if rng.random() < change:
            kind = rng.random()
            if kind < 0.3:
                row[i] = rng.choice(ODD)
            elif kind < 0.6:
                row[i] = rng.choice(row)
            else:
                row[i] = rng.uniform(-1e3, 1e3) * 10.0 ** rng.randint(-20, 20)
    return row


@pytest.mark.parametrize("seed", range(6))
def test_pattern_texts_are_the_json_texts_of_random_rows(seed, monkeypatch):
    rng = random.Random(seed)
    base = [rng.choice(ODD) if rng.random() < 0.2 else rng.uniform(-10, 10) for _ in range(40)]
    exact = []
    monkeypatch.setattr(row_numbers, "number_texts", lambda v: exact.append(1) or number_texts(v))
    pattern = Pattern()
    for _ in range(300):
        row = _row(rng, base, rng.choice((0.0, 0.0, 0.02, 0.2)))
        row += row[:15]  # repeats the pattern learns ...
        if rng.random() < 0.05:  # ... and ones it forgets
            row[rng.randrange(40, 55)] = rng.choice(ODD)
        assert pattern_texts(row, pattern) == _json(row) == number_texts(row)
    assert len(exact) < 200  # most rows by the pattern


def test_a_repeat_that_turns_zero_of_either_sign_is_written_as_its_own():
    pattern = Pattern()
    row = [2.5, 7.0, 2.5, 7.0]
    assert pattern_texts(row, pattern) == _json(row)
    assert pattern.same is None  # learnt from the second row on
    assert pattern_texts(row, pattern) == _json(row)
    assert pattern.same == [0, 1, 0, 1]
    for zeros in ([0.0, 7.0, -0.0, 7.0], [-0.0, 7.0, 0.0, 7.0], [-0.0, 7.0, -0.0, 7.0]):
        assert pattern_texts(zeros, pattern) == _json(zeros)
    assert pattern.same == [0, 1, 2, 1]  # zeros repeat nothing
    for row in ([0.0, 3.0, -0.0, 3.0], [-0.0, 3.0, 0.0, 3.0], [1.0, 3.0, 1.0, 3.0]):
        assert pattern_texts(row, pattern) == _json(row)


def test_a_repeat_that_stops_is_forgotten():
    pattern = Pattern()
    row = [1.5, 2.5, 1.5, 2.5]
    pattern_texts(row, pattern)
    pattern_texts(row, pattern)
    changed = [1.5, 2.5, 1.5, 2.5000000000000004]
    assert pattern_texts(changed, pattern) == _json(changed)
    assert pattern.same == [0, 1, 0, 3]


@pytest.mark.parametrize(
    "row",
    [
        [1.0, math.nan, 1.0],
        [1.0, math.inf, 1.0],
        [1e308, 1e308, 5.0],  # the sum overflows: the general path decides
        [1.0, None, 1.0],
        [1.0, np.float64(2.5), 1.0],  # a numpy scalar no float equals
    ],
)
def test_rows_the_general_path_must_write(row):
    pattern = Pattern()
    pattern_texts([1.0, 2.0, 1.0], pattern)
    pattern_texts([1.0, 2.0, 1.0], pattern)
    assert pattern.check is not None
    assert pattern_texts(row, pattern) is None
    assert number_texts(row) is None


def test_equal_numbers_of_other_types_have_the_float_s_text():
    pattern = Pattern()
    pattern_texts([4.0, 3.0, 4.0], pattern)
    pattern_texts([4.0, 3.0, 4.0], pattern)
    assert pattern.check is not None
    assert pattern_texts([4.0, 3.0, 4], pattern) == ("4.0", "3.0", "4.0")
    assert pattern_texts([4.0, 3.0, np.float64(4.0)], pattern) == ("4.0", "3.0", "4.0")
    assert pattern_texts([4, 3.0, 4.0], pattern) is None  # an integer first: not a float's


def test_one_number_and_none_repeated():
    pattern = Pattern()
    for row in ([2.0], [3.5], [-0.0], [1e300]):
        assert pattern_texts(row, pattern) == _json(row)
    pattern = Pattern()
    for row in ([2.0, 3.0], [3.5, 1.0]):
        assert pattern_texts(row, pattern) == _json(row)


def test_negative_zero_is_found_only_where_a_number_starts():
    assert negative_zero([1.0, -0.0])
    assert negative_zero([-0.0])
    assert not negative_zero([0.0, 4.465111694749908])  # its bytes, misaligned
    assert not negative_zero([0.0, 1.0])


@pytest.mark.parametrize(
    "template",
    ["%s", "a %s b %s", "%%s %s %%%s 100%%", "no numbers", "%s%s", "", '"x": %s,\n  "y": %s']
    + ["a%%sb", "%%%s", "%s%%", "%s %%s %s"],  # a literal % before an s: not a slot
)
def test_a_filled_template_is_its_percent_text(template):
    texts = tuple(f"<{k}>" for k in range(template.replace("%%", "").count("%s")))
    parts = template_parts(template)
    assert fill(parts, texts) == template % texts
    assert fill(parts, texts) == template % texts  # the parts reused


def test_a_template_of_other_marks_is_refused():
    with pytest.raises(ValueError):
        template_parts("%d")
    with pytest.raises(ValueError):
        template_parts("%s %d %s")
    with pytest.raises(ValueError):
        fill(template_parts("%s %s"), ("1",))

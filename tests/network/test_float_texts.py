"""``float_texts``: each float's ``repr`` (``json.dumps``'s text of it), by the compiled
writer where its text is the same and by ``repr`` where it is not (a list holding a
number of 1e-9 <= |x| < 1e-4, or no compiled writer agreeing with ``repr``)."""

from __future__ import annotations

import json
import math
import random
import struct

import pytest

from tubenet_cli.network import float_texts as module
from tubenet_cli.network.float_texts import float_texts

EDGES = [0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, 5e-324, 1e-4, 9.999999999999999e-05]
EDGES += [1e-9, 9.99e-10, 1e-5, 5e-7, 1e16, 9999999999999998.0, 1e22, 2.0**53, 0.1, 100.0]


def _random_doubles(rng: random.Random, count: int) -> list[float]:
    """Finite doubles of random bits (every exponent) and of every decimal exponent."""
    values: list[float] = []
    while len(values) < count:
        x = struct.unpack("<d", rng.getrandbits(64).to_bytes(8, "little"))[0]
        if math.isfinite(x):
            values.append(x)
        y = float(f"{rng.uniform(1, 10):.17g}e{rng.randrange(-320, 300)}")
        values.append(-y if rng.random() < 0.5 else y)
    return values


@pytest.fixture
def compiled(monkeypatch):
    """The compiled writer in use (as after the first :data:`_WARM` numbers), checked."""
    monkeypatch.setattr(module, "_written", module._WARM)
    monkeypatch.setattr(module, "_checked", False)
    float_texts([1.5])
    assert module._fast is not None  # pydantic_core's to_json, agreeing with repr
    return module._fast


def test_the_compiled_writer_is_tried_once_many_numbers_are_written(monkeypatch):
    def unwanted():
        raise AssertionError("tried")

    monkeypatch.setattr(module, "_compiled", unwanted)
    monkeypatch.setattr(module, "_written", 0)
    monkeypatch.setattr(module, "_checked", False)
    values = [0.1 * k for k in range(1000)]
    for _ in range(module._WARM // 1000 - 1):
        assert float_texts(values) == list(map(repr, values))
    assert not module._checked
    with pytest.raises(AssertionError, match="tried"):
        float_texts(values)  # the one that reaches _WARM
    monkeypatch.setattr(module, "_written", 0)
    with pytest.raises(AssertionError, match="tried"):
        float_texts([0.5] * module._WARM)  # one list as long: at once


@pytest.mark.parametrize("size", [1, 2, 7, 40])
def test_texts_are_repr_and_json_of_random_doubles(size, monkeypatch):
    monkeypatch.setattr(module, "_fast", module._compiled())  # the check alone, no probe
    monkeypatch.setattr(module, "_checked", True)
    assert module._fast is not None
    rng = random.Random(size)
    values = _random_doubles(rng, 4000)
    for start in range(0, len(values), size):
        chunk = values[start : start + size]
        texts = float_texts(chunk)
        assert texts == [repr(x) for x in chunk]
        assert ", ".join(texts) == json.dumps(chunk)[1:-1]


def test_edges_alone_and_among_others(compiled):
    rng = random.Random(7)
    for x in EDGES:
        assert float_texts([x]) == [repr(x)]
        others = [rng.uniform(-10, 10) for _ in range(5)]
        assert float_texts([*others, x]) == list(map(repr, [*others, x]))
        assert float_texts((x, *others)) == list(map(repr, (x, *others)))  # a tuple too
    assert float_texts([]) == []


def test_numbers_the_compiled_writer_writes_otherwise_are_written_by_repr(compiled, monkeypatch):
    calls = []
    monkeypatch.setattr(module, "_fast", lambda values: calls.append(values) or compiled(values))
    values = [1.25, 5e-07, 3e-05, 10.00001, 2e-10, -7e-09]
    assert float_texts(values) == ["1.25", "5e-07", "3e-05", "10.00001", "2e-10", "-7e-09"]
    assert compiled([5e-07, 3e-05]) != b"[5e-07,3e-05]"  # pydantic_core's own forms
    assert len(calls) == 1  # one call of the compiled writer for the list


def test_a_writer_that_disagrees_with_repr_is_not_used(monkeypatch):
    def rounding(values):  # a writer of 12 significant digits
        return ("[" + ",".join(f"{x:.12g}" for x in values) + "]").encode()

    assert not module._agrees(rounding)
    monkeypatch.setattr(module, "_compiled", lambda: rounding)
    monkeypatch.setattr(module, "_checked", False)
    monkeypatch.setattr(module, "_written", module._WARM)
    values = [1.2345678901234567, 0.1, 2.5]
    assert float_texts(values) == list(map(repr, values))
    assert module._fast is None
    monkeypatch.setattr(module, "_compiled", lambda: None)  # no compiled writer at all
    monkeypatch.setattr(module, "_checked", False)
    assert float_texts(values) == list(map(repr, values))


def test_a_list_of_ordinary_numbers_is_written_by_the_compiled_writer_alone(compiled, monkeypatch):
    def unwanted(x):
        raise AssertionError(f"repr of {x!r}")

    monkeypatch.setattr(module, "_REPR", unwanted)
    values = [1.2345678901234567, -0.0, 0.0, 1e-300, 1e300, 123.5, 1e-4, 6.02e23]
    assert float_texts(values) == [float.__repr__(x) for x in values]
    with pytest.raises(AssertionError, match="repr of 5e-07"):
        float_texts([*values, 5e-07])

"""``predict_stream``: the states of ``predict_network`` made one at a time (issue 24), in
chunks of sections, with a bounded section cache, and passes that make the first states
once; ``iter_roll_up`` over them: ``roll_up``'s states."""

from __future__ import annotations

import dataclasses

import pytest

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.mechanics import roll_up as roll
from tubenet_cli.network import predict as predict_module
from tubenet_cli.network.predict import predict_network, predict_stream

SWEEP = tuple(5e3 * (80.0 ** (k / 40)) for k in range(41))  # 5 -> 400 kPa, log


@pytest.fixture
def design():
    tubes = make_tubes([15 * MM] * 5, patch_faces=["verso"], patch_b=10e-3)
    return make_design(tubes=tubes, pressures=SWEEP[::-1])  # given descending


def _same(a, b):
    """Two states equal field by field (arrays compared by their bytes)."""
    assert type(a) is type(b)
    for field in dataclasses.fields(a):
        x, y = getattr(a, field.name), getattr(b, field.name)
        if dataclasses.is_dataclass(x):
            _same(x, y)
        elif hasattr(x, "tobytes"):
            assert x.tobytes() == y.tobytes() and x.shape == y.shape
        elif isinstance(x, tuple) and x and dataclasses.is_dataclass(x[0]):
            assert len(x) == len(y)
            for u, v in zip(x, y, strict=True):
                _same(u, v)
        else:
            assert repr(x) == repr(y), field.name  # NaN-safe, -0.0 told from 0.0


def test_the_stream_makes_the_states_of_predict_network(design, monkeypatch):
    monkeypatch.setattr(predict_module, "CHUNK", 7)  # chunks that do not divide the sweep
    monkeypatch.setattr(predict_module, "_MAX_TABLE_SECTIONS", 8)  # forgotten between them
    whole = predict_network(design)
    stream = predict_stream(design)
    assert stream.head.states == () and stream.head.pressures == whole.pressures
    assert dataclasses.replace(stream.head, states=whole.states) == whole
    states = list(stream.states())
    assert [s.pressure for s in states] == sorted(SWEEP)
    for a, b in zip(states, whole.states, strict=True):
        _same(a, b)
    later = list(stream.states(start=30))
    for a, b in zip(later, whole.states[30:], strict=True):
        _same(a, b)
    assert len(later) == len(SWEEP) - 30
    table = [k for k, sec in predict_module._SECTIONS.items() if sec.source == "table"]
    assert len(table) <= 8 + 7  # bounded: forgotten at each chunk


@pytest.mark.parametrize("keep", [0, 5, 100])
def test_passes_make_the_kept_states_once(design, monkeypatch, keep):
    stream = predict_stream(design)
    made = []
    states = predict_module._states
    monkeypatch.setattr(predict_module, "BATCH", 1)  # one state per batch
    monkeypatch.setattr(predict_module, "_states", lambda *a: made.extend(a[1]) or states(*a))
    passes = stream.passes(keep)
    first = []
    for s in passes():  # a first pass that stops early, as iter_roll_up's search does
        first.append(s)
        if len(first) == 12:
            break
    assert len(made) == 12
    again = list(passes())
    assert [s.pressure for s in again] == sorted(SWEEP)
    assert len(made) == 12 + len(SWEEP) - min(keep, 12)  # the kept ones not made again
    for a, b in zip(again, list(stream.states()), strict=True):
        _same(a, b)
    assert len(list(passes())) == len(SWEEP)  # a third pass: every state made again


def test_iter_roll_up_gives_the_states_of_roll_up(design):
    whole = roll.roll_up(predict_network(design), design)
    rolled = [s.self_contact.rolled for s in whole.states]
    assert any(rolled) and not all(rolled)  # through the first self-contact
    stream = predict_stream(design)
    streamed = list(roll.iter_roll_up(stream.passes(keep=3), design))
    for a, b in zip(streamed, whole.states, strict=True):
        _same(a, b)


def test_iter_roll_up_refuses_states_out_of_order(design):
    states = predict_network(design).states
    with pytest.raises(ValueError, match="ascending"):
        list(roll.iter_roll_up(lambda: iter(states[::-1]), design, first=False))


def test_fewer_than_three_tubes_take_one_pass():
    two = make_design(tubes=make_tubes([15 * MM, 20 * MM]), pressures=SWEEP)
    calls = []
    states = predict_network(two).states

    def passes():
        calls.append(1)
        return iter(states)

    streamed = list(roll.iter_roll_up(passes, two))
    assert len(calls) == 1  # no search for a first self-contact: two tubes never touch
    for a, b in zip(streamed, roll.roll_up(predict_network(two), two).states, strict=True):
        _same(a, b)
    assert all(not s.self_contact.rolled for s in streamed)

"""The streamed JSON writer: the same bytes as ``json.dumps(indent=2, ensure_ascii=False)``."""

from __future__ import annotations

import enum
import json
import math

from hypothesis import given, settings
from hypothesis import strategies as st

from tubenet_cli.json_text import Rows, dumps, iter_json


def _reference(value) -> str:
    return json.dumps(value, indent=2, ensure_ascii=False)


SCALARS = (
    st.none()
    | st.booleans()
    | st.integers(-(10**20), 10**20)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=12)  # unicode, quotes, backslashes, control characters
)
VALUES = st.recursive(
    SCALARS,
    lambda inner: (
        st.lists(inner, max_size=5)
        | st.tuples(inner, inner)
        | st.dictionaries(st.text(max_size=6), inner, max_size=5)
    ),
    max_leaves=40,
)


@settings(max_examples=400, deadline=None)
@given(VALUES)
def test_same_text_as_json_dumps(value):
    assert dumps(value) == _reference(value)


@settings(max_examples=100, deadline=None)
@given(st.lists(VALUES, max_size=6), st.dictionaries(st.text(max_size=4), VALUES, max_size=3))
def test_rows_give_the_text_of_the_list(rows, head):
    streamed = {**head, "rows": Rows(iter(rows)), "after": 1}
    assert "".join(iter_json(streamed)) == _reference({**head, "rows": rows, "after": 1})


def test_the_edges_json_writes_its_own_way():
    class Kind(enum.IntEnum):
        ROD = 3

    class Name(str):
        pass

    cases = [
        {},
        [],
        [[], {}],
        {"a": [1.5, -0.0, 1e300, 5e-324], "b": {"c": [None, True, False]}},
        [math.nan, math.inf, -math.inf],
        {1.5: "float key", 2: "int key", True: "bool key", None: "null key"},
        [Kind.ROD, Name('x\u00e9"\\\n\x01'), (1, 2)],
        "a lone \u2028 string",
        12,
    ]
    for value in cases:
        assert dumps(value) == _reference(value), value


def test_an_empty_stream_is_an_empty_list():
    assert "".join(iter_json({"pressures": Rows(iter(())), "x": 1})) == _reference(
        {"pressures": [], "x": 1}
    )


def test_rows_are_made_while_the_text_is_written():
    made: list[int] = []

    def rows():
        for k in range(5):
            made.append(k)
            yield {"k": k, "values": [float(k)] * 3}

    chunks = iter_json({"head": "h", "pressures": Rows(rows())})
    text = ""
    for chunk in chunks:
        text += chunk
        if '"k": 1' in text:
            break
    assert made == [0, 1]  # not the whole list first
    text += "".join(chunks)
    assert json.loads(text)["pressures"][4] == {"k": 4, "values": [4.0] * 3}

"""Indented JSON text written in chunks, byte for byte ``json.dumps(indent=2, ensure_ascii=False)``.

A large document (a 100 000-pressure sweep is about 700 MB of JSON) is never
built in memory, neither as one string nor as one tree of dicts: a list given
as :class:`Rows` is an iterable whose items are made as the text is written,
each encoded on its own and then dropped. Everything else is plain JSON-able
data. The layout is the standard library's (two spaces per level, a comma
and a newline between items, ``": "`` after keys, ``[]`` and ``{}`` for
empty containers, floats by ``float.__repr__``, NaN and infinities as
``NaN`` / ``Infinity``), so a streamed document and ``json.dumps`` of the same
data are the same bytes (``tests/test_json_text.py`` compares them).

The standard library's indenting encoder is pure Python, one generator step
per token. Here a container of scalars is written by its C encoder in one call
(the indentation carried by the item separator), the rest appended to a list
of strings: the same 70 MB of a 10 000-pressure sweep in 1.13 s instead of
1.68 s (CPU, in-process).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Iterator
from functools import lru_cache
from json.encoder import encode_basestring  # the C speed-up where there is one
from typing import Any

__all__ = ["Rows", "Text", "iter_rows", "iter_json", "dumps", "scalar_text", "value_text"]

INDENT = "  "
SHORT = 3  # lists of floats up to this long are joined in Python
_INF = float("inf")


class Rows:
    """A JSON list whose items are produced while the document is written (once)."""

    def __init__(self, items: Iterable[Any]) -> None:
        self.items = items

    def __iter__(self) -> Iterator[Any]:
        return iter(self.items)


class Text:
    """A value's JSON text already written at its place in the document (by
    :func:`iter_rows`, say, into a spool): its chunks are written as they come."""

    def __init__(self, chunks: Iterable[str]) -> None:
        self.chunks = chunks


def _float(value: float) -> str:
    if value != value:
        return "NaN"
    if value == _INF:
        return "Infinity"
    if value == -_INF:
        return "-Infinity"
    return float.__repr__(value)


def _key(key: Any) -> str:
    """A dict key as ``json`` writes it (strings; floats, ints, booleans and null as text)."""
    if isinstance(key, str):
        return encode_basestring(key)
    if isinstance(key, float):
        return encode_basestring(_float(key))
    if key is True:
        return '"true"'
    if key is False:
        return '"false"'
    if key is None:
        return '"null"'
    if isinstance(key, int):
        return encode_basestring(int.__repr__(key))
    raise TypeError(f"keys must be str, int, float, bool or None, not {type(key).__name__}")


_FLAT = frozenset({float, str, int, bool, type(None)})


@lru_cache(maxsize=64)
def _flat_encoder(level: int) -> Callable[[Any], str]:
    """``json``'s C encoder for a container of scalars whose items sit at ``level``: its
    item separator carries the newline and the indentation (the C encoder writes no
    indentation itself), so only the opening and closing lines are left to add. Made
    once per level (``JSONEncoder.encode`` would build a new one at every call)."""
    from json.encoder import c_make_encoder  # type: ignore[attr-defined]

    separator = ",\n" + INDENT * level
    if c_make_encoder is None:  # no C speed-up: the pure-Python encoder, same text
        return json.JSONEncoder(ensure_ascii=False, separators=(separator, ": ")).encode
    make = c_make_encoder(
        None, None, encode_basestring, None, ": ", separator, False, False, True
    )  # markers, default, encoder, indent, key and item separators, sort, skip, allow NaN

    def encode(value: Any) -> str:
        return "".join(make(value, 0))

    return encode


def _encode(value: Any, level: int, out: list[str]) -> None:
    """Append the text of ``value`` at nesting ``level`` to ``out``.

    A list or dict of scalars (exact built-in types) is written by the standard
    library's C encoder in one call; anything else is dispatched in ``json.encoder``'s
    order (str, None, True, False, int, float, list or tuple, dict).
    """
    if isinstance(value, str):
        out.append(encode_basestring(value))
    elif value is None:
        out.append("null")
    elif value is True:
        out.append("true")
    elif value is False:
        out.append("false")
    elif isinstance(value, int):
        out.append(int.__repr__(value))
    elif isinstance(value, float):
        out.append(_float(value))
    elif isinstance(value, (list, tuple, dict)):
        if not value:
            out.append("[]" if isinstance(value, (list, tuple)) else "{}")
            return
        items = value.values() if isinstance(value, dict) else value
        close = "\n" + INDENT * level + ("}" if isinstance(value, dict) else "]")
        if len(value) <= SHORT and isinstance(value, list) and type(value[0]) is float:
            inner = "\n" + INDENT * (level + 1)
            texts = [_float(x) if type(x) is float else None for x in value]
            if None not in texts:  # a point [u, z]: cheaper than a call of the C encoder
                out.append("[" + inner + ("," + inner).join(texts) + close)  # type: ignore[arg-type]
                return
        if all(type(item) in _FLAT for item in items):
            text = _flat_encoder(level + 1)(value)
            out.append(text[0] + "\n" + INDENT * (level + 1) + text[1:-1] + close)
            return
        inner = "\n" + INDENT * (level + 1)
        sep = ("{" if isinstance(value, dict) else "[") + inner
        if isinstance(value, dict):
            for key, item in value.items():
                out.append(sep + _key(key) + ": ")
                _encode(item, level + 1, out)
                sep = "," + inner
        else:
            for item in value:
                out.append(sep)
                _encode(item, level + 1, out)
                sep = "," + inner
        out.append(close)
    else:
        raise TypeError(f"Object of type {type(value).__name__} is not JSON serializable")


def iter_rows(items: Iterable[Any], level: int) -> Iterator[str]:
    """The text of a list of ``items`` at nesting ``level``, one chunk per item (and one to
    close): what :class:`Rows` of them writes there."""
    inner = "\n" + INDENT * (level + 1)
    first = True
    for item in items:
        row = ["[" + inner if first else "," + inner]
        first = False
        _encode(item, level + 1, row)
        yield "".join(row)
    yield "[]" if first else "\n" + INDENT * level + "]"


def scalar_text(value: Any) -> str:
    """The text of one value as :func:`iter_json` writes it (a scalar of an exact built-in
    type quickly; anything else through the encoder, at nesting 0)."""
    kind = type(value)
    if kind is float:
        return _float(value)
    if value is None:
        return "null"
    if value is True:
        return "true"
    if value is False:
        return "false"
    if kind is int:
        return int.__repr__(value)
    if kind is str:
        return encode_basestring(value)
    return value_text(value, 0)


def value_text(value: Any, level: int) -> str:
    """The text of ``value`` at nesting ``level`` (its items at ``level + 1``), as
    :func:`iter_json` writes it there."""
    out: list[str] = []
    _encode(value, level, out)
    return "".join(out)


def _chunks(value: Any, level: int) -> Iterator[str]:
    """The text of ``value`` in chunks: a dict or :class:`Rows` piece by piece."""
    if isinstance(value, Rows):
        yield from iter_rows(value, level)
    elif isinstance(value, Text):
        yield from value.chunks
    elif isinstance(value, dict) and value:
        inner = "\n" + INDENT * (level + 1)
        first = True
        for key, item in value.items():
            yield ("{" if first else ",") + inner + _key(key) + ": "
            first = False
            yield from _chunks(item, level + 1)
        yield "\n" + INDENT * level + "}"
    else:
        out: list[str] = []
        _encode(value, level, out)
        yield "".join(out)


def iter_json(document: Any) -> Iterator[str]:
    """The indented JSON text of ``document`` in chunks (:class:`Rows` made as they come).

    :class:`Rows` (or :class:`Text`) may stand for a list anywhere along a path of dicts
    from the top (``{"pressures": Rows(...)}``); inside a row, plain data only.
    """
    return _chunks(document, 0)


def dumps(document: Any) -> str:
    """The whole text at once (``json.dumps(document, indent=2, ensure_ascii=False)``)."""
    return "".join(iter_json(document))

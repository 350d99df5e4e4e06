"""The texts of many finite floats at once, each ``float.__repr__``'s (what ``json``
writes): :func:`float_texts`, by ``pydantic_core.to_json`` of the whole list (compiled
shortest round-trip digits, about a quarter of the time of ``repr`` one at a time) where
its text is ``repr``'s, else by ``repr``.

``pydantic_core`` (a dependency of pydantic's) writes a float as ``repr`` does but for
1e-9 <= |x| < 1e-4: ``5e-7`` and ``0.00005`` where ``repr`` writes ``5e-07`` and
``5e-05``. A list whose text holds either form (:func:`_odd`: an exponent of one digit
after ``e-``, or ``0.0000``, which may also be a false alarm as in ``10.00001``) is
written by ``repr``; so is every list if the first call's probe (:func:`_agrees`: each
decimal exponent, both signs, zeros, the extremes) finds a text that differs after
that check (another version of ``pydantic_core``) or there is no ``pydantic_core``.
``tests/network/test_float_texts.py`` compares the two on random doubles.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence

__all__ = ["float_texts"]

_REPR = float.__repr__
_ONE_DIGIT = re.compile(rb"e-[0-9][],]")  # a one-digit negative exponent: repr writes two
_FOUR_ZEROS = b"0.0000"  # a decimal below 1e-4: repr writes an exponent


def _odd(data: bytes) -> bool:
    """Whether ``data`` (a list's JSON) may hold a number whose text is not ``repr``'s."""
    return _FOUR_ZEROS in data or _ONE_DIGIT.search(data) is not None


def _compiled() -> Callable[[object], bytes] | None:
    try:
        from pydantic_core import to_json
    except ImportError:  # pragma: no cover - pydantic requires it
        return None
    return to_json


def _probe() -> list[float]:
    """Doubles of every decimal exponent (three mantissas, both signs), zeros, extremes."""
    values = [0.0, -0.0, 5e-324, -5e-324, 2.2250738585072014e-308, 1.7976931348623157e308]
    for exponent in range(-323, 309):
        for mantissa in ("1", "1.2345678901234567", "9.999999999999998", "4.9"):
            x = float(f"{mantissa}e{exponent}")
            if x and x != float("inf"):
                values += (x, -x)
    values += (1e16, 9999999999999998.0, 1e15, 123456789.0, 100.0, 0.1, 0.5, 2.0**53)
    return values


def _agrees(to_json: Callable[[object], bytes]) -> bool:
    """Whether :func:`float_texts` by ``to_json`` is ``repr``'s for each probe value."""
    for x in _probe():
        data = to_json([x])
        if not _odd(data) and data.decode() != "[" + _REPR(x) + "]":
            return False
    return True


_fast: Callable[[object], bytes] | None = None
_checked = False


def float_texts(values: Sequence[float]) -> list[str]:
    """``list(map(float.__repr__, values))`` of finite floats (exactly ``float``s: NaN,
    infinities, subclasses and other types are the caller's to keep out)."""
    global _fast, _checked
    if not _checked:
        compiled = _compiled()
        _fast = compiled if compiled is not None and _agrees(compiled) else None
        _checked = True
    if _fast is not None and values:
        data = _fast(values)
        if not _odd(data):
            return data.decode()[1:-1].split(",")
    return list(map(_REPR, values))

"""The texts of many finite floats at once, each ``float.__repr__``'s (what ``json``
writes): :func:`float_texts`, by ``pydantic_core.to_json`` of the whole list (compiled
shortest round-trip digits: about 0.06 us a number against ``repr``'s 0.3-0.5 us)
where its text is ``repr``'s, else by ``repr``.

``pydantic_core`` (a dependency of pydantic's) writes a float as ``repr`` does but for
1e-9 <= |x| < 1e-4: ``5e-7`` and ``0.00005`` where ``repr`` writes ``5e-07`` and
``5e-05``. Where a list's text holds either form (:func:`_odd`: an exponent of one digit
after ``e-``, or ``0.0000``, which may also be a false alarm as in ``10.00001``), the
numbers of that form (:func:`_odd_text`) are written by ``repr``. The compiled writer is
tried once :data:`_WARM` numbers have been written, and used only if its texts of a probe
(:func:`_agrees`: the decimal exponents, both signs, zeros, the extremes) are ``repr``'s
after that (another version of ``pydantic_core`` may differ), else ``repr`` writes all.
``tests/network/test_float_texts.py`` compares the two on random doubles.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence

__all__ = ["float_texts"]

_REPR = float.__repr__
_ONE_DIGIT = re.compile(rb"e-[0-9][],]")  # a one-digit negative exponent: repr writes two
_ONE_DIGIT_TEXT = re.compile(r"e-[0-9]$")
_FOUR_ZEROS = b"0.0000"  # a decimal below 1e-4: repr writes an exponent


def _odd(data: bytes) -> bool:
    """Whether ``data`` (a list's JSON) may hold a number whose text is not ``repr``'s."""
    return _FOUR_ZEROS in data or _ONE_DIGIT.search(data) is not None


def _odd_text(text: str) -> bool:
    """Whether one number's ``text`` may not be ``repr``'s (:func:`_odd` of it alone)."""
    return "0.0000" in text or _ONE_DIGIT_TEXT.search(text) is not None


def _compiled() -> Callable[[object], bytes] | None:
    try:
        from pydantic_core import to_json
    except ImportError:  # pragma: no cover - pydantic requires it
        return None
    return to_json


def _probe() -> list[float]:
    """Doubles of each decimal exponent of -30 to 30 and of every seventh beyond (two
    mantissas, both signs), zeros, the extremes and the edges of ``repr``'s forms."""
    values = [0.0, -0.0, 5e-324, -5e-324, 2.2250738585072014e-308, 1.7976931348623157e308]
    for exponent in (*range(-323, -30, 7), *range(-30, 31), *range(31, 309, 7)):
        for mantissa in ("1", "1.2345678901234567", "9.999999999999998", "4.9"):
            x = float(f"{mantissa}e{exponent}")
            values += (x, -x)
    values += (1e16, 9999999999999998.0, 1e15, 1e-4, 9.999999999999999e-05, 1e-9, 9.99e-10)
    values += (123456789.0, 100.0, 0.1, 0.5, 2.0**53, 10.00001, 2.0**-1074)
    return values


def _agrees(to_json: Callable[[object], bytes]) -> bool:
    """Whether :func:`_texts` by ``to_json`` of the probe values are their ``repr``."""
    probe = _probe()
    return _texts(to_json, probe) == list(map(_REPR, probe))


def _texts(to_json: Callable[[object], bytes], values: Sequence[float]) -> list[str]:
    """:func:`float_texts` by ``to_json`` (``repr`` for the numbers :func:`_odd_text` finds)."""
    data = to_json(values)
    texts = data.decode()[1:-1].split(",")  # no float's text has a comma
    if len(texts) != len(values):  # pragma: no cover - not floats: the caller's to keep out
        return list(map(_REPR, values))
    if _odd(data):
        for i, text in enumerate(texts):
            if _odd_text(text):
                texts[i] = _REPR(values[i])
    return texts


_WARM = 5000
"""Numbers written by ``repr`` before the compiled writer is tried: its probe costs about
1.6 ms in the CLI (the writer's first call 3 ms more where pydantic is not yet loaded),
what it saves on about 6000 numbers; a short output never pays it."""
_fast: Callable[[object], bytes] | None = None
_checked = False
_written = 0


def float_texts(values: Sequence[float]) -> list[str]:
    """``list(map(float.__repr__, values))`` of finite floats (exactly ``float``s: NaN,
    infinities, subclasses and other types are the caller's to keep out)."""
    global _fast, _checked, _written
    if not _checked:
        _written += len(values)
        if _written < _WARM:
            return list(map(_REPR, values))
        compiled = _compiled()
        _fast = compiled if compiled is not None and _agrees(compiled) else None
        _checked = True
    if _fast is None or not values:
        return list(map(_REPR, values))
    return _texts(_fast, values)

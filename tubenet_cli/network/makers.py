"""Fast constructors of frozen slotted dataclasses, for records made by the ten thousand.

A frozen dataclass's ``__init__`` sets each field through ``object.__setattr__`` (its
own ``__setattr__`` refuses assignment): about 1 us for the 14 fields of a
``predict.TubeState``, 40 000 of them in a 10 000-step sweep of 4 tubes (issue 24).
:func:`maker` gives a callable that takes every field positionally, in the class's
order, and returns an instance of that very class: it fills an instance of a twin class
(the same slots, no ``__setattr__`` of its own: plain attribute stores) and then sets
its ``__class__`` to the dataclass, which Python allows between classes of the same
layout. The result is frozen, equal, hashed and printed as the dataclass's; no
``__post_init__`` runs and defaults are not applied: the caller gives every field
(as the dataclass would hold them).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any, TypeVar

__all__ = ["maker"]

T = TypeVar("T")


def maker(cls: type[T]) -> Callable[..., T]:
    """The fast constructor of the frozen slotted dataclass ``cls`` (module docstring)."""
    fields = tuple(f.name for f in dataclasses.fields(cls))  # type: ignore[arg-type]
    params = cls.__dataclass_params__  # type: ignore[attr-defined]
    if not params.frozen or getattr(cls, "__slots__", None) != fields:
        raise TypeError(f"{cls.__name__} is not a frozen dataclass with slots=True")
    body = "".join(f"    self.{name} = {name}\n" for name in fields)
    source = f"def __init__(self, {', '.join(fields)}):\n{body}    self.__class__ = cls\n"
    scope: dict[str, Any] = {}
    exec(source, {"cls": cls}, scope)  # noqa: S102 - our own field names, as dataclasses
    twin = type(f"_{cls.__name__}Maker", (), {"__slots__": fields, "__init__": scope["__init__"]})
    return twin  # type: ignore[return-value]

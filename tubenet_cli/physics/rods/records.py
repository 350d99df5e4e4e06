"""Plain record classes for the solver's internal state, without ``@dataclass``'s import cost.

``@dataclass`` writes each class's ``__init__``, ``__repr__``, ``__eq__`` (and, frozen,
``__setattr__`` and ``__hash__``) as source text and compiles it when the module is
imported: 0.2-0.8 ms a class, about 2 ms of every ``tubenet section`` start-up for the six
records of :mod:`.collocation`, :mod:`.continuation`, :mod:`.linear` and
:mod:`.band_layout` (issue 24). Those classes write their ``__init__`` out and take the
rest from here: the same repr (``Name(field=value, ...)``) and equality (same class and
equal field tuples) as a dataclass, and for :class:`FrozenRecord` the refusal of
assignment and the hash of a frozen one. None is used with ``dataclasses.replace`` or
``fields``. The public results (:class:`.section.CrossSection`, ...) stay dataclasses
for ``dataclasses.replace``, ``fields`` and ``asdict``, declared with
``@dataclass(init=False, repr=False, eq=False)`` over a :class:`FrozenRecord` (fields
recorded, no code generated: 50 us a class instead of 0.6 ms), their ``__init__``
written out.
"""

from __future__ import annotations

from typing import Any, ClassVar

__all__ = ["Record", "FrozenRecord"]


class Record:
    """Fields named by ``FIELDS`` (in ``__init__``'s order): repr and equality over them."""

    __slots__ = ()
    FIELDS: ClassVar[tuple[str, ...]] = ()

    def _values(self) -> tuple[Any, ...]:
        return tuple(getattr(self, name) for name in self.FIELDS)

    def __repr__(self) -> str:
        inner = ", ".join(f"{name}={getattr(self, name)!r}" for name in self.FIELDS)
        return f"{type(self).__qualname__}({inner})"

    def __eq__(self, other: object) -> bool:
        if other.__class__ is not self.__class__:
            return NotImplemented
        assert isinstance(other, Record)
        return self._values() == other._values()

    # (__eq__ without __hash__: Python makes a Record unhashable, as a dataclass with eq)


class FrozenRecord(Record):
    """A :class:`Record` whose fields cannot be assigned after ``__init__`` (which sets them
    with ``object.__setattr__``), hashed on its fields, as a frozen dataclass."""

    __slots__ = ()

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"cannot assign to field {name!r} of a frozen {type(self).__name__}")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"cannot delete field {name!r} of a frozen {type(self).__name__}")

    def __hash__(self) -> int:
        return hash(self._values())

"""Option values the design file does not type: angles with units, bounded numbers, counts.

One click type per kind, so that every command refuses ``nan``, ``inf`` and
``1e308`` the same way, with the range that works::

    --direction: 'inf': expected an angle such as 90deg, 1.5rad or -90 (degrees)
    --ratio: r = 1e300 is outside the supported 1 <= r <= 100000
"""

from __future__ import annotations

import math

import click

__all__ = ["MAX_POINTS", "AngleDegrees", "BoundedFloat", "check_count"]

MAX_POINTS = 10_000
"""The most forces (``load``) or P* values (``section``) one command solves: the
design file's own limit on a sweep's ``steps``. About 5-10 s at the limit."""


class AngleDegrees(click.ParamType):
    """An angle, returned in degrees: ``90deg``, ``1.5rad``, ``90 °`` or a bare number (degrees).

    Finite and within ``limit`` degrees of zero (a direction needs no more than a turn).
    """

    name = "angle"

    def __init__(self, limit: float = 360.0) -> None:
        self.limit = limit

    def convert(self, value, param, ctx):  # type: ignore[no-untyped-def]
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            degrees = float(value)
        else:
            from tubenet_cli.units import QuantityError, parse_quantity

            text = str(value).strip()
            try:
                degrees = float(text)  # a bare number: degrees, as documented
            except ValueError:
                try:
                    degrees = math.degrees(parse_quantity(text, "angle"))
                except QuantityError as error:
                    self.fail(f"{error} (a bare number is read in degrees)", param, ctx)
        if not math.isfinite(degrees):
            self.fail(
                f"{value!r}: expected an angle such as 90deg, 1.5rad or -90 (degrees)", param, ctx
            )
        if abs(degrees) > self.limit:
            self.fail(
                f"{value!r}: use an angle between -{self.limit:g} and {self.limit:g} deg",
                param,
                ctx,
            )
        return degrees


class BoundedFloat(click.ParamType):
    """A finite number inside [low, high] (``None``: open), named by ``what`` in messages."""

    name = "number"

    def __init__(
        self, what: str, low: float | None = None, high: float | None = None, *,
        low_open: bool = False,
    ) -> None:  # fmt: skip
        self.what = what
        self.low, self.high, self.low_open = low, high, low_open

    def _range(self) -> str:
        low = "" if self.low is None else f"{self.low:g} {'<' if self.low_open else '<='} "
        high = "" if self.high is None else f" <= {self.high:g}"
        return f"{low}{self.what}{high}"

    def convert(self, value, param, ctx):  # type: ignore[no-untyped-def]
        try:
            number = float(value)
        except (TypeError, ValueError):
            self.fail(f"{value!r} is not a number", param, ctx)
        inside = math.isfinite(number)
        if inside and self.low is not None:
            inside = number > self.low if self.low_open else number >= self.low
        if inside and self.high is not None:
            inside = number <= self.high
        if not inside:
            self.fail(f"{self.what} = {value} is outside the supported {self._range()}", param, ctx)
        return number


def check_count(count: int, what: str, option: str) -> None:
    """Refuse more than :data:`MAX_POINTS` points before any is solved (usage error)."""
    if count > MAX_POINTS:
        raise click.BadParameter(
            f"{count} {what} asked; one run solves at most {MAX_POINTS} "
            "(split the range, or use fewer points)",
            param_hint=option,
        )

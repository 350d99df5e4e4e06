"""Direct solves that continue from solved states: the warm start of contact searches.

A search for first contact (bisection or root finding in pressure) asks for
direct solves at many nearby P*. Each used to restart the continuation from
P* = 1e-3 (some 30 Newton steps); :class:`WarmSolver` keeps every solved state
of one r and continues from the nearest solved P* below the target, usually
one or two steps (issue 12). Results are those of a cold continuation to the
solver tolerance (same mesh at the target; ``tests/physics/test_warm.py``).
Keys are rounded by :func:`p_star_key`, the one rounding rule of the caches.
"""

from __future__ import annotations

import bisect
from collections import OrderedDict
from collections.abc import Sequence
from functools import lru_cache

from tubenet_cli.physics.rods.continuation import Solution, continue_from, continue_to
from tubenet_cli.physics.rods.section import (
    CrossSection,
    SectionProfile,
    from_solution,
    profile_of,
)

__all__ = ["KEY_DIGITS", "p_star_key", "WarmSolver", "warm_solver"]

KEY_DIGITS = 9
"""Significant digits of P* in every cache key (predict's section cache, contact searches)."""

_MAX_STATES = 4096  # per r; beyond, the oldest half is forgotten
_MAX_SECTIONS = 16_384
"""Cross-sections with their profiles kept per r (about 9 kB each: 150 MB at most), the
least recently used forgotten beyond: a 100 000-pressure sweep held all of them (0.9 GB).
A forgotten one asked again is solved again from the nearest kept state below."""
_MAX_PROFILES = 2048
"""Profiles alone (:meth:`WarmSolver.profile`) kept per r, the least recently used
forgotten beyond, as the sections: a sweep asks each pressure's once (the roll-up's drawn
sheets), 16 384 of them were 160 MB of a 100 000-pressure sweep."""


def p_star_key(p_star: float) -> float:
    """P* rounded to :data:`KEY_DIGITS` significant digits: the key of cached solves."""
    return float(f"{p_star:.{KEY_DIGITS}g}")


class WarmSolver:
    """Direct solves at one r = B+/B-, each continued from the nearest solved P* below."""

    def __init__(self, ratio: float) -> None:
        self.ratio = float(ratio)
        self._keys: list[float] = []
        self._states: list[Solution] = []
        self._sections: OrderedDict[float, CrossSection] = OrderedDict()
        self._profiles: OrderedDict[float, SectionProfile] = OrderedDict()  # profile() only
        self.solves = 0  # continuations started (cold or warm), for tests and benchmarks

    def solutions(self, p_stars: Sequence[float]) -> list[Solution]:
        """Solutions at every P* (keys rounded by :func:`p_star_key`), in the given order.

        Targets are visited in ascending order; each continues from the nearest
        solved state below it (or from P* = 1e-3 when there is none).
        """
        keys = [p_star_key(p) for p in p_stars]
        for key in sorted(set(keys)):
            i = bisect.bisect_left(self._keys, key)
            if i < len(self._keys) and self._keys[i] == key:
                continue
            self.solves += 1
            if i == 0:
                (sol,) = continue_to([key], self.ratio)
            else:
                (sol,) = continue_from(self._states[i - 1], [key])
            self._keys.insert(i, key)
            self._states.insert(i, sol)
        out = [self._states[bisect.bisect_left(self._keys, key)] for key in keys]
        if len(self._keys) > _MAX_STATES:
            self._keys, self._states = self._keys[::2], self._states[::2]
        return out

    def profile(self, p_star: float) -> SectionProfile:
        """The direct profile at P*: that of :meth:`section`, without the section's other
        figures (its contact margin, its residual), kept as the sections are."""
        key = p_star_key(p_star)
        if key in self._sections:
            self._sections.move_to_end(key)
            return self._sections[key].profile  # type: ignore[return-value]
        if key in self._profiles:
            self._profiles.move_to_end(key)
            return self._profiles[key]
        (sol,) = self.solutions([key])
        profile = self._profiles[key] = profile_of(sol)
        if len(self._profiles) > _MAX_PROFILES:
            self._profiles.popitem(last=False)
        return profile

    def section(self, p_star: float) -> CrossSection:
        """The direct :class:`CrossSection` with its profile at P* (cached per key)."""
        key = p_star_key(p_star)
        if key in self._sections:
            self._sections.move_to_end(key)
            return self._sections[key]
        (sol,) = self.solutions([key])
        section = self._sections[key] = from_solution(sol, with_profile=True)
        if len(self._sections) > _MAX_SECTIONS:
            self._sections.popitem(last=False)
        return section


@lru_cache(maxsize=64)
def warm_solver(ratio: float) -> WarmSolver:
    """The process-wide :class:`WarmSolver` of r = ``ratio`` (solves shared within a run)."""
    return WarmSolver(ratio)

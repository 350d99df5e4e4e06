"""The contact and opening branches of identical neighbours, read from the shipped tables.

The tables (:mod:`tubenet_cli.physics.tables.contact_table`,
:mod:`~tubenet_cli.physics.tables.opening_table`) place P* along the branch from the
onset P*_on(r, e/W); the onset used is the free model's (:func:`log_onset`), which
this wing computes and the tables only receive. Units and fields: as the tables'.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import lru_cache

from tubenet_cli.physics.contact.onset import contact_onset
from tubenet_cli.physics.tables import contact_table, opening_table

__all__ = ["log_onset", "branch", "branches", "opening", "openings"]


@lru_cache(maxsize=256)
def log_onset(ratio: float, seam_ratio: float) -> float | None:
    """ln P*_on of :func:`.onset.contact_onset` (the free table's margin root), cached.

    Five times closer to the discrete onset than interpolating ``log_onset`` across the
    stencil (max 3e-5 against 1.4e-4 in ln P*, 29 random (r, e/W)); since phi changes
    along the branch, an onset off by d ln P* shifts every answer by about
    (d phi / d ln P*) d ln P* (bench/RESULTS.md, issue 20).
    """
    onset = contact_onset(ratio, seam_ratio)
    return None if onset is None else math.log(onset.p_star)


def branch(p_star: float, ratio: float, seam_ratio: float) -> dict[str, float] | None:
    """The contact branch at (P*, r, e/W) from the contact table, or None where it cannot
    answer (:func:`.contact_table.query`)."""
    return contact_table.query(p_star, ratio, seam_ratio, log_onset)


def opening(p_star: float, ratio: float, seam_ratio: float) -> dict[str, float] | None:
    """M*_open and phi_open at (P*, r, e/W) from the opening table, or None where it cannot
    answer (:func:`.opening_table.query`)."""
    return opening_table.query(p_star, ratio, seam_ratio, log_onset)


def branches(
    p_stars: Sequence[float], ratio: float, seam_ratio: float
) -> list[dict[str, float] | None]:
    """:func:`branch` at every P* of one (r, e/W), read as arrays
    (:func:`.contact_table.query_many`: the same answers, to the bit)."""
    return contact_table.query_many(p_stars, ratio, seam_ratio, log_onset)


def openings(
    p_stars: Sequence[float], ratio: float, seam_ratio: float
) -> list[dict[str, float] | None]:
    """:func:`opening` at every P* of one (r, e/W), read as arrays
    (:func:`.opening_table.query_many`: the same answers, to the bit)."""
    return opening_table.query_many(p_stars, ratio, seam_ratio, log_onset)

"""The rolled shape's contacts, as data (the model is ``mechanics.self_contact``; SI).

A network that curls past a full turn does not pass through itself: it rolls
up, tubes pressing on the non-neighbouring tubes they meet. ``predict``
attaches a :class:`SelfContact` to each :class:`~.predict.PressureState`; its
chain is then the rolled one. Each tube is a capsule of radius ``radii[i]``
around its chord (the drawn outline's largest distance from the chord)::

      tube a  ( =====o===== )          contact: capsules touch,
                    | f                gap = |p_b - p_a| - r_a - r_b = 0,
      tube b  ( =====o===== )          force f >= 0 along p_b - p_a
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tubenet_cli.network.chain import ChainShape

__all__ = ["TubeContact", "SelfContact"]


@dataclass(frozen=True, slots=True)
class TubeContact:
    """One contact between two non-neighbouring tubes (tube_a < tube_b).

    Attributes:
        tube_a, tube_b: the tubes (0-based, tube_b >= tube_a + 2).
        force: contact force per metre of tube length, N/m (>= 0; on tube_b along
            point_b - point_a, on tube_a opposite).
        point_a, point_b: where the force acts on each chord, (u, z) m, network frame:
            one of them is the seam ``seam``, the other its nearest point on the
            other chord (chords lying flat on each other touch at two such points).
        gap: distance between the capsules there, m (0 to tolerance).
        seam: the seam (0..n, an end of tube_a or tube_b) at which the contact acts.
    """

    tube_a: int
    tube_b: int
    force: float
    point_a: np.ndarray
    point_b: np.ndarray
    gap: float
    seam: int = -1


@dataclass(frozen=True, slots=True)
class SelfContact:
    """Self-contact of the network at one pressure.

    Attributes:
        rolled: the predicted chain would pass through itself; the state's chain
            is the rolled one.
        contacts: the touching pairs (empty when not rolled).
        radii: capsule radius of every tube, m.
        unrolled: the chain as predicted without self-contact (the state's
            chain when not rolled).
        first_pressure: lowest pressure at which non-neighbouring tubes touch, Pa
            (None when not searched or not rolled).
        balance_residual: largest free-body moment residual over the seams,
            spring moment minus the contact forces' and the neighbours' moments,
            N*m per m of tube.
        seam_reactions: per interior seam, the moment of its neighbours pressed
            together where the rolling closes it to its limit, N*m per m (0 elsewhere).
        closing_limits: per interior seam, the turn at which its neighbours' outlines
            meet, rad (NaN: none within a half turn more).
    """

    rolled: bool
    contacts: tuple[TubeContact, ...]
    radii: tuple[float, ...]
    unrolled: ChainShape
    first_pressure: float | None = None
    balance_residual: float = 0.0
    seam_reactions: tuple[float, ...] = ()
    closing_limits: tuple[float, ...] = ()

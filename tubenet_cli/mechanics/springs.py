"""Seam springs of a loaded network: linear, or piecewise while neighbours touch (SI).

A seam k joins chord k - 1 and chord k; its turn is tau_k = theta_k - theta_{k-1}
(rad, > 0 towards recto). The spring is at rest at the predicted turn tau0_k and
carries a moment M_k(tau_k), N*m (for the whole tube length: the per-metre
stiffness of ``SeamState`` times the tube length).

Touching neighbours (paper Fig. 4c(ii), Supp. F "FEM model": the response is
piecewise while a torque breaks the contact). With the opening deformation
d = s (tau - tau0), s = -sign(tau0) (opening = uncurling the seam), the contact
stiffness k_c holds until d reaches the opening turn d_o, then the contact-free
k_f (K_eff)::

    M(tau) = k_c (tau - tau0)                       for d <= d_o
    M(tau) = s (k_c d_o + k_f (d - d_o))             for d >  d_o

The moment is continuous, its slope jumps at d = d_o. The kink is kept exact
(no smoothing): the Newton solver (``equilibrium.py``) uses the branch slope of
the current iterate (a semismooth Newton step) and the residual always uses the
exact law, so a converged state satisfies the piecewise law exactly.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

__all__ = ["SeamSprings", "moment_floats"]


@dataclass(frozen=True)
class SeamSprings:
    """The springs of all interior seams, as arrays (one entry per seam).

    Attributes:
        rest: rest turns tau0, rad.
        k_contact: stiffness before the contact opens (or the only one), N*m/rad.
        k_free: stiffness once opened, N*m/rad (equal to k_contact if not piecewise).
        opening: opening turn d_o, rad (> 0), or inf for a linear spring.
        sign: opening direction s (-1, +1), 0 for a linear spring.
    """

    rest: np.ndarray
    k_contact: np.ndarray
    k_free: np.ndarray
    opening: np.ndarray
    sign: np.ndarray

    @classmethod
    def linear(cls, rest, stiffness) -> SeamSprings:
        """Linear springs at rest at ``rest`` (rad) of stiffness ``stiffness`` (N*m/rad)."""
        rest_a = np.asarray(rest, dtype=float)
        k = np.broadcast_to(np.asarray(stiffness, dtype=float), rest_a.shape).copy()
        return cls(rest_a, k, k.copy(), np.full(rest_a.shape, np.inf), np.zeros(rest_a.shape))

    @cached_property
    def floats(self) -> tuple[list[float], list[float], list[float], list[float], list[float]]:
        """(rest, k_contact, k_free, opening, sign) as lists of Python floats, made once
        (the arrays are not changed once made)."""
        return (
            self.rest.tolist(),
            self.k_contact.tolist(),
            self.k_free.tolist(),
            self.opening.tolist(),
            self.sign.tolist(),
        )

    def _opening(self, turns: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        d = self.sign * (turns - self.rest)
        return d, (self.sign != 0) & (d > self.opening)

    def opened(self, turns: np.ndarray) -> np.ndarray:
        """Boolean per seam: the contact has opened (past the kink)."""
        return self._opening(np.asarray(turns, dtype=float))[1]

    def moment(self, turns: np.ndarray) -> np.ndarray:
        """M_k(tau_k), N*m (module docstring)."""
        turns = np.asarray(turns, dtype=float)
        d, past = self._opening(turns)
        linear = self.k_contact * (turns - self.rest)
        if not past.any():  # every seam on its first branch: np.where would pick these
            return linear
        d_o = np.where(past, self.opening, 0.0)
        beyond = self.sign * (self.k_contact * d_o + self.k_free * (d - d_o))
        return np.where(past, beyond, linear)

    def tangent(self, turns: np.ndarray) -> np.ndarray:
        """dM_k/dtau_k, N*m/rad: the slope of the branch the turn is on."""
        return np.where(self.opened(turns), self.k_free, self.k_contact)

    def energy(self, turns: np.ndarray) -> float:
        """Stored energy sum_k int M_k dtau, J (zero at rest)."""
        turns = np.asarray(turns, dtype=float)
        d, past = self._opening(turns)
        linear = 0.5 * self.k_contact * (turns - self.rest) ** 2
        if not past.any():  # the same terms, summed the same way
            return float(np.sum(linear))
        d_o = np.where(past, self.opening, 0.0)
        beyond = (
            0.5 * self.k_contact * d_o**2
            + self.k_contact * d_o * (d - d_o)
            + 0.5 * self.k_free * (d - d_o) ** 2
        )
        return float(np.sum(np.where(past, beyond, linear)))


def moment_floats(springs: SeamSprings, turns: list[float]) -> list[float]:
    """``springs.moment(turns)`` on Python floats (``turns`` a list): the same operations
    on the same floats, so its bits, without numpy's calls (a chain of a few seams)."""
    out = []
    rests, k_cs, k_fs, openings, signs = springs.floats
    for t, rest, k_c, k_f, opening, sign in zip(
        turns, rests, k_cs, k_fs, openings, signs, strict=True
    ):
        d = sign * (t - rest)
        if sign != 0.0 and d > opening:  # past the kink
            out.append(sign * (k_c * opening + k_f * (d - opening)))
        else:
            out.append(k_c * (t - rest))
    return out

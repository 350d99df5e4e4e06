"""Errors raised by the physics package."""

from __future__ import annotations

__all__ = ["SolverError"]


class SolverError(Exception):
    """A cross-section that cannot be solved: the message names P*, r and why.

    Attributes:
        p_star: the dimensionless pressure P* = P W^3 / B+ that was asked for.
        ratio: the stiffness ratio r = B+/B-.
        reason: why it failed.
    """

    def __init__(self, p_star: float, ratio: float, reason: str) -> None:
        self.p_star = p_star
        self.ratio = ratio
        self.reason = reason
        super().__init__(f"cross-section at P* = {p_star:.6g}, r = {ratio:.6g}: {reason}")

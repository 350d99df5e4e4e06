"""The figure of ``tubenet section --plot``: phi, W_eff, H_eff against P*, and outlines.

Left: phi / 90 deg, W_eff / W and H_eff / W against P* = P W^3 / B+ (log), with
the contact solution's phi when given. Right: up to 8 whole cross-sections
(units of W), each shifted down by H_eff / 2 so that its mid line is at y = 0;
a section in contact with its identical neighbour is drawn from its contact
solution, with the mirror walls u = e/(2W) (dotted) and the contact (red).
matplotlib is imported only when a figure is drawn (Agg backend); the caller's
``save`` writes it (the CLI: atomically, ``tubenet_cli.io.save_figure``), so
physics imports nothing above it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from tubenet_cli.physics.rods.section import CrossSection, SectionProfile

__all__ = ["write_section_plot", "rods_outline"]

Rods = tuple[tuple[np.ndarray, np.ndarray], ...]


def rods_outline(rods: Rods) -> tuple[np.ndarray, np.ndarray]:
    """The closed outline (x, y) of the whole section from the half-section rods ((x, y)
    of the stiff rod, then the soft one, mid point to junction), by
    :meth:`SectionProfile.full_outline`, the one home of the mirroring."""
    (xp, yp), (xm, ym) = rods
    no = np.empty(0)  # the rods carry no arc length, angles, curvatures or forces
    half = SectionProfile(
        s=no, x_plus=xp, y_plus=yp, theta_plus=no, kappa_plus=no, n_plus=no, t_plus=no,
        x_minus=xm, y_minus=ym, theta_minus=no, kappa_minus=no, n_minus=no, t_minus=no,
    )  # fmt: skip
    return half.full_outline()


def _wall(ax: Any, c: Any, shift: float, color: Any) -> None:
    """Mirror walls u = e/(2W) on both sides and the contact point/segment (thick)."""
    xj, yj = c.junction
    e = np.array([math.cos(c.phi), math.sin(c.phi)])
    n = np.array([-e[1], e[0]])
    base = np.array([xj, yj]) + 0.5 * c.seam_ratio * e
    line = base[:, None] + n[:, None] * np.array([-0.15, 0.6])[None, :]
    for sign in (1.0, -1.0):
        ax.plot(sign * line[0], line[1] - shift, color=color, lw=0.6, ls=":")
        pts = np.array(c.contact_xy).T
        ax.plot(sign * pts[0], pts[1] - shift, color="red", lw=3, marker="o", ms=3)


def write_section_plot(
    save: Callable[[Any], None],
    sections: Sequence[CrossSection],
    ratio: float,
    contacts: Sequence[Any] | None = None,
) -> None:
    """Draw the figure (see the module docstring) and hand it to ``save``.

    Args:
        save: writes the matplotlib figure (e.g. ``lambda fig: save_figure(fig, path)``).
        sections: the free cross-sections, with their profiles, in the order of P*.
        ratio: r = B+/B-.
        contacts: the contact solutions at the same P* (``contact_curve``), or None.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5), layout="constrained")
    p = [s.p_star for s in sections]
    ax1.semilogx(p, [math.degrees(s.phi) / 90 for s in sections], label="phi / 90 deg")
    ax1.semilogx(p, [s.w_eff for s in sections], label="W_eff / W")
    ax1.semilogx(p, [s.h_eff for s in sections], label="H_eff / W")
    if contacts is not None:
        ax1.semilogx(
            p, [math.degrees(c.phi) / 90 for c in contacts], "--", label="phi / 90 deg, contact"
        )
    ax1.axhline(2 / math.pi, color="grey", lw=0.5, ls="--")
    ax1.set_xlabel("P* = P W^3 / B+")
    ax1.set_title(f"r = B+/B- = {ratio:g}")
    ax1.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)  # outside: no data hidden
    step = 1 if len(sections) <= 8 else max(1, len(sections) // 8)
    for k in range(0, len(sections), step):
        s = sections[k]
        c = None if contacts is None else contacts[k]
        if c is not None and c.in_contact:
            line = ax2.plot([], [])[0]
            x, y = rods_outline(c.rods)
            ax2.plot(x, y - c.h_eff / 2, lw=1, color=line.get_color(),
                     label=f"P* = {s.p_star:.3g} (contact)")  # fmt: skip
            _wall(ax2, c, c.h_eff / 2, line.get_color())
        else:
            assert s.profile is not None, "a section plotted without its profile"
            x, y = s.profile.full_outline()
            ax2.plot(x, y - s.h_eff / 2, lw=1, label=f"P* = {s.p_star:.3g}")
    ax2.set_aspect("equal")
    ax2.set_xlabel("x / W")
    ax2.set_ylabel("y / W")
    ax2.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7)
    try:
        save(fig)
    finally:
        plt.close(fig)

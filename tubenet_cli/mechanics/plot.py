"""Figure of a load result: loaded shapes overlaid, and the force-displacement curve.

Left: the centre line of the network (seam positions, mm) at every force (at most
``MAX_SHAPES``, evenly spread over the sorted forces, first and last included), in
the load frame (``network_load``), coloured from light (F = 0) to dark
(largest force) on viridis_r; the origin (first outer edge) a black square.
Right: F (N) against the displacement (mm) of the loaded end along the force
(for ``pull`` the extension of the span), with
the linear stiffness at F -> 0 drawn as a dashed grey tangent from 0 to half
the largest displacement. Matplotlib, Agg
backend, written atomically (``tubenet_cli.io.save_figure``).

Style (read back by ``tests/mechanics/test_load_plot_readback.py``): 11 x 4.8 in;
shapes 1.2 pt lines with 2 pt round markers, equal aspect, legend 7 pt at the
best place; the curve with 3 pt round markers in #30508a, legend 8 pt; the
origin square 6 pt; a light grid (alpha 0.3) on the curve.
"""

from __future__ import annotations

import numpy as np

from tubenet_cli.io import save_figure
from tubenet_cli.mechanics.network_load import LoadResult

__all__ = ["write_load_plot", "MAX_SHAPES"]

MAX_SHAPES = 12


def write_load_plot(result: LoadResult, path: str) -> None:
    """Draw ``result`` to ``path`` (.svg or .png)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = sorted(result.rows, key=lambda r: r.force)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.8))
    top = max((r.force for r in rows), default=0.0) or 1.0
    cmap = plt.get_cmap("viridis_r")
    pick = (
        rows
        if len(rows) <= MAX_SHAPES
        else [rows[i] for i in np.linspace(0, len(rows) - 1, MAX_SHAPES).astype(int)]
    )
    for row in pick:
        v = row.vertices * 1e3
        ax1.plot(
            v[:, 0],
            v[:, 1],
            "-o",
            ms=2,
            lw=1.2,
            color=cmap(0.15 + 0.85 * row.force / top),
            label=f"F = {row.force:.3g} N",
        )
    ax1.plot([0], [0], "ks", ms=6)
    ax1.set_aspect("equal")
    ax1.set_xlabel("x (mm)")
    ax1.set_ylabel("y (mm, recto side +)")
    ax1.set_title(f"{result.design}: {result.case} at {result.pressure / 1e3:.4g} kPa")
    ax1.legend(fontsize=7, loc="best")
    ext = [r.displacement * 1e3 for r in rows]
    forces = [r.force for r in rows]
    ax2.plot(ext, forces, "-o", ms=3, color="#30508a", label="chain model")
    if result.linear_stiffness is not None and ext:
        x = np.linspace(0.0, max(max(ext), 1e-9) * 0.5, 2)
        ax2.plot(
            x,
            result.linear_stiffness * 1e-3 * x,
            "--",
            color="grey",
            label=f"dF/dx = {result.linear_stiffness * 1e-3:.3g} N/mm",
        )
    ax2.set_xlabel(
        "extension of the span (mm)"
        if result.case == "pull"
        else "tip displacement along the force (mm)"
    )
    ax2.set_ylabel("F (N)")
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)

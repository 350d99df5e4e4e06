"""Figure of a prediction: inflated cross-sections and phi, curvature against pressure.

Top row: for up to six of the requested pressures, the network cut across its
tubes, true to scale (mm), both sheets of every tube (stiff sheet dark, soft
sheet light) placed on the chain of chords. The sheet shapes are the directly
solved single-tube profiles (paper Supp. C) scaled by W; after contact the
chain uses the reduced junction angles while each tube keeps its free shape.
A network that curls past a full turn is drawn rolled up
(``state.self_contact``, from ``mechanics.roll_up``), its contacts marked with
crosses. A panel whose drawing is not a reachable shape says so: a network
that closes on itself without a computed roll-up, a centre line that crosses
itself or tubes drawn passing through each other (``overlap.find_overlaps``)
get a red frame, a red note and the overlapping areas filled red. Middle row: junction angle and mean network
curvature against pressure, with the pressure of first contact marked. Bottom
row: shrink ratio L/L0 of the sweep (without self-contact), drawn only up to
the pressure where the network rolls up or closes. Legends sit outside the
axes, never on the data. Matplotlib, Agg backend, no state kept.
"""

from __future__ import annotations

import math

import numpy as np

from tubenet_cli.design.layout import Design, Tube
from tubenet_cli.io import save_figure
from tubenet_cli.network.overlap import Overlap, find_overlaps
from tubenet_cli.network.predict import NetworkPrediction, PressureState, TubeState

__all__ = [
    "write_plot",
    "build_figure",
    "tube_sheets",
    "ring_sheets",
    "ring_sheets_many",
    "profile_sheets",
    "placed_sheets",
    "unreachable_notes",
]

MAX_PANELS = 6
SWEEP_POINTS = 60
STIFF_COLOUR, SOFT_COLOUR, SEAM_COLOUR = "#222222", "#d08020", "#3060c0"
CONTACT_COLOUR = "#008080"  # self-contact of a rolled network
PHI_COLOURS = ["#b03030", "#30a050", "#8040b0", "#c08000"]


def profile_sheets(profile, w_eff: float, width: float):
    """Both sheets of a solved profile in the tube frame, m.

    Frame: junctions at (-W_eff/2, 0) and (W_eff/2, 0), the soft sheet on the
    +y side. Returns (stiff, soft) as (k, 2) arrays, or None if the profile
    has an unknown layout.
    """
    arrays = _profile_arrays(profile)
    if arrays is None:
        return None
    (xp, yp), (xm, ym) = arrays
    x_j, y_j = xp[-1], yp[-1]
    out = []
    for x, y in ((xp, yp), (xm, ym)):
        full_x = np.concatenate([-x[::-1], x[1:]])
        full_y = np.concatenate([y[::-1], y[1:]]) - y_j
        out.append(np.column_stack([full_x, full_y]) * width)
    stiff, soft = out
    if np.mean(soft[:, 1]) < np.mean(stiff[:, 1]):  # put the soft sheet on +y
        stiff, soft = stiff * [1, -1], soft * [1, -1]
    scale = w_eff / (2 * abs(x_j) * width) if x_j else 1.0
    return stiff * scale, soft * scale


def _profile_arrays(profile):
    """(x+, y+), (x-, y-) half-section arrays in units of W, from a physics profile."""
    if profile is None:
        return None
    for names in (("x_plus", "y_plus", "x_minus", "y_minus"), ("xp", "yp", "xm", "ym")):
        if all(hasattr(profile, n) for n in names):
            xp, yp, xm, ym = (np.asarray(getattr(profile, n), float) for n in names)
            return (xp, yp), (xm, ym)
    y = getattr(profile, "y", profile)
    try:
        y = np.asarray(y, float)
    except (TypeError, ValueError):
        return None
    if y.ndim == 2 and y.shape[0] == 12:  # state rows [th+, ka+, N+, T+, x+, y+, th-, ...]
        return (y[4], y[5]), (y[10], y[11])
    return None


def _arc(chord: float, length: float, bulge: int, k: int = 41) -> np.ndarray:
    """Circular arc of given length through (+-chord/2, 0), bulging to sign ``bulge``."""
    if length <= chord * (1 + 1e-9):
        return np.column_stack([np.linspace(-chord / 2, chord / 2, k), np.zeros(k)])
    lo, hi = 1e-9, 2 * math.pi - 1e-9  # central angle: chord = length * sin(a/2) / (a/2)
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if length * math.sin(mid / 2) / (mid / 2) > chord else (lo, mid)
    a = 0.5 * (lo + hi)
    radius = length / a
    t = np.linspace(-a / 2, a / 2, k)
    pts = np.column_stack([radius * np.sin(t), radius * (np.cos(t) - math.cos(a / 2))])
    return pts * [1, bulge]


def _profile(p_star: float, ratio: float):
    """The direct profile at P*, continued from the nearest solved P* below (a sweep costs
    a step per pressure, not a continuation from P* = 1e-3; cached per key)."""
    from tubenet_cli.physics.rods.warm import warm_solver

    return warm_solver(ratio).profile(p_star)


class RingSheets(tuple):
    """(stiff, soft) of :func:`tube_sheets` drawn from the rows of both sheets at once,
    with ``ring``: their outline ``concatenate([stiff, soft[::-1]])``, the same values
    (stiff and soft are views of it)."""

    ring: np.ndarray


def ring_sheets(x: np.ndarray, y: np.ndarray, w_eff: float, width: float) -> RingSheets | None:
    """:func:`profile_sheets` of the half profiles ``x``, ``y`` ((2, n): rows the + and
    the - sheet, units of W), the same bits: the same operations element by element on
    both sheets at once, the outline made once. None where the soft sheet's side is too
    close to call (the two sheets' mean heights within 1e-12): then ``profile_sheets``."""
    x_j, y_j = x[0, -1], y[0, -1]
    full_x = np.concatenate([-x[:, ::-1], x[:, 1:]], axis=1) * width
    full_y = (np.concatenate([y[:, ::-1], y[:, 1:]], axis=1) - y_j) * width
    stiff_mean, soft_mean = np.mean(full_y[0]), np.mean(full_y[1])
    if abs(soft_mean - stiff_mean) <= 1e-12 * (abs(soft_mean) + abs(stiff_mean)):
        return None
    if soft_mean < stiff_mean:  # put the soft sheet on +y (a product by -1: a negation)
        full_y = -full_y
    scale = w_eff / (2 * abs(x_j) * width) if x_j else 1.0
    n = full_x.shape[1]
    ring = np.empty((2 * n, 2))
    ring[:n, 0], ring[n:, 0] = full_x[0], full_x[1, ::-1]
    ring[:n, 1], ring[n:, 1] = full_y[0], full_y[1, ::-1]
    ring *= scale
    out = RingSheets((ring[:n], ring[n:][::-1]))
    out.ring = ring
    return out


def ring_sheets_many(
    rows: np.ndarray, w_eff: np.ndarray, width: np.ndarray
) -> list[RingSheets | None]:
    """:func:`ring_sheets` of many tubes' half profiles at once: ``rows`` (k, 4, n), each
    the x rows then the y rows of both sheets (``warm.SweepProfiles.shape``'s), with their
    W_eff and W (k,); the same operations element by element on the stacked rows (and
    the means over each row of the last axis, numpy's sum of that row), so each is the
    bits of :func:`ring_sheets` alone, None where it gives None."""
    k, _, n = rows.shape
    x, y = rows[:, :2], rows[:, 2:]
    x_j, y_j = x[:, 0, -1], y[:, 0, -1]
    wide = width[:, None, None]
    # each value of ring_sheets' full rows is one of these n (x W, (y - y_j) W), negated
    # or not: (-a) b is -(a b) exactly, so the products are made once a point, not twice
    across = (y - y_j[:, None, None]) * wide
    m = 2 * n - 1
    full_y = np.empty((k, 2, m))  # ring_sheets' full y rows, laid out as it lays them
    full_y[:, :, :n] = across[:, :, ::-1]
    full_y[:, :, n:] = across[:, :, 1:]
    means = np.mean(full_y, axis=2)  # the same rows: the same sums
    stiff_mean, soft_mean = means[:, 0], means[:, 1]
    close = np.abs(soft_mean - stiff_mean) <= 1e-12 * (np.abs(soft_mean) + np.abs(stiff_mean))
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.where(x_j != 0, w_eff / (2 * np.abs(x_j) * width), 1.0)[:, None, None]
    along = (x * wide) * scale  # ((x W) scale), the ring's x before its signs
    across *= scale  # (((y - y_j) W) scale)
    turned = soft_mean < stiff_mean  # the soft sheet on +y: those rows negated
    if turned.any():
        across[turned] = -across[turned]
    ring = np.empty((k, 2 * m, 2))
    for col, half in ((0, along), (1, across)):
        sign = np.negative if col == 0 else np.positive  # x: the mirrored half negated
        sign(half[:, 0, ::-1], out=ring[:, :n, col])  # the + sheet, then the - sheet reversed
        ring[:, n:m, col] = half[:, 0, 1:]
        ring[:, m : m + n - 1, col] = half[:, 1, :0:-1]
        sign(half[:, 1], out=ring[:, m + n - 1 :, col])
    out: list[RingSheets | None] = []
    for i in range(k):
        if close[i]:
            out.append(None)
            continue
        one = ring[i]
        sheets = RingSheets((one[:m], one[m:][::-1]))
        sheets.ring = one
        out.append(sheets)
    return out


def tube_sheets(tube: Tube, state: TubeState, profiles=None) -> tuple[np.ndarray, np.ndarray]:
    """(stiff, soft) sheet polylines of one tube in its own frame, m (soft on +y).

    ``profiles``: (P*, r) -> the profile to draw, if not the direct one (``_profile``):
    the roll-up of a dense sweep interpolates them (``physics.rods.warm.SweepProfiles``);
    where it gives both sheets' rows at once (``profiles.shape``), :func:`ring_sheets`.
    """
    sheets: tuple[np.ndarray, np.ndarray] | None = None
    if state.p_star > 0:
        try:
            source = _profile if profiles is None else profiles
            p_star = float(f"{state.p_star:.9g}")
            shape_of = getattr(source, "shape", None)
            shape = None if shape_of is None else shape_of(p_star, tube.ratio)
            if shape is not None:
                sheets = ring_sheets(shape[0], shape[1], state.w_eff, tube.width)
            if sheets is None:
                sheets = profile_sheets(source(p_star, tube.ratio), state.w_eff, tube.width)
        except Exception:  # noqa: BLE001 - fall back to arcs, the figure is indicative
            sheets = None
    if sheets is None:  # two arcs of length W on the chord W_eff
        sheets = (_arc(state.w_eff, tube.width, -1), _arc(state.w_eff, tube.width, +1))
    return sheets


def placed_sheets(design: Design, state: PressureState) -> list[tuple[np.ndarray, np.ndarray]]:
    """Every tube's (stiff, soft) sheets placed on the chain of chords, network frame, m."""
    vertices = state.chain.vertices
    out = []
    for tube, ts, a, b in zip(
        design.network.tubes, state.tubes, vertices[:-1], vertices[1:], strict=True
    ):
        stiff, soft = tube_sheets(tube, ts)
        mirror = -1.0 if ts.curl < 0 else 1.0
        d = (b - a) / np.linalg.norm(b - a)
        rot = np.array([[d[0], -d[1]], [d[1], d[0]]])
        centre = (a + b) / 2
        out.append(tuple((sheet * [1, mirror]) @ rot.T + centre for sheet in (stiff, soft)))
    return out  # type: ignore[return-value]


def _rolled(state: PressureState) -> bool:
    return state.self_contact is not None and state.self_contact.rolled


def _unreachable(state: PressureState, overlap: Overlap) -> list[str]:
    notes = []
    if state.chain.closed and state.self_contact is None:  # not solved: drawn passing through
        notes.append("closes on itself")
    if overlap.chain_crosses:
        notes.append("centre line crosses itself")
    if overlap.pairs:
        notes.append(f"tubes overlap ({len(overlap.pairs)} pairs)")
    return notes


def unreachable_notes(design: Design, state: PressureState) -> list[str]:
    """Why the predicted shape at ``state`` cannot be reached (tubes through each other), or []."""
    sections = placed_sheets(design, state)
    return _unreachable(state, find_overlaps(state.chain.vertices, sections, region=False))


def _mark_impossible(ax, state: PressureState, overlap: Overlap) -> str | None:
    """Red frame, red overlap areas and a note when the drawing is not a reachable shape."""
    notes = [n.replace("overlap (", "overlap (red, ") for n in _unreachable(state, overlap)]
    if not notes:
        return None
    region = overlap.region
    for poly in getattr(region, "geoms", [region]):
        if getattr(poly, "exterior", None) is not None and not poly.is_empty:
            x, y = poly.exterior.xy
            ax.fill(np.asarray(x) * 1e3, np.asarray(y) * 1e3, color="red", alpha=0.3, lw=0)
    for spine in ax.spines.values():
        spine.set_color("red")
        spine.set_linewidth(1.5)
    text = "NOT REACHABLE:\n" + "\n".join(notes)
    ax.set_xlabel(text, fontsize=7, color="red")
    return text


def _draw_network(ax, design: Design, state: PressureState) -> str | None:
    """Draw one panel; returns the 'not reachable' note, or None for a possible shape."""
    vertices = state.chain.vertices
    sections = placed_sheets(design, state)
    for stiff, soft in sections:
        for sheet, colour in ((stiff, STIFF_COLOUR), (soft, SOFT_COLOUR)):
            ax.plot(sheet[:, 0] * 1e3, sheet[:, 1] * 1e3, color=colour, lw=1.0)
    ax.plot(vertices[:, 0] * 1e3, vertices[:, 1] * 1e3, "o", ms=2, color=SEAM_COLOUR)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=7)
    ax.set_xlabel("across tubes (mm)", fontsize=7)
    note = _mark_impossible(ax, state, find_overlaps(vertices, sections))
    if _rolled(state):
        _mark_contacts(ax, state, labelled=note is None)
    title = f"{state.pressure / 1e3:.4g} kPa"
    ax.set_title(title, fontsize=9, color="red" if note else "black")
    return note


def _mark_contacts(ax, state: PressureState, labelled: bool = True) -> None:  # type: ignore[no-untyped-def]
    """A rolled network: a cross where capsules touch, and (``labelled``) what the panel shows."""
    sc = state.self_contact
    assert sc is not None
    for c in sc.contacts:
        d = c.point_b - c.point_a
        where = c.point_a + d * sc.radii[c.tube_a] / (sc.radii[c.tube_a] + sc.radii[c.tube_b])
        ax.plot(where[0] * 1e3, where[1] * 1e3, "x", ms=5, mew=1.5, color=CONTACT_COLOUR)
    if not labelled:  # the panel's note says why the drawing is not reached
        return
    ax.set_xlabel(
        f"across tubes (mm)\nrolled up: {len(sc.contacts)} contacts (x)",
        fontsize=7,
        color=CONTACT_COLOUR,
    )


def _key(ax) -> None:  # type: ignore[no-untyped-def]
    """The cross-sections' key: which line is which sheet, and the seams."""
    from matplotlib.lines import Line2D

    handles = [
        Line2D([], [], color=STIFF_COLOUR, lw=1.0, label="stiff sheet"),
        Line2D([], [], color=SOFT_COLOUR, lw=1.0, label="soft sheet"),
        Line2D([], [], color=SEAM_COLOUR, marker="o", ms=2, lw=0, label="seams"),
    ]
    ax.legend(handles=handles, fontsize=6, loc="best", frameon=False)


def _panels(states: tuple[PressureState, ...]) -> list[PressureState]:
    if len(states) <= MAX_PANELS:
        return list(states)
    picks = np.linspace(0, len(states) - 1, MAX_PANELS).round().astype(int)
    return [states[i] for i in picks]


def write_plot(prediction: NetworkPrediction, design: Design, path: str) -> None:
    """Draw the figure and save it to ``path`` (.svg or .png, by extension)."""
    fig = build_figure(prediction, design)
    save_figure(
        fig, path, dpi=130, metadata={"Date": None} if path.lower().endswith(".svg") else None
    )


def build_figure(prediction: NetworkPrediction, design: Design):
    """The matplotlib Figure (panels, response, L/L0); see the module docstring."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from tubenet_cli.network.predict import predict_network

    panels = _panels(prediction.states)
    fig = Figure(figsize=(3.2 * max(len(panels), 2) + 2.0, 9.5), layout="constrained")
    grid = fig.add_gridspec(3, max(len(panels), 2), height_ratios=[1.2, 1.0, 0.6])
    for i, state in enumerate(panels):
        ax = fig.add_subplot(grid[0, i])
        _draw_network(ax, design, state)
        if i == 0:
            ax.set_ylabel("normal to sheet, recto up (mm)", fontsize=7)
            _key(ax)
    top = max(prediction.pressures)
    contact = prediction.first_contact
    if contact is not None and contact < 3 * top:
        top = max(top, 1.5 * contact)
    sweep_p = np.concatenate([np.geomspace(top / 200, top, SWEEP_POINTS), prediction.pressures])
    sweep = predict_network(
        design,
        np.unique(sweep_p[sweep_p > 0]).tolist(),
        contact_model=prediction.contact_model,
        opening=False,  # the sweep draws shapes only: skip the contact opening angles
    )
    p_kpa = np.array(sweep.pressures) / 1e3
    ax_phi = fig.add_subplot(grid[1, :])
    zones = design.network.zones
    for zone, colour in zip(zones, PHI_COLOURS * len(zones), strict=False):
        i = zone.first_tube + zone.count // 2
        label = f" ({zone.name})" if len(zones) > 1 else ""
        free = [math.degrees(s.tubes[i].phi) for s in sweep.states]
        used = [math.degrees(min(s.tubes[i].phi_bottom, s.tubes[i].phi_top)) for s in sweep.states]
        (line,) = ax_phi.plot(p_kpa, used, lw=1.8, color=colour, label=f"φ at seams{label}")
        ax_phi.plot(
            p_kpa, free, "--", lw=1.0, color=line.get_color(), label=f"φ single tube{label}"
        )
    ax_phi.set_xlabel("pressure (kPa)")
    ax_phi.set_ylabel("junction angle φ (deg)")
    ax_k = ax_phi.twinx()
    ax_k.plot(
        p_kpa,
        [abs(s.chain.mean_curvature) for s in sweep.states],
        color="#3060c0",
        lw=2.0,
        label="|mean curvature κ|",
    )
    ax_k.plot(
        p_kpa,
        [max((abs(c) for c in s.chain.local_curvature), default=0.0) for s in sweep.states],
        ":",
        color="#3060c0",
        lw=1.2,
        label="largest local |κ|",
    )
    ax_k.plot(
        np.array(prediction.pressures) / 1e3,
        [abs(s.chain.mean_curvature) for s in prediction.states],
        "o",
        color="#3060c0",
        label="requested pressures",
    )
    ax_k.set_ylabel("curvature |κ| (1/m)", color="#3060c0")
    if contact is not None and contact <= top:
        ax_phi.axvline(contact / 1e3, color="red", ls=":", lw=1.2)
        ax_phi.annotate(
            f"first contact {contact / 1e3:.4g} kPa",
            (contact / 1e3, 0.02),
            xycoords=("data", "axes fraction"),
            color="red",
            fontsize=8,
            rotation=90,
            ha="right",
            va="bottom",
        )
    closing = next((s.pressure for s in sweep.states if s.chain.closed), None)
    rolling = next(
        (
            s.self_contact.first_pressure
            for s in prediction.states
            if s.self_contact is not None and s.self_contact.first_pressure is not None
        ),
        None,
    )
    if rolling is not None:  # tubes touch across the spiral from here: the sweep is unrolled
        closing = rolling if closing is None else min(closing, rolling)
    ax_l = fig.add_subplot(grid[2, :], sharex=ax_phi)
    shrink = [
        s.chain.shrink_ratio if closing is None or s.pressure < closing else np.nan
        for s in sweep.states
    ]
    label = "L/L0 (until the network closes)" if rolling is None else "L/L0 (until it rolls up)"
    ax_l.plot(p_kpa, shrink, color="#505050", lw=1.8, label=label)
    ax_l.set_ylabel("L/L0")
    ax_l.set_xlabel("pressure (kPa)")
    ax_phi.set_xlabel("")
    if closing is not None:
        colour = "red" if rolling is None else CONTACT_COLOUR
        for ax in (ax_phi, ax_l):
            ax.axvspan(closing / 1e3, p_kpa[-1], color=colour, alpha=0.08, lw=0)
        ax_l.axvline(closing / 1e3, color=colour, lw=1.0)
        text = (
            f"closes on itself at {closing / 1e3:.4g} kPa: beyond, no real shape"
            if rolling is None
            else f"rolls up from {closing / 1e3:.4g} kPa: the rolled shapes are drawn above"
        )
        ax_l.annotate(
            text,
            (closing / 1e3, 0.5),
            xycoords=("data", "axes fraction"),
            color=colour,
            fontsize=8,
            ha="left",
            va="center",
            xytext=(4, 0),
            textcoords="offset points",
        )
    handles = ax_phi.get_legend_handles_labels()
    more = ax_k.get_legend_handles_labels()
    last = ax_l.get_legend_handles_labels()
    fig.legend(
        handles[0] + more[0] + last[0],
        handles[1] + more[1] + last[1],
        fontsize=7,
        loc="outside right center",
    )
    fig.suptitle(f"{design.name}: predicted cross-sections and response", fontsize=10)
    return fig

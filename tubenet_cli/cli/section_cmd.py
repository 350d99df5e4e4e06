"""`tubenet section`: the cross-section of one tube over a range of pressures."""

from __future__ import annotations

import json
import math

import click

from tubenet_cli.cli.options import figure_option, output_option, wide_option
from tubenet_cli.cli.paths import CheckedCommand
from tubenet_cli.cli.values import BoundedFloat, check_count
from tubenet_cli.physics import SolverError, contact_onset, cross_section, section_curve

__all__ = ["COMMANDS", "section_command"]


RATIO = BoundedFloat("r", 1.0, 1e5)
"""r = B+/B-: the direct solver converges up to 1e5 (the table covers 1-1000)."""
P_STAR = BoundedFloat("P*", 1e-6, 1e4)
"""P* = P W^3/B+: from the solver's start (1e-6, below it the linear limit) to its verified 1e4."""
SEAM_RATIO = BoundedFloat("e_seam/W", 0.0, 0.5)


def _parse_range(text: str) -> list[float]:
    try:
        lo, hi, n = text.split(":")
        lo_f, hi_f, count = float(lo), float(hi), int(n)
    except ValueError as exc:
        raise click.BadParameter(
            f"expected LO:HI:N such as 1e-3:1e4:200, got {text!r}", param_hint="--p-star-range"
        ) from exc
    if count < 1:
        raise click.BadParameter("N must be >= 1", param_hint="--p-star-range")
    check_count(count, "P* values", "--p-star-range")
    for value in (lo_f, hi_f):
        if not (math.isfinite(value) and 1e-6 <= value <= 1e4):
            raise click.BadParameter(
                f"P* = {value:g} is outside the supported 1e-06 <= P* <= 10000",
                param_hint="--p-star-range",
            )
    if count == 1:
        return [lo_f]
    step = (math.log(hi_f) - math.log(lo_f)) / (count - 1)
    return [math.exp(math.log(lo_f) + k * step) for k in range(count)]


@click.command("section", cls=CheckedCommand)
@click.option(
    "--ratio", "-r", type=RATIO, required=True, help="stiffness ratio r = B+/B- (1 to 1e5)"
)
@click.option(
    "--p-star",
    "p_stars",
    type=P_STAR,
    multiple=True,
    help="P* = P W^3/B+, 1e-6 to 1e4 (repeatable)",
)
@click.option("--p-star-range", help="log-spaced LO:HI:N, e.g. 1e-3:1e4:200")
@click.option(
    "--contact",
    is_flag=True,
    help="identical neighbours: contact onset, and the rod model with contact (keys "
    "in_contact, phi_with_contact, w_eff/h_eff_with_contact, contact_length over W, "
    "contact_force in B+/W^2 per unit tube length; from the contact table inside "
    "its range, solved directly outside it or with --direct, --stiffness or --plot)",
)
@click.option(
    "--seam-ratio",
    type=SEAM_RATIO,
    default=0.0,
    show_default=True,
    help="e_seam / W, 0 to 0.5 (with --contact)",
)
@click.option(
    "--stiffness",
    is_flag=True,
    help="add the rotational stiffness K_eff* = dM*/dphi (B+/W); with --contact also "
    "stiffness_with_contact and the contact opening angle (rad)",
)
@figure_option("--plot", "plot_path", "plot", "SVG or PNG figure")
@click.option("--json", "as_json", is_flag=True, help="print a JSON list instead of a table")
@click.option(
    "--direct",
    is_flag=True,
    help="solve every point (and with --contact every contact point) instead of reading the tables",
)
@wide_option("one table however wide (default: fit the terminal)")
@output_option(
    "output",
    ("json", "text"),
    "text",
    "write to FILE: .json gives JSON, else the table (plain, 100 columns)",
)
def section_command(
    ratio,
    p_stars,
    p_star_range,
    contact,
    seam_ratio,
    stiffness,
    plot_path,
    as_json,
    direct,
    wide,
    output,
) -> None:
    """Junction angle, effective width and height of a tube cross-section (Supp. C).

    \b
      tubenet section --ratio 10 --p-star 0.1 --p-star 100
      tubenet section --ratio 2 --p-star-range 1e-3:1e4:200 --json
    """
    from tubenet_cli.cli.common import emit, output_format

    fmt = output_format(output, as_json, False)
    if fmt == "csv":
        raise click.UsageError("section writes a table or JSON: use a .json or .txt file name")
    points = list(p_stars) + (_parse_range(p_star_range) if p_star_range else [])
    if not points:
        raise click.UsageError("give --p-star (repeatable) or --p-star-range")
    check_count(len(points), "P* values", "--p-star")
    if seam_ratio and not contact:
        raise click.UsageError("--seam-ratio sets the seam of --contact: add --contact or drop it")
    need_profile = plot_path is not None
    try:
        if direct or need_profile:
            # the contact margin is read only by the contact keys, the stiffness by its own
            # keys and by the contact curve's free points
            sections = section_curve(
                points, ratio, profile=need_profile, margin=contact, stiffness=stiffness or contact
            )
        else:
            from tubenet_cli.cli.progress import progress

            sections = []
            with progress("cross-sections", len(points), 2000) as update:
                for k, p in enumerate(points):
                    sections.append(cross_section(p, ratio))
                    update(k + 1)
        onset = contact_onset(ratio, seam_ratio, direct=direct) if contact else None
        contacts = None
        if contact:
            from tubenet_cli.physics.contact.curve import contact_curve  # scipy.sparse: lazily

            # the contact table answers unless asked for --direct, --stiffness (opening angles)
            # or --plot (the rods); outside it, solved directly
            contacts = contact_curve(points, ratio, seam_ratio, opening=stiffness, free=sections,
                                     table=not (direct or stiffness or need_profile))  # fmt: skip
    except (SolverError, ValueError) as exc:
        raise click.ClickException(str(exc)) from None
    if plot_path:
        from tubenet_cli.io import save_figure
        from tubenet_cli.physics.rods.section_plot import write_section_plot

        write_section_plot(lambda fig: save_figure(fig, plot_path), sections, ratio, contacts)
        from tubenet_cli.cli.common import wrote

        wrote(f"wrote {plot_path}")
    rows = []
    for k, s in enumerate(sections):
        row: dict[str, object] = {
            "ratio": s.ratio, "p_star": s.p_star, "phi": s.phi, "w_eff": s.w_eff,
            "h_eff": s.h_eff, "kappa0": s.kappa0, "regime": s.regime, "source": s.source,
            # units in the keys (README); phi, w_eff, h_eff, kappa0 kept for one release
            "phi_rad": s.phi, "phi_deg": math.degrees(s.phi), "w_eff_over_w": s.w_eff,
            "h_eff_over_w": s.h_eff, "kappa0_w": s.kappa0,
        }  # fmt: skip
        if s.source == "direct":  # solver diagnostics
            row["diagnostics"] = {
                "residual": s.residual, "nodes": s.nodes, "continuation_steps": s.steps,
                "newton_iterations": s.newton_iterations,
            }  # fmt: skip
        if stiffness:
            row["stiffness"] = s.stiffness
        if contacts is not None:
            row["contact_margin"] = s.contact_margin
            row["contact_p_star"] = onset.p_star if onset else None
            row["contact_phi"] = onset.phi if onset else None
            row["contact_phi_rad"] = row["contact_phi"]
            row.update(_contact_keys(contacts[k], stiffness))
        rows.append(row)
    if fmt == "json":
        emit(json.dumps(rows, indent=1) + "\n", output)
        return
    emit(_table_text(rows, ratio, contact, onset, seam_ratio, stiffness, output, wide), output)


def _contact_keys(c, stiffness: bool) -> dict:
    """JSON keys of the rod model with contact (issue 9 contract), full precision."""
    out = {
        "in_contact": c.in_contact,
        "contact_kind": c.kind,
        "phi_with_contact": c.phi,
        "w_eff_with_contact": c.w_eff,
        "h_eff_with_contact": c.h_eff,
        "kappa0_with_contact": c.kappa0,
        "contact_length": c.contact_length,
        "contact_force": c.contact_force,
        "contact_source": c.source,
    }
    if stiffness:
        out["stiffness_with_contact"] = c.stiffness
        out["contact_opening_angle"] = c.opening_angle
        out["contact_opening_torque"] = c.opening_torque
    if c.in_contact and c.source == "direct":  # solver diagnostics
        out["contact_diagnostics"] = {
            "residual": c.residual, "nodes": c.nodes, "penetration": c.penetration,
            "junction_t_sum": c.junction_t, "onset_p_star": c.onset_p_star,
            "end_forces": list(c.end_forces),
        }  # fmt: skip
    return out


def _table_text(rows, ratio, contact, onset, seam_ratio, stiffness, output, wide) -> str:
    """The table (split to fit the destination's width) and the contact-onset line."""
    from tubenet_cli.cli.tables import destination, render
    from tubenet_cli.table_spec import TableSpec

    headers = ["P*", "φ\n(deg)", "W_eff/W", "H_eff/W", "κ0·W", "regime"]
    if stiffness:
        headers.append("K_eff*\n(B+/W)")
    if contact:
        headers += ["contact", "φ_c\n(deg)", "W_eff,c/W", "H_eff,c/W", "L_c/W", "F_c\n(B+/W²)"]
        if stiffness:
            headers += ["K_c*\n(B+/W)", "open\n(deg)"]
    cells = []
    for r in rows:
        row = [f"{r['p_star']:.4g}", f"{math.degrees(r['phi']):.4f}", f"{r['w_eff']:.5f}",
               f"{r['h_eff']:.5f}", f"{r['kappa0']:.5f}", r["regime"]]  # fmt: skip
        if stiffness:
            row.append(f"{r['stiffness']:.4f}")
        if contact:
            row += [r["contact_kind"], f"{math.degrees(r['phi_with_contact']):.4f}",
                    f"{r['w_eff_with_contact']:.5f}", f"{r['h_eff_with_contact']:.5f}",
                    f"{r['contact_length']:.4f}", f"{r['contact_force']:.4g}"]  # fmt: skip
            if stiffness:
                row.append(f"{r['stiffness_with_contact']:.4f}")
                angle = r["contact_opening_angle"]
                row.append("-" if angle is None else f"{math.degrees(angle):.3f}")
        cells.append(tuple(row))
    spec = TableSpec(
        f"cross-section, r = B+/B- = {ratio:g}",
        tuple(headers),
        tuple(cells),
        keys=1,
        left=(5, headers.index("contact")) if contact else (5,),
    )
    lines = []
    if contact:
        if onset is None:
            lines.append(f"contact onset (e_seam/W = {seam_ratio:g}): none for P* <= 1e4")
        else:
            lines.append(
                f"contact onset (e_seam/W = {seam_ratio:g}): P* = {onset.p_star:.5g}, "
                f"φ = {math.degrees(onset.phi):.3f} deg"
            )
    return render([spec], destination(output, wide), lines)


COMMANDS = [section_command]

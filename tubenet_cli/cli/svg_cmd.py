"""``tubenet svg``: the seam pattern as an SVG drawing, true to scale (mm)."""

from __future__ import annotations

import io

import click

from tubenet_cli.cli.common import checked_pattern_or_exit, emit, load_or_exit, wrote
from tubenet_cli.cli.options import output_option
from tubenet_cli.cli.paths import CheckedCommand, InputPath
from tubenet_cli.fabrication.svg import LAYERS

__all__ = ["COMMANDS", "svg_command"]

_LAYER_HELP = "Write only this layer: " + ", ".join(f"{k} ({v})" for k, v in LAYERS.items()) + "."


@click.command("svg", cls=CheckedCommand)
@click.argument("design_file", type=InputPath("design file"))
@output_option("SVG", ("svg",), "svg", "Write to FILE (.svg) instead of stdout.")
@click.option("--layer", type=click.Choice(list(LAYERS)), help=_LAYER_HELP)
def svg_command(design_file: str, output: str | None, layer: str | None) -> None:
    """Write the seam pattern of DESIGN_FILE as SVG (1 user unit = 1 mm).

    \b
    Inkscape layers: seams to weld (centre lines stroked at the seam width),
    outline to cut, patches recto, patches verso, registration marks, the
    zero mark (the design's 0,0, where the G-code job starts the iron), and a
    10 mm scale bar with the title block (design name, recto and verso sheets).
    Seen from the iron, design y axis pointing up the page.
      tubenet svg my-gripper.yaml -o my-gripper.svg
      tubenet svg my-gripper.yaml --layer patches-recto > patches.svg

    The airtightness checks run first: a design with errors (trapped air
    pocket, narrow channel, crossing seams, off the bed...) is refused with
    exit status 1 and nothing is written.
    """
    from tubenet_cli.design.radial import is_radial_file
    from tubenet_cli.fabrication.svg import write_svg

    if is_radial_file(design_file):  # network.layout: radial (issue 26)
        from tubenet_cli.cli.radial_cmds import radial_svg

        return radial_svg(design_file, output, layer)
    design = load_or_exit(design_file)
    pattern = checked_pattern_or_exit(design, "SVG")
    buffer = io.StringIO()
    notes = (
        f"recto (top, facing the iron): {design.recto.name}",
        f"verso (bottom, on the bed): {design.verso.name}",
    )
    write_svg(buffer, pattern, layers=[layer] if layer else None, title=design.name, notes=notes)
    emit(buffer.getvalue(), output)
    if output:
        wrote(f"wrote {output}")


COMMANDS = [svg_command]

"""`tubenet gcode`: RepRapFirmware G-code that heat-seals the design's seams."""

from __future__ import annotations

import click

from tubenet_cli.cli.common import checked_or_exit, load_or_exit, warn, write_files, wrote
from tubenet_cli.cli.options import output_option
from tubenet_cli.cli.paths import CheckedCommand, InputPath, OutputPath

__all__ = ["gcode_command", "write_job", "COMMANDS"]


@click.command("gcode", cls=CheckedCommand)
@click.argument("design_file", type=InputPath("design file"))
@output_option(
    "G-code",
    ("gcode",),
    "gcode",
    "Write the G-code to FILE (atomically) instead of stdout; with --preview, both or"
    " neither are written.",
)
@click.option(
    "--preview",
    type=OutputPath(
        "preview", ("svg", "png"), None, allow_dash=False, names="an .svg or a .png file"
    ),
    default=None,
    metavar="FILE.svg|FILE.png",
    help="Also draw the strokes (solid, numbered) and travel moves (dashed): .svg true to "
    "scale (mm), .png an image with mm axes.",
)
def gcode_command(design_file: str, output: str | None, preview: str | None) -> None:
    """Write Duet/RepRapFirmware G-code that seals DESIGN_FILE.

    \b
    stdout carries only the G-code; the summary goes to stderr:
      tubenet gcode my-gripper.yaml > my-gripper.gcode
      tubenet gcode my-gripper.yaml -o my-gripper.gcode --preview path.svg
    """
    kind = None
    if preview is not None:
        kind = preview.lower().rsplit(".", 1)[-1] if "." in preview else ""
        if kind not in ("svg", "png"):
            raise click.BadParameter(
                f"{preview}: the preview is an .svg or a .png file", param_hint="--preview"
            )
    from tubenet_cli.design.radial import is_radial_file

    if is_radial_file(design_file):  # network.layout: radial (issue 26)
        from tubenet_cli.cli.radial_cmds import radial_gcode

        return radial_gcode(design_file, output, preview, kind)
    design = load_or_exit(design_file)
    checked = checked_or_exit(design, "G-code")  # the same checks as `tubenet validate`
    plan, text = checked.plan, checked.gcode
    assert plan is not None and text is not None  # no errors: planned and written
    write_job(design.name, plan, text, output, preview, kind)


def write_job(name: str, plan, text: str, output: str | None, preview: str | None,
              kind: str | None) -> None:  # fmt: skip
    """Render the preview (``kind`` "svg" or "png"), write the G-code and it, every file or
    none (io.write_all; stdout after them), and the job's summary on stderr."""
    from tubenet_cli.fabrication.gcode import format_duration
    from tubenet_cli.fabrication.preview import preview_svg

    image: str | bytes | None = None
    if kind == "svg":
        image = preview_svg(plan, title=f"{name}: toolpath")
    elif kind == "png":
        from tubenet_cli.fabrication.preview_png import preview_png

        image = preview_png(plan, title=name)
    files: list[tuple[str, str | bytes]] = []  # every output computed: now write them all
    if image is not None and preview is not None:
        files.append((preview, image))
    write_files(files, (text, output))
    warn(
        f"{name}: {len(plan.strokes)} strokes x {plan.settings.passes} pass(es), "
        f"sealing {plan.seal_length:.0f} mm, travel {plan.travel_length:.0f} mm, "
        f"estimated {format_duration(plan.estimated_time)}"
    )
    if output:
        wrote(f"wrote {output}" + (f" and {preview}" if preview else ""))


COMMANDS = [gcode_command]

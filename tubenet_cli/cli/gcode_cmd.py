"""`tubenet gcode`: RepRapFirmware G-code that heat-seals the design's seams."""

from __future__ import annotations

import os
import sys

import click

from tubenet_cli.cli.common import checked_or_exit, load_or_exit, warn

__all__ = ["gcode_command", "COMMANDS"]


def _write_all(outputs: list[tuple[str, str | bytes]]) -> None:
    """Write every ``(path, data)`` or none: all to temporary files, then all renamed.

    A path that exists and is not a regular file (``/dev/null``) is written in
    place, last. On any failure the temporary files are removed and the
    targets are left as they were; the error names the file.
    """
    import tempfile

    staged: list[tuple[str, str]] = []
    direct: list[tuple[str, str | bytes]] = []
    current = ""
    try:
        for path, data in outputs:
            current = path
            if os.path.exists(path) and not os.path.isfile(path):
                direct.append((path, data))
                continue
            folder = os.path.dirname(os.path.abspath(path))
            fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.", dir=folder)
            staged.append((tmp, path))
            with os.fdopen(fd, "wb" if isinstance(data, bytes) else "w") as handle:
                handle.write(data)
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
        for tmp, path in staged:
            current = path
            os.replace(tmp, path)
        for path, data in direct:
            current = path
            with open(path, "wb" if isinstance(data, bytes) else "w") as handle:
                handle.write(data)
    except OSError as error:
        for tmp, _ in staged:
            if os.path.exists(tmp):
                os.unlink(tmp)
        raise click.ClickException(f"cannot write {current}: {error.strerror or error}") from None


@click.command("gcode")
@click.argument("design_file", type=click.Path(exists=True, dir_okay=False))
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    default=None,
    help="Write the G-code to FILE (atomically) instead of stdout; with --preview, both or"
    " neither are written.",
)
@click.option(
    "--preview",
    type=click.Path(dir_okay=False),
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
    from tubenet_cli.fabrication.gcode import format_duration
    from tubenet_cli.fabrication.preview import preview_svg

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
    image: str | bytes | None = None
    if kind == "svg":
        image = preview_svg(plan, title=f"{design.name}: toolpath")
    elif kind == "png":
        from tubenet_cli.fabrication.preview_png import preview_png

        image = preview_png(plan, title=design.name)
    files: list[tuple[str, str | bytes]] = []  # every output computed: now write them all
    if image is not None and preview is not None:
        files.append((preview, image))
    to_stdout = output is None or output == "-"
    if not to_stdout:
        assert output is not None
        files.append((output, text))
    _write_all(files)  # nothing, or every file; the G-code goes to stdout only after it
    if to_stdout:
        sys.stdout.write(text)
        sys.stdout.flush()
    warn(
        f"{design.name}: {len(plan.strokes)} strokes x {plan.settings.passes} pass(es), "
        f"sealing {plan.seal_length:.0f} mm, travel {plan.travel_length:.0f} mm, "
        f"estimated {format_duration(plan.estimated_time)}"
    )
    if output:
        warn(f"wrote {output}" + (f" and {preview}" if preview else ""))


COMMANDS = [gcode_command]

"""`tubenet rig-macros`: the pause, resume, cancel and stop macros for the rig's /sys folder."""

from __future__ import annotations

import os

import click

from tubenet_cli.cli.common import load_or_exit, warn, wrote
from tubenet_cli.cli.paths import CheckedCommand, InputPath

__all__ = ["rig_macros_command", "COMMANDS"]


@click.command("rig-macros", cls=CheckedCommand)
@click.argument("directory", type=click.Path(file_okay=False))
@click.argument("design_file", required=False, type=InputPath("design file"))
def rig_macros_command(directory: str, design_file: str | None) -> None:
    """Write pause.g, resume.g, cancel.g and stop.g for the rig into DIRECTORY.

    \b
    Copy them to the Duet's /sys folder: every tubenet G-code job expects
    them (its header says so). Without them RRF leaves the iron where a
    pause stopped it, hot on the sheets, and a cancel may leave it heating.
    The heights, speeds and tool come from DESIGN_FILE's rig (the defaults
    without one):
      tubenet rig-macros sys my-gripper.yaml
    """
    from tubenet_cli.design.layout import Rig
    from tubenet_cli.fabrication.rrf_macros import rig_macros
    from tubenet_cli.io import write_atomic

    if design_file is None:
        from tubenet_cli.design.schema import RigSpec

        spec = RigSpec()
        rig = Rig(**{k: getattr(spec, k) for k in Rig.__dataclass_fields__ if k != "given"})
        name = "tubenet defaults"
    else:
        from tubenet_cli.design.loader import locate_problems
        from tubenet_cli.fabrication.rig_limits import rig_problems

        design = load_or_exit(design_file)
        problems = locate_problems(rig_problems(design))
        for problem in problems:
            warn(str(problem))
        if any(p.severity == "error" for p in problems):
            warn(f"{design.source}: rig errors; no macros written")
            raise SystemExit(1)
        rig, name = design.rig, design.name
    macros = rig_macros(rig, name)  # every text first: nothing is written if this fails
    try:
        os.makedirs(directory, exist_ok=True)
        for file, text in macros.items():
            write_atomic(os.path.join(directory, file), text)
    except OSError as error:
        raise click.ClickException(
            f"cannot write {error.filename or directory}: {error.strerror or error}"
        ) from None
    wrote(f"wrote {', '.join(os.path.join(directory, f) for f in macros)}: copy them to /sys")


COMMANDS = [rig_macros_command]

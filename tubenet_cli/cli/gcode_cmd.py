"""`tubenet gcode` (being built: this placeholder is replaced by its real module)."""

import click


@click.command("gcode")
def gcode_command() -> None:
    """Not built yet."""
    raise click.ClickException("tubenet gcode is not built yet")


COMMANDS = [gcode_command]

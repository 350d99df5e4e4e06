"""`tubenet section` (being built: this placeholder is replaced by its real module)."""

import click


@click.command("section")
def section_command() -> None:
    """Not built yet."""
    raise click.ClickException("tubenet section is not built yet")


COMMANDS = [section_command]

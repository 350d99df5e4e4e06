"""`tubenet svg` (being built: this placeholder is replaced by its real module)."""

import click


@click.command("svg")
def svg_command() -> None:
    """Not built yet."""
    raise click.ClickException("tubenet svg is not built yet")


COMMANDS = [svg_command]

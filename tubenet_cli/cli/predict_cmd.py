"""`tubenet predict` (being built: this placeholder is replaced by its real module)."""

import click


@click.command("predict")
def predict_command() -> None:
    """Not built yet."""
    raise click.ClickException("tubenet predict is not built yet")


COMMANDS = [predict_command]

"""``python -m tubenet_cli`` and the ``tubenet`` console script (``[project.scripts]``)."""

import gc


def run() -> None:
    """:func:`tubenet_cli.cli.run` with the cyclic collector off from the first import.

    ``cli.run`` switches the collector off for the command (docs/development.md,
    "Start-up"), but importing click and the command table before it ran the collector's
    young passes over every object they allocate (1.5 ms of each command); here nothing
    is imported before it is off.
    """
    gc.disable()
    from tubenet_cli.cli import run as cli_run

    cli_run()


if __name__ == "__main__":
    run()

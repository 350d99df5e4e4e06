"""The ``tubenet`` command line: a thin click layer over the core library.

Each sub-command lives in its own module and turns options into one core
call. Only this package imports click and rich. stdout carries only the
requested output; messages, progress and warnings go to stderr.
"""

from __future__ import annotations

import gc
import os
import sys

import click

from tubenet_cli import __version__
from tubenet_cli.cli.lazy import LazyCommand, LazyGroup

__all__ = ["COMMANDS", "main", "run"]

_PKG = "tubenet_cli.cli"

COMMANDS = (
    # one line per sub-command: name, "module:attribute", the first paragraph of its help
    # (listed by `tubenet --help` without importing the module)
    LazyCommand("validate", f"{_PKG}.authoring_cmds:validate_command",
                "Check design files: schema, physics sanity, airtightness, rig plausibility."),
    LazyCommand("schema", f"{_PKG}.authoring_cmds:schema_command",
                "Print the JSON Schema of the design format (for editors and CI)."),
    LazyCommand("init", f"{_PKG}.authoring_cmds:init_command",
                "Write NAME.yaml, a commented starter design that validates."),
    LazyCommand("materials", f"{_PKG}.authoring_cmds:materials_command",
                "List the material library (B with its uncertainty, thickness, source)."),
    LazyCommand("section", f"{_PKG}.section_cmd:section_command",
                "Junction angle, effective width and height of a tube cross-section (Supp. C)."),
    LazyCommand("predict", f"{_PKG}.predict_cmd:predict_command",
                "Predict the inflated network: per tube P*, phi, W_eff, H_eff; curvature, radius,"
                " shrink ratio L/L0, helix figures, contact and seam stiffness; and the design's"
                " targets (wanted, achieved, margin, ok; `targets` in --json)."),
    LazyCommand("design", f"{_PKG}.design_cmd:design_command",
                "Find values for the free parameters of GOAL_FILE that meet its targets."),
    LazyCommand("svg", f"{_PKG}.svg_cmd:svg_command",
                "Write the seam pattern of DESIGN_FILE as SVG (1 user unit = 1 mm)."),
    LazyCommand("gcode", f"{_PKG}.gcode_cmd:gcode_command",
                "Write Duet/RepRapFirmware G-code that seals DESIGN_FILE."),
    LazyCommand("rig-macros", f"{_PKG}.rig_cmd:rig_macros_command",
                "Write pause.g, resume.g, cancel.g and stop.g for the rig into DIRECTORY."),
    LazyCommand("load", f"{_PKG}.load_cmd:load_command",
                "The network at a pressure under an end force: span, extension, seam turns,"
                " contact opening, linear stiffness, B_eff (Supp. F), work, lifter stroke."),
    LazyCommand("measure", f"{_PKG}.measure_cmd:measure_group",
                "Measure a sheet's bending stiffness B and write a material entry."),
)  # fmt: skip


@click.group(
    cls=LazyGroup,
    lazy_commands=COMMANDS,
    context_settings={"help_option_names": ["-h", "--help"]},
)
@click.version_option(__version__, prog_name="tubenet")
def main() -> None:
    """Design heat-sealed inflatable tube networks: predict, draw, weld.

    \b
    Typical session:
      tubenet init my-gripper            # commented starter design
      tubenet validate my-gripper.yaml   # schema + physics + airtightness checks
      tubenet predict my-gripper.yaml    # inflated shape at the design pressures
      tubenet svg my-gripper.yaml -o my-gripper.svg
      tubenet gcode my-gripper.yaml > my-gripper.gcode
    """


def run() -> None:
    """Console entry point: ``main`` with a last guard against tracebacks.

    Design problems and I/O failures exit 1 with their messages; an unexpected exception is
    reported in one line (set TUBENET_DEBUG=1 for the traceback) and exits 70.
    """
    # pydantic looks for plugins in every installed distribution's entry points when it
    # builds the first model (30-40 ms of each command that reads a design); the design
    # schema uses none. An explicit PYDANTIC_DISABLE_PLUGINS (even empty) is respected.
    os.environ.setdefault("PYDANTIC_DISABLE_PLUGINS", "__all__")
    # OpenBLAS (numpy's and scipy's) starts one thread per core when numpy is imported:
    # 0.1 s of CPU per command for nothing, the linear algebra here being small (banded
    # LAPACK, dense systems of a few dozen unknowns). Set before numpy is imported; an
    # explicit OPENBLAS_NUM_THREADS is respected (docs/development.md, "Start-up").
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    # One command is one short process that allocates many long-lived objects (the modules
    # at start-up, a toolpath's moves) and next to no cyclic garbage: the cyclic collector's
    # passes re-scanned all of them (20 ms of `validate`, 0.2 s of a 1000-tube `svg`, 2.6 s
    # of a 5000-tube one). Reference counting still frees everything; peak memory measured
    # unchanged (docs/development.md, "Start-up").
    gc.disable()
    try:
        main(standalone_mode=True)
    except OSError as error:  # an output that cannot be written, a full disk...
        where = f"{error.filename}: " if error.filename else ""
        click.echo(f"tubenet: {where}{error.strerror or error}", err=True)
        sys.exit(1)
    except Exception as error:  # noqa: BLE001 - the last guard of the CLI
        # DesignError imported only when something failed (its module and its dataclass:
        # about 1 ms of every command that reads no design)
        from tubenet_cli.design.errors import DesignError

        if isinstance(error, DesignError):
            for problem in error.problems:
                click.echo(str(problem), err=True)
            sys.exit(1)
        if os.environ.get("TUBENET_DEBUG"):
            raise
        click.echo(f"tubenet: internal error: {type(error).__name__}: {error}", err=True)
        click.echo("set TUBENET_DEBUG=1 for the traceback and please report it", err=True)
        sys.exit(70)
    finally:
        # At exit the interpreter runs one more full collection, collector disabled or not,
        # over every object left: 10-15 ms of each command. Frozen objects are skipped (the
        # process's memory goes back to the system at exit anyway; atexit handlers still
        # run; docs/development.md, "Start-up").
        gc.freeze()

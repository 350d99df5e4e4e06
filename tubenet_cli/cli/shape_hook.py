"""The 3-D outputs of ``tubenet predict``: ``--export`` (mesh file) and ``--plot-3d`` (view)."""

from __future__ import annotations

import os

import click

from tubenet_cli.cli.common import write_file, wrote

__all__ = ["check_shape_options", "write_shapes"]

_VIEW_FORMATS = {".png": "png", ".svg": "svg"}


def _ext(path: str) -> str:
    return os.path.splitext(path)[1].lower()


def check_shape_options(export_file: str | None, plot3d_file: str | None) -> None:
    """Refuse unknown extensions before any work is done."""
    if export_file:  # (the 3-D module imported only when a mesh is asked for: 1 ms)
        from tubenet_cli.network.surface import EXPORT_FORMATS

    if export_file and _ext(export_file) not in EXPORT_FORMATS:
        raise click.BadParameter(
            f"{export_file!r}: the 3-D format comes from the extension: .glb, .stl or .obj",
            param_hint="--export",
        )
    if plot3d_file and _ext(plot3d_file) not in _VIEW_FORMATS:
        raise click.BadParameter(
            f"{plot3d_file!r}: the 3-D view is written as .png or .svg", param_hint="--plot-3d"
        )


def write_shapes(prediction, design, export_file: str | None, plot3d_file: str | None) -> None:  # type: ignore[no-untyped-def]
    """Build the surface at the export pressure and write the requested files (atomically)."""
    if not (export_file or plot3d_file):
        return
    from tubenet_cli.network.surface import EXPORT_FORMATS, EXPORT_UNITS, export_bytes, tube_meshes
    from tubenet_cli.network.watertight import network_surface

    states = prediction.states
    if export_file and len(states) != 1:
        raise click.UsageError(
            f"--export writes one shape: give exactly one --pressure (got {len(states)} pressures)"
        )
    state = states[-1]
    if state.pressure <= 0:
        raise click.UsageError("the 3-D shape needs a pressure above 0")
    from tubenet_cli.network.view3d import view_points
    from tubenet_cli.physics import SolverError

    tubes = len(design.network.tubes)
    try:
        meshes = tube_meshes(design, state, view_points(tubes)) if plot3d_file else []
        surface = network_surface(design, state) if export_file else None
    except SolverError as error:
        raise click.ClickException(f"the cross-section profile failed: {error}") from None
    except ValueError as error:
        raise click.ClickException(f"the 3-D surface cannot be joined: {error}") from None
    kpa = f"{state.pressure / 1e3:.4g} kPa"
    if export_file:
        file_type = EXPORT_FORMATS[_ext(export_file)]
        assert surface is not None
        write_file(export_file, export_bytes(surface, file_type))
        units = "metres" if EXPORT_UNITS[file_type] == "m" else "millimetres"
        wrote(f"wrote {export_file} ({tubes} tubes at {kpa}, one closed surface, {units})")
    if plot3d_file:
        from tubenet_cli.network.plot import unreachable_notes
        from tubenet_cli.network.view3d import render_3d

        title = f"{design.name} at {kpa}"
        notes = unreachable_notes(design, state)
        view = render_3d(meshes, title, _VIEW_FORMATS[_ext(plot3d_file)], unreachable=notes)
        write_file(plot3d_file, view)
        note = "" if len(states) == 1 else " (the highest pressure)"
        wrote(f"wrote {plot3d_file}: 3-D view at {kpa}{note}")

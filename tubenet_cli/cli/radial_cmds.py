"""The radial layout (``network.layout: radial``) in ``validate``, ``predict``, ``svg``, ``gcode``.

Each strip command hands a radial file to the function here of the same
name; options mean the same. Errors print as ``file:line:col: key: message``
on stderr (exit 1) and nothing is written.
"""

from __future__ import annotations

import io
import json
import os

import click

from tubenet_cli.cli.common import emit, output_format, warn, write_file
from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.radial import RadialDesign, is_radial_file

__all__ = [
    "is_radial_file",
    "radial_check",
    "radial_predict",
    "radial_svg",
    "radial_gcode",
]


def _fabrication(design: RadialDesign, text: bool):
    from tubenet_cli.design.loader import locate_problems
    from tubenet_cli.fabrication.radial_preflight import radial_preflight

    result = radial_preflight(design, text=text)
    return result, locate_problems(list(result.problems))


def radial_check(path: str, targets: bool = False) -> tuple[list[Problem], tuple]:
    """Every problem of a radial design file and its free parameters (as ``check_file``).

    The loader's problems, the fabrication checks', and with ``targets`` one error
    per missed target. A goal is checked with the representative value of each free
    parameter (``design.goal.default_values``).
    """
    from tubenet_cli.design.free import substitute
    from tubenet_cli.design.goal import default_values, read_goal
    from tubenet_cli.design.radial import load_radial_data

    try:
        goal = read_goal(path)
        data = substitute(goal.data, goal.free, default_values(goal)) if goal.free else goal.data
        design, warnings = load_radial_data(data, goal.positions, goal.source)
    except DesignError as error:
        return error.problems, ()
    if goal.free:
        return [], goal.free
    problems = warnings + _fabrication(design, text=False)[1]
    if targets and design.strip.targets:
        from tubenet_cli.intent.radial_targets import cone_targets
        from tubenet_cli.intent.target_report import missed_problems

        problems += missed_problems(cone_targets(design), goal)
    return problems, ()


def _load_or_exit(path: str, model_range_errors: bool = False) -> RadialDesign:
    """The design, its warnings on stderr; on errors print them and exit 1.

    With ``model_range_errors`` (``predict``) stiffness outside the cross-section
    model is an error, as for strips (``common.load_or_exit``).
    """
    from tubenet_cli.cli.common import loaded_or_exit
    from tubenet_cli.design.radial import load_radial

    return loaded_or_exit(load_radial, path, model_range_errors)


def _checked_or_exit(design: RadialDesign, what: str, text: bool):
    from tubenet_cli.cli.common import problems_or_exit

    result, problems = _fabrication(design, text)
    problems_or_exit(design.source, problems, what)
    return result


def radial_predict(
    design_file: str,
    pressures: list[float] | None,
    options: dict,
) -> None:
    """``tubenet predict`` of a radial design: table, JSON or CSV; plot; 3-D export."""
    from tubenet_cli.cli.tables import destination, render
    from tubenet_cli.network.cone import predict_cone
    from tubenet_cli.network.cone_report import cone_csv, cone_dict, cone_tables
    from tubenet_cli.physics import SolverError

    output = options.get("output")
    fmt = output_format(output, options.get("as_json", False), options.get("as_csv", False))
    design = _load_or_exit(design_file, model_range_errors=True)
    from tubenet_cli.fabrication.preflight import as_warnings

    for problem in as_warnings(_fabrication(design, text=False)[1]):
        warn(str(problem))
    chosen = pressures if pressures is not None else list(design.pressures)
    export_file, plot3d = options.get("export_file"), options.get("plot3d_file")
    if export_file and len(chosen) != 1:
        raise click.UsageError(
            f"--export writes one shape: give exactly one --pressure (got {len(chosen)} pressures)"
        )
    try:
        prediction = predict_cone(
            design,
            chosen,
            contact_model=options.get("contact_model", "rod"),
            direct=bool(options.get("direct", False)),
        )
    except SolverError as error:
        raise click.ClickException(f"the cross-section solver failed: {error}") from None
    from tubenet_cli.intent.radial_targets import cone_targets
    from tubenet_cli.intent.target_report import TARGET_HEADERS, target_rows, targets_to_dicts
    from tubenet_cli.table_spec import TableSpec

    results = cone_targets(design, contact_model=options.get("contact_model", "rod"))
    _write_figures(prediction, design, options.get("plot_file"), export_file, plot3d)
    if fmt == "json":
        data = cone_dict(prediction, design)
        data["targets"] = targets_to_dicts(results)
        text = json.dumps(data, indent=2) + "\n"
    elif fmt == "csv":
        text = cone_csv(prediction)
    else:
        tables = cone_tables(prediction)
        if results:
            rows = target_rows(results)
            tables.append(TableSpec("targets", TARGET_HEADERS, rows, keys=1, left=(0, 2, 3, 4)))
        text = render(tables, destination(output, options.get("wide", False)))
    emit(text, output)
    for state in prediction.states:
        if state.folds_back or state.steep:
            warn(
                f"{design.source}: warning: at {state.pressure / 1e3:.4g} kPa the contraction grows"
                " so fast outwards that the circles shrink with rho (dR/drho < 0): the surface"
                " turns back beyond a cylinder, outside the cone picture"
                + (" (|dR/drho| > 1: the meridian cannot keep its length)" if state.steep else "")
            )


def _write_figures(prediction, design, plot_file, export_file, plot3d_file) -> None:  # type: ignore[no-untyped-def]
    from tubenet_cli.network.cone_mesh import cone_mesh, write_profile_plot

    if plot_file:
        kind = os.path.splitext(plot_file)[1].lower().lstrip(".")
        write_file(plot_file, write_profile_plot(list(prediction.states), design.name, kind))
        warn(f"wrote {plot_file}")
    if not (export_file or plot3d_file):
        return
    state = prediction.states[-1]
    mesh = cone_mesh(state)
    kpa = f"{state.pressure / 1e3:.4g} kPa"
    if export_file:
        from tubenet_cli.network.cone_mesh import cone_export
        from tubenet_cli.network.surface import EXPORT_FORMATS

        kind = EXPORT_FORMATS[os.path.splitext(export_file)[1].lower()]
        unit = "m" if kind == "glb" else "mm"
        write_file(export_file, cone_export(mesh, kind))
        warn(f"wrote {export_file} (the cone at {kpa}, {unit})")
    if plot3d_file:
        from tubenet_cli.network.view3d import render_3d

        kind = os.path.splitext(plot3d_file)[1].lower().lstrip(".")
        write_file(plot3d_file, render_3d([mesh], f"{design.name} at {kpa}", kind))
        warn(f"wrote {plot3d_file}: 3-D view at {kpa}")


def radial_svg(design_file: str, output: str | None, layer: str | None) -> None:
    """``tubenet svg`` of a radial design (the same layers as a strip's)."""
    from tubenet_cli.fabrication.svg import write_svg

    design = _load_or_exit(design_file)
    pattern = _checked_or_exit(design, "SVG", text=False).pattern
    buffer = io.StringIO()
    notes = (
        f"recto (top, facing the iron): {design.strip.recto.name}",
        f"verso (bottom, on the bed): {design.strip.verso.name}",
        "cross at the centre: the pattern's (0, 0)",
    )
    write_svg(buffer, pattern, layers=[layer] if layer else None, title=design.name, notes=notes)
    emit(buffer.getvalue(), output)
    if output:
        warn(f"wrote {output}")


def radial_gcode(
    design_file: str, output: str | None, preview: str | None, kind: str | None
) -> None:
    """``tubenet gcode`` of a radial design (circles as polylines, chord error <= 0.05 mm)."""
    from tubenet_cli.cli.gcode_cmd import write_job

    design = _load_or_exit(design_file)
    checked = _checked_or_exit(design, "G-code", text=True)
    plan, text = checked.plan, checked.gcode
    assert plan is not None and text is not None
    write_job(design.name, plan, text, output, preview, kind)

"""Design-file commands: ``validate``, ``schema``, ``init``, ``materials``."""

from __future__ import annotations

import json
import os
import re
import sys
from typing import Any

import click

from tubenet_cli.cli.common import emit, pattern_problems, warn, wrote
from tubenet_cli.cli.options import output_option, wide_option
from tubenet_cli.cli.paths import CheckedCommand, InputPath
from tubenet_cli.design.errors import DesignError, Problem

__all__ = ["COMMANDS", "check_file"]


def check_file(path: str, targets: bool = False) -> tuple[list[Problem], tuple]:
    """Every problem of one design or goal file, and its free parameters.

    A goal (free parameters) is checked with a representative value of each
    (mid-range, first choice): every other key goes through the full loader;
    warnings and geometry checks, which depend on the values, run on solved designs.
    With ``targets``, each missed target of a design is an error.
    """
    from tubenet_cli.design.goal import default_values, goal_design, read_goal, read_goal_text
    from tubenet_cli.design.loader import load_design_data
    from tubenet_cli.design.radial import is_radial_file

    if is_radial_file(path):  # network.layout: radial (issue 26)
        from tubenet_cli.cli.radial_cmds import radial_check

        return radial_check(path, targets)
    try:
        goal = read_goal_text(sys.stdin.read(), STDIN) if path == "-" else read_goal(path)
        if goal.free:  # warnings depend on the values: they are checked on the solved design
            goal_design(goal, default_values(goal))
            return [], goal.free
        design, warnings = load_design_data(goal.data, goal.positions, goal.source)
    except DesignError as error:
        return error.problems, ()
    problems = warnings + pattern_problems(design)[1]
    if targets and design.targets:
        from tubenet_cli.intent.evaluate import evaluate_targets
        from tubenet_cli.intent.target_report import missed_problems

        problems += missed_problems(evaluate_targets(design), goal)
    return problems, ()


DESIGN_MARK = re.compile(r"^format:\s*1\b|\$schema=\S*tubenet-design\.schema\.json", re.M)
"""What makes a YAML file a tubenet design for ``--designs-only``: a top-level
``format: 1`` line, or the yaml-language-server modeline naming tubenet's schema."""

STDIN = "<stdin>"
"""The name of the design read from standard input (``tubenet validate -``) in messages."""


@click.command("validate", cls=CheckedCommand)
@click.argument("files", nargs=-1, required=True)  # each file's problems, unreadable ones too
@click.option("--strict", is_flag=True, help="Treat warnings as errors.")
@click.option(
    "--targets",
    "check_targets",
    is_flag=True,
    help="Also predict each design's `targets:` and fail when one is missed.",
)
@click.option(
    "--format",
    "fmt",
    type=click.Choice(["text", "json"]),
    default="text",
    show_default=True,
    help="Report format on stdout.",
)
@click.option(
    "--designs-only",
    is_flag=True,
    help="Skip files that are not tubenet designs: a design has a top-level `format: 1` line "
    "or the modeline `# yaml-language-server: $schema=...tubenet-design.schema.json` "
    "(for pre-commit hooks that see every YAML file).",
)
def validate_command(
    files: tuple[str, ...], strict: bool, check_targets: bool, fmt: str, designs_only: bool
) -> None:
    """Check design files: schema, physics sanity, airtightness, rig plausibility.

    Runs every fabrication check that `svg` and `gcode` run (rig ranges, bed
    fit of the whole toolpath, the G-code itself): a file that validates
    without errors is one that `tubenet gcode` writes.

    Prints one line per problem (file:line:col: key: message); exits 0 when
    every file is clean, 1 on errors (or warnings with --strict, or a missed
    target with --targets), 2 on usage errors. A goal (a file with free
    parameters, for `tubenet design`) is accepted and its free parameters
    are listed. FILE '-' reads a design from stdin (named <stdin> in messages):
    cat my-gripper.yaml | tubenet validate -
    """
    if list(files).count("-") > 1:
        raise click.UsageError("stdin ('-') can be read only once")
    report: list[dict[str, Any]] = []
    failed = 0
    if designs_only:
        files = tuple(path for path in files if path == "-" or _looks_like_a_design(path))
    for path in files:
        problems, free = check_file(path, check_targets)
        errors = [p for p in problems if p.severity == "error" or strict]
        failed += bool(errors)
        report.append(
            {
                "file": STDIN if path == "-" else path,
                "ok": not errors,
                "problems": [
                    {
                        "severity": p.severity,
                        "path": p.path,
                        "line": p.line,
                        "column": p.column,
                        "message": p.message,
                    }
                    for p in problems
                ],
                "free_parameters": [
                    {
                        "path": p.key,
                        "line": p.line,
                        "column": p.column,
                        "kind": p.kind,
                        "mode": p.mode,
                        "values": [p.format(p.low).strip('"'), p.format(p.high).strip('"')]
                        if p.mode == "between"
                        else list(p.choices),
                    }
                    for p in free
                ],
            }
        )
        if fmt == "text":
            for problem in problems:
                click.echo(str(problem))
            for p in free:
                click.echo(f"{path}:{p.line}:{p.column}: {p.key}: free parameter, {p.describe()}")
            if free:
                click.echo(
                    f"{path}: a goal with {len(free)} free parameter(s): tubenet design {path}"
                )
    if fmt == "json":
        click.echo(json.dumps(report, indent=2))
    warn(f"{len(files)} file(s) checked: {len(files) - failed} ok, {failed} failed")
    sys.exit(1 if failed else 0)


def _looks_like_a_design(path: str) -> bool:
    """True when ``path`` carries the tubenet design mark (unreadable files are checked)."""
    try:
        with open(path, encoding="utf-8", errors="replace") as handle:
            text = handle.read(1_000_000)
    except OSError:
        return True  # validate reports the file it cannot read
    if DESIGN_MARK.search(text):
        return True
    warn(f"{path}: skipped, not a tubenet design (no `format: 1` line, no tubenet modeline)")
    return False


@click.command("schema", cls=CheckedCommand)
@output_option("schema", ("json",), "json", "Write to FILE.")
def schema_command(output: str | None) -> None:
    """Print the JSON Schema of the design format (for editors and CI)."""
    from tubenet_cli.design.schema import design_json_schema

    emit(json.dumps(design_json_schema(), indent=2, sort_keys=True) + "\n", output)


@click.command("init", cls=CheckedCommand)
@click.argument("name")
@click.option("--force", is_flag=True, help="Overwrite an existing file.")
def init_command(name: str, force: bool) -> None:
    """Write NAME.yaml, a commented starter design that validates."""
    from tubenet_cli.design.starter import starter_text, valid_name

    file = name if name.endswith((".yaml", ".yml")) else f"{name}.yaml"
    stem = os.path.splitext(os.path.basename(file))[0]
    if not valid_name(stem):
        raise click.BadParameter("use letters, digits and - _ . only", param_hint="NAME")
    if os.path.exists(file) and not force:
        raise click.ClickException(f"{file} exists; use --force to overwrite it")
    emit(starter_text(stem, file), file)
    wrote(f"wrote {file}; next: tubenet validate {file}")


def _material_rows(entries) -> list[dict[str, Any]]:
    return [
        {
            "name": m.name,
            "description": m.description,
            "weldable": m.weldable,
            "bending_stiffness_mNm": m.bending_stiffness * 1e3,
            "bending_stiffness_uncertainty_mNm": m.uncertainty * 1e3,
            "bending_stiffness_relative_uncertainty": m.relative_uncertainty,
            "uncertainty": m.uncertainty_text,
            "thickness_um": m.thickness * 1e6,
            "source": m.source,
            "origin": m.origin,
        }
        for m in entries
    ]


def _materials_text(rows: list[dict[str, Any]], output: str | None, wide: bool) -> str:
    """The numbers in a table; descriptions and sources below it (or in it, with --wide)."""
    from tubenet_cli.cli.tables import destination, render
    from tubenet_cli.table_spec import TableSpec

    headers: tuple[str, ...] = ("name", "weldable", "B\n(mN·m)", "±1σ\n(%)", "t\n(µm)")
    cells: list[tuple[str, ...]] = [
        (r["name"], "yes" if r["weldable"] else "patch",
         f"{r['bending_stiffness_mNm']:.4g}",
         f"{100 * r['bending_stiffness_relative_uncertainty']:.3g}",
         f"{r['thickness_um']:.4g}")
        for r in rows
    ]  # fmt: skip
    notes: list[str] = []
    if wide:
        headers += ("description", "source")
        cells = [c + (r["description"], r["source"]) for c, r in zip(cells, rows, strict=True)]
    else:
        notes = [
            f"{r['name']}: {r['description']}. Source: {r['source']}"
            + ("" if r["origin"] == "library" else f" [{r['origin']}]")
            for r in rows
        ]
    spec = TableSpec("tubenet material library", headers, tuple(cells), keys=1, left=(0, 1, 5, 6))
    return render([spec], destination(output, wide), notes)


@click.command("materials", cls=CheckedCommand)
@click.option("--json", "as_json", is_flag=True, help="Print JSON instead of a table.")
@wide_option("Descriptions and sources in the table, however wide.")
@output_option(
    "output",
    ("json", "text"),
    "text",
    "Write to FILE: .json gives JSON, else the table (plain, 100 columns).",
)
@click.option(
    "--file",
    "materials_file",
    type=InputPath("materials file"),
    help="Also list (and check) a materials file, as a design's `materials_file` would.",
)
def materials_command(
    as_json: bool, wide: bool, output: str | None, materials_file: str | None
) -> None:
    """List the material library (B with its uncertainty, thickness, source).

    \b
    JSON keys: bending_stiffness_mNm, bending_stiffness_uncertainty_mNm
    (one standard uncertainty), bending_stiffness_relative_uncertainty,
    thickness_um, source, origin (library or the file).
    """
    from tubenet_cli.cli.common import output_format
    from tubenet_cli.design.materials import library, merge_catalog, read_materials_file

    fmt = output_format(output, as_json, False)
    if fmt == "csv":
        raise click.UsageError("materials writes a table or JSON: use a .json or .txt file name")
    catalog = dict(library())
    if materials_file is not None:
        entries, flags = read_materials_file(materials_file)
        catalog, clashes = merge_catalog(catalog, entries, flags)
        for name, message in clashes:
            warn(f"{materials_file}: {name}: {message}")
        if clashes:
            sys.exit(1)
    rows = _material_rows(catalog.values())
    if fmt == "json":
        emit(json.dumps(rows, indent=2) + "\n", output)
    else:
        emit(_materials_text(rows, output, wide), output)


COMMANDS = [validate_command, schema_command, init_command, materials_command]

"""`tubenet predict`: the inflated shape of a design at its pressures (table, JSON, CSV, plot).

stdout carries only the requested output (table, JSON or CSV); warnings and the
progress bar of long sweeps go to stderr. JSON and CSV (without drawings) are
streamed (:func:`_streamed`): each pressure predicted, rolled up and its row written
(the text of ``json.dumps(indent=2)``) to a spool before the next, the run's warnings
tallied; neither the document nor the prediction is held whole. The document's head
(its run-wide warnings come before the rows) is written once the rows are made, then
the spooled rows: into the output file's temporary copy, renamed into place once
complete, or, for stdout, copied out once complete (``io.Made``: the head, the spool,
the tail). A failure half-way writes no file and prints nothing on stdout, only its
error on stderr, and the exit status says so: never half a document.
"""

from __future__ import annotations

import itertools
import sys

import click

from tubenet_cli.cli.common import (
    MODEL_RANGE_ERRORS,
    EarlyWarnings,
    check_option_pressures,
    emit,
    load_or_exit,
    output_format,
    parse_file_value,
    warn,
    wrote,
)
from tubenet_cli.cli.options import (
    figure_option,
    format_options,
    output_option,
    pressure_option,
    wide_option,
)
from tubenet_cli.cli.paths import CheckedCommand, InputPath, OutputPath
from tubenet_cli.io import Data, Made

__all__ = ["predict_command", "COMMANDS"]

PROGRESS_FROM = 8  # pressures: show a progress bar (stderr, terminals only) from this many
DRAW_SPINNER_FROM = 500  # tubes: a spinner while the plots and 3-D files are drawn (seconds)


def _parse_pressures(values: tuple[str, ...]) -> list[float] | None:
    """``--pressure`` values, parsed and bounded as the file's ``pressures.values``."""
    from tubenet_cli.design.schema import PositivePressure

    if not values:
        return None
    return [parse_file_value(text, PositivePressure, "--pressure") for text in values]


def _targets_table(results):
    """The targets block (wanted, achieved, margin, ok) as a table of its own."""
    from tubenet_cli.intent.target_report import TARGET_HEADERS, target_rows
    from tubenet_cli.table_spec import TableSpec

    return TableSpec("targets", TARGET_HEADERS, target_rows(results), keys=1, left=(0, 2, 3, 4))


def _render_tables(prediction, output: str | None, wide: bool) -> str:
    from tubenet_cli.cli.tables import destination, render
    from tubenet_cli.network.prediction_report import contact_lines, tables

    return render(tables(prediction), destination(output, wide), contact_lines(prediction))


def _wrapped(line: str) -> str:
    """A warning wrapped at the terminal's width (stderr a terminal), else one line."""
    if not sys.stderr.isatty():
        return line
    import shutil
    import textwrap

    width = shutil.get_terminal_size().columns
    return textwrap.fill(line, width=max(width, 40), subsequent_indent="    ")


def _streamed(
    design, chosen, fmt: str, count: int, contact_model: str, direct: bool, jobs: int = 1
):
    """(the JSON or CSV text in chunks, the warning lines for stderr) of a prediction made,
    rolled up and written state by state, none kept: each state's text goes to a spool
    (memory, then a temporary file) as it is made, its warnings to a tally; the JSON's
    run-wide ``warnings``, which come before the rows, are written once all are known,
    then the spooled rows. The same text as the whole prediction's, in the same order of
    solves (the targets after the roll-up), but for a dense sweep of many pressures: made
    in segments, up to ``jobs`` at once (``sweep_segments``). A failure leaves nothing
    (the spool is gone)."""
    from tubenet_cli.cli.sweep_segments import in_segments, segmented_text
    from tubenet_cli.intent.evaluate import evaluate_targets
    from tubenet_cli.intent.target_report import targets_to_dicts
    from tubenet_cli.json_text import iter_json
    from tubenet_cli.mechanics.roll_up import dense_sweep, iter_roll_up
    from tubenet_cli.network import prediction_report as report
    from tubenet_cli.network.predict import predict_stream
    from tubenet_cli.network.warning_report import WarningTally

    stream = predict_stream(design, chosen, contact_model=contact_model, direct=direct)
    mark = report.measured_marker(design)
    head = mark(stream.head)
    dense = dense_sweep(stream.head.pressures)  # as RollUp decides it from all the states

    def fill(advance=None) -> tuple[list, WarningTally]:
        if in_segments(len(stream.head.pressures), dense):
            return segmented_text(stream, design, fmt, contact_model, jobs, advance)
        tally = WarningTally(head.warnings)

        def states():
            passes = stream.passes()
            for state in iter_roll_up(passes, design, contact_model, dense=dense):
                state = mark(state)
                tally.add(state)
                yield state
                if advance is not None:
                    advance(1)

        chunks = (report.iter_rows if fmt == "json" else report.iter_csv)(states())
        return [report.spool_text(chunks)], tally

    if count >= PROGRESS_FROM and sys.stderr.isatty():
        from rich.console import Console
        from rich.progress import Progress

        with Progress(console=Console(stderr=True), transient=True) as bar:
            task = bar.add_task("predicting", total=count)
            parts, tally = fill(lambda n: bar.advance(task, n))
    else:
        parts, tally = fill()
    try:
        results = evaluate_targets(design, contact_model=contact_model)
        body = Made(parts)
        if fmt == "json":  # the head and the tail written now, the spooled rows between
            rows = "".join(["<", "rows>"])  # this very string marks their place
            document = report.streamed_document(
                head, tally.entries(), [rows], targets=targets_to_dicts(results)
            )
            chunks = list(iter_json(document))
            at = next(k for k, chunk in enumerate(chunks) if chunk is rows)
            body = Made(["".join(chunks[:at]), *parts, "".join(chunks[at + 1 :]) + "\n"])
    except BaseException:
        for part in parts:
            part.close()
        raise
    # short tubes were reported by the loader's checks, with their line (same wording)
    return body, tally.lines(skip=("short-tubes",))


@click.command("predict", cls=CheckedCommand)
@click.argument("design_file", type=InputPath("design file"))
@pressure_option(
    "Gauge pressure with its unit, e.g. 80kPa or 1.2bar (repeatable); "
    "replaces the design's pressures."
)
@format_options("pressure and tube")
@figure_option(
    "--plot",
    "plot_file",
    "plot",
    "Also draw the cross-sections (shapes that cannot be reached marked in red) and "
    "phi, curvature and L/L0 against pressure (.svg or .png).",
)
@output_option(
    "output",
    ("json", "csv", "text"),
    "text",
    "Write to this file instead of stdout: .json gives JSON, .csv CSV, .txt (or any "
    "other name) the tables, plain and 100 columns wide.",
)
@wide_option("Draw every table in one piece, however wide (default: split to fit the terminal).")
@click.option(
    "--contact-model",
    type=click.Choice(["rod", "reduced"]),
    default="rod",
    show_default=True,
    help="After neighbours touch: 'rod' = the rod model with contact (junction angles, "
    "W_eff, H_eff and seam stiffness with contact); 'reduced' = the paper's reduced "
    "model cos(phi) = 1/(1 + sqrt(pi^3/P*)), for comparison with its figures.",
)
@click.option(
    "--direct",
    is_flag=True,
    help="With the rod contact model: solve every contact point directly instead of "
    "reading the contact table (which answers inside r 2-1000, e/W 0-0.25, P* up to 1e4).",
)
@click.option(
    "--export",
    "export_file",
    type=OutputPath("3-D export", ("glb", "stl", "obj"), None, allow_dash=False),
    help="Write the inflated 3-D surface at the one pressure given, one closed (watertight) "
    "surface: .glb in metres (glTF's unit), .stl or .obj in mm.",
)
@figure_option(
    "--plot-3d",
    "plot3d_file",
    "3-D view",
    "Draw the inflated 3-D surface (.png or .svg) at the one (or highest) pressure.",
)
@click.option(
    "--jobs",
    type=click.IntRange(min=1),
    default=None,
    metavar="N",
    help="Processes that make a long dense sweep's --json/--csv (2000 pressures and more, "
    "in segments): default, the cores available. The output is the same for every N.",
)
def predict_command(
    design_file: str,
    pressures: tuple[str, ...],
    as_json: bool,
    as_csv: bool,
    plot_file: str | None,
    output: str | None,
    wide: bool,
    contact_model: str,
    direct: bool,
    export_file: str | None = None,
    plot3d_file: str | None = None,
    jobs: int | None = None,
) -> None:
    """Predict the inflated network: per tube P*, phi, W_eff, H_eff; curvature,
    radius, shrink ratio L/L0, helix figures, contact and seam stiffness; and
    the design's targets (wanted, achieved, margin, ok; `targets` in --json).

    \b
    Units: pressure kPa, lengths mm, angles deg, curvature 1/m,
    stiffness N*m/rad per metre of seam.
    """
    from tubenet_cli.intent.evaluate import evaluate_targets
    from tubenet_cli.intent.target_report import targets_to_dicts
    from tubenet_cli.mechanics.roll_up import roll_up
    from tubenet_cli.network.predict import predict_network
    from tubenet_cli.network.prediction_report import iter_csv
    from tubenet_cli.network.validity import with_measured_sheets
    from tubenet_cli.network.warning_report import warning_lines
    from tubenet_cli.physics import SolverError

    fmt = output_format(output, as_json, as_csv)
    from tubenet_cli.cli.shape_hook import check_shape_options, write_shapes

    check_shape_options(export_file, plot3d_file)
    chosen = _parse_pressures(pressures)
    from tubenet_cli.design.layout_kind import is_radial_file

    if is_radial_file(design_file):  # network.layout: radial (issue 26)
        from tubenet_cli.cli.radial_cmds import radial_predict

        options = dict(locals())
        return radial_predict(design_file, chosen, options)
    click.get_current_context().meta[MODEL_RANGE_ERRORS] = True  # refuse r outside the model
    design = load_or_exit(design_file)
    if chosen:
        check_option_pressures(design, chosen, "--pressure")
    # what `validate` and `gcode` would refuse, then the option pressures' range, as
    # warnings: printed before the first output or error (a large design's check runs in
    # a forked child meanwhile)
    early = EarlyWarnings(design, chosen)
    try:
        if not (chosen if chosen is not None else design.pressures):
            raise click.UsageError("no pressures: give --pressure or list pressures in the design")
        count = len(chosen if chosen is not None else design.pressures)
        if export_file and count != 1:  # before any work: nothing is written on a refusal
            raise click.UsageError(
                f"--export writes one shape: give exactly one --pressure (got {count} pressures)"
            )
        drawing = bool(plot_file or export_file or plot3d_file)
        if fmt in ("json", "csv") and not drawing:  # no state kept: streamed (issue 24)
            try:
                if jobs is None:
                    from tubenet_cli.forked import default_jobs

                    jobs = default_jobs()
                streamed, lines = _streamed(design, chosen, fmt, count, contact_model, direct, jobs)
            except SolverError as error:
                raise click.ClickException(f"the cross-section solver failed: {error}") from None
            early()
            emit(streamed, output)
            for line in lines:
                warn(_wrapped(line))
            return
        try:
            if count >= PROGRESS_FROM and sys.stderr.isatty():
                from rich.console import Console
                from rich.progress import Progress

                with Progress(console=Console(stderr=True), transient=True) as bar:
                    task = bar.add_task("predicting", total=count)
                    prediction = predict_network(
                        design,
                        chosen,
                        progress=lambda done, total: bar.update(task, completed=done),
                        contact_model=contact_model,
                        direct=direct,
                    )
            else:
                prediction = predict_network(
                    design, chosen, contact_model=contact_model, direct=direct
                )
            prediction = roll_up(prediction, design, contact_model)  # self-contact past a full turn
            results = evaluate_targets(design, contact_model=contact_model)
            prediction = with_measured_sheets(prediction, design)  # the advice fits the sheet
        except SolverError as error:
            raise click.ClickException(f"the cross-section solver failed: {error}") from None
        from tubenet_cli.cli.progress import progress

        big = drawing and len(design.network.tubes) >= DRAW_SPINNER_FROM
        with progress(f"drawing {len(design.network.tubes)} tubes", 0, 0 if big else 1):
            if plot_file:
                from tubenet_cli.network.plot import write_plot

                write_plot(prediction, design, plot_file)  # held: written with the other outputs
                wrote(f"wrote {plot_file}")
            write_shapes(prediction, design, export_file, plot3d_file)
        body: Data
        if fmt == "json":
            from tubenet_cli.json_text import iter_json
            from tubenet_cli.network.prediction_report import json_document

            # streamed: each pressure's row made and written as the text goes out (a 100 000-
            # pressure sweep is about 700 MB of JSON), the same text as json.dumps(indent=2)
            document = json_document(prediction, targets=targets_to_dicts(results))
            body = itertools.chain(iter_json(document), ["\n"])
        elif fmt == "csv":
            body = iter_csv(prediction)
        else:
            text = _render_tables(prediction, output, wide)
            if results:
                from tubenet_cli.cli.tables import destination, render

                text += render([_targets_table(results)], destination(output, wide))
            body = text
        early()
        emit(body, output)
        # short tubes were reported by the loader's checks, with their line (same wording)
        for line in warning_lines(prediction, skip=("short-tubes",)):
            warn(_wrapped(line))

    except KeyboardInterrupt:
        early.stop()
        raise
    except BaseException:
        early()
        raise


COMMANDS = [predict_command]

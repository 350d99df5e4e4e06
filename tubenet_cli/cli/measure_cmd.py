"""`tubenet measure`: a sheet's bending stiffness from a cantilever, a vibrating
ribbon, or a fit to measured junction angles / curvatures; writes a material entry.

Every measured option takes a value with its unit and, optionally, its
standard uncertainty: ``--overhang "52 mm +- 1 mm"`` or ``"52 mm +- 2 %"``.
The result is a material entry in the library's format (YAML on stdout or
``-o FILE``), to paste under a design's ``materials:`` or to use as its
``materials_file``; ``--json`` prints the numbers instead.
"""

from __future__ import annotations

import json
import math
import re

import click

from tubenet_cli.cli.common import emit
from tubenet_cli.cli.options import output_option
from tubenet_cli.cli.paths import CheckedCommand, InputPath

__all__ = ["measure_group", "COMMANDS"]

_SIGMA = re.compile(r"\+-|±|\+/-")
_OVERFLOW = "B is beyond any floating-point number: check the measured values and their units"


class MeasuredParam(click.ParamType):
    """A click type for ``"VALUE UNIT [+- SIGMA]"`` of a given kind, above zero.

    ``uncertain``: the value enters B's uncertainty, so its own must be given
    (``+- 0`` states an exact value); without it B's uncertainty would be
    written as 0 without a word.
    """

    name = "measured"

    def __init__(self, kind: str, uncertain: bool = False) -> None:
        self.kind = kind
        self.uncertain = uncertain

    def convert(self, value, param, ctx):  # type: ignore[no-untyped-def]
        from tubenet_cli.measure.values import Measured, parse_measured
        from tubenet_cli.units import QuantityError

        if isinstance(value, Measured):
            return value
        try:
            measured = parse_measured(str(value), self.kind)
        except (QuantityError, ValueError) as error:
            self.fail(str(error), param, ctx)
        if not (math.isfinite(measured.value) and measured.value > 0):
            self.fail(f"{value!r}: a {self.kind.replace('_', ' ')} must be above 0", param, ctx)
        if not math.isfinite(measured.sigma):
            self.fail(f"{value!r}: the uncertainty must be a finite number", param, ctx)
        if self.uncertain and not _SIGMA.search(str(value)):
            self.fail(
                f"{value!r} has no uncertainty, and B's would be written as 0: give it "
                f"('{str(value).strip()} +- SIGMA UNIT' or '+- N %'; '+- 0' for an exact value)",
                param,
                ctx,
            )
        return measured


def _entry_options(func):  # type: ignore[no-untyped-def]
    for option in reversed(
        [
            click.option("--name", default="my-sheet", show_default=True, help="Entry name."),
            click.option("--description", default="", help="Entry description."),
            click.option(
                "--weldable/--patch",
                default=True,
                show_default=True,
                help="Heat-sealable sheet, or a patch material.",
            ),
            click.option("--json", "as_json", is_flag=True, help="Print JSON instead of YAML."),
            output_option(
                "material entry",
                ("yaml", "json"),
                "yaml",
                "Write to FILE (.yaml, or .json with --json).",
            ),
        ]
    ):
        func = option(func)
    return func


def _thickness_option(func):  # type: ignore[no-untyped-def]
    return click.option(
        "--thickness",
        required=True,
        type=MeasuredParam("length"),
        help='Sheet thickness, e.g. "160 um" (part of the entry).',
    )(func)


def _density_option(func):  # type: ignore[no-untyped-def]
    return click.option(
        "--areal-density",
        required=True,
        type=MeasuredParam("areal_density", uncertain=True),
        help='Mass per area with its uncertainty, e.g. "220 g/m^2 +- 2 %".',
    )(func)


def _as_json(as_json: bool, output: str | None) -> bool:
    """JSON when asked for or when ``-o`` ends in .json; YAML otherwise (a .yaml name and --json clash)."""
    from tubenet_cli.cli.paths import extension_format

    implied = extension_format(output) if output and output != "-" else None
    if as_json and implied == "yaml":
        raise click.UsageError(f"--json contradicts -o {output}: use a .json name or drop --json")
    return as_json or implied == "json"


def _measured_json(m) -> dict[str, float]:  # type: ignore[no-untyped-def]
    return {"value": m.value, "sigma": m.sigma}


def _emit_result(result, inputs, thickness, name, description, weldable, as_json, output, source):  # type: ignore[no-untyped-def]
    from tubenet_cli.measure.entry import entry_dict, material_entry_yaml

    if not (math.isfinite(result.bending_stiffness) and math.isfinite(result.sigma)):
        raise click.UsageError(
            f"B = {result.bending_stiffness:.3g} N*m +- {result.sigma:.3g} N*m is not a finite "
            "number: check the measured values and their units"
        )
    entry = entry_dict(
        result.bending_stiffness,
        result.sigma,
        thickness.value,
        source,
        description,
        weldable,
        areal_density=inputs["areal_density"]["value"],
    )
    if _as_json(as_json, output):
        payload = {
            "method": result.method,
            "bending_stiffness_mNm": result.bending_stiffness * 1e3,
            "bending_stiffness_uncertainty_mNm": result.sigma * 1e3,
            "bending_stiffness_relative_uncertainty": result.relative,
            "inputs_si": inputs,
            "details_si": result.details,
            "entry": {name: entry},
        }
        try:
            text = json.dumps(payload, indent=2, allow_nan=False) + "\n"
        except ValueError:  # an intermediate value overflowed: not JSON
            raise click.UsageError(_OVERFLOW) from None
        emit(text, output)
    else:
        emit(material_entry_yaml({name: entry}, f"tubenet measure {result.method}"), output)


@click.group("measure")
def measure_group() -> None:
    """Measure a sheet's bending stiffness B and write a material entry.

    \b
      tubenet measure cantilever --overhang "130 mm +- 2 mm" \\
          --areal-density "150 g/m^2 +- 3 g/m^2" --thickness "160 um"
      tubenet measure ribbon --frequency "30 Hz +- 0.3 Hz" --length "50 mm +- 0.5 mm" \\
          --areal-density "220 g/m^2 +- 2 %" --thickness "250 um"
      tubenet measure fit angles.csv --thickness-plus "250 um" --thickness-minus "160 um"

    Values: "VALUE UNIT", "VALUE UNIT +- SIGMA UNIT" or "VALUE UNIT +- N %"
    (one standard uncertainty). Output: a material entry (YAML) for a design's
    `materials:` or `materials_file`; --json for the numbers.
    """


def _measured(method, *values):  # type: ignore[no-untyped-def]
    """``method(*values)`` (a ``measure.sheet`` test); a value it refuses or an overflow is a
    usage error."""
    try:
        return method(*values)
    except ValueError as error:
        raise click.UsageError(str(error)) from None
    except OverflowError:
        raise click.UsageError(_OVERFLOW) from None


@measure_group.command("cantilever", cls=CheckedCommand)
@click.option(
    "--overhang",
    required=True,
    type=MeasuredParam("length", uncertain=True),
    help='Overhang O when the tip meets the 41.5 deg plane, e.g. "52 mm +- 1 mm".',
)
@_density_option
@_thickness_option
@click.option(
    "--angle",
    type=MeasuredParam("angle"),
    default=None,
    help="Plane angle if not the standard's 41.5 deg (c/O from the large-deflection elastica).",
)
@_entry_options
def cantilever_command(
    overhang, areal_density, thickness, angle, name, description, weldable, as_json, output
):  # type: ignore[no-untyped-def]
    """B from the cantilever test (ASTM D1388 Option A): c = O/2, B = w g c^3.

    \b
    w: mass per area (kg/m^2 in SI), g = 9.80665 m/s^2, c the bending length.
    Uncertainty: (sB/B)^2 = (sw/w)^2 + (3 sO/O)^2.
    """
    from tubenet_cli.measure.sheet import ASTM_ANGLE, cantilever_stiffness

    angle_value = ASTM_ANGLE if angle is None else angle.value
    result = _measured(cantilever_stiffness, overhang, areal_density, angle_value)
    c = result.details["bending_length"]
    source = (
        f"cantilever (ASTM D1388 A): overhang {overhang.value * 1e3:.6g} +- "
        f"{overhang.sigma * 1e3:.3g} mm, w {areal_density.value * 1e3:.6g} +- "
        f"{areal_density.sigma * 1e3:.3g} g/m^2, c = {c * 1e3:.6g} mm, B = w g c^3"
    )
    inputs = {"overhang": _measured_json(overhang), "areal_density": _measured_json(areal_density)}
    _emit_result(result, inputs, thickness, name, description, weldable, as_json, output, source)


@measure_group.command("ribbon", cls=CheckedCommand)
@click.option(
    "--frequency",
    required=True,
    type=MeasuredParam("frequency", uncertain=True),
    help='First natural frequency f1, e.g. "9.8 Hz +- 0.1 Hz".',
)
@click.option(
    "--length",
    required=True,
    type=MeasuredParam("length", uncertain=True),
    help='Free (clamp to tip) length L, e.g. "40 mm +- 0.5 mm".',
)
@_density_option
@_thickness_option
@_entry_options
def ribbon_command(
    frequency, length, areal_density, thickness, name, description, weldable, as_json, output
):  # type: ignore[no-untyped-def]
    """B from a vibrating clamped-free ribbon (the paper's method).

    \b
    B = mu (2 pi f1)^2 L^4 / 1.8751^4  (Euler-Bernoulli first mode).
    Uncertainty: (sB/B)^2 = (smu/mu)^2 + (2 sf/f)^2 + (4 sL/L)^2.
    """
    from tubenet_cli.measure.sheet import ribbon_stiffness

    result = _measured(ribbon_stiffness, frequency, length, areal_density)
    source = (
        f"vibrating ribbon (clamped-free, mode 1): f1 {frequency.value:.6g} +- "
        f"{frequency.sigma:.3g} Hz, L {length.value * 1e3:.6g} +- {length.sigma * 1e3:.3g} mm, "
        f"mu {areal_density.value * 1e3:.6g} +- {areal_density.sigma * 1e3:.3g} g/m^2, "
        "B = mu (2 pi f1)^2 L^4 / 1.8751^4"
    )
    inputs = {
        "frequency": _measured_json(frequency),
        "length": _measured_json(length),
        "areal_density": _measured_json(areal_density),
    }
    _emit_result(result, inputs, thickness, name, description, weldable, as_json, output, source)


@measure_group.command("fit", cls=CheckedCommand)
@click.argument("data_file", type=InputPath("data file", allow_dash=True))
@click.option("--width", type=MeasuredParam("length"), help="Tube width W for every row.")
@click.option(
    "--thickness-plus", type=MeasuredParam("length"), required=True, help="Stiff sheet thickness."
)
@click.option(
    "--thickness-minus", type=MeasuredParam("length"), required=True, help="Soft sheet thickness."
)
@click.option(
    "--name", default="my-sheet", show_default=True, help="Entries NAME-plus, NAME-minus."
)
@click.option("--json", "as_json", is_flag=True, help="Print JSON instead of YAML.")
@output_option(
    "material entries", ("yaml", "json"), "yaml", "Write to FILE (.yaml, or .json with --json)."
)
def fit_command(data_file, width, thickness_plus, thickness_minus, name, as_json, output):  # type: ignore[no-untyped-def]
    """Fit B+ and B+/B- to junction angles or curvatures measured at several pressures.

    \b
    DATA_FILE: CSV with units in the header, one row per measurement:
      pressure_kPa (or _Pa, _bar), width_mm (or _m, or --width),
      phi_deg (or _rad) or curvature_1/m (or _1/mm),
      optional phi_sigma_deg / curvature_sigma_1/m (else the scatter sets sigma).
    Least squares on the cross-section model (tubenet section), 95 % intervals
    from the Jacobian; use pre-contact data only.
    """
    from tubenet_cli.measure.entry import entry_dict, material_entry_yaml
    from tubenet_cli.measure.fit import MissingWidth, fit_sheets, read_fit_data

    text = _read_text(data_file)
    try:
        data = read_fit_data(text, data_file, None if width is None else width.value)
        from tubenet_cli.cli.progress import progress

        rows = len(data.pressure)
        with progress(f"fitting {rows} measurements", 0, 0 if rows >= 500 else 1):
            fit = fit_sheets(data)
    except MissingWidth as error:
        raise click.ClickException(f"{error} (or give --width)") from None
    except ValueError as error:
        raise click.ClickException(str(error)) from None
    except (OverflowError, FloatingPointError, ZeroDivisionError):
        raise click.ClickException(
            f"{data_file}: the cross-section model cannot be fitted to these values "
            "(check the units of the header)"
        ) from None
    _warn_beyond_contact(data, fit)
    _warn_undetermined(fit)
    what = "junction angles" if fit.observable == "phi" else "network curvatures"
    source = (
        f"fit of the cross-section model to {fit.points} {what} in {data_file}: "
        f"B+ = {fit.b_plus * 1e3:.5g} mN*m (95 % CI {fit.ci_b_plus[0] * 1e3:.4g}-"
        f"{fit.ci_b_plus[1] * 1e3:.4g}), B+/B- = {fit.ratio:.5g} (95 % CI "
        f"{fit.ci_ratio[0]:.4g}-{fit.ci_ratio[1]:.4g}); uncertainty = upper side of "
        "the 68 % interval"
    )
    entries = {
        f"{name}-plus": entry_dict(
            fit.b_plus, fit.uncertainty_b_plus, thickness_plus.value, source, "stiff sheet (fit)"
        ),
        f"{name}-minus": entry_dict(
            fit.b_minus,
            fit.uncertainty_b_minus,
            thickness_minus.value,
            source,
            "soft sheet (fit)",
        ),
    }
    if _as_json(as_json, output):
        payload = {
            "observable": fit.observable,
            "points": fit.points,
            "dof": fit.dof,
            "b_plus_mNm": fit.b_plus * 1e3,
            "b_minus_mNm": fit.b_minus * 1e3,
            "ratio": fit.ratio,
            "b_plus_sigma_mNm": fit.sigma_b_plus * 1e3,
            "b_minus_sigma_mNm": fit.sigma_b_minus * 1e3,
            "b_plus_uncertainty_mNm": fit.uncertainty_b_plus * 1e3,
            "b_minus_uncertainty_mNm": fit.uncertainty_b_minus * 1e3,
            "determined": fit.determined,
            "ratio_sigma": fit.sigma_ratio,
            "b_plus_ci95_mNm": [x * 1e3 for x in fit.ci_b_plus],
            "b_minus_ci95_mNm": [x * 1e3 for x in fit.ci_b_minus],
            "ratio_ci95": list(fit.ci_ratio),
            "covariance_ln_b_plus_ln_ratio": fit.covariance.tolist(),
            "rms_residual": fit.rms,
            "rms_residual_unit": "rad" if fit.observable == "phi" else "1/m",
            "chi2_reduced": fit.chi2_reduced if math.isfinite(fit.chi2_reduced) else None,
            "entries": entries,
        }
        emit(json.dumps(payload, indent=2) + "\n", output)
    else:
        emit(material_entry_yaml(entries, f"tubenet measure fit {data_file}"), output)


def _read_text(path: str) -> str:
    """The CSV's text (``-``: stdin); binary or non-UTF-8 data is one clear error."""
    import sys

    from tubenet_cli.cli.paths import PathError

    try:
        if path == "-":
            raw = sys.stdin.buffer.read(20_000_001)
        else:
            with open(path, "rb") as handle:
                raw = handle.read(20_000_001)
    except OSError as error:
        raise PathError(f"{path}: cannot read the data file: {error.strerror or error}") from None
    if len(raw) > 20_000_000:
        raise click.ClickException(f"{path}: larger than 20 MB: not a table of measurements")
    if b"\x00" in raw:
        raise click.ClickException(f"{path}: not a text file (contains NUL bytes): expected a CSV")
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise click.ClickException(
            f"{path}: not UTF-8 text (byte {error.start}): expected a CSV of numbers"
        ) from None


def _warn_undetermined(fit) -> None:  # type: ignore[no-untyped-def]
    """Name each parameter whose 95 % interval is too wide to mean a value."""
    from tubenet_cli.cli.common import warn
    from tubenet_cli.measure.fit import DETERMINED_SPAN

    intervals = {
        "b_plus": ("B+", fit.ci_b_plus, 1e3, " mN*m"),
        "b_minus": ("B-", fit.ci_b_minus, 1e3, " mN*m"),
        "ratio": ("B+/B-", fit.ci_ratio, 1.0, ""),
    }
    for key, (label, (lo, hi), scale, unit) in intervals.items():
        if not fit.determined.get(key, True):
            warn(
                f"warning: {label} is not determined by these data: its 95 % interval, "
                f"{lo * scale:.3g}-{hi * scale:.3g}{unit}, spans more than a factor "
                f"{DETERMINED_SPAN:g}; the entry's uncertainty says so, but measure more "
                "points (a wider range of pressures) before trusting it"
            )


def _warn_beyond_contact(data, fit) -> None:  # type: ignore[no-untyped-def]
    """Points past the contact onset of identical neighbours do not follow this model."""
    from tubenet_cli.cli.common import warn
    from tubenet_cli.physics import contact_onset

    onset = contact_onset(fit.ratio)
    if onset is None:
        return
    p_star = data.pressure * data.width**3 / fit.b_plus
    beyond = int((p_star > onset.p_star).sum())
    if beyond:
        warn(
            f"warning: {beyond} of {fit.points} points lie beyond the contact onset of "
            f"identical neighbours (P* = {onset.p_star:.4g} at the fitted r): drop them if "
            "the tubes touched (the single-tube model does not hold there)"
        )


COMMANDS = [measure_group]

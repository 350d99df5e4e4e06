"""Fuzzing the CLI options of ``load``, ``measure``, ``design`` and ``section`` (issue 21).

Numbers include nan, inf, +-1e308 and 0; units come in every case and some
misspellings; paths are missing files, folders, binary data and odd
extensions. Whatever the input: no internal error (an exception escaping the
command, what ``tubenet`` reports with exit 70), no traceback, and a command
that fails leaves no output file (nor a temporary one) behind. In-process
(CliRunner) and derandomised: the same examples on every run, a few seconds.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tubenet_cli.cli import main

ROOT = Path(__file__).resolve().parent.parent
LIFTER = str(ROOT / "designs" / "alternating-lifter.yaml")
FINGER = str(ROOT / "designs" / "finger.yaml")
DATA = ROOT / "tests" / "hostile" / "data"

FUZZ = settings(
    # 100 examples per command keep this file at a few seconds; TUBENET_FUZZ_EXAMPLES=2000
    # (with derandomize off, below) searches deeper by hand
    max_examples=int(os.environ.get("TUBENET_FUZZ_EXAMPLES", "100")),
    deadline=None,
    derandomize="TUBENET_FUZZ_EXAMPLES" not in os.environ,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)

NUMBERS = st.one_of(
    st.sampled_from([math.nan, math.inf, -math.inf, 1e308, -1e308, 0.0, -0.0, 1e-300, 5e-324]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(min_value=-1e3, max_value=1e3),
    st.floats(min_value=1e-3, max_value=1e3),  # plausible values: the commands run
    st.floats(min_value=1e-3, max_value=1e3),
)


def _number(x: float) -> str:
    return repr(x) if math.isfinite(x) else str(x)


def quantity(units: list[str]) -> st.SearchStrategy[str]:
    """A number with a unit (good, wrong-case or foreign), sometimes without one."""
    good = st.sampled_from(units)
    unit = st.one_of(good, good, st.sampled_from([u.upper() for u in units] + ["", "furlong", "%"]))
    return st.builds(lambda x, u, space: f"{_number(x)}{space}{u}", NUMBERS, unit,
                     st.sampled_from(["", " "]))  # fmt: skip


OUTPUT_NAMES = st.sampled_from(
    ["out.json", "out.csv", "out.txt", "out.yaml", "out.png", "out.svg", "out.stl", "out",
     "missing/out.json", "out.json/"]
)  # fmt: skip


def _check(result, out_dir: Path) -> None:  # type: ignore[no-untyped-def]
    output = result.output
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(
        result.exception
    )
    assert "Traceback" not in output and "internal error" not in output, output
    assert result.exit_code in (0, 1, 2), output
    left = sorted(p.name for p in out_dir.iterdir())
    if result.exit_code != 0:
        assert not left, (left, output)
    assert not [name for name in left if name.startswith(".")], left  # no temporary files


def _run(args: list[str], out_dir: Path):  # type: ignore[no-untyped-def]
    for p in out_dir.iterdir():
        if p.is_file():
            p.unlink()
    result = CliRunner().invoke(main, args)
    _check(result, out_dir)
    return result


def mutations(base: dict[str, str], hostile: dict[str, st.SearchStrategy[str]]):  # type: ignore[no-untyped-def]
    """``base`` (a valid command line) with one or two of its options made hostile."""
    keys = sorted(hostile)
    return st.lists(st.sampled_from(keys), min_size=1, max_size=2, unique=True).flatmap(
        lambda chosen: st.fixed_dictionaries({k: hostile[k] for k in chosen}).map(
            lambda changes: {**base, **changes}
        )
    )


def _args(options: dict[str, str], out: Path) -> list[str]:
    args = []
    for key, value in options.items():
        if key.startswith("-"):
            value = value.replace("{out}", str(out))
            args += [key] if value == "" else [key, value]
    return args


ANGLES = st.one_of(quantity(["deg", "rad"]), NUMBERS.map(_number))
PRESSURES = quantity(["kPa", "Pa", "bar"])
FORCES = quantity(["N", "mN", "gf"])
COUNTS = st.sampled_from(["0", "1", "3", "-2", "1e9", "x", "10001"])
OUTPUTS = OUTPUT_NAMES.map(lambda name: "{out}/" + name)


@FUZZ
@given(
    case=st.sampled_from(["pull", "cantilever"]),
    options=mutations(
        {"-p": "50kPa", "--force-range": "0N:2N:3", "-o": "{out}/l.json"},
        {
            "-p": PRESSURES,
            "-f": FORCES,
            "--force-range": st.tuples(FORCES, FORCES, COUNTS).map(":".join),
            "--stroke-fraction": NUMBERS.map(_number),
            "--direction": ANGLES,
            "--gravity": ANGLES,
            "--self-weight": st.just(""),
            "-o": OUTPUTS,
            "--plot": OUTPUTS,
        },
    ),
)
def test_load_options(tmp_path_factory, case, options):
    out = tmp_path_factory.mktemp("load")
    design = FINGER if case == "cantilever" else LIFTER
    _run(["load", design, "--case", case, *_args(options, out)], out)


@FUZZ
@given(
    options=mutations(
        {"--ratio": "10", "--p-star": "1", "--p-star-range": "0.1:100:4", "-o": "{out}/s.json"},
        {
            "--ratio": NUMBERS.map(_number),
            "--p-star": NUMBERS.map(_number),
            "--p-star-range": st.tuples(NUMBERS.map(_number), NUMBERS.map(_number), COUNTS).map(
                ":".join
            ),
            "--seam-ratio": NUMBERS.map(_number),
            "--contact": st.just(""),
            "--plot": OUTPUTS,
            "-o": OUTPUTS,
        },
    ),
)
def test_section_options(tmp_path_factory, options):
    out = tmp_path_factory.mktemp("section")
    _run(["section", *_args(options, out)], out)


SIGMAS = st.sampled_from(["", " +- 1 mm", " +- 2 %", " +- nan %", " +- -1 mm", " +- 1e308 m"])
LENGTHS = st.tuples(quantity(["mm", "m", "um"]), SIGMAS).map("".join)


@FUZZ
@given(
    method=st.sampled_from(["cantilever", "ribbon", "fit"]),
    options=mutations(
        {
            "--overhang": "52 mm +- 1 mm",
            "--frequency": "30 Hz +- 0.3 Hz",
            "--length": "50 mm +- 0.5 mm",
            "--areal-density": "220 g/m^2 +- 2 %",
            "--thickness": "250 um",
            "data": "good.csv",
            "-o": "{out}/m.yaml",
        },
        {
            "--overhang": LENGTHS,
            "--frequency": st.tuples(quantity(["Hz"]), SIGMAS).map("".join),
            "--length": LENGTHS,
            "--areal-density": quantity(["g/m2", "kg/m^2"]),
            "--thickness": LENGTHS,
            "data": st.sampled_from(
                ["binary.csv", "latin1.csv", "phi-200-400.csv", "curvature-1e9.csv", "missing", "."]
            ),  # fmt: skip
            "-o": OUTPUTS,
        },
    ),
)
def test_measure_options(tmp_path_factory, method, options):
    out = tmp_path_factory.mktemp("measure")
    wanted = {
        "cantilever": ("--overhang", "--areal-density", "--thickness", "-o"),
        "ribbon": ("--frequency", "--length", "--areal-density", "--thickness", "-o"),
        "fit": ("-o",),
    }[method]
    args = ["measure", method, *_args({k: v for k, v in options.items() if k in wanted}, out)]
    if method == "fit":
        good = out.parent / "good.csv"  # outside the output folder, which must stay empty
        good.write_text(GOOD_CSV)
        data = good if options["data"] == "good.csv" else DATA / options["data"]
        args += [str(data), "--thickness-plus", "250 um", "--thickness-minus", "160 um"]
    _run(args, out)


GOOD_CSV = "pressure_kPa,width_mm,phi_deg\n10,10,8\n20,10,14\n40,10,22\n60,10,27\n"


GOALS = ["profile-nan-points.yaml", "tubes-a-number.yaml", "deep-map-5000.yaml",
         "pressure-1e-12-Pa.yaml", "missing.yaml", "data", "data/binary.csv"]  # fmt: skip


@FUZZ
@given(
    goal=st.sampled_from(GOALS),
    name=st.one_of(st.just("d.yaml"), st.just("d.yml"), OUTPUT_NAMES),
    quiet=st.booleans(),
)
def test_design_inputs(tmp_path_factory, goal, name, quiet):
    out = tmp_path_factory.mktemp("design")
    args = ["design", str(ROOT / "tests" / "hostile" / goal), "-o", str(out / name)]
    result = _run(args + (["-q"] if quiet else []), out)
    assert result.exit_code != 0  # none of these goals can be solved


def test_a_valid_run_writes_its_output(tmp_path):
    """The checks above would pass for a CLI that refuses everything: this one succeeds."""
    result = _run(["load", LIFTER, "-p", "50kPa", "--force-range", "0N:2N:3", "-o",
                   str(tmp_path / "l.json")], tmp_path)  # fmt: skip
    assert result.exit_code == 0 and (tmp_path / "l.json").read_text().startswith("{")

"""G-code: RRF rules on every shipped and factory design, and an independent motion check.

The motion check replays the motion lines (G0/G1/G21/G90 only: no published
parser reads RRF's quoted strings) through pygcode's ``Machine`` and compares
the sealing moves with ``pattern.seams``: every sealing segment lies on a seam
and every seam is covered, within 1e-3 mm, at the rig's sealing feed.
"""

from __future__ import annotations

import glob
import math
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import shapely
import shapely.affinity
from click.testing import CliRunner
from pygcode import GCodeLinearMove, GCodeRapidMove, Line, Machine
from shapely.geometry import LineString, MultiLineString
from shapely.ops import unary_union

from tests.fabrication.test_rrf_checker import check_rrf
from tests.fabrication.test_toolpath import pattern_from_lines, serpentine_pattern
from tests.factories import default_rig, make_design
from tubenet_cli.design.errors import DesignError
from tubenet_cli.design.loader import load_design
from tubenet_cli.design.radial import is_radial_file
from tubenet_cli.fabrication.gcode import fmt, gcode_text
from tubenet_cli.fabrication.pattern import bed_origin
from tubenet_cli.fabrication.preview import preview_svg
from tubenet_cli.fabrication.seams import seam_pattern
from tubenet_cli.fabrication.toolpath import plan_toolpath

ROOT = Path(__file__).resolve().parents[2]
MOTION = re.compile(r"^\s*(G0|G1|G21|G90)\b")


def pattern_for(design):
    """The design's seam pattern."""
    return seam_pattern(design)


def sealing_segments(text: str, seal_z: float):
    """Replay motion lines in pygcode; return sealing segments and their feeds."""
    machine = Machine()
    segments, feeds = [], []
    for raw in text.splitlines():
        if not MOTION.match(raw):
            continue
        line = Line(raw.split(";")[0])
        before = machine.pos.values
        machine.process_block(line.block)
        after = machine.pos.values
        moving = [g for g in line.block.gcodes if isinstance(g, GCodeLinearMove | GCodeRapidMove)]
        if not moving:
            continue
        if isinstance(moving[0], GCodeRapidMove):
            raise AssertionError(f"G0 in the program: {raw}")
        at_seal = abs(before["Z"] - seal_z) < 1e-9 and abs(after["Z"] - seal_z) < 1e-9
        if at_seal and (before["X"], before["Y"]) != (after["X"], after["Y"]):
            segments.append(((before["X"], before["Y"]), (after["X"], after["Y"])))
            feeds.append(machine.mode.feed_rate.word.value)
    return segments, feeds


def assert_reproduces(text: str, pattern, rig, tol: float = 1e-3):
    """Sealing moves lie on the seams, cover every seam, at the sealing feed."""
    ox, oy = bed_origin(pattern, rig)
    seams = [shapely.affinity.translate(s, ox, oy) for s in pattern.seams]
    drawn = unary_union(seams)
    segments, feeds = sealing_segments(text, rig.seal_height * 1e3)
    assert segments, "no sealing move"
    assert np.allclose(feeds, rig.seam_speed * 6e4, rtol=0, atol=1e-3)
    a = np.array([s[0] for s in segments])
    b = np.array([s[1] for s in segments])
    for t in (0.0, 0.25, 0.5, 0.75, 1.0):
        pts = shapely.points(a + t * (b - a))
        assert shapely.distance(pts, drawn).max() <= tol
    sealed = MultiLineString([list(s) for s in segments])
    for seam in seams:
        coords = np.asarray(seam.coords)
        samples = np.vstack([coords, (coords[1:] + coords[:-1]) / 2])
        assert shapely.distance(shapely.points(samples), sealed).max() <= tol


def rig30(**kw):
    return default_rig(origin=(0.03, 0.03), **kw)


FACTORY = {
    "paper-12": make_design(rig=rig30()),
    "odd-7-two-passes": make_design(n=7, rig=rig30(passes=2)),
    "three-passes-lead": make_design(n=4, rig=rig30(passes=3, lead=4e-3)),
    "firmware": make_design(rig=rig30(temperature_control="firmware", tool=1)),
    "quoted-name": make_design(n=3, name='Lou\'s "best" gripper', rig=rig30(dwell=0.0)),
    "homed": make_design(n=5, rig=rig30(zero="homed", park_height=50e-3)),
    "homed-firmware": make_design(
        n=4, rig=rig30(zero="homed", temperature_control="firmware", lead=2e-3, passes=2)
    ),
}


@pytest.mark.parametrize("key", sorted(FACTORY))
def test_factory_designs(key):
    design = FACTORY[key]
    pattern = pattern_for(design)
    plan = plan_toolpath(pattern, design.rig, source=design.source)
    text = gcode_text(design, plan)
    assert check_rrf(text, seal_z=design.rig.seal_height * 1e3) == []
    assert_reproduces(text, pattern, design.rig)
    assert "nan" not in text.lower()
    assert gcode_text(design, plan) == text  # deterministic


def test_station_and_firmware_sequences():
    station = gcode_text(FACTORY["paper-12"], plan_for(FACTORY["paper-12"]))
    lines = [s.split(" ;")[0] for s in station.splitlines()]
    first_g1 = next(i for i, s in enumerate(lines) if s.startswith("G1 "))
    prompt = next(i for i, s in enumerate(lines) if s.startswith("M291"))
    # by-hand zero: offsets cleared, G92 at the zero mark (rig.origin 30, 30), speed pinned,
    # the limit check of Z, X, Y (X and Y park before they abort), then the first lift
    zero = lines.index("G92 X30 Y30 Z0")
    assert lines[zero - 2 : zero + 3] == [
        "G10 L2 P1 X0 Y0 Z0",
        "G54",
        "G92 X30 Y30 Z0",
        "M220 S100",
        "M400",
    ]
    checks = [s for s in lines[zero:first_g1] if s.startswith("if move.axes[")]
    assert [c[len("if move.axes[")] for c in checks] == ["2", "0", "1"]
    bail = [i for i, s in enumerate(lines[:first_g1]) if s == "  G1 Z30 F300"]
    assert len(bail) == 2 and all(lines[i + 1].startswith("  abort ") for i in bail)
    assert lines[first_g1] == "G1 Z30 F300" and first_g1 < prompt
    assert lines[prompt - 1] == "M400"
    assert (
        'P"Set the station to 450 C and load 300 g on the iron; press OK once it is hot." S3 T0'
        in lines[prompt]
    )
    assert lines[-3:-1] == ["G1 Z30 F300", "M400"] and lines[-1].endswith("S2 T0")
    assert {"G21", "G90"} <= set(lines) and not any(s.startswith("M568") for s in lines)
    firmware = [
        s.split(" ;")[0]
        for s in gcode_text(FACTORY["firmware"], plan_for(FACTORY["firmware"])).splitlines()
    ]
    at = {s.strip(): i for i, s in reversed(list(enumerate(firmware)))}
    prompt = next(i for i, s in enumerate(firmware) if s.startswith("M291"))
    # heater off first, prompt cold, then the set-point, checked, heater on, checked, wait
    assert firmware[at["G90"] + 1] == "M568 P1 A0"
    assert at["M568 P1 A0"] < at["G10 L2 P1 X0 Y0 Z0"] < prompt < at["M568 P1 S450"]
    assert at["M568 P1 S450"] < at["M568 P1 A2"] < at["M116 P1"]
    assert firmware[at["M568 P1 S450"] + 1] == 'if state.status != "simulating"'
    check = firmware[at["M568 P1 A2"] + 1]
    assert check.startswith("  if tools[1].active[0] != 450 ||") and '"active"' in check
    assert firmware[at["M568 P1 A2"] + 3].lstrip().startswith("abort ")
    assert firmware[-4:-2] == ["G1 Z30 F300", "M568 P1 A0"]
    homed = replace(FACTORY["paper-12"], rig=rig30(zero="homed"))
    text = gcode_text(homed, plan_for(homed))
    body = [s.split(" ;")[0] for s in text.splitlines() if not s.startswith(";")]
    assert body[2:5] == ["G10 L2 P1 X0 Y0 Z0", "G54", "G28"]  # offsets cleared before homing
    assert body[6].startswith("M291") and body[6].endswith("S3 T0 X1 Y1 Z1")  # jog, cold
    assert body[7:9] == ["G10 L20 P1 X30 Y30 Z0", "M220 S100"]
    assert check_rrf(text) == []
    assert '; design: Lou\'s "best" gripper' in gcode_text(
        FACTORY["quoted-name"], plan_for(FACTORY["quoted-name"])
    )


def plan_for(design):
    return plan_toolpath(pattern_for(design), design.rig, source=design.source)


SHIPPED = [
    p for p in sorted(glob.glob(str(ROOT / "designs" / "*.yaml"))) if not is_radial_file(p)
]  # radial designs: tests/radial


def test_designs_are_shipped():
    assert len(SHIPPED) >= 10


@pytest.mark.parametrize("path", SHIPPED)
def test_shipped_designs(path):
    design = load_design(path)
    pattern = pattern_for(design)  # the geometry; airtight.py's own refusals are tested there
    plan = plan_toolpath(pattern, design.rig, source=design.source)  # shipped: must fit the bed
    text = gcode_text(design, plan)
    assert check_rrf(text, seal_z=design.rig.seal_height * 1e3) == []
    assert_reproduces(text, pattern, design.rig)


def test_refuses_off_bed():
    design = make_design(rig=default_rig(origin=(0.0, 0.0)))
    with pytest.raises(DesignError) as err:
        plan_toolpath(pattern_for(design), design.rig, source="x.yaml")
    assert err.value.problems[0].path == "rig.origin"  # the file sets it: blame it
    with pytest.raises(DesignError) as err:  # automatic origin: never blame rig.origin
        auto = make_design(rig=default_rig(bed_size=(0.15, 0.15)))
        plan_toolpath(pattern_for(auto), auto.rig, source="x.yaml")
    assert err.value.problems[0].path == "rig.bed_size"
    small = make_design(rig=rig30(bed_size=(0.15, 0.15)))
    with pytest.raises(DesignError):
        plan_toolpath(pattern_for(small), small.rig)


def test_lead_counts_for_the_bed():
    pattern = pattern_from_lines([LineString([(0, 0), (10, 0)])])
    plan_toolpath(pattern, default_rig(origin=(0.002, 0.002)))
    with pytest.raises(DesignError):  # the 4 mm lead-in starts at x = -2 mm
        plan_toolpath(pattern, default_rig(origin=(0.002, 0.002), lead=4e-3))


def test_refuses_bad_rig():
    pattern = serpentine_pattern(2)
    for rig in (rig30(travel_height=0.0), rig30(seam_speed=math.nan), rig30(passes=0)):
        with pytest.raises(DesignError):
            plan_toolpath(pattern, rig)


def test_number_format():
    assert [fmt(v) for v in (300.0, 12.5, -0.0001, 1 / 3, 1e-4)] == [
        "300",
        "12.5",
        "0",
        "0.333",
        "0",
    ]
    with pytest.raises(ValueError):
        fmt(math.nan)


def test_preview_true_to_scale():
    design = FACTORY["paper-12"]
    plan = plan_for(design)
    svg = preview_svg(plan)
    w = plan.bounds[2] - plan.bounds[0] + 10
    h = plan.bounds[3] - plan.bounds[1] + 10
    assert f'width="{fmt(w)}mm"' in svg and f'height="{fmt(h)}mm"' in svg
    view_box = re.search(r'viewBox="([^"]+)"', svg).group(1)
    assert [float(v) for v in view_box.split(",")] == pytest.approx([0, 0, w, h], abs=1e-3)
    # 1 user unit = 1 mm: the first stroke's sealing run at its machine position, y up
    x0, top = plan.bounds[0] - 5, plan.bounds[3] + 5
    (first,) = [e for e in re.findall(r"<polyline[^>]*>", svg) if 'id="stroke-1"' in e]
    points = re.search(r'points="([^"]+)"', first).group(1).split()
    drawn = np.array([[float(c) for c in pt.split(",")] for pt in points])
    path = np.array([(x - x0, top - y) for x, y in plan.strokes[0].path])
    assert drawn.shape == path.shape and np.allclose(drawn, path, atol=1e-3)
    assert svg.count("<polyline") == len(plan.strokes)
    assert "stroke-dasharray" in svg
    assert ">1</text>" in svg and f">{len(plan.strokes)}</text>" in svg


@pytest.fixture
def cli(monkeypatch):
    """The real command, with the loader stubbed to a factory design (and its pattern)."""
    from tubenet_cli.cli import gcode_cmd, main

    state = {"design": FACTORY["paper-12"]}
    monkeypatch.setattr(gcode_cmd, "load_or_exit", lambda path: state["design"])
    return main, state


def test_cli_stdout_is_only_gcode(cli, tmp_path):
    main, _ = cli
    design_file = tmp_path / "d.yaml"
    design_file.write_text("name: x\n")
    result = CliRunner().invoke(main, ["gcode", str(design_file)])
    assert result.exit_code == 0, result.stderr
    assert result.stdout.startswith("; tubenet") and check_rrf(result.stdout) == []
    assert "strokes" in result.stderr and "estimated" in result.stderr
    out, svg = tmp_path / "o.gcode", tmp_path / "p.svg"
    result = CliRunner().invoke(
        main, ["gcode", str(design_file), "-o", str(out), "--preview", str(svg)]
    )
    assert result.exit_code == 0 and result.stdout == ""
    assert out.read_text().startswith("; tubenet") and svg.read_text().startswith("<?xml")


def test_cli_refusal_writes_nothing(cli, tmp_path):
    main, state = cli
    state["design"] = replace(FACTORY["paper-12"], rig=default_rig(origin=(0.0, 0.0)))
    design_file = tmp_path / "d.yaml"
    design_file.write_text("name: x\n")
    out = tmp_path / "o.gcode"
    result = CliRunner().invoke(main, ["gcode", str(design_file), "-o", str(out)])
    assert result.exit_code == 1
    assert "rig.origin" in result.stderr and "Traceback" not in result.stderr
    assert not out.exists() and list(tmp_path.iterdir()) == [design_file]


@pytest.mark.parametrize("path", SHIPPED or ["none"])
def test_dwell_read_back_from_the_file(path):
    """Every G4 S in the emitted file equals the dwell written in the design file."""
    import yaml

    from tubenet_cli.design.loader import load_design
    from tubenet_cli.units import parse_quantity

    raw = yaml.safe_load(Path(path).read_text()).get("rig", {}).get("dwell", "0.5 s")
    expected = parse_quantity(raw, "time")  # the file's text, not the Design's value
    design = load_design(path)
    text = gcode_text(design, plan_for(design))
    dwells = [float(m) for m in re.findall(r"^G4 S([\d.]+)$", text, re.M)]
    assert dwells and all(d == pytest.approx(expected, abs=5e-4) for d in dwells)
    assert len(dwells) == text.count("; stroke ")  # one dwell per touch-down


@pytest.mark.parametrize("overlap_mm", [0.0, 2.0, 3.5])
def test_overlap_read_back_from_the_file(overlap_mm):
    """A T junction: the replayed sealing length is the two seams plus one overlap."""
    a = LineString([(0, 0), (40, 0)])
    b = LineString([(25, 10), (25, 0)])  # ends on a: its stroke runs on along a
    rig = rig30(overlap=overlap_mm * 1e-3, dwell=0.0)
    design = make_design(n=3, rig=rig)
    plan = plan_toolpath(pattern_from_lines([a, b]), rig)
    segments, _ = sealing_segments(gcode_text(design, plan), 0.0)
    sealed = sum(math.dist(p, q) for p, q in segments)
    assert sealed == pytest.approx(40 + 10 + overlap_mm, abs=1e-3)
    on_a = [(p, q) for p, q in segments if abs(q[1] - 30.0) < 1e-9 and abs(p[1] - 30.0) < 1e-9]
    if overlap_mm:  # the run-on: a segment of `overlap` on seam a (y = 30 mm on the bed) from J
        assert any(
            abs(math.dist(p, q) - overlap_mm) < 1e-3 and 55.0 in (p[0], q[0]) for p, q in on_a
        )

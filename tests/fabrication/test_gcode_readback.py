"""Rig values read back from the emitted G-code text and compared with the design.

The reader here is written for the test: it follows absolute G1 X/Y/Z words line by
line (RRF, G90, mm) and the ``; stroke`` comments, so a wrong unit conversion in the
planner or the writer shows up as a wrong number in the file.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
from shapely.geometry import LineString, Point

from tests.fabrication.test_rrf_checker import tokenise
from tests.fabrication.test_toolpath import pattern_from_lines
from tests.factories import default_rig, make_design
from tubenet_cli.design.loader import load_design
from tubenet_cli.design.radial import is_radial_file
from tubenet_cli.fabrication.gcode import gcode_text
from tubenet_cli.fabrication.rrf_dialect import quote
from tubenet_cli.fabrication.seams import seam_pattern
from tubenet_cli.fabrication.strokes import merge_seams
from tubenet_cli.fabrication.toolpath import plan_toolpath

ROOT = Path(__file__).resolve().parents[2]
WORD = re.compile(r"([XYZS])(-?\d+(?:\.\d*)?)")


def read_program(text: str, seal_z: float):
    """Per stroke: (seams, sealed XY polyline in mm); and every G4 with what preceded it."""
    pos = {"X": 0.0, "Y": 0.0, "Z": 0.0}
    strokes: dict[int, tuple[tuple[int, ...], list[tuple[float, float]]]] = {}
    dwells: list[tuple[float, dict[str, float]]] = []
    current = 0
    for line in text.splitlines():
        header = re.match(r"; stroke (\d+)/\d+: seams ([\d,]+),", line)
        if header:
            current = int(header.group(1))
            strokes[current] = (tuple(map(int, header.group(2).split(","))), [])
            continue
        code = line.split(";")[0].split()
        if code[:1] == ["G4"]:
            dwells.append((float(WORD.match(code[1]).group(2)), dict(pos)))
            continue
        if code[:1] != ["G1"]:
            continue
        new = dict(pos)
        for word in code[1:]:
            found = WORD.fullmatch(word)
            if found and found.group(1) in "XYZ":
                new[found.group(1)] = float(found.group(2))
        on_sheet = abs(pos["Z"] - seal_z) < 1e-9 and abs(new["Z"] - seal_z) < 1e-9
        if on_sheet and (new["X"], new["Y"]) != (pos["X"], pos["Y"]):
            path = strokes[current][1]
            if not path:
                path.append((pos["X"], pos["Y"]))
            path.append((new["X"], new["Y"]))
        pos = new
    return strokes, dwells


def length(path) -> float:
    return sum(math.dist(a, b) for a, b in zip(path[:-1], path[1:], strict=True))


@pytest.mark.parametrize("dwell", [0.75, 2.0])
def test_dwell_read_back_from_the_file(dwell):
    design = make_design(n=4, rig=default_rig(origin=(0.03, 0.03), dwell=dwell))
    plan = plan_toolpath(seam_pattern(design), design.rig)
    text = gcode_text(design, plan)
    strokes, dwells = read_program(text, design.rig.seal_height * 1e3)
    assert len(dwells) == len(strokes) == len(plan.strokes)  # one dwell per touch-down
    for seconds, where in dwells:
        assert seconds == pytest.approx(dwell, abs=5e-4)  # seconds, never ms
        assert where["Z"] == pytest.approx(design.rig.seal_height * 1e3)  # on the sheet
    # the same plan without dwell: no G4 at all, and the estimate shorter by the dwells
    still = plan_toolpath(seam_pattern(design), default_rig(origin=(0.03, 0.03), dwell=0.0))
    assert not read_program(gcode_text(design, still), 0.0)[1]
    assert plan.estimated_time - still.estimated_time == pytest.approx(dwell * len(dwells))
    assert f"dwell {dwell:g} s" in text


@pytest.mark.parametrize("overlap_mm", [1.5, 3.0])
def test_overlap_read_back_at_a_t_junction(overlap_mm):
    """b ends on a at J = (20, 0): its stroke runs on along a by exactly the overlap."""
    a, b = LineString([(0, 0), (40, 0)]), LineString([(20, 20), (20, 0)])
    rig = default_rig(origin=(0.05, 0.05), overlap=overlap_mm * 1e-3)
    design = make_design(rig=rig)
    plan = plan_toolpath(pattern_from_lines([a, b]), rig)
    strokes, _ = read_program(gcode_text(design, plan), 0.0)
    (path_b,) = [p for seams, p in strokes.values() if seams == (1,)]
    (path_a,) = [p for seams, p in strokes.values() if seams == (0,)]
    assert length(path_a) == pytest.approx(40.0, abs=1e-3)  # free ends: not extended
    assert length(path_b) == pytest.approx(20.0 + overlap_mm, abs=1e-3)
    ends = [Point(x - 50.0, y - 50.0) for x, y in (path_b[0], path_b[-1])]  # design frame
    (end,) = [e for e in ends if a.distance(e) < 1e-3]  # the stroke may run either way
    assert end.distance(Point(20, 0)) == pytest.approx(overlap_mm, abs=1e-3)


SHIPPED = [p for p in sorted((ROOT / "designs").glob("*.yaml")) if not is_radial_file(str(p))]


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_every_junction_end_runs_on_by_the_overlap(path):
    """Sealed length of each stroke = its seams + overlap x (its ends lying on another seam)."""
    design = load_design(path)
    pattern = seam_pattern(design)
    overlap = design.rig.overlap * 1e3
    expected = {}
    for stroke in merge_seams(pattern.seams):
        if stroke.closed or len(stroke.path) < 2:
            continue
        others = [s for j, s in enumerate(pattern.seams) if j not in stroke.seams]
        ends = [Point(stroke.path[0]), Point(stroke.path[-1])]
        on_seam = sum(any(s.distance(p) < 1e-3 for s in others) for p in ends)
        expected[tuple(sorted(stroke.seams))] = on_seam * overlap
    plan = plan_toolpath(pattern, design.rig)
    strokes, _ = read_program(gcode_text(design, plan), design.rig.seal_height * 1e3)
    extended = 0
    for seams, sealed in strokes.values():
        seam_length = sum(pattern.seams[i].length for i in seams)
        extension = length(sealed) / design.rig.passes - seam_length
        assert extension == pytest.approx(expected[tuple(sorted(seams))], abs=0.01)
        extended += extension > 0.5 * overlap
    assert extended > 0  # every shipped design has junctions


@pytest.mark.parametrize(
    ("text", "quoted"),
    [
        ('Lou\'s "best" gripper', 'Lou\'\'s ""best"" gripper'),
        ("tab\there, bell\x07, é and ~ stay ASCII", "tab here, bell , ? and ~ stay ASCII"),
        (" !}~", " !}~"),
    ],
)
def test_quote_reads_back_through_an_rrf_tokeniser(text, quoted):
    expected = quoted.replace("?", " ")  # non-ASCII becomes a space
    assert quote(text) == expected
    words, error = tokenise(f'M291 P"{quote(text)}" S2 T0')
    assert error is None and words[1] == ("P", expected.replace('""', '"').replace("''", "'"), True)

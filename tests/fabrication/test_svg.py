"""SVG output: true scale for real clients, flipped y, layers, golden file, CLI."""

from __future__ import annotations

import difflib
import io
import os
import re
import shutil
import subprocess
from dataclasses import replace
from pathlib import Path

import pytest
from click.testing import CliRunner
from svgelements import SVG, Close, Move
from svgelements import Path as SvgPath

from tests.factories import MM, default_rig, make_design
from tubenet_cli.cli import main
from tubenet_cli.design.layout import Inlet
from tubenet_cli.fabrication.seams import seam_pattern
from tubenet_cli.fabrication.svg import LAYERS, page_frame, write_svg

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "golden"
RSVG = shutil.which("rsvg-convert")


def svg_text(pattern, **kw) -> str:
    stream = io.StringIO()
    write_svg(stream, pattern, **kw)
    return stream.getvalue()


def small_design():
    """3 tubes of 10 mm x 60 mm, recto/verso patches, marks, inlet on the left."""
    design = make_design(
        n=3, width=10 * MM, length=60 * MM, patch_faces=["recto", "verso"], rig=default_rig()
    )
    design = replace(design, inlet=Inlet("luer-3/32", 6.75 * MM, 7.5 * MM, "left"))
    return replace(design, network=replace(design.network, registration_marks=True))


def parse_paths(text: str) -> dict[str, list[list[tuple[float, float]]]]:
    """id -> sub-paths of points in mm, as svgelements reads them (transforms applied).

    svgelements converts the page to px with its own mm constant; dividing by
    the px per mm of the parsed page width gives mm again.
    """
    svg = SVG.parse(io.StringIO(text))
    found = re.search(r'width="([\d.]+)mm"', text)
    assert found is not None
    width_mm = float(found.group(1))
    px_per_mm = svg.width / width_mm
    out = {}
    for element in svg.elements():
        if isinstance(element, SvgPath) and element.id:
            subpaths: list[list[tuple[float, float]]] = []
            for seg in element:
                if isinstance(seg, Move):
                    subpaths.append([])
                if not isinstance(seg, Close):
                    subpaths[-1].append((seg.end.x / px_per_mm, seg.end.y / px_per_mm))
            out[element.id] = subpaths
    return out


NEEDS_RSVG = pytest.mark.skipif(
    RSVG is None and not os.environ.get("CI"),
    reason="rsvg-convert not found: install Debian's librsvg2-bin (make system-deps does it "
    "as root) to render the SVG in this scale test; CI (CI=1) requires it",
)


@NEEDS_RSVG
def test_rsvg_pdf_media_box_is_the_page_size_in_points(tmp_path):
    assert RSVG is not None, "CI needs rsvg-convert (librsvg2-bin)"
    pattern = seam_pattern(make_design())
    _, _, width, height = page_frame(pattern)
    svg = tmp_path / "p.svg"
    svg.write_text(svg_text(pattern))
    pdf = subprocess.run([RSVG, "-f", "pdf", str(svg)], capture_output=True, check=True).stdout
    box = re.search(rb"/MediaBox \[ *([\d.]+) +([\d.]+) +([\d.]+) +([\d.]+) *\]", pdf)
    assert box is not None
    x0, y0, w_pt, h_pt = map(float, box.groups())
    assert (x0, y0) == (0, 0)
    assert w_pt == pytest.approx(width * 72 / 25.4, abs=1e-5)
    assert h_pt == pytest.approx(height * 72 / 25.4, abs=1e-5)


def test_page_is_in_mm_with_a_matching_view_box():
    text = svg_text(seam_pattern(make_design()))
    w, h, vb = re.search(r'width="([\d.]+)mm" height="([\d.]+)mm" viewBox="([^"]+)"', text).groups()
    assert vb == f"0 0 {w} {h}"
    # paper layout: welds x -12.875..162.875, y -0.5..180.5 mm; cut margin 2 mm, page
    # margin 2 mm, rounded outwards to whole mm: x -17..167, y -5..185; + 10 mm title block
    assert (w, h) == ("184", "200")


@NEEDS_RSVG
def test_scale_bar_measures_10_mm_when_rendered(tmp_path):
    """rsvg renders the title layer at 10 px per mm: the bar's row is 10 mm of ink."""
    assert RSVG is not None, "CI needs rsvg-convert (librsvg2-bin)"
    import numpy as np
    from matplotlib.image import imread

    pattern = seam_pattern(small_design())
    _, _, width, height = page_frame(pattern)
    svg = tmp_path / "t.svg"
    svg.write_text(svg_text(pattern, layers=["title"], title="t"))
    png = tmp_path / "t.png"
    subprocess.run([RSVG, "-d", "254", "-p", "254", "-o", str(png), str(svg)], check=True)
    image = imread(png)
    assert image.shape[1] == pytest.approx(width * 10, abs=1)  # 254 dpi = 10 px/mm
    row = image[int(round((height - 1.5) * 10)) - 1, :, 3] > 0.5  # just above the bar's axis
    runs, start = [], None
    for i, ink in enumerate(np.append(row, False)):
        if ink and start is None:
            start = i
        elif not ink and start is not None:
            runs.append(i - start)
            start = None
    assert max(runs) == pytest.approx(100 + 4, abs=2)  # 10 mm + the two 0.2 mm tick halves


def test_scale_bar_and_title_block_in_their_own_layer():
    text = svg_text(seam_pattern(small_design()), title="small", notes=("recto: a", "verso: b"))
    svg = SVG.parse(io.StringIO(text))
    px_per_mm = svg.width / float(re.search(r'width="([\d.]+)mm"', text).group(1))
    assert px_per_mm == pytest.approx(96 / 25.4)  # svgelements' own CSS px: mm is mm
    (bar,) = [e for e in svg.elements() if isinstance(e, SvgPath) and e.id == "scale-bar"]
    x0, _, x1, _ = bar.bbox()
    assert (x1 - x0) / px_per_mm == pytest.approx(10.0, abs=1e-9)
    layer = re.search(r'<g id="layer-title"[^>]*>(.*?)</g>', text, re.S)
    assert layer and 'inkscape:groupmode="layer"' in text.split('id="layer-title"')[1][:60]
    assert "scale-bar" in layer.group(1) and ">small<" in layer.group(1)
    assert "recto: a · verso: b" in layer.group(1)


def test_cli_title_block_names_the_sheets():
    result = CliRunner().invoke(main, ["svg", str(PAPER), "--layer", "title"])
    assert result.exit_code == 0, result.stderr
    assert ">paper-12-tubes<" in result.stdout
    assert "recto (top, facing the iron): tpu-nylon-250" in result.stdout
    assert "verso (bottom, on the bed): tpu-nylon-160" in result.stdout


def test_parsed_seams_give_the_pattern_coordinates_in_mm():
    pattern = seam_pattern(make_design())
    x0, y1, _, _ = page_frame(pattern)
    paths = parse_paths(svg_text(pattern))
    assert len([k for k in paths if k.startswith("seam-")]) == len(pattern.seams)
    for i, seam in enumerate(pattern.seams):
        (points,) = paths[f"seam-{i}"]
        design = [(u + x0, y1 - v) for u, v in points]  # undo the documented flip
        assert len(design) == len(seam.coords)
        for (x, y), (ex, ey) in zip(design, seam.coords, strict=True):
            assert abs(x - ex) < 1e-6 and abs(y - ey) < 1e-6
    # the 13 tube seams at y = 0, 15, ..., 180 mm over x in [0, 150]
    for k in range(13):
        (points,) = paths[f"seam-{k}"]
        flat = [c for u, v in points for c in (u + x0, y1 - v)]
        assert flat == pytest.approx([0, 15 * k, 150, 15 * k], abs=1e-6)


def test_y_is_flipped_so_the_top_tube_is_at_the_top_of_the_page():
    paths = parse_paths(svg_text(seam_pattern(make_design())))
    assert paths["seam-12"][0][0][1] < paths["seam-0"][0][0][1]


def test_layers_are_labelled_inkscape_layers_and_can_be_written_alone():
    pattern = seam_pattern(small_design())
    text = svg_text(pattern)
    for key, label in LAYERS.items():
        assert f'id="layer-{key}" inkscape:groupmode="layer" inkscape:label="{label}"' in text
    assert "stroke-width:1;" in text  # seams drawn at their real width (1 mm)
    only = svg_text(pattern, layers=["patches-verso"])
    assert only.count('inkscape:groupmode="layer"') == 1
    assert only.count("<path") == 1  # tube 1 is the only verso patch
    assert re.search(r'width="[^"]+"', only).group() == re.search(r'width="[^"]+"', text).group()
    with pytest.raises(ValueError, match="choose from seams, outline"):
        svg_text(pattern, layers=["welds"])


def normalise(text: str) -> list[str]:
    """Numbers rounded to 0.001 mm, so that the diff shows real changes only."""
    return [
        re.sub(r"-?\d+\.\d+", lambda m: f"{float(m.group()):.3f}", line)
        for line in text.splitlines(keepends=True)
    ]


def test_golden_svg_of_a_small_design():
    """Compare with tests/golden/small-3-tubes.svg; regenerate with TUBENET_REGEN_GOLDEN=1."""
    text = svg_text(seam_pattern(small_design()), title="small-3-tubes")
    assert text == svg_text(seam_pattern(small_design()), title="small-3-tubes")  # deterministic
    golden = GOLDEN / "small-3-tubes.svg"
    if os.environ.get("TUBENET_REGEN_GOLDEN") == "1":
        golden.parent.mkdir(exist_ok=True)
        golden.write_text(text)
    expected = golden.read_text()
    diff = "".join(
        difflib.unified_diff(
            normalise(expected), normalise(text), "golden/small-3-tubes.svg", "generated"
        )
    )
    assert not diff, "SVG differs from the golden file (TUBENET_REGEN_GOLDEN=1 to accept):\n" + diff


PAPER = ROOT / "designs" / "paper-12-tubes.yaml"
CLOSING_SEAM = """
  extra_seams:
    - {from: ["75 mm", "75 mm"], to: ["75 mm", "90 mm"]}
"""


def broken_copy(tmp_path: Path) -> Path:
    text = PAPER.read_text().replace(
        '  seam_width: "1 mm"\n', '  seam_width: "1 mm"' + CLOSING_SEAM
    )
    assert "extra_seams" in text
    path = tmp_path / "broken.yaml"
    path.write_text(text)
    return path


def test_cli_writes_the_svg_to_stdout_or_a_file(tmp_path):
    runner = CliRunner()
    result = runner.invoke(main, ["svg", str(PAPER)])
    assert result.exit_code == 0, result.stderr
    assert result.stdout.startswith("<?xml") and "<title>paper-12-tubes</title>" in result.stdout
    out = tmp_path / "p.svg"
    result = runner.invoke(main, ["svg", str(PAPER), "-o", str(out), "--layer", "seams"])
    assert result.exit_code == 0, result.stderr
    assert result.stdout == ""
    assert out.read_text().count('inkscape:groupmode="layer"') == 1


def test_cli_refuses_a_design_with_a_trapped_pocket_and_writes_nothing(tmp_path):
    out = tmp_path / "never.svg"
    result = CliRunner().invoke(main, ["svg", str(broken_copy(tmp_path)), "-o", str(out)])
    assert result.exit_code == 1
    assert result.stdout == ""
    assert not out.exists()
    assert re.search(
        r"broken\.yaml:\d+:\d+: network\.extra_seams\[0\]: trapped air pocket at "
        r"\(\d+\.\d, \d+\.\d\) mm, area \d+\.\d mm², cut off from the inlet: tubes 0-4 and part"
        r" of tube 5",
        result.stderr,
    ), result.stderr
    assert "no SVG written" in result.stderr


def test_cli_help_lists_the_layer_choices():
    result = CliRunner().invoke(main, ["svg", "--help"])
    assert "seams|outline|patches-recto|patches-verso|marks|zero|title" in result.stdout

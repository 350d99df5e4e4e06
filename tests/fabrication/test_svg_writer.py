"""The SVG text writer (``svg._pretty``) against svgwrite's own pretty printer.

svgwrite serialises the tree and re-reads it with ``xml.dom.minidom`` to indent it;
``write_svg`` writes the same text from the tree directly (issue 12). Checked here
on random trees and on whole drawings with arbitrary titles and notes: the text is
svgwrite's whenever the direct writer answers, and svgwrite is asked otherwise.
"""

from __future__ import annotations

import io
import xml.etree.ElementTree as ET

import pytest
import svgwrite.utils
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.factories import MM, default_rig, make_design
from tubenet_cli.fabrication import svg
from tubenet_cli.fabrication.seams import seam_pattern

TEXT = st.text(
    alphabet=st.one_of(
        st.sampled_from("&<>\"' ;:=-_.()/\t\n\r·µ°é漢"),
        st.characters(min_codepoint=0x20, max_codepoint=0x7E),
        st.characters(min_codepoint=0, max_codepoint=0x10FFFF, exclude_categories=("Cs",)),
    ),
    max_size=12,
)
NAMES = st.sampled_from(["id", "style", "d", "class", "inkscape:label", "xmlns:ev", "xmlns"])


def _minidom(root: ET.Element) -> str:
    text = ET.tostring(root, encoding="utf-8").decode("utf-8")
    return svgwrite.utils.pretty_xml(text, indent=2)


@st.composite
def trees(draw, depth: int = 0) -> ET.Element:
    element = ET.Element(draw(st.sampled_from(["svg", "g", "path", "text", "title"])))
    for name in draw(st.lists(NAMES, max_size=4, unique=True)):
        element.set(name, draw(TEXT))
    if depth < 2 and draw(st.booleans()):
        for _ in range(draw(st.integers(1, 3))):
            element.append(draw(trees(depth + 1)))
    elif draw(st.booleans()):
        element.text = draw(TEXT)
    return element


@settings(max_examples=150, deadline=None)
@given(trees())
def test_pretty_is_minidoms_text(root):
    ours = svg._pretty(root)
    try:
        theirs = _minidom(root)
    except Exception:  # noqa: BLE001 - text XML cannot carry (control characters...)
        assert ours is None
        return
    if ours is not None:
        assert ours == theirs


def test_pretty_declines_what_a_parser_would_change():
    root = ET.Element("text")
    root.text = "a\r\nb"  # a parser reads a line break back
    assert svg._pretty(root) is None
    root.text = "x"
    child = ET.SubElement(root, "tspan")
    assert svg._pretty(root) is None  # text next to an element
    root.remove(child)
    root.set("id", "tab\there")
    assert svg._pretty(root) is None


@pytest.fixture(scope="module")
def pattern():
    design = make_design(
        n=3, width=10 * MM, length=60 * MM, patch_faces=["recto", "verso"], rig=default_rig()
    )
    return seam_pattern(design)


def _drawing(pattern, title: str, notes: tuple[str, ...]) -> str:
    stream = io.StringIO()
    svg.write_svg(stream, pattern, title=title, notes=notes)
    return stream.getvalue()


@settings(max_examples=40, deadline=None)
@given(title=TEXT, notes=st.lists(TEXT, max_size=2))
def test_drawing_is_svgwrites_text(pattern, monkeypatch_module, title, notes):
    outcome: list[object] = []
    for direct in (True, False):
        monkeypatch_module.setattr(svg, "_pretty", PRETTY if direct else lambda root: None)
        try:
            outcome.append(_drawing(pattern, title, tuple(notes)))
        except Exception as error:  # noqa: BLE001 - svgwrite's own refusal, both ways
            outcome.append(type(error))
    assert outcome[0] == outcome[1]


PRETTY = svg._pretty


@pytest.fixture(scope="module")
def monkeypatch_module():
    with pytest.MonkeyPatch.context() as patcher:
        yield patcher


def test_shipped_drawing_takes_the_direct_writer(pattern, monkeypatch):
    calls: list[bool] = []

    def spy(root):
        text = PRETTY(root)
        calls.append(text is not None)
        return text

    monkeypatch.setattr(svg, "_pretty", spy)
    direct = _drawing(pattern, "small", ("recto (top): tpu", "verso (bottom): pet"))
    monkeypatch.setattr(svg, "_pretty", lambda root: None)
    assert calls == [True]
    assert direct == _drawing(pattern, "small", ("recto (top): tpu", "verso (bottom): pet"))

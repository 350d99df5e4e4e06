"""The loader never raises anything but DesignError, whatever it is given.

Random YAML trees, random mutations of the shipped designs, binary junk,
empty files, huge numbers and NaN/inf strings; over 1000 cases in all. The
replayed corpus in tests/fuzz_corpus/ keeps inputs that once mattered.
"""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tubenet_cli.design.errors import DesignError
from tubenet_cli.design.layout import Design
from tubenet_cli.design.loader import load_design_text

ROOT = Path(__file__).resolve().parent.parent.parent
DESIGNS = {p.name: yaml.safe_load(p.read_text()) for p in sorted((ROOT / "designs").glob("*.yaml"))}
CORPUS = sorted((ROOT / "tests" / "fuzz_corpus").glob("*"))

NASTY_SCALARS = st.sampled_from(
    [
        None,
        True,
        0,
        -1,
        1e308,
        -1e308,
        10**400,
        float("nan"),
        float("inf"),
        "",
        "nan mm",
        "inf kPa",
        "-inf",
        "1e400 mm",
        "0 mm",
        "-15 mm",
        "15",
        "15 mm",
        "80 kPa",
        "30 deg",
        "4 mN*m",
        "300 g",
        "300 mm/min",
        "450 C",
        "recto",
        "verso",
        "none",
        "luer-1/8",
        "custom",
        "log",
        "\x00",
        "ü" * 50,
        "a" * 5000,
        [],
        {},
        [1, 2],
        {"a": 1},
    ]
)
KEYS = st.sampled_from(
    [
        "format",
        "name",
        "sheets",
        "network",
        "tubes",
        "width",
        "count",
        "pressures",
        "values",
        "rig",
        "zones",
        "patches",
        "from",
        "to",
        "x",
    ]
)
TREES = st.recursive(
    st.one_of(NASTY_SCALARS, st.text(max_size=20), st.floats(), st.integers()),
    lambda inner: st.one_of(
        st.lists(inner, max_size=4),
        st.dictionaries(st.one_of(KEYS, st.text(max_size=8)), inner, max_size=5),
    ),
    max_leaves=25,
)


def outcome(text: str) -> None:
    """Load text; only a Design or a DesignError with problems is allowed."""
    try:
        design, warnings = load_design_text(text, "fuzz.yaml")
    except DesignError as error:
        assert error.problems and all(str(p).startswith("fuzz.yaml") for p in error.problems)
        return
    assert isinstance(design, Design)


def paths(tree, prefix=()):
    yield prefix
    if isinstance(tree, dict):
        for k, v in tree.items():
            yield from paths(v, (*prefix, k))
    elif isinstance(tree, list):
        for i, v in enumerate(tree):
            yield from paths(v, (*prefix, i))


@settings(max_examples=400, deadline=None, suppress_health_check=list(HealthCheck))
@given(TREES)
def test_random_trees(tree):
    try:
        text = yaml.safe_dump(tree, allow_unicode=True)
    except (yaml.YAMLError, ValueError, OverflowError):
        return
    outcome(text)
    if isinstance(tree, dict):
        outcome(yaml.safe_dump({**DESIGNS["paper-12-tubes.yaml"], **tree}, allow_unicode=True))


@settings(max_examples=500, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.sampled_from(sorted(DESIGNS)), st.data())
def test_mutated_designs(name, data):
    tree = copy.deepcopy(DESIGNS[name])
    for _ in range(data.draw(st.integers(1, 3))):
        where = data.draw(st.sampled_from(list(paths(tree))[1:]))
        parent = tree
        for part in where[:-1]:
            parent = parent[part]
        action = data.draw(st.sampled_from(["replace", "delete", "add"]))
        if action == "delete" and isinstance(parent, dict):
            del parent[where[-1]]
        elif action == "add" and isinstance(parent, dict):
            parent[data.draw(KEYS)] = copy.deepcopy(data.draw(TREES))
        else:
            parent[where[-1]] = copy.deepcopy(data.draw(TREES))
    try:
        text = yaml.safe_dump(tree, allow_unicode=True)
    except (yaml.YAMLError, ValueError, OverflowError):
        return
    outcome(text)


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=400))
def test_binary_junk(blob):
    outcome(blob.decode("utf-8", errors="replace"))


@pytest.mark.parametrize(
    "text",
    [
        "",
        " ",
        "\n\n",
        "#only a comment",
        "---",
        "...",
        "[]",
        "42",
        "~",
        "- a\n- b",
        "a: &a [*a]",
        "a: &x [1]\nb: [*x, *x, *x]",
        "{",
        "format: 1\n" * 3,
        "\t\tname: x",
        "format: !!python/object:os.system 'echo no'",
        "name: " + "x" * 100_000,
        "lol: &a [1,1,1,1,1,1,1,1]\nl2: &b [*a,*a,*a,*a,*a,*a,*a,*a]\nl3: &c [*b,*b,*b,*b,*b,*b]\n"
        "l4: &d [*c,*c,*c,*c,*c,*c,*c]\nl5: [*d,*d,*d,*d,*d,*d,*d,*d,*d]",
    ],
)
def test_edge_texts(text):
    outcome(text)


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.name)
def test_corpus(path):
    outcome(path.read_bytes().decode("utf-8", errors="replace"))

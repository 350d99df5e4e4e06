"""``predict --json`` imports what it uses (issue 24): no load model, no 3-D surface, no
direct contact solver where the tables answer, no profile alignment without targets."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

_PROBE = """
import json, sys
sys.argv = ["tubenet", *json.loads(sys.argv[1])]
from tubenet_cli.cli import run
try:
    run()
except SystemExit:
    pass
print(json.dumps(sorted(m for m in sys.modules)), file=sys.stderr)
"""

UNUSED = (
    "tubenet_cli.mechanics.network_load",  # `load`'s; the package re-exports it lazily
    "tubenet_cli.mechanics.equilibrium",
    "tubenet_cli.network.surface",  # --export / --plot-3d only
    "tubenet_cli.physics.contact.curve",  # contact solved directly (outside the tables)
    "tubenet_cli.physics.contact.path",
    "tubenet_cli.intent.align",  # profile targets only
    "tubenet_cli.design.radial_spec",  # a radial design's models (layout_kind asks first)
    "tubenet_cli.design.radial",
    "difflib",  # a misspelt key's or material's suggestion only
)


@pytest.fixture(scope="module")
def modules() -> set[str]:
    design = ROOT / "designs" / "grab-release.yaml"  # swept through first contact
    done = subprocess.run(
        [sys.executable, "-c", _PROBE, json.dumps(["predict", "--json", str(design)])],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    )
    assert json.loads(done.stdout)["pressures"]  # the prediction was made
    return set(json.loads(done.stderr.strip().splitlines()[-1]))


def test_predict_reads_the_contact_tables(modules):
    for used in (
        "tubenet_cli.network.contact_model",
        "tubenet_cli.physics.tables.contact_table",
        "tubenet_cli.physics.tables.opening_table",
        "tubenet_cli.mechanics.roll_up",
    ):
        assert used in modules


def test_predict_imports_nothing_it_does_not_use(modules):
    assert [name for name in UNUSED if name in modules] == []


def test_the_radial_names_are_still_where_they_were():
    from tubenet_cli.design import layout_kind, radial, radial_spec

    assert radial_spec.is_radial is layout_kind.is_radial
    assert radial.is_radial_file is layout_kind.is_radial_file
    assert layout_kind.is_radial_file(str(ROOT / "designs" / "radial-cone.yaml")) is True
    assert layout_kind.is_radial_file(str(ROOT / "designs" / "grab-release.yaml")) is False
    assert layout_kind.is_radial_file("-") is False


def test_the_load_names_are_still_the_packages():
    from tubenet_cli import mechanics
    from tubenet_cli.mechanics import network_load

    for name in mechanics.__all__:
        assert getattr(mechanics, name) is getattr(network_load, name)
    with pytest.raises(AttributeError):
        mechanics.no_such_name  # noqa: B018

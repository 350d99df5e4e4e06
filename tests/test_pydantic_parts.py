"""The stand-in for pydantic's plugin loader (``tubenet_cli.pydantic_parts``): ``()`` while
the plugins are switched off, as the real loader answers; the real loader otherwise."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

_PROBE = """
import os, sys
{env}
from tubenet_cli.pydantic_parts import LOADER, skip_plugin_scan
installed = skip_plugin_scan()
from tubenet_cli.design.loader import load_design_with_warnings
design, problems = load_design_with_warnings("designs/grab-release.yaml")
print(installed, "importlib.metadata" in sys.modules, type(sys.modules[LOADER]).__name__)
from pydantic.plugin._loader import get_plugins
print(tuple(get_plugins()))
os.environ["PYDANTIC_DISABLE_PLUGINS"] = "some-plugin"  # switched on again: the real loader
print(type(get_plugins()).__name__, "importlib.metadata" in sys.modules,
      type(sys.modules[LOADER]).__name__, sys.modules[LOADER].PYDANTIC_ENTRY_POINT_GROUP)
"""


def _run(env: str) -> list[str]:
    done = subprocess.run(
        [sys.executable, "-c", _PROBE.format(env=env)],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    )
    return done.stdout.splitlines()


def test_plugins_off_no_metadata_scan_then_the_real_loader():
    lines = _run('os.environ["PYDANTIC_DISABLE_PLUGINS"] = "__all__"')
    assert lines[0] == "True False _StandIn"  # models built, importlib.metadata never imported
    assert lines[1] == "()"
    assert lines[2] == "dict_values True module pydantic"  # pydantic's own answer and module


def test_plugins_not_off_nothing_installed():
    for env in ('os.environ.pop("PYDANTIC_DISABLE_PLUGINS", None)',
                'os.environ["PYDANTIC_DISABLE_PLUGINS"] = "some-plugin"'):  # fmt: skip
        assert _run(env)[0] == "False True module"

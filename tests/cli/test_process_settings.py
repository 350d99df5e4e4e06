"""What the ``tubenet`` entry point sets for its process (docs/development.md, "Start-up")."""

import json
import os
import subprocess
import sys
from pathlib import Path

DESIGN = Path(__file__).resolve().parents[2] / "designs" / "paper-12-tubes.yaml"

_PROBE = """
import gc, json, os, sys
sys.argv = ["tubenet", "validate", sys.argv[1]]
import tubenet_cli.cli
before = "numpy" in sys.modules
from tubenet_cli.cli import run
try:
    run()
except SystemExit:
    pass
print(json.dumps({
    "numpy_before_run": before,
    "numpy_after": "numpy" in sys.modules,
    "openblas": os.environ.get("OPENBLAS_NUM_THREADS"),
    "plugins": os.environ.get("PYDANTIC_DISABLE_PLUGINS"),
    "gc": gc.isenabled(),
    "frozen": gc.get_freeze_count(),
}), file=sys.stderr)
"""


def _settings(**env: str) -> dict:
    environ = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS",)}
    done = subprocess.run(
        [sys.executable, "-c", _PROBE, str(DESIGN)],
        capture_output=True,
        text=True,
        env={**environ, **env},
        check=False,
    )
    return json.loads(done.stderr.strip().splitlines()[-1])


def test_openblas_one_thread_set_before_numpy_and_collector_off():
    found = _settings()
    assert not found["numpy_before_run"]  # so the variable is read by OpenBLAS
    assert found["numpy_after"]  # validate does load numpy: the setting matters
    assert found["openblas"] == "1"
    assert found["plugins"] == "__all__"
    assert found["gc"] is False
    # and every object is frozen at the end: the interpreter's last collection skips them
    assert found["frozen"] > 10_000


def test_an_explicit_thread_count_is_kept():
    assert _settings(OPENBLAS_NUM_THREADS="2")["openblas"] == "2"


_ENTRY_PROBE = """
import gc, json, sys
sys.argv = ["tubenet", "--version"]
import tubenet_cli.__main__ as entry
imported = "click" in sys.modules
seen = []
class Watch:  # records whether the collector is on when click is first imported
    def find_spec(self, name, path=None, target=None):
        if name == "click" and not seen:
            seen.append(gc.isenabled())
        return None
sys.meta_path.insert(0, Watch())
try:
    entry.run()
except SystemExit as exit_:
    code = exit_.code
print(json.dumps({"click_at_import": imported, "gc_at_click": seen, "code": code}),
      file=sys.stderr)
"""


def test_the_console_script_entry_turns_the_collector_off_before_click():
    # pyproject's [project.scripts] names tubenet_cli.__main__:run: importing that module
    # imports nothing, and run() switches the collector off before click is imported
    import tomllib

    scripts = tomllib.loads((DESIGN.parents[1] / "pyproject.toml").read_text())["project"]
    assert scripts["scripts"]["tubenet"] == "tubenet_cli.__main__:run"
    done = subprocess.run(
        [sys.executable, "-c", _ENTRY_PROBE], capture_output=True, text=True, check=False
    )
    assert "tubenet, version" in done.stdout
    found = json.loads(done.stderr.strip().splitlines()[-1])
    assert found == {"click_at_import": False, "gc_at_click": [False], "code": 0}

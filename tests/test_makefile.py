"""`make system-deps` never fails: without root it says what to install; a failed apt-get is not fatal."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MAKE = shutil.which("make")


def fake_bin(tmp_path: Path, uid: int, apt_ok: bool) -> Path:
    """A PATH with only sh, a fake `id` and a fake `apt-get` that records its calls."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    (bin_dir / "sh").symlink_to(shutil.which("sh"))
    (bin_dir / "id").write_text(f"#!/bin/sh\necho {uid}\n")
    (bin_dir / "apt-get").write_text(
        f'#!/bin/sh\necho "$@" >> {tmp_path / "apt-calls"}\nexit {0 if apt_ok else 100}\n'
    )
    for name in ("id", "apt-get"):
        (bin_dir / name).chmod(0o755)
    return bin_dir


def system_deps(bin_dir: Path) -> subprocess.CompletedProcess:
    assert MAKE is not None, "make is a prerequisite (README)"
    env = {**os.environ, "PATH": str(bin_dir)}  # rsvg-convert is not on this PATH
    return subprocess.run(
        [MAKE, "-s", "-C", str(ROOT), "system-deps", "SHELL=/bin/sh"],
        env=env,
        capture_output=True,
        text=True,
    )


def test_without_root_it_says_what_to_install_and_succeeds(tmp_path):
    result = system_deps(fake_bin(tmp_path, uid=1000, apt_ok=True))
    assert result.returncode == 0, result.stderr
    assert "sudo apt install librsvg2-bin" in result.stderr and "skipped" in result.stderr
    assert not (tmp_path / "apt-calls").exists()  # no apt-get without root


def test_as_root_a_failed_install_is_not_fatal(tmp_path):
    result = system_deps(fake_bin(tmp_path, uid=0, apt_ok=False))
    assert result.returncode == 0, result.stderr
    assert "could not install librsvg2-bin" in result.stderr
    assert "update" in (tmp_path / "apt-calls").read_text()  # as root it did try


def _dry(target: str, tmp_path: Path) -> str:
    """What `make TARGET` would run for a venv that does not exist yet (nothing is run)."""
    assert MAKE is not None
    venv = tmp_path / "venv"
    result = subprocess.run(
        [MAKE, "-n", "-C", str(ROOT), target, f"VENV={venv}"],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_install_is_the_users_dependencies_only(tmp_path):
    """`make install`: tubenet itself, no dev extra, no editable install (no banner)."""
    text = _dry("install", tmp_path)
    assert "pip install --quiet --no-cache-dir ." in text
    assert "[dev]" not in text and " -e " not in text and "system-deps" not in text


def test_test_and_lint_bring_the_dev_tools(tmp_path):
    for target, tool in (("test", "pytest"), ("lint", "ruff")):
        text = _dry(target, tmp_path)
        lines = text.splitlines()
        dev = next(i for i, line in enumerate(lines) if "'.[dev]'" in line)
        run = next(i for i, line in enumerate(lines) if f"/bin/{tool}" in line)
        assert dev < run, target  # the tools are installed before they are used
        assert "PYTHONWARNINGS=ignore" in lines[dev]  # the editable banner stays quiet


def test_the_table_targets_run_the_offline_builder():
    """`make table`, `contact-table`, `opening-table`: the builder script outside the library,
    which answers ``--help`` for each table it names (dry run: nothing is solved)."""
    assert MAKE is not None
    dry = subprocess.run(
        [MAKE, "-n", "-C", str(ROOT), "table", "contact-table", "opening-table"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.splitlines()
    runs = [
        line.split("tools/build_tables.py", 1)[1].split() for line in dry if "build_tables" in line
    ]
    assert runs == [
        ["section"],
        ["slenderness"],
        ["contact", "--jobs", "2"],
        ["opening", "--jobs", "2"],
    ]
    for args in runs:
        result = subprocess.run(
            [sys.executable, str(ROOT / "tools" / "build_tables.py"), args[0], "--help"],
            capture_output=True,
            text=True,
            env={**os.environ, "PYTHONPATH": str(ROOT)},
        )
        assert result.returncode == 0 and "--output" in result.stdout

"""A throw-away install of a checkout's tubenet, laid out as ``make install`` lays it out.

``make install`` (the README's first command) makes a venv and installs the package from
a wheel: the files of ``tubenet_cli/`` (with the package data of ``pyproject.toml``) in the
venv's ``site-packages``, byte-compiled, and the console script ``bin/tubenet``. ``make
dev`` instead installs it editable: a ``.pth`` file in ``site-packages`` imports a finder
module at every interpreter start-up (it imports ``pathlib``, ``importlib.util`` and more
before the program runs), which a user's install does not have.

:func:`installed` builds the user's layout without the network or pip: ``python -m venv
--without-pip`` from the base interpreter of the running venv, the checkout's
``tubenet_cli/`` copied into its ``site-packages`` (``__pycache__`` left out, then
byte-compiled as pip compiles a wheel's files), ``bin/tubenet`` written as pip writes a
console script (the entry point of the tree's ``pyproject.toml``), and one ``.pth`` line naming the running venv's ``site-packages`` so the
dependencies (numpy, click, scipy, ...) are the same files. The ``.pth`` files of that
``site-packages`` (the editable finder, coverage's hook) are not run: Python runs the
``.pth`` files of site directories only, and a directory named by a ``.pth`` line is not
one. ``distutils-precedence.pth`` (setuptools', present in a ``make install`` venv too:
``python -m venv`` installs pip and setuptools on 3.11) is copied. The one difference
left from a real install: the dependencies sit in a second directory on ``sys.path``.
"""

from __future__ import annotations

import compileall
import shutil
import site
import subprocess
import sys
from pathlib import Path

__all__ = ["installed"]

_SCRIPT = """#!{python}
import sys
from {module} import {attr}
if __name__ == '__main__':
    sys.argv[0] = sys.argv[0].removesuffix('.exe')
    sys.exit({attr}())
"""


def entry_point(tree: Path) -> tuple[str, str]:
    """(module, attribute) of the ``tubenet`` script in ``tree``'s ``pyproject.toml``."""
    import tomllib

    scripts = tomllib.loads((Path(tree) / "pyproject.toml").read_text())["project"]["scripts"]
    module, attr = scripts["tubenet"].split(":")
    return module, attr


def installed(tree: Path, folder: Path) -> tuple[Path, Path]:
    """Install ``tree``'s package under ``folder``; returns (its python, its ``tubenet``)."""
    venv = folder / "venv"
    base = getattr(sys, "_base_executable", sys.executable)
    subprocess.run([base, "-m", "venv", "--without-pip", str(venv)], check=True)
    python = venv / "bin" / "python"
    target = Path(
        subprocess.run(
            [str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
            check=True,
            capture_output=True,
            text=True,
        ).stdout.strip()
    )
    shutil.copytree(
        Path(tree) / "tubenet_cli",
        target / "tubenet_cli",
        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"),
    )
    compileall.compile_dir(str(target / "tubenet_cli"), quiet=1)
    ours = [Path(p) for p in site.getsitepackages()]
    (target / "_tubenet_bench_deps.pth").write_text("".join(f"{p}\n" for p in ours))
    for p in ours:
        shim = p / "distutils-precedence.pth"
        if shim.exists():
            shutil.copy(shim, target / shim.name)
    script = venv / "bin" / "tubenet"
    module, attr = entry_point(tree)
    script.write_text(_SCRIPT.format(python=python, module=module, attr=attr))
    script.chmod(0o755)
    return python, script

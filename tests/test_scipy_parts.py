"""``scipy_parts``: submodules of scipy.optimize without its ``__init__`` (issue 24).

Each check runs in a fresh interpreter (the lazy package is installed only where
``scipy.optimize`` was never imported): a search's least squares and a roll-up (``nnls``,
the SLSQP routine) import none of the rest of ``scipy.optimize``; once the package is
asked for anything else, its ``__init__`` runs and it has exactly the names of an ordinary
import, the functions used before being the very objects it exports; with an unchecked
scipy version, or a failure while installing, the ordinary import is made.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tubenet_cli import scipy_parts

ROOT = Path(__file__).resolve().parents[1]
REST = ("scipy.optimize._shgo", "scipy.optimize._linprog", "scipy.spatial", "scipy.fft")

CHECKS = """
import json, sys
import numpy as np
from tubenet_cli import scipy_parts
{setup}
lsq = scipy_parts.optimize_module("_lsq.least_squares").least_squares
nnls = scipy_parts.optimize_module("_nnls").nnls
slsqp = scipy_parts.optimize_module("_slsqplib").slsqp
fit = lsq(lambda x: x - np.array([1.0, 2.0]), np.zeros(2)).x.tolist()
from tubenet_cli.mechanics.self_contact import solve_rolled
from tubenet_cli.mechanics.springs import SeamSprings
rolled = solve_rolled(np.ones(12), SeamSprings.linear(np.full(11, -0.8), 1.0), np.full(12, 0.12))
import scipy.optimize  # the statement alone runs nothing more
rest = [m for m in {rest!r} if m in sys.modules]
names = sorted(dir(scipy.optimize))
print(json.dumps({{
    "rest": rest,
    "same": [lsq is scipy.optimize.least_squares, nnls is scipy.optimize.nnls,
             slsqp is scipy.optimize._slsqplib.slsqp],
    "names": names,
    "hooks": [h for h in ("__getattr__", "__dir__") if h in vars(scipy.optimize)],
    "fit": fit, "forces": int(rolled.forces.size),
}}))
"""


def _python(code: str) -> dict:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True
    )
    result: dict = json.loads(done.stdout.splitlines()[-1])
    return result


@pytest.fixture(scope="module")
def ordinary_names() -> list[str]:
    code = "import json, scipy.optimize; print(json.dumps(sorted(dir(scipy.optimize))))"
    names: list[str] = _python(code)  # type: ignore[assignment]
    return names


def _checks(setup: str = "") -> dict:
    return _python(CHECKS.format(setup=setup, rest=REST))


@pytest.mark.skipif(not scipy_parts._checked_version(), reason="scipy version not checked")
def test_a_search_and_a_roll_up_import_none_of_the_rest_and_the_package_is_whole_after(
    ordinary_names,
):
    found = _checks()
    assert found["rest"] == []  # not imported by least squares, nnls, SLSQP nor the statement
    assert found["same"] == [True, True, True]
    assert found["names"] == ordinary_names and len(ordinary_names) > 100
    assert found["hooks"] == []  # the real package: no lazy hook left
    assert found["fit"] == pytest.approx([1.0, 2.0]) and found["forces"] > 0


def test_an_unchecked_version_imports_scipy_optimize_as_usual(ordinary_names):
    found = _checks("scipy_parts.CHECKED = ((0, 0), (0, 1))")
    assert set(found["rest"]) >= {"scipy.optimize._shgo", "scipy.optimize._linprog"}
    assert found["same"] == [True, True, True] and found["names"] == ordinary_names


@pytest.mark.skipif(not scipy_parts._checked_version(), reason="scipy version not checked")
def test_a_failure_while_installing_falls_back_to_the_ordinary_import(ordinary_names):
    # the submodule holding OptimizeResult asks the package for more than it has
    setup = """
import importlib
real = importlib.import_module
def asking(name, *args):
    if name == "scipy.optimize._optimize" and "scipy.optimize" in sys.modules:
        from scipy.optimize import minimize  # not there yet: an ImportError
    return real(name, *args)
importlib.import_module = asking
"""
    found = _checks(setup)
    assert set(found["rest"]) >= {"scipy.optimize._shgo", "scipy.optimize._linprog"}
    assert found["same"] == [True, True, True] and found["names"] == ordinary_names
    assert found["hooks"] == [] and found["fit"] == pytest.approx([1.0, 2.0])
